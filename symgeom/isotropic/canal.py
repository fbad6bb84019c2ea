"""Which duals are canal surfaces, and their curves in R^{3,1} (Dahl 2014, sec. 1.2.1 / 5.4, derived).

The dual of F is the envelope of a one-parameter family of oriented spheres exactly when F touches a
one-parameter family of i-M spheres, each along an i-M circle (the sphere's points are the tangent planes of
the oriented sphere; touching along a circle means the sphere is tangent to the dual along a characteristic
circle). For a family of i-M circles on a quadric Q, :func:`tangent_sphere_family` looks for the member of the
pencil of i-M spheres through the generic circle whose gradient is parallel to grad Q along the whole circle --
a linear condition, solved exactly over Q(t). A solution with h_3 = 0 is a vertical cylinder, not an i-M
sphere. The oriented spheres of the solutions form the curve f(t) of the canal surface in R^{3,1}; two such
families make a Dupin cyclide.

:func:`conic_class` describes a conic of R^{3,1}: the signature of the Minkowski product on its plane ((++),
(+-), (+0), ...), its affine type, and -- in a degenerate (+0) plane -- how the null direction n sits: along an
asymptote, as a transverse or conjugate diameter of a hyperbola, along the axis of a parabola or not. The six
(+0) types are the six classes of [34] with signature (+0), matching the six non-vertical cylinders (sec.
1.2.1); the seed attests three symbols: P^[2]_{+0} (the cubic Dupin cyclides), P_{+0} and H~_{+0}.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq

from symgeom.errors import VerificationError
from symgeom.exact.field import Scalar, exact, shrink
from symgeom.exact.vectors import cross, sub
from symgeom.exact.vectors import sign as sign_of
from symgeom.isotropic.circles import classify_curve
from symgeom.isotropic.families import CircleFamily, Sign
from symgeom.isotropic.linalg import coefficient_rows, nullspace, rank
from symgeom.isotropic.polymap import PolyVector, apply_matrix, clear_denominators, field_with, poly_of
from symgeom.isotropic.quadric import Quadric
from symgeom.isotropic.spheres import IMSphere
from symgeom.laguerre.minkowski import minkowski_product


@dataclass
class SphereFamily:
    """The i-M spheres tangent to a quadric along the members of a family, and their oriented spheres
    f(t) = (C(t); R(t)), a curve in R^{3,1} (``curve``: homogeneous (w, w C, w R) in t)."""

    family: CircleFamily
    spheres: IMSphere
    curve: PolyVector
    info: dict = field(default_factory=dict)


def tangent_sphere_family(Q: Quadric, family: CircleFamily) -> SphereFamily | None:
    """The family of i-M spheres touching Q along the members of ``family`` (None if there is none)."""
    test = classify_curve(family.generic_member())
    if test.circle is None:  # pragma: no cover - families are verified
        raise VerificationError("the generic member is not an i-M circle")
    h, g = test.circle.pencil
    C = test.circle.curve
    # grad Q along C (homogeneous): (M C)_{1,2,3}
    K = field_with(C.variables, *[x for row in Q.M for x in row], *h, *g).join(C.field)
    Cv = C.embed(K)
    grad = apply_matrix(Q.M, Cv).coords[1:]

    def sphere_grad(hh):
        C0, C1, C2, _ = Cv.coords
        return [Cv.mul(hh[1], C0) + Cv.mul(hh[4], C1), Cv.mul(hh[2], C0) + Cv.mul(hh[4], C2), Cv.mul(hh[3], C0)]

    # the hyperplanes with their denominators cleared (multiples by functions of t)
    hs, gs = (clear_denominators([poly_of(exact(x), K) for x in hyp], K)[1] for hyp in (h, g))
    Xh, Xg = cross(grad, sphere_grad(hs)), cross(grad, sphere_grad(gs))
    rows = [r for a, b in zip(Xh, Xg) for r in coefficient_rows(PolyVector(K, C.variables, [a, b]), C.variables[0])]
    ns = nullspace(rows, 2)
    if not ns:
        return None
    lam, mu = ns[0]
    hyp = tuple(shrink(lam * Cv.element(x) + mu * Cv.element(y)) for x, y in zip(hs, gs))
    if hyp[3] == 0:
        return None  # tangent along the members to a vertical cylinder or plane: not a sphere
    S = IMSphere.from_hyperplane(hyp)
    o = S.oriented_sphere()
    curve = PolyVector.from_functions([*o.center, o.radius], ("t",)).primitive()
    return SphereFamily(family, S, curve)


def swapped(family: CircleFamily) -> CircleFamily:
    """The other isoparametric curves (s = const) of a two-parameter family, as a family with members t = const."""
    F = family.parametrization
    G = F.compose({"s": F.gen("t"), "t": F.gen("s")})
    return CircleFamily(
        family.kind, family.dimension, family.description + " (the other direction)", G, dict(family.data)
    )


# ------------------------------------------------------------------------------------------------------------
# conics of R^{3,1}
# ------------------------------------------------------------------------------------------------------------


@dataclass
class ConicClass:
    dimension: int
    signature: str
    conic: str
    null_direction: str | None
    pe_circle: bool | None
    label: str
    thesis_symbol: str | None

    def to_json(self) -> dict:
        return dict(self.__dict__)


def _points(curve: PolyVector, count: int) -> list[tuple[Scalar, ...]]:
    out: list[tuple[Scalar, ...]] = []
    k = 0
    while len(out) < count and k < 200:
        t = fmpq((k * 7) % 23 - 11, 1 + k % 5)
        h = curve.at(t)
        if h[0] != 0:
            p = tuple(shrink(x / h[0]) for x in h[1:])
            if p not in out:
                out.append(p)
        k += 1
    return out


def conic_class(curve: PolyVector, sign: Sign = sign_of) -> ConicClass:
    """Describe a rational curve of R^{3,1} given homogeneously (w, w x_1, ..., w x_4): see the module docs.

    >>> circle = PolyVector.from_functions(["1 + t**2", "1 - t**2", "0", "0", "2*t"], ("t",), homogeneous=True)
    >>> conic_class(circle).label  # in the plane of x_1 and the radius: a Lorentzian plane
    '(+-) ellipse'
    """
    rows = coefficient_rows(curve, curve.variables[0])
    r = rank(rows)
    if r <= 2:
        return ConicClass(
            r - 1, "-", "point" if r == 1 else "line", None, None, "a line of R^{3,1}" if r == 2 else "a point", None
        )
    if r > 3:
        return ConicClass(r - 1, "-", "not planar", None, None, "a curve spanning more than a plane", None)
    P = _points(curve, 8)
    P0 = P[0]
    v1 = sub(P[1], P0)
    v2 = next(v for v in (sub(Pk, P0) for Pk in P[2:]) if rank([v1, v]) == 2)
    G = [[shrink(minkowski_product(a, b)) for b in (v1, v2)] for a in (v1, v2)]
    det = shrink(G[0][0] * G[1][1] - G[0][1] ** 2)
    tr = shrink(G[0][0] + G[1][1])
    sd, st = sign(det), sign(tr)
    if sd > 0:
        sig = "(++)" if st > 0 else "(--)"
    elif sd < 0:
        sig = "(+-)"
    else:
        sig = "(+0)" if st > 0 else "(-0)" if st < 0 else "(00)"
    # plane coordinates of the points: P = P0 + a v1 + b v2
    i, j = next((i, j) for i in range(4) for j in range(i + 1, 4) if shrink(v1[i] * v2[j] - v1[j] * v2[i]) != 0)
    det2 = shrink(v1[i] * v2[j] - v1[j] * v2[i])
    coords = []
    for d in (sub(Pk, P0) for Pk in P):
        coords.append((shrink((d[i] * v2[j] - d[j] * v2[i]) / det2), shrink((v1[i] * d[j] - v1[j] * d[i]) / det2)))
    mat = [[a * a, a * b, b * b, a, b, fmpq(1)] for a, b in coords]
    kern = nullspace(mat, 6)
    if len(kern) != 1:  # pragma: no cover - a conic through 8 points in general position
        raise VerificationError("internal: the points do not determine one conic")
    A_, B_, C_ = kern[0][0], kern[0][1], kern[0][2]
    disc = shrink(B_ * B_ - 4 * A_ * C_)
    conic = "ellipse" if sign(disc) < 0 else "hyperbola" if sign(disc) > 0 else "parabola"
    q = lambda al, be: shrink(A_ * al * al + B_ * al * be + C_ * be * be)  # noqa: E731
    null = None
    pe = None
    if sig in ("(+0)", "(-0)"):
        # null direction n = alpha v1 + beta v2 with G n = 0
        n = (shrink(-G[0][1]), G[0][0]) if (G[0][0] != 0 or G[0][1] != 0) else (shrink(-G[1][1]), G[0][1])
        qn = q(*n)
        if conic == "parabola":
            null = "axis" if qn == 0 else "not the axis"
        elif conic == "hyperbola":
            if qn == 0:
                null = "asymptotic"
            else:
                # centre (a_c, b_c); the diameter through it in direction n meets the conic iff q(n) and
                # the value -f at the centre have the same sign
                D_, E_, F_ = kern[0][3], kern[0][4], kern[0][5]
                den = shrink(4 * A_ * C_ - B_ * B_)
                ac = shrink((B_ * E_ - 2 * C_ * D_) / den)
                bc = shrink((B_ * D_ - 2 * A_ * E_) / den)
                fc = shrink(A_ * ac * ac + B_ * ac * bc + C_ * bc * bc + D_ * ac + E_ * bc + F_)
                null = "transverse" if sign(qn) * sign(fc) < 0 else "conjugate"
        else:
            null = "a diameter"
    else:
        # PE circle: the conic's quadratic part is proportional to the metric on the plane
        pe = shrink(A_ * 2 * G[0][1] - B_ * G[0][0]) == 0 and shrink(C_ * G[0][0] - A_ * G[1][1]) == 0
    label = f"{sig} {conic}" + (f", null direction {null}" if null else "") + (", a PE circle" if pe else "")
    symbol = None
    if sig == "(+0)" and conic == "parabola":
        symbol = "P^[2]_{+0}" if null == "axis" else "P_{+0}"
    if sig == "(+0)" and conic == "hyperbola" and null == "conjugate":
        symbol = "H~_{+0}"
    return ConicClass(2, sig, conic, null, pe, label, symbol)


__all__ = ["ConicClass", "SphereFamily", "conic_class", "swapped", "tangent_sphere_family"]
