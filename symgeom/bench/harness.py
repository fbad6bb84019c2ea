"""The benchmark harness of ``symgeom bench``: each case times symgeom and its baselines in the same run.

Timing: one untimed warm-up call, then ``repeat`` timed calls with ``gc.collect()`` (and sympy's cache
cleared) before each; the median is reported, with the spread. Every case also checks that all methods
produced the same exact result, so a ratio never compares different answers.

>>> t, value = time_call("sum", lambda: sum(range(1000)), repeat=3)
>>> value, t.runs
(499500, 3)
"""

from __future__ import annotations

import gc
import statistics
import time
from collections.abc import Callable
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


def time_call(name: str, fn: Callable[[], Any], repeat: int, clear_sympy: bool = False) -> tuple[Timing, Any]:
    """Median wall time of ``fn`` over ``repeat`` runs after one warm-up; returns the timing and the result."""
    result = fn()
    runs = []
    for _ in range(max(1, repeat)):
        if clear_sympy:
            from sympy.core.cache import clear_cache

            clear_cache()
        gc.collect()
        t0 = time.perf_counter()
        result = fn()
        runs.append((time.perf_counter() - t0) * 1e3)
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


__all__ = ["CaseResult", "Timing", "case", "cases", "goal", "time_call"]
