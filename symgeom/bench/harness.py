"""The benchmark harness of ``symgeom bench``: each case times symgeom and its baselines in the same run.

Timing: one untimed warm-up call, then ``repeat`` timed calls with ``gc.collect()`` (and sympy's cache
cleared) before each; the median is reported, with the spread. Every case also checks that all methods
produced the same exact result, so a ratio never compares different answers.

>>> t, value = time_call("sum", lambda: sum(range(1000)), repeat=3)
>>> value, t.runs
(499500, 3)
>>> seen = []
>>> with reporting(lambda name, done, runs: seen.append((name, done, runs))):
...     _ = time_call("sum", lambda: sum(range(10)), repeat=2)
>>> seen
[('sum', 0, 2), ('sum', 1, 2), ('sum', 2, 2)]
"""

from __future__ import annotations

import gc
import statistics
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field
from typing import Any


@dataclass
class Timing:
    name: str
    median_ms: float
    min_ms: float
    max_ms: float
    runs: int

    def to_json(self) -> dict:
        return {
            "name": self.name,
            "median_ms": round(self.median_ms, 4),
            "min_ms": round(self.min_ms, 4),
            "max_ms": round(self.max_ms, 4),
            "runs": self.runs,
        }


@dataclass
class CaseResult:
    case: str
    description: str
    timings: list[Timing]
    ratios: dict[str, float]
    goals: dict[str, dict] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)

    def to_json(self) -> dict:
        return {
            "case": self.case,
            "description": self.description,
            "timings": [t.to_json() for t in self.timings],
            "ratios": {k: round(v, 3) for k, v in self.ratios.items()},
            "goals": self.goals,
            "notes": self.notes,
        }


ProgressCallback = Callable[[str, int, int], None]
"""``callback(name, done, runs)``: the timing ``name`` has finished ``done`` of its ``runs`` timed runs."""

_PROGRESS: ContextVar[ProgressCallback | None] = ContextVar("symgeom_bench_progress", default=None)


@contextmanager
def reporting(callback: ProgressCallback | None) -> Iterator[None]:
    """Within the block, every :func:`time_call` (of any case) reports to ``callback``: with ``done`` 0 before its
    warm-up call, then after each timed run, always outside the timed region (the caller draws the progress bar;
    this layer prints nothing)."""
    token = _PROGRESS.set(callback)
    try:
        yield
    finally:
        _PROGRESS.reset(token)


def time_call(name: str, fn: Callable[[], Any], repeat: int, clear_sympy: bool = False) -> tuple[Timing, Any]:
    """Median wall time of ``fn`` over ``repeat`` runs after one warm-up; returns the timing and the result. Reports
    its progress to the callback of :func:`reporting`, if any."""
    report = _PROGRESS.get()
    n = max(1, repeat)
    if report is not None:
        report(name, 0, n)
    result = fn()
    runs = []
    for _ in range(n):
        if clear_sympy:
            from sympy.core.cache import clear_cache

            clear_cache()
        gc.collect()
        t0 = time.perf_counter()
        result = fn()
        runs.append((time.perf_counter() - t0) * 1e3)
        if report is not None:
            report(name, len(runs), n)
    return Timing(name, statistics.median(runs), min(runs), max(runs), len(runs)), result


def goal(ratio: float, op: str, target: float) -> dict:
    ok = ratio >= target if op == ">=" else ratio <= target
    return {"value": round(ratio, 3), "target": f"{op} {target}", "met": bool(ok)}


_CASES: dict[str, Callable[[int], CaseResult]] = {}


def case(name: str) -> Callable:
    def deco(fn: Callable[[int], CaseResult]) -> Callable[[int], CaseResult]:
        _CASES[name] = fn
        return fn

    return deco


def cases() -> dict[str, Callable[[int], CaseResult]]:
    import importlib
    import pkgutil
    from pathlib import Path

    for info in sorted(pkgutil.iter_modules([str(Path(__file__).parent)]), key=lambda m: m.name):
        if info.name != "harness" and not info.name.startswith("_"):
            importlib.import_module(f"symgeom.bench.{info.name}")  # registers the module's @case functions

    return dict(_CASES)


__all__ = ["CaseResult", "ProgressCallback", "Timing", "case", "cases", "goal", "reporting", "time_call"]
