"""symgeom curves and surfaces to and from geomdl (NURBS-Python: ``BSpline.Curve``, ``BSpline.Surface``,
``NURBS.Curve``, ``NURBS.Surface``), exactly.

geomdl's conventions, read from its source (``geomdl/abstract.py``, ``geomdl/NURBS.py``) and checked by
evaluating:

* ``degree`` (curves) or ``degree_u``, ``degree_v``; full knot vectors ``knotvector`` or ``knotvector_u``,
  ``knotvector_v``; geomdl rescales knot vectors to [0, 1] unless the object was made with
  ``normalize_kv=False``, which :func:`to_geomdl` does, so the domain is kept;
* a surface's control net is one flat list with v varying fastest: point ``[i][j]`` (i along u) is
  ``ctrlpts[i * ctrlpts_size_v + j]``;
* ``NURBS`` objects store weighted points ``ctrlptsw`` weight LAST and premultiplied, ``(w x, w y, w z, w)``
  (``ctrlpts`` and ``weights`` are derived from them by division); :func:`to_geomdl` sets and
  :func:`from_geomdl` reads ``ctrlptsw``, so no division is made and zero weights survive; ``BSpline`` objects
  hold Cartesian ``ctrlpts``;
* geomdl refuses 1-D curves and surfaces (at least 2 coordinates) and degree 0.

>>> from symgeom.bspline import BSplineSurface
>>> S = BSplineSurface((1, 2), ([0, 0, 1, 1], [0, 0, 0, 2, 2, 2]), [[[0, 0, 0], [0, 1, 1], [0, 2, 0]],
...                                                                 [[1, 0, 0], [1, 1, 2], [1, 2, 0]]])
>>> g = to_geomdl(S); type(g).__module__, g.ctrlpts[1], g.knotvector_v, g.evaluate_single((0.5, 1.0))
('geomdl.BSpline', [0.0, 1.0, 1.0], [0.0, 0.0, 0.0, 2.0, 2.0, 2.0], [0.5, 1.0, 0.75])
>>> back = from_geomdl(g); back.points == S.points and back.knots_v == S.knots_v
True
"""

from __future__ import annotations

from typing import Any

import numpy as np

from symgeom.errors import InputError
from symgeom.interop.floats import Reader
from symgeom.interop.require import require
from symgeom.interop.splines import Spline, build, describe, double_knots, read_knots, read_weight_last, weight_last


def to_geomdl(obj: Any) -> Any:
    """A symgeom curve as a geomdl ``BSpline.Curve`` (polynomial) or ``NURBS.Curve`` (rational), a surface as a
    ``BSpline.Surface`` or ``NURBS.Surface``: the same knots (Bezier: ``[0]*(k+1) + [1]*(k+1)``, not rescaled),
    each number the nearest double of the exact one; NURBS through ``ctrlptsw`` (weight last, premultiplied).

    >>> from symgeom.bezier import BezierCurve
    >>> g = to_geomdl(BezierCurve([[1, 1, 0], [1, 1, 1], [2, 0, 2]], rational=True))
    >>> type(g).__name__, g.ctrlptsw, g.knotvector, g.evaluate_single(0.5)
    ('Curve', [[1.0, 0.0, 1.0], [1.0, 1.0, 1.0], [0.0, 2.0, 2.0]], [0.0, 0.0, 0.0, 1.0, 1.0, 1.0], [0.6, 0.8])
    """
    require("geomdl", "to_geomdl")
    from geomdl import NURBS, BSpline

    what = "to_geomdl"
    s = describe(obj, what)
    if s.dimension < 2:
        raise InputError(
            f"{what}: geomdl needs at least 2 coordinates per control point, this object has {s.dimension}"
        )
    if min(s.degree) < 1:
        raise InputError(f"{what}: geomdl needs degree >= 1 (it takes degree 0 for 'not set'), got {s.degree}")
    cps = weight_last(s, what)
    module = NURBS if s.rational else BSpline
    try:
        if s.surface:
            g = module.Surface(normalize_kv=False)
            g.degree_u, g.degree_v = s.degree
            g.ctrlpts_size_u, g.ctrlpts_size_v = s.shape
            flat = cps.reshape(-1, cps.shape[-1]).tolist()  # row-major: v fastest
            if s.rational:
                g.ctrlptsw = flat
            else:
                g.ctrlpts = flat
            g.knotvector_u = double_knots(s.knots[0], what)
            g.knotvector_v = double_knots(s.knots[1], what)
        else:
            g = module.Curve(normalize_kv=False)
            g.degree = s.degree[0]
            if s.rational:
                g.ctrlptsw = cps.tolist()
            else:
                g.ctrlpts = cps.tolist()
            g.knotvector = double_knots(s.knots[0], what)
    except InputError:
        raise
    except Exception as err:  # GeomdlException, ValueError: geomdl's own checks
        raise InputError(f"{what}: geomdl refused the object: {err}") from None
    return g


def from_geomdl(obj: Any, *, tolerance: float | None = None, bezier: bool = False) -> Any:
    """A geomdl curve as a symgeom ``BSplineCurve``, a surface as a ``BSplineSurface`` (with ``bezier=True``, one
    clamped span on [0, 1] gives a Bezier object); NURBS objects (``ctrlptsw`` weight last, premultiplied) give
    rational symgeom objects (weight points, weight first; even when every weight is 1). Every double is read as
    its exact value, or with ``tolerance`` as the simplest rational within it (knots too; for NURBS the numbers
    stored in ``ctrlptsw``, ``w x`` and ``w``, each within ``tolerance``).

    >>> from geomdl import BSpline
    >>> g = BSpline.Curve(normalize_kv=False)
    >>> g.degree, g.ctrlpts, g.knotvector = 1, [[0.1, 0.0], [0.5, 2.0]], [0.0, 0.0, 3.0, 3.0]
    >>> C = from_geomdl(g, tolerance=1e-12); C.points, C.knots, C("3/2")
    ([[1/10, 0], [1/2, 2]], KnotVector([0, 0, 3, 3], degree=1), (3/10, 1))
    """
    require("geomdl", "from_geomdl")
    from geomdl import abstract

    what = "from_geomdl"
    reader = Reader(tolerance, what)
    rational = bool(getattr(obj, "rational", False))
    if isinstance(obj, abstract.Curve):
        pts = obj.ctrlptsw if rational else obj.ctrlpts
        if not pts:
            raise InputError(f"{what}: the geomdl curve has no control points")
        cps = _array(pts, what)
        degrees = (int(obj.degree),)
        knots = (read_knots(obj.knotvector, reader, "knots"),)
    elif isinstance(obj, abstract.Surface):
        pts = obj.ctrlptsw if rational else obj.ctrlpts
        if not pts:
            raise InputError(f"{what}: the geomdl surface has no control points")
        nu, nv = int(obj.ctrlpts_size_u), int(obj.ctrlpts_size_v)
        cps = _array(pts, what)
        if cps.shape[0] != nu * nv:
            raise InputError(f"{what}: {cps.shape[0]} control points for a {nu} x {nv} net")
        cps = cps.reshape(nu, nv, -1)
        degrees = (int(obj.degree_u), int(obj.degree_v))
        knots = (read_knots(obj.knotvector_u, reader, "knots u"), read_knots(obj.knotvector_v, reader, "knots v"))
    else:
        raise InputError(f"{what}: {type(obj).__name__} is not a geomdl curve or surface")
    net = read_weight_last(cps, rational, reader)
    return build(Spline(degrees, knots, net, rational, bezier), what)


def _array(pts: Any, what: str) -> np.ndarray:
    try:
        a = np.array(pts, dtype=object)
    except ValueError:
        a = None
    if a is None or a.ndim != 2:
        raise InputError(f"{what}: the control points do not all have the same number of coordinates")
    return a


__all__ = ["from_geomdl", "to_geomdl"]
