"""symgeom curves and surfaces as OpenCASCADE geometry (issue 14, items 1 and 5).

Bezier curves and surfaces become ``Geom_BezierCurve`` / ``Geom_BezierSurface``; B-splines and NURBS become
``Geom_BSplineCurve`` / ``Geom_BSplineSurface`` (distinct knots with multiplicities, as OCCT wants them). Each
double is the nearest double of the exact value (:mod:`symgeom.exact.doubles`): Cartesian poles ``x = (w x) / w``
are divided exactly, then rounded once; knots are rounded once and their multiplicities counted exactly. OCCT's
limits are enforced with an :class:`~symgeom.errors.InputError` naming the patch: weights > 0 and degree <= 25
(``Geom_BezierSurface::MaxDegree``). 2-D objects are embedded in the plane z = 0.

>>> from symgeom import io
>>> S = io.loads('{"type": "bezier-surface", "degree": [1, 1], "points": '
...              '[[["0","0","0"], ["0","1","0"]], [["1","0","0"], ["1","1","1/3"]]]}')
>>> r = round_surface(S, "patch 0"); r.kind, r.poles.shape, bool(r.poles[1, 1, 2] == 1 / 3)
('bezier', (2, 2, 3), True)
>>> p = occ_surface(r).Value(0.5, 0.5); round(p.Z(), 12)
0.083333333333
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.errors import InputError
from symgeom.exact.doubles import RoundingLog
from symgeom.exact.field import exact
from symgeom.exact.vectors import sign

MAX_DEGREE = 25  # Geom_BezierSurface::MaxDegree() == Geom_BSplineSurface::MaxDegree() in OCCT 8


@dataclass
class RoundedSurface:
    """A surface as doubles, ready for OCCT: ``poles`` (nu, nv, 3), ``weights`` (nu, nv) or None, and for
    B-splines the distinct knots and multiplicities per direction (``knots`` None for Bezier)."""

    name: str
    degree: tuple[int, int]
    poles: np.ndarray
    weights: np.ndarray | None = None
    knots: tuple[tuple[list[float], list[int]], tuple[list[float], list[int]]] | None = None
    max_weight_ratio: float = 1.0

    @property
    def kind(self) -> str:
        return "bezier" if self.knots is None else "bspline"


@dataclass
class RoundedCurve:
    """A curve as doubles: ``poles`` (n, 3), ``weights`` (n,) or None, ``knots`` (values, mults) or None."""

    name: str
    degree: int
    poles: np.ndarray
    weights: np.ndarray | None = None
    knots: tuple[list[float], list[int]] | None = None
    max_weight_ratio: float = 1.0

    @property
    def kind(self) -> str:
        return "bezier" if self.knots is None else "bspline"


def _cartesian(p: list, rational: bool, name: str, where: str, log: RoundingLog) -> tuple[list[float], Any]:
    """The rounded Cartesian point of a control point (weight point if rational) and its exact weight."""
    if rational:
        w = exact(p[0])
        try:
            s = sign(w)
        except InputError:
            raise InputError(f"{name}: the weight at {where} is not a real number ({w})") from None
        if s <= 0:
            raise InputError(
                f"{name}: the weight at {where} is {w} (not positive); OCCT needs weights > 0: export the prepared "
                "patch set (split exactly where a weight changes sign) instead"
            )
        xs = [exact(c) / w for c in p[1:]]
    else:
        w, xs = None, [exact(c) for c in p]
    if len(xs) == 2:
        xs.append(exact(0))
    if len(xs) != 3:
        raise InputError(f"{name}: control points of dimension {len(xs)}; CAD export takes 2-D or 3-D geometry")
    return [log.round(x, f"{name} {where}") for x in xs], w


def _knots(kv: Any, name: str, log: RoundingLog) -> tuple[list[float], list[int]]:
    vals: list[float] = []
    mults: list[int] = []
    last = None
    for k in kv.knots:
        if last is not None and k == last:
            mults[-1] += 1
            continue
        f = log.round(k, f"{name} knot")
        if vals and f == vals[-1]:
            raise InputError(f"{name}: the knots {last} and {k} round to the same double")
        vals.append(f)
        mults.append(1)
        last = k
    return vals, mults


def _check_degree(name: str, *degrees: int) -> None:
    for d in degrees:
        if d > MAX_DEGREE:
            raise InputError(f"{name}: degree {d} exceeds OCCT's limit {MAX_DEGREE}")
        if d < 1:
            raise InputError(f"{name}: degree {d}; OCCT needs degree >= 1 in each direction")


def _ratio(ws: list) -> float:
    """max w / min w, computed exactly and then rounded."""
    if not ws:
        return 1.0
    return float(max(ws) / min(ws))


def round_surface(obj: Any, name: str = "patch 0", log: RoundingLog | None = None) -> RoundedSurface:
    """Round a symgeom Bezier or B-spline surface (positive weights) once, to the doubles OCCT will hold."""
    log = log if log is not None else RoundingLog()
    if isinstance(obj, BezierSurface):
        net, knots = obj.points, None
        deg = tuple(obj.degree)
    elif isinstance(obj, BSplineSurface):
        net = obj.points
        deg = tuple(obj.degree)
        knots = (_knots(obj.knots_u, name, log), _knots(obj.knots_v, name, log))
    else:
        raise InputError(f"{name}: {type(obj).__name__} is not a Bezier or B-spline surface")
    _check_degree(name, *deg)
    nu, nv = len(net), len(net[0])
    poles = np.zeros((nu, nv, 3))
    ws = []
    for i in range(nu):
        for j in range(nv):
            poles[i, j], w = _cartesian(net[i][j], obj.rational, name, f"point [{i}][{j}]", log)
            ws.append(w)
    weights = None
    ratio = 1.0
    if obj.rational:
        weights = np.array([[log.round(net[i][j][0], f"{name} weight") for j in range(nv)] for i in range(nu)])
        ratio = _ratio(ws)
    return RoundedSurface(name, deg, poles, weights, knots, ratio)


def round_curve(obj: Any, name: str = "curve 0", log: RoundingLog | None = None) -> RoundedCurve:
    """Round a symgeom Bezier or B-spline curve (positive weights) once, to the doubles OCCT will hold."""
    log = log if log is not None else RoundingLog()
    if isinstance(obj, BezierCurve):
        pts, knots = obj.points, None
    elif isinstance(obj, BSplineCurve):
        pts, knots = obj.points, _knots(obj.knots, name, log)
    else:
        raise InputError(f"{name}: {type(obj).__name__} is not a Bezier or B-spline curve")
    _check_degree(name, obj.degree)
    poles = np.zeros((len(pts), 3))
    ws = []
    for i, p in enumerate(pts):
        poles[i], w = _cartesian(p, obj.rational, name, f"point [{i}]", log)
        ws.append(w)
    weights = np.array([log.round(p[0], f"{name} weight") for p in pts]) if obj.rational else None
    return RoundedCurve(name, obj.degree, poles, weights, knots, _ratio(ws) if obj.rational else 1.0)


def _array1(values: list, cls: Any) -> Any:
    a = cls(1, len(values))
    for k, x in enumerate(values):
        a.SetValue(k + 1, x)
    return a


def occ_surface(r: RoundedSurface) -> Any:
    """The ``Geom_BezierSurface`` or ``Geom_BSplineSurface`` holding exactly the doubles of ``r``."""
    from OCP.collections import Array1_double, Array1_int, Array2_double, Array2_gp_Pnt
    from OCP.Geom import Geom_BezierSurface, Geom_BSplineSurface
    from OCP.gp import gp_Pnt

    nu, nv = r.poles.shape[:2]
    P = Array2_gp_Pnt(1, nu, 1, nv)
    W = Array2_double(1, nu, 1, nv) if r.weights is not None else None
    for i in range(nu):
        for j in range(nv):
            P.SetValue(i + 1, j + 1, gp_Pnt(*(float(c) for c in r.poles[i, j])))
            if W is not None:
                W.SetValue(i + 1, j + 1, float(r.weights[i, j]))
    try:
        if r.knots is None:
            return Geom_BezierSurface(P, W) if W is not None else Geom_BezierSurface(P)
        (ku, mu), (kv, mv) = r.knots
        args = (
            _array1(ku, Array1_double),
            _array1(kv, Array1_double),
            _array1(mu, Array1_int),
            _array1(mv, Array1_int),
            r.degree[0],
            r.degree[1],
        )
        return Geom_BSplineSurface(P, W, *args) if W is not None else Geom_BSplineSurface(P, *args)
    except Exception as err:  # Standard_ConstructionError and friends
        raise InputError(f"{r.name}: OCCT refused the surface: {err}") from None


def occ_curve(r: RoundedCurve) -> Any:
    """The ``Geom_BezierCurve`` or ``Geom_BSplineCurve`` holding exactly the doubles of ``r``."""
    from OCP.collections import Array1_double, Array1_gp_Pnt, Array1_int
    from OCP.Geom import Geom_BezierCurve, Geom_BSplineCurve
    from OCP.gp import gp_Pnt

    P = Array1_gp_Pnt(1, len(r.poles))
    for i, p in enumerate(r.poles):
        P.SetValue(i + 1, gp_Pnt(*(float(c) for c in p)))
    W = _array1([float(w) for w in r.weights], Array1_double) if r.weights is not None else None
    try:
        if r.knots is None:
            return Geom_BezierCurve(P, W) if W is not None else Geom_BezierCurve(P)
        k, m = r.knots
        args = (_array1(k, Array1_double), _array1(m, Array1_int), r.degree)
        return Geom_BSplineCurve(P, W, *args) if W is not None else Geom_BSplineCurve(P, *args)
    except Exception as err:
        raise InputError(f"{r.name}: OCCT refused the curve: {err}") from None


def to_occ(obj: Any, name: str = "patch 0", log: RoundingLog | None = None) -> Any:
    """Any symgeom Bezier/B-spline curve or surface as the matching OCCT ``Geom_`` object."""
    if isinstance(obj, (BezierSurface, BSplineSurface)):
        return occ_surface(round_surface(obj, name, log))
    if isinstance(obj, (BezierCurve, BSplineCurve)):
        return occ_curve(round_curve(obj, name, log))
    raise InputError(f"{name}: {type(obj).__name__} cannot be converted to OCCT geometry")


__all__ = [
    "MAX_DEGREE",
    "RoundedCurve",
    "RoundedSurface",
    "occ_curve",
    "occ_surface",
    "round_curve",
    "round_surface",
    "to_occ",
]
