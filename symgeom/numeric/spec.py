"""The march spec of ``symgeom march --spec``: two surfaces and a radius (or radius law), as JSON.

    {"surfaces": [{"type": "plane", "normal": ["0", "0", "1"], "offset": "0"},
                  {"type": "bezier-surface", "degree": [3, 3], "points": [...], "orientation": 1}],
     "radius": "1/2",                      # or "radius_law": "arc-length:1" | "range:1/2" | "constant:1/2"
     "tolerance": "1e-8",                  # optional
     "angle_tolerance": "1e-6",            # optional, radians (default 100 x tolerance)
     "bounds": [[-5, -5, -5], [5, 5, 5]],  # optional: the domain of unbounded quadrics
     "start": ["1", "0", "0"],             # optional: start at the edge point nearest to this point
     "components": "first",                # or "all"
     "precision": "float"}                 # or a number of digits (mpmath)

Surfaces are those of ``symgeom blend --spec`` (``plane``, ``sphere``, ``cone``, ``cylinder`` as Laguerre data,
orientations included: the ball lies on the side the normals point to) or geometry in the foundation's schema
(``bezier-surface``, ``bspline-surface``; ``"orientation": 1`` means the normal S_u x S_v, -1 its opposite).
A surface may carry its own ``"bounds"``. Unbounded quadrics without bounds get a box around the data: the
bounding box of the parametric surfaces enlarged by half, else a box of 3 times the data's extent around its
centre (the spheres' centres and radii, the planes' points nearest the origin).

Unknown keys are errors naming their JSON Pointer (:data:`SPEC_KEYS`), except inside a free ``"meta"`` object
(``symgeom schema march-spec`` prints the JSON Schema):

>>> faces_from_spec({"surfaces": [], "tolerence": "1e-6"})
Traceback (most recent call last):
...
symgeom.errors.InputError: /tolerence: unknown key 'tolerence' of a march spec (did you mean 'tolerance'? known: \
surfaces, radius, radius_law, tolerance, angle_tolerance, bounds, start, components, precision, meta)
"""

from __future__ import annotations

from typing import Any

from symgeom import io
from symgeom.errors import InputError
from symgeom.exact.jsondata import check_keys, number_from_json
from symgeom.laguerre.surfaces import Cone, NaturalQuadric, OrientedPlane, SphereSurface, quadric_from_json
from symgeom.numeric.context import FLOAT, MAX_DIGITS, real_value
from symgeom.numeric.faces import Face, parse_bounds
from symgeom.numeric.parametric import ParametricFace
from symgeom.numeric.quadrics import quadric_face
from symgeom.numeric.radius import ConstantRadius, RadiusLaw, parse_radius_law

LAGUERRE_TYPES = ("plane", "sphere", "cone", "cylinder")
GEOMETRY_TYPES = ("bezier-surface", "bspline-surface")
SPEC_KEYS = ("surfaces", "radius", "radius_law", "tolerance", "angle_tolerance", "bounds", "start", "components")
SPEC_KEYS += ("precision",)
"""The keys of a march spec (besides ``"meta"``, the free object)."""


def _surface(d: Any, k: int) -> tuple[Any, dict]:
    if not isinstance(d, dict) or "type" not in d:
        raise InputError(f"/surfaces/{k}: a surface is an object with a 'type'")
    t = d["type"]
    if t in LAGUERRE_TYPES:
        return quadric_from_json(d, f"/surfaces/{k}", ("bounds",)), d
    if t in GEOMETRY_TYPES:
        obj = io.from_dict(d, f"/surfaces/{k}", ("orientation",))
        return obj, d
    raise InputError(
        f"/surfaces/{k}/type: unknown type {t!r:.60} (Laguerre: {', '.join(LAGUERRE_TYPES)}; geometry: "
        f"{', '.join(GEOMETRY_TYPES)})"
    )


def precision_option(v: Any, what: str) -> Any:
    """``"float"`` or a whole number of digits (1 to :data:`~symgeom.numeric.context.MAX_DIGITS`)."""
    if v == "float":
        return v
    if isinstance(v, str) and v.strip().isascii() and v.strip().isdigit() and len(v.strip()) < 6:
        v = int(v)
    if not isinstance(v, int) or isinstance(v, bool) or not 1 <= v <= MAX_DIGITS:
        raise InputError(f"{what}: 'float' or a whole number of digits from 1 to {MAX_DIGITS}, got {v!r:.40}")
    return v


def default_bounds(objs: list[Any]) -> tuple:
    """A box for unbounded quadrics (see the module docstring)."""
    import numpy as np

    boxes = []
    for o in objs:
        if not isinstance(o, NaturalQuadric):
            f = ParametricFace(o)
            pts = np.array([p for row in f.samples(9, FLOAT) for _q, p in row], dtype=float)
            boxes.append((pts.min(axis=0), pts.max(axis=0)))
    if boxes:
        lo = np.min([b[0] for b in boxes], axis=0)
        hi = np.max([b[1] for b in boxes], axis=0)
        c, h = (lo + hi) / 2, (hi - lo) / 2 * 1.5 + 1e-3 * (np.max(hi - lo) + 1)
        return tuple(c - h), tuple(c + h)
    pts, rads = [], [0.0]
    for o in objs:
        if isinstance(o, OrientedPlane):
            pts.append([float(x) * float(o.h) for x in o.normal])
        elif isinstance(o, (SphereSurface, Cone)):
            for s in (o.sphere,) if isinstance(o, SphereSurface) else (o.p0, o.p1):
                pts.append([float(x) for x in s.center])
                rads.append(abs(float(s.radius)))
    P = np.array(pts)
    c = P.mean(axis=0)
    ext = max(float(np.max(np.linalg.norm(P - c, axis=1))), max(rads), 1.0)
    return tuple(c - 3 * ext), tuple(c + 3 * ext)


def faces_from_spec(spec: dict) -> tuple[Face, Face, list[Any]]:
    """The two faces of a spec and the underlying exact objects (unknown keys of the spec are refused first)."""
    if not isinstance(spec, dict):
        raise InputError("a march spec is a JSON object")
    check_keys(spec, SPEC_KEYS, "", "a march spec")
    surfs = spec.get("surfaces")
    if not isinstance(surfs, list) or len(surfs) != 2:
        raise InputError("the spec needs 'surfaces': a list of two surfaces")
    parsed = [_surface(d, k) for k, d in enumerate(surfs)]
    objs = [p[0] for p in parsed]
    common = parse_bounds(spec.get("bounds"), "/bounds") if spec.get("bounds") is not None else None
    faces = []
    for k, (obj, d) in enumerate(parsed):
        if isinstance(obj, NaturalQuadric):
            b = parse_bounds(d["bounds"], f"/surfaces/{k}/bounds") if d.get("bounds") is not None else common
            if b is None and not isinstance(obj, SphereSurface):
                b = default_bounds(objs)
            faces.append(quadric_face(obj, b, f"{d['type']} {k + 1}"))
        else:
            o = d.get("orientation", 1)
            if o not in (1, -1):
                raise InputError(f"/surfaces/{k}/orientation: must be 1 or -1, got {o!r:.40}")
            faces.append(ParametricFace(obj, o, f"{d['type']} {k + 1}"))
    return faces[0], faces[1], objs


def law_from_spec(spec: dict, radius: Any = None, radius_law: Any = None) -> RadiusLaw:
    """The radius law: command-line values override the spec's ``radius`` / ``radius_law``."""
    if radius is not None and radius_law is not None:
        raise InputError("give either --radius or --radius-law, not both")
    if radius is not None:
        return ConstantRadius(number_from_json(radius, "--radius"))
    if radius_law is not None:
        return parse_radius_law(radius_law, "--radius-law")
    if "radius" in spec and "radius_law" in spec:
        raise InputError("the spec gives both 'radius' and 'radius_law'")
    if "radius_law" in spec:
        return parse_radius_law(spec["radius_law"], "/radius_law")
    if "radius" in spec:
        return ConstantRadius(number_from_json(spec["radius"], "/radius"))
    raise InputError("no radius: give 'radius' or 'radius_law' in the spec, or --radius / --radius-law")


def options_from_spec(spec: dict) -> dict:
    """The marcher's options of a spec (``tolerance``, ``start``, ``components``, ``angle_tolerance``,
    ``precision``), read and checked; the ranges that depend on the precision are checked by
    :func:`symgeom.numeric.march.march`.

    >>> options_from_spec({"tolerance": "1e-6", "start": ["1", "0", "0"], "precision": "30"})
    {'tolerance': 1e-06, 'start': [1.0, 0.0, 0.0], 'precision': 30}
    """
    out: dict = {}
    if "tolerance" in spec:
        out["tolerance"] = real_value(spec["tolerance"], "/tolerance")
    if "start" in spec:
        s = spec["start"]
        if not isinstance(s, list) or len(s) != 3:
            raise InputError("/start: must be a point [x, y, z]")
        out["start"] = [real_value(x, f"/start/{i}") for i, x in enumerate(s)]
    if "components" in spec:
        if spec["components"] not in ("first", "all"):
            raise InputError(f"/components: must be 'first' or 'all', got {spec['components']!r:.40}")
        out["components"] = spec["components"]
    if "angle_tolerance" in spec:
        out["angle_tolerance"] = real_value(spec["angle_tolerance"], "/angle_tolerance")
    if "precision" in spec:
        out["precision"] = precision_option(spec["precision"], "/precision")
    return out


__all__ = [
    "SPEC_KEYS",
    "default_bounds",
    "faces_from_spec",
    "law_from_spec",
    "options_from_spec",
    "precision_option",
]
