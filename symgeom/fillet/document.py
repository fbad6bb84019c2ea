"""Round edges inside an XDE document: names, colours, layers and the assembly tree of the input kept (issue 15,
item 5, last sentence).

``symgeom fillet`` reads a STEP (or IGES) file into an XCAF document (``TDocStd_Document`` initialised by
``XCAFApp_Application``; ``STEPCAFControl_Reader`` / ``IGESCAFControl_Reader`` with the name, colour and layer
modes on), takes the document's whole shape (``XCAFDoc_ShapeTool::GetOneShape``: checked edge by edge to give the
same ``TopExp::MapShapes`` numbering as :func:`symgeom.cad.files.read_shape`, the numbering ``--list-edges``
prints), and for each edge finds the *part* that holds it: the simple-shape label whose shape has an edge with
the same ``TShape`` (an instance of a part in an assembly is the part's shape moved by the instance's location).
The part's own shape is rounded by :func:`symgeom.fillet.rounding.round_edges` and put back on the part's label
(``XCAFDoc_ShapeTool::SetShape``), so the label keeps its name, colour and layers, and the assembly's components
and locations are untouched (``UpdateAssemblies`` recomputes the compounds). **Rounding an edge of a shared part
changes the part, so every instance of it is rounded**; the report says how many instances there are. Face
colours, names and layers stored on sub-shape labels follow the faces: a face whose ``TShape`` is unchanged, or a
new face that lies on an old face (a face trimmed at a contact curve, a face rebuilt by the sewing), gets the old
face's attributes; new blend faces get none of their own (they show the part's colour). The document is written
by ``STEPCAFControl_Writer`` / ``IGESCAFControl_Writer`` with the statics and the 17-digit real format of
:mod:`symgeom.cad.files`. Anything XDE cannot do raises :class:`DocumentError`; the command then falls back to
the plain path and says so (``"document": "plain: <why>"``).

>>> import pathlib, tempfile
>>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
>>> from symgeom.cad.files import write_shape
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> write_shape(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape(), d / "box.step", "step")
'step'
>>> doc = read_document(d / "box.step", "step")
>>> [(p.name, p.instances) for p in parts(doc)]  # doctest: +ELLIPSIS
[('symgeom export...', 1)]
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from symgeom.errors import InputError, SymgeomError

DOCUMENT_FORMATS = ("step", "iges")
"""The formats read and written through an XDE document (BREP has no names or colours)."""

SIGNATURE_TOLERANCE = 1e-9
"""How far apart the sampled points of an edge may be in the plain and the document shapes."""

ON_FACE_TOLERANCE = 1e-7
"""How far a point of a new face may be from an old face for the new face to take the old face's attributes."""

COLOR_TYPES = ("gen", "surf", "curv")


class DocumentError(SymgeomError):
    """An XDE step failed or the document cannot be used (the command falls back to the plain path)."""


@dataclass
class Document:
    """An XCAF document read from a file, with its tools and the whole shape (``GetOneShape``)."""

    doc: Any
    fmt: str
    shape_tool: Any
    color_tool: Any
    layer_tool: Any

    def whole_shape(self) -> Any:
        return self.shape_tool.GetOneShape()


@dataclass
class Part:
    """A simple-shape label (a part, or the only shape of a file without assembly) and how many times it occurs
    in the whole shape (:func:`occurrences`)."""

    label: Any
    name: str
    instances: int


def _new_document() -> Any:
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TDocStd import TDocStd_Document
    from OCP.XCAFApp import XCAFApp_Application

    doc = TDocStd_Document(TCollection_ExtendedString("XmlXCAF"))
    XCAFApp_Application.GetApplication_s().InitDocument(doc)
    return doc


def _tools(doc: Any, fmt: str) -> Document:
    from OCP.XCAFDoc import XCAFDoc_DocumentTool

    main = doc.Main()
    return Document(
        doc,
        fmt,
        XCAFDoc_DocumentTool.ShapeTool_s(main),
        XCAFDoc_DocumentTool.ColorTool_s(main),
        XCAFDoc_DocumentTool.LayerTool_s(main),
    )


def _modes(rw: Any) -> None:
    rw.SetNameMode(True)
    rw.SetColorMode(True)
    rw.SetLayerMode(True)


def read_document(path: Any, fmt: str, units: str = "mm") -> Document:
    """Read a STEP or IGES file into an XCAF document (names, colours, layers on), coordinates in ``units`` as
    :func:`symgeom.cad.files.read_shape` converts them."""
    from symgeom.cad.files import iges_statics, quiet, step_statics

    if fmt not in DOCUMENT_FORMATS:
        raise DocumentError(f"{fmt.upper()} has no XDE reader (names and colours)")
    from OCP.IFSelect import IFSelect_RetDone

    doc = _new_document()
    with quiet():
        if fmt == "step":
            from OCP.STEPCAFControl import STEPCAFControl_Reader

            step_statics(units)
            reader = STEPCAFControl_Reader()
        else:
            from OCP.IGESCAFControl import IGESCAFControl_Reader

            iges_statics(units)
            reader = IGESCAFControl_Reader()
        _modes(reader)
        if reader.ReadFile(str(path)) != IFSelect_RetDone:
            raise DocumentError(f"the XDE reader could not read {Path(str(path)).name}")
        if not reader.Transfer(doc):
            raise DocumentError("the XDE reader could not transfer the file into a document")
    out = _tools(doc, fmt)
    if out.whole_shape().IsNull():
        raise DocumentError("the document holds no shape")
    return out


def _labels(seq: Any) -> list:
    return [seq.Value(i) for i in range(1, seq.Length() + 1)]


def _name(label: Any) -> str:
    from OCP.TDataStd import TDataStd_Name

    if not label.IsAttribute(TDataStd_Name.GetID_s()):  # FindAttribute crashes OCP 8 when there is none
        return ""
    attr = TDataStd_Name()
    if label.FindAttribute(TDataStd_Name.GetID_s(), attr):
        return attr.Get().ToExtString()
    return ""


def parts(document: Document) -> list[Part]:
    """The simple-shape labels of the document (parts, not assemblies), with their names and how many times
    each occurs in the whole shape."""
    from OCP.OCP.collections import Sequence_TDF_Label

    st = document.shape_tool
    seq = Sequence_TDF_Label()
    st.GetShapes(seq)
    out = []
    for label in _labels(seq):
        if st.IsAssembly_s(label) or not st.IsSimpleShape_s(label):
            continue
        out.append(Part(label, _name(label), occurrences(st, label)))
    return out


def occurrences(shape_tool: Any, label: Any, depth: int = 0) -> int:
    """How many times the shape of ``label`` occurs in the document's whole shape: 1 if it is free, plus, for
    each component that refers to it, the occurrences of the assembly holding that component (nested
    assemblies multiply)."""
    from OCP.OCP.collections import Sequence_TDF_Label

    if depth > 64:
        raise DocumentError("the assembly tree is deeper than 64 levels (a cycle?)")
    users = Sequence_TDF_Label()
    shape_tool.GetUsers_s(label, users, False)
    n = 1 if shape_tool.IsFree_s(label) else 0
    return n + sum(occurrences(shape_tool, u.Father(), depth + 1) for u in _labels(users))


def _edge_map(shape: Any) -> Any:
    from OCP.OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher
    from OCP.TopAbs import TopAbs_EDGE
    from OCP.TopExp import TopExp

    m = IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher()
    TopExp.MapShapes_s(shape, TopAbs_EDGE, m)
    return m


def same_numbering(a: Any, b: Any, tol: float = SIGNATURE_TOLERANCE) -> str | None:
    """``None`` if the shapes ``a`` and ``b`` number their edges alike (``TopExp::MapShapes``: the same count,
    and edge ``i`` of both has the same sampled points and length), else why not.

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> box = BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape()
    >>> same_numbering(box, box) is None, same_numbering(box, BRepPrimAPI_MakeBox(1.0, 2.0, 4.0).Shape())
    (True, 'edge 1 differs (points 0.5 apart)')
    """
    from OCP.TopoDS import TopoDS

    from symgeom.fillet.solid import edge_signature

    ma, mb = _edge_map(a), _edge_map(b)
    if ma.Extent() != mb.Extent():
        return f"{ma.Extent()} edges in the document, {mb.Extent()} in the file read plainly"
    for i in range(1, ma.Extent() + 1):
        (pa, la), (pb, lb) = (
            edge_signature(TopoDS.Edge(ma.FindKey(i))),
            edge_signature(TopoDS.Edge(mb.FindKey(i))),
        )
        gap = float(np.max(np.abs(pa - pb))) if pa.shape == pb.shape else float("inf")
        if not (gap <= tol and abs(la - lb) <= tol):
            return f"edge {i} differs (points {gap:.3g} apart)"
    return None


def part_edge(document: Document, shape: Any, number: int, part_list: list[Part] | None = None) -> tuple[Part, int]:
    """The part holding edge ``number`` of the whole ``shape`` and the edge's number in the part's own shape
    (the part's edge with the same ``TShape``; an instance is the part's shape moved)."""
    edge = _edge_map(shape).FindKey(number)
    found = []
    for part in part_list if part_list is not None else parts(document):
        m = _edge_map(document.shape_tool.GetShape_s(part.label))
        hits = [i for i in range(1, m.Extent() + 1) if m.FindKey(i).IsPartner(edge)]
        if hits:
            found.append((part, hits))
    if len(found) != 1:
        raise DocumentError(f"edge {number} is in {len(found)} parts of the document, not one")
    part, hits = found[0]
    if len(hits) != 1:
        raise DocumentError(f"edge {number} is {len(hits)} times in part {part.name!r} (located copies in one part)")
    return part, hits[0]


def _interior_point(face: Any) -> Any:
    """A point inside ``face`` (a grid of its parameter box, classified), or ``None``."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepClass import BRepClass_FaceClassifier
    from OCP.BRepTools import BRepTools
    from OCP.gp import gp_Pnt2d
    from OCP.TopAbs import TopAbs_IN

    u0, u1, v0, v1 = BRepTools.UVBounds_s(face)
    surface = BRep_Tool.Surface_s(face)
    for s in (0.5, 0.3, 0.7, 0.1, 0.9):
        for t in (0.5, 0.3, 0.7, 0.1, 0.9):
            uv = gp_Pnt2d(u0 + s * (u1 - u0), v0 + t * (v1 - v0))
            if BRepClass_FaceClassifier(face, uv, 1e-9).State() == TopAbs_IN:
                return surface.Value(uv.X(), uv.Y())
    return None


def _on_face(point: Any, face: Any, tol: float) -> bool:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
    from OCP.BRepExtrema import BRepExtrema_DistShapeShape

    dist = BRepExtrema_DistShapeShape(BRepBuilderAPI_MakeVertex(point).Vertex(), face)
    return dist.IsDone() and dist.Value() <= tol


def face_successors(old_faces: list, new_shape: Any, tol: float = ON_FACE_TOLERANCE) -> list[list]:
    """For each of ``old_faces``, the faces of ``new_shape`` that carry on from it: the same face (``IsSame``),
    else new faces with a point inside that lies on the old face (trimmed or rebuilt by the sewing)."""
    from symgeom.fillet.solid import all_faces

    new_faces = all_faces(new_shape)
    out: list[list] = [[] for _ in old_faces]
    rest = []
    for f in new_faces:
        same = [i for i, g in enumerate(old_faces) if f.IsSame(g)]
        if same:
            out[same[0]].append(f)
        else:
            rest.append(f)
    for f in rest:
        p = _interior_point(f)
        if p is None:
            continue
        for i, g in enumerate(old_faces):
            if _on_face(p, g, tol):
                out[i].append(f)
                break
    return out


def _colors(document: Document, label: Any) -> dict:
    from OCP.Quantity import Quantity_ColorRGBA
    from OCP.XCAFDoc import XCAFDoc_ColorCurv, XCAFDoc_ColorGen, XCAFDoc_ColorSurf

    out = {}
    for key, kind in zip(COLOR_TYPES, (XCAFDoc_ColorGen, XCAFDoc_ColorSurf, XCAFDoc_ColorCurv)):
        c = Quantity_ColorRGBA()
        if document.color_tool.GetColor_s(label, kind, c):
            out[key] = (kind, c)
    return out


def _layers(document: Document, label: Any) -> list[str]:
    seq = document.layer_tool.GetLayers(label)
    return [seq.Value(i).ToExtString() for i in range(1, seq.Length() + 1)] if seq is not None else []


def _sub_attributes(document: Document, part: Part) -> list[tuple[Any, Any, str, dict, list]]:
    """The part's sub-shape labels: (label, shape, name, colours, layers)."""
    from OCP.OCP.collections import Sequence_TDF_Label

    seq = Sequence_TDF_Label()
    document.shape_tool.GetSubShapes_s(part.label, seq)
    out = []
    for label in _labels(seq):
        shape = document.shape_tool.GetShape_s(label)
        out.append((label, shape, _name(label), _colors(document, label), _layers(document, label)))
    return out


def replace_part_shape(document: Document, part: Part, new_shape: Any) -> dict:
    """Put ``new_shape`` on the part's label (``SetShape``), moving the attributes of its face sub-shape labels
    to the faces that carry on from those faces (:func:`face_successors`); other sub-shape labels are kept
    when their shape is still a sub-shape, else dropped. Returns counts for the report."""
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TDataStd import TDataStd_Name
    from OCP.TopAbs import TopAbs_FACE

    st = document.shape_tool
    subs = _sub_attributes(document, part)
    faces = [s for s in subs if s[1].ShapeType() == TopAbs_FACE]
    successors = face_successors([s[1] for s in faces], new_shape)
    for label, *_ in subs:
        label.ForgetAllAttributes(True)
    st.SetShape(part.label, new_shape)
    counts = {"face_labels": len(faces), "faces_kept": 0, "faces_lost": 0, "other_labels_dropped": 0}
    moves = [(s, succ) for s, succ in zip(faces, successors)]
    moves += [(s, [s[1]]) for s in subs if s[1].ShapeType() != TopAbs_FACE]
    for (_, shape, name, colors, layers), targets in moves:
        placed = 0
        for target in targets:
            new_label = st.AddSubShape(part.label, target)
            if new_label.IsNull():
                continue
            placed += 1
            if name:
                TDataStd_Name.Set_s(new_label, TCollection_ExtendedString(name))
            for kind, color in colors.values():
                document.color_tool.SetColor(new_label, color, kind)
            for layer in layers:
                document.layer_tool.SetLayer(new_label, TCollection_ExtendedString(layer))
        if shape.ShapeType() == TopAbs_FACE:
            counts["faces_kept" if placed else "faces_lost"] += 1
        elif not placed:
            counts["other_labels_dropped"] += 1
    return counts


_EDGE_PREFIX = re.compile(r"^edge (\d+):")


def _renumbered(err: InputError, local_to_global: dict[int, int], part: Part) -> InputError:
    """The rounding's error about a part's edge ``k`` told with the edge's number ``n`` in the whole file."""
    msg = str(err)
    m = _EDGE_PREFIX.match(msg)
    if m and int(m.group(1)) in local_to_global:
        k = int(m.group(1))
        msg = f"edge {local_to_global[k]}:{msg[m.end() :]} (edge {k} of part {part.name!r})"
    return InputError(msg)


def round_in_document(
    document: Document, plain_shape: Any, numbers: list[int], radius: Any, *, fallback: str | None = None
) -> tuple[Any, dict]:
    """Round the edges ``numbers`` (numbered in the whole shape, as ``plain_shape`` numbers them) part by part,
    in place in the document. Returns the document's whole shape after, and the report: the rows of
    :func:`symgeom.fillet.rounding.round_edges` with ``edge`` the number in the whole file, ``part_edge`` the
    number in the part and ``part`` its name, plus ``document`` (the parts rounded, their instances, the face
    labels kept; edges given twice through two instances of one part)."""
    from symgeom.fillet.rounding import round_edges
    from symgeom.fillet.solid import solid_report, volume

    whole = document.whole_shape()
    why = same_numbering(whole, plain_shape)
    if why is not None:
        raise DocumentError(f"the document numbers the edges differently from the file ({why})")
    part_list = parts(document)
    groups: dict[str, tuple[Part, dict[int, int]]] = {}
    duplicates = []
    for n in numbers:
        part, k = part_edge(document, whole, n, part_list)
        key = part.label.EntryDumpToString() if hasattr(part.label, "EntryDumpToString") else str(part.label.Tag())
        part, local = groups.setdefault(key, (part, {}))
        if k in local:
            duplicates.append({"edge": n, "same_part_edge_as": local[k]})
            continue
        local[k] = n
    before = volume(whole)
    rows: list[dict] = []
    rounded = []
    for part, local in groups.values():
        shape = document.shape_tool.GetShape_s(part.label)
        try:
            result = round_edges(shape, list(local), radius, fallback=fallback)
        except InputError as err:
            raise _renumbered(err, local, part) from err
        counts = replace_part_shape(document, part, result.shape)
        for row in result.report.get("edges", []):
            row = dict(row)
            k = row.get("edge")
            row["part_edge"], row["edge"], row["part"] = k, local.get(k, k), part.name
            rows.append(row)
        rounded.append(
            {
                "part": part.name,
                "edges": [{"edge": n, "part_edge": k} for k, n in local.items()],
                "instances": part.instances,
                "volume": result.report.get("volume"),
                "valid": result.report.get("valid"),
                **counts,
            }
        )
    document.shape_tool.UpdateAssemblies()
    after = document.whole_shape()
    rows.sort(key=lambda r: numbers.index(r["edge"]) if r.get("edge") in numbers else len(numbers))
    report = {
        **solid_report(radius, rows, before, after),
        "document": {
            "mode": "xde",
            "format": document.fmt,
            "parts": rounded,
            "duplicates": duplicates,
            "note": "an edge belongs to its part's shape: rounding it changes the part, so every instance of the "
            "part is rounded",
        },
    }
    return after, report


def remeasure_parts(path: Any, fmt: str, units: str, report: dict) -> dict:
    """The rows of a document rounding measured again on the written file read back with XDE: each edge's new
    faces are found in its part's shape (the part of the same name; the rows' centroids and surfaces are in the
    part's coordinates, not in an instance's) by :func:`symgeom.fillet.rounding.remeasure`. Returns the parts
    read back (``{name: instances}``)."""
    back = read_document(path, fmt, units)
    part_list = parts(back)
    for row in report.get("edges", []):
        if not row.get("new_face_centroids"):
            continue
        from symgeom.fillet.rounding import remeasure

        for part in (p for p in part_list if p.name == row.get("part")):
            found = remeasure(back.shape_tool.GetShape_s(part.label), row)
            if found.get("faces"):
                row["output_file"] = found
                break
    return {p.name: p.instances for p in part_list}


def write_document(document: Document, path: Any, fmt: str, units: str = "mm", schema: str = "ap214") -> str:
    """Write the document as STEP (``STEPCAFControl_Writer``) or IGES (``IGESCAFControl_Writer``) with names,
    colours and layers, reals printed with 17 significant digits (:data:`symgeom.cad.files.REAL_FORMAT`), to a
    temporary file renamed at the end."""
    from symgeom.cad.files import REAL_FORMAT, iges_statics, print_to, quiet, step_statics
    from symgeom.io import atomic_path

    if fmt not in DOCUMENT_FORMATS:
        raise DocumentError(f"{fmt.upper()} has no XDE writer (names and colours)")
    p = Path(path)
    with atomic_path(p) as tmp, quiet():
        if fmt == "step":
            from OCP.STEPCAFControl import STEPCAFControl_Writer
            from OCP.STEPControl import STEPControl_AsIs
            from OCP.StepData import StepData_StepWriter

            step_statics(units, schema)
            w = STEPCAFControl_Writer()
            _modes(w)
            if not w.Transfer(document.doc, STEPControl_AsIs):
                raise DocumentError("the XDE writer could not translate the document to STEP")
            sw = StepData_StepWriter(w.ChangeWriter().Model())
            sw.FloatWriter().SetFormat(REAL_FORMAT)
            sw.SendModel(w.ChangeWriter().WS().Protocol())
            print_to(sw, tmp, path)
        else:
            from OCP.IGESCAFControl import IGESCAFControl_Writer
            from OCP.IGESData import IGESData_IGESWriter
            from OCP.IGESSelect import IGESSelect_WorkLibrary
            from OCP.Interface import Interface_Static

            iges_statics(units)
            Interface_Static.SetIVal_s("write.iges.brep.mode", 1)
            w = IGESCAFControl_Writer()
            _modes(w)
            if not w.Transfer(document.doc):
                raise DocumentError("the XDE writer could not translate the document to IGES")
            w.ComputeModel()
            iw = IGESData_IGESWriter(w.Model())
            iw.FloatWriter().SetFormat(REAL_FORMAT)
            iw.SendModel(IGESSelect_WorkLibrary.DefineProtocol_s())
            print_to(iw, tmp, path)
    return fmt


__all__ = [
    "DOCUMENT_FORMATS",
    "Document",
    "DocumentError",
    "Part",
    "face_successors",
    "occurrences",
    "part_edge",
    "parts",
    "read_document",
    "remeasure_parts",
    "replace_part_shape",
    "round_in_document",
    "same_numbering",
    "write_document",
]
