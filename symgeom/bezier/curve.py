"""Bezier curves, polynomial and rational, with exact coefficients (Elber 1992, ch. 2; Dahl 2014, eq. (2.14)).

>>> C = BezierCurve([["1/2"], [1]])        # a scalar curve of degree 1
>>> C("1/3")
2/3
>>> Q = BezierCurve([[1, 1, 0], [1, 1, 1], [2, 0, 2]], rational=True)   # quarter circle, weight points
>>> Q("1/2")
(3/5, 4/5)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from symgeom.bezier.form import BernsteinForm, _as_scalar, _is_array, register_form_class
from symgeom.errors import InputError
from symgeom.exact.bernstein import bernstein_to_power, power_to_bernstein
from symgeom.exact.coerce import is_float_like, refuse_float
from symgeom.exact.field import Field, Scalar, shrink


class _Algebra:
    """Operators shared by curves and surfaces."""

    __slots__ = ()

    def __add__(self, other: Any):
        if isinstance(other, BernsteinForm):
            return self._add(other, 1)
        return self.add_constant(_constant_vector(self, other))

    def __radd__(self, other: Any):
        return self.__add__(other)

    def __sub__(self, other: Any):
        if isinstance(other, BernsteinForm):
            return self._add(other, -1)
        return self.add_constant([-_as_scalar(v) for v in _constant_vector(self, other)])

    def __rsub__(self, other: Any):
        return (-self).__add__(other)

    def __neg__(self):
        return self.scale(-1)

    def __mul__(self, other: Any):
        if isinstance(other, BernsteinForm):
            return self.multiply(other)
        if is_float_like(other):
            refuse_float(other, "factor")
        if isinstance(other, (list, tuple)):
            return NotImplemented
        return self.scale(other)

    def __rmul__(self, other: Any):
        return self.__mul__(other)

    def __truediv__(self, other: Any):
        if isinstance(other, BernsteinForm):
            raise InputError("division by a Bezier object: build the rational object explicitly (weight first)")
        v = _as_scalar(other, "divisor")
        if v == 0:
            raise ZeroDivisionError("division of a Bezier object by zero")
        return self.scale(1 / v)

    def __pow__(self, n: int):
        return self.power(n)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, BernsteinForm) and self.equals(other)

    __hash__ = None  # type: ignore[assignment]

    def __call__(self, *params: Any):
        if _any_array(params):
            return self.evaluate(*params)
        p = self.point(params)
        return p[0] if self.dimension == 1 else tuple(p)

    def evaluate(self, *params: Any) -> Any:
        """Float evaluation at arrays of parameters (broadcast): shape (N, dimension), or (N,) if scalar.

        Each array is raveled; all have length 1 or a common N (:func:`symgeom.bezier.floateval.evaluate_points`).
        A surface given two equal-shape 2-D arrays that form a grid (``np.meshgrid``, either indexing) is
        evaluated by the tensor-product products of :func:`~symgeom.bezier.floateval.evaluate_grid`, with the same
        result layout; :meth:`BezierSurface.evaluate_grid` takes the grid's axes directly."""
        P = self.float_control_net()
        from symgeom.bezier.floateval import evaluate_grid, evaluate_points, grid_axes

        found = grid_axes(params) if self.k == 2 else None
        if found is not None:
            axes, xy = found
            G = evaluate_grid(P, self.rational, axes)
            out = (G.transpose(1, 0, 2) if xy else G).reshape(-1, G.shape[-1])
        else:
            out = evaluate_points(P, self.rational, params)
        return out[:, 0] if self.dimension == 1 else out

    def homogeneous(self, *params: Any) -> tuple:
        """Exact homogeneous coordinates (weight first if rational)."""
        return tuple(self.evaluate_exact(params))

    def to_sympy(self, *variables: Any) -> Any:
        """The Cartesian coordinates as sympy expressions (one expression if scalar); default variables
        t (curves), u, v (surfaces)."""
        out = BernsteinForm.to_sympy(self, variables or (("t",), ("u", "v"))[self.k - 1])
        return out[0] if self.dimension == 1 else out

    # convenience views -------------------------------------------------------------------------------
    @property
    def points(self) -> list:
        """Control points as nested lists of exact scalars (weight points ``(w, w x, ...)`` if rational)."""
        return self.control_net()

    @property
    def weights(self) -> list:
        """The weights (all 1 for polynomial objects)."""
        net = self.control_net()

        def w(node, depth):
            if depth == self.k:
                return node[0] if self.rational else 1
            return [w(x, depth + 1) for x in node]

        return w(net, 0)

    @property
    def cartesian_points(self) -> list:
        """Control points divided by their weights (for rational objects; a point at infinity raises)."""
        net = self.control_net()

        def c(node, depth):
            if depth == self.k:
                if not self.rational:
                    return node
                if node[0] == 0:
                    raise InputError("a weight point with zero weight is a point at infinity")
                return [shrink(x / node[0]) for x in node[1:]]
            return [c(x, depth + 1) for x in node]

        return c(net, 0)

    def bounds(self) -> tuple[Scalar, Scalar]:
        """Convex-hull bounds (min, max) of a scalar object, from its control coefficients (exact).

        For rational objects all weights must be positive; the bounds are then min/max of x_i / w_i."""
        if not self.is_scalar:
            raise InputError("bounds() is for scalar objects; use bounding_box() for vector objects")
        vals = _flatten(self.cartesian_points if self.rational else self.control_net(), self.k)
        if self.rational:
            for w in _flatten(self.weights, self.k):
                if not w > 0:
                    raise InputError("convex-hull bounds of a rational object need positive weights")
        vals = [v[0] for v in vals]
        return min(vals), max(vals)

    def bounding_box(self) -> list[tuple[Scalar, Scalar]]:
        """Per-coordinate convex-hull bounds (exact)."""
        return [self.component(i).bounds() for i in range(self.dimension)]


def _flatten(net, depth):
    if depth == 0:
        return [net]
    out = []
    for x in net:
        out += _flatten(x, depth - 1)
    return out


def _constant_vector(obj: BernsteinForm, other: Any) -> list:
    if isinstance(other, (list, tuple)) or _any_array([other]):
        return list(other)
    if obj.dimension != 1:
        raise InputError(
            f"adding a scalar to a {obj.dimension}-D object is ambiguous: add a vector of length {obj.dimension}"
        )
    return [other]


class BezierCurve(_Algebra, BernsteinForm):
    """A Bezier curve of degree n with exact control points (any dimension; rational with weight points).

    ``BezierCurve(points, rational=False, field=None)``: ``points`` is a list of n + 1 control points, each a
    list of exact coordinates (or a bare scalar for a scalar curve). For ``rational=True`` each point is a
    homogeneous weight point ``(w, w x, w y, ...)``, weight first (Dahl 2014, eq. (2.14)); w = 0 is a point at
    infinity. Coordinates may be ints, ``"p/q"`` strings, Fractions, fmpq, sympy rationals, or exact algebraic
    or symbolic values (``"sqrt(2)"``, ``"a/2"``); floats are refused with ExactnessError.

    ``C(t)`` evaluates exactly (a scalar for scalar curves, else a tuple); ``C(numpy_array)`` evaluates in
    floating point. ``+ - *`` are the Bezier sum, difference and product (Elber 1992, eq. (2.6)-(2.14)).
    """

    __slots__ = ()

    def __init__(self, points: Sequence[Any], rational: bool = False, field: Field | None = None):
        f = BernsteinForm._from_control_net(points, 1, rational, field)
        self._init(f.field, f.degrees, f.rational, f.coords, f.den, normalize=False)

    # -- views ---------------------------------------------------------------------------------------------
    @property
    def degree(self) -> int:
        return self.degrees[0]

    def de_casteljau(self, t: Any) -> list[list[list[Scalar]]]:
        """The de Casteljau triangle at t: level r holds the n + 1 - r intermediate (weight) points; the last
        level is the point C(t) (homogeneous for rational curves)."""
        v = _as_scalar(t, "parameter")
        level = self.control_net()
        tri = [level]
        while len(level) > 1:
            level = [[shrink((1 - v) * x + v * y) for x, y in zip(p, q)] for p, q in zip(level, level[1:])]
            tri.append(level)
        return tri

    # -- operations ----------------------------------------------------------------------------------------
    def derivative(self, direction: int = 0) -> BezierCurve:
        """The hodograph dC/dt (Elber 1992, eq. (2.2)); rational curves by the quotient rule."""
        return BernsteinForm.derivative(self, direction)

    hodograph = derivative

    def subdivide(self, t: Any = "1/2") -> tuple[BezierCurve, BezierCurve]:
        """The two pieces over [0, t] and [t, 1], each reparametrized to [0, 1]."""
        return BernsteinForm.subdivide(self, 0, t)

    def segment(self, t0: Any, t1: Any) -> BezierCurve:
        """The piece over [t0, t1] reparametrized to [0, 1] (affine reparametrization)."""
        return BernsteinForm.segment(self, 0, t0, t1)

    def reverse(self) -> BezierCurve:
        return self.segment(1, 0)

    def moebius(self, matrix: Sequence[Sequence[Any]]) -> BezierCurve:
        return BernsteinForm.moebius(self, 0, matrix)

    def reweight(self, c: Any) -> BezierCurve:
        """Moebius reparametrization keeping the end points: weights w_i -> w_i * c**i (c > 0)."""
        return self.moebius([[1, 0], [0, c]])

    def compose(self, c: BezierCurve) -> BezierCurve:
        """C(c(s)) for a scalar curve c (polynomial or rational), Elber 1992, eq. (6.4)."""
        if not isinstance(c, BernsteinForm) or c.k != 1 or not c.is_scalar:
            raise InputError("a curve composes with a scalar curve c(s)")
        return BernsteinForm.compose(self, [c])

    def to_monomial(self) -> list[list[Scalar]]:
        """Power-basis coefficients (increasing degree) of each homogeneous coordinate."""
        net = self.control_net()
        return [bernstein_to_power([p[c] for p in net]) for c in range(self.ncoords)]

    @classmethod
    def from_monomial(
        cls, coefficients: Sequence[Sequence[Any]], degree: int | None = None, rational: bool = False
    ) -> BezierCurve:
        """From power-basis coefficients, one list per coordinate (increasing degree)."""
        cols = [[_as_scalar(x) for x in col] for col in coefficients]
        if not cols:
            raise InputError("no coordinates given")
        n = degree if degree is not None else max(len(c) for c in cols) - 1
        bern = []
        for col in cols:
            col = col + [0] * max(0, n + 1 - len(col))
            try:
                bern.append(power_to_bernstein(col, n))
            except ValueError as err:
                raise InputError(str(err)) from None
        return cls([[b[i] for b in bern] for i in range(n + 1)], rational=rational)

    def zeros(self) -> list:
        """Exact isolation of the zeros in [0, 1] of a scalar curve over Q (see :func:`real_roots`)."""
        from symgeom.bezier.zeros import real_roots

        return real_roots(self)

    def zero_set(self, tolerance: Any = "1/1000"):
        """Elber's Alg. 2.2 (with the sign test first): intervals of width <= tolerance holding the zeros."""
        from symgeom.bezier.zeros import zero_set

        return zero_set(self, tolerance)

    def __repr__(self) -> str:
        kind = "rational " if self.rational else ""
        return f"<{kind}BezierCurve degree {self.degree}, dimension {self.dimension}, over {self.field}>"


register_form_class(1, BezierCurve)

__all__ = ["BezierCurve"]


def _any_array(xs: Sequence[Any]) -> bool:
    return any(_is_array(x) for x in xs)
