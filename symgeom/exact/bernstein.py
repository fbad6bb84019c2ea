"""Conversion between the Bernstein and the power (monomial) basis, for exact scalars.

    sum_i P_i B_i^n(t) = sum_k c_k t^k,   c_k = binom(n, k) sum_{i<=k} (-1)^(k-i) binom(k, i) P_i,
    P_i = sum_{k<=i} binom(i, k) / binom(n, k) c_k.

Tensor products apply the 1-D maps along each axis.

>>> bernstein_to_power([0, 0, 1])            # B_2^2(t) = t**2
[0, 0, 1]
>>> power_to_bernstein([0, 1], 2)            # t = (B_1^2 + 2 B_2^2) / 2
[0, 1/2, 1]
"""

from __future__ import annotations

from collections.abc import Sequence
from math import comb

from flint import fmpq, fmpq_poly, fmpz

from symgeom.exact.field import Scalar


def bernstein_to_power(P: Sequence[Scalar]) -> list[Scalar]:
    """Power-basis coefficients c_0..c_n of the Bernstein polynomial with coefficients P_0..P_n.

    Over Q one FLINT Taylor shift: with a_i = binom(n, i) P_i and A*(x) = sum_i a_i x**(n - i),
    sum_i a_i t**i (1 - t)**(n - i) = t**n A*(1/t - 1), so the power coefficients are those of A*(y - 1) in reverse
    order. Field elements (radicals, parameters) by the sum above.
    """
    n = len(P) - 1
    if all(isinstance(x, (int, fmpz, fmpq)) for x in P):
        a, c = [], 1
        for i, x in enumerate(P):
            a.append(fmpq(x) * c)
            c = c * (n - i) // (i + 1)
        shifted = fmpq_poly(a[::-1])(fmpq_poly([-1, 1]))
        return [shifted[n - j] for j in range(n + 1)]
    out: list[Scalar] = []
    for k in range(n + 1):
        acc: Scalar = fmpq(0)
        for i in range(k + 1):
            c = comb(k, i) * (-1) ** (k - i)
            if P[i] != 0:
                acc = P[i] * c + acc
        out.append(acc * comb(n, k))
    return out


def power_to_bernstein(c: Sequence[Scalar], n: int | None = None) -> list[Scalar]:
    """Bernstein coefficients of degree n (default len(c) - 1) of the polynomial sum_k c_k t^k."""
    m = len(c) - 1
    if n is None:
        n = m
    if n < m:
        # allow trailing zeros beyond the requested degree
        if any(x != 0 for x in c[n + 1 :]):
            raise ValueError(f"a polynomial of degree {m} has no Bernstein form of degree {n}")
        c = c[: n + 1]
        m = n
    out: list[Scalar] = []
    for i in range(n + 1):
        acc: Scalar = fmpq(0)
        for k in range(min(i, m) + 1):
            if c[k] != 0:
                acc = c[k] * fmpq(comb(i, k), comb(n, k)) + acc
        out.append(acc)
    return out


__all__ = ["bernstein_to_power", "power_to_bernstein"]
