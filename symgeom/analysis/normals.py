"""Unit normals for offsets: exact when the norm is in the coefficient field, else rational and exactly unit.

The offset of Elber 1992, ch. 3 moves each control point along the unit normal at its node (Greville) value,
N_o(xi_i) = (-y', x') / ||C'|| (Definition 3.1, eq. (3.2)), or n = n^ / ||n^|| for surfaces (3.3). The norm is a
square root, so N_o is irrational in general (elber.md sec. 11, risk 1). symgeom's policy:

* if ||v||^2 is a square in the field of v (Q, or Q(sqrt m) for data with one square root, as the 120-degree
  arcs of Table 3.1), the normal is exact (:func:`field_sqrt`);
* otherwise it is replaced by a **rational unit vector** within about 2^-bits of the true direction: a rational
  point of the unit circle ((1 - s^2), 2 s) / (1 + s^2) or of the unit sphere (inverse stereographic projection
  of a rational (a, b)), with s, a, b rounded to multiples of 2^-bits. The vector has norm exactly 1, so the
  offset error function of sec. 3.1 stays an exact polynomial identity, and the certified error bound is
  computed exactly for the rounded normals -- the rounding only changes which approximation is certified.

Square roots and the rounding of s use FLINT ball arithmetic (arb) at a precision well above ``bits``; no float
enters a result.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import arb, ctx, fmpq

from symgeom.errors import DegenerateConfigurationError, FieldError, InputError
from symgeom.exact.field import FieldElement, Scalar, shrink


def _is_square_rational(q: fmpq) -> fmpq | None:
    if q < 0:
        return None
    from math import isqrt

    p, r = int(q.p), int(q.q)
    a, b = isqrt(p), isqrt(r)
    if a * a == p and b * b == r:
        return fmpq(a, b)
    return None


def field_sqrt(x: Scalar, field: Any = None) -> Scalar | None:
    """The square root >= 0 of x >= 0 inside x's own field, or None if there is none there.

    Supported: Q, and Q(sqrt m) with one radical and no parameters (a + b sqrt m is a square iff its norm
    a^2 - m b^2 is a rational square s^2 and (a +- s) / 2 or (a +- s) / (2 m) is one)."""
    F = x.field if isinstance(x, FieldElement) else field
    if F is None or F.is_rational or F.nrad != 1:
        if isinstance(x, FieldElement):
            if not x.is_rational():
                return None
            x = x.to_rational()
        return _is_square_rational(fmpq(x))
    if not isinstance(x, FieldElement) or x.field is not F:
        x = F(x)
    if F.params or F.nrad != 1 or F.has_imaginary_unit:
        return None
    if x.sign() < 0:
        return None
    (_, rel) = F.relations[0]
    g = F.ctx.gens()[0]
    m = fmpq(-(rel - g * g).leading_coefficient())
    r = F.radical(F.radicals[0])
    dc = fmpq(x.den.leading_coefficient())
    d = x.num.to_dict()
    a = fmpq(d.get((0,), 0)) / dc
    b = fmpq(d.get((1,), 0)) / dc
    s = _is_square_rational(a * a - m * b * b)
    if s is None:
        return None
    candidates = []
    for c in ((a + s) / 2, (a - s) / 2):  # root p + q sqrt(m) with p != 0
        p = _is_square_rational(c)
        if p:
            candidates.append(p + (b / (2 * p)) * r)
    for c in ((a + s) / (2 * m), (a - s) / (2 * m)):  # root q sqrt(m)
        q = _is_square_rational(c)
        if q:
            candidates.append((b / (2 * m * q)) + q * r)
    for root in candidates:
        if root.sign() < 0:
            root = -root
        if root * root == x:
            return shrink(root)
    return None


def _arb(x: Scalar, prec: int) -> arb:
    if isinstance(x, FieldElement):
        if x.field.params:
            raise FieldError("normals of objects with symbolic parameters: substitute the parameters first")
        return x._arb(prec)
    return arb(fmpq(x))


def _round_dyadic(x: arb, bits: int) -> fmpq:
    m, e = x.mid().man_exp()
    m, e = int(m), int(e)
    # value = m * 2^e; round to a multiple of 2^-bits
    shift = e + bits
    if shift >= 0:
        return fmpq(m << shift, 1 << bits)
    q, r = divmod(m, 1 << (-shift))
    if 2 * r >= (1 << (-shift)):
        q += 1
    return fmpq(q, 1 << bits)


def unit_vector(v: Sequence[Scalar], bits: int = 64) -> tuple[list[Scalar], bool]:
    """(u, exact): u = v / ||v|| if the norm lies in v's field (exact = True), else a rational vector of norm
    exactly 1 within about 2^-bits of v / ||v|| (exact = False). v has 2 or 3 components.

    >>> unit_vector([3, 4]), unit_vector([1, 1], bits=8)
    (([3/5, 4/5], True), ([13575/19193, 13568/19193], False))
    """
    if len(v) not in (2, 3):
        raise InputError("unit vectors are made for 2-D and 3-D vectors")
    if not isinstance(bits, int) or bits < 8:
        raise InputError("bits must be an int >= 8")
    q = sum((x * x for x in v), fmpq(0))
    if q == 0:
        raise DegenerateConfigurationError("the normal vanishes (a singular point: C' = 0 or F_u x F_v = 0)")
    F = None
    for x in v:
        if isinstance(x, FieldElement):
            F = x.field if F is None else F.join(x.field)
    r = field_sqrt(q, F)
    if r is not None:
        return [shrink(x / r) for x in v], True
    prec = 2 * bits + 64
    old = ctx.prec
    ctx.prec = prec
    try:
        c = [_arb(x, prec) for x in v]
        nrm = sum((x * x for x in c), arb(0)).sqrt()
        n = [x / nrm for x in c]
        if len(v) == 2:
            if n[0] >= 0:
                s = _round_dyadic(n[1] / (1 + n[0]), bits)
                d = 1 + s * s
                return [(1 - s * s) / d, 2 * s / d], False
            s = _round_dyadic(n[1] / (1 - n[0]), bits)
            d = 1 + s * s
            return [(s * s - 1) / d, 2 * s / d], False
        if n[2] >= 0:
            a = _round_dyadic(n[0] / (1 + n[2]), bits)
            b = _round_dyadic(n[1] / (1 + n[2]), bits)
            d = 1 + a * a + b * b
            return [2 * a / d, 2 * b / d, (1 - a * a - b * b) / d], False
        a = _round_dyadic(n[0] / (1 - n[2]), bits)
        b = _round_dyadic(n[1] / (1 - n[2]), bits)
        d = 1 + a * a + b * b
        return [2 * a / d, 2 * b / d, (a * a + b * b - 1) / d], False
    finally:
        ctx.prec = old


def merge_units(units: Sequence[tuple[list[Scalar], bool]], bits: int, cusp: str) -> tuple[list[Scalar], bool]:
    """One normal from the unit normals of the pieces that meet at a point: theirs if they agree, else the unit
    vector of their sum (a corner); ``cusp`` is the message when the sum vanishes."""
    first = units[0][0]
    if all(all(shrink(a - b) == 0 for a, b in zip(u, first)) for u, _ in units):
        return units[0]
    s = [sum((u[i] for u, _ in units), fmpq(0)) for i in range(len(first))]
    if all(x == 0 for x in s):
        raise DegenerateConfigurationError(cusp)
    return unit_vector(s, bits)


def round_rational(x: Any, bits: int | None) -> Scalar:
    """x rounded to a multiple of 2^-bits (rationals only; None or field elements: unchanged)."""
    if bits is None or isinstance(x, FieldElement):
        return x
    q = fmpq(x)
    if q.q <= (1 << bits):
        return q
    num = int(q.p) << bits
    den = int(q.q)
    k, r = divmod(num, den)
    if 2 * r >= den:
        k += 1
    return fmpq(k, 1 << bits)


__all__ = ["field_sqrt", "merge_units", "round_rational", "unit_vector"]
