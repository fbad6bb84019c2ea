"""Tensor-product Bezier surfaces, polynomial and rational, with exact coefficients (Elber 1992, ch. 2).

``BezierSurface(points)`` takes a nested list ``points[i][j]`` of control points, rows along the first
parameter u (i = 0..m) and columns along v (j = 0..n); rational surfaces take weight points, weight first.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from symgeom.bezier.curve import BezierCurve, _Algebra
from symgeom.bezier.form import BernsteinForm, register_form_class
from symgeom.errors import InputError
from symgeom.exact.bernstein import bernstein_to_power, power_to_bernstein
from symgeom.exact.field import Field, Scalar

_DIRS = {0: 0, 1: 1, "u": 0, "v": 1}


def surface_direction(direction: Any) -> int:
    """The index (0 or 1) of a surface direction given as 0/1 or 'u'/'v'.

    >>> surface_direction("v")
    1
    """
    try:
        return _DIRS[direction]
    except (KeyError, TypeError):
        raise InputError(f"direction must be 0/'u' or 1/'v', got {direction!r}") from None


def grid_values(x: Any, lo: float, hi: float, name: str = "u") -> Any:
    """The values of one grid axis: an int N gives N equally spaced values on [lo, hi], anything else is an
    array of values (raveled).

    >>> grid_values(3, 0.0, 1.0).tolist(), grid_values([0.25], 0.0, 1.0).tolist()
    ([0.0, 0.5, 1.0], [0.25])
    """
    import numpy as np

    if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
        if x < 0:
            raise InputError(f"grid {name}: the number of values must be >= 0, got {x}")
        return np.linspace(lo, hi, int(x))
    try:
        return np.asarray(x, dtype=float).ravel()
    except (TypeError, ValueError):
        raise InputError(f"grid {name}: expected an int or an array of numbers, got {type(x).__name__}") from None


class BezierSurface(_Algebra, BernsteinForm):
    """A tensor-product Bezier surface of bidegree (m, n) with exact control points.

    ``S(u, v)`` evaluates exactly (a scalar for scalar surfaces, else a tuple); ``S(U, V)`` with numpy arrays
    evaluates in floating point. ``*`` is the product (2.14), ``+``/``-`` the sum and difference (2.7).

    >>> S = BezierSurface([[[0], [1]], [[2], [3]]])  # 2 u + v
    >>> S("1/2", "1/3"), S.derivative("u").points, S.isocurve("v", 1).points
    (4/3, [[[2], [2]]], [[1], [3]])
    """

    __slots__ = ()

    def __init__(self, points: Sequence[Sequence[Any]], rational: bool = False, field: Field | None = None):
        f = BernsteinForm._from_control_net(points, 2, rational, field)
        self._init(f.field, f.degrees, f.rational, f.coords, f.den, normalize=False)

    @property
    def degree(self) -> tuple[int, int]:
        return self.degrees  # type: ignore[return-value]

    def evaluate_grid(self, u: Any, v: Any) -> Any:
        """Float values on the tensor grid of ``u`` x ``v``: shape (Nu, Nv, dimension), ``[i, j]`` at
        ``(u[i], v[j])``. Each of ``u``, ``v`` is an array of parameter values or an int N (N equally spaced
        values on [0, 1]). Two matrix products per coordinate (:func:`symgeom.bezier.floateval.evaluate_grid`).

        >>> S = BezierSurface([[[0], [1]], [[2], [3]]])  # 2 u + v
        >>> S.evaluate_grid(2, [0.5])[..., 0].tolist()
        [[0.5], [2.5]]
        """
        axes = [grid_values(x, 0.0, 1.0, name) for x, name in ((u, "u"), (v, "v"))]
        from symgeom.bezier.floateval import evaluate_grid

        return evaluate_grid(self.float_control_net(), self.rational, axes)

    # -- operations ----------------------------------------------------------------------------------------
    def derivative(self, direction: Any = 0) -> BezierSurface:
        """Partial derivative in u (0) or v (1), Elber 1992, eq. (2.3); rational by the quotient rule."""
        return BernsteinForm.derivative(self, surface_direction(direction))

    def elevate(self, by: Any) -> BezierSurface:
        """Degree elevation by an int (both directions) or a pair (du, dv)."""
        return BernsteinForm.elevate(self, by)

    def subdivide(self, direction: Any, t: Any = "1/2") -> tuple[BezierSurface, BezierSurface]:
        return BernsteinForm.subdivide(self, surface_direction(direction), t)

    def segment(self, direction: Any, t0: Any, t1: Any) -> BezierSurface:
        return BernsteinForm.segment(self, surface_direction(direction), t0, t1)

    def patch(self, u0: Any, u1: Any, v0: Any, v1: Any) -> BezierSurface:
        """The sub-patch over [u0, u1] x [v0, v1], reparametrized to the unit square."""
        return self.segment(0, u0, u1).segment(1, v0, v1)

    def moebius(self, direction: Any, matrix: Sequence[Sequence[Any]]) -> BezierSurface:
        return BernsteinForm.moebius(self, surface_direction(direction), matrix)

    def isocurve(self, direction: Any, value: Any) -> BezierCurve:
        """The isoparametric curve with parameter ``direction`` fixed at ``value`` (u = value for 0)."""
        return self.restrict(surface_direction(direction), value)

    def boundary(self) -> dict[str, BezierCurve]:
        """The four boundary curves: 'u=0', 'u=1' (curves in v) and 'v=0', 'v=1' (curves in u)."""
        return {
            "u=0": self.isocurve(0, 0),
            "u=1": self.isocurve(0, 1),
            "v=0": self.isocurve(1, 0),
            "v=1": self.isocurve(1, 1),
        }

    def compose(self, u: BernsteinForm, v: BernsteinForm | None = None) -> BernsteinForm:
        """S(u(.), v(.)): with a 2-D curve (or surface) ``u`` giving (u, v), or two scalar objects ``u``, ``v``.

        Elber 1992, eq. (6.1)-(6.3): a curve of degree d on a surface of bidegree (m, n) has degree d(m + n)
        (Table 6.1); rational curves (common weight) and rational surfaces are allowed."""
        if v is None:
            if not isinstance(u, BernsteinForm) or u.dimension != 2:
                raise InputError("compose(uv) needs a 2-D curve or surface giving (u, v)")
            return BernsteinForm.compose(self, [u.component(0), u.component(1)])
        return BernsteinForm.compose(self, [u, v])

    def to_monomial(self) -> list[dict[tuple[int, int], Scalar]]:
        """Power-basis coefficients {(i, j): c_ij} (c_ij of u^i v^j) of each homogeneous coordinate."""
        net = self.control_net()
        m, n = self.degrees
        out = []
        for c in range(self.ncoords):
            rows = [bernstein_to_power([net[i][j][c] for j in range(n + 1)]) for i in range(m + 1)]
            cols = [bernstein_to_power([rows[i][j] for i in range(m + 1)]) for j in range(n + 1)]
            out.append({(i, j): cols[j][i] for i in range(m + 1) for j in range(n + 1) if cols[j][i] != 0})
        return out

    @classmethod
    def from_monomial(cls, coefficients: Sequence[dict], degree: tuple[int, int], rational: bool = False):
        """From power-basis coefficient dicts {(i, j): c} (one per coordinate) at bidegree ``degree``."""
        from symgeom.bezier.form import _as_scalar

        m, n = degree
        cols_all = []
        for d in coefficients:
            grid = [[0] * (n + 1) for _ in range(m + 1)]
            for (i, j), c in d.items():
                if i > m or j > n:
                    raise InputError(f"term u^{i} v^{j} exceeds the bidegree {degree}")
                grid[i][j] = _as_scalar(c)
            rows = [power_to_bernstein(grid[i], n) for i in range(m + 1)]
            cols = [power_to_bernstein([rows[i][j] for i in range(m + 1)], m) for j in range(n + 1)]
            cols_all.append([[cols[j][i] for j in range(n + 1)] for i in range(m + 1)])
        pts = [[[g[i][j] for g in cols_all] for j in range(n + 1)] for i in range(m + 1)]
        return cls(pts, rational=rational)

    def contour(self, level: Any = 0, tolerance: Any = "1/64", **kwargs: Any):
        """Contouring of a scalar surface (Elber 1992, Alg. 2.1): see :func:`symgeom.bezier.contour.contour`."""
        from symgeom.bezier.contour import contour

        return contour(self, level, tolerance, **kwargs)

    def __repr__(self) -> str:
        kind = "rational " if self.rational else ""
        m, n = self.degrees
        return f"<{kind}BezierSurface bidegree ({m}, {n}), dimension {self.dimension}, over {self.field}>"


register_form_class(2, BezierSurface)

__all__ = ["BezierSurface", "grid_values"]
