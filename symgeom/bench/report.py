"""The report of ``symgeom bench``: the machine header, and every timing with its median and spread as text, JSON
or one Markdown table (the README's).

Every timing is shown with its median, its spread (minimum-maximum over the runs) and its number of runs; every
ratio is shown with its goal, met or not (a row is never left out because it looks bad). The header names the
machine (CPU model from ``/proc/cpuinfo``, the cores this process may use, the load average when the run
started), the versions of Python, python-flint, numpy, sympy and symgeom, and the date (UTC).

>>> from symgeom.bench.harness import CaseResult, Timing, goal
>>> timings = [Timing("symgeom a|b", 1.0, 0.9, 1.2, 5), Timing("baseline", 3.0, 2.5, 4.0, 5)]
>>> goals = {"baseline / symgeom >= 5": goal(3.0, ">=", 5, of="baseline / symgeom")}
>>> r = CaseResult("demo", "a demo case", timings, {"baseline / symgeom": 3.0}, goals)
>>> print(markdown_table([r]))
| case | what | median | spread (min-max) | runs | goal |
|---|---|---:|---:|---:|---|
| demo | symgeom a\\|b | 1.00 ms | 0.900-1.20 ms | 5 |  |
| demo | baseline | 3.00 ms | 2.50-4.00 ms | 5 |  |
| demo | ratio baseline / symgeom | 3.00x |  |  | >= 5: **not met** |
>>> text_lines(r)[1].split()
['symgeom', 'a|b', '1.00', 'ms', '[0.900-1.20', 'ms]', 'n=5']
"""

from __future__ import annotations

import datetime
import os
import platform
from collections.abc import Iterable, Sequence
from importlib import metadata

from symgeom.bench.harness import MIN_RUNS, CaseResult, Timing


def _cpu_model() -> str:
    """The ``model name`` of ``/proc/cpuinfo`` (else what :mod:`platform` says)."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.lower().startswith(("model name", "hardware", "cpu model")):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def _cores_available() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def _version(dist: str) -> str:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "not installed"


def machine(repeat: int | None = None, argv: Sequence[str] | None = None) -> dict:
    """The header of a run: machine, versions, date, and (if given) the rounds and the command line.

    >>> m = machine(3)
    >>> m["rounds"], m["min_runs"], all(k in m for k in ("date", "cpu", "python", "python-flint", "numpy", "sympy"))
    (5, 5, True)
    """
    try:
        load = [round(x, 2) for x in os.getloadavg()]
    except (AttributeError, OSError):
        load = None
    out = {
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "cpu": _cpu_model(),
        "cores_available": _cores_available(),
        "cores_total": os.cpu_count(),
        "load_average": load,
        "arch": platform.machine(),
        "system": platform.system(),
        "python": platform.python_version(),
        "python-flint": _version("python-flint"),
        "numpy": _version("numpy"),
        "sympy": _version("sympy"),
        "symgeom": _version("symgeom"),
        "min_runs": MIN_RUNS,
    }
    if repeat is not None:
        out["rounds"] = max(MIN_RUNS, repeat)
    if argv is not None:
        out["command"] = "symgeom bench " + " ".join(argv)
    # the keys of earlier versions of the report
    out["flint"] = out["python-flint"]
    out["machine"] = out["arch"]
    return out


def header_lines(meta: dict) -> list[str]:
    """The machine header as text lines.

    >>> header_lines({"date": "2026-01-01 00:00 UTC", "cpu": "X", "cores_available": 2, "cores_total": 4,
    ...               "load_average": [1.0, 0.5, 0.2], "python": "3.12", "python-flint": "0.7", "numpy": "2",
    ...               "sympy": "1.14", "symgeom": "0.1", "min_runs": 5, "rounds": 7})[0]
    'symgeom bench, 2026-01-01 00:00 UTC: X, 2 of 4 cores available, load average 1.0 0.5 0.2 at the start'
    """
    load = meta.get("load_average")
    load_s = f", load average {' '.join(str(x) for x in load)} at the start" if load else ""
    rounds = meta.get("rounds", meta.get("min_runs", MIN_RUNS))
    return [
        f"symgeom bench, {meta['date']}: {meta['cpu']}, {meta['cores_available']} of {meta['cores_total']} cores "
        f"available{load_s}",
        f"Python {meta['python']}, python-flint {meta['python-flint']}, numpy {meta['numpy']}, "
        f"sympy {meta['sympy']}, symgeom {meta['symgeom']}",
        f"every timing: median of {rounds} interleaved rounds (at least {meta.get('min_runs', MIN_RUNS)}) after one "
        "warm-up, with its spread [min-max]",
    ]


def ms(x: float) -> str:
    """A time given in milliseconds, with three significant digits (in seconds from 1 s on).

    >>> [ms(x) for x in (0.012345, 1.5, 123.4, 1146.0, 12345.0)]
    ['0.0123 ms', '1.50 ms', '123 ms', '1.15 s', '12.3 s']
    """
    if x >= 1000:
        return f"{_sig(x / 1000)} s"
    return f"{_sig(x)} ms"


def _sig(x: float) -> str:
    """Three significant digits (scientific notation from 1e5 on).

    >>> [_sig(x) for x in (0.5, 2.0, 42.0, 999.4, 1.2816e12)]
    ['0.500', '2.00', '42.0', '999', '1.28e+12']
    """
    if x >= 1e5:
        return f"{x:.3g}"
    if x >= 100:
        return f"{x:.0f}"
    if x >= 10:
        return f"{x:.1f}"
    if x >= 1:
        return f"{x:.2f}"
    return f"{x:#.3g}"


def spread(t: Timing) -> str:
    """``min-max`` in the unit of the maximum.

    >>> spread(Timing("a", 5.0, 4.0, 12000.0, 5))
    '0.00400-12.0 s'
    """
    if t.max_ms >= 1000:
        return f"{_sig(t.min_ms / 1000)}-{_sig(t.max_ms / 1000)} s"
    return f"{_sig(t.min_ms)}-{_sig(t.max_ms)} ms"


def ratio_value(x: float) -> str:
    return f"{_sig(x)}x"


def _goal_text(g: dict) -> str:
    return f"{g['target']}: {'met' if g['met'] else '**not met**'}"


def goal_rows(r: CaseResult) -> tuple[list[tuple[str, float, dict | None]], list[tuple[str, dict]]]:
    """Each ratio with its goal (or None: informative), and the goals that belong to no ratio.

    A goal belongs to the ratio it names (``goal(..., of=name)``); a goal without a name belongs to the one ratio
    whose name its key contains and whose value it has, if there is exactly one.

    >>> from symgeom.bench.harness import CaseResult, goal
    >>> r = CaseResult("c", "d", [], {"a / b": 2.0, "x": 0.5},
    ...                {"a / b >= 3": goal(2.0, ">=", 3), "x <= 1 s": goal(0.5, "<=", 1, of="time of x")})
    >>> ratios, free = goal_rows(r)
    >>> [(k, g and g["met"]) for k, _v, g in ratios], [k for k, _g in free]
    ([('a / b', False), ('x', None)], ['x <= 1 s'])
    """
    ratios = [(k, v, None) for k, v in r.ratios.items()]
    free: list[tuple[str, dict]] = []
    for key, g in r.goals.items():
        idx = [i for i, (k, _v, _g) in enumerate(ratios) if k == g.get("of")]
        if not idx and g.get("of") is None:
            idx = [i for i, (k, v, _g) in enumerate(ratios) if k in key and round(v, 3) == g.get("value")]
        if len(idx) == 1 and ratios[idx[0]][2] is None:
            k, v, _ = ratios[idx[0]]
            ratios[idx[0]] = (k, v, g)
        else:
            free.append((key, g))
    return ratios, free


def text_lines(r: CaseResult) -> list[str]:
    """The text block of one case: description, every timing (median [min-max] n=runs), ratios, goals, notes."""
    out = [f"== {r.case}: {r.description}"]
    for t in r.timings:
        out.append(f"   {t.name:72s} {ms(t.median_ms):>10s}  [{spread(t)}]  n={t.runs}")
    ratios, free = goal_rows(r)
    for k, v, g in ratios:
        tail = f"   goal {g['target']}: {'met' if g['met'] else 'NOT MET'}" if g else "   (informative)"
        out.append(f"   ratio {k:66s} {ratio_value(v):>10s}{tail}")
    for k, g in free:
        out.append(f"   goal  {k:66s} {'met' if g['met'] else 'NOT MET'} (value {g['value']}, target {g['target']})")
    for note in r.notes:
        out.append(f"   note: {note}")
    return out


def _cell(text: str) -> str:
    return str(text).replace("\\", "\\\\").replace("|", "\\|").replace("\n", " ")


def markdown_table(results: Iterable[CaseResult]) -> str:
    """One Markdown table: every timing of every case (median, spread, runs), then the case's ratios with their
    goals and the goals of no ratio."""
    lines = ["| case | what | median | spread (min-max) | runs | goal |", "|---|---|---:|---:|---:|---|"]
    for r in results:
        c = _cell(r.case)
        for t in r.timings:
            lines.append(f"| {c} | {_cell(t.name)} | {ms(t.median_ms)} | {spread(t)} | {t.runs} |  |")
        ratios, free = goal_rows(r)
        for k, v, g in ratios:
            lines.append(
                f"| {c} | ratio {_cell(k)} | {ratio_value(v)} |  |  | {_goal_text(g) if g else 'informative'} |"
            )
        for k, g in free:
            lines.append(f"| {c} | goal {_cell(k)} | {_sig(float(g['value']))} |  |  | {_goal_text(g)} |")
    return "\n".join(lines)


def markdown(results: Sequence[CaseResult], meta: dict) -> str:
    """The README's benchmark table: the header, the table, and each case's description and notes."""
    head = header_lines(meta)
    out = [f"Measured {head[0].removeprefix('symgeom bench, ')}; {head[1]}; {head[2]}."]
    if meta.get("command"):
        out.append(f"Command: `{meta['command']}`.")
    out += ["", markdown_table(results), ""]
    for r in results:
        out.append(f"- **{r.case}**: {r.description}")
        out += [f"  - {n}" for n in r.notes]
    unmet = [f"{r.case}: {k}" for r in results for k, g in r.goals.items() if not g["met"]]
    out += ["", f"Goals not met: {'; '.join(unmet)}." if unmet else "All goals met."]
    return "\n".join(out) + "\n"


def to_json(results: Sequence[CaseResult], meta: dict) -> dict:
    """The JSON of ``--json``: ``meta`` (the header) and each case's timings (median, min, max, runs), ratios,
    goals and notes."""
    return {"meta": meta, "cases": [r.to_json() for r in results]}


__all__ = [
    "goal_rows",
    "header_lines",
    "machine",
    "markdown",
    "markdown_table",
    "ms",
    "spread",
    "text_lines",
    "to_json",
]
