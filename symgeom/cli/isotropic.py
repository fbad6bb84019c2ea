"""``symgeom isotropic``: quadrics of isotropic space and PN surfaces as their duals (Dahl 2014, sec. 1.2, ch. 5-6).

    symgeom isotropic classify --quadric "x**2 + 2*y**2 - z**2 - 1" [--json]
    symgeom isotropic dual --surface "[s, t, s**2 + t**2/2]" [--variables s,t] [--json]
    symgeom isotropic dual --input surface.json [--json]          # a bezier-surface in the geometry schema
    symgeom isotropic dual --inverse --input pn.json [--orientation -1]   # PN surface -> isotropic surface
    symgeom isotropic forms [--json] [--implicit]

``classify`` brings a quadric with exact coefficients to its canonical form under the isotropic isometries and
prints the isometry (the normalization steps) and the families of i-M circles of the canonical form. ``dual``
prints the dual PN surface (1.10) as a rational Bezier surface in the geometry JSON schema (its parameters u, v
are the input's s, t), its bidegree against the bound, the PN certificate (the squared norm of the normal as an
exact square) and the check that the dual of the dual is the input. ``forms`` prints the table of canonical
forms with their families of i-M circles, the dual's canal class and the computed count of forms.

>>> from symgeom.cli.main import main
>>> main(["isotropic", "dual", "--surface", "[s, t, s**2 + t**2]"])  # doctest: +ELLIPSIS
surface: ...
0
"""

from __future__ import annotations

import argparse
import json
import re
from typing import Any

from symgeom.cli._common import bounded_int
from symgeom.errors import InputError

COMMAND = "isotropic"


def add_parser(sub: Any) -> None:
    p = sub.add_parser("isotropic", help="quadrics in isotropic space, i-M circles and dual PN surfaces")
    s = p.add_subparsers(dest="isotropic_command", metavar="SUBCOMMAND")
    c = s.add_parser("classify", help="canonical form of a quadric under the isotropic isometries")
    c.add_argument(
        "--quadric", required=True, help='polynomial of degree 2 in x, y, z, e.g. "x**2 + 2*y**2 - z**2 - 1"'
    )
    c.add_argument("--json", action="store_true")
    d = s.add_parser("dual", help="the dual PN surface of a rational surface of isotropic space")
    d.add_argument("--surface", help='three rational functions "[x(s,t), y(s,t), z(s,t)]"')
    d.add_argument("--input", help="a bezier-surface in the geometry JSON schema (parameters u, v)")
    d.add_argument("--variables", default="s,t", help="the two parameter names of --surface (default s,t)")
    d.add_argument(
        "--inverse",
        action="store_true",
        help="the input is a PN surface of R^3: print the surface of R^3_{++0} it is dual to",
    )
    d.add_argument(
        "--orientation",
        type=bounded_int(-1, 1),
        choices=[1, -1],
        default=1,
        help="with --inverse: the sign of the square root of |normal|^2 (the orientation of the normal)",
    )
    d.add_argument("--json", action="store_true")
    f = s.add_parser("forms", help="the canonical forms and their families of i-M circles (Table 5.2)")
    f.add_argument("--json", action="store_true")
    f.add_argument("--implicit", action="store_true", help="also compute the exact implicit degree of each dual")
    f.add_argument("--no-cones", action="store_true", help="skip the tangent-cone equations (faster)")


def run(args: argparse.Namespace) -> int:
    cmd = getattr(args, "isotropic_command", None)
    if cmd == "classify":
        return _classify(args)
    if cmd == "dual":
        return _dual(args)
    if cmd == "forms":
        return _forms(args)
    raise InputError("give a subcommand: classify, dual or forms (symgeom isotropic --help)")


# ------------------------------------------------------------------------------------------------------------


def _classify(args: argparse.Namespace) -> int:
    from symgeom.errors import FieldError, NotRationalError
    from symgeom.isotropic.classify import classify
    from symgeom.isotropic.families import im_circle_families

    r = classify(_parse_quadric(args.quadric))
    note = None
    try:
        fams = im_circle_families(r.canonical)
    except (FieldError, NotRationalError):
        vals = dict(r.form.sample)
        for name, sv in r.form.special:
            if name in r.special:
                vals = sv
        fams = im_circle_families(r.form.quadric(vals))
        note = (
            f"the circle directions of the canonical form need nested radicals; the families are shown on the "
            f"member {vals} of the same class, which has the same families"
        )
    out = r.to_json()
    out["families"] = fams.to_json()
    if note:
        out["families"]["note"] = note
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    print(f"input:      {r.quadric} = 0")
    print(f"class:      #{r.form.number} {r.form.name} ({r.form.key}; name {r.form.name_status})")
    print(
        f"canonical:  {r.canonical} = 0    parameters {out['parameters']}"
        + (f"   special member: {', '.join(r.special)}" if r.special else "")
    )
    print(f"invariants: {out['invariant_leaf']}")
    print("isometry (applied in order; canonical = scale * (input o g^-1), checked exactly):")
    if not r.steps:
        print("  the identity")
    for st in out["steps"]:
        if "isometry" in st:
            g = st["isometry"]
            print(
                f"  {st['step']}: (x, y) -> {g['rotation']} (x, y) + {g['translation']}, "
                f"z -> {g['shear'][0]}*x + {g['shear'][1]}*y + {g['scale']}*z + {g['lift']}"
            )
        elif "rotation" in st:
            print(f"  {st['step']}: (x, y) -> {st['rotation']['matrix_xy']} (x, y)")
        else:
            print(f"  {st['step']}: z -> {st['vertical_scaling']['c']} z")
    c = fams.counts()
    if note:
        print(f"note: {note}")
    print(
        f"families of i-M circles (canonical form): lines {c['line']}, vertical parabolas {c['parabola']}, "
        f"ellipses {c['ellipse']}" + (" ; every plane section is an i-M circle" if fams.all_plane_sections else "")
    )
    for f in fams.families:
        print(f"  {f.kind} ({f.dimension}-parameter): {f.description}")
        print(f"    F(s, t) = ({', '.join(str(x) for x in f.parametrization.affine_sympy())})  [members t = const]")
    return 0


def _parse_surface(text: str, variables: tuple[str, str]):
    """``--surface "[x(s,t), y(s,t), z(s,t)]"`` read by the input grammar (other names are parameters)."""
    from symgeom.exact.grammar import parse_vector
    from symgeom.isotropic.polymap import PolyVector

    items = parse_vector(text, what="--surface")
    if len(items) != 3:
        raise InputError(f'--surface: three coordinates "[x(s,t), y(s,t), z(s,t)]", got {len(items)}')
    return PolyVector.from_functions(items, variables)


def _parse_quadric(text: str):
    """``--quadric "x**2 + y**2 - z"`` or ``"lhs = rhs"`` read by the input grammar."""
    from symgeom.exact.grammar import parse_expression

    parts = text.split("=") if isinstance(text, str) else [text]
    if len(parts) > 2 or not all(p.strip() for p in parts):
        raise InputError(f"--quadric: expected a polynomial or an equation 'lhs = rhs', got {text!r:.60}")
    sides = [parse_expression(p, what="--quadric") for p in parts]
    return sides[0] - sides[1] if len(sides) == 2 else sides[0]


def _dual(args: argparse.Namespace) -> int:
    from symgeom import io
    from symgeom.exact.grammar import RESERVED
    from symgeom.exact.guards import check_construction_size
    from symgeom.isotropic.duality import dual_surface, undual
    from symgeom.isotropic.polymap import PolyVector

    variables = tuple(v.strip() for v in args.variables.split(","))
    if len(variables) != 2 or len(set(variables)) != 2:
        raise InputError("--variables: two different names, e.g. s,t")
    for v in variables:
        if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]{0,63}", v, re.ASCII) or v in RESERVED:
            raise InputError(f"--variables: {v!r:.40} is not a name (a letter, then letters, digits or _)")
    if bool(args.surface) == bool(args.input):
        raise InputError("give exactly one of --surface or --input")
    if args.surface:
        F = _parse_surface(args.surface, variables)  # type: ignore[arg-type]
    else:
        from symgeom.bezier import BezierSurface

        obj = io.load(args.input)
        if not isinstance(obj, BezierSurface):
            raise InputError("--input must hold a bezier-surface")
        F = PolyVector.from_bezier(obj, variables)
    check_construction_size(F.coords, max(F.bidegree()), "--surface" if args.surface else "--input")
    if F.coords[0].is_zero():
        raise InputError("the surface has a zero weight")
    if args.inverse:
        return _inverse(F, args)
    d = dual_surface(F)
    back = undual(d)
    roundtrip = back.proportional(F)
    cert = d.certificate()
    S = d.to_bezier()
    data = io.to_dict(S)
    m, n = d.source_bidegree
    data.update(
        {
            "parameters": {"u": variables[0], "v": variables[1]},
            "source_bidegree": [m, n],
            "bidegree": list(d.bidegree),
            "bidegree_before_cancellation": list(d.raw_bidegree),
            "bidegree_bound": {"sharp": list(d.bound), "printed (Dahl 2014, sec. 1.2)": [5 * m - 1, 5 * n - 1]},
            "dual": [str(x) for x in d.surface.affine_sympy()],
            "unit_normal": [str(x) for x in d.normal.affine_sympy()],
            "pn_certificate": cert.to_json(),
            "dual_of_dual_is_input": roundtrip,
        }
    )
    if not roundtrip:  # pragma: no cover - the inverse is exact
        from symgeom.errors import VerificationError

        raise VerificationError("the dual of the dual is not the input")
    if args.json:
        print(json.dumps(data, indent=2))
        return 0
    print(f"surface:   ({', '.join(str(x) for x in F.affine_sympy())}), bidegree {F.bidegree()}")
    print(f"dual:      ({', '.join(data['dual'])})")
    print(
        f"bidegree:  {tuple(d.bidegree)} (before cancellation {tuple(d.raw_bidegree)}; sharp bound {d.bound}, "
        f"printed bound {(5 * m - 1, 5 * n - 1)})"
    )
    print(f"normal:    ({', '.join(data['unit_normal'])}) (a rational unit normal)")
    print(f"PN:        |normal|^2 = ({cert.to_json()['normal_norm']})^2 exactly: {cert.passed}")
    print(f"inverse:   the dual of the dual is the input: {roundtrip}")
    return 0


def _inverse(G, args: argparse.Namespace) -> int:
    from symgeom import io
    from symgeom.isotropic.duality import dual_surface, isotropic_surface

    F = isotropic_surface(G, args.orientation)
    d = dual_surface(F)
    back = d.surface.proportional(G)
    if not back:  # pragma: no cover - the inverse is exact
        from symgeom.errors import VerificationError

        raise VerificationError("the dual of the computed isotropic surface is not the input")
    data = io.to_dict(F.to_bezier())
    data.update(
        {
            "isotropic_surface": [str(x) for x in F.affine_sympy()],
            "bidegree": list(F.bidegree()),
            "orientation": args.orientation,
            "dual_of_result_is_input": back,
            "unit_normal_of_input": [str(x) for x in d.normal.affine_sympy()],
        }
    )
    if args.json:
        print(json.dumps(data, indent=2))
        return 0
    print(f"PN surface:         ({', '.join(str(x) for x in G.affine_sympy())})")
    print(f"isotropic surface:  ({', '.join(data['isotropic_surface'])}), bidegree {tuple(F.bidegree())}")
    print(f"unit normal used:   ({', '.join(data['unit_normal_of_input'])})")
    print(f"dual of the result is the input: {back}")
    return 0


def _forms(args: argparse.Namespace) -> int:
    from symgeom.isotropic.classify import count_types
    from symgeom.isotropic.table import summary_row, table

    rows = table(implicit=args.implicit, with_cones=not args.no_cones)
    count = count_types()
    relation = (
        "the invariant decision tree has "
        f"{count['leaves']} leaves; {count['surfaces']} are real irreducible quadric surfaces = "
        f"{count['distinct_forms']} isometry classes ({count['with_dual']} with a dual PN surface, "
        f"{count['isotropic_cylinders']} vertical cylinders without one). Dahl 2014, sec. 1.2.1 prints 23, which is "
        "24 without the never-named semi-vertical hyperbolic paraboloid x z = y, or the 21 classes with a dual plus "
        "the sphere and the vertical circular cone as separate forms; the seed cannot decide between them (see "
        "symgeom verify dahl2014.sec1.2.1.count)"
    )
    if args.json:
        print(
            json.dumps(
                {
                    "count": {k: v for k, v in count.items()},
                    "relation_to_thesis": relation,
                    "forms": [r.to_json() for r in rows],
                },
                indent=2,
            )
        )
        return 0
    head = f"{'#':>3} {'form':58s} {'L':>3} {'P':>5} {'E':>3} {'dual bideg':>10} {'impl':>4}  canal / class"
    print(head)
    for r in rows:
        s = summary_row(r)
        P = "2-par" if s["P"] == "2-parameter" else str(s["P"])
        bd = "-" if s["dual bidegree"] is None else f"{s['dual bidegree']}"
        im = "" if s["implicit degree"] is None else str(s["implicit degree"])
        print(
            f"{s['#']:>3} {s['form'][:58]:58s} {s['L']:>3} {P:>5} {s['E']:>3} {bd:>10} {im:>4}  {s['canal']}"
            + (f" [{s['class']}]" if s["class"] else "")
        )
    print()
    print(relation)
    return 0


__all__ = ["COMMAND", "add_parser", "run"]
