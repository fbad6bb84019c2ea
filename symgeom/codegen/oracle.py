r"""Exact oracles: parameter values and exact values of points, derivatives and curvatures, for other
libraries' tests.

At every test point (:func:`~symgeom.codegen.sampling.sample_points`) the oracle gives exact values as strings
(``p/q``; algebraic numbers as sympy expressions such as ``3/5 + sqrt(2)/7``) and as decimals correctly rounded
to ``digits`` significant digits. Quantities:

* ``point``: the Cartesian point (``x, y, z``);
* ``d1``, ``d2``: first and second partial derivatives with respect to the global parameters (``du_x``,
  ``dv_x``, ``duu_x``, ``duv_x``, ``dvv_x``; curves ``dt_x``, ``dtt_x``). Rational objects X/W by the Leibniz
  rule at the point: P_u = (X_u - P W_u)/W, P_uu = (X_uu - 2 P_u W_u - P W_uu)/W,
  P_uv = (X_uv - P_u W_v - P_v W_u - P W_uv)/W, from the exact derivatives of the homogeneous polynomials;
* ``normal`` (3-D surfaces): the unnormalized normal n = S_u x S_v (``nx, ny, nz``);
* ``curvature``: surfaces (3-D) the Gaussian curvature K = (L N - M^2)/|n|^4 (exact, ``K``), the mean
  curvature H = (L G - 2 M F + N E)/(2 |n|^3) with respect to the unit normal n/|n| (decimal ``H``; exact
  ``H2`` = H^2), where E, F, G = S_u.S_u, S_u.S_v, S_v.S_v and L, M, N = S_uu.n, S_uv.n, S_vv.n; curves the
  curvature kappa = |C' x C''|/|C'|^3 (3-D; ``kappa`` decimal, ``kappa2`` exact) or the signed curvature
  (x'y'' - y'x'')/|C'|^3 (2-D). Elber 1992, eq. (4.7)-(4.9), states K and H through the first and second
  fundamental forms; the sign of H depends on the orientation of n (here S_u x S_v).

Where a value is undefined (a weight zero: a point at infinity; |n| = 0 or |C'| = 0: no curvature) the
column holds ``null`` and the sample's ``undefined`` names the reason.

>>> oracle(BezierCurve([[0, 0], [1, 3]]), 2)["samples"][1]["values"]["y"]
{'exact': '3', 'decimal': '3.0000000000000000e+00'}
"""

from __future__ import annotations

import csv
import io as _io
import math
from collections.abc import Callable, Sequence
from typing import Any

from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.codegen.constants import decimal_literal, decimal_string, enclosure, exact_string
from symgeom.codegen.kernel import Source, _local, source_of
from symgeom.codegen.quantities import coordinate_names
from symgeom.codegen.sampling import sample_points
from symgeom.errors import InputError
from symgeom.exact.field import Scalar, shrink
from symgeom.exact.vectors import cross, dot
from symgeom.exact.vectors import sign as sign_of

FORMAT = "symgeom-oracle/1"
QUANTITIES = ("point", "d1", "d2", "normal", "curvature")


class _Jets:
    """Exact derivatives of one Bezier piece (homogeneous coordinates as a polynomial object)."""

    def __init__(self, form, box):
        self.box = box
        self.rational = form.rational
        net = form.control_net()
        self._d: dict = {(): BezierCurve(net) if form.k == 1 else BezierSurface(net)}

    def _form(self, key: tuple[int, ...]):
        if key not in self._d:
            self._d[key] = self._form(key[:-1]).derivative(key[-1])
        return self._d[key]

    def homogeneous(self, key: tuple[int, ...], local: Sequence[fmpq]) -> list[Scalar]:
        scale = fmpq(1) / math.prod(self.box[d][1] - self.box[d][0] for d in key)
        return [shrink(v * scale) for v in self._form(key).evaluate_exact(list(local))]


def _keys(k: int, order: int) -> list[tuple[int, ...]]:
    """The derivative multi-indices (sorted directions) up to ``order`` <= 2: (), (d,), (d, e) with d <= e."""
    one = [(d,) for d in range(k)] if order >= 1 else []
    two = [(d, e) for d in range(k) for e in range(d, k)] if order >= 2 else []
    return [(), *one, *two]


def _quotient(X: dict, W: dict, keys, at_zero: str) -> dict:
    """The derivatives of X / W at ``keys`` from those of X and W (scalars), by the Leibniz rule."""
    if W[()] == 0:
        raise InputError(at_zero)
    P: dict = {}
    for key in keys:
        v = X[key]
        if len(key) == 1:
            v = v - P[()] * W[key]
        elif len(key) == 2:
            d, e = key
            v = v - P[(d,)] * W[(e,)] - P[(e,)] * W[(d,)] - P[()] * W[key]
        P[key] = shrink(v / W[()])
    return P


def _columns_of(parts: list[dict], keys) -> dict:
    return {key: [p[key] for p in parts] for key in keys}


def _cartesian(jets: _Jets, local: Sequence[fmpq], keys) -> dict[tuple[int, ...], list[Scalar]]:
    """{derivative multi-index: Cartesian values} at ``keys``."""
    H = {key: jets.homogeneous(key, local) for key in keys}
    if not jets.rational:
        return H
    W = {key: h[0] for key, h in H.items()}
    at_zero = "the weight vanishes: the point is at infinity"
    return _columns_of(
        [_quotient({key: h[c] for key, h in H.items()}, W, keys, at_zero) for c in range(1, len(H[()]))], keys
    )


def _expression_derivatives(expr, point, keys) -> dict:
    """Exact partial derivatives of every component n/d, by the quotient rule at the point."""
    xs = [fmpq(x) for x in point]

    def D(P, key):
        for d in key:
            P = P.derivative(d)
        return P(*xs)

    parts = [
        _quotient(
            {key: D(n, key) for key in keys}, {key: D(d, key) for key in keys}, keys, "the expression has a pole here"
        )
        for n, d in expr.fractions
    ]
    return _columns_of(parts, keys)


def _out_names(source: Source) -> tuple[str, ...]:
    return source.obj.names if source.kind == "expression" else coordinate_names(source.dimension)


def _derivative_names(source: Source, order: int) -> list[tuple[tuple[int, ...], str]]:
    """(multi-index, its name such as ``u``, ``uv`` or ``tt``) of the derivatives of exactly ``order``."""
    pn = source.inputs
    return [(key, "".join(pn[i] for i in key)) for key in _keys(source.k, order) if len(key) == order]


def columns(source: Source, quantities: Sequence[str]) -> list[tuple[str, str]]:
    """(name, kind) of every value column: kind "exact" (exact + decimal) or "decimal" (irrational values)."""
    cols: list[tuple[str, str]] = []
    for q in quantities:
        if q == "point":
            cols += [(c, "exact") for c in _out_names(source)]
        elif q in ("d1", "d2"):
            names = _derivative_names(source, int(q[1]))
            cols += [(f"d{p}_{c}", "exact") for _key, p in names for c in _out_names(source)]
        elif q == "normal":
            cols += [("nx", "exact"), ("ny", "exact"), ("nz", "exact")]
        elif q == "curvature":
            surface = [("K", "exact"), ("H2", "exact"), ("H", "decimal")]
            cols += surface if source.k == 2 else [("kappa2", "exact"), ("kappa", "decimal")]
    return cols


def _check(source: Source, quantities: Sequence[str]) -> None:
    for q in quantities:
        source.check_regular(q)
        if q not in QUANTITIES:
            raise InputError(f"unknown oracle quantity {q!r}; available: {', '.join(QUANTITIES)}")
        if source.kind == "expression" and q not in ("point", "d1", "d2"):
            raise InputError(f"expression inputs have the oracle quantities point, d1, d2 (not {q})")
        if q == "normal" and not (source.k == 2 and source.dimension == 3):
            raise InputError("the normal is defined for 3-D surfaces")
        if q == "curvature":
            if source.k == 2 and source.dimension != 3:
                raise InputError("surface curvature needs a 3-D surface")
            if source.k == 1 and source.dimension not in (2, 3):
                raise InputError("curve curvature needs a 2-D or 3-D curve")


def oracle(
    obj: Any,
    points: int = 64,
    seed: int = 0,
    digits: int = 17,
    quantities: Sequence[str] = ("point",),
    on_point: Callable[[], None] | None = None,
) -> dict:
    """The oracle data (JSON-ready dict, format ``symgeom-oracle/1``; see the module docstring); ``on_point`` is
    called after each point (progress)."""
    source = source_of(obj)
    quantities = list(dict.fromkeys(quantities))
    if not quantities:
        raise InputError("ask for at least one quantity")
    _check(source, quantities)
    cols = columns(source, quantities)
    samples = sample_points(source.domain, points, seed, source.breakpoints)
    jets: dict = {}
    keys = _keys(source.k, max({"d1": 1, "normal": 1, "d2": 2, "curvature": 2}.get(q, 0) for q in quantities))
    rows = []
    for s in samples:
        row: dict[str, Any] = {
            "kind": s.kind,
            "parameters": {
                "exact": [exact_string(x) for x in s.point],
                "double": [decimal_literal(float(x)) for x in s.point],
            },
            "values": {},
        }
        try:
            vals = _values(source, s.point, quantities, keys, jets)
            undefined = vals.pop("_undefined", None)
        except InputError as err:
            vals, undefined = {}, str(err)
        for name, kind in cols:
            v = vals.get(name)
            exact = {"exact": exact_string(v)} if kind == "exact" and v is not None else {}
            row["values"][name] = None if v is None else {**exact, "decimal": decimal_string(v, digits)}
        if undefined:
            row["undefined"] = undefined
        rows.append(row)
        if on_point is not None:
            on_point()
    return {
        "format": FORMAT,
        "object": source.description,
        "parameters": list(source.inputs),
        "domain": [[str(a), str(b)] for a, b in source.domain],
        "breakpoints": [[str(x) for x in b] for b in source.breakpoints],
        "seed": seed,
        "digits": digits,
        "points": len(rows),
        "quantities": quantities,
        "columns": [
            {"name": n, "values": "exact and decimal" if k == "exact" else "decimal (irrational)"} for n, k in cols
        ],
        "samples": rows,
    }


def _values(source: Source, point, quantities, keys, jets) -> dict:
    if source.kind == "expression":
        P = _expression_derivatives(source.obj, point, keys)
    else:
        idx = tuple(sum(1 for b in bps if x >= b) for x, bps in zip(point, source.breakpoints))
        sp = next(p for p in source.pieces if p.index == idx)
        if idx not in jets:
            jets[idx] = _Jets(sp.bezier, sp.box)
        P = _cartesian(jets[idx], _local(point, sp.box), keys)
    names = _out_names(source)
    out: dict[str, Any] = dict(zip(names, P[()])) if "point" in quantities else {}
    for q in ("d1", "d2"):
        if q in quantities:
            for key, p in _derivative_names(source, int(q[1])):
                out.update({f"d{p}_{c}": v for c, v in zip(names, P[key])})
    if source.kind == "expression":
        return out
    if "normal" in quantities or ("curvature" in quantities and source.k == 2):
        n = cross(P[(0,)], P[(1,)])
        if "normal" in quantities:
            out.update({"nx": n[0], "ny": n[1], "nz": n[2]})
    if "curvature" in quantities:
        if source.k == 2:
            nn = dot(n, n)
            if nn == 0:
                out["_undefined"] = "the surface is singular here (S_u x S_v = 0): no curvature"
            else:
                E, F, G = dot(P[(0,)], P[(0,)]), dot(P[(0,)], P[(1,)]), dot(P[(1,)], P[(1,)])
                L, M, N = dot(P[(0, 0)], n), dot(P[(0, 1)], n), dot(P[(1, 1)], n)
                out["K"] = shrink((L * N - M * M) / (nn * nn))
                h = shrink(L * G - 2 * M * F + N * E)
                out["H2"] = H2 = shrink(h * h / (4 * nn * nn * nn))
                out["H"] = _signed_sqrt(sign_of(h), H2)
        else:
            d1, d2 = P[(0,)], P[(0, 0)]
            s2 = dot(d1, d1)
            if s2 == 0:
                out["_undefined"] = "the curve is singular here (C' = 0): no curvature"
            elif source.dimension == 2:
                w = shrink(d1[0] * d2[1] - d1[1] * d2[0])
                out["kappa2"] = k2 = shrink(w * w / (s2 * s2 * s2))
                out["kappa"] = _signed_sqrt(sign_of(w), k2)
            else:
                c = cross(d1, d2)
                out["kappa2"] = k2 = shrink(dot(c, c) / (s2 * s2 * s2))
                out["kappa"] = _signed_sqrt(1, k2)
    return out


def _signed_sqrt(sign: int, square: Scalar):
    """sign * sqrt(square) as a function prec -> arb (for correctly rounded decimals), or 0."""
    if sign_of(square) == 0 or sign == 0:
        return fmpq(0)
    return lambda prec: enclosure(square, prec).sqrt() * sign  # sign = +-1: exact


def to_csv(data: dict) -> str:
    """One row per sample: kind, the parameters as doubles and exact, then every column (exact, decimal)."""
    buf = _io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    params = data["parameters"]
    header = ["kind", *params, *[f"{p}_exact" for p in params]]
    cols = [(c["name"], c["values"].startswith("exact")) for c in data["columns"]]
    for name, ex in cols:
        header += [name, f"{name}_decimal"] if ex else [f"{name}_decimal"]
    w.writerow(header)
    for s in data["samples"]:
        row = [s["kind"], *s["parameters"]["double"], *s["parameters"]["exact"]]
        for name, ex in cols:
            v = s["values"].get(name)
            row += [""] * (1 + ex) if v is None else [v["exact"], v["decimal"]] if ex else [v["decimal"]]
        w.writerow(row)
    return buf.getvalue()


__all__ = ["FORMAT", "QUANTITIES", "columns", "oracle", "to_csv"]
