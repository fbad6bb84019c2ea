"""Float evaluation of Bezier curves and surfaces (symgeom.bezier.floateval): agreement with the exact point(),
grids against point sets, broadcasting, empty inputs and points at infinity."""

import random

import numpy as np
import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bezier import floateval as fe
from symgeom.bezier.surface import grid_values
from symgeom.bspline.surface import BSplineSurface
from symgeom.errors import InputError

TOL = 1e-12


def dyadic(rng: random.Random) -> fmpq:
    """A random parameter in [0, 1] that is exactly a double."""
    return fmpq(rng.randint(0, 2**20), 2**20)


def coords(rng: random.Random, dim: int) -> list:
    return [fmpq(rng.randint(-100, 100), rng.randint(1, 50)) for _ in range(dim)]


def weight_point(rng: random.Random, dim: int) -> list:
    w = fmpq(rng.randint(50, 200), 100)
    return [w, *(w * c for c in coords(rng, dim))]


def random_curve(rng, n: int, rational: bool, dim: int = 2) -> BezierCurve:
    pts = [weight_point(rng, dim) if rational else coords(rng, dim) for _ in range(n + 1)]
    return BezierCurve(pts, rational=rational)


def random_surface(rng, m: int, n: int, rational: bool, dim: int = 3) -> BezierSurface:
    net = [[weight_point(rng, dim) if rational else coords(rng, dim) for _ in range(n + 1)] for _ in range(m + 1)]
    return BezierSurface(net, rational=rational)


def scale_of(obj) -> float:
    """Max |Cartesian control coordinate|: bounds the values (positive weights: convex hull)."""
    P = obj.float_control_net()
    if obj.rational:
        P = P[..., 1:] / P[..., :1]
    return float(np.max(np.abs(P))) or 1.0


def assert_close_to_exact(obj, values: np.ndarray, params: list[tuple]) -> None:
    scale = scale_of(obj)
    for row, p in zip(values.reshape(len(params), -1), params):
        exact = obj.point(list(p))
        err = max(abs(float(row[c]) - float(e)) for c, e in enumerate(exact))
        assert err <= TOL * scale, (p, err, scale)


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("n", [0, 1, 3, 7, 15, 30])
def test_curve_points_match_exact(n, rational):
    rng = random.Random(100 * n + rational)
    C = random_curve(rng, n, rational)
    ts = [dyadic(rng) for _ in range(12)] + [fmpq(0), fmpq(1)]
    t = np.array([float(x) for x in ts])
    out = fe.evaluate_points(C.float_control_net(), C.rational, [t])
    assert out.shape == (len(ts), 2)
    assert_close_to_exact(C, out, [(x,) for x in ts])
    assert np.array_equal(C.evaluate(t), out)


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize(("m", "n"), [(0, 0), (1, 2), (3, 3), (8, 5), (30, 30)])
def test_surface_points_and_grid_match_exact(m, n, rational):
    rng = random.Random(1000 * m + 10 * n + rational)
    S = random_surface(rng, m, n, rational)
    us = [dyadic(rng) for _ in range(5)] + [fmpq(0), fmpq(1)]
    vs = [dyadic(rng) for _ in range(4)] + [fmpq(1)]
    u = np.array([float(x) for x in us])
    v = np.array([float(x) for x in vs])
    P = S.float_control_net()
    G = fe.evaluate_grid(P, S.rational, [u, v])
    assert G.shape == (len(us), len(vs), 3)
    assert_close_to_exact(S, G, [(a, b) for a in us for b in vs])
    # a point set: the grid's points in another order
    ii = np.array([i for i in range(len(us)) for _ in vs])[::-1]
    jj = np.array([j for _ in us for j in range(len(vs))])[::-1]
    pts = fe.evaluate_points(P, S.rational, [u[ii], v[jj]])
    assert np.allclose(pts, G[ii, jj], rtol=0, atol=TOL * scale_of(S))
    assert np.array_equal(S.evaluate_grid(u, v), G)


@pytest.mark.parametrize("indexing", ["ij", "xy"])
def test_meshgrid_input_is_evaluated_as_a_grid(indexing):
    rng = random.Random(5)
    S = random_surface(rng, 4, 2, True)
    u = np.linspace(0, 1, 7)
    v = np.array([0.0, 0.3, 0.9])
    U, V = np.meshgrid(u, v, indexing=indexing)
    grid = S.evaluate(U, V)
    pointwise = fe.evaluate_points(S.float_control_net(), True, [U.ravel(), V.ravel()])
    assert grid.shape == (U.size, 3)
    assert np.allclose(grid, pointwise, rtol=0, atol=1e-13 * scale_of(S))
    assert not np.array_equal(fe.grid_axes([U, V])[0][0], fe.grid_axes([V, U])[0][0])  # the axes are told apart


def test_scalar_surface_shapes():
    S = BezierSurface([[[0], [1]], [[2], [3]]])  # 2 u + v
    u = np.array([0.0, 0.5, 1.0])
    v = np.array([0.25, 0.75])
    assert S.evaluate(u, u).shape == (3,)
    assert S.evaluate_grid(u, v).shape == (3, 2, 1)
    U, V = np.meshgrid(u, v, indexing="ij")
    assert np.allclose(S.evaluate(U, V), 2 * U.ravel() + V.ravel())
    assert np.allclose(S.evaluate_grid(3, 2)[..., 0], [[0, 1], [1, 2], [2, 3]])


def test_broadcasting_rules():
    rng = random.Random(7)
    S = random_surface(rng, 2, 3, False)
    P = S.float_control_net()
    u = np.linspace(0, 1, 6)
    one = fe.evaluate_points(P, False, [u, np.array([0.5])])
    each = fe.evaluate_points(P, False, [u, np.full(6, 0.5)])
    assert one.shape == (6, 3) and np.array_equal(one, each)
    scalar = fe.evaluate_points(P, False, [0.25, np.array([[0.5, 0.75]])])  # raveled: lengths 1 and 2
    assert scalar.shape == (2, 3)
    with pytest.raises(InputError, match="do not broadcast"):
        fe.evaluate_points(P, False, [u, np.zeros(4)])
    with pytest.raises(InputError, match="expected 2 parameter array"):
        fe.evaluate_points(P, False, [u])
    with pytest.raises(InputError, match="expected 2 parameter array"):
        fe.evaluate_grid(P, False, [u, u, u])


def test_empty_arrays():
    rng = random.Random(8)
    S = random_surface(rng, 3, 2, True)
    P = S.float_control_net()
    empty = np.array([])
    assert fe.evaluate_points(P, True, [empty, empty]).shape == (0, 3)
    assert fe.evaluate_points(P, True, [empty, np.array([0.5])]).shape == (0, 3)
    assert fe.evaluate_grid(P, True, [empty, np.array([0.5, 0.6])]).shape == (0, 2, 3)
    assert S.evaluate_grid(0, 4).shape == (0, 4, 3)
    C = random_curve(rng, 4, False, 1)
    assert C.evaluate(empty).shape == (0,)


def test_points_at_infinity_give_inf_or_nan():
    C = BezierCurve([[1, 0], [0, 1]], rational=True)  # x = t / (1 - t)
    out = C.evaluate(np.array([0.0, 0.5, 1.0]))
    assert out[0] == 0 and out[1] == pytest.approx(1.0) and np.isinf(out[2])
    S = BezierSurface([[[1, 0], [1, 0]], [[0, 0], [0, 0]]], rational=True)  # weight 1 - u, numerator 0
    G = S.evaluate_grid(np.array([0.0, 1.0]), np.array([0.5]))
    assert G[0, 0, 0] == 0 and np.isnan(G[1, 0, 0])


def test_recurrence_path_agrees_with_direct_products(monkeypatch):
    t = np.concatenate([np.linspace(0, 1, 21), [1e-300, 1 - 1e-16]])
    direct = fe.bernstein_rows(40, t)
    monkeypatch.setattr(fe, "DIRECT_MAX_DEGREE", 10)
    recur = fe.bernstein_rows(40, t)
    assert np.allclose(direct, recur, rtol=1e-13, atol=1e-300)
    assert np.allclose(recur.sum(axis=0), 1.0, rtol=0, atol=1e-14)


def test_basis_is_nonnegative_partition_of_unity_at_high_degree():
    t = np.linspace(0, 1, 101)
    B = fe.bernstein_rows(300, t)
    assert B.shape == (301, 101) and (B >= 0).all()
    assert np.allclose(B.sum(axis=0), 1.0, rtol=0, atol=1e-13)
    assert np.array_equal(fe.bernstein_basis(300, t), B.T)


def test_bad_control_arrays_are_refused():
    with pytest.raises(InputError, match="at least 2 axes"):
        fe.evaluate_points(np.zeros(3), False, [np.zeros(1)])
    with pytest.raises(InputError, match="empty axis"):
        fe.evaluate_points(np.zeros((0, 2)), False, [np.zeros(1)])
    with pytest.raises(InputError, match="weight and at least one coordinate"):
        fe.evaluate_grid(np.ones((3, 1)), True, [np.zeros(1)])


def test_grid_values_hostile():
    assert grid_values(3, 0.0, 2.0).tolist() == [0.0, 1.0, 2.0]
    with pytest.raises(InputError, match="grid u: the number of values must be >= 0"):
        grid_values(-1, 0.0, 1.0, "u")
    with pytest.raises(InputError, match="grid v: expected an int or an array of numbers"):
        grid_values({"a": 1}, 0.0, 1.0, "v")
    with pytest.raises(InputError, match="grid v"):
        BezierSurface([[[0], [1]], [[2], [3]]]).evaluate_grid(2, object())


def test_bspline_surface_grid_matches_points_and_exact():
    S = BSplineSurface(
        (2, 1),
        ([0, 0, 0, "1/3", 1, 1, 1], [0, 0, "1/2", 1, 1]),
        [[[i, j, (i * j) % 3 - 1] for j in range(3)] for i in range(4)],
    )
    u = np.array([0.0, 0.2, 1 / 3, 0.5, 1.0])
    v = np.array([0.0, 0.5, 0.75, 1.0])
    G = S.evaluate_grid(u, v)
    assert G.shape == (5, 4, 3)
    U, V = np.meshgrid(u, v, indexing="ij")
    pointwise = S.evaluate(U.ravel(), V.ravel())
    assert np.allclose(G.reshape(-1, 3), pointwise, rtol=0, atol=1e-13)
    assert np.array_equal(S.evaluate(U, V), G.reshape(-1, 3))
    for i in range(5):
        for j in range(4):
            exact = S(fmpq(*float(u[i]).as_integer_ratio()), fmpq(*float(v[j]).as_integer_ratio()))
            assert np.allclose(G[i, j], [float(x) for x in exact], rtol=0, atol=1e-13)
    # unsorted axes and ints (equally spaced over the domain)
    perm = np.array([3, 0, 4, 1, 2])
    assert np.allclose(S.evaluate_grid(u[perm], v), G[perm], rtol=0, atol=1e-13)
    assert np.allclose(S.evaluate_grid(5, 3), S.evaluate_grid(np.linspace(0, 1, 5), np.linspace(0, 1, 3)))


@settings(max_examples=40, deadline=None)
@given(
    m=st.integers(0, 12),
    n=st.integers(0, 12),
    rational=st.booleans(),
    seed=st.integers(0, 2**32 - 1),
    nu=st.integers(1, 6),
    nv=st.integers(1, 6),
)
def test_grid_equals_points_and_exact(m, n, rational, seed, nu, nv):
    rng = random.Random(seed)
    S = random_surface(rng, m, n, rational, dim=2)
    us = [dyadic(rng) for _ in range(nu)]
    vs = [dyadic(rng) for _ in range(nv)]
    u = np.array([float(x) for x in us])
    v = np.array([float(x) for x in vs])
    P = S.float_control_net()
    G = fe.evaluate_grid(P, rational, [u, v])
    U, V = np.meshgrid(u, v, indexing="ij")
    pts = fe.evaluate_points(P, rational, [U.ravel(), V.ravel()])
    tol = TOL * scale_of(S)
    assert np.allclose(G.reshape(-1, 2), pts, rtol=0, atol=tol)
    assert_close_to_exact(S, G[:1, :2], [(us[0], b) for b in vs[:2]])


# -- the float-grid benchmark: small sizes, with and without the optional baselines ------------------------------


def test_bench_modules_time_interleaved():
    import inspect

    from symgeom.bench import codegen, floateval

    for module in (codegen, floateval):
        src = inspect.getsource(module)
        assert "time_interleaved(" in src and "time_call" not in src


def test_float_grid_bench_without_baselines(monkeypatch):
    from symgeom.bench import floateval as bench

    monkeypatch.setattr(bench, "GRID", 12)
    monkeypatch.setattr(bench, "_installed", lambda name: None)
    res = bench.bench_float_grid(repeat=1)
    assert any("splipy: not installed" in n for n in res.notes)
    assert any("geomdl: not installed" in n for n in res.notes)
    assert not any("splipy" in t.name or "geomdl" in t.name for t in res.timings)
    (g,) = res.goals.values()
    assert g["met"] is False and g["reason"] == "splipy not installed"
    errs = [float(n.rsplit(" ", 1)[1]) for n in res.notes if "against exact point()" in n]
    assert len(errs) == 3 and max(errs) < 1e-14


def test_float_grid_bench_with_baselines(monkeypatch):
    pytest.importorskip("splipy")
    pytest.importorskip("geomdl")
    from symgeom.bench import floateval as bench

    monkeypatch.setattr(bench, "GRID", 12)
    monkeypatch.setattr(bench, "SMALL_GRID", 6)
    res = bench.bench_float_grid(repeat=1)
    assert sum("splipy" in t.name for t in res.timings) == 3
    assert sum("geomdl" in t.name for t in res.timings) == 3
    assert len(res.goals) == 3 and all(t.runs >= 5 for t in res.timings)


def test_float_grid_bench_catches_a_wrong_method(monkeypatch):
    from symgeom.bench import floateval as bench

    monkeypatch.setattr(bench, "GRID", 12)
    monkeypatch.setattr(bench, "_installed", lambda name: None)
    real = BezierSurface.evaluate

    def wrong(self, *params):
        return real(self, *params) * 1.001

    monkeypatch.setattr(BezierSurface, "evaluate", wrong)
    with pytest.raises(AssertionError, match="disagrees with evaluate_grid"):
        bench.bench_float_grid(repeat=1)


@pytest.mark.parametrize("n", [1, 5, 30, 300, 1000])
def test_basis_values_meet_the_stated_relative_error(n):
    """Each value binom(n, i) t^i (1 - t)^(n - i) within (2 n + 3) u of the exact rational (module docstring)."""
    rng = random.Random(n)
    ts = [fmpq(1, 2), fmpq(1, 2**20), fmpq(2**20 - 1, 2**20)] + [dyadic(rng) for _ in range(3)]
    B = fe.bernstein_rows(n, np.array([float(t) for t in ts]))
    bound = (2 * n + 3) * 2.0**-53
    from math import comb

    for k, t in enumerate(ts):
        for i in range(0, n + 1, max(1, n // 40)):
            exact = comb(n, i) * t**i * (1 - t) ** (n - i)
            if exact < fmpq(1, 10**280):
                continue  # below the normal range of the factors: absolute error only
            rel = abs(fmpq(*float(B[i, k]).as_integer_ratio()) - exact) / exact
            assert rel <= fmpq(*bound.as_integer_ratio()), (n, i, t, float(rel))


def test_three_directions_grid_equals_points():
    rng = np.random.default_rng(0)
    P = rng.uniform(1, 2, (3, 4, 2, 3))
    axes = [rng.uniform(0, 1, 4), rng.uniform(0, 1, 5), rng.uniform(0, 1, 2)]
    G = fe.evaluate_grid(P, True, axes)
    mesh = np.meshgrid(*axes, indexing="ij")
    assert G.shape == (4, 5, 2, 2)
    assert np.allclose(G.reshape(-1, 2), fe.evaluate_points(P, True, mesh), rtol=1e-14, atol=0)
    # one point by hand: sum over the three bases
    B = [fe.bernstein_basis(P.shape[d] - 1, axes[d][:1])[0] for d in range(3)]
    H = np.einsum("i,j,k,ijkc->c", *B, P)
    assert np.allclose(G[0, 0, 0], H[1:] / H[0], rtol=1e-14, atol=0)
