"""Benchmarks of chapter 5 (Elber 1992, Tables 5.1 and 5.2 in spirit): adaptive isocurves and layouts.

Table 5.1 gives, for a B-spline ruled surface of three Bezier patches, a 56-patch knight and a seven-surface house,
the number of adaptive isocurves and the time; Table 5.2 the layout times of five models. Neither gives the
geometry or the tolerances, so the same kinds of surfaces are built here and the thesis's point is measured: the
adaptive isocurves (Alg. 5.1, :func:`symgeom.machining.isocurves.adaptive_isocurves`, iso-distance criterion)
against the fewest **uniform** isocurves with the same certificate (every adjacent pair has Delta^2 <= delta^2
on the whole domain, exactly: the same polynomials :func:`~symgeom.machining.isocurves.iso_distance_polynomials`,
f = num - delta^2 den <= 0 on [0, 1] decided by exact root isolation), count, total pass length and time.

* ``isocurves-ruled``: a ruled B-spline surface, cubic in u with three Bezier pieces, linear in v (the rulings
  grow from 1 to 10 long, so the passes needed vary along u), passes along u, delta = 1/4;
* ``isocurves-56-patches``: a bicubic B-spline height field with 8 x 7 = 56 Bezier patches (the knight's
  count), delta = 1/4;
* ``layout-ruled``, ``layout-56-patches``: Alg. 5.2 and the unrolling (:func:`symgeom.machining.drawing.layout`)
  with splits at the maxima of kappa_n^v against the pseudo-code's midpoint splits, same tolerance, both
  certified by (5.5): pieces and time.

The uniform baseline's count is found outside the timing (the smallest N with a certificate, scanning up from a
float estimate and checking N - 1 fails); the timed baseline certifies that N, which is the least work a uniform
method must do.

>>> from symgeom.bench.harness import cases
>>> {'isocurves-ruled', 'isocurves-56-patches', 'layout-ruled', 'layout-56-patches'} <= set(cases())
True
>>> S = ruled_three_patches()
>>> uniform_levels(S, "1/4", 40) is None, len(uniform_levels(S, "1/4", 41))   # 41 strips: the fewest uniform
(True, 42)
"""

from __future__ import annotations

from typing import Any

import numpy as np
from flint import fmpq, fmpq_poly

from symgeom.bench.harness import CaseResult, case, goal, time_interleaved
from symgeom.bspline import BSplineSurface, KnotVector
from symgeom.errors import VerificationError
from symgeom.exact.coerce import to_rational
from symgeom.exact.realroots import isolate_roots


def ruled_three_patches() -> BSplineSurface:
    """A ruled surface (1 - v) C1(u) + v C2(u), C1, C2 cubic B-splines of three Bezier pieces each."""
    ku = KnotVector([0, 0, 0, 0, 1, 2, 3, 3, 3, 3], 3)
    kv = KnotVector([0, 0, 1, 1], 1)
    r1 = [[0, 0, 0], [2, 1, 0], [4, -1, 1], [6, 0, 0], [8, 1, 0], [10, 0, 0]]
    r2 = [[0, 1, 0], [2, 2, 1], [4, 4, 0], [6, 5, 1], [8, 9, 0], [10, 10, 1]]
    return BSplineSurface((3, 1), (ku, kv), [[a, b] for a, b in zip(r1, r2)])


def height_field_56() -> BSplineSurface:
    """A bicubic B-spline height field over [0, 8] x [0, 7], 11 x 10 control points, 8 x 7 = 56 patches."""
    ku = KnotVector([0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 8, 8, 8], 3)
    kv = KnotVector([0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7], 3)
    gu, gv = ku.greville(), kv.greville()
    z = [[fmpq((3 * i * i + 5 * j * j + 7 * i * j) % 11, 5) for j in range(10)] for i in range(11)]
    return BSplineSurface((3, 3), (ku, kv), [[[gu[i], gv[j], z[i][j]] for j in range(10)] for i in range(11)])


# ---- the uniform baseline --------------------------------------------------------------------------------------
def _nonpositive(f: fmpq_poly) -> bool:
    """f <= 0 on [0, 1], exactly: at both ends and at a point of every gap between its isolated roots."""
    if f.is_zero():
        return True
    if f(0) > 0 or f(1) > 0:
        return False
    cuts = sorted({fmpq(0), fmpq(1), *[x for r in isolate_roots(f, fmpq(0), fmpq(1)) for x in (r.lo, r.hi)]})
    return all(f((a + b) / 2) <= 0 for a, b in zip(cuts, cuts[1:]))


def uniform_levels(surface: Any, iso_distance: Any, n: int) -> list[fmpq] | None:
    """The n + 1 uniform levels of passes along u if every adjacent pair is certified Delta^2 <= delta^2 over the
    whole domain (the iso-distance certificate of Alg. 5.1), else None."""
    from symgeom.machining.isocurves import iso_distance_polynomials
    from symgeom.machining.scallop import PatchGrid

    G = PatchGrid(surface, "u")
    d2 = to_rational(iso_distance, "iso_distance") ** 2
    va, vb = G.v_domain
    levels = [va + (vb - va) * fmpq(k, n) for k in range(n + 1)]
    for v1, v2 in zip(levels, levels[1:]):
        for i in range(len(G.tb) - 1):
            num, den = iso_distance_polynomials(G, v1, v2, i)
            if not _nonpositive(num - d2 * den):
                return None
    return levels


def fewest_uniform(surface: BSplineSurface, iso_distance: Any) -> int:
    """The smallest n whose uniform levels are certified (from a float estimate, checking n - 1 fails)."""
    (ua, ub), (va, vb) = surface.domain
    u, v = np.meshgrid(np.linspace(float(ua), float(ub), 200), np.linspace(float(va), float(vb), 200))
    h = 1e-6
    Sv = (surface.evaluate(u.ravel(), v.ravel() + h) - surface.evaluate(u.ravel(), v.ravel() - h)) / (2 * h)
    n = max(1, int(np.ceil(float(vb - va) * np.linalg.norm(Sv, axis=1).max() / float(to_rational(iso_distance, "d")))))
    while uniform_levels(surface, iso_distance, n) is None:
        n += 1
    while n > 1 and uniform_levels(surface, iso_distance, n - 1) is not None:
        n -= 1
    return n


def pass_length(surface: BSplineSurface, level: Any, start: Any, end: Any, samples: int = 129) -> float:
    """Float length of the pass S(t, level), t in [start, end] (polyline of ``samples`` points)."""
    t = np.linspace(float(start), float(end), samples)
    P = surface.evaluate(t, np.full_like(t, float(level)))
    return float(np.linalg.norm(np.diff(P, axis=0), axis=1).sum())


def sampled_max_gap(surface: BSplineSurface, passes: list[tuple[Any, Any, Any]], samples: int = 161) -> float:
    """The largest distance between consecutive passes (level, start, end) covering t, at ``samples`` values of t:
    an independent float check of a coverage (<= delta for both methods)."""
    (ua, ub), _ = surface.domain
    worst = 0.0
    spans = [(float(lv), float(a), float(b)) for lv, a, b in passes]
    for t in np.linspace(float(ua), float(ub), samples):
        lv = sorted(x for x, a, b in spans if a <= t <= b)
        P = surface.evaluate(np.full(len(lv), t), np.array(lv))
        worst = max(worst, float(np.linalg.norm(np.diff(P, axis=0), axis=1).max()))
    return worst


def _isocurve_case(name: str, title: str, S: BSplineSurface, delta: str, repeat: int) -> CaseResult:
    from symgeom.machining.isocurves import adaptive_isocurves

    n = fewest_uniform(S, delta)
    (t_ad, cov), (t_un, levels) = time_interleaved(
        [
            (
                f"symgeom adaptive_isocurves (Alg. 5.1), delta = {delta}",
                lambda: adaptive_isocurves(S, iso_distance=delta),
            ),
            (f"uniform: certify the {n + 1} fewest uniform isocurves", lambda: uniform_levels(S, delta, n)),
        ],
        repeat,
    )
    d2 = to_rational(delta, "delta") ** 2
    if levels is None or not cov.max_iso_distance_sq <= d2:
        raise VerificationError(f"{name}: a coverage is not certified Delta^2 <= delta^2")
    (ua, ub), _ = S.domain
    gaps = (
        sampled_max_gap(S, [(c.level, c.start, c.end) for c in cov.isocurves]),
        sampled_max_gap(S, [(v, ua, ub) for v in levels]),
    )
    if max(gaps) > float(to_rational(delta, "delta")) * (1 + 1e-9):
        raise VerificationError(f"{name}: a sampled gap between passes exceeds delta: {gaps}")
    len_ad = sum(pass_length(S, c.level, c.start, c.end) for c in cov.isocurves)
    len_un = sum(pass_length(S, v, ua, ub) for v in levels)
    count_ratio = len(levels) / len(cov.isocurves)
    length_ratio = len_un / len_ad
    return CaseResult(
        name,
        title,
        [t_ad, t_un],
        {
            "uniform / adaptive isocurves": count_ratio,
            "uniform / adaptive pass length": length_ratio,
            "uniform certify / adaptive time": t_un.median_ms / t_ad.median_ms,
        },
        {"adaptive needs less pass length": goal(length_ratio, ">=", 1.0, of="uniform / adaptive pass length")},
        [
            f"adaptive: {len(cov.isocurves)} isocurves (subisocurves count one each), total pass length {len_ad:.1f}; "
            f"uniform: {len(levels)} full isocurves, length {len_un:.1f} (with {n - 1} uniform strips the "
            "certificate fails); both certified Delta^2 <= delta^2 exactly; sampled at 161 t the largest gap "
            f"between passes is {gaps[0]:.4f} (adaptive) and {gaps[1]:.4f} (uniform) <= delta = {delta}",
            "Table 5.1 (SGI R3000, 25 MHz): 61 isocurves in 5.6 s for the 3-patch ruled surface, 122 in 54.3 s "
            "for the 56-patch knight; its delta and geometry are not given, so only the kind of result compares",
        ],
    )


@case("isocurves-ruled")
def bench_isocurves_ruled(repeat: int = 5) -> CaseResult:
    return _isocurve_case(
        "isocurves-ruled",
        "adaptive vs fewest uniform isocurves, B-spline ruled surface of 3 cubic Bezier patches (Table 5.1 row 1)",
        ruled_three_patches(),
        "1/4",
        repeat,
    )


@case("isocurves-56-patches")
def bench_isocurves_56(repeat: int = 5) -> CaseResult:
    return _isocurve_case(
        "isocurves-56-patches",
        "adaptive vs fewest uniform isocurves, bicubic B-spline height field of 56 patches (Table 5.1, knight)",
        height_field_56(),
        "1/4",
        repeat,
    )


def _layout_case(name: str, title: str, S: BSplineSurface, tol: str, repeat: int) -> CaseResult:
    from symgeom.machining.drawing import layout

    (t_c, Lc), (t_m, Lm) = time_interleaved(
        [
            (f"symgeom layout, splits at kappa_n^v maxima, tolerance {tol}", lambda: layout(S, tol, direction="u")),
            (
                f"layout with midpoint splits (Alg. 5.2 pseudo-code), tolerance {tol}",
                lambda: layout(S, tol, direction="u", split="midpoint"),
            ),
        ],
        repeat,
    )
    t2 = to_rational(tol, "tol") ** 2
    for L in (Lc, Lm):
        A = L.approximation
        if not (A.tolerance_met and all(p.bound_sq <= t2 for p in A.pieces)):
            raise VerificationError(f"{name}: a layout misses the tolerance")
    nc, nm = len(Lc.approximation.pieces), len(Lm.approximation.pieces)
    dist = max(F.distortion for F in Lc.flats)
    return CaseResult(
        name,
        title,
        [t_c, t_m],
        {"midpoint / curvature pieces": nm / nc, "midpoint / curvature time": t_m.median_ms / t_c.median_ms},
        {},
        [
            f"curvature splits: {nc} pieces, largest layout distortion {dist:.2e}; midpoint splits: {nm} pieces; "
            "both certified by (5.5)",
            "Table 5.2 (SGI R3000): 1.4 s (tube) to 150 s (F16); no tolerances or piece counts are given",
        ],
    )


@case("layout-ruled")
def bench_layout_ruled(repeat: int = 5) -> CaseResult:
    S = ruled_three_patches()
    return _layout_case(
        "layout-ruled",
        "layout (Alg. 5.2 + unrolling) of the 3-patch ruled surface across its rulings (Table 5.2 in spirit)",
        S.transpose(),
        "1/10",
        repeat,
    )


@case("layout-56-patches")
def bench_layout_56(repeat: int = 5) -> CaseResult:
    return _layout_case(
        "layout-56-patches",
        "layout (Alg. 5.2 + unrolling) of the 56-patch bicubic height field (Table 5.2 in spirit)",
        height_field_56(),
        "1/10",
        repeat,
    )


__all__ = [
    "bench_isocurves_56",
    "bench_isocurves_ruled",
    "bench_layout_56",
    "bench_layout_ruled",
    "fewest_uniform",
    "height_field_56",
    "pass_length",
    "ruled_three_patches",
    "sampled_max_gap",
    "uniform_levels",
]
