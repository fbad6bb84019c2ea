"""``symgeom analyze``: global analysis of surfaces (Elber 1992, ch. 4).

    symgeom analyze curvature --input SURFACE.json [--json] [--tolerance 1/64] [--orientation 1|-1]
                              [--no-bounds] [--no-curves] [--levels c1,c2,...]

``curvature`` splits the parameter domain into convex, concave, saddle and flat regions with certified signs
(the trichotomy, sec. 4.2.1), lists each region's area, sample point, bounding box, the trimming curves
(|L^| = 0, traced by Alg. 2.1) that bound it and certified curvature bounds (xi, psi, phi of sec. 4.2.2);
with ``--levels`` also the regions of bounded curvature xi = k1^2 + k2^2 between the given levels.

>>> import pathlib, tempfile
>>> from symgeom.cli.main import main
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> net = '[[["0","0","0"],["0","1","0"]],[["1","0","0"],["1","1","1"]]]'
>>> _ = (d / "s.json").write_text('{"type": "bezier-surface", "degree": [1, 1], "points": ' + net + '}')
>>> main(["analyze", "curvature", "--input", str(d / "s.json"), "--no-curves"])  # doctest: +ELLIPSIS
domain ['0', '1', '0', '1'], 1 patch(es), tolerance 1/64
regions: {'convex': 0, 'concave': 0, 'saddle': 1, 'flat': 0}
...
0
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from symgeom.cli._common import bounded_int, list_option, positive_rational_option
from symgeom.errors import InputError

COMMAND = "analyze"


def add_parser(sub: Any) -> None:
    p = sub.add_parser("analyze", help="surface analysis: curvature trichotomy and bounds (Elber ch. 4)")
    p.add_argument("what", choices=["curvature"], help="the analysis to run")
    p.add_argument("--input", "-i", required=True, help="geometry JSON of a Bezier or B-spline surface in 3-space")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.add_argument("--tolerance", default="1/64", help="side of the uncertified boundary cells (default 1/64)")
    p.add_argument("--orientation", type=bounded_int(-1, 1), default=1, choices=[1, -1], help="-1 flips the normal")
    p.add_argument("--no-bounds", action="store_true", help="skip the certified curvature bounds")
    p.add_argument("--no-curves", action="store_true", help="skip tracing the trimming curves")
    p.add_argument("--levels", help="comma-separated xi levels for regions of bounded curvature (e.g. 1,4)")
    p.add_argument("--cells", action="store_true", help="include every certified cell in the JSON")


def run(args: argparse.Namespace) -> int:
    from flint import fmpq

    from symgeom import io
    from symgeom.analysis.trichotomy import curvature_regions, trichotomy
    from symgeom.bezier import BezierSurface
    from symgeom.bspline import BSplineSurface

    tolerance = positive_rational_option(args.tolerance, "--tolerance", fmpq(1, 2))
    if tolerance < fmpq(1, 4096):
        raise InputError(f"--tolerance: at least 1/4096 (the cells are squares of that side), got {args.tolerance}")
    levels = None
    if args.levels:
        levels = [positive_rational_option(s, "--levels") for s in list_option(args.levels, "--levels")]
        if not 1 <= len(levels) <= 32:
            raise InputError("--levels: from 1 to 32 comma-separated positive numbers")
    obj = io.load(args.input)
    if not isinstance(obj, (BezierSurface, BSplineSurface)):
        raise InputError(f"{args.input} holds a {type(obj).__name__}; 'analyze curvature' needs a surface")
    if obj.dimension != 3:
        raise InputError(f"'analyze curvature' needs a surface in 3-space, got dimension {obj.dimension}")
    T = trichotomy(
        obj, tolerance, bounds=not args.no_bounds, trimming_curves=not args.no_curves, orientation=args.orientation
    )
    data = T.to_json(with_cells=args.cells)
    if levels:
        CR = curvature_regions(obj, levels, tolerance, trimming_curves=not args.no_curves)
        data["bounded_curvature"] = CR.to_json()
    if args.json:
        print(json.dumps(data, indent=2))
        return 0
    print(f"domain {data['domain']}, {T.patches} patch(es), tolerance {T.tolerance}")
    print(f"regions: {data['counts']}")
    print(f"{'#':>3} {'label':8s} {'area':>10s} {'cells':>6s}  {'sample (u, v)':24s} {'xi_max':>14s}  boundaries")
    for r in T.regions:
        xi = r.bounds.get("xi_max") if r.bounds else None
        xs = "-" if xi is None else f"{float(eval_q(xi)):.6g}"
        smp = f"({float(r.sample[0]):.4f}, {float(r.sample[1]):.4f})"
        print(f"{r.index:3d} {r.label:8s} {float(r.area):10.5f} {len(r.cells):6d}  {smp:24s} {xs:>14s}  {r.boundaries}")
    print(f"trimming curves: {len(T.polylines)}, singular contour points: {len(T.singular_points)}")
    if levels:
        print(f"bounded curvature regions: {[r.label for r in CR.regions]}")
    return 0


def eval_q(s: str):
    """A rational that symgeom printed (``"p/q"`` or ``"p"``) as an ``fmpq``."""
    from flint import fmpq

    if "/" in s:
        a, b = s.split("/")
        return fmpq(int(a), int(b))
    return fmpq(int(s))


__all__ = ["COMMAND", "add_parser", "run"]
