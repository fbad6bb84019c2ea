"""Benchmark of start-up (issue 18): the wall time of whole ``symgeom`` processes against ``import sympy``.

A command that prints its help, or computes an exact blend over Q, should not pay for sympy: the parser is built
without importing the command implementations, numbers are written without sympy's printer, and the exact core
reads its input without sympy where it can (:func:`symgeom.exact.field.exact_expression`). Timed, interleaved in
the same rounds (fresh processes of this interpreter, ``sys.executable``, run from an empty folder):

* **baseline**: ``python -c "import sympy"``, what a command pays for sympy alone;
* ``python -m symgeom --help`` (goal: at most 0.25 of the baseline);
* ``python -m symgeom blend plane-cone --spine elliptic --a 5 --b 3 --R 1 --v0 7/20``, the blend of Dahl 2014,
  Fig. 2.6, verified exactly before it is printed (goal: at most 0.75 of the baseline).

Each is timed twice when the environment sets ``PYTHONDONTWRITEBYTECODE`` (as CI and the development VM do):
as launched, compiling every module of symgeom at each start (sympy's and numpy's installed bytecode is still
read), and with bytecode (``PYTHONPYCACHEPREFIX`` in a temporary folder, filled by the warm-up run), which is what
an installed symgeom does. The answers are checked: both symgeom processes exit 0, the help text is symgeom's,
the blend is the patch computed in this process, byte for byte; and an untimed run of each command through
``symgeom.cli.main.main`` reports which of sympy, numpy and mpmath it imported (sympy must be none of them).

>>> from symgeom.bench.harness import cases
>>> {"startup"} <= set(cases())
True
>>> _command("help")[-1]
'--help'
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from collections.abc import Callable
from typing import Any

from symgeom.bench.harness import CaseResult, case, goal, time_interleaved
from symgeom.errors import VerificationError

BLEND_ARGS = ["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "1", "--v0", "7/20"]
"""The command of Dahl 2014, Fig. 2.6 (README, "Rolling-ball blends")."""

HELP_GOAL = 0.25
BLEND_GOAL = 0.75

_IMPORTED = """
import contextlib, io, sys
from symgeom.cli.main import main
with contextlib.redirect_stdout(io.StringIO()):
    try:
        rc = main({argv!r})
    except SystemExit as stop:
        rc = stop.code
print(rc, *[m for m in ("sympy", "numpy", "mpmath") if m in sys.modules])
"""
"""A process that runs one command in-process and prints its exit code and the heavy modules it imported."""


def _command(which: str) -> list[str]:
    """The argument vector of ``sympy`` (the baseline), ``help`` or ``blend``."""
    if which == "sympy":
        return [sys.executable, "-c", "import sympy"]
    if which == "help":
        return [sys.executable, "-m", "symgeom", "--help"]
    return [sys.executable, "-m", "symgeom", *BLEND_ARGS]


def _runner(argv: list[str], env: dict[str, str], cwd: str) -> Callable[[], str]:
    """A call that runs ``argv`` to its end and returns its stdout (a failing process is an error)."""

    def run() -> str:
        p = subprocess.run(argv, env=env, cwd=cwd, capture_output=True, text=True, timeout=600)
        if p.returncode != 0:
            raise VerificationError(f"{' '.join(argv[1:])} exited {p.returncode}: {p.stderr.strip()[-300:]}")
        return p.stdout

    return run


def _expected_blend() -> str:
    """The JSON that ``symgeom blend`` prints for :data:`BLEND_ARGS`, computed in this process."""
    from symgeom.blends.plane_cone import plane_cone_blend

    patch = plane_cone_blend("elliptic", 5, 3, 1, "7/20")
    cert = patch.verify()
    data = patch.to_json()
    data["verification"] = cert.to_json()
    return json.dumps(data, indent=2) + "\n"


def _imported(argv: list[str], env: dict[str, str], cwd: str) -> list[str]:
    """Which of sympy, numpy and mpmath a run of ``symgeom argv`` (in a fresh process) imports."""
    code = _IMPORTED.format(argv=argv)
    out = _runner([sys.executable, "-c", code], env, cwd)().split()
    if not out or out[0] != "0":
        raise VerificationError(f"symgeom {' '.join(argv)} (in-process) exited {out[:1]}")
    return out[1:]


def _environments(folder: str) -> list[tuple[str, dict[str, str]]]:
    """The environments to time in: as launched and, when that writes no bytecode, with a private bytecode
    folder."""
    env = dict(os.environ)
    out = [("", env)]
    if env.get("PYTHONDONTWRITEBYTECODE"):
        cached = {k: v for k, v in env.items() if k != "PYTHONDONTWRITEBYTECODE"}
        cached["PYTHONPYCACHEPREFIX"] = os.path.join(folder, "pycache")
        out = [(" [no bytecode, as launched]", env), (" [with bytecode]", cached)]
    return out


@case("startup")
def bench_startup(repeat: int = 5) -> CaseResult:
    """Wall time of ``symgeom --help`` and of the Fig. 2.6 blend against ``python -c "import sympy"``."""
    expected = _expected_blend()
    timings, ratios, goals, notes = [], {}, {}, []
    with tempfile.TemporaryDirectory(prefix="symgeom-startup-") as folder:
        cwd = os.path.join(folder, "run")
        os.mkdir(cwd)
        envs = _environments(folder)
        calls: list[tuple[str, Callable[[], Any]]] = []
        for tag, env in envs:
            calls += [
                (f"python -c 'import sympy' (baseline){tag}", _runner(_command("sympy"), env, cwd)),
                (f"python -m symgeom --help{tag}", _runner(_command("help"), env, cwd)),
                (
                    f"python -m symgeom blend plane-cone ... --v0 7/20 (Fig. 2.6){tag}",
                    _runner(_command("blend"), env, cwd),
                ),
            ]
        measured = time_interleaved(calls, repeat)
        for k, (tag, _env) in enumerate(envs):
            (t_sympy, _), (t_help, help_text), (t_blend, blend_text) = measured[3 * k : 3 * k + 3]
            if not help_text.startswith("usage: symgeom"):
                raise VerificationError(f"symgeom --help printed {help_text[:60]!r}")
            if blend_text != expected:
                raise VerificationError("symgeom blend printed another patch than the one computed in this process")
            timings += [t_sympy, t_help, t_blend]
            r_help = t_help.median_ms / t_sympy.median_ms
            r_blend = t_blend.median_ms / t_sympy.median_ms
            help_row, blend_row = f"--help / import sympy{tag}", f"blend (Fig. 2.6) / import sympy{tag}"
            ratios[help_row] = r_help
            ratios[blend_row] = r_blend
            goals[f"--help <= {HELP_GOAL} x import sympy{tag}"] = goal(r_help, "<=", HELP_GOAL, of=help_row)
            goals[f"blend <= {BLEND_GOAL} x import sympy{tag}"] = goal(r_blend, "<=", BLEND_GOAL, of=blend_row)
        env = envs[-1][1]
        for name, argv in (("--help", ["--help"]), ("blend plane-cone (Fig. 2.6)", BLEND_ARGS)):
            heavy = _imported(argv, env, cwd)
            if "sympy" in heavy:
                raise VerificationError(f"symgeom {name} imported sympy")
            notes.append(f"symgeom {name} imports: {', '.join(heavy) or 'none'} of sympy, numpy, mpmath")
    notes.append(
        "same answers: both symgeom processes exit 0, the help is symgeom's, the blend equals the patch "
        "computed in this process byte for byte"
    )
    return CaseResult(
        "startup",
        "start-up: fresh processes of symgeom --help and of the Fig. 2.6 blend against python -c 'import sympy'",
        timings,
        ratios,
        goals,
        notes,
    )


__all__ = ["BLEND_ARGS", "BLEND_GOAL", "HELP_GOAL", "bench_startup"]
