"""A plane and a cone in general position read from doubles, made exactly consistent with the canonical placement of
the plane/cone closed form (Dahl 2014, Thms 2.6-2.9), so that the blend needs one small square root.

The closed form of :func:`symgeom.blends.plane_cone.plane_cone_blend_general` works in the frame of the spine conic:
semi-axis a, focal distance c, b = sqrt(a^2 - c^2) for the ellipse, v0 the height of the positive focal sphere,
and the rigid motion to the foci's midpoint O with e1 towards the positive focus. Read from doubles (a cone with
tan a = 3/14, an axis tilted by 10 degrees), a2, c2 and b2 are rationals with hundreds of digits whose square roots
cannot be taken exactly. Here the frame is computed from the rationals read, then *snapped*: a and c to the simplest
rationals within ``tolerance`` of sqrt(a2), sqrt(c2), v0 and O likewise (O moved back exactly onto the offset
plane), e1 to a rational unit vector in the plane (a Pythagorean angle). The plane stays exactly the one read, the
cone becomes the member of the canonical family with these data, moved back exactly -- a cone within about
``tolerance`` times the model size of the one read (measured by the caller) -- and only b^2 = a^2 - c^2, a rational
of a few dozen digits, is left under a square root.

>>> from symgeom.laguerre.surfaces import Cone, OrientedPlane
>>> cone = Cone((0, "-39/5", "-12/5", -5), (0, "-78/5", "-64/5", -10))  # apex (0, 0, 8), sin a = 5/13, tilted
>>> P, C = snap_plane_cone(OrientedPlane((0, 0, 1), 0), cone, 1, 1e-12)
>>> C.same_surface(cone), P.to_json()["normal"]
(True, ['0', '0', '1'])
"""

from __future__ import annotations

import math
from typing import Any

from flint import fmpq

from symgeom.errors import DegenerateConfigurationError
from symgeom.exact.coerce import simplest_rational
from symgeom.exact.field import exact, rational_sqrt, shrink
from symgeom.exact.vectors import cross, dot3, sub


def _f(x: Any) -> float:
    return float(x)


def _householder(n: list) -> list[list]:
    """A rational rotation taking e3 to the rational unit vector n (a product of two reflections)."""
    e3 = [fmpq(0), fmpq(0), fmpq(1)]
    if list(n) == e3:
        return [[fmpq(int(i == j)) for j in range(3)] for i in range(3)]
    if list(n) == [0, 0, -1]:
        return [[fmpq(1), fmpq(0), fmpq(0)], [fmpq(0), fmpq(-1), fmpq(0)], [fmpq(0), fmpq(0), fmpq(-1)]]
    v = [a - b for a, b in zip(e3, n)]
    vv = dot3(v, v)
    H = [[fmpq(int(i == j)) - 2 * v[i] * v[j] / vv for j in range(3)] for i in range(3)]  # H e3 = n, det -1
    # compose with the reflection x -> -x of the first coordinate (fixes e3): det +1
    return [[-H[i][0], H[i][1], H[i][2]] for i in range(3)]


def _column(M: list[list], j: int) -> list:
    return [M[i][j] for i in range(3)]


def snap_plane_cone(plane: Any, cone: Any, R: Any, tolerance: float) -> tuple[Any, Any]:
    """The plane (unchanged) and a cone within about ``tolerance`` of ``cone``, both exact, in the canonical
    placement of a plane/cone blend of radius R with an elliptic spine and rational a, c (see the module
    docstring). Raises DegenerateConfigurationError for a parabolic or hyperbolic spine."""
    from symgeom.laguerre.dandelin import focal_spheres, foci
    from symgeom.laguerre.minkowski import minkowski_norm_squared

    R = exact(R)
    PR, CR = plane.offset(R), cone.offset(R)
    fs = focal_spheres(PR, CR)
    if fs.minus is None or fs.conic != "ellipse":
        raise DegenerateConfigurationError(f"the spine is a {fs.conic}, not an ellipse: the edge is not a closed ring")
    n = list(plane.normal)
    hR = PR.h
    fo = foci(PR, fs)
    fpos, fneg = list(fo["minus"]), list(fo["plus"])
    diff = sub(fpos, fneg)
    c2 = shrink(dot3(diff, diff) / 4)
    a2 = shrink(minkowski_norm_squared(fs.minus - fs.plus) / 4)
    if c2 == 0:
        raise DegenerateConfigurationError("coaxial: the spine is a circle (use the torus)")
    v0 = simplest_rational(_f(shrink(dot3(n, fs.minus.center) - hR)), tolerance)
    if cone.p0.radius == cone.p1.radius:
        # a cylinder: the family's member is a cylinder only when b^2 = v0^2, so b = |v0| and (a, c) = b ((1 + t^2),
        # 2 t) / (1 - t^2) with t = tan(theta / 2) rational, theta the axis's tilt (sin theta = c / a)
        b = abs(v0)
        t = simplest_rational(math.tan(math.asin(math.sqrt(_f(c2) / _f(a2))) / 2), tolerance)
        a, c = b * (1 + t * t) / (1 - t * t), b * 2 * t / (1 - t * t)
    else:
        a = simplest_rational(math.sqrt(_f(a2)), tolerance)
        c = simplest_rational(math.sqrt(_f(c2)), tolerance)
    O = [simplest_rational(_f(shrink((x + y) / 2)), tolerance) for x, y in zip(fpos, fneg)]
    off = shrink(hR - dot3(n, O))
    O = [shrink(x + off * y) for x, y in zip(O, n)]  # exactly on the offset plane
    Hn = _householder(n)
    u, w = _column(Hn, 0), _column(Hn, 1)
    e1f = [_f(x) / (2 * math.sqrt(_f(c2))) for x in diff]
    phi = math.atan2(sum(_f(x) * y for x, y in zip(w, e1f)), sum(_f(x) * y for x, y in zip(u, e1f)))
    t = simplest_rational(math.tan(phi / 2), tolerance) if abs(phi) < 3.0 else None
    if t is None:  # phi near pi: use the other half-angle
        t2 = simplest_rational(math.tan((phi - math.pi) / 2), tolerance)
        cphi, sphi = -(1 - t2 * t2) / (1 + t2 * t2), -2 * t2 / (1 + t2 * t2)
    else:
        cphi, sphi = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
    e1 = [shrink(cphi * x + sphi * y) for x, y in zip(u, w)]
    e2 = cross(n, e1)
    Mt = [[e1[i], e2[i], n[i]] for i in range(3)]  # x = M^T x_c + O
    plane_c, cone_c = _canonical(a, c, R, v0)
    return plane_c.transform(Mt, O), cone_c.transform(Mt, O)


def _canonical(a: Any, c: Any, R: Any, v0: Any) -> tuple[Any, Any]:
    """The canonical plane z = -R and the cone of parameter v0 of the elliptic family (2.9) (as
    :func:`symgeom.blends.plane_cone.family_cone` builds it) with b^2 = a^2 - c^2 given as a rational: the cone is
    rational although b is not."""
    from symgeom.laguerre.surfaces import Cone, OrientedPlane

    b2 = shrink(a * a - c * c)
    if b2 <= 0:
        raise DegenerateConfigurationError("the snapped spine is not an ellipse")
    k = shrink(b2 / v0)
    return OrientedPlane([0, 0, 1], -R), Cone([c, 0, v0, R - v0], [-c, 0, -k, R - k])


def coaxial_local(plane: Any, cone: Any, R: Any, tolerance: float) -> tuple[Any, Any, list, list]:
    """A plane and a cone (or cylinder) whose axis is the plane's normal up to ``tolerance`` (the torus case read
    from doubles), placed in a local frame where the data are small rationals: (local plane z = 0, local cone with
    its axis the z axis, rotation Mt, translation T) with x = Mt x_local + T an exact rigid motion (Mt rational,
    Mt e3 = n; T the axis point on the plane, exactly on it). The local cone's inscribed sphere at the origin has
    the simplest rational radius within ``tolerance`` of the one read, and the radius change per unit length is
    kept exactly as read, and the cone's inscribed sphere at the spine's height R is chosen so that the spine
    circle has the simplest rational radius within ``tolerance`` of the true one (rational when cos a is): then no
    large square root is needed. The blend is built there and moved back exactly."""
    from symgeom.laguerre.minkowski import OrientedSphere
    from symgeom.laguerre.surfaces import Cone, OrientedPlane

    n = list(plane.normal)
    p0, p1 = cone.p0, cone.p1
    d = sub(p1.center, p0.center)
    L2 = dot3(d, d)
    L = math.sqrt(_f(L2))
    e = [_f(x) / L for x in d]
    dot = sum(x * _f(y) for x, y in zip(e, n))
    if abs(abs(dot) - 1) > 1e-9:
        raise DegenerateConfigurationError("the cone's axis is not the plane's normal: not the coaxial case")
    sg = 1 if dot > 0 else -1
    dr = shrink(p1.radius - p0.radius)
    k = dr if L2 == 1 else simplest_rational(_f(dr) / L, tolerance)  # the radius change along e
    c0 = [_f(x) for x in p0.center]
    s_ = (_f(plane.h) - sum(a * _f(b) for a, b in zip(c0, n))) / dot  # the axis meets the plane at c0 + s_ e
    T = [simplest_rational(a + s_ * b, tolerance) for a, b in zip(c0, e)]
    off = shrink(plane.h - dot3(n, T))
    T = [shrink(x + off * y) for x, y in zip(T, n)]
    # the cone's oriented radius at the spine's height R above the plane (the axial point T + R n)
    Rf = _f(R)
    r_spine = _f(p0.radius) + _f(dr) * (s_ + Rf * dot) / L
    cos = rational_sqrt(shrink(1 - k * k))
    if cos is None:
        raise DegenerateConfigurationError("the cone's half-angle has no rational cosine")
    # a ball (rho, 0, R; R) touches the cone iff rho cos = |R - r_spine| (Laguerre contact, Dahl 2014, Lemma 2.4)
    D = Rf - r_spine
    rho = simplest_rational(abs(D) / _f(cos), tolerance)
    rs = shrink(exact(R) - (1 if D > 0 else -1) * rho * cos)
    local_cone = Cone(OrientedSphere([0, 0, R], rs), OrientedSphere([0, 0, shrink(exact(R) + sg)], shrink(rs + k)))
    return OrientedPlane([0, 0, 1], 0), local_cone, _householder(n), T


__all__ = ["coaxial_local", "snap_plane_cone"]
