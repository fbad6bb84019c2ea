"""The benchmark harness of ``symgeom bench``: each case times symgeom and its baselines in the same run.

Timing (:func:`time_interleaved`): one untimed warm-up call of each method, then ``max(repeat, MIN_RUNS)`` rounds
in which every method of the comparison runs once, the order rotated each round, with ``gc.collect()`` (and, if
asked, sympy's cache cleared) before each call; the objects alive when the measurement starts are frozen
(``gc.freeze()``) for its duration, so that collection is short. Each method's median is reported with its
spread (minimum and maximum). Every case also checks that all methods produced the same exact result, so a ratio
never compares different answers. :func:`time_call` (one method alone) is kept for callers outside the report.

>>> (ta, a), (tb, b) = time_interleaved([("sum", lambda: sum(range(1000))), ("len", lambda: len("abc"))], 1)
>>> a, b, ta.runs, tb.runs, ta.min_ms <= ta.median_ms <= ta.max_ms
(499500, 3, 5, 5, True)
>>> seen = []
>>> with reporting(lambda name, done, runs: seen.append((name, done, runs))):
...     _ = time_call("sum", lambda: sum(range(10)), repeat=2)
>>> seen
[('sum', 0, 2), ('sum', 1, 2), ('sum', 2, 2)]
>>> goal(2.5, "<=", 2, of="symgeom / flint")
{'value': 2.5, 'target': '<= 2', 'met': False, 'of': 'symgeom / flint'}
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


MIN_RUNS = 5
"""Every figure of ``symgeom bench`` is the median of at least this many timed runs."""


def time_interleaved(
    calls: list[tuple[str, Callable[[], Any]]], repeat: int, clear_sympy: bool = False
) -> list[tuple[Timing, Any]]:
    """Time several calls against each other: one untimed warm-up of each, then ``max(repeat, MIN_RUNS)`` rounds in
    which every call runs once, the order rotated by one each round (so no call always runs first, after a
    collection, or while the machine is warm). Returns, in the order given, each call's :class:`Timing` (median,
    minimum and maximum over its runs: the spread) and its last result. Progress goes to :func:`reporting`.

    >>> (ta, a), (tb, b) = time_interleaved([("a", lambda: 1), ("b", lambda: 2)], repeat=2)
    >>> (a, b, ta.runs, tb.runs)
    (1, 2, 5, 5)
    """
    report = _PROGRESS.get()
    n = max(MIN_RUNS, repeat)
    results: list[Any] = []
    runs: list[list[float]] = [[] for _ in calls]
    # the objects alive now (modules, the case's data) are frozen for the measurement, so the collection before
    # each call walks only what the calls made (a full collection with sympy loaded takes ~0.1-0.3 s)
    gc.collect()
    frozen = gc.get_freeze_count() == 0
    if frozen:
        gc.freeze()
    try:
        for name, fn in calls:
            if report is not None:
                report(name, 0, n)
            results.append(fn())
        for r in range(n):
            for j in range(len(calls)):
                i = (j + r) % len(calls)
                name, fn = calls[i]
                if clear_sympy:
                    from sympy.core.cache import clear_cache

                    clear_cache()
                gc.collect()
                t0 = time.perf_counter()
                results[i] = fn()
                runs[i].append((time.perf_counter() - t0) * 1e3)
                if report is not None:
                    report(name, len(runs[i]), n)
    finally:
        if frozen:
            gc.unfreeze()
    return [
        (Timing(name, statistics.median(rs), min(rs), max(rs), len(rs)), res)
        for (name, _fn), rs, res in zip(calls, runs, results)
    ]


def goal(ratio: float, op: str, target: float, of: str | None = None) -> dict:
    """A stated goal ``ratio op target`` (``op`` is ``>=`` or ``<=``) and whether it is met; ``of`` names the ratio
    of the case it is about (the report shows the goal on that ratio's row)."""
    if op not in (">=", "<="):
        raise ValueError(f"goal: op must be '>=' or '<=', got {op!r}")
    ok = ratio >= target if op == ">=" else ratio <= target
    out = {"value": round(ratio, 3), "target": f"{op} {target}", "met": bool(ok)}
    if of is not None:
        out["of"] = of
    return out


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


__all__ = [
    "MIN_RUNS",
    "CaseResult",
    "ProgressCallback",
    "Timing",
    "case",
    "cases",
    "goal",
    "reporting",
    "time_call",
    "time_interleaved",
]
