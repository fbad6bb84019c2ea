"""Certified scallop height between two adjacent ball-end passes (Elber 1992, sec. 5.2, Def. 5.1 tightened).

**Definition** (the machining contract, used by the tests and the checker alike). For a surface point
p = S(t, v) with unit normal n oriented to the +z side (n_z > 0, 3-axis milling), the scallop height h(p) is the
smallest s >= 0 such that p + s n lies in the closed union of the tool balls. The ball of a pass at the contact
point q = S(t, v_k) is centred at c(q) = q + R n(q) with radius R - slack (``slack`` >= 0 absorbs the toolpath's
deviation from the ideal centre curve).

**Certificate** (:func:`scallop_bound`). Between the passes at v_1 < v_2, only the two balls at the *same* pass
parameter t are used (fewer balls: a larger h, still an upper bound). For one ball (c, r), with d = c - p,
b = <n, d> and q = |d|^2 - r^2, the entry distance along the ray is h = q / (b + sqrt(b^2 - q)) when q > 0
(the stable form of b - sqrt(b^2 - q)), and 0 when q <= 0 (p is inside). Since min(h_1, h_2) <= l h_1 +
(1 - l) h_2 for every l in [0, 1], the bound on a box B of the strip is the mean-value form

    sup_B h <= max(0, g(m) + sum_j |dg/dx_j (B)| r_j),   g = l h_1 + (1 - l) h_2,

with g(m) at the box centre and the gradient over the whole box in ball arithmetic (python-flint ``arb``,
outward rounding); l is 0, 1 or the value that cancels the cross-pass slope at the centre (the crest of the
scallop, where neither ball alone is tight). Boxes are split (in t and v, always at knot lines first) until
their bound is <= the target or the box budget is spent. Polynomials are Taylor-shifted to each box centre
before the ball evaluation, so the enclosures of the derivatives widen with the box, not with the coordinates.
With a target, a float screen (the two-ball height sampled along the strip) first sends stretches sampled at
or above 90 % of the target straight to a middle pass: that only ever adds passes, it never certifies.
Everything the certificate uses is exact or arb: the control points are rationals, the power-basis
coefficients exact; the only floats are the screen, the first box sizes and the weight l (any l in [0, 1] is
valid), none of which can make a bound wrong.

**Estimate** (:func:`stepover_estimate`, :func:`scallop_estimate`): the classical h ~ s^2/8 (1/R + kappa) for
stepover s on a surface of normal curvature kappa across the passes (kappa > 0 convex); used only to seed and
explain, never as the certificate.

>>> from flint import fmpq
>>> scallop_estimate(fmpq(1), fmpq(3), 0) == fmpq(1, 24)
True
>>> stepover_estimate(fmpq(1, 24), fmpq(3), 0)
1.0
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from flint import arb, fmpq, fmpq_poly

from symgeom.errors import InputError
from symgeom.exact.bernstein import bernstein_to_power
from symgeom.exact.coerce import to_rational


class Pass(Protocol):
    """What :func:`scallop_bound` reads of a pass (:class:`symgeom.machining.isocurves.Isocurve` has it)."""

    level: Any
    direction: str


# ----------------------------------------------------------------------------------------------------------
# the surface as exact power-basis pieces, oriented so that passes run along the first parameter
# ----------------------------------------------------------------------------------------------------------


def _power_2d(net: list, ncoords: int) -> list[list[list[fmpq]]]:
    """Power-basis coefficients a[c][k][l] (s^k w^l) of every homogeneous coordinate of a Bezier net."""
    m, n = len(net) - 1, len(net[0]) - 1
    out = []
    for c in range(ncoords):
        rows = [bernstein_to_power([fmpq(net[i][j][c]) for j in range(n + 1)]) for i in range(m + 1)]
        cols = [bernstein_to_power([rows[i][l] for i in range(m + 1)]) for l in range(n + 1)]
        out.append([[cols[l][k] for l in range(n + 1)] for k in range(m + 1)])
    return out


def _find_span(breaks: Sequence[fmpq], x: fmpq, upper: bool) -> int:
    """Index i with breaks[i] <= x <= breaks[i + 1]; on a break point the span above (``upper``) or below."""
    last = len(breaks) - 2
    for i in range(last + 1):
        if breaks[i] <= x < breaks[i + 1]:
            if upper or x != breaks[i] or i == 0:
                return i
            return i - 1
    return last


class PatchGrid:
    """The Bezier pieces of a surface in exact power form, with passes along the first parameter t and levels in
    the second, v (for passes along v the surface is transposed first). ``tb`` / ``vb`` are the knot break
    points; ``coeffs[i][j][c][k][l]`` the coefficient of s^k w^l of homogeneous coordinate c (weight first when
    ``rational``) on the cell [tb[i], tb[i+1]] x [vb[j], vb[j+1]], with s, w the local parameters in [0, 1].

    >>> from symgeom.bezier import BezierSurface
    >>> G = PatchGrid(BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]), "u")
    >>> G.tb, [str(p) for p in G.curve(fmpq(1, 2), 0)]
    ([0, 1], ['x', '1/2', '1/2*x'])
    """

    def __init__(self, surface: Any, direction: str = "u"):
        from symgeom.analysis.offset_surface import as_bspline_surface

        S = as_bspline_surface(surface)
        if direction not in ("u", "v"):
            raise InputError(f"direction must be 'u' or 'v', got {direction!r}")
        if S.dimension != 3:
            raise InputError(f"machining needs a surface in 3-space, got dimension {S.dimension}")
        self.surface = S
        self.direction = direction
        T = S if direction == "u" else S.transpose()
        self.rational = T.rational
        self.ncoords = T.ncoords
        self.degree = T.degree
        self.tb = T.knots_u.breakpoints()
        self.vb = T.knots_v.breakpoints()
        cells = {}
        for (u0, _u1, v0, _v1), P in T.bezier_patches():
            if not P.field.is_rational:
                raise InputError("machining needs control points with rational coordinates")
            cells[(self.tb.index(u0), self.vb.index(v0))] = _power_2d(P.control_net(), self.ncoords)
        self.coeffs = [[cells[(i, j)] for j in range(len(self.vb) - 1)] for i in range(len(self.tb) - 1)]
        if self.rational:
            weights = [p[0] for row in T.points for p in row]
            if any(w <= 0 for w in weights):
                raise InputError("rational surfaces need positive weights for machining")
        self._curves: dict = {}
        self._arb: dict = {}
        self._float: dict = {}

    @property
    def t_domain(self) -> tuple[fmpq, fmpq]:
        return self.tb[0], self.tb[-1]

    @property
    def v_domain(self) -> tuple[fmpq, fmpq]:
        return self.vb[0], self.vb[-1]

    def local_v(self, level: fmpq, upper: bool = True) -> tuple[int, fmpq]:
        j = _find_span(self.vb, level, upper)
        return j, (level - self.vb[j]) / (self.vb[j + 1] - self.vb[j])

    def curve(self, level: fmpq, i: int, upper: bool = True) -> list[fmpq_poly]:
        """The homogeneous coordinates of the pass S(., level) on t-span i, as polynomials in the local s."""
        key = (level, i, upper)
        got = self._curves.get(key)
        if got is None:
            j, w = self.local_v(level, upper)
            got = []
            for a in self.coeffs[i][j]:
                got.append(fmpq_poly([_horner(row, w) for row in a]))
            self._curves[key] = got
        return got

    def span_pieces(self, t0: fmpq, t1: fmpq) -> list[tuple[int, fmpq, fmpq]]:
        """The t-spans meeting [t0, t1]: (span index, local s0, local s1)."""
        out = []
        for i in range(len(self.tb) - 1):
            a, b = self.tb[i], self.tb[i + 1]
            lo, hi = max(a, t0), min(b, t1)
            if lo < hi:
                out.append((i, (lo - a) / (b - a), (hi - a) / (b - a)))
        return out

    def to_global(self, i: int, s: fmpq) -> fmpq:
        a, b = self.tb[i], self.tb[i + 1]
        return a + s * (b - a)

    def arb_coeffs(self, i: int, j: int) -> list:
        got = self._arb.get((i, j))
        if got is None:
            got = [[[arb(x) for x in row] for row in a] for a in self.coeffs[i][j]]
            self._arb[(i, j)] = got
        return got


def _horner(coeffs: Sequence[Any], x: Any) -> Any:
    acc = coeffs[-1]
    for c in reversed(coeffs[:-1]):
        acc = acc * x + c
    return acc


# ----------------------------------------------------------------------------------------------------------
# the curvature estimate (seed only)
# ----------------------------------------------------------------------------------------------------------


def scallop_estimate(stepover: Any, tool_radius: Any, curvature: Any = 0) -> fmpq:
    """The classical estimate h ~ s^2 / 8 (1/R + kappa) of the scallop between ball-end passes at stepover s on
    a surface of normal curvature kappa across the passes (kappa > 0 convex, < 0 concave); exact for s -> 0.
    Not a certificate (:func:`scallop_bound` is).

    >>> scallop_estimate(1, 3, "1/3")
    1/12
    """
    s, R, k = to_rational(stepover, "stepover"), to_rational(tool_radius, "tool radius"), to_rational(curvature)
    if R <= 0:
        raise InputError("the tool radius must be positive")
    return s * s / 8 * (1 / R + k)


def stepover_estimate(height: Any, tool_radius: Any, curvature: Any = 0) -> float:
    """The stepover s with s^2/8 (1/R + kappa) = height (a float seed; infinite where 1/R + kappa <= 0).

    >>> round(stepover_estimate("1/20", 3), 4)
    1.0954
    """
    h, R, k = to_rational(height, "height"), to_rational(tool_radius, "tool radius"), to_rational(curvature)
    if h <= 0 or R <= 0:
        raise InputError("height and tool radius must be positive")
    c = 1 / R + k
    if c <= 0:
        return math.inf
    return math.sqrt(8 * float(h) / float(c))


# ----------------------------------------------------------------------------------------------------------
# the certified bound
# ----------------------------------------------------------------------------------------------------------


class BoxBudget:
    """The interval boxes one run may spend over all its strips (sizes are bounded before big work: a scallop
    height too small for the surface ends with :class:`~symgeom.errors.InputError`, not with an endless run).

    >>> b = BoxBudget(2, "--scallop: too small")
    >>> b.spend(); b.spend(); b.left
    0
    """

    def __init__(self, most: int, message: str) -> None:
        self.most, self.left, self.message = most, most, message

    def spend(self) -> None:
        """Take one box; refuse when none is left."""
        self.left -= 1
        if self.left < 0:
            raise InputError(self.message)


@dataclass(frozen=True)
class StripPiece:
    """A stretch [start, end] (pass parameter) of a strip with its certified scallop bound (None: not
    certified, e.g. box budget spent, the normal not on the +z side, or a ray missing both balls)."""

    start: fmpq
    end: fmpq
    bound: fmpq | None
    reason: str = ""

    @property
    def wall(self) -> bool:
        """Is the normal, at the centre of some box of this stretch, not certainly on the +z side (a wall, an
        undercut or a singular point: no 3-axis pass can certify it, and halving the passes would not help)?"""
        return self.reason == WALL


WALL = "the normal is not certainly on the +z side"


def scallop_bound(
    surface: Any,
    lower: Pass,
    upper: Pass,
    start: Any,
    end: Any,
    tool_radius: Any,
    slack: Any = 0,
    *,
    target: Any = None,
    max_boxes: int = 20000,
) -> fmpq | None:
    """A certified upper bound (exact rational) of the scallop height on the strip between the passes ``lower``
    and ``upper`` over the pass parameters [start, end], for a ball of radius ``tool_radius`` less ``slack``
    (module docstring); None when it cannot be certified within ``max_boxes`` boxes (or the normal is not on the
    +z side somewhere). With ``target``, boxes are split only until their bound is <= target.

    >>> from symgeom.bezier import BezierSurface
    >>> from symgeom.machining.isocurves import Isocurve
    >>> P = BezierSurface([[[0, 0, 0], [0, 2, 0]], [[4, 0, 0], [4, 2, 0]]])  # the plane z = 0, 4 x 2
    >>> b = scallop_bound(P, Isocurve(0, 0, 1, "u"), Isocurve(fmpq(1, 2), 0, 1, "u"), 0, 1, 3, target="1/20")
    >>> 3 - math.sqrt(9 - 1 / 4) <= float(b) <= 1 / 20   # closed form for a stepover of 1: R - sqrt(R^2 - 1/4)
    True
    """
    if lower.direction != upper.direction:
        raise InputError("the two passes must run in the same direction")
    G = surface if isinstance(surface, PatchGrid) else PatchGrid(surface, lower.direction)
    pieces = strip_pieces(
        G,
        to_rational(lower.level),
        to_rational(upper.level),
        to_rational(start),
        to_rational(end),
        tool_radius,
        slack,
        target=target,
        max_boxes=max_boxes,
    )
    worst = fmpq(0)
    for p in pieces:
        if p.bound is None:
            return None
        worst = max(worst, p.bound)
    return worst


def strip_pieces(
    G: PatchGrid,
    v1: fmpq,
    v2: fmpq,
    t0: fmpq,
    t1: fmpq,
    tool_radius: Any,
    slack: Any = 0,
    *,
    target: Any = None,
    max_boxes: int = 20000,
    budget: BoxBudget | None = None,
) -> list[StripPiece]:
    """The strip between the passes at v1 < v2 over [t0, t1] in stretches with their certified bounds: one
    stretch per final t-column of boxes (merged where all certify), so that a caller can refine only where the
    bound is too large (Alg. 5.1's subdivision at the pass parameter)."""
    R = to_rational(tool_radius, "tool radius")
    sl = to_rational(slack, "slack")
    if R <= 0:
        raise InputError("the tool radius must be positive")
    if sl < 0 or sl >= R:
        raise InputError("slack must be >= 0 and below the tool radius")
    if not v1 < v2:
        raise InputError("the lower pass must have the smaller level")
    H = None if target is None else to_rational(target, "target")
    return certify(G, v1, v2, t0, t1, R, sl, H, max_boxes, budget)


# ----------------------------------------------------------------------------------------------------------
# ball arithmetic on the pieces
# ----------------------------------------------------------------------------------------------------------


def _horner2(c: Sequence[Any], x: Any) -> tuple[Any, Any, Any]:
    """p(x), p'(x), p''(x) of sum c_k x^k by Horner's scheme (valid enclosures for ball arguments)."""
    p = c[-1]
    d1 = d2 = 0
    for a in reversed(c[:-1]):
        d2 = d2 * x + d1
        d1 = d1 * x + p
        p = p * x + a
    return p, d1, 2 * d2


def _horner1(c: Sequence[Any], x: Any) -> tuple[Any, Any]:
    p = c[-1]
    d1 = 0
    for a in reversed(c[:-1]):
        d1 = d1 * x + p
        p = p * x + a
    return p, d1


def _shift(c: Sequence[Any], x0: Any) -> list:
    """Coefficients of p(x0 + e) in e from those of p(x) (Taylor shift, repeated Horner)."""
    c = list(c)
    n = len(c)
    for i in range(n - 1):
        for j in range(n - 2, i - 1, -1):
            c[j] = c[j] + x0 * c[j + 1]
    return c


def _shift_s(a: list, s0: Any) -> list:
    """Per coordinate, the coefficients [k][l] of F(s0 + e, w) in e^k w^l."""
    out = []
    for coord in a:
        cols = [_shift([coord[k][l] for k in range(len(coord))], s0) for l in range(len(coord[0]))]
        out.append([[cols[l][k] for l in range(len(cols))] for k in range(len(coord))])
    return out


def _shift_w(a: list, w0: Any) -> list:
    return [[_shift(row, w0) for row in coord] for coord in a]


def _thin_jet(shifted: list) -> list[tuple]:
    """(F, F_s, F_w, ...) at the expansion point from centred coefficients (first order only)."""
    out = []
    for co in shifted:
        F = co[0][0]
        Fs = co[1][0] if len(co) > 1 else arb(0)
        Fw = co[0][1] if len(co[0]) > 1 else arb(0)
        out.append((F, Fs, Fw, None, None, None))
    return out


def _homogeneous_jet(a: list, S: arb, W: arb) -> list[tuple]:
    """Per homogeneous coordinate: (F, F_s, F_w, F_ss, F_sw, F_ww) at the ball point (S, W)."""
    out = []
    for coord in a:
        g0, g1, g2 = [], [], []
        for row in coord:
            x, y, z = _horner2(row, W)
            g0.append(x)
            g1.append(y)
            g2.append(z)
        F, Fs, Fss = _horner2(g0, S)
        Fw, Fsw = _horner1(g1, S)
        Fww = _horner(g2, S)
        out.append((F, Fs, Fw, Fss, Fsw, Fww))
    return out


def _level_coeffs(G: PatchGrid, i: int, j: int, w: fmpq) -> list:
    """Univariate (in s) arb coefficients of F and F_w at the fixed local level w on cell (i, j)."""
    key = ("level", i, j, w.p, w.q)
    got = G._arb.get(key)
    if got is None:
        got = []
        for coord in G.coeffs[i][j]:
            f0 = [arb(_horner(row, w)) for row in coord]
            f1 = [arb(_horner([k * x for k, x in enumerate(row)][1:] or [fmpq(0)], w)) for row in coord]
            got.append((f0, f1))
        G._arb[key] = got
    return got


def _shift_level(coeffs: list, s0: Any) -> list:
    return [(_shift(f0, s0), _shift(f1, s0)) for f0, f1 in coeffs]


def _level_jet(coeffs: list, S: arb) -> list[tuple]:
    """Per homogeneous coordinate: (F, F_s, F_w, F_ss, F_sw) on a pass at the ball S of pass parameters."""
    out = []
    for f0, f1 in coeffs:
        F, Fs, Fss = _horner2(f0, S)
        Fw, Fsw = _horner1(f1, S)
        out.append((F, Fs, Fw, Fss, Fsw, None))
    return out


def _cartesian(jet: list[tuple], rational: bool, second: bool) -> tuple:
    """(P, P_s, P_w, P_ss, P_sw, P_ww) as 3-vectors from a homogeneous jet (quotient rule for rational)."""
    if not rational:
        out = [[c[k] for c in jet] if (second or k < 3) else None for k in range(6)]
        if jet[0][5] is None:
            out[5] = None
        return tuple(out)
    w = jet[0]
    X = jet[1:]
    P = [x[0] / w[0] for x in X]
    Ps = [(x[1] - p * w[1]) / w[0] for x, p in zip(X, P)]
    Pw = [(x[2] - p * w[2]) / w[0] for x, p in zip(X, P)]
    if not second:
        return P, Ps, Pw, None, None, None
    Pss = [(x[3] - 2 * ps * w[1] - p * w[3]) / w[0] for x, p, ps in zip(X, P, Ps)]
    Psw = [(x[4] - ps * w[2] - pw * w[1] - p * w[4]) / w[0] for x, p, ps, pw in zip(X, P, Ps, Pw)]
    Pww = None
    if w[5] is not None:
        Pww = [(x[5] - 2 * pw * w[2] - p * w[5]) / w[0] for x, p, pw in zip(X, P, Pw)]
    return P, Ps, Pw, Pss, Psw, Pww


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _unit_normal(Ps, Pw):
    """(sigma n, |N|, N) with N = P_s x P_w and n oriented to +z; None when N_z's sign is not certain."""
    N = _cross(Ps, Pw)
    if N[2] > 0:
        sg = 1
    elif N[2] < 0:
        sg = -1
    else:
        return None
    L = _dot(N, N).sqrt()
    return [sg * x / L for x in N], L, sg


def _normal_derivative(n, L, sg, dN):
    """d n = sigma (dN - <n, dN> n) / |N| (n already oriented: sigma n = N / |N|)."""
    k = _dot(n, dN)
    return [(sg * x - k * y) / L for x, y in zip(dN, n)]


def _point_and_normal(jet, rational, second):
    P, Ps, Pw, Pss, Psw, Pww = _cartesian(jet, rational, second)
    un = _unit_normal(Ps, Pw)
    if un is None:
        return None
    n, L, sg = un
    if not second:
        return P, n, None, None, Ps, Pw
    dNs = [a + b for a, b in zip(_cross(Pss, Pw), _cross(Ps, Psw))]
    ns = _normal_derivative(n, L, sg, dNs)
    nw = None
    if Pww is not None:
        dNw = [a + b for a, b in zip(_cross(Psw, Pw), _cross(Ps, Pww))]
        nw = _normal_derivative(n, L, sg, dNw)
    return P, n, ns, nw, Ps, Pw


def _entry(n, d, r2):
    """(f, b, q, root, D) for a ball with centre c = p + d and radius r: f = q / D with q = |d|^2 - r^2,
    b = <n, d>, D = b + sqrt(b^2 - q); None unless b^2 - q > 0 and D > 0 are certain (then f is the entry
    distance along n, <= 0 when p is inside the ball)."""
    b = _dot(n, d)
    q = _dot(d, d) - r2
    disc = b * b - q
    if not disc > 0:
        return None
    root = disc.sqrt()
    D = b + root
    if not D > 0:
        return None
    return q / D, b, q, root, D


def _misses(n, d, r2) -> bool:
    """Is it certain that the ray p + s n, s >= 0, misses the ball (p outside, ball behind or beside)?"""
    b = _dot(n, d)
    q = _dot(d, d) - r2
    return bool(q > 0 and (b * b - q < 0 or b < 0))


def _entry_gradient(e, n, d, dds, ddw, ns, nw):
    """(df/ds, df/dw) of the entry distance f from the derivatives of d = c - p and of n."""
    _f, b, q, root, D = e
    out = []
    for dd, dn in ((dds, ns), (ddw, nw)):
        dq = 2 * _dot(d, dd)
        db = _dot(dn, d) + _dot(n, dd)
        ddisc = 2 * b * db - dq
        dD = db + ddisc / (2 * root)
        out.append((dq * D - q * dD) / (D * D))
    return out


def _upper_fmpq(x: arb) -> fmpq:
    """An exact rational >= every point of the ball x (rounded up to a multiple of 2^-40)."""
    m, e = x.mid().man_exp()
    rm, re = x.rad().man_exp()
    up = fmpq(int(m)) * (fmpq(2) ** int(e) if e >= 0 else fmpq(1, 2 ** int(-e)))
    up += fmpq(int(rm)) * (fmpq(2) ** int(re) if re >= 0 else fmpq(1, 2 ** int(-re)))
    scale = 2**40
    num = up * scale
    return fmpq(-((-num.p) // num.q), scale)


@dataclass
class _Box:
    i: int
    j: int
    s0: fmpq
    s1: fmpq
    w0: fmpq
    w1: fmpq
    bound: fmpq | None = None
    centre: fmpq | None = None
    two_ball: Any = None
    hopeless: bool = False
    split: str = "s"
    reason: str = ""


class _Strip:
    """The strip between the passes at v1 < v2 of a :class:`PatchGrid`, bounded box by box."""

    def __init__(self, G: PatchGrid, v1: fmpq, v2: fmpq, R: fmpq, slack: fmpq, H: fmpq | None = None):
        self.G = G
        self.H = None if H is None else arb(H)
        self._centres: dict = {}
        self._columns: dict = {}
        self.j1, self.w1 = G.local_v(v1, upper=True)
        self.j2, self.w2 = G.local_v(v2, upper=False)
        self.R = arb(R)
        r = arb(R - slack)
        self.r2 = r * r

    def centre(self, i: int, k: int, s0: fmpq, s1: fmpq, second: bool):
        """(c, dc/ds) of the ball of pass k (0 lower, 1 upper) on t-span i: at the centre of [s0, s1] (thin),
        or over all of it (``second``); cached, since the boxes of one column share them."""
        key = (i, k, s0.p, s0.q, s1.p, s1.q)
        both = self._centres.get(key)
        if both is None:
            G = self.G
            j, w = (self.j1, self.w1) if k == 0 else (self.j2, self.w2)
            sh = _shift_level(_level_coeffs(G, i, j, w), arb((s0 + s1) / 2))
            thin = [(f0[0], f0[1] if len(f0) > 1 else arb(0), f1[0], None, None, None) for f0, f1 in sh]
            wide = _level_jet(sh, arb(0, (s1 - s0) / 2))
            both = []
            for jet, sec in ((thin, False), (wide, True)):
                pn = _point_and_normal(jet, G.rational, sec)
                if pn is None:
                    both.append(None)
                    continue
                P, n, ns, _nw, Ps, _Pw = pn
                c = [x + self.R * y for x, y in zip(P, n)]
                cs = [x + self.R * y for x, y in zip(Ps, ns)] if sec else None
                both.append((c, cs))
            self._centres[key] = both
        return both[1] if second else both[0]

    def bound(self, box: _Box) -> None:
        """Set box.bound (exact rational or None), box.hopeless (no subdivision can reach the target) and
        the preferred split direction.

        At the centre m everything is a thin ball. Over the box B, d = c - p and n are enclosed by their own
        mean-value forms, d(B) = d(m) + (c_s - p_s)(B) [-r_s, r_s] - p_w(B) [-r_w, r_w] (c and p move together
        with t: evaluating them apart would lose that), and likewise n(B); the gradient of the entry distance
        over B uses those enclosures."""
        G = self.G
        a = G.arb_coeffs(box.i, box.j)
        sm, wm = (box.s0 + box.s1) / 2, (box.w0 + box.w1) / 2
        Sm, Wm = arb(sm), arb(wm)
        rs, rw = arb((box.s1 - box.s0) / 2), arb((box.w1 - box.w0) / 2)
        Es, Ew = arb(0, rs), arb(0, rw)
        box.split = "s" if box.s1 - box.s0 >= box.w1 - box.w0 else "w"
        key = (box.i, box.j, sm.p, sm.q)
        col = self._columns.get(key)
        if col is None:
            col = self._columns[key] = _shift_s(a, Sm)
        sh = _shift_w(col, Wm)
        pm = _point_and_normal(_thin_jet(sh), G.rational, False)
        pb = _point_and_normal(_homogeneous_jet(sh, Es, Ew), G.rational, True)
        if pm is None or pb is None:
            box.bound, box.reason = None, WALL
            box.hopeless = pm is None  # at the centre itself: a wall or a singular point, no split helps
            return
        p, n_m = pm[0], pm[1]
        _P, _n, ns, nw, Ps, Pw = pb
        n_b = [x + y * Es + z * Ew for x, y, z in zip(n_m, ns, nw)]
        values, grads, misses = [], [], 0
        mids = []
        for k in (0, 1):
            cm = self.centre(box.i, k, box.s0, box.s1, False)
            if cm is None:
                mids.append(None)
                continue
            d_m = [x - y for x, y in zip(cm[0], p)]
            em = _entry(n_m, d_m, self.r2)
            if em is None:
                misses += _misses(n_m, d_m, self.r2)
            mids.append(None if em is None else (d_m, em))
        ok = [m for m in mids if m is not None]
        if ok:  # the two-ball height at the centre (a point value: it only ever sends a stretch to a middle pass)
            box.two_ball = min(m[1][0].mid() for m in ok)
        if misses == 2 or (self.H is not None and ok and all(m[1][0] > self.H for m in ok)):
            # at the centre both balls miss, or are entered only above the target: no subdivision helps
            box.hopeless = True
            box.bound, box.reason = None, "the two balls leave more than the target at the box centre"
            if ok:
                box.two_ball = min(m[1][0].mid() for m in ok)
            return
        for k in (0, 1):
            if mids[k] is None:
                continue
            d_m, em = mids[k]
            cb = self.centre(box.i, k, box.s0, box.s1, True)
            if cb is None:
                continue
            dds = [x - y for x, y in zip(cb[1], Ps)]
            ddw = [-x for x in Pw]
            d_b = [x + y * Es + z * Ew for x, y, z in zip(d_m, dds, ddw)]
            eb = _entry(n_b, d_b, self.r2)
            if eb is None:
                continue
            values.append(em[0])
            grads.append(_entry_gradient(eb, n_b, d_b, dds, ddw, ns, nw))
        if misses == 2:
            box.hopeless = True
        if not values:
            box.bound, box.reason = None, "no ball is certainly hit along the normal"
            ls = _dot(Ps, Ps).sqrt().mid() * rs.mid()
            lw = _dot(Pw, Pw).sqrt().mid() * rw.mid()
            box.split = "s" if ls >= lw else "w"
            return
        lams: list[tuple] = [(1, 0), (0, 1)] if len(values) == 2 else [(1,)]
        if len(values) == 2:
            g1, g2 = grads[0][1].mid(), grads[1][1].mid()
            if (g1 < 0 and g2 > 0) or (g1 > 0 and g2 < 0):
                lam = min(1.0, max(0.0, float(g2 / (g2 - g1))))
                lams.append((arb(lam), 1 - arb(lam)))
        best = None
        for lam in lams:
            val = sum(l * v for l, v in zip(lam, values))
            gs = sum(l * g[0] for l, g in zip(lam, grads))
            gw = sum(l * g[1] for l, g in zip(lam, grads))
            ts, tw = gs.abs_upper() * rs, gw.abs_upper() * rw
            up = val + ts + tw
            if best is None or up.upper() < best[0].upper():
                best = (up, ts, tw, val)
        up, ts, tw, val = best
        if not (up.is_finite() and val.is_finite()):
            box.bound, box.reason = None, "the ball enclosure is unbounded"
            return
        box.bound = max(fmpq(0), _upper_fmpq(up))
        box.centre = _upper_fmpq(val)
        box.split = "s" if ts.mid() >= tw.mid() else "w"


def _initial_split(G: PatchGrid, i: int, j: int, s0: fmpq, s1: fmpq, w0: fmpq, w1: fmpq):
    """(n_s, 1): a power of two of first boxes along the pass, each about four strip widths long (a float
    estimate from a few points; it only saves the top levels of the subdivision, never enters a bound)."""
    a = G.coeffs[i][j]

    def point(s: float, w: float) -> list[float]:
        h = [sum(float(c) * s**k * w**l for k, row in enumerate(co) for l, c in enumerate(row)) for co in a]
        return h[1:] if G.rational else h

    def dist(x, y):
        return math.dist(x, y)

    fs0, fs1, fw0, fw1 = float(s0), float(s1), float(w0), float(w1)
    wm = (fw0 + fw1) / 2
    pts = [point(fs0 + (fs1 - fs0) * k / 8, wm) for k in range(9)]
    length = sum(dist(x, y) for x, y in zip(pts, pts[1:]))
    sm = (fs0 + fs1) / 2
    width = dist(point(sm, fw0), point(sm, fw1))
    ns = 1
    while ns < 64 and length / ns > 4 * max(width, 1e-12):
        ns *= 2
    return ns, 1


# the fraction of the target above which a sampled two-ball height sends a stretch to a middle pass at once:
# certifying a scallop within 10 % of the target costs more boxes than the extra pass it saves
SCREEN_MARGIN = 0.9


def _float_frame(G: PatchGrid, i: int, j: int, s: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Float points and +z unit normals on cell (i, j) at local parameters (for screening only)."""
    A = G._float.get((i, j))
    if A is None:
        A = G._float[(i, j)] = np.array([[[float(x) for x in row] for row in co] for co in G.coeffs[i][j]])
    m, n = A.shape[1] - 1, A.shape[2] - 1
    Sp = s[:, None] ** np.arange(m + 1)
    Wp = w[:, None] ** np.arange(n + 1)
    dSp = np.zeros_like(Sp)
    dSp[:, 1:] = Sp[:, :-1] * np.arange(1, m + 1)
    dWp = np.zeros_like(Wp)
    dWp[:, 1:] = Wp[:, :-1] * np.arange(1, n + 1)
    F = np.einsum("nk,ckl,nl->nc", Sp, A, Wp)
    Fs = np.einsum("nk,ckl,nl->nc", dSp, A, Wp)
    Fw = np.einsum("nk,ckl,nl->nc", Sp, A, dWp)
    if G.rational:
        w0 = F[:, :1]
        P = F[:, 1:] / w0
        Ps = (Fs[:, 1:] - P * Fs[:, :1]) / w0
        Pw = (Fw[:, 1:] - P * Fw[:, :1]) / w0
    else:
        P, Ps, Pw = F, Fs, Fw
    N = np.cross(Ps, Pw)
    L = np.linalg.norm(N, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        n_ = N / L[:, None] * np.sign(N[:, 2])[:, None]
    return P, n_


def _float_screen(G, v1, v2, i, s0, s1, R, slack, H, count) -> list[bool]:
    """For ``count`` equal pieces of [s0, s1] on t-span i: does a float sample of the two-ball height (at the
    piece ends, 15 levels across the strip) exceed SCREEN_MARGIN * H?  A screen only: a flagged piece gets a
    middle pass (always safe), an unflagged one still needs the certificate."""
    fs0, fs1 = float(s0), float(s1)
    ts = np.linspace(fs0, fs1, count + 1)
    j1, w1 = G.local_v(v1, upper=True)
    j2, w2 = G.local_v(v2, upper=False)
    fR, r = float(R), float(R - slack)
    balls = []
    for j, w in ((j1, w1), (j2, w2)):
        q, nq = _float_frame(G, i, j, ts, np.full_like(ts, float(w)))
        balls.append(q + fR * nq)
    worst = np.zeros(count + 1)
    levels = [v1 + (v2 - v1) * k / 16 for k in range(1, 16)]
    for lv in levels:
        j, w = G.local_v(lv, upper=True)
        p, n_ = _float_frame(G, i, j, ts, np.full_like(ts, float(w)))
        hs = []
        for c in balls:
            d = c - p
            b = np.einsum("ij,ij->i", n_, d)
            q = np.einsum("ij,ij->i", d, d) - r * r
            disc = b * b - q
            with np.errstate(invalid="ignore"):
                h = np.where(q <= 0, 0.0, np.where((disc >= 0) & (b > 0), q / (b + np.sqrt(np.abs(disc))), np.inf))
            hs.append(np.nan_to_num(h, nan=np.inf))
        # where the sampled normal is not clearly upward, leave the verdict to the boxes (walls are not far)
        up = np.isfinite(n_).all(axis=1) & (n_[:, 2] > 1e-6) if n_.ndim == 2 else np.ones(len(ts), bool)
        for c in balls:
            up &= np.isfinite(c).all(axis=1)
        worst = np.maximum(worst, np.where(up, np.minimum(hs[0], hs[1]), 0.0))
    bad = worst > SCREEN_MARGIN * float(H)
    return [bool(bad[k] or bad[k + 1]) for k in range(count)]


def certify(
    G: PatchGrid,
    v1: fmpq,
    v2: fmpq,
    t0: fmpq,
    t1: fmpq,
    R: fmpq,
    slack: fmpq,
    H: fmpq | None,
    max_boxes: int,
    budget: BoxBudget | None = None,
) -> list[StripPiece]:
    """Box subdivision of the strip (see :func:`strip_pieces`)."""
    strip = _Strip(G, v1, v2, R, slack, H)
    boxes: list[_Box] = []
    vspans = [j for j in range(len(G.vb) - 1) if G.vb[j] < v2 and G.vb[j + 1] > v1]
    final: list[_Box] = []
    for i, s0, s1 in G.span_pieces(t0, t1):
        for j in vspans:
            a, b = G.vb[j], G.vb[j + 1]
            w0 = (max(a, v1) - a) / (b - a)
            w1 = (min(b, v2) - a) / (b - a)
            ns, _nw = _initial_split(G, i, j, s0, s1, w0, w1)
            group = 4  # screen samples per first box
            if H is not None:
                flags = _float_screen(G, v1, v2, i, s0, s1, R, slack, H, 4 * group * ns)
            else:
                flags = [False] * (4 * group * ns)
            step = (s1 - s0) / len(flags)
            k = 0
            while k < len(flags):  # runs of one verdict, good ones cut into first boxes of `group` samples
                m = k + 1
                while m < len(flags) and flags[m] == flags[k] and (flags[k] or m - k < group):
                    m += 1
                box = _Box(i, j, s0 + step * k, s0 + step * m, w0, w1)
                if flags[k]:
                    box.reason, box.hopeless = "a sampled two-ball height is at or above the target", True
                    final.append(box)
                else:
                    boxes.append(box)
                k = m
    work = deque(boxes)  # breadth first: the large boxes, where hopeless stretches show, come first
    failed: list[tuple[int, fmpq, fmpq]] = []
    best = fmpq(0)
    used = 0
    while work:
        box = work.popleft()
        if any(i == box.i and a <= box.s0 and box.s1 <= b for i, a, b in failed):
            box.bound, box.reason = None, "in a stretch where the target cannot be met"
            final.append(box)
            continue
        if budget is not None:
            budget.spend()
        strip.bound(box)
        used += 1
        if box.hopeless or (H is not None and box.two_ball is not None and box.two_ball > H):
            failed.append((box.i, box.s0, box.s1))
        if box.hopeless:
            done = True
        elif box.bound is None:
            done = False
        elif H is None:  # no target: refine until the box's bound is within 1/16 of the largest centre value
            best = max(best, box.centre)
            done = box.bound <= best * fmpq(17, 16) + fmpq(1, 2**30)
        else:
            # the two-ball height at the centre already exceeds H: no subdivision can certify this box
            done = box.bound <= H or (box.two_ball is not None and box.two_ball > H)
        if done or used + len(work) + 2 > max_boxes:
            final.append(box)
            continue
        if box.split == "s":
            m = (box.s0 + box.s1) / 2
            work.append(_Box(box.i, box.j, box.s0, m, box.w0, box.w1))
            work.append(_Box(box.i, box.j, m, box.s1, box.w0, box.w1))
        else:
            m = (box.w0 + box.w1) / 2
            work.append(_Box(box.i, box.j, box.s0, box.s1, box.w0, m))
            work.append(_Box(box.i, box.j, box.s0, box.s1, m, box.w1))
    # project the final boxes onto the pass parameter
    edges = sorted({G.to_global(b.i, b.s0) for b in final} | {G.to_global(b.i, b.s1) for b in final})
    spans = [(b, G.to_global(b.i, b.s0), G.to_global(b.i, b.s1)) for b in final]
    pieces: list[StripPiece] = []
    for lo, hi in zip(edges, edges[1:]):
        worst: fmpq | None = fmpq(0)
        reason = ""
        for b, a0, a1 in spans:
            if a0 <= lo and hi <= a1:
                if b.bound is None:
                    if reason != WALL:  # a wall anywhere across the strip decides the stretch
                        worst, reason = None, b.reason
                    continue
                if worst is not None:
                    worst = max(worst, b.bound)
        kind = "wall" if reason == WALL else "ok" if worst is not None and (H is None or worst <= H) else "far"
        if pieces:
            prev = pieces[-1]
            kprev = (
                "wall" if prev.wall else "ok" if prev.bound is not None and (H is None or prev.bound <= H) else "far"
            )
            if kprev == kind:  # merge stretches of the same verdict (the bound of a far one: None if any)
                merged = None if prev.bound is None or worst is None else max(prev.bound, worst)
                pieces[-1] = StripPiece(prev.start, hi, merged, prev.reason or reason)
                continue
        pieces.append(StripPiece(lo, hi, worst, reason))
    return pieces


__all__ = [
    "WALL",
    "Pass",
    "PatchGrid",
    "StripPiece",
    "scallop_bound",
    "scallop_estimate",
    "stepover_estimate",
    "strip_pieces",
]
