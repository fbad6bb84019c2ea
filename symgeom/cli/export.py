"""``symgeom export``: geometry JSON (curves, surfaces, surface sets, blends) to CAD files through OCCT (issue 14).

    symgeom export --input G.json -o FILE [--format step|iges|brep|stl|obj|gltf|glb] [--units mm|m|in]
                   [--schema ap214|ap242] [--deflection D] [--no-prepare] [--json]

The format comes from the extension of ``-o`` (``.step/.stp``, ``.iges/.igs``, ``.brep``, ``.stl``, ``.obj``,
``.gltf``, ``.glb``) unless ``--format`` says otherwise. Needs the optional extra ``pip install "symgeom[cad]"``;
without it the command fails with one line saying so. The report (stdout, JSON with ``--json``) gives the
format, units, faces, the sewing tolerance, the free boundary wires and whether they are closed, the largest
weight ratio, the largest rounding error and the mesh's triangle count.

>>> import pathlib, tempfile
>>> from symgeom.cli.main import main
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "s.json").write_text('{"type": "bezier-surface", "degree": [1, 1], "points": '
...     '[[["0","0","0"], ["0","1","0"]], [["1","0","0"], ["1","1","1"]]]}')
>>> main(["export", "--input", str(d / "s.json"), "-o", str(d / "s.brep")])  # doctest: +ELLIPSIS
brep: 1 face(s), sewn at 1e-09; free boundary: 1 wire(s), closed; ...
0
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from symgeom.cli._common import check_output, positive_rational_option
from symgeom.errors import InputError

COMMAND = "export"


def add_parser(sub: Any) -> None:
    p = sub.add_parser("export", help="write geometry JSON as STEP, IGES, BREP, STL, OBJ or glTF (needs [cad])")
    p.add_argument("--input", "-i", required=True, help="geometry JSON: curve, surface, surface-set or blend")
    p.add_argument("-o", "--output", required=True, help="the CAD file to write (format from its extension)")
    p.add_argument("--format", help="step, iges, brep, stl, obj, gltf or glb (default: from the extension of -o)")
    p.add_argument("--units", default="mm", help="unit of the symgeom coordinates: mm (default), m or in")
    p.add_argument("--schema", help="STEP schema: ap214 (default) or ap242")
    p.add_argument(
        "--deflection",
        help="meshes: absolute chordal deviation in model units (default 1e-3 of the bounding-box diagonal)",
    )
    p.add_argument(
        "--no-prepare",
        action="store_true",
        help="export the patches as they are (no exact splits or reparametrization; weights must be > 0)",
    )
    p.add_argument("--json", action="store_true", help="print the report as JSON")


def _summary(rep: dict) -> str:
    parts = [f"{rep['format']}"]
    if rep.get("kind") == "curve":
        parts.append(": 1 edge")
    else:
        wires = rep["free_wires"]
        closed = "closed" if rep["free_wires_closed"] else "NOT all closed"
        parts.append(
            f": {rep['faces']} face(s), sewn at {rep['sewing_tolerance']:g}; free boundary: {len(wires)} wire(s), "
            f"{closed}"
        )
    parts.append(f"; units {rep['units']}; max weight ratio {rep['max_weight_ratio']:.6g}")
    parts.append(f"; max rounding error {rep['max_rounding_error']:.3g}")
    if "mesh" in rep:
        parts.append(f"; {rep['mesh']['triangles']} triangles (deflection {rep['mesh']['deflection']:.3g})")
    return "".join(parts) + f" -> {rep['output']}"


def run(args: argparse.Namespace) -> int:
    from symgeom.cad.require import require_ocp

    require_ocp("export")
    from symgeom import io
    from symgeom.cad.exporting import export_geometry
    from symgeom.cad.files import SCHEMAS, format_of, unit_of

    out = check_output(args.output, [args.input])
    fmt = format_of(out, args.format)
    units = unit_of(args.units)
    if args.schema is not None and fmt != "step":
        raise InputError(f"--schema {args.schema}: only STEP files have a schema (the format is {fmt})")
    schema = args.schema or "ap214"
    if schema not in SCHEMAS:
        raise InputError(f"--schema: {schema!r:.40} is not one of {', '.join(SCHEMAS)}")
    deflection = None
    if args.deflection is not None:
        if fmt not in ("stl", "obj", "gltf", "glb"):
            raise InputError(f"--deflection: only meshes (stl, obj, gltf, glb) are tessellated, not {fmt}")
        q = positive_rational_option(args.deflection, "--deflection")
        deflection = int(q.p) / int(q.q)
        if not deflection > 0:
            raise InputError(f"--deflection: {args.deflection} is too small")
    obj = io.load(args.input)
    rep = export_geometry(obj, out, fmt, units, schema, deflection, prepare=not args.no_prepare)
    if args.json:
        print(json.dumps(rep, indent=2))
    else:
        print(_summary(rep))
    return 0


__all__ = ["add_parser", "run"]
