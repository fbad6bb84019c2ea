"""symgeom curves and surfaces to and from splipy (``splipy.Curve``, ``splipy.Surface``), exactly.

splipy's conventions, read from its source (``splipy/splineobject.py``) and checked by evaluating:

* a ``BSplineBasis(order, knots, periodic)`` per direction, ``order = degree + 1``, the full knot vector;
* ``controlpoints`` is an array of shape (n, ncoords) for a curve and (nu, nv, ncoords) for a surface, indexed
  ``[i, j]`` with i along u (symgeom's ``points[i][j]``); a flat list given to the constructor is read with u
  fastest (Fortran order), so :func:`to_splipy` passes the shaped array with ``raw=True``;
* rational objects (``rational=True``) hold homogeneous points weight LAST and premultiplied,
  ``(w x, w y, w z, w)``: symgeom's weight point ``(w, w x, w y, w z)`` with the weight moved to the end, so no
  division is made and zero weights survive;
* a periodic basis (``periodic=p >= 0``) stores n - p - 1 control points for n functions; it is read as the
  non-periodic spline with the first p + 1 control points repeated at the end (the same function).

>>> import splipy
>>> from symgeom.bspline import BSplineCurve
>>> C = BSplineCurve(2, [0, 0, 0, "1/2", 1, 1, 1], [[1, 0, 0], [1, 1, 1], [2, 2, 0], [1, 1, 1]], rational=True)
>>> sp = to_splipy(C); sp.controlpoints[1].tolist(), sp.rational, sp(0.25).tolist() == [float(x) for x in C("1/4")]
([1.0, 1.0, 1.0], True, True)
>>> back = from_splipy(sp); back.points == C.points and back.knots == C.knots
True
>>> from_splipy(splipy.Curve(splipy.BSplineBasis(2, [0, 0, 1, 1]), [[0.1, 0.2], [1, 0.3]]), tolerance=1e-12).points
[[1/10, 1/5], [1, 3/10]]
"""

from __future__ import annotations

from typing import Any

import numpy as np

from symgeom.errors import InputError
from symgeom.interop.floats import Reader
from symgeom.interop.require import require
from symgeom.interop.splines import Spline, build, describe, double_knots, read_knots, read_weight_last, weight_last


def to_splipy(obj: Any) -> Any:
    """A symgeom ``BezierCurve``/``BSplineCurve`` as a ``splipy.Curve``, a ``BezierSurface``/``BSplineSurface``
    as a ``splipy.Surface``: the same knots (Bezier: ``[0]*(k+1) + [1]*(k+1)``), each number the nearest double of
    the exact one; rational objects as splipy's rational objects, weight last and premultiplied.

    >>> from symgeom.bezier import BezierSurface
    >>> sp = to_splipy(BezierSurface([[[1, 0, 0], [1, 0, 1]], [[2, 2, 0], [1, 1, 1]]], rational=True))
    >>> sp.controlpoints[1, 0].tolist(), sp.bases[1].knots.tolist(), sp(1.0, 0.0).tolist()
    ([2.0, 0.0, 2.0], [0.0, 0.0, 1.0, 1.0], [1.0, 0.0])
    """
    splipy = require("splipy", "to_splipy")
    what = "to_splipy"
    s = describe(obj, what)
    bases = [splipy.BSplineBasis(d + 1, double_knots(k, what)) for d, k in zip(s.degree, s.knots)]
    cps = weight_last(s, what)
    if s.surface:
        return splipy.Surface(*bases, cps, rational=s.rational, raw=True)
    return splipy.Curve(bases[0], cps, rational=s.rational, raw=True)


def _unwrap(basis: Any, cps: np.ndarray, axis: int) -> np.ndarray:
    """The control points of the non-periodic spline equal to a periodic splipy one along ``axis``."""
    p = int(basis.periodic)
    if p < 0:
        return cps
    head = np.take(cps, range(p + 1), axis=axis)
    return np.concatenate([cps, head], axis=axis)


def from_splipy(obj: Any, *, tolerance: float | None = None, bezier: bool = False) -> Any:
    """A ``splipy.Curve`` as a symgeom ``BSplineCurve``, a ``splipy.Surface`` as a ``BSplineSurface`` (with
    ``bezier=True``, one clamped span on [0, 1] gives a ``BezierCurve``/``BezierSurface``); rational splipy
    objects (weight last, premultiplied) give rational symgeom objects (weight points, weight first). Every double
    is read as its exact value, or with ``tolerance`` as the simplest rational within it (knots too; for rational
    objects the numbers stored, ``w x`` and ``w``, each within ``tolerance``).

    >>> import splipy
    >>> sp = splipy.Curve(splipy.BSplineBasis(3, [0, 0, 0, 1, 1, 1]), [[1, 0, 1], [1, 1, 1], [0, 2, 2]], rational=True)
    >>> C = from_splipy(sp, bezier=True); C, C.points, C("1/2")
    (<rational BezierCurve degree 2, dimension 2, over QQ>, [[1, 1, 0], [1, 1, 1], [2, 0, 2]], (3/5, 4/5))
    >>> from_splipy(splipy.Curve(splipy.BSplineBasis(2, [0, 0, 1, 1]), [[0.1], [1.0]])).points[0]
    [3602879701896397/36028797018963968]
    """
    splipy = require("splipy", "from_splipy")
    what = "from_splipy"
    if not isinstance(obj, (splipy.Curve, splipy.Surface)):
        raise InputError(f"{what}: {type(obj).__name__} is not a splipy Curve or Surface")
    reader = Reader(tolerance, what)
    cps = np.asarray(obj.controlpoints)
    bases = list(obj.bases)
    if cps.ndim != len(bases) + 1:
        raise InputError(f"{what}: control points of shape {cps.shape} for {len(bases)} parameter directions")
    for axis, b in enumerate(bases):
        cps = _unwrap(b, cps, axis)
    rational = bool(obj.rational)
    if cps.shape[-1] < 1 + rational:
        raise InputError(f"{what}: control points with {cps.shape[-1]} coordinates")
    degrees = tuple(int(b.order) - 1 for b in bases)
    names = ("knots",) if len(bases) == 1 else ("knots u", "knots v")
    knots = tuple(read_knots(b.knots, reader, n) for b, n in zip(bases, names))
    net = read_weight_last(cps, rational, reader)
    return build(Spline(degrees, knots, net, rational, bezier), what)


__all__ = ["from_splipy", "to_splipy"]
