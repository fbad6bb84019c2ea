"""Self-intersection loops of planar offset curves (Elber 1992, sec. 3.4 and the Appendix).

**Local loops.** With unnormalized tangents the thesis's tau(t) = <T_d(t), T(t)> becomes

    tau^(t) = <C^a_d'(t), C'(t)>,

a (rational) scalar curve with the sign of tau. For an exact offset tau^ = ||C'||^2 (1 - d kappa_s)
(Appendix, (7.8), with the signed curvature kappa_s = (x'y'' - y'x'') / ||C'||^3), so tau^ < 0 exactly where
kappa_s d > 1: the local loops are the negative intervals of tau^ and its sign changes pair the cusps
automatically, also for approximations that have no cusp. The roots are isolated exactly
(:mod:`symgeom.bezier.zeros`); :func:`trim_local_loops` cuts the loop out and joins the parts before and after
at their intersection point (found exactly by a resultant, the cut parameters rounded to rationals within
2^-bits).

**Global loops.** :func:`global_loops` finds every self-intersection C^a_d(t1) = C^a_d(t2), t1 < t2, of the
offset (pairs of Bezier pieces by resultants, and each piece against itself through divided differences), and
classifies the loop [t1, t2] by the sign of <T(t1), N_o(t2)> -- the offset's tangent at the first parameter
against the offset normal of the other branch, as in the text of sec. 3.4 (the caption of Fig. 3.13 writes
the pair the other way round, elber.md sec. 10 #18): negative means the loop lies closer than d to the curve
and is purged.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly

from symgeom.analysis.offset import as_bspline_curve, offset_normal
from symgeom.bezier import BezierCurve
from symgeom.bezier.form import BernsteinForm
from symgeom.bezier.zeros import Root, isolate_roots, scalar_polynomial
from symgeom.errors import DegenerateConfigurationError, FieldError, InputError

_CTX = fmpq_mpoly_ctx.get(("s", "t"), "lex")


def _pieces(obj: Any) -> list[tuple[fmpq, fmpq, BezierCurve]]:
    if isinstance(obj, BezierCurve):
        return [(fmpq(0), fmpq(1), obj)]
    return as_bspline_curve(obj).bezier_pieces()


def _common_pieces(curve: Any, offset: Any):
    pc, po = _pieces(curve), _pieces(offset)
    bc = [(a, b) for a, b, _ in pc]
    bo = [(a, b) for a, b, _ in po]
    if bc != bo:
        bps = sorted({a for a, _ in bc + bo} | {b for _, b in bc + bo})
        pc = as_bspline_curve(curve).pieces_on(bps)
        po = as_bspline_curve(offset).pieces_on(bps)
    return pc, po


def tangent_product(curve: Any, offset: Any) -> list[tuple[fmpq, fmpq, BernsteinForm]]:
    """tau^ = <C_d', C'> (derivatives in the global parameter) on every common knot span, as scalar Bezier
    curves over [0, 1] (rational ones have the positive weight W_d^2 W^2 first, so their sign is that of the
    numerator)."""
    out = []
    for (a, b, P), (_a, _b, O) in zip(*_common_pieces(curve, offset)):
        w = b - a
        out.append((a, b, O.derivative().dot(P.derivative()).scale(1 / (w * w))))
    return out


@dataclass
class LocalLoops:
    """The sign structure of tau^: ``loops`` are the parameter intervals where tau^ < 0 (ends as :class:`Root`
    or exact break points), ``cusps`` the sign changes, ``touching`` the zeros without a sign change."""

    loops: list[tuple[Any, Any]]
    cusps: list[Root]
    touching: list[Root]
    identically_zero: list[tuple[fmpq, fmpq]] = field(default_factory=list)

    def loop_intervals(self, bits: int = 40) -> list[tuple[fmpq, fmpq]]:
        return [(_val(a, bits), _val(b, bits)) for a, b in self.loops]


def _val(x: Any, bits: int) -> fmpq:
    if isinstance(x, Root):
        if x.is_exact:
            return x.value
        x.refine(fmpq(1, 2**bits))
        return (x.lo + x.hi) / 2
    return x


def _global_root(r: Root, a: fmpq, b: fmpq) -> Root:
    """A root in a piece's parameter s mapped to the global parameter t = a + (b - a) s."""
    w = b - a
    p = r.poly(fmpq_poly([-a / w, 1 / w]))  # p(s) with s = (t - a) / w
    return Root(a + w * r.lo, a + w * r.hi, r.multiplicity, p)


def local_loops(curve: Any, offset: Any) -> LocalLoops:
    """The local loops of an offset (exact or approximate) of a planar curve: the intervals of tau^ < 0.

    >>> from symgeom.analysis.exact_offset import exact_offset_curve
    >>> from symgeom.analysis.fixtures import tschirnhausen_cubic
    >>> C = tschirnhausen_cubic()  # kappa = 2 / (1 + t^2)^2, so d kappa > 1 for d = 25/32 and t < 1/2
    >>> local_loops(C, exact_offset_curve(C, "25/32")).loop_intervals()
    [(0, 1/2)]
    """
    zeros: list[Root] = []
    signs: list[tuple[Any, Any, int]] = []  # (start, end, sign) of sign-constant stretches
    ident = []
    for a, b, tau in tangent_product(curve, offset):
        p = scalar_polynomial(tau)
        if p.is_zero():
            ident.append((a, b))
            continue
        rs = _separated(isolate_roots(p, fmpq(0), fmpq(1)))
        rs = [_global_root(r, a, b) for r in rs]
        pts: list[Any] = [a, *rs, b]
        for x, y in zip(pts, pts[1:]):
            lo = x.hi if isinstance(x, Root) else x
            hi = y.lo if isinstance(y, Root) else y
            if lo >= hi:
                continue
            m = (lo + hi) / 2
            s = p((m - a) / (b - a))
            signs.append((x, y, (s > 0) - (s < 0)))
        zeros += rs
    # merge into negative intervals
    loops: list[tuple[Any, Any]] = []
    for x, y, s in signs:
        if s < 0:
            if loops and _same(loops[-1][1], x):
                loops[-1] = (loops[-1][0], y)
            else:
                loops.append((x, y))
    cusps, touching = [], []
    seen = []
    for r in zeros:
        key = (r.lo, r.hi)
        if key in seen:
            continue
        seen.append(key)
        (cusps if r.multiplicity % 2 else touching).append(r)
    return LocalLoops(loops, cusps, touching, ident)


def _separated(roots: list[Root]) -> list[Root]:
    """Refine isolating intervals until they lie strictly inside (0, 1) (unless exact) and are pairwise
    separated by gaps, so that the sign between consecutive roots can be sampled at a rational point."""
    roots = sorted(roots, key=lambda r: (r.lo, r.hi))
    for _ in range(200):
        bad = False
        for r in roots:
            if not r.is_exact and (r.lo <= 0 or r.hi >= 1):
                r.refine((r.hi - r.lo) / 2)
                bad = True
        for r, q in zip(roots, roots[1:]):
            if r.hi >= q.lo and not (r.is_exact and q.is_exact):
                for x in (r, q):
                    if not x.is_exact:
                        x.refine((x.hi - x.lo) / 2)
                bad = True
        if not bad:
            return roots
    raise InputError("could not separate the roots of tau^")  # pragma: no cover


def _same(x: Any, y: Any) -> bool:
    if isinstance(x, Root) and isinstance(y, Root):
        return (x.lo, x.hi) == (y.lo, y.hi)
    if isinstance(x, Root) or isinstance(y, Root):
        r, q = (x, y) if isinstance(x, Root) else (y, x)
        return r.is_exact and r.value == q
    return x == y


# ----------------------------------------------------------------------------------------------------------
# intersections of planar Bezier curves
# ----------------------------------------------------------------------------------------------------------


def _homog_power(c: BezierCurve) -> list[list[fmpq]]:
    if c.dimension != 2:
        raise InputError("intersections are computed for planar curves")
    if not c.field.is_rational:
        raise FieldError("curve intersection needs rational coefficients")
    mono = c.to_monomial()
    if c.rational:
        return mono
    return [[fmpq(1)], *mono]


def _poly(coeffs: list[fmpq], var: int):
    d = {}
    for k, c in enumerate(coeffs):
        if c != 0:
            e = [0, 0]
            e[var] = k
            d[tuple(e)] = c
    return _CTX.from_dict(d)


@dataclass
class Intersection:
    """A point A(s) = B(t) of two curves, parameters as rationals within 2^-bits of the exact roots."""

    s: fmpq
    t: fmpq
    point: tuple[float, float]
    exact: bool


def _to_univariate(p, var: str) -> fmpq_poly:
    idx = 0 if var == "s" else 1
    coeffs: dict[int, fmpq] = {}
    for mono, c in zip(p.monoms(), p.coeffs()):
        coeffs[mono[idx]] = c
    if not coeffs:
        return fmpq_poly([])
    n = max(coeffs)
    return fmpq_poly([coeffs.get(k, fmpq(0)) for k in range(n + 1)])


def _roots01(p: fmpq_poly, bits: int) -> list[tuple[fmpq, bool]]:
    out = []
    for r in isolate_roots(p, fmpq(0), fmpq(1)):
        if r.is_exact:
            out.append((r.value, True))
        else:
            r.refine(fmpq(1, 2**bits))
            out.append(((r.lo + r.hi) / 2, False))
    return out


def _system(A: BezierCurve, B: BezierCurve | None):
    ha = _homog_power(A)
    Wa, Xa, Ya = (_poly(c, 0) for c in ha)
    if B is None:
        Wb, Xb, Yb = (_poly(c, 1) for c in ha)
    else:
        hb = _homog_power(B)
        Wb, Xb, Yb = (_poly(c, 1) for c in hb)
    F1 = Xa * Wb - Xb * Wa
    F2 = Ya * Wb - Yb * Wa
    if B is None:  # divided differences remove the diagonal s = t
        s, t = _CTX.gens()
        F1 = F1 / (s - t)
        F2 = F2 / (s - t)
    return F1, F2


def intersect(A: BezierCurve, B: BezierCurve | None = None, bits: int = 48, tol: float = 1e-9) -> list[Intersection]:
    """All intersections A(s) = B(t), s, t in [0, 1], of two planar Bezier curves (polynomial or rational,
    over Q); with B = None the self-intersections A(s) = A(t), s < t. Exact resultants res_t and res_s and
    exact root isolation; each root pair is matched by evaluating both curves (floats at the rational
    approximations, within ``tol``)."""
    F1, F2 = _system(A, B)
    if F1.is_zero() or F2.is_zero():
        raise DegenerateConfigurationError("the curves share a coordinate identically: use a generic position")
    Rs = _to_univariate(F1.resultant(F2, "t"), "s")
    Rt = _to_univariate(F1.resultant(F2, "s"), "t")
    if Rs.is_zero() or Rt.is_zero():
        raise DegenerateConfigurationError("the curves overlap along an arc (the resultant vanishes identically)")
    ss, ts = _roots01(Rs, bits), _roots01(Rt, bits)
    out = []
    BB = A if B is None else B
    for s, es in ss:
        pa = A.evaluate([float(s)])[0]
        for t, et in ts:
            if B is None and not s < t:
                continue
            if B is None and abs(float(s) - float(t)) < 1e-6:
                continue
            pb = BB.evaluate([float(t)])[0]
            if abs(pa[0] - pb[0]) + abs(pa[1] - pb[1]) < tol * (1 + abs(pa[0]) + abs(pa[1])):
                ok = es and et and A(s) == BB(t)
                out.append(Intersection(s, t, (float(pa[0]), float(pa[1])), bool(ok)))
    return out


# ----------------------------------------------------------------------------------------------------------
# trimming
# ----------------------------------------------------------------------------------------------------------


@dataclass
class Trimmed:
    """A trimmed offset: the kept parameter intervals and the offset's Bezier pieces over them."""

    intervals: list[tuple[fmpq, fmpq]]
    pieces: list[tuple[fmpq, fmpq, BezierCurve]]
    removed: list[tuple[fmpq, fmpq]]
    joints: list[tuple[float, float]] = field(default_factory=list)


def _pieces_between(offset: Any, intervals: list[tuple[fmpq, fmpq]]):
    if isinstance(offset, BezierCurve):
        out = []
        for a, b in intervals:
            out.append((a, b, offset.segment(a, b) if (a, b) != (0, 1) else offset))
        return out
    B = as_bspline_curve(offset)
    cuts = {x for ab in intervals for x in ab}
    bps = sorted(set(B.knots.breakpoints()) | cuts)
    out = []
    for a, b, P in B.pieces_on(bps):
        if any(x <= a and b <= y for x, y in intervals):
            out.append((a, b, P))
    return out


def _domain(offset: Any) -> tuple[fmpq, fmpq]:
    return (fmpq(0), fmpq(1)) if isinstance(offset, BezierCurve) else as_bspline_curve(offset).domain


def trim_local_loops(curve: Any, offset: Any, bits: int = 48) -> Trimmed:
    """Sec. 3.4: split the offset at the two cusps of every local loop, drop the middle part, intersect the
    parts before and after and trim them to the intersection nearest to the loop (found among the exact
    self-intersections of the offset, :func:`self_intersections`)."""
    L = local_loops(curve, offset)
    t0, t1 = _domain(offset)
    removed = []
    joints = []
    hits = self_intersections(offset, bits) if L.loops else []
    for a, b in L.loop_intervals(bits):
        best = None
        for s, t, pt in hits:
            if s <= a and t >= b and (best is None or (s >= best[0] and t <= best[1])):
                best = (s, t, pt)
        if best is None:
            removed.append((a, b))  # an open loop (the parts do not meet): drop the flipped part only
        else:
            removed.append((best[0], best[1]))
            joints.append(best[2])
    kept = _complement(removed, t0, t1)
    return Trimmed(kept, _pieces_between(offset, kept), removed, joints)


def self_intersections(offset: Any, bits: int = 48) -> list[tuple[fmpq, fmpq, tuple[float, float]]]:
    """All (t1, t2, point) with t1 < t2 and offset(t1) = offset(t2), in global parameters: the pieces of the
    offset pairwise (resultants) and every piece with itself (divided differences)."""
    pieces = _pieces(offset)
    hits: list[tuple[fmpq, fmpq, tuple[float, float]]] = []
    for i, (a, b, P) in enumerate(pieces):
        for x in intersect(P, None, bits):
            hits.append((a + (b - a) * x.s, a + (b - a) * x.t, x.point))
        for c, d, Q in pieces[i + 1 :]:
            for x in intersect(P, Q, bits):
                s, t = a + (b - a) * x.s, c + (d - c) * x.t
                if t - s < fmpq(1, 2**20):
                    continue  # the joint of consecutive pieces
                hits.append((s, t, x.point))
    return sorted(hits)


def _complement(removed: list[tuple[fmpq, fmpq]], t0: fmpq, t1: fmpq) -> list[tuple[fmpq, fmpq]]:
    out = []
    cur = t0
    for a, b in sorted(removed):
        if a > cur:
            out.append((cur, a))
        cur = max(cur, b)
    if cur < t1:
        out.append((cur, t1))
    return out


@dataclass
class GlobalLoop:
    """A self-intersection of the offset at parameters t1 < t2, the sign test value <T(t1), N_o(t2)> and the
    verdict ("purge" if negative, else "keep")."""

    t1: fmpq
    t2: fmpq
    point: tuple[float, float]
    test: float
    verdict: str
    closest: float = float("nan")
    """Numeric evidence, not part of the test: the smallest distance from 64 points of the loop to the curve
    (sampled at 4,001 parameters). The thesis's test is local to the crossing; a kept loop can still come
    closer than |d| to the curve elsewhere."""


def global_loops(curve: Any, offset: Any, bits: int = 48) -> list[GlobalLoop]:
    """All self-intersections of the offset (pieces pairwise, and each piece with itself), classified by the
    sign of <T(t1), N_o(t2)> (sec. 3.4)."""
    C = as_bspline_curve(curve)
    pieces = _pieces(offset)
    hits = self_intersections(offset, bits)
    out = []
    import numpy as np

    t0, t1 = C.domain
    grid = np.linspace(float(t0), float(t1), 4001)
    cpts = C.evaluate(grid)
    for s, t, pt in sorted(hits):
        T = _tangent(pieces, s)
        N, _ = offset_normal(C, _clamp(t, C.domain), 53)
        val = float(T[0]) * float(N[0]) + float(T[1]) * float(N[1])
        samples = np.linspace(float(s), float(t), 66)[1:-1]
        lp = np.array([_point(pieces, x) for x in samples])
        dist = float(np.min(np.hypot(lp[:, None, 0] - cpts[None, :, 0], lp[:, None, 1] - cpts[None, :, 1])))
        out.append(GlobalLoop(s, t, pt, val, "purge" if val < 0 else "keep", dist))
    return out


def _point(pieces, t: float):
    for a, b, P in pieces:
        if float(a) <= t <= float(b):
            return P.evaluate([(t - float(a)) / (float(b) - float(a))])[0]
    return pieces[-1][2].evaluate([1.0])[0]


def _clamp(t: fmpq, dom: tuple[fmpq, fmpq]) -> fmpq:
    return min(max(t, dom[0]), dom[1])


def _tangent(pieces, t: fmpq):
    for a, b, P in pieces:
        if a <= t <= b:
            return P.derivative().evaluate([float((t - a) / (b - a))])[0]
    raise InputError(f"parameter {t} outside the offset's domain")


def trim_global_loops(curve: Any, offset: Any, bits: int = 48) -> Trimmed:
    """Drop the parameter intervals of the loops that :func:`global_loops` purges."""
    loops = [g for g in global_loops(curve, offset, bits) if g.verdict == "purge"]
    t0, t1 = _domain(offset)
    removed = [(g.t1, g.t2) for g in loops]
    kept = _complement(removed, t0, t1)
    return Trimmed(kept, _pieces_between(offset, kept), removed, [g.point for g in loops])


__all__ = [
    "GlobalLoop",
    "Intersection",
    "LocalLoops",
    "Trimmed",
    "global_loops",
    "intersect",
    "local_loops",
    "self_intersections",
    "tangent_product",
    "trim_global_loops",
    "trim_local_loops",
]
