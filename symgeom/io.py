"""The JSON form of curves and surfaces: one schema for every symgeom command that reads or writes geometry.

Schema (every number is an int or an exact string that the input grammar :mod:`symgeom.exact.grammar` reads,
e.g. ``"7/20"``, ``"0.35"`` or ``"(5 + 2*sqrt(2))/3"``; names are parameters)::

    {
      "type": "bezier-curve" | "bezier-surface" | "bspline-curve" | "bspline-surface",
      "rational": false,                    # true: points are weight points, weight first (w, w x, w y, ...)
      "degree": 3 | [3, 2],                 # an int for curves, [du, dv] for surfaces
      "knots": [...] | [[...], [...]],      # B-splines only: one list, or [knots_u, knots_v]
      "points": [[x, y, z], ...]            # curves: a list of points; surfaces: rows along u, points[i][j]
    }

Unknown keys are errors naming the key and its JSON Pointer (a typo such as ``"ponts"`` must not pass), except
inside a free ``"meta"`` object. Besides its own keys a document may carry those that symgeom's commands write
next to the geometry (:data:`OUTPUT_KEYS`: the spine and certificate of ``symgeom blend``, the residuals of
``symgeom march``, the error bound of ``symgeom offset``, ...), so that every output is again an input; readers
do not look into them. ``symgeom schema TYPE`` prints the JSON Schema of each type. Reading is strict and
bounded (:mod:`symgeom.exact.jsondata`): wrong types, counts or non-exact numbers raise
:class:`~symgeom.errors.InputError` (floats: :class:`~symgeom.errors.ExactnessError`) naming the place as a
JSON Pointer (``/points/1/0``). The round trip ``loads(dumps(obj))`` is exact.

>>> c = loads('{"type": "bezier-curve", "points": [["0", "0"], ["1/2", "1"], ["1", "0"]]}')
>>> c.degree, number_to_string(c("1/2")[1])
(2, '1/2')
>>> loads('{"type": "bezier-curve", "ponts": [["0", "0"], ["1/2", "1"]]}')  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
symgeom.errors.InputError: /ponts: unknown key 'ponts' of a bezier-curve (did you mean 'points'? known: type, ...
>>> loads('{"type": "bezier-curve", "points": [["0", "0"], ["1/2", 0.5]]}')
Traceback (most recent call last):
...
symgeom.errors.ExactnessError: /points/1/1: 0.5 is a JSON float; write exact numbers as strings such as "7/20"
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.errors import ExactnessError, InputError
from symgeom.exact.grammar import number_to_string
from symgeom.exact.jsondata import check_keys, child, loads_json, number_from_json, read_json

# B-splines and surface sets are imported where they are read or written: writing a Bezier patch (``symgeom
# blend``) needs neither.

TYPES = ("bezier-curve", "bezier-surface", "bspline-curve", "bspline-surface", "surface-set")
SURFACE_TYPES = ("bezier-surface", "bspline-surface")

KEYS = {
    "bezier-curve": ("type", "rational", "degree", "points"),
    "bezier-surface": ("type", "rational", "degree", "points"),
    "bspline-curve": ("type", "rational", "degree", "knots", "points"),
    "bspline-surface": ("type", "rational", "degree", "knots", "points"),
    "surface-set": ("type", "patches", "seams"),
}
"""The keys each geometry type is read from (besides ``"meta"``, the free object)."""

BLEND_KEYS = ("spine", "surfaces", "configuration", "bidegree_minimal", "radius", "radius_curve", "parameters")
BLEND_KEYS += ("verification",)
"""What ``symgeom blend`` writes next to a blend patch (:meth:`symgeom.canal.patch.BlendPatch.to_json`)."""
WHOLE_BLEND_KEYS = ("configuration", "special_case", "closed", "surfaces", "radius", "parameters", "spine_pieces")
WHOLE_BLEND_KEYS += ("free_edges", "bounds", "notes", "verification")
"""What ``symgeom blend --whole`` writes next to the patches of a whole blend (:mod:`symgeom.blends.whole`)."""
MARCH_KEYS = ("spine", "trimlines", "surfaces", "radius_law", "radius_curve", "tolerance", "precision", "branches")
MARCH_KEYS += ("residuals", "exact_comparison", "failures", "seconds", "reference")
"""What ``symgeom march`` writes next to the marched blend surface (:mod:`symgeom.numeric.result`)."""
OFFSET_KEYS = ("offset_of", "distance", "tolerance", "tolerance_kind", "epsilon_tolerance", "error_bound")
OFFSET_KEYS += ("error_bound_decimal", "error_bound_rounded_up", "error_bound_meaning", "tolerance_met", "method")
OFFSET_KEYS += ("rounding_bits", "exact_normals", "rounded_normals", "history", "euclidean_error_bound")
"""What ``symgeom offset`` writes next to the offset curve or surface."""
ISOTROPIC_KEYS = ("parameters", "source_bidegree", "bidegree", "bidegree_before_cancellation", "bidegree_bound")
ISOTROPIC_KEYS += ("dual", "unit_normal", "pn_certificate", "dual_of_dual_is_input", "isotropic_surface")
ISOTROPIC_KEYS += ("orientation", "dual_of_result_is_input", "unit_normal_of_input")
ISOTROPIC_KEYS += ("bidegree_minimal", "construction", "isotropic_patch", "verification")
"""What ``symgeom isotropic dual`` (and :meth:`symgeom.isotropic.blend.IsotropicBlend.to_json`) write next to a
surface."""
IMPORT_KEYS = ("faces", "edges", "report")
"""What ``symgeom import`` writes next to the geometry it read (the faces, free edges and the report)."""


def _merge(*groups: tuple) -> tuple:
    return tuple(dict.fromkeys(k for g in groups for k in g))


OUTPUT_KEYS = {
    "bezier-curve": _merge(OFFSET_KEYS, ("range", "report")),
    "bspline-curve": _merge(OFFSET_KEYS, ("range", "report")),
    "bezier-surface": _merge(BLEND_KEYS, OFFSET_KEYS, ISOTROPIC_KEYS),
    "bspline-surface": _merge(MARCH_KEYS, OFFSET_KEYS),
    "surface-set": _merge(WHOLE_BLEND_KEYS, IMPORT_KEYS),
}
"""The keys symgeom's commands write next to each geometry type, accepted (and not read) by :func:`from_dict`."""


def known_keys(t: str) -> tuple:
    """Every key a document of geometry type ``t`` may have: its own, the outputs' (:data:`OUTPUT_KEYS`), ``meta``.

    >>> known_keys("bezier-curve")[:5]
    ('type', 'rational', 'degree', 'points', 'meta')
    """
    return _merge(KEYS[t], ("meta",), OUTPUT_KEYS[t])


def _points_to_json(net: Any) -> Any:
    if isinstance(net, list):
        return [_points_to_json(x) for x in net]
    return number_to_string(net)


def to_dict(obj: Any) -> dict:
    """The JSON-ready dict of a Bezier or B-spline curve or surface, or of a surface set."""
    if isinstance(obj, BezierCurve):
        return {
            "type": "bezier-curve",
            "rational": obj.rational,
            "degree": obj.degree,
            "points": _points_to_json(obj.points),
        }
    if isinstance(obj, BezierSurface):
        return {
            "type": "bezier-surface",
            "rational": obj.rational,
            "degree": list(obj.degree),
            "points": _points_to_json(obj.points),
        }
    from symgeom.bspline import BSplineCurve, BSplineSurface
    from symgeom.patchset import SurfaceSet

    if isinstance(obj, SurfaceSet):
        d = {
            "type": "surface-set",
            "patches": [to_dict(p) for p in obj.patches],
            "seams": [
                {"edges": [[s.a.patch, s.a.side], [s.b.patch, s.b.side]], "reversed": s.reversed} for s in obj.seams
            ],
        }
        d.update({k: v for k, v in obj.meta.items() if k not in d})
        return d
    if isinstance(obj, BSplineCurve):
        return {
            "type": "bspline-curve",
            "rational": obj.rational,
            "degree": obj.degree,
            "knots": [number_to_string(k) for k in obj.knots],
            "points": _points_to_json(obj.points),
        }
    if isinstance(obj, BSplineSurface):
        return {
            "type": "bspline-surface",
            "rational": obj.rational,
            "degree": list(obj.degree),
            "knots": [[number_to_string(k) for k in obj.knots_u], [number_to_string(k) for k in obj.knots_v]],
            "points": _points_to_json(obj.points),
        }
    raise InputError(f"cannot write {type(obj).__name__} as geometry JSON")


def dumps(obj: Any, indent: int | None = 2, **extra: Any) -> str:
    """JSON text of a curve or surface (extra keys are added at the top level)."""
    d = to_dict(obj)
    d.update(extra)
    return json.dumps(d, indent=indent)


def _convert_net(net: Any, depth: int, where: str) -> Any:
    if depth == 0:
        if not isinstance(net, list) or not net:
            raise InputError(f"{where}: a point must be a non-empty list of numbers")
        return [number_from_json(v, child(where, j)) for j, v in enumerate(net)]
    if not isinstance(net, list) or not net:
        raise InputError(f"{where}: expected a non-empty list")
    return [_convert_net(x, depth - 1, child(where, i)) for i, x in enumerate(net)]


def _check_net_shape(net: list, surface: bool, where: str) -> None:
    """Rows of equal length and points of equal dimension, said with a pointer to the first that differs."""
    points = [p for row in net for p in row] if surface else net
    if surface:
        for i, row in enumerate(net):
            if len(row) != len(net[0]):
                raise InputError(f"{child(where, i)}: the row has {len(row)} points, the first row {len(net[0])}")
    for k, p in enumerate(points):
        if len(p) != len(points[0]):
            at = child(where, *divmod(k, len(net[0]))) if surface else child(where, k)
            raise InputError(f"{at}: the point has {len(p)} coordinates, the first point {len(points[0])}")


def _is_int(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


def from_dict(d: Any, where: str = "", extra: tuple = ()) -> Any:
    """Build a curve or surface from the schema dict (strict validation; ``where``: the JSON Pointer of ``d``
    in its document, for messages; ``extra``: further keys the caller reads itself, e.g. ``"orientation"`` of a
    march spec's surface)."""
    if not isinstance(d, dict):
        raise InputError(f"{where or '/'}: geometry JSON must be an object")
    t = d.get("type")
    if t not in TYPES:
        raise InputError(f"{child(where, 'type')}: must be one of {', '.join(TYPES)}; got {t!r:.60}")
    check_keys(d, (*KEYS[t], *extra), where, f"a {t}", also=OUTPUT_KEYS[t], schema=t)
    if t == "surface-set":
        return _surface_set(d, where)
    rational = d.get("rational", False)
    if not isinstance(rational, bool):
        raise InputError(f"{child(where, 'rational')}: must be true or false")
    if "points" not in d:
        raise InputError(f"{where or '/'}: missing 'points'")
    deg = d.get("degree")
    surface = t.endswith("surface")
    net = _convert_net(d["points"], 2 if surface else 1, child(where, "points"))
    _check_net_shape(net, surface, child(where, "points"))
    if surface:
        if not (isinstance(deg, list) and len(deg) == 2):
            raise InputError(f"{child(where, 'degree')}: the degree of a surface must be [du, dv] (whole numbers)")
        for i, x in enumerate(deg):
            if not (_is_int(x) and x >= 0):
                raise InputError(f"{child(where, 'degree', i)}: a degree is a whole number, got {x!r:.40}")
    elif ("degree" in d or deg is not None) and not (_is_int(deg) and deg >= 0):
        raise InputError(f"{child(where, 'degree')}: the degree of a curve must be a whole number")
    if t == "bezier-curve":
        obj = BezierCurve(net, rational=rational)
        if deg is not None and obj.degree != deg:
            raise InputError(f"{child(where, 'degree')}: {deg} does not match {len(net)} control points")
        return obj
    if t == "bezier-surface":
        obj = BezierSurface(net, rational=rational)
        if list(obj.degree) != deg:
            raise InputError(f"{child(where, 'degree')}: {deg} does not match the control net {obj.degree}")
        return obj
    from symgeom.bspline import BSplineCurve, BSplineSurface

    knots = d.get("knots")
    if t == "bspline-curve":
        if not isinstance(knots, list):
            raise InputError(f"{child(where, 'knots')}: a bspline-curve needs 'knots' (a list)")
        if deg is None:
            raise InputError(f"{where or '/'}: a bspline-curve needs 'degree'")
        kn = [number_from_json(k, child(where, "knots", i)) for i, k in enumerate(knots)]
        return BSplineCurve(deg, kn, net, rational=rational)
    if not (isinstance(knots, list) and len(knots) == 2 and all(isinstance(k, list) for k in knots)):
        raise InputError(f"{child(where, 'knots')}: a bspline-surface needs 'knots': [knots_u, knots_v]")
    ku = [number_from_json(k, child(where, "knots", 0, i)) for i, k in enumerate(knots[0])]
    kv = [number_from_json(k, child(where, "knots", 1, i)) for i, k in enumerate(knots[1])]
    return BSplineSurface(deg, (ku, kv), net, rational=rational)


def _edge(e: Any, where: str) -> Any:
    """An :class:`~symgeom.patchset.Edge` read from ``[patch index, side]``."""
    from symgeom.patchset import SIDES, Edge

    if not (isinstance(e, list) and len(e) == 2):
        raise InputError(f'{where}: an edge is [patch index, side], e.g. [0, "u=1"]')
    if not _is_int(e[0]):
        raise InputError(f"{child(where, 0)}: a patch index is a whole number, got {e[0]!r:.40}")
    if not isinstance(e[1], str):
        raise InputError(f"{child(where, 1)}: a side is one of {', '.join(SIDES)}; got {e[1]!r:.40}")
    if e[1] not in SIDES:
        raise InputError(f"{child(where, 1)}: a side is one of {', '.join(SIDES)}; got {e[1]!r:.40}")
    return Edge(e[0], e[1])


def _surface_set(d: dict, where: str) -> Any:
    """A surface set: {"type": "surface-set", "patches": [surfaces], "seams": [{"edges": [[i, side], [j, side]],
    "reversed": false}]}; the keys of whole blends and imports and "meta" are kept in ``meta``."""
    from symgeom.patchset import Seam, SurfaceSet

    patches = d.get("patches")
    if not isinstance(patches, list) or not patches:
        raise InputError(f"{child(where, 'patches')}: a surface-set needs a non-empty list of patches")
    objs = []
    for i, p in enumerate(patches):
        if not isinstance(p, dict) or p.get("type") not in SURFACE_TYPES:
            raise InputError(f"{child(where, 'patches', i, 'type')}: a patch is one of {', '.join(SURFACE_TYPES)}")
        objs.append(from_dict(p, child(where, "patches", i)))
    seams = d.get("seams", [])
    if not isinstance(seams, list):
        raise InputError(f"{child(where, 'seams')}: must be a list")
    out = []
    for i, s in enumerate(seams):
        at = child(where, "seams", i)
        if isinstance(s, dict):
            check_keys(s, ("edges", "reversed"), at, "a seam")
        edges = s.get("edges") if isinstance(s, dict) else None
        if not (isinstance(edges, list) and len(edges) == 2):
            raise InputError(f"{child(at, 'edges')}: a seam needs 'edges': two [patch, side] pairs")
        a, b = (_edge(e, child(at, "edges", k)) for k, e in enumerate(edges))
        for k, e in enumerate((a, b)):
            if not 0 <= e.patch < len(objs):
                raise InputError(f"{child(at, 'edges', k, 0)}: patch {e.patch} is not in 0..{len(objs) - 1}")
        rev = s.get("reversed", False)
        if not isinstance(rev, bool):
            raise InputError(f"{child(at, 'reversed')}: must be true or false")
        out.append(Seam(a, b, rev))
    meta = {k: v for k, v in d.items() if k not in ("type", "patches", "seams")}
    try:
        return SurfaceSet(objs, out, meta)
    except InputError as err:
        raise InputError(f"{child(where, 'seams')}: {err}") from None


def loads(text: str, what: str = "geometry JSON") -> Any:
    """A curve or surface from JSON text (bounded and strict, see :mod:`symgeom.exact.jsondata`)."""
    return from_dict(loads_json(text, what))


def load(path: str | Path) -> Any:
    """A curve or surface from a JSON file (messages start with the file's name)."""
    doc = read_json(path)
    try:
        return from_dict(doc)
    except ExactnessError as err:
        raise ExactnessError(f"{path}: {err}") from None
    except InputError as err:
        if type(err) is not InputError:
            raise
        raise InputError(f"{path}: {err}") from None


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """A temporary file next to ``path`` (same extension) that replaces ``path`` when the block succeeds, with
    the permissions a new file gets (0666 minus the umask), and is removed when it fails: a reader never sees a
    half-written file and a failed write leaves the old one.

    >>> import tempfile
    >>> out = Path(tempfile.mkdtemp()) / "x.txt"
    >>> with atomic_path(out) as tmp:
    ...     _ = tmp.write_text("done")
    >>> out.read_text()
    'done'
    """
    path = Path(path)
    parent = path.parent if str(path.parent) else Path(".")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix, dir=parent)
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def dump(obj: Any, path: str | Path, **extra: Any) -> None:
    """Write the JSON of a curve or surface to ``path`` (atomically, :func:`atomic_path`)."""
    with atomic_path(path) as tmp:
        tmp.write_text(dumps(obj, **extra) + "\n", encoding="utf-8")


__all__ = [
    "KEYS",
    "OUTPUT_KEYS",
    "TYPES",
    "atomic_path",
    "dump",
    "dumps",
    "from_dict",
    "known_keys",
    "load",
    "loads",
    "number_from_json",
    "number_to_string",
    "to_dict",
]
