"""``symgeom fillet`` through an XDE document: names, colours and the assembly tree kept (issue 15, item 5).

The assembly is built with XDE in the test: "plate assembly" holds two instances ("plate 1" at the origin,
"plate 2" moved by 20 along x) of one part "holed plate" (the box with a conical hole), the part red, its top
face blue. Rounding an edge of one instance changes the part, so both instances are rounded.
"""

from __future__ import annotations

import json

import pytest

pytest.importorskip("OCP")

from symgeom.cad.files import read_shape
from symgeom.fillet.document import parts, read_document, same_numbering
from symgeom.fillet.solid import count_solids, edge_faces, is_valid, volume
from tests.cli.inprocess import refused, run
from tests.fillet.solids import box_with_cone, ring_edges

RED, BLUE = (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)
SHIFT = 20.0


def _edge(shape, n):
    from OCP.OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as ShapeMap
    from OCP.TopAbs import TopAbs_EDGE
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS

    m = ShapeMap()
    TopExp.MapShapes_s(shape, TopAbs_EDGE, m)
    return TopoDS.Edge(m.FindKey(n))


def _top_ring(shape) -> int:
    return max(ring_edges(shape), key=lambda r: r[1])[0]


def _color(rgb):
    from OCP.Quantity import Quantity_Color, Quantity_TOC_RGB

    return Quantity_Color(*rgb, Quantity_TOC_RGB)


def _set_name(label, name):
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TDataStd import TDataStd_Name

    TDataStd_Name.Set_s(label, TCollection_ExtendedString(name))


def build_assembly(path) -> None:
    """Write the test assembly (module docstring) with ``STEPCAFControl_Writer``."""
    from OCP.gp import gp_Trsf, gp_Vec
    from OCP.STEPCAFControl import STEPCAFControl_Writer
    from OCP.STEPControl import STEPControl_AsIs
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TopLoc import TopLoc_Location
    from OCP.XCAFDoc import XCAFDoc_ColorGen, XCAFDoc_ColorSurf

    from symgeom.cad.files import quiet
    from symgeom.fillet.document import _modes, _new_document, _tools

    d = _tools(_new_document(), "step")
    st, ct = d.shape_tool, d.color_tool
    part = box_with_cone()
    top = next(f for f in edge_faces(part, _edge(part, _top_ring(part))) if _is_plane(f))
    assembly = st.NewShape()
    _set_name(assembly, "plate assembly")
    plate = st.AddShape(part, False)
    _set_name(plate, "holed plate")
    ct.SetColor(plate, _color(RED), XCAFDoc_ColorGen)
    face = st.AddSubShape(plate, top)
    ct.SetColor(face, _color(BLUE), XCAFDoc_ColorSurf)
    _set_name(face, "top face")
    d.layer_tool.SetLayer(plate, TCollection_ExtendedString("plates"))
    d.layer_tool.SetLayer(face, TCollection_ExtendedString("tops"))
    for i, dx in enumerate((0.0, SHIFT)):
        tr = gp_Trsf()
        tr.SetTranslation(gp_Vec(dx, 0.0, 0.0))
        _set_name(st.AddComponent(assembly, plate, TopLoc_Location(tr)), f"plate {i + 1}")
    st.UpdateAssemblies()
    w = STEPCAFControl_Writer()
    _modes(w)
    with quiet():
        assert w.Transfer(d.doc, STEPControl_AsIs)
        w.Write(str(path))


def _area(face) -> float:
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    g = GProp_GProps()
    BRepGProp.SurfaceProperties_s(face, g)
    return g.Mass()


def _is_plane(face) -> bool:
    from OCP.TopoDS import TopoDS

    from symgeom.fillet.edges import face_type

    return face_type(TopoDS.Face(face)) == "plane"


@pytest.fixture(scope="module")
def assembly(tmp_path_factory):
    path = tmp_path_factory.mktemp("xde") / "plates.step"
    build_assembly(path)
    return path


def _tree(document) -> list:
    """(name, [(component name, x shift, part name)]) of each free assembly."""
    from OCP.OCP.collections import Sequence_TDF_Label
    from OCP.TDF import TDF_Label

    from symgeom.fillet.document import _labels, _name

    st = document.shape_tool
    free = Sequence_TDF_Label()
    st.GetFreeShapes(free)
    out = []
    for label in _labels(free):
        comps = Sequence_TDF_Label()
        st.GetComponents_s(label, comps)
        rows = []
        for c in _labels(comps):
            ref = TDF_Label()
            assert st.GetReferredShape_s(c, ref)
            shift = st.GetLocation_s(c).Transformation().TranslationPart().X()
            rows.append((_name(c), round(shift, 9), _name(ref)))
        out.append((_name(label), rows))
    return out


def _rgb(document, label, kind):
    from OCP.Quantity import Quantity_Color

    c = Quantity_Color()
    if not document.color_tool.GetColor_s(label, kind, c):
        return None
    return (round(c.Red(), 6), round(c.Green(), 6), round(c.Blue(), 6))


def _layers_of(document, label) -> list:
    from symgeom.fillet.document import _layers

    return _layers(document, label)


def _sub_labels(document, part) -> list:
    from OCP.OCP.collections import Sequence_TDF_Label

    from symgeom.fillet.document import _labels

    seq = Sequence_TDF_Label()
    document.shape_tool.GetSubShapes_s(part.label, seq)
    return _labels(seq)


def _face_colours(document, part):
    from OCP.OCP.collections import Sequence_TDF_Label
    from OCP.XCAFDoc import XCAFDoc_ColorSurf

    from symgeom.fillet.document import _labels, _name

    seq = Sequence_TDF_Label()
    document.shape_tool.GetSubShapes_s(part.label, seq)
    return [(_name(s), _rgb(document, s, XCAFDoc_ColorSurf), document.shape_tool.GetShape_s(s)) for s in _labels(seq)]


def test_document_numbers_edges_as_the_plain_reader(assembly):
    from symgeom.fillet.document import part_edge

    doc = read_document(assembly, "step")
    plain = read_shape(assembly)
    assert same_numbering(doc.whole_shape(), plain) is None
    [part] = parts(doc)
    assert (part.name, part.instances) == ("holed plate", 2)
    rings = [n for n, z in ring_edges(plain) if z > 4.0]
    assert len(rings) == 2  # the top ring of each instance
    local = {part_edge(doc, doc.whole_shape(), n)[1] for n in rings}
    assert local == {_top_ring(doc.shape_tool.GetShape_s(part.label))}  # both are the part's one edge


def test_rounding_an_instance_keeps_names_colours_and_tree(assembly, tmp_path):
    from OCP.XCAFDoc import XCAFDoc_ColorSurf

    plain = read_shape(assembly)
    _first, second = sorted(n for n, z in ring_edges(plain) if z > 4.0)
    before = read_document(assembly, "step")
    out = tmp_path / "rounded.step"
    rc, stdout, _ = run(["fillet", "--input", str(assembly), "--edges", str(second), "--radius", "1/3", "-o", str(out)])
    assert rc == 0 and "part 'holed plate': its 2 instances all rounded" in stdout and "1 of 1 coloured" in stdout, (
        stdout
    )
    rc, stdout, _ = run(
        ["fillet", "--input", str(assembly), "--edges", str(second), "--radius", "1/3", "-o", str(out), "--json"]
    )
    assert rc == 0
    report = json.loads(stdout)
    assert report["document"]["mode"] == "xde"
    [row] = report["edges"]
    assert row["edge"] == second and row["part"] == "holed plate"
    assert row["rolling_ball_error"] < 1e-9
    assert row["output_file"]["faces"] == row["new_faces"] and row["output_file"]["rolling_ball_error"] < 1e-9
    assert report["document"]["parts_read_back"] == {"holed plate": 2}
    [rounded_part] = report["document"]["parts"]
    assert rounded_part["instances"] == 2 and rounded_part["faces_kept"] == 1

    after = read_document(out, "step")
    assert (
        _tree(after)
        == _tree(before)
        == [("plate assembly", [("plate 1", 0.0, "holed plate"), ("plate 2", SHIFT, "holed plate")])]
    )
    [part] = parts(after)
    assert part.name == "holed plate" and part.instances == 2
    # the STEP round trip stores a generic colour as surface and curve colours, and no face names
    assert _rgb(after, part.label, XCAFDoc_ColorSurf) == _rgb(before, parts(before)[0].label, XCAFDoc_ColorSurf) == RED
    [(_, rgb, face)] = _face_colours(after, part)
    [(_, rgb_before, face_before)] = _face_colours(before, parts(before)[0])
    assert rgb == rgb_before == BLUE
    assert _area(face) < _area(face_before)  # the top face, trimmed at the contact circle, kept its colour
    assert _layers_of(after, part.label) == _layers_of(before, parts(before)[0].label) == ["plates"]
    [sub] = _sub_labels(after, part)
    assert _layers_of(after, sub) == ["tops"]
    assert _is_plane(face)
    whole = after.whole_shape()
    assert is_valid(whole) and count_solids(whole) == 2
    # both instances rounded: each lost the same volume, and both have the new blend faces
    v0, v1 = volume(before.whole_shape()), volume(whole)
    assert v1 < v0
    assert v1 == pytest.approx(2 * rounded_part["volume"]["after"], rel=1e-9)
    assert abs((v0 - v1) / 2 - (row["volume"]["before"] - row["volume"]["after"])) < 1e-6
    assert report["output_file"]["valid"] and report["output_file"]["solids"] == 2


def test_plain_path_rounds_one_instance(assembly, tmp_path):
    """BREP output has no XDE: the whole shape is rounded as it is, so only the instance that holds the edge."""
    plain = read_shape(assembly)
    n = max(ring_edges(plain), key=lambda r: r[1])[0]
    out = tmp_path / "rounded.brep"
    rc, stdout, _ = run(
        ["fillet", "--input", str(assembly), "--edges", str(n), "--radius", "1/3", "-o", str(out), "--json"]
    )
    assert rc == 0
    report = json.loads(stdout)
    assert report["document"].startswith("plain: BREP output")
    [row] = report["edges"]
    change = report["volume"]["before"] - report["volume"]["after"]
    assert change == pytest.approx(row["volume"]["before"] - row["volume"]["after"], rel=1e-9)
    assert report["output_file"]["valid"] and report["output_file"]["solids"] == 2


def test_xde_failure_falls_back_and_says_so(assembly, tmp_path, monkeypatch):
    import symgeom.fillet.document as document

    def no_xde(*args, **kwargs):
        raise document.DocumentError("no XDE today")

    monkeypatch.setattr(document, "read_document", no_xde)
    plain = read_shape(assembly)
    n = max(ring_edges(plain), key=lambda r: r[1])[0]
    out = tmp_path / "rounded.step"
    rc, stdout, _ = run(["fillet", "--input", str(assembly), "--edges", str(n), "--radius", "1/3", "-o", str(out)])
    assert rc == 0
    assert "document: plain: no XDE today" in stdout
    assert is_valid(read_shape(out))


def test_iges_output_keeps_colours(assembly, tmp_path):
    """IGES has no assembly in OCCT's XDE writer (the instances become two solids); the colours are kept on the
    shapes: both solids red, the trimmed top face of each blue."""
    from OCP.Quantity import Quantity_Color
    from OCP.TopAbs import TopAbs_FACE, TopAbs_SOLID
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS
    from OCP.XCAFDoc import XCAFDoc_ColorGen

    plain = read_shape(assembly)
    n = max(ring_edges(plain), key=lambda r: r[1])[0]
    out = tmp_path / "rounded.iges"
    rc, stdout, _ = run(
        ["fillet", "--input", str(assembly), "--edges", str(n), "--radius", "1/3", "-o", str(out), "--json"]
    )
    assert rc == 0 and json.loads(stdout)["document"]["mode"] == "xde"
    back = read_document(out, "iges")
    whole = back.whole_shape()
    assert is_valid(whole) and count_solids(whole) == 2

    def colours(kind):
        out = []
        ex = TopExp_Explorer(whole, kind)
        while ex.More():
            c = Quantity_Color()
            if back.color_tool.GetColor(ex.Current(), XCAFDoc_ColorGen, c):
                out.append(((round(c.Red(), 6), round(c.Green(), 6), round(c.Blue(), 6)), ex.Current()))
            ex.Next()
        return out

    assert [rgb for rgb, _ in colours(TopAbs_SOLID)] == [RED, RED]
    blue = [f for rgb, f in colours(TopAbs_FACE) if rgb == BLUE]
    assert len(blue) == 2 and all(_is_plane(TopoDS.Face(f)) for f in blue)


def test_refusal_names_the_edge_of_the_file(assembly, tmp_path):
    """Edge 1 of the second instance (numbered after all of the first's) is the part's edge 1, an open
    plane/plane edge: refused, named by its number in the file and in the part."""
    from symgeom.fillet.edges import edge_table

    table = edge_table(read_shape(assembly))
    n = len(table) // 2 + 1
    assert table[n - 1].face_types == ("plane", "plane") and not table[n - 1].closed
    refused(
        ["fillet", "--input", str(assembly), "--edges", str(n), "--radius", "1/3", "-o", str(tmp_path / "r.step")],
        f"edge {n}:",
        "(edge 1 of part 'holed plate')",
    )


def test_nested_assembly_rounds_every_occurrence(tmp_path):
    """A part used twice in a sub-assembly used twice, and once more at the top: five occurrences, all rounded,
    the tree and its locations kept."""
    from OCP.gp import gp_Trsf, gp_Vec
    from OCP.TopLoc import TopLoc_Location

    from symgeom.fillet.document import _new_document, _tools, write_document

    def at(x, y):
        tr = gp_Trsf()
        tr.SetTranslation(gp_Vec(x, y, 0.0))
        return TopLoc_Location(tr)

    d = _tools(_new_document(), "step")
    st = d.shape_tool
    top, sub, part = st.NewShape(), st.NewShape(), st.AddShape(box_with_cone(), False)
    for label, name in ((top, "top"), (sub, "pair"), (part, "holed plate")):
        _set_name(label, name)
    for label, parent, x, y in ((part, sub, 0, 0), (part, sub, SHIFT, 0), (sub, top, 0, 30), (sub, top, 0, 60)):
        _set_name(st.AddComponent(parent, label, at(x, y)), f"{_name_of(label)} at {x}, {y}")
    _set_name(st.AddComponent(top, part, at(50, 0)), "single plate")
    st.UpdateAssemblies()
    path, out = tmp_path / "nested.step", tmp_path / "rounded.step"
    write_document(d, path, "step")
    before = read_document(path, "step")
    assert [(p.name, p.instances) for p in parts(before)] == [("holed plate", 5)]
    n = max(ring_edges(read_shape(path)), key=lambda r: r[1])[0]
    rc, stdout, err = run(
        ["fillet", "--input", str(path), "--edges", str(n), "--radius", "1/3", "-o", str(out), "--json"]
    )
    assert rc == 0, err
    report = json.loads(stdout)
    [row] = report["edges"]
    after = read_document(out, "step")
    assert _tree(after) == _tree(before)
    assert _tree(after)[0][1][-1] == ("single plate", 50.0, "holed plate")
    change = volume(before.whole_shape()) - volume(after.whole_shape())
    assert change == pytest.approx(
        5 * (row["volume"]["before"] - row["volume"]["after"]), abs=1e-5
    )  # GProp: 1e-8 of 2000
    assert count_solids(after.whole_shape()) == 5 and is_valid(after.whole_shape())


def _name_of(label) -> str:
    from symgeom.fillet.document import _name

    return _name(label)
