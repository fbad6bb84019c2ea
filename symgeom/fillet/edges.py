"""The edge table of a CAD shape (issue 15, item 1): OCCT's numbering of its edges and, for each, what symgeom
needs to know before rounding it.

Edges are numbered from 1 in the order of ``TopExp::MapShapes(shape, TopAbs_EDGE, map)`` over the whole shape
(compounds and multi-solid files included): the numbering FreeCAD shows as ``Edge1``, ``Edge2``, ... The faces
of an edge come from ``TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, map)`` and their types from
``BRepAdaptor_Surface::GetType``. An edge twice in one face (``BRep_Tool::IsClosed(edge, face)``) is a *seam*;
``BRep_Tool::Degenerated`` marks a *degenerate* edge (a cone's apex). An edge of one face is *free*, of more than
two *non-manifold*.

Convexity: with t the edge's tangent at its middle parameter, oriented as the edge runs in its first face F1,
and n1, n2 the outward normals of F1 and F2 there (the surface normal, flipped for a ``TopAbs_REVERSED`` face),
OCCT's convention puts F1's material on the side n1 x t (a face lies to the left of its boundary seen from
outside). F2 turns away from the outside across a convex edge, so

    (n1 x n2) . t > 0: convex (rounding removes material),  < 0: concave (a fillet adds material),

and normals parallel to within :data:`TANGENT_SINE` mean a smooth (*tangent*) edge, nothing to round. The sign is
taken at the middle point and checked at 1/4 and 3/4 of the parameter range: an edge whose sign changes is not
rounded.

``blend`` says whether the pair of faces is one symgeom's exact blends handle: a plane with a plane, sphere,
cylinder or cone (Dahl 2014, sec. 1.1.1: rationally stable for every radius), two spheres; two of sphere,
cylinder, cone only in the positions :func:`symgeom.blends.classify.classify` finds rational (touching spheres,
Thm 2.15), decided on the faces read as exact rationals (:mod:`symgeom.cad.reading`). Tori and B-spline faces are
not (yet) handled. ``exact`` says whether ``symgeom fillet`` rounds the edge exactly today
(:mod:`symgeom.fillet.rounding`): a closed edge (a ring, no ends) between a plane and a cone or a cylinder;
``reason`` says why not otherwise (an open edge of a blendable pair says so, "open edge ...").
Nothing heavy is measured: the table of a part of a few hundred edges
takes well under a second.

>>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
>>> table = edge_table(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape())
>>> len(table), table[0].face_types, table[0].convexity, table[0].length, table[0].blend, table[0].exact
(12, ('plane', 'plane'), 'convex', 3.0, True, False)
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

from symgeom.errors import InputError

TANGENT_SINE = 1e-7
"""|n1 x n2| below this (the sine of the angle between the outward normals) makes an edge *tangent*."""


QUADRICS = ("plane", "sphere", "cylinder", "cone")
"""The face types whose pairs symgeom's exact blends take (Laguerre data, :mod:`symgeom.laguerre.surfaces`)."""

_ARTICLE = {"bspline": "a B-spline", "bezier": "a Bezier", "other": "an other"}

MAX_EDGES = 100_000
"""The most edges a table lists (a bound on the work, far above real parts)."""


@dataclass(frozen=True)
class EdgeInfo:
    """One row of the edge table (see the module docstring)."""

    number: int
    face_types: tuple[str, ...]
    convexity: str
    length: float
    point: tuple[float, float, float]
    closed: bool
    seam: bool
    degenerate: bool
    exact: bool
    reason: str
    blend: bool = False

    def as_dict(self) -> dict:
        """The row as JSON data (``symgeom fillet --list-edges --json``)."""
        d = asdict(self)
        d["face_types"] = list(self.face_types)
        d["point"] = [x if math.isfinite(x) else None for x in self.point]  # JSON has no NaN
        d["length"] = self.length if math.isfinite(self.length) else None
        return d


def _edge_map(shape: Any) -> Any:
    from OCP.OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as ShapeMap
    from OCP.TopAbs import TopAbs_EDGE
    from OCP.TopExp import TopExp

    edges = ShapeMap()
    TopExp.MapShapes_s(shape, TopAbs_EDGE, edges)
    return edges


def _check_shape(shape: Any) -> None:
    if shape is None or not hasattr(shape, "IsNull") or shape.IsNull():
        raise InputError("the shape is empty")


def edge_by_number(shape: Any, n: int) -> Any:
    """The ``TopoDS_Edge`` numbered ``n`` (1-based MapShapes order); an :class:`InputError` when there is none.

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> edge_by_number(BRepPrimAPI_MakeBox(1.0, 1.0, 1.0).Shape(), 13)
    Traceback (most recent call last):
    ...
    symgeom.errors.InputError: edge 13: the shape has 12 edges (numbered 1 to 12)
    """
    from OCP.TopoDS import TopoDS

    _check_shape(shape)
    edges = _edge_map(shape)
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= edges.Extent():
        raise InputError(f"edge {n!r:.40}: the shape has {edges.Extent()} edges (numbered 1 to {edges.Extent()})")
    return TopoDS.Edge(edges.FindKey(n))


def face_type(face: Any) -> str:
    """The table's name of a face's surface type (:func:`symgeom.fillet.faces.surface_kind`)."""
    from symgeom.fillet.faces import surface_kind

    return surface_kind(face)


def _unit(v: Any) -> tuple[float, float, float] | None:
    x, y, z = v.X(), v.Y(), v.Z()
    m = math.sqrt(x * x + y * y + z * z)
    if not (m > 0 and math.isfinite(m)):
        return None
    return (x / m, y / m, z / m)


def _cross(a: tuple, b: tuple) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a: tuple, b: tuple) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _edge_in(face: Any, edge: Any) -> Any:
    """The edge as it is used in ``face`` (with that face's orientation of it)."""
    from OCP.TopAbs import TopAbs_EDGE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    ex = TopExp_Explorer(face, TopAbs_EDGE)
    while ex.More():
        if ex.Current().IsSame(edge):
            return TopoDS.Edge(ex.Current())
        ex.Next()
    return edge  # pragma: no cover - an ancestor face always holds the edge


def outward_normal(face: Any, edge: Any, u: float) -> tuple[float, float, float] | None:
    """The unit outward normal of ``face`` at the point of ``edge`` at parameter ``u`` (through the edge's curve
    on the face), flipped for a reversed face; None where the surface has no normal."""
    from OCP.BRepAdaptor import BRepAdaptor_Curve2d, BRepAdaptor_Surface
    from OCP.gp import gp_Pnt, gp_Vec
    from OCP.TopAbs import TopAbs_REVERSED

    uv = BRepAdaptor_Curve2d(edge, face).Value(u)
    p, du, dv = gp_Pnt(), gp_Vec(), gp_Vec()
    BRepAdaptor_Surface(face, False).D1(uv.X(), uv.Y(), p, du, dv)
    n = _unit(du.Crossed(dv))
    if n is None:
        return None
    return tuple(-x for x in n) if face.Orientation() == TopAbs_REVERSED else n


def _side(e1: Any, f1: Any, f2: Any, curve: Any, u: float) -> int | None:
    """+1 convex, -1 concave, 0 tangent, 2 a cusp (opposite normals) at parameter ``u``; None where a normal or
    the tangent cannot be evaluated."""
    from OCP.gp import gp_Pnt, gp_Vec
    from OCP.TopAbs import TopAbs_REVERSED

    try:
        p, d = gp_Pnt(), gp_Vec()
        curve.D1(u, p, d)
        t = _unit(d)
        n1, n2 = outward_normal(f1, e1, u), outward_normal(f2, e1, u)
    except Exception:  # OCCT's Standard_Failure: no curve on the face, a singular point
        return None
    if t is None or n1 is None or n2 is None:
        return None
    if e1.Orientation() == TopAbs_REVERSED:
        t = (-t[0], -t[1], -t[2])
    c = _cross(n1, n2)
    if math.sqrt(_dot(c, c)) < TANGENT_SINE:
        return 0 if _dot(n1, n2) > 0 else 2
    s = _dot(c, t)
    return 1 if s > 0 else -1


def _exact_pair(types: tuple[str, ...], f1: Any, f2: Any) -> tuple[bool, str]:
    """Whether symgeom's exact blends take the pair of faces, and why not (see the module docstring)."""
    a, b = sorted(types)
    for k in (a, b):
        if k not in QUADRICS:
            what = _ARTICLE.get(k, f"a {k}")
            return False, f"{what} face: symgeom's exact blends take planes, spheres, cylinders and cones"
    if "plane" in (a, b) or (a, b) == ("sphere", "sphere"):
        return True, ""
    try:
        from symgeom.blends.classify import classify

        cl = classify(_quadric(f1), _quadric(f2))
    except Exception as err:  # a face OCCT reads but the exact reader refuses: not rounded exactly
        return False, f"{a}/{b}: the faces could not be read exactly ({type(err).__name__})"
    if cl.stable:
        return True, ""
    return False, f"{a}/{b}: no rational blend in this position ({cl.configuration})"


def _quadric(face: Any) -> Any:
    """The face's surface as symgeom's exact Laguerre object (:func:`symgeom.cad.reading.analytic_json`, doubles
    to the simplest rationals within 1e-12)."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.TopAbs import TopAbs_REVERSED

    from symgeom.cad import reading
    from symgeom.cad.rationals import Rationalizer
    from symgeom.laguerre.surfaces import quadric_from_json

    r = Rationalizer(1e-12)
    doc = reading.analytic_json(
        BRepAdaptor_Surface(face), face_type(face), face.Orientation() == TopAbs_REVERSED, r, reading._Derived(r)
    )
    keep = ("type", "normal", "offset", "sphere", "spheres")
    return quadric_from_json({k: v for k, v in doc.items() if k in keep})


def _row(n: int, edge: Any, faces: list) -> EdgeInfo:
    from OCP.BRep import BRep_Tool
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.GCPnts import GCPnts_AbscissaPoint
    from OCP.TopExp import TopExp

    types = tuple(face_type(f) for f in faces)
    degenerate = BRep_Tool.Degenerated_s(edge)
    seam = any(BRep_Tool.IsClosed_s(edge, f) for f in faces)
    v0, v1 = TopExp.FirstVertex_s(edge), TopExp.LastVertex_s(edge)
    same_ends = not v0.IsNull() and v0.IsSame(v1)
    if degenerate:
        p = BRep_Tool.Pnt_s(v0) if not v0.IsNull() else None
        point = (p.X(), p.Y(), p.Z()) if p is not None else (math.nan,) * 3
        return EdgeInfo(n, types, "degenerate", 0.0, point, True, seam, True, False, "a degenerate edge (a point)")
    curve = BRepAdaptor_Curve(edge)
    a, b = curve.FirstParameter(), curve.LastParameter()
    mid = (a + b) / 2
    p = curve.Value(mid)
    point = (p.X(), p.Y(), p.Z())
    try:
        length = GCPnts_AbscissaPoint.Length_s(curve)
    except Exception:  # OCCT's Standard_Failure on a curve it cannot measure
        length = math.nan
    closed = bool(BRep_Tool.IsClosed_s(edge) or same_ends)

    def row(convexity: str, exact: bool, reason: str, blend: bool = False) -> EdgeInfo:
        return EdgeInfo(n, types, convexity, length, point, closed, seam, False, exact, reason, blend)

    if seam:
        return row("seam", False, f"the seam of a {types[0]} face (the same edge twice in one face)")
    if not faces:
        return row("free", False, "an edge of no face")
    if len(faces) == 1:
        return row("free", False, f"an edge of one face only (a {types[0]}): an open shell's boundary")
    if len(faces) > 2:
        return row("non-manifold", False, f"an edge of {len(faces)} faces")
    f1, f2 = faces
    e1 = _edge_in(f1, edge)
    sides = [_side(e1, f1, f2, curve, u) for u in (mid, a + (b - a) / 4, a + 3 * (b - a) / 4)]
    if sides[0] is None:
        return row("tangent", False, "the faces' normals cannot be evaluated at the middle of the edge")
    convexity = {1: "convex", -1: "concave", 0: "tangent", 2: "tangent"}[sides[0]]
    if sides[0] == 0:
        return row(convexity, False, "the faces are tangent along the edge (a smooth edge): nothing to round")
    if sides[0] == 2:
        return row(convexity, False, "the faces meet at a cusp (opposite normals): no ball rolls between them")
    if any(s is not None and s != sides[0] for s in sides[1:]):
        return row(convexity, False, "the edge changes from convex to concave (or turns tangent) along its length")
    blend, reason = _exact_pair(types, f1, f2)
    if not blend:
        return row(convexity, False, reason)
    why = _not_rounded_yet(types, closed)
    return row(convexity, not why, why, True)


def _not_rounded_yet(types: tuple[str, ...], closed: bool) -> str:
    """Why :func:`symgeom.fillet.rounding.round_edges` does not round an edge between faces that have an exact
    blend ("" when it does): the same limits it enforces."""
    if not closed:
        return "open edge (its ends meet other faces): only closed edges are rounded exactly so far"
    if sorted(types) not in (["cone", "plane"], ["cylinder", "plane"]):
        return f"{'/'.join(sorted(types))}: only closed plane/cone and plane/cylinder edges are rounded exactly so far"
    return ""


def edge_table(shape: Any) -> list[EdgeInfo]:
    """One :class:`EdgeInfo` per edge of ``shape``, in MapShapes order (``number`` 1, 2, ...).

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder
    >>> table = edge_table(BRepPrimAPI_MakeCylinder(1.0, 2.0).Shape())
    >>> [(e.number, e.face_types, e.convexity, e.closed) for e in table]
    [(1, ('cylinder', 'plane'), 'convex', True), (2, ('cylinder',), 'seam', False), \
(3, ('cylinder', 'plane'), 'convex', True)]
    """
    from OCP.OCP.collections import IndexedDataMap_TopoDS_Shape_List_TopoDS_Shape_TopTools_ShapeMapHasher as DataMap
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS

    _check_shape(shape)
    edges = _edge_map(shape)
    if edges.Extent() > MAX_EDGES:
        raise InputError(f"the shape has {edges.Extent()} edges; the edge table lists at most {MAX_EDGES}")
    ancestors = DataMap()
    TopExp.MapShapesAndAncestors_s(shape, TopAbs_EDGE, TopAbs_FACE, ancestors)
    table = []
    for n in range(1, edges.Extent() + 1):
        edge = TopoDS.Edge(edges.FindKey(n))
        faces: list = []
        if ancestors.Contains(edge):
            for f in ancestors.FindFromKey(edge):
                f = TopoDS.Face(f)
                if not any(f.IsSame(g) for g in faces):
                    faces.append(f)
        table.append(_row(n, edge, faces))
    return table


__all__ = ["EdgeInfo", "edge_by_number", "edge_table", "face_type", "outward_normal"]
