"""Benchmarks of generated kernels (issue 7): points per second of the C and numpy kernels against sympy
``lambdify`` of the same expressions, measured in the same run, and the accuracy of every method against
the exact values.

* ``codegen-blend``: the elliptic plane/cone blend patch of Dahl 2014, Fig. 2.6 (rational, bidegree (4, 2)).
  Baselines: ``lambdify`` of the patch as sympy prints it (the Bernstein sum over the weight sum, from
  ``BezierSurface.to_sympy``), with and without ``cse=True``, and of the expanded form (expanded numerator
  polynomials over the expanded weight polynomial).
* ``codegen-curvature``: the Gaussian-curvature numerator L N - M^2 (unnormalized normal) of a bicubic patch
  with random rational control points (the environment probe's case 3c). Baselines:
  ``lambdify`` of the structured expression (expanded patch coordinates, unexpanded determinants), with and
  without ``cse=True``, and of the fully expanded polynomial.

The C kernels are compiled three times: with the harness's default ``-O3 -ffp-contract=off`` (contraction pinned
off: the results are bit-identical to ``-O0``/``-O2`` builds, so the golden results and measured errors hold),
with ``-O3 -march=native -ffp-contract=off`` (this machine's vector units, still bit-identical: the report says so)
and with ``-O3 -march=native -ffp-contract=fast`` (FMA contraction allowed: the proved bound still holds, and the
error of that build is measured too; ``-ffast-math`` is refused by the generated file).
All methods of a case are timed in the same interleaved rounds (:func:`~symgeom.bench.harness.time_interleaved`).
Goals (issue 7): C at least 20x the fastest ``lambdify`` variant, numpy at least 3x ``lambdify`` of the expanded
form, and the C kernels' relative error under 1e-13 on the blend patch. Every method's error is measured at the
same test points against the exact values (normwise relative error per point, maximum over the points).

>>> from symgeom.bench.harness import cases
>>> any(name.startswith("codegen") for name in cases())
True
"""

from __future__ import annotations

import math
import random

import numpy as np
import sympy as sp
from flint import fmpq

from symgeom.bench.harness import CaseResult, Timing, case, goal, time_interleaved
from symgeom.codegen.constants import double_to_fmpq
from symgeom.codegen.harness import compiled, verify
from symgeom.codegen.kernel import build_kernel
from symgeom.codegen.sampling import sample_points
from symgeom.codegen.toolchain import find
from symgeom.exact.field import to_sympy

NPOINTS = 200_000
DEFAULT_C = ["-O3", "-ffp-contract=off"]
NATIVE_NO_CONTRACT = ["-O3", "-march=native", "-ffp-contract=off"]
NATIVE = ["-O3", "-march=native", "-ffp-contract=fast"]
C_BUILDS = (
    (DEFAULT_C, "C -O3 -ffp-contract=off"),
    (NATIVE_NO_CONTRACT, "C -O3 -march=native -ffp-contract=off"),
    (NATIVE, "C -O3 -march=native"),
)


def _inputs(kernel, n: int, seed: int = 11) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    return [rng.uniform(float(a), float(b), n) for a, b in kernel.domain]


def _accuracy(kernel, fn, samples) -> float:
    """Max normwise relative error of ``fn(list of arrays) -> (n, d) array`` at exact sample points."""
    X = [np.array([float(s.point[d]) for s in samples]) for d in range(len(kernel.inputs))]
    out = np.asarray(fn(X), dtype=float).reshape(len(samples), -1)
    worst = 0.0
    for i, s in enumerate(samples):
        exact = kernel.reference(s.point)
        errs = [
            abs(double_to_fmpq(float(out[i, c])) - exact[c]) if np.isfinite(out[i, c]) else None
            for c in range(len(exact))
        ]
        if any(e is None for e in errs):
            return float("inf")
        scale = max(abs(float(q)) for q in exact) or 1.0
        worst = max(worst, float(max(errs)) / scale)
    return worst


def _lambdified(exprs, syms, cse: bool):
    f = sp.lambdify(syms, exprs, modules="numpy", cse=cse)

    def run(X):
        vals = f(*X)
        return np.column_stack([np.broadcast_to(np.asarray(v, dtype=float), X[0].shape) for v in vals])

    return run


def _compiled_runner(kernel, target, name, flags):
    fn, desc, _fl = compiled(kernel, target, name, flags=flags)
    if fn is None:
        return None, desc

    def run(X, fn=fn):
        out = np.empty((X[0].shape[0], len(kernel.outputs)))
        fn(X, out)
        return out

    return run, desc


def _rate(t: Timing, n: int) -> float:
    return n / (t.median_ms / 1e3) / 1e6


def _run_case(name, description, kernel, baselines, repeat, goals_spec, notes):
    X = _inputs(kernel, NPOINTS)
    samples = sample_points(kernel.domain, 48, 3)
    timings, acc, rates = [], {}, {}
    methods = {}
    cc = find("cc")
    if cc is not None:
        for flags, tag in C_BUILDS:
            r, _d = _compiled_runner(kernel, "c", f"bench_{name.replace('-', '_')}", flags)
            methods[f"{tag} ({kernel.strategy})"] = r
    else:
        notes.append("no C compiler on this machine: the C kernels were not timed")
    r, _d = _compiled_runner(kernel, "numpy", f"bench_{name.replace('-', '_')}", None)
    methods[f"numpy kernel ({kernel.strategy})"] = r
    for label, runner in baselines.items():
        methods[label] = runner
    calls = [(label, lambda runner=runner: runner(X)) for label, runner in methods.items()]
    results = time_interleaved(calls, repeat)
    outs = {}
    for (label, runner), (t, out) in zip(methods.items(), results):
        timings.append(t)
        outs[label] = np.asarray(out, dtype=float)
        acc[label] = _accuracy(kernel, runner, samples)
        rates[label] = _rate(t, NPOINTS)
    ref = next(iter(outs.values()))
    scale = float(np.max(np.abs(ref[np.isfinite(ref)]), initial=1.0))
    for label, out in outs.items():
        # the same answer (the accuracy itself is measured at the exact sample points above)
        fin = np.isfinite(ref)
        diff = (
            float(np.max(np.abs(out[fin] - ref[fin]), initial=0.0)) if np.array_equal(fin, np.isfinite(out)) else None
        )
        if diff is None or not diff <= 1e-4 * scale:
            raise AssertionError(f"{label} disagrees with {next(iter(outs))} by {diff} (scale {scale:.2e})")
    for label in methods:
        notes.append(f"{label}: {rates[label]:.2f} Mpts/s, max relative error {acc[label]:.2e}")
    lambdas = {k: v for k, v in rates.items() if k.startswith("sympy")}
    best_lambda = max(lambdas, key=lambdas.get)
    expanded = next(k for k in lambdas if "expanded form" in k)
    ratios = {}
    for k in rates:
        if k.startswith(("C ", "numpy")):
            ratios[f"{k} / {best_lambda}"] = rates[k] / rates[best_lambda]
            ratios[f"{k} / {expanded}"] = rates[k] / rates[expanded]
    goals = {}
    c_keys = [k for k in rates if k.startswith("C ")]
    if c_keys:
        best_c = max(c_keys, key=rates.get)
        goals[f"C ({best_c}) >= 20x fastest lambdify ({best_lambda})"] = goal(
            rates[best_c] / rates[best_lambda], ">=", 20
        )
    else:
        goals["C >= 20x fastest lambdify"] = {"value": None, "target": ">= 20", "met": False}
    np_key = next(k for k in rates if k.startswith("numpy"))
    goals[f"numpy kernel >= 3x {expanded}"] = goal(rates[np_key] / rates[expanded], ">=", 3)
    for label, target in goals_spec:
        keys = c_keys if label == "C" else []
        for k in keys:
            digits = -math.log10(acc[k]) if acc[k] > 0 else 17.0
            goals[f"{k}: relative error <= {target:g}, as digits -log10(max rel error) >= {-math.log10(target):g}"] = (
                goal(digits, ">=", -math.log10(target))
            )
    for k in c_keys[1:]:
        ratios[f"{k} / {c_keys[0]}"] = rates[k] / rates[c_keys[0]]
        same = np.array_equal(outs[k], outs[c_keys[0]], equal_nan=True)
        notes.append(f"{k}: values {'bit-identical to' if same else 'differ in the last bits from'} {c_keys[0]}")
    return CaseResult(name, description, timings, ratios, goals, notes)


def _blend_case(repeat: int) -> CaseResult:
    from symgeom.blends.plane_cone import plane_cone_blend

    S = plane_cone_blend("elliptic", 5, 3, 1, "7/20").surface
    kernel = build_kernel(S)
    u, v = sp.symbols("u v")
    bern = S.to_sympy(u, v)
    mono = S.to_monomial()

    def poly(d):
        return sum(to_sympy(c) * u**i * v**j for (i, j), c in d.items())

    W = poly(mono[0])
    expanded = [poly(d) / W for d in mono[1:]]
    baselines = {
        "sympy lambdify, Bernstein form (to_sympy)": _lambdified(bern, (u, v), False),
        "sympy lambdify cse, Bernstein form": _lambdified(bern, (u, v), True),
        "sympy lambdify, expanded form": _lambdified(expanded, (u, v), False),
    }
    rep = verify(kernel, "numpy", "bench_blend", points=256, time_points=0)
    notes = [
        f"strategy {kernel.strategy} ({kernel.choice['reason']}); proved bound "
        + ", ".join(f"{float(b):.2e}" for b in kernel.absolute_bound),
        f"numpy kernel verified at {rep.points} exact points: max rel error {rep.max_rel_error:.2e} ({rep.status})",
        f"{NPOINTS} random points per call; medians over the runs",
    ]
    return _run_case(
        "codegen-blend",
        "elliptic plane/cone blend patch (Dahl 2014, Fig. 2.6): generated C and numpy vs sympy lambdify",
        kernel,
        baselines,
        repeat,
        [("C", 1e-13)],
        notes,
    )


def bicubic(seed: int = 777) -> list:
    """The random bicubic of env.md, sec. 3c: rational control points with numerators in [-100, 100]."""
    rng = random.Random(seed)
    return [
        [[fmpq(rng.randint(-100, 100), rng.randint(1, 100)) for _ in range(3)] for _j in range(4)] for _i in range(4)
    ]


def _curvature_case(repeat: int) -> CaseResult:
    from symgeom.bezier import BezierSurface

    S = BezierSurface(bicubic())
    kernel = build_kernel(S, "gaussian-curvature-numerator")
    u, v = sp.symbols("u v")
    coords = [sp.expand(e) for e in S.to_sympy(u, v)]

    def d(f, *a):
        return [sp.diff(x, *a) for x in f]

    Su, Sv, Suu, Suv, Svv = d(coords, u), d(coords, v), d(coords, u, u), d(coords, u, v), d(coords, v, v)

    def det3(a, b, c):
        return sp.Matrix([a, b, c]).det(method="berkowitz")

    L, M, N = det3(Suu, Su, Sv), det3(Suv, Su, Sv), det3(Svv, Su, Sv)
    struct = [L * N - M**2]
    from symgeom.codegen.quantities import gaussian_curvature_numerator

    K = gaussian_curvature_numerator(S)
    (mono,) = K.to_monomial()
    expanded = [sum(to_sympy(c) * u**i * v**j for (i, j), c in mono.items())]
    baselines = {
        "sympy lambdify, structured (dets unexpanded)": _lambdified(struct, (u, v), False),
        "sympy lambdify cse, structured": _lambdified(struct, (u, v), True),
        "sympy lambdify, expanded form": _lambdified(expanded, (u, v), False),
    }
    notes = [
        f"strategy {kernel.strategy} ({kernel.choice['reason']})",
        f"Gaussian-curvature numerator of bidegree {K.degree}, {len(mono)} monomial terms; "
        f"proved bound {float(kernel.absolute_bound[0]):.2e} at output scale {kernel.choice['output_scale']:.2e}",
        f"{NPOINTS} random points per call; medians over the runs",
    ]
    return _run_case(
        "codegen-curvature",
        "Gaussian-curvature numerator LN - M^2 of a random rational bicubic: generated C and numpy vs sympy lambdify",
        kernel,
        baselines,
        repeat,
        [],
        notes,
    )


@case("codegen-blend")
def bench_codegen_blend(repeat: int = 7) -> CaseResult:
    return _blend_case(repeat)


@case("codegen-curvature")
def bench_codegen_curvature(repeat: int = 7) -> CaseResult:
    return _curvature_case(repeat)


__all__ = ["bench_codegen_blend", "bench_codegen_curvature", "bicubic"]
