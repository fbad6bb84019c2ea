"""Elber 1992, chapter 3: offsets with a global error bound, perturbation, variable distance, loops; Table 3.1.

Every result is re-derived through symgeom.analysis (exact arithmetic, Q or Q(sqrt 3)); sympy is used only for
the symbolic identities of (3.7) and the Appendix, independently of symgeom's representation.
"""

from __future__ import annotations

import sympy as sp
from flint import fmpq

from derivations import ELBER
from symgeom.analysis.exact_offset import exact_offset_curve, exact_offset_surface
from symgeom.analysis.fixtures import (
    circle_quadrant,
    rational_torus,
    rounded_triangle,
    stereographic_sphere,
    tschirnhausen_cubic,
    tschirnhausen_cubic_on,
)
from symgeom.analysis.loops import local_loops, tangent_product
from symgeom.analysis.offset import CurveOffset, offset_curve, offset_error, perturb
from symgeom.analysis.offset_surface import self_intersection_regions
from symgeom.bezier import BezierCurve
from symgeom.verify import Erratum, Proved, RationalSource, check, result

TABLE_3_1 = ["0.49", "0.387", "0.291", "0.211", "0.149", "0.104", "0.071", "0.048", "0.033", "0.022", "0.015", "<0.01"]


def _matches(printed: str, value: float) -> bool:
    if printed.startswith("<"):
        return value < float(printed[1:])
    digits = len(printed.split(".")[1])
    return round(value, digits) == float(printed) or abs(value - float(printed)) <= 0.5 * 10**-digits


def _table31_run(step_rule: str = "thesis"):
    C = rounded_triangle()
    st = CurveOffset.translate(C, "7/10", bits=None)
    if step_rule == "thesis":
        res = perturb(st, "1/100", max_steps=20)
        return C, st, [h["exact"] for h in res.history]
    # the literal reading "move by the error amount": s_i <- s_i - epsilon(xi_i)
    seq = [st.bound]
    cur = st
    for _ in range(11):
        new = [s - cur.error_at(t) for t, s in zip(cur.nodes, cur.magnitudes)]
        cur = CurveOffset(C, cur.distance, None, cur.nodes, cur.normals, cur.exact_normals, new, None)
        seq.append(cur.bound)
    return C, st, seq


@result(
    "elber1992.table3.1",
    method="identity",
    title="Convergence of the perturbed offset of Fig. 3.5 (three 120-degree arcs and three lines)",
    source=f"{ELBER}, sec. 3.2, Table 3.1, Fig. 3.5",
    printed="steps 1-12: 0.49, 0.387, 0.291, 0.211, 0.149, 0.104, 0.071, 0.048, 0.033, 0.022, 0.015, < 0.01 "
    "(tolerance 0.01); offset distance, radius and line lengths not stated",
)
def table3_1():
    _C, st, vals = _table31_run()
    check(all(st.exact_normals), "the node normals of Fig. 3.5 are exact in Q(sqrt 3)")
    check(len(vals) == 12, f"the tolerance should be met at step 12, got {len(vals)} steps")
    for k, (p, v) in enumerate(zip(TABLE_3_1, vals), start=1):
        check(_matches(p, float(v)), f"step {k}: printed {p}, computed {float(v):.5f}")
    check(vals[:3] == [fmpq(49, 100), fmpq(37583, 97200), fmpq(2968661423, 10203667200)], "exact first steps differ")
    # independent of the radius and line lengths (sec. 3.1: epsilon depends on d and the node normals only)
    C2 = rounded_triangle(radius=5, side=3)
    res2 = perturb(CurveOffset.translate(C2, "7/10", bits=None), "1/100", max_steps=20)
    check([h["exact"] for h in res2.history] == vals, "the sequence depends on the radius or the line lengths")
    # the true maximum of |epsilon| is 5/9 d^2 on an arc, not the reported coefficient bound d^2
    piece = st.error_pieces()[1]
    check(piece.bound == fmpq(49, 100), "the initial coefficient bound of an arc should be d^2")
    check(st.error_at(fmpq(3, 2)) == -fmpq(5, 9) * fmpq(49, 100), "epsilon at the arc middle should be -5/9 d^2")
    digits = len(str(res2.history[-1]["exact"].q))
    return Proved(
        "reproduced exactly through symgeom.analysis.offset on the Fig. 3.5 curve (closed quadratic NURBS in "
        "Q(sqrt 3), arcs of radius 1 and lines of length 2, d = 7/10, Alg. 3.2 with the step -epsilon(xi_i)/(2d) "
        "along the exact node normal, the error the largest |c_j / omega_j| of epsilon): "
        + ", ".join(f"{float(v):.5f}" for v in vals)
        + f"; exactly 49/100, 37583/97200, 2968661423/10203667200 for steps 1-3; the same sequence for radius 5 "
        f"and lines of length 3; the true max |epsilon| on an arc is 5/9 d^2 (at its middle), so the table "
        f"reports the coefficient bound; exact iteration reaches {digits}-digit denominators at step 12"
    )


@result(
    "elber1992.sec3.2.step",
    method="identity",
    title="The perturbation step of Alg. 3.2",
    source=f"{ELBER}, sec. 3.2 (text before Alg. 3.2)",
    printed='move each control point along the normal "by the error amount at the node parameter value '
    'associated with this control point"',
)
def sec3_2_step():
    _, _, literal = _table31_run("literal")
    ok = all(_matches(p, float(v)) for p, v in zip(TABLE_3_1[:11], literal[:11]))
    check(not ok, "the literal step unexpectedly reproduces Table 3.1")
    _, _, thesis = _table31_run()
    check(len(thesis) == 12, "the corrected step does not reproduce Table 3.1")
    return Erratum(
        wrong="the step size is 'the error amount' epsilon(xi_i) (squared units)",
        corrected="s_i <- s_i - epsilon(xi_i) / (2 d): the Euclidean error linearized by (3.7), along N_o(xi_i)",
        evidence="moving by epsilon(xi_i) gives " + ", ".join(f"{float(v):.4f}" for v in literal[:6]) + ", ... "
        "(not Table 3.1); moving by epsilon(xi_i)/(2d) reproduces all 12 printed values (elber1992.table3.1)",
        kind="thesis",
    )


@result(
    "elber1992.alg3.2",
    method="identity",
    title="Alg. 3.2: perturbation of the offset approximation",
    source=f"{ELBER}, sec. 3.2, Alg. 3.2",
    printed="C_0^a(t) <- C_d^a(t); ... C_{i+1}(t) <- C_i(t) perturbed according to epsilon(t) at node values; "
    "MaxErr <- min(MaxErr, eps(t) highest error); While (MaxErr > tau and MaxErr < LastMaxErr)",
)
def alg3_2():
    C = rounded_triangle()
    st = CurveOffset.translate(C, "7/10", bits=None)
    res = perturb(st, "1/100", max_steps=20)
    check(res.curve is st.curve, "the curve must stay fixed: only the approximation is perturbed")
    check(res.bound < fmpq(1, 100), "the tolerance is met")
    # the same run with rational rounding of the magnitudes keeps denominators short and the bound exact
    st64 = CurveOffset.translate(C, "7/10", bits=64)
    r64 = perturb(st64, "1/100", max_steps=20)
    check(len(r64.history) == 12, "rounding to 2^-64 changes the number of steps")
    check(r64.max_denominator_bits() <= 65, "rounded magnitudes must have denominators <= 2^64")
    check(r64.bound == max(p.bound for p in r64.error_pieces()), "the bound is recomputed for the rounded curve")
    bits_exact = res.max_denominator_bits()
    return Erratum(
        wrong="C_{i+1}(t) <- C_i(t) perturbed (the curve itself)",
        corrected="C^a_{i+1}(t) <- C^a_i(t) perturbed: the offset approximation moves, the curve C stays; the loop "
        "stops when MaxErr (a running minimum) no longer decreases",
        evidence=f"the corrected loop meets the tolerance 0.01 of Table 3.1 in 11 perturbations; exactly, the "
        f"denominators reach {bits_exact} bits; rounding every perturbed magnitude to 2^-64 gives the same 12 "
        f"steps with denominators <= 64 bits and the bound recomputed exactly for the rounded control points",
        kind="thesis",
    )


@result(
    "elber1992.eq3.6",
    method="identity",
    title="The offset error function vanishes for exact offsets",
    source=f"{ELBER}, sec. 3.1, eq. (3.5)-(3.6)",
    printed=r"\psi(t) = ||\delta(t)||^2, \epsilon(t) = \psi(t) - d^2; for exact offsets \psi \equiv d^2",
)
def eq3_6():
    Q = circle_quadrant()
    T = tschirnhausen_cubic()
    S = stereographic_sphere()
    Tor = rational_torus(3, 1)
    cases = [
        ("rational circle quadrant, d = 1/3", Q, exact_offset_curve(Q, "1/3"), "1/3"),
        ("Tschirnhausen PH cubic, d = 2", T, exact_offset_curve(T, 2), 2),
        ("stereographic sphere, d = 1/2", S, exact_offset_surface(S, "1/2"), "1/2"),
        ("rational torus (3, 1), d = -1/2", Tor, exact_offset_surface(Tor, "-1/2"), "-1/2"),
    ]
    for name, X, O, d in cases:
        check(offset_error(X, O, d).is_zero(), f"epsilon is not identically zero for {name}")
    # and a genuine approximation has a nonzero error
    A = CurveOffset.translate(BezierCurve([[0, 0], [1, 2], [3, 1]]), "1/4")
    check(A.bound > 0, "a translated polygon of a parabola cannot be exact")
    degs = [exact_offset_curve(T, 2).degree]
    return Proved(
        "epsilon = ||C_d - C||^2 - d^2 has all coefficients exactly 0 for the exact rational offsets of the circle "
        "quadrant (weights 1, 1, 2), the PH cubic (t - t^3/3, t^2) (degree "
        f"{degs[0]}, i.e. degree 5 over degree 2), the stereographic sphere and the rational torus; the control "
        "polygon translation of a parabola has a positive bound"
    )


@result(
    "elber1992.eq3.7",
    method="identity",
    title="Squared and Euclidean offset error",
    source=f"{ELBER}, sec. 3.1, eq. (3.7)",
    printed=r"\epsilon = ||\delta||^2 - d^2 = (\varepsilon + d)^2 - d^2 = \varepsilon^2 + 2 d \varepsilon "
    r"\approx 2 d \varepsilon",
)
def eq3_7():
    e, d = sp.symbols("varepsilon d")
    check(sp.expand((e + d) ** 2 - d**2 - (e**2 + 2 * d * e)) == 0, "(3.7) identity")
    from symgeom.analysis.offset import euclidean_tolerance

    rs = RationalSource(37)
    for _ in range(20):
        dd = rs.positive()
        tau = dd * rs.unit()
        if tau == 0:
            continue
        E = euclidean_tolerance(tau, dd)
        # |delta| = d - tau is the worst case: epsilon = tau^2 - 2 d tau = -E exactly
        check((dd - tau) ** 2 - dd**2 == -E, "the Euclidean tolerance interval is wrong")
        check((dd + tau) ** 2 - dd**2 > E, "the upper side should be wider")
    return Proved(
        "(3.7) is an identity (sympy); |Euclidean error| <= tau is equivalent to epsilon in [tau^2 - 2 d tau, "
        "tau^2 + 2 d tau], so the exact rational test |epsilon| <= 2 d tau - tau^2 guarantees it (20 random cases)"
    )


@result(
    "elber1992.alg3.1",
    method="interval",
    title="Alg. 3.1: offset refinement until the global bound meets the tolerance",
    source=f"{ELBER}, sec. 3.1, Alg. 3.1, Fig. 3.1",
    printed="C_{i+1}(t) <= C_i(t) refined at eps(t) highest error region(s) ... While (eps(t) highest error > tau); "
    "a single knot is inserted in all regions whose error exceeds the tolerance",
)
def alg3_1():
    C = BezierCurve([[0, 0], [1, 2], [3, 3], [4, 0]])
    res = offset_curve(C, "1/4", "1/2000", method="refine", bits=48)
    check(res.bound <= fmpq(1, 2000), "the tolerance was not met")
    refined = res.curve
    from symgeom.analysis.offset import as_bspline_curve

    check(refined.equals(as_bspline_curve(C)), "refinement changed the curve")
    # the bound holds at dense exact samples
    worst = fmpq(0)
    for k in range(201):
        t = fmpq(k, 200)
        worst = max(worst, abs(res.error_at(t)))
    check(worst <= res.bound, "a sample exceeds the certified bound")
    steps = [h["error_bound_decimal"] for h in res.history]
    check(all(b < a for a, b in zip(steps, steps[1:])), "the bound should decrease at every refinement")
    return Proved(
        f"a cubic offset by 1/4 to 1/2000: {len(steps) - 1} refinement steps, bounds "
        + ", ".join(f"{x:.2e}" for x in steps)
        + f" ({len(refined.points)} control points); the refined curve equals the input exactly, and 201 exact "
        f"samples of |epsilon| stay below the final bound (max {float(worst):.2e})"
    )


@result(
    "elber1992.eq3.8",
    method="identity",
    title="Variable-distance offsets",
    source=f"{ELBER}, sec. 3.3, eq. (3.8)",
    printed=r"\epsilon(t) = \psi(t) - d^2(t); the extrema of d(t) are used to bound the error",
)
def eq3_8():
    Q = circle_quadrant()
    d = BezierCurve([["1/4"], ["1/2"], ["1/3"]])
    # the exact variable offset of the unit circle inward: (1 - d(t)) C(t)
    one_minus = BezierCurve([[1]]) - d
    O = Q * one_minus
    check(offset_error(Q, O, d).is_zero(), "the exact variable offset has a nonzero error")
    A = offset_curve(Q, d, "1/1000", bits=48)
    check(A.bound <= fmpq(1, 1000), "the variable offset did not meet the tolerance")
    worst = max(abs(A.error_at(fmpq(k, 100))) for k in range(101))
    check(worst <= A.bound, "a sample exceeds the bound")
    return Proved(
        "with d(t) quadratic, the exact variable offset (1 - d(t)) C(t) of the rational circle quadrant has epsilon = "
        "psi - d(t)^2 identically 0 (3.8); the control-translation approximation with s_i = d(xi_i) reaches the "
        f"bound {float(A.bound):.2e} <= 1e-3 after {len(A.history) - 1} steps and 101 exact samples stay below it"
    )


@result(
    "elber1992.sec3.4.tau",
    method="interval",
    title="Local loops are the negative regions of tau; cusps pair automatically",
    source=f"{ELBER}, sec. 3.4, Fig. 3.10, 3.12",
    printed=r"\tau(t) = <\mathcal{T}(t), T(t)>; regions where tau < 0 are the local loops, the boundaries of each "
    "negative region pair the cusps",
)
def sec3_4_tau():
    T = tschirnhausen_cubic_on(-2, 2)  # t = 4 s - 2
    O = exact_offset_curve(T, 2)
    L = local_loops(T, O)
    check(len(L.loops) == 1, f"one local loop expected, got {len(L.loops)}")
    (a, b) = L.loop_intervals()[0]
    check((a, b) == (fmpq(1, 4), fmpq(3, 4)), f"the loop should be t in (-1, 1), got s in ({a}, {b})")
    check([r.value for r in L.cusps] == [fmpq(1, 4), fmpq(3, 4)], "cusps at t = -1 and t = 1")
    # tau^ = ||C'||^2 (1 - d kappa_s) = (1 + t^2)^2 - 2 d in the curve parameter t (C3.11)
    (_a0, _b0, tau) = tangent_product(T, O)[0]
    rs = RationalSource(34)
    for _ in range(6):
        s = rs.unit()
        t = 4 * s - 2
        val = tau(s) / 16  # d/ds = 4 d/dt for both tangents
        check(val == (1 + t * t) ** 2 - 4, f"tau^ differs from (1 + t^2)^2 - 2d at t = {t}")
    # an approximation (which has no cusps) still shows the loop as a negative region of tau^
    A = offset_curve(T, 2, "1/10", bits=32)
    LA = local_loops(T, A.offset)
    ivs = LA.loop_intervals()
    check(len(ivs) == 1, "the approximation's tau^ should have one negative region")
    check(abs(ivs[0][0] - fmpq(1, 4)) <= fmpq(1, 10) and abs(ivs[0][1] - fmpq(3, 4)) <= fmpq(1, 10), "loop moved")
    return Proved(
        "for the PH cubic (t - t^3/3, t^2), t in [-2, 2], offset exactly by d = 2: tau^ = <C_d', C'> has exactly "
        "one negative region, t in (-1, 1), bounded by the two cusps t = -1, 1 (exact roots); tau^ = (1 + t^2)^2 - "
        "2d at random rational t; an offset approximation with certified bound 1/10 (it has no cusps) has its "
        f"negative region at s in {[tuple(float(x) for x in ab) for ab in ivs]}"
    )


@result(
    "elber1992.appendix.eq7.8",
    method="identity",
    title="Cusp existence: <T_d', T> = ||C'||^2 (1 - kappa d)",
    source=f"{ELBER}, Appendix, eq. (7.1)-(7.8)",
    printed=r"<\hat T(t), \hat T(t)> = (x'^2 + y'^2) - \Psi d / ||\hat T|| ... \hat T(t) = 0 because \hat T(t) is "
    r"never zero; (7.7): \hat{\mathcal T}_x = x' - x'\Psi/|\Psi| \equiv 0 for \Psi > 0",
)
def appendix_7_8():
    t, d = sp.symbols("t d", real=True)
    x, y = sp.Function("x")(t), sp.Function("y")(t)
    xp, yp = sp.diff(x, t), sp.diff(y, t)
    nrm = sp.sqrt(xp**2 + yp**2)
    Cd = (x - yp * d / nrm, y + xp * d / nrm)
    Td = (sp.diff(Cd[0], t), sp.diff(Cd[1], t))
    Psi = xp * sp.diff(y, t, 2) - yp * sp.diff(x, t, 2)
    lhs = Td[0] * xp + Td[1] * yp
    check(sp.simplify(lhs - (xp**2 + yp**2 - Psi * d / nrm)) == 0, "(7.8) identity fails")
    # the cusp: PH cubic, kappa(0) = 2, d = 1/2 -> C_d'(0) = 0 (a touching cusp, tau^ >= 0)
    T = tschirnhausen_cubic()
    O = exact_offset_curve(T, "1/2")
    check(O.derivative()(0) == (0, 0), "the offset by 1/kappa should have a cusp at t = 0")
    L = local_loops(T, O)
    check(not L.loops and len(L.touching) == 1, "d = 1/kappa_max gives a touching cusp, no loop")
    return Erratum(
        wrong="the calligraphic letters are lost: '<T^(t), T^(t)>', 'T^(t) = 0 because T^(t) is never zero'; (7.7) "
        "writes '== 0'",
        corrected="<T^_d, T^> = ||T^||^2 - Psi d / ||T^|| = ||T^||^2 (1 - d kappa_s), kappa_s = Psi / ||T^||^3; "
        "T^_d = 0 because T^ != 0; (7.7) is = 0 at the parameter where kappa = 1/d",
        evidence="symbolic identity for general x(t), y(t) (sympy); the PH cubic offset by d = 1/2 = 1/kappa(0) "
        "has C_d'(0) = (0, 0) exactly and tau^ touches zero there without changing sign",
        kind="extraction",
    )


@result(
    "elber1992.eq3.9",
    method="interval",
    title="Surface self-intersection indicator nu = <N, N_d>",
    source=f"{ELBER}, sec. 3.4, eq. (3.9), Fig. 3.14",
    printed=r"\nu(u, v) = <N(u, v), \mathcal N(u, v)>; nu < 0 implies a self-intersection; at a point of equal "
    "principal curvatures (an 'oblique point') offsetting by more than 1/kappa flips both tangents and the normal "
    "keeps its direction",
)
def eq3_9():
    S = stereographic_sphere()
    for d in ("-1/2", "-3", "2"):
        F = self_intersection_regions(S, exact_offset_surface(S, d), "1/8")
        check(set(F.labels()) == {"regular"}, f"the sphere offset by {d} should never flip (umbilic everywhere)")
    Tor = rational_torus(3, 1)
    F = self_intersection_regions(Tor, exact_offset_surface(Tor, "-5"), "1/32")
    # tube factor 1 - d/1 < 0 for d = -5 inward past the tube radius; ring factor 1 - 5 c / (3 + c) < 0 iff
    # c = cos(v) > 3/4, i.e. v^2 < 1/7 in the rational parametrization c = (1 - v^2) / (1 + v^2)
    for c in F.cells:
        if c.label == "flipped":
            check(c.v0 * c.v0 >= fmpq(1, 7), "a flipped cell below v = 1/sqrt(7)")
        elif c.label == "regular":
            check(c.v1 * c.v1 <= fmpq(1, 7), "a regular cell above v = 1/sqrt(7)")
    labels = F.labels()
    check(labels.get("flipped") and labels.get("regular"), "the torus offset by -5 has both kinds of regions")
    return Erratum(
        wrong="the point of equal principal curvatures is called an 'oblique point'",
        corrected="an umbilic point; nu < 0 exactly where one factor of (1 - d k1)(1 - d k2) is negative",
        evidence="nu^ = <n^_S, n^_O> of the exact offsets: the stereographic sphere (all umbilic) never flips for "
        "d = -1/2, -3, 2; the rational torus (R, r) = (3, 1) offset by d = -5 flips exactly for cos v < 3/4 "
        "(v > 1/sqrt 7 in its rational parameter), every certified cell on the predicted side",
        kind="thesis",
    )
