"""Round edges of an OCCT solid with exact rolling-ball blends (issue 15, items 2-7): ``round_edges(shape, numbers,
radius)``.

For each edge (1-based MapShapes number, :mod:`symgeom.fillet.edges`):

1. the edge must be a closed ring (no ends) between a plane and a cone or cylinder; anything else is refused with an
   :class:`~symgeom.errors.InputError` naming the edge and the reason (or, with ``fallback="occt"``, rounded by
   OCCT's numeric fillet, its measured error in the report);
2. the two faces are read exactly (:func:`symgeom.fillet.faces.exact_face`), oriented by the solid; a convex edge
   gets the ball inside the material (both orientations reversed), a concave one outside
   (:func:`symgeom.fillet.faces.convexity`);
3. the whole exact blend along the ring is built (:func:`symgeom.blends.whole.whole_blend`, as ``symgeom blend
   --spec --whole``): the torus of the coaxial case, the (4, 2) closed form of a plane and a cone in general
   position (Dahl 2014, Thms 2.6-2.9) -- there with the cone snapped to the canonical placement
   (:func:`symgeom.fillet.canonical.snap_plane_cone`) when the data read need square roots of huge rationals;
4. the solid is rebuilt (:mod:`symgeom.fillet.solid`: the faces trimmed at the exact contact curves, the blend
   faces inserted, sewn, checked with ``BRepCheck_Analyzer``);
5. measured: the rolling-ball error of the new faces on the output (:func:`symgeom.cad.measure.measure_faces`
   against the two surfaces read), the volume, and the same for ``BRepFilletAPI_MakeFillet`` of the same edge.
   An error above :data:`MAX_BLEND_ERROR` refuses the edge: the Laguerre blend of the oriented surfaces exists
   for every radius, but past a cone's axis or apex its balls no longer roll on the faces (a convex ring of
   radius 1 on a cone narrowing away from the plane, a ball of radius 3/2).

>>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
>>> round_edges(BRepPrimAPI_MakeBox(1.0, 1.0, 1.0).Shape(), [1], "1/10")
Traceback (most recent call last):
...
symgeom.errors.InputError: edge 1: the edge is open (its ends meet other faces); only closed edges are rounded \
exactly so far
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np

from symgeom.errors import InputError, SymgeomError

FALLBACKS = (None, "occt")
SNAP_TOLERANCE = 1e-12
"""The tolerance of the rationals read from the doubles and of the canonical snapping."""
GRID = 21
MAX_PERTURBATION = 1e-9
"""The largest distance allowed between the faces read and the exact surfaces the blend is built on."""
CONTACT_TOLERANCE = 1e-9
"""The tolerance asked for the contact edges once their curves on the plane and the cone are refined (issue 15:
pcurves within 1e-9; OCCT 8 stores at least 1e-7, the measured distance is reported)."""
MAX_BLEND_ERROR = 1e-9
"""The largest rolling-ball error of the new faces measured on the rebuilt solid; above it the edge is refused (a
blend that is exact for the Laguerre data can still leave the faces: a ball past a cone's apex or across its
axis)."""
PCURVE_PRECISION = 1e-10
"""The precision asked of OCCT's projection of the contact curves onto the plane and the cone (``ShapeFix_Face``)."""


@dataclass
class FilletResult:
    """The rounded shape and the report (``{"radius", "edges": [one dict per edge], ...}``)."""

    shape: Any
    report: dict = field(default_factory=dict)


def _radius(radius: Any) -> tuple[Any, float]:
    from symgeom.exact.jsondata import number_from_json

    if isinstance(radius, bool):
        raise InputError(f"--radius: a positive number, got {radius!r}")
    if isinstance(radius, float):
        radius = str(Fraction(radius))
    elif not isinstance(radius, str):
        radius = str(radius)
    try:
        R = number_from_json(radius, "--radius")
        Rf = float(R)
    except (SymgeomError, TypeError, ValueError) as err:
        raise InputError(f"--radius: {radius!r:.40} is not an exact number ({err})") from err
    if not Rf > 0:
        raise InputError(f"--radius: must be positive, got {radius!r:.40}")
    return R, Rf


def round_edges(shape: Any, numbers: list[int], radius: Any, *, fallback: str | None = None) -> FilletResult:
    """Round the edges ``numbers`` (MapShapes numbers of ``shape``) with exact blends of ``radius`` (see the module
    docstring); ``fallback="occt"`` rounds an edge symgeom cannot round exactly with OCCT's fillet instead."""
    from symgeom.cad.require import require_ocp

    require_ocp("fillet")
    from symgeom.fillet.edges import edge_by_number
    from symgeom.fillet.solid import edge_signature, find_edge, volume

    if fallback not in FALLBACKS:
        raise InputError(f"--fallback: {fallback!r:.40} is not one of: occt")
    R, Rf = _radius(radius)
    if not numbers:
        raise InputError("--edges: give at least one edge number")
    if len(set(numbers)) != len(numbers):
        raise InputError("--edges: an edge is named twice")
    edges = [(n, edge_by_number(shape, n)) for n in numbers]
    signatures = [(n, edge_signature(e)) for n, e in edges]
    before = volume(shape)
    current = shape
    rows = []
    for k, (n, sig) in enumerate(signatures):
        edge = edges[k][1] if k == 0 else find_edge(current, sig)
        if edge is None:
            raise InputError(f"edge {n}: not found after rounding the edges before it (they touch it)")
        try:
            current, row = round_one(current, n, edge, R, Rf)
        except InputError as err:
            if fallback != "occt":
                msg = str(err)
                raise InputError(msg if msg.startswith(f"edge {n}:") else f"edge {n}: {msg}") from err
            current, row = occt_fallback(current, n, edge, Rf, str(err))
        rows.append(row)
    from symgeom.fillet.solid import solid_report

    return FilletResult(current, solid_report(R, rows, before, current))


def _analytic(specs: list[dict]) -> list:
    from symgeom.cad.measure import Analytic

    return [Analytic.from_json(s) for s in specs]


def _perturbation(face: Any, spec: dict) -> float:
    """The largest distance from a grid of points of the face (as read) to the exact surface used."""
    from symgeom.cad.measure import face_distance

    (S,) = _analytic([spec])
    return face_distance(face, S, 9)


def _moved(w: Any, Mt: list, T: list) -> Any:
    """The whole blend's surface set moved exactly by x -> Mt x + T (the seams are the same)."""
    from symgeom.patchset import SurfaceSet

    ss = w.surface_set()
    return SurfaceSet([p.transform(Mt, T) for p in ss.patches], list(ss.seams), dict(ss.meta))


def exact_blend(
    plane_spec: dict, other_spec: dict, R: Any, number: int, kind: str | None = None
) -> tuple[Any, Any, dict, dict, str]:
    """The whole blend of the oriented plane and cone/cylinder specs: (WholeBlend, its surface set in place, plane
    spec used, other spec used, route). The data read are used as they are when the exact construction takes them;
    else the coaxial case is built in a local frame of small rationals and moved back exactly
    (:func:`~symgeom.fillet.canonical.coaxial_local`), and the general position with the cone snapped to the
    canonical placement (:func:`~symgeom.fillet.canonical.snap_plane_cone`). ``kind`` ("cone" or "cylinder") names
    the face in the error."""
    from symgeom.blends.whole import whole_blend
    from symgeom.fillet.canonical import coaxial_local, snap_plane_cone
    from symgeom.laguerre.surfaces import quadric_from_json

    def spec(P: Any, C: Any) -> dict:
        return {"surfaces": [P.to_json(), {**C.to_json(), "type": "cone"}], "radius": str(R)}

    try:
        w = whole_blend({"surfaces": [plane_spec, other_spec], "radius": str(R)})
        return w, w.surface_set(), plane_spec, other_spec, "read"
    except SymgeomError as err:
        first = err
    P0, C0 = quadric_from_json(plane_spec), quadric_from_json(other_spec)
    tried = []
    try:
        Pl, Cl, Mt, T = coaxial_local(P0, C0, R, SNAP_TOLERANCE)
        w = whole_blend(spec(Pl, Cl))
        C = Cl.transform(Mt, T)
        return w, _moved(w, Mt, T), plane_spec, {**C.to_json(), "type": "cone"}, "coaxial, in a local frame"
    except SymgeomError as err:
        tried.append(f"coaxial: {err}")
    try:
        P, C = snap_plane_cone(P0, C0, R, SNAP_TOLERANCE)
        w = whole_blend(spec(P, C))
        return w, w.surface_set(), P.to_json(), {**C.to_json(), "type": "cone"}, "snapped to the canonical placement"
    except SymgeomError as err:
        tried.append(f"canonical placement: {err}")
    name = kind or other_spec["type"]
    raise InputError(f"edge {number}: no exact blend of this plane and {name} ({first}; " + "; ".join(tried) + ")")


def round_one(shape: Any, number: int, edge: Any, R: Any, Rf: float) -> tuple[Any, dict]:
    """Round one closed plane/cone or plane/cylinder edge exactly; (new shape, report row)."""
    from symgeom.cad.exporting import build_shape
    from symgeom.cad.measure import measure_faces
    from symgeom.cad.shape import free_boundary
    from symgeom.fillet.faces import convexity, exact_face, surface_kind
    from symgeom.fillet.solid import (
        centroid,
        count_solids,
        curve_points,
        edge_faces,
        edges_of_faces,
        face_numbers,
        is_closed_edge,
        is_valid,
        matching_faces,
        max_tolerance,
        pcurve_deviation,
        points_inside_face,
        rebuild,
        refine_pcurves,
        seam_edges,
        split_at_seam,
        tighten_tolerances,
        trimmed_face,
        volume,
    )

    t_start = time.perf_counter()
    faces = edge_faces(shape, edge)
    if len(faces) != 2:
        raise InputError(f"edge {number}: the edge bounds {len(faces)} face(s), not two")
    kinds = [surface_kind(f) for f in faces]
    if not is_closed_edge(edge):
        raise InputError(
            f"edge {number}: the edge is open (its ends meet other faces); only closed edges are rounded exactly so far"
        )
    if "plane" not in kinds or not ({"cone", "cylinder"} & set(kinds)):
        raise InputError(
            f"edge {number}: a {'/'.join(kinds)} edge; only closed plane/cone and plane/cylinder edges are rounded "
            "exactly so far"
        )
    ip = kinds.index("plane")
    fp, fc = faces[ip], faces[1 - ip]
    conv = convexity(edge, fp, fc)
    if conv == "tangent":
        raise InputError(f"edge {number}: the faces are tangent along the edge: nothing to round")
    xp, xc = exact_face(fp, SNAP_TOLERANCE), exact_face(fc, SNAP_TOLERANCE)
    # face-oriented specs put the ball outside the material: right for a concave edge, reversed for a convex one
    ps, cs = (xp.spec, xc.spec) if conv == "concave" else (xp.reversed(), xc.reversed())
    t0 = time.perf_counter()
    w, blend_set, ps_used, cs_used, route = exact_blend(ps, cs, R, number, kinds[1 - ip])
    if not w.closed:
        raise InputError(f"edge {number}: the blend is not a closed ring ({w.configuration})")
    construct_s = time.perf_counter() - t0
    perturbation = max(_perturbation(fp, ps_used), _perturbation(fc, cs_used))
    if not perturbation <= MAX_PERTURBATION:
        raise InputError(
            f"edge {number}: the exact surfaces found are {perturbation:.3g} away from the faces read (more than "
            f"{MAX_PERTURBATION:g}); not rounded"
        )
    blend_shell, export = build_shape(blend_set)
    wires, info = free_boundary(blend_shell)
    if len(wires) != 2 or not all(i["closed"] for i in info):
        raise InputError(f"edge {number}: the blend's free boundary is not two closed contact curves ({info})")
    surfaces = _analytic([xp.spec, xc.spec])
    on_plane = [float(np.max(surfaces[0].distance(curve_points(wr, 5)))) for wr in wires]
    kp = int(np.argmin(on_plane))
    blend_shell, splits = split_at_seam(blend_shell, fc, wires[1 - kp])
    if splits:
        wires, info = free_boundary(blend_shell)
        on_plane = [float(np.max(surfaces[0].distance(curve_points(wr, 5)))) for wr in wires]
        kp = int(np.argmin(on_plane))
    wp, wc = wires[kp], wires[1 - kp]
    for f, wr, name in ((fp, wp, "plane"), (fc, wc, kinds[1 - ip])):
        if not points_inside_face(f, curve_points(wr, 16)):
            raise InputError(
                f"edge {number}: the radius {R} is too large: the blend's contact curve leaves the {name} face "
                f"(face {face_numbers(shape, [f])[0]})"
            )
    new_p = trimmed_face(fp, edge, wp, PCURVE_PRECISION)
    new_c = trimmed_face(fc, edge, wc, PCURVE_PRECISION)
    from symgeom.cad.measure import faces_of

    blend_faces = faces_of(blend_shell)
    try:
        result = rebuild(shape, [fp, fc], [new_p, new_c, *blend_faces])
    except InputError as err:
        raise InputError(f"edge {number}: the rounded solid could not be built ({err})") from err
    centres = [centroid(f) for f in blend_faces]
    new_faces = matching_faces(result, centres)
    contact = edges_of_faces(new_faces)
    refine_pcurves(result, contact)
    contact_deviation = tighten_tolerances(result, contact, CONTACT_TOLERANCE)
    tighten_tolerances(result, seam_edges(result), 1e-7)
    ours = measure_faces(new_faces, surfaces, Rf, GRID)
    if not (ours["max_error"] is not None and ours["max_error"] <= MAX_BLEND_ERROR):
        raise InputError(
            f"edge {number}: the radius {R} is too large for this edge: the blend built misses the rolling-ball "
            f"condition by {ours['max_error']:.3g} on the rebuilt solid (more than {MAX_BLEND_ERROR:g}; the balls' "
            "centres cross the axis or the spine curves tighter than the ball); not rounded"
        )
    total_s = time.perf_counter() - t_start
    occt = measure_occt(shape, edge, Rf, surfaces)
    before, after = volume(shape), volume(result)
    occt_after = occt.get("volume")
    agreement = None
    if occt_after is not None and before != occt_after:
        agreement = abs(after - occt_after) / abs(before - occt_after)
    first = w.patches[0]
    row = {
        "edge": number,
        "radius": str(R),
        "faces": [{"face": n, "type": k} for n, k in zip(face_numbers(shape, [fp, fc]), [kinds[ip], kinds[1 - ip]])],
        "convexity": conv,
        "construction": w.configuration + (f" ({w.special_case.split(';')[0]})" if w.special_case else ""),
        "surfaces": route,
        "surface_perturbation": perturbation,
        "bidegree": list(first.bidegree),
        "patches": len(w.patches),
        "exported_faces": len(blend_faces),
        "new_faces": len(new_faces),
        "rolling_ball_error": ours["max_error"],
        "contact_pcurve_deviation": contact_deviation,
        "max_edge_tolerance": max_tolerance(result),
        "max_pcurve_deviation": pcurve_deviation(result),
        "seconds": {"construct": construct_s, "total": total_s},
        "occt": occt,
        "volume": {"before": before, "after": after, "occt_after": occt_after, "agreement": agreement},
        "valid": is_valid(result),
        "solids": count_solids(result),
        "max_rounding_error": export.get("max_rounding_error"),
        "surfaces_read": [xp.spec, xc.spec],
        "new_face_centroids": [[float(x) for x in c] for c in centres],
    }
    if not row["valid"] or row["solids"] != count_solids(shape):
        raise InputError(
            f"edge {number}: the rounded shape is not valid or lost a solid (valid {row['valid']}, {row['solids']} "
            f"solids, {count_solids(shape)} before)"
        )
    return result, row


def remeasure(shape: Any, row: dict) -> dict:
    """The rolling-ball error of an edge's new faces found again in ``shape`` (e.g. the output file read back) by
    their centroids, against the two surfaces read: ``{"faces": how many found, "rolling_ball_error"}``.

    >>> remeasure(None, {"new_face_centroids": [], "surfaces_read": []})
    {'faces': 0, 'rolling_ball_error': None}
    """
    from symgeom.cad.measure import measure_faces
    from symgeom.fillet.solid import matching_faces

    if not row["new_face_centroids"]:
        return {"faces": 0, "rolling_ball_error": None}
    faces = matching_faces(shape, [np.array(c) for c in row["new_face_centroids"]])
    R = float(Fraction(row["radius"]))
    m = measure_faces(faces, _analytic(row["surfaces_read"]), R, GRID)
    return {"faces": len(faces), "rolling_ball_error": m["max_error"]}


def measure_occt(shape: Any, edge: Any, Rf: float, surfaces: list) -> dict:
    """OCCT's fillet of the same edge: its rolling-ball error, seconds, volume and validity (or why it failed)."""
    from symgeom.cad.measure import measure_faces
    from symgeom.fillet.solid import count_solids, is_valid, occt_fillet, volume

    try:
        res, faces, seconds = occt_fillet(shape, edge, Rf)
    except InputError as err:
        return {"failed": str(err), "rolling_ball_error": None, "seconds": None, "volume": None, "valid": False}
    m = measure_faces(faces, surfaces, Rf, GRID)
    return {
        "rolling_ball_error": m["max_error"],
        "seconds": seconds,
        "volume": volume(res),
        "valid": is_valid(res) and count_solids(res) == 1,
        "faces": m["types"],
    }


def occt_fallback(shape: Any, number: int, edge: Any, Rf: float, reason: str) -> tuple[Any, dict]:
    """OCCT's numeric fillet of one edge, with its measured rolling-ball error when the faces are read exactly."""
    from symgeom.fillet.faces import convexity, exact_face
    from symgeom.fillet.solid import count_solids, edge_faces, is_valid, occt_fillet, volume

    try:
        res, faces, seconds = occt_fillet(shape, edge, Rf)
    except InputError as err:
        raise InputError(f"edge {number}: {reason}; the OCCT fallback failed too ({err})") from err
    error = None
    fs = edge_faces(shape, edge)
    try:
        from symgeom.cad.measure import measure_faces

        xs = [exact_face(f, SNAP_TOLERANCE) for f in fs]
        error = measure_faces(faces, _analytic([x.spec for x in xs]), Rf, GRID)["max_error"]
        conv = convexity(edge, fs[0], fs[1])
    except (SymgeomError, IndexError, ValueError):
        conv = None
    return res, {
        "edge": number,
        "construction": "OCCT BRepFilletAPI_MakeFillet (numeric fallback)",
        "fallback_reason": reason,
        "convexity": conv,
        "rolling_ball_error": error,
        "seconds": seconds,
        "volume": {"before": volume(shape), "after": volume(res)},
        "valid": is_valid(res),
        "solids": count_solids(res),
    }


__all__ = [
    "FALLBACKS",
    "MAX_BLEND_ERROR",
    "FilletResult",
    "exact_blend",
    "measure_occt",
    "occt_fallback",
    "remeasure",
    "round_edges",
    "round_one",
]
