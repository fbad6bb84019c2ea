"""``symgeom import`` and symgeom.cad.reading/rationals: OCCT files back to exact symgeom JSON; the round trip gives
the exact object back (within the reported perturbation; exactly for double-exact data), analytic faces come back
as oriented Laguerre surfaces whose normals are the faces' normals (issue 14, item 6)."""

from __future__ import annotations

import json
import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from flint import fmpq

from symgeom import io
from symgeom.bezier import BezierSurface
from symgeom.bspline import BSplineSurface
from symgeom.cad.exporting import export_geometry
from symgeom.cad.files import read_shape, write_shape
from symgeom.cad.reading import import_shape
from symgeom.cli.main import main
from symgeom.exact.coerce import simplest_rational
from symgeom.exact.field import exact
from symgeom.laguerre.minkowski import OrientedSphere
from symgeom.laguerre.surfaces import Cone, quadric_from_json
from symgeom.patchset import SurfaceSet, prepare_for_export

from .helpers import faces_of

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def _import(path, tmp_path, *extra) -> dict:
    out = tmp_path / (Path(path).stem + ".json")
    assert main(["import", "--input", str(path), "-o", str(out), *extra]) == 0
    return json.loads(out.read_text())


def test_simplest_rational_is_simplest_and_within():
    rng = np.random.default_rng(5)
    for x in rng.normal(size=200) * 10:
        for tol in (1e-12, 1e-6, 1e-3):
            q = simplest_rational(float(x), tol)
            fq = Fraction(int(q.p), int(q.q))
            assert abs(fq - Fraction(float(x))) <= Fraction(tol)
            # nothing with a smaller denominator is within the tolerance
            for d in range(1, min(int(q.q), 200)):
                n = round(Fraction(float(x)) * d)
                assert abs(Fraction(n, d) - Fraction(float(x))) > Fraction(tol)
    assert simplest_rational(0.0, 1e-12) == 0 and simplest_rational(1e-13, 1e-12) == 0
    assert simplest_rational(2**-1074, 0) == fmpq(1, 2**1074)


def test_double_exact_surface_comes_back_exactly(tmp_path):
    S = io.load(EXAMPLES / "surface.json")  # dyadic control points: exact doubles
    export_geometry(S, tmp_path / "s.brep", "brep", prepare=False)
    for extra in ((), ("--exact-doubles",)):
        doc = _import(tmp_path / "s.brep", tmp_path, *extra)
        assert doc["type"] == "surface-set" and doc["report"]["max_perturbation"] == 0.0
        back = io.from_dict(doc)
        assert isinstance(back, SurfaceSet) and back.patches[0].equals(S)
        assert back.patches[0].points == S.points


def test_small_rationals_come_back_exactly_within_the_tolerance(tmp_path):
    """1/3, 2/7 ... are not doubles; the simplest rational within 1e-12 of their double is the number itself."""
    net = [[[1, fmpq(1, 3), 0, 0], [2, 1, fmpq(4, 7), 1]], [[fmpq(3, 2), 1, 1, fmpq(1, 5)], [1, 1, 1, fmpq(2, 9)]]]
    S = BezierSurface(net, rational=True)
    export_geometry(S, tmp_path / "r.step", "step", prepare=False)
    doc = _import(tmp_path / "r.step", tmp_path)
    rep = doc["report"]
    assert 0 < rep["max_perturbation"] < 1e-16 and rep["rational_tolerance"] == 1e-12
    back = io.from_dict(doc).patches[0]
    assert back.rational and back.points == S.points  # the weight points themselves, exactly
    # --exact-doubles: the doubles' exact values, within a rounding of the exact ones
    ex = io.from_dict(_import(tmp_path / "r.step", tmp_path, "--exact-doubles")).patches[0]
    assert ex.points != S.points
    w = ex.points[0][0][0]
    assert w == 1 and abs(float(ex.points[0][0][1] - fmpq(1, 3))) < 1e-16


def test_bspline_and_curve_round_trip(tmp_path):
    pts = [[[i, j, (i * j) % 3, 1 + (i + j) % 2] for j in range(4)] for i in range(5)]
    wpts = [[[p[3], p[3] * p[0], p[3] * p[1], p[3] * p[2]] for p in row] for row in pts]
    S = BSplineSurface((3, 2), ([0, 0, 0, 0, "1/2", 1, 1, 1, 1], [0, 0, 0, "1/4", 1, 1, 1]), wpts, True)
    export_geometry(S, tmp_path / "b.iges", "iges", prepare=False)
    back = io.from_dict(_import(tmp_path / "b.iges", tmp_path)).patches[0]
    assert isinstance(back, BSplineSurface) and list(back.knots_u) == list(S.knots_u)
    assert back.points == S.points
    q = io.load(EXAMPLES / "quarter-circle.json")
    export_geometry(q, tmp_path / "q.brep", "brep")
    d = _import(tmp_path / "q.brep", tmp_path)
    assert d["type"] == "bezier-curve" and io.from_dict(d).points == [[*p, 0] for p in q.points]  # 2-D: z = 0


def test_prepared_blend_round_trip_within_the_reported_perturbation(tmp_path):
    assert main(["blend", "--spec", str(EXAMPLES / "blend-plane-cone.json"), "-o", str(tmp_path / "b.json")]) == 0
    obj = io.load(tmp_path / "b.json")
    P = prepare_for_export(obj)
    export_geometry(obj, tmp_path / "b.step", "step")
    doc = _import(tmp_path / "b.step", tmp_path)
    rep = doc["report"]
    # STEP holds Bezier patches as single-span B-splines; they come back as the Bezier surfaces
    assert all(p["type"] == "bezier-surface" for p in doc["patches"])
    assert doc["type"] == "surface-set" and rep["faces"] == 2 and rep["face_types"] == {"bspline": 2}
    assert 0 < rep["max_perturbation"] <= 1e-12
    back = io.from_dict(doc).patches
    for t in ("1/3", "3/4"):
        vals = [[float(x) for x in B(t, "1/2")] for B in back]
        for E in P.patches:
            e = [float(x) for x in E(t, "1/2")]
            best = min(max(abs(a - b) for a, b in zip(v, e)) for v in vals)
            assert best < 1e-11
    exact_doc = _import(tmp_path / "b.step", tmp_path, "--exact-doubles")
    assert exact_doc["report"]["max_perturbation"] == 0.0 and exact_doc["report"]["exact_doubles"]


def _face_normals(face, k=3):
    """(point, unit normal) samples of a face, the normal oriented as the face (BRepGProp_Face)."""
    from OCP.BRepGProp import BRepGProp_Face
    from OCP.BRepTools import BRepTools
    from OCP.gp import gp_Pnt, gp_Vec

    u0, u1, v0, v1 = BRepTools.UVBounds_s(face)
    g = BRepGProp_Face(face)
    out = []
    for s in np.linspace(0.2, 0.8, k):
        for t in np.linspace(0.2, 0.8, k):
            p, n = gp_Pnt(), gp_Vec()
            g.Normal(u0 + s * (u1 - u0), v0 + t * (v1 - v0), p, n)
            nn = np.array([n.X(), n.Y(), n.Z()])
            out.append((np.array([p.X(), p.Y(), p.Z()]), nn / np.linalg.norm(nn)))
    return out


def _laguerre_normal(surface, p):
    """The oriented normal of a Laguerre surface at (a double point near) p, numerically."""
    q = [exact(f"{Fraction(x).numerator}/{Fraction(x).denominator}") for x in p]
    if isinstance(surface, Cone):
        s = surface.tangent_sphere(OrientedSphere(q, 0), check=False)
        c, r = np.array([float(x) for x in s.center]), float(s.radius)
    elif surface.kind == "sphere":
        c, r = np.array([float(x) for x in surface.sphere.center]), float(surface.sphere.radius)
    else:
        return np.array([float(x) for x in surface.normal])
    return (c - p) / r


def _solids():
    from OCP.BRepPrimAPI import (
        BRepPrimAPI_MakeBox,
        BRepPrimAPI_MakeCone,
        BRepPrimAPI_MakeCylinder,
        BRepPrimAPI_MakeSphere,
        BRepPrimAPI_MakeTorus,
    )
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    ax = gp_Ax2(gp_Pnt(1.0, -2.0, 0.5), gp_Dir(0.0, 0.6, 0.8))
    return {
        "box": BRepPrimAPI_MakeBox(gp_Pnt(0.5, 0.25, -1.0), 1.0, 2.0, 3.0).Shape(),
        "cylinder": BRepPrimAPI_MakeCylinder(ax, 1.5, 2.0).Shape(),
        "cone": BRepPrimAPI_MakeCone(ax, 2.0, 0.5, 3.0).Shape(),
        "sphere": BRepPrimAPI_MakeSphere(gp_Pnt(1.0, 2.0, 3.0), 2.5).Shape(),
        "torus": BRepPrimAPI_MakeTorus(ax, 3.0, 1.0).Shape(),
    }


@pytest.mark.parametrize("name", ["box", "cylinder", "cone", "sphere", "torus"])
def test_analytic_faces_are_oriented_laguerre_surfaces(name, tmp_path):
    shape = _solids()[name]
    write_shape(shape, tmp_path / f"{name}.brep", "brep")
    doc = import_shape(read_shape(tmp_path / f"{name}.brep"))
    assert doc["type"] == "cad-import" and doc["report"]["unsupported_faces"] == []
    faces = faces_of(read_shape(tmp_path / f"{name}.brep"))
    assert len(faces) == len(doc["faces"])
    seen = set()
    for f, entry in zip(faces, doc["faces"]):
        d = entry["surface"]
        seen.add(d["type"])
        if d["type"] == "torus":
            c = np.array([float(Fraction(x)) for x in d["center"]])
            z = np.array([float(Fraction(x)) for x in d["axis"]])
            R = float(Fraction(d["major_radius"]))
            for p, n in _face_normals(f):
                w = p - c - np.dot(p - c, z) * z
                tube = c + R * w / np.linalg.norm(w)
                sign = 1 if d["normals"] == "outward" else -1
                assert np.allclose(sign * (p - tube) / np.linalg.norm(p - tube), n, atol=1e-9)
            continue
        if d["type"] == "plane" and not d["unit_exact"]:
            continue  # a normal that is not exactly unit is kept as read; quadric_from_json needs n . n = 1
        surf = quadric_from_json(d)
        for p, n in _face_normals(f):
            assert np.allclose(_laguerre_normal(surf, p), n, atol=1e-9), (name, d["type"])
    expected = {"box": {"plane"}, "cylinder": {"plane", "cylinder"}, "cone": {"plane", "cone"}}
    assert seen == expected.get(name, seen)
    assert name not in ("sphere", "torus") or name in seen


def test_tilted_plane_normals_are_kept_as_read(tmp_path):
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
    from OCP.gp import gp_Dir, gp_Pln, gp_Pnt

    f = BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(1.0, 2.0, 3.0), gp_Dir(1.0, 1.0, 1.0)), -1.0, 1.0, -1.0, 1.0).Face()
    write_shape(f, tmp_path / "p.brep", "brep")
    d = import_shape(read_shape(tmp_path / "p.brep"))["faces"][0]["surface"]
    n = [Fraction(x) for x in d["normal"]]
    assert d["type"] == "plane" and not d["unit_exact"]
    assert all(abs(float(x) - 1 / math.sqrt(3)) < 1e-12 for x in n)
    assert Fraction(d["offset"]) == sum(a * b for a, b in zip(n, (1, 2, 3)))


def test_free_standing_line_and_circle_edges(tmp_path):
    from OCP.BRep import BRep_Builder
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    from OCP.gp import gp_Ax2, gp_Circ, gp_Dir, gp_Pnt
    from OCP.TopoDS import TopoDS_Compound

    comp = TopoDS_Compound()
    b = BRep_Builder()
    b.MakeCompound(comp)
    b.Add(comp, BRepBuilderAPI_MakeEdge(gp_Pnt(0.0, 0.0, 0.0), gp_Pnt(1.0, 2.0, 2.0)).Edge())
    circ = gp_Circ(gp_Ax2(gp_Pnt(1.0, 1.0, 0.5), gp_Dir(0.0, 0.0, 1.0)), 0.75)
    b.Add(comp, BRepBuilderAPI_MakeEdge(circ).Edge())
    write_shape(comp, tmp_path / "e.brep", "brep")
    doc = _import(tmp_path / "e.brep", tmp_path)
    assert doc["type"] == "cad-import" and doc["report"]["edges_without_face"] == 2
    kinds = {e["type"]: e for e in doc["edges"]}
    line, circle = kinds["line"], kinds["circle"]
    assert [Fraction(x) for x in line["direction"]] == [Fraction(1, 3), Fraction(2, 3), Fraction(2, 3)]
    assert [Fraction(x) for x in line["range"]] == [0, 3]
    assert circle["center"] == ["1", "1", "1/2"] and circle["radius"] == "3/4" and circle["axis"] == ["0", "0", "1"]


def test_import_units_follow_the_file(tmp_path, capsys):
    S = io.load(EXAMPLES / "surface.json")
    assert (
        main(["export", "--input", str(EXAMPLES / "surface.json"), "-o", str(tmp_path / "s.step"), "--units", "in"])
        == 0
    )
    same = io.from_dict(_import(tmp_path / "s.step", tmp_path, "--units", "in")).patches[0]
    assert same.points == S.points
    mm = io.from_dict(_import(tmp_path / "s.step", tmp_path)).patches[0]
    for p, q in zip(mm.points[1], S.points[1]):
        assert all(abs(float(a) - 25.4 * float(b)) < 1e-12 for a, b in zip(p, q))
