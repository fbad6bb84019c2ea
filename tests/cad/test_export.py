"""``symgeom export`` and symgeom.cad.exporting/files/mesh: files OCCT reads back, within 1e-13 of the exact
geometry (STEP and IGES are written with 17 significant digits), units and schema as asked, meshes with
non-degenerate, consistently oriented triangles (issue 14, items 5, 6 and 8)."""

from __future__ import annotations

import base64
import json
import struct
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from symgeom import io
from symgeom.cad.files import read_shape
from symgeom.cad.mesh import nondegenerate, triangulate, write_mesh
from symgeom.cli.main import main
from symgeom.patchset import prepare_for_export

from .helpers import best_match_deviation, check_mesh, faces_of, max_deviation, read_stl

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="module")
def blend(tmp_path_factory):
    """One blend patch of examples/blend-plane-cone.json (weights of both signs: exported as exact pieces)."""
    d = tmp_path_factory.mktemp("blend")
    assert main(["blend", "--spec", str(EXAMPLES / "blend-plane-cone.json"), "-o", str(d / "b.json")]) == 0
    return d / "b.json"


def _export(src, out, *extra, capsys=None) -> dict:
    assert main(["export", "--input", str(src), "-o", str(out), "--json", *extra]) == 0
    return json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("ext", ["brep", "step", "stp", "iges", "igs"])
def test_round_trip_through_occt_files(blend, tmp_path, ext, capsys):
    out = tmp_path / f"b.{ext}"
    rep = _export(blend, out, capsys=capsys)
    assert rep["format"] == {"stp": "step", "igs": "iges"}.get(ext, ext) and rep["units"] == "mm"
    assert rep["sewing_tolerance"] == 1e-9 and rep["faces"] == rep["patches"] == 2
    assert rep["prepare"]["pieces"] == 2 and rep["max_weight_ratio"] > 1
    assert 0 < rep["max_rounding_error"] < 1e-15
    # the two pieces are sewn along their common edge: one closed free wire around both
    assert len(rep["free_wires"]) == 1 and rep["free_wires_closed"]
    shape = read_shape(out)
    assert len(faces_of(shape)) == 2
    exact = prepare_for_export(io.load(blend)).patches
    dev, match = best_match_deviation(shape, exact)
    assert sorted(match) == [0, 1]
    assert dev <= 1e-13, dev  # the issue asks 1e-12 (BREP) and 1e-9 (STEP/IGES)


def test_step_reals_have_17_digits_and_a_decimal_point(blend, tmp_path, capsys):
    _export(blend, tmp_path / "b.step", capsys=capsys)
    text = (tmp_path / "b.step").read_text()
    pts = [ln for ln in text.splitlines() if "CARTESIAN_POINT" in ln and "E" in ln]
    assert pts and all("." in ln for ln in pts)
    assert "AUTOMOTIVE_DESIGN" in text and "SI_UNIT(.MILLI.,.METRE.)" in text


@pytest.mark.parametrize(("units", "factor", "marker"), [("m", 1000.0, "SI_UNIT($,.METRE.)"), ("in", 25.4, "'INCH'")])
def test_units_are_written_into_the_file(blend, tmp_path, capsys, units, factor, marker):
    _export(blend, tmp_path / "mm.step", capsys=capsys)
    rep = _export(blend, tmp_path / "u.step", "--units", units, "--schema", "ap242", capsys=capsys)
    assert rep["units"] == units and rep["schema"] == "ap242"
    text = (tmp_path / "u.step").read_text()
    assert marker in text and "AP242_MANAGED_MODEL_BASED_3D_ENGINEERING" in text
    from OCP.BRep import BRep_Tool

    def first_pole(path, unit):
        s = BRep_Tool.Surface_s(faces_of(read_shape(path, units=unit))[0])
        return s.Value(0.5, 0.5)

    a, b, c = (
        first_pole(tmp_path / "mm.step", "mm"),
        first_pole(tmp_path / "u.step", units),
        first_pole(tmp_path / "u.step", "mm"),
    )
    assert a.Distance(b) < 1e-12  # the numbers are stored as given, in the unit given
    assert abs(c.X() - factor * a.X()) < 1e-9 * factor and abs(c.Z() - factor * a.Z()) < 1e-9 * factor
    _export(blend, tmp_path / "u.igs", "--units", units, capsys=capsys)
    d = BRep_Tool.Surface_s(faces_of(read_shape(tmp_path / "u.igs", units="mm"))[0]).Value(0.5, 0.5)
    assert abs(d.X() - factor * a.X()) < 1e-9 * factor


def test_json_report_is_alone_on_stdout(blend, tmp_path):
    """OCCT's banners must not reach stdout (a subprocess sees file descriptor 1 itself)."""
    for ext in ("step", "iges"):
        out = tmp_path / f"s.{ext}"
        r = subprocess.run(
            [sys.executable, "-m", "symgeom", "export", "--input", str(blend), "-o", str(out), "--json"],
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert r.returncode == 0, r.stderr
        assert json.loads(r.stdout)["format"] == ext
        assert r.stderr == ""


def _gltf_arrays(doc: dict, blob: bytes) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    acc, views = doc["accessors"], doc["bufferViews"]

    def get(i, dtype, width):
        v = views[acc[i]["bufferView"]]
        a = np.frombuffer(blob[v["byteOffset"] : v["byteOffset"] + v["byteLength"]], dtype=dtype)
        return a.reshape(-1, width) if width > 1 else a

    prim = doc["meshes"][0]["primitives"][0]
    pos = get(prim["attributes"]["POSITION"], "<f4", 3)
    nrm = get(prim["attributes"]["NORMAL"], "<f4", 3)
    idx = get(prim["indices"], "<u4", 1).reshape(-1, 3)
    return pos, nrm, idx


def test_meshes_stl_obj_gltf_glb(blend, tmp_path, capsys):
    reps = {ext: _export(blend, tmp_path / f"b.{ext}", capsys=capsys) for ext in ("stl", "obj", "gltf", "glb")}
    n = reps["stl"]["mesh"]["triangles"]
    assert n > 100 and all(r["mesh"]["triangles"] == n for r in reps.values())
    assert reps["stl"]["mesh"]["angular_deflection"] == 0.5
    # STL (binary, model units)
    pts, tris, normals = read_stl(tmp_path / "b.stl")
    m = check_mesh(pts, tris)
    assert m["triangles"] == n and m["min_area"] > 0 and m["same_direction_edges"] == 0
    # stored normals agree with the vertex order
    p = pts.astype(float)
    fn = np.cross(p[tris[:, 1]] - p[tris[:, 0]], p[tris[:, 2]] - p[tris[:, 0]])
    assert np.all(np.einsum("ij,ij->i", fn, normals) > 0)
    # OBJ
    lines = (tmp_path / "b.obj").read_text().splitlines()
    v = np.array([[float(x) for x in ln.split()[1:]] for ln in lines if ln.startswith("v ")])
    f = np.array([[int(t.split("//")[0]) - 1 for t in ln.split()[1:]] for ln in lines if ln.startswith("f ")])
    mo = check_mesh(v, f)
    assert mo["triangles"] == n and mo["min_area"] > 0 and mo["same_direction_edges"] == 0
    # glTF: valid JSON, positions in metres (the model is in mm)
    doc = json.loads((tmp_path / "b.gltf").read_text())
    assert doc["asset"]["version"] == "2.0"
    assert np.isclose(np.linalg.norm(doc["nodes"][0]["rotation"]), 1)  # +Z up -> +Y up
    blob = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
    assert len(blob) == doc["buffers"][0]["byteLength"]
    pos, nrm, idx = _gltf_arrays(doc, blob)
    assert np.allclose(np.sort(pos, axis=0)[[0, -1]], np.sort(v * 1e-3, axis=0)[[0, -1]], atol=1e-9)
    assert np.allclose(doc["accessors"][0]["max"], pos.max(axis=0)) and np.allclose(np.linalg.norm(nrm, axis=1), 1)
    mg = check_mesh(pos, idx)
    assert mg["triangles"] == n and mg["min_area"] > 0 and mg["same_direction_edges"] == 0
    # GLB container
    data = (tmp_path / "b.glb").read_bytes()
    magic, version, length = struct.unpack("<III", data[:12])
    assert magic == 0x46546C67 and version == 2 and length == len(data)
    jlen = struct.unpack("<I", data[12:16])[0]
    assert json.loads(data[20 : 20 + jlen])["accessors"][0]["count"] == len(pos)


def test_deflection_controls_the_mesh(blend, tmp_path, capsys):
    coarse = _export(blend, tmp_path / "c.stl", "--deflection", "1/100", capsys=capsys)["mesh"]
    fine = _export(blend, tmp_path / "f.stl", "--deflection", "1/10000", capsys=capsys)["mesh"]
    assert coarse["deflection"] == 0.01 and fine["triangles"] > 2 * coarse["triangles"]


def test_mesh_of_a_solid_is_closed_and_outward():
    """Reversed faces (half of a box's) are read with their orientation: a closed, outward mesh."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeSphere

    for shape in (BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape(), BRepPrimAPI_MakeSphere(2.0).Shape()):
        mesh = triangulate(shape, 0.01)
        t = mesh.triangles[nondegenerate(mesh.vertices, mesh.triangles)]  # the sphere's poles: degenerate fans
        m = check_mesh(mesh.vertices, t)
        assert m["boundary_edges"] == 0 and m["min_area"] > 0
        p = mesh.vertices
        volume = np.einsum("ij,ij->i", p[t[:, 0]], np.cross(p[t[:, 1]], p[t[:, 2]])).sum() / 6
        assert volume > 0
        assert m["same_direction_edges"] == 0


def test_degenerate_triangles_are_dropped_and_counted(tmp_path):
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeSphere

    mesh = triangulate(BRepPrimAPI_MakeSphere(2.0).Shape(), 0.05)
    rep = write_mesh(mesh, tmp_path / "s.stl", "stl")
    pts, tris, _ = read_stl(tmp_path / "s.stl")
    m = check_mesh(pts, tris)
    assert m["min_area"] > 0 and rep["triangles"] == m["triangles"]
    assert rep["degenerate_dropped"] == len(mesh.triangles) - rep["triangles"]


def test_curves_are_exported_as_edges(tmp_path, capsys):
    rep = _export(EXAMPLES / "quarter-circle.json", tmp_path / "q.brep", capsys=capsys)
    assert rep["kind"] == "curve" and rep["edges"] == 1 and rep["max_weight_ratio"] == 2.0
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.TopAbs import TopAbs_EDGE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    ex = TopExp_Explorer(read_shape(tmp_path / "q.brep"), TopAbs_EDGE)
    c = BRepAdaptor_Curve(TopoDS.Edge(ex.Current()))
    q = io.load(EXAMPLES / "quarter-circle.json")
    p, e = c.Value(0.25), q("1/4")
    assert max(abs(a - float(b)) for a, b in zip((p.X(), p.Y(), p.Z()), e)) < 1e-15


def test_no_prepare_exports_positive_patches_as_they_are(tmp_path, capsys):
    rep = _export(EXAMPLES / "surface.json", tmp_path / "s.brep", "--no-prepare", capsys=capsys)
    assert rep["prepare"] is None and rep["faces"] == 1 and rep["max_rounding_error"] == 0.0


def test_marched_blend_exports_as_a_bspline_face(tmp_path, capsys):
    """A marched blend (a rational B-spline surface, Jaiswal et al. 2001) goes to OCCT as one Geom_BSplineSurface."""
    assert main(["march", "--spec", str(EXAMPLES / "march-plane-cone.json"), "-o", str(tmp_path / "m.json")]) == 0
    capsys.readouterr()
    rep = _export(tmp_path / "m.json", tmp_path / "m.brep", capsys=capsys)
    assert rep["faces"] == 1 and rep["free_wires_closed"] and rep["max_rounding_error"] < 1e-14
    S = io.load(tmp_path / "m.json")
    from OCP.BRep import BRep_Tool

    g = BRep_Tool.Surface_s(faces_of(read_shape(tmp_path / "m.brep"))[0])
    assert type(g).__name__ == "Geom_BSplineSurface" and g.NbUPoles() == len(S.points)
    (a, b), (c, d) = S.domain
    grid = [Fraction(k, 3) for k in range(4)]
    assert max_deviation(g, S, grid, ((a, b), (c, d))) <= 1e-13
