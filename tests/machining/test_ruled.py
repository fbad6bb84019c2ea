"""Piecewise ruled approximation (Elber 1992, sec. 5.3, Alg. 5.2, (5.5), Lemma 5.1): exact checks."""

import random

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom import io
from symgeom.bezier import BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.bspline.knots import KnotVector
from symgeom.errors import ExactnessError, InputError
from symgeom.machining.ruled import (
    best_ruled,
    c1_breaks,
    deviation_bound_sq,
    greville_speeds,
    is_developable,
    kappa_v_profile,
    make_piece,
    projection_speeds,
    ruled_approximation,
    ruled_surface,
    sigma_pieces,
    split_location,
    split_v,
    sqrt_upper,
    working_surface,
)

small = st.fractions(min_value=-5, max_value=5, max_denominator=8).map(lambda f: fmpq(f.numerator, f.denominator))


def _dist2(p, q):
    return sum((a - b) ** 2 for a, b in zip(p, q))


def _panel():
    return io.load("examples/layout-surface.json")


def _cone():
    return io.load("examples/layout-cone.json")


@st.composite
def bspline_surfaces(draw, rational=False):
    ku, kv = draw(st.integers(1, 3)), draw(st.integers(1, 3))
    iu = sorted(set(draw(st.lists(st.sampled_from([fmpq(1, 3), fmpq(1, 2), fmpq(3, 4)]), max_size=2))))
    iv = sorted(set(draw(st.lists(st.sampled_from([fmpq(1, 4), fmpq(1, 2), fmpq(2, 3)]), max_size=2))))
    KU, KV = KnotVector.clamped(ku, [0, *iu, 1]), KnotVector.clamped(kv, [0, *iv, 1])
    pts = []
    for _i in range(KU.num_points):
        row = []
        for _j in range(KV.num_points):
            p = [draw(small) for _ in range(3)]
            if rational:
                w = draw(st.sampled_from([fmpq(1), fmpq(1, 2), fmpq(2), fmpq(3, 2)]))
                p = [w, *(w * x for x in p)]
            row.append(p)
        pts.append(row)
    return BSplineSurface((ku, kv), (KU, KV), pts, rational=rational)


def test_sqrt_upper_is_tight_and_above():
    for q in (fmpq(0), fmpq(2), fmpq(9, 4), fmpq(1, 3), fmpq(10**30 + 7, 3)):
        s = sqrt_upper(q, 30)
        assert s * s >= q
        step = fmpq(1, int(q.q) * 2**30)
        assert s == 0 or (s - step) ** 2 < q
    assert sqrt_upper(fmpq(9, 4)) == fmpq(3, 2)
    with pytest.raises(InputError):
        sqrt_upper(-1)


@settings(max_examples=15, deadline=None)
@given(bspline_surfaces())
def test_greville_reproduces_the_ruled_surface_exactly(S):
    """C5.6: Q_ij = (1 - xi^_j) A_i + xi^_j B_i is R = C1 (1 - v) + C2 v in S's basis."""
    R_hat = ruled_surface(S, greville_speeds(S))
    a, b = S.knots_v.domain
    rows = [[row[0], row[-1]] for row in S.points]
    R = BSplineSurface((S.degree[0], 1), (S.knots_u, KnotVector([a, a, b, b], 1)), rows)
    assert R_hat.equals(R)


@settings(max_examples=15, deadline=None)
@given(bspline_surfaces(), st.data())
def test_bound_5_5_holds_at_exact_points(S, data):
    R, b2, _label = best_ruled(S, "best")
    (u0, u1), (v0, v1) = S.domain
    for _ in range(4):
        u = u0 + (u1 - u0) * data.draw(
            st.fractions(0, 1, max_denominator=20).map(lambda f: fmpq(f.numerator, f.denominator))
        )
        v = v0 + (v1 - v0) * data.draw(
            st.fractions(0, 1, max_denominator=20).map(lambda f: fmpq(f.numerator, f.denominator))
        )
        assert _dist2(S(u, v), R(u, v)) <= b2
    # the rails are exact: on v = v0 and v = v1 the ruled surface is the surface
    assert all(S(u0 + (u1 - u0) * fmpq(k, 5), v0) == R(u0 + (u1 - u0) * fmpq(k, 5), v0) for k in range(6))
    assert all(S(u0 + (u1 - u0) * fmpq(k, 5), v1) == R(u0 + (u1 - u0) * fmpq(k, 5), v1) for k in range(6))


@settings(max_examples=10, deadline=None)
@given(bspline_surfaces(rational=True), st.data())
def test_rational_bound_holds_at_exact_points(S, data):
    R, b2, _label = best_ruled(S, "best")
    for _ in range(3):
        u = data.draw(st.fractions(0, 1, max_denominator=16).map(lambda f: fmpq(f.numerator, f.denominator)))
        v = data.draw(st.fractions(0, 1, max_denominator=16).map(lambda f: fmpq(f.numerator, f.denominator)))
        assert _dist2(S(u, v), R(u, v)) <= b2


def test_bound_is_zero_for_a_ruled_surface_and_positive_otherwise():
    S = BSplineSurface(
        (2, 1),
        ([0, 0, 0, 1, 1, 1], [0, 0, 1, 1]),
        [[[0, 0, 0], [0, 1, 1]], [[1, 0, 2], [1, 1, 0]], [[2, 0, 0], [2, 1, 1]]],
    )
    assert best_ruled(S)[1] == 0
    assert deviation_bound_sq(_cone_ws(), ruled_surface(_cone_ws(), greville_speeds(_cone_ws()))) == 0
    P = working_surface(_panel())
    assert best_ruled(P, "greville")[1] > 0


def _cone_ws():
    return working_surface(_cone())


def test_projection_speed_matching_beats_uniform_speed_on_a_nonuniform_column():
    # v speed grows along the column: the projected spacing follows it, the Greville spacing does not
    S = BSplineSurface(
        (1, 2),
        ([0, 0, 1, 1], [0, 0, 0, 1, 1, 1]),
        [[[0, 0, 0], [0, fmpq(1, 5), 0], [0, 2, 0]], [[1, 0, 0], [1, fmpq(1, 5), 0], [1, 2, 0]]],
    )
    s = projection_speeds(S, 0)
    assert s == [0, fmpq(1, 10), 1]
    assert deviation_bound_sq(S, ruled_surface(S, s)) == 0 < deviation_bound_sq(S, ruled_surface(S, greville_speeds(S)))
    assert best_ruled(S, "best")[2].startswith("projection")
    # a column that turns back gives no speeds
    T = BSplineSurface(
        (1, 2),
        ([0, 0, 1, 1], [0, 0, 0, 1, 1, 1]),
        [[[0, 0, 0], [0, 3, 0], [0, 2, 0]], [[1, 0, 0], [1, 3, 0], [1, 2, 0]]],
    )
    assert projection_speeds(T, 0) is None
    assert best_ruled(T, "projection")[2].startswith("greville")


def test_split_v_is_exact():
    S = working_surface(_panel())
    L, R = split_v(S, fmpq(3, 8))
    assert L.knots_v.domain == (0, fmpq(3, 8)) and R.knots_v.domain == (fmpq(3, 8), 1)
    for u in (0, fmpq(1, 3), fmpq(1, 2), 1):
        for v in (0, fmpq(1, 5), fmpq(3, 8)):
            assert L(u, v) == S(u, v)
        for v in (fmpq(3, 8), fmpq(1, 2), fmpq(7, 9), 1):
            assert R(u, v) == S(u, v)
    # at an existing knot of multiplicity degree + 1 too
    L2, _R2 = split_v(L.insert_knot(1, fmpq(1, 5), 4), fmpq(1, 5))
    assert L2(fmpq(1, 2), fmpq(1, 7)) == S(fmpq(1, 2), fmpq(1, 7))
    with pytest.raises(InputError):
        split_v(S, 1)


def test_c1_breaks_finds_kinks_only():
    base = BSplineSurface(
        (1, 2),
        ([0, 0, 1, 1], [0, 0, 0, 1, 1, 1]),
        [[[0, 0, 0], [0, 1, 1], [0, 2, 0]], [[1, 0, 0], [1, 1, 1], [1, 2, 0]]],
    )
    smooth = base.insert_knot(1, fmpq(1, 3), 2)  # multiplicity = degree, still C^1
    assert c1_breaks(smooth) == []
    kinked = BSplineSurface(
        (1, 2),
        ([0, 0, 1, 1], [0, 0, 0, fmpq(1, 2), fmpq(1, 2), 1, 1, 1]),
        [
            [[0, 0, 0], [0, 1, 1], [0, 2, 0], [0, 3, 3], [0, 4, 0]],
            [[1, 0, 0], [1, 1, 1], [1, 2, 0], [1, 3, 3], [1, 4, 0]],
        ],
    )
    assert c1_breaks(kinked) == [fmpq(1, 2)]
    A = ruled_approximation(kinked, "1/100")
    assert (fmpq(1, 2), "C1 discontinuity in v") in A.splits


def test_lemma_5_1_identity_matches_the_normal_twist_at_points():
    """sigma^(u) = <R_u x R_v, R_uv> for R = C1 (1 - v) + C2 v, for every v (independent of v)."""
    rnd = random.Random(5)
    C1 = BSplineCurve(3, [0, 0, 0, 0, 1, 1, 1, 1], [[rnd.randint(-4, 4) for _ in range(3)] for _ in range(4)])
    C2 = BSplineCurve(3, [0, 0, 0, 0, 1, 1, 1, 1], [[rnd.randint(-4, 4) for _ in range(3)] for _ in range(4)])
    (sig,) = sigma_pieces(C1, C2)
    assert sig.degree() == 3 * 3 - 3  # C5.4: true degree 3p - 3
    R = BSplineSurface((3, 1), ([0, 0, 0, 0, 1, 1, 1, 1], [0, 0, 1, 1]), [[p, q] for p, q in zip(C1.points, C2.points)])
    Ru, Rv = R.derivative("u"), R.derivative("v")
    Ruv = Ru.derivative("v")
    for u in (fmpq(0), fmpq(1, 3), fmpq(5, 7)):
        for v in (fmpq(0), fmpq(1, 2), fmpq(9, 10)):
            a, b, c = Ru(u, v), Rv(u, v), Ruv(u, v)
            n = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
            assert sum(x * y for x, y in zip(n, c)) == sig(u)


def test_lemma_5_1_on_cone_cylinder_and_twisted_surfaces():
    K = [0, 0, 0, 1, 1, 1]
    C1 = BSplineCurve(2, K, [[1, 0, 0], [1, 1, 0], [0, 1, 0]])
    cone = BSplineCurve(2, K, [[3, 0, 2], [3, 3, 2], [0, 3, 2]])  # 3 C1 + (0, 0, 2): apex (0, 0, -1)
    cylinder = BSplineCurve(2, K, [[1, 0, 5], [1, 1, 5], [0, 1, 5]])
    twisted = BSplineCurve(2, K, [[2, 0, 1], [1, 1, 1], [0, 2, 1]])
    assert is_developable(C1, cone) and is_developable(C1, cylinder)
    assert not is_developable(C1, twisted)
    # the rational cone of the example: the projective form det(H1, H2, H1', H2') vanishes
    P = make_piece(_cone_ws())
    assert P.developable and P.bound_sq == 0 and P.sigma_degree == -1
    assert not make_piece(working_surface(_panel())).developable


def test_kappa_profile_and_split_location():
    # a sheet bent sharply at v = 3/4 only (a cubic B-spline bump in v)
    S = BSplineSurface(
        (1, 3),
        ([0, 0, 1, 1], [0, 0, 0, 0, fmpq(1, 2), fmpq(3, 4), 1, 1, 1, 1]),
        [[[x, 0, 0], [x, 1, 0], [x, 2, 0], [x, 3, 0], [x, 3, 2], [x, 3, 4]] for x in (0, 5)],
    )
    vs, prof = kappa_v_profile(S)
    assert len(vs) == len(prof) == 31 and max(prof) > 0
    v, why = split_location(S)
    assert why == "maximum of kappa_n^v" and fmpq(1, 2) < v < 1
    assert split_location(S, "midpoint") == (fmpq(1, 2), "midpoint")
    flat = BSplineSurface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])
    assert split_location(flat)[0] == fmpq(1, 2)


def test_alg_5_2_on_the_example_panel():
    tol = fmpq(1, 2)
    for direction in ("u", "v"):
        A = ruled_approximation(_panel(), tol, direction=direction)
        assert A.tolerance_met and len(A.pieces) > 1
        assert all(p.bound_sq <= tol**2 for p in A.pieces)
        # contiguous pieces that share their rails exactly
        assert A.pieces[0].start == 0 and A.pieces[-1].end == 1
        for p, q in zip(A.pieces, A.pieces[1:]):
            assert p.end == q.start and p.rail2.points == q.rail1.points
        # every piece is ruled: Q_ij on the segment between the row ends with the same s_j for every i
        for p in A.pieces:
            rows = p.ruled.points
            for j in range(len(rows[0])):
                s = None
                for row in rows:
                    d = [b - a for a, b in zip(row[0], row[-1])]
                    k = max(range(3), key=lambda c: abs(d[c]))
                    t = (row[j][k] - row[0][k]) / d[k]
                    assert row[j] == [a + t * x for a, x in zip(row[0], d)]
                    assert s is None or s == t
                    s = t


def test_alg_5_2_direction_v_is_the_transpose():
    A = ruled_approximation(_panel(), "1/2", direction="v")
    B = ruled_approximation(_panel().transpose(), "1/2", direction="u")
    assert [(p.start, p.end, p.bound_sq) for p in A.pieces] == [(p.start, p.end, p.bound_sq) for p in B.pieces]


def test_alg_5_2_stops_at_max_pieces():
    A = ruled_approximation(_cone(), "1/100", direction="v", max_pieces=5)
    assert len(A.pieces) == 5 and not A.tolerance_met
    one = ruled_approximation(_panel(), "1/1000", max_pieces=1)
    assert len(one.pieces) == 1 and not one.tolerance_met


def test_greedy_curvature_split_needs_no_more_pieces_than_halving_on_the_panel():
    g = ruled_approximation(_panel(), "1/2", direction="v", split="curvature")
    m = ruled_approximation(_panel(), "1/2", direction="v", split="midpoint")
    assert len(g.pieces) <= len(m.pieces)  # 12 and 16 when this was written


@pytest.mark.parametrize(
    "make, msg",
    [
        (lambda: BezierSurface([[[0, 0], [0, 1]], [[1, 0], [1, 1]]]), "3-space"),
        (lambda: BezierSurface([[[0, 0, 0]], [[1, 0, 0]]]), "degree >= 1"),
        (
            lambda: BezierSurface([[[1, 0, 0, 0], [-1, 0, 1, 0]], [[1, 1, 0, 0], [1, 1, 1, 0]]], rational=True),
            "positive",
        ),
        (
            lambda: io.loads(
                '{"type": "bezier-surface", "degree": [1, 1], "points": '
                '[[["0","0","0"],["0","1","sqrt(2)"]], [["1","0","0"],["1","1","0"]]]}'
            ),
            "rational control points",
        ),
    ],
)
def test_refused_surfaces(make, msg):
    with pytest.raises(InputError, match=msg):
        ruled_approximation(make(), "1/10")


def test_refused_options():
    S = _panel()
    for tol in ("0", "-1"):
        with pytest.raises(InputError, match="--tolerance"):
            ruled_approximation(S, tol)
    with pytest.raises(ExactnessError):
        ruled_approximation(S, 0.5)
    with pytest.raises(InputError, match="--direction"):
        ruled_approximation(S, "1/2", direction="w")
    with pytest.raises(InputError, match="--split"):
        ruled_approximation(S, "1/2", split="random")
    with pytest.raises(InputError, match="--speed"):
        ruled_approximation(S, "1/2", speed="fast")
    with pytest.raises(InputError, match="--max-pieces"):
        ruled_approximation(S, "1/2", max_pieces=0)


def test_bound_decreases_quadratically_under_halving():
    """Alg. 5.2 converges: halving a piece divides its bound (5.5) by about 4 (the thesis's Lipschitz argument
    promises a factor 2)."""
    S = working_surface(_panel())
    b = best_ruled(S, "greville")[1]
    L, _R = split_v(S, fmpq(1, 2))
    LL, _ = split_v(L, fmpq(1, 4))
    b1, b2 = best_ruled(L, "greville")[1], best_ruled(LL, "greville")[1]
    assert b1 < b / 2 and b2 < b1 / 2  # squared bounds: a factor 16 for smooth pieces, 2 asked for here
