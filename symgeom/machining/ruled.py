"""Piecewise ruled approximation of a surface with a certified bound (Elber 1992, sec. 5.3, Alg. 5.2, (5.5)).

A surface S(u, v) is cut along v into pieces [v_a, v_b]; each piece is replaced by the ruled surface between its
two exact boundary curves ("rails") C1(u) = S(u, v_a) and C2(u) = S(u, v_b), written in the piece's own B-spline
basis: control points Q_ij = (1 - s_j) P_i0 + s_j P_in (i along u, j along v, as in the sum of (5.5); the text
after (5.5) swaps the indices of the shared boundary rows). Then ||S - R^|| <= max_ij ||P_ij - Q_ij|| (5.5),
computed exactly as the fmpq ``bound_sq`` = max ||P_ij - Q_ij||^2. The speeds s_j are

* ``greville``: the normalised Greville abscissae of the piece's v knots, which gives R^ = R exactly (linear
  precision);
* ``projection``: the thesis's speed matching (Fig. 5.9), one column P_k. projected onto the segment
  P_k0 P_kn, s_j = <P_kj - P_k0, P_kn - P_k0> / ||P_kn - P_k0||^2, accepted only when strictly increasing (so
  R^ is a regular reparametrisation of R); the thesis leaves the column open, ``best`` tries every column (up
  to 16 evenly chosen; the middle one for rational surfaces, whose bound costs patch products) and Greville and
  keeps the smallest exact bound.

Rational surfaces (positive weights) are supported as the thesis suggests, with a common denominator: the rows
are interpolated in homogeneous coordinates (still a ruled surface: a projective segment joins the rails), and
the bound is max ||X_S W_R - X_R W_S|| / min (W_S W_R) over the control coefficients of every Bezier patch.

Developability (Lemma 5.1, corrected: the polynomial normal R_u x R_v, not the unit one, and C1 at v = v_a) is
the exact univariate identity sigma^(u) = det(C1', C2 - C1, C2' - C1') == 0, independent of v; for rational rails
the projective form det(H1, H2, H1', H2') == 0 of the homogeneous rails.

Splitting (Alg. 5.2 with sec. 5.3.2): first at every v knot where S is not C^1 in v (exact test), then greedily
at the largest interior maximum of (kappa_n^v)^2 = l22^2 / (|G| g22^2) over u (kappa_n^v itself is not a
rational function: the thesis's "scalar NURBs" claim is false), located on a float grid; the split parameter is a
grid rational, so every piece and bound stays exact. ``split="midpoint"`` halves as the pseudo-code does.

>>> from symgeom.bezier import BezierSurface
>>> S = BezierSurface([[[0, 0, 0], [0, 1, 1], [0, 2, 0]], [[1, 0, 0], [1, 1, 1], [1, 2, 0]]])
>>> A = ruled_approximation(S, "1/10")
>>> len(A.pieces) > 1, all(p.bound_sq <= A.tolerance**2 for p in A.pieces), A.pieces[0].developable
(True, True, True)
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from flint import fmpq, fmpq_poly

from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.bspline.knots import KnotVector
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.coerce import to_rational
from symgeom.exact.guards import LIMITS

SPLITS = ("curvature", "midpoint")
SPEEDS = ("best", "greville", "projection")
MAX_NET = 20_000
"""Most control points of an input surface."""
GRID = 32
"""Samples per piece in v (and 33 in u) of the curvature profile; splits are at k / GRID, 4 <= k <= 28."""
FLAT_PROFILE = 1.05
"""A curvature profile whose maximum is within this factor of its minimum counts as constant (split in the middle:
a maximum of a nearly constant profile is noise, e.g. along a circle)."""
MAX_COLUMNS = 16
"""Most columns tried by the projection speed matching."""


@dataclass(frozen=True)
class RuledPiece:
    """One piece of the approximation, in the working orientation (rails along u, rulings along v).

    ``start``, ``end``: the piece's range of v; ``surface``: S restricted to it; ``ruled``: R^ in the same basis;
    ``rail1`` = S(u, start), ``rail2`` = S(u, end); ``bound_sq``: the exact bound (5.5) squared; ``speed``: how
    the s_j were chosen; ``developable``: Lemma 5.1 (exact); ``sigma_degree``: the true degree of sigma^ per
    span (-1 when it vanishes identically)."""

    start: fmpq
    end: fmpq
    surface: BSplineSurface
    ruled: BSplineSurface
    rail1: BSplineCurve
    rail2: BSplineCurve
    bound_sq: fmpq
    speed: str
    developable: bool
    sigma_degree: int

    def bound(self, bits: int = 40) -> fmpq:
        """A rational upper bound of sqrt(bound_sq), within 2^-bits of it (certified)."""
        return sqrt_upper(self.bound_sq, bits)


@dataclass(frozen=True)
class RuledApproximation:
    """The result of :func:`ruled_approximation`: pieces ordered by v, the splits made and why."""

    surface: BSplineSurface
    direction: str
    tolerance: fmpq
    pieces: list[RuledPiece]
    splits: list[tuple[fmpq, str]] = field(default_factory=list)
    tolerance_met: bool = True
    max_pieces: int = 64


def sqrt_upper(q: Any, bits: int = 40) -> fmpq:
    """The least multiple of 2^-bits / den(q) that is >= sqrt(q), for a rational q >= 0 (exact integers).

    >>> sqrt_upper(fmpq(9, 4)), sqrt_upper(2, 4)
    (3/2, 23/16)
    """
    x = to_rational(q, "value")
    if x < 0:
        raise InputError("sqrt of a negative number")
    p, r = int(x.p), int(x.q)
    scale = 4**bits
    n = p * r * scale
    s = math.isqrt(n)
    if s * s != n:
        s += 1
    return fmpq(s, r * 2**bits)


# -- the working surface ----------------------------------------------------------------------------------------------
def _clamped_knots(kv: KnotVector) -> KnotVector:
    if kv.is_clamped():
        return kv
    k = kv.degree
    a, b = kv.domain
    return KnotVector([a] * (k + 1) + [x for x in kv.knots if a < x < b] + [b] * (k + 1), k)


def working_surface(surface: Any, direction: str = "u") -> BSplineSurface:
    """The input as a clamped B-spline surface whose rails run along u: S itself for ``direction`` 'u' (the
    thesis: rails S(u, v_k), rulings and splits in v), its transpose for 'v'. Refuses what the layout cannot
    take, with one line: a surface not in 3-space, non-rational numbers, non-positive weights, oversized nets."""
    from symgeom.analysis.offset_surface import as_bspline_surface

    if direction not in ("u", "v"):
        raise InputError(f"--direction: 'u' or 'v', got {direction!r:.40}")
    S = as_bspline_surface(surface)
    nu, nv = len(S.points), len(S.points[0])
    if S.dimension != 3:
        raise InputError(f"layout needs a surface in 3-space, got dimension {S.dimension}")
    if nu * nv > MAX_NET or max(S.degree) > LIMITS.max_construction_degree:
        raise InputError(
            f"layout takes at most {MAX_NET} control points and degree max_construction_degree = "
            f"{LIMITS.max_construction_degree} (--limit raises it); got {nu} x {nv}, degree {S.degree}"
        )
    if min(S.degree) < 1:
        raise InputError(f"layout needs degree >= 1 in both directions, got {S.degree}")
    for row in S.points:
        for p in row:
            if not all(isinstance(x, fmpq) for x in p):
                raise InputError("layout needs rational control points (no square roots or parameters)")
            if S.rational and p[0] <= 0:
                raise InputError("layout of a rational surface needs positive weights")
    ku, kv = _clamped_knots(S.knots_u), _clamped_knots(S.knots_v)
    if (ku, kv) != (S.knots_u, S.knots_v):
        S = BSplineSurface.from_bezier_patches(S.bezier_patches(), ku, kv)
    return S if direction == "u" else S.transpose()


def split_v(S: BSplineSurface, x: Any) -> tuple[BSplineSurface, BSplineSurface]:
    """S cut at v = x (an interior parameter) into two clamped surfaces over [v_a, x] and [x, v_b] (exact knot
    insertion to multiplicity degree, then the net is shared along the cut row)."""
    x = to_rational(x, "split parameter")
    a, b = S.knots_v.domain
    if not a < x < b:
        raise InputError(f"split parameter {x} is not inside ({a}, {b})")
    k = S.degree[1]
    m = S.knots_v.multiplicity(x)
    if m < k:
        S = S.insert_knot(1, x, k - m)
        m = k
    t = list(S.knots_v.knots)
    f = t.index(x)
    left_knots = KnotVector(t[:f] + [x] * (k + 1), k)
    right_knots = KnotVector([x] * (k + 1) + t[f + m :], k)
    left = [row[:f] for row in S.points]
    right = [row[f + m - k - 1 :] for row in S.points]
    return (
        BSplineSurface.from_knot_vectors(S.knots_u, left_knots, left, S.rational),
        BSplineSurface.from_knot_vectors(S.knots_u, right_knots, right, S.rational),
    )


def c1_breaks(S: BSplineSurface) -> list[fmpq]:
    """The interior v knots where S is not C^1 in v, exactly: a knot of multiplicity < degree is C^1 by the knot
    vector; otherwise the one-sided v-derivative rows of the Bezier patches are compared (polynomial surfaces),
    and for rational surfaces every such knot is kept (a split there is harmless)."""
    k = S.degree[1]
    a, b = S.knots_v.domain
    out = []
    patches = S.bezier_patches() if not S.rational else []
    for x in S.knots_v.distinct():
        if not a < x < b or S.knots_v.multiplicity(x) < k:
            continue
        if S.rational or k == 0 or not _c1_across(patches, x, k):
            out.append(x)
    return out


def _c1_across(patches, x: fmpq, k: int) -> bool:
    left = {(d[0], d[1]): (d[3] - d[2], P.points) for d, P in patches if d[3] == x}
    right = {(d[0], d[1]): (d[3] - d[2], P.points) for d, P in patches if d[2] == x}
    for key, (wl, L) in left.items():
        wr, R = right[key]
        for rl, rr in zip(L, R):
            dl = [(p - q) * k / wl for p, q in zip(rl[-1], rl[-2])]
            dr = [(p - q) * k / wr for p, q in zip(rr[1], rr[0])]
            if dl != dr:
                return False
    return True


# -- the ruled surface of a piece and its bound (5.5) ----------------------------------------------------------------
def greville_speeds(S: BSplineSurface) -> list[fmpq]:
    """s_j = (xi_j - xi_0) / (xi_n - xi_0): the normalised Greville abscissae of S's v knots (R^ = R, C5.6)."""
    xi = S.knots_v.greville()
    return [(x - xi[0]) / (xi[-1] - xi[0]) for x in xi]


def projection_speeds(S: BSplineSurface, k: int) -> list[fmpq] | None:
    """The thesis's speed matching (Fig. 5.9): column k of the net projected onto P_k0 P_kn (Cartesian points);
    ``None`` when the segment is degenerate or the speeds are not strictly increasing."""
    col = [_cartesian(p, S.rational) for p in S.points[k]]
    d = [q - p for p, q in zip(col[0], col[-1])]
    dd = sum((c * c for c in d), fmpq(0))
    if dd == 0:
        return None
    s = [sum(((q - p) * c for p, q, c in zip(col[0], pt, d)), fmpq(0)) / dd for pt in col]
    if any(not x < y for x, y in zip(s, s[1:])):
        return None
    return s


def _cartesian(p: Sequence[fmpq], rational: bool) -> list[fmpq]:
    return [x / p[0] for x in p[1:]] if rational else list(p)


def ruled_surface(S: BSplineSurface, speeds: Sequence[fmpq]) -> BSplineSurface:
    """R^ with Q_ij = (1 - s_j) P_i0 + s_j P_in (homogeneous for rational S), in S's basis."""
    rows = []
    for row in S.points:
        A, B = row[0], row[-1]
        rows.append([[(1 - s) * a + s * b for a, b in zip(A, B)] for s in speeds])
    return BSplineSurface.from_knot_vectors(S.knots_u, S.knots_v, rows, S.rational)


def deviation_bound_sq(S: BSplineSurface, R: BSplineSurface) -> fmpq:
    """The bound (5.5) squared, exactly: max_ij ||P_ij - Q_ij||^2 for polynomial surfaces on the same basis; for
    rational ones max over Bezier patches of max ||X_S W_R - X_R W_S||^2 / (min W_S W_R)^2 (common
    denominator, positive weights)."""
    if not S.rational:
        best = fmpq(0)
        for rs, rr in zip(S.points, R.points):
            for p, q in zip(rs, rr):
                d = sum(((x - y) * (x - y) for x, y in zip(p, q)), fmpq(0))
                if d > best:
                    best = d
        return best
    return _rational_bound_sq(S, R)


def _scalar(S: BSplineSurface, c: int) -> BSplineSurface:
    return BSplineSurface.from_knot_vectors(
        S.knots_u, S.knots_v, [[[p[c]] for p in row] for row in S.points], rational=False
    )


def _rational_bound_sq(S: BSplineSurface, R: BSplineSurface) -> fmpq:
    cs = [[P for _d, P in _scalar(S, c).bezier_patches()] for c in range(4)]
    cr = [[P for _d, P in _scalar(R, c).bezier_patches()] for c in range(4)]
    best = fmpq(0)
    for k in range(len(cs[0])):
        ws, wr = cs[0][k], cr[0][k]
        den = [x[0] for row in (ws * wr).points for x in row]
        low = min(den)
        if low <= 0:  # pragma: no cover - positive weights give positive product coefficients
            raise DegenerateConfigurationError("a weight product is not positive: the bound (5.5) is undefined")
        nums = [(cs[c][k] * wr - cr[c][k] * ws).points for c in range(1, 4)]
        top = fmpq(0)
        for i in range(len(nums[0])):
            for j in range(len(nums[0][0])):
                v = sum((n[i][j][0] * n[i][j][0] for n in nums), fmpq(0))
                top = max(top, v)
        best = max(best, top / (low * low))
    return best


def best_ruled(S: BSplineSurface, speed: str = "best") -> tuple[BSplineSurface, fmpq, str]:
    """(R^, bound_sq, label) for one piece: Greville speeds, the projection of one column, or the best of
    Greville and up to :data:`MAX_COLUMNS` columns (ties keep Greville)."""
    if speed not in SPEEDS:
        raise InputError(f"--speed: one of {', '.join(SPEEDS)}, got {speed!r:.40}")
    cands: list[tuple[list[fmpq], str]] = []
    if speed in ("best", "greville"):
        cands.append((greville_speeds(S), "greville"))
    if speed in ("best", "projection"):
        nu = len(S.points)
        cols = sorted({round(i * (nu - 1) / max(1, min(nu, MAX_COLUMNS) - 1)) for i in range(min(nu, MAX_COLUMNS))})
        if S.rational:
            cols = [nu // 2]
        if speed == "projection":
            mid = nu // 2
            cols = sorted(cols, key=lambda c: abs(c - mid))[:1] + [c for c in cols if c != mid]
        for c in cols:
            s = projection_speeds(S, c)
            if s is not None:
                cands.append((s, f"projection of column {c}"))
                if speed == "projection":
                    break
        if speed == "projection" and len(cands) == 0:
            cands.append((greville_speeds(S), "greville (no column gives increasing speeds)"))
    best = None
    for s, label in cands:
        R = ruled_surface(S, s)
        b = deviation_bound_sq(S, R)
        if best is None or b < best[1]:
            best = (R, b, label)
    assert best is not None
    return best


# -- Lemma 5.1 ------------------------------------------------------------------------------------------------------
def _power_pieces(C: BSplineCurve) -> list[list[fmpq_poly]]:
    """Per Bezier span of C, its homogeneous coordinates as fmpq_poly in the span's local parameter."""
    from symgeom.exact.bernstein import bernstein_to_power

    comps = C.components()
    per = [[fmpq_poly(bernstein_to_power([p[0] for p in P.points])) for _a, _b, P in c.bezier_pieces()] for c in comps]
    return [[per[c][k] for c in range(len(comps))] for k in range(len(per[0]))]


def _det3(a, b, c):
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])


def _det4(rows):
    out = fmpq_poly(0)
    for j in range(4):
        minor = [[r[c] for c in range(4) if c != j] for r in rows[1:]]
        term = rows[0][j] * _det3(*minor)
        out = out + term if j % 2 == 0 else out - term
    return out


def sigma_pieces(rail1: BSplineCurve, rail2: BSplineCurve) -> list[fmpq_poly]:
    """Lemma 5.1 as the exact univariate identity: per u span, sigma^(u) = det(C1', C2 - C1, C2' - C1')
    (= <(R_u x R_v), R_uv> of R = C1 (1 - v) + C2 v, independent of v); for rational rails the projective form
    det(H1, H2, H1', H2') of the homogeneous rails (local span parameter, so only its zero set is meaningful)."""
    if rail1.knots != rail2.knots or rail1.rational != rail2.rational:
        raise InputError("the rails need the same knots")
    out = []
    for h1, h2 in zip(_power_pieces(rail1), _power_pieces(rail2)):
        if rail1.rational:
            out.append(_det4([h1, h2, [p.derivative() for p in h1], [p.derivative() for p in h2]]))
        else:
            d1 = [p.derivative() for p in h1]
            out.append(_det3(d1, [q - p for p, q in zip(h1, h2)], [q.derivative() - p for p, q in zip(d1, h2)]))
    return out


def is_developable(rail1: BSplineCurve, rail2: BSplineCurve) -> bool:
    """True iff the ruled surface between the rails is developable (Lemma 5.1: sigma^ == 0 on every span).

    >>> C1 = BSplineCurve(2, [0, 0, 0, 1, 1, 1], [[1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> C2 = BSplineCurve(2, [0, 0, 0, 1, 1, 1], [[2, 0, 1], [2, 2, 1], [0, 2, 1]])  # a cone piece (apex (0, 0, -1))
    >>> D1 = BSplineCurve(1, [0, 0, 1, 1], [[0, 0, 0], [1, 0, 0]])
    >>> D2 = BSplineCurve(1, [0, 0, 1, 1], [[0, 1, 0], [1, 1, 1]])  # a hyperbolic paraboloid: twisted
    >>> is_developable(C1, C2), is_developable(D1, D2)
    (True, False)
    """
    return all(s == 0 for s in sigma_pieces(rail1, rail2))


# -- the greedy split location (sec. 5.3.2) -------------------------------------------------------------------------
def kappa_v_profile(S: BSplineSurface, samples: int = GRID) -> tuple[list[fmpq], list[float]]:
    """(v_k, max over u of (kappa_n^v)^2 at v_k) for v_k = v_a + (v_b - v_a) k / samples, k = 1 .. samples - 1,
    with (kappa_n^v)^2 = <n^, S_vv>^2 / (||n^||^2 <S_v, S_v>^2), n^ = S_u x S_v (5.7) in floats by central
    differences (a heuristic: it only chooses where to split)."""
    import numpy as np

    (u0, u1), (v0, v1) = S.domain
    fu0, fu1, fv0, fv1 = float(u0), float(u1), float(v0), float(v1)
    nu = samples + 1
    us = fu0 + (fu1 - fu0) * (np.arange(nu) + 0.5) / nu
    ks = list(range(1, samples))
    vs = np.array([fv0 + (fv1 - fv0) * k / samples for k in ks])
    hv = (fv1 - fv0) / (4 * samples)
    hu = (fu1 - fu0) / (4 * nu)
    P = S.evaluate_grid(us, vs)
    Pvp, Pvm = S.evaluate_grid(us, vs + hv), S.evaluate_grid(us, vs - hv)
    Pup, Pum = S.evaluate_grid(us + hu, vs), S.evaluate_grid(us - hu, vs)
    Sv = (Pvp - Pvm) / (2 * hv)
    Svv = (Pvp - 2 * P + Pvm) / (hv * hv)
    Su = (Pup - Pum) / (2 * hu)
    n = np.cross(Su, Sv)
    nn = np.einsum("ijk,ijk->ij", n, n)
    g22 = np.einsum("ijk,ijk->ij", Sv, Sv)
    l22 = np.einsum("ijk,ijk->ij", n, Svv)
    with np.errstate(divide="ignore", invalid="ignore"):
        k2 = np.where((nn > 0) & (g22 > 0), l22 * l22 / (nn * g22 * g22), 0.0)
    k2 = np.nan_to_num(k2, nan=0.0, posinf=0.0)
    prof = k2.max(axis=0)
    return [v0 + (v1 - v0) * fmpq(k, samples) for k in ks], [float(x) for x in prof]


def split_location(S: BSplineSurface, split: str = "curvature") -> tuple[fmpq, str]:
    """Where to cut a piece that misses the tolerance: the largest interior local maximum of the curvature
    profile (at k / GRID with 4 <= k <= GRID - 4, so no piece is thinner than 1/8 of its parent), else, or when the
    profile is nearly constant (:data:`FLAT_PROFILE`), the midpoint (also for ``split='midpoint'``, the
    pseudo-code's halving)."""
    a, b = S.knots_v.domain
    mid = (a + b) / 2
    if split == "midpoint":
        return mid, "midpoint"
    if split != "curvature":
        raise InputError(f"--split: one of {', '.join(SPLITS)}, got {split!r:.40}")
    vs, prof = kappa_v_profile(S)
    lo, hi = 3, len(prof) - 4  # indices of k = 4 .. GRID - 4
    best = None
    for i in range(lo, hi + 1):
        if prof[i] > prof[i - 1] and prof[i] >= prof[i + 1] and prof[i] > 0:
            if best is None or prof[i] > prof[best]:
                best = i
    if best is None:
        return mid, "midpoint (no interior maximum of kappa_n^v)"
    if prof[best] <= FLAT_PROFILE * min(prof):
        return mid, "midpoint (kappa_n^v nearly constant in v)"
    return vs[best], "maximum of kappa_n^v"


# -- Alg. 5.2 ----------------------------------------------------------------------------------------------------------
def make_piece(S: BSplineSurface, speed: str = "best") -> RuledPiece:
    """The ruled piece of a (sub)surface: R^, its exact bound (5.5) and Lemma 5.1."""
    R, b, label = best_ruled(S, speed)
    a0, a1 = S.knots_v.domain
    r1, r2 = S.isocurve("v", a0), S.isocurve("v", a1)
    sig = sigma_pieces(r1, r2)
    deg = max((s.degree() for s in sig), default=-1)
    return RuledPiece(a0, a1, S, R, r1, r2, b, label, deg < 0, deg)


def ruled_approximation(
    surface: Any,
    tolerance: Any,
    direction: str = "u",
    split: str = "curvature",
    speed: str = "best",
    max_pieces: int = 64,
) -> RuledApproximation:
    """Alg. 5.2 (RuledSrfApproximation): pieces whose exact bound (5.5) is <= ``tolerance`` (the pseudo-code's
    strict < relaxed to <=), splitting the worst piece first; pre-split at the C^1 breaks in v. At most
    ``max_pieces`` pieces: when that many do not meet the tolerance, ``tolerance_met`` is False."""
    tol = to_rational(tolerance, "--tolerance")
    if tol <= 0:
        raise InputError("--tolerance: must be positive")
    if not isinstance(max_pieces, int) or not 1 <= max_pieces <= 4096:
        raise InputError("--max-pieces: a whole number from 1 to 4096")
    if split not in SPLITS:
        raise InputError(f"--split: one of {', '.join(SPLITS)}, got {split!r:.40}")
    if speed not in SPEEDS:
        raise InputError(f"--speed: one of {', '.join(SPEEDS)}, got {speed!r:.40}")
    W = working_surface(surface, direction)
    tol2 = tol * tol
    splits: list[tuple[fmpq, str]] = []
    parts = [W]
    for x in c1_breaks(W)[: max_pieces - 1]:
        left, right = split_v(parts[-1], x)
        parts[-1:] = [left, right]
        splits.append((x, "C1 discontinuity in v"))
    heap: list[tuple[fmpq, int, RuledPiece]] = []
    counter = 0
    for P in parts:
        pc = make_piece(P, speed)
        heapq.heappush(heap, (-pc.bound_sq, counter, pc))
        counter += 1
    while heap:
        neg, _, pc = heap[0]
        if -neg <= tol2 or len(heap) >= max_pieces:
            break
        heapq.heappop(heap)
        x, why = split_location(pc.surface, split)
        splits.append((x, why))
        for half in split_v(pc.surface, x):
            h = make_piece(half, speed)
            heapq.heappush(heap, (-h.bound_sq, counter, h))
            counter += 1
    pieces = sorted((p for _n, _c, p in heap), key=lambda p: p.start)
    met = all(p.bound_sq <= tol2 for p in pieces)
    return RuledApproximation(W, direction, tol, pieces, sorted(splits), met, max_pieces)


__all__ = [
    "RuledApproximation",
    "RuledPiece",
    "best_ruled",
    "c1_breaks",
    "deviation_bound_sq",
    "greville_speeds",
    "is_developable",
    "kappa_v_profile",
    "make_piece",
    "projection_speeds",
    "ruled_approximation",
    "ruled_surface",
    "sigma_pieces",
    "split_location",
    "split_v",
    "sqrt_upper",
    "working_surface",
]
