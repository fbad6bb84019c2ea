"""Univariate polynomials over the Gaussian rationals Q(i), with gcd and factorization.

Needed for the liftings of Dahl 2014, sec. 2.4 (eq. (2.24)): a curve on the unit sphere lifts to a pair of
polynomials in Q(i)[t], whose common factors and factorization ("as evenly as possible", Alg. 2.13) decide
the degree of the blend patch.

A polynomial ``p = A + i B`` is stored as the pair of real and imaginary parts ``A, B`` in
``flint.fmpq_poly``. Arithmetic, division with remainder and gcd are exact; factorization into irreducible
factors over Q(i) uses Trager's norm method on top of FLINT's factorization over Q: for a square-free ``g``
whose norm ``N(g) = g * conj(g)`` is square-free, the irreducible factors of ``g`` are ``gcd(g, N_j)`` for the
irreducible factors ``N_j`` of ``N(g)`` over Q (B. Trager, *Algebraic factoring and rational function
integration*, SYMSAC 1976). The result is cross-checked against sympy's ``QQ_I`` in the tests.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import fmpq, fmpq_poly

from symgeom.errors import InputError
from symgeom.exact.coerce import to_rational
from symgeom.exact.field import Field, FieldElement, _numeric_radical, exact

GaussianRational = tuple[fmpq, fmpq]

QQ_I = Field.get((), [_numeric_radical(-1)])
"""The field Q(i) as a :class:`~symgeom.exact.field.Field`."""

_I = QQ_I.radical(QQ_I.radicals[0])


def gaussian(x: Any) -> GaussianRational:
    """Coerce an exact value (int, rational, Q(i) element, ``(re, im)`` pair, string like ``'1/2 + 3*I'``) to a
    pair ``(re, im)`` of fmpq."""
    if isinstance(x, tuple) and len(x) == 2:
        return to_rational(x[0]), to_rational(x[1])
    v = exact(x)
    if isinstance(v, FieldElement):
        v = QQ_I(v)
        re, im = v.real, v.imag
        return to_rational(re), to_rational(im)
    return v, fmpq(0)


def _gmul(a: GaussianRational, b: GaussianRational) -> GaussianRational:
    return a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]


def _ginv(a: GaussianRational) -> GaussianRational:
    n = a[0] * a[0] + a[1] * a[1]
    if n == 0:
        raise ZeroDivisionError("division by zero in Q(i)")
    return a[0] / n, -a[1] / n


class GaussianPolynomial:
    """A polynomial ``re(t) + i * im(t)`` with rational ``re, im`` (univariate, over Q(i)).

    >>> p = GaussianPolynomial.from_sympy("t**2 + 1")
    >>> sorted(str(f) for f, _ in p.factor()[1])
    ['t + I', 't - I']
    """

    __slots__ = ("im", "re", "var")

    def __init__(self, re: fmpq_poly | Sequence = (), im: fmpq_poly | Sequence = (), var: str = "t"):
        self.re = re if isinstance(re, fmpq_poly) else fmpq_poly([to_rational(c) for c in re])
        self.im = im if isinstance(im, fmpq_poly) else fmpq_poly([to_rational(c) for c in im])
        self.var = var

    # -- construction ------------------------------------------------------------------------------------
    @classmethod
    def from_coefficients(cls, coeffs: Sequence[Any], var: str = "t") -> GaussianPolynomial:
        """From coefficients in increasing degree, each an exact Gaussian rational."""
        gs = [gaussian(c) for c in coeffs]
        return cls(fmpq_poly([g[0] for g in gs]), fmpq_poly([g[1] for g in gs]), var)

    @classmethod
    def from_sympy(cls, expr: Any, var: str = "t") -> GaussianPolynomial:
        """From a sympy expression (or string) polynomial in ``var`` with Gaussian rational coefficients."""
        import sympy

        from symgeom.exact.grammar import as_sympy

        e = as_sympy(expr, "polynomial")
        t = sympy.Symbol(var)
        if e.free_symbols - {t}:
            raise InputError(f"{e} has symbols other than {var}")
        P = sympy.Poly(sympy.expand(e), t, domain=sympy.QQ_I)
        coeffs = list(reversed(P.all_coeffs()))
        return cls.from_coefficients(coeffs, var)

    @classmethod
    def from_element(cls, x: Any, var: str = "t") -> GaussianPolynomial:
        """From a :class:`FieldElement` of Q(var)(i) that is a polynomial in ``var``."""
        return cls.from_sympy(exact(x).to_sympy() if isinstance(exact(x), FieldElement) else exact(x), var)

    # -- basic properties --------------------------------------------------------------------------------
    def degree(self) -> int:
        return max(self.re.degree(), self.im.degree())

    def is_zero(self) -> bool:
        return self.re.is_zero() and self.im.is_zero()

    def is_real(self) -> bool:
        return self.im.is_zero()

    def coefficient(self, k: int) -> GaussianRational:
        return self.re[k] if k <= self.re.degree() else fmpq(0), self.im[k] if k <= self.im.degree() else fmpq(0)

    def coefficients(self) -> list[GaussianRational]:
        return [self.coefficient(k) for k in range(self.degree() + 1)]

    def leading_coefficient(self) -> GaussianRational:
        if self.is_zero():
            return fmpq(0), fmpq(0)
        return self.coefficient(self.degree())

    def _new(self, re: fmpq_poly, im: fmpq_poly) -> GaussianPolynomial:
        return GaussianPolynomial(re, im, self.var)

    # -- arithmetic --------------------------------------------------------------------------------------
    def _coerce(self, o: Any) -> GaussianPolynomial:
        if isinstance(o, GaussianPolynomial):
            return o
        g = gaussian(o)
        return self._new(fmpq_poly([g[0]]), fmpq_poly([g[1]]))

    def __add__(self, o: Any) -> GaussianPolynomial:
        o = self._coerce(o)
        return self._new(self.re + o.re, self.im + o.im)

    __radd__ = __add__

    def __sub__(self, o: Any) -> GaussianPolynomial:
        o = self._coerce(o)
        return self._new(self.re - o.re, self.im - o.im)

    def __rsub__(self, o: Any) -> GaussianPolynomial:
        return self._coerce(o) - self

    def __neg__(self) -> GaussianPolynomial:
        return self._new(-self.re, -self.im)

    def __mul__(self, o: Any) -> GaussianPolynomial:
        o = self._coerce(o)
        return self._new(self.re * o.re - self.im * o.im, self.re * o.im + self.im * o.re)

    __rmul__ = __mul__

    def __pow__(self, n: int) -> GaussianPolynomial:
        from symgeom.exact.guards import check_degrees, check_exponent

        check_exponent(n, "power of a Gaussian polynomial")
        check_degrees([max(self.degree(), 0) * n], "power of a Gaussian polynomial")
        out = self._new(fmpq_poly([1]), fmpq_poly([]))
        b = self
        while n:
            if n & 1:
                out = out * b
            n >>= 1
            if n:
                b = b * b
        return out

    def scale(self, c: Any) -> GaussianPolynomial:
        g = gaussian(c)
        return self._new(self.re * g[0] - self.im * g[1], self.re * g[1] + self.im * g[0])

    def __eq__(self, o: object) -> bool:
        try:
            o2 = self._coerce(o)
        except Exception:
            return False
        return self.re == o2.re and self.im == o2.im

    def __hash__(self) -> int:
        return hash((str(self.re), str(self.im)))

    def conjugate(self) -> GaussianPolynomial:
        """The polynomial with conjugated coefficients."""
        return self._new(self.re, -self.im)

    def norm(self) -> fmpq_poly:
        """``p * conj(p) = re**2 + im**2``, a polynomial over Q."""
        return self.re * self.re + self.im * self.im

    def derivative(self) -> GaussianPolynomial:
        return self._new(self.re.derivative(), self.im.derivative())

    def divmod(self, o: Any) -> tuple[GaussianPolynomial, GaussianPolynomial]:
        """Division with remainder over Q(i)."""
        o = self._coerce(o)
        if o.is_zero():
            raise ZeroDivisionError("division by the zero polynomial")
        n, m = self.degree(), o.degree()
        r = self.coefficients()
        dq = o.coefficients()
        inv = _ginv(dq[-1])
        q = [(fmpq(0), fmpq(0))] * max(n - m + 1, 0)
        for k in range(n - m, -1, -1):
            c = _gmul(r[k + m], inv)
            q[k] = c
            if c == (0, 0):
                continue
            for j in range(m + 1):
                prod = _gmul(c, dq[j])
                r[k + j] = (r[k + j][0] - prod[0], r[k + j][1] - prod[1])
        rem = r[:m] if m > 0 else []
        return GaussianPolynomial.from_coefficients(q, self.var), GaussianPolynomial.from_coefficients(rem, self.var)

    def __floordiv__(self, o: Any) -> GaussianPolynomial:
        return self.divmod(o)[0]

    def __mod__(self, o: Any) -> GaussianPolynomial:
        return self.divmod(o)[1]

    def exact_div(self, o: Any) -> GaussianPolynomial:
        q, r = self.divmod(o)
        if not r.is_zero():
            raise InputError("division is not exact")
        return q

    def monic(self) -> GaussianPolynomial:
        if self.is_zero():
            return self
        return self.scale(_ginv(self.leading_coefficient()))

    def gcd(self, o: Any) -> GaussianPolynomial:
        """Monic greatest common divisor over Q(i) (Euclid)."""
        a, b = self, self._coerce(o)
        while not b.is_zero():
            a, b = b, a.divmod(b)[1]
        return a.monic()

    def __call__(self, z: Any) -> FieldElement | fmpq:
        """Exact value at a Gaussian rational ``z`` (returned as an element of Q(i), or an fmpq)."""
        g = gaussian(z)
        acc = (fmpq(0), fmpq(0))
        for c in reversed(self.coefficients()):
            acc = _gmul(acc, g)
            acc = (acc[0] + c[0], acc[1] + c[1])
        out = acc[0] + acc[1] * _I
        return out.shrink() if isinstance(out, FieldElement) else out

    def compose_linear(self, a: Any, b: Any) -> GaussianPolynomial:
        """``p(a*t + b)`` for Gaussian rationals ``a, b``."""
        lin = GaussianPolynomial.from_coefficients([b, a], self.var)
        out = GaussianPolynomial((), (), self.var)
        for c in reversed(self.coefficients()):
            out = out * lin + GaussianPolynomial.from_coefficients([c], self.var)
        return out

    # -- factorization -----------------------------------------------------------------------------------
    def squarefree_decomposition(self) -> list[tuple[GaussianPolynomial, int]]:
        """Yun's algorithm over Q(i): monic square-free ``f_k`` with ``p = lc * prod f_k**k``."""
        if self.degree() <= 0:
            return []
        f = self.monic()
        out = []
        a = f.gcd(f.derivative())
        b = f.exact_div(a)
        c = f.derivative().exact_div(a)
        d = c - b.derivative()
        k = 1
        while b.degree() > 0:
            a = b.gcd(d)
            b = b.exact_div(a)
            c = d.exact_div(a)
            d = c - b.derivative()
            if a.degree() > 0:
                out.append((a.monic(), k))
            k += 1
        return out

    def factor(self) -> tuple[GaussianRational, list[tuple[GaussianPolynomial, int]]]:
        """Factorization ``lc * prod f**e`` into monic irreducible factors over Q(i)."""
        if self.is_zero():
            return (fmpq(0), fmpq(0)), []
        lc = self.leading_coefficient()
        out: list[tuple[GaussianPolynomial, int]] = []
        for f, e in self.squarefree_decomposition():
            for g in _factor_squarefree(f):
                out.append((g, e))
        out.sort(key=lambda fe: (fe[0].degree(), str(fe[0])))
        return lc, out

    def is_irreducible(self) -> bool:
        _lc, fs = self.factor()
        return len(fs) == 1 and fs[0][1] == 1

    # -- conversion --------------------------------------------------------------------------------------
    def to_sympy(self):
        import sympy

        t = sympy.Symbol(self.var)
        out = sympy.Integer(0)
        for k, (a, b) in enumerate(self.coefficients()):
            c = sympy.Rational(int(a.p), int(a.q)) + sympy.I * sympy.Rational(int(b.p), int(b.q))
            out += c * t**k
        return out

    def to_element(self) -> FieldElement | fmpq:
        """As an element of the field Q(var)(i)."""
        return exact(self.to_sympy()) if not self.is_zero() else fmpq(0)

    def __repr__(self) -> str:
        import sympy

        return sympy.sstr(sympy.expand(self.to_sympy()))


def _factor_squarefree(f: GaussianPolynomial) -> list[GaussianPolynomial]:
    """Irreducible monic factors of a monic square-free polynomial over Q(i) (Trager)."""
    if f.degree() <= 1:
        return [f.monic()]
    for s in _shifts():
        g = f.compose_linear(1, (fmpq(0), fmpq(-s)))  # g(t) = f(t - s i)
        N = g.norm()
        if N.gcd(N.derivative()).degree() == 0:
            break
    else:  # pragma: no cover - a square-free polynomial has only finitely many bad shifts
        raise InputError("Trager factorization found no square-free norm")
    _c, qfactors = N.factor()
    out = []
    for Nj, _e in qfactors:
        h = g.gcd(GaussianPolynomial(Nj, fmpq_poly([]), f.var))
        if h.degree() > 0:
            out.append(h.compose_linear(1, (fmpq(0), fmpq(s))).monic())  # back: h(t + s i)
    return out


def _shifts():
    yield 0
    k = 1
    while k < 10_000:
        yield k
        yield -k
        k += 1


__all__ = ["QQ_I", "GaussianPolynomial", "GaussianRational", "gaussian"]
