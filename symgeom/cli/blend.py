"""``symgeom blend``: closed-form rolling-ball blends, as geometry JSON or text.

    symgeom blend plane-cone --spine elliptic --a 5 --b 3 --R 1 --v0 7/20 [--t0 -1 --t1 1] [--format json|text]
    symgeom blend --spec SPEC.json [--whole] [--format json|text] [-o FILE]

``--whole`` gives the complete rolling-ball surface as a ``surface-set``: the ring of patches around a closed spine
(sharing their boundary curves exactly), or the pieces inside the spec's ``bounds`` box for an unbounded spine
(:mod:`symgeom.blends.whole`).

Every patch is verified exactly before it is printed (``"verification"`` in the JSON); a patch that fails
verification is an error, never output.

>>> from symgeom.cli.main import main
>>> main(["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "1", "--v0", "7/20",
...       "--format", "text"])  # doctest: +ELLIPSIS
plane/cone, elliptic spine: bidegree (4, 2) (minimal (4, 2)), radius 1
...
0
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from symgeom.cli._common import exact_option, rational_option, read_json_option, write_output
from symgeom.errors import InputError, VerificationError

COMMAND = "blend"


def add_parser(sub: Any) -> None:
    p = sub.add_parser("blend", help="closed-form rolling-ball blends (JSON in the geometry schema)")
    p.add_argument("kind", nargs="?", choices=["plane-cone"], help="canonical configuration (Dahl 2014, sec. 2.3)")
    p.add_argument("--spec", help="JSON spec naming two surfaces and a radius (general position)")
    p.add_argument("--spine", choices=["elliptic", "hyperbolic", "parabolic"], help="spine conic (plane-cone)")
    p.add_argument("--a", help="spine parameter a (exact)")
    p.add_argument("--b", help="spine parameter b (exact; not for the parabolic spine)")
    p.add_argument("--R", help="blend radius R > 0 (exact)")
    p.add_argument("--v0", help="minus the radius of the offset focal sphere at the positive focus (exact, > 0)")
    p.add_argument("--t0", help="start of the spine parameter interval (default -1; 1/2 for hyperbolic)")
    p.add_argument("--t1", help="end of the spine parameter interval (default 1; 2 for hyperbolic)")
    p.add_argument(
        "--whole", action="store_true", help="with --spec: the whole blend (a surface-set of exactly joined patches)"
    )
    p.add_argument("--format", choices=["json", "text"], default="json")
    p.add_argument("-o", "--output", help="write the JSON to this file instead of stdout")


def _need(args: argparse.Namespace, name: str) -> str:
    v = getattr(args, name)
    if v is None:
        raise InputError(f"--{name} is required for this blend")
    return v


def run(args: argparse.Namespace) -> int:
    from symgeom.blends.plane_cone import plane_cone_blend

    if args.spec:
        from symgeom.blends.spec import blend_from_spec

        if args.kind is not None:
            raise InputError(f"give either a configuration ({args.kind}) or --spec, not both")
        spec = read_json_option(args.spec, "--spec")
        if args.whole:
            return _run_whole(args, spec)
        patch = blend_from_spec(spec)
    elif args.whole:
        raise InputError("--whole needs --spec SPEC.json (the whole blend of two surfaces)")
    elif args.kind == "plane-cone":
        spine = _need(args, "spine")
        b = None if spine == "parabolic" else _need(args, "b")
        if spine == "parabolic" and args.b is not None:
            raise InputError("the parabolic spine takes --a, --R and --v0 (no --b)")
        a, R, v0 = (exact_option(_need(args, n), f"--{n}") for n in ("a", "R", "v0"))
        b = None if b is None else exact_option(b, "--b")
        t0, t1 = (None if x is None else rational_option(x, f"--{n}") for n, x in (("t0", args.t0), ("t1", args.t1)))
        if t0 is not None and t1 is not None and not t0 < t1:
            raise InputError(f"--t0 {args.t0} must be smaller than --t1 {args.t1}")
        patch = plane_cone_blend(spine, a, b, R, v0, t0, t1)
    else:
        raise InputError("give a configuration (plane-cone) or --spec SPEC.json")
    cert = patch.verify()
    if not cert.passed:
        raise VerificationError(f"the computed patch failed verification: {cert.failures()[0].name}")
    data = patch.to_json()
    data["verification"] = cert.to_json()
    if args.format == "json":
        text = json.dumps(data, indent=2)
        if args.output:
            write_output(args.output, text + "\n", [args.spec])
        else:
            print(text)
        return 0
    print(f"{patch.configuration}: bidegree {patch.bidegree} (minimal {patch.bidegree_minimal}), radius {patch.radius}")
    print(f"surfaces: u=0 {patch.surfaces[0]}, u=1 {patch.surfaces[1]}")
    print("weight points (w, w x, w y, w z), rows along t:")
    for i, row in enumerate(patch.surface.points):
        print(f"  t{i}: " + "  |  ".join("(" + ", ".join(str(x) for x in p) + ")" for p in row))
    print(f"verification: {cert.summary()}")
    for c in cert.checks:
        print(f"  [{'ok' if c.passed else 'FAIL'}] {c.name} ({c.method})")
    return 0


def _emit(args: argparse.Namespace, data: dict) -> None:
    text = json.dumps(data, indent=2)
    if args.output:
        write_output(args.output, text + "\n", [args.spec])
    else:
        print(text)


def _run_whole(args: argparse.Namespace, spec: Any) -> int:
    from symgeom.blends.whole import whole_blend

    w = whole_blend(spec)
    for k, pc in enumerate(w.pieces):
        if not pc.certificate.passed:  # pragma: no cover - whole_blend refuses failing pieces
            raise VerificationError(f"patch {k} of the whole blend failed verification")
    data = w.to_json()
    if args.format == "json":
        _emit(args, data)
        return 0
    first = w.patches[0]
    print(f"{w.configuration}: whole blend, {len(w.patches)} patch(es), radius {first.radius}, closed ring: {w.closed}")
    if w.special_case:
        print(f"special case: {w.special_case}")
    print(f"surfaces: v=0 {first.surfaces[0]}, v=1 {first.surfaces[1]}")
    for k, (pc, sp) in enumerate(zip(w.pieces, data["spine_pieces"])):
        a, b = sp["range"]
        print(
            f"  patch {k}: bidegree {pc.patch.bidegree}, {pc.chart} chart [{a}, {b}], "
            f"spine from ({', '.join(sp['start'])}) to ({', '.join(sp['end'])}); {pc.certificate.summary()}"
        )
    for s in data["seams"]:
        (i, si), (j, sj) = s["edges"]
        print(f"  seam: patch {i} {si} = patch {j} {sj} (exact)")
    print("free edges: " + ", ".join(f"patch {i} {side}" for i, side in data["free_edges"]))
    for note in w.notes:
        print(f"note: {note}")
    return 0


__all__ = ["add_parser", "run"]
