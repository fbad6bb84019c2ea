r"""Exact oracles: values of points, derivatives of any order and the differential geometry of curves and
surfaces at chosen or random parameters, for other libraries' tests.

At every parameter (random test points, :func:`~symgeom.codegen.sampling.sample_points`, or chosen ones,
``at``) the oracle gives exact values as strings (``p/q``; over an algebraic field expressions such as
``3/5 + sqrt(2)/7``), irrational values as algebraic expressions (``-1/2*sqrt(3/7)``,
:mod:`symgeom.codegen.algebraic`), every value as a decimal correctly rounded to ``digits`` significant
digits, and its reference ``scale`` (the size of its terms: a float result r is right to the relative accuracy
rtol when |r - value| <= rtol scale; :mod:`symgeom.codegen.differential`). Quantities (and their columns):

* ``point`` (``x, y, z``); ``d1`` ... ``d8``: the partial derivatives of exactly that order w.r.t. the global
  parameters, directions sorted (``dt_x``, ``dttt_x``; ``du_x``, ``duv_x``, ``duuv_x``). Rational objects X/W by
  the Leibniz rule at the point, X^(a) = sum_{b <= a} C(a, b) P^(b) W^(a - b), from the exact derivatives of
  the homogeneous polynomials (their degree drops by one per derivative);
* curves: ``tangent``, ``principal_normal``, ``binormal`` (``frenet``: all three), ``kappa`` (signed in 2-D,
  unsigned in 3-D), ``torsion``; ``curvature``: ``kappa2`` = kappa^2 (exact) and ``kappa``;
* 3-D surfaces: ``normal`` (``nx``: S_u x S_v, unnormalized), ``unit_normal``, ``first_fundamental_form``
  (E, F, G), ``second_fundamental_form`` (L, M, N w.r.t. the unit normal; ``fundamental_forms``: both), ``K``,
  ``H`` (sign w.r.t. the unit normal), ``k1 >= k2`` (``principal_curvatures``), ``principal_directions``
  (``e1_x``, ``e2_x``, ...); ``curvature``: ``K``, ``H2`` = H^2 (exact) and ``H``.
  Elber 1992, eqs. (4.7)-(4.9), states K and H through the first and second fundamental forms.

**Sides.** On an interior breakpoint of a B-spline (a knot) a piecewise object has two one-sided values;
``side`` says which piece gives them (``left``: the limit from below, ``right``: from above, ``both``: one sample
each). Every sample carries its ``side``, one tag per parameter ("-" off the breakpoints).

Where a value is undefined (a weight zero: a point at infinity; |n| = 0 or |C'| = 0; an umbilic for the
principal directions) the column holds ``null`` and the sample's ``undefined`` names the reason.

>>> d = oracle(BezierCurve([[0, 0], [1, 3]]), at=[("1/2",)], quantities=["point", "tangent"])
>>> d["samples"][0]["values"]["y"], d["samples"][0]["values"]["tangent_y"]["algebraic"]
({'exact': '3/2', 'decimal': '1.5000000000000000e+00', 'scale': '1.58e+00'}, '3*sqrt(1/10)')
"""

from __future__ import annotations

import csv
import io as _io
import math
from collections.abc import Callable, Sequence
from itertools import product
from typing import Any

from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.codegen import differential
from symgeom.codegen.algebraic import value_float, value_json
from symgeom.codegen.constants import decimal_literal, double_to_fmpq, exact_string, to_double
from symgeom.codegen.kernel import Source, _local, source_of
from symgeom.codegen.quantities import coordinate_names
from symgeom.codegen.sampling import Sample, sample_points
from symgeom.errors import InputError
from symgeom.exact.coerce import to_rational
from symgeom.exact.field import FieldElement, Scalar, shrink

FORMAT = "symgeom-oracle/2"
QUANTITIES = differential.quantity_names()
SIDES = ("left", "right", "both")
MAX_CHOSEN = 100_000
"""At most this many chosen parameters (``at``)."""


def _counts(key: tuple[int, ...], k: int) -> tuple[int, ...]:
    return tuple(key.count(d) for d in range(k))


def _key(counts: Sequence[int]) -> tuple[int, ...]:
    return tuple(d for d, c in enumerate(counts) for _ in range(c))


def _below(key: tuple[int, ...], k: int) -> list[tuple[tuple[int, ...], tuple[int, ...], int]]:
    """(beta, alpha - beta, binomial(alpha, beta)) for every multi-index beta < alpha = ``key`` (beta != alpha)."""
    a = _counts(key, k)
    out = []
    for b in product(*[range(x + 1) for x in a]):
        if b != a:
            rest = tuple(x - y for x, y in zip(a, b))
            out.append((_key(b), _key(rest), math.prod(math.comb(x, y) for x, y in zip(a, b))))
    return out


class _Jets:
    """Exact derivatives of one Bezier piece (homogeneous coordinates as a polynomial object), and the sizes of
    their terms: sum_i B_i(s) |Q_i| over the control points Q_i of each derivative (floats)."""

    def __init__(self, form, box):
        self.box = box
        self.rational = form.rational
        net = form.control_net()
        self._d: dict = {(): BezierCurve(net) if form.k == 1 else BezierSurface(net)}
        self._abs: dict = {}

    def _form(self, key: tuple[int, ...]):
        if key not in self._d:
            self._d[key] = self._form(key[:-1]).derivative(key[-1])
        return self._d[key]

    def _factor(self, key: tuple[int, ...]) -> fmpq:
        return fmpq(1) / math.prod(self.box[d][1] - self.box[d][0] for d in key)

    def homogeneous(self, key: tuple[int, ...], local: Sequence[fmpq]) -> list[Scalar]:
        scale = self._factor(key)
        return [shrink(v * scale) for v in self._form(key).evaluate_exact(list(local))]

    def term_sizes(self, key: tuple[int, ...], local: Sequence[float]) -> tuple[float, float]:
        """(sum_i |d^key B_i(s)| |X_i|, sum_i |d^key B_i(s)| |w_i|) over the control points (w_i, X_i) of the
        piece: the size of the terms a float evaluation of the derivative ``key`` adds up (polynomial: w = 0)."""
        if not self._abs:
            form = self._d[()]
            w0 = 1 if self.rational else 0
            self._abs["net"] = [
                (i, math.sqrt(sum(value_float(c) ** 2 for c in p[w0:])), abs(value_float(p[0])) * w0)
                for i, p in _flat(form.control_net(), form.k)
            ]
            self._abs["degrees"] = form.degrees
        try:
            f = float(self._factor(key))
            orders = [key.count(d) for d in range(len(local))]
            basis = [_bernstein_derivatives(n, a, s) for n, a, s in zip(self._abs["degrees"], orders, local)]
            sx = sw = 0.0
            for i, x, w in self._abs["net"]:
                b = math.prod(basis[d][j] for d, j in enumerate(i))
                sx += b * x
                sw += b * w
            return f * sx, f * sw
        except OverflowError:  # parameters far outside the domain (eval extrapolates Bezier objects)
            return math.inf, math.inf


def _bernstein_derivatives(n: int, a: int, s: float) -> list[float]:
    """|d^a/ds^a B_{i,n}(s)| for i = 0..n: n!/(n-a)! sum_j (-1)^(a-j) C(a, j) B_{i-j,n-a}(s), in absolute value."""
    if a > n:
        return [0.0] * (n + 1)
    m = n - a
    low = [math.comb(m, i) * s**i * (1 - s) ** (m - i) for i in range(m + 1)]
    c = math.factorial(n) // math.factorial(m)
    return [
        abs(c * sum((-1) ** (a - j) * math.comb(a, j) * low[i - j] for j in range(a + 1) if 0 <= i - j <= m))
        for i in range(n + 1)
    ]


def _flat(net: Any, k: int, prefix: tuple[int, ...] = ()) -> list[tuple[tuple[int, ...], list]]:
    if len(prefix) == k:
        return [(prefix, net)]
    return [item for j, sub in enumerate(net) for item in _flat(sub, k, (*prefix, j))]


def _quotient(X: dict, W: dict, keys, k: int, at_zero: str) -> dict:
    """The derivatives of X / W at ``keys`` (sorted by order) from those of X and W (scalars), by the Leibniz
    rule X^(a) = sum_{b <= a} C(a, b) P^(b) W^(a - b)."""
    if W[()] == 0:
        raise InputError(at_zero)
    P: dict = {}
    for key in keys:
        v = X[key]
        for b, rest, c in _below(key, k):
            v = v - c * P[b] * W[rest]
        P[key] = shrink(v / W[()])
    return P


def _columns_of(parts: list[dict], keys) -> dict:
    return {key: [p[key] for p in parts] for key in keys}


def _cartesian(jets: _Jets, local: Sequence[fmpq], keys, k: int) -> tuple[dict, dict[tuple[int, ...], float]]:
    """{derivative multi-index: Cartesian values} at ``keys``, and {multi-index: size of its terms}."""
    H = {key: jets.homogeneous(key, local) for key in keys}
    lf = [to_double(x) for x in local]
    sizes = {key: jets.term_sizes(key, lf) for key in keys}
    if not jets.rational:
        return H, {key: sx for key, (sx, _sw) in sizes.items()}
    W = {key: h[0] for key, h in H.items()}
    at_zero = "the weight vanishes: the point is at infinity"
    P = _columns_of(
        [_quotient({key: h[c] for key, h in H.items()}, W, keys, k, at_zero) for c in range(1, len(H[()]))], keys
    )
    w0 = abs(value_float(W[()]))
    S: dict[tuple[int, ...], float] = {}
    for key in keys:
        S[key] = (sizes[key][0] + sum(c * S[b] * sizes[rest][1] for b, rest, c in _below(key, k))) / w0
    return P, S


def _expression_derivatives(expr, point, keys, k: int) -> dict:
    """Exact partial derivatives of every component n/d, by the quotient rule at the point."""
    xs = [fmpq(x) for x in point]

    def D(P, key):
        for d in key:
            P = P.derivative(d)
        return P(*xs)

    parts = [
        _quotient(
            {key: D(n, key) for key in keys},
            {key: D(d, key) for key in keys},
            keys,
            k,
            "the expression has a pole here",
        )
        for n, d in expr.fractions
    ]
    return _columns_of(parts, keys)


def _out_names(source: Source) -> tuple[str, ...]:
    return source.obj.names if source.kind == "expression" else coordinate_names(source.dimension)


def columns(source: Source, quantities: Sequence[str]) -> list[tuple[str, str, str]]:
    """(name, quantity, kind) of every value column: kind "exact" (always an exact value of the object's field)
    or "algebraic" (exact where the value is in that field, an algebraic expression elsewhere)."""
    cols: list[tuple[str, str, str]] = []
    for q in quantities:
        for name, kind in differential.columns(q, source.k, _out_names(source), source.inputs):
            if name not in [c[0] for c in cols]:
                cols.append((name, q, kind))
    return cols


def _check(source: Source, quantities: Sequence[str]) -> None:
    for q in quantities:
        differential.check(q, source.k, source.dimension, source.kind == "expression")
        if q != "point" and differential.derivative_order(q) is None:
            source.check_regular("normal" if q in differential.SURFACE else "curvature")


def _side_tag(x: fmpq, bps: Sequence[fmpq], side: str) -> str:
    return side if x in bps else "-"


def _sided(point: tuple[fmpq, ...], bps: Sequence[Sequence[fmpq]], side: str) -> list[tuple[str, ...]]:
    """The side tags of the samples at ``point``: one per parameter, "-" off the interior breakpoints; every
    combination for ``side="both"``."""
    if side != "both":
        return [tuple(_side_tag(x, b, side) for x, b in zip(point, bps))]
    return list(product(*[("left", "right") if x in b else ("-",) for x, b in zip(point, bps)]))


def _chosen(source: Source, at: Sequence[Sequence[Any]], what: str, extrapolate: bool = False) -> list[Sample]:
    """The chosen parameters as samples (kind "chosen"), checked: k exact coordinates inside the domain (or
    anywhere for a single Bezier piece with ``extrapolate``)."""
    if len(at) > MAX_CHOSEN:
        raise InputError(f"{what}: at most {MAX_CHOSEN} parameters")
    out = []
    for i, p in enumerate(at):
        p = (p,) if not isinstance(p, (list, tuple)) else tuple(p)
        if len(p) != source.k:
            names = " ".join(source.inputs)
            raise InputError(f"{what}: parameter {i + 1} has {len(p)} coordinates; give {source.k} ({names})")
        xs = tuple(x if isinstance(x, FieldElement) else to_rational(x, f"{what}: parameter {i + 1}") for x in p)
        if any(isinstance(x, FieldElement) and (x.free_params or not x.field.is_real) for x in xs):
            raise InputError(f"{what}: parameter {i + 1} is not a real number")
        for x, (a, b), name in zip(xs, source.domain, source.inputs):
            if not (a <= x <= b or (extrapolate and len(source.pieces) == 1)):
                raise InputError(f"{what}: {name} = {x} is outside the domain [{a}, {b}]")
        out.append(Sample(xs, "chosen"))
    return out


def oracle(
    obj: Any,
    points: int = 64,
    seed: int = 0,
    digits: int = 17,
    quantities: Sequence[str] = ("point",),
    on_point: Callable[[], None] | None = None,
    at: Sequence[Sequence[Any]] | None = None,
    side: str = "right",
    what: str = "at",
    extrapolate: bool = False,
) -> dict:
    """The oracle data (JSON-ready dict, format ``symgeom-oracle/2``; see the module docstring).

    ``at``: chosen parameters (exact; tuples of k coordinates) instead of ``points`` random test points;
    ``side``: on an interior breakpoint the value of the piece on the ``left`` or ``right`` (or ``both``: one
    sample per side); ``on_point`` is called after each parameter (progress); ``what`` names ``at`` in errors;
    ``extrapolate``: chosen parameters of a Bezier object may lie outside [0, 1] (its polynomial extension).
    """
    source = source_of(obj)
    if side not in SIDES:
        raise InputError(f"side must be one of {', '.join(SIDES)}, got {side!r}")
    quantities = differential.expand(quantities)
    if not quantities:
        raise InputError("ask for at least one quantity")
    _check(source, quantities)
    cols = columns(source, quantities)
    if at is not None:
        samples = _chosen(source, at, what, extrapolate)
    else:
        samples = sample_points(source.domain, points, seed, source.breakpoints)
    jets: dict = {}
    keys = differential.keys(source.k, differential.order_needed(quantities))
    rows = []
    for s in samples:
        for sides in _sided(s.point, source.breakpoints, side):
            row: dict[str, Any] = {
                "kind": s.kind,
                "side": list(sides),
                "parameters": {
                    "exact": [exact_string(x) for x in s.point],
                    "double": [decimal_literal(to_double(x)) for x in s.point],
                    "is_double": [double_to_fmpq(to_double(x)) == x for x in s.point],
                },
                "values": {},
            }
            try:
                vals, sizes, undefined = _values(source, s.point, sides, quantities, keys, jets)
            except InputError as err:
                vals, sizes, undefined = {}, {}, [str(err)]
            for name, _q, _kind in cols:
                v = vals.get(name)
                row["values"][name] = (
                    None if v is None else {**value_json(v, digits), "scale": f"{sizes.get(name, 0.0):.2e}"}
                )
            if undefined:
                row["undefined"] = "; ".join(undefined)
            rows.append(row)
        if on_point is not None:
            on_point()
    return {
        "format": FORMAT,
        "object": source.description,
        "parameters": list(source.inputs),
        "domain": [[str(a), str(b)] for a, b in source.domain],
        "breakpoints": [[str(x) for x in b] for b in source.breakpoints],
        "seed": None if at is not None else seed,
        "side": side,
        "digits": digits,
        "points": len(rows),
        "quantities": quantities,
        "columns": [{"name": n, "quantity": q, "values": kind} for n, q, kind in cols],
        "samples": rows,
    }


def _piece(source: Source, point, sides) -> tuple[int, ...]:
    return tuple(
        sum(1 for b in bps if (x > b if t == "left" else x >= b)) for x, bps, t in zip(point, source.breakpoints, sides)
    )


def _values(source: Source, point, sides, quantities, keys, jets) -> tuple[dict, dict, list[str]]:
    """({column: value}, {column: scale}, reasons of undefined values) at one parameter and side."""
    k = source.k
    if source.kind == "expression":
        P = _expression_derivatives(source.obj, point, keys, k)
        S = {key: math.sqrt(sum(value_float(c) ** 2 for c in v)) for key, v in P.items()}
    else:
        idx = _piece(source, point, sides)
        sp = next(p for p in source.pieces if p.index == idx)
        if idx not in jets:
            jets[idx] = _Jets(sp.bezier, sp.box)
        P, S = _cartesian(jets[idx], _local(point, sp.box), keys, k)
    names = _out_names(source)
    out: dict[str, Any] = {}
    sizes: dict[str, float] = {}
    for key in keys:
        for c, v in zip(names, P[key]):
            name = f"d{''.join(source.inputs[i] for i in key)}_{c}" if key else c
            out[name] = v
            sizes[name] = max(S[key], abs(value_float(v)))
    derived, why = differential.values(P, k, source.dimension, quantities)
    out.update(derived)
    try:
        sizes.update(differential.scales(P, S, k, derived))
    except OverflowError:  # beyond the doubles
        sizes.update(dict.fromkeys(derived, math.inf))
    return out, sizes, why


def to_csv(data: dict) -> str:
    """One row per sample: kind, the side tags, the parameters as doubles and exact, then for every column its
    exact value (or algebraic expression), decimal and scale."""
    buf = _io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    params = data["parameters"]
    header = ["kind", *[f"side_{p}" for p in params], *params, *[f"{p}_exact" for p in params]]
    names = [c["name"] for c in data["columns"]]
    for name in names:
        header += [name, f"{name}_decimal", f"{name}_scale"]
    w.writerow(header)
    for s in data["samples"]:
        row = [s["kind"], *s["side"], *s["parameters"]["double"], *s["parameters"]["exact"]]
        for name in names:
            v = s["values"].get(name)
            row += ["", "", ""] if v is None else [v.get("exact", v.get("algebraic")), v["decimal"], v["scale"]]
        w.writerow(row)
    return buf.getvalue()


__all__ = ["FORMAT", "QUANTITIES", "SIDES", "columns", "oracle", "to_csv"]
