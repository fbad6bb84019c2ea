r"""The irrational values of an oracle: sums of at most two square roots, and one nested root, with exact zero
and rationality tests, printable expressions and enclosures for correctly rounded decimals.

The oracle's quantities that are not rational functions of the derivatives (unit vectors, curvature of curves,
mean and principal curvatures, second fundamental form w.r.t. the unit normal, principal directions) are

* ``Root(((c, r),))``: c sqrt(r), e.g. a tangent component C'_x sqrt(1 / |C'|^2);
* ``Root(((a, r), (b, s)))``: a sqrt(r) + b sqrt(s), the principal curvatures H +- sqrt(H^2 - K);
* ``Nested(c, N)``: c / sqrt(N) with c, N in Q(sqrt D) (two-term roots with the radicands 1 and D), the
  components of a unit principal direction.

The coefficients and radicands are exact scalars of the object's field (rationals for rational input). A
decimal is correctly rounded (:func:`~symgeom.codegen.constants.decimal_string`): a rational value is rounded
exactly, an irrational one from ever narrower balls, which ends because an irrational number is never on a
rounding boundary; zero is decided exactly. Rationality is decided exactly over Q (a radicand p/q is a square
iff p q is a square integer; sqrt(r) and sqrt(s) are rationally dependent iff r s is a square), so a rational
value never goes through balls; for values over an algebraic field only zero is decided exactly.

>>> from flint import fmpq
>>> x = Root(((fmpq(3), fmpq(8)),))  # 3 sqrt(8)
>>> x.exact(), x.text(), value_decimal(x, 5)
(None, '3*sqrt(8)', '8.4853e+00')
>>> Root(((fmpq(1), fmpq(9, 4)), (fmpq(-1), fmpq(1)))).exact()  # sqrt(9/4) - 1
1/2
>>> Root(((fmpq(1), fmpq(2)), (fmpq(-1, 2), fmpq(8)))).is_zero()  # sqrt(2) - sqrt(8)/2
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from flint import arb, fmpq

from symgeom.codegen.constants import decimal_string, enclosure, exact_string
from symgeom.exact.field import FieldElement, Scalar, ball_sign, rational_sqrt, shrink
from symgeom.exact.vectors import sign as sign_of


def _is_rational(x: Scalar) -> bool:
    return isinstance(shrink(x), fmpq)


def _wrap(s: str) -> str:
    return s if all(ch.isdigit() or ch in "/." for ch in s.lstrip("-")) else f"({s})"


@dataclass(frozen=True)
class Root:
    """sum c_i sqrt(r_i) over at most two terms, r_i >= 0 (see the module docstring)."""

    terms: tuple[tuple[Scalar, Scalar], ...]

    def simplified(self) -> Root:
        """Rational square roots taken out, rationally dependent roots merged, zero terms dropped."""
        rational: Scalar = fmpq(0)
        rest: list[tuple[Scalar, Scalar]] = []
        for c, r in self.terms:
            if sign_of(c) == 0 or sign_of(r) == 0:
                continue
            s = rational_sqrt(r)
            if s is not None:
                rational = shrink(rational + c * s)
                continue
            for i, (c2, r2) in enumerate(rest):
                if _is_rational(r) and _is_rational(r2):
                    ratio = rational_sqrt(shrink(r / r2))  # sqrt(r) = ratio sqrt(r2)
                    if ratio is not None:
                        rest[i] = (shrink(c2 + c * ratio), r2)
                        break
                elif shrink(r - r2) == 0:
                    rest[i] = (shrink(c2 + c), r2)
                    break
            else:
                rest.append((c, r))
        rest = [(c, r) for c, r in rest if sign_of(c) != 0]
        return Root(((rational, fmpq(1)),) * (sign_of(rational) != 0) + tuple(rest))

    def is_zero(self) -> bool:
        """Exactly: over Q square roots of different square classes are linearly independent; over a field, two
        terms a sqrt(r) + b sqrt(s) vanish iff a^2 r = b^2 s with a, b of opposite signs."""
        t = self.simplified().terms
        if len(t) <= 1:
            return not t
        if len(t) > 2:  # pragma: no cover - the oracle builds at most two terms
            raise ValueError("at most two terms")
        (a, r), (b, s) = t
        if all(_is_rational(x) for x in (a, r, b, s)):
            return False  # independent after the merge
        return sign_of(a) == -sign_of(b) and shrink(a * a * r - b * b * s) == 0

    def exact(self) -> Scalar | None:
        """The value as an exact scalar of the field when it is one (over Q: iff it is rational), else None."""
        t = self.simplified().terms
        if not t:
            return fmpq(0)
        if len(t) == 1 and rational_sqrt(t[0][1]) is not None:
            return shrink(t[0][0] * rational_sqrt(t[0][1]))
        return fmpq(0) if self.is_zero() else None

    def text(self) -> str:
        """A sympy-readable expression, e.g. ``3*sqrt(8) - 1/2``."""
        parts = []
        for c, r in self.simplified().terms:
            cs = exact_string(c)
            root = f"sqrt({exact_string(r)})"
            parts.append(
                cs
                if rational_sqrt(r) == 1
                else root
                if cs == "1"
                else f"-{root}"
                if cs == "-1"
                else f"{_wrap(cs)}*{root}"
            )
        s = " + ".join(parts) or "0"
        return s.replace("+ -", "- ")

    def ball(self, prec: int) -> arb:
        total = arb(0)
        for c, r in self.terms:
            total += enclosure(c, prec) * enclosure(r, prec).sqrt()
        return total

    def sign(self) -> int:
        """The exact sign (zero decided exactly, then balls until they exclude 0)."""
        if self.is_zero():
            return 0
        e = self.exact()
        if e is not None:
            return sign_of(e)
        return ball_sign(self.ball, "could not decide the sign of an oracle value")


def quadratic(p: Scalar, q: Scalar, D: Scalar) -> Root:
    """p + q sqrt(D), an element of Q(sqrt D)."""
    return Root(((p, fmpq(1)), (q, D)))


@dataclass(frozen=True)
class Nested:
    """c / sqrt(N) with c = cp + cq sqrt(D) and N = Np + Nq sqrt(D) > 0."""

    c: tuple[Scalar, Scalar]
    N: tuple[Scalar, Scalar]
    D: Scalar

    def _c(self) -> Root:
        return quadratic(self.c[0], self.c[1], self.D)

    def is_zero(self) -> bool:
        return self._c().is_zero()

    def exact(self) -> Scalar | None:
        """The exact value when it is rational (decided over Q: its square c^2 / N must be a rational square)."""
        if self.is_zero():
            return fmpq(0)
        if not all(_is_rational(x) for x in (*self.c, *self.N, self.D)):
            return None
        (cp, cq), (Np, Nq), D = self.c, self.N, self.D
        sd = rational_sqrt(D)
        if sd is not None:
            c, N = cp + cq * sd, Np + Nq * sd
            root = rational_sqrt(c * c / N)
            return None if root is None else root * sign_of(c)
        # c^2 / N = (c^2 conj(N)) / (Np^2 - Nq^2 D); rational iff its sqrt(D) part vanishes
        c2p, c2q = cp * cp + cq * cq * D, 2 * cp * cq
        norm = Np * Np - Nq * Nq * D
        sq_part = c2q * Np - c2p * Nq
        if sq_part != 0:
            return None
        root = rational_sqrt((c2p * Np - c2q * Nq * D) / norm)
        return None if root is None else root * self._c().sign()

    def text(self) -> str:
        return f"({self._c().text()})/sqrt({quadratic(self.N[0], self.N[1], self.D).text()})"

    def ball(self, prec: int) -> arb:
        return self._c().ball(prec) / quadratic(self.N[0], self.N[1], self.D).ball(prec).sqrt()


Value = fmpq | FieldElement | Root | Nested
"""An oracle value: an exact scalar, or an irrational :class:`Root` or :class:`Nested`."""


def exact_of(v: Value) -> Scalar | None:
    """The exact scalar of a value, None if it is irrational."""
    return v.exact() if isinstance(v, (Root, Nested)) else shrink(v)


def value_decimal(v: Value, digits: int) -> str:
    """The value correctly rounded to ``digits`` significant digits."""
    e = exact_of(v)
    if e is not None:
        return decimal_string(e, digits)
    return decimal_string(lambda prec: v.ball(prec), digits)


def value_float(v: Value) -> float:
    """The value to about double precision (for reference scales; +-inf beyond the doubles)."""
    e = exact_of(v)
    try:
        if isinstance(e, fmpq):
            return float(e)
        b = enclosure(e, 80) if e is not None else v.ball(80)
        return float(b.mid())
    except OverflowError:
        return math.inf if value_sign(v) > 0 else -math.inf


def value_sign(v: Value) -> int:
    """The exact sign of a value."""
    return v.sign() if isinstance(v, Root) else sign_of(exact_of(v)) if exact_of(v) is not None else v._c().sign()


def value_json(v: Value, digits: int) -> dict[str, Any]:
    """``{"exact": ...}`` for an exact value or ``{"algebraic": ...}`` for an irrational one, and ``"decimal"``."""
    e = exact_of(v)
    head = {"exact": exact_string(e)} if e is not None else {"algebraic": v.text()}
    return {**head, "decimal": value_decimal(v, digits)}


__all__ = [
    "Nested",
    "Root",
    "Value",
    "exact_of",
    "quadratic",
    "value_decimal",
    "value_float",
    "value_json",
]
