"""``symgeom bench occt-fillet`` (issue 14, item 7): the measure is right on known exact blends and catches a wrong
one, OCCT's fillets and symgeom's exported surfaces give every row with finite errors in sane bounds, and the case
is skipped, not crashed, without OCP. No timing is asserted."""

from __future__ import annotations

import json
import math
import sys
from fractions import Fraction

import numpy as np
import pytest

from symgeom.bench import cases
from symgeom.bench.occt import CONFIGURATIONS, bench_occt_fillet, blend_edges, build_solid, have_ocp
from symgeom.cad.measure import Analytic, ball_centre_error, centres_inside

needs_ocp = pytest.mark.skipif(not have_ocp(), reason="needs the cad extra (OCP)")

PLANE_Z = {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}
PLANE_X = {"type": "plane", "normal": ["1", "0", "0"], "offset": "0"}


def _upright_cylinder(radius: str) -> dict:
    r = f"-{radius}"
    return {"type": "cone", "spheres": [["0", "0", "0", r], ["0", "0", "1", r]]}


def _face(surface, u0, u1, v0, v1):
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace

    mk = BRepBuilderAPI_MakeFace(surface, u0, u1, v0, v1, 1e-9)
    assert mk.IsDone()
    return mk.Face()


def _torus_face(major: float, minor: float, height: float):
    """The quarter of the torus (axis z, centre (0, 0, height)) facing the plane z = 0 and the cylinder."""
    from OCP.Geom import Geom_ToroidalSurface
    from OCP.gp import gp_Ax3, gp_Dir, gp_Pnt

    T = Geom_ToroidalSurface(gp_Ax3(gp_Pnt(0, 0, height), gp_Dir(0, 0, 1)), major, minor)
    return _face(T, 0.0, 2 * math.pi, math.pi, 1.5 * math.pi)


@needs_ocp
def test_measure_of_the_exact_torus_blend_and_of_a_wrong_one():
    # plane z = 0 and the upright cylinder of radius 2, ball R = 1/2: the blend is the torus of radii 5/2, 1/2
    surfs = [Analytic.from_json(PLANE_Z), Analytic.from_json(_upright_cylinder("2"))]
    R = 0.5
    exact = ball_centre_error(_torus_face(2.5, 0.5, 0.5), surfs, R)
    assert exact.points == 21 * 21 and exact.undefined == 0
    assert exact.max_error < 1e-13, exact
    for delta in (1e-6, 1e-3):  # a torus tube off by delta: the measure sees delta (at the contact with the plane)
        wrong = ball_centre_error(_torus_face(2.5, 0.5 + delta, 0.5), surfs, R)
        assert 0.5 * delta < wrong.max_error < 3 * delta, (delta, wrong)
    lifted = ball_centre_error(_torus_face(2.5, 0.5, 0.5 + 1e-4), surfs, R)
    assert 0.5e-4 < lifted.max_error < 2e-4
    # the ball side: the centres of the exact torus are outside the fused box + cylinder, circles inside are not
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Fuse
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    box = BRepPrimAPI_MakeBox(gp_Pnt(-5, -5, -5), gp_Pnt(5, 5, 0)).Shape()
    solid = BRepAlgoAPI_Fuse(box, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -1), gp_Dir(0, 0, 1)), 2, 6).Shape())
    assert np.allclose(np.linalg.norm(exact.centres[:, :2], axis=1), 2.5) and np.allclose(exact.centres[:, 2], 0.5)
    assert centres_inside(solid.Shape(), exact.centres, every=1) == (0, 441)
    a = np.linspace(0, 2 * math.pi, 12)
    for rho, z in ((1.5, 0.5), (3.0, -0.5)):
        pts = np.stack([rho * np.cos(a), rho * np.sin(a), np.full_like(a, z)], axis=1)
        assert centres_inside(solid.Shape(), pts, every=1) == (12, 12)


@needs_ocp
def test_measure_of_the_exact_cylinder_blend():
    # planes z = 0 and x = 0 (normals +z, +x), ball R: the blend is the cylinder of axis (R, y, R), radius R
    from OCP.Geom import Geom_CylindricalSurface
    from OCP.gp import gp_Ax3, gp_Dir, gp_Pnt

    R = 0.75
    surfs = [Analytic.from_json(PLANE_Z), Analytic.from_json(PLANE_X)]
    C = Geom_CylindricalSurface(gp_Ax3(gp_Pnt(R, 0, R), gp_Dir(0, 1, 0), gp_Dir(-1, 0, 0)), R)
    # u from the contact with x = 0 (direction -x) to the contact with z = 0 (direction -z)
    good = ball_centre_error(_face(C, 0.0, 0.5 * math.pi, -2.0, 3.0), surfs, R)
    assert good.max_error < 1e-14, good
    bad = ball_centre_error(_face(C, 0.0, 0.5 * math.pi, -2.0, 3.0), surfs, R * (1 + 1e-3))
    assert bad.max_error > 1e-4


@needs_ocp
def test_analytic_distances_agree_with_occt_projection():
    from OCP.Geom import Geom_ConicalSurface, Geom_CylindricalSurface
    from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
    from OCP.gp import gp_Ax3, gp_Dir, gp_Pnt

    rng = np.random.default_rng(5)
    cone = Analytic.from_json(CONFIGURATIONS[0].surfaces[1])
    d = cone.data
    c0, rho0 = cone.axial_frame(0.0)
    occ_cone = Geom_ConicalSurface(gp_Ax3(gp_Pnt(*c0), gp_Dir(*d["axis"])), math.asin(d["sin"]), rho0)
    cyl = Analytic.from_json(CONFIGURATIONS[2].surfaces[1])
    occ_cyl = Geom_CylindricalSurface(gp_Ax3(gp_Pnt(*cyl.data["point"]), gp_Dir(*cyl.data["axis"])), 3.0)
    assert cyl.kind == "cylinder" and cone.kind == "cone"
    assert abs(d["sin"] - 5 / 13) < 1e-15 and np.allclose(d["apex"], [0, 0, 8])
    for S, G in ((cone, occ_cone), (cyl, occ_cyl)):
        pts = rng.uniform(-4, 4, (40, 3)) + np.array([0, 0, 2])
        ours = S.distance(pts)
        for p, mine in zip(pts, ours):
            proj = GeomAPI_ProjectPointOnSurf(gp_Pnt(*p), G)
            assert proj.NbPoints() > 0
            assert abs(proj.LowerDistance() - mine) < 1e-9, (p, mine, proj.LowerDistance())


@needs_ocp
def test_occt_solids_have_the_blend_edges():
    for conf in CONFIGURATIONS:
        surfs = [Analytic.from_json(s) for s in conf.surfaces]
        edges = blend_edges(build_solid(conf, surfs), surfs)
        assert edges, conf.name


@needs_ocp
def test_bench_rows_one_run():
    res = bench_occt_fillet(0)  # the warm-up runs only: no timing is asserted
    assert res.case == "occt-fillet" and "occt-fillet" in cases()
    rows = {r["case"]: r for r in res.rows}
    assert list(rows) == [c.name for c in CONFIGURATIONS]
    assert {"plane/cone tilted", "plane/cone coaxial", "plane/cylinder tilted", "cylinder/cylinder T-junction"} <= set(
        rows
    )
    assert any(n.startswith("cone/cone") for n in rows)
    for conf in CONFIGURATIONS:
        row = rows[conf.name]
        o, s = row["occt"], row["symgeom"]
        assert o["status"] == "ok" and s["status"] == "ok", (conf.name, o.get("reason"), s.get("reason"))
        R = float(Fraction(conf.radius))
        for part in (o, s):
            assert math.isfinite(part["error"]) and part["error"] < 0.05 * R, (conf.name, part)
            assert part["measure"]["points"] == part["faces"] * 21 * 21 - part["measure"]["undefined_normals"]
            side = part["measure"]["centres_not_outside_solid"]  # the balls roll outside the fused solid
            assert side["classified"] > 0 and side["inside"] == 0, (conf.name, side)
            assert part["time"]["runs"] == 1 and part["time"]["median_ms"] > 0
        assert s["error_step"] is not None and math.isfinite(s["error_step"])
        if conf.symgeom == "exact":
            # the exact blend, rounded once to doubles: a few ulps of the coordinates (BREP), 13 digits (STEP)
            assert s["error"] < 1e-11 and s["error_step"] < 1e-9, (conf.name, s)
            assert "whole blend" in s["route"] and s["export"]["free_wires_closed"]
        else:
            assert "marched" in s["route"] and s["error"] < 1e-6
    # the coaxial cone is the one case OCCT fillets exactly (a torus)
    assert rows["plane/cone coaxial"]["occt"]["types"] == {"Torus": 1}
    assert rows["plane/cone coaxial"]["occt"]["error"] < 1e-12
    assert rows["plane/cone tilted"]["occt"]["error"] > 1e3 * rows["plane/cone tilted"]["symgeom"]["error"]
    d = json.loads(json.dumps(res.to_json()))
    assert len(d["rows"]) == len(CONFIGURATIONS) and d["timings"]
    assert any(k.startswith("symgeom time / OCCT time") for k in d["ratios"])


def test_skipped_without_ocp(monkeypatch):
    for name in [m for m in sys.modules if m == "OCP" or m.startswith("OCP.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "OCP", None)  # import OCP now raises ImportError
    assert not have_ocp()
    res = bench_occt_fillet(1)
    assert [r["case"] for r in res.rows] == [c.name for c in CONFIGURATIONS]
    assert all("needs the cad extra" in r["skipped"] and "symgeom[cad]" in r["skipped"] for r in res.rows)
    assert res.timings == [] and "needs the cad extra" in res.notes[0]
    json.dumps(res.to_json())
