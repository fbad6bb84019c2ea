"""``symgeom oracle``: exact reference values for other libraries' tests.

    symgeom oracle --input GEOMETRY.json --points N [--seed S] [--digits D] [--format json|csv]
                   [--quantity point,d1,d2,normal,curvature] [--patch K] [-o FILE]

A ``surface-set`` (e.g. ``symgeom blend --whole`` output) gives the oracle of every patch in one output (JSON:
``"patches"``, one oracle per patch; CSV: a first column ``patch``), or of patch K alone with ``--patch K``.

Parameter values (exact doubles, given as the shortest round-trip decimal and as exact rationals) and the exact
values there (rational strings, or algebraic expressions) with decimals correctly rounded to D significant
digits; see :mod:`symgeom.codegen.oracle` for the quantities and the README for the format.

>>> import pathlib, tempfile
>>> from symgeom.cli.main import main
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "c.json").write_text('{"type": "bezier-curve", "points": [["0", "0"], ["1/2", "1"], ["1", "0"]]}')

>>> main(["oracle", "--input", str(d / "c.json"), "--points", "1", "--format", "csv"])  # doctest: +ELLIPSIS
kind,t,t_exact,...
0
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from symgeom.cli._common import bounded_int, list_option, write_output
from symgeom.cli.progress import Progress, add_options
from symgeom.errors import InputError

COMMAND = "oracle"


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "oracle", help="exact test vectors: parameters and exact values (points, derivatives, curvature)"
    )
    p.add_argument("--input", "-i", required=True, help="geometry JSON or expression JSON")
    p.add_argument("--points", type=bounded_int(1, 100_000), required=True, help="number of test points")
    p.add_argument("--seed", type=bounded_int(0, 2**63 - 1), default=0, help="seed of the random points (default 0)")
    p.add_argument(
        "--digits", type=bounded_int(1, 1000), default=17, help="significant digits of the decimals (default 17)"
    )
    p.add_argument("--format", choices=["json", "csv"], default="json")
    p.add_argument(
        "--quantity",
        default="point",
        help="comma-separated: point, d1, d2, normal, curvature (default point)",
    )
    p.add_argument("--patch", metavar="K", help="for a surface-set: only patch K (0-based; default every patch)")
    p.add_argument("-o", "--output", help="write to this file instead of stdout")
    add_options(p)


def patch_selection(option: Any, n: int) -> list[int]:
    """The patches of a surface-set of n patches that ``--patch`` selects (None: all), InputError otherwise.

    >>> patch_selection(None, 3), patch_selection("1", 3)
    ([0, 1, 2], [1])
    """
    if option is None:
        return list(range(n))
    s = str(option).strip()
    if not (s.isascii() and s.isdigit() and len(s) <= 6) or int(s) >= n:
        shown = ascii(s[:40])
        raise InputError(f"--patch {shown}: a patch number from 0 to {n - 1} (the surface-set has {n} patches)")
    return [int(s)]


def run(args: argparse.Namespace) -> int:
    from symgeom.codegen.inputs import load_input
    from symgeom.codegen.oracle import oracle, to_csv
    from symgeom.patchset import SurfaceSet

    quantities = list_option(args.quantity, "--quantity")
    obj = load_input(args.input)
    is_set = isinstance(obj, SurfaceSet)
    if not is_set and args.patch is not None:
        raise InputError(f"--patch: {args.input} is not a surface-set")
    ks = patch_selection(args.patch, len(obj.patches)) if is_set else [None]
    with Progress(args, total=len(ks) * args.points, desc="oracle", unit="point") as bar:
        parts = []
        for k in ks:
            if k is not None:
                bar.note(f"patch {k}")
            parts.append(
                oracle(
                    obj if k is None else obj.patches[k],
                    args.points,
                    args.seed,
                    args.digits,
                    quantities,
                    on_point=bar.update,
                )
            )
    if is_set and not (len(ks) == 1 and args.patch is not None):
        if args.format == "json":
            text = json.dumps(
                {"type": "surface-set", "patches": [{"patch": k, **d} for k, d in zip(ks, parts)]}, indent=1
            )
        else:
            text = _csv_of_set(ks, parts)
    else:
        text = json.dumps(parts[0], indent=1) if args.format == "json" else to_csv(parts[0])
    if args.output:
        try:
            write_output(args.output, text if text.endswith("\n") else text + "\n", [args.input])
        except OSError as err:
            raise InputError(f"cannot write {args.output}: {err.strerror}") from None
    else:
        print(text, end="" if text.endswith("\n") else "\n")
    return 0


def _csv_of_set(ks: list[int], parts: list[dict]) -> str:
    """The CSV of several patches: one header, a first column ``patch``."""
    from symgeom.codegen.oracle import to_csv

    lines = []
    for k, d in zip(ks, parts):
        rows = to_csv(d).splitlines()
        if not lines:
            lines.append("patch," + rows[0])
        lines += [f"{k},{r}" for r in rows[1:]]
    return "\n".join(lines) + "\n"


__all__ = ["COMMAND", "add_parser", "patch_selection", "run"]
