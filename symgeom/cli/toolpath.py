"""``symgeom toolpath``: a gouge-free 3-axis ball-end finishing toolpath with a certified scallop height, as
G-code (Elber 1992, sec. 5.2).

    symgeom toolpath --input S.json --tool-radius R --scallop H [--iso-distance D] [--direction u|v]
                     [--tolerance T] [--safe-z Z] [--feed F] [--plunge-feed F] [--spindle S]
                     [--rough-step DZ [--stock x0,y0,z0,x1,y1,z1] [--rough-tool-radius R2] [--stock-to-leave S]
                     [--stepover W]] [--check-samples N] [--json] -o FILE.nc|FILE.json [-o ...]

``-o`` may be given twice (one G-code file, one JSON file). The G-code has tool-tip coordinates (ball centre
minus R in z), G21/G90/G17/G94, M3, rapids at the safe height, plunges at the plunge feed, G1 X Y Z F with four
decimals, M5, M30. The JSON has per pass the surface parameters, contact points, ball centres, tool-tip points
and the certified bounds. stdout gets one short summary (``--json``: the report as JSON): passes, cutting
length, certified and measured maximum scallop, the gouge check's minimum certified clearance, the unreachable
regions. The shank is out of scope (only the ball is checked).

>>> import pathlib, tempfile
>>> from symgeom.cli.main import _ArgumentParser
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> p = _ArgumentParser(prog="symgeom"); add_parser(p.add_subparsers(dest="command"))
>>> args = p.parse_args(["toolpath", "--input", "in.json", "--tool-radius", "3", "--scallop", "0", "-o", "x.nc"])
>>> try:
...     run(args)
... except Exception as err:
...     print(type(err).__name__, err)
InputError --scallop: must be positive, got 0
"""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

from symgeom.cli._common import bounded_int, check_output, positive_rational_option, rational_option, write_output
from symgeom.errors import InputError

COMMAND = "toolpath"
HELP = "gouge-free ball-end toolpath with a certified scallop height, as G-code (Elber ch. 5)"
GCODE_SUFFIXES = (".nc", ".ngc", ".gcode", ".tap", ".cnc")
MAX_RADIUS = 1000
MAX_FEED = 100000
MAX_SPINDLE = 100000
MAX_COORDINATE = 100000


def add_parser(sub: Any) -> None:
    p = sub.add_parser("toolpath", help=HELP)
    p.add_argument("--input", "-i", required=True, help="geometry JSON: a Bezier or B-spline surface (mm)")
    p.add_argument("--tool-radius", required=True, help=f"ball radius R, exact, in (0, {MAX_RADIUS}] mm")
    p.add_argument("--scallop", required=True, help="certified maximum scallop height H, in (0, R)")
    p.add_argument("--iso-distance", help="also bound the iso-distance between adjacent passes (Alg. 5.1)")
    p.add_argument("--direction", choices=["u", "v"], default="u", help="cut along u (default) or v")
    p.add_argument("--tolerance", help="chord tolerance of the centre path, in (0, H) (default H/10)")
    p.add_argument("--safe-z", help="tool-tip height of rapid moves (default 5 above the highest surface point)")
    p.add_argument("--feed", default="600", help=f"cutting feed, mm/min, in (0, {MAX_FEED}] (default 600)")
    p.add_argument("--plunge-feed", default="200", help="plunge feed, mm/min (default 200)")
    p.add_argument("--spindle", default="10000", help=f"spindle speed, rpm, in (0, {MAX_SPINDLE}] (default 10000)")
    p.add_argument("--rough-step", help="rough cutting first: the z step between levels (sec. 5.2.3)")
    p.add_argument("--stock", help="rough stock box x0,y0,z0,x1,y1,z1 (default the bounding box plus a margin)")
    p.add_argument("--rough-tool-radius", help="flat end mill radius of the rough levels (default R)")
    p.add_argument("--stock-to-leave", help="rough: material left above the part (default H)")
    p.add_argument("--stepover", help="rough: distance between pocket loops (default 3/4 of the rough radius)")
    p.add_argument(
        "--check-samples",
        type=bounded_int(0, 400),
        default=80,
        help="measure the scallop and clearance on about N x N surface samples (0: skip; default 80)",
    )
    p.add_argument("--max-isocurves", type=bounded_int(2, 20000), default=1024, help="most passes (default 1024)")
    p.add_argument("--json", action="store_true", help="print the report as JSON instead of the summary")
    p.add_argument(
        "-o", "--output", action="append", required=True, help="FILE.nc (G-code) or FILE.json; may be given twice"
    )


def _outputs(outputs: list[str], inputs: list[Any]) -> tuple[str | None, str | None]:
    if len(outputs) > 2:
        raise InputError("-o: at most two outputs (one G-code file, one JSON file)")
    gcode = js = None
    for o in outputs:
        check_output(o, inputs)
        low = o.lower()
        if low.endswith(".json"):
            if js is not None:
                raise InputError("-o: two JSON outputs")
            js = o
        elif low.endswith(GCODE_SUFFIXES):
            if gcode is not None:
                raise InputError("-o: two G-code outputs")
            gcode = o
        else:
            raise InputError(f"-o {o!r:.60}: the name must end in .json or one of {', '.join(GCODE_SUFFIXES)}")
    return gcode, js


def _bounded(text: Any, option: str, upper: Any) -> Any:
    return positive_rational_option(text, option, upper)


def _surface(path: str):
    from symgeom import io
    from symgeom.analysis.offset_surface import as_bspline_surface
    from symgeom.bezier import BezierSurface
    from symgeom.bspline import BSplineSurface

    obj = io.load(path)
    if not isinstance(obj, (BezierSurface, BSplineSurface)):
        raise InputError(f"--input {path}: a toolpath needs one Bezier or B-spline surface, got {type(obj).__name__}")
    S = as_bspline_surface(obj)
    from flint import fmpq

    if not all(isinstance(x, fmpq) for row in S.points for pt in row for x in pt):
        raise InputError(f"--input {path}: a toolpath needs rational control points (no square roots)")
    limit = fmpq(MAX_COORDINATE)
    for row in S.points:
        for pt in row:
            w = pt[0] if S.rational else fmpq(1)
            if any(abs(x) > limit * abs(w) for x in (pt[1:] if S.rational else pt)):
                raise InputError(f"--input {path}: coordinates beyond {MAX_COORDINATE} mm")
    return S


def run(args: argparse.Namespace) -> int:
    from symgeom.exact.field import decimal
    from symgeom.machining.gcode import write
    from symgeom.machining.toolpath import left_alone, plan_toolpath

    R = _bounded(args.tool_radius, "--tool-radius", MAX_RADIUS)
    H = positive_rational_option(args.scallop, "--scallop")
    if H >= R:
        raise InputError(f"--scallop: must be below the tool radius {R}, got {args.scallop}")
    D = None if args.iso_distance is None else _bounded(args.iso_distance, "--iso-distance", MAX_COORDINATE)
    tol = None
    if args.tolerance is not None:
        tol = positive_rational_option(args.tolerance, "--tolerance")
        if tol >= H:
            raise InputError(f"--tolerance: must be below the scallop height {H}, got {args.tolerance}")
    feed = _bounded(args.feed, "--feed", MAX_FEED)
    plunge = _bounded(args.plunge_feed, "--plunge-feed", MAX_FEED)
    spindle = _bounded(args.spindle, "--spindle", MAX_SPINDLE)
    safe = None if args.safe_z is None else rational_option(args.safe_z, "--safe-z")
    if safe is not None and abs(safe) > MAX_COORDINATE:
        raise InputError(f"--safe-z: at most {MAX_COORDINATE} in absolute value, got {args.safe_z}")
    rough_opts = {
        "--stock": args.stock,
        "--rough-tool-radius": args.rough_tool_radius,
        "--stock-to-leave": args.stock_to_leave,
        "--stepover": args.stepover,
    }
    if args.rough_step is None:
        given = [k for k, v in rough_opts.items() if v is not None]
        if given:
            raise InputError(f"{given[0]}: needs --rough-step (rough cutting)")
    gcode_out, json_out = _outputs(args.output, [args.input])
    S = _surface(args.input)
    rough = None
    if args.rough_step is not None:
        from symgeom.machining.rough import rough_plan

        rough = rough_plan(
            S,
            step_down=args.rough_step,
            tool_radius=args.rough_tool_radius if args.rough_tool_radius is not None else str(R),
            stock_to_leave=args.stock_to_leave if args.stock_to_leave is not None else str(H),
            stepover=args.stepover,
            stock=args.stock,
        )
        top = rough.stock[5]
        if safe is None:
            from flint import fmpq

            from symgeom.machining.toolpath import z_bounds

            z0 = max(top, z_bounds(S)[1])
            safe = fmpq(int((z0 + 5) * 10000) + 1, 10000)
        elif float(safe) <= top:
            raise InputError(f"--safe-z: must be above the top of the rough stock, z = {top:g}")
    tp = plan_toolpath(
        S,
        tool_radius=R,
        scallop=H,
        iso_distance=D,
        direction=args.direction,
        tolerance=tol,
        safe_z=safe,
        feed=feed,
        plunge_feed=plunge,
        spindle=spindle,
        max_isocurves=args.max_isocurves,
    )
    report = tp.report
    if rough is not None:
        from symgeom.machining.gcode import RoughBlock

        tp.program.rough = RoughBlock(rough.levels, rough.tool_radius, f", {len(rough.levels)} levels")
        report["rough"] = {
            "levels": len(rough.levels),
            "loops": rough.loop_count,
            "tool": rough.tool,
            "tool_radius": rough.tool_radius,
            "stock_to_leave": rough.stock_to_leave,
            "stock": list(rough.stock),
            "min_clearance": rough.min_clearance,
        }
    text = write(tp.program)
    if args.check_samples:
        from symgeom.machining.check import scallop_check

        per_patch = max(4, math.ceil(args.check_samples / math.sqrt(len(S.bezier_patches()))))
        res = scallop_check(S, _finishing_part(text), R, samples=per_patch, cap=min(R, 10 * H))
        mask = (res.normals_z > 0) & ~left_alone(tp, res.uv)
        h = res.scallop[mask]
        report["measured"] = {
            "samples": len(res.scallop),
            "max_scallop": float(h.max()) if len(h) else None,
            "max_scallop_everywhere": float(res.scallop.max()) if len(res.scallop) else None,
            "min_clearance": res.min_clearance,
            "note": "sampled, not certified; max_scallop leaves out the unreachable regions and the strips next to "
            "lifted stretches (material is left there); scallops above 10 H count as 10 H",
        }
    if gcode_out:
        write_output(gcode_out, text, [args.input])
    if json_out:
        doc = {
            "type": "toolpath",
            "input": args.input,
            "report": report,
            "passes": _passes_json(tp, decimal),
            "pairs": [
                {
                    "lower": q.lower,
                    "upper": q.upper,
                    "start": str(q.start),
                    "end": str(q.end),
                    "scallop_bound": None if q.scallop is None else str(q.scallop),
                    "scallop_bound_decimal": None if q.scallop is None else decimal(q.scallop),
                    "iso_distance_sq_bound": str(q.iso_distance_sq),
                }
                for q in tp.coverage.pairs
            ],
        }
        write_output(json_out, json.dumps(doc, indent=1) + "\n", [args.input])
    if args.json:
        print(json.dumps(report, indent=1))
    else:
        print(_summary(report))
    return 0


def _finishing_part(text: str) -> str:
    """The G-code after the rough block (the finishing passes only)."""
    marker = "M0 (change to the finishing ball-end mill"
    return text.split(marker, 1)[1] if marker in text else text


def _passes_json(tp: Any, decimal: Any) -> list[dict]:
    out = []
    for p in tp.passes:
        out.append(
            {
                "index": p.index,
                "level": str(p.level),
                "start": str(p.start),
                "end": str(p.end),
                "direction": tp.direction,
                "reversed": p.reversed,
                "parameters": [[str(a) for a in _uv(tp.direction, t, p.level)] for t in p.path.params],
                "contacts": [[str(x) for x in q] for q in p.path.contacts],
                "centres": [None if c is None else [str(x) for x in c] for c in p.path.centres],
                "tips": [None if t is None else [_dec(x) for x in t] for t in p.tips],
                "chord_deviation_bounds": [float(b) for b in p.path.chord_bounds],
                "certified_clearance": [None if c != c else float(c) for c in p.clearance],
                "cut": [list(r) for r in p.cut],
                "lifted": p.lifted,
            }
        )
    return out


def _uv(direction: str, t: Any, level: Any) -> tuple[Any, Any]:
    return (t, level) if direction == "u" else (level, t)


def _dec(x: Any) -> str:
    from symgeom.machining.gcode import fmt

    return fmt(x)


def _summary(r: dict) -> str:
    g = r["gouge"]
    m = r.get("measured") or {}
    cert = r["certified_max_scallop"]
    lines = [
        f"passes {r['passes']} ({r['runs']} cut runs, {r['points']} points), "
        f"cutting length {r['cutting_length']:.4f} mm",
        "certified max scallop "
        + (f"{cert:.6f}" if cert is not None else "none (some pairs uncertified)")
        + f" (H = {float(_q(r['scallop'])):g})"
        + (f", measured {m['max_scallop']:.6f} on {m['samples']} samples" if m.get("max_scallop") is not None else ""),
        f"gouge check (5.2): {g['checked_moves']} moves, {g['rejected_moves']} rejected, min certified clearance "
        + (f"{g['min_certified_clearance']:.6f}" if g["min_certified_clearance"] is not None else "-")
        + f" >= {g['required_clearance']:.6f}"
        + (f" (measured {m['min_clearance']:.6f})" if m.get("min_clearance") is not None else ""),
    ]
    regs = r["unreachable_regions"]
    if regs or r["lifted"]:
        kinds = sorted({x["kind"] for x in regs})
        lines.append(
            f"unreachable: {len(regs)} region(s) ({', '.join(kinds) or 'none sampled'}), "
            f"{len(r['lifted'])} lifted stretch(es); material is left there"
        )
    else:
        lines.append("unreachable regions: none")
    share = r.get("certified_reachable_share")
    if share is not None:
        lines[-1] += f" (certified reachable by xi <= 1/R^2 and n_z > 0: {100 * share:.1f}% of the domain)"
    if "rough" in r:
        rr = r["rough"]
        lines.append(f"rough: {rr['levels']} levels, {rr['loops']} loops, min clearance {rr['min_clearance']:.4f}")
    return "\n".join(lines)


def _q(s: str) -> Any:
    from flint import fmpq

    if "/" in s:
        a, b = s.split("/")
        return fmpq(int(a), int(b))
    return fmpq(int(s))


__all__ = ["COMMAND", "add_parser", "run"]
