"""``symgeom import``: STEP, IGES or BREP files read by OCCT into exact symgeom JSON (issue 14, item 6).

    symgeom import --input X.step|X.iges|X.brep -o G.json [--rational-tolerance 1e-12 | --exact-doubles]
                   [--units mm|m|in] [--json]

Each double becomes the simplest rational within ``--rational-tolerance`` (default 1e-12; the largest perturbation
made is reported) or, with ``--exact-doubles``, the double's exact binary value. Unit normals and axes are kept as
read. Bezier and B-spline faces are written in the geometry schema (a file of only such faces is a
``surface-set``); planes, spheres, cylinders, cones in the Laguerre form of blend specs; tori in their own form.
STEP and IGES coordinates are converted to ``--units`` (default mm); BREP files have no unit. Needs the optional
extra ``pip install "symgeom[cad]"``.

>>> import pathlib, tempfile
>>> from symgeom.cli.main import main
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "s.json").write_text('{"type": "bezier-surface", "degree": [1, 1], "points": '
...     '[[["0","0","0"], ["0","1","0"]], [["1","0","0"], ["1","1","1/3"]]]}')
>>> main(["export", "--input", str(d / "s.json"), "-o", str(d / "s.brep")])  # doctest: +ELLIPSIS
brep: ...
0
>>> main(["import", "--input", str(d / "s.brep"), "-o", str(d / "back.json")])  # doctest: +ELLIPSIS
surface-set: 1 face(s) (bezier 1); ... largest perturbation 1.85e-17 -> ...
0
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from symgeom.cli._common import check_output, rational_option, write_output
from symgeom.errors import InputError

COMMAND = "import"


def add_parser(sub: Any) -> None:
    p = sub.add_parser("import", help="read a STEP, IGES or BREP file into exact symgeom JSON (needs [cad])")
    p.add_argument("--input", "-i", required=True, help="the CAD file (.step/.stp, .iges/.igs, .brep)")
    p.add_argument("-o", "--output", help="the JSON file to write (default: stdout)")
    p.add_argument("--format", help="step, iges or brep (default: from the extension of --input)")
    p.add_argument("--rational-tolerance", default="1e-12", help="each double -> simplest rational within this")
    p.add_argument("--exact-doubles", action="store_true", help="read each double as its exact binary value")
    p.add_argument("--units", default="mm", help="unit of the output coordinates for STEP/IGES: mm, m or in")
    p.add_argument("--json", action="store_true", help="print the report as JSON (with -o)")


def _summary(doc: dict, output: str) -> str:
    rep = doc["report"]
    types = ", ".join(f"{k} {v}" for k, v in sorted(rep["face_types"].items()))
    kind = doc.get("type")
    mode = "exact doubles" if rep["exact_doubles"] else f"tolerance {rep['rational_tolerance']:g}"
    return (
        f"{kind}: {rep['faces']} face(s) ({types or 'none'}); {rep['edges_without_face']} free-standing edge(s); "
        f"{mode}, largest perturbation {rep['max_perturbation']:.3g} -> {output}"
    )


def run(args: argparse.Namespace) -> int:
    from symgeom.cad.require import require_ocp

    require_ocp("import")
    from symgeom.cad.files import SHAPE_FORMATS, format_of, read_shape, unit_of
    from symgeom.cad.reading import import_shape

    if args.output is not None:
        check_output(args.output, [args.input])
    fmt = format_of(args.input, args.format, "--input", SHAPE_FORMATS)
    units = unit_of(args.units)
    tol = rational_option(args.rational_tolerance, "--rational-tolerance")
    if tol < 0 or tol > 1:
        raise InputError(f"--rational-tolerance: must be from 0 to 1, got {args.rational_tolerance}")
    if args.exact_doubles and args.rational_tolerance != "1e-12":
        raise InputError("give either --exact-doubles or --rational-tolerance, not both")
    shape = read_shape(args.input, fmt, units)
    doc = import_shape(shape, int(tol.p) / int(tol.q), args.exact_doubles)
    doc["report"]["input"] = str(args.input)
    doc["report"]["format"] = fmt
    doc["report"]["units"] = units if fmt != "brep" else None
    text = json.dumps(doc, indent=2)
    if args.output is None:
        print(text)
        return 0
    write_output(args.output, text + "\n", [args.input])
    if args.json:
        print(json.dumps(doc["report"], indent=2))
    else:
        print(_summary(doc, args.output))
    return 0


__all__ = ["add_parser", "run"]
