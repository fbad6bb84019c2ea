"""Offsets of planar curves with a certified global error bound (Elber 1992, ch. 3, sec. 3.1-3.3).

**The error function** (3.5)-(3.6). For an approximation C^a_d of the offset C_d = C + d N_o (N_o the tangent
turned by +90 degrees, Definition 3.1) let delta = C^a_d - C; then

    epsilon(t) = ||delta(t)||^2 - d^2                                                        (3.6)

is identically zero for an exact offset and is itself a (rational) spline: its control coefficients bound it
on the whole domain (convex hull), which is the *global* error measure of the thesis. With a variable distance
d(t) (sec. 3.3, eq. (3.8)) the same holds with d(t)^2.

**The approximation** (sec. 3.1, Cobb's control polygon translation): same knots and weights as C, control
points P_i + s_i N_o(xi_i) at the node values xi_i, s_i = d (or d(xi_i)). Then
delta = sum_i w_i s_i N_i B_i / sum_i w_i B_i and the numerator of epsilon is ||sum_i w_i s_i N_i B_i||^2 -
d^2 (sum_i w_i B_i)^2 over (sum_i w_i B_i)^2 -- no rational addition is needed (elber.md sec. 2.2).

**Alg. 3.1** (refinement): insert one knot in every knot span whose error bound exceeds the tolerance, at the
node of its largest error coefficient, and offset the refined curve again, until the bound meets the tolerance.
**Alg. 3.2** (sec. 3.2, perturbation): move every control point along its node normal by -epsilon(xi_i)/(2 d),
the linearized Euclidean error of (3.7), while the bound improves. Both semantics are pinned down by the exact
reproduction of Table 3.1 (``derivations/elber1992_ch3.py``): the reported error is the largest
|c_j / omega_j| over the control coefficients of epsilon = sum c_j B_j / sum omega_j B_j.

**Exactness policy.** Unit normals are exact when the norm is in the coefficient field and rational unit vectors
otherwise (:mod:`symgeom.analysis.normals`). Exact iteration of Alg. 3.2 doubles the length of the denominators
every step (2,571 digits after 12 steps for Table 3.1): with ``bits`` set, each perturbed s_i is rounded to a
multiple of 2^-bits, and the bound is then recomputed exactly for the rounded control points -- the bound that
is returned is always the exact coefficient bound of the curve that is returned.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from flint import fmpq

from symgeom.analysis._forms import quotient
from symgeom.analysis.cells import coefficient_range, split_point
from symgeom.analysis.normals import merge_units, round_rational, unit_vector
from symgeom.bezier import BezierCurve
from symgeom.bezier.form import BernsteinForm
from symgeom.bspline import BSplineCurve, KnotVector
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import FieldElement, Scalar, decimal, exact, shrink, to_mp
from symgeom.exact.vectors import add, norm2, scale

# ----------------------------------------------------------------------------------------------------------
# input normalization
# ----------------------------------------------------------------------------------------------------------


def as_bspline_curve(curve: Any) -> BSplineCurve:
    """A Bezier curve as a B-spline on the Bezier knot vector; B-spline curves unchanged."""
    if isinstance(curve, BSplineCurve):
        return curve
    if isinstance(curve, BezierCurve):
        n = curve.degree
        return BSplineCurve(n, KnotVector.bezier(n), curve.points, rational=curve.rational)
    raise InputError(f"expected a Bezier or B-spline curve, got {type(curve).__name__}")


def _check_planar(C: BSplineCurve) -> None:
    if C.dimension != 2:
        raise InputError(
            f"curve offsets (Definition 3.1) are for planar curves; this curve has dimension {C.dimension}"
        )
    if C.degree < 1:
        raise InputError("a curve of degree 0 has no tangent")
    if C.rational:
        for p in C.points:
            if not p[0] > 0:
                raise InputError("rational curves need positive weights (the error bound divides by them)")


def _distance(distance: Any, C: BSplineCurve) -> tuple[Scalar | None, BSplineCurve | None]:
    """(constant, None) or (None, scalar polynomial spline on C's domain)."""
    if isinstance(distance, (BezierCurve, BSplineCurve)):
        D = as_bspline_curve(distance)
        if not D.is_scalar or D.rational:
            raise InputError("a variable offset distance must be a scalar polynomial curve d(t) (sec. 3.3)")
        if D.domain != C.domain:
            raise InputError(f"the distance function's domain {D.domain} differs from the curve's {C.domain}")
        return None, D
    d = exact(distance)
    if d == 0:
        raise InputError("the offset distance must be nonzero")
    return d, None


def _refined_for(C: BSplineCurve, D: BSplineCurve | None) -> BSplineCurve:
    """C with the interior breakpoints of D inserted (so that d(t) is polynomial on every piece of C)."""
    if D is None:
        return C
    have = set(C.knots.breakpoints())
    new = [x for x in D.knots.breakpoints() if x not in have]
    return C.refine(new) if new else C


# ----------------------------------------------------------------------------------------------------------
# node normals
# ----------------------------------------------------------------------------------------------------------


def _one_sided_derivatives(C: BSplineCurve, t: fmpq) -> list[list[Scalar]]:
    out = []
    for a, b, P in C.bezier_pieces():
        if a <= t <= b:
            s = (t - a) / (b - a)
            d = P.derivative()(s)
            out.append([x / (b - a) for x in d])
    return out


def offset_normal(C: BSplineCurve, t: fmpq, bits: int = 64) -> tuple[list[Scalar], bool]:
    """N_o(t) = B_o x T = (-y', x') / ||C'|| (Definition 3.1), exact or a rational unit vector (see
    :mod:`symgeom.analysis.normals`). At a corner (one-sided tangents of different directions) the normalized
    sum of the one-sided normals is used."""
    units = [unit_vector([-d[1], d[0]], bits) for d in _one_sided_derivatives(C, t) if d[0] != 0 or d[1] != 0]
    if not units:
        raise DegenerateConfigurationError(f"the curve is singular at t = {t} (C' = 0): the offset normal is undefined")
    return merge_units(units, bits, f"the curve turns back at t = {t} (a cusp): the offset normal is undefined")


# ----------------------------------------------------------------------------------------------------------
# the state of an offset approximation
# ----------------------------------------------------------------------------------------------------------


@dataclass
class ErrorPiece:
    """epsilon on one piece, ``domain`` = (a, b) (surfaces: (u0, u1, v0, v1)), as a scalar Bezier object over
    the unit interval or square (rational: weight W^2 first), and its certified range [lo, hi]."""

    domain: tuple[fmpq, ...]
    epsilon: BernsteinForm
    lo: Scalar
    hi: Scalar

    @property
    def bound(self) -> Scalar:
        return max(-self.lo, self.hi)


class OffsetState:
    """What curve and surface offsets share: the certified bound, Alg. 3.2's step and the history of steps."""

    def history_json(self) -> list[dict]:
        """The history without the exact values (JSON-ready)."""
        return [{k: v for k, v in h.items() if k != "exact"} for h in self.history]

    @property
    def bound(self) -> Scalar:
        """The certified bound max |epsilon| <= max_j |c_j / omega_j| over the whole domain."""
        return max(p.bound for p in self.error_pieces())

    def error_at(self, *params: Any) -> Scalar:
        """epsilon at a parameter point, exactly."""
        x = [exact(p) for p in params]
        Dl, W = self._displacement()
        psi = norm2(Dl(*x))
        if W is not None:
            w = W(*x)
            psi = psi / (w * w)
        d = self._d_at(*x)
        return shrink(psi - d * d)

    def perturbed(self):
        """One step of Alg. 3.2: s <- s - epsilon / (2 d) at every node (rounded to 2^-bits if ``bits``)."""

        def step(s, *x):
            e = self.error_at(*x)
            return round_rational(shrink(s - e / (2 * self._d_at(*x)) if e != 0 else s), self.bits)

        return replace(self, magnitudes=self._map_nodes(step), history=list(self.history), _pieces=None)

    def max_denominator_bits(self) -> int:
        mags = [s for row in self.magnitudes for s in (row if isinstance(row, list) else [row])]
        return max((int(fmpq(s).q).bit_length() for s in mags if not isinstance(s, FieldElement)), default=0)

    def record(self, kind: str) -> dict:
        """Append this state's step to the history (``error_bound`` as an exact string, ``exact`` the value)."""
        b = self.bound
        entry = {
            "exact": b,
            "step": len(self.history) + 1,
            "kind": kind,
            "control_points": self._size(),
            "error_bound": str(b),
            "error_bound_decimal": decimal(b),
            "denominator_bits": self.max_denominator_bits(),
        }
        self.history.append(entry)
        return entry


@dataclass
class CurveOffset(OffsetState):
    """An offset approximation of Elber's sec. 3.1: the curve, distance, node values, unit normals (exact or
    rational), the magnitudes s_i, and -- computed on demand -- the error function and its certified bound."""

    curve: BSplineCurve
    distance: Scalar | None
    distance_curve: BSplineCurve | None
    nodes: list[fmpq]
    normals: list[list[Scalar]]
    exact_normals: list[bool]
    magnitudes: list[Scalar]
    bits: int | None = 64
    history: list[dict] = field(default_factory=list)
    _pieces: list[ErrorPiece] | None = None

    # -- construction -------------------------------------------------------------------------------------
    @classmethod
    def translate(cls, curve: Any, distance: Any, bits: int | None = 64) -> CurveOffset:
        """The control polygon translation C^a_d = sum (P_i + s_i N_o(xi_i)) B_i (same knots and weights)."""
        C = as_bspline_curve(curve)
        _check_planar(C)
        d, D = _distance(distance, C)
        C = _refined_for(C, D)
        nodes = C.knots.greville()
        nb = 64 if bits is None else bits
        normals, flags = [], []
        for t in nodes:
            n, ex = offset_normal(C, t, nb)
            normals.append(n)
            flags.append(ex)
        mags = [d if D is None else D(t) for t in nodes]
        return cls(C, d, D, nodes, normals, flags, mags, bits)

    def _d_at(self, t: fmpq) -> Scalar:
        return self.distance if self.distance_curve is None else self.distance_curve(t)

    def _map_nodes(self, f) -> list:
        return [f(s, t) for t, s in zip(self.nodes, self.magnitudes)]

    def _size(self) -> int:
        return len(self.curve.points)

    @property
    def offset(self) -> BSplineCurve:
        """C^a_d as a B-spline curve (rational with the curve's weights if the curve is rational)."""
        C = self.curve
        pts = [moved(p, s, n, C.rational) for p, n, s in zip(C.points, self.normals, self.magnitudes)]
        return BSplineCurve(C.degree, C.knots, pts, rational=C.rational)

    def offset_bezier(self) -> BezierCurve | None:
        """The offset as one Bezier curve when the curve has a single knot span, else None."""
        pieces = self.offset.bezier_pieces()
        return pieces[0][2] if len(pieces) == 1 else None

    def _displacement(self) -> tuple[BSplineCurve, BSplineCurve | None]:
        C = self.curve
        w = [p[0] for p in C.points] if C.rational else [fmpq(1)] * len(C.points)
        delta = [scale(wi * s, n) for wi, s, n in zip(w, self.magnitudes, self.normals)]
        W = BSplineCurve(C.degree, C.knots, [[x] for x in w]) if C.rational else None
        return BSplineCurve(C.degree, C.knots, delta), W

    def error_pieces(self) -> list[ErrorPiece]:
        """epsilon = ||delta||^2 - d^2 (3.6) / (3.8) on every knot span, with certified coefficient ranges."""
        if self._pieces is None:
            Dl, W = self._displacement()
            dpieces = Dl.bezier_pieces()
            wpieces = [c for _a, _b, c in W.bezier_pieces()] if W is not None else [None] * len(dpieces)
            if self.distance_curve is not None:
                bps = [a for a, _b, _c in dpieces] + [dpieces[-1][1]]
                sqs = [c * c for _a, _b, c in self.distance_curve.pieces_on(bps)]
            else:
                sqs = [BezierCurve([[self.distance * self.distance]])] * len(dpieces)
            self._pieces = [error_piece((a, b), Dp, Wp, sq) for (a, b, Dp), Wp, sq in zip(dpieces, wpieces, sqs)]
        return self._pieces

    def refined(self, tolerance: Scalar) -> CurveOffset:
        """Alg. 3.1, one step: a knot in every span whose bound exceeds ``tolerance`` (at its worst node, kept
        in the middle half of the span), then the translation offset of the refined curve."""
        new_knots = [split_point(p.epsilon, p.domain)[0] for p in self.error_pieces() if p.bound > tolerance]
        if not new_knots:
            return self
        C2 = self.curve.refine(sorted(new_knots))
        D = self.distance_curve
        out = CurveOffset.translate(C2, self.distance if D is None else D, self.bits)
        out.history = list(self.history)
        return out


def moved(p: list, s: Scalar, n: list, rational: bool) -> list:
    """The control point p moved by s along the unit normal n (a weight point (w, w x): by w s n)."""
    return [p[0], *add(p[1:], scale(p[0] * s, n))] if rational else add(p, scale(s, n))


def error_piece(domain: tuple, Dp: BernsteinForm, Wp: BernsteinForm | None, sq: BernsteinForm) -> ErrorPiece:
    """epsilon = (||Dp||^2 - sq Wp^2) / Wp^2 (or ||Dp||^2 - sq) on one piece, with its coefficient range."""
    psi = Dp.dot(Dp)
    if Wp is None:
        eps = psi - sq
    else:
        W2 = Wp * Wp
        eps = quotient(psi - sq * W2, W2)
    return ErrorPiece(domain, eps, *coefficient_range(eps))


# ----------------------------------------------------------------------------------------------------------
# the algorithms
# ----------------------------------------------------------------------------------------------------------


def perturb(state: OffsetState, tolerance: Any, max_steps: int = 50, min_improvement: Any = 0) -> OffsetState:
    """Alg. 3.2 (with Q^a_{i+1} <- Q^a_i perturbed, erratum of the printed C_{i+1} <- C_i): perturb while the
    bound exceeds the tolerance and improves (by more than the fraction ``min_improvement``, 0: any
    improvement, the thesis's test); returns the best state (its history lists every step)."""
    tol = exact(tolerance)
    rate = 1 - exact(min_improvement)
    if not tol > 0:
        raise InputError("the tolerance must be positive")
    if not state.history:
        state.record("translate")
    best = state
    cur = state
    for _ in range(max_steps):
        if cur.bound <= tol:
            break
        nxt = cur.perturbed()
        nxt.record("perturb")
        if not nxt.bound < cur.bound:
            nxt.history[-1]["kind"] = "perturb (no improvement: discarded)"
            best.history = nxt.history
            break
        stalled = nxt.bound > rate * cur.bound
        cur = best = nxt
        if stalled:
            break
    return best


def refine(state: OffsetState, tolerance: Any, max_steps: int = 30) -> OffsetState:
    """Alg. 3.1: refine at the largest errors until the bound meets the tolerance."""
    tol = exact(tolerance)
    if not state.history:
        state.record("translate")
    cur = state
    for _ in range(max_steps):
        if cur.bound <= tol:
            break
        cur = cur.refined(tol)
        cur.record("refine")
    return cur


def offset_curve(
    curve: Any,
    distance: Any,
    tolerance: Any,
    method: str = "perturb+refine",
    bits: int | None = 64,
    max_steps: int = 60,
    min_improvement: Any = "1/50",
) -> CurveOffset:
    """An offset approximation of a planar Bezier or B-spline curve (polynomial or rational) whose certified
    bound max |epsilon| <= tolerance (squared units, as in the thesis).

    ``method``: "refine" (Alg. 3.1), "perturb" (Alg. 3.2 only), or "perturb+refine" (Alg. 3.2 until it stalls,
    then one refinement step of Alg. 3.1, and again -- the schedule of Tables 3.2 and 3.3). ``distance`` is a
    nonzero exact number or a scalar curve d(t) (sec. 3.3). Perturbation counts as stalled when a step improves
    the bound by less than the fraction ``min_improvement``. The result's ``bound`` may exceed the tolerance
    only if ``max_steps`` ran out; :func:`offset_curve` then returns the best approximation found.

    >>> from symgeom.analysis.fixtures import circle_quadrant
    >>> res = offset_curve(circle_quadrant(), "1/10", "1/1000")
    >>> res.history[0]["error_bound"], res.bound <= fmpq(1, 1000), all(res.exact_normals)
    ('1/200', True, True)
    """
    return run_offset(CurveOffset.translate, curve, distance, tolerance, method, bits, max_steps, min_improvement)


def run_offset(translate, obj, distance, tolerance, method, bits, max_steps, min_improvement):
    """The schedule of :func:`offset_curve` for the translation offset ``translate(obj, distance, bits)``."""
    tol = exact(tolerance)
    if not tol > 0:
        raise InputError("the tolerance must be positive")
    if method not in ("refine", "perturb", "perturb+refine"):
        raise InputError("method must be 'refine', 'perturb' or 'perturb+refine'")
    state = translate(obj, distance, bits)
    state.record("translate")
    if method == "refine":
        return refine(state, tol, max_steps)
    if method == "perturb":
        return perturb(state, tol, max_steps)
    steps = 0
    while state.bound > tol and steps < max_steps:
        before = len(state.history)
        state = perturb(state, tol, max_steps - steps, min_improvement)
        steps += len(state.history) - before
        if state.bound <= tol or steps >= max_steps:
            break
        state = state.refined(tol)
        state.record("refine")
        steps += 1
    return state


def offset_error(curve: Any, approximation: Any, distance: Any) -> BernsteinForm:
    """epsilon = ||approximation - curve||^2 - d^2 (3.6) for any Bezier approximation of the offset (rational
    objects by (2.11)); ``distance`` a number or a scalar Bezier curve d(t) (3.8)."""
    if not isinstance(curve, BernsteinForm) or not isinstance(approximation, BernsteinForm):
        raise InputError("offset_error takes two Bezier curves (or surfaces) of one parameter space")
    delta = approximation - curve
    psi = delta.dot(delta)
    if isinstance(distance, BernsteinForm):
        return psi - distance * distance
    d = exact(distance)
    return psi - d * d


def euclidean_bound(bound: Scalar, distance: Scalar) -> float | str | None:
    """An upper bound of | ||delta|| - |d| | from |epsilon| <= bound < d^2, by (3.7): ||delta|| lies in
    [sqrt(d^2 - bound), sqrt(d^2 + bound)]. A float rounded up (a decimal string beyond the range of floats);
    None when bound >= d^2, where no Euclidean bound follows.

    >>> euclidean_bound(fmpq(1, 100), 1)
    0.005012562893380...
    """
    import math

    import mpmath

    d2, b = exact(distance) ** 2, exact(bound)
    if b >= d2:
        return None

    with mpmath.workdps(50):
        # sqrt(d^2) - sqrt(d^2 - b) = b / (sqrt(d^2) + sqrt(d^2 - b)) >= sqrt(d^2 + b) - sqrt(d^2): no cancellation
        D2, B = to_mp(d2, 50), to_mp(b, 50)
        v = B / (mpmath.sqrt(D2) + mpmath.sqrt(D2 - B)) * (1 + mpmath.mpf(10) ** -30)
        f = float(v)
        if math.isfinite(f) and f > 0:
            return math.nextafter(f, math.inf)
        return mpmath.nstr(v, 17)


def euclidean_tolerance(tau: Any, distance: Any) -> fmpq:
    """The epsilon tolerance that guarantees | ||delta|| - |d| | <= tau (0 < tau <= |d|): 2 |d| tau - tau^2, the
    smaller half-width of the exact interval [tau^2 - 2 |d| tau, tau^2 + 2 |d| tau] of (3.7)."""
    t = exact(tau)
    d = abs(exact(distance))
    if not 0 < t <= d:
        raise InputError("a Euclidean tolerance must satisfy 0 < tau <= |d|")
    return 2 * d * t - t * t


__all__ = [
    "CurveOffset",
    "ErrorPiece",
    "as_bspline_curve",
    "euclidean_bound",
    "euclidean_tolerance",
    "offset_curve",
    "offset_error",
    "offset_normal",
    "perturb",
    "refine",
]
