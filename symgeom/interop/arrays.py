"""symgeom curves and surfaces to and from numpy arrays: the usual NURBS convention of Cartesian control points
with separate weights.

* ``points``: shape (n, d) for a curve, (nu, nv, d) for a surface (``points[i, j]``, i along u), Cartesian;
* ``weights``: None (polynomial) or shape (n,) / (nu, nv); the symgeom weight point is ``(w, w x, w y, w z)``,
  weight first, the product ``w x`` taken exactly;
* ``knots``: None for a Bezier object, else the full knot vector (curves) or the pair (knots u, knots v);
* ``degree``: an int (curves), an int or a pair (surfaces), or None (inferred from the counts).

Floats are read as the exact value of each double, or with ``tolerance=`` as the simplest rational within it;
exact numbers (ints, ``Fraction``, ``fmpq``, strings such as ``"7/20"``) are taken as they are. Going out,
:func:`to_arrays` divides ``(w x) / w`` exactly and rounds once to the nearest double.

>>> S = from_arrays([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0.1]]], tolerance=1e-12)
>>> S, S.points[1][1], S("1/2", "1/2")
(<BezierSurface bidegree (1, 1), dimension 3, over QQ>, [1, 1, 1/10], (1/2, 1/2, 1/40))
>>> a = to_arrays(S); a.points.shape, a.weights, a.knots[0].tolist(), a.degree, a.bezier
((2, 2, 3), None, [0.0, 0.0, 1.0, 1.0], (1, 1), True)
>>> from_arrays(a).points[1][1][2]  # a SplineArrays goes back as it came: 0.1 is a double
3602879701896397/36028797018963968
>>> from_arrays(a, tolerance=1e-12).points == S.points
True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from symgeom.errors import InputError
from symgeom.exact.field import exact
from symgeom.interop.floats import Reader
from symgeom.interop.splines import Spline, bezier_knots, build, cartesian, describe, double_knots, read_knots


@dataclass
class SplineArrays:
    """A curve or surface as numpy float arrays (the nearest doubles of the exact values): Cartesian ``points``
    (n, d) or (nu, nv, d), ``weights`` (n,) / (nu, nv) or None if polynomial, ``knots`` (a float array, or a
    pair of them for surfaces; a Bezier object's are ``[0]*(k+1) + [1]*(k+1)``), ``degree`` (int or pair) and
    ``bezier`` (True for a symgeom Bezier object)."""

    points: np.ndarray
    weights: np.ndarray | None
    knots: np.ndarray | tuple[np.ndarray, np.ndarray]
    degree: int | tuple[int, int]
    bezier: bool = False


def to_arrays(obj: Any) -> SplineArrays:
    """A symgeom Bezier or B-spline curve or surface as numpy arrays (:class:`SplineArrays`), Cartesian points
    and separate weights, each number the nearest double of the exact one. A zero weight (a point at infinity)
    is refused: :func:`~symgeom.interop.to_splipy` and :func:`~symgeom.interop.to_geomdl` keep it.

    >>> from symgeom.bspline import BSplineCurve
    >>> a = to_arrays(BSplineCurve(1, [0, 0, "1/2", 1, 1], [[2, 0, 0], [1, 1, 1], [4, 2, 0]], rational=True))
    >>> a.points.tolist(), a.weights.tolist(), a.knots.tolist(), a.degree, a.bezier
    ([[0.0, 0.0], [1.0, 1.0], [0.5, 0.0]], [2.0, 1.0, 4.0], [0.0, 0.0, 0.5, 1.0, 1.0], 1, False)
    """
    what = "to_arrays"
    s = describe(obj, what)
    pts, ws = cartesian(s, what)
    knots = [np.array(double_knots(k, what), dtype=float) for k in s.knots]
    if s.surface:
        return SplineArrays(pts, ws, (knots[0], knots[1]), (s.degree[0], s.degree[1]), s.bezier)
    return SplineArrays(pts, ws, knots[0], s.degree[0], s.bezier)


def _points_array(points: Any, what: str) -> np.ndarray:
    try:
        a = np.asarray(points, dtype=object) if not isinstance(points, np.ndarray) else points
    except ValueError:
        a = None
    if a is None or (a.dtype == object and _ragged(points)):
        raise InputError(f"{what}: the points are ragged (rows of different lengths); need shape (n, d) or (nu, nv, d)")
    if a.ndim not in (2, 3):
        raise InputError(
            f"{what}: points of shape {a.shape}; need (n, d) for a curve or (nu, nv, d) for a surface "
            "(a 1-D curve: [[x0], [x1], ...])"
        )
    if 0 in a.shape:
        raise InputError(f"{what}: points of shape {a.shape} have no control points or no coordinates")
    if a.dtype.kind == "b":
        raise InputError(f"{what}: the points are booleans, not numbers")
    return a


def _ragged(points: Any) -> bool:
    """Does a nested list hold lists of different lengths at one depth (numpy would make an object array of
    lists)?"""
    a = np.asarray(points, dtype=object)
    return any(isinstance(x, (list, tuple, np.ndarray)) for x in a.ravel())


def _ndim(x: Any) -> int:
    try:
        return np.asarray(x, dtype=object).ndim
    except ValueError:
        return -1


def _degrees(degree: Any, ndirs: int, what: str) -> tuple[int | None, ...]:
    if degree is None:
        return (None,) * ndirs
    ds = (degree,) * ndirs if not isinstance(degree, (list, tuple, np.ndarray)) else tuple(degree)
    if len(ds) != ndirs:
        raise InputError(f"{what}: degree {degree!r} for {'a surface' if ndirs == 2 else 'a curve'}")
    out = []
    for d in ds:
        if isinstance(d, bool) or not isinstance(d, (int, np.integer)) or d < 0:
            raise InputError(f"{what}: degree must be a non-negative int, got {d!r}")
        out.append(int(d))
    return tuple(out)


def from_arrays(
    points: Any,
    weights: Any = None,
    knots: Any = None,
    degree: Any = None,
    *,
    tolerance: float | None = None,
) -> Any:
    """A symgeom curve or surface from numpy arrays (module docstring): ``knots=None`` gives a ``BezierCurve`` /
    ``BezierSurface``, knots a ``BSplineCurve`` / ``BSplineSurface``; ``weights`` make it rational (weight points
    ``(w, w x, ...)``, weight first). ``points`` may also be a :class:`SplineArrays` (what :func:`to_arrays`
    returns; the other arguments must then be left out).

    >>> C = from_arrays(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]), knots=[0, 0, 1, 2, 2]); C, C("3/2")
    (<BSplineCurve degree 1, 3 points, dimension 2>, (3/2, 1/2))
    >>> from_arrays([[0.0], [1.0]], weights=[1.0, 0.25]).points
    [[1, 0], [1/4, 1/4]]
    """
    what = "from_arrays"
    if isinstance(points, SplineArrays):
        if weights is not None or knots is not None or degree is not None:
            raise InputError(f"{what}: give either a SplineArrays or the separate arrays, not both")
        a = points
        points, weights, degree = a.points, a.weights, a.degree
        knots = None if a.bezier else a.knots
    reader = Reader(tolerance, what)
    P = _points_array(points, what)
    surface = P.ndim == 3
    shape = P.shape[:-1]
    ndirs = len(shape)
    degs = _degrees(degree, ndirs, what)
    W = None
    if weights is not None:
        try:
            W = np.asarray(weights, dtype=object) if not isinstance(weights, np.ndarray) else weights
        except ValueError:
            W = None
        if W is None or W.shape != shape or (W.dtype == object and _ragged(weights)):
            got = "ragged" if W is None or W.shape == shape else f"of shape {W.shape}"
            raise InputError(
                f"{what}: weights {got} for points of shape {P.shape}; need one weight per point, shape {shape}"
            )
    if knots is None:
        for n, d in zip(shape, degs):
            if d is not None and d != n - 1:
                raise InputError(f"{what}: {n} control points make a Bezier object of degree {n - 1}, not {d}")
        degs = tuple(n - 1 for n in shape)
        kvs = tuple(bezier_knots(d) for d in degs)
        is_bezier = True
    else:
        if surface:
            try:
                parts = list(knots)
            except TypeError:
                parts = []
            if len(parts) != 2:
                raise InputError(f"{what}: a surface needs a pair of knot vectors (knots u, knots v)")
        else:
            parts = [knots]
        names = ("knots u", "knots v") if surface else ("knots",)
        for k, nm in zip(parts, names):
            if _ndim(k) != 1:
                raise InputError(f"{what}: {nm} must be a 1-D sequence of numbers")
        kvs = tuple(read_knots(np.asarray(k, dtype=object), reader, nm) for k, nm in zip(parts, names))
        new = []
        for kv, nm, n, d in zip(kvs, names, shape, degs):
            inferred = len(kv) - n - 1
            if d is None:
                if inferred < 0:
                    raise InputError(f"{what}: {len(kv)} {nm} for {n} control points (need at least {n + 1})")
                d = inferred
            elif inferred != d:
                raise InputError(
                    f"{what}: {len(kv)} {nm} for {n} control points of degree {d}; need {n + d + 1} "
                    "(len(knots) = number of points + degree + 1)"
                )
            new.append(d)
        degs = tuple(new)
        is_bezier = False

    def point(idx: tuple) -> list:
        where = "[" + "][".join(str(i) for i in idx) + "]"
        xs = [reader(x, f"point {where} coordinate {c}") for c, x in enumerate(P[idx])]
        if W is None:
            return xs
        w = reader(W[idx], f"weight {where}")
        if w == 0:
            raise InputError(
                f"{what}: weight {where} is 0; Cartesian points need non-zero weights (a point at infinity "
                "needs a weight point: build the symgeom object with rational=True)"
            )
        return [w, *(exact(w * x) for x in xs)]

    if surface:
        net = [[point((i, j)) for j in range(shape[1])] for i in range(shape[0])]
    else:
        net = [point((i,)) for i in range(shape[0])]
    return build(Spline(degs, kvs, net, W is not None, is_bezier), what)


__all__ = ["SplineArrays", "from_arrays", "to_arrays"]
