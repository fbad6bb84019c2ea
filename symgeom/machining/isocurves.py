"""Adaptive isocurves (Elber 1992, sec. 5.2.1, Alg. 5.1, corrected): toolpath passes with a certified coverage.

**Alg. 5.1 as printed** never emits a curve, takes the norm instead of its square, leaves the "middle isocurve"
undefined and loops on tangential roots and on rounding slivers (elber.md sec. 4.3; the record
``elber1992.alg5.1`` lists the errata). Here, for the passes S(t, v_k) (``direction="u"``: cutting along u,
stepping in v; ``"v"``: the transpose):

1. the two boundary passes are emitted; each pair {C_1 = S(., v_1), C_2 = S(., v_2)} over its common domain U is
   examined by the criteria below, and U splits into stretches that meet them ("close") and stretches that do
   not ("far");
2. a far stretch [a, b] gets the middle pass S(., (v_1 + v_2)/2) restricted to [a, b] (rational when v_1, v_2
   are), which is emitted, and both halves recurse over [a, b]; close stretches become adjacent pairs (Def. 5.3).

**Iso-distance** (``iso_distance = delta``, the thesis's criterion). Per knot span of the pass parameter, the
squared iso-distance Delta^2 = ||C_1 - C_2||^2 is an exact polynomial of degree 2p (C5.1); for rational
surfaces the test is on the numerator ||X_1 w_2 - X_2 w_1||^2 - delta^2 w_1^2 w_2^2 of degree 4p (positive
weights). Its zero set on U is exact (rational roots exactly, the others isolated with rational ends, by
:func:`symgeom.exact.realroots.isolate_roots`); between consecutive roots the sign at one rational point
decides; an isolating interval of an irrational root joins the far side (so a close stretch is certified
close, a far one is at worst slightly larger than needed), and a root of even multiplicity is no split at all:
there are no endless splits on tangential roots; close stretches narrower than 1/1024 of the pair's domain
between far ones join the far side (no rounding slivers). Delta^2 == delta^2 identically (the uniform rectangle
with L / delta a power of two, C5.3) is close.

**Scallop** (``scallop = H``, with ``tool_radius = R`` and ``slack``): the certified bound of
:mod:`symgeom.machining.scallop` over the strip between the passes, per stretch of the pass parameter; a
stretch whose bound exceeds H (or cannot be certified) is far. With both criteria a stretch is close only when
both hold.

Sizes are bounded: ``max_isocurves`` passes (else :class:`~symgeom.errors.InputError`), ``max_boxes`` boxes per
scallop strip. Stretches where the normal is not certainly on the +z side at a box centre (walls, undercuts,
singular points: 3-axis milling cannot certify them, and the toolpath reports them unreachable) and pairs whose
parameter gap falls below ``min_gap`` of the domain are accepted uncertified (scallop None) and listed in
:attr:`Coverage.uncertified`.

>>> from symgeom.bezier import BezierSurface
>>> strip = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 2, 0]]])  # (u, v (1 + u), 0)
>>> cov = adaptive_isocurves(strip, iso_distance="3/2")  # Delta(0, 1) = 1 + u: close for u <= 1/2
>>> [(str(c.level), str(c.start), str(c.end)) for c in cov.isocurves]
[('0', '0', '1'), ('1/2', '1/2', '1'), ('1', '0', '1')]
>>> [(p.lower, p.upper, str(p.start), str(p.end)) for p in cov.pairs]
[(0, 2, '0', '1/2'), (0, 1, '1/2', '1'), (1, 2, '1/2', '1')]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from flint import fmpq, fmpq_poly

from symgeom.errors import InputError
from symgeom.exact.bernstein import power_to_bernstein
from symgeom.exact.coerce import to_rational
from symgeom.exact.guards import LIMITS
from symgeom.exact.realroots import isolate_roots
from symgeom.machining.scallop import BoxBudget, PatchGrid, strip_pieces


@dataclass(frozen=True)
class Isocurve:
    """One pass: the isocurve S(t, level) (direction "u") or S(level, t) ("v") for t in [start, end] (a
    subisocurve when that is not the whole domain).

    >>> Isocurve(fmpq(1, 2), 0, 1, "v").uv(fmpq(1, 3))
    (1/2, 1/3)
    """

    level: fmpq
    start: fmpq
    end: fmpq
    direction: str = "u"

    def __post_init__(self) -> None:
        for name in ("level", "start", "end"):
            object.__setattr__(self, name, to_rational(getattr(self, name), name))
        if self.direction not in ("u", "v"):
            raise InputError(f"direction must be 'u' or 'v', got {self.direction!r}")
        if self.start > self.end:
            raise InputError("an isocurve needs start <= end")

    def uv(self, t: Any) -> tuple[fmpq, fmpq]:
        """(u, v) of the pass parameter t."""
        x = to_rational(t, "t")
        return (x, self.level) if self.direction == "u" else (self.level, x)


@dataclass(frozen=True)
class AdjacentPair:
    """Two adjacent passes (Def. 5.3; indices into :attr:`Coverage.isocurves`) over their common stretch
    [start, end], with a certified upper bound of Delta^2 there (exact) and of the scallop height (None without a
    tool, or when not certified: see :attr:`Coverage.uncertified`)."""

    lower: int
    upper: int
    start: fmpq
    end: fmpq
    iso_distance_sq: fmpq
    scallop: fmpq | None


@dataclass(frozen=True)
class Coverage:
    """The result of :func:`adaptive_isocurves`: passes sorted by level then start, the adjacent pairs, and the
    criteria they were built for."""

    surface: Any
    direction: str
    isocurves: list[Isocurve]
    pairs: list[AdjacentPair]
    iso_distance: fmpq | None
    scallop: fmpq | None
    tool_radius: fmpq | None
    slack: fmpq
    uncertified: list[int] = field(default_factory=list)

    @property
    def max_iso_distance_sq(self) -> fmpq:
        """The largest certified Delta^2 bound over all pairs."""
        return max((p.iso_distance_sq for p in self.pairs), default=fmpq(0))

    @property
    def max_scallop(self) -> fmpq | None:
        """The largest certified scallop bound (None if any pair has none)."""
        vals = [p.scallop for p in self.pairs]
        if not vals or any(v is None for v in vals):
            return None
        return max(vals)


# ----------------------------------------------------------------------------------------------------------
# the squared iso-distance
# ----------------------------------------------------------------------------------------------------------


def iso_distance_polynomials(G: PatchGrid, v1: fmpq, v2: fmpq, i: int) -> tuple[fmpq_poly, fmpq_poly]:
    """(numerator, denominator) of Delta^2(s) between the passes at v1 and v2 on t-span i, in the local s:
    sum (X_1 - X_2)^2 and 1 for polynomial surfaces, sum (X_1 w_2 - X_2 w_1)^2 and w_1^2 w_2^2 for rational ones.

    >>> from symgeom.bezier import BezierSurface
    >>> G = PatchGrid(BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 2, 0]]]), "u")
    >>> [str(p) for p in iso_distance_polynomials(G, fmpq(0), fmpq(1), 0)]
    ['x^2 + 2*x + 1', '1']
    """
    A = G.curve(v1, i, upper=True)
    B = G.curve(v2, i, upper=False)
    if not G.rational:
        num = fmpq_poly(0)
        for a, b in zip(A, B):
            d = a - b
            num += d * d
        return num, fmpq_poly(1)
    w1, w2 = A[0], B[0]
    num = fmpq_poly(0)
    for a, b in zip(A[1:], B[1:]):
        d = a * w2 - b * w1
        num += d * d
    den = w1 * w1 * w2 * w2
    return num, den


def _bernstein_on(p: fmpq_poly, lo: fmpq, hi: fmpq, n: int) -> list[fmpq]:
    q = p(fmpq_poly([lo, hi - lo]))
    return power_to_bernstein([q[k] for k in range(n + 1)], n)


def _ratio_bound(num: fmpq_poly, den: fmpq_poly, lo: fmpq, hi: fmpq, depth: int = 2) -> fmpq:
    """An exact upper bound of num/den on [lo, hi] (den > 0 there): max of the Bernstein coefficient ratios
    over 2^depth equal pieces."""
    n = max(num.degree(), den.degree(), 0)
    out = None
    k = 2**depth
    for m in range(k):
        a = lo + (hi - lo) * m / k
        b = lo + (hi - lo) * (m + 1) / k
        N = _bernstein_on(num, a, b, n)
        D = _bernstein_on(den, a, b, n)
        if any(d <= 0 for d in D):
            return _ratio_bound(num, den, lo, hi, depth + 1) if depth < 8 else max(N) / min(D)
        r = max(x / d for x, d in zip(N, D))
        out = r if out is None else max(out, r)
    return max(out, fmpq(0))


def _close_stretches(f: fmpq_poly, s0: fmpq, s1: fmpq) -> list[tuple[fmpq, fmpq, bool]]:
    """[s0, s1] cut into maximal stretches, each certified f <= 0 throughout (True, close) or not (False)."""
    if f.is_zero():
        return [(s0, s1, True)]
    if f.degree() == 0:
        return [(s0, s1, f[0] <= 0)]
    roots = isolate_roots(f, s0, s1)
    width = (s1 - s0) / 512
    for r in roots:
        if not r.is_exact and r.hi - r.lo > width:
            r.refine(width)
    cuts = [s0]
    for r in roots:
        for x in (r.lo, r.hi):
            if cuts[-1] < x < s1:
                cuts.append(x)
    cuts.append(s1)
    out: list[tuple[fmpq, fmpq, bool]] = []
    for a, b in zip(cuts, cuts[1:]):
        inside = next((r for r in roots if not r.is_exact and a <= r.lo and r.hi <= b), None)
        if inside is not None:
            close = f(a) <= 0 and f(b) <= 0  # one root inside: the sign is constant on either side of it
        else:
            close = f((a + b) / 2) <= 0 and f(a) <= 0 and f(b) <= 0
        if out and out[-1][2] == close:
            out[-1] = (out[-1][0], b, close)
        else:
            out.append((a, b, close))
    return out


def _merge(stretches: Sequence[tuple[fmpq, fmpq, bool]]) -> list[tuple[fmpq, fmpq, bool]]:
    out: list[tuple[fmpq, fmpq, bool]] = []
    for a, b, c in stretches:
        if out and out[-1][2] == c and out[-1][1] == a:
            out[-1] = (out[-1][0], b, c)
        else:
            out.append((a, b, c))
    return out


def _intersect(A: list[tuple[fmpq, fmpq, bool]], B: list[tuple[fmpq, fmpq, bool]]) -> list[tuple[fmpq, fmpq, bool]]:
    """Pointwise 'and' of two partitions of the same interval."""
    cuts = sorted({a for a, _, _ in A} | {b for _, b, _ in A} | {a for a, _, _ in B} | {b for _, b, _ in B})

    def at(P, x0, x1):
        return next(c for a, b, c in P if a <= x0 and x1 <= b)

    return [(x0, x1, at(A, x0, x1) and at(B, x0, x1)) for x0, x1 in zip(cuts, cuts[1:])]


# ----------------------------------------------------------------------------------------------------------
# Alg. 5.1, corrected
# ----------------------------------------------------------------------------------------------------------


def adaptive_isocurves(
    surface: Any,
    *,
    iso_distance: Any = None,
    scallop: Any = None,
    tool_radius: Any = None,
    slack: Any = 0,
    direction: str = "u",
    max_isocurves: int = 4096,
    max_boxes: int = 1500,
    min_gap: Any = "1/65536",
    max_total_boxes: int | None = None,
) -> Coverage:
    """Adaptive isocurves of a Bezier or B-spline surface (polynomial or rational) in 3-space (module
    docstring): every adjacent pair has Delta^2 <= iso_distance^2 on its common domain and/or a certified scallop
    bound <= scallop for a ball of radius ``tool_radius`` (less ``slack``).

    >>> from symgeom.bezier import BezierSurface
    >>> rect = BezierSurface([[[0, 0, 0], [0, 4, 0]], [[1, 0, 0], [1, 4, 0]]])  # (u, 4 v, 0)
    >>> len(adaptive_isocurves(rect, iso_distance=1).isocurves)   # L / delta = 4 = 2^2: 2^2 + 1 passes (C5.3)
    5
    """
    if direction not in ("u", "v"):
        raise InputError(f"direction must be 'u' or 'v', got {direction!r}")
    delta = None if iso_distance is None else to_rational(iso_distance, "iso_distance")
    H = None if scallop is None else to_rational(scallop, "scallop")
    R = None if tool_radius is None else to_rational(tool_radius, "tool_radius")
    sl = to_rational(slack, "slack")
    gap = to_rational(min_gap, "min_gap")
    if delta is None and H is None:
        raise InputError("give iso_distance, scallop (with tool_radius), or both")
    if delta is not None and delta <= 0:
        raise InputError("iso_distance must be positive")
    if H is not None:
        if R is None:
            raise InputError("the scallop criterion needs tool_radius")
        if H <= 0:
            raise InputError("scallop must be positive")
    if R is not None and R <= 0:
        raise InputError("tool_radius must be positive")
    if sl < 0 or (R is not None and sl >= R):
        raise InputError("slack must be >= 0 and below tool_radius")
    if H is not None and H <= sl:
        raise InputError(f"scallop {H} cannot be met with slack {sl}: the scallop at a contact point is the slack")
    if not isinstance(max_isocurves, int) or max_isocurves < 2:
        raise InputError("max_isocurves must be an integer >= 2")
    G = PatchGrid(surface, direction)
    most = LIMITS.max_scallop_boxes if max_total_boxes is None else max_total_boxes
    budget = (
        BoxBudget(
            most,
            f"--scallop: certifying a scallop of {float(H):g} on this surface needs more than {most} "
            "interval boxes (minutes of work); raise --scallop, or --limit max_scallop_boxes=N",
        )
        if H is not None
        else None
    )
    (ta, tb), (va, vb) = G.t_domain, G.v_domain
    min_dv = gap * (vb - va)

    pieces: dict[fmpq, list[tuple[fmpq, fmpq]]] = {va: [(ta, tb)], vb: [(ta, tb)]}
    count = 2
    raw_pairs: list[tuple[fmpq, fmpq, fmpq, fmpq, fmpq, fmpq | None, bool]] = []
    work = [(va, vb, ta, tb)]
    while work:
        v1, v2, t0, t1 = work.pop()
        stretches = _desliver(_classify(G, v1, v2, t0, t1, delta, H, R, sl, max_boxes, budget), (t1 - t0) / 1024)
        for a, b, close, dsq, sc in stretches:
            if close or v2 - v1 <= min_dv:
                raw_pairs.append((v1, v2, a, b, dsq, sc, close))
                continue
            vm = (v1 + v2) / 2
            pieces.setdefault(vm, []).append((a, b))
            count += 1
            if count > max_isocurves:
                raise InputError(
                    f"adaptive isocurves need more than max_isocurves = {max_isocurves} passes; loosen the "
                    f"scallop or iso-distance tolerance, or raise the limit"
                )
            work.append((vm, v2, a, b))
            work.append((v1, vm, a, b))
    return _assemble(G, direction, pieces, raw_pairs, delta, H, R, sl)


def _classify(
    G: PatchGrid,
    v1: fmpq,
    v2: fmpq,
    t0: fmpq,
    t1: fmpq,
    delta: fmpq | None,
    H: fmpq | None,
    R: fmpq | None,
    sl: fmpq,
    max_boxes: int,
    budget: BoxBudget | None = None,
) -> list[tuple[fmpq, fmpq, bool, fmpq, fmpq | None]]:
    """[t0, t1] in stretches (start, end, close, Delta^2 bound, scallop bound)."""
    spans = G.span_pieces(t0, t1)
    polys = {i: iso_distance_polynomials(G, v1, v2, i) for i, _, _ in spans}
    iso: list[tuple[fmpq, fmpq, bool]] = []
    for i, s0, s1 in spans:
        num, den = polys[i]
        if delta is None:
            iso.append((G.to_global(i, s0), G.to_global(i, s1), True))
            continue
        f = num - delta * delta * den
        for a, b, c in _close_stretches(f, s0, s1):
            iso.append((G.to_global(i, a), G.to_global(i, b), c))
    iso = _merge(iso)
    scal: dict[tuple[fmpq, fmpq], fmpq | None] = {}
    if R is not None:
        parts: list[tuple[fmpq, fmpq, bool]] = []
        for a, b, c in iso:
            if not c:
                parts.append((a, b, False))
                continue
            for p in strip_pieces(G, v1, v2, a, b, R, sl, target=H, max_boxes=max_boxes, budget=budget):
                # a wall is accepted uncertified (3-axis cannot cut it; halving the passes would not help)
                ok = p.wall or (p.bound is not None and (H is None or p.bound <= H))
                scal[(p.start, p.end)] = p.bound
                parts.append((p.start, p.end, ok if H is not None else True))
        iso = _intersect(iso, parts)
    out: list[tuple[fmpq, fmpq, bool, fmpq, fmpq | None]] = []
    for a, b, c in iso:
        dsq = fmpq(0)
        for i, s0, s1 in G.span_pieces(a, b):
            num, den = polys.get(i) or iso_distance_polynomials(G, v1, v2, i)
            dsq = max(dsq, _ratio_bound(num, den, s0, s1))
        if delta is not None and c:
            dsq = min(dsq, delta * delta)
        sc = None
        if R is not None and c:
            sc = _scallop_of(scal, a, b)
        if out and out[-1][2] == c and out[-1][1] == a and (out[-1][4] is None) == (sc is None):
            prev = out[-1]
            out[-1] = (prev[0], b, c, max(prev[3], dsq), None if sc is None else max(prev[4], sc))
        else:
            out.append((a, b, c, dsq, sc))
    return out


def _desliver(stretches: list, width: fmpq) -> list:
    """Close stretches narrower than ``width`` between far ones join the far side (a middle pass over them is
    always safe), so rounding slivers never fragment the passes; neighbours of one verdict are merged."""
    out: list = []
    for k, (a, b, close, dsq, sc) in enumerate(stretches):
        inner = 0 < k < len(stretches) - 1
        if close and inner and b - a < width and not stretches[k - 1][2] and not stretches[k + 1][2]:
            close = False
        if out and not out[-1][2] and not close:
            out[-1] = (out[-1][0], b, False, max(out[-1][3], dsq), None)
        else:
            out.append((a, b, close, dsq, sc))
    return out


def _scallop_of(scal: dict, a: fmpq, b: fmpq) -> fmpq | None:
    worst = None
    for (x, y), v in scal.items():
        if x < b and a < y:
            if v is None:
                return None
            worst = v if worst is None else max(worst, v)
    return worst


def _assemble(G, direction, pieces, raw_pairs, delta, H, R, sl) -> Coverage:
    merged: dict[fmpq, list[tuple[fmpq, fmpq]]] = {}
    for level, ivs in pieces.items():
        out: list[tuple[fmpq, fmpq]] = []
        for a, b in sorted(ivs):
            if out and out[-1][1] >= a:
                out[-1] = (out[-1][0], max(out[-1][1], b))
            else:
                out.append((a, b))
        merged[level] = out
    curves: list[Isocurve] = []
    index: dict[tuple[fmpq, fmpq], int] = {}
    for level in sorted(merged):
        for a, b in merged[level]:
            index[(level, a)] = len(curves)
            curves.append(Isocurve(level, a, b, direction))

    def owner(level: fmpq, a: fmpq, b: fmpq) -> int:
        for x, y in merged[level]:
            if x <= a and b <= y:
                return index[(level, x)]
        raise AssertionError("a pair outside its passes")  # pragma: no cover

    pairs: list[AdjacentPair] = []
    uncertified: list[int] = []
    for v1, v2, a, b, dsq, sc, close in sorted(raw_pairs, key=lambda r: (r[0], r[2])):
        if not close or (H is not None and sc is None):
            uncertified.append(len(pairs))
        pairs.append(AdjacentPair(owner(v1, a, b), owner(v2, a, b), a, b, dsq, sc if close else None))
    return Coverage(G.surface, direction, curves, pairs, delta, H, R, sl, uncertified)


__all__ = ["AdjacentPair", "Coverage", "Isocurve", "adaptive_isocurves", "iso_distance_polynomials"]
