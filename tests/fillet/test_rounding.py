"""symgeom.fillet.rounding (issue 15): closed plane/cone and plane/cylinder rings of OCCT solids, written as STEP and
read back, rounded exactly; compared with OCCT's own fillet of the same edge (volume, rolling-ball error); the
result written as STEP, read back and measured again; refusals name the edge and the reason."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip("OCP")

from symgeom.cad.files import read_shape, write_shape
from symgeom.errors import InputError
from symgeom.fillet.rounding import remeasure, round_edges
from symgeom.fillet.solid import count_solids, is_valid, volume
from tests.fillet.solids import SOLIDS, box, box_with_cone, ring_edges

RADIUS = "1/2"


def _read_back(name: str, tmp_path):
    path = tmp_path / f"{name}.step"
    write_shape(SOLIDS[name](), path, "step")
    return read_shape(path)


def _top_ring(shape) -> int:
    """The ring edge on the box's top face (height 5)."""
    (n,) = [n for n, z in ring_edges(shape) if abs(z - 5.0) < 1e-6]
    return n


CASES = [
    ("cone-upright", "convex", "cone", "torus"),
    ("cone-tilted", "convex", "cone", "elliptic spine"),
    ("cone-fused-tilted", "concave", "cone", "elliptic spine"),
    ("cylinder", "convex", "cylinder", "torus"),
    ("boss", "concave", "cylinder", "torus"),
]


@pytest.mark.parametrize(("name", "convexity", "kind", "construction"), CASES)
def test_ring_rounded_exactly(name, convexity, kind, construction, tmp_path):
    shape = _read_back(name, tmp_path)
    n = _top_ring(shape)
    res = round_edges(shape, [n], RADIUS)
    (row,) = res.report["edges"]
    assert row["edge"] == n
    assert [f["type"] for f in row["faces"]] == ["plane", kind]
    assert row["convexity"] == convexity
    assert construction in row["construction"]
    assert row["valid"] and row["solids"] == 1
    assert is_valid(res.shape) and count_solids(res.shape) == 1
    assert row["new_faces"] == row["exported_faces"] > 0
    assert row["rolling_ball_error"] <= 1e-9
    assert row["surface_perturbation"] <= 1e-9
    assert row["contact_pcurve_deviation"] <= 1e-9  # the contact curves on the plane and the cone
    assert row["max_edge_tolerance"] <= 1e-6
    vol = row["volume"]
    assert vol["before"] == pytest.approx(volume(shape))
    # material removed at a convex edge, added at a concave one
    assert (vol["after"] < vol["before"]) == (convexity == "convex")
    occt = row["occt"]
    assert occt["valid"]
    assert vol["agreement"] <= 0.02
    assert abs(vol["after"] - occt["volume"]) <= 0.02 * abs(vol["before"] - occt["volume"])
    # the output written as STEP and read back: one valid solid, the same volume, the new faces still exact
    out = tmp_path / "rounded.step"
    write_shape(res.shape, out, "step")
    back = read_shape(out)
    assert is_valid(back) and count_solids(back) == 1
    assert volume(back) == pytest.approx(vol["after"], rel=1e-9)
    again = remeasure(back, row)
    assert again["faces"] == row["new_faces"]
    assert again["rolling_ball_error"] <= 1e-9


@settings(max_examples=6, deadline=None, derandomize=True)
@given(
    tilt=st.integers(0, 14),
    hole=st.booleans(),
    radius=st.sampled_from(["1/4", "1/3", "0.45", "3/5"]),
)
def test_cones_in_other_positions(tilt, hole, radius):
    """Solids not named above: other tilts and radii, holes and fused cones, every ring rounded exactly."""
    shape = box_with_cone(float(tilt), hole)
    for n, _z in ring_edges(shape):
        (row,) = round_edges(shape, [n], radius).report["edges"]
        assert row["valid"] and row["solids"] == 1
        assert row["rolling_ball_error"] <= 1e-9
        assert row["volume"]["agreement"] <= 0.02


def _rotated(shape):
    """The shape turned by 0.7 rad about an axis in general position (no face parallel to a coordinate plane)."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Transform
    from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt, gp_Trsf

    tr = gp_Trsf()
    tr.SetRotation(gp_Ax1(gp_Pnt(1, 2, 3), gp_Dir(0.3, -0.5, 0.8)), 0.7)
    return BRepBuilderAPI_Transform(shape, tr, True).Shape()


@pytest.mark.parametrize(("tilt", "hole"), [(8.0, True), (0.0, False)])
def test_solid_in_general_position(tilt, hole, tmp_path):
    """The whole solid rotated, written as STEP and read back: every plane normal and axis irrational."""
    path = tmp_path / "rotated.step"
    write_shape(_rotated(box_with_cone(tilt, hole)), path, "step")
    shape = read_shape(path)
    for n, _z in ring_edges(shape):
        (row,) = round_edges(shape, [n], "2/5").report["edges"]
        assert row["valid"] and row["solids"] == 1
        assert row["surfaces"] != "read"  # made exact: snapped (general position) or in a local frame (coaxial)
        assert row["surface_perturbation"] <= 1e-9
        assert row["rolling_ball_error"] <= 1e-9
        assert row["contact_pcurve_deviation"] <= 1e-9
        assert row["volume"]["agreement"] <= 0.02


def test_tilted_cone_beats_occt(tmp_path):
    """OCCT approximates the tilted plane/cone fillet (a B-spline, error far above 1e-9); symgeom's is exact."""
    shape = _read_back("cone-tilted", tmp_path)
    (row,) = round_edges(shape, [_top_ring(shape)], RADIUS).report["edges"]
    assert row["occt"]["rolling_ball_error"] > 1e-6 > 1e-9 >= row["rolling_ball_error"]
    assert row["bidegree"] == [4, 2]
    assert row["surfaces"] == "snapped to the canonical placement"


def test_coaxial_ring_of_tilted_cone(tmp_path):
    """The top of the fused tilted cone: a plane perpendicular to the cone's tilted axis (a torus; built from the
    faces as read, or, where their exact data needs square roots past the field's limits, in a local frame of
    small rationals and moved back exactly)."""
    shape = _read_back("cone-fused-tilted", tmp_path)
    (n,) = [n for n, z in ring_edges(shape) if z > 6]
    (row,) = round_edges(shape, [n], RADIUS).report["edges"]
    assert row["convexity"] == "convex"
    assert row["surfaces"] in ("read", "coaxial, in a local frame")
    assert "torus" in row["construction"]
    assert row["valid"] and row["solids"] == 1
    assert row["rolling_ball_error"] <= 1e-9
    assert row["volume"]["agreement"] <= 0.02


def test_two_rings_of_one_solid():
    shape = SOLIDS["cone-tilted"]()
    numbers = [n for n, _ in ring_edges(shape)]
    assert len(numbers) == 2
    res = round_edges(shape, numbers, RADIUS)
    assert [r["edge"] for r in res.report["edges"]] == numbers
    assert res.report["valid"] and res.report["solids"] == 1
    assert all(r["rolling_ball_error"] <= 1e-9 for r in res.report["edges"])
    first, second = res.report["edges"]
    assert res.report["volume"]["after"] == pytest.approx(second["volume"]["after"])
    assert first["volume"]["after"] == pytest.approx(second["volume"]["before"])


def test_compound_of_two_solids():
    """A multi-solid shape: the solid holding the edge is rebuilt, the other kept; numbers are over the whole."""
    from OCP.BRep import BRep_Builder
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    from OCP.gp import gp_Pnt
    from OCP.TopoDS import TopoDS_Compound

    comp = TopoDS_Compound()
    b = BRep_Builder()
    b.MakeCompound(comp)
    b.Add(comp, BRepPrimAPI_MakeBox(gp_Pnt(20, 0, 0), 1.0, 1.0, 1.0).Shape())
    b.Add(comp, SOLIDS["cone-tilted"]())
    (n,) = [n for n, z in ring_edges(comp) if abs(z - 5.0) < 1e-6]
    res = round_edges(comp, [n], RADIUS)
    assert count_solids(res.shape) == 2 and is_valid(res.shape)
    (row,) = res.report["edges"]
    assert row["rolling_ball_error"] <= 1e-9 and row["volume"]["agreement"] <= 0.02


def test_open_edge_refused_naming_it():
    with pytest.raises(InputError, match=r"^edge 3: the edge is open \(its ends meet other faces\)"):
        round_edges(box(), [3], RADIUS)


def test_open_edge_with_occt_fallback():
    res = round_edges(box(), [3], RADIUS, fallback="occt")
    (row,) = res.report["edges"]
    assert row["construction"].startswith("OCCT")
    assert "the edge is open" in row["fallback_reason"]
    assert row["valid"] and row["solids"] == 1
    assert row["rolling_ball_error"] <= 1e-9  # OCCT's plane/plane fillet is an exact cylinder
    assert row["volume"]["after"] < row["volume"]["before"]


def test_radius_too_large_refused():
    shape = SOLIDS["cone-upright"]()
    with pytest.raises(InputError, match=r"^edge \d+: the radius 3 is too large"):
        round_edges(shape, [_top_ring(shape)], "3")


@pytest.mark.parametrize(
    ("radius", "message"),
    [("0", "must be positive"), ("-1/2", "must be positive"), ("x", "not an exact number"), (True, "positive")],
)
def test_bad_radius(radius, message):
    with pytest.raises(InputError, match=message):
        round_edges(box(), [1], radius)


def test_bad_edges_and_fallback():
    with pytest.raises(InputError, match="--fallback"):
        round_edges(box(), [1], RADIUS, fallback="numeric")
    with pytest.raises(InputError, match="at least one"):
        round_edges(box(), [], RADIUS)
    with pytest.raises(InputError, match="named twice"):
        round_edges(box(), [1, 1], RADIUS)
    with pytest.raises(InputError, match="edge 99"):
        round_edges(box(), [99], RADIUS)
