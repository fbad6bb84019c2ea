"""symgeom.fillet on OCCT solids beyond :mod:`tests.fillet.solids` (issue 15, "Done when": solids not named in the
issue): cone holes and bosses tilted about a skew axis and off-centre, a box turned so that its top is tilted
against a vertical cone, frustums on top, pointed cones and blind conical holes (apex above or inside the solid),
a cylinder with a conical hole, a plate with two cones, a tilted cylinder (an elliptic plane/cylinder ring), small
radii and STEP in metres. Each solid is written as STEP and read back; each ring is rounded and compared with
OCCT's fillet of the same edge (one valid solid, rolling-ball error <= 1e-9, volume within 2% of the volume change).
The cases pin the bugs found by this sweep: a contact curve crossing the cone's seam between two vertices (the
shell was left open), a skew cylinder snapped onto a cone of the canonical family (9e-4 off), a ball past a cone's
axis accepted with a rolling-ball error of 0.15."""

from __future__ import annotations

import json
import math

import pytest

pytest.importorskip("OCP")

from symgeom.cad.files import read_shape, write_shape
from symgeom.errors import InputError
from symgeom.fillet.edges import edge_table
from symgeom.fillet.rounding import round_edges
from symgeom.fillet.solid import count_solids, is_valid
from tests.cli.inprocess import refused, run


def _dir(tilt: float, about: tuple[float, float, float]):
    from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt, gp_Trsf, gp_Vec

    v = gp_Vec(0, 0, 1)
    tr = gp_Trsf()
    tr.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(*about)), math.radians(tilt))
    v.Transform(tr)
    return gp_Dir(v)


X, Y, SKEW = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.6, 0.8, 0.0)


def _only_solid(shape):
    from symgeom.fillet.solid import solids_of

    (solid,) = solids_of(shape)
    return solid


def _boolean(a, b, cut: bool):
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut, BRepAlgoAPI_Fuse

    op = BRepAlgoAPI_Cut(a, b) if cut else BRepAlgoAPI_Fuse(a, b)
    if not cut:
        op.SimplifyResult()
    return _only_solid(op.Shape())


def _box(x: float = 10.0, y: float = 10.0, z: float = 5.0):
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox

    return BRepPrimAPI_MakeBox(x, y, z).Shape()


def _cone(point, d, r0: float, r1: float, h: float, back: float):
    """A frustum of radii r0, r1 and height h whose axis d passes through point, starting ``back`` before it."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCone
    from OCP.gp import gp_Ax2, gp_Pnt

    p = gp_Pnt(point[0] - back * d.X(), point[1] - back * d.Y(), point[2] - back * d.Z())
    return BRepPrimAPI_MakeCone(gp_Ax2(p, d), r0, r1, h).Shape()


def _turned(shape, axis, angle: float, at):
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Transform
    from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt, gp_Trsf

    tr = gp_Trsf()
    tr.SetRotation(gp_Ax1(gp_Pnt(*at), gp_Dir(*axis)), angle)
    return BRepBuilderAPI_Transform(shape, tr, True).Shape()


def turned_box_cone_hole():
    """The box turned 20 degrees about x, a vertical conical hole through it: the cone's seam crosses the contact
    curves between two of their vertices."""
    from OCP.gp import gp_Dir

    b = _turned(_box(), X, math.radians(20), (5, 5, 2.5))
    return _boolean(b, _cone((5, 5, -4), gp_Dir(0, 0, 1), 1.0, 2.5, 13.0, 0.0), True)


def skew_boss():
    """A frustum boss tilted 15 degrees about a skew axis, off-centre (a concave ring where it meets the top)."""
    return _boolean(_box(), _cone((6, 4, 5), _dir(15, SKEW), 3.0, 1.0, 6.0, 3.0), False)


def skew_cone_hole():
    return _boolean(_box(), _cone((4, 6, 2.5), _dir(25, SKEW), 1.0, 2.2, 7.0, 3.5), True)


def skew_cylinder_hole():
    """A cylindrical hole tilted 25 degrees about a skew axis: elliptic plane/cylinder rings."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Pnt

    d = _dir(25, SKEW)
    p = gp_Pnt(5 - 6 * d.X(), 5 - 6 * d.Y(), 2.5 - 6 * d.Z())
    return _boolean(_box(), BRepPrimAPI_MakeCylinder(gp_Ax2(p, d), 1.5, 12.0).Shape(), True)


def cylinder_with_cone_hole():
    """A round plate (a cylinder, not a box) with a conical hole tilted 10 degrees about y."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    base = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(5, 5, 0), gp_Dir(0, 0, 1)), 6.0, 5.0).Shape()
    return _boolean(base, _cone((5, 5, 2.5), _dir(10, Y), 1.5, 3.0, 7.0, 3.5), True)


def plate_with_two_cones():
    s = _box(20.0, 10.0, 4.0)
    for at, tilt in (((5, 5, 2), 0.0), ((15, 5, 2), 12.0)):
        s = _boolean(s, _cone(at, _dir(tilt, X), 1.0, 2.5, 6.0, 3.0), True)
    return s


def pointed_boss():
    """A pointed cone (apex above the box), tilted 10 degrees about x."""
    return _boolean(_box(), _cone((5, 5, 5), _dir(10, X), 3.0, 0.0, 6.0, 2.0), False)


def blind_hole():
    """A conical blind hole (apex inside the box), tilted 8 degrees about y."""
    d = _dir(8, Y).Reversed()
    return _boolean(_box(), _cone((5, 5, 5), d, 3.0, 0.0, 5.0, 2.0), True)


def frustum_on_top():
    """A frustum standing on the top face, tilted 20 degrees about a skew axis, off-centre."""
    return _boolean(_box(), _cone((4.5, 5.5, 5), _dir(20, SKEW), 2.5, 1.5, 4.0, 1.0), False)


def _rings(shape) -> list[int]:
    return [
        e.number
        for e in edge_table(shape)
        if e.closed and "plane" in e.face_types and {"cone", "cylinder"} & set(e.face_types)
    ]


def _read_back(shape, tmp_path, units: str = "mm"):
    path = tmp_path / "part.step"
    write_shape(shape, path, "step", units=units)
    return read_shape(path, units=units), path


def _check(row: dict) -> None:
    assert row["valid"] and row["solids"] == 1
    assert row["rolling_ball_error"] <= 1e-9
    assert row["surface_perturbation"] <= 1e-9
    assert row["occt"]["valid"]
    assert row["volume"]["agreement"] <= 0.02


CASES = [
    ("turned-box-cone-hole", turned_box_cone_hole, "1/2"),
    ("skew-boss", skew_boss, "1/2"),
    ("skew-cone-hole", skew_cone_hole, "1/2"),
    ("skew-cylinder-hole", skew_cylinder_hole, "1/2"),
    ("cylinder-with-cone-hole", cylinder_with_cone_hole, "1"),
    ("pointed-boss", pointed_boss, "1/2"),
    ("blind-hole", blind_hole, "1/2"),
    ("frustum-on-top", frustum_on_top, "1/2"),
    ("turned-box-small-radius", turned_box_cone_hole, "1/20"),
]


@pytest.mark.parametrize(("name", "build", "radius"), CASES, ids=[c[0] for c in CASES])
def test_every_ring_rounded_exactly(name, build, radius, tmp_path):
    shape, _ = _read_back(build(), tmp_path)
    rings = _rings(shape)
    assert rings, name
    for n in rings:
        res = round_edges(shape, [n], radius)
        (row,) = res.report["edges"]
        _check(row)
        assert is_valid(res.shape) and count_solids(res.shape) == 1


def test_plate_with_two_cones_all_rings_at_once(tmp_path):
    shape, _ = _read_back(plate_with_two_cones(), tmp_path)
    rings = _rings(shape)
    assert len(rings) == 4
    res = round_edges(shape, rings, "1/2")
    assert res.report["valid"] and res.report["solids"] == 1
    assert all(r["rolling_ball_error"] <= 1e-9 for r in res.report["edges"])
    assert res.report["volume"]["after"] < res.report["volume"]["before"]


def test_seam_crossing_split():
    """The turned box: the cone's seam meets each contact curve inside an edge; the blend's edge is split there so
    that the rebuilt cone face and the blend share it (before the fix: 3 free edges, refused)."""
    shape = turned_box_cone_hole()
    for n in _rings(shape):
        (row,) = round_edges(shape, [n], "1/2").report["edges"]
        assert row["exported_faces"] == 4 and row["new_faces"] == 4
        _check(row)


def test_skew_cylinder_snapped_as_a_cylinder():
    """A cylinder whose exact data need a huge square root is snapped to a cylinder of the canonical family
    (b = |v0|, a and c from a rational half-angle), not to a nearby cone (before the fix: 9e-4 off, refused)."""
    shape = skew_cylinder_hole()
    (n, *_) = _rings(shape)
    (row,) = round_edges(shape, [n], "1/2").report["edges"]
    assert row["surfaces"] == "snapped to the canonical placement"
    assert [f["type"] for f in row["faces"]] == ["plane", "cylinder"]
    _check(row)


def test_ball_past_the_axis_refused():
    """The top ring of a cone boss (radius 1, the cone narrowing upwards): a ball of radius 3/2 inside it has its
    centre across the axis; the exact Laguerre blend exists but is not a fillet of the faces. Refused naming the
    edge (before the fix: accepted with a rolling-ball error of 0.15); OCCT fails there too."""
    shape = skew_boss()
    (top,) = [e.number for e in edge_table(shape) if e.closed and e.convexity == "convex"]
    with pytest.raises(InputError, match=rf"^edge {top}: the radius 3/2 is too large for this edge"):
        round_edges(shape, [top], "3/2")


def test_cli_step_in_metres(tmp_path):
    """A part written in metres, read with --units m, listed and rounded by the command line (--json)."""
    _shape, path = _read_back(frustum_on_top(), tmp_path, units="m")
    rc, out, err = run(["fillet", "--input", str(path), "--list-edges", "--units", "m", "--json"])
    assert rc == 0, err
    table = json.loads(out)
    assert table["units"] == "m"
    ring = next(e["number"] for e in table["edges"] if e["closed"] and e["face_types"] == ["plane", "cone"])
    rc, out, err = run(
        ["fillet", "--input", str(path), "--units", "m", "--edges", str(ring), "--radius", "1/4", "-o",
         str(tmp_path / "out.step"), "--json"]
    )  # fmt: skip
    assert rc == 0, err
    (row,) = json.loads(out)["edges"]
    _check(row)


def test_cli_refuses_too_large_radius_with_one_line(tmp_path):
    _, path = _read_back(skew_boss(), tmp_path)
    shape = read_shape(path)
    (top,) = [e.number for e in edge_table(shape) if e.closed and e.convexity == "convex"]
    refused(
        ["fillet", "--input", str(path), "--edges", str(top), "--radius", "2", "-o", str(tmp_path / "o.step")],
        f"edge {top}",
        "too large",
    )


def test_snap_keeps_a_cylinder_a_cylinder():
    """:func:`snap_plane_cone` of a cylinder in general position: the snapped surface is a cylinder (equal radii)
    with the same radius, its axis within 1e-11 of the one given."""
    from fractions import Fraction

    from symgeom.fillet.canonical import snap_plane_cone
    from symgeom.laguerre.surfaces import Cone, OrientedPlane

    d = _dir(23.0, SKEW)
    axis = [Fraction(x).limit_denominator(10**9) for x in (d.X(), d.Y(), d.Z())]
    p0 = [Fraction(1, 3), Fraction(2, 7), Fraction(-1)]
    p1 = [a + 2 * b for a, b in zip(p0, axis)]
    cyl = Cone((*map(str, p0), "-3/2"), (*map(str, p1), "-3/2"))
    _, snapped = snap_plane_cone(OrientedPlane((0, 0, 1), 0), cyl, "1/2", 1e-12)
    assert snapped.p0.radius == snapped.p1.radius
    assert str(snapped.p0.radius) == "-3/2"
    e = [float(b.center[i] - a.center[i]) for a, b in [(snapped.p0, snapped.p1)] for i in range(3)]
    n = math.sqrt(sum(x * x for x in e))
    f = [float(x) for x in axis]
    m = math.sqrt(sum(x * x for x in f))
    assert max(abs(abs(sum(x * y for x, y in zip(e, f))) / (n * m) - 1), 0.0) < 1e-11
