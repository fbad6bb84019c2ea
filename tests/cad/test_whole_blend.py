"""The "Done when" of issue 14: for a tilted and a coaxial cone on a plane (configurations not named in the issue),
``blend --whole`` then ``export`` to BREP and STEP gives files OCCT reads whose faces satisfy the rolling-ball
condition (the ball centre P + R n is at distance R from both surfaces: 1e-11 for BREP, 1e-9 for STEP), whose sewn
free boundary is exactly two closed wires (the contact curves, one on each surface), and the STL export is a mesh of
non-degenerate, consistently oriented triangles."""

from __future__ import annotations

import json
from fractions import Fraction

import numpy as np
import pytest

from symgeom.cad.files import read_shape
from symgeom.cad.measure import Analytic
from symgeom.cad.shape import free_boundary
from symgeom.cli.main import main

from .helpers import check_mesh, faces_of, read_stl

PLANE = {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}
SPECS = {
    "tilted": {
        "surfaces": [PLANE, {"type": "cone", "spheres": [["1", "1", "3", "2"], ["3", "2", "6", "3"]]}],
        "radius": "1/4",
    },
    "coaxial": {
        "surfaces": [PLANE, {"type": "cone", "spheres": [["1", "2", "4", "2"], ["1", "2", "7", "3"]]}],
        "radius": "1/2",
    },
}
TOLERANCE = {"brep": 1e-11, "step": 1e-9}


def distance_to(surface: dict):
    """Unsigned distance to a surface of the spec (:class:`symgeom.cad.measure.Analytic`), for one point."""
    S = Analytic.from_json(surface)
    return lambda x: float(S.distance(np.asarray(x, dtype=float)[None, :])[0])


@pytest.fixture(scope="module", params=list(SPECS))
def exported(request, tmp_path_factory):
    name = request.param
    d = tmp_path_factory.mktemp(name)
    (d / "spec.json").write_text(json.dumps(SPECS[name]))
    assert main(["blend", "--spec", str(d / "spec.json"), "--whole", "-o", str(d / "ring.json")]) == 0
    reports = {}
    for fmt in ("brep", "step", "stl"):
        out = d / f"ring.{fmt}"
        assert main(["export", "--input", str(d / "ring.json"), "-o", str(out), "--json"]) == 0
        reports[fmt] = out
    return name, d, reports


def _samples(face, k=7):
    from OCP.BRepGProp import BRepGProp_Face
    from OCP.BRepTools import BRepTools
    from OCP.gp import gp_Pnt, gp_Vec

    u0, u1, v0, v1 = BRepTools.UVBounds_s(face)
    g = BRepGProp_Face(face)
    for s in np.linspace(0.0, 1.0, k):
        for t in np.linspace(0.0, 1.0, k):
            p, n = gp_Pnt(), gp_Vec()
            g.Normal(u0 + s * (u1 - u0), v0 + t * (v1 - v0), p, n)
            nn = np.array([n.X(), n.Y(), n.Z()])
            if np.linalg.norm(nn) < 1e-12:
                continue  # a degenerate corner
            yield np.array([p.X(), p.Y(), p.Z()]), nn / np.linalg.norm(nn)


@pytest.mark.parametrize("fmt", ["brep", "step"])
def test_rolling_ball_condition_on_every_face(exported, fmt):
    name, _, files = exported
    spec = SPECS[name]
    R = float(Fraction(spec["radius"]))
    plane_distance, cone = (distance_to(S) for S in spec["surfaces"])
    shape = read_shape(files[fmt])
    faces = faces_of(shape)
    assert len(faces) >= 2
    worst = 0.0
    count = 0
    for f in faces:
        side = None
        for p, n in _samples(f):
            if side is None:  # the normal's side towards the ball centre, fixed per face by its first sample
                side = min((1, -1), key=lambda s: abs(plane_distance(p + s * R * n) - R) + abs(cone(p + s * R * n) - R))
            c = p + side * R * n
            worst = max(worst, abs(plane_distance(c) - R), abs(cone(c) - R))
            count += 1
    print(f"rolling-ball {name} {fmt}: {len(faces)} faces, {count} samples, worst {worst:.3g}")
    assert count >= 40 * len(faces) and worst <= TOLERANCE[fmt], (name, fmt, worst)


@pytest.mark.parametrize("fmt", ["brep", "step"])
def test_free_boundary_is_two_closed_contact_curves(exported, fmt):
    from OCP.BRepAdaptor import BRepAdaptor_CompCurve
    from OCP.TopoDS import TopoDS

    name, _, files = exported
    spec = SPECS[name]
    plane_distance, cone = (distance_to(S) for S in spec["surfaces"])
    wires, info = free_boundary(read_shape(files[fmt]))
    assert len(wires) == 2 and all(w["closed"] for w in info), info
    on = []
    for w in wires:
        c = BRepAdaptor_CompCurve(TopoDS.Wire(w))
        ts = np.linspace(c.FirstParameter(), c.LastParameter(), 40)
        pts = [np.array([q.X(), q.Y(), q.Z()]) for q in (c.Value(t) for t in ts)]
        on.append((max(plane_distance(p) for p in pts), max(cone(p) for p in pts)))
    # one wire on the plane, the other on the cone
    tol = TOLERANCE[fmt]
    assert sorted(min(range(2), key=lambda i, o=o: o[i]) for o in on) == [0, 1], on
    assert all(min(o) <= tol for o in on), on


def test_stl_mesh_is_nondegenerate_and_oriented(exported):
    _, _, files = exported
    pts, tris, _ = read_stl(files["stl"])
    m = check_mesh(pts, tris)
    assert m["triangles"] > 200 and m["min_area"] > 0 and m["same_direction_edges"] == 0, m
    assert m["boundary_edges"] > 0  # an open ring: its boundary edges are the contact curves


def test_export_report_of_the_ring(exported, capsys):
    _, d, _ = exported
    capsys.readouterr()
    assert main(["export", "--input", str(d / "ring.json"), "-o", str(d / "again.brep"), "--json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["sewing_tolerance"] == 1e-9 and len(rep["free_wires"]) == 2 and rep["free_wires_closed"]
    assert rep["free_edges"] >= 2 and rep["shells"] == 1 and rep["max_rounding_error"] < 1e-15
    assert rep["faces"] == rep["prepare"]["pieces"] >= 2
