"""Exact scalars meet binary64: correct rounding, rounding errors, magnitudes, literals and decimals.

Every constant of a generated kernel is an exact scalar (an ``fmpq`` or a real
:class:`~symgeom.exact.field.FieldElement` such as ``(5 + 2*sqrt(2))/3``). The kernel holds its correctly
rounded double ``fl(c)``; the error analysis of :mod:`symgeom.codegen.bounds` needs the exact rounding error
``|c - fl(c)|`` and a rational upper bound of ``|c|``. For rationals all three are exact: Python's ``int / int``
is correctly rounded (round to nearest, ties to even). For algebraic numbers the value is enclosed in an arb
ball at increasing precision until the ball lies inside one rounding interval (a Ziv loop), so the double is
still the correctly rounded one and the error bound is a rigorous rational upper bound.

Literals: C and CUDA get hexadecimal floating constants (C99 6.4.4.2: exact when representable, so the
compiler cannot change them); Rust and Python get the shortest decimal that round-trips (both languages parse
decimals with correct rounding). Decimals for people (``decimal_string``) are correctly rounded to a given
number of significant digits, from the exact value.

>>> c_literal(0.1), decimal_literal(0.1), decimal_string(fmpq(1, 3), 5), to_double(fmpq(1, 3)) == 1 / 3
('0x1.999999999999ap-4', '0.1', '3.3333e-01', True)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from flint import arb, fmpq
from flint import ctx as flint_ctx

from symgeom.errors import FieldError, InputError
from symgeom.exact.doubles import nearest_double
from symgeom.exact.field import FieldElement, Scalar, shrink
from symgeom.exact.grammar import number_to_string

UNIT_ROUNDOFF = fmpq(1, 2**53)
"""u = 2^-53, the unit roundoff of binary64 with round to nearest."""

UNDERFLOW = fmpq(1, 2**1074)
"""eta = 2^-1074, the smallest subnormal: an upper bound of the absolute rounding error of a product or a
quotient whose result underflows (sums of doubles never incur underflow error)."""

MAX_SAFE = fmpq(2**1000)
"""Magnitudes above this are treated as possible overflow (the error model needs no overflow)."""


def double_to_fmpq(d: float) -> fmpq:
    """The exact rational value of a finite double."""
    if not math.isfinite(d):
        raise InputError(f"{d!r} is not a finite double")
    return fmpq(*d.as_integer_ratio())


def _arb_of(c: FieldElement, prec: int) -> arb:
    if c.free_params:
        raise FieldError(f"{c} depends on the parameters {c.free_params}; substitute values first")
    if c.field.has_imaginary_unit and c.imag != 0:
        raise FieldError(f"{c} is not real: a kernel computes real doubles")
    val = c.real if c.field.has_imaginary_unit else c
    return val._arb(prec) if isinstance(val, FieldElement) else arb(fmpq(val).p) / arb(fmpq(val).q)


def arb_to_fmpq(x: arb) -> fmpq:
    """The exact rational value of an exact arb (an endpoint or a midpoint)."""
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2**exp) if exp >= 0 else fmpq(man, 2**-exp)


# endpoints are rounded outward at the current precision: make it exact
def arb_upper(x: arb) -> fmpq:
    """A rational >= every number in the ball."""
    with flint_ctx.workprec(1 << 16):
        return arb_to_fmpq(x.upper())


def arb_lower(x: arb) -> fmpq:
    """A rational <= every number in the ball."""
    with flint_ctx.workprec(1 << 16):
        return arb_to_fmpq(x.lower())


def enclosure(c: Scalar, prec: int = 200) -> arb:
    """An arb ball containing the exact real scalar ``c`` (exact for dyadic rationals)."""
    c = shrink(c)
    if isinstance(c, FieldElement):
        return _arb_of(c, prec)
    q = fmpq(c)
    with flint_ctx.workprec(prec):
        return arb(q.p) / arb(q.q)


def to_double(c: Scalar) -> float:
    """The correctly rounded double (to nearest, ties to even) of an exact real scalar
    (:func:`symgeom.exact.doubles.nearest_double`)."""
    return nearest_double(c, "a constant")


def rounding_error(c: Scalar) -> fmpq:
    """A rational upper bound of |c - fl(c)| (exact for rationals, 0 when c is a double)."""
    c = shrink(c)
    d = double_to_fmpq(to_double(c))
    if isinstance(c, FieldElement):
        return arb_upper(abs(_arb_of(c, 256) - arb(d.p) / arb(d.q)))
    return abs(fmpq(c) - d)


def magnitude(c: Scalar) -> fmpq:
    """A rational upper bound of |c| (|c| itself for rationals)."""
    c = shrink(c)
    return arb_upper(abs(_arb_of(c, 128))) if isinstance(c, FieldElement) else abs(fmpq(c))


def magnitude_interval(c: Scalar) -> tuple[fmpq, fmpq]:
    """Rationals lo <= c <= hi (equal for rationals)."""
    c = shrink(c)
    if not isinstance(c, FieldElement):
        return fmpq(c), fmpq(c)
    b = _arb_of(c, 128)
    return arb_lower(b), arb_upper(b)


def is_power_of_two(c: Scalar) -> bool:
    """Is c = +-2^k (multiplication by it is exact in binary64, barring underflow and overflow)?"""
    c = shrink(c)
    if isinstance(c, FieldElement) or c == 0:
        return False
    p, d = abs(int(fmpq(c).p)), int(fmpq(c).q)
    return (p & (p - 1) == 0 and d == 1) or (p == 1 and d & (d - 1) == 0)


def round_up(c: Scalar) -> float:
    """The smallest double >= c (exact comparison)."""
    d = to_double(c)
    return math.nextafter(d, math.inf) if _compare(double_to_fmpq(d), c) < 0 else d


def round_down(c: Scalar) -> float:
    """The largest double <= c (exact comparison)."""
    d = to_double(c)
    return math.nextafter(d, -math.inf) if _compare(double_to_fmpq(d), c) > 0 else d


def _compare(q: fmpq, c: Scalar) -> int:
    """The sign of q - c, decided exactly."""
    diff = shrink(q - c)
    return diff.sign() if isinstance(diff, FieldElement) else (diff > 0) - (diff < 0)


# -- literals ------------------------------------------------------------------------------------------------
def c_literal(d: float) -> str:
    """A C99/C++17 literal of the double d: small integers as ``2.0``, everything else hexadecimal."""
    if d == 0:
        return "0.0"
    if d == int(d) and abs(d) < 2**24:
        return f"{d:.1f}"
    mant, exp = d.hex().split("p")  # e.g. '0x1.5555555555555p-2'
    if "." in mant:
        mant = mant.rstrip("0").rstrip(".")
    return f"{mant}p{exp}"


def decimal_literal(d: float) -> str:
    """The shortest round-trip decimal of d, always with a '.' or an exponent (valid in Rust and Python)."""
    r = repr(float(d))
    if "e" not in r and "." not in r and "inf" not in r and "nan" not in r:
        r += ".0"
    return r


# -- decimals for people -------------------------------------------------------------------------------------
def _decimal_of_rational(q: fmpq, digits: int) -> str:
    if q == 0:
        return "0"
    sign = "-" if q < 0 else ""
    q = abs(q)
    e = len(str(q.p)) - len(str(q.q))  # FLINT integers: no length limit on their text
    # normalise so that 10^e <= q < 10^(e+1)
    if q < _pow10(e):
        e -= 1
    elif q >= _pow10(e + 1):
        e += 1
    m = round(q / _pow10(e - digits + 1))  # round half to even (an fmpz)
    if m == 10**digits:
        m //= 10
        e += 1
    s = str(m)
    mant = s[0] + ("." + s[1:] if len(s) > 1 else "")
    return f"{sign}{mant}e{e:+03d}"


def _pow10(e: int) -> fmpq:
    return fmpq(10**e) if e >= 0 else fmpq(1, 10**-e)


def decimal_string(x: Any, digits: int = 17) -> str:
    """x correctly rounded to ``digits`` significant digits (round half to even), e.g. ``'1.2500e-01'``.

    ``x`` is an exact scalar (rational or real algebraic) or a function ``prec -> arb`` enclosing a real
    number (e.g. a square root): the ball is refined until both ends round to the same decimal."""
    if not isinstance(digits, int) or digits < 1 or digits > 1000:
        raise InputError(f"digits must be an int in 1..1000, got {digits!r}")
    if callable(x):
        return _decimal_of_balls(x, digits)
    x = shrink(x)
    if isinstance(x, FieldElement):
        return "0" if x.is_zero() else _decimal_of_balls(lambda prec: _arb_of(x, prec), digits)
    return _decimal_of_rational(fmpq(x), digits)


def _decimal_of_balls(f: Callable[[int], arb], digits: int) -> str:
    prec = 4 * digits + 64
    while prec <= 1 << 18:
        with flint_ctx.workprec(prec):
            b = f(prec)
        lo, hi = arb_lower(b), arb_upper(b)
        a, c = _decimal_of_rational(lo, digits), _decimal_of_rational(hi, digits)
        if a == c and (lo > 0 or hi < 0):
            return a
        prec *= 2
    raise FieldError("could not round the value to the requested digits")  # pragma: no cover


exact_string = number_to_string
"""The exact value as a string (``p/q`` for rationals; a sympy expression for algebraic numbers)."""


__all__ = [
    "MAX_SAFE",
    "UNDERFLOW",
    "UNIT_ROUNDOFF",
    "arb_lower",
    "arb_to_fmpq",
    "arb_upper",
    "c_literal",
    "decimal_literal",
    "decimal_string",
    "double_to_fmpq",
    "enclosure",
    "exact_string",
    "is_power_of_two",
    "magnitude",
    "magnitude_interval",
    "round_down",
    "round_up",
    "rounding_error",
    "to_double",
]
