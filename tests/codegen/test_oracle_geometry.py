"""The oracle's differential quantities against an independent computation: sympy rational functions of the
NURBS built from the Cox-de Boor recursion on the chosen knot interval (not symgeom's Bezier extraction),
differentiated symbolically, with the textbook formulas of kappa, torsion, the Frenet frame, the fundamental
forms, K, H, k1, k2 and the principal directions. Knots from the left and right and parameters between them."""

import random
from fractions import Fraction

import pytest
import sympy as sp
from flint import fmpq

from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.codegen.oracle import oracle

t, u, v = sp.symbols("t u v")


def _basis(knots, p, span, x):
    """The B-spline basis functions of degree p on the knot interval [knots[span], knots[span + 1]) (Cox-de Boor
    with the indicator of that interval), as sympy polynomials in x."""
    kn = [sp.Rational(str(k)) for k in knots]
    N = [sp.Integer(1 if j == span else 0) for j in range(len(kn) - 1)]
    for d in range(1, p + 1):
        nxt = []
        for j in range(len(kn) - d - 1):
            a = 0 if kn[j + d] == kn[j] else (x - kn[j]) / (kn[j + d] - kn[j]) * N[j]
            b = 0 if kn[j + d + 1] == kn[j + 1] else (kn[j + d + 1] - x) / (kn[j + d + 1] - kn[j + 1]) * N[j + 1]
            nxt.append(sp.expand(a + b))
        N = nxt
    return N


def _span(knots, p, x, side):
    kn = [Fraction(str(k)) for k in knots]
    lo, hi = p, len(kn) - p - 2
    for i in range(lo, hi + 1):
        a, b = kn[i], kn[i + 1]
        if a < b and (
            a < x < b or (x == a and (side == "right" or i == lo)) or (x == b and (side == "left" or i == hi))
        ):
            if x == a and side == "left" and i != lo:
                continue
            return i
    raise AssertionError("no span")


def _decimal_ok(dec, exact, digits):
    """``dec`` is ``exact`` correctly rounded to ``digits`` significant digits."""
    if exact == 0:
        return dec == "0"
    want = sp.N(exact, digits + 30)
    got = sp.Float(dec, digits + 30)
    e = sp.floor(sp.log(abs(want), 10))
    return abs(got - want) <= sp.Rational(1, 2) * sp.Integer(10) ** (e - digits + 1) * (1 + sp.Rational(1, 10**6))


def _check(value, exact, digits):
    assert value is not None
    text = value["exact"] if "exact" in value else value["algebraic"]
    got = sp.Rational(text) if "exact" in value else sp.sympify(text)
    assert abs(sp.N(got - exact, 80)) <= sp.Rational(1, 10**70) * (1 + abs(sp.N(exact, 20)))  # 70 digits agree
    assert _decimal_ok(value["decimal"], exact, digits), (value, sp.N(exact, digits + 3))
    assert float(value["scale"]) >= abs(float(exact)) * (1 - 1e-2)


def _rand(rng, lo=-4, hi=4):
    return fmpq(rng.randint(lo * 8, hi * 8), 8)


def _nurbs_curve(seed):
    rng = random.Random(seed)
    knots = [0, 0, 0, 0, fmpq(1, 3), fmpq(1, 3), fmpq(1, 2), 1, 1, 1, 1]  # a double knot and a simple one
    pts = []
    for _ in range(len(knots) - 4):
        w = fmpq(rng.randint(2, 12), 4)
        pts.append([w, *[w * _rand(rng) for _ in range(3)]])
    return BSplineCurve(3, knots, pts, rational=True), knots


@pytest.mark.parametrize("seed", [0, 1])
def test_nurbs_curve_with_repeated_knots(seed):
    C, knots = _nurbs_curve(seed)
    digits = 15
    params = [fmpq(1, 3), fmpq(1, 2), fmpq(1, 5), fmpq(7, 10), fmpq(0), fmpq(1)]
    for side in ("left", "right"):
        d = oracle(
            C,
            at=[(x,) for x in params],
            side=side,
            digits=digits,
            quantities=["point", "d1", "d2", "d3", "curvature", "torsion", "frenet"],
        )
        for s, x in zip(d["samples"], params):
            X = Fraction(str(x))
            span = _span(knots, 3, X, side)
            on_knot = x in (fmpq(1, 3), fmpq(1, 2))
            assert s["side"] == [side if on_knot else "-"]
            N = _basis(knots, 3, span, t)
            H = [sum(N[j] * sp.Rational(str(C.points[j][c])) for j in range(len(N))) for c in range(4)]
            P = sp.Matrix([H[c] / H[0] for c in (1, 2, 3)])
            D = [P, P.diff(t), P.diff(t, 2), P.diff(t, 3)]
            at = {t: sp.Rational(str(x))}
            V = [sp.simplify(M.subs(at)) for M in D]
            vals = s["values"]
            for c, name in enumerate("xyz"):
                for order, prefix in enumerate(["", "dt_", "dtt_", "dttt_"]):
                    _check(vals[f"{prefix}{name}"], V[order][c], digits)
            c1, c2, c3 = V[1], V[2], V[3]
            cr = c1.cross(c2)
            _check(vals["kappa"], sp.sqrt(cr.dot(cr)) / sp.sqrt(c1.dot(c1)) ** 3, digits)
            _check(vals["kappa2"], cr.dot(cr) / c1.dot(c1) ** 3, digits)
            _check(vals["torsion"], sp.Matrix.hstack(c1, c2, c3).det() / cr.dot(cr), digits)
            T = c1 / sp.sqrt(c1.dot(c1))
            B = cr / sp.sqrt(cr.dot(cr))
            Nn = B.cross(T)
            for c, name in enumerate("xyz"):
                _check(vals[f"tangent_{name}"], T[c], digits)
                _check(vals[f"binormal_{name}"], B[c], digits)
                _check(vals[f"principal_normal_{name}"], Nn[c], digits)


def test_left_and_right_differ_at_the_double_knot():
    C, _ = _nurbs_curve(0)
    d = oracle(C, at=[("1/3",)], side="both", quantities=["d2"])
    left, right = d["samples"]
    assert left["side"] == ["left"] and right["side"] == ["right"]
    assert left["values"]["dtt_x"] != right["values"]["dtt_x"]


def _taylor(H, x, y, order):
    """The Cartesian partial derivatives up to ``order`` of (H1, H2, H3) / H0 at (x, y), by dividing the truncated
    Taylor series of the homogeneous polynomials (a different route from the Leibniz rule of the oracle)."""
    a, b = sp.symbols("a b")
    series = [sp.Poly(sp.expand(h.subs({u: x + a, v: y + b})), a, b) for h in H]

    def trunc(p):
        return sp.Poly(sum(c * a**i * b**j for (i, j), c in p.terms() if i + j <= order) or 0, a, b)

    w0 = series[0].coeff_monomial(1)
    rest = trunc(sp.Poly(series[0].as_expr() - w0, a, b)) * sp.Rational(-1) / w0
    inv, power = sp.Poly(1 / w0, a, b), sp.Poly(1, a, b)
    for _ in range(order):
        power = trunc(power * rest)
        inv = inv + power * (1 / w0)
    quotients = [trunc(h * inv) for h in series[1:]]
    return {
        (i, j): sp.Matrix([q.coeff_monomial(a**i * b**j) * sp.factorial(i) * sp.factorial(j) for q in quotients])
        for i in range(order + 1)
        for j in range(order + 1 - i)
    }


def _surface(seed):
    rng = random.Random(seed)
    ku = [0, 0, 0, fmpq(1, 2), fmpq(1, 2), 1, 1, 1]
    kv = [0, 0, 0, fmpq(2, 5), 1, 1, 1]
    net = []
    for i in range(len(ku) - 3):
        row = []
        for j in range(len(kv) - 3):
            w = fmpq(rng.randint(2, 12), 4)
            p = [fmpq(i, 2) + _rand(rng, -1, 1) / 4, fmpq(j, 2) + _rand(rng, -1, 1) / 4, _rand(rng, -2, 2)]
            row.append([w, *[w * c for c in p]])
        net.append(row)
    return BSplineSurface((2, 2), (ku, kv), net, rational=True), ku, kv


@pytest.mark.parametrize("seed", [3])
def test_rational_surface_curvatures(seed):
    S, ku, kv = _surface(seed)
    digits = 12
    params = [(fmpq(1, 2), fmpq(2, 5)), (fmpq(1, 4), fmpq(3, 4)), (fmpq(1, 2), fmpq(1, 7))]
    for side in ("left", "right"):
        d = oracle(
            S,
            at=params,
            side=side,
            digits=digits,
            quantities=["K", "H", "k1", "k2", "fundamental_forms", "unit_normal", "principal_directions", "d3"],
        )
        for s, (x, y) in zip(d["samples"], params):
            X, Y = Fraction(str(x)), Fraction(str(y))
            Nu = _basis(ku, 2, _span(ku, 2, X, side), u)
            Nv = _basis(kv, 2, _span(kv, 2, Y, side), v)
            H = [
                sum(Nu[i] * Nv[j] * sp.Rational(str(S.points[i][j][c])) for i in range(len(Nu)) for j in range(len(Nv)))
                for c in range(4)
            ]
            D = _taylor(H, sp.Rational(str(x)), sp.Rational(str(y)), 3)  # {(i, j): d^(i+j) S / du^i dv^j}
            Su, Sv, Suu, Suv, Svv = D[1, 0], D[0, 1], D[2, 0], D[1, 1], D[0, 2]
            n = Su.cross(Sv)
            nu = n / sp.sqrt(n.dot(n))
            E, F, G = Su.dot(Su), Su.dot(Sv), Sv.dot(Sv)
            L, M, N = Suu.dot(nu), Suv.dot(nu), Svv.dot(nu)
            K = (L * N - M**2) / (E * G - F**2)
            Hm = (L * G - 2 * M * F + N * E) / (2 * (E * G - F**2))
            vals = s["values"]
            for name, want in dict(E=E, F=F, G=G, L=L, M=M, N=N, K=K, H=Hm).items():
                _check(vals[name], want, digits)
            disc = sp.sqrt(Hm**2 - K)
            _check(vals["k1"], Hm + disc, digits)
            _check(vals["k2"], Hm - disc, digits)
            for c, name in enumerate("xyz"):
                _check(vals[f"unit_normal_{name}"], nu[c], digits)
                _check(vals[f"duuv_{name}"], D[2, 1][c], digits)
            # principal directions: unit, tangent, eigenvectors of the shape operator, sign by e . S_u > 0
            for i, k in ((1, Hm + disc), (2, Hm - disc)):
                e = sp.Matrix([float(vals[f"e{i}_{c}"]["decimal"]) for c in "xyz"])
                assert abs(e.dot(e) - 1) < 1e-10 and abs(e.dot(nu.evalf())) < 1e-10
                a = sp.Matrix([[E, F], [F, G]]).evalf()
                b = sp.Matrix([[L, M], [M, N]]).evalf()
                coords = sp.Matrix.hstack(Su, Sv).evalf().solve_least_squares(e)
                assert (b * coords - k.evalf() * a * coords).norm() < 1e-9
                assert e.dot(Su.evalf()) > 0
                _check(
                    vals[f"e{i}_x"], sp.sympify(vals[f"e{i}_x"].get("algebraic", vals[f"e{i}_x"].get("exact"))), digits
                )
