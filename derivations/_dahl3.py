"""Shared data for the Dahl 2014 sec. 3.3-3.5 derivations: test curves in R^{3,1} (beyond the dossier's example),
jet symbols for identities that hold for every curve, the printed formulas (3.19)-(3.28) in mpmath, and cached
blend patches."""

from __future__ import annotations

from functools import cache

import mpmath
from flint import fmpq

from symgeom.canal_geometry.curvature import to_mp
from symgeom.exact.field import Field, shrink
from symgeom.laguerre.curves import SphereCurve

# f = (s; r): the dossier's example and two more (rational, space-like at the sample points)
CURVES = {
    "dossier": (["t", "t**2/2 + t/3", "t**3/5 - t/7"], "1/5 + t/10 + t**2/20"),
    "rational cubic": (["(1 - t**2)/(1 + t**2)", "2*t/(1 + t**2) + t**3/3", "t/2 + t**2/5"], "(2 + t)/(7 + t**2)"),
    "twisted": (["t**3 - t", "2*t**2 + t/4", "t + 1/2"], "1/3 - t**2/7 + t/11"),
}
POINTS = [("3/10", "7/10"), ("-1/4", "pi/3"), ("1/2", "2")]


@cache
def curve(name: str) -> SphereCurve:
    s, r = CURVES[name]
    return SphereCurve(s, r)


def frenet_numbers(f: SphereCurve, t: str, theta, dps: int = 60) -> dict:
    """nu, kappa, tau, Lambda_1, Lambda_2 (corrected and printed), r, r', X, Y at (t, theta), in mpmath."""
    with mpmath.workdps(dps):
        th = theta if isinstance(theta, mpmath.mpf) else mpmath.mpf(mpmath.mpmathify(_theta(theta)))
        d = {
            "nu": mpmath.sqrt(to_mp(f.value("nu_squared", t), dps)),
            "kappa": mpmath.sqrt(to_mp(f.value("kappa_squared", t), dps)),
            "tau": to_mp(f.value("torsion", t), dps),
            "L1": mpmath.sqrt(to_mp(f.value("lambda1_squared", t), dps)),
            "L2": to_mp(f.value("lambda2", t), dps),
            "L2p": f.lambda2_printed_at(t, dps),
            "r": to_mp(f.at(t)[3], dps),
            "rd": to_mp(f._at(f.d1, t)[3], dps),
            "theta": th,
        }
        d["X"] = d["r"] * mpmath.cos(th)
        d["Y"] = mpmath.sin(th)
        return d


def _theta(theta: str):
    import sympy

    from symgeom.exact.grammar import parse_angle

    return str(sympy.N(parse_angle(theta), 80))


def printed_forms(d: dict, printed_lambda2: bool = False) -> tuple:
    """(3.19)-(3.24) as printed (with nu for the printed v), from :func:`frenet_numbers` (at 70 digits)."""
    with mpmath.workdps(70):
        return _printed_forms(d, printed_lambda2)


def _printed_forms(d: dict, printed_lambda2: bool) -> tuple:
    nu, k, tau, L1, r, rd, X, Y = (d[x] for x in ("nu", "kappa", "tau", "L1", "r", "rd", "X", "Y"))
    L2 = d["L2p"] if printed_lambda2 else d["L2"]
    E = nu**2 * k**2 * ((L1 * (1 + r * L2) - X) ** 2 + r**2 * (L1 * tau + rd / nu * Y) ** 2)
    F = r**2 * nu * k**2 * (tau * L1 + rd / nu * Y) * L1
    G = r**2 * k**2 * L1**2
    e = (
        (
            r * (tau / k * rd / nu - k * L1 * Y) ** 2
            + L1 * (1 + 2 * r * L2) / r * (X - r * L1 * L2)
            - r * (1 - L1**2 * L2**2 + tau**2 / k**2)
        )
        * nu**2
        * k**2
    )
    f = -r * k**2 * nu * L1 * (tau * L1 + rd / nu * Y)
    g = -r * k**2 * L1**2
    return E, F, G, e, f, g


def printed_shape_operator(d: dict) -> list:
    """(3.27) as printed."""
    with mpmath.workdps(70):
        return _printed_shape(d)


def _printed_shape(d: dict) -> list:
    nu, tau, L1, L2, r, rd, X, Y = (d[x] for x in ("nu", "tau", "L1", "L2", "r", "rd", "X", "Y"))
    den = r * (L1 * (1 + r * L2) - X)
    return [[(r * L1 * L2 - X) / den, (nu * tau * L1 + rd * Y) / den], [0, 1 / r]]


def shape_from_forms(E, F, G, e, f, g) -> list:
    """(3.26)."""
    with mpmath.workdps(70):
        return _shape(E, F, G, e, f, g)


def _shape(E, F, G, e, f, g) -> list:
    D = E * G - F * F
    return [[(e * G - f * F) / D, (f * G - g * F) / D], [(f * E - e * F) / D, (g * E - f * F) / D]]


# jets: f' = (x1, y1, z1; r1), f'' = (x2, y2, z2; r2) as independent symbols (identities valid for every curve)
JET = Field.get(("x1", "y1", "z1", "q1", "x2", "y2", "z2", "q2"))


def jet():
    x1, y1, z1, q1, x2, y2, z2, q2 = (JET.param(n) for n in ("x1", "y1", "z1", "q1", "x2", "y2", "z2", "q2"))
    d1, d2 = [x1, y1, z1, q1], [x2, y2, z2, q2]
    nu2 = shrink(x1 * x1 + y1 * y1 + z1 * z1)
    sd = shrink(x1 * x2 + y1 * y2 + z1 * z2)
    c = [y1 * z2 - z1 * y2, z1 * x2 - x1 * z2, x1 * y2 - y1 * x2]
    c2 = shrink(sum(v * v for v in c))
    a = shrink(nu2 - q1 * q1)
    b = shrink(sd - q1 * q2)
    cc = shrink(x2 * x2 + y2 * y2 + z2 * z2 - q2 * q2)
    k2 = shrink(c2 / nu2**3)
    l1 = shrink(a * nu2 * nu2 / c2)
    l2 = shrink((q1 * sd - q2 * nu2) / (nu2 * a))
    km2 = shrink((a * cc - b * b) / a**3)
    return {
        "d1": d1,
        "d2": d2,
        "nu2": nu2,
        "sd": sd,
        "c2": c2,
        "a": a,
        "b": b,
        "cc": cc,
        "k2": k2,
        "l1sq": l1,
        "l2": l2,
        "km2": km2,
    }


@cache
def variable_blends():
    """Two G2-joined and one G1-joined variable-radius blends of two planes (control spheres in the bisector
    2-plane: the second polygon continues the first with C^2 continuity, the third breaks it at p2)."""
    from symgeom.blends.variable import control_spheres, variable_radius_blend
    from symgeom.laguerre import OrientedPlane

    n0 = OrientedPlane(["3/13", "4/13", "12/13"], 0)
    n1 = OrientedPlane(["2/3", "2/3", "1/3"], 0)
    P = [(fmpq(0), fmpq(1)), (fmpq(1), fmpq(3, 2)), (fmpq(2), fmpq(6, 5)), (fmpq(3), fmpq(7, 4))]
    p1, p2, p3 = P[1], P[2], P[3]
    q1 = (2 * p3[0] - p2[0], 2 * p3[1] - p2[1])
    q2 = (
        p3[0] + 2 * (p3[0] - p2[0]) + (p3[0] - 2 * p2[0] + p1[0]),
        p3[1] + 2 * (p3[1] - p2[1]) + (p3[1] - 2 * p2[1] + p1[1]),
    )
    Q = [p3, q1, q2, (fmpq(7), fmpq(2))]
    Qbad = [p3, q1, (q2[0], q2[1] + fmpq(1, 3)), (fmpq(7), fmpq(2))]
    sA, sB, sC = (control_spheres(n0, n1, X) for X in (P, Q, Qbad))
    A, B, C = (variable_radius_blend(n0, n1, s) for s in (sA, sB, sC))
    return {"planes": (n0, n1), "A": A, "B": B, "C": C, "spheres": (sA, sB, sC)}


def sphere_curve_of(spheres) -> SphereCurve:
    from symgeom.bezier import BezierCurve

    return SphereCurve.from_bezier(BezierCurve([list(s.vector) for s in spheres]))


def numeric_close(a, b, digits: int = 35) -> bool:
    with mpmath.workdps(digits + 20):
        return abs(a - b) <= mpmath.mpf(10) ** (-digits) * (1 + abs(b))


# --------------------------------------------------------------------------------------------------------
# the envelope in Frenet-jet symbols: an exact symbolic derivation of (3.19)-(3.28) for every curve
# --------------------------------------------------------------------------------------------------------


def _derivation(x, rules):
    """D(x) for a field element, with D of the parameters given by ``rules`` and D(sqrt(d)) = D(d)/(2 sqrt(d))."""
    from symgeom.exact.field import FieldElement, exact

    x = shrink(x)
    if not isinstance(x, FieldElement):
        return exact(0)
    F = x.field
    gens = F.ctx.gens()
    out = exact(0)
    num, den = x.num, x.den
    for i, name in enumerate(F.ctx.names()):
        dn, dd = num.derivative(i), den.derivative(i)
        if dn.is_zero() and dd.is_zero():
            continue
        part = FieldElement._make(F, dn * den - num * dd, den * den)
        if i < F.nrad:
            rv = FieldElement._raw(F, gens[i], F.ctx.constant(1))
            dg = shrink(_derivation(shrink(rv * rv), rules) / (2 * rv))
        else:
            dg = rules.get(name, 0)
        if dg != 0:
            out = shrink(out + part * dg)
    return shrink(out)


@cache
def frenet_jet(tangent_sign: int = -1):
    """F = s + r N with N = tangent_sign (r'/nu) t + q (cos n + sin b), q = sqrt(1 - (r'/nu)^2), in the Frenet frame of
    the spine, with symbols nu, nu' (nu1), nu'', kappa (k), kappa', tau, r, r', r'', cos(theta) (c) and the radicals
    sqrt(nu^2 - r'^2), sin(theta) = sqrt(1 - c^2). Frenet equations t' = nu k n, n' = -nu k t + nu tau b, b' = -nu tau n
    (tau' does not enter the 2-jet). Returns the jet of F in frame coordinates and the printed quantities."""
    from symgeom.exact.field import sqrt_of

    names = ("nu", "nu1", "nu2", "k", "k1", "tau", "r", "r1", "r2", "c")
    P = Field.get(names)
    nu, nu1, nu2, k, k1, tau, r, r1, r2, c = (P.param(n) for n in names)
    qt, K1 = sqrt_of(nu * nu - r1 * r1)
    s, K = sqrt_of(1 - c * c, K1)
    qt, s = K(qt), K(s)
    q = shrink(qt / nu)
    dt = {"nu": nu1, "nu1": nu2, "k": k1, "r": r1, "r1": r2}
    dth = {"c": -s}

    def Dt(x):
        return _derivation(x, dt)

    def Dth(x):
        return _derivation(x, dth)

    def Dvec(v):
        a, b, cc = v
        return [shrink(Dt(a) - nu * k * b), shrink(Dt(b) + nu * k * a - nu * tau * cc), shrink(Dt(cc) + nu * tau * b)]

    rho = shrink(r1 / nu)
    N = [shrink(tangent_sign * rho), shrink(q * c), shrink(q * s)]
    rN = [shrink(r * x) for x in N]
    Ft = [shrink(a + b) for a, b in zip([nu, 0, 0], Dvec(rN))]
    Fth = [Dth(x) for x in rN]
    jet2 = {"N": N, "Ft": Ft, "Fth": Fth, "Ftt": Dvec(Ft), "Ftth": [Dth(x) for x in Ft], "Fthth": [Dth(x) for x in Fth]}
    L1 = shrink(q / k)
    L2 = shrink((r1 * nu1 - r2 * nu) / (q * q * nu**3))
    L2p = shrink((r1 * r1 - r2 * nu) / (q * q * nu**3))
    sym = {
        "nu": nu,
        "kappa": k,
        "tau": tau,
        "r": r,
        "rd": r1,
        "L1": L1,
        "L2": L2,
        "L2p": L2p,
        "X": shrink(r * c),
        "Y": s,
        "c": c,
    }
    return jet2, sym


def symbolic_forms(tangent_sign: int = -1):
    """(E, F, G, e, f, g) of the envelope (normal +N) in the Frenet-jet symbols, exactly."""
    J, _ = frenet_jet(tangent_sign)

    def d(a, b):
        return shrink(sum(x * y for x, y in zip(a, b)))

    N = J["N"]
    return (
        d(J["Ft"], J["Ft"]),
        d(J["Ft"], J["Fth"]),
        d(J["Fth"], J["Fth"]),
        d(J["Ftt"], N),
        d(J["Ftth"], N),
        d(J["Fthth"], N),
    )


def printed_forms_symbolic(printed_lambda2: bool = False) -> tuple:
    """(3.19)-(3.24) as printed, in the Frenet-jet symbols (exact)."""
    _, S = frenet_jet()
    d = dict(S)
    if printed_lambda2:
        d["L2"] = S["L2p"]
    return tuple(shrink(x) for x in _printed_forms(d, printed_lambda2=False))


@cache
def symbolic_shape():
    """(3.26) applied to the exact forms (normal +N), and (3.27) as printed, in the Frenet-jet symbols."""
    E, F, G, e, f, g = symbolic_forms()
    S = [[shrink(x) for x in row] for row in _shape(E, F, G, e, f, g)]
    _, d = frenet_jet()
    P = [[shrink(x) for x in row] for row in _printed_shape(d)]
    return S, P, d
