"""The shared core of Bezier curves and tensor-product surfaces: :class:`BernsteinForm`.

A form has ``k`` parameter directions (1 for curves, 2 for surfaces), degrees ``(n_0, ..., n_{k-1})``, a
coefficient :class:`~symgeom.exact.field.Field`, and one binomial-scaled Bernstein polynomial per coordinate
(see :mod:`symgeom.bezier.basis`: the binomial-scaled Bernstein coefficients as one polynomial in one variable per
direction, on FLINT's dense fast path). Polynomial forms carry a common denominator ``den`` in the field's parameters
(1 when there are none); rational forms are homogeneous, with the weight coordinate first, ``(w, w x, w y, ...)``
as in Dahl 2014, eq. (2.14); their denominator only keeps the weight points exactly as given (homogeneous
coordinates may be scaled freely, and every rational operation ignores it).

Every operator of Elber 1992, ch. 2 and sec. 6.2 is implemented here once, for any ``k``; the public classes
:class:`~symgeom.bezier.curve.BezierCurve` and :class:`~symgeom.bezier.surface.BezierSurface` only add
direction-specific conveniences.

>>> from symgeom.bezier import BezierCurve
>>> C = BezierCurve([[0], [1]])
>>> C.elevate(2).control_net(), C.elevate(2).equals(C), C.compose(C * C).points
([[0], [1/3], [2/3], [1]], True, [[0], [0], [1]])
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from flint import fmpq, fmpq_mpoly

from symgeom.bezier.basis import (
    BernsteinContext,
    bernstein_context,
    binomials,
    inverse_binomials,
    substitute,
)
from symgeom.errors import FieldError, InputError
from symgeom.exact.coerce import is_float_like, refuse_float
from symgeom.exact.field import QQ, Field, FieldElement, Scalar, exact, reduce_radicals
from symgeom.exact.guards import check_bezier_degrees as check_degrees
from symgeom.exact.guards import checked_pow

if TYPE_CHECKING:
    import numpy as np


def _is_array(node: Any) -> bool:
    """Is ``node`` a numpy array? (numpy is imported only if the caller already has: no array exists otherwise.)"""
    np_mod = sys.modules.get("numpy")
    return np_mod is not None and isinstance(node, np_mod.ndarray)


def _is_node(node: Any) -> bool:
    return isinstance(node, (list, tuple)) or _is_array(node)


def _as_scalar(x: Any, what: str = "coordinate") -> Scalar:
    if is_float_like(x):
        refuse_float(x, what)
    return exact(x)


def _field_of_scalars(xs: Sequence[Scalar]) -> Field:
    F = QQ
    seen = set()
    for x in xs:
        if isinstance(x, FieldElement) and id(x.field) not in seen:
            seen.add(id(x.field))
            F = F.join(x.field)
    return F


def _split(x: Scalar, F: Field) -> tuple[fmpq_mpoly, fmpq_mpoly]:
    """(num, den) of x as polynomials of F.ctx."""
    if isinstance(x, FieldElement):
        if x.field is not F:
            x = F(x)
        return x.num, x.den
    return F.ctx.constant(x), F.ctx.constant(1)


class Coordinates:
    """What every representation of ``ncoords`` homogeneous coordinates (the weight first when ``rational``) has:
    Bezier forms here, B-splines in :mod:`symgeom.bspline`."""

    __slots__ = ()

    @property
    def dimension(self) -> int:
        """Dimension of the Cartesian points (the weight not counted)."""
        return self.ncoords - 1 if self.rational else self.ncoords

    @property
    def is_scalar(self) -> bool:
        return self.dimension == 1


class BernsteinForm(Coordinates):
    """Homogeneous binomial-scaled Bernstein representation (internal; see the module docstring)."""

    __slots__ = ("_cache", "bctx", "coords", "degrees", "den", "field", "rational")

    field: Field
    degrees: tuple[int, ...]
    rational: bool
    coords: tuple[fmpq_mpoly, ...]
    den: fmpq_mpoly | None
    bctx: BernsteinContext

    # ------------------------------------------------------------------------------------------------
    # construction
    # ------------------------------------------------------------------------------------------------
    def _init(
        self,
        field: Field,
        degrees: tuple[int, ...],
        rational: bool,
        coords: Sequence[fmpq_mpoly],
        den: fmpq_mpoly | None = None,
        normalize: bool = True,
    ) -> None:
        self.field = field
        self.degrees = tuple(int(n) for n in degrees)
        self.rational = bool(rational)
        self.bctx = bernstein_context(field, len(self.degrees))
        cs = tuple(coords)
        if field.nrad:
            cs = tuple(reduce_radicals(field, c) for c in cs)
        if den is not None and den.is_constant():
            c = den.leading_coefficient()
            if c != 1:
                cs = tuple(p / c for p in cs)
            den = None
        self.coords = cs
        self.den = den
        self._cache = {}
        if normalize and den is not None:
            self._normalize_den()

    def _normalize_den(self) -> None:
        g = self.den
        for c in self.coords:
            if g.is_constant():
                break
            g = g.gcd(c)
        if not g.is_constant():
            self.coords = tuple(c / g for c in self.coords)
            self.den = self.den / g
        lc = self.den.leading_coefficient()
        if lc != 1:
            self.coords = tuple(c / lc for c in self.coords)
            self.den = self.den / lc
        if self.den.is_constant():
            self.den = None

    @classmethod
    def _new(cls, *args: Any, **kwargs: Any):
        """A form from its data (the arguments of :meth:`_init`), without parsing control points."""
        obj = object.__new__(cls)
        obj._init(*args, **kwargs)
        return obj

    def _like(self, degrees, rational, coords, den=None, field=None, cls=None):
        """A new form of the same class (or ``cls``) with the given data."""
        return (cls or type(self))._new(field or self.field, degrees, rational, coords, den)

    @classmethod
    def _from_control_net(cls, net: Any, k: int, rational: bool, field: Field | None):
        """Build from a nested list of control points (depth k, then a list of coordinates)."""
        flat: list[list[Scalar]] = []
        shape: list[int] = []

        def walk(node: Any, depth: int, idx: tuple[int, ...]):
            if depth == k:
                if _is_node(node):
                    coords = [_as_scalar(c) for c in node]
                else:
                    coords = [_as_scalar(node)]
                flat.append((idx, coords))
                return
            if not _is_node(node) or len(node) == 0:
                raise InputError(
                    f"control points must be a nested list of depth {k} of points (got {type(node).__name__} at "
                    f"depth {depth})"
                )
            if len(shape) <= depth:
                shape.append(len(node))
                check_degrees([len(node) - 1], "Bezier object")
            elif shape[depth] != len(node):
                raise InputError(f"ragged control net: rows of lengths {shape[depth]} and {len(node)}")
            for i, child in enumerate(node):
                walk(child, depth + 1, (*idx, i))

        walk(net, 0, ())
        dims = {len(c) for _, c in flat}
        if len(dims) != 1:
            raise InputError(f"all control points must have the same number of coordinates, got {sorted(dims)}")
        ncoord = dims.pop()
        if ncoord == 0:
            raise InputError("control points need at least one coordinate")
        if rational and ncoord < 2:
            raise InputError("a rational weight point needs the weight and at least one coordinate: (w, w x, ...)")
        degrees = tuple(s - 1 for s in shape)
        check_degrees(degrees, "Bezier object")
        F = field or _field_of_scalars([c for _, cs in flat for c in cs])
        if field is not None:
            flat = [(i, [field(c) for c in cs]) for i, cs in flat]
        bc = bernstein_context(F, k)
        bins = [binomials(n) for n in degrees]
        coords = []
        den = None
        if F.is_rational:
            for c in range(ncoord):
                d = {}
                for idx, cs in flat:
                    v = cs[c]
                    if v == 0:
                        continue
                    scale = 1
                    for dd, i in enumerate(idx):
                        scale *= bins[dd][i]
                    d[idx] = v * scale
                coords.append(bc.ctx.from_dict(d))
        else:
            # common denominator of all coordinates (polynomial forms); rational forms may scale freely
            splits = [(idx, [_split(v, F) for v in cs]) for idx, cs in flat]
            D = denominator_lcm(F.ctx.constant(1), [dn for _, sp in splits for _n, dn in sp if not dn.is_constant()])
            fnv = F.ctx.nvars()
            for c in range(ncoord):
                d: dict = {}
                for idx, sp in splits:
                    num, dn = sp[c]
                    if num.is_zero():
                        continue
                    if not D.is_constant():
                        num = num * (D / dn)
                    scale = 1
                    for dd, i in enumerate(idx):
                        scale *= bins[dd][i]
                    for mono, coef in num.to_dict().items():
                        e = tuple(mono[: F.nrad]) + idx + tuple(mono[F.nrad : fnv])
                        d[e] = d.get(e, 0) + coef * scale
                coords.append(bc.ctx.from_dict({e: v for e, v in d.items() if v != 0}))
            den = bc.from_field(D) if not D.is_constant() else None
        return cls._new(F, degrees, rational, coords, den)

    # ------------------------------------------------------------------------------------------------
    # basic properties
    # ------------------------------------------------------------------------------------------------
    @property
    def k(self) -> int:
        return len(self.degrees)

    @property
    def ncoords(self) -> int:
        """Number of homogeneous coordinates (including the weight for rational forms)."""
        return len(self.coords)

    def _den_or_one(self) -> fmpq_mpoly:
        return self.den if self.den is not None else self.bctx.ctx.constant(1)

    # ------------------------------------------------------------------------------------------------
    # control points
    # ------------------------------------------------------------------------------------------------
    def _coefficient_arrays(self) -> list[dict]:
        """For each coordinate, a dict multi-index -> scalar (the control coefficients)."""
        key = "coeffs"
        if key in self._cache:
            return self._cache[key]
        F, bc, k = self.field, self.bctx, self.k
        invb = [inverse_binomials(n) for n in self.degrees]
        out = []
        if F.is_rational:
            for c in self.coords:
                d = {}
                for mono, coef in zip(c.monoms(), c.coeffs()):
                    idx = tuple(mono[:k])
                    s = coef
                    for dd, i in enumerate(idx):
                        s = s * invb[dd][i]
                    d[idx] = s
                out.append(d)
        else:
            nrad = F.nrad
            den_f = bc.to_field(self.den) if self.den is not None else F.ctx.constant(1)
            for c in self.coords:
                groups: dict = {}
                for mono, coef in zip(c.monoms(), c.coeffs()):
                    idx = tuple(mono[nrad : nrad + k])
                    rest = tuple(mono[:nrad]) + tuple(mono[nrad + k :])
                    s = coef
                    for dd, i in enumerate(idx):
                        s = s * invb[dd][i]
                    g = groups.setdefault(idx, {})
                    g[rest] = g.get(rest, 0) + s
                d = {}
                for idx, terms in groups.items():
                    d[idx] = F.from_polynomials(F.ctx.from_dict(terms), den_f).shrink()
                out.append(d)
        self._cache[key] = out
        return out

    def _control_point(self, idx: tuple[int, ...]) -> list[Scalar]:
        arrs = self._coefficient_arrays()
        return [a.get(idx, fmpq(0)) for a in arrs]

    def control_net(self) -> list:
        """Nested lists of control points (weight points if rational), each a list of exact scalars."""

        def build(prefix: tuple[int, ...], depth: int):
            if depth == self.k:
                return self._control_point(prefix)
            return [build((*prefix, i), depth + 1) for i in range(self.degrees[depth] + 1)]

        return build((), 0)

    # ------------------------------------------------------------------------------------------------
    # field changes
    # ------------------------------------------------------------------------------------------------
    def embed(self, F: Field):
        """The same object over a larger field ``F``."""
        if F is self.field:
            return self
        if not F.contains(self.field):
            raise FieldError(f"{F} does not contain {self.field}")
        bc = bernstein_context(F, self.k)
        coords = [c.project_to_context(bc.ctx) for c in self.coords]
        den = self.den.project_to_context(bc.ctx) if self.den is not None else None
        return self._new(F, self.degrees, self.rational, coords, den, normalize=False)

    def _join(self, other: BernsteinForm):
        if self.k != other.k:
            raise InputError(f"cannot combine an object with {self.k} parameter direction(s) and one with {other.k}")
        if self.field is other.field:
            return self, other
        F = self.field.join(other.field)
        return self.embed(F), other.embed(F)

    def with_field(self, F: Field):
        return self.embed(self.field.join(F))

    # ------------------------------------------------------------------------------------------------
    # degree changes
    # ------------------------------------------------------------------------------------------------
    def elevate(self, by: int | Sequence[int]):
        """Degree elevation (Elber 1992, eq. (2.8)-(2.9)) by ``by`` in each direction: H * prod (a+b)**k."""
        by_t = (by,) * self.k if isinstance(by, int) else tuple(by)
        if len(by_t) != self.k or any((not isinstance(b, int)) or b < 0 for b in by_t):
            raise InputError(f"elevation must be {self.k} non-negative int(s), got {by!r}")
        if not any(by_t):
            return self
        new_deg = tuple(n + b for n, b in zip(self.degrees, by_t))
        check_degrees(new_deg, "degree elevation")
        f = self.bctx.one_power(by_t)
        return self._like(new_deg, self.rational, [c * f for c in self.coords], self.den)

    def elevate_to(self, degrees: Sequence[int]):
        by = [n - m for n, m in zip(degrees, self.degrees)]
        if any(b < 0 for b in by):
            raise InputError(f"cannot elevate degree {self.degrees} to the lower degree {tuple(degrees)}")
        return BernsteinForm.elevate(self, by)

    def reduce_degree(self):
        """Exact degree reduction: divide by (1 + x_d) (the homogeneous a_d + b_d) while every coordinate is
        divisible (the true degree)."""
        coords = list(self.coords)
        degs = list(self.degrees)
        for d in range(self.k):
            f = self.bctx.lift(d)
            while degs[d] > 0:
                divs = [divmod(c, f) for c in coords]
                if any(not r.is_zero() for _q, r in divs):
                    break
                coords = [q for q, _r in divs]
                degs[d] -= 1
        return self._like(tuple(degs), self.rational, coords, self.den)

    def to_rational_form(self):
        """The same object as a rational form (weight first)."""
        if self.rational:
            return self
        W = self._den_or_one() * self.bctx.one_power(self.degrees)
        return self._like(self.degrees, True, [W, *self.coords])

    def to_polynomial_form(self):
        """The same object as a polynomial form, if its weight is a constant function; else NotRationalError."""
        if not self.rational:
            return self
        from symgeom.errors import NotRationalError

        W = self.coords[0]
        one = self.bctx.one_power(self.degrees)
        q, r = divmod(W, one)
        if not r.is_zero() or not self.bctx.free_of_bernstein(q):
            raise NotRationalError("the weight function is not constant: the object is genuinely rational")
        return self._like(self.degrees, False, list(self.coords[1:]), q)

    # ------------------------------------------------------------------------------------------------
    # linear operations
    # ------------------------------------------------------------------------------------------------
    def _common(self, other: BernsteinForm):
        a, b = self._join(other)
        if a.rational or b.rational:
            a, b = a.to_rational_form(), b.to_rational_form()
        return a, b

    def _add(self, other: BernsteinForm, sign: int):
        a, b = self._common(other)
        if a.ncoords != b.ncoords:
            raise InputError(f"cannot add objects of dimensions {a.dimension} and {b.dimension}")
        if not a.rational:
            degs = tuple(max(x, y) for x, y in zip(a.degrees, b.degrees))
            a, b = a.elevate_to(degs), b.elevate_to(degs)
            Da, Db = a._den_or_one(), b._den_or_one()
            if a.den is None and b.den is None:
                coords = [x + sign * y for x, y in zip(a.coords, b.coords)]
                return a._like(degs, False, coords)
            if Da == Db:
                return a._like(degs, False, [x + sign * y for x, y in zip(a.coords, b.coords)], Da)
            coords = [x * Db + sign * y * Da for x, y in zip(a.coords, b.coords)]
            return a._like(degs, False, coords, Da * Db)
        # rational (2.11); shortcut for equal weights
        degs = tuple(max(x, y) for x, y in zip(a.degrees, b.degrees))
        ae, be = a.elevate_to(degs), b.elevate_to(degs)
        if ae.coords[0] == be.coords[0]:
            return ae._like(degs, True, [ae.coords[0]] + [x + sign * y for x, y in zip(ae.coords[1:], be.coords[1:])])
        Wa, Wb = a.coords[0], b.coords[0]
        degs = tuple(x + y for x, y in zip(a.degrees, b.degrees))
        coords = [Wa * Wb] + [x * Wb + sign * y * Wa for x, y in zip(a.coords[1:], b.coords[1:])]
        return a._like(degs, True, coords)

    def add_constant(self, values: Sequence[Any]):
        """Add a constant vector (a constant scalar for scalar objects), Elber 1992, eq. (2.10)."""
        vals = [_as_scalar(v, "constant") for v in values]
        if len(vals) != self.dimension:
            raise InputError(f"a constant of length {len(vals)} cannot be added to a {self.dimension}-D object")
        F = _field_of_scalars(vals)
        obj = self.with_field(F)
        Ff = obj.field
        bc = obj.bctx
        splits = [_split(Ff(v) if not Ff.is_rational else v, Ff) for v in vals]
        one = bc.one_power(obj.degrees)
        if obj.rational:
            W = obj.coords[0]
            D = denominator_lcm(Ff.ctx.constant(1), [dn for _n, dn in splits])
            Dc = bc.from_field(D)
            coords = [W * Dc] + [x * Dc + bc.from_field(n * (D / dn)) * W for x, (n, dn) in zip(obj.coords[1:], splits)]
            return obj._like(obj.degrees, True, coords)
        Do = obj._den_or_one()
        D = denominator_lcm(bc.to_field(Do), [dn for _n, dn in splits])
        Dc = bc.from_field(D)
        scale = Dc / Do
        coords = [x * scale + bc.from_field(n * (D / dn)) * one for x, (n, dn) in zip(obj.coords, splits)]
        return obj._like(obj.degrees, False, coords, Dc)

    def scale(self, c: Any):
        """Multiply every Cartesian coordinate by the exact scalar ``c``."""
        v = _as_scalar(c, "scale factor")
        obj = self.with_field(_field_of_scalars([v]))
        Ff = obj.field
        n, dn = _split(v if Ff.is_rational else Ff(v), Ff)
        bc = obj.bctx
        nc, dc = bc.from_field(n), bc.from_field(dn)
        if obj.rational:
            return obj._like(obj.degrees, True, [obj.coords[0] * dc] + [x * nc for x in obj.coords[1:]])
        return obj._like(obj.degrees, False, [x * nc for x in obj.coords], obj._den_or_one() * dc)

    def transform(self, matrix: Sequence[Sequence[Any]], translation: Sequence[Any] | None = None):
        """The image under the affine map x -> M x + t (M a dimension x dimension matrix of exact scalars).

        For rational objects the weight is unchanged: (w, w x) -> (w, M (w x) + t w)."""
        dim = self.dimension
        M = [[_as_scalar(v, "matrix entry") for v in row] for row in matrix]
        if len(M) == 0 or any(len(row) != dim for row in M):
            raise InputError(f"transform needs an m x {dim} matrix")
        tvec = [_as_scalar(v, "translation") for v in (translation or [0] * len(M))]
        if len(tvec) != len(M):
            raise InputError("translation length must equal the number of matrix rows")
        F = _field_of_scalars([x for row in M for x in row] + tvec)
        obj = self.with_field(F).to_rational_form() if self.rational else self.with_field(F)
        Ff, bc = obj.field, obj.bctx
        entries = [x for row in M for x in row] + tvec
        sp = [_split(Ff(x) if not Ff.is_rational else x, Ff) for x in entries]
        D = denominator_lcm(Ff.ctx.constant(1), [dn for _n, dn in sp])
        ints = [bc.from_field(n * (D / dn)) for n, dn in sp]
        Mi = [ints[r * dim : (r + 1) * dim] for r in range(len(M))]
        ti = ints[len(M) * dim :]
        X = obj.coords[1:] if obj.rational else obj.coords
        W = obj.coords[0] if obj.rational else obj._den_or_one() * bc.one_power(obj.degrees)
        newX = []
        for r in range(len(M)):
            acc = ti[r] * W
            for j in range(dim):
                if not Mi[r][j].is_zero():
                    acc = acc + Mi[r][j] * X[j]
            newX.append(acc)
        Dc = bc.from_field(D)
        if obj.rational:
            return obj._like(obj.degrees, True, [W * Dc, *newX])
        return obj._like(obj.degrees, False, newX, obj._den_or_one() * Dc)

    def scale_homogeneous(self, c: Any):
        """Multiply every homogeneous coordinate (weights included) of a rational object by the nonzero
        scalar c: the same object, other weight points."""
        if not self.rational:
            raise InputError("scale_homogeneous is for rational objects (use scale for polynomial ones)")
        v = _as_scalar(c, "factor")
        if v == 0:
            raise InputError("the factor must be nonzero")
        net = self.control_net()

        def sc(node, depth):
            if depth == self.k:
                return [x * v for x in node]
            return [sc(x, depth + 1) for x in node]

        return type(self)._from_control_net(sc(net, 0), self.k, True, None)

    def normalize_weights(self):
        """The same rational object with its first weight point scaled to weight 1 (if that weight is
        nonzero); polynomial objects are returned unchanged."""
        if not self.rational:
            return self
        first = self.control_net()
        for _ in range(self.k):
            first = first[0]
        w = first[0]
        if w == 0 or w == 1:
            return self
        return self.scale_homogeneous(1 / w)

    def component(self, i: int):
        """The i-th Cartesian coordinate as a scalar object (rational objects keep their weight)."""
        if not 0 <= i < self.dimension:
            raise InputError(f"component index {i} out of range for a {self.dimension}-D object")
        if self.rational:
            return self._like(self.degrees, True, [self.coords[0], self.coords[1 + i]])
        return self._like(self.degrees, False, [self.coords[i]], self.den)

    def components(self, indices: Sequence[int]):
        idx = list(indices)
        for i in idx:
            if not 0 <= i < self.dimension:
                raise InputError(f"component index {i} out of range")
        if self.rational:
            return self._like(self.degrees, True, [self.coords[0]] + [self.coords[1 + i] for i in idx])
        return self._like(self.degrees, False, [self.coords[i] for i in idx], self.den)

    @classmethod
    def stack(cls, parts: Sequence[BernsteinForm]):
        """Join scalar (or vector) objects of one parameter space into one vector object."""
        if not parts:
            raise InputError("nothing to stack")
        F = parts[0].field.join(*[p.field for p in parts[1:]])
        ps = [p.embed(F) for p in parts]
        if any(p.k != ps[0].k for p in ps):
            raise InputError("cannot stack objects with different parameter spaces")
        if any(p.rational for p in ps):
            ps = [p.to_rational_form() for p in ps]
            # bring to a common weight: product of distinct weights
            W = None
            for p in ps:
                if W is None:
                    W, degs = p.coords[0], p.degrees
                    continue
                if p.coords[0] != W:
                    W = W * p.coords[0]
                    degs = tuple(x + y for x, y in zip(degs, p.degrees))
            coords = [W]
            for p in ps:
                f, r = divmod(W, p.coords[0])
                if not r.is_zero():  # pragma: no cover - W is a product containing p's weight
                    raise InputError("internal: weight is not a multiple")
                coords += [x * f for x in p.coords[1:]]
            return cls._new(F, degs, True, coords)
        degs = tuple(max(p.degrees[d] for p in ps) for d in range(ps[0].k))
        ps = [p.elevate_to(degs) for p in ps]
        D = denominator_lcm(ps[0]._den_or_one(), [p._den_or_one() for p in ps[1:]])
        coords = []
        for p in ps:
            s = D / p._den_or_one()
            coords += [x * s for x in p.coords]
        return cls._new(F, degs, False, coords, D)

    # ------------------------------------------------------------------------------------------------
    # products
    # ------------------------------------------------------------------------------------------------
    def _product_prep(self, other: BernsteinForm):
        a, b = self._common(other)
        degs = tuple(x + y for x, y in zip(a.degrees, b.degrees))
        check_degrees(degs, "product")
        return a, b, degs

    def multiply(self, other: BernsteinForm):
        """Product (Elber 1992, eq. (2.12)-(2.14)): scalar * scalar or scalar * vector."""
        a, b, degs = self._product_prep(other)
        if not a.is_scalar and not b.is_scalar:
            raise InputError(
                "the product of two vector-valued objects is ambiguous: use .dot(), .cross(), or take components"
            )
        if b.is_scalar and not a.is_scalar:
            a, b = b, a
        if a.rational:
            Wa, s = a.coords
            coords = [Wa * b.coords[0]] + [s * x for x in b.coords[1:]]
            return b._like(degs, True, coords)
        s = a.coords[0]
        den = _mul_den(a.den, b.den)
        return b._like(degs, False, [s * x for x in b.coords], den)

    def dot(self, other: BernsteinForm):
        """Scalar (dot) product of two vector objects of the same dimension, a scalar object."""
        a, b, degs = self._product_prep(other)
        if a.dimension != b.dimension:
            raise InputError(f"dot product of objects of dimensions {a.dimension} and {b.dimension}")
        if a.rational:
            acc = a.coords[1] * b.coords[1]
            for x, y in zip(a.coords[2:], b.coords[2:]):
                acc = acc + x * y
            return a._like(degs, True, [a.coords[0] * b.coords[0], acc])
        acc = a.coords[0] * b.coords[0]
        for x, y in zip(a.coords[1:], b.coords[1:]):
            acc = acc + x * y
        return a._like(degs, False, [acc], _mul_den(a.den, b.den))

    def norm_squared(self):
        """<P, P> as a scalar object."""
        return self.dot(self)

    def cross(self, other: BernsteinForm):
        """Cross product of 3-D objects (a 3-D object), or the determinant of 2-D objects (a scalar)."""
        a, b, degs = self._product_prep(other)
        if a.dimension != b.dimension or a.dimension not in (2, 3):
            raise InputError("cross product needs two 3-D (or two 2-D) objects")
        X = a.coords[1:] if a.rational else a.coords
        Y = b.coords[1:] if b.rational else b.coords
        if a.dimension == 2:
            res = [X[0] * Y[1] - X[1] * Y[0]]
        else:
            res = [X[1] * Y[2] - X[2] * Y[1], X[2] * Y[0] - X[0] * Y[2], X[0] * Y[1] - X[1] * Y[0]]
        if a.rational:
            return a._like(degs, True, [a.coords[0] * b.coords[0], *res])
        return a._like(degs, False, res, _mul_den(a.den, b.den))

    def power(self, n: int):
        """``self ** n`` for a scalar object (n a non-negative int)."""
        if not self.is_scalar:
            raise InputError("only scalar objects can be raised to a power")
        if not isinstance(n, int) or n < 0:
            raise InputError(f"exponent must be a non-negative int, got {n!r}")
        degs = tuple(d * n for d in self.degrees)
        check_degrees(degs, "power")
        coords = [checked_pow(c, n, "power") for c in self.coords]
        den = checked_pow(self.den, n) if self.den is not None else None
        return self._like(degs, self.rational, coords, den)

    # ------------------------------------------------------------------------------------------------
    # derivative
    # ------------------------------------------------------------------------------------------------
    def derivative(self, direction: int = 0):
        """Partial derivative in ``direction`` (Elber 1992, eq. (2.1)-(2.3)); for rational objects by the
        quotient rule (X'W - XW')/W**2, with the numerator elevated to the weight's degree."""
        if not 0 <= direction < self.k:
            raise InputError(f"direction must be in 0..{self.k - 1}")
        bc = self.bctx
        ix = bc.x(direction)
        n = self.degrees[direction]
        lift = bc.lift(direction)

        def d(p: fmpq_mpoly) -> fmpq_mpoly:
            # dH/db - dH/da at (a, b) = (1, x): (1 + x) h' - n h (Euler: a H_a + b H_b = n H)
            if p.is_zero():
                return p
            return lift * p.derivative(ix) - n * p

        if not self.rational:
            if n == 0:
                return self._like(self.degrees, False, [bc.ctx.constant(0)] * self.ncoords)
            degs = tuple(m - 1 if j == direction else m for j, m in enumerate(self.degrees))
            return self._like(degs, False, [d(c) for c in self.coords], self.den)
        W = self.coords[0]
        dW = d(W)
        num = [(d(X) * W - X * dW) * lift for X in self.coords[1:]]
        degs = tuple(2 * m for m in self.degrees)
        return self._like(degs, True, [W * W, *num])

    # ------------------------------------------------------------------------------------------------
    # substitution: evaluation, subdivision, reparametrization, composition
    # ------------------------------------------------------------------------------------------------
    def segment(self, direction: int, t0: Any, t1: Any):
        """The piece over [t0, t1] in ``direction``, reparametrized to [0, 1] (t0 > t1 reverses it).

        H(a, b) -> H((1 - t0) a + (1 - t1) b, t0 a + t1 b). Exact for rational t0, t1 and for field elements
        (symbolic split points)."""
        if not 0 <= direction < self.k:
            raise InputError(f"direction must be in 0..{self.k - 1}")
        v0, v1 = _as_scalar(t0, "parameter"), _as_scalar(t1, "parameter")
        obj = self.with_field(_field_of_scalars([v0, v1]))
        F, bc = obj.field, obj.bctx
        n0, d0 = _split(v0 if F.is_rational else F(v0), F)
        n1, d1 = _split(v1 if F.is_rational else F(v1), F)
        q = d0 * (d1 / d0.gcd(d1)) if not (d0.is_constant() and d1.is_constant()) else F.ctx.constant(1)
        s0, s1 = q / d0, q / d1
        # images: a -> (q - q t0) a + (q - q t1) b ; b -> q t0 a + q t1 b
        A0 = bc.from_field(q - n0 * s0)
        A1 = bc.from_field(q - n1 * s1)
        B0 = bc.from_field(n0 * s0)
        B1 = bc.from_field(n1 * s1)
        x = bc.gens[bc.x(direction)]
        img = {direction: (A0 + A1 * x, B0 + B1 * x)}
        coords = [substitute(c, bc, img, obj.degrees, bc, what="reparametrization") for c in obj.coords]
        n = obj.degrees[direction]
        den = None
        if not obj.rational:
            qn = bc.from_field(q) ** n
            den = obj._den_or_one() * qn if not q.is_constant() else obj.den
            if q.is_constant() and q != 1:
                coords = [c / (q.leading_coefficient() ** n) for c in coords]
        return obj._like(obj.degrees, obj.rational, coords, den)

    def subdivide(self, direction: int, t: Any):
        """Split at parameter ``t`` in ``direction`` into the pieces over [0, t] and [t, 1]."""
        return BernsteinForm.segment(self, direction, 0, t), BernsteinForm.segment(self, direction, t, 1)

    def moebius(self, direction: int, matrix: Sequence[Sequence[Any]]):
        """Projective reparametrization (a, b) -> (m00 a + m01 b, m10 a + m11 b) in ``direction``.

        The result is rational (polynomial objects are made rational first). With matrix [[1, 0], [0, c]]
        it is the classical Moebius reweighting that keeps t = 0 and t = 1 fixed and scales the weights by c**i.
        """
        m = [[_as_scalar(x, "matrix entry") for x in row] for row in matrix]
        if len(m) != 2 or any(len(r) != 2 for r in m):
            raise InputError("moebius needs a 2 x 2 matrix")
        obj = self.to_rational_form().with_field(_field_of_scalars([x for r in m for x in r]))
        F, bc = obj.field, obj.bctx
        sp = [_split(x if F.is_rational else F(x), F) for r in m for x in r]
        D = denominator_lcm(F.ctx.constant(1), [dn for _n, dn in sp])
        ints = [bc.from_field(n * (D / dn)) for n, dn in sp]
        x = bc.gens[bc.x(direction)]
        img = {direction: (ints[0] + ints[1] * x, ints[2] + ints[3] * x)}
        coords = [substitute(c, bc, img, obj.degrees, bc, what="Moebius reparametrization") for c in obj.coords]
        return obj._like(obj.degrees, True, coords)

    def restrict(self, direction: int, value: Any):
        """Fix parameter ``direction`` at ``value``: an object with one direction fewer (an isoparametric
        curve of a surface, or a point-valued form of degree () for a curve)."""
        if not 0 <= direction < self.k:
            raise InputError(f"direction must be in 0..{self.k - 1}")
        v = _as_scalar(value, "parameter")
        obj = self.with_field(_field_of_scalars([v]))
        F, bc = obj.field, obj.bctx
        tgt = bernstein_context(F, self.k - 1)
        nv, dv = _split(v if F.is_rational else F(v), F)
        img = {direction: (tgt.from_field(dv - nv), tgt.from_field(nv))}
        keep = {dd: (dd if dd < direction else dd - 1) for dd in range(self.k) if dd != direction}
        coords = [substitute(c, bc, img, obj.degrees, tgt, keep, "restriction") for c in obj.coords]
        degs = tuple(n for j, n in enumerate(obj.degrees) if j != direction)
        den = None
        if not obj.rational:
            n = obj.degrees[direction]
            den = tgt.from_field(bc.to_field(obj._den_or_one())) * tgt.from_field(dv) ** n
        return _form_class_for(len(degs))._new(F, degs, obj.rational, coords, den)

    def evaluate_exact(self, params: Sequence[Any]) -> list[Scalar]:
        """Exact homogeneous coordinates at a parameter point (a list of scalars, weight first if rational)."""
        if len(params) != self.k:
            raise InputError(f"expected {self.k} parameter value(s), got {len(params)}")
        vals = [_as_scalar(p, "parameter") for p in params]
        F0 = _field_of_scalars(vals)
        if self.field.is_rational and F0.is_rational and all(v != 1 for v in vals):
            # H(1 - t, t) = (1 - t)**n h(t / (1 - t)) in each direction
            args = [v / (1 - v) for v in vals]
            scale = fmpq(1)
            for v, n in zip(vals, self.degrees):
                scale *= (1 - v) ** n
            return [c(*args) * scale if not c.is_zero() else fmpq(0) for c in self.coords]
        obj = self.with_field(F0)
        F, bc = obj.field, obj.bctx
        pts = bernstein_context(F, 0)
        img = {}
        scale = F.ctx.constant(1)
        for dd, v in enumerate(vals):
            nv, dv = _split(v if F.is_rational else F(v), F)
            img[dd] = (pts.from_field(dv - nv), pts.from_field(nv))
            scale = scale * dv ** obj.degrees[dd]
        den_f = bc.to_field(obj._den_or_one()) * scale
        out = []
        for c in obj.coords:
            num = substitute(c, bc, img, obj.degrees, pts, {}, "evaluation").project_to_context(F.ctx)
            e = F.from_polynomials(num, den_f)
            out.append(e.shrink())
        return out

    def point(self, params: Sequence[Any]) -> list[Scalar]:
        """Exact Cartesian point (a list of scalars); for rational objects the weight is divided out."""
        h = self.evaluate_exact(params)
        if not self.rational:
            return h
        w = h[0]
        if w == 0:
            raise InputError(f"the weight vanishes at {tuple(params)}: the point is at infinity")
        out = []
        for x in h[1:]:
            q = x / w
            out.append(q.shrink() if isinstance(q, FieldElement) else q)
        return out

    # ------------------------------------------------------------------------------------------------
    # composition
    # ------------------------------------------------------------------------------------------------
    def compose(self, inner: Sequence[BernsteinForm]):
        """Composition with scalar inner objects, one per direction of ``self`` (Elber 1992, eq. (6.1)-(6.4)).

        ``self(u_0(s), ..., u_{k-1}(s))`` where each ``u_d`` is a scalar object over the inner parameter space
        (curve or surface, polynomial or rational). With ``u_d = U_d / W_d`` homogeneous, the result is
        ``H(W_0 - U_0, U_0, ...)``: polynomial when self and every ``u_d`` are polynomial, of degree
        sum_d n_d * deg(u_d) (Table 6.1), rational otherwise.
        """
        if len(inner) != self.k:
            raise InputError(f"composition needs {self.k} inner scalar object(s), got {len(inner)}")
        kin = inner[0].k
        for u in inner:
            if not isinstance(u, BernsteinForm) or not u.is_scalar:
                raise InputError("inner objects of a composition must be scalar Bezier objects")
            if u.k != kin:
                raise InputError("inner objects of a composition must share one parameter space")
        F = self.field.join(*[u.field for u in inner])
        outer = self.embed(F)
        inn = [u.embed(F) for u in inner]
        tgt = bernstein_context(F, kin)
        # homogeneous pairs (W, U) of every inner scalar
        pairs = []
        for u in inn:
            if u.rational:
                pairs.append((u.coords[0], u.coords[1], u.degrees, True))
            else:
                pairs.append((u._den_or_one() * tgt.one_power(u.degrees), u.coords[0], u.degrees, False))
        bc = outer.bctx
        imgs = {dd: (W - U, U) for dd, (W, U, _dg, _r) in enumerate(pairs)}
        degs = [0] * kin
        for dd in range(outer.k):
            for j in range(kin):
                degs[j] += outer.degrees[dd] * pairs[dd][2][j]
        degs_t = tuple(degs)
        check_degrees(degs_t, "composition")
        coords = [substitute(c, bc, imgs, outer.degrees, tgt, {}, "composition") for c in outer.coords]
        cls = _form_class_for(kin)
        all_poly = not outer.rational and not any(p[3] for p in pairs)
        if all_poly:
            den = tgt.from_field(bc.to_field(outer.den)) if outer.den is not None else None
            for dd in range(outer.k):
                if inn[dd].den is not None:
                    f = checked_pow(inn[dd].den, outer.degrees[dd])
                    den = f if den is None else den * f
            return cls._new(F, degs_t, False, coords, den)
        if outer.rational:
            return cls._new(F, degs_t, True, coords)
        W = outer._den_or_one().project_to_context(tgt.ctx) if outer.den is not None else tgt.ctx.constant(1)
        for dd in range(outer.k):
            W = W * checked_pow(pairs[dd][0], outer.degrees[dd])
        return cls._new(F, degs_t, True, [W, *coords])

    # ------------------------------------------------------------------------------------------------
    # equality
    # ------------------------------------------------------------------------------------------------
    def equals(self, other: BernsteinForm) -> bool:
        """Equality as functions (after elevation; rational objects compared projectively)."""
        if not isinstance(other, BernsteinForm):
            return False
        try:
            a, b = self._common(other)
        except (InputError, FieldError):
            return False
        if a.k != b.k or a.ncoords != b.ncoords:
            return False
        F = a.field

        def red(p):
            return reduce_radicals(F, p) if F.nrad else p

        if a.rational:
            Wa, Wb = a.coords[0], b.coords[0]
            return all(red(x * Wb) == red(y * Wa) for x, y in zip(a.coords[1:], b.coords[1:]))
        degs = tuple(max(x, y) for x, y in zip(a.degrees, b.degrees))
        a, b = a.elevate_to(degs), b.elevate_to(degs)
        Da, Db = a._den_or_one(), b._den_or_one()
        return all(red(x * Db) == red(y * Da) for x, y in zip(a.coords, b.coords))

    def is_zero(self) -> bool:
        """Is the object identically zero (every Cartesian coordinate; the weight is ignored)?"""
        start = 1 if self.rational else 0
        return all(c.is_zero() for c in self.coords[start:])

    def same_representation(self, other: BernsteinForm) -> bool:
        """True if the degrees, kind and control points are identical (not only the function)."""
        if not isinstance(other, BernsteinForm) or self.k != other.k or self.degrees != other.degrees:
            return False
        if self.rational != other.rational or self.ncoords != other.ncoords:
            return False
        try:
            a, b = self._join(other)
        except (InputError, FieldError):
            return False
        return a.control_net() == b.control_net()

    # ------------------------------------------------------------------------------------------------
    # floats
    # ------------------------------------------------------------------------------------------------
    def float_control_net(self) -> np.ndarray:
        """Control coefficients as a float array of shape (n_0 + 1, ..., ncoords) (weight first if rational)."""
        key = "floats"
        if key in self._cache:
            return self._cache[key]
        if self.field.params:
            raise FieldError(
                f"this object depends on the parameters {self.field.params}; substitute values with .subs(...) "
                "before evaluating in floating point"
            )
        import numpy as np

        arr = np.zeros((*tuple(n + 1 for n in self.degrees), self.ncoords))
        for c, d in enumerate(self._coefficient_arrays()):
            for idx, v in d.items():
                if isinstance(v, FieldElement):
                    if v.field.has_imaginary_unit and v.imag != 0:
                        raise FieldError("complex control points cannot be evaluated as real floats")
                    arr[(*idx, c)] = float(v.real if v.field.has_imaginary_unit else v)
                else:
                    arr[(*idx, c)] = int(v.p) / int(v.q)
        self._cache[key] = arr
        return arr

    def evaluate_float(self, params: Sequence[np.ndarray]) -> np.ndarray:
        """Evaluate at float parameter arrays (one array per direction, broadcast to a common shape N).

        Returns an array of shape (N, dimension) of Cartesian coordinates."""
        from symgeom.bezier.floateval import evaluate_points

        return evaluate_points(self.float_control_net(), self.rational, params)

    # ------------------------------------------------------------------------------------------------
    # parameters
    # ------------------------------------------------------------------------------------------------
    def subs(self, values: dict[str, Any]):
        """Substitute exact values for parameters of the coefficient field (e.g. ``{'a': 2, 'b': '1/3'}``)."""
        net = self.control_net()

        def sub(node):
            if isinstance(node, list):
                return [sub(x) for x in node]
            if isinstance(node, FieldElement):
                keep = {k: v for k, v in values.items() if k in node.field.params}
                return node.subs(keep) if keep else node
            return node

        unknown = set(values) - set(self.field.params)
        if unknown:
            raise InputError(f"{sorted(unknown)} are not parameters of {self.field}")
        return type(self)._from_control_net(sub(net), self.k, self.rational, None)

    @property
    def parameters(self) -> tuple[str, ...]:
        return self.field.params

    # ------------------------------------------------------------------------------------------------
    # sympy
    # ------------------------------------------------------------------------------------------------
    def to_sympy(self, variables: Sequence[Any]) -> list:
        """The Cartesian coordinates as sympy expressions in the given parameter symbols."""
        import sympy

        from symgeom.exact.field import to_sympy

        syms = [sympy.Symbol(v) if isinstance(v, str) else v for v in variables]
        if len(syms) != self.k:
            raise InputError(f"expected {self.k} variable(s)")
        net = self._coefficient_arrays()
        exprs = []
        for d in net:
            e = sympy.Integer(0)
            for idx, v in d.items():
                term = to_sympy(v)
                for dd, i in enumerate(idx):
                    n = self.degrees[dd]
                    term *= sympy.binomial(n, i) * syms[dd] ** i * (1 - syms[dd]) ** (n - i)
                e += term
            exprs.append(e)
        if self.rational:
            return [x / exprs[0] for x in exprs[1:]]
        return exprs


def denominator_lcm(D: fmpq_mpoly, polys: Sequence[fmpq_mpoly]) -> fmpq_mpoly:
    """A least common multiple of D and the polynomials (D times the new factors of each in turn): the common
    denominator of a control net."""
    for p in polys:
        D = D * (p / D.gcd(p))
    return D


def _mul_den(a: fmpq_mpoly | None, b: fmpq_mpoly | None) -> fmpq_mpoly | None:
    if a is None:
        return b
    if b is None:
        return a
    return a * b


_FORM_CLASSES: dict[int, type] = {}


def register_form_class(k: int, cls: type) -> None:
    _FORM_CLASSES[k] = cls


def _form_class_for(k: int) -> type:
    return _FORM_CLASSES.get(k, BernsteinForm)


__all__ = ["BernsteinForm", "register_form_class"]
