"""Implicit degree and equation of a rational surface, exactly (for the degrees of sec. 5.4's dual surfaces).

For a homogeneous parametrization G = (W, X_1, X_2, X_3) over Q:

* **lower bound, proved**: at integer parameters (s, t) the homogeneous monomials W^{d-|e|} X^e are integers;
  if the matrix of N such rows has full column rank modulo a prime p it has full rank over Q, so no nonzero
  polynomial of degree <= d vanishes at those rational points of the surface -- the implicit degree exceeds d;
* **the equation, proved**: at the first degree whose matrix has a kernel mod p, the kernel is found modulo
  several primes, lifted by the Chinese remainder theorem and rational reconstruction, and accepted only when
  the polynomial P(W, X) composed with G vanishes identically (an exact FLINT composition).

So the returned degree is exact (lower bound plus a verified equation of that degree). The primes are below 2^32,
so the matrix of monomial values modulo p is built at once with numpy (a product of two residues fits in 64 bits)
and handed to FLINT's ``nmod_mat`` for the rank and the kernel; the points are drawn once, in a fixed seeded order,
and every degree uses a prefix of the same sequence.

>>> _monomials(1)
[(1, 0, 0, 0), (0, 0, 0, 1), (0, 0, 1, 0), (0, 1, 0, 0)]
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

import numpy as np
from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpz, fmpz_mat, nmod_mat

from symgeom.errors import FieldError, ResourceLimitError, VerificationError
from symgeom.isotropic.polymap import PolyVector


def _primes(count: int = 24, below: int = 2**32) -> tuple[int, ...]:
    """The largest ``count`` primes below 2^32 (FLINT's is_prime is a proof for 64-bit integers): residues
    multiply without overflow in unsigned 64-bit integers, and 24 of them give a CRT modulus of about 768 bits."""
    out = []
    x = below
    while len(out) < count:
        x -= 1
        if fmpz(x).is_prime():
            out.append(x)
    return tuple(out)


PRIMES = _primes()


def _monomials(d: int) -> list[tuple[int, int, int, int]]:
    """Exponents (w, a, b, c) of the homogeneous monomials of degree d in (W, X_1, X_2, X_3)."""
    out = []
    for a in range(d + 1):
        for b in range(d + 1 - a):
            for c in range(d + 1 - a - b):
                out.append((d - a - b - c, a, b, c))
    return out


def _integer_polys(G: PolyVector) -> list[dict[tuple[int, int], int]]:
    if set(G.field.params) - set(G.variables) or G.field.nrad:
        raise FieldError("the implicit equation is computed for surfaces with rational coefficients only")
    names = G.field.ctx.names()
    si, ti = names.index(G.variables[0]), names.index(G.variables[1])
    den = math.lcm(*(int(q.q) for c in G.coords for q in c.coeffs()))
    out = []
    for c in G.coords:
        d = {}
        for mono, q in zip(c.monoms(), c.coeffs()):
            d[(int(mono[si]), int(mono[ti]))] = int(q.p) * (den // int(q.q))
        out.append(d)
    return out


def _powers(x: int, top: int) -> list[int]:
    out = [1]
    for _ in range(top):
        out.append(out[-1] * x)
    return out


def _evaluate_powers(polys: list[dict], sp: list[int], tp: list[int]) -> list[int]:
    """The integer values of the polynomials ``{(i, j): c}`` at (s, t), given the powers of s and t."""
    return [sum(c * sp[i] * tp[j] for (i, j), c in p.items()) for p in polys]


@dataclass
class ImplicitResult:
    degree: int
    equation: fmpq_mpoly
    points: int

    def to_sympy(self):
        import sympy

        X = sympy.symbols("X1 X2 X3")
        e = 0
        for mono, c in zip(self.equation.monoms(), self.equation.coeffs()):
            e += sympy.Rational(int(c.p), int(c.q)) * X[0] ** mono[0] * X[1] ** mono[1] * X[2] ** mono[2]
        return sympy.expand(e)


class _Points:
    """Distinct points of the surface at pseudo-random integer parameters, drawn in a fixed (seeded) order: the first
    ``count`` are the same whatever is asked later, so the degrees of one search share their points (a grid would
    put the points on few curves and could give spurious low-degree equations)."""

    def __init__(self, polys: list[dict], seed: int = 1):
        self.polys = polys
        self.rng = random.Random(seed)
        self.values: list[list[int]] = []
        self.seen: set[tuple[int, ...]] = set()
        self.tries = 0
        self.top = max((max(i, j) for p in polys for (i, j) in p), default=0)

    def first(self, count: int) -> list[list[int]]:
        """The values (W, X_1, X_2, X_3) at the first ``count`` points with a nonzero weight."""
        while len(self.values) < count:
            self.tries += 1
            if self.tries > 50 * count + 1000:  # pragma: no cover
                raise ResourceLimitError("too few points with a nonzero weight")
            s, t = self.rng.randint(-60, 60), self.rng.randint(-60, 60)
            v = _evaluate_powers(self.polys, _powers(s, self.top), _powers(t, self.top))
            if v[0] != 0:
                g = math.gcd(*v) * (1 if v[0] > 0 else -1)
                key = tuple(x // g for x in v)  # the point of projective space: distinct points only
                if key not in self.seen:
                    self.seen.add(key)
                    self.values.append(v)
        return self.values[:count]


def _sample_values(polys: list[dict], count: int, seed: int = 1) -> list[list[int]]:
    """Values at the first ``count`` distinct points of :class:`_Points` with this ``seed``."""
    return _Points(polys, seed).first(count)


def _matrix_mod(vals: list[list[int]], monos: list[tuple[int, int, int, int]], p: int) -> nmod_mat:
    """The matrix of the monomials ``monos`` at the points ``vals`` modulo ``p`` (< 2^32): a column of residues per
    monomial, as products of power tables (numpy, unsigned 64-bit: no product of two residues overflows)."""
    q = np.uint64(p)
    V = np.array([[x % p for x in v] for v in vals], dtype=np.uint64)
    E = np.array(monos, dtype=np.intp)
    top = int(E.max())
    M = None
    for k in range(4):
        P = np.empty((len(vals), top + 1), dtype=np.uint64)  # P[:, e] = V[:, k]^e mod p
        P[:, 0] = 1
        for e in range(1, top + 1):
            P[:, e] = P[:, e - 1] * V[:, k] % q
        M = P[:, E[:, k]] if M is None else M * P[:, E[:, k]] % q
    return nmod_mat(fmpz_mat(len(vals), len(monos), M.ravel().tolist()), p)


def _kernel(A: nmod_mat) -> list[list[int]]:
    """A basis of the right kernel of ``A`` (FLINT's ``nullspace``), as lists of residues."""
    X, nullity = A.nullspace()
    return [[int(X[i, j]) for i in range(A.ncols())] for j in range(nullity)]


def _ratrecon(a: int, m: int) -> fmpq | None:
    """Rational reconstruction of a mod m with |num|, den <= sqrt(m/2)."""
    bound = math.isqrt(m // 2)
    r0, r1 = m, a % m
    s0, s1 = 0, 1
    while r1 > bound:
        q = r0 // r1
        r0, r1 = r1, r0 - q * r1
        s0, s1 = s1, s0 - q * s1
    if s1 == 0 or abs(s1) > bound:
        return None
    return fmpq(r1, s1) if s1 > 0 else fmpq(-r1, -s1)


def implicit_equation(G: PolyVector, max_degree: int = 12) -> ImplicitResult:
    """The implicit equation (a polynomial in X1, X2, X3 over Q) and the exact implicit degree of the surface G.

    >>> r = implicit_equation(PolyVector.from_functions(["s", "t", "s**2 + t**2"]))
    >>> r.degree, r.to_sympy()
    (2, X1**2 + X2**2 - X3)
    """
    polys = _integer_polys(G)
    points = _Points(polys)
    p0 = PRIMES[0]
    for d in range(1, max_degree + 1):
        monos = _monomials(d)
        vals = points.first(len(monos) + 30)
        A = _matrix_mod(vals, monos, p0)
        if A.rank() == len(monos):
            continue  # proved: no equation of degree d
        try:
            return _lift(G, vals, monos, d, A)
        except VerificationError:
            # a kernel mod p that is not an equation over Q: more points, and decide again
            vals = _sample_values(polys, 2 * len(monos) + 60, seed=d + 7)
            A = _matrix_mod(vals, monos, p0)
            if A.rank() == len(monos):
                continue
            return _lift(G, vals, monos, d, A)
    raise ResourceLimitError(f"the implicit degree exceeds {max_degree}")


def _lift(G: PolyVector, vals, monos, d: int, first: nmod_mat) -> ImplicitResult:
    """The equation of degree ``d`` from its kernels modulo the primes (``first``: the matrix modulo ``PRIMES[0]``,
    already built), by CRT and rational reconstruction, accepted only if it vanishes on G."""
    residues: list[list[int]] = []
    primes: list[int] = []
    last = None
    for p in PRIMES:
        ker = _kernel(first if p == PRIMES[0] else _matrix_mod(vals, monos, p))
        if len(ker) != 1:
            continue  # a bad prime (or a reducible surface: several equations)
        v = ker[0]
        k = next(i for i, x in enumerate(v) if x)
        inv = pow(v[k], -1, p)
        v = [x * inv % p for x in v]
        residues.append(v)
        primes.append(p)
        m = math.prod(primes)  # the Chinese remainder theorem
        crt = [
            sum(r[i] * (m // q) * pow(m // q, -1, q) for r, q in zip(residues, primes)) % m for i in range(len(monos))
        ]
        cand = [_ratrecon(x, m) for x in crt]
        if any(c is None for c in cand):
            continue
        if cand == last or len(primes) >= 2:
            P = _poly(cand, monos)
            if _vanishes(P, G):
                ctx = fmpq_mpoly_ctx.get(("X1", "X2", "X3"), "lex")
                aff = ctx.from_dict({(m[1], m[2], m[3]): c for c, m in zip(cand, monos) if c != 0})
                return ImplicitResult(d, _integer_primitive(aff), len(vals))
        last = cand
    raise VerificationError(f"could not lift the degree-{d} implicit equation to Q with {len(PRIMES)} primes")


def _integer_primitive(p: fmpq_mpoly) -> fmpq_mpoly:
    """p scaled to coprime integer coefficients with a positive leading coefficient."""
    q = p * math.lcm(*(int(c.q) for c in p.coeffs()))
    q = q / math.gcd(*(int(c.p) for c in q.coeffs()))
    return q if q.leading_coefficient() > 0 else -q


def _poly(cand, monos) -> fmpq_mpoly:
    ctx = fmpq_mpoly_ctx.get(("W", "X1", "X2", "X3"), "lex")
    return ctx.from_dict({m: c for c, m in zip(cand, monos) if c != 0})


def _vanishes(P: fmpq_mpoly, G: PolyVector) -> bool:
    ctx = G.field.ctx
    return P.compose(*G.coords, ctx=ctx).is_zero()


__all__ = ["ImplicitResult", "implicit_equation"]
