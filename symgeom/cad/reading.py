"""OCCT shapes back to exact symgeom JSON: the pipeline behind ``symgeom import`` (issue 14, items 1 and 6).

Every face is read through ``BRepAdaptor_Surface`` (its location applied) and every edge that bounds no face
through ``BRepAdaptor_Curve``; each double becomes a rational (:class:`~symgeom.cad.rationals.Rationalizer`:
the simplest rational within the tolerance, or the double's exact value). What is emitted:

* Bezier and B-spline faces: the geometry schema of :mod:`symgeom.io` (weight points ``(w, w x, w y, w z)``, weight
  first, ``w x`` the exact product of the rationals read; periodic B-splines are made non-periodic first, full knot
  vectors; a B-spline with the single span [0, 1] and end multiplicities k + 1 is the Bezier object STEP and IGES
  wrote it for, and comes back as one); they are the ``patches`` of the output, so a file of such faces is a
  ``surface-set`` that every reader of geometry JSON accepts;
* planes, spheres, cylinders and cones: the Laguerre form of :func:`symgeom.laguerre.surfaces.quadric_from_json`,
  oriented by the face (``n . x = h`` with ``n`` the face normal; a sphere's or cone's oriented radius is minus the
  radius when the normal points away from the centre or axis, Dahl 2014 sec. 2.2), with the normal and axis kept
  as read (``"unit_exact"`` says whether n . n = 1 exactly, which ``quadric_from_json`` needs); a cone's
  ``cos``/``sin`` of the semi-angle are derived values, rounded (reported as ``derived_max_error``);
* tori: ``{"type": "torus", "center", "axis", "x_axis", "major_radius", "minor_radius", "normals"}``;
* edges: lines, circles, Bezier and B-spline curves;
* seams: two patch faces that share an edge along whole sides of their parameter rectangles give a seam of the
  surface set, kept when the two boundary curves read are exactly the same parametrized curve.

>>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
>>> doc = import_shape(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape())
>>> doc["type"], len(doc["faces"]), doc["faces"][1]["surface"]
('cad-import', 6, {'type': 'plane', 'normal': ['1', '0', '0'], 'offset': '1', 'unit_exact': True})
"""

from __future__ import annotations

import math
from typing import Any

from flint import fmpq

from symgeom.cad.rationals import Rationalizer
from symgeom.errors import InputError
from symgeom.exact.grammar import number_to_string

_num = number_to_string


def _vec(r: Rationalizer, v: Any) -> list[fmpq]:
    return [r(v.X()), r(v.Y()), r(v.Z())]


def _dot(a: list, b: list) -> fmpq:
    return sum((x * y for x, y in zip(a, b)), fmpq(0))


def _strs(xs: list) -> list[str]:
    return [_num(x) for x in xs]


class _Derived:
    """Rationals of values derived from the doubles (cos and sin of an angle), with the error made."""

    def __init__(self, r: Rationalizer) -> None:
        self.r = r
        self.max_error = 0.0

    def __call__(self, value_mp: Any) -> fmpq:
        import mpmath

        with mpmath.workdps(40):
            f = float(value_mp)
            q = self.r(f) if self.r.tolerance > 0 else fmpq(*float(f).as_integer_ratio())
            err = abs(mpmath.mpf(int(q.p)) / int(q.q) - value_mp)
            self.max_error = max(self.max_error, float(err))
        return q


def _frame(r: Rationalizer, ax3: Any) -> dict:
    return {
        "location": _vec(r, ax3.Location()),
        "z": _vec(r, ax3.Direction()),
        "x": _vec(r, ax3.XDirection()),
        "direct": bool(ax3.Direct()) if hasattr(ax3, "Direct") else True,  # a gp_Ax2 is always right-handed
    }


def _frame_json(fr: dict) -> dict:
    return {"location": _strs(fr["location"]), "z": _strs(fr["z"]), "x": _strs(fr["x"]), "direct": fr["direct"]}


def _weight_point(w: fmpq | None, p: list[fmpq]) -> list[str]:
    return _strs(p) if w is None else _strs([w, *(w * x for x in p)])


def _full_knots(r: Rationalizer, values: list[float], mults: list[int]) -> list[str]:
    out = []
    for x, m in zip(values, mults):
        out += [_num(r(x))] * m
    return out


def bezier_surface_json(srf: Any, r: Rationalizer) -> dict:
    """A ``Geom_BezierSurface`` in the geometry schema."""
    rational = bool(srf.IsURational() or srf.IsVRational())
    nu, nv = srf.NbUPoles(), srf.NbVPoles()
    pts = [
        [_weight_point(r(srf.Weight(i, j)) if rational else None, _vec(r, srf.Pole(i, j))) for j in range(1, nv + 1)]
        for i in range(1, nu + 1)
    ]
    return {"type": "bezier-surface", "rational": rational, "degree": [srf.UDegree(), srf.VDegree()], "points": pts}


def bspline_surface_json(srf: Any, r: Rationalizer) -> dict:
    """A ``Geom_BSplineSurface`` in the geometry schema (made non-periodic first, knots in full)."""

    if srf.IsUPeriodic() or srf.IsVPeriodic():
        srf = srf.Copy()
        if srf.IsUPeriodic():
            srf.SetUNotPeriodic()
        if srf.IsVPeriodic():
            srf.SetVNotPeriodic()
    rational = bool(srf.IsURational() or srf.IsVRational())
    nu, nv = srf.NbUPoles(), srf.NbVPoles()
    ku = _full_knots(
        r,
        [srf.UKnot(i) for i in range(1, srf.NbUKnots() + 1)],
        [srf.UMultiplicity(i) for i in range(1, srf.NbUKnots() + 1)],
    )
    kv = _full_knots(
        r,
        [srf.VKnot(i) for i in range(1, srf.NbVKnots() + 1)],
        [srf.VMultiplicity(i) for i in range(1, srf.NbVKnots() + 1)],
    )
    pts = [
        [_weight_point(r(srf.Weight(i, j)) if rational else None, _vec(r, srf.Pole(i, j))) for j in range(1, nv + 1)]
        for i in range(1, nu + 1)
    ]
    deg = [srf.UDegree(), srf.VDegree()]
    if _bezier_knots(ku, deg[0]) and _bezier_knots(kv, deg[1]):
        return {"type": "bezier-surface", "rational": rational, "degree": deg, "points": pts}
    return {"type": "bspline-surface", "rational": rational, "degree": deg, "knots": [ku, kv], "points": pts}


def _bezier_knots(knots: list[str], degree: int) -> bool:
    """Is the full knot vector [0]*(k+1) + [1]*(k+1), i.e. the B-spline is a Bezier object (STEP and IGES write
    Bezier surfaces so)?"""
    return knots == ["0"] * (degree + 1) + ["1"] * (degree + 1)


def bezier_curve_json(c: Any, r: Rationalizer) -> dict:
    """A ``Geom_BezierCurve`` in the geometry schema."""
    rational = bool(c.IsRational())
    pts = [_weight_point(r(c.Weight(i)) if rational else None, _vec(r, c.Pole(i))) for i in range(1, c.NbPoles() + 1)]
    return {"type": "bezier-curve", "rational": rational, "degree": c.Degree(), "points": pts}


def bspline_curve_json(c: Any, r: Rationalizer) -> dict:
    """A ``Geom_BSplineCurve`` in the geometry schema (made non-periodic first, knots in full)."""

    if c.IsPeriodic():
        c = c.Copy()
        c.SetNotPeriodic()
    rational = bool(c.IsRational())
    knots = _full_knots(
        r, [c.Knot(i) for i in range(1, c.NbKnots() + 1)], [c.Multiplicity(i) for i in range(1, c.NbKnots() + 1)]
    )
    pts = [_weight_point(r(c.Weight(i)) if rational else None, _vec(r, c.Pole(i))) for i in range(1, c.NbPoles() + 1)]
    if _bezier_knots(knots, c.Degree()):
        return {"type": "bezier-curve", "rational": rational, "degree": c.Degree(), "points": pts}
    return {"type": "bspline-curve", "rational": rational, "degree": c.Degree(), "knots": knots, "points": pts}


def _orientation_sign(ax3: Any, reversed_face: bool) -> int:
    """+1 when the face normal is the frame's outward/Z-side normal (direct frame, forward face)."""
    s = 1 if ax3.Direct() else -1
    return -s if reversed_face else s


def analytic_json(ad: Any, kind: str, reversed_face: bool, r: Rationalizer, derived: _Derived) -> dict:
    """Plane, sphere, cylinder, cone or torus of a ``BRepAdaptor_Surface`` in symgeom's JSON."""
    if kind == "plane":
        ax3 = ad.Plane().Position()
        fr = _frame(r, ax3)
        s = _orientation_sign(ax3, reversed_face)
        n = [s * x for x in fr["z"]]
        return {
            "type": "plane",
            "normal": _strs(n),
            "offset": _num(_dot(n, fr["location"])),
            "unit_exact": _dot(n, n) == 1,
        }
    if kind == "sphere":
        sp = ad.Sphere()
        ax3 = sp.Position()
        c = _vec(r, ax3.Location())
        s = _orientation_sign(ax3, reversed_face)
        return {"type": "sphere", "sphere": _strs([*c, -s * r(sp.Radius())])}
    if kind == "cylinder":
        cy = ad.Cylinder()
        ax3 = cy.Position()
        fr = _frame(r, ax3)
        s = _orientation_sign(ax3, reversed_face)
        rad = -s * r(cy.Radius())
        o, z = fr["location"], fr["z"]
        o1 = [a + b for a, b in zip(o, z)]
        return {"type": "cylinder", "spheres": [_strs([*o, rad]), _strs([*o1, rad])], "frame": _frame_json(fr)}
    if kind == "cone":
        import mpmath

        co = ad.Cone()
        ax3 = co.Position()
        fr = _frame(r, ax3)
        s = _orientation_sign(ax3, reversed_face)
        R, a = r(co.RefRadius()), co.SemiAngle()
        with mpmath.workdps(40):
            am = mpmath.mpf(a)
            ca, sa = derived(mpmath.cos(am)), derived(mpmath.sin(am))
        o, z = fr["location"], fr["z"]
        o1 = [x + y for x, y in zip(o, z)]
        r0, r1 = -s * R * ca, -s * (R * ca + sa)
        return {
            "type": "cone",
            "spheres": [_strs([*o, r0]), _strs([*o1, r1])],
            "frame": _frame_json(fr),
            "ref_radius": _num(R),
            "semi_angle": _num(r(a)),
        }
    if kind == "torus":
        to = ad.Torus()
        ax3 = to.Position()
        fr = _frame(r, ax3)
        s = _orientation_sign(ax3, reversed_face)
        return {
            "type": "torus",
            "center": _strs(fr["location"]),
            "axis": _strs(fr["z"]),
            "x_axis": _strs(fr["x"]),
            "direct": fr["direct"],
            "major_radius": _num(r(to.MajorRadius())),
            "minor_radius": _num(r(to.MinorRadius())),
            "normals": "outward" if s > 0 else "inward",
        }
    raise InputError(f"internal: no reader for {kind}")  # pragma: no cover


SURFACE_KINDS = {
    "GeomAbs_Plane": "plane",
    "GeomAbs_Cylinder": "cylinder",
    "GeomAbs_Cone": "cone",
    "GeomAbs_Sphere": "sphere",
    "GeomAbs_Torus": "torus",
    "GeomAbs_BezierSurface": "bezier",
    "GeomAbs_BSplineSurface": "bspline",
}
CURVE_KINDS = {
    "GeomAbs_Line": "line",
    "GeomAbs_Circle": "circle",
    "GeomAbs_BezierCurve": "bezier",
    "GeomAbs_BSplineCurve": "bspline",
}


def curve_json(edge: Any, r: Rationalizer) -> dict:
    """An edge's curve (line, circle, Bezier, B-spline) in symgeom's JSON, with its parameter range."""
    from OCP.BRepAdaptor import BRepAdaptor_Curve

    ad = BRepAdaptor_Curve(edge)
    kind = CURVE_KINDS.get(ad.GetType().name)
    rng = [_num(r(ad.FirstParameter())), _num(r(ad.LastParameter()))]
    if kind == "line":
        ln = ad.Line()
        d = {"type": "line", "point": _strs(_vec(r, ln.Location())), "direction": _strs(_vec(r, ln.Direction()))}
    elif kind == "circle":
        ci = ad.Circle()
        fr = _frame(r, ci.Position())
        d = {
            "type": "circle",
            "center": _strs(fr["location"]),
            "axis": _strs(fr["z"]),
            "x_axis": _strs(fr["x"]),
            "radius": _num(r(ci.Radius())),
        }
    elif kind == "bezier":
        d = bezier_curve_json(ad.Bezier(), r)
    elif kind == "bspline":
        d = bspline_curve_json(ad.BSpline(), r)
    else:
        return {"type": "unsupported", "occt_type": ad.GetType().name, "range": rng}
    d["range"] = rng
    return d


def _faces_and_lonely_edges(shape: Any) -> tuple[list, list]:
    from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as ShapeMap
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS

    faces, in_faces, edges = ShapeMap(), ShapeMap(), ShapeMap()
    TopExp.MapShapes_s(shape, TopAbs_FACE, faces)
    TopExp.MapShapes_s(shape, TopAbs_EDGE, edges)
    fl = [TopoDS.Face(faces.FindKey(i)) for i in range(1, faces.Extent() + 1)]
    for f in fl:
        TopExp.MapShapes_s(f, TopAbs_EDGE, in_faces)
    el = [
        TopoDS.Edge(edges.FindKey(i)) for i in range(1, edges.Extent() + 1) if not in_faces.Contains(edges.FindKey(i))
    ]
    return fl, el


def _side(face_uv: tuple, edge_uv: tuple, eps: float = 1e-9) -> str | None:
    """Which whole side of the face's parameter rectangle the edge's pcurve is ("u=0", ..., None)."""
    u0, u1, v0, v1 = face_uv
    a0, a1, b0, b1 = edge_uv
    full_v = abs(b0 - v0) <= eps and abs(b1 - v1) <= eps
    full_u = abs(a0 - u0) <= eps and abs(a1 - u1) <= eps
    if abs(a1 - a0) <= eps and full_v:
        return "u=0" if abs(a0 - u0) <= eps else "u=1" if abs(a0 - u1) <= eps else None
    if abs(b1 - b0) <= eps and full_u:
        return "v=0" if abs(b0 - v0) <= eps else "v=1" if abs(b0 - v1) <= eps else None
    return None


def _side_ends(surface: Any, uv: tuple, side: str) -> tuple[Any, Any]:
    u0, u1, v0, v1 = uv
    if side[0] == "u":
        u = u0 if side == "u=0" else u1
        return surface.Value(u, v0), surface.Value(u, v1)
    v = v0 if side == "v=0" else v1
    return surface.Value(u0, v), surface.Value(u1, v)


def find_seams(faces: list, patch_of: dict[int, int], patch_dicts: list[dict]) -> tuple[list[dict], int]:
    """The seams between patch faces: edges shared by two of them along whole sides of their parameter
    rectangles, kept only when the two boundary curves read are exactly the same parametrized curve
    (:func:`symgeom.patchset.same_curve`). Returns (seams as JSON, number of shared sides found)."""
    from OCP.BRep import BRep_Builder, BRep_Tool
    from OCP.BRepTools import BRepTools
    from OCP.collections import IndexedDataMap_TopoDS_Shape_List_TopoDS_Shape_TopTools_ShapeMapHasher as EdgeFaces
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS, TopoDS_Compound

    from symgeom import io
    from symgeom.patchset import boundary_curve, same_curve

    comp = TopoDS_Compound()
    b = BRep_Builder()
    b.MakeCompound(comp)
    index = {}
    for k, f in enumerate(faces):
        if k in patch_of:
            b.Add(comp, f)
            index[k] = f
    m = EdgeFaces()
    TopExp.MapShapesAndAncestors_s(comp, TopAbs_EDGE, TopAbs_FACE, m)
    shared = []
    for i in range(1, m.Extent() + 1):
        fl = list(m.FindFromIndex(i))
        ks = [next(k for k, f in index.items() if f.IsSame(g)) for g in fl]
        if len(set(ks)) != 2:
            continue
        e = TopoDS.Edge(m.FindKey(i))
        sides = []
        for k in ks:
            f = index[k]
            uv = BRep_Tool.Surface_s(f).Bounds()
            sides.append((k, _side(uv, BRepTools.UVBounds_s(f, e)), uv))
        if all(sd is not None for _, sd, _ in sides):
            shared.append(sides)
    objs = [io.from_dict(d) for d in patch_dicts]
    out = []
    for (ka, sa, uva), (kb, sb, uvb) in shared:
        a0, _ = _side_ends(BRep_Tool.Surface_s(index[ka]), uva, sa)
        b0, b1 = _side_ends(BRep_Tool.Surface_s(index[kb]), uvb, sb)
        rev = a0.Distance(b0) > a0.Distance(b1)
        pa, pb = patch_of[ka], patch_of[kb]
        if same_curve(boundary_curve(objs[pa], sa), boundary_curve(objs[pb], sb), rev):
            out.append({"edges": [[pa, sa], [pb, sb]], "reversed": rev})
    return out, len(shared)


def import_shape(shape: Any, tolerance: float = 1e-12, exact_doubles: bool = False) -> dict:
    """The exact JSON of an OCCT shape (see the module docstring) with a ``report``."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.BRepTools import BRepTools
    from OCP.TopAbs import TopAbs_REVERSED

    r = Rationalizer(0.0 if exact_doubles else tolerance)
    derived = _Derived(r)
    faces, lonely = _faces_and_lonely_edges(shape)
    out_faces: list[dict] = []
    patches: list[dict] = []
    counts: dict[str, int] = {}
    unsupported = []
    for k, f in enumerate(faces):
        ad = BRepAdaptor_Surface(f, False)
        name = ad.GetType().name
        kind = SURFACE_KINDS.get(name)
        rev = f.Orientation() == TopAbs_REVERSED
        counts[kind or "unsupported"] = counts.get(kind or "unsupported", 0) + 1
        entry: dict = {"face": k, "orientation": "reversed" if rev else "forward"}
        u0, u1, v0, v1 = BRepTools.UVBounds_s(f)
        entry["uv_bounds"] = [_num(r(x)) if math.isfinite(x) else None for x in (u0, u1, v0, v1)]
        if kind == "bezier":
            entry["surface"] = bezier_surface_json(ad.Bezier(), r)
        elif kind == "bspline":
            entry["surface"] = bspline_surface_json(ad.BSpline(), r)
        elif kind is not None:
            entry["surface"] = analytic_json(ad, kind, rev, r, derived)
        else:
            entry["surface"] = {"type": "unsupported", "occt_type": name}
            unsupported.append(k)
        if kind in ("bezier", "bspline"):
            entry["patch"] = len(patches)
            patches.append(entry["surface"])
        out_faces.append(entry)
    edges = [curve_json(e, r) for e in lonely]
    patch_of = {e["face"]: e["patch"] for e in out_faces if "patch" in e}
    seams, shared = find_seams(faces, patch_of, patches) if len(patches) > 1 else ([], 0)
    report = {
        "faces": len(faces),
        "face_types": counts,
        "edges_without_face": len(edges),
        "unsupported_faces": unsupported,
        "numbers_read": r.count,
        "rational_tolerance": r.tolerance,
        "exact_doubles": bool(exact_doubles),
        "max_perturbation": r.max_perturbation,
        "derived_max_error": derived.max_error,
        "shared_sides": shared,
        "exact_seams": len(seams),
        "non_unit_normals": sum(1 for f in out_faces if f["surface"].get("unit_exact") is False),
    }
    if not faces and len(edges) == 1 and edges[0]["type"] in ("bezier-curve", "bspline-curve"):
        doc = dict(edges[0])
        doc["report"] = report
        return doc
    only_patches = bool(patches) and len(patches) == len(faces)
    doc = {"type": "surface-set" if only_patches else "cad-import", "patches": patches, "seams": seams}
    if not patches:
        del doc["patches"], doc["seams"]
    doc["faces"] = out_faces
    if edges:
        doc["edges"] = edges
    doc["report"] = report
    return doc


__all__ = [
    "analytic_json",
    "bezier_curve_json",
    "bezier_surface_json",
    "bspline_curve_json",
    "bspline_surface_json",
    "curve_json",
    "import_shape",
]
