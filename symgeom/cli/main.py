"""The ``symgeom`` command.

Subcommands: ``verify`` (re-derive every published result), ``bench`` (speed against baselines in the same
run), ``eval`` (exact values of a geometry JSON file at given parameters, on the oracle's machinery), and one
module of ``symgeom.cli`` per further verb. The error contract: a user mistake (a bad option, a malformed file, a
limit exceeded, degenerate geometry) prints exactly one line ``symgeom: error: ...`` on stderr and exits 2; 1 means
a verification or a goal failed; 70 is kept for internal errors (bugs); set ``SYMGEOM_DEBUG=1`` for a traceback.
Size limits (:mod:`symgeom.exact.guards`) are changed with ``--limit NAME=N`` before the verb, or
``SYMGEOM_LIMITS``.

>>> import pathlib, tempfile
>>> from symgeom.cli.main import main
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "c.json").write_text('{"type": "bezier-curve", "points": [["0", "0"], ["1/2", "1"], ["1", "0"]]}')

>>> main(["eval", "--input", str(d / "c.json"), "--at", "1/2"])
1/2: (1/2, 1/2)  ~ (5.0000000000000000e-01, 5.0000000000000000e-01)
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

COMMANDS = {
    "analyze": ("analyze", "surface analysis: curvature trichotomy and bounds (Elber ch. 4)"),
    "blend": ("blend", "closed-form rolling-ball blends (JSON in the geometry schema)"),
    "canal": ("canal", "canal surfaces from curves in R^{3,1}: principal curvatures (Dahl 2014, sec. 3.4)"),
    "codegen": ("codegen", "generate verified numeric kernels (C, numpy, CUDA, Rust) of an exact object"),
    "export": ("export", "write geometry JSON as STEP, IGES, BREP, STL, OBJ or glTF (needs [cad])"),
    "fillet": ("fillet", "round edges of a STEP, IGES or BREP solid with exact rolling-ball blends (needs [cad])"),
    "import": ("import_cad", "read a STEP, IGES or BREP file into exact symgeom JSON (needs [cad])"),
    "isotropic": ("isotropic", "quadrics in isotropic space, i-M circles and dual PN surfaces"),
    "layout": (
        "layout",
        "flat sheet pieces of a surface: piecewise ruled approximation with a bound, unrolled (Elber ch. 5)",
    ),
    "march": ("march", "numeric rolling-ball blend by marching on the Voronoi surface (Jaiswal 2001)"),
    "offset": ("offset", "offset a curve or surface with a certified global error bound (Elber ch. 3)"),
    "oracle": (
        "oracle",
        "exact test vectors at chosen or random parameters: points, derivatives, Frenet frames, curvatures",
    ),
    "schema": ("schema", "print the JSON Schema of an input or output format (--list: every name)"),
    "toolpath": ("toolpath", "gouge-free ball-end toolpath with a certified scallop height, as G-code (Elber ch. 5)"),
}
"""The verbs of the modules of ``symgeom.cli``: verb -> (module, the help line its ``add_parser`` gives). A command
line imports only the module of its verb; the others appear in the parser by name and help line only
(``tests/test_startup.py`` checks this table against :func:`_command_modules`)."""

_EVERY = "*"
"""``_parser(_EVERY)``: every verb with its whole parser."""


def _command_modules() -> list:
    """The subcommand modules of ``symgeom.cli``: every module other than ``main`` that defines ``COMMAND``,
    ``add_parser(subparsers)`` and ``run(args) -> int`` (one module per command, discovered in name order). The
    modules import nothing heavy at their top (their ``run`` does), so building the parser stays cheap; the
    folder is listed directly (``pkgutil.iter_modules`` would import ``inspect``)."""
    import importlib

    import symgeom.cli as pkg

    names = sorted(
        {f.name[:-3] for folder in pkg.__path__ for f in os.scandir(folder) if f.name.endswith(".py") and f.is_file()}
    )
    mods = []
    for name in names:
        if name in ("main", "__main__") or name.startswith("_") or not name.isidentifier():
            continue
        mod = importlib.import_module(f"symgeom.cli.{name}")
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
    env = os.environ.get("SYMGEOM_LIMITS")
    if not env and not items:
        return
    from symgeom.exact.guards import parse_limit_assignments, set_limits

    if env:
        set_limits(**parse_limit_assignments([env], "SYMGEOM_LIMITS"))
    if items:
        set_limits(**parse_limit_assignments(items, "--limit"))


def _parser(verb: str | None = _EVERY) -> argparse.ArgumentParser:
    """The parser of the command line: ``verb``'s options in full (every verb's for :data:`_EVERY`); the other verbs
    of :data:`COMMANDS` by name and help line only, so ``None`` gives the parser that finds the verb (and prints the
    overview ``--help``) without importing any command module."""
    import importlib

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
    where = v.add_mutually_exclusive_group()
    where.add_argument(
        "--jobs",
        "-j",
        metavar="N",
        help="run the records on N worker processes, 1 to 256 (default: the CPUs this process may use; "
        "1: one after another in this process); verdicts and order are the same",
    )
    where.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run the records on the Dask cluster of this scheduler (e.g. tcp://127.0.0.1:8786); needs the "
        "optional extra symgeom[distributed]",
    )
    progress.add_options(v)

    b = sub.add_parser("bench", help="benchmarks with their baselines measured in the same run")
    b.add_argument("cases", nargs="*", metavar="CASE", help="case names (default: all)")
    b_out = b.add_mutually_exclusive_group()
    b_out.add_argument("--json", action="store_true", help="print JSON instead of the table")
    b_out.add_argument(
        "--markdown", action="store_true", help="print one Markdown table of every timing and ratio (the README's)"
    )
    b.add_argument(
        "--repeat",
        type=bounded_int(1, 1000),
        default=7,
        help="interleaved timed rounds per comparison, at least 5 are run (default 7)",
    )
    b.add_argument("--strict", action="store_true", help="exit 1 if a stated goal is not met")
    progress.add_options(b)

    for command, (module, text) in COMMANDS.items():
        if verb in (_EVERY, command):
            importlib.import_module(f"symgeom.cli.{module}").add_parser(sub)
        else:
            sub.add_parser(command, help=text, add_help=False)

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
    e.add_argument(
        "--quantity",
        default="point",
        help="comma-separated oracle quantities (see symgeom oracle --help; default point)",
    )
    e.add_argument("--side", choices=["left", "right", "both"], default="right", help="on a knot: which piece")
    e.add_argument(
        "--digits", type=bounded_int(1, 1000), default=17, help="significant digits of the decimals (default 17)"
    )
    e.add_argument("--json", action="store_true", help="JSON: exact values and decimals as strings")
    return p


def _cmd_verify(args: argparse.Namespace) -> int:
    from symgeom.cli.progress import Progress
    from symgeom.verify import METHODS, select
    from symgeom.verify.parallel import executor, parse_jobs, warm_up

    jobs = parse_jobs(args.jobs)  # a bad value is refused, also with --list
    if args.list:
        for r in select(args.ids):
            print(f"{r.id:42s} {r.method:8s} {r.source}")
        return 0
    if args.scheduler is None:
        warm_up(jobs)  # the worker processes' imports overlap with loading the records here
    records = select(args.ids)  # validate the ids (and the options, below) before printing anything
    with (
        executor(records, jobs=jobs, scheduler=args.scheduler) as run,
        Progress(args, total=len(records), desc="verify", unit="results") as bar,
    ):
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
                bar.write(f"    printed wrong ({o.verdict.kind}): {o.verdict.wrong}")
                bar.write(f"    corrected:     {o.verdict.corrected}")
                if args.verbose:
                    bar.write(f"    evidence:      {o.verdict.evidence}")
            elif args.verbose:
                bar.write(f"    evidence: {o.verdict.evidence}")

        outs = []
        for o in run(starting=lambda rec: bar.note(rec.id)):  # in record order, as they finish
            outs.append(o)
            show(o)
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
    from symgeom.bench import cases, report
    from symgeom.bench.harness import reporting
    from symgeom.cli.progress import Progress

    avail = cases()
    names = args.cases or list(avail)
    for n in names:
        if n not in avail:
            raise InputError(f"CASE: unknown benchmark {n!r}; available: {', '.join(avail)}")
    flags = ["--json"] if args.json else ["--markdown"] if args.markdown else []
    meta = report.machine(args.repeat, [*args.cases, "--repeat", str(args.repeat), *flags])
    results = []
    with Progress(args, total=len(names), desc="bench", unit="cases") as bar:
        for n in names:
            bar.note(n)
            with reporting(lambda name, done, runs, case=n: bar.note(f"{case}: {name} ({done}/{runs})")):
                r = avail[n](args.repeat)
            bar.update()
            results.append(r)
            if not (args.json or args.markdown):  # the header (taken at the start) comes with the first result
                for line in (report.header_lines(meta) if len(results) == 1 else []) + ["", *report.text_lines(r)]:
                    bar.write(line)
    if args.json:
        print(json.dumps(report.to_json(results, meta), indent=2))
    elif args.markdown:
        print(report.markdown(results, meta), end="")
    unmet = [k for r in results for k, g in r.goals.items() if not g["met"]]
    if unmet and args.strict:
        return 1
    return 0


def _cmd_eval(args: argparse.Namespace) -> int:
    """``symgeom eval``: the oracle's machinery (:func:`symgeom.codegen.oracle.oracle`) at the ``--at`` values."""
    from symgeom import io
    from symgeom.cli._common import exact_option, list_option
    from symgeom.cli.oracle import patch_selection
    from symgeom.codegen.kernel import source_of
    from symgeom.codegen.oracle import oracle
    from symgeom.patchset import SurfaceSet

    if len(args.at) > 10_000:
        raise InputError("--at: at most 10000 parameter values")
    quantities = list(dict.fromkeys(["point", *list_option(args.quantity, "--quantity")]))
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
            n = source_of(o).k
            parts = [s.strip() for s in at.split(",")]
            if len(parts) != n:
                raise InputError(f"--at {at!r}: give {'u,v' if n == 2 else 't'}")
            vals = tuple(exact_option(p, "--at") for p in parts)
            data = oracle(
                o, at=[vals], side=args.side, digits=args.digits, quantities=quantities, what="--at", extrapolate=True
            )
            names = [c["name"] for c in data["columns"]]
            for sample in data["samples"]:
                values = sample["values"]
                coords = [c for c in names if values.get(c) is not None and c in ("x", "y", "z")]
                row = {
                    "at": parts,
                    "side": sample["side"],
                    "point": [values[c].get("exact", values[c].get("algebraic")) for c in coords],
                    "decimal": [values[c]["decimal"] for c in coords],
                }
                if quantities != ["point"]:
                    row["values"] = values
                if sample.get("undefined"):
                    row["undefined"] = sample["undefined"]
                out.append(row if k is None else {"patch": k, **row})
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        for o in out:
            head = "" if "patch" not in o else f"patch {o['patch']}: "
            side = "" if set(o["side"]) == {"-"} else f" ({'/'.join(o['side'])})"
            line = f"{head}{','.join(o['at'])}{side}: ({', '.join(o['point'])})  ~ ({', '.join(o['decimal'])})"
            extra = [
                f"{c} = {v['decimal']}" if v else f"{c} = undefined"
                for c, v in o.get("values", {}).items()
                if c not in ("x", "y", "z")
            ]
            print(line + ("" if not extra else "\n    " + ", ".join(extra)))
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``symgeom`` command line (``argv`` without the program name); returns the exit code. Limits
    changed with ``--limit`` hold for this call only."""
    saved = _limits_now()
    try:
        return _main(argv)
    finally:
        _restore_limits(saved)


def _limits_now() -> dict | None:
    """The size limits in force, or ``None`` when :mod:`symgeom.exact.guards` is not imported yet (its limits
    are then the defaults): ``--help`` and the light verbs need not import it."""
    guards = sys.modules.get("symgeom.exact.guards")
    return None if guards is None else dict(vars(guards.LIMITS))


def _restore_limits(saved: dict | None) -> None:
    """Put back the limits of :func:`_limits_now` (the defaults when it gave ``None``)."""
    guards = sys.modules.get("symgeom.exact.guards")
    if guards is None:
        return
    for k, v in (vars(guards.Limits()) if saved is None else saved).items():
        setattr(guards.LIMITS, k, v)


def _main(argv: Sequence[str] | None) -> int:
    # exact results can have more than Python's default 4300 digits; the input limits bound their size instead
    sys.set_int_max_str_digits(0)
    try:
        parser = _parser(None)
        verb = parser.parse_known_args(argv)[0].command
        if verb is None:
            parser.parse_args(argv)  # the mistakes of the options before any verb
            parser.print_help()
            return 0
        args = (parser if verb not in COMMANDS else _parser(verb)).parse_args(argv)
        _apply_limits(args.limit)
        handlers = {"verify": _cmd_verify, "bench": _cmd_bench, "eval": _cmd_eval}
        if verb in COMMANDS:
            import importlib

            return importlib.import_module(f"symgeom.cli.{COMMANDS[verb][0]}").run(args)
        return handlers[verb](args)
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
