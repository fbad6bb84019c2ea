r"""Differential quantities of curves and surfaces at a point, from the exact Cartesian derivatives there, with a
reference scale for each: the oracle's quantities beyond points and derivatives.

The input is the jet ``P``: {derivative multi-index (sorted directions, ``(0, 0, 1)`` = d^3/du^2 dv): exact
vector}. Curves (Frenet-Serret; e.g. do Carmo, *Differential geometry of curves and surfaces*, sec. 1-5):

* ``tangent`` T = C'/|C'|; ``kappa`` |C' x C''|/|C'|^3 in 3-D, signed (x'y'' - y'x'')/|C'|^3 in 2-D;
* ``principal_normal`` N = (C' x C'') x C' / (|C' x C''| |C'|) in 3-D, the tangent turned by +90 degrees in 2-D
  (so that T' = kappa |C'| N with the signed kappa); ``binormal`` B = C' x C'' / |C' x C''| (3-D);
* ``torsion`` det(C', C'', C''') / |C' x C''|^2 (3-D), rational.

Surfaces (3-D; Elber 1992, eqs. (4.7)-(4.9) give K and H through the fundamental forms), with n = S_u x S_v and
the unnormalized l, m, n' = S_uu . n, S_uv . n, S_vv . n:

* ``unit_normal`` n/|n|; ``first_fundamental_form`` E, F, G = S_u.S_u, S_u.S_v, S_v.S_v;
  ``second_fundamental_form`` L, M, N = (l, m, n')/|n| (w.r.t. the unit normal);
* ``K`` = (l n' - m^2)/|n|^4, rational; ``H`` = (l G - 2 m F + n' E)/(2 |n|^3), its sign w.r.t. n/|n|;
* ``k1 >= k2`` = H +- sqrt(H^2 - K). With h = l G - 2 m F + n' E, k |n| = h/(2|n|^2) +- sqrt(Delta), Delta =
  h^2/(4 |n|^4) - (l n' - m^2)/|n|^2, a rational; so k = (h/(2|n|^2)) sqrt(1/|n|^2) +- sqrt(Delta/|n|^2);
* ``principal_directions`` e1, e2: for kappa = k |n| in Q(sqrt Delta), (du, dv) = (m - kappa F, kappa E - l)
  (or (n' - kappa G, kappa F - m) when that row vanishes) solves (II - k I)(du, dv) = 0, e = du S_u + dv S_v,
  normalized, its sign chosen so that e . S_u > 0 (e . S_v > 0 where e . S_u = 0). Undefined at umbilics
  (Delta = 0), where every direction is principal.

**Scales.** Every value gets the size of its terms, a float s >= |value|: a float result r is right to the
relative accuracy rtol when |r - value| <= rtol s. For a derivative it is sum_i |d^k B_i(t)| |Q_i| over the
control points Q_i (passed in as ``scales``; rational objects through the Leibniz rule, see
:mod:`symgeom.codegen.oracle`); a derived quantity adds up the first-order changes of its formula when its
factors change by their scales, e.g. kappa: |C'|_s |C''|_s / |C'|^3 + 3 kappa |C'|_s / |C'|, K:
(|S_uu|_s |S_vv|_s + |S_uv|_s^2)(|S_u|_s |S_v|_s)^2 / |n|^4; a unit vector has the larger of 1 and the change of
the normalized vector (the unit normal: |S_u|_s |S_v|_s / |n|, large near a singular point; see
:func:`scales`).

>>> from flint import fmpq
>>> P = {(): [fmpq(0), fmpq(0), fmpq(0)], (0,): [fmpq(1), fmpq(0), fmpq(0)], (0, 0): [fmpq(0), fmpq(2), fmpq(0)],
...      (0, 0, 0): [fmpq(0), fmpq(0), fmpq(6)]}
>>> v, why = values(P, 1, 3, ["kappa", "torsion"])
>>> v["kappa"].exact(), v["torsion"], why
(2, 3, [])
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from itertools import combinations_with_replacement
from typing import Any

from flint import fmpq

from symgeom.codegen.algebraic import Nested, Root, Value, quadratic, value_float
from symgeom.errors import InputError
from symgeom.exact.field import Scalar, shrink
from symgeom.exact.vectors import cross, dot
from symgeom.exact.vectors import sign as sign_of

MAX_ORDER = 8
"""The highest derivative order ``dN`` of the oracle."""

CURVE = ("tangent", "principal_normal", "binormal", "kappa", "torsion")
SURFACE = (
    "normal",
    "unit_normal",
    "first_fundamental_form",
    "second_fundamental_form",
    "K",
    "H",
    "k1",
    "k2",
    "principal_directions",
)
ALIASES = {
    "frenet": ("tangent", "principal_normal", "binormal"),
    "fundamental_forms": ("first_fundamental_form", "second_fundamental_form"),
    "principal_curvatures": ("k1", "k2"),
}
ORDER = {"point": 0, "tangent": 1, "normal": 1, "unit_normal": 1, "first_fundamental_form": 1, "torsion": 3}
"""The derivative order a quantity needs (2 when not listed)."""

_ONE = fmpq(1)


def quantity_names() -> tuple[str, ...]:
    """Every quantity name the oracle knows (``dN`` stands for d1 ... d8).

    >>> quantity_names()[:3]
    ('point', 'dN', 'curvature')
    """
    return ("point", "dN", "curvature", *CURVE, *SURFACE, *ALIASES)


def derivative_order(q: str) -> int | None:
    """N for a quantity ``dN`` (1 <= N <= MAX_ORDER), None for any other name.

    >>> derivative_order("d3"), derivative_order("kappa")
    (3, None)
    """
    if len(q) >= 2 and q[0] == "d" and q[1:].isascii() and q[1:].isdigit() and len(q) <= 3:
        n = int(q[1:])
        return n if 1 <= n <= MAX_ORDER else None
    return None


def expand(quantities: Sequence[str]) -> list[str]:
    """The quantities with aliases replaced, duplicates removed, order kept; InputError for unknown names."""
    out: list[str] = []
    for q in quantities:
        for name in ALIASES.get(q, (q,)):
            if name not in out:
                out.append(name)
    for q in out:
        if q not in ("point", "curvature", *CURVE, *SURFACE) and derivative_order(q) is None:
            raise InputError(
                f"unknown oracle quantity {q!r}; available: point, d1 ... d{MAX_ORDER}, curvature, "
                + ", ".join((*CURVE, *SURFACE, *ALIASES))
            )
    return out


def order_needed(quantities: Sequence[str]) -> int:
    """The highest derivative order the quantities need."""
    return max((derivative_order(q) or ORDER.get(q, 2)) for q in quantities)


def keys(k: int, order: int) -> list[tuple[int, ...]]:
    """The derivative multi-indices (sorted directions) up to ``order``, by order.

    >>> keys(2, 2)
    [(), (0,), (1,), (0, 0), (0, 1), (1, 1)]
    """
    return [key for n in range(order + 1) for key in combinations_with_replacement(range(k), n)]


def check(q: str, k: int, dimension: int, expression: bool) -> None:
    """InputError when quantity ``q`` is not defined for this kind of object."""
    if expression and not (q == "point" or derivative_order(q)):
        raise InputError(f"expression inputs have the oracle quantities point, d1 ... d{MAX_ORDER} (not {q})")
    if q in CURVE and k != 1:
        raise InputError(f"{q} is a quantity of curves; surfaces have {', '.join(SURFACE)}")
    if q in SURFACE and not (k == 2 and dimension == 3):
        raise InputError(f"{q} is a quantity of 3-D surfaces")
    if k == 1 and q in ("binormal", "torsion") and dimension != 3:
        raise InputError(f"{q} is defined for 3-D curves")
    if k == 1 and q in ("tangent", "principal_normal", "kappa", "curvature") and dimension not in (2, 3):
        raise InputError(f"{q} needs a 2-D or 3-D curve")
    if k == 2 and q == "curvature" and dimension != 3:
        raise InputError("surface curvature needs a 3-D surface")


def columns(q: str, k: int, coords: Sequence[str], params: Sequence[str]) -> list[tuple[str, str]]:
    """(column name, "exact" | "algebraic") of quantity ``q``: "exact" columns always hold exact values of the
    object's field, "algebraic" ones are exact where the value happens to be in it."""
    vec = [c[-1] for c in coords]  # x, y, z
    n = derivative_order(q)
    if q == "point":
        return [(c, "exact") for c in coords]
    if n is not None:
        return [
            (f"d{''.join(params[i] for i in key)}_{c}", "exact") for key in keys(k, n)[-_count(k, n) :] for c in coords
        ]
    if q == "curvature":
        return (
            [("K", "exact"), ("H2", "exact"), ("H", "algebraic")]
            if k == 2
            else [
                ("kappa2", "exact"),
                ("kappa", "algebraic"),
            ]
        )
    if q in ("tangent", "principal_normal", "binormal", "unit_normal"):
        return [(f"{q}_{c}", "algebraic") for c in vec]
    if q == "normal":
        return [(f"n{c}", "exact") for c in vec]
    if q == "first_fundamental_form":
        return [("E", "exact"), ("F", "exact"), ("G", "exact")]
    if q == "second_fundamental_form":
        return [("L", "algebraic"), ("M", "algebraic"), ("N", "algebraic")]
    if q == "principal_directions":
        return [(f"e{i}_{c}", "algebraic") for i in (1, 2) for c in vec]
    if q in ("K", "torsion"):
        return [(q, "exact")]
    return [(q, "algebraic")]  # kappa, H, k1, k2


def _count(k: int, n: int) -> int:
    return math.comb(n + k - 1, n)


# -- values ------------------------------------------------------------------------------------------------
def _unit(v: Sequence[Scalar], squared: Scalar) -> list[Root]:
    inv = shrink(_ONE / squared)
    return [Root(((c, inv),)) for c in v]


def _curve(P: dict, dimension: int, wanted: set[str], out: dict, why: list[str]) -> None:
    d1, d2 = P[(0,)], P.get((0, 0))
    s2 = dot(d1, d1)
    if s2 == 0:
        why.append("the curve is singular here (C' = 0): no tangent, curvature or torsion")
        return
    if "tangent" in wanted:
        out.update(zip(("tangent_x", "tangent_y", "tangent_z"), _unit(d1, s2)))
    if d2 is None:
        return
    if dimension == 2:
        w = shrink(d1[0] * d2[1] - d1[1] * d2[0])
        kappa = Root(((shrink(w / (s2 * s2)), s2),))
        out.update({"kappa": kappa, "kappa2": shrink(w * w / (s2 * s2 * s2))})
        if "principal_normal" in wanted:
            out.update(zip(("principal_normal_x", "principal_normal_y"), _unit([-d1[1], d1[0]], s2)))
        return
    c = cross(d1, d2)
    c2 = dot(c, c)
    k2 = shrink(c2 / (s2 * s2 * s2))
    out.update({"kappa": Root(((_ONE, k2),)), "kappa2": k2})
    if wanted & {"principal_normal", "binormal", "torsion"} and c2 == 0:
        why.append("C' x C'' = 0 here (an inflection or a straight piece): no principal normal, binormal or torsion")
        return
    if "principal_normal" in wanted:
        out.update(
            zip(("principal_normal_x", "principal_normal_y", "principal_normal_z"), _unit(cross(c, d1), c2 * s2))
        )
    if "binormal" in wanted:
        out.update(zip(("binormal_x", "binormal_y", "binormal_z"), _unit(c, c2)))
    if "torsion" in wanted:
        out["torsion"] = shrink(dot(c, P[(0, 0, 0)]) / c2)


def _surface(P: dict, wanted: set[str], out: dict, why: list[str]) -> None:
    Su, Sv = P[(0,)], P[(1,)]
    n = cross(Su, Sv)
    nn = dot(n, n)
    E, F, G = dot(Su, Su), dot(Su, Sv), dot(Sv, Sv)
    out.update({"nx": n[0], "ny": n[1], "nz": n[2], "E": E, "F": F, "G": G})
    if nn == 0:
        why.append("the surface is singular here (S_u x S_v = 0): no unit normal, second form or curvature")
        return
    out.update(zip(("unit_normal_x", "unit_normal_y", "unit_normal_z"), _unit(n, nn)))
    if (0, 0) not in P:
        return
    inv = shrink(_ONE / nn)
    l, m, n2 = dot(P[(0, 0)], n), dot(P[(0, 1)], n), dot(P[(1, 1)], n)
    out.update({"L": Root(((l, inv),)), "M": Root(((m, inv),)), "N": Root(((n2, inv),))})
    det = shrink(l * n2 - m * m)
    h = shrink(l * G - 2 * m * F + n2 * E)
    out["K"] = shrink(det / (nn * nn))
    out["H"] = Root(((shrink(h / (2 * nn * nn)), nn),))
    out["H2"] = shrink(h * h / (4 * nn * nn * nn))
    kH = shrink(h / (2 * nn))
    delta = shrink(kH * kH - det / nn)
    if sign_of(delta) < 0:  # pragma: no cover - H^2 >= K always
        raise AssertionError("H^2 < K")
    out["k1"] = Root(((kH, inv), (_ONE, shrink(delta / nn))))
    out["k2"] = Root(((kH, inv), (-_ONE, shrink(delta / nn))))
    if "principal_directions" not in wanted:
        return
    if sign_of(delta) == 0:
        why.append("an umbilic (k1 = k2): every tangent direction is principal")
        return
    for i, s in ((1, 1), (2, -1)):
        out.update(zip((f"e{i}_x", f"e{i}_y", f"e{i}_z"), _direction(kH, s, delta, (l, m, n2), (E, F, G), Su, Sv)))


def _direction(kH, s: int, delta, second, first, Su, Sv) -> list[Nested]:
    """The unit principal direction of k |n| = kH + s sqrt(delta) (see the module docstring)."""
    l, m, n2 = second
    E, F, G = first

    def q(p, c):  # p + c sqrt(delta) as a pair
        return (shrink(p), shrink(c))

    du, dv = q(m - kH * F, -s * F), q(kH * E - l, s * E)
    if quadratic(*du, delta).is_zero() and quadratic(*dv, delta).is_zero():
        du, dv = q(n2 - kH * G, -s * G), q(kH * F - m, s * F)
    e = [q(du[0] * a + dv[0] * b, du[1] * a + dv[1] * b) for a, b in zip(Su, Sv)]
    along_u = quadratic(du[0] * E + dv[0] * F, du[1] * E + dv[1] * F, delta).sign()
    flip = along_u < 0 or (along_u == 0 and quadratic(du[0] * F + dv[0] * G, du[1] * F + dv[1] * G, delta).sign() < 0)
    if flip:
        e = [(-p, -c) for p, c in e]
    Np = shrink(sum((p * p + c * c * delta for p, c in e), fmpq(0)))
    Nq = shrink(sum((2 * p * c for p, c in e), fmpq(0)))
    return [Nested(ec, (Np, Nq), delta) for ec in e]


def values(P: dict, k: int, dimension: int, quantities: Sequence[str]) -> tuple[dict[str, Value], list[str]]:
    """{column: value} of the derived quantities (curves: tangent ... torsion, kappa2; surfaces: normal ...
    principal directions, H2) at a point with the jet ``P``, and the reasons of the undefined ones."""
    wanted = set(quantities)
    out: dict[str, Value] = {}
    why: list[str] = []
    if k == 1 and dimension in (2, 3) and wanted & {*CURVE, "curvature"}:
        _curve(P, dimension, wanted, out, why)
    elif k == 2 and dimension == 3 and wanted & {*SURFACE, "curvature"}:
        _surface(P, wanted, out, why)
    return out, why


# -- scales -----------------------------------------------------------------------------------------------
def _norm(v: Sequence[Any]) -> float:
    return math.sqrt(sum(value_float(c) ** 2 for c in v))


def scales(P: dict, S: dict[tuple[int, ...], float], k: int, out: dict[str, Value]) -> dict[str, float]:
    """{column: reference scale} of the derived columns in ``out``, from the jet ``P`` and the scales ``S`` of
    its vectors (see the module docstring); every scale is at least |value|."""
    sc: dict[str, float] = {}
    if not out:
        return sc
    if k == 1:
        _curve_scales(P, S, out, sc)
    else:
        _surface_scales(P, S, out, sc)
    groups = {name[:-1]: v for name, v in sc.items() if name.endswith("_")}
    return {
        name: max(sc.get(name, groups.get(name.rsplit("_", 1)[0], 1.0)), abs(value_float(v))) for name, v in out.items()
    }


def _curve_scales(P: dict, S: dict, out: dict, sc: dict) -> None:
    """kappa: |C'|_s |C''|_s / |C'|^3 + 3 kappa |C'|_s / |C'|; torsion: (|C'|_s |C''|_s |C'''| + |C' x C''|
    |C'''|_s) / |C' x C''|^2 + 2 |tau| |C'|_s |C''|_s / |C' x C''|; unit vectors: 1 or the first-order change of
    the normalized vector (T: |C'|_s / |C'|, B: |C'|_s |C''|_s / |C' x C''|, N: both)."""
    s1, s2, s3 = S.get((0,), 0.0), S.get((0, 0), 0.0), S.get((0, 0, 0), 0.0)
    d1 = P[(0,)]
    a = _norm(d1)
    if not a:
        return
    sc["tangent_"] = max(1.0, s1 / a)
    if (0, 0) not in P:
        return
    d2 = P[(0, 0)]
    c = abs(value_float(d1[0] * d2[1] - d1[1] * d2[0])) if len(d1) == 2 else _norm(cross(d1, d2))
    kappa = c / a**3
    sc["kappa"] = s1 * s2 / a**3 + 3 * kappa * s1 / a
    sc["kappa2"] = sc["kappa"] ** 2
    if len(d1) == 2:
        sc["principal_normal_"] = sc["tangent_"]
    elif c:
        sc["binormal_"] = max(1.0, s1 * s2 / c)
        sc["principal_normal_"] = max(1.0, s1 * s2 / c + s1 / a)
        if "torsion" in out and (0, 0, 0) in P:
            tau = abs(value_float(out["torsion"]))
            sc["torsion"] = (s1 * s2 * _norm(P[(0, 0, 0)]) + c * s3) / c**2 + 2 * tau * s1 * s2 / c


def _surface_scales(P: dict, S: dict, out: dict, sc: dict) -> None:
    """n, E, F, G: products of the first derivatives' scales; L, M, N, K, H: their formulas' terms over |n|;
    k1, k2: H's scale + sqrt(H's^2 + K's); the unit normal: 1 or |S_u|_s |S_v|_s / |n|; a principal direction:
    that plus k's scale / |k1 - k2| (ill conditioned near umbilics)."""
    su, sv = S.get((0,), 0.0), S.get((1,), 0.0)
    suu, suv, svv = S.get((0, 0), 0.0), S.get((0, 1), 0.0), S.get((1, 1), 0.0)
    n = _norm(cross(P[(0,)], P[(1,)]))
    uv = su * sv
    sc.update({"nx": uv, "ny": uv, "nz": uv, "E": su * su, "F": uv, "G": sv * sv})
    if not n:
        return
    sc["unit_normal_"] = max(1.0, uv / n)
    if (0, 0) not in P:
        return
    sc.update({"L": suu * uv / n, "M": suv * uv / n, "N": svv * uv / n})
    K = (suu * svv + suv * suv) * uv * uv / n**4
    H = (suu * sv * sv + 2 * suv * uv + svv * su * su) * uv / (2 * n**3)
    kk = H + math.sqrt(H * H + K)
    sc.update({"K": K, "H": H, "H2": H * H, "k1": kk, "k2": kk})
    if "k1" in out:
        gap = abs(value_float(out["k1"]) - value_float(out["k2"]))
        sc["e1_"] = sc["e2_"] = max(1.0, uv / n + (kk / gap if gap else math.inf))


__all__ = [
    "ALIASES",
    "CURVE",
    "MAX_ORDER",
    "SURFACE",
    "check",
    "columns",
    "derivative_order",
    "expand",
    "keys",
    "order_needed",
    "quantity_names",
    "scales",
    "values",
]
