"""Export geometry to CAD files: the pipeline behind ``symgeom export`` (issue 14, items 5 and 6).

A surface or surface set is prepared for the kernel (:func:`symgeom.patchset.prepare_for_export`: exact splits
where a weight changes sign, exact Moebius balancing; ``prepare=False`` exports the patches as they are and
refuses weights <= 0), rounded once to doubles (:mod:`symgeom.exact.doubles`; equal exact poles of shared boundaries
give identical doubles), turned into OCCT faces, sewn at 1e-9 (:mod:`symgeom.cad.shape`) and written
(:mod:`symgeom.cad.files`, :mod:`symgeom.cad.mesh`). Before rounding, whole patches are scaled exactly so that
the two sides of a seam have equal weights, not just proportional ones (:func:`equalize_seam_weights`). Curves
become edges (STEP, IGES, BREP only). The report says what was written and how exact it is.

>>> import pathlib, tempfile
>>> from symgeom import io
>>> S = io.loads('{"type": "bezier-surface", "degree": [1, 1], "points": '
...              '[[["0","0","0"], ["0","1","0"]], [["1","0","0"], ["1","1","1"]]]}')
>>> rep = export_geometry(S, pathlib.Path(tempfile.mkdtemp()) / "s.brep", "brep")
>>> rep["format"], rep["faces"], rep["free_wires_closed"], rep["max_rounding_error"]
('brep', 1, True, 0.0)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.cad.files import SHAPE_FORMATS, UNITS, unit_of, write_shape
from symgeom.cad.mesh import MESH_FORMATS, bounding_diagonal, triangulate, write_mesh
from symgeom.cad.occ import occ_curve, occ_surface, round_curve, round_surface
from symgeom.cad.shape import SEWING_TOLERANCE, make_face, sew_faces
from symgeom.errors import InputError
from symgeom.exact.doubles import RoundingLog
from symgeom.patchset import Seam, SurfaceSet, as_surface_set, boundary_curve, prepare_for_export

CURVES = (BezierCurve, BSplineCurve)


def _seam_weights(patches: list, seam: Seam) -> tuple[list, list]:
    a = [p[0] for p in boundary_curve(patches[seam.a.patch], seam.a.side).points]
    b = [p[0] for p in boundary_curve(patches[seam.b.patch], seam.b.side).points]
    return a, b[::-1] if seam.reversed else b


def equalize_seam_weights(patches: list, seams: list[Seam]) -> tuple[list, dict]:
    """Scale whole rational Bezier patches exactly (the same surfaces and parametrizations) so that along a spanning
    forest of the seams both sides have equal weights, not only proportional ones: then the rounded boundary rows
    are bit-identical, weights included. Seams closing a cycle whose factors do not multiply to 1 stay
    proportional (their Cartesian poles are still identical doubles)."""
    out = list(patches)
    done: set[int] = set()
    equal = proportional = 0
    adjacency: dict[int, list[Seam]] = {}
    for sm in seams:
        adjacency.setdefault(sm.a.patch, []).append(sm)
        adjacency.setdefault(sm.b.patch, []).append(Seam(sm.b, sm.a, sm.reversed))
    for root in range(len(out)):
        if root in done:
            continue
        done.add(root)
        queue = [root]
        while queue:
            k = queue.pop(0)
            for sm in adjacency.get(k, []):
                j = sm.b.patch
                if j in done or not (out[j].rational and isinstance(out[j], BezierSurface)):
                    continue
                wa, wb = _seam_weights(out, sm)
                c = wa[0] / wb[0]
                if all(x == c * y for x, y in zip(wa, wb)) and c != 1:
                    out[j] = out[j].scale_homogeneous(c)
                done.add(j)
                queue.append(j)
    for sm in seams:
        if out[sm.a.patch].rational:
            wa, wb = _seam_weights(out, sm)
            if wa == wb:
                equal += 1
            else:
                proportional += 1
    return out, {"seams_equal_weights": equal, "seams_proportional_weights": proportional}


def rounded_patches(obj: Any, prepare: bool = True, log: RoundingLog | None = None) -> tuple[list, dict]:
    """The patches of a surface or surface set as :class:`~symgeom.cad.occ.RoundedSurface` s, and the report of
    the preparation (None without ``prepare``)."""
    log = log if log is not None else RoundingLog()
    if prepare:
        P = prepare_for_export(obj)
        prep = dict(P.report)
        prep["seams"] = len(P.seams)
        patches, eq = equalize_seam_weights(P.patches, P.seams)
        prep.update(eq)
    else:
        patches, prep = as_surface_set(obj).patches, None
    return [round_surface(p, f"patch {k}", log) for k, p in enumerate(patches)], prep


def build_shape(obj: Any, prepare: bool = True) -> tuple[Any, dict]:
    """The OCCT shape of a surface, surface set or curve, and its report (faces, sewing, rounding)."""
    log = RoundingLog()
    if isinstance(obj, CURVES):
        from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge

        r = round_curve(obj, "curve", log)
        mk = BRepBuilderAPI_MakeEdge(occ_curve(r))
        if not mk.IsDone():
            raise InputError("OCCT could not make an edge of the curve")
        return mk.Edge(), {
            "kind": "curve",
            "edges": 1,
            "max_weight_ratio": r.max_weight_ratio,
            "max_rounding_error": log.max_error,
        }
    if not isinstance(obj, (BezierSurface, BSplineSurface, SurfaceSet)):
        raise InputError(f"cannot export {type(obj).__name__}; give a curve, a surface or a surface-set")
    rounded, prep = rounded_patches(obj, prepare, log)
    faces = [make_face(occ_surface(r), SEWING_TOLERANCE, r.name) for r in rounded]
    shape, rep = sew_faces(faces)
    report = {"kind": "surfaces", "patches": len(rounded), **rep}
    report["max_weight_ratio"] = max(r.max_weight_ratio for r in rounded)
    report["max_rounding_error"] = log.max_error
    report["prepare"] = prep
    return shape, report


def export_geometry(
    obj: Any,
    path: Any,
    fmt: str,
    units: str = "mm",
    schema: str = "ap214",
    deflection: float | None = None,
    prepare: bool = True,
) -> dict:
    """Write ``obj`` to ``path`` in ``fmt`` (see :data:`symgeom.cad.files.FORMATS`) and return the report."""
    unit_of(units)
    shape, report = build_shape(obj, prepare)
    out = {"format": fmt, "output": str(Path(str(path))), "units": units}
    if fmt in SHAPE_FORMATS:
        if fmt == "step":
            out["schema"] = schema
        if fmt == "brep":
            out["units_note"] = "BREP files carry no unit; coordinates as given"
        write_shape(shape, path, fmt, units, schema)
    elif fmt in MESH_FORMATS:
        if report["kind"] == "curve":
            raise InputError(f"a {fmt.upper()} mesh needs surfaces; a curve has no triangles")
        diag = bounding_diagonal(shape)
        d = 1e-3 * diag if deflection is None else float(deflection)
        if not d > 0:
            raise InputError("--deflection: the model has no extent; give --deflection")
        if deflection is not None and d > diag:
            raise InputError(f"--deflection {deflection}: larger than the model's bounding-box diagonal {diag:.6g}")
        mesh = triangulate(shape, d)
        scale = UNITS[units][2] if fmt in ("gltf", "glb") else 1.0
        m = write_mesh(mesh, path, fmt, scale)
        out["mesh"] = {"deflection": d, "angular_deflection": 0.5, **m}
        if fmt in ("gltf", "glb"):
            out["mesh"]["written_in"] = "m"
            out["mesh"]["scale_to_metres"] = scale
    else:
        raise InputError(f"--format: {fmt!r:.40} is not a CAD format")
    out.update(report)
    return out


__all__ = ["build_shape", "equalize_seam_weights", "export_geometry", "rounded_patches"]
