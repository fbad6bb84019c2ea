"""The verification harness: compile a generated kernel, run it, and compare with the exact values.

For a kernel and a target, :func:`verify`

1. builds the source with the machine's compiler (C: ``cc``; CUDA: the host build with ``nvcc``; Rust:
   ``rustc``; numpy: in process), loads it (ctypes) and runs it at ``points`` exact test points
   (:func:`~symgeom.codegen.sampling.sample_points`);
2. computes at each point the exact value (symgeom's exact object, independent of the program), the exact
   value of the program (which must be equal: a second check of the proof), and the pointwise error bound
   (:class:`~symgeom.codegen.bounds.PointwiseAnalyzer`);
3. measures per output the absolute error |computed - exact| (exact; rigorous balls for algebraic values), the
   relative error normwise per point (max_c err_c / max_c |exact_c|) and componentwise where exact_c != 0 (the
   largest error where exact_c = 0 apart), and the error in ulps of the point's largest output (``max_ulps``)
   and of the component itself (``max_componentwise_ulps``);
4. **fails loudly** (:class:`~symgeom.errors.VerificationError`, or ``status: "failed"``) when an error
   exceeds the pointwise or the promised uniform bound, or the program's exact value differs from the object's;
5. times the kernel on ``time_points`` uniformly random points (median of ``repeat`` runs after a warm-up).

A missing compiler gives ``status: "skipped"`` with the reason (the proof and the bound still hold). The name
must pass :func:`check_kernel_name` and the flags :mod:`symgeom.codegen.flags`, compiler or not.
"""

from __future__ import annotations

import math
import operator
import statistics
import sys
import time
from collections import Counter
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np
from flint import arb, fmpq

from symgeom.codegen import toolchain
from symgeom.codegen.backends import backend
from symgeom.codegen.bounds import PointwiseAnalyzer, upper_of
from symgeom.codegen.constants import arb_lower, arb_upper, double_to_fmpq, enclosure, to_double
from symgeom.codegen.expression import check_identifier
from symgeom.codegen.flags import check_flags
from symgeom.codegen.sampling import sample_points
from symgeom.errors import InputError, VerificationError
from symgeom.exact.field import FieldElement


@dataclass
class VerificationReport:
    target: str
    status: str  # "passed" | "failed" | "skipped"
    reason: str = ""
    toolchain: str | None = None
    flags: list[str] = field(default_factory=list)
    points: int = 0
    seed: int = 0
    kinds: dict[str, int] = field(default_factory=dict)
    max_abs_error: list[float] = field(default_factory=list)
    max_rel_error: float = 0.0
    max_componentwise_rel_error: list[float] = field(default_factory=list)
    max_ulps: list[float] = field(default_factory=list)
    max_componentwise_ulps: list[float] = field(default_factory=list)
    max_abs_error_at_exact_zeros: list[float] = field(default_factory=list)
    max_pointwise_bound: list[float] = field(default_factory=list)
    uniform_bound: list[float] = field(default_factory=list)
    error_over_pointwise_bound: float = 0.0
    error_over_uniform_bound: float = 0.0
    worst: dict = field(default_factory=dict)
    violations: list[str] = field(default_factory=list)
    timing: dict = field(default_factory=dict)
    errors: np.ndarray | None = None  # per point and output (float), for plots
    sample_points: list | None = None

    @property
    def passed(self) -> bool:
        return self.status == "passed"

    def to_json(self) -> dict:
        """The fields up to ``timing`` (``kinds`` as ``sampling``, the first 10 violations); a skipped run has the
        first five only."""
        names = [f.name for f in fields(self)][: 5 if self.status == "skipped" else 21]
        d = {("sampling" if f == "kinds" else f): getattr(self, f) for f in names}
        if "violations" in d:
            d["violations"] = d["violations"][:10]
        return d

    def summary(self) -> str:
        if self.status == "skipped":
            return f"{self.target}: verification skipped ({self.reason})"
        return (
            f"{self.target}: {self.status} on {self.points} points; max abs error "
            f"{max(self.max_abs_error):.3e}, max rel error {self.max_rel_error:.3e}, max {max(self.max_ulps):.2f} "
            f"ulps; error/bound {self.error_over_pointwise_bound:.3f} (pointwise), "
            f"{self.error_over_uniform_bound:.3g} (uniform); "
            + (f"{self.timing['mpts_per_s']:.2f} Mpts/s" if self.timing else "not timed")
        )


MAX_POINTS = 1_000_000
MAX_TIME_POINTS = 10_000_000
MAX_SEED = 2**63 - 1


def check_int(value: Any, what: str, lo: int, hi: int) -> int:
    """``value`` as an int if it is an integer (not a bool) in [lo, hi], else InputError naming ``what``."""
    try:
        v = None if isinstance(value, bool) else operator.index(value)
    except TypeError:
        v = None
    if v is None or not lo <= v <= hi:
        raise InputError(f"{what} must be an integer from {lo} to {hi}, got {value!r}")
    return v


def _ulp(q_double: float) -> float:
    return math.ulp(q_double) if q_double != 0 else 2.0**-1074


def check_kernel_name(name: str, kernel: Any, target: str, what: str = "kernel name") -> str:
    """``name`` if it can name the kernel's code on ``target``: an identifier (:func:`check_identifier`) that
    is none of the kernel's variables nor a prefix ``NAME_`` of one (the code defines ``NAME_point``,
    ``NAME_piece_...``, ``NAME_slice``, ...), and for numpy not a module of Python's standard library (the
    kernel is the module ``NAME.py``). InputError otherwise."""
    check_identifier(name, what)
    for x in kernel.inputs:
        if x == name or x.startswith(f"{name}_"):
            raise InputError(
                f"{what} {name!r} collides with the kernel's variable {x!r} (the code defines {name}, "
                f"{name}_point, {name}_piece_...); choose another name"
            )
    if target == "numpy" and name in sys.stdlib_module_names:
        raise InputError(
            f"{what} {name!r} is a module of the Python standard library, which the generated {name}.py would "
            "shadow; choose another name"
        )
    return name


def compiled(kernel: Any, target: str, name: str, files: dict[str, str] | None = None, flags=None):
    """(evaluator, toolchain description, flags) of the kernel on ``target``; evaluator is None (with the
    reason in place of the description) when the target's compiler is missing. The name and the flags are
    checked first (InputError)."""
    be = backend(target)
    check_kernel_name(name, kernel, target)
    fl = check_flags(be.default_flags if flags is None else flags, be.toolchain_kind)
    files = files or be.render(kernel, name)
    if be.toolchain_kind is None:
        return be.build(None, files, name, fl, len(kernel.inputs)), "python (numpy)", fl
    tool = toolchain.find(be.toolchain_kind)
    if tool is None:
        env = {"cc": "CC", "nvcc": "NVCC", "rustc": "RUSTC"}[be.toolchain_kind]
        return None, f"no {be.toolchain_kind} found on this machine (set {env})", fl
    return be.build(tool, files, name, fl, len(kernel.inputs)), tool.describe(), fl


def verify(
    kernel: Any,
    target: str = "c",
    name: str = "kernel",
    files: dict[str, str] | None = None,
    points: int = 512,
    seed: int = 0,
    flags: list[str] | None = None,
    time_points: int = 200_000,
    repeat: int = 5,
    raise_on_failure: bool = True,
    keep_errors: bool = False,
) -> VerificationReport:
    """Compile, run and check the kernel (see the module docstring).

    >>> from symgeom.bezier import BezierCurve
    >>> from symgeom.codegen.kernel import build_kernel
    >>> verify(build_kernel(BezierCurve([[0, 0], [1, 3]])), "numpy", "ramp", points=8, time_points=0).summary()
    'numpy: passed on 8 points; max abs error 0.000e+00, max rel error 0.000e+00, max 0.00 ulps; ...'
    """
    points = check_int(points, "points", 1, MAX_POINTS)
    time_points = check_int(time_points, "time_points", 0, MAX_TIME_POINTS)
    seed = check_int(seed, "seed", 0, MAX_SEED)
    fn, tool_desc, fl = compiled(kernel, target, name, files, flags)
    if fn is None:
        return VerificationReport(target, "skipped", reason=tool_desc, flags=fl)
    samples = sample_points(kernel.domain, points, seed, kernel.piecewise.breakpoints)
    X = [np.array([float(s.point[d]) for s in samples]) for d in range(len(kernel.inputs))]
    out = np.empty((len(samples), len(kernel.outputs)))
    fn(X, out)
    rep = _compare(kernel, samples, out)
    rep.target, rep.toolchain, rep.flags, rep.seed = target, tool_desc, fl, seed
    if time_points:
        rep.timing = time_kernel(fn, kernel, time_points, repeat, seed)
    rep.sample_points, rep.errors = (samples, rep.errors) if keep_errors else (None, None)
    if rep.status == "failed" and raise_on_failure:
        raise VerificationError(f"kernel {name} ({target}) failed verification: {rep.violations[0]}")
    return rep


def time_kernel(fn, kernel: Any, n: int, repeat: int, seed: int = 0) -> dict:
    rng = np.random.default_rng(seed)
    X = [rng.uniform(float(a), float(b), n) for a, b in kernel.domain]
    out = np.empty((n, len(kernel.outputs)))
    fn(X, out)
    runs = []
    for _ in range(max(1, repeat)):
        t0 = time.perf_counter()
        fn(X, out)
        runs.append(time.perf_counter() - t0)
    med = statistics.median(runs)
    return {"points": n, "repeat": len(runs), "median_ms": med * 1e3, "mpts_per_s": n / med / 1e6}


def _compare(kernel: Any, samples, out: np.ndarray) -> VerificationReport:
    nout = len(kernel.outputs)
    analyzers = {idx: PointwiseAnalyzer(p.program) for idx, p in kernel.piecewise.pieces.items()}
    uniform = kernel.absolute_bound
    max_abs, max_crel, max_ulps, max_culps, max_zero, max_pb = ([0.0] * nout for _ in range(6))
    max_rel = util_p = util_u = 0.0
    violations: list[str] = []
    worst: dict = {}
    errors = np.zeros((len(samples), nout))
    for si, s in enumerate(samples):
        where = "(" + ", ".join(str(x) for x in s.point) + ")"
        exact_vals = kernel.reference(s.point)
        idx = kernel.piecewise.piece_index(s.point)
        pvals, pbounds = analyzers[idx].run(s.point)
        errs_u, mags = [], []
        for c in range(nout):
            q = exact_vals[c]
            f = float(out[si, c])
            if not math.isfinite(f):
                violations.append(f"output {kernel.outputs[c]} is {f} at {where}")
                errs_u.append(math.inf)
                mags.append(0.0)
                continue
            fq = double_to_fmpq(f)
            pv = pvals[c]
            if isinstance(q, FieldElement):
                qb = enclosure(q, 192)
                eb = abs(arb(fq.p) / arb(fq.q) - qb)
                e_lo, e_hi = arb_lower(eb), arb_upper(eb)
                same = isinstance(pv, arb) and pv.overlaps(qb)
                qmag = float(abs(q))
            else:
                qf = fmpq(q)
                e_lo = e_hi = abs(fq - qf)
                # the program's value (a ball when the program computes in a radical field) must hold q
                same = (pv == qf) if not isinstance(pv, arb) else pv.overlaps(enclosure(qf, 192))
                qmag = abs(float(qf))
            if not same:
                violations.append(f"the program's exact value differs from the object at {where}")
            B = upper_of(pbounds[c])
            for bound, which in ((B, "pointwise"), (uniform[c], "promised")):
                if e_lo > bound:
                    what = f"error {float(e_lo):.3e} of {kernel.outputs[c]}"
                    violations.append(f"{what} exceeds the {which} bound {float(bound):.3e} at {where}")
            if B > uniform[c]:
                violations.append(f"internal: the pointwise bound exceeds the uniform bound at {where}")
            ef = float(e_hi)
            errors[si, c] = ef
            errs_u.append(ef)
            mags.append(qmag)
            if ef > max_abs[c]:
                max_abs[c] = ef
                if ef >= max(max_abs):
                    worst = dict(point=[str(x) for x in s.point], kind=s.kind, output=kernel.outputs[c], error=ef)
            if qmag:
                max_crel[c] = max(max_crel[c], ef / qmag)
                max_culps[c] = max(max_culps[c], ef / _ulp(to_double(q)))
            else:
                max_zero[c] = max(max_zero[c], ef)
            bf = float(B)
            max_pb[c] = max(max_pb[c], bf)
            if bf > 0:
                util_p = max(util_p, ef / bf)
            if uniform[c] > 0:
                util_u = max(util_u, ef / float(uniform[c]))
        scale = max(mags, default=0.0)
        if scale > 0:  # ulps of the point's largest output
            max_rel = max(max_rel, max(errs_u) / scale)
            u_big = _ulp(abs(to_double(max(exact_vals[c] for c in range(nout) if mags[c] == scale))))
        elif max(errs_u, default=0.0) > 0:
            max_rel, u_big = math.inf, _ulp(0.0)
        else:
            continue
        max_ulps = [max(m, e / u_big) for m, e in zip(max_ulps, errs_u)]
    return VerificationReport(
        target="",
        status="failed" if violations else "passed",
        reason=violations[0] if violations else "every error is within the pointwise and the uniform bound",
        points=len(samples),
        kinds=dict(Counter(s.kind for s in samples)),
        max_abs_error=max_abs,
        max_rel_error=max_rel,
        max_componentwise_rel_error=max_crel,
        max_ulps=max_ulps,
        max_componentwise_ulps=max_culps,
        max_abs_error_at_exact_zeros=max_zero,
        max_pointwise_bound=max_pb,
        uniform_bound=[float(x) for x in uniform],
        error_over_pointwise_bound=util_p,
        error_over_uniform_bound=util_u,
        worst=worst,
        violations=violations,
        errors=errors,
    )


__all__ = [
    "MAX_POINTS",
    "MAX_SEED",
    "MAX_TIME_POINTS",
    "VerificationReport",
    "check_int",
    "check_kernel_name",
    "compiled",
    "time_kernel",
    "verify",
]
