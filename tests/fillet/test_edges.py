"""The edge table and ``symgeom fillet`` (issue 15, items 1 and 9): OCCT's MapShapes numbering, face types,
convex and concave edges, seams, degenerate and tangent edges, whether symgeom rounds an edge exactly; the CLI's
``--list-edges`` (text and JSON), its hand-off to the rounding, and hostile input (every mistake exits 2 with one
line naming the option)."""

from __future__ import annotations

import json
import subprocess
import sys
import types
from pathlib import Path

import pytest

from symgeom.cad.files import read_shape
from symgeom.cli.main import main
from symgeom.errors import InputError
from symgeom.fillet.edges import EdgeInfo, edge_by_number, edge_table
from tests.cli.inprocess import refused_fd
from tests.fillet import solids

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("fillet-edges")
    paths = solids.write_all(d)
    paths["seam"] = next(e.number for e in edge_table(read_shape(paths["cone-tilted"], "step")) if e.seam)
    (d / "folder").mkdir()
    (d / "junk.step").write_text("ISO-10303-21;\nnot a STEP file\n")
    return d, paths


def _rings(table: list[EdgeInfo]) -> dict[float, EdgeInfo]:
    """The closed non-seam edges by the height of their middle point (rounded to 1e-6)."""
    return {round(e.point[2], 6): e for e in table if e.closed and not e.seam and not e.degenerate}


def test_a_box_has_twelve_convex_exact_plane_plane_edges():
    table = edge_table(solids.box())
    assert [e.number for e in table] == list(range(1, 13))
    assert all(e.face_types == ("plane", "plane") and e.convexity == "convex" for e in table)
    assert all(e.blend and not e.exact and "open edge" in e.reason and not e.closed and not e.seam for e in table)
    assert sorted(e.length for e in table) == [5.0] * 4 + [10.0] * 8


def test_a_reversed_box_has_concave_edges():
    # the same box with its faces' orientation flipped (a cavity): every edge turns concave
    table = edge_table(solids.box().Reversed())
    assert {e.convexity for e in table} == {"concave"}


@pytest.mark.parametrize("tilt", [0.0, 10.0])
def test_the_cone_hole_rings_are_closed_convex_plane_cone_edges(tilt):
    table = edge_table(solids.box_with_cone(tilt))
    assert len(table) == 15
    rings = _rings(table)
    assert set(rings) == {0.0, 5.0}
    for e in rings.values():
        assert sorted(e.face_types) == ["cone", "plane"]
        assert e.convexity == "convex" and e.closed and e.exact, e
    (seam,) = [e for e in table if e.seam]
    assert seam.face_types == ("cone",) and seam.convexity == "seam" and not seam.exact and "seam" in seam.reason
    assert sum(e.convexity == "convex" and e.face_types == ("plane", "plane") for e in table) == 12
    # the numbers the test helper finds are the table's
    assert sorted(n for n, _ in solids.ring_edges(solids.box_with_cone(tilt))) == sorted(
        e.number for e in rings.values()
    )


@pytest.mark.parametrize("tilt", [0.0, 10.0])
def test_a_fused_cone_meets_the_top_face_in_a_concave_ring(tilt):
    table = edge_table(solids.box_with_cone(tilt, hole=False))
    rings = _rings(table)
    assert rings[5.0].convexity == "concave" and sorted(rings[5.0].face_types) == ["cone", "plane"]
    assert rings[5.0].exact
    (top,) = [e for z, e in rings.items() if z > 7]
    assert top.convexity == "convex"


def test_a_boss_ring_is_concave_and_a_hole_ring_convex():
    boss = _rings(edge_table(solids.box_with_boss()))
    assert boss[5.0].convexity == "concave" and boss[8.0].convexity == "convex"
    assert all(sorted(e.face_types) == ["cylinder", "plane"] and e.exact for e in boss.values())
    hole = _rings(edge_table(solids.box_with_cylinder()))
    assert {z: e.convexity for z, e in hole.items()} == {0.0: "convex", 5.0: "convex"}
    assert all(abs(e.length - 4 * 3.141592653589793) < 1e-9 for e in hole.values())
    (seam,) = [e for e in edge_table(solids.box_with_cylinder()) if e.seam]
    assert seam.face_types == ("cylinder",) and not seam.exact


def test_tangent_degenerate_and_bspline_edges_are_not_exact():
    from OCP.BRepBuilderAPI import BRepBuilderAPI_NurbsConvert
    from OCP.BRepFilletAPI import BRepFilletAPI_MakeFillet
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeSphere

    b = solids.box()
    mf = BRepFilletAPI_MakeFillet(b)
    mf.Add(1.0, edge_by_number(b, 1))
    mf.Build()
    tangent = [e for e in edge_table(mf.Shape()) if e.convexity == "tangent"]
    assert len(tangent) == 2 and all(not e.exact and "tangent" in e.reason for e in tangent)
    assert all(sorted(e.face_types) == ["cylinder", "plane"] for e in tangent)
    sphere = edge_table(BRepPrimAPI_MakeSphere(1.0).Shape())
    assert [e.convexity for e in sphere] == ["degenerate", "seam", "degenerate"]
    assert all(not e.exact and e.length == 0 for e in sphere if e.degenerate)
    nurbs = edge_table(BRepBuilderAPI_NurbsConvert(b).Shape())
    assert len(nurbs) == 12
    assert all(e.face_types == ("bspline", "bspline") and not e.exact and "B-spline" in e.reason for e in nurbs)
    assert all(e.convexity == "convex" for e in nurbs)


def test_perpendicular_cylinders_meet_in_an_edge_with_no_rational_blend():
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Fuse
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    a = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -5), gp_Dir(0, 0, 1)), 2.0, 10.0).Shape()
    b = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-5, 0, 0), gp_Dir(1, 0, 0)), 1.0, 10.0).Shape()
    cc = [e for e in edge_table(BRepAlgoAPI_Fuse(a, b).Shape()) if e.face_types == ("cylinder", "cylinder")]
    assert cc and all(e.convexity == "concave" and not e.exact and "no rational blend" in e.reason for e in cc)


def test_the_numbering_is_mapshapes_order_and_edge_by_number_agrees():
    shape = solids.box_with_cone(10.0)
    table = edge_table(shape)
    for e in table:
        edge = edge_by_number(shape, e.number)
        from OCP.BRepAdaptor import BRepAdaptor_Curve

        c = BRepAdaptor_Curve(edge)
        p = c.Value((c.FirstParameter() + c.LastParameter()) / 2)
        assert (p.X(), p.Y(), p.Z()) == e.point
    for bad in (0, 16, -1, True, "3"):
        with pytest.raises(InputError, match="numbered 1 to 15"):
            edge_by_number(shape, bad)


def test_a_compound_of_two_boxes_is_numbered_over_the_whole_shape():
    from OCP.BRep import BRep_Builder
    from OCP.gp import gp_Trsf, gp_Vec
    from OCP.TopLoc import TopLoc_Location
    from OCP.TopoDS import TopoDS_Compound

    compound = TopoDS_Compound()
    builder = BRep_Builder()
    builder.MakeCompound(compound)
    t = gp_Trsf()
    t.SetTranslation(gp_Vec(20, 0, 0))
    builder.Add(compound, solids.box())
    builder.Add(compound, solids.box().Moved(TopLoc_Location(t)))
    table = edge_table(compound)
    assert [e.number for e in table] == list(range(1, 25))
    assert sum(e.point[0] >= 20 for e in table) == 12


def test_the_table_read_back_from_step_has_the_same_rows(files):
    _, paths = files
    for name in ("cone-tilted", "boss"):
        back = edge_table(read_shape(paths[name], "step"))
        here = edge_table(solids.SOLIDS[name]())

        def key(e):
            return (sorted(e.face_types), e.convexity, round(e.length, 6), e.closed, e.exact)

        assert sorted(map(key, back)) == sorted(map(key, here))


def test_list_edges_text(files, capfd):
    _, paths = files
    capfd.readouterr()
    assert main(["fillet", "--input", str(paths["cone-tilted"]), "--list-edges"]) == 0
    out, err = capfd.readouterr()
    lines = out.splitlines()
    assert err == "" and lines[0].startswith("cone-tilted.step: 15 edges (numbered as OCCT's TopExp::MapShapes")
    assert lines[1].split()[:3] == ["edge", "faces", "convexity"] and len(lines) == 17
    table = edge_table(read_shape(paths["cone-tilted"], "step"))
    for e, line in zip(table, lines[2:]):
        cells = line.split()
        assert int(cells[0]) == e.number and cells[1] == "/".join(e.face_types) and cells[2] == e.convexity
        assert abs(float(cells[3]) - e.length) <= 1e-5 * e.length
        assert line.endswith(" yes") == e.exact
    assert sum("plane/cone" in x or "cone/plane" in x for x in lines) == 2
    assert any("seam" in x and "no: the seam of a cone face" in x for x in lines)


def test_list_edges_json(files, capfd):
    _, paths = files
    capfd.readouterr()
    assert main(["fillet", "--input", str(paths["boss"]), "--list-edges", "--json", "--units", "m"]) == 0
    doc = json.loads(capfd.readouterr().out)
    assert doc["format"] == "step" and doc["units"] == "m" and len(doc["edges"]) == 15
    keys = {
        "number",
        "face_types",
        "convexity",
        "length",
        "point",
        "closed",
        "seam",
        "degenerate",
        "exact",
        "reason",
        "blend",
    }
    assert all(set(e) == keys for e in doc["edges"])
    concave = [e for e in doc["edges"] if e["convexity"] == "concave"]
    assert len(concave) == 1 and sorted(concave[0]["face_types"]) == ["cylinder", "plane"]
    assert abs(concave[0]["point"][2] - 0.005) < 1e-12  # 5 mm read in metres
    assert abs(concave[0]["length"] - 4e-3 * 3.141592653589793) < 1e-12


def test_edges_go_to_the_rounding_and_the_result_is_written(files, capfd, monkeypatch):
    d, paths = files
    calls = []

    def round_edges(shape, numbers, radius, *, fallback=None):
        calls.append((numbers, radius, fallback))
        rows = [{"edge": n, "construction": "test", "bidegree": [2, 2], "patches": 1} for n in numbers]
        rows[0]["rolling_ball_error"] = 1.5e-15
        rows[0]["occt"] = {"rolling_ball_error": 6.3e-4, "seconds": 0.02}
        report = {"edges": rows, "volume": {"before": 500.0, "after": 499.5}, "valid": True, "solids": 1}
        return types.SimpleNamespace(shape=shape, report=report)

    fake = types.ModuleType("symgeom.fillet.rounding")
    fake.round_edges = round_edges
    monkeypatch.setitem(sys.modules, "symgeom.fillet.rounding", fake)
    ring = next(e.number for e in edge_table(read_shape(paths["cone-tilted"], "step")) if e.closed)
    out = d / "rounded.brep"
    capfd.readouterr()
    argv = ["fillet", "--input", str(paths["cone-tilted"]), "--edges", f"{ring}, 1", "--radius", "1/3"]
    assert main([*argv, "-o", str(out), "--fallback", "occt"]) == 0
    text = capfd.readouterr().out
    assert f"edge {ring}: test, bidegree (2, 2), 1 patch(es), rolling-ball error 1.5e-15, OCCT's fillet " in text
    assert "OCCT's fillet 0.00063 in 0.02 s" in text and "edge 1: test, bidegree (2, 2), 1 patch(es), " in text
    assert "volume 500 -> 499.5" in text and "valid solid: yes (1 solid(s))" in text and str(out) in text
    (numbers, radius, fallback), *_ = calls
    assert numbers == [ring, 1] and str(radius) == "1/3" and fallback == "occt"
    assert len(edge_table(read_shape(out, "brep"))) == 15
    assert main([*argv, "-o", str(d / "rounded.step"), "--json"]) == 0
    doc = json.loads(capfd.readouterr().out)
    assert doc["format"] == "step" and doc["radius"] == "1/3" and doc["edges"][0]["edge"] == ring
    assert calls[-1][2] is None


def _one_error(capfd, argv, match):
    refused_fd(capfd, argv, match)


ROUND = ["--radius", "1/3", "-o", "{d}/x.step"]
CASES = [
    (["--edges", "0", *ROUND], "--edges: edge 0 does not exist; edges are numbered from 1"),
    (["--edges", "16", *ROUND], "--edges: edge 16 does not exist; the shape has 15 edges"),
    (["--edges", "99999999999999999999999", *ROUND], "--edges: '99999999999999999999999' is not an edge number"),
    (["--edges", "999999999999", *ROUND], "--edges: edge 999999999999 does not exist; the shape has 15 edges"),
    (["--edges", "abc", *ROUND], "--edges: 'abc' is not an edge number"),
    (["--edges", "-3", *ROUND], "--edges: '-3' is not an edge number"),
    (["--edges", "1.5", *ROUND], "--edges: '1.5' is not an edge number"),
    (["--edges", "٣", *ROUND], "--edges"),  # a non-ASCII digit
    (["--edges", "3,3", *ROUND], "--edges: an item appears twice"),
    (["--edges", "3,03", *ROUND], "--edges: edge 3 is given twice"),
    (["--edges", "3,", *ROUND], "--edges: an empty item"),
    (["--edges", "", *ROUND], "--edges: an empty item"),
    (["--edges", ",".join(map(str, range(1, 300))), *ROUND], "--edges: at most 256 items"),
    (["--edges", "{seam}", *ROUND], "--edges: edge {seam} cannot be rounded: the seam of a cone face"),
    (["--edges", "1", "--radius", "0", "-o", "{d}/x.step"], "--radius: must be positive"),
    (["--edges", "1", "--radius", "-1", "-o", "{d}/x.step"], "--radius: must be positive"),
    (["--edges", "1", "--radius", "1e999999", "-o", "{d}/x.step"], "--radius"),
    (["--edges", "1", "--radius", "1e-400", "-o", "{d}/x.step"], "--radius: 1e-400 is too small"),
    (["--edges", "1", "--radius", "1e7", "-o", "{d}/x.step"], "--radius: must be at most 1000000"),
    (["--edges", "1", "--radius", "abc", "-o", "{d}/x.step"], "--radius"),
    (["--edges", "1", "--radius", "__import__('os')", "-o", "{d}/x.step"], "--radius"),
    (["--edges", "1", "-o", "{d}/x.step"], "--radius: --edges needs the radius"),
    (["--edges", "1", "--radius", "1/3"], "-o: --edges needs the file"),
    (["--edges", "1", "--radius", "1/3", "-o", "{input}"], "never writes over its input"),
    (["--edges", "1", "--radius", "1/3", "-o", "{d}/x.stl"], "-o {d}/x.stl: cannot tell the format"),
    (["--edges", "1", "--radius", "1/3", "-o", "{d}/folder"], "is a folder"),
    (["--edges", "1", "--radius", "1/3", "-o", "{d}/" + "n" * 300 + ".step"], "File name too long"),
    (["--edges", "1", "--radius", "1/3", "-o", "{d}/nofolder/x.step"], "does not exist"),
    (["--edges", "1", *ROUND, "--fallback", "cgal"], "--fallback: 'cgal' is not a fallback"),
    (["--edges", "1", *ROUND, "--units", "furlong"], "--units"),
    (["--edges", "1", *ROUND, "--list-edges"], "--list-edges and --edges exclude each other"),
    (["--list-edges", "--radius", "1/3"], "--radius: only with --edges"),
    (["--list-edges", "-o", "{d}/x.step"], "-o: only with --edges"),
    ([], "give --list-edges"),
]


@pytest.mark.parametrize(("argv", "match"), CASES)
def test_fillet_mistakes(files, capfd, argv, match):
    d, paths = files
    src = paths["cone-tilted"]
    fill = {"d": d, "input": src, "seam": paths["seam"]}
    _one_error(capfd, ["fillet", "--input", str(src), *[a.format(**fill) for a in argv]], match.format(**fill))
    assert not (d / "x.step").exists()


@pytest.mark.parametrize(
    ("source", "match"),
    [
        ("{d}/missing.step", "--input {d}/missing.step: no such file"),
        ("{d}/junk.step", "could not read it"),
        ("{d}/part.json", "cannot tell the format"),
        ("{d}/" + "n" * 300 + ".step", "--input"),
    ],
)
def test_fillet_bad_inputs(files, capfd, source, match):
    d, _ = files
    _one_error(capfd, ["fillet", "--input", source.format(d=d), "--list-edges"], match.format(d=d))


def test_tangent_and_degenerate_edges_are_refused_naming_the_edge(files, capfd):
    from OCP.BRepFilletAPI import BRepFilletAPI_MakeFillet
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeSphere

    d, _ = files
    b = solids.box()
    mf = BRepFilletAPI_MakeFillet(b)
    mf.Add(1.0, edge_by_number(b, 1))
    mf.Build()
    solids.write_step(mf.Shape(), d / "filleted.step")
    tangent = next(e.number for e in edge_table(read_shape(d / "filleted.step", "step")) if e.convexity == "tangent")
    argv = ["fillet", "--input", str(d / "filleted.step"), "--edges", str(tangent), *ROUND]
    _one_error(
        capfd, [a.format(d=d) for a in argv], f"--edges: edge {tangent} cannot be rounded: the faces are tangent"
    )
    solids.write_step(BRepPrimAPI_MakeSphere(1.0).Shape(), d / "sphere.step")
    point = next(e.number for e in edge_table(read_shape(d / "sphere.step", "step")) if e.degenerate)
    argv = ["fillet", "--input", str(d / "sphere.step"), "--edges", str(point), *ROUND]
    _one_error(capfd, [a.format(d=d) for a in argv], f"--edges: edge {point} cannot be rounded: a degenerate edge")


def test_without_the_extra_fillet_says_how_to_install_it(files):
    _, paths = files
    code = 'import sys; sys.modules["OCP"] = None; from symgeom.cli.main import main; sys.exit(main(sys.argv[1:]))'
    r = subprocess.run(
        [sys.executable, "-c", code, "fillet", "--input", str(paths["box"]), "--list-edges"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=ROOT,
    )
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr == 'symgeom: error: fillet needs the optional CAD extra: pip install "symgeom[cad]"\n'
    probe = "import sys; sys.modules['OCP'] = None; import symgeom.fillet, symgeom.fillet.edges, symgeom.cli.fillet"
    assert subprocess.run([sys.executable, "-c", probe], timeout=60).returncode == 0


def test_the_shipped_examples_are_what_their_script_writes(tmp_path):
    from tests.cad.make_examples import without_timestamp

    script = ROOT / "examples" / "make-fillet-examples.py"
    r = subprocess.run([sys.executable, str(script), str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    for name in ("fillet-cone.step", "fillet-boss.step"):
        shipped = ROOT / "examples" / name
        assert shipped.stat().st_size < 100_000
        assert without_timestamp((tmp_path / name).read_text()) == without_timestamp(shipped.read_text())
    cone = edge_table(read_shape(ROOT / "examples" / "fillet-cone.step", "step"))
    rings = _rings(cone)
    assert {z: (sorted(e.face_types), e.convexity, e.exact) for z, e in rings.items()} == {
        0.0: (["cone", "plane"], "convex", True),
        5.0: (["cone", "plane"], "convex", True),
    }
    boss = _rings(edge_table(read_shape(ROOT / "examples" / "fillet-boss.step", "step")))
    assert boss[5.0].convexity == "concave" and boss[8.0].convexity == "convex"


HOSTILE = [
    "__import__('os').system('touch symgeom-pwned')",
    "9**9**9**9",
    "1e999999999",
    "(" * 600 + "1" + ")" * 600,
    "1\n2",
    "a\x00b",
]
HOSTILE_OPTIONS = [
    (["--edges=X", *ROUND], "--edges"),
    (["--edges", "1", "--radius=X", "-o", "{d}/x.step"], "--radius"),
    (["--edges", "1", "--radius", "1/3", "-o", "{d}/x.step", "--fallback=X"], "--fallback"),
    (["--edges", "1", "--radius", "1/3", "-o=X"], "-o"),
    (["--list-edges", "--units=X"], "--units"),
]


@pytest.mark.parametrize(("template", "name"), HOSTILE_OPTIONS)
@pytest.mark.parametrize("payload", HOSTILE)
def test_hostile_text_in_every_option(files, capfd, template, name, payload):
    d, paths = files
    argv = [a.replace("X", payload) if a.endswith("=X") else a.format(d=d) for a in template]
    _one_error(capfd, ["fillet", "--input", str(paths["cone-tilted"]), *argv], name)
    assert not (d / "x.step").exists() and not (ROOT / "symgeom-pwned").exists()
