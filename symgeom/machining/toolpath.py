"""Finishing toolpaths for 3-axis ball-end milling from adaptive isocurves (Elber 1992, sec. 5.2).

:func:`plan_toolpath` assembles the pieces:

1. the passes: the adaptive isocurves of :func:`symgeom.machining.isocurves.adaptive_isocurves` with the
   certified scallop criterion (and/or the iso-distance), for a ball of radius R less the *slack*
   ``tolerance + ROUNDING + R 2^-60`` (the chord tolerance, the 4-decimal output rounding, the normal rounding:
   every ideal centre has an emitted path point within the slack, so the true swept ball contains the smaller
   ball the certificate uses);
2. per pass, exact ball centres c = q + R n refined until every chord is within ``tolerance / 2`` of the ideal
   centre curve (:mod:`symgeom.machining.centres`); passes are ordered by level and cut zig-zag (every other
   pass reversed);
3. the tool-tip points (centre - R z) rounded to four decimals, and every emitted move -- cutting chords,
   plunges and retracts -- checked *as rounded* against the whole untrimmed surface by the certified gouge
   check (5.2) (:mod:`symgeom.machining.gouge`) for the clearance R - tolerance - ROUNDING; a vertex whose
   normal has n_z <= 0 (wall, undercut, singular point) is never cut; where a move fails the tool lifts to the
   safe height and re-enters at the next safe vertex; the report lists the lifted stretches (parameters and
   xyz) beside the sampled unreachable regions (:mod:`symgeom.machining.reach`);
4. optionally the measured check (:func:`symgeom.machining.check.scallop_check`) of the emitted program.

Only the ball is modelled: the shank (and the tool holder) are out of scope.

>>> from symgeom.bezier import BezierSurface
>>> from symgeom.machining.isocurves import Coverage, Isocurve
>>> S = BezierSurface([[[0, 0, 0], [0, 4, 0]], [[4, 0, 0], [4, 4, 0]]])       # a 4 x 4 square, z = 0
>>> cov = Coverage(S, "u", [Isocurve(fmpq(k, 4), fmpq(0), fmpq(1)) for k in range(5)], [], None, None, None, fmpq(0))
>>> tp = plan_toolpath(S, tool_radius=1, scallop="1/4", coverage=cov)
>>> tp.report["passes"], tp.report["cutting_length"], tp.report["gouge"]["rejected_moves"]
(5, 20.0, 0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from flint import fmpq

from symgeom.analysis.offset_surface import as_bspline_surface
from symgeom.errors import InputError, ResourceLimitError
from symgeom.exact.coerce import to_rational
from symgeom.exact.guards import LIMITS
from symgeom.machining.centres import CentrePath, centre_path
from symgeom.machining.gcode import ROUNDING, Program, round4
from symgeom.machining.gouge import GougeChecker
from symgeom.machining.reach import Region, certified_free_share, orientation, unreachable_regions

ROUNDING_Q = fmpq(87, 10**6)
"""A rational upper bound of :data:`symgeom.machining.gcode.ROUNDING` (5e-5 sqrt(3) < 8.7e-5)."""
MIN_TOLERANCE = fmpq(1, 100000)
"""The smallest chord tolerance (the output has four decimals)."""
MAX_VERTICES = 400_000
"""Most vertices over all passes."""


@dataclass
class PassPlan:
    """One pass: its isocurve, the refined vertices, rounded tool tips, certified clearance per chord (nan where
    a vertex was not reachable), the cut vertex ranges [i0, i1] (inclusive) and the lifted stretches."""

    index: int
    level: fmpq
    start: fmpq
    end: fmpq
    reversed: bool
    path: CentrePath
    tips: list[tuple[fmpq, fmpq, fmpq] | None]
    clearance: np.ndarray
    cut: list[tuple[int, int]] = field(default_factory=list)
    lifted: list[dict] = field(default_factory=list)


@dataclass
class Toolpath:
    """The plan: passes, the G-code :class:`~symgeom.machining.gcode.Program`, the coverage it came from and
    the report (a JSON-ready dict)."""

    passes: list[PassPlan]
    program: Program
    coverage: Any
    regions: list[Region]
    report: dict
    direction: str


def z_bounds(S: Any) -> tuple[float, float]:
    """(highest control-point z, highest sampled surface z)."""
    from symgeom.bezier.floateval import evaluate_grid

    top, samp = -math.inf, -math.inf
    s = np.linspace(0.0, 1.0, 33)
    for _, P in S.bezier_patches():
        net = P.float_control_net()
        z = net[..., 3] / net[..., 0] if P.rational else net[..., 2]
        top = max(top, float(np.max(z)))
        samp = max(samp, float(np.max(evaluate_grid(net, P.rational, [s, s])[..., 2])))
    return top, samp


def check_surface(S: Any) -> None:
    """Refuse what the 3-axis plan cannot use (not 3-D, weights not positive) or what exceeds its size limits
    (``max_toolpath_degree``, ``max_toolpath_patches`` of :data:`symgeom.exact.guards.LIMITS`)."""
    P0 = S.bezier_patches()[0][1]
    if max(S.degree) > LIMITS.max_toolpath_degree:
        raise ResourceLimitError(
            f"--input: degree {tuple(S.degree)} above the toolpath limit {LIMITS.max_toolpath_degree} per direction "
            "(every interval box and chord bound grows with the degree; --limit max_toolpath_degree=N raises it)"
        )
    if len(S.bezier_patches()) > LIMITS.max_toolpath_patches:
        raise ResourceLimitError(
            f"--input: more than max_toolpath_patches = {LIMITS.max_toolpath_patches} Bezier patches "
            "(--limit max_toolpath_patches=N raises it)"
        )
    dim = P0.ncoords - (1 if P0.rational else 0)
    if dim != 3:
        raise InputError(f"--input: a toolpath needs a surface in 3-space, got {dim} coordinates")
    if S.rational:
        for _, P in S.bezier_patches():
            if not np.all(P.float_control_net()[..., 0] > 0):
                raise InputError("--input: a rational surface needs positive weights for the gouge check")


def plan_toolpath(
    surface: Any,
    *,
    tool_radius: Any,
    scallop: Any,
    iso_distance: Any = None,
    direction: str = "u",
    tolerance: Any = None,
    safe_z: Any = None,
    feed: Any = 600,
    plunge_feed: Any = 200,
    spindle: Any = 10000,
    coverage: Any = None,
    max_isocurves: int = 1024,
    reach_grid: int = 24,
) -> Toolpath:
    """The finishing toolpath of a surface (module docstring). ``coverage``: passes to use instead of
    computing the adaptive isocurves (tests)."""
    S = as_bspline_surface(surface)
    check_surface(S)
    R = to_rational(tool_radius, "--tool-radius")
    H = to_rational(scallop, "--scallop")
    tol = H / 10 if tolerance is None else to_rational(tolerance, "--tolerance")
    if R <= 0 or H <= 0 or tol <= 0:
        raise InputError("--tool-radius, --scallop and --tolerance must be positive")
    if H >= R:
        raise InputError(f"--scallop: must be below the tool radius {R}")
    if tol >= H:
        raise InputError(f"--tolerance: must be below the scallop height {H}")
    if tol < MIN_TOLERANCE:
        if tolerance is None:
            raise InputError(
                f"--scallop: at least {float(10 * MIN_TOLERANCE):g} (the default --tolerance H/10 must be at least "
                f"{float(MIN_TOLERANCE):g}, a tenth of the output step 1e-4)"
            )
        raise InputError(f"--tolerance: at least {float(MIN_TOLERANCE):g} (a tenth of the output step 1e-4)")
    if direction not in ("u", "v"):
        raise InputError(f"--direction: 'u' or 'v', got {direction!r}")
    slack = tol + ROUNDING_Q + R / 2**60
    if H <= slack:
        raise InputError(f"--scallop: must exceed tolerance + output rounding ({float(slack):.6g})")
    ztop, zsamp = z_bounds(S)
    if safe_z is None:
        safe = round4(fmpq(math.ceil((zsamp + 5) * 10000), 10000))
        if float(safe) <= ztop:
            safe = round4(fmpq(math.ceil(ztop * 10000) + 1, 10000))
    else:
        safe = to_rational(safe_z, "--safe-z")
        if float(safe) <= ztop:
            raise InputError(f"--safe-z: must be above the highest control point of the surface, z = {ztop:.4f}")
        safe = round4(safe)
        if float(safe) <= ztop:
            raise InputError(f"--safe-z: must be above z = {ztop:.4f} after rounding to four decimals")
    regions = unreachable_regions(S, R, grid=reach_grid)
    if regions and all(r.kind != "concave radius < R" for r in regions) and sum(r.share for r in regions) >= 1:
        raise InputError("--input: not a height field: no point of the surface faces +z (all walls or undercuts)")
    if coverage is None:
        from symgeom.machining.isocurves import adaptive_isocurves

        _check_pass_count(S, direction, R - slack, H - slack, max_isocurves)

        coverage = adaptive_isocurves(
            S,
            scallop=H,
            iso_distance=iso_distance,
            tool_radius=R,
            slack=slack,
            direction=direction,
            max_isocurves=max_isocurves,
        )
    T = S if direction == "u" else S.transpose()
    sign = orientation(T)
    Rf, tolf = float(R), float(tol)
    required = Rf - tolf - ROUNDING
    passes: list[PassPlan] = []
    total = 0
    for k, iso in enumerate(coverage.isocurves):
        path = centre_path(
            T,
            level=iso.level,
            start=iso.start,
            end=iso.end,
            tool_radius=R,
            target=tol / 2,
            orientation=sign,
            max_vertices=MAX_VERTICES,
        )
        total += len(path.params)
        if total > MAX_VERTICES:
            raise InputError(f"the toolpath needs more than {MAX_VERTICES} points: raise --tolerance or --scallop")
        rev = k % 2 == 1
        if rev:
            path = CentrePath(
                path.params[::-1], path.contacts[::-1], path.normals[::-1], path.centres[::-1], path.chord_bounds[::-1]
            )
        tips = []
        for n, c in zip(path.normals, path.centres):
            if c is None or n is None or n[2] <= 0:
                tips.append(None)
            else:
                tips.append((round4(c[0]), round4(c[1]), round4(c[2] - R)))
        passes.append(PassPlan(k, iso.level, iso.start, iso.end, rev, path, tips, np.full(len(tips) - 1, np.nan)))
    checker = GougeChecker(S)
    _check_chords(passes, checker, Rf, required)
    _make_runs(passes, checker, Rf, required, float(safe))
    runs = [[p.tips[i] for i in range(a, b + 1)] for p, a, b in _runs(passes)]
    program = Program(R, safe, feed, plunge_feed, spindle, runs=runs)
    report = _report(passes, coverage, regions, R, H, tol, safe, required, direction, checker)
    report["certified_reachable_share"] = certified_free_share(S, R)
    return Toolpath(passes, program, coverage, regions, report, direction)


def _check_pass_count(S: Any, direction: str, radius: Any, H: Any, most: int) -> None:
    """Refuse, before any work, a scallop height that needs more than ``most`` passes (``H``: the margin left
    by the slack, H - slack, since the shrunk balls leave the slack at their contact points): the two boundary passes
    are at least the distance d of their middle points apart, and two adjacent passes about
    w = sqrt(8 H / (1/r + kappa)) apart (kappa the normal curvature across the passes, negative where concave);
    8 sqrt(r H) exceeds w unless the surface is concave with a radius below 4/3 r along the whole cross
    direction, so at least d / (8 sqrt(r H)) passes are needed."""
    (u0, u1), (v0, v1) = S.domain
    if direction == "u":
        a, b = S.evaluate((u0 + u1) / 2, v0), S.evaluate((u0 + u1) / 2, v1)
    else:
        a, b = S.evaluate(u0, (v0 + v1) / 2), S.evaluate(u1, (v0 + v1) / 2)
    d = float(np.linalg.norm(np.asarray(a, dtype=float).ravel() - np.asarray(b, dtype=float).ravel()))
    need = d / (8 * math.sqrt(float(radius) * float(H)))
    if need > most:
        raise InputError(
            f"--scallop: needs at least {int(need)} passes for this surface and tool (more than {most}; the "
            f"margin left above the tolerance and the output rounding is {float(H):.3g}); raise --scallop or "
            "--max-isocurves"
        )


def _centre(t: tuple[fmpq, fmpq, fmpq], R: float) -> list[float]:
    return [float(t[0]), float(t[1]), float(t[2]) + R]


def _check_chords(passes: list[PassPlan], checker: GougeChecker, R: float, required: float) -> None:
    A, B, where = [], [], []
    for p in passes:
        for i in range(len(p.tips) - 1):
            a, b = p.tips[i], p.tips[i + 1]
            if a is None or b is None:
                continue
            A.append(_centre(a, R))
            B.append(_centre(b, R))
            where.append((p, i))
    if not A:
        return
    res = checker.check(A, B, required)
    for (p, i), c, ok in zip(where, res.clearance, res.ok):
        if ok:
            p.clearance[i] = c
        else:
            p.clearance[i] = min(c, required) - 1e-9 if np.isfinite(c) else -np.inf


def _make_runs(passes: list[PassPlan], checker: GougeChecker, R: float, required: float, safe: float) -> None:
    """Cut ranges per pass: maximal chains of certified chords whose plunge and retract are certified too."""
    for p in passes:
        good = [bool(np.isfinite(c) and c >= required) for c in p.clearance]
        runs, i = [], 0
        while i < len(good):
            if not good[i]:
                i += 1
                continue
            j = i
            while j < len(good) and good[j]:
                j += 1
            runs.append([i, j])  # vertices i .. j
            i = j
        p.cut = runs
    for _ in range(64):
        A, B, where = [], [], []
        for p in passes:
            for r in p.cut:
                for end, k in ((0, r[0]), (1, r[1])):
                    c = _centre(p.tips[k], R)
                    A.append(c)
                    B.append([c[0], c[1], safe + R])
                    where.append((p, r, end))
        if not A:
            break
        res = checker.check(A, B, required)
        changed = False
        for (_p, r, end), ok in zip(where, res.ok):
            if ok:
                continue
            changed = True
            if end == 0:
                r[0] += 1
            else:
                r[1] -= 1
        if not changed:
            break
        for p in passes:
            p.cut = [r for r in p.cut if r[1] > r[0]]
    for p in passes:
        p.cut = [(a, b) for a, b in p.cut if b > a]
        p.lifted = _lifted(p)


def _lifted(p: PassPlan) -> list[dict]:
    """The stretches of a pass not cut: parameter range and xyz box of their contact points."""
    covered = np.zeros(len(p.tips), dtype=bool)
    for a, b in p.cut:
        covered[a : b + 1] = True
    out = []
    i = 0
    while i < len(covered):
        if covered[i]:
            i += 1
            continue
        j = i
        while j < len(covered) and not covered[j]:
            j += 1
        lo, hi = max(0, i - 1), min(len(covered) - 1, j)
        ts = [float(p.path.params[k]) for k in range(lo, hi + 1)]
        pts = np.array([[float(x) for x in p.path.contacts[k]] for k in range(lo, hi + 1)])
        reason = "n_z <= 0 or singular normal" if any(p.tips[k] is None for k in range(i, j)) else "gouge check"
        out.append(
            {
                "t_range": [min(ts), max(ts)],
                "xyz_box": [*pts.min(axis=0).tolist(), *pts.max(axis=0).tolist()],
                "reason": reason,
            }
        )
        i = j
    return out


def _runs(passes: list[PassPlan]):
    for p in passes:
        for a, b in p.cut:
            yield p, a, b


def _report(passes, coverage, regions, R, H, tol, safe, required, direction, checker) -> dict:
    length = 0.0
    clear = []
    rejected = 0
    checked = 0
    for p in passes:
        for c in p.clearance:
            if np.isnan(c):
                continue
            checked += 1
            if not c >= required:
                rejected += 1
        for a, b in p.cut:
            pts = np.array([[float(x) for x in p.tips[k]] for k in range(a, b + 1)])
            length += float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
            clear.extend(p.clearance[a:b].tolist())
    lifted = [dict(pass_index=p.index, level=float(p.level), **s) for p in passes for s in p.lifted]
    cert = coverage.max_scallop
    chord = max((b for p in passes for b in p.path.chord_bounds), default=0.0)
    return {
        "passes": len(passes),
        "direction": direction,
        "runs": sum(len(p.cut) for p in passes),
        "points": sum(len(p.tips) for p in passes),
        "cutting_length": round(length, 4),
        "tool_radius": str(R),
        "scallop": str(H),
        "tolerance": str(tol),
        "safe_z": float(safe),
        "certified_max_scallop": None if cert is None else float(cert),
        "certified_max_scallop_exact": None if cert is None else str(cert),
        "uncertified_pairs": len(getattr(coverage, "uncertified", [])),
        "max_chord_deviation_bound": chord,
        "gouge": {
            "required_clearance": required,
            "min_certified_clearance": min(clear) if clear else None,
            "checked_moves": checked,
            "rejected_moves": rejected,
            "tiles": checker.tiles,
        },
        "lifted": lifted,
        "unreachable_regions": [r.to_json() for r in regions],
        "shank": "out of scope: only the ball is checked",
    }


def left_alone(tp: Toolpath, uv: Any) -> np.ndarray:
    """Which parameter points (rows (u, v) of ``uv``) the plan leaves alone: inside an unreachable region's box,
    or in a strip of an adjacent pair (Def. 5.3) next to a lifted stretch of one of its two passes (without
    pairs: the strips to the neighbouring levels)."""
    uv = np.asarray(uv, dtype=float).reshape(-1, 2)
    u, v = uv[:, 0], uv[:, 1]
    out = np.zeros(len(uv), dtype=bool)
    for reg in tp.regions:
        out |= (u >= reg.uv_box[0]) & (u <= reg.uv_box[1]) & (v >= reg.uv_box[2]) & (v <= reg.uv_box[3])
    t, lev = (u, v) if tp.direction == "u" else (v, u)
    pairs = list(getattr(tp.coverage, "pairs", []))
    isos = tp.coverage.isocurves
    levels = sorted({float(p.level) for p in tp.passes})
    for p in tp.passes:
        for s in p.lifted:
            t0, t1 = s["t_range"]
            strips = [
                (float(isos[q.lower].level), float(isos[q.upper].level), max(t0, float(q.start)), min(t1, float(q.end)))
                for q in pairs
                if p.index in (q.lower, q.upper) and float(q.start) <= t1 and float(q.end) >= t0
            ]
            if not pairs:
                k = levels.index(float(p.level))
                strips = [(levels[max(0, k - 1)], levels[min(len(levels) - 1, k + 1)], t0, t1)]
            for lo, hi, a, b in strips:
                out |= (t >= a) & (t <= b) & (lev >= lo) & (lev <= hi)
    return out


__all__ = ["ROUNDING_Q", "PassPlan", "Toolpath", "check_surface", "left_alone", "plan_toolpath"]
