"""``symgeom fillet``: round edges of a STEP, IGES or BREP solid with exact rolling-ball blends (issue 15).

    symgeom fillet --input part.step --list-edges [--units mm|m|in] [--json]
    symgeom fillet --input part.step --edges 3,7 --radius 1/3 -o rounded.step|.iges|.brep
                   [--units mm|m|in] [--fallback occt] [--json]

``--list-edges`` prints the edge table of :mod:`symgeom.fillet.edges`: one row per edge, numbered as OCCT's
``TopExp::MapShapes`` numbers them (FreeCAD's ``Edge1``, ``Edge2``, ...), with the types of its faces, convex or
concave, its length, the point at its middle parameter, whether it is closed, and whether symgeom rounds it
exactly (or why not). ``--edges`` rounds the edges given by those numbers with a ball of ``--radius`` (an exact
rational, in the model's units after OCCT's reader: millimetres unless ``--units`` says otherwise) by
:func:`symgeom.fillet.rounding.round_edges`, writes the solid to ``-o`` (format from its extension; never over
the input) and prints the report (``--json``: as JSON). A number out of range, a seam, a degenerate or a tangent
edge is refused before any work, naming ``--edges``; an edge symgeom cannot round exactly is refused by the
rounding, or rounded by OCCT's numeric fillet with ``--fallback occt``. STEP or IGES in and out go through an XDE
document (:mod:`symgeom.fillet.document`): names, colours, layers and the assembly tree are kept, and an edge of a
part used several times rounds every instance (the edge belongs to the part); BREP, or an XDE step that fails,
takes the plain path and the report says so (``"document": "plain: <why>"``). Needs the optional extra
``pip install "symgeom[cad]"``.

>>> import pathlib, tempfile
>>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
>>> from symgeom.cad.files import write_shape
>>> from symgeom.cli.main import main
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> write_shape(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape(), d / "box.step", "step")
'step'
>>> main(["fillet", "--input", str(d / "box.step"), "--list-edges"])  # doctest: +ELLIPSIS
box.step: 12 edges (numbered as OCCT's TopExp::MapShapes, FreeCAD's Edge1, Edge2, ...; units mm)
edge  faces            convexity    length  point (x, y, z)              closed  exact
   1  plane/plane      convex            3  (0, 0, 1.5)                  no      no: open edge (its ends meet ...
...
0
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

from symgeom.cli._common import check_output, list_option, positive_rational_option
from symgeom.errors import InputError

COMMAND = "fillet"

MAX_EDGES = 256
"""The most edges one ``--edges`` list takes."""

MAX_RADIUS = 10**6
"""The largest ``--radius`` (model units)."""

NOT_ROUNDED = ("seam", "degenerate", "tangent", "free", "non-manifold")
"""Convexities of edges that have nothing to round (refused before any work)."""


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "fillet", help="round edges of a STEP, IGES or BREP solid with exact rolling-ball blends (needs [cad])"
    )
    p.add_argument("--input", "-i", required=True, help="the solid (.step/.stp, .iges/.igs, .brep)")
    p.add_argument("--list-edges", action="store_true", help="print the numbered edges and whether each is exact")
    p.add_argument("--edges", help="comma list of edge numbers to round (as --list-edges numbers them), e.g. 3,7")
    p.add_argument("--radius", help="the ball's radius, an exact positive rational in model units (e.g. 1/3)")
    p.add_argument("-o", "--output", help="the rounded solid to write (.step/.stp, .iges/.igs, .brep)")
    p.add_argument("--units", default="mm", help="model units of STEP/IGES coordinates: mm (default), m or in")
    p.add_argument("--fallback", help="occt: round the edges symgeom cannot round exactly with OCCT's fillet")
    p.add_argument("--json", action="store_true", help="print the table or the report as JSON")


def edge_numbers(text: Any, count: int | None = None) -> list[int]:
    """The edge numbers of ``--edges``: a comma list of distinct whole numbers from 1 to ``count`` (without
    ``count``: only the syntax is checked, before the file is read).

    >>> edge_numbers("3, 7", 12)
    [3, 7]
    >>> edge_numbers("13", 12)
    Traceback (most recent call last):
    ...
    symgeom.errors.InputError: --edges: edge 13 does not exist; the shape has 12 edges (numbered 1 to 12)
    """
    items = list_option(text, "--edges", MAX_EDGES)
    numbers: list[int] = []
    for item in items:
        if not (item.isascii() and item.isdigit()) or len(item) > 12:
            raise InputError(f"--edges: {item!r:.40} is not an edge number (a whole number from 1)")
        n = int(item)
        if n < 1:
            raise InputError(f"--edges: edge {n} does not exist; edges are numbered from 1 (see --list-edges)")
        if count is not None and n > count:
            raise InputError(f"--edges: edge {n} does not exist; the shape has {count} edges (numbered 1 to {count})")
        if n in numbers:
            raise InputError(f"--edges: edge {n} is given twice")
        numbers.append(n)
    return numbers


def _number(x: float) -> str:
    if not math.isfinite(x):
        return "-"
    s = f"{x if abs(x) > 1e-12 else 0.0:.6g}"  # rounding noise of OCCT's trigonometry (6e-17) shown as 0
    return "0" if s == "-0" else s


def _point(p: tuple) -> str:
    return "(" + ", ".join(_number(x) for x in p) + ")"


def table_text(table: list, name: str, units: str | None) -> str:
    """The edge table as text: a header line, then one row per edge."""
    unit = f"; units {units}" if units else ""
    lines = [
        f"{name}: {len(table)} edges (numbered as OCCT's TopExp::MapShapes, FreeCAD's Edge1, Edge2, ...{unit})",
        f"{'edge':>4}  {'faces':<16} {'convexity':<10} {'length':>8}  {'point (x, y, z)':<28} {'closed':<7} exact",
    ]
    for e in table:
        exact = "yes" if e.exact else f"no: {e.reason}"
        lines.append(
            f"{e.number:>4}  {'/'.join(e.face_types) or '-':<16} {e.convexity:<10} {_number(e.length):>8}  "
            f"{_point(e.point):<28} {'yes' if e.closed else 'no':<7} {exact}"
        )
    return "\n".join(lines)


def _check_rounding_options(args: argparse.Namespace) -> None:
    if args.list_edges and args.edges is not None:
        raise InputError("--list-edges and --edges exclude each other: list the edges first, then round some")
    if args.list_edges:
        for option, value in (("--radius", args.radius), ("-o", args.output), ("--fallback", args.fallback)):
            if value is not None:
                raise InputError(f"{option}: only with --edges (--list-edges prints the edge table)")
        return
    if args.edges is None:
        raise InputError("give --list-edges (print the edge table) or --edges N,M with --radius and -o")
    if args.radius is None:
        raise InputError("--radius: --edges needs the radius of the ball, e.g. --radius 1/3")
    if args.output is None:
        raise InputError("-o: --edges needs the file to write the rounded solid to")
    if args.fallback is not None and args.fallback != "occt":
        raise InputError(f"--fallback: {args.fallback!r:.40} is not a fallback; the one fallback is occt")


def _radius(text: str) -> Any:
    q = positive_rational_option(text, "--radius", MAX_RADIUS)
    if not int(q.p) / int(q.q) > 0:
        raise InputError(f"--radius: {text:.40} is too small for OCCT's doubles")
    return q


def _output(output: str, source: str) -> Path:
    """``-o`` checked by :func:`check_output`, with the file system's refusal (a name too long) as a user error."""
    try:
        return check_output(output, [source])
    except OSError as err:
        raise InputError(f"-o {output!r:.60}: {err.strerror or err}") from None


def _check_edges(table: list, numbers: list[int]) -> None:
    for n in numbers:
        e = table[n - 1]
        if e.convexity in NOT_ROUNDED:
            raise InputError(f"--edges: edge {n} cannot be rounded: {e.reason}")


def _g(x: Any, spec: str = ".3g") -> str:
    return format(x, spec) if isinstance(x, (int, float)) else "-"


def _report_text(report: dict, output: str) -> str:
    """The rounding report (:func:`symgeom.fillet.rounding.round_edges`) as text: one line per edge (construction,
    bidegree, patches, the rolling-ball error measured on the output, OCCT's fillet of the same edge), then the
    solid's volume and validity."""
    lines = []
    for e in report.get("edges", []):
        parts = [f"edge {e.get('edge', '?')}: {e.get('construction', '?')}"]
        if e.get("bidegree") is not None:
            parts.append(f"bidegree ({', '.join(map(str, e['bidegree']))})")
        if e.get("patches") is not None:
            parts.append(f"{e['patches']} patch(es)")
        parts.append(f"rolling-ball error {_g(e.get('rolling_ball_error'))}")
        back = e.get("output_file")
        if isinstance(back, dict) and back.get("rolling_ball_error") is not None:
            parts.append(f"in the written file {_g(back['rolling_ball_error'])}")
        occt = e.get("occt")
        if isinstance(occt, dict):
            if occt.get("failed"):
                parts.append(f"OCCT's fillet failed: {occt['failed']}")
            else:
                parts.append(f"OCCT's fillet {_g(occt.get('rolling_ball_error'))} in {_g(occt.get('seconds'))} s")
        vol = e.get("volume")
        if isinstance(vol, dict) and vol.get("occt_after") is not None:
            parts.append(f"volume {_g(vol.get('after'), '.9g')} (OCCT {_g(vol.get('occt_after'), '.9g')})")
        lines.append(", ".join(parts))
    vol = report.get("volume")
    if isinstance(vol, dict):
        lines.append(f"volume {_g(vol.get('before'), '.9g')} -> {_g(vol.get('after'), '.9g')}")
    doc = report.get("document")
    if isinstance(doc, dict):
        for part in doc.get("parts", []):
            n = part.get("instances")
            shared = f"its {n} instances all rounded (an edge belongs to the part)" if n != 1 else "rounded"
            lines.append(
                f"part {part.get('part')!r}: {shared} (XDE: names, colours, layers and assembly kept; "
                f"{part.get('faces_kept')} of {part.get('face_labels')} coloured or named faces carried over)"
            )
        for dup in doc.get("duplicates", []):
            lines.append(f"edge {dup.get('edge')}: the same edge of the part as edge {dup.get('same_part_edge_as')}")
    elif isinstance(doc, str):
        lines.append(f"document: {doc}")
    if "valid" in report:
        lines.append(f"valid solid: {'yes' if report['valid'] else 'NO'} ({report.get('solids', '?')} solid(s))")
    back = report.get("output_file")
    if isinstance(back, dict):
        ok = "yes" if back.get("valid") else "NO"
        lines.append(f"read back: valid {ok}, {back.get('solids')} solid(s), volume {_g(back.get('volume'), '.9g')}")
    lines.append(f"-> {output}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from symgeom.cad.require import require_ocp

    require_ocp("fillet")
    from symgeom.cad.files import SHAPE_FORMATS, format_of, read_shape, unit_of, write_shape
    from symgeom.fillet.edges import edge_table

    _check_rounding_options(args)
    fmt_in = format_of(args.input, None, "--input", SHAPE_FORMATS)
    units = unit_of(args.units)
    out = fmt_out = radius = None
    if args.edges is not None:
        out = _output(args.output, args.input)
        fmt_out = format_of(out, None, "-o", SHAPE_FORMATS)
        radius = _radius(args.radius)
        edge_numbers(args.edges)  # the syntax, before the file is read
    try:
        shape = read_shape(args.input, fmt_in, units)
    except OSError as err:  # the file system refuses the name (too long) or the file (a permission)
        raise InputError(f"--input {args.input!r:.60}: {err.strerror or err}") from None
    table = edge_table(shape)
    shown_units = units if fmt_in != "brep" else None
    if args.list_edges:
        if args.json:
            doc = {"input": str(args.input), "format": fmt_in, "units": shown_units}
            doc["edges"] = [e.as_dict() for e in table]
            print(json.dumps(doc, indent=2))
        else:
            print(table_text(table, Path(args.input).name, shown_units))
        return 0
    numbers = edge_numbers(args.edges, len(table))
    _check_edges(table, numbers)
    document, rounded, report, mode = _round_in_document(args, shape, fmt_in, fmt_out, numbers, radius, units)
    if document is None:
        from symgeom.fillet.rounding import round_edges

        result = round_edges(shape, numbers, radius, fallback=args.fallback)
        rounded, report = result.shape, dict(result.report)
        report["document"] = mode
    out = _output(args.output, args.input)  # again: nothing may have replaced it by the input meanwhile
    if document is not None:
        from symgeom.fillet.document import DocumentError, write_document

        try:
            write_document(document, out, fmt_out, units)
        except (DocumentError, _occt_failure()) as err:
            write_shape(rounded, out, fmt_out, units)
            report["document"] = f"plain: the XDE writer failed ({err}); names, colours and assembly not kept"
    else:
        write_shape(rounded, out, fmt_out, units)
    report["output_file"] = _read_back(out, fmt_out, units, report)
    report.update({"input": str(args.input), "output": str(out), "format": fmt_out, "units": shown_units})
    report.setdefault("radius", str(radius))
    if args.json:
        print(json.dumps(report, indent=2, default=str))
    else:
        print(_report_text(report, str(out)))
    return 0


def _occt_failure() -> type:
    """OCCT's exception class (``Standard_Failure``), raised through OCP by a failed XDE step."""
    from OCP.Standard import Standard_Failure

    return Standard_Failure


def _round_in_document(
    args: argparse.Namespace, shape: Any, fmt_in: str, fmt_out: str, numbers: list[int], radius: Any, units: str
) -> tuple[Any, Any, dict, Any]:
    """Round through an XDE document (:mod:`symgeom.fillet.document`: names, colours, layers and assembly kept)
    when both files are STEP or IGES: (document, rounded whole shape, report, "xde"); else, or when an XDE step
    fails, (None, None, {}, "plain: <why>") and the caller rounds the plain shape."""
    from symgeom.fillet.document import DOCUMENT_FORMATS, DocumentError, read_document, round_in_document

    for fmt, side in ((fmt_in, "input"), (fmt_out, "output")):
        if fmt not in DOCUMENT_FORMATS:
            return None, None, {}, f"plain: {fmt.upper()} {side} has no names, colours or assembly structure"
    try:
        document = read_document(args.input, fmt_in, units)
        rounded, report = round_in_document(document, shape, numbers, radius, fallback=args.fallback)
    except (DocumentError, _occt_failure()) as err:
        return None, None, {}, f"plain: {err or type(err).__name__}"
    return document, rounded, report, "xde"


def _read_back(out: Path, fmt: str, units: str, report: dict) -> dict:
    """The written file read back with OCCT: validity, solids, volume, and each rounded edge's new faces found
    again and measured (the rolling-ball error on the output file, :func:`symgeom.fillet.rounding.remeasure`)."""
    from symgeom.cad.files import read_shape
    from symgeom.fillet.solid import count_solids, is_valid, volume

    back = read_shape(out, fmt, units)
    doc = report.get("document")
    if isinstance(doc, dict):  # rounded in an XDE document: the rows are in the parts' coordinates
        from symgeom.fillet.document import DocumentError, remeasure_parts

        try:
            doc["parts_read_back"] = remeasure_parts(out, fmt, units, report)
        except (DocumentError, _occt_failure()) as err:
            doc["parts_read_back"] = f"not read back with XDE: {err}"
        return {"valid": bool(is_valid(back)), "solids": count_solids(back), "volume": volume(back)}
    for row in report.get("edges", []):
        if row.get("new_face_centroids"):
            from symgeom.fillet.rounding import remeasure

            row["output_file"] = remeasure(back, row)
    return {"valid": bool(is_valid(back)), "solids": count_solids(back), "volume": volume(back)}


__all__ = ["add_parser", "edge_numbers", "run", "table_text"]
