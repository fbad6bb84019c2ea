"""Homogeneous polynomial maps: the exact algebra behind duals, i-M circles and quadrics.

A :class:`PolyVector` is a tuple of polynomials ``(P_0, ..., P_k)`` in named variables (``s, t``), with
coefficients in a :class:`~symgeom.exact.field.Field` Q(params)(radicals). It stands for the rational map
``(P_1 / P_0, ..., P_k / P_0)`` with the weight first, as in Dahl 2014, sec. 1.2 (``F = (F_0, F_1, F_2,
F_3)``, ``F(s, t) = (F_1/F_0, F_2/F_0, F_3/F_0)``). Homogeneous coordinates may be scaled by any nonzero
function of the parameters, so the polynomials are kept with their denominators cleared and, after
:meth:`PolyVector.primitive`, without common factors: the bidegree of a primitive vector is the bidegree of
the parametrization in the sense of the thesis (after cancelling common factors, dahl_blends.md sec. 1.3).

All arithmetic is python-flint ``fmpq_mpoly`` in the lex context of the field (radicals first, then
parameters and variables), reduced modulo ``rho**2 - d`` for every radical after each product.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from flint import fmpq, fmpq_mpoly

from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import Field, FieldElement, Scalar, exact, reduce_radicals, shrink, to_sympy
from symgeom.exact.guards import check_degrees, mpoly_degrees


def _as_element(x: Any) -> Scalar:
    return x if isinstance(x, (FieldElement, fmpq)) else exact(x)


def field_with(variables: Sequence[str], *scalars: Any) -> Field:
    """The smallest field containing the variables (as parameters) and the given scalars."""
    F = Field.get(tuple(variables))
    for x in scalars:
        if isinstance(x, FieldElement):
            F = F.join(x.field)
    return F


def poly_of(x: Scalar, F: Field) -> tuple[fmpq_mpoly, fmpq_mpoly]:
    """(num, den) of an exact scalar as polynomials of ``F.ctx`` (den free of radicals)."""
    if isinstance(x, FieldElement):
        y = x if x.field is F else F(x)
        return y.num, y.den
    return F.ctx.constant(fmpq(x)), F.ctx.constant(1)


def clear_denominators(pairs: Sequence[tuple[fmpq_mpoly, fmpq_mpoly]], F: Field) -> tuple[fmpq_mpoly, list]:
    """The lcm D of the denominators of (numerator, denominator) pairs and the numerators over D."""
    D = F.ctx.constant(1)
    for _, d in pairs:
        if not d.is_constant():
            D = d if D.is_constant() else D * (d / D.gcd(d))
    return D, [n * (D / d) for n, d in pairs]


class PolyVector:
    """Polynomials ``(P_0, ..., P_k)`` in ``variables`` over ``field`` (see the module docstring).

    >>> F = PolyVector.from_functions(["s", "t", "s**2 + t**2"], ("s", "t"))   # the i-M sphere z = x^2 + y^2
    >>> F.bidegree()
    (2, 2)
    """

    __slots__ = ("coords", "field", "variables")

    def __init__(self, field: Field, variables: Sequence[str], coords: Sequence[fmpq_mpoly]):
        vs = tuple(variables)
        for v in vs:
            if v not in field.params:
                raise InputError(f"variable {v!r} is not a parameter of {field}")
        self.field = field
        self.variables = vs
        cs = tuple(coords)
        if field.nrad:
            cs = tuple(reduce_radicals(field, c) for c in cs)
        self.coords = cs

    # -- construction ------------------------------------------------------------------------------------
    @classmethod
    def from_functions(
        cls, exprs: Sequence[Any], variables: Sequence[str] = ("s", "t"), homogeneous: bool = False
    ) -> PolyVector:
        """From affine coordinates (rational functions of the variables; strings are parsed exactly), or,
        with ``homogeneous=True``, from homogeneous coordinates weight first. The result has a common
        denominator cleared: ``(D, D x_1, ..., D x_k)``."""
        els = [_as_element(e) for e in exprs]
        F = field_with(variables, *els)
        D, nums = clear_denominators([poly_of(e, F) for e in els], F)
        if homogeneous:
            return cls(F, variables, nums)
        return cls(F, variables, [D, *nums])

    @classmethod
    def from_bezier(cls, obj: Any, variables: Sequence[str] | None = None) -> PolyVector:
        """From a :class:`~symgeom.bezier.BezierCurve` or :class:`~symgeom.bezier.BezierSurface` (rational:
        weight points, weight first; polynomial: weight 1), in its own parameters (default ``t`` for curves,
        ``(u, v)`` for surfaces). The Bernstein basis is converted to the power basis exactly."""
        from symgeom.bezier import BezierCurve, BezierSurface

        if isinstance(obj, BezierSurface):
            vs = tuple(variables or ("u", "v"))
            if len(vs) != 2:
                raise InputError("a surface needs two variable names")
            dicts = obj.to_monomial()
        elif isinstance(obj, BezierCurve):
            vs = tuple(variables or ("t",))
            if len(vs) != 1:
                raise InputError("a curve needs one variable name")
            dicts = [{(i,): c for i, c in enumerate(col) if c != 0} for col in _curve_monomial(obj)]
        else:
            raise InputError(f"expected a Bezier curve or surface, got {type(obj).__name__}")
        scalars = [c for d in dicts for c in d.values()]
        F = field_with(vs, *scalars)
        clash = set(vs) & set(obj.field.params)
        if clash:
            raise InputError(f"variable names {sorted(clash)} are also parameters of the coefficients")
        gens = {v: F.ctx.gens()[F.ctx.names().index(v)] for v in vs}
        polys = []
        for d in dicts:
            terms = []
            for key, c in d.items():
                n, den = poly_of(c, F)
                mono = F.ctx.constant(1)
                for v, e in zip(vs, key):
                    if e:
                        mono = mono * gens[v] ** e
                terms.append((n * mono, den))
            D, nums = clear_denominators(terms, F)
            polys.append((sum(nums, F.ctx.constant(0)), D))
        D, coords = clear_denominators(polys, F)
        if not obj.rational:
            coords = [D, *coords]
        return cls(F, vs, coords)

    def like(self, coords: Sequence[fmpq_mpoly]) -> PolyVector:
        return PolyVector(self.field, self.variables, coords)

    def embed(self, F: Field) -> PolyVector:
        """The same vector over a larger field (which contains this field's parameters and radicals)."""
        if F is self.field:
            return self
        if not F.contains(self.field):
            raise InputError(f"{F} does not contain {self.field}")
        return PolyVector(F, self.variables, [_move(c, F) for c in self.coords])

    # -- basic data --------------------------------------------------------------------------------------
    def __len__(self) -> int:
        return len(self.coords)

    def __getitem__(self, i: int) -> fmpq_mpoly:
        return self.coords[i]

    def __iter__(self):
        return iter(self.coords)

    def var_index(self, v: str) -> int:
        return self.field.ctx.names().index(v)

    def gen(self, v: str) -> fmpq_mpoly:
        return self.field.ctx.gens()[self.var_index(v)]

    def degree_in(self, v: str) -> int:
        i = self.var_index(v)
        return max((mpoly_degrees(c)[i] for c in self.coords if not c.is_zero()), default=-1)

    def bidegree(self) -> tuple[int, ...]:
        """The degree in each variable (of the vector as it stands; call :meth:`primitive` first)."""
        return tuple(self.degree_in(v) for v in self.variables)

    def is_zero(self) -> bool:
        return all(c.is_zero() for c in self.coords)

    # -- algebra -----------------------------------------------------------------------------------------
    def reduce(self, p: fmpq_mpoly) -> fmpq_mpoly:
        return reduce_radicals(self.field, p) if self.field.nrad else p

    def mul(self, a: fmpq_mpoly, b: fmpq_mpoly) -> fmpq_mpoly:
        da, db = mpoly_degrees(a), mpoly_degrees(b)
        check_degrees([x + y if x >= 0 and y >= 0 else -1 for x, y in zip(da, db)], "polynomial product")
        return self.reduce(a * b)

    def derivative(self, v: str) -> PolyVector:
        i = self.var_index(v)
        return self.like([c.derivative(i) for c in self.coords])

    def primitive(self) -> PolyVector:
        """Divide by the gcd of the coordinates (a polynomial in the variables and parameters) and make the
        leading coefficient of the first nonzero coordinate 1. Over fields with radicals the gcd is taken in
        the polynomial ring with the radicals as variables (a common factor found there is a true factor)."""
        g = None
        for c in self.coords:
            if c.is_zero():
                continue
            g = c if g is None else g.gcd(c)
            if g.is_constant():
                break
        if g is None:
            return self
        coords = list(self.coords)
        if not g.is_constant():
            coords = [c / g for c in coords]
        first = next(c for c in coords if not c.is_zero())
        lc = first.leading_coefficient()
        if lc != 1:
            coords = [c / lc for c in coords]
        return self.like(coords)

    def scale(self, p: fmpq_mpoly) -> PolyVector:
        return self.like([self.mul(p, c) for c in self.coords])

    def substitute(self, values: Mapping[str, Any]) -> PolyVector:
        """Substitute rational values for some variables or parameters (exact)."""
        vals = {}
        for k, v in values.items():
            if k not in self.field.ctx.names():
                raise InputError(f"{k!r} is not a variable or parameter here")
            q = exact(v)
            if isinstance(q, FieldElement):
                raise InputError("substitute takes rational values; use compose for expressions")
            vals[k] = q
        return self.like([c.subs(vals) for c in self.coords])

    def compose(self, images: Mapping[str, fmpq_mpoly]) -> PolyVector:
        """Substitute polynomials (of this field's context) for variables."""
        gens = list(self.field.ctx.gens())
        names = self.field.ctx.names()
        for k, p in images.items():
            gens[names.index(k)] = p
        return self.like([self.reduce(c.compose(*gens, ctx=self.field.ctx)) for c in self.coords])

    def at(self, *params: Any) -> list[Scalar]:
        """The homogeneous coordinates at exact values of the variables (elements of the field)."""
        if len(params) != len(self.variables):
            raise InputError(f"expected {len(self.variables)} values for {self.variables}")
        vals = {v: exact(p) for v, p in zip(self.variables, params)}
        return [self.element(_subs_any(c, vals, self.field)) for c in self.coords]

    def point(self, *params: Any) -> tuple[Scalar, ...]:
        """The affine point ``(P_1/P_0, ...)`` at exact parameter values."""
        h = self.at(*params)
        if h[0] == 0:
            raise DegenerateConfigurationError(f"the point at {params} is at infinity (weight 0)")
        return tuple(shrink(x / h[0]) for x in h[1:])

    def element(self, p: fmpq_mpoly) -> Scalar:
        """A polynomial of the context as an exact scalar (a FieldElement in the variables)."""
        return shrink(self.field.from_polynomials(p, self.field.ctx.constant(1)))

    def proportional(self, other: PolyVector) -> bool:
        """Do both vectors define the same projective point for every parameter value?"""
        if len(self) != len(other):
            return False
        o = other.embed(self.field.join(other.field))
        me = self.embed(o.field)
        k = next((i for i, c in enumerate(me.coords) if not c.is_zero()), None)
        if k is None:
            return o.is_zero()
        if o.coords[k].is_zero():
            return False
        return all(me.reduce(a * o.coords[k] - b * me.coords[k]).is_zero() for a, b in zip(me.coords, o.coords))

    # -- conversion --------------------------------------------------------------------------------------
    def split(self, p: fmpq_mpoly) -> tuple[dict[tuple[int, ...], Scalar], Field]:
        """The polynomial as ``{exponents in the variables: coefficient}`` over the field without them."""
        F = self.field
        names = F.ctx.names()
        var_idx = [names.index(v) for v in self.variables]
        rest = Field.get([q for q in F.params if q not in self.variables], F.radicals)
        rest_names = rest.ctx.names()
        pos = {n: j for j, n in enumerate(rest_names)}
        groups: dict[tuple[int, ...], dict] = {}
        for mono, c in zip(p.monoms(), p.coeffs()):
            key = tuple(int(mono[i]) for i in var_idx)
            e = [0] * len(rest_names)
            for i, n in enumerate(names):
                if i not in var_idx and mono[i]:
                    e[pos[n]] = int(mono[i])
            g = groups.setdefault(key, {})
            g[tuple(e)] = g.get(tuple(e), 0) + c
        out = {}
        for key, terms in groups.items():
            poly = rest.ctx.from_dict({k: v for k, v in terms.items() if v != 0})
            out[key] = shrink(rest.from_polynomials(poly, rest.ctx.constant(1)))
        return out, rest

    def to_bezier(self, rational: bool = True):
        """The same map as an exact rational Bezier curve or surface (weight points, weight first) on the
        parameter domain [0, 1]^k; the polynomials are defined for every parameter value, so restrict
        afterwards with ``segment``/``patch``."""
        from symgeom.bezier import BezierCurve, BezierSurface

        dicts = [self.split(c)[0] for c in self.coords]
        degs = tuple(max(d, 0) for d in self.bidegree())
        if len(self.variables) == 2:
            if rational:
                return BezierSurface.from_monomial(dicts, degs, rational=True)
            w = dicts[0]
            if set(w) != {(0, 0)}:
                raise InputError("the weight is not constant: the map is not polynomial")
            c = w[(0, 0)]
            return BezierSurface.from_monomial([{k: x / c for k, x in d.items()} for d in dicts[1:]], degs)
        if len(self.variables) == 1:
            n = degs[0]
            cols = [[d.get((k,), 0) for k in range(n + 1)] for d in dicts]
            return BezierCurve.from_monomial(cols, n, rational=True)
        raise InputError("only curves and surfaces convert to Bezier objects")

    def to_sympy(self) -> list:
        return [to_sympy(self.element(c)) for c in self.coords]

    def affine_sympy(self) -> list:
        import sympy

        h = self.to_sympy()
        return [sympy.factor(sympy.cancel(x / h[0])) for x in h[1:]]

    def __repr__(self) -> str:
        return f"PolyVector({len(self.coords)} coordinates in {self.variables}, bidegree {self.bidegree()})"


def _curve_monomial(c) -> list[list[Scalar]]:
    """Power-basis coefficients of each homogeneous coordinate of a Bezier curve."""
    from symgeom.exact.bernstein import bernstein_to_power

    pts = c.points
    ncoords = len(pts[0])
    return [bernstein_to_power([p[k] for p in pts]) for k in range(ncoords)]


def _move(p: fmpq_mpoly, F: Field) -> fmpq_mpoly:
    """Move a polynomial to the context of a larger field by variable names."""
    src = p.context().names()
    tgt = F.ctx.names()
    idx = [tgt.index(n) for n in src]
    d = {}
    for mono, c in zip(p.monoms(), p.coeffs()):
        e = [0] * len(tgt)
        for i, k in enumerate(mono):
            e[idx[i]] = int(k)
        d[tuple(e)] = c
    return F.ctx.from_dict(d)


def _subs_any(p: fmpq_mpoly, vals: Mapping[str, Scalar], F: Field) -> fmpq_mpoly:
    """Substitute exact scalars (rationals or elements of F without denominators in the variables)."""
    rational = {k: v for k, v in vals.items() if isinstance(v, fmpq)}
    q = p.subs(rational) if rational else p
    others = {k: v for k, v in vals.items() if not isinstance(v, fmpq)}
    if not others:
        return q
    gens = list(F.ctx.gens())
    names = F.ctx.names()
    for k, v in others.items():
        n, d = poly_of(v, F)
        if not d.is_constant():
            raise InputError("substituting a value with a parameter denominator is not supported here")
        gens[names.index(k)] = n / d.leading_coefficient()
    return reduce_radicals(F, q.compose(*gens, ctx=F.ctx))


def det3(rows: Sequence[Sequence[fmpq_mpoly]], vec: PolyVector) -> fmpq_mpoly:
    """The 3x3 determinant of polynomial rows (reduced modulo the radicals)."""
    (a, b, c), (d, e, f), (g, h, i) = rows
    m = vec.mul
    return vec.reduce(m(a, m(e, i) - m(f, h)) - m(b, m(d, i) - m(f, g)) + m(c, m(d, h) - m(e, g)))


def polynomial_of(expr: Any, variables: Iterable[str]) -> tuple[fmpq_mpoly, Field]:
    """A polynomial expression (string or exact scalar) as an fmpq_mpoly of the smallest field containing the
    variables; denominators in the parameters are cleared (the result is defined up to such a factor)."""
    e = _as_element(expr)
    F = field_with(tuple(variables), e)
    n, d = poly_of(e, F)
    names = F.ctx.names()
    idx = [names.index(v) for v in variables]
    if not d.is_constant() and any(mpoly_degrees(d)[i] > 0 for i in idx):
        raise InputError(f"{expr} is not a polynomial in {tuple(variables)}")
    return n, F


__all__ = [
    "PolyVector",
    "apply_matrix",
    "clear_denominators",
    "content_free",
    "det3",
    "field_with",
    "poly_of",
    "polynomial_of",
]


def apply_matrix(M: Sequence[Sequence[Any]], F: PolyVector) -> PolyVector:
    """The vector ``M F`` for a matrix of exact scalars (free of the variables). The matrix is first multiplied
    by the common denominator of its entries, which changes the homogeneous result only by a factor."""
    entries = [exact(x) for row in M for x in row]
    G = field_with(F.variables, *entries).join(F.field)
    Fv = F.embed(G)
    if len(M[0]) != len(Fv.coords):
        raise InputError(f"a {len(M)} x {len(M[0])} matrix cannot act on {len(Fv.coords)} coordinates")
    _, nums = clear_denominators([poly_of(x, G) for x in entries], G)
    out = []
    for i in range(len(M)):
        acc = G.ctx.constant(0)
        for n, c in zip(nums[i * len(M[0]) : (i + 1) * len(M[0])], Fv.coords):
            if not n.is_zero():
                acc = acc + Fv.mul(n, c)
        out.append(acc)
    return PolyVector(G, F.variables, out)


def content_free(p: fmpq_mpoly, variables: Sequence[str], F: Field) -> fmpq_mpoly:
    """p divided by its content with respect to ``variables`` (the gcd of its coefficients as polynomials in the
    other parameters), with leading coefficient 1: a canonical representative of the equation p = 0."""
    if p.is_zero():
        return p
    names = F.ctx.names()
    idx = [names.index(v) for v in variables]
    groups: dict[tuple[int, ...], dict] = {}
    for mono, c in zip(p.monoms(), p.coeffs()):
        key = tuple(int(mono[i]) for i in idx)
        rest = list(mono)
        for i in idx:
            rest[i] = 0
        groups.setdefault(key, {})[tuple(rest)] = c
    g = None
    for terms in groups.values():
        q = F.ctx.from_dict(terms)
        g = q if g is None else g.gcd(q)
        if g.is_constant():
            break
    out = p / g if g is not None and not g.is_constant() else p
    return out / out.leading_coefficient()
