"""``symgeom layout``: a surface as flat sheet pieces, by a piecewise ruled approximation (Elber 1992, sec. 5.3).

    symgeom layout --input S.json --tolerance TAU [--direction u|v] -o pieces.json|pieces.svg|pieces.dxf
                   [--split curvature|midpoint] [--speed best|greville|projection] [--max-pieces N]
                   [--chord T] [--max-segments N]

Alg. 5.2: the surface is cut along the ruling direction into pieces, each replaced by the ruled surface between
its two exact rails (``--direction u``: rails S(u, v_k), rulings and cuts in v, as in the thesis; ``v``: the other
way), until the exact bound (5.5) of every piece is <= TAU; Lemma 5.1 says which pieces are developable; every
piece is unrolled by a triangle strip and the measured layout distortion is reported. The output format follows
the suffix of ``-o``: ``.json`` (the report, with the exact ruled surfaces and the flat outlines), ``.svg``
(outlines and bend lines, mm) or ``.dxf`` (layers CUT, BEND, LABEL; needs ``symgeom[cam]``); a short summary is
printed. Exit 0 when every piece meets TAU, 1 when ``--max-pieces`` ran out first (the pieces are still
written), 2 for bad input.

>>> import pathlib, tempfile
>>> from symgeom.cli.main import main
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> net = '[[["0", "0", "0"], ["0", "1", "1"], ["0", "2", "0"]], [["1", "0", "0"], ["1", "1", "1"], ["1", "2", "0"]]]'
>>> _ = (d / "s.json").write_text('{"type": "bezier-surface", "degree": [1, 2], "points": ' + net + "}")
>>> from symgeom.cli import layout as cli  # run the verb through its own parser
>>> cli.run(cli.parser().parse_args(["--input", str(d / "s.json"), "--tolerance", "1/10", "-o", str(d / "p.json")]))
layout: 4 pieces, max bound 0.0607 <= 1/10, 4 developable, max distortion 0 (chords within 1/10)
0
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from symgeom.cli._common import bounded_int, check_output, positive_rational_option, write_output
from symgeom.errors import InputError

COMMAND = "layout"
HELP = "flat sheet pieces of a surface: piecewise ruled approximation with a bound, unrolled (Elber ch. 5)"
FORMATS = (".json", ".svg", ".dxf")


def add_parser(sub: Any) -> None:
    p = sub.add_parser("layout", help=HELP)
    _options(p)


def _options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--input", "-i", required=True, help="geometry JSON: a bezier-surface or bspline-surface in 3-space")
    p.add_argument(
        "--tolerance", "-t", required=True, help="bound on the distance from the surface to its ruled pieces (exact)"
    )
    p.add_argument(
        "--direction",
        choices=["u", "v"],
        default="u",
        help="direction of the exact rails: u (default, the thesis: rails S(u, v_k), rulings and cuts in v) or v",
    )
    p.add_argument("-o", "--output", required=True, help="pieces.json, pieces.svg or pieces.dxf (by the suffix)")
    p.add_argument(
        "--split",
        choices=["curvature", "midpoint"],
        default="curvature",
        help="where to cut a piece that misses the tolerance: at the largest interior maximum of the normal "
        "curvature in the ruling direction (default, sec. 5.3.2) or in the middle (Alg. 5.2)",
    )
    p.add_argument(
        "--speed",
        choices=["best", "greville", "projection"],
        default="best",
        help="speed matching of the ruled pieces: the smaller bound of Greville and projected columns (default), "
        "Greville only, or one projected column (Fig. 5.9)",
    )
    p.add_argument("--max-pieces", type=bounded_int(1, 1024), default=64, help="most pieces, 1 to 1024 (default 64)")
    p.add_argument("--chord", help="chords of the unrolled rails within this distance of the rails (default TAU)")
    p.add_argument(
        "--max-segments",
        type=bounded_int(2, 4096),
        default=1024,
        help="most chords per rail of a piece, 2 to 4096 (default 1024)",
    )


def parser() -> argparse.ArgumentParser:
    """The options of the verb alone (tests and doctests); ``symgeom layout`` builds them through
    :func:`add_parser`."""
    from symgeom.cli.main import _ArgumentParser

    p = _ArgumentParser(prog="symgeom layout")
    _options(p)
    return p


def run(args: argparse.Namespace) -> int:
    from symgeom import io
    from symgeom.bezier import BezierSurface
    from symgeom.bspline import BSplineSurface
    from symgeom.exact.grammar import number_to_string
    from symgeom.machining.drawing import layout, report, to_dxf, to_svg

    tol = positive_rational_option(args.tolerance, "--tolerance")
    chord = positive_rational_option(args.chord, "--chord") if args.chord is not None else tol
    out = check_output(args.output, [args.input])
    fmt = out.suffix.lower()
    if fmt not in FORMATS:
        raise InputError(f"-o {args.output}: the suffix must be one of {', '.join(FORMATS)}")
    if fmt == ".dxf":
        try:
            import ezdxf  # noqa: F401
        except ImportError:
            raise InputError("-o *.dxf needs the optional extra: pip install 'symgeom[cam]'") from None
    obj = io.load(args.input)
    if not isinstance(obj, (BezierSurface, BSplineSurface)):
        raise InputError(f"--input {args.input}: layout needs one bezier-surface or bspline-surface")
    L = layout(obj, tol, args.direction, args.split, args.speed, args.max_pieces, chord, args.max_segments)
    labels = [str(k) for k in range(len(L.placed))]
    if fmt == ".json":
        import json

        text = json.dumps(report(L, args.input), indent=1) + "\n"
    elif fmt == ".svg":
        text = to_svg(L.placed, labels)
    else:
        text = to_dxf(L.placed, labels)
    write_output(args.output, text, [args.input])
    A = L.approximation
    worst = max(p.bound_sq for p in A.pieces)
    dev = sum(1 for p in A.pieces if p.developable)
    dist = max(F.distortion for F in L.flats)
    cmp = "<=" if A.tolerance_met else ">"
    pieces = f"{len(A.pieces)} piece{'s' if len(A.pieces) != 1 else ''}"
    print(
        f"layout: {pieces}, max bound {round_up(worst)} {cmp} {number_to_string(tol)}, "
        f"{dev} developable, max distortion {dist:.2g} (chords within {number_to_string(chord)})"
    )
    if not A.tolerance_met:
        print(
            f"symgeom: warning: tolerance not met with {A.max_pieces} pieces; raise --max-pieces "
            "or --tolerance, or try the other --direction",
            file=sys.stderr,
        )
        return 1
    return 0


def round_up(bound_sq: Any, digits: int = 3) -> str:
    """sqrt(bound_sq) as a decimal with ``digits`` significant digits, rounded up (never below the bound).

    >>> round_up(2), round_up(0), round_up("1/4")
    ('1.42', '0', '0.5')
    """
    from decimal import ROUND_CEILING, Decimal, localcontext

    from symgeom.machining.ruled import sqrt_upper

    b = sqrt_upper(bound_sq, 64)
    if b == 0:
        return "0"
    with localcontext() as ctx:
        ctx.prec = digits
        ctx.rounding = ROUND_CEILING
        q = +(Decimal(int(b.p)) / Decimal(int(b.q)))
    return format(q.normalize(), "f")


__all__ = ["COMMAND", "HELP", "add_parser", "parser", "round_up", "run"]
