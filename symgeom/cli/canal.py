"""``symgeom canal``: differential geometry of canal surfaces from their curves in R^{3,1} (Dahl 2014, sec. 3.3-3.4).

    symgeom canal curvature --spine "[x(t), y(t), z(t)]" --radius "r(t)" --t T --theta THETA [--digits D] [--json]
                            [--check]
    symgeom canal curvature --spec SPEC.json [--json]

The first form prints kappa_1 ((3.28) with the corrected Lambda_2), kappa_2 = 1/r, K (3.43) and H (3.44) at the
point of the characteristic circle at angle THETA (radians, exact: "0", "pi/3", "7/10"), measured from the
principal normal n towards the binormal b (the corrected (3.12)), w.r.t. the normal -N (kappa_2 = +1/r):
exact when the values are rational or algebraic with square roots, otherwise to D digits (default 30).
``--check`` also differentiates the envelope F(t, theta) itself at high precision and prints the difference.
Negative values need the ``--t=-1/4`` form (argparse reads ``-1/4`` as an option).

The second form builds the blend patch of a blend spec (as ``symgeom blend --spec``) and prints kappa_1 as an
exact rational function of the patch parameters (t, u), certified twice: tr S - 1/r of the shape operator of the
rational PN patch, and (3.28) at N = (F - s)/r, identical as rational functions.

>>> from symgeom.cli.main import main
>>> main(["canal", "curvature", "--spine", "[t, t**2/2 + t/3, t**3/5 - t/7]", "--radius", "1/5 + t/10 + t**2/20",
...       "--t", "3/10", "--theta", "7/10"])  # doctest: +ELLIPSIS
canal surface of f(t) = (s(t); r(t)) at t = 3/10, theta = 7/10 (from n towards b, normal -N)
  kappa1        = -0.621205575761371200671503588461
...
0
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from symgeom.cli._common import (
    bounded_int,
    exact_option,
    rational_option,
    read_json_option,
)
from symgeom.errors import InputError, VerificationError

COMMAND = "canal"


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "canal", help="canal surfaces from curves in R^{3,1}: principal curvatures (Dahl 2014, sec. 3.4)"
    )
    csub = p.add_subparsers(dest="canal_command", metavar="SUBCOMMAND")
    c = csub.add_parser("curvature", help="principal curvatures kappa1, kappa2, K, H of a canal surface")
    c.add_argument("--spine", help='spine s(t) as "[x(t), y(t), z(t)]" (exact rational functions of t)')
    c.add_argument("--radius", help='radius function r(t) (exact), e.g. "1/5 + t/10"')
    c.add_argument("--t", dest="t", help="parameter value (exact)")
    c.add_argument("--theta", help="angle on the characteristic circle from n towards b (radians, exact)")
    c.add_argument("--digits", type=bounded_int(1, 1000), default=30, help="digits for non-exact values (default 30)")
    c.add_argument("--spec", help="blend spec JSON (as for symgeom blend --spec): kappa1 of the patch in (t, u)")
    c.add_argument("--json", action="store_true", help="print JSON")
    c.add_argument("--check", action="store_true", help="also compute the curvatures directly from the envelope")


def parse_vector(text: str, n: int = 3, what: str = "vector") -> list:
    """``"[x, y, z]"`` as exact scalars or rational functions of ``t`` (read by the input grammar; floats
    refused)."""
    from symgeom.exact.field import from_sympy
    from symgeom.exact.grammar import parse_vector as read_vector

    e = read_vector(text, variables=("t",), what=what)
    if len(e) != n:
        raise InputError(f'{what}: expected a list of {n} expressions such as "[t, t**2/2, 0]", got {len(e)}')
    return [from_sympy(x) for x in e]


def _degree_in_t(x: Any) -> int:
    """The degree in t of an exact rational function of t (numerator plus denominator)."""
    from symgeom.exact.field import FieldElement

    if not isinstance(x, FieldElement) or "t" not in x.field.params:
        return 0
    i = x.field.ctx.names().index("t")
    return sum(max((int(m[i]) for m in p.monoms()), default=0) for p in (x.num, x.den))


def _check_symbols(xs, allowed: set[str], what: str) -> None:
    from symgeom.exact.field import FieldElement

    for x in xs:
        if isinstance(x, FieldElement):
            extra = set(x.free_params) - allowed
            if extra:
                raise InputError(f"{what} may only use the parameter t; found {sorted(extra)}")
            if x.field.radicals:
                raise InputError(f"{what} must have rational coefficients (no square roots): {x}")


def _fmt(v: Any, digits: int) -> dict:
    import mpmath

    from symgeom.canal_geometry.curvature import to_mp
    from symgeom.exact.field import FieldElement

    out: dict = {}
    if isinstance(v, FieldElement) or hasattr(v, "p"):
        out["exact"] = str(v)
        out["rational"] = not isinstance(v, FieldElement)
    with mpmath.workdps(digits + 5):
        out["value"] = mpmath.nstr(to_mp(v, digits + 5), digits)
    return out


def _run_point(args: argparse.Namespace) -> int:
    from symgeom.canal_geometry.curvature import principal_curvatures_at
    from symgeom.laguerre.curves import SphereCurve

    for name in ("spine", "radius", "t", "theta"):
        if getattr(args, name) is None:
            raise InputError(f"--{name} is required (or give --spec SPEC.json)")
    if args.digits < 1 or args.digits > 1000:
        raise InputError("--digits must be between 1 and 1000")
    from symgeom.exact.grammar import parse_angle
    from symgeom.exact.guards import check_construction_size

    parse_angle(args.theta, "--theta")  # refuse a bad angle before any work
    spine = parse_vector(args.spine, what="--spine")
    r = exact_option(args.radius, "--radius", variables=("t",))
    for name, vals in (("--spine", spine), ("--radius", [r])):
        check_construction_size(vals, max(_degree_in_t(v) for v in vals), name)
    _check_symbols([*spine, r], {"t"}, "the spine and radius")
    t = rational_option(args.t, "--t")
    curve = SphereCurve(spine, r, "t")
    pc = principal_curvatures_at(curve, t, args.theta, args.digits)
    mk = curve.minkowski_frenet(t)
    data = {
        "t": str(t),
        "theta": args.theta,
        "convention": "theta from n towards b; normal -N (kappa2 = +1/r); Lambda_2 corrected (3.25)",
        "kappa1": _fmt(pc.kappa1, args.digits),
        "kappa2": _fmt(pc.kappa2, args.digits),
        "K": _fmt(pc.gaussian, args.digits),
        "H": _fmt(pc.mean, args.digits),
        "exact": pc.exact,
        "tangent": mk.tangent_type,
        "kappa_m_squared": str(mk.kappa_m_squared),
        "kappa_m": mk.kappa_m_kind,
        "Lambda1_squared": str(pc.lambda1_squared),
        "Lambda2": str(pc.lambda2),
        "regular_circle": _regular_here(curve, t),
    }
    if args.check:
        import mpmath

        from symgeom.canal_geometry.envelope import envelope_geometry

        g = envelope_geometry(curve, t, args.theta, args.digits)
        with mpmath.workdps(args.digits + 5):
            d1 = abs(g.kappa[0] - pc.as_mpmath("kappa1"))
            d2 = abs(g.kappa[1] - pc.as_mpmath("kappa2"))
            data["envelope"] = {
                "kappa1": mpmath.nstr(g.kappa[0], args.digits),
                "kappa2": mpmath.nstr(g.kappa[1], args.digits),
                "difference": mpmath.nstr(max(d1, d2), 3),
            }
    if args.json:
        print(json.dumps(data, indent=2))
        return 0
    print(f"canal surface of f(t) = (s(t); r(t)) at t = {t}, theta = {args.theta} (from n towards b, normal -N)")
    for key, label in (("kappa1", "kappa1"), ("kappa2", "kappa2 = 1/r"), ("K", "K"), ("H", "H")):
        d = data[key]
        line = f"  {label:13s} = {d['value']}"
        if "exact" in d and (d.get("rational") or pc.exact):
            line += f"   (exact: {d['exact']})"
        print(line)
    print(f"  f'(t) {mk.tangent_type}; kappa_m^2 = {mk.kappa_m_squared} ({mk.kappa_m_kind} kappa_m)")
    print(f"  Lambda1^2 = {pc.lambda1_squared}, Lambda2 = {pc.lambda2}")
    reg = "yes" if data["regular_circle"] else "no: EG - F^2 = 0 somewhere on it (3.45)"
    print(f"  whole characteristic circle regular: {reg}")
    if args.check:
        e = data["envelope"]
        print(f"  envelope, differentiated directly: kappa1 = {e['kappa1']}, kappa2 = {e['kappa2']}")
        print(f"  difference: {e['difference']}")
    return 0


def _regular_here(curve: Any, t: Any) -> bool:
    """|Lambda_1 (1 + r Lambda_2)| > |r| at t (the sharp form of (3.45), exact)."""
    from symgeom.laguerre.curves import value_at
    from symgeom.laguerre.regularity import canal_regularity_function

    v = value_at(canal_regularity_function(curve), curve.var, t)
    return v > 0


def _run_spec(args: argparse.Namespace) -> int:
    from symgeom.blends.spec import blend_from_spec
    from symgeom.canal_geometry.certify import certify_patch

    spec = read_json_option(args.spec, "--spec")
    patch = blend_from_spec(spec)
    cert = patch.verify()
    if not cert.passed:
        raise VerificationError(f"the blend of the spec failed verification: {cert.failures()[0].name}")
    a = certify_patch(patch)
    c = a.certificate
    data = {
        "configuration": patch.configuration,
        "bidegree": list(patch.bidegree),
        "parameters": "t along the spine, u along the characteristic circles (u = 0 on the first surface)",
        "orientation": "normal -N = (s - F)/r, kappa2 = +1/r",
        "kappa1": str(c.kappa1),
        "kappa2": str(c.kappa2),
        "K": str(c.gaussian),
        "H": str(c.mean),
        "certificate": [*c.checks, "tr S - 1/r = (3.28) at N = (F - s)/r identically"],
    }
    if args.json:
        print(json.dumps(data, indent=2))
        return 0
    print(f"{patch.configuration}: bidegree {tuple(patch.bidegree)}; t along the spine, u along the circles")
    print(f"kappa1(t, u) = {c.kappa1}")
    print(f"kappa2(t)    = {c.kappa2}")
    print("certified (identities of exact rational functions of (t, u)):")
    for line in data["certificate"]:
        print(f"  - {line}")
    return 0


def run(args: argparse.Namespace) -> int:
    if getattr(args, "canal_command", None) != "curvature":
        raise InputError("usage: symgeom canal curvature (--spine ... --radius ... --t ... --theta ... | --spec F)")
    if args.spec:
        if any(getattr(args, n) is not None for n in ("spine", "radius", "t", "theta")):
            raise InputError("give either --spec or --spine/--radius/--t/--theta, not both")
        return _run_spec(args)
    return _run_point(args)


__all__ = ["COMMAND", "add_parser", "parse_vector", "run"]
