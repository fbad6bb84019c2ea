"""Benchmark of ``symgeom verify --jobs``: the wall time of the command over a fixed subset of the records, serial
(``--jobs 1``, one after another in one process) against ``--jobs 2`` (a pool of two worker processes), each a
fresh ``python -m symgeom verify --json`` subprocess, timed in the same interleaved rounds
(:func:`~symgeom.bench.harness.time_interleaved`). Both runs must give the same verdicts in the same order (the
JSON rows apart from their timings), or the case fails.

The subset (``elber1992.eq2`` and ``dahl2014.thm3``: 26 records, proved and errata, about 11 s of derivations on
one core, in at least four tasks for two workers) keeps the case under three minutes; the whole set (``symgeom
verify``) takes about 35 s serially on an idle machine. Start-up (the interpreter, the imports, and for
``--jobs 2`` the fork server that imports them once more) is part of both times, as a user sees it. On a machine
with fewer than two free cores the ratio says so: it measures the machine, not only the pool.

>>> from symgeom.bench.harness import cases
>>> "verify-jobs" in cases()
True
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

from symgeom.bench.harness import CaseResult, case, goal, time_interleaved
from symgeom.errors import VerificationError

SUBSET = ("elber1992.eq2", "dahl2014.thm3")


def _verify(jobs: int) -> tuple[int, list[dict]]:
    """Exit code and JSON rows (without their timings) of ``symgeom verify --json --jobs JOBS`` over the subset."""
    r = subprocess.run(
        [sys.executable, "-m", "symgeom", "--quiet", "verify", "--json", "--jobs", str(jobs), *SUBSET],
        capture_output=True,
        text=True,
        timeout=900,
    )
    if r.returncode not in (0, 1):
        raise VerificationError(f"symgeom verify --jobs {jobs} exited {r.returncode}: {r.stderr.strip()[-300:]}")
    rows = [{k: v for k, v in d.items() if k != "seconds"} for d in json.loads(r.stdout)]
    return r.returncode, rows


@case("verify-jobs")
def bench_verify_jobs(repeat: int = 5) -> CaseResult:
    (t_serial, serial), (t_pool, pool) = time_interleaved(
        [
            ("symgeom verify --jobs 1 (serial, one process)", lambda: _verify(1)),
            ("symgeom verify --jobs 2 (process pool)", lambda: _verify(2)),
        ],
        repeat,
    )
    if serial != pool:
        raise VerificationError("symgeom verify --jobs 2 and --jobs 1 give different verdicts or order")
    r = t_serial.median_ms / t_pool.median_ms
    try:
        cpus = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # pragma: no cover - no sched_getaffinity
        cpus = os.cpu_count() or 1
    return CaseResult(
        "verify-jobs",
        f"wall time of symgeom verify over {' '.join(SUBSET)} ({len(serial[1])} records), serial vs --jobs 2",
        [t_serial, t_pool],
        {"--jobs 1 / --jobs 2": r},
        {"--jobs 1 / --jobs 2 >= 1.3": goal(r, ">=", 1.3, of="--jobs 1 / --jobs 2")},
        [
            f"both give the same {len(serial[1])} verdicts in the same order (exit code {serial[0]})",
            f"{cpus} CPUs available to this process; the start-up of each subprocess is included",
        ],
    )


__all__ = ["SUBSET", "bench_verify_jobs"]
