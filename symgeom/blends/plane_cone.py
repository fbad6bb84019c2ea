"""Rolling-ball blends between a plane and a cone (Dahl 2014, sec. 2.3, Thms 2.6, 2.8, 2.9, eq. (2.15)).

**Canonical placement** (the thesis's): the R-offsets meet in the spine conic in z = 0; the plane is z = -R with
unit normal (0, 0, 1), and the cone the member v = v0 of the family through the offset focal spheres:

* elliptic (2.8)-(2.9): spine (a 2t/(1+t^2), b (1-t^2)/(1+t^2), 0), 0 < b < a, c = sqrt(a^2 - b^2),
  p0 = (c, 0, v; R - v), p1 = (-c, 0, -b^2/v; R - b^2/v);
* hyperbolic (2.16)-(2.17): spine (a (1+t^2)/(2t), b (1-t^2)/(2t), 0), c = sqrt(a^2 + b^2),
  p0 = (c, 0, v; R - v), p1 = (-c, 0, b^2/v; R + b^2/v);
* parabolic (2.19)-(2.20): spine (t^2/a, 2t, 0), p0 = (a, 0, v; R - v), p1 = (a - v^2/a, 0, 2v; R).

No closed form is typed in: Lemma 2.4 *derives* the touching curves on the cones of symbolic v from the ball
(spine(t); R), the family B(t, v) of (2.13), (2.18), (2.21), of bidegree (4, 2); then sec. 2.3.1: t = 2 t~ - 1,
v = k v~ / (1 - v~) (k = b, or a for the parabolic spine) and the subdivision at v~0 = v0 / (v0 + k), so that u = 0
is on the plane and u = 1 on the cone. **General position** (:func:`plane_cone_blend_general`): the spine conic from
the focal (Dandelin) spheres of the offsets, the rigid motion to the canonical placement (exactly, in a quadratic
extension when needed), and the canonical patch mapped back.
"""

from __future__ import annotations

from functools import cache
from typing import Any

from flint import fmpq

from symgeom.bezier import BezierSurface
from symgeom.bezier.convert import curve_from_functions, surface_from_functions
from symgeom.blends.spine import square_root as _sqrt
from symgeom.canal.patch import BlendPatch, parameter_interval
from symgeom.errors import DegenerateConfigurationError, FieldError, InputError
from symgeom.exact.field import FieldElement, exact, shrink
from symgeom.exact.vectors import cross, dot3, sign, sub
from symgeom.laguerre.dandelin import focal_spheres, foci
from symgeom.laguerre.minkowski import OrientedSphere, minkowski_norm_squared
from symgeom.laguerre.surfaces import Cone, OrientedPlane

SPINES = ("elliptic", "hyperbolic", "parabolic")
DEFAULT_T_RANGE = {
    "elliptic": (fmpq(-1), fmpq(1)),
    "hyperbolic": (fmpq(1, 2), fmpq(2)),
    "parabolic": (fmpq(-1), fmpq(1)),
}


def _positive(x, name: str) -> Any:
    v = exact(x)
    try:
        s = sign(v)
    except FieldError:
        return v  # symbolic: no sign to check
    if s <= 0:
        raise InputError(f"{name} must be positive, got {v}")
    return v


def spine_functions(spine: str, a: Any, b: Any = None) -> list:
    """The canonical spine conic as exact rational functions of the parameter t."""
    t = exact("t")
    if spine == "elliptic":
        return [a * 2 * t / (1 + t * t), b * (1 - t * t) / (1 + t * t), fmpq(0)]
    if spine == "hyperbolic":
        return [a * (1 + t * t) / (2 * t), b * (1 - t * t) / (2 * t), fmpq(0)]
    if spine == "parabolic":
        return [t * t / a, 2 * t, fmpq(0)]
    raise InputError(f"spine must be one of {', '.join(SPINES)}, got {spine!r}")


def focal_distance(spine: str, a: Any, b: Any) -> Any:
    """c = sqrt(a^2 - b^2) (elliptic) or sqrt(a^2 + b^2) (hyperbolic), exactly (possibly in Q(sqrt d))."""
    return _sqrt(a * a - b * b) if spine == "elliptic" else _sqrt(a * a + b * b)


def family_cone(spine: str, a: Any, b: Any, R: Any, v: Any, c: Any = None) -> Cone:
    """The cone of parameter v of the canonical family (2.9), (2.17) or (2.20) (``c`` may be given, e.g. as a
    free symbol; by default it is the focal distance)."""
    if spine == "elliptic":
        c = focal_distance(spine, a, b) if c is None else c
        return Cone([c, 0, v, R - v], [-c, 0, -b * b / v, R - b * b / v])
    if spine == "hyperbolic":
        c = focal_distance(spine, a, b) if c is None else c
        return Cone([c, 0, v, R - v], [-c, 0, b * b / v, R + b * b / v])
    if spine == "parabolic":
        return Cone([a, 0, v, R - v], [a - v * v / a, 0, 2 * v, R])
    raise InputError(f"spine must be one of {', '.join(SPINES)}, got {spine!r}")


def minimal_radius_of_curvature(spine: str, a: Any, b: Any = None) -> Any:
    """The minimal radius of curvature of the canonical conic: b^2/a for the ellipse (0 < b < a) and the
    hyperbola (at the vertices), 2a for the parabola y^2 = 4 a x (at the vertex)."""
    if spine in ("elliptic", "hyperbolic"):
        return shrink(b * b / a)
    return shrink(2 * a)


def _validate(spine: str, a: Any, b: Any, R: Any, v0: Any):
    if spine not in SPINES:
        raise InputError(f"spine must be one of {', '.join(SPINES)}, got {spine!r}")
    a = _positive(a, "a")
    if spine != "parabolic":
        if b is None:
            raise InputError(f"the {spine} spine needs b")
        b = _positive(b, "b")
        if spine == "elliptic":
            try:
                if sign(shrink(a - b)) == 0:
                    raise InputError(
                        f"a = b = {a}: the spine is a circle, the cone's axis is perpendicular to the plane (coaxial "
                        "case): the blend is a torus, which the canonical form of blend plane-cone does not cover "
                        "(give the plane and the cone to blend --spec, which builds it); an elliptic spine needs "
                        "0 < b < a"
                    )
                if sign(shrink(a - b)) < 0:
                    raise InputError(f"an elliptic spine needs 0 < b < a, got a = {a}, b = {b}")
            except FieldError:
                pass
    else:
        b = None
    R = _positive(R, "the radius R")
    v0 = _positive(v0, "v0 (minus the radius of the offset focal sphere at the positive focal point)")
    rmin = minimal_radius_of_curvature(spine, a, b)
    try:
        if sign(shrink(R - rmin)) >= 0:
            raise DegenerateConfigurationError(
                f"the radius R = {R} is at or above the minimal radius of curvature {rmin} of the {spine} spine: "
                "the pipe surface self-intersects (Dahl 2014, Thm 3.26); choose R < " + str(rmin)
            )
    except FieldError:
        pass
    return a, b, R, v0


@cache
def symbolic_family(spine: str) -> BezierSurface:
    """The family B(t, v) = [T_v(t)] of Thms 2.6, 2.8, 2.9 with symbolic a, b, c, R, derived once by Lemma 2.4 (with
    check=False: the ball's contact holds modulo c^2 = a^2 -+ b^2) and cached, of bidegree (4, 2) in (t, v); free
    symbols never rationalize a denominator, which would double the degree for irrational a, b or c."""
    a, b, c, R, v = (exact(x) for x in ("a", "b", "c", "R", "v"))
    ball = OrientedSphere(spine_functions(spine, a, b), R)
    cone = family_cone(spine, a, b, R, v, c=c) if spine != "parabolic" else family_cone(spine, a, b, R, v)
    T = cone.touching_point(ball, check=False)
    return surface_from_functions(list(T), ("t", "v"))


def blend_family(spine: str, a: Any, b: Any, R: Any) -> BezierSurface:
    """The family B(t, v) = [T_v(t)] of touching curves on the pipe surface (Thms 2.6, 2.8, 2.9) for given
    (exact, possibly irrational or symbolic) a, b, R: :func:`symbolic_family` with the values substituted."""
    if spine not in SPINES:
        raise InputError(f"spine must be one of {', '.join(SPINES)}, got {spine!r}")
    fam = symbolic_family(spine)
    vals = {"a": exact(a), "R": exact(R)}
    if spine != "parabolic":
        vals["b"] = exact(b)
        vals["c"] = focal_distance(spine, vals["a"], vals["b"])
    # substituting a symbol by itself is skipped (symbolic use keeps its parameters)
    vals = {k: x for k, x in vals.items() if not (isinstance(x, FieldElement) and str(x) == k)}
    return fam.subs(vals) if vals else fam


def canonical_surfaces(spine: str, a: Any, b: Any, R: Any, v0: Any) -> tuple[OrientedPlane, Cone]:
    return OrientedPlane([0, 0, 1], -exact(R)), family_cone(spine, a, b, R, exact(v0))


def _patch_from_family(family: BezierSurface, t0: Any, t1: Any, v0: Any, k: Any) -> BezierSurface:
    """Sec. 2.3.1: t in [t0, t1] -> [0, 1]; v = k v~/(1 - v~); subdivision at v~0 = v0/(v0 + k)."""
    P = family.segment(0, t0, t1)
    if sign(shrink(v0 + k)) != 0 and sign(shrink(v0)) > 0:
        Q = P.moebius(1, [[1, -k], [0, k]])
        return Q.segment(1, 0, shrink(v0 / (v0 + k)))
    return P.segment(1, 0, v0)


def _interval(spine: str, t0: Any, t1: Any) -> tuple:
    """[t0, t1] (defaults per spine), t0 < t1, and on one branch of the hyperbolic spine (its pole is t = 0)."""
    t0, t1 = parameter_interval(t0, t1, DEFAULT_T_RANGE[spine], "spine parameter interval")
    if spine == "hyperbolic" and sign(t0) * sign(t1) <= 0:
        raise DegenerateConfigurationError(
            f"the hyperbolic spine has a pole at t = 0, inside [{t0}, {t1}]: choose t0, t1 on one branch (both > 0 "
            "or both < 0)"
        )
    return t0, t1


def plane_cone_blend(
    spine: str, a: Any, b: Any = None, R: Any = 1, v0: Any = None, t0: Any = None, t1: Any = None
) -> BlendPatch:
    """The rolling-ball blend of radius R of the canonical plane and cone (Thms 2.6, 2.8, 2.9), as a rational
    Bezier patch of bidegree (4, 2) over t in [t0, t1] (default [-1, 1]; [1/2, 2] for the hyperbolic spine).

    >>> patch = plane_cone_blend("elliptic", 2, 1, "1/4", 1)
    >>> patch.bidegree, patch.parameters["c"]
    ((4, 2), sqrt(3))
    """
    if v0 is None:
        raise InputError("v0 is required")
    a, b, R, v0 = _validate(spine, a, b, R, v0)
    patch = _canonical_blend(spine, a, b, R, v0, t0, t1)
    if b is not None:
        patch.parameters["b"] = b
    if spine != "parabolic":
        patch.parameters["c"] = focal_distance(spine, a, b)
    return patch


def _canonical_blend(spine: str, a: Any, b: Any, R: Any, v0: Any, t0: Any, t1: Any) -> BlendPatch:
    t0, t1 = _interval(spine, t0, t1)
    family = blend_family(spine, a, b, R)
    surf = _patch_from_family(family, t0, t1, v0, a if spine == "parabolic" else b).normalize_weights()
    sp = curve_from_functions(spine_functions(spine, a, b), "t", rational=True).segment(t0, t1)
    params = {"spine": spine, "a": a, "R": R, "v0": v0, "t0": t0, "t1": t1}
    surfaces = canonical_surfaces(spine, a, b, R, v0)
    return BlendPatch(surf, sp, R, surfaces, f"plane/cone, {spine} spine", (4, 2), params)


# -- general position ----------------------------------------------------------------------------------------


def coaxial_message(cone: Cone) -> str:
    """The refusal of the coaxial plane/cone (or plane/cylinder) configuration."""
    k = cone.kind_name
    return (
        f"the {k}'s axis is perpendicular to the plane (coaxial case): the blend is a torus, which the canonical "
        "frame of Thms 2.6-2.9 does not cover (the spine is a circle, its foci coincide: c = 0 in (2.8)-(2.9)); "
        "symgeom.blends.special builds it (blend --spec)"
    )


def canonical_frame(plane: OrientedPlane, cone: Cone, R: Any) -> dict:
    """Spine type, canonical parameters (a, b, c, v0) and the rigid motion x_c = M (x - O) to the canonical
    placement, from the focal spheres of the R-offsets of the plane and the cone."""
    R = _positive(R, "the radius R")
    PR, CR = plane.offset(R), cone.offset(R)
    fs = focal_spheres(PR, CR)
    n = list(plane.normal)
    hR = PR.h
    if fs.minus is None:
        raise DegenerateConfigurationError(
            "the offset cone has no focal sphere touching the offset plane from the side of the rolling ball; "
            "with these orientations the plane and the cone have no rolling-ball blend of this radius "
            "(reverse the orientation of the plane or the cone, Dahl 2014, Rem. 2.7)"
        )
    Fpos = fs.minus
    v0 = shrink(dot3(n, Fpos.center) - hR)
    fo = foci(PR, fs)
    if fs.conic in ("ellipse", "hyperbola"):
        Fneg = fs.plus
        fpos, fneg = list(fo["minus"]), list(fo["plus"])
        diff = sub(fpos, fneg)
        c2 = shrink(dot3(diff, diff) / 4)
        if c2 == 0:
            raise InputError(coaxial_message(cone))
        a2 = shrink(minkowski_norm_squared(Fpos - Fneg) / 4)
        b2 = shrink(a2 - c2) if fs.conic == "ellipse" else shrink(c2 - a2)
        a, b, c = _sqrt(a2), _sqrt(b2), _sqrt(c2)
        O = [shrink((x + y) / 2) for x, y in zip(fpos, fneg)]
        e1 = [shrink(x / (2 * c)) for x in diff]
        spine = "elliptic" if fs.conic == "ellipse" else "hyperbolic"
    else:
        if cone.is_cylinder:
            raise DegenerateConfigurationError("a plane parallel to the generators of a cylinder cuts it in lines")
        f = list(fo["minus"])
        A = list(CR.apex())
        hA = shrink(dot3(n, A) - hR)
        if hA != shrink(2 * v0):
            raise DegenerateConfigurationError("internal: the apex height is not twice the focal height")
        Ap = [shrink(x - hA * y) for x, y in zip(A, n)]
        diff = sub(f, Ap)
        if all(x == 0 for x in diff):  # pragma: no cover - a parabolic section has its focus off the apex's foot
            raise DegenerateConfigurationError("the focus of the parabolic section lies below the cone's apex")
        dist = _sqrt(dot3(diff, diff))
        a = shrink(v0 * v0 / dist)
        b, c = None, None
        e1 = [shrink(x / dist) for x in diff]
        O = [shrink(x - a * y) for x, y in zip(f, e1)]
        spine = "parabolic"
    e3 = n
    e2 = cross(e3, e1)
    M = [e1, e2, e3]
    return {"spine": spine, "a": a, "b": b, "c": c, "v0": v0, "R": R, "rotation": M, "origin": O}


def plane_cone_blend_general(
    plane: OrientedPlane, cone: Cone, R: Any, t0: Any = None, t1: Any = None, expect: str | None = None
) -> BlendPatch:
    """The rolling-ball blend of radius R between an oriented plane and an oriented cone in any placement."""
    fr = canonical_frame(plane, cone, R)
    if expect is not None and fr["spine"] != expect:
        raise DegenerateConfigurationError(
            f"the R-offsets of this plane and cone meet in a {fr['spine'].replace('ic', 'a').replace('ola', 'ola')}"
            f" spine ({fr['spine']}), not the requested {expect} one"
        )
    M, O = fr["rotation"], fr["origin"]
    Mt = [[M[j][i] for j in range(3)] for i in range(3)]
    # the data in canonical coordinates must be the canonical plane and a member of the canonical family
    tr = [-dot3(M[i], O) for i in range(3)]
    plane_c, cone_c = plane.transform(M, tr), cone.transform(M, tr)
    Rv = fr["R"]
    if list(plane_c.normal) != [0, 0, 1] or plane_c.h != shrink(-Rv):
        raise DegenerateConfigurationError("internal: the plane is not canonical after the rigid motion")
    fam = family_cone(fr["spine"], fr["a"], fr["b"], Rv, fr["v0"])
    if not cone_c.same_surface(fam):
        raise DegenerateConfigurationError(
            "the cone is not in the canonical family of cones through the focal spheres (its orientation is "
            "opposite to the one the closed form covers, Dahl 2014, Rem. 2.7)"
        )
    rmin = minimal_radius_of_curvature(fr["spine"], fr["a"], fr["b"])
    if sign(shrink(Rv - rmin)) >= 0:
        raise DegenerateConfigurationError(
            f"the radius R = {Rv} is at or above the minimal radius of curvature {rmin} of the spine conic: the "
            "pipe surface self-intersects (Dahl 2014, Thm 3.26)"
        )
    if sign(fr["v0"]) > 0:
        canon = plane_cone_blend(fr["spine"], fr["a"], fr["b"], Rv, fr["v0"], t0, t1)
    else:
        canon = _canonical_blend(fr["spine"], fr["a"], fr["b"], Rv, fr["v0"], t0, t1)
    surf = canon.surface.transform(Mt, O)
    sp = canon.spine.transform(Mt, O)
    params = dict(canon.parameters)
    params["rotation"] = str([[str(x) for x in row] for row in M])
    params["origin"] = str([str(x) for x in O])
    return BlendPatch(surf, sp, Rv, (plane, cone), canon.configuration, (4, 2), params)


__all__ = [
    "SPINES",
    "blend_family",
    "canonical_frame",
    "canonical_surfaces",
    "family_cone",
    "minimal_radius_of_curvature",
    "plane_cone_blend",
    "plane_cone_blend_general",
    "spine_functions",
]
