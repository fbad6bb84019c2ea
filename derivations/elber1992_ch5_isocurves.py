"""Elber 1992, sec. 5.2.1: adaptive isocurves (Alg. 5.1) and the claims C5.1-C5.3 of the research notes.

Every result is re-derived through symgeom.machining.isocurves (exact rationals, exact zero sets); the coverage
check of C5.2 uses sympy's root isolation on Delta^2 built through the Bezier algebra, independently of the
power-basis pieces the algorithm uses.
"""

from __future__ import annotations

import sympy as sp
from flint import fmpq

from derivations import ELBER
from symgeom.bezier import BezierSurface
from symgeom.machining.isocurves import adaptive_isocurves, iso_distance_polynomials
from symgeom.machining.scallop import PatchGrid
from symgeom.verify import Erratum, Proved, check, result

STRIP = [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 2, 0]]]  # (u, v (1 + u), 0): elber.md sec. 7.2 no. 8


def _rect(L: int) -> BezierSurface:
    return BezierSurface([[[0, 0, 0], [0, L, 0]], [[1, 0, 0], [1, L, 0]]])


def _nonpositive(P: sp.Poly, a: sp.Rational, b: sp.Rational) -> bool:
    if P.is_zero:
        return True
    pts = {a, b}
    for (lo, hi), _m in P.intervals(inf=a, sup=b):
        pts |= {max(a, min(b, sp.Rational(lo))), max(a, min(b, sp.Rational(hi)))}
    pts = sorted(pts)
    pts += [(x + y) / 2 for x, y in zip(pts, pts[1:])]
    return all(P(x) <= 0 for x in pts)


def _coverage_holds(S: BezierSurface, cov, delta: fmpq) -> int:
    """Check Delta^2 <= delta^2 exactly on every pair; returns the number of pairs checked."""
    u = sp.Symbol("u")
    d2 = sp.Rational(str(delta)) ** 2
    for p in cov.pairs:
        lo, hi = cov.isocurves[p.lower], cov.isocurves[p.upper]
        C1 = S.isocurve("v", lo.level).to_sympy(u)
        C2 = S.isocurve("v", hi.level).to_sympy(u)
        num, den = sp.fraction(sp.together(sum((a - b) ** 2 for a, b in zip(C1, C2))))
        a, b = sp.Rational(str(p.start)), sp.Rational(str(p.end))
        check(_nonpositive(sp.Poly(num - d2 * den, u), a, b), f"Delta^2 > delta^2 on pair {p}")
    return len(cov.pairs)


@result(
    "elber1992.alg5.1",
    method="identity",
    title="Alg. 5.1: adaptive isocurves with an iso-distance tolerance",
    source=f"{ELBER}, sec. 5.2.1, Alg. 5.1",
    printed="AdapIsoCurveAux(S, delta, {C1, C2}): Delta12^2(u) <= ||C1(u) - C2(u)||_2; if Delta12^2 < delta^2 for "
    "all u return (empty set); else if > delta^2 for all u: C12 <= middle isocurve, return Aux({C1, C12}) U "
    "Aux({C12, C2}); else subdivide {C1, C2} at all u with Delta12^2(u) = delta^2 and return the union",
)
def alg5_1():
    S = BezierSurface(STRIP)
    delta = fmpq(3, 2)
    cov = adaptive_isocurves(S, iso_distance=delta)
    levels = [(c.level, c.start, c.end) for c in cov.isocurves]
    check(levels == [(0, 0, 1), (fmpq(1, 2), fmpq(1, 2), 1), (1, 0, 1)], f"strip passes {levels}")
    # the printed recursion returns only empty sets and unions of them: it emits nothing
    check(len(cov.isocurves) == 3, "the corrected recursion emits the two boundaries and one middle subisocurve")
    # the split point of the first pair is the root of Delta^2 - delta^2 = (1 + u)^2 - 9/4, u = 1/2
    check(cov.pairs[0].end == fmpq(1, 2), "the first pair splits at u = delta / (v2 - v1) - 1 = 1/2")
    # the power-of-two rectangle: Delta^2 == delta^2 identically, every u a root of the printed third branch
    G = PatchGrid(_rect(4), "u")
    num, den = iso_distance_polynomials(G, fmpq(0), fmpq(1, 4), 0)
    check(num - den == 0, "Delta^2 - delta^2 should vanish identically for (u, 4v, 0), delta = 1, gap 1/4")
    n4 = len(adaptive_isocurves(_rect(4), iso_distance=1).isocurves)
    check(n4 == 5, f"the identically-equal case must terminate with 5 passes, got {n4}")
    npairs = _coverage_holds(S, cov, delta)
    return Erratum(
        wrong="(1) the recursion never emits a curve (it returns only the empty set and unions); (2) Delta12^2 "
        "is assigned the norm ||C1 - C2||_2, not its square; (3) 'middle isocurve' is not defined; (4) the "
        "third branch, with irrational roots rounded, loops on tangential roots and rounding slivers, and with "
        "Delta^2 == delta^2 identically (L / delta a power of two) every u is a root; (5) the iso-distance "
        "bounds the distance of points at the same u only, not the scallop (the thesis concedes it is a "
        "necessary condition)",
        corrected="emit C12 in the middle branch and C1, C2 at the top level; Delta^2 = ||C1 - C2||^2 (rational: "
        "the numerator ||X1 w2 - X2 w1||^2 - delta^2 w1^2 w2^2); C12 = S(., (v1 + v2)/2) restricted to the "
        "common domain U; exact zero sets, isolating intervals of irrational roots joined to the far side, "
        "even-multiplicity roots no split, Delta^2 == delta^2 close; a certified scallop bound for a ball-end "
        "tool as a second criterion (symgeom.machining.scallop)",
        evidence=f"the corrected algorithm on the strip (u, v (1 + u), 0) with delta = 3/2 gives the passes "
        f"v = 0, 1 and the subisocurve v = 1/2 on [1/2, 1], split at the exact root u = 1/2; all {npairs} "
        f"adjacent pairs satisfy Delta^2 <= delta^2 (sympy root isolation of the numerator on each common "
        f"domain); (u, 4 v, 0) with delta = 1 has Delta^2 - delta^2 == 0 at gap 1/4 and terminates with 5 passes",
        kind="thesis",
    )


@result(
    "elber1992.alg5.1.degree",
    method="identity",
    title="C5.1: the degree of the squared iso-distance",
    source=f"{ELBER}, sec. 5.2, Def. 5.4 (5.1); elber.md C5.1",
    printed="Delta12^2(u) is represented symbolically using difference, sum and product",
)
def alg5_1_degree():
    S = BezierSurface([[[i, j, (i * j + 2 * i) % 5] for j in range(4)] for i in range(4)])  # bicubic
    num, den = iso_distance_polynomials(PatchGrid(S, "u"), fmpq(1, 5), fmpq(2, 3), 0)
    check(num.degree() == 6 and den == 1, f"polynomial bicubic: degree {num.degree()}, expected 2p = 6")
    # rational: the exact quarter cylinder, quadratic along the passes (weights 1, 1, 2)
    net = []
    for (x, z), w in zip([(2, 0), (2, 2), (0, 2)], [1, 1, 2]):
        net.append([[w, w * x, 0, w * z], [w, w * x, w * 3, w * z]])
    C = BezierSurface(net, rational=True)
    num_r, den_r = iso_distance_polynomials(PatchGrid(C, "v"), fmpq(0), fmpq(1, 3), 0)
    # along v (lines) the passes are linear: p = 1, numerator degree <= 4p; across: quadratic passes
    num_u, den_u = iso_distance_polynomials(PatchGrid(C, "u"), fmpq(0), fmpq(1, 3), 0)
    check(num_u.degree() <= 8 and den_u.degree() == 8, f"rational p = 2: degrees {num_u.degree()}, {den_u.degree()}")
    # for the cylinder the passes along the arc at two heights differ by a constant: Delta^2 = 1 exactly
    check(num_u == den_u, "passes along the arc at heights 0 and 1 (distance 1) must give Delta^2 == 1")
    return Proved(
        f"exact: a bicubic gives Delta^2 of degree 2p = 6 per span; the rational quarter cylinder (p = 2 along "
        f"the arc) gives numerator ||X1 w2 - X2 w1||^2 of degree {num_u.degree()} <= 4p = 8 over w1^2 w2^2 of "
        f"degree 8 (the numerator drops here because Delta is constant), and along the lines (p = 1) degrees "
        f"{num_r.degree()} / {den_r.degree()}"
    )


@result(
    "elber1992.alg5.1.coverage",
    method="identity",
    title="C5.2: after Alg. 5.1 (corrected) every adjacent pair is within delta on its common domain",
    source=f"{ELBER}, sec. 5.2.1, Def. 5.1, 5.3; elber.md C5.2",
    printed="a middle curve is added only when the iso-distance exceeds delta ... the resulting adjacent "
    "iso-distances are rarely less than delta/2",
)
def alg5_1_coverage():
    total = 0
    S = BezierSurface(STRIP)
    for delta in (fmpq(1, 3), fmpq(2, 5), fmpq(7, 10)):
        cov = adaptive_isocurves(S, iso_distance=delta)
        total += _coverage_holds(S, cov, delta)
        for p in cov.pairs:  # split points are the known rationals delta / gap - 1 or the ends
            gap = cov.isocurves[p.upper].level - cov.isocurves[p.lower].level
            for x in (p.start, p.end):
                ok = x in (0, 1) or any(x == delta / (gap * fmpq(2) ** k) - 1 for k in range(-4, 5))
                check(ok, f"split point {x} is not of the form delta / gap - 1")
    B = BezierSurface([[[i, j, [0, 1, -1][(i + 2 * j) % 3]] for j in range(3)] for i in range(3)])
    cov = adaptive_isocurves(B, iso_distance=fmpq(1, 2))
    total += _coverage_holds(B, cov, fmpq(1, 2))
    return Proved(
        f"{total} adjacent pairs (the strip with delta = 1/3, 2/5, 7/10 and a biquadratic with delta = 1/2) "
        f"satisfy Delta^2 - delta^2 <= 0 on their common domain, checked by sympy's exact root isolation of "
        f"the numerator and the sign at the interval ends and between them; every strip split point is "
        f"delta / gap - 1 exactly"
    )


@result(
    "elber1992.alg5.1.count",
    method="identity",
    title="C5.3: the uniform rectangle needs 2^k + 1 isocurves",
    source=f"{ELBER}, sec. 5.2.1; elber.md C5.3",
    printed="(notes, from the printed Alg. 5.1) for (u, L v, 0) the count is 2^k + 1, k the least integer with "
    "L / 2^k < delta; if L / 2^j = delta exactly, Delta^2 == delta^2 and the implementation must treat it as "
    "close enough (then k is the least with L / 2^k <= delta)",
)
def alg5_1_count():
    rows = []
    for L, delta in ((3, fmpq(1)), (8, fmpq(9, 10)), (5, fmpq(5, 16)), (4, fmpq(1)), (8, fmpq(1))):
        k = 0
        while fmpq(L) / 2**k > delta:
            k += 1
        n = len(adaptive_isocurves(_rect(L), iso_distance=delta).isocurves)
        check(n == 2**k + 1, f"L = {L}, delta = {delta}: {n} passes, expected {2**k + 1}")
        rows.append(f"L = {L}, delta = {delta}: {n}")
    return Proved(
        "exact counts, with Delta^2 == delta^2 (L / 2^j = delta) counted as close as the notes require (the "
        "printed third branch would split at every u there): " + "; ".join(rows)
    )
