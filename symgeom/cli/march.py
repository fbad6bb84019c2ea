"""``symgeom march``: numeric rolling-ball blending by spine marching (Jaiswal, Ghosal, Gurumoorthy 2001).

    symgeom march --spec SPEC.json [--radius R | --radius-law arc-length:C | range:C] [--tolerance TOL] [--json]
                  [--angle-tolerance RAD] [--precision DIGITS] [--components first|all] [--samples] [--no-surface]
                  [--progress | --quiet] [-o FILE]

SPEC names two surfaces as in ``symgeom blend --spec`` (plane, sphere, cone, cylinder) or in the geometry schema
(bezier-surface, bspline-surface, with "orientation"); see :mod:`symgeom.numeric.spec`. The output has the spine,
the trimlines and the blend patch (eq. (5)) as exact rational B-splines in the geometry schema, the residuals
and, for pairs of natural quadrics with a closed-form blend, the distance of the marched spine from the exact
one. A march that cannot succeed is a one-line error naming the reason (exit 2). The progress bar (marched points,
arc length) goes to stderr, only when stderr is a terminal and not --quiet, or with --progress
(:mod:`symgeom.cli.progress`).

>>> from symgeom.cli.main import main
>>> main(["march", "--spec", "no-such-spec.json"])  # one line on stderr: cannot read no-such-spec.json
2
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from symgeom.cli._common import check_output, read_json_option, write_output
from symgeom.cli.progress import Progress, add_options
from symgeom.errors import InputError

COMMAND = "march"


def add_parser(sub: Any) -> None:
    p = sub.add_parser("march", help="numeric rolling-ball blend by marching on the Voronoi surface (Jaiswal 2001)")
    p.add_argument("--spec", required=True, help="JSON spec naming two surfaces (and optionally the radius)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--radius", help="constant radius (exact, e.g. 1/2; 0 gives the intersection curve)")
    g.add_argument("--radius-law", help="variable radius: arc-length:C (r = C/theta) or range:C (r = C/tan(theta/2))")
    p.add_argument("--tolerance", help="fitting tolerance of spine and trimlines (default 1e-8, or the spec's)")
    p.add_argument(
        "--angle-tolerance", help="target angle (radians) between blend and base normals (default 100 x tolerance)"
    )
    p.add_argument("--precision", help="'float' (default) or a number of decimal digits (mpmath)")
    p.add_argument("--components", choices=["first", "all"], help="march the first component of the edge or all")
    p.add_argument("--json", action="store_true", help="print the JSON (default: a summary)")
    p.add_argument("--samples", action="store_true", help="include every marched point in the JSON")
    p.add_argument("--no-surface", action="store_true", help="skip the exact blend surface of eq. (5)")
    add_options(p)
    p.add_argument("-o", "--output", help="write the JSON to this file")


class _MarchProgress:
    """The march's progress callback ``(count, arc_length)`` on the shared bar: marched points over every branch (the
    count of each branch starts again from 1), and the arc length of the current one."""

    def __init__(self, bar: Progress):
        self.bar = bar
        self.done = 0  # points of the branches already finished
        self.last = 0

    def __call__(self, count: int, arc_length: float) -> None:
        if count < self.last:
            self.done += self.last
        self.last = count
        self.bar.note(f"arc length {arc_length:.4g}")
        self.bar.to(self.done + count)


def run(args: argparse.Namespace) -> int:
    from symgeom.numeric.context import real_value
    from symgeom.numeric.result import marched_blend
    from symgeom.numeric.spec import (
        faces_from_spec,
        law_from_spec,
        options_from_spec,
        precision_option,
    )

    spec = read_json_option(args.spec, "--spec")
    if args.output:
        check_output(args.output, [args.spec])
    if not isinstance(spec, dict):
        raise InputError("a march spec is a JSON object")
    f1, f2, objs = faces_from_spec(spec)
    law = law_from_spec(spec, args.radius, args.radius_law)
    opts = options_from_spec(spec)
    tol = real_value(args.tolerance, "--tolerance") if args.tolerance is not None else opts.pop("tolerance", 1e-8)
    opts.pop("tolerance", None)
    if not tol > 0:
        raise InputError(f"the tolerance must be positive, got {tol}")
    if law.constant and 0 < float(law.c) < 10 * tol:
        raise InputError(
            f"the radius {float(law.c):g} is below 10 x the tolerance {tol:g}: no blend of that size can be fitted "
            "to it (a smaller --tolerance, or radius 0 for the intersection curve)"
        )
    if args.precision is not None:
        opts["precision"] = precision_option(args.precision, "--precision")
    if args.components is not None:
        opts["components"] = args.components
    if args.angle_tolerance is not None:
        opts["angle_tolerance"] = real_value(args.angle_tolerance, "--angle-tolerance")
    with Progress(args, desc="marching", unit="points") as bar:
        result = marched_blend(
            f1,
            f2,
            law,
            tolerance=tol,
            exact_objects=objs,
            surface=not args.no_surface,
            progress=_MarchProgress(bar) if bar.enabled else None,
            **opts,
        )
    if args.json or args.output:
        text = json.dumps(result.to_json(samples=args.samples), indent=2)
        if args.output:
            write_output(args.output, text + "\n", [args.spec])
        if args.json:
            print(text)
    if not args.json:
        print(result.summary())
    return 0
