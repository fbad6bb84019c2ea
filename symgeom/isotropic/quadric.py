"""Quadrics of R^3_{++0} with exact coefficients, and their transformation by isotropic isometries.

A quadric is ``Q = w^T A w + 2 z b . w + gamma z^2 + e_x x + e_y y + e_z z + f`` with w = (x, y) (Dahl 2014,
ch. 5; notation of dahl_isotropic.md sec. 2.2), stored as its symmetric 4 x 4 matrix ``M`` on homogeneous
points (1, x, y, z), weight first: Q = v^T M v. Under an isometry g (:class:`~symgeom.isotropic.space.
IsotropicIsometry`, matrix T) the image quadric g(Q) = Q o g^{-1} has matrix T^{-T} M T^{-1}, so

    A' = R^T A R + R^T b a^T + a b^T R + gamma a a^T (for the inverse map), b' ~ c (R^T b + gamma a),
    gamma' ~ c^2 gamma:

"gamma = 0" and "gamma = 0, b = 0" are invariant conditions, which split the classification into three cases.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import fmpq

from symgeom.errors import InputError
from symgeom.exact.field import FieldElement, Scalar, exact, shrink, to_sympy
from symgeom.exact.vectors import sign as sign_of
from symgeom.isotropic.linalg import identity, mat_mul, rank, transpose
from symgeom.isotropic.polymap import PolyVector, apply_matrix, polynomial_of
from symgeom.isotropic.space import IsotropicIsometry

VARS = ("x", "y", "z")


class Quadric:
    """An exact quadric of R^3_{++0} (see the module docstring). Construct from its matrix, from coefficients
    or from an expression: ``Quadric.parse("x**2 + 2*y**2 - z**2 - 1")``."""

    __slots__ = ("M",)

    def __init__(self, M: Sequence[Sequence[Any]]):
        m = [[exact(x) for x in row] for row in M]
        if len(m) != 4 or any(len(r) != 4 for r in m):
            raise InputError("a quadric matrix is 4 x 4, on homogeneous points (1, x, y, z)")
        if any(m[i][j] != m[j][i] for i in range(4) for j in range(i + 1, 4)):
            raise InputError("a quadric matrix must be symmetric")
        if all(m[i][j] == 0 for i in range(1, 4) for j in range(1, 4)):
            raise InputError("the quadratic part is zero: this is a plane or a constant, not a quadric")
        self.M = [[shrink(x) for x in row] for row in m]

    # -- construction ------------------------------------------------------------------------------------
    @classmethod
    def parse(cls, expr: Any) -> Quadric:
        """From a polynomial of degree 2 in x, y, z (a string, sympy expression or exact scalar); other
        symbols are parameters of the coefficients. '=' is allowed: 'lhs = rhs' means lhs - rhs."""
        if isinstance(expr, str) and "=" in expr:
            parts = expr.split("=")
            if len(parts) != 2 or not parts[0].strip() or not parts[1].strip():
                raise InputError(f"cannot read {expr!r} as an equation 'lhs = rhs'")
            expr = f"({parts[0]}) - ({parts[1]})"
        p, F = polynomial_of(expr, VARS)
        coeffs = PolyVector(F, VARS, [p]).split(p)[0]
        deg = next((sum(k) for k in coeffs if sum(k) > 2), 0)
        if deg:
            raise InputError(f"{expr} has degree {deg} > 2 in x, y, z: not a quadric")
        unit = ((0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1))

        def entry(i: int, j: int) -> Scalar:
            c = coeffs.get(tuple(a + b for a, b in zip(unit[i], unit[j])), fmpq(0))
            return c if i == j else c * fmpq(1, 2)

        return cls([[entry(i, j) for j in range(4)] for i in range(4)])

    # -- coefficients ------------------------------------------------------------------------------------
    @property
    def A(self) -> list[list[Scalar]]:
        return [[self.M[1][1], self.M[1][2]], [self.M[2][1], self.M[2][2]]]

    @property
    def b(self) -> list[Scalar]:
        return [self.M[1][3], self.M[2][3]]

    @property
    def gamma(self) -> Scalar:
        return self.M[3][3]

    @property
    def linear(self) -> list[Scalar]:
        return [shrink(2 * self.M[0][i]) for i in (1, 2, 3)]

    @property
    def constant(self) -> Scalar:
        return self.M[0][0]

    @property
    def parameters(self) -> tuple[str, ...]:
        return tuple(sorted({p for r in self.M for x in r if isinstance(x, FieldElement) for p in x.free_params}))

    # -- evaluation --------------------------------------------------------------------------------------
    def __call__(self, p: Sequence[Any]) -> Scalar:
        v = [fmpq(1), *(exact(a) for a in p)]
        return shrink(sum((v[i] * self.M[i][j] * v[j] for i in range(4) for j in range(4)), fmpq(0)))

    def expression(self) -> Scalar:
        x, y, z = (exact(n) for n in VARS)
        return self((x, y, z))

    def to_sympy(self):
        import sympy

        return sympy.expand(to_sympy(self.expression()))

    def __str__(self) -> str:
        import sympy

        return sympy.sstr(self.to_sympy())

    def __repr__(self) -> str:
        return f"Quadric({self})"

    def contains_map(self, F: PolyVector) -> bool:
        """Does the homogeneous map F = (F_0, F_1, F_2, F_3) lie on Q: F^T M F = 0 identically?"""
        MF = apply_matrix(self.M, F)
        Fv = F.embed(MF.field)
        return Fv.reduce(sum((Fv.mul(a, b) for a, b in zip(Fv.coords, MF.coords)), MF.field.ctx.constant(0))).is_zero()

    # -- transformations ---------------------------------------------------------------------------------
    def transform(self, g: IsotropicIsometry) -> Quadric:
        """The image g(Q) = Q o g^{-1}: matrix T^{-T} M T^{-1}."""
        Ti = g.inverse().matrix()
        return Quadric(mat_mul(transpose(Ti), mat_mul(self.M, Ti)))

    def scale(self, mu: Any) -> Quadric:
        m = exact(mu)
        if m == 0:
            raise InputError("a quadric equation cannot be scaled by 0")
        return Quadric([[shrink(m * x) for x in r] for r in self.M])

    def proportional(self, other: Quadric) -> bool:
        """Do both define the same quadric (equations proportional)?"""
        a = [x for r in self.M for x in r]
        b = [x for r in other.M for x in r]
        k = next(i for i, x in enumerate(a) if x != 0)
        if b[k] == 0:
            return False
        return all(shrink(x * b[k] - y * a[k]) == 0 for x, y in zip(a, b))

    def ratio(self, other: Quadric) -> Scalar:
        """mu with other = mu self (after checking proportionality)."""
        if not self.proportional(other):
            raise InputError("the quadrics are not proportional")
        i, j = next((i, j) for i in range(4) for j in range(4) if self.M[i][j] != 0)
        return shrink(other.M[i][j] / self.M[i][j])

    def substitute(self, values: dict[str, Any]) -> Quadric:
        def sub(x):
            if not isinstance(x, FieldElement):
                return x
            v = {k: val for k, val in values.items() if k in x.free_params}
            return shrink(x.subs(v)) if v else x

        return Quadric([[sub(x) for x in r] for r in self.M])

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Quadric) and self.M == other.M

    def __hash__(self) -> int:
        return hash(str(self))


def binary_form(A: Sequence[Sequence[Scalar]], v: Sequence[Any]) -> Scalar:
    """v^T A v for a symmetric 2 x 2 block A: A_11 v_1^2 + 2 A_12 v_1 v_2 + A_22 v_2^2."""
    return shrink(A[0][0] * v[0] ** 2 + 2 * A[0][1] * v[0] * v[1] + A[1][1] * v[1] ** 2)


def characteristic_polynomial(M: Sequence[Sequence[Scalar]]) -> list[Scalar]:
    """Coefficients [c_0, ..., c_n] of det(lambda I - M) (Faddeev-LeVerrier, exact)."""
    n = len(M)
    ident = identity(n)
    coeffs: list[Scalar] = [fmpq(0)] * (n + 1)
    coeffs[n] = fmpq(1)
    Mk = [[fmpq(0)] * n for _ in range(n)]
    c = fmpq(1)
    for k in range(1, n + 1):
        Mk = [[shrink(x + (c * ident[i][j])) for j, x in enumerate(row)] for i, row in enumerate(mat_mul(M, Mk))]
        AM = mat_mul(M, Mk)
        c = shrink(-sum((AM[i][i] for i in range(n)), fmpq(0)) / k)
        coeffs[n - k] = c
    return coeffs


def inertia(M: Sequence[Sequence[Scalar]], sign=None) -> tuple[int, int, int]:
    """(positive, negative, zero) eigenvalue counts of a real symmetric matrix, exactly: the characteristic
    polynomial of a symmetric matrix has only real roots, so Descartes' rule of signs counts them exactly.
    ``sign`` decides signs of symbolic entries (default: exact signs of numbers).

    >>> inertia(Quadric.parse("x**2 + y**2 - z**2 - 1").M), inertia([[2, 1], [1, 2]])
    ((2, 2, 0), (2, 0, 0))
    """
    sg = sign or sign_of
    cs = characteristic_polynomial(M)
    n = len(M)
    zero = next(i for i, c in enumerate(cs) if sg(c) != 0)
    nz = [c for c in cs[zero:]]
    pos = _variations([sg(c) for c in nz])
    neg = _variations([sg(c) * (-1) ** i for i, c in enumerate(nz)])
    return pos, neg, n - pos - neg


def _variations(signs: list[int]) -> int:
    s = [x for x in signs if x]
    return sum(1 for a, b in zip(s, s[1:]) if a != b)


def matrix_rank(M: Sequence[Sequence[Scalar]]) -> int:
    return rank(M)


__all__ = ["Quadric", "binary_form", "characteristic_polynomial", "inertia", "mat_mul", "matrix_rank", "transpose"]
