"""The dense scaled-Bernstein core (symgeom.bezier.basis): homogeneous substitution by divide and conquer, the
integer fast path over Q, and the operators built on them, against control-point formulas and exact evaluation."""

from __future__ import annotations

from fractions import Fraction

from flint import fmpq, fmpz_poly
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bezier.basis import bernstein_context, homogeneous_sum, substitute
from symgeom.exact.field import QQ, Field

rationals = st.fractions(min_value=-50, max_value=50, max_denominator=40).map(
    lambda f: fmpq(f.numerator, f.denominator)
)
params = st.fractions(min_value=0, max_value=1, max_denominator=30).map(lambda f: fmpq(f.numerator, f.denominator))


def _naive_sum(cs, A, B):
    n = len(cs) - 1
    out = fmpz_poly([])
    for i, c in enumerate(cs):
        if c is not None:
            out += c * A ** (n - i) * B**i
    return out


@given(st.lists(st.one_of(st.none(), st.integers(-99, 99)), min_size=1, max_size=23), st.integers(0, 4))
@settings(max_examples=60, deadline=None)
def test_homogeneous_sum_is_the_naive_sum(cs, shift):
    x = fmpz_poly([0, 1])
    A, B = 2 + 3 * x**shift, -1 + x
    coeffs = [fmpz_poly([c]) if c is not None else None for c in cs]
    assert homogeneous_sum(coeffs, A, B, fmpz_poly([])) == _naive_sum(coeffs, A, B)


def _de_casteljau(points, t):
    pts = [Fraction(int(p.p), int(p.q)) for p in points]
    t = Fraction(int(t.p), int(t.q))
    while len(pts) > 1:
        pts = [(1 - t) * a + t * b for a, b in zip(pts, pts[1:])]
    return pts[0]


@given(st.lists(rationals, min_size=1, max_size=14), params)
@settings(max_examples=60, deadline=None)
def test_curve_point_and_derivative_match_control_point_formulas(pts, t):
    C = BezierCurve([[p] for p in pts])
    value = C.point([t])[0]
    assert Fraction(int(value.p), int(value.q)) == _de_casteljau(pts, t)
    n = len(pts) - 1
    D = C.derivative()
    if n:
        assert D.points == [[n * (b - a)] for a, b in zip(pts, pts[1:])]


@given(st.lists(rationals, min_size=2, max_size=12), params, params)
@settings(max_examples=50, deadline=None)
def test_segment_is_the_reparametrized_curve(pts, t0, t1):
    C = BezierCurve([[p] for p in pts])
    S = C.segment(t0, t1)
    for s in (fmpq(0), fmpq(1, 3), fmpq(1)):
        assert S.point([s]) == C.point([t0 + (t1 - t0) * s])


@given(st.lists(rationals, min_size=1, max_size=8), st.lists(rationals, min_size=1, max_size=6), params)
@settings(max_examples=50, deadline=None)
def test_composition_matches_evaluation(outer, inner, s):
    C, c = BezierCurve([[p] for p in outer]), BezierCurve([[p] for p in inner])
    R = C.compose(c)
    assert R.degree == (len(outer) - 1) * (len(inner) - 1)
    assert R.point([s]) == C.point([c.point([s])[0]])


def test_rational_composition_and_the_generic_path_agree():
    # the fast integer path (Q, one target variable) against the generic mpoly path on the same substitution
    C = BezierCurve([[1, 0], [1, 1], [2, 2]], rational=True)
    u = BezierCurve([[1, 0], [2, 1], [1, 1]], rational=True).component(0)
    R = C.compose(u)
    for s in (fmpq(0), fmpq(2, 7), fmpq(1)):
        assert R.point([s]) == C.point([u.point([s])[0]])
    bc = bernstein_context(QQ, 1)
    h = C.coords[1]
    W, U = u.coords
    fast = substitute(h, bc, {0: (W - U, U)}, C.degrees, bc, {})
    # generic: substitute into a two-variable target (a field with a parameter), then set it aside
    F = Field.get(params=("p",))
    bf = bernstein_context(F, 1)
    hf, Wf, Uf = (q.project_to_context(bf.ctx) for q in (h, W, U))
    generic = substitute(hf, bf, {0: (Wf - Uf, Uf)}, C.degrees, bf, {})
    assert not fast.is_zero()
    assert generic == fast.project_to_context(bf.ctx)


@given(st.lists(st.lists(rationals, min_size=3, max_size=3), min_size=3, max_size=3), params, params)
@settings(max_examples=40, deadline=None)
def test_surface_restrict_subdivide_and_evaluate(net, u, v):
    S = BezierSurface([[[p] for p in row] for row in net])
    value = S.point([u, v])[0]
    row_vals = [_de_casteljau(row, v) for row in net]
    t = Fraction(int(u.p), int(u.q))
    pts = row_vals
    while len(pts) > 1:
        pts = [(1 - t) * a + t * b for a, b in zip(pts, pts[1:])]
    assert Fraction(int(value.p), int(value.q)) == pts[0]
    iso = S.isocurve("u", u)
    assert iso.point([v]) == S.point([u, v])
    left, right = S.subdivide("v", v)
    assert left.point([u, fmpq(1)]) == S.point([u, v]) == right.point([u, fmpq(0)])


@given(st.lists(rationals, min_size=1, max_size=30))
@settings(max_examples=60, deadline=None)
def test_power_basis_over_q_is_the_binomial_sum(points):
    # the FLINT Taylor shift of bernstein_to_power against c_k = binom(n, k) sum_i (-1)^(k-i) binom(k, i) P_i
    from math import comb

    from symgeom.exact.bernstein import bernstein_to_power

    n = len(points) - 1
    P = [Fraction(int(p.p), int(p.q)) for p in points]
    expected = [comb(n, k) * sum((-1) ** (k - i) * comb(k, i) * P[i] for i in range(k + 1)) for k in range(n + 1)]
    assert [Fraction(int(c.p), int(c.q)) for c in bernstein_to_power(points)] == expected
