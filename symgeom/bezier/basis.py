"""The Bernstein basis in binomial-scaled form, and the polynomial contexts that carry it.

symgeom stores a Bezier object of degree n in direction t by the polynomial

    h(x) = sum_i binom(n, i) P_i x**i,        P(t) = (1 - t)**n h(t / (1 - t)),

one such polynomial per coordinate (tensor products use one variable x_d per direction). ``h`` is the
homogeneous binomial-scaled form H(a, b) = sum_i binom(n, i) P_i a**(n - i) b**i at a = 1, b = x: the same
coefficients, one variable fewer per direction, so FLINT multiplies it on its dense fast path (a product of two
(32, 32) surfaces is one product of two polynomials in two variables, not of two sparse homogeneous polynomials
in four). The degree n is kept beside the polynomial. In this form the operators of Elber 1992, ch. 2 are single
FLINT operations:

* product (2.12)-(2.14):  h1 * h2 (the binomial factors of (2.12) are absorbed by the scaling);
* degree elevation (2.8)-(2.9):  h * (1 + x)**k;
* derivative (2.1)-(2.3):  dH/db - dH/da at (1, x), which is (1 + x) h' - n h by Euler's identity
  a H_a + b H_b = n H;
* subdivision, affine and Moebius reparametrization, composition (6.1)-(6.3), evaluation: the homogeneous
  substitution H(A, B) = sum_i c_i A**(n - i) B**i (:func:`substitute`): one native FLINT composition when A
  is a constant, else a divide-and-conquer sum with balanced products (:func:`homogeneous_sum`).

The control points are recovered by dividing coefficients by the binomials. This module holds the contexts and
the small helpers shared by curves and surfaces.

>>> from symgeom.exact.field import QQ
>>> bc = bernstein_context(QQ, 1)
>>> x = bc.gens[bc.x(0)]
>>> h = 2 * x  # the line P0 = 0, P1 = 2 (degree 1: binom(1, 1) * 2 * x)
>>> substitute(h, bc, {0: (bc.ctx.constant(1), bc.ctx.constant(1))}, (1,), bc) == bc.ctx.constant(2)
True
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field as dataclass_field
from functools import cache, lru_cache
from math import comb
from operator import itemgetter
from typing import Any

from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpz, fmpz_poly

from symgeom.exact.field import Field, reduce_radicals


@dataclass(frozen=True)
class BernsteinContext:
    """The FLINT context for Bezier objects with ``k`` parameter directions over ``field``.

    Variables, in lex order: the field's radicals, then ``_x0, _x1, ...`` (the scaled Bernstein variable of each
    direction), then the field's parameters.
    """

    field: Field
    k: int
    ctx: fmpq_mpoly_ctx
    nrad: int
    gens: tuple[fmpq_mpoly, ...] = dataclass_field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "gens", tuple(self.ctx.gens()))

    def x(self, d: int) -> int:
        """Index of the variable x_d (the scaled Bernstein variable of direction d)."""
        return self.nrad + d

    def lift(self, d: int) -> fmpq_mpoly:
        """1 + x_d: the homogeneous a_d + b_d, the factor of one degree elevation in direction d."""
        return 1 + self.gens[self.nrad + d]

    def one_power(self, degrees: tuple[int, ...]) -> fmpq_mpoly:
        """prod_d (1 + x_d)**n_d: the constant function 1 at the given degrees."""
        out = self.ctx.constant(1)
        for d, n in enumerate(degrees):
            if n:
                out = out * self.lift(d) ** n
        return out

    def to_field(self, p: fmpq_mpoly) -> fmpq_mpoly:
        """A polynomial free of Bernstein variables, moved to the field's context."""
        return p.project_to_context(self.field.ctx)

    def from_field(self, p: fmpq_mpoly) -> fmpq_mpoly:
        """A polynomial of the field's context, moved into this context."""
        return p.project_to_context(self.ctx)

    def free_of_bernstein(self, p: fmpq_mpoly) -> bool:
        """Does ``p`` depend on no Bernstein variable (only on the field's radicals and parameters)?"""
        if p.is_zero():
            return True
        degs = p.degrees()
        return all(degs[self.x(d)] == 0 for d in range(self.k))


@cache
def bernstein_context(field: Field, k: int) -> BernsteinContext:
    names = list(field.radical_names)
    names += [f"_x{d}" for d in range(k)]
    names += list(field.params)
    ctx = fmpq_mpoly_ctx.get(tuple(names), "lex")
    return BernsteinContext(field, k, ctx, field.nrad)


def substitute(
    p: fmpq_mpoly,
    bc: BernsteinContext,
    images: dict[int, tuple[fmpq_mpoly, fmpq_mpoly]],
    degrees: tuple[int, ...],
    target: BernsteinContext,
    keep: dict[int, int] | None = None,
    what: str = "substitution",
) -> fmpq_mpoly:
    """The homogeneous substitution (a_d, b_d) -> (A_d, B_d) for the directions d of ``images``.

    ``p`` is a scaled Bernstein polynomial of ``bc`` of the given degrees; the result, in ``target``'s context, is
    H(A, B) = sum_i c_i prod_d A_d**(n_d - i_d) B_d**i_d, with A_d, B_d polynomials of ``target``. The directions
    not substituted go to the directions ``keep[d]`` of ``target`` (default: the same index). The field's radicals
    and parameters keep their place (``target`` has the same field). The degree of the result is bounded and
    checked (:func:`~symgeom.exact.guards.check_degrees`) before any work. One native FLINT composition when every
    A_d is a constant; else the sum is taken direction after direction by :func:`homogeneous_sum` (Elber 1992,
    eq. (6.1)-(6.3) for compositions), over Q into one variable on integer polynomials.
    """
    from symgeom.exact.guards import check_degrees

    F = bc.field
    keep = dict(keep) if keep is not None else {d: d for d in range(bc.k) if d not in images}
    tnv = target.ctx.nvars()
    bound = [0] * tnv
    pd = p.degrees() if not p.is_zero() else (0,) * bc.ctx.nvars()
    for d, (A, B) in images.items():
        da = A.degrees() if not A.is_zero() else (0,) * tnv
        db = B.degrees() if not B.is_zero() else (0,) * tnv
        for j in range(tnv):
            bound[j] += degrees[d] * max(da[j], db[j])
    for d, td in keep.items():
        bound[target.x(td)] += pd[bc.x(d)]
    check_degrees(bound, what)
    if p.is_zero():
        return target.ctx.constant(0)
    if all(A.is_constant() and not A.is_zero() for A, _B in images.values()):
        return _substitute_affine(p, bc, images, degrees, target, keep)
    if F.is_rational and target.ctx.nvars() == 1:
        return _substitute_univariate(p, bc, images, degrees, target, keep)
    order = sorted(images)
    nrad, k = F.nrad, bc.k
    tk = target.k
    # group the terms by their exponents in the substituted directions; every target exponent is read from the
    # source monomial (padded by one 0 for the target directions that receive no source variable)
    src = bc.ctx.nvars()
    source_of = list(range(nrad)) + [src] * tk + [nrad + k + j for j in range(tnv - nrad - tk)]
    for d, td in keep.items():
        source_of[nrad + td] = nrad + d
    target_exponents = itemgetter(*source_of) if tnv > 1 else (lambda m: (m[source_of[0]],))
    key_of = itemgetter(*[nrad + d for d in order]) if len(order) > 1 else (lambda m: (m[nrad + order[0]],))
    groups: dict[tuple[int, ...], dict[tuple[int, ...], object]] = {}
    if tnv == 0:
        for mono, coef in zip(p.monoms(), p.coeffs()):
            groups.setdefault(key_of(mono), {})[()] = coef
    else:
        for mono, coef in zip(p.monoms(), p.coeffs()):
            groups.setdefault(key_of(mono), {})[target_exponents((*mono, 0))] = coef
    polys = {key: target.ctx.from_dict(terms) for key, terms in groups.items()}
    out = _nested_sum(polys, [(degrees[d], *images[d]) for d in order], target.ctx.constant(0))
    return reduce_radicals(F, out) if F.nrad else out


def _nested_sum(polys: dict[tuple[int, ...], Any], directions: list[tuple[int, Any, Any]], zero: Any) -> Any:
    """sum over the keys (i_0, i_1, ...) of polys[key] prod_d A_d**(n_d - i_d) B_d**i_d, for ``directions`` the
    list of (n_d, A_d, B_d): :func:`homogeneous_sum` in the first direction of the sums in the others."""
    prefixes = {key[:j] for key in polys for j in range(1, len(directions))}

    def level_sum(level: int, prefix: tuple[int, ...]) -> Any:
        n, A, B = directions[level]
        coeffs = []
        for i in range(n + 1):
            key = (*prefix, i)
            if level + 1 == len(directions):
                coeffs.append(polys.get(key))
            else:
                coeffs.append(level_sum(level + 1, key) if key in prefixes else None)
        return homogeneous_sum(coeffs, A, B, zero)

    return level_sum(0, ())


def homogeneous_sum(coeffs: list[Any], A: Any, B: Any, zero: Any) -> Any:
    """sum_i c_i A**(n - i) B**i (n = len(coeffs) - 1; ``None`` coefficients are zero), for polynomials of any
    FLINT type, by divide and conquer: blocks of 2**k consecutive terms are combined as
    Q = Q_left A**len(right) + Q_right B**len(left), so every product is balanced (the homogeneous analogue of
    FLINT's divide-and-conquer composition; Horner's rule would multiply a growing polynomial by A and B at every
    step).

    >>> from flint import fmpz_poly
    >>> x = fmpz_poly([0, 1])
    >>> homogeneous_sum([1, 2, 3], 1 + x, x, fmpz_poly([])) == (1 + x) ** 2 + 2 * (1 + x) * x + 3 * x**2
    True
    """
    blocks = list(coeffs)
    lens = [1] * len(blocks)
    apow: dict[int, Any] = {1: A}
    bpow: dict[int, Any] = {1: B}

    def power(cache: dict[int, Any], e: int) -> Any:
        if e not in cache:
            h = e // 2
            cache[e] = power(cache, h) * power(cache, e - h)
        return cache[e]

    while len(blocks) > 1:
        new, new_lens = [], []
        for j in range(0, len(blocks) - 1, 2):
            left, right = blocks[j], blocks[j + 1]
            ll, lr = lens[j], lens[j + 1]
            q = None
            if left is not None:
                q = left * power(apow, lr)
            if right is not None:
                t = right * power(bpow, ll)
                q = t if q is None else q + t
            new.append(q)
            new_lens.append(ll + lr)
        if len(blocks) % 2:
            new.append(blocks[-1])
            new_lens.append(lens[-1])
        blocks, lens = new, new_lens
    return blocks[0] if blocks and blocks[0] is not None else zero


def _substitute_affine(
    p: fmpq_mpoly,
    bc: BernsteinContext,
    images: dict[int, tuple[fmpq_mpoly, fmpq_mpoly]],
    degrees: tuple[int, ...],
    target: BernsteinContext,
    keep: dict[int, int],
) -> fmpq_mpoly:
    """:func:`substitute` when every A_d is a nonzero constant: H(A, B) = A**n h(B / A) with B / A a polynomial, so
    one native FLINT composition (evaluation at a point, restriction to an isocurve, a segment ending at t = 1)."""
    F = bc.field
    g = target.gens
    imgs: list[fmpq_mpoly] = list(g[: F.nrad])
    scale = target.ctx.constant(1)
    for d in range(bc.k):
        if d in images:
            A, B = images[d]
            c = A.leading_coefficient()
            imgs.append(B / c)
            scale = scale * c ** degrees[d]
        else:
            imgs.append(g[target.x(keep[d])])
    imgs += list(g[F.nrad + target.k :])
    out = p.compose(*imgs, ctx=target.ctx) * scale
    return reduce_radicals(F, out) if F.nrad else out


def _common_denominator(coeffs: list[fmpq]) -> fmpz:
    """The least common multiple of the denominators."""
    D = fmpz(1)
    for c in coeffs:
        q = c.q
        if q != 1:
            D = D * (q // D.gcd(q))
    return D


def _integer_poly(p: fmpq_mpoly, var: int = 0) -> tuple[fmpz_poly, fmpz]:
    """(z, D) with p = z / D, z an integer polynomial in the variable ``var`` of p (p free of the others)."""
    coeffs = p.coeffs()
    D = _common_denominator(coeffs)
    dense = [0] * (p.degrees()[var] + 1) if coeffs else []
    for mono, c in zip(p.monoms(), coeffs):
        dense[mono[var]] = c.p * (D // c.q)
    return fmpz_poly(dense), D


def _substitute_univariate(
    p: fmpq_mpoly,
    bc: BernsteinContext,
    images: dict[int, tuple[fmpq_mpoly, fmpq_mpoly]],
    degrees: tuple[int, ...],
    target: BernsteinContext,
    keep: dict[int, int],
) -> fmpq_mpoly:
    """:func:`substitute` over Q into one variable, on dense integer polynomials (``fmpz_poly``, FLINT's fastest
    product): the images are scaled to integers per direction, which scales the result by
    prod_d D_d**n_d, divided out at the end."""
    order = sorted(images)
    zimg = {}
    scale = fmpz(1)
    for d in order:
        A, B = images[d]
        za, da = _integer_poly(A) if not A.is_zero() else (fmpz_poly([]), fmpz(1))
        zb, db = _integer_poly(B) if not B.is_zero() else (fmpz_poly([]), fmpz(1))
        D = da * (db // da.gcd(db))
        zimg[d] = (za * (D // da), zb * (D // db))
        scale = scale * D ** degrees[d]
    kept = next(iter(keep), None)
    # group by the exponents of the substituted directions: integer polynomials in the kept direction
    coeffs = p.coeffs()
    L = _common_denominator(coeffs)
    groups: dict[tuple[int, ...], dict[int, fmpz]] = {}
    for mono, c in zip(p.monoms(), coeffs):
        key = tuple(mono[d] for d in order)
        e = mono[kept] if kept is not None else 0
        groups.setdefault(key, {})[e] = c.p * (L // c.q)
    polys = {}
    for key, terms in groups.items():
        dense = [0] * (max(terms) + 1)
        for e, v in terms.items():
            dense[e] = v
        polys[key] = fmpz_poly(dense)
    z = _nested_sum(polys, [(degrees[d], *zimg[d]) for d in order], fmpz_poly([]))
    out = target.ctx.from_dict({(i,): c for i, c in enumerate(z.coeffs()) if c != 0})
    return out / (L * scale)


@lru_cache(maxsize=4096)
def binomials(n: int) -> tuple[int, ...]:
    """binom(n, i) for i = 0..n, the factors between control points and coefficients of H.

    >>> binomials(4)
    (1, 4, 6, 4, 1)
    """
    return tuple(comb(n, i) for i in range(n + 1))


@lru_cache(maxsize=4096)
def inverse_binomials(n: int) -> tuple[fmpq, ...]:
    return tuple(fmpq(1, comb(n, i)) for i in range(n + 1))


__all__ = [
    "BernsteinContext",
    "bernstein_context",
    "binomials",
    "homogeneous_sum",
    "inverse_binomials",
    "substitute",
]
