"""Which pairs of natural quadrics have rational rolling-ball blends (Dahl 2014, sec. 2.5, Thm 2.15).

At fixed radius R two surfaces blend rationally iff their R-offsets meet in a rational curve, which for every R holds
for the *rationally stable* pairs (Sec. 1.1.1): plane/cone (a conic), two cones with two touching points (two
conics), or with one (a nodal quartic, the Steiner case), cone/sphere with one touching point, and plane/plane,
plane/sphere, sphere/sphere (a line, circles). For cones p(u) = p0 + u p01, q(v) = q0 + v q01, Thm 2.15 puts q(v)
into the isotropic quadric of P:

    (2.48)  A v^2 + 2 B v + C = 0,   A = <q01, p01>^2 - ||q01||^2 ||p01||^2,
            B = <q0 - p0, p01><q01, p01> - <q0 - p0, q01> ||p01||^2,  C = <q0 - p0, p01>^2 - ||q0 - p0||^2 ||p01||^2;

they are in oriented contact iff B^2 - A C = 0, at v0 = -B / A (2.49). With p(u0) the sphere of P touching q(v0):
equal radii, two touching points; radii of opposite signs, an isolated point; else one touching point. A = 0 (a
light-like plane of p01, q01; dahl_blends.md sec. 2.2.5) is degenerate; if also B = C = 0 every sphere of Q touches P.

The blend of radius R lives on the R-offsets, and offsetting subtracts R from every radius: the contact and case 1
do not change, but cases 2 and 3 do (case 2 holds for the offsets iff R lies strictly between the two touching
radii). :func:`classify_at_radius` classifies the offsets; for a cone and a sphere touching at T it also tells the
isolated point (the second fundamental forms at T differ by a definite form, r_S / r_p < 1) from the nodal quartic
(r_S / r_p > 1), and for an isolated point decides exactly whether it is the only real point of the offsets (the
member of their pencil singular at T is a definite cone). :func:`isolated_point_error` is the refusal.

>>> P = Cone([0, 0, -1, 1], [1, 0, -1, 1])  # cylinders of radii 1 and 4 whose 2-offsets (radii -1, 2) ...
>>> Q = Cone([0, 0, 2, 4], [0, 1, 2, 4])    # ... cross on both sides of the plane z = 0, touching at 0
>>> classify(P, Q).configuration, classify_at_radius(P, Q, 2).configuration
('one touching point', 'isolated point')
>>> print(isolated_point_error(P, Q, 2, classify_at_radius(P, Q, 2)))  # doctest: +ELLIPSIS
cylinder/cylinder, radius 2: the offsets meet in an isolated point (Thm 2.15, case 2) at (0, 0, 0) and nowhere ...
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from symgeom.blends.quadrics import quadric_form
from symgeom.errors import DegenerateConfigurationError
from symgeom.exact.field import exact, shrink
from symgeom.exact.vectors import cross, sign
from symgeom.laguerre.minkowski import OrientedSphere, minkowski_norm_squared, minkowski_product
from symgeom.laguerre.surfaces import Cone, NaturalQuadric, OrientedPlane, SphereSurface


@dataclass
class Classification:
    """The result of :func:`classify`."""

    stable: bool
    configuration: str
    reason: str
    touching_spheres: tuple[OrientedSphere, OrientedSphere] | None = None
    touching_point: tuple | None = None
    degenerate: bool = False
    data: dict = field(default_factory=dict)


def cone_cone_quadratic(P: Cone, Q: Cone) -> tuple:
    """The coefficients (A, B, C) of (2.48) (with the middle coefficient written 2B)."""
    p0, p01 = P.p0.vector, P.direction
    q0, q01 = Q.p0.vector, Q.direction
    qp = [a - b for a, b in zip(q0, p0)]
    np01 = minkowski_norm_squared(p01)
    k = minkowski_product(q01, p01)
    A = shrink(k * k - minkowski_norm_squared(q01) * np01)
    B = shrink(minkowski_product(qp, p01) * k - minkowski_product(qp, q01) * np01)
    C = shrink(minkowski_product(qp, p01) ** 2 - minkowski_norm_squared(qp) * np01)
    return A, B, C


def classify_cones(P: Cone, Q: Cone) -> Classification:
    """Thm 2.15 for two cones (or cylinders)."""
    flipped = Cone(OrientedSphere(Q.p0.center, -Q.p0.radius), OrientedSphere(Q.p1.center, -Q.p1.radius))
    if P.same_surface(flipped):
        return Classification(
            False,
            "degenerate: the same cone with opposite orientations",
            "the two cones are one surface with opposite normals: a ball cannot touch one surface from both sides, "
            "there is nothing to blend",
            degenerate=True,
        )
    A, B, C = cone_cone_quadratic(P, Q)
    data = {"A": A, "B": B, "C": C}
    if A == 0:
        if B == 0:
            if C == 0:
                return Classification(
                    False,
                    "degenerate: every sphere of the second cone touches the first",
                    "(2.48) vanishes identically (the span of the two lines is light-like)",
                    degenerate=True,
                    data=data,
                )
            return Classification(
                False, "no oriented contact", "(2.48) has no solution: the cones are not in oriented contact", data=data
            )
        v0 = shrink(-C / (2 * B))
        data["degenerate_leading_coefficient"] = True
    else:
        disc = shrink(B * B - A * C)
        data["discriminant"] = disc
        if disc != 0:
            return Classification(
                False,
                "not rationally stable",
                "the cones are not in oriented contact (the discriminant of (2.48) is not zero): their offsets meet in "
                "a quartic of genus 1, which has no rational parametrization",
                data=data,
            )
        v0 = shrink(-B / A)
    q = Q.sphere_at(v0)
    p = P.tangent_sphere(q)
    data["v0"] = v0
    rp, rq = p.radius, q.radius
    if rp == rq:
        if p.vector != q.vector:  # pragma: no cover - Thm 2.15: then the spheres coincide
            raise DegenerateConfigurationError("equal radii but different touching spheres")
        if rp == 0:
            # the common sphere is the common apex; when the plane of the two lines is space-like (A < 0) two
            # balls of the spine touch both cones at that apex, where neither cone has a normal
            data["common_apex"] = p.center
        return Classification(
            True,
            "two touching points",
            "the lines meet in a common sphere; the offsets meet in two conics (Thm 2.15, case 1)",
            (p, q),
            None,
            A == 0,
            data,
        )
    if sign(shrink(rp * rq)) < 0:
        return Classification(
            True, "isolated point", "the cones meet in an isolated point (Thm 2.15, case 2)", (p, q), None, A == 0, data
        )
    T = p.touching_point(q)
    return Classification(
        True,
        "one touching point",
        "the offsets meet in a quartic with a node at the touching point (Thm 2.15, case 3)",
        (p, q),
        T,
        A == 0,
        data,
    )


def classify(s0: NaturalQuadric, s1: NaturalQuadric) -> Classification:
    """Classify a pair of natural quadrics (Laguerre data) for rational fixed-radius blends.

    >>> classify(OrientedPlane((0, 0, 1), 0), OrientedPlane((0, 1, 0), 0)).configuration
    'plane/plane'
    """
    kinds = {type(s0), type(s1)}
    if kinds == {OrientedPlane}:
        if all(x == 0 for x in cross(s0.normal, s1.normal)):
            return Classification(
                False,
                "parallel planes",
                "parallel planes have no rolling-ball blend of fixed radius (their offsets do not meet in a curve)",
            )
        return Classification(True, "plane/plane", "the offsets meet in a line (a cylinder blend)")
    if OrientedPlane in kinds and Cone in kinds:
        return Classification(True, "plane/cone", "the offsets meet in a conic (Sec. 2.3)")
    if OrientedPlane in kinds and SphereSurface in kinds:
        return Classification(True, "plane/sphere", "the offsets meet in a circle (a torus blend)")
    if kinds == {SphereSurface}:
        return Classification(True, "sphere/sphere", "the offsets meet in a circle (a Dupin-cyclide blend)")
    if kinds == {Cone}:
        return classify_cones(s0, s1)
    # cone and sphere
    cone = s0 if isinstance(s0, Cone) else s1
    sph = s1 if isinstance(s1, SphereSurface) else s0
    S = sph.sphere
    if cone.contains_sphere(S):
        return Classification(
            False,
            "inscribed sphere",
            "the sphere is inscribed in the cone: they touch along a circle, and the offsets meet in that circle only",
        )
    if not cone.in_contact(S):
        return Classification(
            False,
            "not rationally stable",
            "the sphere is not on the isotropic quadric of the "
            "cone (Cor. 2.5): the offsets meet in a quartic of genus 1",
        )
    p = cone.tangent_sphere(S)
    T = cone.touching_point(S)
    return Classification(
        True,
        "cone and sphere",
        "the sphere is in oriented contact with the cone: one touching point (Sec. 2.5)",
        (p, S),
        T,
    )


def _definite(K: list) -> bool:
    """Is the symmetric 3x3 form K definite (Sylvester's criterion: leading minors d1, d2, d3 with d2 > 0 and
    sign d1 = sign d3 != 0), exactly?"""
    d1 = K[0][0]
    d2 = shrink(K[0][0] * K[1][1] - K[0][1] * K[1][0])
    d3 = shrink(
        K[0][0] * (K[1][1] * K[2][2] - K[1][2] * K[2][1])
        - K[0][1] * (K[1][0] * K[2][2] - K[1][2] * K[2][0])
        + K[0][2] * (K[1][0] * K[2][1] - K[1][1] * K[2][0])
    )
    s1 = sign(shrink(d1))
    return sign(d2) > 0 and s1 != 0 and sign(d3) == s1


def singular_pencil_member(o0: NaturalQuadric, o1: NaturalQuadric, T: tuple) -> list:
    """The quadratic part K of F0 - lambda F1, the member of the pencil of the two (offset) quadrics that is
    singular at their common point of tangency T (F0 - lambda F1 = (X - T)^T K (X - T)): every real common point
    X lies on the real cone (X - T)^T K (X - T) = 0, so a definite K leaves T the only one."""
    (A0, g0, _c0), (A1, g1, _c1) = quadric_form(o0), quadric_form(o1)
    G0 = [shrink(sum(A0[i][j] * T[j] for j in range(3)) + g0[i]) for i in range(3)]
    G1 = [shrink(sum(A1[i][j] * T[j] for j in range(3)) + g1[i]) for i in range(3)]
    k = next(i for i in range(3) if G1[i] != 0)
    lam = shrink(G0[k] / G1[k])
    return [[shrink(A0[i][j] - lam * A1[i][j]) for j in range(3)] for i in range(3)]


def classify_at_radius(s0: NaturalQuadric, s1: NaturalQuadric, R: Any) -> Classification:
    """Thm 2.15 where the blend of radius R lives: :func:`classify` of the R-offsets, with the isolated point of a
    cone and a sphere told apart (see the module docstring). For an isolated point, ``data`` holds the point
    (``"point"``), the offsets' touching radii (``"radii"``) and ``"only_point"``: True when it is the only real
    common point of the offsets (decided exactly), so that no ball of radius R touches both surfaces anywhere."""
    R = exact(R)
    o0, o1 = s0.offset(R), s1.offset(R)
    cl = classify(o0, o1)
    if cl.configuration == "cone and sphere":
        p, S = cl.touching_spheres
        if p.radius != 0 and sign(shrink(S.radius / p.radius - 1)) < 0:
            cl = Classification(
                True,
                "isolated point",
                f"the offset sphere and the offset cone touch with r_S / r_p = {shrink(S.radius / p.radius)} < 1: "
                "their second fundamental forms at the touching point differ by a definite form, so they meet in an "
                "isolated point there (the cone/sphere form of Thm 2.15, case 2)",
                cl.touching_spheres,
                cl.touching_point,
                data=dict(cl.data),
            )
    if cl.configuration == "isolated point":
        p, q = cl.touching_spheres
        T = p.touching_point(q)
        only = _definite(singular_pencil_member(o0, o1, T))
        cl.data.update(point=T, radii=(p.radius, q.radius), only_point=only)
        at = ", ".join(str(x) for x in T)
        cl.reason = (
            f"the offsets meet only in the isolated point ({at}) (Thm 2.15, case 2): no ball of radius {R} touches both"
            if only
            else f"the offsets meet in an isolated point at ({at}) (Thm 2.15, case 2), and the member of their pencil "
            "singular there is not definite, so they can meet again away from it (a real branch where it is "
            "indefinite): the blend runs along such a branch"
        )
    return cl


def isolated_point_error(s0: NaturalQuadric, s1: NaturalQuadric, R: Any, cl: Classification) -> Exception:
    """The refusal of a blend whose R-offsets meet in an isolated point (Thm 2.15, case 2), naming the
    configuration, the point, the offsets' touching radii and the radii at which the same surfaces do blend."""
    R = exact(R)
    names = "/".join(s.kind_name if isinstance(s, Cone) else s.kind for s in (s0, s1))
    rp, rq = cl.data["radii"]
    T = ", ".join(str(x) for x in cl.data["point"])
    if isinstance(s0, Cone) and isinstance(s1, Cone):
        # case 2 for the offsets iff R lies strictly between the touching radii rp + R, rq + R of the surfaces
        lo, hi = shrink(rp + R), shrink(rq + R)
        if sign(shrink(lo - hi)) > 0:
            lo, hi = hi, lo
        why = f"the offsets' touching spheres have radii {rp} and {rq}, of opposite signs"
        other = f"case 2 holds exactly for {f'{lo} < ' if sign(lo) > 0 else ''}R < {hi} (case 3 outside)"
    else:
        rP, rS = rp, rq  # classify gives (the cone's touching sphere, the sphere) in either order
        why = (
            f"in its cone/sphere form: the offset sphere's radius {rS} and the offset cone's touching sphere's {rP} "
            "have ratio below 1"
        )
        other = f"the pair meets in a nodal quartic for R {'<' if sign(shrink(rS - rP)) > 0 else '>'} {shrink(rP + R)}"
    if not cl.data.get("only_point"):  # the pencil's cone is not definite: T need not be the only real point
        return DegenerateConfigurationError(
            f"{names}, radius {R}: the offsets meet in an isolated point (Thm 2.15, case 2) at ({T}) ({why}); the "
            "member of their pencil singular there is not definite, so they can meet away from it, but symgeom found "
            "no real branch there to blend along"
        )
    return DegenerateConfigurationError(
        f"{names}, radius {R}: the offsets meet in an isolated point (Thm 2.15, case 2) at ({T}) and nowhere else "
        f"({why}), so no rolling ball of that radius exists; {other}"
    )


__all__ = [
    "Any",
    "Classification",
    "classify",
    "classify_at_radius",
    "classify_cones",
    "cone_cone_quadratic",
    "isolated_point_error",
    "singular_pencil_member",
]
