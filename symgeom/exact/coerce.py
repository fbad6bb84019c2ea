"""Coercion of exact rational inputs, and the refusal of floats.

Accepted as exact rationals: ``int``, ``fractions.Fraction``, ``decimal.Decimal`` (finite), ``flint.fmpz`` and
``flint.fmpq``, sympy ``Integer``/``Rational`` (and sympy expressions that evaluate to a rational), numpy
integers, and strings such as ``"7/20"``, ``"-3"``, ``"0.35"`` or ``"1e-3"`` (a decimal string denotes its exact
decimal value). Python and numpy floats, sympy ``Float`` and complex numbers are refused with
:class:`~symgeom.errors.ExactnessError`; :func:`from_float` converts a float deliberately, to the exact value of
its binary representation.
"""

from __future__ import annotations

import decimal
import math
import numbers
import re
from fractions import Fraction
from typing import Any

from flint import fmpq, fmpz

from symgeom.errors import ExactnessError, InputError, ResourceLimitError
from symgeom.exact.guards import LIMITS

_HOW = (
    "pass an exact value instead: an int, a string such as '7/20' or '0.35', fractions.Fraction(7, 20), "
    "flint.fmpq(7, 20) or sympy.Rational(7, 20); to use a float's binary value on purpose call "
    "symgeom.exact.from_float(x)"
)

_NUMBER = r"(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_DECIMAL = re.compile(r"([0-9]*)(?:\.([0-9]*))?([eE][+-]?[0-9]+)?", re.ASCII)
_SIGNED_DECIMAL = re.compile(rf"[ \t]*([+-]?)[ \t]*({_NUMBER})[ \t]*(?:/[ \t]*({_NUMBER})[ \t]*)?", re.ASCII)
_RATIONAL_STRING = re.compile(r"[ \t]*([+-]?[0-9]{1,300})[ \t]*(?:/[ \t]*([0-9]{1,300}))?[ \t]*", re.ASCII)


def is_float_like(x: Any) -> bool:
    """True for values that are floating point numbers (Python, numpy, mpmath, sympy Float, complex)."""
    if isinstance(x, (float, complex)):
        return True
    mod = type(x).__module__
    if (
        mod.startswith("numpy")
        and isinstance(x, (numbers.Real, numbers.Complex))
        and not isinstance(x, numbers.Integral)
    ):
        return True
    if mod.startswith("mpmath"):
        return True
    if mod.startswith("sympy"):
        import sympy

        if isinstance(x, sympy.Basic) and x.has(sympy.Float):
            return True
    return False


def refuse_float(x: Any, what: str = "value") -> None:
    """Raise :class:`ExactnessError` if ``x`` is a floating point number."""
    if is_float_like(x):
        raise ExactnessError(f"{what} {x!r} is a floating point number, which is not exact; {_HOW}")


def to_rational(x: Any, what: str = "value") -> fmpq:
    """Return ``x`` as an exact :class:`flint.fmpq`, or raise.

    Raises :class:`ExactnessError` for floats and :class:`InputError` for anything that is not a rational
    number (use :func:`symgeom.exact.exact` for algebraic numbers and symbolic parameters).
    """
    if type(x) is fmpq:
        return x
    if isinstance(x, bool):
        raise InputError(f"{what} {x!r} is a bool, not a number")
    if isinstance(x, int):
        return fmpq(x)
    if isinstance(x, fmpz):
        return fmpq(x)
    if isinstance(x, Fraction):
        return fmpq(x.numerator, x.denominator)
    if isinstance(x, str):
        return _rational_from_string(x, what)
    if isinstance(x, decimal.Decimal):
        if not x.is_finite():
            raise InputError(f"{what} {x!r} is not a finite number")
        f = Fraction(x)
        return fmpq(f.numerator, f.denominator)
    refuse_float(x, what)
    if isinstance(x, numbers.Integral):  # numpy integers and friends
        return fmpq(int(x))
    mod = type(x).__module__
    if mod.startswith("sympy"):
        import sympy

        if isinstance(x, sympy.Basic):
            if x.is_Rational:
                return fmpq(int(x.p), int(x.q))
            if x.is_number:
                val = sympy.expand(x)
                if val.is_Rational:
                    return fmpq(int(val.p), int(val.q))
            raise InputError(f"{what} {x} is not a rational number")
    raise InputError(f"{what} {x!r} of type {type(x).__name__} is not an exact rational number; {_HOW}")


def decimal_literal(text: str) -> fmpq:
    """The exact value of an unsigned decimal literal (``"0.35"``, ``"1e-3"``, ``"12"``), its digits and decimal
    exponent bounded by :data:`~symgeom.exact.guards.LIMITS` before the value is built.

    >>> decimal_literal("1.5e-3")
    3/2000
    """
    m = _DECIMAL.fullmatch(text)
    if m is None:
        raise InputError(f"{text!r:.60} is not a decimal number")
    whole, frac, exp = m.group(1), m.group(2) or "", m.group(3)
    digits = (whole + frac).lstrip("0")
    if len(digits) > LIMITS.max_literal_digits:
        raise ResourceLimitError(
            f"the number has {len(digits)} digits, above the limit max_literal_digits = "
            f"{LIMITS.max_literal_digits} (--limit max_literal_digits=N raises it)"
        )
    e = 0
    if exp:
        exp = exp[1:]
        ed = exp.lstrip("+-").lstrip("0") or "0"
        if len(ed) > 9 or int(ed) > LIMITS.max_decimal_exponent:
            raise ResourceLimitError(
                f"the decimal exponent {exp} is beyond the limit max_decimal_exponent = "
                f"{LIMITS.max_decimal_exponent} (--limit max_decimal_exponent=N raises it)"
            )
        e = -int(ed) if exp.startswith("-") else int(ed)
    n = int(whole + frac) if whole + frac else 0
    e -= len(frac)
    return fmpq(n * 10**e) if e >= 0 else fmpq(n, 10**-e)


def plain_rational(s: str, what: str = "value") -> fmpq | None:
    """The value of ``s`` when it is written ``p`` or ``p/q`` (the fast path of every exact reader), else None.

    >>> plain_rational(" -7/20 "), plain_rational("0.35")
    (-7/20, None)
    """
    m = _RATIONAL_STRING.fullmatch(s)
    if m is None:
        return None
    q = int(m.group(2)) if m.group(2) is not None else 1
    if q == 0:
        raise InputError(f"{what} {s!r} has a zero denominator")
    return fmpq(int(m.group(1)), q)


def _rational_from_string(s: str, what: str) -> fmpq:
    """A rational number written as text: ``p/q``, a decimal ``0.35`` / ``-1e-3``, or a decimal over an integer
    ``1.5/7``; bounded, never executed (expressions such as ``(1 + 2)/3`` go through :func:`symgeom.exact.exact`)."""
    v = plain_rational(s, what)
    if v is not None:
        return v
    m = _SIGNED_DECIMAL.fullmatch(s)
    if m is None:
        raise InputError(
            f"{what} {s!r:.80} is not an exact rational number (expected forms like '7/20', '-3', '0.35', '1e-3')"
        )
    try:
        v = decimal_literal(m.group(2))
        den = decimal_literal(m.group(3)) if m.group(3) is not None else fmpq(1)
    except InputError as err:
        raise type(err)(f"{what}: {err}") from None
    if den == 0:
        raise InputError(f"{what} {s!r} has a zero denominator")
    return -v / den if m.group(1) == "-" else v / den


def from_float(x: float) -> fmpq:
    """Convert a float to the exact rational value of its binary representation (deliberate conversion)."""
    if isinstance(x, bool) or not isinstance(x, (float, int, numbers.Real)):
        raise InputError(f"from_float expects a real float, got {x!r}")
    xf = float(x)
    if xf != xf or xf in (float("inf"), float("-inf")):
        raise InputError(f"from_float: {x!r} is not finite")
    f = Fraction(xf)
    return fmpq(f.numerator, f.denominator)


def rationalize(x: float, max_denominator: int = 10**6) -> fmpq:
    """The closest rational to the float ``x`` with denominator at most ``max_denominator``."""
    q = from_float(x)
    f = Fraction(int(q.p), int(q.q)).limit_denominator(max_denominator)
    return fmpq(f.numerator, f.denominator)


def _simplest_between(a: Fraction, b: Fraction) -> Fraction:
    """The simplest rational in [a, b] for 0 < a <= b."""
    n = math.floor(a)
    if n == a:
        return Fraction(n)
    if n + 1 <= b:
        return Fraction(n + 1)
    return n + 1 / _simplest_between(1 / (b - n), 1 / (a - n))


def simplest_rational(x: float, tol: float) -> fmpq:
    """The rational with the smallest denominator (then numerator) in [x - tol, x + tol] around the exact value
    of the double ``x`` (Stern-Brocot descent by continued fractions); ``tol = 0`` gives :func:`from_float`.

    >>> simplest_rational(0.1, 1e-12), simplest_rational(-2.5000000000001, 1e-12), simplest_rational(0.5, 0)
    (1/10, -5/2, 1/2)
    """
    q0 = from_float(x)
    if tol <= 0:
        return q0
    fx = Fraction(int(q0.p), int(q0.q))
    t = Fraction(tol)
    a, b = fx - t, fx + t
    if a <= 0 <= b:
        q = Fraction(0)
    elif b < 0:
        q = -_simplest_between(-b, -a)
    else:
        q = _simplest_between(a, b)
    return fmpq(q.numerator, q.denominator)


__all__ = [
    "decimal_literal",
    "from_float",
    "is_float_like",
    "plain_rational",
    "rationalize",
    "refuse_float",
    "simplest_rational",
    "to_rational",
]
