"""The neutral form every converter of :mod:`symgeom.interop` goes through: degrees, full knot vectors and the
control net of weight points (weight first, premultiplied: ``(w, w x, w y, w z)``, symgeom's convention), all
exact; and the two float layouts of peer libraries built from it: weight last and premultiplied
(``(w x, w y, w z, w)``: splipy, geomdl's ``ctrlptsw``) or Cartesian points with separate weights (numpy arrays,
OCCT).

A Bezier curve or surface is the B-spline with the clamped knot vectors ``[0]*(k+1) + [1]*(k+1)``.

>>> from symgeom.bezier import BezierCurve
>>> s = describe(BezierCurve([[1, 0, 1], [1, 1, 1], [2, 0, 4]], rational=True), "demo")
>>> s.degree, s.knots, s.bezier, weight_last(s, "demo").tolist()
((2,), ([0, 0, 0, 1, 1, 1],), True, [[0.0, 1.0, 1.0], [1.0, 1.0, 1.0], [0.0, 4.0, 2.0]])
>>> build(s, "demo")("1/2"), build(s, "demo", bezier=False)
((2/5, 7/5), <rational BSplineCurve degree 2, 3 points, dimension 2>)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.errors import InputError
from symgeom.exact.field import exact
from symgeom.interop.floats import Reader, to_double


@dataclass
class Spline:
    """A curve (one degree, one knot vector, a list of points) or a tensor-product surface (two of each, a net
    ``net[i][j]`` with i along u), exact; ``net`` holds weight points, weight first, when ``rational``.
    ``bezier`` says that the object is (or should come back as) a Bezier object: one span [0, 1], clamped."""

    degree: tuple[int, ...]
    knots: tuple[list, ...]
    net: list
    rational: bool
    bezier: bool = False

    @property
    def surface(self) -> bool:
        return len(self.degree) == 2

    @property
    def shape(self) -> tuple[int, ...]:
        return (len(self.net), len(self.net[0])) if self.surface else (len(self.net),)

    @property
    def ncoords(self) -> int:
        return len(self.net[0][0]) if self.surface else len(self.net[0])

    @property
    def dimension(self) -> int:
        return self.ncoords - self.rational

    def points(self) -> list:
        """The control points in a flat list, u slowest (the net's row order).

        >>> Spline((1, 0), ([0, 0, 1, 1], [0, 1]), [[[1]], [[2]]], False).points()
        [[1], [2]]
        """
        return [p for row in self.net for p in row] if self.surface else list(self.net)


def bezier_knots(degree: int) -> list:
    """The clamped knot vector of one span [0, 1]: ``[0]*(k+1) + [1]*(k+1)``.

    >>> bezier_knots(2), is_bezier_knots([0, 0, 1, 1], 1), is_bezier_knots([0, 0, 2, 2], 1)
    ([0, 0, 0, 1, 1, 1], True, False)
    """
    return [fmpq(0)] * (degree + 1) + [fmpq(1)] * (degree + 1)


def describe(obj: Any, what: str) -> Spline:
    """The neutral form of a symgeom Bezier or B-spline curve or surface (Bezier: clamped knots on [0, 1]).

    >>> s = describe(BezierSurface([[[0], [1]], [[2], [3]]]), "demo"); s.degree, s.shape, s.dimension, s.bezier
    ((1, 1), (2, 2), 1, True)
    """
    if isinstance(obj, BezierCurve):
        return Spline((obj.degree,), (bezier_knots(obj.degree),), obj.points, obj.rational, True)
    if isinstance(obj, BezierSurface):
        du, dv = obj.degree
        return Spline((du, dv), (bezier_knots(du), bezier_knots(dv)), obj.points, obj.rational, True)
    if isinstance(obj, BSplineCurve):
        return Spline((obj.degree,), (list(obj.knots.knots),), obj.points, obj.rational)
    if isinstance(obj, BSplineSurface):
        return Spline(tuple(obj.degree), (list(obj.knots_u.knots), list(obj.knots_v.knots)), obj.points, obj.rational)
    raise InputError(
        f"{what}: {type(obj).__name__} is not a symgeom BezierCurve, BezierSurface, BSplineCurve or BSplineSurface"
    )


def is_bezier_knots(knots: list, degree: int) -> bool:
    """Is ``knots`` the clamped knot vector of [0, 1] (:func:`bezier_knots`)?

    >>> is_bezier_knots([0, 0, 0, 1, 1, 1], 2)
    True
    """
    return list(knots) == bezier_knots(degree)


def build(s: Spline, what: str, bezier: bool | None = None) -> Any:
    """The symgeom object of ``s``: a Bezier object when ``bezier`` (default ``s.bezier``) and every knot vector is
    the clamped one of [0, 1], else a B-spline. Errors of the data are :class:`InputError` naming ``what``.

    >>> build(Spline((1,), ([0, 0, 1, 1],), [[0], [3]], False, True), "demo")("1/3")
    1
    >>> build(Spline((1,), ([0, 0, 1],), [[0], [3]], False), "demo")
    Traceback (most recent call last):
    ...
    symgeom.errors.InputError: demo: a degree-1 knot vector needs at least 4 knots, got 3
    """
    want_bezier = s.bezier if bezier is None else bezier
    try:
        if want_bezier and all(is_bezier_knots(k, d) for k, d in zip(s.knots, s.degree)):
            return (BezierSurface if s.surface else BezierCurve)(s.net, rational=s.rational)
        if s.surface:
            return BSplineSurface(s.degree, s.knots, s.net, rational=s.rational)
        return BSplineCurve(s.degree[0], s.knots[0], s.net, rational=s.rational)
    except InputError as err:
        raise InputError(f"{what}: {err}") from None


def double_knots(knots: list, what: str) -> list[float]:
    """The nearest doubles of a knot vector; two different knots that round to the same double are refused (the
    float spline would have another multiplicity there).

    >>> double_knots([fmpq(0), fmpq(1, 3), fmpq(1)], "demo")
    [0.0, 0.3333333333333333, 1.0]
    """
    out = [to_double(k, f"{what}: knot") for k in knots]
    for a, b, fa, fb in zip(knots, knots[1:], out, out[1:]):
        if a != b and fa == fb:
            raise InputError(f"{what}: the knots {a} and {b} round to the same double {fa!r}")
    return out


def weight_last(s: Spline, what: str) -> np.ndarray:
    """The control net as doubles of shape (*shape, ncoords): Cartesian points if polynomial; if rational the
    weight points turned weight last, still premultiplied: ``(w x, w y, w z, w)`` (splipy's ``controlpoints``,
    geomdl's ``ctrlptsw``). Each number is the nearest double of the exact one, so a zero weight is fine.

    >>> weight_last(Spline((1,), ([0, 0, 1, 1],), [[2, 1, 4], [0, 1, 0]], True), "demo").tolist()
    [[1.0, 4.0, 2.0], [1.0, 0.0, 0.0]]
    """

    def row(p: list, where: str) -> list[float]:
        q = [*p[1:], p[0]] if s.rational else p
        return [to_double(x, f"{what}: control point {where}") for x in q]

    if s.surface:
        return np.array([[row(p, f"[{i}][{j}]") for j, p in enumerate(r)] for i, r in enumerate(s.net)], dtype=float)
    return np.array([row(p, f"[{i}]") for i, p in enumerate(s.net)], dtype=float)


def cartesian(s: Spline, what: str) -> tuple[np.ndarray, np.ndarray | None]:
    """Cartesian points (each coordinate ``(w x) / w`` divided exactly, then rounded once) and the weights
    (None if polynomial), as doubles of shape (*shape, dimension) and shape.

    >>> pts, ws = cartesian(Spline((1,), ([0, 0, 1, 1],), [[2, 1, 4], [3, 1, 0]], True), "demo")
    >>> pts.tolist(), ws.tolist()
    ([[0.5, 2.0], [0.3333333333333333, 0.0]], [2.0, 3.0])
    """

    def point(p: list, where: str) -> tuple[list[float], float]:
        if not s.rational:
            return [to_double(x, f"{what}: control point {where}") for x in p], 1.0
        w = exact(p[0])
        if w == 0:
            raise InputError(
                f"{what}: the weight of control point {where} is 0, a point at infinity, which Cartesian points "
                "with weights cannot hold (the weight-last premultiplied form of to_splipy or to_geomdl can)"
            )
        xs = [to_double(exact(x) / w, f"{what}: control point {where}") for x in p[1:]]
        return xs, to_double(w, f"{what}: weight {where}")

    if s.surface:
        cells = [[point(p, f"[{i}][{j}]") for j, p in enumerate(r)] for i, r in enumerate(s.net)]
        pts = np.array([[c[0] for c in r] for r in cells], dtype=float)
        ws = np.array([[c[1] for c in r] for r in cells], dtype=float)
    else:
        cells1 = [point(p, f"[{i}]") for i, p in enumerate(s.net)]
        pts = np.array([c[0] for c in cells1], dtype=float)
        ws = np.array([c[1] for c in cells1], dtype=float)
    return pts, (ws if s.rational else None)


def read_knots(values: Any, reader: Reader, where: str) -> list:
    """A knot vector of floats (or exact values) read with ``reader``.

    >>> read_knots([0.0, 0.1, 1], Reader(1e-12, "demo"), "knots")
    [0, 1/10, 1]
    """
    try:
        vals = list(values)
    except TypeError:
        raise InputError(f"{reader.what}: {where} is not a sequence of numbers") from None
    return [reader(x, f"{where}[{k}]") for k, x in enumerate(vals)]


def read_weight_last(cps: np.ndarray, rational: bool, reader: Reader) -> list:
    """Weight points (weight first) from a float net of shape (..., ncoords): weight last and premultiplied if
    ``rational``, else Cartesian.

    >>> read_weight_last(np.array([[1.0, 4.0, 2.0]]), True, Reader(None, "demo"))
    [[2, 1, 4]]
    """

    def point(p: Any, where: str) -> list:
        xs = [reader(x, f"control point {where} coordinate {c}") for c, x in enumerate(p)]
        return [xs[-1], *xs[:-1]] if rational else xs

    if cps.ndim == 3:
        return [[point(p, f"[{i}][{j}]") for j, p in enumerate(r)] for i, r in enumerate(cps)]
    return [point(p, f"[{i}]") for i, p in enumerate(cps)]


__all__ = [
    "Spline",
    "bezier_knots",
    "build",
    "cartesian",
    "describe",
    "double_knots",
    "is_bezier_knots",
    "read_knots",
    "read_weight_last",
    "weight_last",
]
