"""The Bernstein basis in homogeneous, binomial-scaled form, and the polynomial contexts that carry it.

symgeom stores a Bezier object of degree n in direction t by the homogeneous polynomial

    H(a, b) = sum_i binom(n, i) P_i a**(n - i) b**i,        P(t) = H(1 - t, t),

one such polynomial per coordinate (tensor products use one pair (a_d, b_d) per direction). In this form the
operators of Elber 1992, ch. 2 are single FLINT operations:

* product (2.12)-(2.14):  H1 * H2 (the binomial factors of (2.12) are absorbed by the scaling);
* degree elevation (2.8)-(2.9):  H * (a + b)**k;
* derivative (2.1)-(2.3):  dH/db - dH/da;
* subdivision / affine reparametrization:  H((1 - t0) a + (1 - t1) b, t0 a + t1 b);
* composition (6.1)-(6.3):  H(W - U, U) for an inner curve U/W;
* evaluation:  H(1 - t, t).

The control points are recovered by dividing coefficients by the binomials. This module holds the contexts and
the small helpers shared by curves and surfaces.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache, lru_cache
from math import comb

import numpy as np
from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx

from symgeom.exact.field import Field


@dataclass(frozen=True)
class BernsteinContext:
    """The FLINT context for Bezier objects with ``k`` parameter directions over ``field``.

    Variables, in lex order: the field's radicals, then ``_a0, _b0, _a1, _b1, ...`` (the homogeneous
    Bernstein variables of each direction), then the field's parameters.
    """

    field: Field
    k: int
    ctx: fmpq_mpoly_ctx
    nrad: int

    def a(self, d: int) -> int:
        """Index of the variable a_d (weight of 1 - t_d)."""
        return self.nrad + 2 * d

    def b(self, d: int) -> int:
        """Index of the variable b_d (weight of t_d)."""
        return self.nrad + 2 * d + 1

    @property
    def gens(self) -> tuple[fmpq_mpoly, ...]:
        return self.ctx.gens()

    def one_power(self, degrees: tuple[int, ...]) -> fmpq_mpoly:
        """prod_d (a_d + b_d)**n_d: the constant function 1 at the given degrees."""
        g = self.gens
        out = self.ctx.constant(1)
        for d, n in enumerate(degrees):
            if n:
                out = out * (g[self.a(d)] + g[self.b(d)]) ** n
        return out

    def to_field(self, p: fmpq_mpoly) -> fmpq_mpoly:
        """A polynomial free of Bernstein variables, moved to the field's context."""
        return p.project_to_context(self.field.ctx)

    def from_field(self, p: fmpq_mpoly) -> fmpq_mpoly:
        """A polynomial of the field's context, moved into this context."""
        return p.project_to_context(self.ctx)


@cache
def bernstein_context(field: Field, k: int) -> BernsteinContext:
    names = list(field.radical_names)
    for d in range(k):
        names += [f"_a{d}", f"_b{d}"]
    names += list(field.params)
    ctx = fmpq_mpoly_ctx.get(tuple(names), "lex")
    return BernsteinContext(field, k, ctx, field.nrad)


@lru_cache(maxsize=4096)
def binomials(n: int) -> tuple[int, ...]:
    """binom(n, i) for i = 0..n, the factors between control points and coefficients of H.

    >>> binomials(4), bernstein_matrix(2, np.array([0.5])).tolist()
    ((1, 4, 6, 4, 1), [[0.25, 0.5, 0.25]])
    """
    return tuple(comb(n, i) for i in range(n + 1))


@lru_cache(maxsize=4096)
def inverse_binomials(n: int) -> tuple[fmpq, ...]:
    return tuple(fmpq(1, comb(n, i)) for i in range(n + 1))


def bernstein_matrix(n: int, t: np.ndarray) -> np.ndarray:
    """Float Bernstein basis values B_i^n(t_k), shape (len(t), n + 1), by the stable recurrence
    B_i^n = (1 - t) B_i^{n-1} + t B_{i-1}^{n-1} (all terms non-negative on [0, 1])."""
    t = np.asarray(t, dtype=float)
    B = np.zeros((t.shape[0], n + 1))
    B[:, 0] = 1.0
    s = 1.0 - t
    for j in range(1, n + 1):
        prev = B[:, :j].copy()
        B[:, 0] = s * prev[:, 0]
        B[:, 1:j] = s[:, None] * prev[:, 1:j] + t[:, None] * prev[:, : j - 1]
        B[:, j] = t * prev[:, j - 1]
    return B


__all__ = ["BernsteinContext", "bernstein_context", "bernstein_matrix", "binomials", "inverse_binomials"]
