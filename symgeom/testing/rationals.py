"""Exact values as :class:`fractions.Fraction`: the bridge between symgeom's FLINT rationals and a test suite's.

symgeom computes with :class:`flint.fmpq`, and FLINT does not interoperate with the standard library's
fractions: ``flint.fmpq(1, 4) == Fraction(1, 4)`` is ``False`` and ``fmpq(1, 4) + Fraction(1, 4)`` raises
``TypeError``. Inputs are not affected (every exact entry point, :func:`symgeom.exact.to_rational` and the Bezier
and B-spline constructors included, accepts ``Fraction``); outputs are. :func:`to_fraction` turns exact values
(and nested lists or tuples of them, such as a point) into Fractions, :func:`from_fraction` turns Fractions
back into fmpq, and the accessors :func:`value_fraction` and :func:`parameter_fractions` read an oracle
sample's exact strings as Fractions.

>>> from flint import fmpq
>>> to_fraction([fmpq(1, 4), 3]) == [Fraction(1, 4), 3], to_fraction(fmpq(1, 4)) + Fraction(1, 4)
(True, Fraction(1, 2))
"""

from __future__ import annotations

from collections.abc import Mapping
from fractions import Fraction
from typing import Any

from symgeom.exact.coerce import to_rational


def to_fraction(x: Any) -> Any:
    """``x`` as a :class:`~fractions.Fraction`: anything :func:`symgeom.exact.to_rational` accepts (fmpq, int,
    ``"p/q"``, sympy rationals), rational field elements, and lists or tuples of those (converted element by
    element, keeping the container type). Floats are refused, as everywhere in symgeom
    (:func:`symgeom.exact.from_float` reads a float's binary value on purpose).

    >>> from flint import fmpq
    >>> from symgeom.bezier import BezierCurve
    >>> to_fraction(BezierCurve([[0, 0], [1, 3]])("1/3"))
    (Fraction(1, 3), Fraction(1, 1))
    >>> to_fraction("-7/20") == Fraction(-7, 20)
    True
    """
    if isinstance(x, (list, tuple)):
        return type(x)(to_fraction(v) for v in x)
    if isinstance(x, Fraction):
        return x
    if hasattr(x, "is_rational") and hasattr(x, "to_rational"):  # a FieldElement
        if not x.is_rational():
            raise ValueError(f"{x} is not a rational number: it has no Fraction")
        x = x.to_rational()
    q = to_rational(x)
    return Fraction(int(q.p), int(q.q))


def from_fraction(x: Any) -> Any:
    """A :class:`~fractions.Fraction` (or int, or a list or tuple of them) as :class:`flint.fmpq`, the type of
    symgeom's exact values; the same as :func:`symgeom.exact.to_rational` element by element.

    >>> from flint import fmpq
    >>> from_fraction((Fraction(1, 4), 2)) == (fmpq(1, 4), fmpq(2))
    True
    """
    if isinstance(x, (list, tuple)):
        return type(x)(from_fraction(v) for v in x)
    return to_rational(x)


def value_fraction(sample: Mapping[str, Any], column: str) -> Fraction:
    """The exact value of ``column`` in an oracle ``sample`` as a Fraction; ``ValueError`` when the value is
    irrational (the sample gives ``"algebraic"`` and a decimal only) or undefined (``null``).

    >>> sample = {"values": {"x": {"exact": "1/3", "decimal": "3.3333333333333333e-01", "scale": "3.33e-01"}}}
    >>> value_fraction(sample, "x")
    Fraction(1, 3)
    """
    values = sample["values"]
    if column not in values:
        raise KeyError(f"the sample has no column {column!r}; it has {', '.join(values)}")
    v = values[column]
    if v is None:
        raise ValueError(f"{column} is undefined here: {sample.get('undefined', 'no reason given')}")
    if "exact" not in v:
        raise ValueError(f"{column} is irrational here ({v.get('algebraic', v.get('decimal'))}): it has no Fraction")
    return Fraction(v["exact"])


def parameter_fractions(sample: Mapping[str, Any]) -> tuple[Fraction, ...]:
    """The exact parameters of an oracle ``sample`` as Fractions: ``(t,)`` for a curve, ``(u, v)`` for a surface.

    >>> parameter_fractions({"parameters": {"exact": ["1/2", "3"], "double": ["0.5", "3.0"]}})
    (Fraction(1, 2), Fraction(3, 1))
    """
    return tuple(Fraction(p) for p in sample["parameters"]["exact"])


__all__ = ["from_fraction", "parameter_fractions", "to_fraction", "value_fraction"]
