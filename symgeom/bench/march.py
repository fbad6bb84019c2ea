"""Benchmark of the numeric marcher (issue 9): time per spine, and accuracy against the requested tolerance.

* **time per spine** (``march``: starting point, Algorithm Spine, tracing in both directions) on the paper's kind
  of examples and on configurations with exact blends; the paper reports under 3 s per spine on a Pentium III;
* **baseline, the same run**: the alternative the paper rejects as too costly ("by repeating the same routine
  with different points on the edge curve ... the computation cost may be too large"): Algorithm Spine (RK4 from
  the edge) started afresh from edge points at the same spacing as the marched spine points (the edge points are
  taken from a march of radius 0, not timed); both must land on the same spine (checked);
* **reference**: symgeom's exact closed-form blend of the same configuration (Dahl 2014) in the same run;
* **residual against tolerance**: march + fit at tolerances 1e-6, 1e-8, 1e-10 on the elliptic plane/cone blend,
  the distance of the fitted spine from the exact spine (goal: within the tolerance).

>>> from symgeom.bench.harness import cases
>>> {'march'} <= set(cases())
True
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from symgeom.bench.harness import CaseResult, case, goal, time_interleaved
from symgeom.errors import VerificationError


def _configs():
    from symgeom.bezier import BezierSurface
    from symgeom.blends.catalogue import cylinder_cylinder
    from symgeom.blends.plane_cone import plane_cone_blend
    from symgeom.laguerre import Cone
    from symgeom.numeric import face_from, parse_bounds

    box12 = parse_bounds([[-12, -12, -12], [12, 12, 12]])
    box6 = parse_bounds([[-6, -6, -6], [6, 6, 6]])
    box4 = parse_bounds([[-4, -4, -4], [4, 4, 4]])
    pc = plane_cone_blend("elliptic", 5, 3, 1, "7/20")
    cc = cylinder_cylinder("3/5", "4/5", "16/25", 1, "3/10")
    zs = [[0, Fraction(1, 2), 0, Fraction(-1, 2)], [Fraction(1, 2), 1, Fraction(1, 2), 0]]
    zs += [[0, Fraction(-1, 2), 1, Fraction(1, 2)], [Fraction(-1, 2), 0, Fraction(1, 2), 1]]
    free = BezierSurface([[[-3 + 2 * i, -3 + 2 * j, zs[i][j]] for j in range(4)] for i in range(4)])
    cyl = Cone([Fraction(3, 10), Fraction(-1, 5), 0, -1], [Fraction(3, 10), Fraction(-1, 5), 1, -1])
    return [
        (
            "plane/cone (Dahl Thm 2.6, exact)",
            face_from(pc.surfaces[0], bounds=box12),
            face_from(pc.surfaces[1], bounds=box12),
            1,
            ("plane-cone", pc),
        ),
        (
            "cylinder/cylinder (Dahl Thm 2.19, exact, 2 singular points)",
            face_from(cc.surfaces[0], bounds=box6),
            face_from(cc.surfaces[1], bounds=box6),
            cc.radius,
            ("catalogue", cc),
        ),
        (
            "cylinder/free-form bicubic (paper Fig. 8), r = 1/2",
            face_from(cyl, bounds=box4),
            face_from(free),
            Fraction(1, 2),
            None,
        ),
    ]


def _baseline(f1, f2, R, spacing_points: int):
    """Algorithm Spine from fresh edge points (the paper's rejected alternative), one per marched point."""
    from symgeom.numeric import FLOAT, Pair, march
    from symgeom.numeric.radius import ConstantRadius
    from symgeom.numeric.spine import spine_from_edge

    edge = march(f1, f2, 0, tolerance=1e-6)
    samples = edge.samples
    idx = np.linspace(0, len(samples) - 1, spacing_points).astype(int)
    pair = Pair(f1, f2, FLOAT)
    law = ConstantRadius(R)
    starts = [samples[i].a for i in idx]

    def run():
        out = []
        for e in starts:
            a, _r = spine_from_edge(pair, e, law, 1e-12, point_tol=4e-16 * max(f1.scale(), f2.scale()))
            out.append(([float(x) for x in a.p], float(a.r1), float(a.r2)))
        return out

    return run


@case("march")
def bench_march(repeat: int = 7) -> CaseResult:
    from symgeom.blends.catalogue import build
    from symgeom.blends.plane_cone import plane_cone_blend
    from symgeom.numeric import march
    from symgeom.numeric.march import polyline_distance
    from symgeom.numeric.result import marched_blend

    timings, ratios, goals, notes = [], {}, {}, []
    for name, f1, f2, R, exact_ref in _configs():
        n = len(march(f1, f2, R).samples)  # the baseline starts from as many edge points as the march has points
        march_name = f"march one spine: {name}"
        calls = [
            (march_name, lambda f1=f1, f2=f2, R=R: march(f1, f2, R)),
            (f"baseline: Algorithm Spine from {n} edge points: {name}", _baseline(f1, f2, R, n)),
        ]
        if exact_ref is not None:
            kind, obj = exact_ref
            if kind == "plane-cone":
                fn = lambda: plane_cone_blend("elliptic", 5, 3, 1, "7/20")  # noqa: E731
            else:
                fn = lambda obj=obj: build(obj)  # noqa: E731
            what = "canonical family cached after the first call" if kind == "plane-cone" else "Alg. 2.13"
            calls.append((f"reference: symgeom exact blend ({what}): {name}", fn))
        timed = time_interleaved(calls, repeat)
        (t_m, res), (t_b, out) = timed[0], timed[1]
        timings += [t for t, _r in timed]
        goals[f"{name}: time per spine <= 3 s (paper, Pentium III)"] = goal(
            t_m.median_ms / 1e3, "<=", 3.0, of=march_name
        )
        spine = [[float(x) for x in s.a.p] for s in res.samples]
        seg = max(np.linalg.norm(np.diff(np.array(spine), axis=0), axis=1))
        if max(polyline_distance(p, spine) for p, _r1, _r2 in out) > seg:
            raise VerificationError(f"{name}: the baseline's spine points are not on the marched spine")
        resid = max(max(abs(r1 - float(R)), abs(r2 - float(R))) for _p, r1, r2 in out)
        ratios[f"baseline (Algorithm Spine per point) / march: {name}"] = t_b.median_ms / t_m.median_ms
        notes.append(
            f"{name}: {n} spine points, {res.branches[0].samples[-1].lam:.4g} long, "
            f"{'closed' if res.branches[0].closed else 'open'}; the baseline's points lie on the same spine "
            f"(max |d_i - r| = {resid:.1e})"
        )
        if exact_ref is not None:
            ratios[f"march / exact closed form: {name}"] = t_m.median_ms / timed[2][0].median_ms
    # residual against tolerance on the elliptic plane/cone blend (exact spine known)
    _pc_name, f1, f2, R, (_k, pc) = _configs()[0]
    tolerances = (1e-6, 1e-8, 1e-10)
    timed = time_interleaved(
        [
            (
                f"march + fit + residuals at tolerance {tol:.0e}: {_pc_name}",
                lambda tol=tol: marched_blend(
                    f1, f2, R, tolerance=tol, exact_objects=list(pc.surfaces), surface=False, recheck_dps=None
                ),
            )
            for tol in tolerances
        ],
        repeat,
    )
    for tol, (t, mb) in zip(tolerances, timed):
        timings.append(t)
        e = mb.exact
        err = e["fitted_spine_max_distance"]
        notes.append(
            f"tolerance {tol:.0e}: {len(mb.fitted[0].samples)} fitted points; marched points "
            f"{e['marched_points_max_distance']:.1e} and fitted spine {err:.1e} from the exact spine"
        )
        goals[f"fitted spine within tolerance {tol:.0e} of the exact spine"] = goal(err / tol, "<=", 1.0)
    notes.append("the paper's times are for a Pentium III; these are single-threaded on the benchmark machine")
    return CaseResult(
        "march",
        "numeric spine marching (Jaiswal et al. 2001): time per spine, baseline of per-point Algorithm Spine, "
        "exact blends as reference, residual against tolerance",
        timings,
        ratios,
        goals,
        notes,
    )


__all__ = ["bench_march"]
