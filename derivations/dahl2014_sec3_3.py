"""Dahl 2014, sec. 3.3: the Frenet parametrization of the characteristic circle (3.12), G1 joins (Thm 3.11) and the
Minkowski Frenet quantities of curves in R^{3,1} (3.13)-(3.18), Rem. 3.12-3.13. Re-derived with
:mod:`symgeom.laguerre.curves` (exact rational invariants, exact algebraic values at rational points) and, where
the statement is about the envelope surface, with the independent routes of :mod:`symgeom.canal_geometry`."""

from __future__ import annotations

import mpmath

from derivations import DAHL
from derivations._dahl3 import CURVES, JET, POINTS, curve, jet, sphere_curve_of, variable_blends
from symgeom.canal_geometry.continuity import curve_join, surface_join
from symgeom.canal_geometry.envelope import envelope_geometry
from symgeom.errors import DegenerateConfigurationError
from symgeom.exact.field import shrink
from symgeom.laguerre.curves import SphereCurve
from symgeom.laguerre.minkowski import minkowski_product
from symgeom.laguerre.regularity import curvature_squared
from symgeom.verify import Erratum, Proved, check, result, sampled_note

SEC = f"{DAHL}, sec. 3.3"


def _dot(a, b):
    return shrink(sum(x * y for x, y in zip(a, b)))


@result(
    "dahl2014.eq3.12",
    method="identity",
    title="Frenet parametrization of the characteristic circle",
    source=f"{SEC}, eq. (3.12)",
    printed="N_t(theta) = (r'/nu) t + sqrt(1 - (r'/nu)^2) (cos(theta) n + sin(theta) b)",
)
def eq3_12():
    rows = []
    for name in CURVES:
        f = curve(name)
        for t, _th in POINTS[:2]:
            fr = f.frenet_frame(t)
            r1 = f._at(f.d1, t)[3]
            s1 = f._at(f.d1, t)[:3]
            rho = shrink(r1 / fr.nu)
            # N . s' for the printed and the corrected sign (the cos/sin part is orthogonal to t)
            printed = shrink(rho * _dot(fr.tangent, s1))
            corrected = -printed
            check(corrected == -r1, "the corrected N . s' should be -r'")
            check(r1 == 0 or printed != -r1, "the printed sign should violate the envelope condition")
            rows.append(f"{name} t={t}: printed N.s' = {printed} = +r', envelope needs -r' = {-r1}")
    from derivations._dahl3 import frenet_jet, printed_forms_symbolic, symbolic_forms

    Jw, _ = frenet_jet(+1)
    nFt = shrink(sum(a * b for a, b in zip(Jw["N"], Jw["Ft"])))
    check(nFt != 0, "with the printed sign N is not normal to F_t")
    Jc, _ = frenet_jet(-1)
    check(shrink(sum(a * b for a, b in zip(Jc["N"], Jc["Ft"]))) == 0, "with the corrected sign N . F_t != 0")
    check(shrink(sum(a * b for a, b in zip(Jc["N"], Jc["Fth"]))) == 0, "with the corrected sign N . F_theta != 0")
    wrong = [i for i, (a, b) in enumerate(zip(symbolic_forms(+1), printed_forms_symbolic())) if shrink(a - b) != 0]
    check(wrong == [0, 1, 3, 4], "printed sign: E, F, e, f should fail")
    with mpmath.workdps(60):
        f = curve("dossier")
        g_wrong = envelope_geometry(f, "3/10", "7/10", 30, tangent_sign=+1)
        g_right = envelope_geometry(f, "3/10", "7/10", 30)
        res_w = g_wrong.residuals["(F - s).s' + r r'"]
        res_r = g_right.residuals["(F - s).s' + r r'"]
        check(res_w > mpmath.mpf(10) ** -5 and res_r < mpmath.mpf(10) ** -40, "envelope residuals")
    return Erratum(
        wrong="the tangent term has the wrong sign: with +(r'/nu) t, N . s' = +r', but every point F = s + r N of the "
        "envelope satisfies (F - s) . s' = -r r' (differentiate |F - s|^2 = r^2 along the characteristic circle)",
        corrected="N_t(theta) = -(r'/nu) t + sqrt(1 - (r'/nu)^2) (cos(theta) n + sin(theta) b); the tangent cone has "
        "half angle phi with sin(phi) = r'/nu and the circle lies on the side of decreasing r",
        evidence="exact Frenet frames (in Q(sqrt)) at rational t: " + "; ".join(rows[:3]) + f"; dossier curve at "
        f"(3/10, 7/10): |(F - s).s' + r r'| = {mpmath.nstr(res_w, 5)} with the printed sign, "
        f"{mpmath.nstr(res_r, 3)} with the corrected one (numerical envelope at 60+ digits); in the Frenet-jet "
        f"symbols (every curve) the printed sign gives N . F_t = {nFt} != 0 and breaks (3.19), (3.20), (3.22), (3.23), "
        "while with the corrected sign N . F_t = N . F_theta = 0 exactly (N is the envelope's normal) and "
        "(3.19)-(3.24) hold exactly (dahl2014.eq3.19)",
    )


@result(
    "dahl2014.eq3.13-3.16",
    method="identity",
    title="Euclidean Frenet quantities t, n, kappa of the spine",
    source=f"{SEC}, eq. (3.13), (3.15), (3.16)",
    printed="t = s'/|s'|; n = (|s'|^2 s'' - (s', s'') s') / (kappa |s'|^4); kappa = || |s'|^2 s'' - (s', s'') s' || / "
    "|s'|^4",
)
def eq3_13_16():
    J = jet()
    x1, y1, z1, _q1 = J["d1"]
    x2, y2, z2, _q2 = J["d2"]
    P = [shrink(J["nu2"] * a - J["sd"] * b) for a, b in zip((x2, y2, z2), (x1, y1, z1))]
    lhs = shrink(_dot(P, P) / J["nu2"] ** 4)
    check(shrink(lhs - J["k2"]) == 0, "(3.16)^2 should equal |s' x s''|^2 / |s'|^6")
    check(_dot(P, (x1, y1, z1)) == 0, "n should be orthogonal to t")
    rows = []
    for name in CURVES:
        f = curve(name)
        k2 = curvature_squared(f.spine)
        check(shrink(k2 - f.kappa_squared) == 0, "kappa^2 differs from regularity.curvature_squared")
        fr = f.frenet_frame("3/10")
        for v in (fr.tangent, fr.normal, fr.binormal):
            check(_dot(v, v) == 1, "Frenet vectors must be unit")
        check(_dot(fr.tangent, fr.normal) == 0 and _dot(fr.normal, fr.binormal) == 0, "frame not orthogonal")
        rows.append(name)
    return Proved(
        "identity in the 2-jet symbols (s', s''): |(|s'|^2 s'' - (s'.s'') s')|^2 / |s'|^8 = |s' x s''|^2/|s'|^6 "
        "(Lagrange) and n . t = 0, exactly; exact orthonormal frames in Q(sqrt) at t = 3/10 for the curves "
        + ", ".join(rows)
        + "; kappa^2 identical to symgeom.laguerre.regularity.curvature_squared"
    )


@result(
    "dahl2014.eq3.14",
    method="sampled",
    title="Minkowski unit tangent t_m = f'/||f'|| (Rem. 3.12)",
    source=f"{SEC}, eq. (3.14), Rem. 3.12",
    printed="t_m = f'/||f'||; normalizing needs ||f'|| > 0, which the non-degeneracy condition guarantees",
)
def eq3_14():
    rows = []
    for name in CURVES:
        f = curve(name)
        for t in ("3/10", "-1/4", "1/2", "1/3", "2/3"):
            m = f.minkowski_frenet(t)
            if not m.exact_frame:
                continue
            check(shrink(minkowski_product(m.t_m, m.t_m)) == 1, "<t_m, t_m> should be 1")
            rows.append(f"{name} t={t}")
    check(len(rows) >= 5, "too few exact frames")
    light = SphereCurve(["t", "0", "0"], "t")  # ||f'||^2 = 0: a point sphere family on a light-like line
    try:
        light.minkowski_frenet("1/2")
        raise AssertionError("a light-like tangent must be refused")
    except DegenerateConfigurationError:
        pass
    return Proved(
        "<t_m, t_m> = 1 exactly (t_m in Q(sqrt)) at " + ", ".join(rows[:5]) + ", ...; a light-like tangent "
        "(f = (t, 0, 0; t), ||f'||^2 = 0) is refused with DegenerateConfigurationError, as Rem. 3.12 requires; "
        + sampled_note(len(rows), "fixed rational points (not random) of 3 curves")
    )


@result(
    "dahl2014.eq3.17",
    method="sampled",
    title="Minkowski principal normal n_m",
    source=f"{SEC}, eq. (3.17)",
    printed="n_m = (||f'||^2 f'' - <f', f''> f') / (kappa_m ||f'||^4)",
)
def eq3_17():
    rows = []
    kinds = set()
    cases = [(name, curve(name)) for name in CURVES]
    cases.append(("surface of revolution r = x^2/4", SphereCurve(["t", "0", "0"], "t**2/4")))
    for name, f in cases:
        for t in ("3/10", "-1/4", "1/2", "1/3"):
            m = f.minkowski_frenet(t)
            if m.n_m is None or not m.exact_frame:
                continue
            check(shrink(minkowski_product(m.n_m, m.t_m)) == 0, "<n_m, t_m> should be 0")
            nn = shrink(minkowski_product(m.n_m, m.n_m))
            check(nn == (1 if m.kappa_m_kind == "real" else -1), "<n_m, n_m> should be +-1")
            kinds.add(m.kappa_m_kind)
            rows.append(f"{name} t={t}: {m.kappa_m_kind} kappa_m, <n_m, n_m> = {nn}")
    check({"real", "imaginary"} <= kinds, "both causal characters of n_m should occur in the examples")
    return Proved(
        "<n_m, t_m> = 0 exactly; <n_m, n_m> = +1 for space-like and -1 for time-like n_m (then kappa_m = i |kappa_m| "
        "is imaginary, which the thesis does not say): "
        + "; ".join(rows)
        + "; "
        + sampled_note(len(rows), "fixed rational points (not random) of 4 curves")
    )


@result(
    "dahl2014.eq3.18",
    method="identity",
    title="Minkowski curvature kappa_m",
    source=f"{SEC}, eq. (3.18)",
    printed="kappa_m = |||f'|^2 f'' - <f', f''> f'|| / ||f'||^4 (norm bars garbled in the extraction)",
)
def eq3_18():
    J = jet()
    d1, d2, a, b = J["d1"], J["d2"], J["a"], J["b"]
    K = [shrink((a * x - b * y) / (a * a)) for x, y in zip(d2, d1)]
    lhs = shrink(minkowski_product(K, K))
    check(shrink(lhs - J["km2"]) == 0, "||K||^2 should be (||f'||^2 ||f''||^2 - <f',f''>^2)/||f'||^6")
    # reparametrization invariance: t -> t + c t^2 at t = 0 changes f', f'' to f', f'' + 2c f'
    c = JET.param("x1") * 0 + 3
    d2r = [shrink(x + 2 * c * y) for x, y in zip(d2, d1)]
    br = shrink(minkowski_product(d1, d2r))
    Kr = [shrink((a * x - br * y) / (a * a)) for x, y in zip(d2r, d1)]
    check(all(shrink(x - y) == 0 for x, y in zip(K, Kr)), "K_f should not depend on the parametrization")
    return Erratum(
        wrong="the norm bars are garbled: '|||f'|^2 f'' - <f', f''> f'||' (extraction); the formula does not say that "
        "kappa_m is imaginary when n_m is time-like",
        corrected="kappa_m = || ||f'||^2 f'' - <f', f''> f' || / ||f'||^4 with Minkowski norms; kappa_m^2 = "
        "(||f'||^2 ||f''||^2 - <f', f''>^2) / ||f'||^6 is rational and may be negative; compare curves with the "
        "rational curvature vector K_f = kappa_m n_m = (||f'||^2 f'' - <f', f''> f') / ||f'||^4",
        evidence="identity in the 2-jet symbols (f', f''): ||K_f||^2 = (ac - b^2)/a^3 exactly; K_f unchanged by the "
        "reparametrization t -> t + 3 t^2 (f'' -> f'' + 6 f'), exactly",
        kind="extraction",
    )


@result(
    "dahl2014.rem3.13",
    method="sampled",
    title="Point curves (s; 0): t_m = (t; 0), n_m = (n; 0), kappa_m = kappa",
    source=f"{SEC}, Rem. 3.13",
    printed="for the curve (s(t); 0), t_m = (t; 0), n_m = (n; 0) and kappa = kappa_m",
)
def rem3_13():
    rows = []
    for name in CURVES:
        s, _r = CURVES[name]
        f = SphereCurve(s, "0")
        check(shrink(f.minkowski_curvature_squared - f.kappa_squared) == 0, "kappa_m^2 should equal kappa^2")
        m = f.minkowski_frenet("3/10")
        fr = f.frenet_frame("3/10")
        check(list(m.t_m) == [*fr.tangent, 0], "t_m should be (t; 0)")
        check([shrink(x) for x in m.n_m] == [*fr.normal, 0], "n_m should be (n; 0)")
        rows.append(name)
    return Proved(
        "kappa_m^2 = kappa^2 identically in t, and t_m = (t; 0), n_m = (n; 0) exactly at t = 3/10, for the spines of "
        + ", ".join(rows)
        + "; "
        + sampled_note(len(rows), "curves at the fixed point t = 3/10 (not random) for t_m and n_m")
    )


@result(
    "dahl2014.thm3.11",
    method="identity",
    title="G1 joins of curves in R^{3,1} give G1 canal surfaces",
    source=f"{SEC}.1, Thm 3.11",
    printed="If two curves f(t) and g(t) in R^{3,1} are joined with G1 continuity, so are the corresponding canal "
    "surfaces",
)
def thm3_11():
    vb = variable_blends()
    sA, _sB, sC = vb["spheres"]
    fA, fC = sphere_curve_of(sA), sphere_curve_of(sC)
    cj = curve_join(fA, 1, fC, 0)
    check(cj.g1 and not cj.g2, "the curves A, C should join G1 but not G2")
    j = surface_join(vb["A"].surface, ("t", 1), vb["C"].surface, ("t", 0))
    check(j.g1, "the canal patches of G1-joined curves should join G1")
    # a G0-only join: rotate the tangent of the second polygon at the join
    from symgeom.blends.variable import control_spheres, variable_radius_blend

    n0, n1 = vb["planes"]
    Pk = [(3, "7/4"), (4, "3/2"), (5, "5/2"), (7, 2)]
    D = variable_radius_blend(n0, n1, control_spheres(n0, n1, Pk))
    j0 = surface_join(vb["A"].surface, ("t", 1), D.surface, ("t", 0))
    check(not j0.g0, "curves with a corner have different characteristic circles: no common boundary")
    return Proved(
        "variable-radius blends of two planes along Bezier curves of control spheres: curves joined G1 (not G2) give "
        f"patches whose surface-level check (exact, Moebius-matched boundary {tuple(str(x) for x in j.mobius)}) is "
        f"{j.level}; curves with a corner in R^{{3,1}} at the same sphere give different characteristic circles (the "
        "patches meet in the two touching points only): the test can fail"
    )
