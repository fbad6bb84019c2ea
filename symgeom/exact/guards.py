"""Guards around python-flint calls that can abort the interpreter.

FLINT aborts the process (``FLINT exception ... Unable to allocate memory``, exit code -6) instead of raising
when a result is too large, e.g. ``fmpq_poly([1, 1]) ** 2**40`` or composing two polynomials of degree 10^5.
Every symgeom call that raises a polynomial to a power, composes or multiplies polynomials of user-controlled
size goes through these checks first, so that an oversized request becomes a
:class:`~symgeom.errors.ResourceLimitError` instead of a crash.

The limits are deliberately generous for CAGD work (degrees in the thousands) and can be changed with
:func:`set_limits`.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

from symgeom.errors import InputError, ResourceLimitError


@dataclass
class Limits:
    """Size limits checked before calling into FLINT."""

    max_degree: int = 200_000
    """Largest degree allowed in any one variable of a result."""
    max_dense_terms: int = 50_000_000
    """Largest number of terms of the dense bound prod(deg_i + 1) of a result."""
    max_exponent: int = 1_000_000
    """Largest exponent of a power of a non-monomial polynomial."""
    max_bezier_degree: int = 5_000
    """Largest degree of a Bezier object in one direction (its binomial-scaled coefficients grow like
    binom(n, n/2), so degree 10^5 would need gigabytes)."""

    # -- user input (read by symgeom.exact.grammar and symgeom.exact.jsondata before any work) --------------
    max_text_length: int = 100_000
    """Longest expression text, in characters."""
    max_literal_digits: int = 2_000
    """Most significant digits of one number literal (every exact double needs at most 767)."""
    max_decimal_exponent: int = 2_000
    """Largest |N| of a decimal exponent ``1e-N`` (the smallest double is about 4.9e-324)."""
    max_input_power: int = 10_000
    """Largest |n| of a power ``x**n`` written in the input."""
    max_input_degree: int = 1_000
    """Largest degree (a bound from the parse) of an expression read from the input."""
    max_input_bits: int = 200_000
    """Largest size, in bits, of the numbers an expression read from the input can produce."""
    max_input_terms: int = 1_000_000
    """Most terms (a bound from the parse) of an expression read from the input, once expanded."""
    max_construction_degree: int = 24
    """Largest degree of the curves and surfaces given to the constructions whose cost grows like a high power of
    the degree (isotropic duals, canal curvature, blends along a curve of spheres)."""
    max_construction_bits: int = 256
    """Largest size, in bits, of the numbers in the data given to those constructions."""
    max_toolpath_degree: int = 15
    """Largest degree per direction of a surface given to ``symgeom toolpath`` (every interval box of the scallop
    certificate and every chord bound grows with it)."""
    max_toolpath_patches: int = 400
    """Most Bezier patches of a surface given to ``symgeom toolpath``."""
    max_scallop_boxes: int = 250_000
    """Most interval boxes the scallop certificates of one toolpath may take (about two minutes on one core)."""
    max_radicand_bits: int = 200
    """Largest numeric radicand of ``sqrt`` (square roots of numbers are factored into primes)."""
    max_nesting: int = 100
    """Deepest nesting of parentheses, signs, powers and function calls in an expression."""
    max_json_bytes: int = 64 * 2**20
    """Largest JSON input file, in bytes."""
    max_json_depth: int = 64
    """Deepest nesting of JSON arrays and objects."""
    max_json_values: int = 2_000_000
    """Most values (numbers, strings, arrays, objects) in one JSON input."""


LIMITS = Limits()


MAX_LIMIT = 10**12
"""No limit can be raised beyond this (a safety net against typing an extra zero or ten)."""


def set_limits(**kwargs: int) -> Limits:
    """Change the limits (any field of :class:`Limits`); returns the limits in force.

    >>> set_limits(max_input_degree=2000).max_input_degree
    2000
    >>> set_limits(max_input_degree=1000).max_input_degree
    1000
    """
    for k, v in kwargs.items():
        if not hasattr(LIMITS, k):
            raise InputError(f"unknown limit {k!r}; known: {', '.join(vars(LIMITS))}")
        if not isinstance(v, int) or isinstance(v, bool) or not 0 < v <= MAX_LIMIT:
            raise InputError(f"limit {k} must be a whole number from 1 to {MAX_LIMIT}, got {v!r}")
    for k, v in kwargs.items():
        setattr(LIMITS, k, v)
    return LIMITS


@contextmanager
def limits(**kwargs: int) -> Iterator[Limits]:
    """Change limits inside a ``with`` block only.

    >>> with limits(max_input_power=20):
    ...     LIMITS.max_input_power
    20
    """
    old = {k: getattr(LIMITS, k) for k in kwargs if hasattr(LIMITS, k)}
    set_limits(**kwargs)
    try:
        yield LIMITS
    finally:
        for k, v in old.items():
            setattr(LIMITS, k, v)


def parse_limit_assignments(items: Sequence[str], what: str = "--limit") -> dict[str, int]:
    """``["max_input_degree=2000", ...]`` (also comma-separated) as a dict of limits, checked.

    >>> parse_limit_assignments(["max_nesting=200,max_input_power=50"])
    {'max_nesting': 200, 'max_input_power': 50}
    """
    out: dict[str, int] = {}
    for item in items:
        for part in item.split(","):
            name, eq, value = part.strip().partition("=")
            name, value = name.strip(), value.strip()
            if not eq or not hasattr(LIMITS, name):
                raise InputError(f"{what}: expected NAME=N with NAME one of {', '.join(vars(LIMITS))}; got {part!r}")
            if not (value.isascii() and value.isdigit()) or len(value) > 13 or not 0 < int(value) <= MAX_LIMIT:
                raise InputError(f"{what}: {name} must be a whole number from 1 to {MAX_LIMIT}, got {value!r}")
            out[name] = int(value)
    return out


def check_degrees(degrees: Sequence[int], what: str = "result") -> None:
    """Refuse a result whose degree in some variable, or whose dense size, exceeds the limits."""
    dense = 1
    for d in degrees:
        if d < 0:
            continue
        if d > LIMITS.max_degree:
            raise ResourceLimitError(
                f"{what} would have degree {d} in one variable, above the limit {LIMITS.max_degree} "
                "(symgeom.exact.guards.set_limits raises it)"
            )
        dense *= d + 1
    if dense > LIMITS.max_dense_terms:
        raise ResourceLimitError(
            f"{what} could have up to {dense} terms, above the limit {LIMITS.max_dense_terms} "
            "(symgeom.exact.guards.set_limits raises it)"
        )


def _bits_of(x: Any) -> int:
    """The size in bits of an exact number: the largest numerator or denominator among its coefficients."""
    polys = (x.num, x.den) if hasattr(x, "num") and hasattr(x, "den") else (x,) if hasattr(x, "coeffs") else None
    if polys is None:
        q = x
        return max(int(q.p).bit_length(), int(q.q).bit_length()) if hasattr(q, "q") else int(q).bit_length()
    return max((max(int(c.p).bit_length(), int(c.q).bit_length()) for p in polys for c in p.coeffs()), default=1)


def check_construction_size(values: Iterable[Any], degree: int, what: str) -> None:
    """Refuse data too large for the costly constructions: degree above ``max_construction_degree`` or numbers
    above ``max_construction_bits`` (:data:`symgeom.exact.guards.LIMITS`), before any work.

    >>> check_construction_size([1, 2], 3, "--spine")
    """
    if degree > LIMITS.max_construction_degree:
        raise ResourceLimitError(
            f"{what}: degree {degree} is above the limit max_construction_degree = {LIMITS.max_construction_degree}"
            " (--limit max_construction_degree=N raises it; the cost grows like a high power of the degree)"
        )
    bits = max((_bits_of(v) for v in values), default=1)
    if bits > LIMITS.max_construction_bits:
        raise ResourceLimitError(
            f"{what}: numbers of {bits} bits, above the limit max_construction_bits = "
            f"{LIMITS.max_construction_bits} (--limit max_construction_bits=N raises it)"
        )


def check_bezier_degrees(degrees: Sequence[int], what: str = "Bezier object") -> None:
    """Refuse Bezier degrees above ``max_bezier_degree`` (and dense sizes above the term limit)."""
    for d in degrees:
        if d > LIMITS.max_bezier_degree:
            raise ResourceLimitError(
                f"{what} would have degree {d}, above the Bezier limit {LIMITS.max_bezier_degree} "
                "(symgeom.exact.guards.set_limits(max_bezier_degree=...) raises it)"
            )
    check_degrees(degrees, what)


def check_exponent(e: int, what: str = "power") -> None:
    """Refuse negative or huge exponents before ``p ** e``."""
    if not isinstance(e, int) or isinstance(e, bool):
        raise InputError(f"{what}: exponent must be an int, got {e!r}")
    if e < 0:
        raise InputError(f"{what}: negative exponent {e} (polynomials have no inverse; use a rational function)")
    if e > LIMITS.max_exponent:
        raise ResourceLimitError(f"{what}: exponent {e} exceeds the limit {LIMITS.max_exponent}")


def mpoly_degrees(p) -> list[int]:
    """Degrees of an fmpq_mpoly / fmpz_mpoly in each variable (-1 for the zero polynomial)."""
    if p.is_zero():
        return [-1] * p.context().nvars()
    return [int(d) for d in p.degrees()]


def checked_pow(p, e: int, what: str = "power"):
    """``p ** e`` for a flint polynomial after checking the size of the result."""
    check_exponent(e, what)
    if hasattr(p, "degrees"):
        degs = mpoly_degrees(p)
    else:
        degs = [int(p.degree())]
    check_degrees([d * e for d in degs], what)
    return p**e


def checked_mul(p, q, what: str = "product"):
    """``p * q`` for flint multivariate polynomials in one context after checking the result size."""
    dp, dq = mpoly_degrees(p), mpoly_degrees(q)
    check_degrees([a + b if a >= 0 and b >= 0 else -1 for a, b in zip(dp, dq)], what)
    return p * q


def checked_compose(p, images: Sequence, ctx, what: str = "composition"):
    """``p.compose(*images, ctx=ctx)`` after checking the degree of the result.

    The degree of the result in each target variable is bounded by sum_k deg_k(p) * deg(images[k]).
    """
    dp = mpoly_degrees(p)
    if len(images) != len(dp):
        raise InputError(f"{what}: {len(images)} images for a polynomial in {len(dp)} variables")
    nt = ctx.nvars()
    bound = [0] * nt
    for d, img in zip(dp, images):
        if d <= 0:
            continue
        di = mpoly_degrees(img)
        for j in range(nt):
            if di[j] > 0:
                bound[j] += d * di[j]
    check_degrees(bound, what)
    return p.compose(*images, ctx=ctx)


__all__ = [
    "LIMITS",
    "MAX_LIMIT",
    "Limits",
    "check_bezier_degrees",
    "check_construction_size",
    "check_degrees",
    "check_exponent",
    "checked_compose",
    "checked_mul",
    "checked_pow",
    "limits",
    "mpoly_degrees",
    "parse_limit_assignments",
    "set_limits",
]
