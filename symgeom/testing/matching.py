"""Compare a float result of another library with one sample of symgeom's exact oracle.

A sample (format ``symgeom-oracle/2``, :mod:`symgeom.codegen.oracle`) holds, per column, the exact value
(``"exact": "p/q"``, or ``"algebraic"`` when it is irrational), its correctly rounded ``"decimal"`` and a
reference ``"scale"`` (the size of the value's terms, at least its absolute value); a column is ``null`` where
the value is undefined and the sample's ``"undefined"`` says why. A float result r of column c is correct to
relative accuracy rtol when

    |r - exact| <= rtol * scale

(computed exactly: the double r and the scale are read as the rationals they denote). For an irrational value
the decimal stands for the exact value, and half a unit of its last digit is added to the allowance.

:func:`assert_matches_oracle` raises :class:`AssertionError` naming every failing column, the parameter, the
side, the exact value, the peer's value and the relative error against the scale; :func:`relative_errors`
returns the errors instead, and :class:`ErrorTable` keeps their maxima over a test run.

>>> sample = {"parameters": {"exact": ["1/2"]}, "side": ["-"],
...           "values": {"x": {"exact": "1/3", "decimal": "3.3333333333333333e-01", "scale": "1.00e+00"}}}
>>> assert_matches_oracle(1 / 3, sample, rtol=1e-15, columns=["x"])
>>> relative_errors([0.3333], sample, columns=["x"])
{'x': 3.33...e-05}
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

DEFAULT_RTOL = 1e-12
"""The default relative accuracy (against the scale) of :func:`assert_matches_oracle`."""

_GROUPS = {
    "point": ("x", "y", "z"),
    "normal": ("nx", "ny", "nz"),
    "first_fundamental_form": ("E", "F", "G"),
    "second_fundamental_form": ("L", "M", "N"),
    "principal_directions": ("e1_x", "e1_y", "e1_z", "e2_x", "e2_y", "e2_z"),
    "curvature": ("kappa2", "kappa", "K", "H2", "H"),
}
_VECTORS = ("tangent", "principal_normal", "binormal", "unit_normal")
_DERIVATIVE = re.compile(r"d([1-8])")
_DECIMAL = re.compile(r"[+-]?(\d+)(?:\.(\d*))?[eE]([+-]?\d+)")


def columns_of(sample: Mapping[str, Any], quantity: str) -> list[str]:
    """The columns of ``quantity`` in ``sample``, in the oracle's order (the components of a peer's vector, row
    by row for a surface's derivatives: ``du_x, du_y, du_z, dv_x, ...``). Samples from
    :func:`symgeom.testing.reference` carry the map; for others the contract's naming rule is applied: ``point``
    gives ``x, y, z``, ``dN`` the derivatives of order N (``dtt_x``, ``duv_y``), ``tangent`` gives
    ``tangent_x, ...``, a column name gives itself.

    >>> sample = {"values": {"dt_x": None, "dt_y": None, "dtt_x": None, "dtt_y": None, "kappa": None}}
    >>> columns_of(sample, "d2"), columns_of(sample, "kappa")
    (['dtt_x', 'dtt_y'], ['kappa'])
    """
    known = sample.get("columns")
    if isinstance(known, Mapping) and quantity in known:
        return list(known[quantity])
    names = list(sample["values"])
    m = _DERIVATIVE.fullmatch(quantity)
    if m:
        rule = re.compile(rf"d[tuv]{{{m.group(1)}}}_[xyz]")
        found = [c for c in names if rule.fullmatch(c)]
    elif quantity in _GROUPS:
        found = [c for c in names if c in _GROUPS[quantity]]
    elif quantity in _VECTORS:
        found = [c for c in names if re.fullmatch(rf"{quantity}_[xyz]", c)]
    else:
        found = [quantity] if quantity in names else []
    if not found:
        raise KeyError(f"the sample has no columns of {quantity!r}; it has {', '.join(names)}")
    return found


def _flatten(value: Any) -> list[Any]:
    if hasattr(value, "tolist") and not isinstance(value, (int, float)):  # numpy arrays and scalars
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return [x for v in value for x in _flatten(v)]
    return [value]


def _pairs(value: Any, sample: Mapping[str, Any], quantity: str | None, columns: Sequence[str] | None):
    """[(column, peer value)] for a number, a sequence or array of components, or a mapping column -> number."""
    if isinstance(value, Mapping):
        cols = list(value) if columns is None else list(columns)
        return [(c, value[c]) for c in cols]
    if columns is not None:
        cols = [columns] if isinstance(columns, str) else list(columns)
    elif quantity is not None:
        cols = columns_of(sample, quantity)
    elif len(sample["values"]) == 1:
        cols = list(sample["values"])
    else:
        raise TypeError("say which columns the value holds: quantity='d1' or columns=['dt_x', 'dt_y']")
    flat = _flatten(value)
    if len(flat) != len(cols):
        raise AssertionError(
            f"the peer gave {len(flat)} value(s) for the {len(cols)} column(s) {', '.join(cols)} at {_where(sample)}"
        )
    return list(zip(cols, flat))


def _number(x: Any) -> Fraction | None:
    """The exact value of a peer's number, None when it is not finite (nan, inf) or missing."""
    if x is None:
        return None
    if isinstance(x, Fraction | int) and not isinstance(x, bool):
        return Fraction(x)
    if type(x).__module__ == "flint":
        return Fraction(int(x.p), int(x.q))
    f = float(x)
    return Fraction(f) if math.isfinite(f) else None


def _half_ulp(decimal: str) -> Fraction:
    """Half a unit in the last digit of a decimal string such as ``"1.2345e-03"``."""
    m = _DECIMAL.fullmatch(decimal.strip())
    if m is None:
        return Fraction(0)
    return Fraction(1, 2) * Fraction(10) ** (int(m.group(3)) - len(m.group(2) or ""))


def _where(sample: Mapping[str, Any]) -> str:
    """``t = 0.1 (side left)``: each parameter as the double it is (or its exact value when not a double)."""
    params = sample.get("parameters", {})
    exact = params.get("exact", [])
    double = params.get("double", [None] * len(exact))
    is_double = params.get("is_double", [False] * len(exact))
    names = sample.get("parameter_names") or (["t"] if len(exact) == 1 else ["u", "v"][: len(exact)])
    shown = [d if flag and d is not None else _short(e) for e, d, flag in zip(exact, double, is_double)]
    at = ", ".join(f"{n} = {p}" for n, p in zip(names, shown)) or "the sample"
    sides = sample.get("side", [])
    if any(x != "-" for x in sides):
        at += f" (side {sides[0]})" if len(sides) == 1 else f" (sides {', '.join(sides)})"
    return at


def _short(text: str, limit: int = 48) -> str:
    """An exact value as shown in a message: long fractions by their digit counts."""
    if len(text) <= limit:
        return text
    num, _, den = text.partition("/")
    return f"(a fraction of {len(num.lstrip('-'))}/{len(den)} digits)" if den else f"(an integer of {len(num)} digits)"


@dataclass(frozen=True)
class Comparison:
    """One column of one sample against a peer's value: the relative error (``inf`` when one side is undefined
    or not finite and the other is not), and the line a failure report shows."""

    column: str
    error: float
    allowed: bool
    line: str


def compare(
    value: Any,
    oracle_sample: Mapping[str, Any],
    rtol: float = DEFAULT_RTOL,
    *,
    quantity: str | None = None,
    columns: Sequence[str] | None = None,
    skip_undefined: bool = False,
    atol: float = 0.0,
) -> list[Comparison]:
    """Every column's :class:`Comparison` (the work of :func:`assert_matches_oracle` and
    :func:`relative_errors`). A column the oracle leaves undefined is allowed when the peer's value is missing
    or not finite, or with ``skip_undefined``; its error is then ``nan``. ``atol`` (default 0) is an absolute
    allowance added to ``rtol * scale``, for a peer whose rounding exceeds the scale where every term vanishes.

    >>> sample = {"values": {"kappa": None}, "undefined": "the curve is singular here (C' = 0): no curvature"}
    >>> [c.allowed for c in compare(float("nan"), sample)], [c.allowed for c in compare(2.0, sample)]
    ([True], [False])
    """
    for name, tol_value in (("rtol", rtol), ("atol", atol)):
        if not (isinstance(tol_value, (int, float)) and math.isfinite(tol_value) and tol_value >= 0):
            raise ValueError(f"{name} must be a finite number >= 0, got {tol_value!r}")
    out = []
    tol, slack0 = Fraction(rtol), Fraction(atol)
    for col, peer in _pairs(value, oracle_sample, quantity, columns):
        values = oracle_sample["values"]
        if col not in values:
            raise KeyError(f"the sample has no column {col!r}; it has {', '.join(values)}")
        ref = values[col]
        r = _number(peer)
        if ref is None:
            reason = oracle_sample.get("undefined", "no reason given")
            ok = skip_undefined or r is None
            line = f"{col}: peer {peer!r}, but the oracle value is undefined: {reason}"
            out.append(Comparison(col, math.nan if ok else math.inf, ok, line))
            continue
        exact = Fraction(ref["exact"]) if "exact" in ref else Fraction(ref["decimal"])
        shown = _short(ref["exact"] if "exact" in ref else ref.get("algebraic", "(irrational)"))
        scale = Fraction(ref["scale"]) if "scale" in ref else abs(exact)
        slack = slack0 + (0 if "exact" in ref else _half_ulp(ref["decimal"]))
        if r is None:
            err, ok = math.inf, False
        else:
            diff = abs(r - exact)
            err = float(diff / scale) if scale else (0.0 if diff == 0 else math.inf)
            ok = diff <= tol * scale + slack
        line = (
            f"{col}: peer {peer!r} vs exact {shown} = {ref['decimal']}, relative error {err:.3g} "
            f"(scale {ref.get('scale', 'none: |exact|')}, rtol {rtol:g}{f', atol {atol:g}' if atol else ''})"
        )
        out.append(Comparison(col, err, ok, line))
    return out


def assert_matches_oracle(
    value: Any,
    oracle_sample: Mapping[str, Any],
    rtol: float = DEFAULT_RTOL,
    *,
    quantity: str | None = None,
    columns: Sequence[str] | None = None,
    skip_undefined: bool = False,
    atol: float = 0.0,
) -> None:
    """Assert that a peer's float result matches one oracle sample: ``|value - exact| <= rtol * scale`` in every
    column. ``value`` is a number, a sequence or numpy array of a quantity's components (``quantity="d1"``, or
    ``columns=[...]``; nested sequences are flattened in row order), or a mapping column -> number. An undefined
    oracle value (``null``) fails when the peer returned a finite number, unless ``skip_undefined``. ``atol``
    (default 0) is added to the allowance: ``|value - exact| <= rtol * scale + atol``.

    >>> sample = {"parameters": {"exact": ["1/2"]}, "side": ["left"], "values": {
    ...     "dt_x": {"exact": "3/7", "decimal": "4.2857142857142857e-01", "scale": "1.00e+00"},
    ...     "dt_y": {"exact": "2", "decimal": "2.0000000000000000e+00", "scale": "2.00e+00"}}}
    >>> assert_matches_oracle([3 / 7, 2.0], sample, 1e-15, quantity="d1")
    >>> assert_matches_oracle([0.4285, 2.0], sample, 1e-12, quantity="d1")
    Traceback (most recent call last):
    AssertionError: symgeom oracle: 1 of 2 columns differ at t = 1/2 (side left):
      dt_x: peer 0.4285 vs exact 3/7 = 4.2857142857142857e-01, relative error 7.14e-05 (scale 1.00e+00, rtol 1e-12)
    """
    results = compare(
        value, oracle_sample, rtol, quantity=quantity, columns=columns, skip_undefined=skip_undefined, atol=atol
    )
    raise_if_differ(results, oracle_sample)


def raise_if_differ(results: Sequence[Comparison], oracle_sample: Mapping[str, Any]) -> None:
    """The AssertionError of :func:`assert_matches_oracle` when some of the comparisons ``results`` fail."""
    bad = [c for c in results if not c.allowed]
    if bad:
        head = f"symgeom oracle: {len(bad)} of {len(results)} columns differ at {_where(oracle_sample)}:"
        raise AssertionError("\n  ".join([head, *(c.line for c in bad)]))


def errors_of(results: Sequence[Comparison]) -> dict[str, float]:
    """{column: relative error} of comparisons, the columns undefined on both sides left out."""
    return {c.column: c.error for c in results if not math.isnan(c.error)}


def relative_errors(
    value: Any,
    oracle_sample: Mapping[str, Any],
    *,
    quantity: str | None = None,
    columns: Sequence[str] | None = None,
) -> dict[str, float]:
    """{column: |value - exact| / scale} for a peer's result (the same arguments as
    :func:`assert_matches_oracle`): ``inf`` where the peer's value is not finite but the oracle's is, or the
    other way round; columns undefined on both sides are left out.

    >>> sample = {"values": {"x": {"exact": "2", "decimal": "2.0000000000000000e+00", "scale": "4.00e+00"},
    ...                      "y": None}}
    >>> relative_errors({"x": 2.5, "y": float("nan")}, sample)
    {'x': 0.125}
    """
    return errors_of(compare(value, oracle_sample, quantity=quantity, columns=columns))


@dataclass
class ErrorTable:
    """The maximum relative error of every (operation, column) over many samples, with the parameters where it
    occurs: what a peer suite reports (``markdown()`` gives its table).

    >>> table = ErrorTable()
    >>> sample = {"parameters": {"exact": ["1/4"]}, "values": {
    ...     "x": {"exact": "1", "decimal": "1.0000000000000000e+00", "scale": "1.00e+00"}}}
    >>> table.add("splipy point", relative_errors(1.0000000000000002, sample), sample)
    >>> print(table.markdown())
    | operation | column | max relative error | at |
    |---|---|---|---|
    | splipy point | x | 2.2e-16 | t = 1/4 |
    >>> table.maximum("splipy point") == 2.0**-52, table.maximum("geomdl point")
    (True, 0.0)
    """

    worst: dict[tuple[str, str], tuple[float, str]] = field(default_factory=dict)

    def add(self, operation: str, errors: Mapping[str, float], sample: Mapping[str, Any] | None = None) -> None:
        """Record the errors of one sample (from :func:`relative_errors`)."""
        for col, err in errors.items():
            key = (operation, col)
            if key not in self.worst or err > self.worst[key][0]:
                self.worst[key] = (err, _where(sample) if sample is not None else "")

    def maximum(self, operation: str) -> float:
        """The largest error of ``operation`` over all its columns (0 when none was recorded)."""
        return max((e for (op, _c), (e, _w) in self.worst.items() if op == operation), default=0.0)

    def rows(self) -> list[tuple[str, str, float, str]]:
        """(operation, column, maximum error, where) sorted by operation and column."""
        return [(op, c, e, w) for (op, c), (e, w) in sorted(self.worst.items())]

    def markdown(self) -> str:
        """The table in Markdown, errors with two significant digits."""
        lines = ["| operation | column | max relative error | at |", "|---|---|---|---|"]
        lines += [f"| {op} | {c} | {e:.2g} | {w} |" for op, c, e, w in self.rows()]
        return "\n".join(lines)

    def __bool__(self) -> bool:
        return bool(self.worst)


def all_columns(samples: Iterable[Mapping[str, Any]]) -> list[str]:
    """The column names of a list of samples, in order of first appearance.

    >>> all_columns([{"values": {"x": None}}, {"values": {"x": None, "y": None}}])
    ['x', 'y']
    """
    return list(dict.fromkeys(c for s in samples for c in s["values"]))


__all__ = [
    "DEFAULT_RTOL",
    "Comparison",
    "ErrorTable",
    "all_columns",
    "assert_matches_oracle",
    "columns_of",
    "compare",
    "errors_of",
    "raise_if_differ",
    "relative_errors",
]
