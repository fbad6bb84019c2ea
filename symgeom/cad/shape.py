"""Faces from surfaces, sewn into a shell, and the report of its free boundary (issue 14, items 5 and 8).

Each surface becomes a face over its whole parameter domain (``BRepBuilderAPI_MakeFace(surface, tol)``); the faces
are sewn with ``BRepBuilderAPI_Sewing`` at tolerance 1e-9 (shared boundaries written from the same rounded poles
close there), and the free edges left by the sewing are joined into wires with
``ShapeAnalysis_FreeBounds::ConnectEdgesToWires``. An open ring of blend patches has exactly two closed free
wires: the contact curves.

>>> from symgeom import io
>>> from symgeom.cad.occ import to_occ
>>> S = io.loads('{"type": "bezier-surface", "degree": [1, 1], "points": '
...              '[[["0","0","0"], ["0","1","0"]], [["1","0","0"], ["1","1","1"]]]}')
>>> shape, rep = sew_faces([make_face(to_occ(S))])
>>> rep["faces"], rep["free_edges"], [w["closed"] for w in rep["free_wires"]]
(1, 4, [True])
"""

from __future__ import annotations

from typing import Any

from symgeom.errors import InputError

SEWING_TOLERANCE = 1e-9


def make_face(surface: Any, tolerance: float = SEWING_TOLERANCE, name: str = "patch") -> Any:
    """A ``TopoDS_Face`` on the whole parameter domain of a ``Geom_Surface``."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace

    mk = BRepBuilderAPI_MakeFace(surface, tolerance)
    if not mk.IsDone():
        raise InputError(f"{name}: OCCT could not make a face of the surface (error {mk.Error()})")
    return mk.Face()


_KINDS = ("solid", "shell", "face", "wire", "edge", "vertex")


def subshapes(shape: Any, kind: str) -> list:
    """The sub-shapes of one kind (``"solid"``, ``"shell"``, ``"face"``, ``"wire"``, ``"edge"``, ``"vertex"``) in
    ``TopExp_Explorer`` order (a shared sub-shape once per occurrence), as their own types (``TopoDS.Face``...)."""
    from OCP import TopAbs
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    if kind not in _KINDS:
        raise ValueError(f"kind must be one of {', '.join(_KINDS)}, got {kind!r}")
    cast = getattr(TopoDS, kind.capitalize())
    out = []
    ex = TopExp_Explorer(shape, getattr(TopAbs, f"TopAbs_{kind.upper()}"))
    while ex.More():
        out.append(cast(ex.Current()))
        ex.Next()
    return out


def _unique(shape: Any, kind: Any) -> int:
    from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher
    from OCP.TopExp import TopExp

    m = IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher()
    TopExp.MapShapes_s(shape, kind, m)
    return m.Extent()


def _wire_info(wire: Any) -> dict:
    from OCP.BRep import BRep_Tool
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS, TopoDS_Vertex

    props = GProp_GProps()
    BRepGProp.LinearProperties_s(wire, props)
    v1, v2 = TopoDS_Vertex(), TopoDS_Vertex()
    TopExp.Vertices_s(TopoDS.Wire(wire), v1, v2)
    if v1.IsNull() or v2.IsNull():
        closed = True
    else:
        closed = v1.IsSame(v2) or BRep_Tool.Pnt_s(v1).Distance(BRep_Tool.Pnt_s(v2)) <= SEWING_TOLERANCE
    edges = [e for e in subshapes(wire, "edge") if not BRep_Tool.Degenerated_s(e)]
    return {"edges": len(edges), "closed": bool(closed), "length": props.Mass()}


def free_edges(shape: Any) -> list[Any]:
    """The edges of ``shape`` that bound exactly one face (degenerated edges, e.g. at a pole, left out)."""
    from OCP.BRep import BRep_Tool
    from OCP.collections import IndexedDataMap_TopoDS_Shape_List_TopoDS_Shape_TopTools_ShapeMapHasher as EdgeFaces
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS

    m = EdgeFaces()
    TopExp.MapShapesAndAncestors_s(shape, TopAbs_EDGE, TopAbs_FACE, m)
    out = []
    for i in range(1, m.Extent() + 1):
        e = m.FindKey(i)
        if m.FindFromIndex(i).Size() == 1 and not BRep_Tool.Degenerated_s(TopoDS.Edge(e)):
            out.append(e)
    return out


def free_boundary(shape: Any, tolerance: float = SEWING_TOLERANCE) -> tuple[list[Any], list[dict]]:
    """The free edges of a (sewn) shape joined into wires (``ShapeAnalysis_FreeBounds::ConnectEdgesToWires``):
    (wires, [{"edges", "closed", "length"}])."""
    from OCP.collections import HSequence_TopoDS_Shape
    from OCP.ShapeAnalysis import ShapeAnalysis_FreeBounds

    seq = HSequence_TopoDS_Shape()
    for e in free_edges(shape):
        seq.Append(e)
    if seq.Length() == 0:
        return [], []
    wires_seq = ShapeAnalysis_FreeBounds.ConnectEdgesToWires_s(seq, tolerance, False)
    wires = [wires_seq.Value(i) for i in range(1, wires_seq.Length() + 1)]
    return wires, [_wire_info(w) for w in wires]


def sew_faces(faces: list[Any], tolerance: float = SEWING_TOLERANCE) -> tuple[Any, dict]:
    """Sew faces with ``BRepBuilderAPI_Sewing(tolerance)``; returns (shape, report)."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Sewing
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE, TopAbs_SHELL

    if not faces:
        raise InputError("nothing to export: no faces")
    sew = BRepBuilderAPI_Sewing(tolerance)
    for f in faces:
        sew.Add(f)
    sew.Perform()
    shape = sew.SewedShape()
    free = free_edges(shape)
    _, wires = free_boundary(shape, tolerance)
    report = {
        "sewing_tolerance": tolerance,
        "faces": _unique(shape, TopAbs_FACE),
        "shells": _unique(shape, TopAbs_SHELL),
        "edges": _unique(shape, TopAbs_EDGE),
        "free_edges": len(free),
        "multiple_edges": sew.NbMultipleEdges(),
        "free_wires": wires,
        "free_wires_closed": all(w["closed"] for w in wires),
    }
    return shape, report


__all__ = ["SEWING_TOLERANCE", "free_boundary", "free_edges", "make_face", "sew_faces", "subshapes"]
