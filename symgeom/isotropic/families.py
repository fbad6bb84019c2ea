"""Families of i-M circles on quadrics of R^3_{++0}, with parametrizations in which they are isoparametric
(Dahl 2014, sec. 5.3, derived: dahl_isotropic.md sec. 1.3 and 2.3).

For a quadric Q = w^T A w + 2 z b . w + gamma z^2 + e . (x, y, z) + f:

* **ellipses (E)**: the plane z = p x + q y + r cuts Q in an ellipse with circular top view iff
  A + b p^T + p b^T + gamma p p^T = lambda I with lambda != 0 (p = (p, q)). With gamma != 0 and P = p + b/gamma
  this reads S + gamma P P^T = lambda I (S the Schur complement): lambda is the eigenvalue mu_j of S with
  (mu_j - mu_i)/gamma > 0 and P = +-sqrt((mu_j - mu_i)/gamma) times the unit eigenvector of mu_i -- a pair of
  directions, or the horizontal planes when S = lambda I; with gamma = 0 the system is linear, one direction.
  A direction is a family when the top-view radius^2(r), a quadratic in r, is positive for some r;
* **vertical parabolas (P)**: gamma = 0 is needed. If b != 0 the vertical planes b . w = c (c != 0) cut
  parabolas when d^T A d != 0 for d perpendicular to b: one family. If b = 0 and z occurs, every vertical plane
  of a direction d with d^T A d != 0 does: a two-parameter family;
* **lines (L)**: the real ruling families (rank 4 with inertia (2, 2): two; rank 3 with a real cone: one),
  except families of vertical lines (the isotropic cylinders). They come from Q = p_1 U_1 U_2 + p_2 U_3 U_4 (or
  = U_1 U_2 - k L^2 for cones), a factorization read off the exact LDL^T (Lagrange) decomposition.

Every family has a parametrization F(s, t) in which the members are the curves t = const (the family
parameter t, s along the member); :meth:`CircleFamily.verify` checks exactly that F lies on Q and that the
member at a *generic* t is an i-M circle of the stated kind (the test of :mod:`symgeom.isotropic.circles` over
Q(t)). Signs of symbolic coefficients are decided by a ``sign`` oracle (default: exact numbers only;
:func:`sample_sign` decides at a sample point of a parameter domain).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from flint import fmpq

from symgeom.errors import DegenerateConfigurationError, FieldError, InputError, NotRationalError, VerificationError
from symgeom.exact.field import FieldElement, Scalar, exact, shrink, sqrt_of
from symgeom.exact.grammar import number_to_string as ns
from symgeom.exact.vectors import norm2
from symgeom.exact.vectors import sign as sign_of
from symgeom.isotropic.circles import classify_curve
from symgeom.isotropic.linalg import echelon, identity, nullspace
from symgeom.isotropic.polymap import PolyVector, polynomial_of
from symgeom.isotropic.quadric import Quadric, binary_form, inertia, matrix_rank

Sign = Callable[[Scalar], int]


def sample_sign(values: dict[str, Any]) -> Sign:
    """A sign oracle deciding symbolic expressions at the sample point ``values`` (branch decisions valid on the
    region of the parameter domain where those signs do not change)."""
    vals = {k: exact(v) for k, v in values.items()}

    def sign(x: Scalar) -> int:
        if isinstance(x, FieldElement) and x.free_params:
            y = x.subs({k: v for k, v in vals.items() if k in x.field.params})
            return sign_of(shrink(y))
        return sign_of(x)

    return sign


# ------------------------------------------------------------------------------------------------------------
# the family object
# ------------------------------------------------------------------------------------------------------------


@dataclass
class CircleFamily:
    """One family of i-M circles on a quadric. ``kind``: 'line', 'parabola' or 'ellipse'; ``dimension``: 1 or 2
    (the two-parameter parabola families); ``parametrization``: F(s, t) with members t = const."""

    kind: str
    dimension: int
    description: str
    parametrization: PolyVector
    data: dict = field(default_factory=dict)

    def member(self, t: Any) -> PolyVector:
        """The member at the family parameter t (exact), as a curve in s."""
        F = self.parametrization
        tv = exact(t)
        out = F.substitute({"t": tv}) if not isinstance(tv, FieldElement) else None
        if out is None:
            raise InputError("member() takes a rational family parameter")
        return PolyVector(out.field, ("s",), out.coords).primitive()

    def generic_member(self) -> PolyVector:
        """The member at a symbolic t: a curve in s over Q(t, params)."""
        F = self.parametrization
        return PolyVector(F.field, ("s",), F.coords)

    def verify(self, Q: Quadric) -> None:
        """Exact: F lies on Q, and the generic member (and, for two-parameter families, the generic curve
        s = const) is an i-M circle of this kind."""
        F = self.parametrization
        if not Q.contains_map(F):
            raise VerificationError(f"the parametrization of the {self.kind} family does not lie on {Q}")
        for v in ("s", "t")[: self.dimension]:
            test = classify_curve(PolyVector(F.field, (v,), F.coords), v)
            if test.circle is None or test.circle.kind != self.kind:
                bad = f"the generic member of the {self.kind} family is not one: {test.reason}"
                other = "the other isoparametric curves of the two-parameter family are not members"
                raise VerificationError(bad if v == "s" else other)

    def to_json(self) -> dict:
        return {
            "kind": self.kind,
            "dimension": self.dimension,
            "description": self.description,
            "parametrization": [str(x) for x in self.parametrization.affine_sympy()],
            "parameters": "members are the curves t = const, s runs along a member",
            "bidegree": list(self.parametrization.bidegree()),
        }


# ------------------------------------------------------------------------------------------------------------
# exact LDL^T (Lagrange) and the ruling families
# ------------------------------------------------------------------------------------------------------------


def ldl(M: list[list[Scalar]]) -> list[tuple[Scalar, list[Scalar]]]:
    """Q(v) = sum_k d_k (L_k . v)^2 for the symmetric matrix M (Lagrange's reduction; the L_k independent)."""
    n = len(M)
    A = [[shrink(x) for x in row] for row in M]
    out: list[tuple[Scalar, list[Scalar]]] = []
    while True:
        i = next((k for k in range(n) if A[k][k] != 0), None)
        if i is not None:
            d = A[i][i]
            row = list(A[i])
            L = [shrink(x / d) for x in row]
            A = [[shrink(A[a][b] - row[a] * row[b] / d) for b in range(n)] for a in range(n)]
            out.append((d, L))
            continue
        pair = next(((a, b) for a in range(n) for b in range(a + 1, n) if A[a][b] != 0), None)
        if pair is None:
            return out
        a, b = pair
        m = A[a][b]
        ra, rb = list(A[a]), list(A[b])
        out.append((shrink(1 / (2 * m)), [shrink(x + y) for x, y in zip(ra, rb)]))
        out.append((shrink(-1 / (2 * m)), [shrink(x - y) for x, y in zip(ra, rb)]))
        A = [[shrink(A[p][q] - (ra[p] * rb[q] + rb[p] * ra[q]) / m) for q in range(n)] for p in range(n)]


def _inverse(T: list[list[Scalar]]) -> list[list[Scalar]]:
    n = len(T)
    aug = [list(T[i]) + row for i, row in enumerate(identity(n))]
    R, piv = echelon(aug)
    if piv[:n] != list(range(n)):
        raise DegenerateConfigurationError("singular change of coordinates")
    return [[R[i][n + j] for j in range(n)] for i in range(n)]


def _poly_from_forms(Tinv: list[list[Scalar]], e: list[Any]) -> PolyVector:
    coords = [shrink(sum((Tinv[k][j] * e[j] for j in range(4)), fmpq(0))) for k in range(4)]
    return PolyVector.from_functions(coords, ("s", "t"), homogeneous=True).primitive()


def _factors(M: list[list[Scalar]], sign: Sign) -> list[tuple[Scalar, list[Scalar], list[Scalar]]]:
    """Pair the positive and negative squares of :func:`ldl`: p L^2 + n L'^2 = p U_1 U_2 with U = L -+ rho L',
    rho = sqrt(-n / p); returns (p, U_1, U_2) per pair and (p, L, None) for the unpaired positive squares."""
    dec = ldl(M)
    P, N = [(d, L) for d, L in dec if sign(d) > 0], [(d, L) for d, L in dec if sign(d) < 0]
    out = []
    for k, (p, Lp) in enumerate(P):
        if k >= len(N):
            out.append((p, Lp, None))
            continue
        rho, _ = sqrt_of(shrink(-N[k][0] / p))
        Ln = N[k][1]
        out.append((p, [shrink(a - rho * b) for a, b in zip(Lp, Ln)], [shrink(a + rho * b) for a, b in zip(Lp, Ln)]))
    return out


def ruling_families(Q: Quadric, sign: Sign = sign_of) -> list[CircleFamily]:
    """The families of non-isotropic lines on Q (see the module docstring)."""
    M = Q.M
    r = matrix_rank(M)
    pos, neg, _ = inertia(M, sign)
    s, t = exact("s"), exact("t")
    if r == 4 and (pos, neg) == (2, 2):
        (p1, U1, U2), (p2, U3, U4) = _factors(M, sign)
        Tinv = _inverse([U1, U2, [shrink(-p2 / p1 * x) for x in U3], U4])
        fams = []
        for label, e in (("first regulus", [t * s, 1, s, t]), ("second regulus", [s * t, 1, t, s])):
            fams.append(CircleFamily("line", 1, f"rulings of the {label}", _poly_from_forms(Tinv, e)))
        for f in fams:
            f.data["joint_parametrization"] = fams[1].parametrization
        return fams
    if r == 3 and (pos, neg) in ((2, 1), (1, 2)):
        Mm = M if (pos, neg) == (2, 1) else [[shrink(-x) for x in row] for row in M]
        kernel = nullspace(Mm, 4)[0]
        if kernel[0] == 0 and kernel[1] == 0 and kernel[2] == 0:
            return []  # a cylinder with vertical rulings: isotropic lines are not i-M circles
        (p1, U1, U2), (p2, L2, _) = _factors(Mm, sign)
        W = next(e for e in identity(4) if matrix_rank([U1, U2, L2, e]) == 4)
        F = _poly_from_forms(_inverse([U1, U2, L2, W]), [t * t, shrink(-p2 / p1), t, s])
        return [CircleFamily("line", 1, f"rulings of the {'cone' if kernel[0] != 0 else 'cylinder'}", F)]
    return []


# ------------------------------------------------------------------------------------------------------------
# ellipses with circular top view
# ------------------------------------------------------------------------------------------------------------


def _section(Q: Quadric, p: Scalar, q: Scalar) -> tuple[Scalar, Scalar, Scalar, Scalar, Scalar, Scalar]:
    """Q(x, y, p x + q y + r) = lam_x x^2 + lam_xy x y + lam_y y^2 + e_x(r) x + e_y(r) y + c(r)."""
    x, y, r = exact("x"), exact("y"), exact("r")
    d = _coefficients(Q((x, y, p * x + q * y + r)), ("x", "y"))
    return tuple(d.get(k, fmpq(0)) for k in ((2, 0), (1, 1), (0, 2), (1, 0), (0, 1), (0, 0)))


def _coefficients(x: Scalar, variables: tuple[str, ...]) -> dict[tuple[int, ...], Scalar]:
    """The polynomial x as {exponents in ``variables``: coefficient}."""
    poly, F = polynomial_of(x, variables)
    return PolyVector(F, variables, [poly]).split(poly)[0]


def _coeffs_in_r(x: Scalar) -> tuple[Scalar, Scalar, Scalar]:
    """(alpha, beta, delta) of a polynomial alpha r^2 + beta r + delta in r."""
    if not isinstance(x, FieldElement) or "r" not in x.free_params:
        return fmpq(0), fmpq(0), x
    d = _coefficients(x, ("r",))
    if any(k[0] > 2 for k in d):
        raise VerificationError("internal: the top-view radius^2 is not quadratic in r")
    return d.get((2,), fmpq(0)), d.get((1,), fmpq(0)), d.get((0,), fmpq(0))


def _has_positive(alpha: Scalar, beta: Scalar, delta: Scalar, sign: Sign) -> bool:
    sa = sign(alpha)
    if sa > 0:
        return True
    if sa == 0:
        return sign(beta) != 0 or sign(delta) > 0
    return sign(shrink(beta * beta - 4 * alpha * delta)) > 0


def _conic_point(alpha, beta, delta, sign: Sign):
    """A point (r0, rho0) of rho^2 = alpha r^2 + beta r + delta with rho0 > 0, preferring rational rho0."""
    cands = [fmpq(0), *([shrink(-beta / (2 * alpha))] if alpha != 0 else [])]
    first = None
    for r0 in cands + [fmpq(num, den) for den in range(1, 7) for num in range(-12, 13)]:
        v = shrink(alpha * r0 * r0 + beta * r0 + delta)
        if sign(v) <= 0:
            continue
        try:
            rho, _ = sqrt_of(v)
        except NotRationalError:
            continue
        if not isinstance(rho, FieldElement) or not rho.used_radicals:
            return r0, rho
        if first is None:
            first = (r0, rho)
    if first is None:
        raise DegenerateConfigurationError("no real circle in the family")
    return first


def _conic_parametrization(alpha, beta, delta, sign: Sign):
    """Rational (r(t), rho(t)) covering the real points of rho^2 = alpha r^2 + beta r + delta, rho >= 0 branch
    included (each circle appears once up to the sign of rho)."""
    t = exact("t")
    if alpha == 0 and beta == 0:
        rho, _ = sqrt_of(delta)
        return t, rho
    if alpha == 0:
        return shrink((t * t - delta) / beta), t
    disc = shrink(beta * beta - 4 * alpha * delta)
    if disc == 0:
        ra, _ = sqrt_of(alpha)
        r1 = shrink(-beta / (2 * alpha))
        return t, shrink(ra * (t - r1))
    r0, rho0 = _conic_point(alpha, beta, delta, sign)
    d1 = shrink(2 * alpha * r0 + beta)
    u = shrink((2 * rho0 * t - d1) / (alpha - t * t))
    return shrink(r0 + u), shrink(rho0 + t * u)


def _eigen(S, sign: Sign):
    """Eigenvalues and eigenvectors of a symmetric 2 x 2 matrix, in the field (FieldError if they need a nested
    radical: classify first and use the canonical form)."""
    a, b, c = S[0][0], S[0][1], S[1][1]
    if b == 0:
        return [(a, (fmpq(1), fmpq(0))), (c, (fmpq(0), fmpq(1)))]
    r = _root(shrink((a - c) ** 2 + 4 * b * b), "eigenvalues of the top-view block")
    return [(mu, (b, shrink(mu - a))) for mu in (shrink((a + c + r) / 2), shrink((a + c - r) / 2))]


def _root(x: Scalar, what: str) -> Scalar:
    """sqrt(x) in the field; FieldError if it is a nested radical (then classify and use the canonical form)."""
    try:
        return sqrt_of(x)[0]
    except NotRationalError:
        raise FieldError(f"the {what} need a nested radical; use the canonical form") from None


def ellipse_families(Q: Quadric, sign: Sign = sign_of) -> list[CircleFamily]:
    A, b, g = Q.A, Q.b, Q.gamma
    directions: list[tuple[Scalar, Scalar, Scalar]] = []
    if sign(g) != 0:
        S = [[shrink(A[i][j] - b[i] * b[j] / g) for j in range(2)] for i in range(2)]
        if S[0][1] == 0 and S[0][0] == S[1][1]:
            if S[0][0] != 0:
                directions.append((shrink(-b[0] / g), shrink(-b[1] / g), S[0][0]))
        else:
            (m1, v1), (m2, v2) = _eigen(S, sign)
            for (mj, _vj), (mi, vi) in (((m1, v1), (m2, v2)), ((m2, v2), (m1, v1))):
                k = shrink((mj - mi) / g)
                if sign(k) > 0 and mj != 0:
                    root = _root(shrink(k / norm2(vi)), "circle directions")
                    for eps in (1, -1):
                        P = (shrink(eps * root * vi[0]), shrink(eps * root * vi[1]))
                        directions.append((shrink(P[0] - b[0] / g), shrink(P[1] - b[1] / g), mj))
    elif b[0] != 0 or b[1] != 0:
        # A11 + 2 b1 p = lam, A22 + 2 b2 q = lam, A12 + b1 q + b2 p = 0
        rows = [
            [2 * b[0], fmpq(0), fmpq(-1), shrink(-A[0][0])],
            [fmpq(0), 2 * b[1], fmpq(-1), shrink(-A[1][1])],
            [b[1], b[0], fmpq(0), shrink(-A[0][1])],
        ]
        R, piv = echelon(rows)
        if piv == [0, 1, 2]:
            p, q, lam = R[0][3], R[1][3], R[2][3]
            if lam != 0:
                directions.append((p, q, lam))
    elif A[0][1] == 0 and A[0][0] == A[1][1] and Q.linear[2] != 0:
        return []  # an i-M sphere: every plane section; reported by im_circle_families
    fams = []
    for p, q, lam in directions:
        l1, lxy, l2, ex, ey, c = _section(Q, p, q)
        if lxy != 0 or l1 != l2:  # pragma: no cover - solved for exactly this
            raise VerificationError("internal: the section's top view is not a circle")
        cx, cy = shrink(-ex / (2 * l1)), shrink(-ey / (2 * l1))
        rad2 = shrink(cx * cx + cy * cy - c / l1)
        al, be, de = _coeffs_in_r(rad2)
        if not _has_positive(al, be, de, sign):
            continue
        rt, rhot = _conic_parametrization(al, be, de, sign)
        s = exact("s")
        w = 1 + s * s
        cxt, cyt = _subs_r(cx, rt), _subs_r(cy, rt)
        X = cxt * w + rhot * (1 - s * s)
        Y = cyt * w + rhot * 2 * s
        Z = p * X + q * Y + rt * w
        F = PolyVector.from_functions([w, X, Y, Z], ("s", "t"), homogeneous=True).primitive()
        data = {"direction": (p, q), "lambda": lam, "centre": (cx, cy), "radius_squared": rad2, "r_of_t": rt}
        fams.append(CircleFamily("ellipse", 1, f"sections by the planes z = {ns(p)}*x + {ns(q)}*y + r", F, data))
    return fams


def _subs_r(x: Scalar, rt: Scalar) -> Scalar:
    """x(r) with r replaced by the rational function r(t) (x polynomial in r)."""
    al, be, de = _coeffs_in_r(x) if isinstance(x, FieldElement) and "r" in x.free_params else (0, 0, x)
    return shrink(al * rt * rt + be * rt + de)


# ------------------------------------------------------------------------------------------------------------
# vertical parabolas
# ------------------------------------------------------------------------------------------------------------


def parabola_families(Q: Quadric, sign: Sign = sign_of) -> list[CircleFamily]:
    A, b, g = Q.A, Q.b, Q.gamma
    if g != 0:
        return []
    s, t = exact("s"), exact("t")
    e = Q.linear
    if b[0] != 0 or b[1] != 0:
        d = (shrink(-b[1]), b[0])
        if binary_form(A, d) == 0:
            return []
        nb = norm2(b)
        x = shrink(t * b[0] / nb + s * d[0])
        y = shrink(t * b[1] / nb + s * d[1])
        z = shrink(-Q((x, y, 0)) / (2 * t + e[2]))
        F = PolyVector.from_functions([x, y, z], ("s", "t")).primitive()
        return [CircleFamily("parabola", 1, "sections by the vertical planes b . (x, y) = t", F, {"direction": d})]
    if e[2] == 0:
        return []
    cands = [(1, 0), (0, 1), (1, 1), (1, -1), (1, 2), (2, 1)]
    d1, d2 = [d for d in (tuple(fmpq(c) for c in d) for d in cands) if binary_form(A, d) != 0][:2]
    x = shrink(t * d1[0] + s * d2[0])
    y = shrink(t * d1[1] + s * d2[1])
    F = PolyVector.from_functions([x, y, shrink(-Q((x, y, 0)) / e[2])], ("s", "t")).primitive()
    desc = "sections by every vertical plane whose direction d has d^T A d != 0 "
    desc += f"(here the directions {d2} along members and {d1} across)"
    return [CircleFamily("parabola", 2, desc, F, {"directions": (d1, d2)})]


# ------------------------------------------------------------------------------------------------------------
# all families
# ------------------------------------------------------------------------------------------------------------


@dataclass
class Families:
    quadric: Quadric
    families: list[CircleFamily]
    im_sphere: bool = False
    all_plane_sections: bool = False
    """True for the i-M sphere z = x^2 + y^2 (+ ...) and the vertical circular cylinder: every non-vertical
    plane section is an i-M circle (a 3-parameter set), on top of the listed families."""

    def counts(self) -> dict[str, Any]:
        out: dict[str, Any] = {"line": 0, "parabola": 0, "ellipse": 0}
        for f in self.families:
            if f.dimension == 2:
                out[f.kind] = "2-parameter"
            elif isinstance(out[f.kind], int):
                out[f.kind] += 1
        out["total_one_parameter"] = sum(v for v in out.values() if isinstance(v, int))
        out["two_parameter"] = any(f.dimension == 2 for f in self.families)
        return out

    def to_json(self) -> dict:
        return {
            "counts": self.counts(),
            "im_sphere": self.im_sphere,
            "every_plane_section_is_an_im_circle": self.all_plane_sections,
            "families": [f.to_json() for f in self.families],
        }


def im_circle_families(Q: Any, sign: Sign = sign_of, verify: bool = True) -> Families:
    """All families of i-M circles on Q (see the module docstring); each verified exactly unless told not to.

    >>> im_circle_families("x**2/4 + y**2 - z**2 - 1").counts()  # a one-sheet hyperboloid
    {'line': 2, 'parabola': 0, 'ellipse': 2, 'total_one_parameter': 4, 'two_parameter': False}
    """
    Qq = Q if isinstance(Q, Quadric) else Quadric.parse(Q)
    A = Qq.A
    circular = Qq.gamma == 0 and Qq.b == [0, 0] and A[0][1] == 0 and A[0][0] == A[1][1]
    fams = ruling_families(Qq, sign) + parabola_families(Qq, sign)
    if not circular:
        fams += ellipse_families(Qq, sign)
    if verify:
        for f in fams:
            f.verify(Qq)
    return Families(Qq, fams, im_sphere=circular and Qq.linear[2] != 0, all_plane_sections=circular)


__all__ = [
    "CircleFamily",
    "Families",
    "ellipse_families",
    "im_circle_families",
    "ldl",
    "parabola_families",
    "ruling_families",
    "sample_sign",
]
