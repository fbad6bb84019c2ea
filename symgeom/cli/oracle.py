"""``symgeom oracle``: exact reference values for other libraries' tests.

    symgeom oracle --input GEOMETRY.json (--points N [--seed S] | --at LIST | --at-file FILE)
                   [--side left|right|both] [--digits D] [--format json|csv] [--quantity Q1,Q2,...]
                   [--patch K] [-o FILE]

``--at 1/3,1/2`` (curves: parameters separated by commas) or ``--at "1/3 1/4;1/2 1/2"`` (surfaces: ``u v``
pairs separated by semicolons); ``--at-file`` reads one parameter or ``u v`` pair per line (``#`` comments).
Parameters are exact: rationals, or decimals read exactly (``0.1`` is 1/10). ``--side`` picks the piece on an
interior breakpoint (``both``: a sample per side).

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
kind,side_t,t,t_exact,x,x_decimal,x_scale,...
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
SIDE_CHOICES = ("left", "right", "both")
MAX_CHOSEN = 100_000


def _pairs(text: str, k: int, option: str) -> list[list[str]]:
    """The coordinates of the parameters in one ``--at`` value (see the module docstring)."""
    groups = text.split(",") if k == 1 else text.split(";")
    out = []
    for g in groups:
        parts = g.replace(",", " ").split()
        if len(parts) != k:
            want = "t values separated by commas" if k == 1 else "'u v' pairs separated by semicolons"
            raise InputError(f"{option}: {g.strip()[:60]!r} is not a parameter; give {want}")
        out.append(parts)
    return out


def chosen_parameters(at: list[str] | None, at_file: str | None, k: int) -> list[tuple] | None:
    """The exact parameters of ``--at`` / ``--at-file`` (None when neither is given), InputError otherwise.

    >>> chosen_parameters(["1/3, 0.5"], None, 1)
    [(1/3,), (1/2,)]
    """
    from symgeom.cli._common import exact_option

    if at is None and at_file is None:
        return None
    texts: list[tuple[str, list[str]]] = []
    for a in at or []:
        texts += [("--at", p) for p in _pairs(a, k, "--at")]
        if len(texts) > MAX_CHOSEN:
            raise InputError(f"--at: at most {MAX_CHOSEN} parameters")
    if at_file is not None:
        for n, line in enumerate(_lines(at_file), 1):
            line = line.split("#", 1)[0].strip()
            if line:
                texts += [(f"--at-file {at_file} line {n}", p) for p in _pairs(line, k, f"--at-file line {n}")]
            if len(texts) > MAX_CHOSEN:
                raise InputError(f"--at-file: at most {MAX_CHOSEN} parameters")
    if not texts:
        raise InputError("--at-file: the file gives no parameter")
    return [tuple(exact_option(x, where) for x in p) for where, p in texts]


def _lines(path: str) -> list[str]:
    """The lines of the ``--at-file`` (a bounded regular UTF-8 file)."""
    from symgeom.exact.jsondata import read_input_file

    data = read_input_file(path, f"--at-file {path}", "a text file")
    try:
        return data.decode("utf-8").splitlines()
    except UnicodeDecodeError:
        raise InputError(f"--at-file {path}: not UTF-8 text") from None


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "oracle",
        help="exact test vectors at chosen or random parameters: points, derivatives, Frenet frames, curvatures",
    )
    p.add_argument("--input", "-i", required=True, help="geometry JSON or expression JSON")
    p.add_argument("--points", type=bounded_int(1, 100_000), help="number of random test points")
    p.add_argument(
        "--at",
        action="append",
        help="chosen parameters, exact: '1/3,1/2' (curves) or '1/3 1/4;1/2 1/2' (surfaces); repeatable",
    )
    p.add_argument("--at-file", metavar="FILE", help="chosen parameters, one 't' or 'u v' per line")
    p.add_argument(
        "--side",
        choices=list(SIDE_CHOICES),
        default="right",
        help="on a knot: the value from the left or right piece, or both (default right)",
    )
    p.add_argument("--seed", type=bounded_int(0, 2**63 - 1), default=0, help="seed of the random points (default 0)")
    p.add_argument(
        "--digits", type=bounded_int(1, 1000), default=17, help="significant digits of the decimals (default 17)"
    )
    p.add_argument("--format", choices=["json", "csv"], default="json")
    p.add_argument(
        "--quantity",
        default="point",
        help="comma-separated: point, d1 ... d8, tangent, principal_normal, binormal, frenet, kappa, torsion, "
        "curvature; surfaces: normal, unit_normal, first_fundamental_form, second_fundamental_form, K, H, k1, k2, "
        "principal_directions (default point)",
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
    from symgeom.codegen.kernel import source_of
    from symgeom.codegen.oracle import oracle, to_csv
    from symgeom.patchset import SurfaceSet

    quantities = list_option(args.quantity, "--quantity")
    given = [o for o, v in (("--points", args.points), ("--at", args.at), ("--at-file", args.at_file)) if v is not None]
    if len(given) != 1:
        raise InputError(
            "give one of --points, --at and --at-file" + (f" (not {' and '.join(given)})" if given else "")
        )
    obj = load_input(args.input)
    is_set = isinstance(obj, SurfaceSet)
    if not is_set and args.patch is not None:
        raise InputError(f"--patch: {args.input} is not a surface-set")
    ks = patch_selection(args.patch, len(obj.patches)) if is_set else [None]
    first = obj.patches[ks[0]] if is_set else obj
    k = source_of(first).k
    at = chosen_parameters(args.at, args.at_file, k)
    count = args.points if at is None else len(at)
    what = "--at" if args.at is not None else "--at-file"
    with Progress(args, total=len(ks) * count, desc="oracle", unit="point") as bar:
        parts = []
        for k in ks:
            if k is not None:
                bar.note(f"patch {k}")
            parts.append(
                oracle(
                    obj if k is None else obj.patches[k],
                    args.points or 1,
                    args.seed,
                    args.digits,
                    quantities,
                    on_point=bar.update,
                    at=at,
                    side=args.side,
                    what=what,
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


__all__ = ["COMMAND", "add_parser", "chosen_parameters", "patch_selection", "run"]
