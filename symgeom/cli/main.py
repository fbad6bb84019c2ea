"""The ``symgeom`` command.

Subcommands: ``verify`` (re-derive every published result), ``bench`` (speed against baselines in the same
run), ``eval`` (exact or float evaluation of a geometry JSON file), and one module of ``symgeom.cli`` per
further verb. The error contract: a user mistake (a bad option, a malformed file, a limit exceeded, degenerate
geometry) prints exactly one line ``symgeom: error: ...`` on stderr and exits 2; 1 means a verification or a
goal failed; 70 is kept for internal errors (bugs); set ``SYMGEOM_DEBUG=1`` for a traceback. Size limits
(:mod:`symgeom.exact.guards`) are changed with ``--limit NAME=N`` before the verb, or ``SYMGEOM_LIMITS``.

>>> import pathlib, tempfile
>>> from symgeom.cli.main import main
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "c.json").write_text('{"type": "bezier-curve", "points": [["0", "0"], ["1/2", "1"], ["1", "0"]]}')

>>> main(["eval", "--input", str(d / "c.json"), "--at", "1/2"])
1/2: (1/2, 1/2)  ~ (0.5, 0.5)
0
>>> main(["eval", "--input", str(d / "c.json"), "--at", "__import__('os')"])  # prints one line on stderr
2
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence

from symgeom import __version__
from symgeom.errors import InputError, SymgeomError


def _command_modules() -> list:
    """The subcommand modules of ``symgeom.cli``: every module other than ``main`` that defines ``COMMAND``,
    ``add_parser(subparsers)`` and ``run(args) -> int`` (one module per command, discovered in name order)."""
    import importlib
    import pkgutil

    import symgeom.cli as pkg

    mods = []
    for info in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda m: m.name):
        if info.name in ("main", "__main__") or info.name.startswith("_"):
            continue
        mod = importlib.import_module(f"symgeom.cli.{info.name}")
        if hasattr(mod, "COMMAND") and hasattr(mod, "add_parser") and hasattr(mod, "run"):
            mods.append(mod)
    return mods


class UsageError(InputError):
    """A command line that argparse cannot read (unknown option, missing value, bad choice)."""


class _ArgumentParser(argparse.ArgumentParser):
    """argparse with the one error contract: a usage mistake raises :class:`UsageError` (one line, exit 2)
    instead of printing the usage text and exiting inside the parser."""

    def error(self, message: str):  # type: ignore[override]
        verb = self.prog.removeprefix("symgeom").strip()
        raise UsageError(f"{verb}: {message}" if verb else message)


def _one_line(text: str, most: int = 600) -> str:
    """A message as one printable line (line breaks and undecodable bytes escaped, at most ``most``
    characters: a long value is cut in the middle)."""
    s = text.encode("utf-8", "backslashreplace").decode("utf-8")
    s = s.replace("\r", "\\r").replace("\n", "\\n")
    return s if len(s) <= most else s[: most - 100] + " ... " + s[-95:]


def _apply_limits(items: Sequence[str] | None) -> None:
    from symgeom.exact.guards import parse_limit_assignments, set_limits

    env = os.environ.get("SYMGEOM_LIMITS")
    if env:
        set_limits(**parse_limit_assignments([env], "SYMGEOM_LIMITS"))
    if items:
        set_limits(**parse_limit_assignments(items, "--limit"))


def _parser() -> argparse.ArgumentParser:
    from symgeom.cli import progress
    from symgeom.cli._common import bounded_int

    p = _ArgumentParser(
        prog="symgeom",
        description="Exact symbolic computation for computer-aided geometric design "
        "(Dahl 2014, Elber 1992, Jaiswal et al. 2001).",
    )
    p.add_argument("--version", action="version", version=f"symgeom {__version__}")
    p.add_argument(
        "--limit",
        action="append",
        metavar="NAME=N",
        help="raise or lower a size limit of the input (e.g. max_input_degree=5000); see README 'Input is data'",
    )
    progress.add_options(p, top=True)
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    v = sub.add_parser("verify", help="re-derive the published results and print their verdicts")
    v.add_argument("ids", nargs="*", metavar="ID", help="result ids or prefixes (default: all)")
    v.add_argument("--json", action="store_true", help="print a JSON list instead of the table")
    v.add_argument("--list", action="store_true", help="list the result ids without running them")
    v.add_argument("--verbose", "-v", action="store_true", help="print the evidence of every verdict")
    progress.add_options(v)

    b = sub.add_parser("bench", help="benchmarks with their baselines measured in the same run")
    b.add_argument("cases", nargs="*", metavar="CASE", help="case names (default: all)")
    b.add_argument("--json", action="store_true", help="print JSON instead of the table")
    b.add_argument("--repeat", type=bounded_int(1, 1000), default=7, help="timed runs per method (default 7)")
    b.add_argument("--strict", action="store_true", help="exit 1 if a stated goal is not met")
    progress.add_options(b)

    for mod in _command_modules():
        mod.add_parser(sub)

    e = sub.add_parser("eval", help="evaluate a curve or surface given as geometry JSON")
    e.add_argument("--input", "-i", required=True, help="geometry JSON file (see README)")
    e.add_argument(
        "--at",
        required=True,
        action="append",
        help="parameter value(s), exact: 't' for curves or 'u,v' for surfaces; repeatable",
    )
    e.add_argument(
        "--patch", help="for a surface-set: evaluate only patch K (0-based; default every patch)", metavar="K"
    )
    e.add_argument("--json", action="store_true")
    return p


def _cmd_verify(args: argparse.Namespace) -> int:
    from symgeom.cli.progress import Progress
    from symgeom.verify import METHODS, run, select

    if args.list:
        for r in select(args.ids):
            print(f"{r.id:42s} {r.method:8s} {r.source}")
        return 0
    records = select(args.ids)  # validate the ids (and the options, below) before printing anything
    with Progress(args, total=len(records), desc="verify", unit="results") as bar:
        if not args.json:
            bar.write(f"{'id':42s} {'status':8s} {'method':8s} {'time':>9s}  title")

        def show(o):
            bar.update()
            if args.json:
                return
            bar.write(f"{o.record.id:42s} {o.status:8s} {o.method:8s} {o.seconds:8.3f}s  {o.record.title}")
            if o.status == "failed":
                bar.write(f"    FAILED: {o.error}")
            elif o.status == "erratum":
                bar.write(f"    printed wrong: {o.verdict.wrong}")
                bar.write(f"    corrected:     {o.verdict.corrected}")
                if args.verbose:
                    bar.write(f"    evidence:      {o.verdict.evidence}")
            elif args.verbose:
                bar.write(f"    evidence: {o.verdict.evidence}")

        outs = run(args.ids, progress=show, starting=lambda rec: bar.note(rec.id))
    results = [o.to_json() for o in outs]
    counts = {s: sum(1 for o in outs if o.status == s) for s in ("proved", "erratum", "failed")}
    methods = {m: sum(1 for o in outs if o.method == m) for m in METHODS}
    if args.json:
        print(json.dumps(results, indent=2))
    else:
        total = sum(o.seconds for o in outs)
        by_method = ", ".join(f"{n} {m}" for m, n in methods.items())
        print(
            f"\n{len(outs)} results: {counts['proved']} proved, {counts['erratum']} errata, "
            f"{counts['failed']} failed; methods: {by_method} ({total:.1f}s)"
        )
    return 1 if counts["failed"] else 0


def _cmd_bench(args: argparse.Namespace) -> int:
    from symgeom.bench import cases
    from symgeom.bench.harness import reporting
    from symgeom.cli.progress import Progress

    avail = cases()
    names = args.cases or list(avail)
    for n in names:
        if n not in avail:
            raise InputError(f"unknown benchmark {n!r}; available: {', '.join(avail)}")
    results = []
    with Progress(args, total=len(names), desc="bench", unit="cases") as bar:
        for n in names:
            bar.note(n)
            with reporting(lambda name, done, runs, case=n: bar.note(f"{case}: {name} ({done}/{runs})")):
                r = avail[n](args.repeat)
            bar.update()
            results.append(r)
            if not args.json:
                bar.write(f"\n== {r.case}: {r.description}")
                for t in r.timings:
                    bar.write(
                        f"   {t.name:72s} {t.median_ms:10.3f} ms  (min {t.min_ms:.3f}, max {t.max_ms:.3f}, n={t.runs})"
                    )
                for k, val in r.ratios.items():
                    bar.write(f"   ratio {k:64s} {val:10.2f}")
                for k, g in r.goals.items():
                    bar.write(f"   goal  {k:64s} {'met' if g['met'] else 'NOT MET'} ({g['value']})")
                for note in r.notes:
                    bar.write(f"   note: {note}")
    import platform

    import flint
    import sympy

    meta = {
        "python": platform.python_version(),
        "sympy": sympy.__version__,
        "flint": flint.__version__,
        "machine": platform.machine(),
        "symgeom": __version__,
    }
    if args.json:
        print(json.dumps({"meta": meta, "cases": [r.to_json() for r in results]}, indent=2))
    unmet = [k for r in results for k, g in r.goals.items() if not g["met"]]
    if unmet and args.strict:
        return 1
    return 0


def _cmd_eval(args: argparse.Namespace) -> int:
    from symgeom import io
    from symgeom.bezier import BezierSurface
    from symgeom.bspline import BSplineSurface
    from symgeom.cli._common import exact_option
    from symgeom.cli.oracle import patch_selection
    from symgeom.exact.field import decimal
    from symgeom.patchset import SurfaceSet

    if len(args.at) > 10_000:
        raise InputError("--at: at most 10000 parameter values")
    obj = io.load(args.input)
    if isinstance(obj, SurfaceSet):
        ks = patch_selection(args.patch, len(obj.patches))
        objs = [(k, obj.patches[k]) for k in ks]
    else:
        if args.patch is not None:
            raise InputError(f"--patch: {args.input} is a single {type(obj).__name__}, not a surface-set")
        objs = [(None, obj)]
    out = []
    for at in args.at:
        for k, o in objs:
            surface = isinstance(o, (BezierSurface, BSplineSurface))
            parts = [s.strip() for s in at.split(",")]
            if len(parts) != (2 if surface else 1):
                raise InputError(f"--at {at!r}: give {'u,v' if surface else 't'}")
            vals = [exact_option(p, "--at") for p in parts]
            val = o(*vals)
            coords = val if isinstance(val, tuple) else (val,)
            row = {
                "at": parts,
                "point": [io.number_to_string(c) for c in coords],
                "decimal": [decimal(c) for c in coords],
            }
            out.append(row if k is None else {"patch": k, **row})
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        for o in out:
            approx = ", ".join(x if isinstance(x, str) else f"{x:.15g}" for x in o["decimal"])
            head = "" if "patch" not in o else f"patch {o['patch']}: "
            print(f"{head}{','.join(o['at'])}: ({', '.join(o['point'])})  ~ ({approx})")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``symgeom`` command line (``argv`` without the program name); returns the exit code. Limits
    changed with ``--limit`` hold for this call only."""
    import dataclasses

    from symgeom.exact.guards import LIMITS

    saved = dataclasses.asdict(LIMITS)
    try:
        return _main(argv)
    finally:
        for k, v in saved.items():
            setattr(LIMITS, k, v)


def _main(argv: Sequence[str] | None) -> int:
    # exact results can have more than Python's default 4300 digits; the input limits bound their size instead
    sys.set_int_max_str_digits(0)
    try:
        parser = _parser()
        args = parser.parse_args(argv)
        if args.command is None:
            parser.print_help()
            return 0
        _apply_limits(args.limit)
        handlers = {"verify": _cmd_verify, "bench": _cmd_bench, "eval": _cmd_eval}
        for mod in _command_modules():
            handlers[mod.COMMAND] = mod.run
        return handlers[args.command](args)
    except SymgeomError as err:
        if os.environ.get("SYMGEOM_DEBUG"):
            raise
        print(f"symgeom: error: {_one_line(str(err))}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("symgeom: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except Exception as err:  # never a traceback for the user, unless asked for
        if os.environ.get("SYMGEOM_DEBUG"):
            raise
        msg = _one_line(str(err).splitlines()[0]) if str(err) else ""
        print(
            f"symgeom: internal error: {type(err).__name__}: {msg} (set SYMGEOM_DEBUG=1 for a traceback)",
            file=sys.stderr,
        )
        return 70


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
