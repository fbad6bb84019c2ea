"""Univariate polynomials over an exact numeric field: Q, Q(i), Q(sqrt 2, i), ... (no symbolic parameters).

The liftings of Dahl 2014, eq. (2.24), live in K(i)[t] where K is the real field of the data (Q, or Q(sqrt d)
when square roots enter). :class:`UPoly` gives them exact arithmetic, division with remainder and gcd over any
such field, complex conjugation and real/imaginary parts; :meth:`UPoly.factor` factors over Q(i) (through
:class:`~symgeom.exact.gaussian.GaussianPolynomial`, Trager's method) when the coefficients lie in Q(i).

>>> from symgeom.exact import exact
>>> p = UPoly([exact("I"), 0, 1])            # t**2 + i
>>> (p * p.conjugate()).is_real()            # (t**2 + i)(t**2 - i) = t**4 + 1
True
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import fmpq, fmpq_poly

from symgeom.errors import FieldError, InputError
from symgeom.exact.field import FieldElement, Scalar, exact, shrink


def _is_zero(c: Scalar) -> bool:
    return c == 0


def _conj(c: Scalar) -> Scalar:
    return shrink(c.conjugate()) if isinstance(c, FieldElement) else c


class UPoly:
    """A univariate polynomial with exact coefficients (increasing degree) in a numeric field."""

    __slots__ = ("coeffs", "var")

    def __init__(self, coeffs: Sequence[Any] = (), var: str = "t"):
        cs = [shrink(exact(c)) for c in coeffs]
        for c in cs:
            if isinstance(c, FieldElement) and c.free_params:
                raise FieldError(f"UPoly coefficients must be numeric, got {c}")
        while cs and _is_zero(cs[-1]):
            cs.pop()
        self.coeffs = cs
        self.var = var

    @classmethod
    def _raw(cls, cs: list, var: str) -> UPoly:
        obj = object.__new__(cls)
        while cs and _is_zero(cs[-1]):
            cs.pop()
        obj.coeffs = cs
        obj.var = var
        return obj

    @classmethod
    def from_element(cls, x: Any, var: str = "t") -> UPoly:
        """From a polynomial :class:`FieldElement` in the parameter ``var`` (other parameters not allowed)."""
        x = exact(x)
        if not isinstance(x, FieldElement):
            return cls([x], var)
        F = x.field
        if set(F.params) - {var}:
            raise FieldError(f"{x} depends on parameters other than {var}")
        if not x.den.is_constant():
            raise InputError(f"{x} is not a polynomial in {var}")
        if var not in F.params:
            return cls([x], var)
        idx = F.nrad + F.params.index(var)
        from symgeom.exact.field import Field

        K = Field.get((), F.radicals)
        groups: dict[int, dict] = {}
        for mono, c in zip(x.num.monoms(), x.num.coeffs()):
            k = int(mono[idx])
            key = tuple(int(mono[i]) for i in range(F.nrad))
            g = groups.setdefault(k, {})
            g[key] = g.get(key, 0) + c
        n = max(groups) if groups else -1
        lc = x.den.leading_coefficient()
        cs: list = []
        for k in range(n + 1):
            g = groups.get(k, {})
            if not g:
                cs.append(fmpq(0))
                continue
            if K.is_rational:
                cs.append(g.get((), fmpq(0)) / lc)
            else:
                cs.append(FieldElement._make(K, K.ctx.from_dict(g), K.ctx.constant(1)).shrink() / lc)
        return cls(cs, var)

    # -- properties --------------------------------------------------------------------------------------
    def degree(self) -> int:
        return len(self.coeffs) - 1

    def is_zero(self) -> bool:
        return not self.coeffs

    def leading_coefficient(self) -> Scalar:
        return self.coeffs[-1] if self.coeffs else fmpq(0)

    def __getitem__(self, k: int) -> Scalar:
        return self.coeffs[k] if 0 <= k < len(self.coeffs) else fmpq(0)

    def __repr__(self) -> str:
        import sympy

        return sympy.sstr(sympy.expand(self.to_sympy()))

    # -- arithmetic --------------------------------------------------------------------------------------
    def _c(self, o: Any) -> UPoly:
        return o if isinstance(o, UPoly) else UPoly([o], self.var)

    def __add__(self, o: Any) -> UPoly:
        o = self._c(o)
        n = max(len(self.coeffs), len(o.coeffs))
        return UPoly._raw([shrink(self[k] + o[k]) for k in range(n)], self.var)

    __radd__ = __add__

    def __neg__(self) -> UPoly:
        return UPoly._raw([-c for c in self.coeffs], self.var)

    def __sub__(self, o: Any) -> UPoly:
        return self + (-self._c(o))

    def __rsub__(self, o: Any) -> UPoly:
        return self._c(o) - self

    def __mul__(self, o: Any) -> UPoly:
        o = self._c(o)
        if self.is_zero() or o.is_zero():
            return UPoly._raw([], self.var)
        out: list = [fmpq(0)] * (len(self.coeffs) + len(o.coeffs) - 1)
        for i, a in enumerate(self.coeffs):
            if _is_zero(a):
                continue
            for j, b in enumerate(o.coeffs):
                if not _is_zero(b):
                    out[i + j] = out[i + j] + a * b
        return UPoly._raw([shrink(c) for c in out], self.var)

    __rmul__ = __mul__

    def __pow__(self, n: int) -> UPoly:
        out = UPoly([1], self.var)
        for _ in range(n):
            out = out * self
        return out

    def __eq__(self, o: object) -> bool:
        try:
            o2 = self._c(o)
        except Exception:
            return False
        return len(self.coeffs) == len(o2.coeffs) and all(a == b for a, b in zip(self.coeffs, o2.coeffs))

    __hash__ = None  # type: ignore[assignment]

    def divmod(self, o: Any) -> tuple[UPoly, UPoly]:
        o = self._c(o)
        if o.is_zero():
            raise ZeroDivisionError("division by the zero polynomial")
        r = list(self.coeffs)
        m = o.degree()
        inv = 1 / o.leading_coefficient()
        q: list = [fmpq(0)] * max(len(r) - m, 0)
        for k in range(len(r) - m - 1, -1, -1):
            c = shrink(r[k + m] * inv)
            q[k] = c
            if _is_zero(c):
                continue
            for j in range(m + 1):
                r[k + j] = shrink(r[k + j] - c * o.coeffs[j])
        return UPoly._raw(q, self.var), UPoly._raw(r[:m], self.var)

    def exact_div(self, o: Any) -> UPoly:
        q, r = self.divmod(o)
        if not r.is_zero():
            raise InputError("polynomial division is not exact")
        return q

    def monic(self) -> UPoly:
        if self.is_zero():
            return self
        inv = 1 / self.leading_coefficient()
        return UPoly._raw([shrink(c * inv) for c in self.coeffs], self.var)

    def gcd(self, o: Any) -> UPoly:
        """Monic gcd (Euclid)."""
        a, b = self, self._c(o)
        while not b.is_zero():
            a, b = b, a.divmod(b)[1]
        return a.monic()

    def derivative(self) -> UPoly:
        return UPoly._raw([shrink(k * c) for k, c in enumerate(self.coeffs)][1:], self.var)

    def conjugate(self) -> UPoly:
        """Complex conjugate coefficients."""
        return UPoly._raw([_conj(c) for c in self.coeffs], self.var)

    def real_part(self) -> UPoly:
        return UPoly._raw([shrink(c.real) if isinstance(c, FieldElement) else c for c in self.coeffs], self.var)

    def imag_part(self) -> UPoly:
        return UPoly._raw([shrink(c.imag) if isinstance(c, FieldElement) else fmpq(0) for c in self.coeffs], self.var)

    def scale(self, c: Any) -> UPoly:
        v = exact(c)
        return UPoly._raw([shrink(x * v) for x in self.coeffs], self.var)

    def __call__(self, x: Any) -> Scalar:
        v = exact(x)
        acc: Scalar = fmpq(0)
        for c in reversed(self.coeffs):
            acc = acc * v + c
        return shrink(acc)

    def is_real(self) -> bool:
        return all(not isinstance(c, FieldElement) or c.imag == 0 for c in self.coeffs)

    # -- conversion --------------------------------------------------------------------------------------
    def field(self):
        from symgeom.exact.field import QQ

        F = QQ
        for c in self.coeffs:
            if isinstance(c, FieldElement):
                F = F.join(c.field)
        return F

    def in_gaussian_rationals(self) -> bool:
        F = self.field()
        return all(r.numeric and r.numeric_value == -1 for r in F.radicals)

    def to_gaussian(self):
        from symgeom.exact.gaussian import GaussianPolynomial, gaussian

        if not self.in_gaussian_rationals():
            raise FieldError("the coefficients are not in Q(i)")
        return GaussianPolynomial.from_coefficients([gaussian(c) for c in self.coeffs], self.var)

    @classmethod
    def from_gaussian(cls, g) -> UPoly:
        from symgeom.exact.gaussian import _I

        return cls([shrink(a + b * _I) for a, b in g.coefficients()], g.var)

    def to_fmpq_poly(self) -> fmpq_poly:
        if not all(not isinstance(c, FieldElement) for c in self.coeffs):
            raise FieldError("the coefficients are not rational")
        return fmpq_poly(list(self.coeffs))

    def to_sympy(self):
        import sympy

        from symgeom.exact.field import to_sympy

        t = sympy.Symbol(self.var)
        return sum((to_sympy(c) * t**k for k, c in enumerate(self.coeffs)), sympy.Integer(0))

    def to_element(self) -> Scalar:
        t = exact(self.var)
        acc: Scalar = fmpq(0)
        for c in reversed(self.coeffs):
            acc = acc * t + c
        return acc

    def factor_over_gaussian(self) -> tuple[Scalar, list[tuple[UPoly, int]]]:
        """(lc, [(monic irreducible factor, multiplicity)]) over Q(i); FieldError if coefficients leave Q(i)."""
        g = self.to_gaussian()
        (lr, li), fs = g.factor()
        from symgeom.exact.gaussian import _I

        lc = shrink(lr + li * _I)
        return lc, [(UPoly.from_gaussian(f), e) for f, e in fs]


__all__ = ["UPoly"]
