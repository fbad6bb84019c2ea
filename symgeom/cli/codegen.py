"""``symgeom codegen``: numeric kernels of exact objects, with their proved error bound and measured errors.

    symgeom codegen --target c|numpy|cuda|rust --input GEOMETRY.json --name NAME -o DIR
                    [--quantity point] [--strategy auto] [--tolerance 1e-11] [--points 512] [--seed 0]
                    [--flags "-O3 -ffp-contract=off"] [--time-points 200000] [--no-verify] [--json]

Writes the source (and a header for C and CUDA) and ``report.json`` into DIR. The kernel is compiled with the
machine's compiler, run at exact test points and compared with the exact values; a kernel whose error exceeds
its bound exits 1 (written, with ``"status": "failed"`` in its report, only when DIR did not exist: an existing
DIR is replaced by successful runs only). Without the target's compiler the verification is skipped (the report
says why) and the exit status is 0.

A ``surface-set`` input (e.g. ``symgeom blend --whole`` output) gives one kernel per patch, named NAME_pK, all in
DIR with one ``report.json`` holding every patch's report (``--patch K``: patch K alone, named NAME).

Every input is data: the names must be plain identifiers that no target reserves
(:func:`symgeom.codegen.expression.check_identifier`), the flags must pass the whitelist of
:mod:`symgeom.codegen.flags`, the numbers must be in range (``--points`` 1..10^6, ``--time-points`` 0..10^7,
``--seed`` 0..2^63 - 1, ``--tolerance`` > 0), all checked before any work. DIR is written atomically
(:func:`symgeom.codegen.report.write_folder`): it must not be or hold the input file, and an existing DIR must
be empty or an earlier output.

>>> from symgeom.cli.main import main
>>> main(["codegen", "--target", "c", "--input", "any.json", "--name", "free", "-o", "out"])  # a libc name
2
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
from pathlib import Path
from typing import Any

from symgeom.cli.progress import Progress, add_options
from symgeom.errors import InputError

COMMAND = "codegen"

TARGETS = ("c", "numpy", "cuda", "rust")
"""The names of :data:`symgeom.codegen.backends.BACKENDS`, written out so that the parser is built without importing
the code generator (numpy, the backends); ``tests/test_startup.py`` checks that they agree."""
STRATEGIES = ("auto", "de-casteljau", "basis", "horner", "expanded", "factored", "factored-horner")
"""The names of :data:`symgeom.codegen.kernel.STRATEGIES` (likewise)."""
QUANTITIES = (
    "point",
    "derivative",
    "derivative-u",
    "derivative-v",
    "normal",
    "gaussian-curvature-numerator",
    "curvature-numerator",
)
"""The names of :data:`symgeom.codegen.quantities.QUANTITIES` (likewise)."""


def add_parser(sub: Any) -> None:
    p = sub.add_parser("codegen", help="generate verified numeric kernels (C, numpy, CUDA, Rust) of an exact object")
    p.add_argument("--target", required=True, choices=list(TARGETS), help="kernel language")
    p.add_argument("--input", "-i", required=True, help="geometry JSON (e.g. `symgeom blend` output) or expression")
    p.add_argument("--name", required=True, help="kernel name (an identifier that no target language reserves)")
    p.add_argument(
        "-o", "--output", required=True, help="output folder, written atomically (new, empty or an earlier output)"
    )
    p.add_argument("--quantity", default="point", choices=list(QUANTITIES), help="what to compute (default point)")
    p.add_argument("--strategy", default="auto", choices=list(STRATEGIES), help="evaluation strategy (default auto)")
    p.add_argument("--tolerance", help="auto: largest bound relative to the output scale (default 1e-11)")
    p.add_argument("--points", default="512", help="test points of the verification, 1..1000000 (default 512)")
    p.add_argument("--seed", default="0", help="seed of the random test points, 0..2^63-1 (default 0)")
    p.add_argument(
        "--flags",
        help='compiler flags from a whitelist (symgeom.codegen.flags), written --flags="-O3 -march=native" '
        "(default -O3 -ffp-contract=off, cuda -O2; rust: --edition 2021 -O)",
    )
    p.add_argument("--time-points", default="200000", help="points for the timing, 0..10000000 (0: no timing)")
    p.add_argument("--no-verify", action="store_true", help="write the kernel without compiling and checking it")
    p.add_argument("--json", action="store_true", help="print report.json to stdout")
    p.add_argument(
        "--patch", metavar="K", help="for a surface-set: only patch K (0-based; default: every patch, one folder)"
    )
    add_options(p)


_INTEGER = re.compile(r"[+-]?[0-9]{1,20}")


def _generate(args, obj, name, tol, points, seed, flags, time_points, stage):
    """:func:`symgeom.codegen.report.generate` with the command's options (a failed verification is reported, not
    raised)."""
    from symgeom.codegen.report import generate

    return generate(
        obj,
        args.target,
        name,
        args.quantity,
        args.strategy,
        tolerance=tol,
        check=not args.no_verify,
        points=points,
        seed=seed,
        flags=flags,
        time_points=time_points,
        raise_on_failure=False,
        on_stage=stage,
    )


def _stages(bar: Progress):
    """The ``on_stage`` callback of :func:`symgeom.codegen.report.generate` on the bar: a stage that starts ends
    the one before."""
    started = []

    def stage(what: str) -> None:
        if started:
            bar.update()
        started.append(what)
        bar.note(what)

    return stage


def _integer(text: Any, option: str, lo: int, hi: int) -> int:
    """An option's integer value (ASCII digits) in [lo, hi], else InputError naming the option."""
    s = str(text).strip()
    if not _INTEGER.fullmatch(s) or not lo <= int(s) <= hi:
        shown = ascii(s[:40]) + ("..." if len(s) > 40 else "")
        raise InputError(f"{option} must be an integer from {lo} to {hi}, got {shown}")
    return int(s)


def _check_output_and_input(output: str, input_path: str) -> None:
    """Refuse an output folder that is, or holds, the input file (a run must never destroy its input)."""
    from symgeom.codegen.report import shown_path

    for name, p in (("-o", output), ("--input", input_path)):
        if "\x00" in p:
            raise InputError(f"{name} {shown_path(p)}: a file name has no NUL character")
    try:
        out, inp = Path(output).resolve(), Path(input_path).resolve()
    except (OSError, RuntimeError) as err:  # RuntimeError: a loop of symbolic links
        raise InputError(f"-o {shown_path(output)} or --input {shown_path(input_path)}: {err}") from None
    same = out == inp
    if not same and out.exists() and inp.exists():
        try:
            same = os.path.samefile(out, inp)
        except OSError:
            same = False
    if same:
        raise InputError(f"-o {shown_path(output)} is the input file; choose another output folder")
    if out in inp.parents:
        raise InputError(
            f"-o {shown_path(output)} holds the input file {shown_path(input_path)}, which replacing it would "
            "delete; choose another output folder"
        )


def run(args: argparse.Namespace) -> int:
    from symgeom.cli.oracle import patch_selection
    from symgeom.codegen.backends import backend
    from symgeom.codegen.expression import check_identifier
    from symgeom.codegen.flags import check_flags
    from symgeom.codegen.harness import MAX_POINTS, MAX_SEED, MAX_TIME_POINTS
    from symgeom.codegen.inputs import load_input
    from symgeom.codegen.report import check_output_folder, shown_path
    from symgeom.patchset import SurfaceSet

    # every check before any work
    points = _integer(args.points, "--points", 1, MAX_POINTS)
    time_points = _integer(args.time_points, "--time-points", 0, MAX_TIME_POINTS)
    seed = _integer(args.seed, "--seed", 0, MAX_SEED)
    tol = None
    if args.tolerance is not None:
        from symgeom.exact.coerce import to_rational

        tol = to_rational(args.tolerance, "--tolerance")
        if not 0 < tol <= 1:
            raise InputError(f"--tolerance: a relative error bound in (0, 1], got {args.tolerance!r:.40}")
    flags = None
    if args.flags is not None:
        try:
            import shlex

            flags = shlex.split(args.flags)
        except ValueError as err:
            raise InputError(f"--flags {args.flags!r} cannot be split into arguments: {err}") from None
        if not flags:
            raise InputError("--flags: empty; omit the option for the target's default flags")
        check_flags(flags, backend(args.target).toolchain_kind)
    check_identifier(args.name, "--name")
    _check_output_and_input(args.output, args.input)
    out_folder = check_output_folder(args.output)
    existed = os.path.lexists(out_folder)
    obj = load_input(args.input)
    if isinstance(obj, SurfaceSet):
        ks = patch_selection(args.patch, len(obj.patches))
        if args.patch is None:
            return _run_set(args, obj, ks, tol, points, seed, flags, time_points, existed)
        obj = obj.patches[ks[0]]
    elif args.patch is not None:
        raise InputError(f"--patch: {shown_path(args.input)} is not a surface-set")
    with Progress(args, total=1 if args.no_verify else 2, desc="codegen", unit="step") as bar:
        g = _generate(args, obj, args.name, tol, points, seed, flags, time_points, _stages(bar))
    failed = g.verification is not None and g.verification.status == "failed"
    if failed and existed:  # an existing folder is replaced by a successful run only
        if args.json:
            print(json.dumps(g.report(), indent=2))
        print(
            f"symgeom: error: the kernel failed verification: {g.verification.reason} "
            f"({shown_path(args.output)} left unchanged)",
            file=sys.stderr,
        )
        return 1
    paths = g.write(args.output)
    rep = g.report()
    if args.json:
        print(json.dumps(rep, indent=2))
    else:
        k = g.kernel
        print(f"{args.name}: {k.quantity} of {rep['object']['type']}, strategy {k.strategy} ({k.choice['chosen_by']})")
        bound = ", ".join(f"{o} {b:.3e}" for o, b in zip(k.outputs, rep["bound"]["absolute"]))
        print(f"  proved: program equals the exact object; |error| <= {bound}")
        if g.verification is not None:
            print(f"  {g.verification.summary()}")
        for p in paths:
            print(f"  wrote {p}")
    if g.verification is not None and g.verification.status == "failed":
        print(f"symgeom: error: the kernel failed verification: {g.verification.reason}", file=sys.stderr)
        return 1
    return 0


def _run_set(args, obj, ks, tol, points, seed, flags, time_points, existed) -> int:
    """Every patch of a surface-set: kernels NAME_pK in one folder, one report.json with all their reports."""
    from symgeom.codegen.expression import check_identifier
    from symgeom.codegen.report import FORMAT, shown_path, write_folder

    gens = []
    with Progress(args, total=len(ks) * (1 if args.no_verify else 2), desc="codegen", unit="step") as bar:
        stage = _stages(bar)
        for k in ks:
            name = f"{args.name}_p{k}"
            check_identifier(name, "--name")
            gens.append(_generate(args, obj.patches[k], name, tol, points, seed, flags, time_points, stage))
            bar.to(len(gens) * (1 if args.no_verify else 2))
    failed = [k for k, g in zip(ks, gens) if g.verification is not None and g.verification.status == "failed"]
    files: dict[str, str] = {}
    for g in gens:
        for fname, text in g.files.items():
            if fname in files or fname == "report.json":  # pragma: no cover - the names carry the patch number
                raise InputError(f"internal: two patches write {fname}")
            files[fname] = text
    rep = {
        "format": FORMAT,
        "type": "surface-set",
        "name": args.name,
        "target": args.target,
        "files": sorted(files),
        "seams": [{"edges": [[s.a.patch, s.a.side], [s.b.patch, s.b.side]], "reversed": s.reversed} for s in obj.seams],
        "patches": [{"patch": k, **g.report()} for k, g in zip(ks, gens)],
        "verification": {"status": "failed" if failed else "passed", "failed_patches": failed},
    }
    if failed and existed:
        print(
            f"symgeom: error: the kernels of patches {failed} failed verification ({shown_path(args.output)} left "
            "unchanged)",
            file=sys.stderr,
        )
        return 1
    write_folder(args.output, {**files, "report.json": json.dumps(rep, indent=2) + "\n"})
    if args.json:
        print(json.dumps(rep, indent=2))
    else:
        print(f"{args.name}: {args.quantity} of a surface-set of {len(obj.patches)} patches, kernels {args.name}_pK")
        for k, g in zip(ks, gens):
            status = g.verification.summary() if g.verification is not None else "not verified"
            print(f"  patch {k}: strategy {g.kernel.strategy}; {status}")
        for f in [*sorted(files), "report.json"]:
            print(f"  wrote {Path(args.output) / f}")
    if failed:
        print(f"symgeom: error: the kernels of patches {failed} failed verification", file=sys.stderr)
        return 1
    return 0


__all__ = ["COMMAND", "add_parser", "run"]
