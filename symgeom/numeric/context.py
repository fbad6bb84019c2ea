"""Number systems of the numeric layer: IEEE double (``FLOAT``) or mpmath at a chosen precision (``mp(dps)``).
Every algorithm is written once over a context ``ctx`` that converts exact input (``ctx.num``) and supplies the
elementary functions; 3-vectors are plain tuples. mpmath contexts are private ``mpmath.MPContext`` instances, so a
run at 40 digits never changes the global ``mpmath.mp`` precision.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

from flint import fmpq, fmpz

from symgeom.errors import ExactnessError, InputError
from symgeom.exact.coerce import to_rational
from symgeom.exact.field import FieldElement, exact

Vec = tuple


class _Context:
    """What both number systems share: cached constants."""

    def const(self, s: str):
        """A constant given as an exact string ("1e-4", "1/3"), converted once and cached."""
        v = self._consts.get(s)
        if v is None:
            v = self._consts[s] = self.num(s)
        return v


class FloatContext(_Context):
    """IEEE double precision (Python floats and ``math``)."""

    name = "float"
    dps = 15
    eps = 2.0**-52

    sqrt = staticmethod(math.sqrt)
    acos = staticmethod(math.acos)
    atan2 = staticmethod(math.atan2)
    sin = staticmethod(math.sin)
    cos = staticmethod(math.cos)
    tan = staticmethod(math.tan)
    pi = math.pi

    def __init__(self):
        self._consts: dict = {}

    def num(self, x: Any) -> float:
        """An exact or float value as a float (fmpq, FieldElement with radicals, Fraction, int, str, mpf)."""
        return float(_to_python_number(x, self))

    def is_mp(self) -> bool:
        return False

    def __repr__(self) -> str:
        return "FloatContext()"


class MPContext(_Context):
    """mpmath at ``dps`` decimal digits (a private mpmath context).

    >>> ctx = MPContext(40)
    >>> ctx.num("1/3") * 3 == 1, ctx.sqrt(ctx.num(2)) ** 2 - 2 < ctx.eps * 4
    (True, True)
    """

    name = "mpmath"

    def __init__(self, dps: int = 30):
        import mpmath

        if int(dps) < 16:
            raise InputError(f"an mpmath context needs at least 16 digits (use the float context below), got {dps}")
        self.mp = mpmath.MPContext()
        self.mp.dps = int(dps)
        self.dps = int(dps)
        self.eps = self.mp.mpf(2) ** (-self.mp.prec)
        for name in ("sqrt", "acos", "atan2", "sin", "cos", "tan", "pi"):
            setattr(self, name, getattr(self.mp, name))
        self._consts: dict = {}

    def num(self, x: Any):
        v = _to_python_number(x, self)
        if isinstance(v, Fraction):
            return self.mp.mpf(v.numerator) / v.denominator
        return self.mp.mpf(v)

    def is_mp(self) -> bool:
        return True

    def __repr__(self) -> str:
        return f"MPContext(dps={self.dps})"


def _to_python_number(x: Any, ctx: Any):
    """int / float / Fraction / mpf for the given context (exact values are kept exact until ``num``)."""
    if isinstance(x, bool):
        raise InputError(f"{x!r} is not a number")
    if isinstance(x, (int, float, Fraction)):
        return x
    if isinstance(x, fmpq):
        return Fraction(int(x.p), int(x.q))
    if isinstance(x, fmpz):
        return int(x)
    mod = type(x).__module__
    if mod.startswith("mpmath"):
        return x if ctx.is_mp() else float(x)
    if mod.startswith("numpy"):
        return float(x)
    if isinstance(x, str):
        return _to_python_number(exact(x), ctx)
    if isinstance(x, FieldElement):
        if x.field.has_imaginary_unit and x.imag != 0:
            raise InputError(f"{x} is not a real number")
        if x.field.params:
            raise InputError(f"{x} depends on the parameters {x.field.params}: substitute values first")
        if ctx.is_mp():
            v = x.to_mpmath(ctx.dps + 10)
            return ctx.mp.mpf(v.real if hasattr(v, "imag") else v)
        return float(x)
    if mod.startswith("sympy"):
        import sympy

        if isinstance(x, sympy.Basic) and x.is_number:
            if x.is_Rational:
                return Fraction(int(x.p), int(x.q))
            return ctx.mp.mpf(str(sympy.N(x, ctx.dps + 10))) if ctx.is_mp() else float(x)
    raise InputError(f"cannot use {x!r} of type {type(x).__name__} as a number")


FLOAT = FloatContext()


def mp(dps: int = 30) -> MPContext:
    """An mpmath context at ``dps`` digits."""
    return MPContext(dps)


def real_value(v: Any, what: str) -> float:
    """A numeric option (tolerance, a start point's coordinate): an int or an exact string such as ``"1e-8"``
    (read by the input grammar), as a float; ``what`` names the option or JSON Pointer. JSON floats are refused,
    as everywhere in symgeom's input.

    >>> real_value("1e-8", "/tolerance")
    1e-08
    """
    if isinstance(v, bool) or not isinstance(v, (int, float, str)):
        raise InputError(f"{what}: must be a number such as '1e-8', got {v!r:.40}")
    if isinstance(v, float):
        raise ExactnessError(f'{what}: {v!r} is a JSON float; write numbers as strings such as "1e-8" or "1/2"')
    q = to_rational(v, what)
    try:
        f = float(FLOAT.num(q))
    except OverflowError:
        f = float("inf")
    if f in (float("inf"), float("-inf")):
        raise InputError(f"{what}: {v!r:.40} is beyond the range of floats")
    return f


MAX_DIGITS = 200
"""Most decimal digits of an mpmath context (the marcher's cost grows faster than the square of the digits)."""


def smallest_tolerance(ctx: Any) -> float:
    """The smallest distance tolerance a context can meet in reasonable time: 1e-12 in floats (1e-14 marches for
    minutes), 10**-(dps - 6) in mpmath."""
    return 1e-12 if not ctx.is_mp() else 10.0 ** -(ctx.dps - 6)


def context_for(precision: Any) -> FloatContext | MPContext:
    """``None``/``"float"``/``15`` -> the float context; an int > 15 -> mpmath at that many digits; a context
    is returned unchanged."""
    if precision is None or precision == "float":
        return FLOAT
    if isinstance(precision, (FloatContext, MPContext)):
        return precision
    if isinstance(precision, int) and not isinstance(precision, bool):
        if not 1 <= precision <= MAX_DIGITS:
            raise InputError(f"precision: a number of digits from 1 to {MAX_DIGITS}, got {precision}")
        return FLOAT if precision <= 15 else MPContext(precision)
    raise InputError(f"precision must be 'float' or a number of digits (int), got {precision!r}")


# -- 3-vectors as tuples ------------------------------------------------------------------------------------------
def add(a: Vec, b: Vec) -> Vec:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(s: Any, a: Vec) -> Vec:
    return (s * a[0], s * a[1], s * a[2])


def dot(a: Vec, b: Vec):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(ctx: Any, a: Vec):
    return ctx.sqrt(dot(a, a))


def unit(ctx: Any, a: Vec) -> Vec:
    n = norm(ctx, a)
    if n == 0:
        raise ZeroDivisionError("zero vector has no direction")
    return (a[0] / n, a[1] / n, a[2] / n)


def dist(ctx: Any, a: Vec, b: Vec):
    return norm(ctx, sub(a, b))


def angle(ctx: Any, a: Vec, b: Vec):
    """The angle between two unit vectors, accurate also near 0 and pi (atan2 of |a x b| and a . b)."""
    return ctx.atan2(norm(ctx, cross(a, b)), dot(a, b))


def vec(ctx: Any, xs: Any) -> Vec:
    v = tuple(ctx.num(x) for x in xs)
    if len(v) != 3:
        raise InputError(f"a point or vector in space has 3 coordinates, got {len(v)}")
    return v


def solve3(ctx: Any, rows: tuple, rhs: tuple) -> Vec:
    """Solve the 3 x 3 system rows . x = rhs by Cramer's rule (rows are 3-tuples); raises ZeroDivisionError
    when the determinant vanishes."""
    a, b, c = rows
    bc = cross(b, c)
    det = dot(a, bc)
    if det == 0:
        raise ZeroDivisionError("singular 3 x 3 system")
    ca = cross(c, a)
    ab = cross(a, b)
    # x = (rhs0 (b x c) + rhs1 (c x a) + rhs2 (a x b)) / det
    return tuple((rhs[0] * bc[i] + rhs[1] * ca[i] + rhs[2] * ab[i]) / det for i in range(3))


def to_floats(v: Any) -> list[float]:
    return [float(x) for x in v]


__all__ = [
    "FLOAT",
    "FloatContext",
    "MPContext",
    "add",
    "angle",
    "context_for",
    "cross",
    "dist",
    "dot",
    "mp",
    "norm",
    "real_value",
    "scale",
    "solve3",
    "sub",
    "to_floats",
    "unit",
    "vec",
]
