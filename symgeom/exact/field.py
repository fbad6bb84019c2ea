"""Exact coefficient fields: Q(p1, ..., pk)(sqrt d1, ..., sqrt dm).

A :class:`Field` is the field of rational functions over Q in named parameters (``a``, ``b``, ``R``, ...),
extended by square roots ("radicals") of rationals or of polynomials in the parameters: Q itself, Q(a, b),
Q(i) = Q(sqrt -1), Q(sqrt 2, sqrt 3), Q(a, b)(sqrt(a**2 - b**2)), ...

Elements of Q are plain :class:`flint.fmpq`. Every other element is a :class:`FieldElement`, stored as

    num / den,   num in Q[rho_1, ..., rho_m, p_1, ..., p_k],  den in Q[p_1, ..., p_k],

with ``rho_j`` the radicals, reduced modulo ``rho_j**2 - d_j`` (degree <= 1 in every radical),
``gcd(num, den) = 1`` and ``den`` monic in the lex order. That normal form is unique, so equality is
comparison of representations, and zero testing is exact.

Radicals are canonical: a numeric square root is split into square roots of primes and of -1 (``sqrt(12) =
2*sqrt(3)``, ``sqrt(-6) = I*sqrt(2)*sqrt(3)``), so several numeric radicals always form a genuine field. A
polynomial radicand is reduced to its primitive square-free part with positive leading coefficient
(``sqrt(4*a**2 - 4*b**2) = 2*sqrt(a**2 - b**2)``). Two polynomial radicands with a common factor would make the
ring non-reduced; joining such fields raises :class:`~symgeom.errors.FieldError`.

Symbolic radicals are formal: ``sqrt(a**2 - b**2)`` is *a* square root of ``a**2 - b**2``; when the parameters are
given values, the principal square root of the value is taken (``i * sqrt(|d|)`` for negative ``d``).

All heavy arithmetic is python-flint ``fmpq_mpoly`` in one lex context per field, radicals first.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping
from fractions import Fraction
from functools import cached_property, cmp_to_key
from typing import Any, ClassVar, Union

from flint import arb, fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpz
from flint import ctx as flint_ctx

from symgeom.errors import ExactnessError, FieldError, InputError, NotRationalError
from symgeom.exact.coerce import is_float_like, plain_rational, refuse_float, to_rational
from symgeom.exact.grammar import as_sympy, parse_expression, parse_with

_IDENT = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
_MAX_FACTOR_DIGITS = 60

Scalar = Union[fmpq, "FieldElement"]


class _Later:
    """An error message written when it is shown (``str``): a message that prints a :class:`FieldElement` goes
    through sympy's printer, which a caught error (a sign test of a symbolic value) never needs."""

    __slots__ = ("make",)

    def __init__(self, make: Any):
        self.make = make

    def __str__(self) -> str:
        return self.make()

    def __repr__(self) -> str:
        return repr(self.make())

    def __reduce__(self):  # pickled (an error sent from a worker process) as the plain message
        return (str, (self.make(),))


# --------------------------------------------------------------------------------------------------------
# radicals
# --------------------------------------------------------------------------------------------------------


class Radical:
    """A canonical square root: of -1 (``I``), of a prime (``sqrt(p)``), or of a primitive square-free
    polynomial in named parameters with positive leading coefficient (``sqrt(a**2 - b**2)``).

    ``terms`` is the radicand as a sorted tuple of ``(monomial, coefficient)`` with monomials as sorted
    ``(name, exponent)`` tuples, independent of any polynomial context; it is the identity of the radical.
    """

    __slots__ = ("name", "numeric", "params", "terms")

    def __init__(self, terms: tuple, name: str | None = None):
        self.terms = terms
        params = sorted({n for mono, _ in terms for n, _e in mono})
        self.params = tuple(params)
        self.numeric = not params
        if name is None:
            name = _radical_name(terms)
        self.name = name

    @property
    def key(self) -> tuple:
        return (0 if self.numeric else 1, self.numeric_value if self.numeric else 0, self.name, self.terms)

    @property
    def numeric_value(self) -> int:
        """The radicand of a numeric radical (-1 or a prime)."""
        if not self.numeric:
            raise FieldError(f"radical {self.name} is symbolic")
        return int(self.terms[0][1].p) if self.terms else 0

    def radicand_in(self, ctx: fmpq_mpoly_ctx) -> fmpq_mpoly:
        """The radicand as a polynomial in ``ctx`` (which must contain the radical's parameters)."""
        names = ctx.names()
        index = {n: i for i, n in enumerate(names)}
        d = {}
        for mono, c in self.terms:
            e = [0] * len(names)
            for n, k in mono:
                e[index[n]] = k
            d[tuple(e)] = c
        return ctx.from_dict(d)

    def radicand_sympy(self):
        import sympy

        out = sympy.Integer(0)
        for mono, c in self.terms:
            t = sympy.Rational(int(c.p), int(c.q))
            for n, k in mono:
                t *= sympy.Symbol(n) ** k
            out += t
        return out

    def to_sympy(self):
        import sympy

        if self.numeric and self.numeric_value == -1:
            return sympy.I
        return sympy.sqrt(self.radicand_sympy())

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Radical) and self.terms == other.terms

    def __hash__(self) -> int:
        return hash(self.terms)

    def __repr__(self) -> str:
        return f"Radical({self.name})"


def _radical_name(terms: tuple) -> str:
    if len(terms) == 1 and not terms[0][0]:
        v = int(terms[0][1].p)
        return "I" if v == -1 else f"sqrt({v})"
    import sympy

    r = Radical.__new__(Radical)
    r.terms = terms
    return f"sqrt({sympy.sstr(Radical.radicand_sympy(r))})"


def _terms_of(p: fmpq_mpoly) -> tuple:
    names = p.context().names()
    out = []
    for mono, c in p.to_dict().items():
        out.append((tuple((names[i], int(e)) for i, e in enumerate(mono) if e), c))
    out.sort(key=lambda t: (t[0], (int(t[1].p), int(t[1].q))))
    return tuple(out)


# --------------------------------------------------------------------------------------------------------
# fields
# --------------------------------------------------------------------------------------------------------


def _check_param_name(n: str) -> str:
    if not isinstance(n, str) or not _IDENT.match(n):
        raise InputError(
            f"parameter name {n!r} is not allowed: use an identifier starting with a letter (e.g. 'a', 'R', 'v0')"
        )
    if n == "I":
        raise InputError("'I' is reserved for the imaginary unit; choose another parameter name")
    return n


class Field:
    """The field Q(params)(radicals). Construct with :meth:`get`; fields are cached and compared by identity.

    >>> F = Field.get(params=("a", "b"))
    >>> a, b = F.gens()
    >>> (a**2 - b**2) / (a - b)
    a + b
    """

    _cache: ClassVar[dict] = {}

    params: tuple[str, ...]
    radicals: tuple[Radical, ...]

    def __new__(cls, *args, **kwargs):  # pragma: no cover - use Field.get
        raise TypeError("use Field.get(params=..., radicals=...) or symgeom.exact.QQ")

    @classmethod
    def get(cls, params: Iterable[str] = (), radicals: Iterable[Radical] = ()) -> Field:
        """The field Q(params)(radicals); params are sorted, radicals are canonical :class:`Radical` objects
        (make them with :meth:`sqrt`)."""
        ps = tuple(sorted({_check_param_name(p) for p in params}))
        rs_set = {}
        for r in radicals:
            if not isinstance(r, Radical):
                raise InputError("radicals must be Radical objects; use Field.sqrt(x) to adjoin a square root")
            rs_set[r.terms] = r
        rs = tuple(sorted(rs_set.values(), key=lambda r: r.key))
        for r in rs:
            missing = set(r.params) - set(ps)
            if missing:
                ps = tuple(sorted(set(ps) | missing))
        key = (ps, tuple(r.terms for r in rs))
        f = cls._cache.get(key)
        if f is None:
            _check_independent(rs)
            names = [r.name for r in rs]
            if set(names) & set(ps):
                raise InputError(f"radical names {names} clash with parameter names {ps}")
            f = object.__new__(cls)
            f.params = ps
            f.radicals = rs
            f._key = key
            f.ctx = fmpq_mpoly_ctx.get(tuple(names) + ps, "lex")
            cls._cache[key] = f
        return f

    # -- structure ---------------------------------------------------------------------------------------
    @property
    def is_rational(self) -> bool:
        """True for Q itself (elements are plain fmpq)."""
        return not self.params and not self.radicals

    @property
    def nrad(self) -> int:
        return len(self.radicals)

    @cached_property
    def radical_names(self) -> tuple[str, ...]:
        return tuple(r.name for r in self.radicals)

    @cached_property
    def relations(self) -> tuple[tuple[int, fmpq_mpoly], ...]:
        """``(index, rho**2 - d)`` for each radical, as polynomials of :attr:`ctx`."""
        gens = self.ctx.gens()
        return tuple((i, gens[i] ** 2 - r.radicand_in(self.ctx)) for i, r in enumerate(self.radicals))

    @cached_property
    def conjugators(self) -> tuple[tuple, ...]:
        """For each radical, the images of the generators that flip its sign."""
        gens = self.ctx.gens()
        out = []
        for i in range(self.nrad):
            imgs = list(gens)
            imgs[i] = -gens[i]
            out.append(tuple(imgs))
        return tuple(out)

    @property
    def has_imaginary_unit(self) -> bool:
        return any(r.numeric and r.numeric_value == -1 for r in self.radicals)

    @property
    def is_real(self) -> bool:
        """True if the field is (a formally) real field: no imaginary unit among the radicals."""
        return not self.has_imaginary_unit

    def join(self, *others: Field) -> Field:
        """The smallest field containing this one and ``others``."""
        ps = set(self.params)
        rs = list(self.radicals)
        for o in others:
            if o is self:
                continue
            ps |= set(o.params)
            rs.extend(o.radicals)
        return Field.get(ps, rs)

    def contains(self, other: Field) -> bool:
        return set(other.params) <= set(self.params) and set(r.terms for r in other.radicals) <= set(
            r.terms for r in self.radicals
        )

    # -- elements ----------------------------------------------------------------------------------------
    def gens(self) -> tuple[Scalar, ...]:
        """The parameters as elements of this field."""
        return tuple(self.param(p) for p in self.params)

    def param(self, name: str) -> FieldElement:
        if name not in self.params:
            raise InputError(f"{name!r} is not a parameter of {self}")
        g = self.ctx.gens()[self.nrad + self.params.index(name)]
        return FieldElement._raw(self, g, self.ctx.constant(1))

    def radical(self, r: Radical) -> FieldElement:
        idx = [x.terms for x in self.radicals].index(r.terms)
        return FieldElement._raw(self, self.ctx.gens()[idx], self.ctx.constant(1))

    def zero(self) -> Scalar:
        return fmpq(0) if self.is_rational else FieldElement._raw(self, self.ctx.constant(0), self.ctx.constant(1))

    def one(self) -> Scalar:
        return fmpq(1) if self.is_rational else FieldElement._raw(self, self.ctx.constant(1), self.ctx.constant(1))

    def __call__(self, x: Any) -> Scalar:
        """Coerce ``x`` into this field (floats refused). Strings and sympy expressions may use the field's
        parameters and radicals."""
        if self.is_rational:
            if type(x) is fmpq:
                return x
            if isinstance(x, FieldElement):
                return x.to_rational()
            v = exact(x)
            if isinstance(v, FieldElement):
                return v.to_rational() if v.is_rational() else _not_in(v, self)
            return v
        if isinstance(x, FieldElement):
            if x.field is self:
                return x
            if not self.contains(x.field):
                _not_in(x, self)
            return x._embed(self)
        if isinstance(x, (int, fmpq, fmpz, Fraction)) and not isinstance(x, bool):
            return FieldElement._raw(self, self.ctx.constant(to_rational(x)), self.ctx.constant(1))
        v = exact(x)
        return self(v)

    def from_polynomials(self, num: fmpq_mpoly, den: fmpq_mpoly | None = None) -> Scalar:
        """The element num/den for polynomials in :attr:`ctx` (den free of radicals)."""
        if den is None:
            den = self.ctx.constant(1)
        return FieldElement._make(self, num, den)

    def sqrt(self, x: Any) -> tuple[Scalar, Field]:
        """A square root of ``x`` (an element of Q(params)), and the field it lives in (this field extended
        by the radical, or this field itself when ``x`` is a square)."""
        return sqrt_of(self(x) if not isinstance(x, FieldElement) else x, self)

    def __repr__(self) -> str:
        if self.is_rational:
            return "QQ"
        inner = ", ".join(self.params)
        s = f"QQ({inner})" if inner else "QQ"
        if self.radicals:
            s += "(" + ", ".join(r.name for r in self.radicals) + ")"
        return s

    def __reduce__(self):
        return (Field.get, (self.params, self.radicals))


def _check_independent(rs: tuple[Radical, ...]) -> None:
    poly = [r for r in rs if not r.numeric]
    if len(poly) < 2:
        return
    names = sorted({p for r in poly for p in r.params})
    ctx = fmpq_mpoly_ctx.get(tuple(names), "lex")
    polys = [r.radicand_in(ctx) for r in poly]
    for i in range(len(polys)):
        for j in range(i + 1, len(polys)):
            g = polys[i].gcd(polys[j])
            if not g.is_constant():
                raise FieldError(
                    f"the radicals {poly[i].name} and {poly[j].name} are not independent (their radicands share "
                    f"the factor {g}); write them in terms of square roots of coprime polynomials"
                )


def _not_in(x: Any, F: Field):
    raise FieldError(_Later(lambda: f"{x} is not an element of {F}; its field is {getattr(x, 'field', 'QQ')}"))


QQ = Field.get()


# --------------------------------------------------------------------------------------------------------
# elements
# --------------------------------------------------------------------------------------------------------


def ball_sign(ball: Any, what: Any = "a nonzero number") -> int:
    """The sign of a real number known to be nonzero, from balls ``ball(prec)`` refined until they exclude 0.

    >>> ball_sign(lambda prec: arb(2).sqrt() - 1)
    1
    """
    prec = 64
    while prec <= 1 << 20:
        b = ball(prec)
        if b > 0:
            return 1
        if b < 0:
            return -1
        prec *= 2
    raise FieldError(what)  # pragma: no cover - impossible for a nonzero algebraic number of sane size


class FieldElement:
    """An element num/den of a :class:`Field` other than Q, in normal form (see the module docstring).

    Supports ``+ - * / **`` with ints, rationals and elements of other fields (the result lives in the
    joined field), exact ``==``, ``sign()`` and ordering for real numeric elements, ``subs`` for parameters,
    and conversion to sympy, mpmath and arb.
    """

    __slots__ = ("den", "field", "num")

    field: Field
    num: fmpq_mpoly
    den: fmpq_mpoly

    # -- construction ------------------------------------------------------------------------------------
    @classmethod
    def _raw(cls, field: Field, num: fmpq_mpoly, den: fmpq_mpoly) -> FieldElement:
        e = object.__new__(cls)
        e.field = field
        e.num = num
        e.den = den
        return e

    @classmethod
    def _make(cls, field: Field, num: fmpq_mpoly, den: fmpq_mpoly) -> FieldElement:
        """Normalise num/den (den free of radicals, nonzero) and wrap it."""
        if field.nrad:
            num = reduce_radicals(field, num)
        if den.is_constant():
            c = den.leading_coefficient()
            if c == 0:
                raise ZeroDivisionError("division by zero in " + repr(field))
            if c != 1:
                num = num / c
            return cls._raw(field, num, field.ctx.constant(1))
        if num.is_zero():
            return cls._raw(field, num, field.ctx.constant(1))
        g = num.gcd(den)
        if not g.is_constant():
            num = num / g
            den = den / g
        c = den.leading_coefficient()
        if c != 1:
            num = num / c
            den = den / c
        return cls._raw(field, num, den)

    def _embed(self, F: Field) -> FieldElement:
        return FieldElement._raw(F, self.num.project_to_context(F.ctx), self.den.project_to_context(F.ctx))

    # -- predicates --------------------------------------------------------------------------------------
    def is_zero(self) -> bool:
        return self.num.is_zero()

    def is_rational(self) -> bool:
        return self.num.is_constant() and self.den.is_constant()

    def is_polynomial(self) -> bool:
        """True if this is a polynomial in the parameters (and radicals)."""
        return self.den.is_constant()

    def to_rational(self) -> fmpq:
        if not self.is_rational():
            raise NotRationalError(_Later(lambda: f"{self} is not a rational number"))
        return self.num.leading_coefficient() if not self.num.is_zero() else fmpq(0)

    @property
    def free_params(self) -> tuple[str, ...]:
        names = self.field.ctx.names()
        used = set()
        for p in (self.num, self.den):
            if p.is_zero():
                continue
            for i, d in enumerate(p.degrees()):
                if d > 0:
                    used.add(names[i])
        return tuple(n for n in self.field.params if n in used)

    @property
    def used_radicals(self) -> tuple[Radical, ...]:
        if self.num.is_zero():
            return ()
        degs = self.num.degrees()
        return tuple(r for i, r in enumerate(self.field.radicals) if degs[i] > 0)

    def shrink(self) -> Scalar:
        """The same number in the smallest field that contains it (an fmpq when it is rational)."""
        if self.is_rational():
            return self.to_rational()
        F = Field.get(self.free_params, self.used_radicals)
        if F is self.field:
            return self
        return FieldElement._raw(F, self.num.project_to_context(F.ctx), self.den.project_to_context(F.ctx))

    # -- arithmetic --------------------------------------------------------------------------------------
    def _other(self, o: Any) -> tuple[FieldElement, FieldElement] | None:
        if isinstance(o, FieldElement):
            if o.field is self.field:
                return self, o
            F = self.field.join(o.field)
            return self._embed(F) if F is not self.field else self, o._embed(F) if F is not o.field else o
        if isinstance(o, bool):
            return None
        if isinstance(o, (int, fmpq, fmpz)):
            c = fmpq(o)
            return self, FieldElement._raw(self.field, self.field.ctx.constant(c), self.field.ctx.constant(1))
        if isinstance(o, Fraction):
            c = fmpq(o.numerator, o.denominator)
            return self, FieldElement._raw(self.field, self.field.ctx.constant(c), self.field.ctx.constant(1))
        if is_float_like(o):
            refuse_float(o, "operand")
        return None

    def __add__(self, o: Any):
        pr = self._other(o)
        if pr is None:
            return NotImplemented
        a, b = pr
        F = a.field
        if a.den == b.den:
            return FieldElement._make(F, a.num + b.num, a.den)
        return FieldElement._make(F, a.num * b.den + b.num * a.den, a.den * b.den)

    __radd__ = __add__

    def __neg__(self) -> FieldElement:
        return FieldElement._raw(self.field, -self.num, self.den)

    def __pos__(self) -> FieldElement:
        return self

    def __sub__(self, o: Any):
        pr = self._other(o)
        if pr is None:
            return NotImplemented
        a, b = pr
        if a.den == b.den:
            return FieldElement._make(a.field, a.num - b.num, a.den)
        return FieldElement._make(a.field, a.num * b.den - b.num * a.den, a.den * b.den)

    def __rsub__(self, o: Any):
        pr = self._other(o)
        if pr is None:
            return NotImplemented
        a, b = pr
        return b - a

    def __mul__(self, o: Any):
        pr = self._other(o)
        if pr is None:
            return NotImplemented
        a, b = pr
        return FieldElement._make(a.field, a.num * b.num, a.den * b.den)

    __rmul__ = __mul__

    def inverse(self) -> FieldElement:
        """1/self: the numerator is made free of radicals by multiplying with its conjugates."""
        if self.num.is_zero():
            raise ZeroDivisionError(f"division by zero in {self.field}")
        F = self.field
        num, den = self.num, self.den
        if F.nrad:
            degs = num.degrees()
            for i in range(F.nrad):
                if degs[i] > 0:
                    c = num.compose(*F.conjugators[i])
                    num = reduce_radicals(F, num * c)
                    den = reduce_radicals(F, den * c)
                    degs = num.degrees() if not num.is_zero() else degs
        # now num is free of radicals: swap
        return FieldElement._make(F, den, num)

    def __truediv__(self, o: Any):
        pr = self._other(o)
        if pr is None:
            return NotImplemented
        a, b = pr
        return a * b.inverse()

    def __rtruediv__(self, o: Any):
        pr = self._other(o)
        if pr is None:
            return NotImplemented
        a, b = pr
        return b * a.inverse()

    def __pow__(self, n: int):
        if not isinstance(n, int) or isinstance(n, bool):
            raise InputError(f"exponent must be an int, got {n!r}")
        from symgeom.exact.guards import check_exponent

        if n < 0:
            return self.inverse() ** (-n)
        check_exponent(n, "power of a field element")
        result = self.field.one()
        base = self
        while n:
            if n & 1:
                result = base * result
            n >>= 1
            if n:
                base = base * base
        return result

    def conjugate(self) -> FieldElement:
        """Complex conjugate (I -> -I); the identity on fields without the imaginary unit."""
        F = self.field
        for i, r in enumerate(F.radicals):
            if r.numeric and r.numeric_value == -1:
                return FieldElement._raw(F, self.num.compose(*F.conjugators[i]), self.den)
        return self

    def radical_conjugate(self, radical: Radical) -> FieldElement:
        """The image under sqrt(d) -> -sqrt(d) for one radical of the field."""
        F = self.field
        idx = [r.terms for r in F.radicals].index(radical.terms)
        return FieldElement._raw(F, self.num.compose(*F.conjugators[idx]), self.den)

    @property
    def real(self) -> Scalar:
        F = self.field
        if not F.has_imaginary_unit:
            return self
        out = (self + self.conjugate()) / 2
        return out.shrink() if isinstance(out, FieldElement) else out

    @property
    def imag(self) -> Scalar:
        F = self.field
        if not F.has_imaginary_unit:
            return F.zero()
        i = next(F.radical(r) for r in F.radicals if r.numeric and r.numeric_value == -1)
        out = (self - self.conjugate()) / (2 * i)
        return out.shrink() if isinstance(out, FieldElement) else out

    # -- comparison --------------------------------------------------------------------------------------
    def __eq__(self, o: object) -> bool:
        if isinstance(o, FieldElement) and o.field is self.field:
            return self.num == o.num and self.den == o.den
        try:
            pr = self._other(o)
        except Exception:
            return False
        if pr is None:
            return NotImplemented
        a, b = pr
        return a.num == b.num and a.den == b.den

    def __ne__(self, o: object) -> bool:
        r = self.__eq__(o)
        return r if r is NotImplemented else not r

    def __hash__(self) -> int:
        if self.is_rational():
            return hash(self.to_rational())
        s = self.shrink()
        return hash((s.field._key, str(s.num), str(s.den)))

    def sign(self) -> int:
        """The sign (-1, 0, 1) of a real element without parameters, decided exactly.

        The zero test is exact (normal form); a nonzero value is then evaluated in ball arithmetic at
        increasing precision until the ball excludes zero, which must happen.
        """
        if self.num.is_zero():
            return 0
        if self.free_params:
            raise FieldError(_Later(lambda: f"the sign of {self} depends on the parameters {self.free_params}"))
        if self.field.has_imaginary_unit and not self.imag == 0:
            raise FieldError(_Later(lambda: f"{self} is not real; complex numbers have no sign"))
        val = self.real if self.field.has_imaginary_unit else self
        if not isinstance(val, FieldElement):
            return (val > 0) - (val < 0)
        return ball_sign(val._arb, _Later(lambda: f"could not decide the sign of {self}"))

    def _cmp(self, o: Any) -> int:
        d = self - o
        if isinstance(d, FieldElement):
            return d.sign()
        return (d > 0) - (d < 0)

    def __lt__(self, o: Any) -> bool:
        return self._cmp(o) < 0

    def __le__(self, o: Any) -> bool:
        return self._cmp(o) <= 0

    def __gt__(self, o: Any) -> bool:
        return self._cmp(o) > 0

    def __ge__(self, o: Any) -> bool:
        return self._cmp(o) >= 0

    def __abs__(self):
        return -self if self.sign() < 0 else self

    def __bool__(self) -> bool:
        return not self.num.is_zero()

    # -- numerics ----------------------------------------------------------------------------------------
    def _arb(self, prec: int, values: Mapping[str, Any] | None = None) -> arb:
        """Ball enclosure of a real element (parameters must be given in ``values``)."""
        old = flint_ctx.prec
        flint_ctx.prec = prec + 10
        try:
            F = self.field
            roots = []
            for r in F.radicals:
                if r.numeric:
                    v = r.numeric_value
                    if v == -1:
                        roots.append(_ImaginaryUnitGuard())
                    else:
                        roots.append(arb(v).sqrt())
                else:
                    roots.append(None)
            pv = [arb(_to_arb_input(values[p])) if values and p in values else None for p in F.params]

            def ev(poly: fmpq_mpoly) -> arb:
                total = arb(0)
                for mono, c in poly.to_dict().items():
                    t = arb(c.p) / arb(c.q)
                    for i, e in enumerate(mono):
                        if not e:
                            continue
                        if i < F.nrad:
                            if isinstance(roots[i], _ImaginaryUnitGuard):
                                raise FieldError("ball evaluation of a complex element; use to_complex()")
                            if roots[i] is None:
                                d = F.radicals[i]
                                val = _eval_radicand_arb(d, values)
                                if val < 0:
                                    raise FieldError(f"radicand of {d.name} is negative at these values")
                                roots[i] = val.sqrt()
                            t *= roots[i] ** int(e)
                        else:
                            x = pv[i - F.nrad]
                            if x is None:
                                raise FieldError(f"parameter {F.params[i - F.nrad]} has no value")
                            t *= x ** int(e)
                    total += t
                return total

            return ev(self.num) / ev(self.den)
        finally:
            flint_ctx.prec = old

    def to_mpmath(self, dps: int = 30):
        """The value as an mpmath ``mpf`` (``mpc`` if complex), correct to about ``dps`` digits."""
        import mpmath

        bits = (dps * 333) // 100 + 30
        if self.field.has_imaginary_unit:
            re, im = self.real, self.imag
            with mpmath.workdps(dps + 5):
                return mpmath.mpc(_arb_to_mpmath(re, bits, dps), _arb_to_mpmath(im, bits, dps))
        with mpmath.workdps(dps + 5):
            return _arb_to_mpmath(self, bits, dps)

    def __float__(self) -> float:
        """The nearest double: a numeric output of an exact value, never an input to exact arithmetic (operands
        that are floats are refused, see ``_other``). Balls of growing precision around the value until both of their
        ends round to the same double: the nearest double, never a double rounding, even under cancellation.

        >>> float(exact("sqrt(2)")) == 2 ** 0.5, float(exact("(1 + sqrt(5))/2")) == (1 + 5 ** 0.5) / 2
        (True, True)
        """
        v: Scalar = self
        if self.field.has_imaginary_unit:
            if self.imag != 0:
                raise FieldError(_Later(lambda: f"{self} is not a real number"))
            v = self.real
        if isinstance(v, FieldElement) and v.is_rational():
            v = v.to_rational()
        if not isinstance(v, FieldElement):
            return _nearest_double(fmpq(v))
        for prec in (80, 256, 1024, 4096, 16384):  # more bits where the value cancels
            ball = v._arb(prec)
            with flint_ctx.workprec(2 * prec + 64):  # the ends exactly (arb rounds them to the working precision)
                lower, upper = ball.lower(), ball.upper()
            ends = []
            for end in (lower, upper):
                m, e = end.man_exp()
                ends.append(_nearest_double(fmpq(int(m) * 2 ** int(e)) if e >= 0 else fmpq(int(m), 2 ** -int(e))))
            if ends[0] == ends[1]:  # both ends of a ball around v round to one double: so does v
                return ends[0]
        raise FieldError(f"cannot round {v} to a double")  # pragma: no cover - 16384 bits separate any tie

    def to_complex(self) -> complex:
        """The value as a Python complex (numeric output, like ``float``)."""
        if not self.field.has_imaginary_unit:
            return complex(float(self))
        re, im = self.real, self.imag
        return complex(float(re), float(im))

    # -- substitution ------------------------------------------------------------------------------------
    def subs(self, values: Mapping[str, Any]) -> Scalar:
        """Substitute exact values (or field elements) for parameters; radicals of the values are re-made
        canonical (e.g. sqrt(a**2 - b**2) at a=5, b=3 is 4)."""
        F = self.field
        vals = {}
        for k, v in values.items():
            if k not in F.params:
                raise InputError(f"{k!r} is not a parameter of {F}")
            vals[k] = exact(v)
        return _substitute(self, vals)

    # -- conversion --------------------------------------------------------------------------------------
    def to_sympy(self):
        return _to_sympy_value(self)

    def __repr__(self) -> str:
        """sympy's printer on :meth:`to_sympy` (``2*sqrt(2)/3 + 5/3``); a rational or a single term ``c*g`` (``g`` a
        parameter power, ``I`` or the square root of a prime) is written here directly, as that printer writes
        it, without importing sympy."""
        text = _short_text(self)
        if text is not None:
            return text
        import sympy

        return sympy.sstr(self.to_sympy())

    __str__ = __repr__

    def _sympy_(self):
        return self.to_sympy()

    def __reduce__(self):
        return (_rebuild_element, (self.field, str(self.to_sympy())))


class _ImaginaryUnitGuard:
    pass


def _term_text(p: int, q: int, g: str | None) -> str:
    """sympy's text of the term ``(p/q) * g`` (``g`` printed without parentheses, or None for 1)."""
    if g is None:
        return str(p) if q == 1 else f"{p}/{q}"
    sign, p = ("-", -p) if p < 0 else ("", p)
    if p == 1:
        return f"{sign}{g}" if q == 1 else f"{sign}{g}/{q}"
    return f"{sign}{p}*{g}" if q == 1 else f"{sign}{p}*{g}/{q}"


def _short_text(x: FieldElement) -> str | None:
    """sympy's text of ``x`` when ``x`` is rational (``p``, ``p/q``), one term ``c*g`` with ``g`` a parameter
    power (``a``, ``a**2``), ``I`` or ``sqrt(p)`` for a prime p (``-3*a/2``, ``sqrt(2)/2``, ``2*I``), or a real
    number of several terms :func:`_real_sum_text` writes; else None (sympy's printer writes it)."""
    if not x.den.is_constant():
        return None
    if x.num.is_zero():
        return "0"
    terms = x.num.to_dict()
    if len(terms) != 1:
        return _real_sum_text(x, terms)
    ((mono, c),) = terms.items()
    used = [(i, int(e)) for i, e in enumerate(mono) if e]
    if len(used) > 1:
        return _real_sum_text(x, terms)
    c = c / x.den.leading_coefficient()
    p, q = int(c.p), int(c.q)
    if not used:
        return _term_text(p, q, None)
    ((i, e),) = used
    F = x.field
    if i < F.nrad:
        if not F.radicals[i].numeric:
            return None
        g = F.radicals[i].name
    else:
        name = F.params[i - F.nrad]
        g = name if e == 1 else f"{name}**{e}"
    return _term_text(p, q, g)


def _real_sum_text(x: FieldElement, terms: dict) -> str | None:
    """sympy's text of a real number ``sum c_k sqrt(P_k)`` of several terms (square roots of primes only, no
    parameters, no ``I``), else None.

    sympy multiplies the square roots of each term into one, ``sqrt(2)*sqrt(5) = sqrt(10)``; its printer orders
    the terms of such a sum by their value as floats (``Expr.as_ordered_terms``: they are all numbers), except that
    ``q + c*sqrt(P)`` with ``q > 0 > c`` keeps the rational first (``16/9 - 2*sqrt(10)/9``), and joins them with
    `` + `` and `` - ``. The terms are compared exactly (sign, then c**2 P); terms closer in value than one part in
    10^9 (where the float order could be sympy's argument order instead) are left to sympy."""
    F = x.field
    if F.params or any(not r.numeric or r.numeric_value == -1 for r in F.radicals):
        return None
    lc = x.den.leading_coefficient()
    items = []  # (c, P, radical text or None, term text) for the term c sqrt(P)
    for mono, c in terms.items():
        c = c / lc
        radicand = 1
        for i, e in enumerate(mono):
            if e:
                radicand *= F.radicals[i].numeric_value
        if c == 0:
            return None
        g = None if radicand == 1 else f"sqrt({radicand})"
        items.append((c, radicand, g, _term_text(int(c.p), int(c.q), g)))
    if len(items) == 2:
        rational = [it for it in items if it[2] is None]
        other = [it for it in items if it[2] is not None]
        if rational and rational[0][0] > 0 and other[0][0] < 0:
            return _join_terms([rational[0][3], other[0][3]])
    items.sort(key=cmp_to_key(_compare_root_terms))
    tie = fmpq(10**9 - 1, 10**9) ** 2
    for (c1, p1, _, _), (c2, p2, _, _) in zip(items, items[1:]):
        # c1 sqrt(p1) <= c2 sqrt(p2): near if of one sign and the smaller magnitude >= (1 - 10^-9) the larger
        if (c1 > 0) == (c2 > 0):
            small, large = sorted((c1 * c1 * p1, c2 * c2 * p2))
            if small >= tie * large:
                return None
    return _join_terms([it[3] for it in items])


def _compare_root_terms(a: tuple, b: tuple) -> int:
    """The exact order of two real terms c sqrt(P) (items of :func:`_real_sum_text`): by sign, then by c**2 P."""
    (c1, p1, *_), (c2, p2, *_) = a, b
    if (c1 > 0) != (c2 > 0):
        return -1 if c1 < 0 else 1
    m1, m2 = c1 * c1 * p1, c2 * c2 * p2
    if m1 == m2:
        return 0
    return (1 if m1 > m2 else -1) * (1 if c1 > 0 else -1)


def _join_terms(texts: list[str]) -> str:
    """Terms joined as sympy's printer joins the terms of a sum (``-3/10 + 3*sqrt(10)/20``)."""
    out = texts[0]
    for t in texts[1:]:
        out += f" - {t[1:]}" if t.startswith("-") else f" + {t}"
    return out


def _rebuild_element(field: Field, s: str):
    """Unpickling: the text is symgeom's own output, so the input limits are lifted (the exact object existed)."""
    from symgeom.exact.guards import MAX_LIMIT, limits

    big = dict.fromkeys(
        ("max_text_length", "max_literal_digits", "max_input_power", "max_input_degree", "max_input_terms"), MAX_LIMIT
    )
    with limits(**big, max_input_bits=MAX_LIMIT, max_radicand_bits=MAX_LIMIT, max_nesting=10_000):
        return field(s)


def _arb_to_mpmath(x: Scalar, bits: int, dps: int):
    import mpmath

    if not isinstance(x, FieldElement):
        q = to_rational(x)
        return mpmath.mpf(int(q.p)) / int(q.q)
    b = x._arb(bits)
    return mpmath.mpf(b.mid().str(dps + 5, radius=False) if hasattr(b.mid(), "str") else b.str(dps + 5, radius=False))


def _to_arb_input(v: Any):
    q = to_rational(v)
    return arb(q.p) / arb(q.q)


def _eval_radicand_arb(r: Radical, values: Mapping[str, Any] | None) -> arb:
    total = arb(0)
    for mono, c in r.terms:
        t = arb(c.p) / arb(c.q)
        for n, k in mono:
            if not values or n not in values:
                raise FieldError(f"parameter {n} has no value")
            t *= _to_arb_input(values[n]) ** k
        total += t
    return total


_RELATIONS: dict = {}


def _relations_in(F: Field, ctx: fmpq_mpoly_ctx) -> tuple:
    """``(index, rho**2 - d)`` for each radical of F, in a context whose first variables are F's radicals."""
    key = (F._key, ctx)
    rel = _RELATIONS.get(key)
    if rel is None:
        gens = ctx.gens()
        rel = tuple((i, gens[i] ** 2 - r.radicand_in(ctx)) for i, r in enumerate(F.radicals))
        _RELATIONS[key] = rel
    return rel


def reduce_radicals(F: Field, p: fmpq_mpoly) -> fmpq_mpoly:
    """Reduce a polynomial modulo ``rho**2 - d`` for every radical of F (degree <= 1 in each).

    ``p`` may live in any lex context whose first ``F.nrad`` variables are the radicals of F (the field's
    own context or a Bernstein context built on it)."""
    if p.is_zero() or not F.nrad:
        return p
    degs = p.degrees()
    rels = None
    for j in range(F.nrad):
        if degs[j] >= 2:
            if rels is None:
                rels = _relations_in(F, p.context())
            p = divmod(p, rels[j][1])[1]
            if p.is_zero():
                return p
            degs = p.degrees()
    return p


# --------------------------------------------------------------------------------------------------------
# square roots and canonical radicals
# --------------------------------------------------------------------------------------------------------


def _factor_int(n: int) -> list[tuple[int, int]]:
    if n < 2:
        return []
    if len(str(n)) > _MAX_FACTOR_DIGITS:
        raise FieldError(f"the radicand {n} is too large to factor (more than {_MAX_FACTOR_DIGITS} digits)")
    return [(int(p), int(e)) for p, e in fmpz(n).factor()]


def rational_sqrt(x: Any) -> fmpq | None:
    """sqrt(x) if x is the square of a rational, else None (also for negative x and irrational field elements);
    integer square roots only, no factoring.

    >>> rational_sqrt(fmpq(9, 4)), rational_sqrt(fmpq(2)), rational_sqrt(fmpq(-1))
    (3/2, None, None)
    """
    x = shrink(x) if isinstance(x, FieldElement) else x
    if isinstance(x, FieldElement):
        return None
    q = fmpq(x)
    if q < 0:
        return None
    p, r = fmpz(q.p), fmpz(q.q)
    sp, sr = p.isqrt(), r.isqrt()
    return fmpq(sp, sr) if sp * sp == p and sr * sr == r else None


def _numeric_sqrt(q: fmpq) -> tuple[fmpq, list[int], bool]:
    """sqrt(q) = c * prod(sqrt(p) for p in primes) * (i if imag)."""
    imag = q < 0
    q = -q if imag else q
    root = rational_sqrt(q)
    if root is not None:  # a rational square: no factoring (its size may be past the factoring limit)
        return root, [], imag
    p, r = int(q.p), int(q.q)
    n = p * r  # sqrt(p/r) = sqrt(p*r)/r
    c = fmpq(1, r)
    primes = []
    for pr, e in _factor_int(n):
        c *= fmpq(pr) ** (e // 2)
        if e % 2:
            primes.append(pr)
    return c, primes, imag


def _numeric_radical(v: int) -> Radical:
    return Radical(((((), fmpq(v))),))


def sqrt_of(x: Scalar, base: Field | None = None) -> tuple[Scalar, Field]:
    """A canonical square root of ``x`` in Q(params) (no radicals in ``x``), and its field.

    For a rational ``x`` the principal root; for a rational function ``N/D`` the root ``s * sqrt(c) * sqrt(r)
    / D`` of ``N*D = c * s**2 * r`` with ``r`` primitive square-free (positive leading coefficient).
    """
    base = base or QQ
    if not isinstance(x, FieldElement):
        q = to_rational(x)
        if q == 0:
            return fmpq(0), base
        c, primes, imag = _numeric_sqrt(q)
        rads = [_numeric_radical(p) for p in primes] + ([_numeric_radical(-1)] if imag else [])
        F = base.join(Field.get((), rads)) if rads else base
        out = F(c)
        for r in rads:
            out = out * F.radical(r)
        return out, F
    if x.used_radicals:
        raise NotRationalError(_Later(lambda: f"nested radicals are not supported: sqrt({x})"))
    if x.is_rational():
        return sqrt_of(x.to_rational(), base.join(x.field))
    F0 = x.field
    # work in the parameter-only context
    pctx = fmpq_mpoly_ctx.get(F0.params, "lex")
    N = x.num.project_to_context(pctx)
    D = x.den.project_to_context(pctx)
    M = N * D
    content, factors = M.factor_squarefree()
    square = pctx.constant(1)
    rad = pctx.constant(1)
    for f, e in factors:
        # make each factor primitive with positive leading coefficient; move constants into content
        lc = f.leading_coefficient()
        fz = f / lc
        # clear denominators of the monic factor
        den = 1
        for c in fz.coeffs():
            den = den * int(c.q) // _gcd(den, int(c.q))
        fz = fz * den
        num_gcd = 0
        for c in fz.coeffs():
            num_gcd = _gcd(num_gcd, int(c.p))
        fz = fz / num_gcd
        content = content * (lc / (fmpq(den) / num_gcd)) ** e
        square = square * fz ** (e // 2)
        if e % 2:
            rad = rad * fz
    c, primes, imag = _numeric_sqrt(content)
    rads = [_numeric_radical(p) for p in primes] + ([_numeric_radical(-1)] if imag else [])
    if not rad.is_constant():
        rads.append(Radical(_terms_of(rad)))
    F = base.join(F0, Field.get(F0.params, rads))
    out = F(c) * FieldElement._make(F, square.project_to_context(F.ctx), D.project_to_context(F.ctx))
    for r in rads:
        out = out * F.radical(r)
    return out, F


def _gcd(a: int, b: int) -> int:
    import math

    return math.gcd(a, b)


# --------------------------------------------------------------------------------------------------------
# conversion from anything exact (including sympy expressions and strings)
# --------------------------------------------------------------------------------------------------------


def exact(x: Any, field: Field | None = None, what: str = "value") -> Scalar:
    """Convert ``x`` to an exact scalar: an ``fmpq`` for rationals, otherwise a :class:`FieldElement` of the
    smallest field that holds it (or of ``field``).

    Accepts everything :func:`~symgeom.exact.coerce.to_rational` accepts, :class:`FieldElement`, sympy
    expressions built from rationals, symbols (parameters), ``I`` and square roots, and strings that
    the input grammar reads as such expressions (``"(5 + 2*sqrt(2))/3"``, ``"a/(1 + a**2)"``; see
    :mod:`symgeom.exact.grammar`). Decimal literals in strings are read as exact decimals. Floats are refused.
    """
    if field is not None:
        return field(x)
    if type(x) is fmpq:
        return x
    if isinstance(x, FieldElement):
        return x
    if isinstance(x, (int, fmpz, Fraction)) and not isinstance(x, bool):
        return to_rational(x)
    if isinstance(x, str):
        v = plain_rational(x, what)
        return v if v is not None else exact_expression(x, what=what)
    refuse_float(x, what)
    mod = type(x).__module__
    if mod.startswith("sympy"):
        return from_sympy(x)
    return to_rational(x, what)


class _ExactValues:
    """The values of the input grammar built directly as exact scalars (fmpq and :class:`FieldElement`), with the
    arithmetic of :func:`_walk`; ``pi`` and the trigonometric functions are refused (:func:`exact_expression`
    then reads the text through sympy)."""

    def number(self, q: fmpq) -> Scalar:
        return q

    def constant(self, name: str) -> Scalar:
        if name != "I":
            raise NotRationalError(f"{name} is not exact algebraic data")
        F = Field.get((), [_numeric_radical(-1)])
        return F.radical(F.radicals[0])

    def symbol(self, name: str) -> Scalar:
        return Field.get((name,)).param(name)

    def function(self, name: str, arg: Scalar) -> Scalar:
        raise NotRationalError(f"{name}(...) is not exact algebraic data")

    def neg(self, a: Scalar) -> Scalar:
        return -a

    def add(self, a: Scalar, b: Scalar) -> Scalar:
        return _add(a, b)

    def sub(self, a: Scalar, b: Scalar) -> Scalar:
        return _add(a, -b)

    def mul(self, a: Scalar, b: Scalar) -> Scalar:
        return _mul(a, b)

    def div(self, a: Scalar, b: Scalar) -> Scalar:
        return _mul(a, b.inverse() if isinstance(b, FieldElement) else 1 / b)

    def is_zero(self, a: Scalar) -> bool:
        return a == 0

    def is_number(self, a: Scalar) -> bool:
        return not isinstance(a, FieldElement) or not a.free_params

    def rational(self, a: Scalar) -> tuple[int, int] | None:
        return (int(a.p), int(a.q)) if type(a) is fmpq else None

    def power(self, base: Scalar, exponent: fmpq) -> Scalar:
        p, q = int(exponent.p), int(exponent.q)
        if q == 1:
            if p < 0 and base == 0:
                raise ZeroDivisionError("division by zero")
            return base**p
        root, _F = sqrt_of(base)
        return root**p


_EXACT_VALUES = _ExactValues()


def exact_expression(text: str, variables: Iterable[str] | None = None, what: str = "value") -> Scalar:
    """The exact scalar that ``text`` denotes in the input grammar: the value of ``from_sympy(parse_expression(text,
    variables, what=what))``, in the same field, built without sympy.

    The text is read once into exact scalars directly (:class:`_ExactValues`). That value is the answer when it
    is rational, or when it lies in no smaller field than the one it was computed in: the sympy route then gives
    the same normal form in the same field. Otherwise (sympy's automatic simplification may have cancelled a
    parameter or a radical, ``"a - a"``, ``"I**2"``), and on every error, the text is read through sympy as
    before, so values, fields and messages are unchanged.

    >>> exact_expression("(5 + 2*sqrt(2))/3"), exact_expression("I**2"), exact_expression("a/(1 + a**2)")
    (2*sqrt(2)/3 + 5/3, -1, a/(a**2 + 1))
    """
    try:
        v = parse_with(_EXACT_VALUES, text, variables, what=what)
    except Exception:  # the sympy route below raises the error (or finds the value) as it always did
        v = None
    if type(v) is fmpq or (isinstance(v, FieldElement) and not v.is_rational() and v.shrink() is v):
        return v
    return from_sympy(parse_expression(text, variables, what=what))


def _nearest_double(q: fmpq) -> float:
    """The nearest double of a rational (correctly rounded integer division; +-inf beyond the range)."""
    try:
        return int(q.p) / int(q.q)
    except OverflowError:
        return math.inf if q > 0 else -math.inf


def to_mp(v: Any, dps: int = 30):
    """An exact real scalar as an mpmath number of about ``dps`` digits (FieldElements through their ball);
    anything else (already mpmath) passes.

    >>> to_mp(fmpq(1, 4))
    mpf('0.25')
    """
    import mpmath

    if isinstance(v, FieldElement):
        return v.to_mpmath(dps)
    if (hasattr(v, "p") and hasattr(v, "q")) or isinstance(v, int):
        q = fmpq(v)
        with mpmath.workdps(dps + 10):
            return mpmath.mpf(int(q.p)) / int(q.q)
    return v


def decimal(x: Any) -> Any:
    """A float for the ``decimal`` fields of outputs, or, beyond the range of floats, a 17-digit string.

    >>> decimal("1/4"), decimal("10**400")
    (0.25, '1.0e+400')
    """
    v = exact(x)
    try:
        f = float(v)
        if f not in (float("inf"), float("-inf")):
            return f
    except OverflowError:
        pass
    import mpmath

    with mpmath.workdps(40):
        return mpmath.nstr(to_mp(v, 40), 17)


def from_sympy(e: Any, field: Field | None = None) -> Scalar:
    """Convert a sympy expression (rationals, symbols, I, square roots, + - * / and integer powers); a string
    is read by :func:`symgeom.exact.grammar.parse_expression` (never by sympy's parser)."""
    import sympy

    e = as_sympy(e)
    if e.has(sympy.Float):
        raise ExactnessError(f"{e} contains a floating point number; write it as an exact rational")
    v = _walk(e)
    if field is not None:
        return field(v)
    return v


def _walk(e) -> Scalar:
    import sympy

    if e.is_Rational:
        return fmpq(int(e.p), int(e.q))
    if e is sympy.I:
        F = Field.get((), [_numeric_radical(-1)])
        return F.radical(F.radicals[0])
    if e.is_Symbol:
        F = Field.get((str(e),))
        return F.param(str(e))
    if e.is_Add:
        out: Scalar = fmpq(0)
        for a in e.args:
            out = _add(out, _walk(a))
        return out
    if e.is_Mul:
        out = fmpq(1)
        for a in e.args:
            out = _mul(out, _walk(a))
        return out
    if e.is_Pow:
        b, x = e.args
        if x.is_Integer:
            bv = _walk(b)
            n = int(x)
            if isinstance(bv, FieldElement):
                return bv**n
            if n < 0 and bv == 0:
                raise ZeroDivisionError(f"{e}: division by zero")
            return bv**n
        if x.is_Rational and x.q == 2:
            bv = _walk(b)
            root, _F = sqrt_of(bv)
            p = int(x.p)
            return root**p
        raise NotRationalError(f"{e} is not an algebraic expression symgeom handles (only square roots)")
    raise NotRationalError(
        f"{e} is not exact rational/algebraic data (allowed: rationals, parameters, I, sqrt, + - * / and integer "
        "powers)"
    )


def _add(a: Scalar, b: Scalar) -> Scalar:
    if isinstance(a, FieldElement) or isinstance(b, FieldElement):
        r = a + b if isinstance(a, FieldElement) else b + a
        return r
    return a + b


def _mul(a: Scalar, b: Scalar) -> Scalar:
    if isinstance(a, FieldElement):
        return a * b
    if isinstance(b, FieldElement):
        return b * a
    return a * b


def _to_sympy_value(x: Scalar):
    import sympy

    if not isinstance(x, FieldElement):
        q = to_rational(x)
        return sympy.Rational(int(q.p), int(q.q))
    F = x.field
    gens_sym = [r.to_sympy() for r in F.radicals] + [sympy.Symbol(p) for p in F.params]

    def conv(p: fmpq_mpoly):
        out = []
        for mono, c in p.to_dict().items():
            t = sympy.Rational(int(c.p), int(c.q))
            for g, e in zip(gens_sym, mono):
                if e:
                    t = t * g ** int(e)
            out.append(t)
        return sympy.Add(*out)

    n = conv(x.num)
    d = conv(x.den)
    return n if d == 1 else n / d


def to_sympy(x: Any):
    """Exact conversion of a scalar (fmpq, int, FieldElement) to a sympy expression."""
    if isinstance(x, FieldElement):
        return x.to_sympy()
    return _to_sympy_value(to_rational(x))


def _substitute(x: FieldElement, vals: Mapping[str, Scalar]) -> Scalar:
    F = x.field
    names = F.ctx.names()
    images: list[Scalar] = []
    for i, n in enumerate(names):
        if i < F.nrad:
            r = F.radicals[i]
            if any(p in vals for p in r.params):
                # radicand at the values
                d = fmpq(0)
                for mono, c in r.terms:
                    t: Scalar = c
                    for pn, k in mono:
                        v = vals.get(pn)
                        t = _mul(t, (v if v is not None else F.param(pn)) ** k)
                    d = _add(d, t)
                images.append(sqrt_of(d)[0])
            else:
                images.append(F.radical(r))
        else:
            images.append(vals[n] if n in vals else F.param(n))

    def ev(p: fmpq_mpoly) -> Scalar:
        total: Scalar = fmpq(0)
        for mono, c in p.to_dict().items():
            t: Scalar = c
            for img, e in zip(images, mono):
                if e:
                    t = _mul(t, img ** int(e))
            total = _add(total, t)
        return total

    num = ev(x.num)
    den = ev(x.den)
    if den == 0:
        raise ZeroDivisionError(f"{x} has a pole at {dict(vals)}")
    out = num / den
    return out.shrink() if isinstance(out, FieldElement) else out


def shrink(x: Scalar) -> Scalar:
    """``x`` in the smallest field that holds it (an fmpq when rational); fmpq values pass through."""
    return x.shrink() if isinstance(x, FieldElement) else x


def field_of(*xs: Any) -> Field:
    """The smallest field containing all the given scalars."""
    F = QQ
    for x in xs:
        if isinstance(x, FieldElement):
            F = F.join(x.field)
    return F


__all__ = [
    "QQ",
    "Field",
    "FieldElement",
    "Radical",
    "Scalar",
    "ball_sign",
    "decimal",
    "exact",
    "exact_expression",
    "field_of",
    "from_sympy",
    "parse_expression",
    "rational_sqrt",
    "reduce_radicals",
    "shrink",
    "sqrt_of",
    "to_sympy",
]
