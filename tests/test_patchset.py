"""Surface sets (seams proved exactly, JSON) and the exact preparation for CAD kernels (positive weights)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom import io
from symgeom.bezier import BezierSurface
from symgeom.blends.spec import blend_from_spec
from symgeom.errors import InputError, VerificationError
from symgeom.patchset import Edge, Seam, SurfaceSet, boundary_curve, net_weights, prepare_for_export

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def ring() -> SurfaceSet:
    """The example plane/cone blend patch F and its complement F(s/(2s - 1)) on the projective line: the rows at
    s = 0 and s = 1 are shared."""
    F = blend_from_spec(json.loads((ROOT / "examples/blend-plane-cone.json").read_text())).surface
    G = F.moebius(0, [[-1, 0], [0, 1]])
    return SurfaceSet([F, G], [Seam(Edge(0, "u=0"), Edge(1, "u=0")), Seam(Edge(0, "u=1"), Edge(1, "u=1"))])


def _square(w: list[list[int]]) -> BezierSurface:
    n, m = len(w), len(w[0])
    return BezierSurface(
        [[[w[i][j], i * w[i][j], j * w[i][j], (i + j) * w[i][j]] for j in range(m)] for i in range(n)], rational=True
    )


def test_seams_are_proved_and_broken_seams_refused(ring: SurfaceSet) -> None:
    ring.check_seams()
    assert {e.side for e in ring.free_edges()} == {"v=0", "v=1"}
    bad = SurfaceSet(ring.patches, [Seam(Edge(0, "u=0"), Edge(1, "u=1"))])
    with pytest.raises(VerificationError, match="seam 0"):
        bad.check_seams()
    rev = SurfaceSet(ring.patches, [Seam(Edge(0, "u=0"), Edge(1, "u=0"), reversed=True)])
    with pytest.raises(VerificationError):
        rev.check_seams()


def test_json_round_trip_is_exact(ring: SurfaceSet) -> None:
    text = io.dumps(SurfaceSet(ring.patches, ring.seams, {"configuration": "ring"}))
    back = io.loads(text)
    assert back.meta == {"configuration": "ring"}
    assert all(a.same_representation(b) for a, b in zip(ring.patches, back.patches))
    assert back.seams == ring.seams


@pytest.mark.parametrize(
    ("doc", "where"),
    [
        ({"type": "surface-set", "patches": []}, "/patches"),
        ({"type": "surface-set", "patches": [{"type": "bezier-curve", "points": [["0"]]}]}, "/patches/0/type"),
        ({"type": "surface-set", "patches": ["P"], "seams": {}}, "/seams"),
        ({"type": "surface-set", "patches": ["P"], "seams": [{"edges": [[0, "u=0"]]}]}, "/seams/0/edges"),
        (
            {"type": "surface-set", "patches": ["P"], "seams": [{"edges": [[0, "w=0"], [0, "u=1"]]}]},
            "/seams/0/edges/0/1",
        ),
        (
            {"type": "surface-set", "patches": ["P"], "seams": [{"edges": [[0, "u=0"], [3, "u=1"]]}]},
            "/seams/0/edges/1/0",
        ),
        ({"type": "surface-set", "patches": ["P"], "seams": [{"edges": [[0, "u=0"], [0, "u=0"]]}]}, "/seams"),
        (
            {"type": "surface-set", "patches": ["P"], "seams": [{"edges": [[0, "u=0"], [0, "u=1"]], "reversed": 1}]},
            "/seams/0/reversed",
        ),
    ],
)
def test_hostile_surface_sets(doc: dict, where: str) -> None:
    P = io.to_dict(BezierSurface([[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, 1]]]))
    doc = json.loads(json.dumps(doc).replace('"P"', json.dumps(P)))
    with pytest.raises(InputError, match=where):
        io.from_dict(doc)


def test_ring_prepared_for_export(ring: SurfaceSet) -> None:
    P = prepare_for_export(ring)
    assert all(w > 0 for Q in P.patches for row in net_weights(Q) for w in row)
    SurfaceSet(P.patches, P.seams).check_seams()  # the carried and the inner seams hold exactly
    assert len(SurfaceSet(P.patches, P.seams).free_edges()) == 2 * len(P.patches)

    def row(k: int, side: str) -> list:
        pts = [[[x / p[0] for x in p[1:]] for p in r] for r in P.patches[k].points]
        return {"u=0": pts[0], "u=1": pts[-1], "v=0": [r[0] for r in pts], "v=1": [r[-1] for r in pts]}[side]

    for s in P.seams:  # shared boundaries have equal Cartesian control points (so they round to equal doubles)
        b = row(s.b.patch, s.b.side)
        assert row(s.a.patch, s.a.side) == (b[::-1] if s.reversed else b)
    assert P.report["max_weight_ratio_before"] is None and P.report["max_weight_ratio"] < 10


@settings(max_examples=15, deadline=None)
@given(st.fractions(0, 1, max_denominator=50), st.fractions(0, 1, max_denominator=50))
def test_pieces_are_the_surface(u, v) -> None:
    """Sampled: at a random rational point, the piece that covers it (by ``origin``) has the same exact point."""
    S = _square([[1, -1, 2], [3, 0, 1], [2, 2, 3]])
    P = prepare_for_export(S)
    u, v = fmpq(u.numerator, u.denominator), fmpq(v.numerator, v.denominator)
    for Q, (_k, (u0, u1, v0, v1), (cu, cv)) in zip(P.patches, P.origin):
        if u0 <= u <= u1 and v0 <= v <= v1:
            x, y = (u - u0) / (u1 - u0), (v - v0) / (v1 - v0)
            # invert x = c x' / ((1 - x') + c x')
            assert Q(x / (cu * (1 - x) + x), y / (cv * (1 - y) + y)) == S(u, v)
            return
    raise AssertionError("no piece covers the point")


def test_negative_pieces_flipped_and_weights_balanced() -> None:
    P = prepare_for_export(_square([[-1, -1], [-1, -2]]))
    assert len(P.patches) == 1 and all(w > 0 for row in net_weights(P.patches[0]) for w in row)
    steep = _square([[1, 1], [10**6, 10**6]])
    Q = prepare_for_export(steep)
    assert Q.report["max_weight_ratio_before"] == pytest.approx(10**6)
    assert Q.report["max_weight_ratio"] < 2  # u -> c u / ((1 - u) + c u) with c = 10^-6
    assert Q.patches[0]("1/3", "1/2") != steep("1/3", "1/2")  # reparametrized ...
    assert boundary_curve(Q.patches[0], "u=1").cartesian_points == boundary_curve(steep, "u=1").cartesian_points


def test_points_at_infinity_and_base_points_refused() -> None:
    with pytest.raises(InputError, match="infinity"):
        prepare_for_export(_square([[1, 1], [1, -1]]))  # the weight vanishes on a curve inside
    base = BezierSurface([[[0, 0, 0, 0], [1, 1, 0, 0]], [[1, 0, 1, 0], [1, 1, 1, 1]]], rational=True)
    with pytest.raises(InputError, match="base point"):
        prepare_for_export(base)
    big = BezierSurface([[[i, j, 0] for j in range(2)] for i in range(27)])
    with pytest.raises(InputError, match="limit of 25"):
        prepare_for_export(big)
    sym = BezierSurface([[[0, 0, "a"], [1, 0, 0]], [[0, 1, 0], [1, 1, 1]]])
    with pytest.raises(InputError, match="symbolic"):
        prepare_for_export(sym)


def test_curves_prepared_for_export() -> None:
    from symgeom.bezier import BezierCurve
    from symgeom.patchset import prepare_curve_for_export

    quarter = BezierCurve([[1, 1, 0], [1, 1, 1], [2, 0, 2]], rational=True)  # (1 - t^2, 2t) / (1 + t^2)
    circle = quarter.moebius([[-1, 0], [0, 1]])  # the other three quarters, through t = infinity: weights 1, -1, 2
    pieces = prepare_curve_for_export(circle)
    assert all(p[0] > 0 for c in pieces for p in c.points)
    ends = [(c(0), c(1)) for c in pieces]
    assert ends[0][0] == circle(0) and ends[-1][1] == circle(1)
    assert all(ends[i][1] == ends[i + 1][0] for i in range(len(ends) - 1))  # in order, joined exactly
    assert all(x * x + y * y == 1 for c in pieces for x, y in [c("1/3")])
    with pytest.raises(InputError, match="infinity"):
        prepare_curve_for_export(BezierCurve([[1, 0], [-1, 1]], rational=True))


def test_bsplines_with_positive_weights_pass_through() -> None:
    from symgeom.bspline import BSplineSurface

    rows = [[[1, i, j, i * j] for j in range(3)] for i in range(4)]
    rows[1][1] = [2, 2, 2, 2]
    S = BSplineSurface((2, 1), ([0, 0, 0, "1/2", 1, 1, 1], [0, 0, "1/2", 1, 1]), rows, rational=True)
    P = prepare_for_export(S)
    assert P.patches == [S] and P.seams == []
