r"""Exact oracles: parameter values and exact values of points, derivatives and curvatures, for other
libraries' tests.

At every test point (:func:`symgeom.codegen.sampling.sample_points`: corners, breakpoint neighbours, boundary,
random dyadic points, all exact doubles) the oracle gives exact values as strings (``p/q``; algebraic numbers
as sympy expressions such as ``3/5 + sqrt(2)/7``) and as decimals correctly rounded to ``digits`` significant
digits. Quantities:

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
"""

from __future__ import annotations

import csv
import io as _io
from collections.abc import Sequence
from typing import Any

from flint import arb, fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.codegen.constants import decimal_literal, decimal_string, enclosure, exact_string
from symgeom.codegen.kernel import Source, source_of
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
        self.k = form.k
        self.box = box
        self.rational = form.rational
        net = form.control_net()
        self.H = BezierCurve(net) if self.k == 1 else BezierSurface(net)
        self._d: dict = {}

    def _form(self, key: tuple[int, ...]):
        if key not in self._d:
            if not key:
                self._d[key] = self.H
            else:
                self._d[key] = self._form(key[:-1]).derivative(key[-1])
        return self._d[key]

    def homogeneous(self, key: tuple[int, ...], local: Sequence[fmpq]) -> list[Scalar]:
        vals = self._form(key).evaluate_exact(list(local))
        scale = fmpq(1)
        for d in key:
            a, b = self.box[d]
            scale /= b - a
        return [shrink(v * scale) for v in vals]


def _cartesian(jets: _Jets, local: Sequence[fmpq], order: int) -> dict[tuple[int, ...], list[Scalar]]:
    """{derivative multi-index (sorted directions): Cartesian values} up to ``order``."""
    k = jets.k
    keys = [()]
    if order >= 1:
        keys += [(d,) for d in range(k)]
    if order >= 2:
        keys += [(d, e) for d in range(k) for e in range(d, k)]
    H = {key: jets.homogeneous(key, local) for key in keys}
    if not jets.rational:
        return H
    w = {key: H[key][0] for key in keys}
    X = {key: H[key][1:] for key in keys}
    if w[()] == 0:
        raise InputError("the weight vanishes: the point is at infinity")
    P: dict = {(): [shrink(x / w[()]) for x in X[()]]}
    for key in keys[1:]:
        if len(key) == 1:
            (d,) = key
            P[key] = [shrink((x - p * w[key]) / w[()]) for x, p in zip(X[key], P[()])]
        else:
            d, e = key
            P[key] = [
                shrink((x - pd * w[(e,)] - pe * w[(d,)] - p * w[key]) / w[()])
                for x, pd, pe, p in zip(X[key], P[(d,)], P[(e,)], P[()])
            ]
    return P


def _names(source: Source) -> tuple[str, ...]:
    dim = source.dimension
    return ("x", "y", "z")[:dim] if dim <= 3 else tuple(f"c{i}" for i in range(dim))


def columns(source: Source, quantities: Sequence[str]) -> list[tuple[str, str]]:
    """(name, kind) of every value column: kind "exact" (exact + decimal) or "decimal" (irrational values)."""
    comp = _names(source)
    pn = tuple(source.obj.variables) if source.kind == "expression" else (("t",) if source.k == 1 else ("u", "v"))
    cols: list[tuple[str, str]] = []
    for q in quantities:
        if q == "point":
            cols += [(c, "exact") for c in (comp if source.kind != "expression" else source.obj.names)]
        elif q == "d1":
            cols += [(f"d{p}_{c}", "exact") for p in pn for c in _out_names(source)]
        elif q == "d2":
            pairs = [pn[i] + pn[j] for i in range(len(pn)) for j in range(i, len(pn))]
            cols += [(f"d{p}_{c}", "exact") for p in pairs for c in _out_names(source)]
        elif q == "normal":
            cols += [("nx", "exact"), ("ny", "exact"), ("nz", "exact")]
        elif q == "curvature":
            if source.k == 2:
                cols += [("K", "exact"), ("H2", "exact"), ("H", "decimal")]
            else:
                cols += [("kappa2", "exact"), ("kappa", "decimal")]
    return cols


def _out_names(source: Source) -> tuple[str, ...]:
    return source.obj.names if source.kind == "expression" else _names(source)


def _check(source: Source, quantities: Sequence[str]) -> None:
    for q in quantities:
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


def _expression_derivatives(expr, point, order: int) -> dict:
    """Exact partial derivatives (up to order 2) of every component n/d, by the quotient rule at the point:
    f_i = (n_i - f d_i)/d, f_ij = (n_ij - f_i d_j - f_j d_i - f d_ij)/d."""
    xs = [fmpq(x) for x in point]
    k = len(expr.variables)
    out: dict = {}

    def D(P, key):
        for d in key:
            P = P.derivative(d)
        return P(*xs)

    for num, den in expr.fractions:
        dv = den(*xs)
        if dv == 0:
            raise InputError("the expression has a pole here")
        f = {(): num(*xs) / dv}
        if order >= 1:
            for d in range(k):
                f[(d,)] = (D(num, (d,)) - f[()] * D(den, (d,))) / dv
        if order >= 2:
            for d in range(k):
                for e in range(d, k):
                    f[(d, e)] = (
                        D(num, (d, e)) - f[(d,)] * D(den, (e,)) - f[(e,)] * D(den, (d,)) - f[()] * D(den, (d, e))
                    ) / dv
        for key, v in f.items():
            out.setdefault(key, []).append(v)
    return out


def oracle(
    obj: Any,
    points: int = 64,
    seed: int = 0,
    digits: int = 17,
    quantities: Sequence[str] = ("point",),
) -> dict:
    """The oracle data (JSON-ready dict, format ``symgeom-oracle/1``; see the module docstring)."""
    source = source_of(obj)
    quantities = list(dict.fromkeys(quantities))
    if not quantities:
        raise InputError("ask for at least one quantity")
    _check(source, quantities)
    cols = columns(source, quantities)
    samples = sample_points(source.domain, points, seed, source.breakpoints)
    pnames = list(source.obj.variables) if source.kind == "expression" else (["t"] if source.k == 1 else ["u", "v"])
    jets: dict = {}
    order = (
        2
        if ("d2" in quantities or "curvature" in quantities)
        else (1 if ("d1" in quantities or "normal" in quantities) else 0)
    )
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
            vals = _values(source, s.point, quantities, order, jets)
            undefined = vals.pop("_undefined", None)
        except InputError as err:
            vals, undefined = {}, str(err)
        for name, kind in cols:
            v = vals.get(name)
            if v is None:
                row["values"][name] = None
            elif kind == "exact":
                row["values"][name] = {"exact": exact_string(v), "decimal": decimal_string(v, digits)}
            else:
                row["values"][name] = {"decimal": decimal_string(v, digits)}
        if undefined:
            row["undefined"] = undefined
        rows.append(row)
    return {
        "format": FORMAT,
        "object": source.description,
        "parameters": pnames,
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


def _values(source: Source, point, quantities, order, jets) -> dict:
    out: dict[str, Any] = {}
    if source.kind == "expression":
        f = _expression_derivatives(source.obj, point, order)
        names = source.obj.names
        if "point" in quantities:
            out.update({n: v for n, v in zip(names, f[()])})
        pn = source.obj.variables
        keymap = {(d,): pn[d] for d in range(len(pn))}
        keymap.update({(d, e): pn[d] + pn[e] for d in range(len(pn)) for e in range(d, len(pn))})
        for q, keys in (("d1", [k for k in keymap if len(k) == 1]), ("d2", [k for k in keymap if len(k) == 2])):
            if q in quantities:
                for key in keys:
                    out.update({f"d{keymap[key]}_{n}": v for n, v in zip(names, f[key])})
        return out
    from symgeom.codegen.kernel import _local

    idx = tuple(sum(1 for b in bps if x >= b) for x, bps in zip(point, source.breakpoints))
    sp = next(p for p in source.pieces if p.index == idx)
    if idx not in jets:
        jets[idx] = _Jets(sp.bezier, sp.box)
    P = _cartesian(jets[idx], _local(point, sp.box), order)
    comp = _names(source)
    pn = ("t",) if source.k == 1 else ("u", "v")
    if "point" in quantities:
        out.update(dict(zip(comp, P[()])))
    if "d1" in quantities:
        for d in range(source.k):
            out.update({f"d{pn[d]}_{c}": v for c, v in zip(comp, P[(d,)])})
    if "d2" in quantities:
        for d in range(source.k):
            for e in range(d, source.k):
                out.update({f"d{pn[d]}{pn[e]}_{c}": v for c, v in zip(comp, P[(d, e)])})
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
                H2 = shrink(h * h / (4 * nn * nn * nn))
                out["H2"] = H2
                out["H"] = _signed_sqrt(sign_of(h), H2)
        else:
            d1, d2 = P[(0,)], P[(0, 0)]
            s2 = dot(d1, d1)
            if s2 == 0:
                out["_undefined"] = "the curve is singular here (C' = 0): no curvature"
            elif source.dimension == 2:
                w = shrink(d1[0] * d2[1] - d1[1] * d2[0])
                k2 = shrink(w * w / (s2 * s2 * s2))
                out["kappa2"] = k2
                out["kappa"] = _signed_sqrt(sign_of(w), k2)
            else:
                c = cross(d1, d2)
                k2 = shrink(dot(c, c) / (s2 * s2 * s2))
                out["kappa2"] = k2
                out["kappa"] = _signed_sqrt(1, k2)
    return out


def _signed_sqrt(sign: int, square: Scalar):
    """sign * sqrt(square) as a function prec -> arb (for correctly rounded decimals), or 0."""
    if sign_of(square) == 0 or sign == 0:
        return fmpq(0)

    def ball(prec: int) -> arb:
        b = enclosure(square, prec).sqrt()
        return b if sign > 0 else -b

    return ball


def to_csv(data: dict) -> str:
    """One row per sample: kind, the parameters as doubles and exact, then every column (exact, decimal)."""
    buf = _io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    params = data["parameters"]
    header = ["kind", *params, *[f"{p}_exact" for p in params]]
    names = []
    for c in data["columns"]:
        if c["values"].startswith("exact"):
            header += [c["name"], f"{c['name']}_decimal"]
        else:
            header += [f"{c['name']}_decimal"]
        names.append(c)
    w.writerow(header)
    for s in data["samples"]:
        row = [s["kind"], *s["parameters"]["double"], *s["parameters"]["exact"]]
        for c in names:
            v = s["values"].get(c["name"])
            if c["values"].startswith("exact"):
                row += ["", ""] if v is None else [v["exact"], v["decimal"]]
            else:
                row += [""] if v is None else [v["decimal"]]
        w.writerow(row)
    return buf.getvalue()


__all__ = ["FORMAT", "QUANTITIES", "columns", "oracle", "to_csv"]
