"""B-spline and NURBS curves with exact knots and control points (Elber 1992, sec. 2.1).

Rational curves (NURBS) hold homogeneous weight points ``(w, w x, ...)``, weight first; all algebra acts on
the homogeneous coordinates, which are polynomial splines: the product of rational scalars is
``(W1 W2, X1 X2)`` and their sum ``(W1 W2, X1 W2 + X2 W1)`` (Elber (2.11)), or ``(W, X1 + X2)`` when the weights
agree.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from flint import fmpq

from symgeom.bezier import BezierCurve
from symgeom.bezier.form import Coordinates
from symgeom.bspline.blossom import lincomb, points_from_pieces, spline_blossom, spline_pieces
from symgeom.bspline.knots import KnotVector, product_knots
from symgeom.errors import InputError
from symgeom.exact.field import exact, shrink


def exact_point(p: Any) -> list:
    """A control point as a list of exact coordinates (a bare scalar: a 1-D point)."""
    return [exact(c) for c in p] if isinstance(p, (list, tuple, np.ndarray)) else [exact(p)]


class SplineAlgebra(Coordinates):
    """What B-spline curves and surfaces share: exact evaluation, operators on the control points and the
    rational algebra on the homogeneous coordinates (module docstring)."""

    __slots__ = ()

    def __call__(self, *params: Any):
        if any(isinstance(x, np.ndarray) for x in params):
            return self.evaluate(*params)
        h = self.homogeneous(*params)
        if self.rational:
            if h[0] == 0:
                raise InputError(f"the weight vanishes at {', '.join(str(x) for x in params)}")
            h = [shrink(x / h[0]) for x in h[1:]]
        return h[0] if self.dimension == 1 else tuple(h)

    def components(self) -> list:
        """The homogeneous coordinates as scalar polynomial splines (weight first if rational)."""
        return [self._map_points(lambda p, c=c: [p[c]], False) for c in range(self.ncoords)]

    def component(self, i: int):
        """The i-th Cartesian coordinate (a rational scalar spline keeps the weight)."""
        return self._map_points(lambda p: [p[0], p[1 + i]] if self.rational else [p[i]])

    def to_rational(self):
        return self if self.rational else self._map_points(lambda p: [fmpq(1), *p], True)

    def scale(self, c: Any):
        v = exact(c, what="factor")
        return self._map_points(lambda p: [p[0]] + [x * v for x in p[1:]] if self.rational else [x * v for x in p])

    def add_constant(self, values: Sequence[Any]):
        """Add a constant (Elber (2.10)): partition of unity, so every control point moves by it."""
        vals = [exact(v, what="constant") for v in values]
        if len(vals) != self.dimension:
            raise InputError("constant has the wrong length")
        if self.rational:
            return self._map_points(lambda p: [p[0]] + [x + c * p[0] for x, c in zip(p[1:], vals)])
        return self._map_points(lambda p: [x + c for x, c in zip(p, vals)])

    def _rational_derivative(self, *direction: int):
        """(X'W - XW') / W**2 on spline products (the quotient rule)."""
        W, *X = self.components()
        dW = W.derivative(*direction)
        nums = [x.derivative(*direction).multiply(W).add(x.multiply(dW), -1) for x in X]
        return type(self).from_components([W.multiply(W), *nums], rational=True)

    def _rational_add(self, other, sign: int):
        """(Wa Wb, Xa Wb + Xb Wa) (Elber (2.11)), or (W, Xa + Xb) when the weights agree."""
        ca, cb = self.to_rational().components(), other.to_rational().components()
        Wa, Wb = ca[0], cb[0]
        if Wa.equals(Wb):
            return type(self).from_components([Wa] + [x.add(y, sign) for x, y in zip(ca[1:], cb[1:])], rational=True)
        nums = [x.multiply(Wb).add(y.multiply(Wa), sign) for x, y in zip(ca[1:], cb[1:])]
        return type(self).from_components([Wa.multiply(Wb), *nums], rational=True)

    def _rational_multiply(self, other):
        """(W1 W2, X1 X2) for a rational scalar times a rational spline."""
        A, B = self.to_rational(), other.to_rational()
        if not A.is_scalar:
            A, B = B, A
        ca, cb = A.components(), B.components()
        return type(self).from_components([ca[0].multiply(cb[0])] + [ca[1].multiply(y) for y in cb[1:]], rational=True)

    def equals(self, other) -> bool:
        """Equality as functions on the common domain (piece by piece)."""
        if not isinstance(other, type(self)) or self.domain != other.domain or self.dimension != other.dimension:
            return False
        return all(p[-1].equals(q[-1]) for p, q in zip(*self._common(other)))

    def __add__(self, other: Any):
        if isinstance(other, type(self)):
            return self.add(other, 1)
        return self.add_constant(other if isinstance(other, (list, tuple)) else [other])

    def __sub__(self, other: Any):
        if isinstance(other, type(self)):
            return self.add(other, -1)
        return self.add_constant([-exact(v) for v in (other if isinstance(other, (list, tuple)) else [other])])

    def __mul__(self, other: Any):
        return self.multiply(other) if isinstance(other, type(self)) else self.scale(other)

    __rmul__ = __mul__

    def __neg__(self):
        return self.scale(-1)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, type(self)) and self.equals(other)

    __hash__ = None  # type: ignore[assignment]


class BSplineCurve(SplineAlgebra):
    """A B-spline curve of degree k: ``BSplineCurve(degree, knots, points, rational=False)``.

    ``points`` are n control points (lists of exact coordinates, or bare scalars for scalar curves; weight
    points for ``rational=True``); ``knots`` has n + k + 1 exact values. ``C(t)`` evaluates exactly on the
    domain [t_k, t_n] (numpy arrays: floats).

    >>> B = BSplineCurve(2, [0, 0, 0, 1, 2, 2, 2], [[0], [1], [3], [4]])
    >>> B("1/2"), B.insert_knot("1/2")("1/2"), B.derivative()(1), [(a, b, C.points) for a, b, C in B.bezier_pieces()]
    (1, 1, 2, [(0, 1, [[0], [1], [2]]), (1, 2, [[2], [3], [4]])])
    """

    __slots__ = ("_pieces", "knots", "points", "rational")

    def __init__(self, degree: int, knots: Sequence[Any] | KnotVector, points: Sequence[Any], rational: bool = False):
        kv = knots if isinstance(knots, KnotVector) else KnotVector(knots, degree)
        if kv.degree != degree:
            raise InputError(f"knot vector of degree {kv.degree} given for degree {degree}")
        pts = [exact_point(p) for p in points]
        if len(pts) != kv.num_points:
            raise InputError(
                f"{len(pts)} control points do not match {len(kv)} knots of degree {degree} "
                f"(need len(knots) = len(points) + degree + 1)"
            )
        dims = {len(p) for p in pts}
        if len(dims) != 1:
            raise InputError("all control points need the same number of coordinates")
        if rational and dims.pop() < 2:
            raise InputError("rational control points are weight points (w, w x, ...)")
        self.knots = kv
        self.points = pts
        self.rational = bool(rational)
        self._pieces = None

    # -- basic properties ----------------------------------------------------------------------------------
    @property
    def degree(self) -> int:
        return self.knots.degree

    @property
    def ncoords(self) -> int:
        return len(self.points[0])

    @property
    def domain(self) -> tuple[fmpq, fmpq]:
        return self.knots.domain

    def __repr__(self) -> str:
        kind = "rational " if self.rational else ""
        return f"<{kind}BSplineCurve degree {self.degree}, {len(self.points)} points, dimension {self.dimension}>"

    @classmethod
    def _raw(cls, knots: KnotVector, points: Sequence[list], rational: bool) -> BSplineCurve:
        """A curve from data symgeom built itself: no validation."""
        obj = object.__new__(cls)
        obj.knots = knots
        obj.points = [[shrink(x) for x in p] for p in points]
        obj.rational = rational
        obj._pieces = None
        return obj

    def _new(self, degree, knots, points, rational=None) -> BSplineCurve:
        kv = knots if isinstance(knots, KnotVector) else KnotVector(knots, degree)
        return BSplineCurve._raw(kv, points, self.rational if rational is None else rational)

    def _map_points(self, f, rational=None) -> BSplineCurve:
        return self._new(self.degree, self.knots, [f(p) for p in self.points], rational)

    # -- evaluation ----------------------------------------------------------------------------------------
    def homogeneous(self, t: Any) -> list:
        """Exact homogeneous coordinates at t (de Boor)."""
        v = exact(t, what="parameter")
        j = self.knots.span_index(v)
        if self.degree == 0:
            return list(self.points[j])
        return [shrink(x) for x in spline_blossom(self.knots, self.degree, self.points, j, [v] * self.degree)]

    def evaluate(self, t: Any) -> np.ndarray:
        """Float evaluation at an array of parameters in the domain (via the Bezier pieces)."""
        tt = np.asarray(t, dtype=float).ravel()
        pieces = self.bezier_pieces()
        edges = np.array([float(a) for a, _b, _c in pieces] + [float(pieces[-1][1])])
        idx = np.clip(np.searchsorted(edges, tt, side="right") - 1, 0, len(pieces) - 1)
        out = np.zeros((tt.shape[0], self.dimension))
        for p, (a, b, C) in enumerate(pieces):
            sel = idx == p
            if not sel.any():
                continue
            s = (tt[sel] - float(a)) / (float(b) - float(a))
            val = C.evaluate(s)
            out[sel] = val.reshape(-1, self.dimension)
        return out[:, 0] if self.dimension == 1 else out

    # -- Bezier extraction -----------------------------------------------------------------------------------
    def bezier_pieces(self) -> list[tuple[fmpq, fmpq, BezierCurve]]:
        """The Bezier curve of every knot span in the domain, each parametrized over [0, 1]: (a, b, C)."""
        if self._pieces is None:
            raw = spline_pieces(self.knots, self.degree, self.points)
            self._pieces = [(a, b, BezierCurve(ctrl, rational=self.rational)) for _j, a, b, ctrl in raw]
        return self._pieces

    def pieces_on(self, breakpoints: Sequence[fmpq]) -> list[tuple[fmpq, fmpq, BezierCurve]]:
        """Bezier pieces over the intervals between consecutive ``breakpoints`` (a refinement of the knots)."""
        pieces = self.bezier_pieces()
        out = []
        for a, b in zip(breakpoints, breakpoints[1:]):
            for pa, pb, C in pieces:
                if pa <= a and b <= pb:
                    if pa == a and pb == b:
                        out.append((a, b, C))
                    else:
                        w = pb - pa
                        out.append((a, b, C.segment((a - pa) / w, (b - pa) / w)))
                    break
            else:
                raise InputError(f"interval [{a}, {b}] is not inside one knot span")
        return out

    @classmethod
    def from_bezier_pieces(
        cls, pieces: Sequence[tuple[Any, Any, BezierCurve]], knots: KnotVector, check: bool = True
    ) -> BSplineCurve:
        """The B-spline on ``knots`` equal to the given Bezier pieces (dual functionals, see
        :mod:`symgeom.bspline.blossom`); with ``check`` the continuity implied by ``knots`` is verified exactly."""
        if not pieces:
            raise InputError("no pieces")
        rational = pieces[0][2].rational
        if any(p[2].rational != rational for p in pieces):
            raise InputError("mixing rational and polynomial pieces")
        k = knots.degree
        raw = []
        for a, b, C in pieces:
            if C.degree > k:
                raise InputError(f"piece of degree {C.degree} above the spline degree {k}")
            Ce = C.elevate(k - C.degree) if C.degree < k else C
            raw.append((a, b, Ce.points))
        return cls._raw(knots, points_from_pieces(knots, k, raw, check), rational)

    # -- knots -----------------------------------------------------------------------------------------------
    def insert_knot(self, x: Any, times: int = 1) -> BSplineCurve:
        """Boehm's knot insertion (exact); the curve is unchanged."""
        v = exact(x, what="knot")
        a, b = self.domain
        if not a <= v <= b:
            raise InputError(f"knot {v} outside the domain [{a}, {b}]")
        cur = self
        for _ in range(times):
            kv, k, P = cur.knots, cur.degree, cur.points
            s = kv.multiplicity(v)
            if s >= k + 1 or (s >= k and v in (a, b)):
                raise InputError(f"knot {v} already has multiplicity {s}")
            j = kv.span_index(v) if v < b else len(P) - 1
            t = kv.knots
            new = []
            for i in range(len(P) + 1):
                if i <= j - k:
                    new.append(P[i])
                elif i > j - s:
                    new.append(P[i - 1])
                else:
                    alpha = (v - t[i]) / (t[i + k] - t[i])
                    new.append(lincomb(P[i - 1], P[i], alpha))
            knots = [*list(t[: j + 1]), v, *list(t[j + 1 :])]
            cur = cur._new(k, knots, new)
        return cur

    def refine(self, knots: Sequence[Any]) -> BSplineCurve:
        cur = self
        for x in knots:
            cur = cur.insert_knot(x)
        return cur

    def clamp(self) -> BSplineCurve:
        """The same curve on an open knot vector (end multiplicity k + 1), from its Bezier pieces."""
        if self.knots.is_clamped():
            return self
        k = self.degree
        a, b = self.domain
        interior = [x for x in self.knots.knots if a < x < b]
        target = KnotVector([a] * (k + 1) + interior + [b] * (k + 1), k)
        return BSplineCurve.from_bezier_pieces(self.bezier_pieces(), target)

    def reparametrize(self, a: Any, b: Any) -> BSplineCurve:
        """Affine map of the knots so that the domain becomes [a, b] (Elber's common-domain step)."""
        va, vb = exact(a, what="a"), exact(b, what="b")
        if not va < vb:
            raise InputError("need a < b")
        t0, t1 = self.domain
        f = (vb - va) / (t1 - t0)
        return self._new(self.degree, [va + (x - t0) * f for x in self.knots], self.points)

    # -- derivative --------------------------------------------------------------------------------------------
    def derivative(self) -> BSplineCurve:
        """dC/dt with Elber's (2.4) corrected: k (P_{i+1} - P_i) / (t_{i+k+1} - t_{i+1}) on the knots with the
        first and last dropped. Rational curves by the quotient rule (X'W - XW') / W**2 on spline products."""
        if self.rational:
            return self._rational_derivative()
        k = self.degree
        t = self.knots.knots
        P = self.points
        if k == 0:
            return self._new(0, t, [[0] * self.ncoords for _ in P])
        new = []
        knots = list(t[1:-1])
        drop = []
        for i in range(len(P) - 1):
            d = t[i + k + 1] - t[i + 1]
            if d == 0:
                # B_{i,k-1} on tau' is identically zero (a C^-1 knot of multiplicity k+1): drop the function
                # and one copy of the knot, which leaves every other basis function unchanged
                drop.append(i)
                new.append(None)
            else:
                f = k / d
                new.append([(y - x) * f for x, y in zip(P[i], P[i + 1])])
        for i in reversed(drop):
            del new[i]
            del knots[i + 1]
        return self._new(k - 1, knots, new)

    # -- components ----------------------------------------------------------------------------------------------
    @classmethod
    def from_components(cls, comps: Sequence[BSplineCurve], rational: bool = False) -> BSplineCurve:
        """Stack scalar polynomial splines (brought to a common degree and knot vector) into one curve."""
        comps = list(comps)
        k = max(c.degree for c in comps)
        comps = [c.elevate(k - c.degree) for c in comps]
        # common knots: union with max multiplicity
        merged = _merge_knots([c.knots for c in comps], k)
        comps = [c._refine_to(merged) for c in comps]
        pts = [[c.points[i][0] for c in comps] for i in range(merged.num_points)]
        return comps[0]._new(k, merged, pts, rational=rational)

    def _refine_to(self, knots: KnotVector) -> BSplineCurve:
        missing = []
        have = list(self.knots.knots)
        for x in knots.distinct():
            m = knots.multiplicity(x) - have.count(x)
            if m < 0:
                raise InputError("target knot vector is not a refinement")
            missing += [x] * m
        return self.refine(missing) if missing else self

    # -- degree ------------------------------------------------------------------------------------------------
    def elevate(self, by: int = 1) -> BSplineCurve:
        """Degree elevation by ``by``: every distinct knot gains multiplicity ``by`` (continuity is kept)."""
        if by == 0:
            return self
        if not isinstance(by, int) or by < 0:
            raise InputError("elevation must be a non-negative int")
        c = self.clamp()
        target = KnotVector(elevated_knots(c.knots, by), c.degree + by)
        pieces = [(a, b, C.elevate(by)) for a, b, C in c.bezier_pieces()]
        return BSplineCurve.from_bezier_pieces(pieces, target)

    # -- algebra -----------------------------------------------------------------------------------------------
    def _common_pieces(self, other: BSplineCurve):
        if self.domain != other.domain:
            raise InputError(
                f"domains differ ({self.domain} vs {other.domain}): reparametrize one first (Elber's domain map)"
            )
        a = self.clamp()
        b = other.clamp()
        bps = sorted(set(a.knots.breakpoints()) | set(b.knots.breakpoints()))
        return a, b, a.pieces_on(bps), b.pieces_on(bps)

    def _common(self, other: BSplineCurve):
        return self._common_pieces(other)[2:]

    def add(self, other: BSplineCurve, sign: int = 1) -> BSplineCurve:
        """Sum / difference (Elber (2.6), (2.11)); the knot vector is the union with maximal multiplicities at
        the common degree."""
        if self.rational or other.rational:
            return self._rational_add(other, sign)
        if self.ncoords != other.ncoords:
            raise InputError("dimensions differ")
        a, b, pa, pb = self._common_pieces(other)
        k = max(a.degree, b.degree)
        a2, b2 = a.elevate(k - a.degree), b.elevate(k - b.degree)
        merged = _merge_knots([a2.knots, b2.knots], k)
        pieces = []
        for (x0, x1, P), (_y0, _y1, Q) in zip(pa, pb):
            S = P + Q if sign > 0 else P - Q
            pieces.append((x0, x1, S.elevate(k - S.degree) if S.degree < k else S))
        return BSplineCurve.from_bezier_pieces(pieces, merged)

    def multiply(self, other: BSplineCurve) -> BSplineCurve:
        """Product with a scalar spline (Elber sec. 2.1.3): knot vector by the knot rule, coefficients from the
        exact piecewise Bezier products (2.13); the rule's continuity is verified exactly."""
        A, B = self, other
        if not (A.is_scalar or B.is_scalar):
            raise InputError("product of two vector splines is ambiguous: use dot() or components")
        if A.rational or B.rational:
            return A._rational_multiply(B)
        if not A.is_scalar:
            A, B = B, A
        a, b, pa, pb = A._common_pieces(B)
        target = product_knots(a.knots, b.knots)
        pieces = [(x0, x1, P * Q) for (x0, x1, P), (_y0, _y1, Q) in zip(pa, pb)]
        return BSplineCurve.from_bezier_pieces(pieces, target)

    def dot(self, other: BSplineCurve) -> BSplineCurve:
        if self.dimension != other.dimension:
            raise InputError("dot product of splines of different dimensions")
        out = None
        for i in range(self.dimension):
            term = self.component(i).multiply(other.component(i))
            out = term if out is None else out.add(term)
        return out

    def continuity_at(self, x: Any, max_order: int | None = None) -> int:
        """The largest r such that the curve is C^r at x (exactly, from one-sided derivatives of the pieces);
        -1 if it jumps. Interior points only."""
        v = exact(x, what="parameter")
        pieces = self.clamp().bezier_pieces()
        left = [C for a, b, C in pieces if b == v]
        right = [C for a, b, C in pieces if a == v]
        if not left or not right:
            raise InputError(f"{v} is not an interior break point")
        L, R = left[0], right[0]
        (la, lb), (ra, rb) = next((a, b) for a, b, C in pieces if b == v), next((a, b) for a, b, C in pieces if a == v)
        top = max_order if max_order is not None else self.degree + 1
        r = -1
        dl, dr = L, R
        for order in range(top + 1):
            vl = dl(1)
            vr = dr(0)
            # chain rule: d/dt = (1 / width) d/ds
            fl = (1 / (lb - la)) ** order
            fr = (1 / (rb - ra)) ** order
            vl = [x * fl for x in (vl if isinstance(vl, tuple) else (vl,))]
            vr = [x * fr for x in (vr if isinstance(vr, tuple) else (vr,))]
            if vl != vr:
                break
            r = order
            dl, dr = dl.derivative(), dr.derivative()
        return r


def elevated_knots(kv: KnotVector, by: int) -> list:
    """The knots of the degree elevation by ``by``: every distinct knot gains multiplicity ``by``."""
    return [x for x in kv.distinct() for _ in range(kv.multiplicity(x) + by)]


def _merge_knots(kvs: Sequence[KnotVector], degree: int) -> KnotVector:
    values = sorted(set().union(*[set(kv.distinct()) for kv in kvs]))
    knots = []
    for x in values:
        knots += [x] * max(kv.multiplicity(x) for kv in kvs)
    return KnotVector(knots, degree)


__all__ = ["BSplineCurve"]
