"""``symgeom offset``: an offset of a curve or surface with a certified global error bound (Elber 1992, ch. 3).

    symgeom offset --input CURVE.json --distance D --tolerance EPS [-o OUT.json]
                   [--method perturb+refine|refine|perturb] [--bits N|exact] [--euclidean] [--max-steps N]
                   [--distance-function D.json]

The output is the offset in the geometry schema (a ``bspline-curve`` / ``bspline-surface`` with the input's knots
refined, or a Bezier object when no knot was inserted) plus ``"error_bound"``: a certified bound of
|epsilon| = | ||offset - input||^2 - d^2 | on the whole domain (exact string and decimal), the Euclidean bound it
implies, and the refinement/perturbation ``"history"``. Exit status 0 when the tolerance is met, 1 when
``--max-steps`` ran out first (the best offset is still written), 2 for bad input.

>>> import pathlib, tempfile
>>> from symgeom.cli.main import main
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "c.json").write_text('{"type": "bezier-curve", "points": [["0", "0"], ["1/2", "1"], ["1", "0"]]}')

>>> main(["offset", "--input", str(d / "c.json"), "--distance", "1/10", "--tolerance", "1/10", "-o", str(d / "o.json")])
0
>>> import json; json.loads((d / "o.json").read_text())["tolerance_met"]
True
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from symgeom.cli._common import bounded_int, exact_option, positive_rational_option, write_output
from symgeom.errors import InputError

COMMAND = "offset"


def add_parser(sub: Any) -> None:
    p = sub.add_parser("offset", help="offset a curve or surface with a certified global error bound (Elber ch. 3)")
    p.add_argument("--input", "-i", required=True, help="geometry JSON: a planar curve or a surface in 3-space")
    p.add_argument(
        "--distance",
        "-d",
        help="offset distance, exact (e.g. 7/10); the side is that of N_o = C' turned "
        "by +90 degrees (curves) or of F_u x F_v (surfaces)",
    )
    p.add_argument(
        "--distance-function",
        help="geometry JSON of a scalar polynomial curve d(t) or surface d(u, v) "
        "(variable distance, sec. 3.3) instead of --distance",
    )
    p.add_argument("--tolerance", "-t", required=True, help="bound on |epsilon| = | ||delta||^2 - d^2 | (exact)")
    p.add_argument(
        "--euclidean",
        action="store_true",
        help="read --tolerance as a bound on | ||delta|| - |d| | instead (converted exactly by (3.7))",
    )
    p.add_argument(
        "--method",
        choices=["perturb+refine", "refine", "perturb"],
        default="perturb+refine",
        help="Alg. 3.2 then 3.1 (default), Alg. 3.1 only, or Alg. 3.2 only",
    )
    p.add_argument(
        "--bits", default="64", help="round perturbed control points to multiples of 2^-bits ('exact': no rounding)"
    )
    p.add_argument(
        "--max-steps",
        type=bounded_int(1, 200),
        default=60,
        help="refinement + perturbation steps (1 to 200, default 60)",
    )
    p.add_argument("-o", "--output", help="write the JSON here instead of stdout")


def _bits(s: str) -> int | None:
    if s == "exact":
        return None
    try:
        return bounded_int(8, 4096)(s)
    except argparse.ArgumentTypeError:
        raise InputError(f"--bits: 'exact' or a whole number from 8 to 4096, got {s!r:.40}") from None


def run(args: argparse.Namespace) -> int:
    from symgeom import io
    from symgeom.analysis.offset import euclidean_bound, euclidean_tolerance, offset_curve
    from symgeom.analysis.offset_surface import offset_surface
    from symgeom.analysis.trichotomy import round_up
    from symgeom.bezier import BezierCurve, BezierSurface
    from symgeom.bspline import BSplineCurve, BSplineSurface
    from symgeom.exact.field import decimal

    obj = io.load(args.input)
    if (args.distance is None) == (args.distance_function is None):
        raise InputError("give exactly one of --distance and --distance-function")
    distance = exact_option(args.distance, "--distance") if args.distance is not None else None
    if distance is None:
        distance = io.load(args.distance_function)
    tol = positive_rational_option(args.tolerance, "--tolerance")
    if args.euclidean:
        if args.distance is None:
            raise InputError("--euclidean needs a constant --distance")
        tol_eps = euclidean_tolerance(tol, distance)
    else:
        tol_eps = tol
    bits = _bits(args.bits)
    surface = isinstance(obj, (BezierSurface, BSplineSurface))
    if surface:
        if isinstance(distance, (BezierCurve, BSplineCurve)):
            raise InputError("a surface needs a distance surface d(u, v)")
        res = offset_surface(obj, distance, tol_eps, args.method, bits, args.max_steps)
        out_obj = res.offset
        if isinstance(obj, BezierSurface) and len(out_obj.bezier_patches()) == 1:
            out_obj = out_obj.bezier_patches()[0][1]
        normals = [x for row in res.exact_normals for x in row]
    elif isinstance(obj, (BezierCurve, BSplineCurve)):
        if isinstance(distance, (BezierSurface, BSplineSurface)):
            raise InputError("a curve needs a distance curve d(t)")
        res = offset_curve(obj, distance, tol_eps, args.method, bits, args.max_steps)
        out_obj = res.offset
        if isinstance(obj, BezierCurve) and res.offset_bezier() is not None:
            out_obj = res.offset_bezier()
        normals = res.exact_normals
    else:  # pragma: no cover - io.load returns one of the four types
        raise InputError("unsupported geometry")
    bound = res.bound
    met = bound <= tol_eps
    d_const = distance if args.distance is not None else None
    extra = {
        "offset_of": args.input,
        "distance": args.distance if args.distance is not None else f"function {args.distance_function}",
        "tolerance": args.tolerance,
        "tolerance_kind": "euclidean" if args.euclidean else "squared (epsilon = ||delta||^2 - d^2)",
        "epsilon_tolerance": io.number_to_string(tol_eps),
        "error_bound": io.number_to_string(bound),
        "error_bound_decimal": decimal(bound),
        "error_bound_rounded_up": io.number_to_string(round_up(bound)),
        "error_bound_meaning": "max over the whole domain of |epsilon| <= error_bound, certified by the control "
        "coefficients of epsilon (Elber 1992, sec. 3.1)",
        "tolerance_met": bool(met),
        "method": args.method,
        "rounding_bits": bits,
        "exact_normals": sum(1 for x in normals if x),
        "rounded_normals": sum(1 for x in normals if not x),
        "history": res.history_json(),
    }
    if d_const is not None:
        extra["euclidean_error_bound"] = euclidean_bound(bound, d_const)
    text = io.dumps(out_obj, **extra)
    if args.output:
        write_output(args.output, text + "\n", [args.input, args.distance_function])
    else:
        print(text)
    if not met:
        print(
            f"symgeom: warning: tolerance not met after {len(res.history)} steps (bound {_short(decimal(bound))}); "
            "increase --max-steps",
            file=sys.stderr,
        )
        return 1
    return 0


def _short(x) -> str:
    return x if isinstance(x, str) else f"{x:.3e}"


__all__ = ["COMMAND", "add_parser", "run"]
