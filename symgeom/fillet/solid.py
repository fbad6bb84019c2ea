"""The rounded solid in OCCT (issue 15, item 5): the two faces of a closed edge trimmed at the exact contact curves,
the blend faces inserted, everything sewn into one closed solid and checked; and the measures of the report
(volume, validity, OCCT's own fillet of the same edge).

The route: the blend ring is exported as sewn faces with positive weights (:func:`symgeom.cad.exporting.
build_shape`); its free boundary is two closed wires, the contact curves, as 3-D rational Bezier edges exactly on
the patches' boundaries. Each of the two faces of the edge is rebuilt on its own surface (the one read, unchanged)
from its wires without the rounded edge (and without its seam) plus the contact wire of its side; OCCT adds the
pcurves (projection, :class:`ShapeFix_Face`; the tolerance reached is reported) and the seam of a cone. Where the
cone's seam line meets the contact curve inside one of its edges (not at a vertex), that edge is first split there
in the blend shell (:func:`split_at_seam`), so the seam starts at a vertex both faces share. The new
faces, the blend faces and the untouched faces are sewn (``BRepBuilderAPI_Sewing``), made a solid and fixed
(``ShapeFix_Solid``), then checked with ``BRepCheck_Analyzer``. Trimming and sewing ourselves (rather than editing
the result of ``BRepFilletAPI_MakeFillet``) works also where OCCT's fillet fails.

>>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
>>> box = BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape()
>>> round(volume(box), 12), count_solids(box), is_valid(box)
(6.0, 1, True)
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from symgeom.cad.shape import subshapes
from symgeom.errors import InputError

SEW_TOLERANCE = 1e-7
"""The sewing tolerance of the rounded solid (OCCT's default confusion tolerance)."""


def volume(shape: Any) -> float:
    """The volume of a shape (``BRepGProp::VolumeProperties``)."""
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    g = GProp_GProps()
    BRepGProp.VolumeProperties_s(shape, g)
    return g.Mass()


def count_solids(shape: Any) -> int:
    return len(subshapes(shape, "solid"))


def is_valid(shape: Any) -> bool:
    from OCP.BRepCheck import BRepCheck_Analyzer

    return bool(BRepCheck_Analyzer(shape).IsValid())


def solid_report(radius: Any, rows: list[dict], before: float, after: Any) -> dict:
    """The report of a rounding: the radius, the edges' rows, the volume before and after, and whether the
    result ``after`` is valid and how many solids it has (the same for a plain shape and an XDE document)."""
    return {
        "radius": str(radius),
        "edges": rows,
        "volume": {"before": before, "after": volume(after)},
        "valid": is_valid(after),
        "solids": count_solids(after),
    }


def max_tolerance(shape: Any) -> float:
    """The largest edge tolerance of the shape."""
    from OCP.BRep import BRep_Tool

    return max((BRep_Tool.Tolerance_s(e) for e in subshapes(shape, "edge")), default=0.0)


def pcurve_deviation(shape: Any, samples: int = 33) -> float:
    """The largest distance between an edge's 3-D curve and its curves on its faces (evaluated on the faces'
    surfaces), over ``samples`` points of every edge of every face: what the edge tolerances must cover."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepAdaptor import BRepAdaptor_Curve, BRepAdaptor_Curve2d, BRepAdaptor_Surface

    worst = 0.0
    for f in all_faces(shape):
        surf = BRepAdaptor_Surface(f, False)
        for e in _edges_of(f):
            if BRep_Tool.Degenerated_s(e):
                continue
            c3, c2 = BRepAdaptor_Curve(e), BRepAdaptor_Curve2d(e, f)
            for t in np.linspace(c3.FirstParameter(), c3.LastParameter(), samples):
                uv = c2.Value(float(t))
                worst = max(worst, c3.Value(float(t)).Distance(surf.Value(uv.X(), uv.Y())))
    return worst


def _deviation(edge: Any, face: Any, samples: int) -> float:
    from OCP.BRepAdaptor import BRepAdaptor_Curve, BRepAdaptor_Curve2d, BRepAdaptor_Surface

    c3, c2, surf = BRepAdaptor_Curve(edge), BRepAdaptor_Curve2d(edge, face), BRepAdaptor_Surface(face, False)
    worst = 0.0
    for t in np.linspace(c3.FirstParameter(), c3.LastParameter(), samples):
        uv = c2.Value(float(t))
        worst = max(worst, c3.Value(float(t)).Distance(surf.Value(uv.X(), uv.Y())))
    return worst


def refine_pcurves(shape: Any, edges: list, samples: int = 200) -> int:
    """Replace the curves on the faces (planes, cones, cylinders, the blend's patches) of the given edges (the
    contact curves and the blend's seams) by
    interpolating cubic B-splines (``Geom2dAPI_Interpolate``) through the exact projections
    (``ShapeAnalysis_Surface::ValueOfUV``) of ``samples`` points of the 3-D curve, at the 3-D curve's own
    parameters (same parameter), the angle unwrapped next to the curve OCCT projected first; returns how many
    were replaced. OCCT's projection leaves about 1e-6 on a cone (and sewing may split an edge without keeping the
    same parameter on the other face); this leaves the distance between the 3-D curve and the surface read (about
    1e-11)."""
    import math

    from OCP.BRep import BRep_Builder, BRep_Tool
    from OCP.BRepAdaptor import BRepAdaptor_Curve, BRepAdaptor_Curve2d
    from OCP.Geom2dAPI import Geom2dAPI_Interpolate
    from OCP.gp import gp_Pnt2d
    from OCP.OCP.collections import HArray1_double, HArray1_gp_Pnt2d
    from OCP.ShapeAnalysis import ShapeAnalysis_Surface

    from symgeom.fillet.faces import surface_kind

    builder = BRep_Builder()
    done = 0
    for f in all_faces(shape):
        kind = surface_kind(f)
        if kind not in ("plane", "cone", "cylinder", "bezier", "bspline"):
            continue
        period = 2 * math.pi if kind in ("cone", "cylinder") else 0.0
        sas = ShapeAnalysis_Surface(BRep_Tool.Surface_s(f))
        for e in _edges_of(f):
            if not any(e.IsSame(g) for g in edges) or BRep_Tool.IsClosed_s(e, f):
                continue
            c3, c2 = BRepAdaptor_Curve(e), BRepAdaptor_Curve2d(e, f)
            pts, prm = HArray1_gp_Pnt2d(1, samples), HArray1_double(1, samples)
            for i, t in enumerate(np.linspace(c3.FirstParameter(), c3.LastParameter(), samples)):
                uv = sas.ValueOfUV(c3.Value(float(t)), 1e-12)
                ref = c2.Value(float(t))
                u = uv.X() + (period * round((ref.X() - uv.X()) / period) if period else 0.0)
                pts.SetValue(i + 1, gp_Pnt2d(u, uv.Y()))
                prm.SetValue(i + 1, float(t))
            it = Geom2dAPI_Interpolate(pts, prm, False, 1e-12)
            it.Perform()
            if it.IsDone():
                builder.UpdateEdge(e, it.Curve(), f, 0.0)
                done += 1
    return done


def tighten_tolerances(shape: Any, edges: list, floor: float, samples: int = 101) -> float:
    """Set the tolerance of each of ``edges`` to max(floor, 2 x its measured distance to its curves on its faces)
    when that is below the tolerance it has (OCCT's projection set it from its own, cruder estimate; OCCT 8 reports
    no edge tolerance below its confusion value 1e-7); returns the largest distance measured."""
    from OCP.BRep import BRep_Tool
    from OCP.ShapeFix import ShapeFix_ShapeTolerance
    from OCP.TopAbs import TopAbs_EDGE

    fix = ShapeFix_ShapeTolerance()
    worst = 0.0
    for e in edges:
        dev = max((_deviation(e, f, samples) for f in edge_faces(shape, e)), default=0.0)
        tol = max(floor, 2 * dev)
        if tol < BRep_Tool.Tolerance_s(e):
            fix.SetTolerance(e, tol, TopAbs_EDGE)
        worst = max(worst, dev)
    return worst


def edges_of_faces(faces: list) -> list:
    """The distinct edges of the faces."""
    out: list = []
    for f in faces:
        for e in _edges_of(f):
            if not any(e.IsSame(g) for g in out):
                out.append(e)
    return out


def seam_edges(shape: Any) -> list:
    """The seam edges of the shape's faces."""
    from OCP.BRep import BRep_Tool

    out: list = []
    for f in all_faces(shape):
        for e in _edges_of(f):
            if BRep_Tool.IsClosed_s(e, f) and not any(e.IsSame(g) for g in out):
                out.append(e)
    return out


def edge_faces(shape: Any, edge: Any) -> list:
    """The distinct faces of ``shape`` that contain ``edge``."""
    from OCP.collections import IndexedDataMap_TopoDS_Shape_List_TopoDS_Shape_TopTools_ShapeMapHasher as Map
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS

    m = Map()
    TopExp.MapShapesAndAncestors_s(shape, TopAbs_EDGE, TopAbs_FACE, m)
    out: list = []
    if not m.Contains(edge):
        return out
    for f in m.FindFromKey(edge):
        if not any(f.IsSame(g) for g in out):
            out.append(TopoDS.Face(f))
    return out


def face_numbers(shape: Any, faces: list) -> list[int]:
    """The 1-based MapShapes numbers of faces."""
    from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as ShapeMap
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopExp import TopExp

    m = ShapeMap()
    TopExp.MapShapes_s(shape, TopAbs_FACE, m)
    return [m.FindIndex(f) for f in faces]


def all_faces(shape: Any) -> list:
    from symgeom.cad.measure import faces_of

    return faces_of(shape)


def is_closed_edge(edge: Any) -> bool:
    from OCP.BRep import BRep_Tool
    from OCP.TopExp import TopExp

    v0, v1 = TopExp.FirstVertex_s(edge), TopExp.LastVertex_s(edge)
    return bool(BRep_Tool.IsClosed_s(edge) or (not v0.IsNull() and v0.IsSame(v1)))


def edge_signature(edge: Any) -> tuple[np.ndarray, float]:
    """The middle point and length of an edge (to find it again after another edge was rounded)."""
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.GCPnts import GCPnts_AbscissaPoint

    c = BRepAdaptor_Curve(edge)
    p = c.Value(0.5 * (c.FirstParameter() + c.LastParameter()))
    return np.array([p.X(), p.Y(), p.Z()]), GCPnts_AbscissaPoint.Length_s(c)


def find_edge(shape: Any, signature: tuple[np.ndarray, float], tol: float = 1e-6) -> Any | None:
    for e in subshapes(shape, "edge"):
        p, L = edge_signature(e)
        if np.linalg.norm(p - signature[0]) < tol and abs(L - signature[1]) < tol:
            return e
    return None


def _edges_of(shape: Any) -> list:
    return subshapes(shape, "edge")


def _wires_of(face: Any) -> list:
    return subshapes(face, "wire")


def curve_points(wire: Any, n: int = 24) -> np.ndarray:
    """Points along the edges of a wire (n per edge)."""
    from OCP.BRepAdaptor import BRepAdaptor_Curve

    pts = []
    for e in _edges_of(wire):
        c = BRepAdaptor_Curve(e)
        for t in np.linspace(c.FirstParameter(), c.LastParameter(), n):
            p = c.Value(float(t))
            pts.append((p.X(), p.Y(), p.Z()))
    return np.array(pts)


def points_inside_face(face: Any, pts: np.ndarray, tol: float = 1e-7) -> bool:
    """Do the points (on the face's surface) all lie inside the face's boundary (``BRepClass_FaceClassifier``)?"""
    from OCP.BRepClass import BRepClass_FaceClassifier
    from OCP.gp import gp_Pnt
    from OCP.TopAbs import TopAbs_OUT

    for p in pts:
        cls = BRepClass_FaceClassifier(face, gp_Pnt(*(float(x) for x in p)), tol)
        if cls.State() == TopAbs_OUT:
            return False
    return True


def trimmed_face(face: Any, edge: Any, contact: Any, tol: float) -> Any:
    """``face`` rebuilt on its own surface with the wire of ``edge`` replaced by the wire ``contact``: its other
    wires kept, the edge and the face's seam edges dropped, the remaining edges of the edge's wire joined into
    wires again; pcurves, wire orientation and a missing seam fixed by ``ShapeFix_Face``."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
    from OCP.collections import HSequence_TopoDS_Shape
    from OCP.ShapeAnalysis import ShapeAnalysis_FreeBounds
    from OCP.ShapeFix import ShapeFix_Face
    from OCP.TopAbs import TopAbs_REVERSED
    from OCP.TopoDS import TopoDS

    surface = BRep_Tool.Surface_s(face)
    keep: list = []
    loose = HSequence_TopoDS_Shape()
    for w in _wires_of(face):
        es = _edges_of(w)
        if not any(e.IsSame(edge) for e in es):
            keep.append(w)
            continue
        for e in es:
            if e.IsSame(edge) or BRep_Tool.IsClosed_s(e, face) or BRep_Tool.Degenerated_s(e):
                continue
            loose.Append(e)
    if loose.Length():
        seq = ShapeAnalysis_FreeBounds.ConnectEdgesToWires_s(loose, tol, True)
        keep += [TopoDS.Wire(seq.Value(i)) for i in range(1, seq.Length() + 1)]
    mk = BRepBuilderAPI_MakeFace(surface, TopoDS.Wire(contact), True)
    if not mk.IsDone():
        raise InputError(f"OCCT could not make a face of the contact curve (error {mk.Error()})")
    for w in keep:
        mk.Add(w)
    fix = ShapeFix_Face(mk.Face())
    fix.SetPrecision(tol)
    fix.SetMaxTolerance(1e-6)
    fix.Perform()
    out = TopoDS.Face(fix.Face())
    if face.Orientation() == TopAbs_REVERSED:
        out = TopoDS.Face(out.Reversed())
    return out


def _seam_crossings(face: Any, edge: Any, samples: int = 64) -> list[float]:
    """The parameters (inside the edge, away from its ends) where the edge's 3-D curve crosses the seam line u = 0
    of the cone or cylinder of ``face``: where the angle u of the points' projections wraps, then refined by
    bisection of the sign of the point's coordinate along the surface's y direction (zero on the seam)."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepAdaptor import BRepAdaptor_Curve, BRepAdaptor_Surface
    from OCP.ShapeAnalysis import ShapeAnalysis_Surface

    from symgeom.fillet.faces import surface_kind

    kind = surface_kind(face)
    if kind not in ("cone", "cylinder"):
        return []
    ad = BRepAdaptor_Surface(face, False)
    ax3 = (ad.Cone() if kind == "cone" else ad.Cylinder()).Position()
    o, y = ax3.Location(), ax3.YDirection()
    sas = ShapeAnalysis_Surface(BRep_Tool.Surface_s(face))
    c = BRepAdaptor_Curve(edge)
    t0, t1 = c.FirstParameter(), c.LastParameter()

    def side(t: float) -> float:
        p = c.Value(t)
        return (p.X() - o.X()) * y.X() + (p.Y() - o.Y()) * y.Y() + (p.Z() - o.Z()) * y.Z()

    ts = np.linspace(t0, t1, samples)
    us = [sas.ValueOfUV(c.Value(float(t)), 1e-12).X() for t in ts]
    out = []
    for k in range(samples - 1):
        if abs(us[k + 1] - us[k]) < np.pi:
            continue
        a, b = float(ts[k]), float(ts[k + 1])
        fa = side(a)
        for _ in range(200):
            m = 0.5 * (a + b)
            if m in (a, b):
                break
            if (side(m) > 0) == (fa > 0):
                a, fa = m, side(m)
            else:
                b = m
        t = 0.5 * (a + b)
        ends = (c.Value(t0), c.Value(t1))
        if min(c.Value(t).Distance(p) for p in ends) > 1e-6:
            out.append(t)
    return out


def split_at_seam(shell: Any, face: Any, wire: Any, tol: float = 1e-9) -> tuple[Any, int]:
    """The blend ``shell`` with every edge of the contact ``wire`` that crosses the seam of ``face`` (a cone or
    cylinder) split there into two edges (``ShapeFix_SplitTool``, the same curve on both sides), so that the face
    rebuilt on the contact wire has a vertex where its seam starts (else OCCT's fix splits the edge on the face
    alone and the sewing leaves it free); (the new shell, how many edges were split)."""
    from OCP.BRep import BRep_Builder
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
    from OCP.ShapeBuild import ShapeBuild_ReShape
    from OCP.ShapeFix import ShapeFix_SplitTool
    from OCP.TopAbs import TopAbs_FORWARD
    from OCP.TopoDS import TopoDS, TopoDS_Compound, TopoDS_Edge

    reshape = ShapeBuild_ReShape()
    done = 0
    for e in _edges_of(wire):
        params = _seam_crossings(face, e)
        if len(params) != 1:
            if params:
                raise InputError("a contact curve crosses the cone's seam more than once in one edge")
            continue
        (f,) = [g for g in all_faces(shell) if any(x.IsSame(e) for x in _edges_of(g))]
        t = params[0]
        ef = TopoDS.Edge(e.Oriented(TopAbs_FORWARD))
        v = BRepBuilderAPI_MakeVertex(BRepAdaptor_Curve(ef).Value(t)).Vertex()
        e1, e2 = TopoDS_Edge(), TopoDS_Edge()
        if not ShapeFix_SplitTool().SplitEdge(ef, t, v, f, e1, e2, tol, tol):
            raise InputError("OCCT could not split a contact curve at the cone's seam")
        comp = TopoDS_Compound()
        b = BRep_Builder()
        b.MakeCompound(comp)
        b.Add(comp, e1)
        b.Add(comp, e2)
        reshape.Replace(ef, comp)
        done += 1
    return (reshape.Apply(shell) if done else shell), done


def assemble(shape: Any, replaced: list, new_faces: list, tol: float = SEW_TOLERANCE) -> Any:
    """Sew the faces of ``shape`` except ``replaced``, with ``new_faces``, into one solid, fixed by
    ``ShapeFix_Solid``; an :class:`InputError` (with what went wrong) unless the result is one closed solid."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeSolid, BRepBuilderAPI_Sewing
    from OCP.ShapeFix import ShapeFix_Solid
    from OCP.TopAbs import TopAbs_SHELL
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    sew = BRepBuilderAPI_Sewing(tol)
    for f in all_faces(shape):
        if not any(f.IsSame(g) for g in replaced):
            sew.Add(f)
    for f in new_faces:
        sew.Add(f)
    sew.Perform()
    sewn = sew.SewedShape()
    shells = []
    ex = TopExp_Explorer(sewn, TopAbs_SHELL)
    while ex.More():
        shells.append(TopoDS.Shell(ex.Current()))
        ex.Next()
    if len(shells) != 1:
        raise InputError(f"sewing gave {len(shells)} shells, not one")
    from symgeom.cad.shape import free_edges

    if free_edges(shells[0]):
        raise InputError(f"the sewn shell is open ({len(free_edges(shells[0]))} free edges)")
    mk = BRepBuilderAPI_MakeSolid(shells[0])
    if not mk.IsDone():
        raise InputError("OCCT could not make a solid of the sewn shell")
    fix = ShapeFix_Solid(mk.Solid())
    fix.Perform()
    return fix.Solid()


def solids_of(shape: Any) -> list:
    return subshapes(shape, "solid")


def rebuild(shape: Any, replaced: list, new_faces: list, tol: float = SEW_TOLERANCE) -> Any:
    """:func:`assemble` on the solid of ``shape`` that holds the replaced faces; with several solids (a compound
    or multi-solid file) the others are kept as they are, in a compound in their order."""
    from OCP.BRep import BRep_Builder
    from OCP.TopoDS import TopoDS_Compound

    solids = solids_of(shape)
    if len(solids) <= 1:
        return assemble(shape, replaced, new_faces, tol)

    def holds(solid: Any) -> bool:
        return any(f.IsSame(replaced[0]) for f in subshapes(solid, "face"))

    comp = TopoDS_Compound()
    b = BRep_Builder()
    b.MakeCompound(comp)
    for s in solids:
        b.Add(comp, assemble(s, replaced, new_faces, tol) if holds(s) else s)
    return comp


def occt_fillet(shape: Any, edge: Any, R: float) -> tuple[Any, list, float]:
    """``BRepFilletAPI_MakeFillet`` of one edge at radius R (default settings): the result, its new faces (as they
    are oriented in the result) and the seconds it took."""
    from OCP.BRepFilletAPI import BRepFilletAPI_MakeFillet
    from OCP.TopoDS import TopoDS

    t0 = time.perf_counter()
    mk = BRepFilletAPI_MakeFillet(shape)
    mk.Add(R, edge)
    mk.Build()
    if not mk.IsDone():
        raise InputError(f"OCCT's BRepFilletAPI_MakeFillet failed ({mk.NbFaultyContours()} faulty contours)")
    result = mk.Shape()
    seconds = time.perf_counter() - t0
    new = []
    for i in range(1, mk.NbContours() + 1):
        for f in mk.NewFaces(i):
            new.append(TopoDS.Face(f))
    faces = [f for f in all_faces(result) if any(f.IsSame(g) for g in new)]
    return result, faces, seconds


def centroid(face: Any) -> np.ndarray:
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    g = GProp_GProps()
    BRepGProp.SurfaceProperties_s(face, g)
    c = g.CentreOfMass()
    return np.array([c.X(), c.Y(), c.Z()])


def matching_faces(shape: Any, centres: list[np.ndarray], tol: float = 1e-6) -> list:
    """The faces of ``shape`` whose centroids are among ``centres`` (the blend faces, found again after sewing or
    a file round trip)."""
    out = []
    for f in all_faces(shape):
        c = centroid(f)
        if any(np.linalg.norm(c - x) < tol for x in centres):
            out.append(f)
    return out


__all__ = [
    "SEW_TOLERANCE",
    "assemble",
    "centroid",
    "count_solids",
    "curve_points",
    "edge_faces",
    "edge_signature",
    "edges_of_faces",
    "face_numbers",
    "find_edge",
    "is_closed_edge",
    "is_valid",
    "matching_faces",
    "max_tolerance",
    "occt_fillet",
    "pcurve_deviation",
    "points_inside_face",
    "rebuild",
    "refine_pcurves",
    "seam_edges",
    "solid_report",
    "solids_of",
    "split_at_seam",
    "tighten_tolerances",
    "trimmed_face",
    "volume",
]
