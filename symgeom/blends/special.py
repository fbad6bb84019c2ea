"""Special positions with an exact blend of a simpler kind: surfaces of revolution about one axis (a torus blend
around a circle spine) and translation-invariant pairs (a cylinder blend along a line spine).

Dahl 2014, Rem. 2.1: the spine of a fixed-radius blend is the intersection of the R-offsets of the two surfaces,
the points s with the ball (s; R) in oriented contact with both, i.e. the zeros of the isotropic functions of Cor.
2.5 (:meth:`~symgeom.laguerre.surfaces.NaturalQuadric.isotropic_value` at (s; R)). In two special positions the
canonical construction of Thms 2.6-2.9 has no frame (the foci of the conic coincide: c = 0 in (2.8)-(2.9)), but the
problem reduces to the plane:

* **coaxial** (plane and cone or cylinder whose axis is the plane's normal, plane and sphere, two spheres, a cone
  or cylinder and a sphere centred on its axis, two cones on one axis): in the meridian coordinates
  X = O + rho e1 + z e3 each isotropic function is a rho^2 + b z^2 + c z + d; eliminating rho^2 leaves a quadratic
  in z, and each real root with rho^2 > 0 is a circle about the axis, the spine (2t/(1+t^2), (1-t^2)/(1+t^2)).
  The blend is a patch of the torus swept by the ball (a pipe around a circle, Sec. 3.2);
* **parallel** (a plane and a cylinder parallel to it, two cylinders with parallel axes): in the cross-section
  X = O + x e1 + y e2 the isotropic functions are circles or lines of one pencil; their radical line meets them in
  the points of the line spines X + t d. The blend is a patch of a circular cylinder.

The spine goes through Alg. 2.13 (:func:`~symgeom.canal.algorithm.blend_from_curve`) like every other one, and the
patch is verified exactly by :func:`~symgeom.canal.verify.verify_blend_patch` on its way out.

>>> from symgeom.laguerre.surfaces import Cone, OrientedPlane
>>> plane, cone = OrientedPlane([0, 0, 1], 0), Cone([0, 0, 3, 1], [0, 0, 5, 2])
>>> patch = special_blend(plane, cone, "1/10")
>>> patch.configuration, patch.bidegree, patch.verify().passed
('plane/cone, coaxial: torus', (2, 2), True)
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from symgeom.bezier.convert import curve_from_functions
from symgeom.blends.classify import classify_cones
from symgeom.blends.spine import square_root
from symgeom.canal.algorithm import ball_curve, blend_from_curve
from symgeom.canal.patch import BlendPatch, check_spine_poles, parameter_interval
from symgeom.errors import DegenerateConfigurationError, FieldError, InputError, NotRationalError, SymgeomError
from symgeom.exact.field import exact, shrink
from symgeom.exact.vectors import cross, dot3, sign, sub
from symgeom.laguerre.surfaces import Cone, NaturalQuadric, OrientedPlane, SphereSurface


@dataclass
class SpecialPosition:
    """A special position of two surfaces: ``kind`` "coaxial" (circle spines) or "parallel" (line spines), the
    ``name`` of the blend surface ("torus", "cylinder"), the spine components as exact rational functions of t,
    whether the spine is closed, and a sentence saying what the special case is."""

    kind: str
    name: str
    spines: list
    closed: bool
    description: str
    data: dict = field(default_factory=dict)


def _zero(v) -> bool:
    return all(shrink(x) == 0 for x in v)


def _axis_data(s: NaturalQuadric) -> tuple:
    """("line", point, direction) for a cone or cylinder (its axis), ("point", centre) for a sphere, ("dir",
    normal) for a plane."""
    if isinstance(s, Cone):
        return ("line", list(s.p0.center), list(s.direction[:3]))
    if isinstance(s, SphereSurface):
        return ("point", list(s.sphere.center))
    if isinstance(s, OrientedPlane):
        return ("dir", list(s.normal))
    raise InputError(f"unknown surface type {type(s).__name__}")  # pragma: no cover


def common_axis(s0: NaturalQuadric, s1: NaturalQuadric) -> tuple | None:
    """(O, e3): a point and a direction of a line about which both surfaces are surfaces of revolution, or None."""
    a, b = _axis_data(s0), _axis_data(s1)
    if a[0] > b[0]:  # order: dir < line < point
        a, b = b, a
    kinds = (a[0], b[0])
    if kinds == ("dir", "dir"):
        return None
    if kinds == ("dir", "line"):
        return (b[1], b[2]) if _zero(cross(a[1], b[2])) else None
    if kinds == ("dir", "point"):
        return (b[1], a[1])
    if kinds == ("line", "line"):
        if _zero(cross(a[2], b[2])) and _zero(cross(sub(b[1], a[1]), a[2])):
            return (a[1], a[2])
        return None
    if kinds == ("line", "point"):
        return (a[1], a[2]) if _zero(cross(sub(b[1], a[1]), a[2])) else None
    if _zero(sub(a[1], b[1])):
        return None  # concentric spheres: refused by the generic path with its own message
    return (a[1], sub(b[1], a[1]))


def common_direction(s0: NaturalQuadric, s1: NaturalQuadric) -> list | None:
    """The direction d along which both surfaces are translation invariant (a cylinder parallel to a plane, two
    cylinders with parallel axes), or None."""
    cyl = [s for s in (s0, s1) if isinstance(s, Cone) and s.is_cylinder]
    if len(cyl) == 2:
        d0, d1 = list(cyl[0].direction[:3]), list(cyl[1].direction[:3])
        return d0 if _zero(cross(d0, d1)) else None
    if len(cyl) == 1:
        other = s1 if cyl[0] is s0 else s0
        d = list(cyl[0].direction[:3])
        if isinstance(other, OrientedPlane) and shrink(dot3(d, other.normal)) == 0:
            return d
    return None


def _perpendicular(d: list) -> list:
    """A rational vector perpendicular to d (cross product with the coordinate axis least parallel to d)."""
    k = min(range(3), key=lambda i: (abs(float(d[i])), i))
    e = [0, 0, 0]
    e[k] = 1
    return [shrink(x) for x in cross(d, e)]


def _quadratic(f) -> dict:
    """The coefficients of the polynomial f(x, y) of total degree <= 2, from six exact values."""
    c00 = f(0, 0)
    p10, m10, p01, m01, p11 = f(1, 0), f(-1, 0), f(0, 1), f(0, -1), f(1, 1)
    cx, cy = shrink((p10 - m10) / 2), shrink((p01 - m01) / 2)
    cxx, cyy = shrink((p10 + m10) / 2 - c00), shrink((p01 + m01) / 2 - c00)
    return {"1": c00, "x": cx, "y": cy, "xx": cxx, "yy": cyy, "xy": shrink(p11 - c00 - cx - cy - cxx - cyy)}


def _isotropic(s: NaturalQuadric, R: Any, O: list, e1: list, e2: list) -> dict:
    """The isotropic function of s (Cor. 2.5) at the balls (O + x e1 + y e2; R), as a quadratic in (x, y)."""

    def f(x, y):
        X = [shrink(o + x * a + y * b) for o, a, b in zip(O, e1, e2)]
        return shrink(s.isotropic_value((*X, R)))

    return _quadratic(f)


def _roots(a, b, c) -> list:
    """The real roots of a z^2 + b z + c (not all zero), exactly (in Q or a quadratic extension)."""
    if shrink(a) == 0:
        return [] if shrink(b) == 0 else [shrink(-c / b)]
    disc = shrink(b * b - 4 * a * c)
    s = sign(disc)
    if s < 0:
        return []
    if s == 0:
        return [shrink(-b / (2 * a))]
    r = square_root(disc)
    return [shrink((-b + r) / (2 * a)), shrink((-b - r) / (2 * a))]


def _coincide(s0: NaturalQuadric, s1: NaturalQuadric, R: Any) -> DegenerateConfigurationError:
    return DegenerateConfigurationError(
        f"the R-offsets of the {s0.kind} and the {s1.kind} coincide for R = {R}: every ball of the offset touches "
        "both surfaces, so the spine of the rolling ball is not determined"
    )


def _name(s: NaturalQuadric) -> str:
    return s.kind_name if isinstance(s, Cone) else s.kind


def coaxial_spines(s0: NaturalQuadric, s1: NaturalQuadric, R: Any, axis: tuple) -> list:
    """The circles (as exact rational functions of t) where the R-offsets of two coaxial surfaces meet."""
    O, e3 = [shrink(exact(x)) for x in axis[0]], [shrink(exact(x)) for x in axis[1]]
    e1 = _perpendicular(e3)
    e2 = [shrink(x) for x in cross(e3, e1)]  # |e2|^2 = |e3|^2 |e1|^2
    q = [_isotropic(s, R, O, e1, e3) for s in (s0, s1)]  # x = rho along e1, y = z along e3
    for k in q:
        if k["x"] != 0 or k["xy"] != 0:  # pragma: no cover - the functions are even in rho about a common axis
            raise DegenerateConfigurationError("internal: the surfaces are not symmetric about the common axis")
    (a0, b0, c0, d0), (a1, b1, c1, d1) = ((k["xx"], k["yy"], k["y"], k["1"]) for k in q)
    if a0 == 0 and a1 == 0:  # pragma: no cover - two planes have no common axis
        raise DegenerateConfigurationError("internal: two planes are not coaxial")
    A, B, C = (shrink(a1 * x - a0 * y) for x, y in ((b0, b1), (c0, c1), (d0, d1)))
    if A == 0 and B == 0:
        if C == 0:
            raise _coincide(s0, s1, R)
        return []
    a, b, c, d = (a0, b0, c0, d0) if a0 != 0 else (a1, b1, c1, d1)
    e3n = dot3(e3, e3)
    out = []
    for z in _roots(A, B, C):
        P = shrink(-(b * z * z + c * z + d) / a)  # rho^2, in units of |e1|
        s = sign(P)
        if s < 0:
            continue
        if s == 0:
            raise DegenerateConfigurationError(
                f"the R-offsets of the {_name(s0)} and the {_name(s1)} touch on their common axis: the ball of "
                f"radius {R} there touches both along circles and cannot roll (the spine is a single point)"
            )
        centre = [shrink(o + z * x) for o, x in zip(O, e3)]
        try:
            r1, r2 = square_root(P), square_root(shrink(P / e3n))
        except (FieldError, NotRationalError) as err:
            raise NotRationalError(
                f"the circle spine of this coaxial configuration needs nested square roots ({err})"
            ) from None
        t = exact("t")
        cs, sn = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
        out.append([centre[i] + r1 * cs * e1[i] + r2 * sn * e2[i] for i in range(3)])
    return out


def parallel_spines(s0: NaturalQuadric, s1: NaturalQuadric, R: Any, d: list) -> list:
    """The lines (as exact functions of t) where the R-offsets of two translation-invariant surfaces meet."""
    d = [shrink(exact(x)) for x in d]
    e1 = _perpendicular(d)
    e2 = [shrink(x) for x in cross(d, e1)]
    surf = next(s for s in (s0, s1) if isinstance(s, Cone))
    O = [shrink(exact(x)) for x in surf.p0.center]
    q = [_isotropic(s, R, O, e1, e2) for s in (s0, s1)]
    k0, k1 = q
    if k1["xx"] != 0:
        lam, mu = k1["xx"], k0["xx"]
    else:
        lam, mu = exact(1), exact(0)
    lin = {k: shrink(lam * k0[k] - mu * k1[k]) for k in k0}
    if lin["xx"] != 0 or lin["yy"] != 0 or lin["xy"] != 0:  # pragma: no cover - circles of one pencil
        raise DegenerateConfigurationError("internal: the cross-sections are not circles of one pencil")
    A, B, C = lin["x"], lin["y"], lin["1"]
    if A == 0 and B == 0:
        if C == 0:
            raise _coincide(s0, s1, R)
        return []
    k = k1 if k1["xx"] != 0 else k0

    def on(x, y):
        return shrink(k["1"] + k["x"] * x + k["y"] * y + k["xx"] * x * x + k["xy"] * x * y + k["yy"] * y * y)

    if B != 0:
        pts = [(x, shrink(-(A * x + C) / B)) for x in _line_roots(lambda x: on(x, -(A * x + C) / B))]
    else:
        pts = [(shrink(-C / A), y) for y in _line_roots(lambda y: on(-C / A, y))]
    t = exact("t")
    return [[O[i] + x * e1[i] + y * e2[i] + t * d[i] for i in range(3)] for x, y in pts]


def _line_roots(g) -> list:
    """The real roots of the quadratic g (given as a function), from three exact values."""
    g0, gp, gm = g(0), g(1), g(-1)
    a, b = shrink((gp + gm) / 2 - g0), shrink((gp - gm) / 2)
    return _roots(a, b, g0)


def special_position(s0: NaturalQuadric, s1: NaturalQuadric, R: Any) -> SpecialPosition | None:
    """The special position of the pair at radius R (its spine components), or None for general position."""
    R = exact(R)
    if isinstance(s0, OrientedPlane) and isinstance(s1, OrientedPlane):
        return None
    n0, n1 = _name(s0), _name(s1)
    if isinstance(s0, Cone) and isinstance(s1, Cone):
        cl = classify_cones(s0, s1)
        if cl.degenerate and not cl.stable:
            return None  # one cone with opposite orientations, ...: the classification's own refusal
    axis = common_axis(s0, s1)
    if axis is not None:
        spines = coaxial_spines(s0, s1, R, axis)
        if not spines:
            raise NotRationalError(
                f"the {n0} and the {n1} are coaxial, but their R-offsets do not meet for R = {R}: no ball of this "
                "radius touches both, so there is no rolling-ball blend"
            )
        what = {
            frozenset(["plane", "sphere"]): "the sphere's centre and the plane's normal span the axis",
            frozenset(["sphere"]): "the line of the two centres is the axis",
        }.get(frozenset([n0, n1]), "the axes coincide (or the plane's normal is the axis, or the centre is on it)")
        desc = (
            f"{n0}/{n1}, coaxial: both are surfaces of revolution about one axis ({what}); the spine is a circle about "
            "it and the blend is a patch of the torus swept by the ball"
        )
        return SpecialPosition("coaxial", "torus", spines, True, desc, {"axis_point": axis[0], "axis": axis[1]})
    d = common_direction(s0, s1)
    if d is not None:
        spines = parallel_spines(s0, s1, R, d)
        if not spines:
            raise NotRationalError(
                f"the {n0} and the {n1} are parallel, but their R-offsets do not meet for R = {R}: no ball of this "
                "radius touches both, so there is no rolling-ball blend"
            )
        how = "the cylinder's axis is parallel to the plane" if "plane" in (n0, n1) else "the axes are parallel"
        desc = (
            f"{n0}/{n1}, parallel: {how}; both are invariant under translation along it, the spine is a line and "
            "the blend is a patch of a circular cylinder"
        )
        return SpecialPosition("parallel", "cylinder", spines, False, desc, {"direction": d})
    return None


def configuration_name(s0: NaturalQuadric, s1: NaturalQuadric, sp: SpecialPosition) -> str:
    """E.g. 'plane/cone, coaxial: torus' or 'plane/cylinder, parallel: cylinder'."""
    return f"{_name(s0)}/{_name(s1)}, {sp.kind}: {sp.name}"


def special_blend(
    s0: NaturalQuadric,
    s1: NaturalQuadric,
    R: Any,
    t0: Any = None,
    t1: Any = None,
    component: int | None = None,
    position: SpecialPosition | None = None,
) -> BlendPatch:
    """The rolling-ball blend of radius R of a pair in special position, over t in [t0, t1] (default [-1, 1]: half
    of a circle spine), on the first spine component whose patch verifies exactly (or on ``component``)."""
    R = exact(R)
    if sign(R) <= 0:
        raise InputError(f"the radius must be positive, got {R}")
    sp = position or special_position(s0, s1, R)
    if sp is None:
        raise InputError("the two surfaces are in general position: use blend_from_spec")
    t0, t1 = parameter_interval(t0, t1)
    n = len(sp.spines)
    if component is not None and not 0 <= component < n:
        raise InputError(f"/component: {component} is not in 0..{n - 1} (the spine has {n} real components)")
    order = range(n) if component is None else [component]
    name = configuration_name(s0, s1, sp)
    reasons = []
    for k in order:
        spine = sp.spines[k]
        check_spine_poles(spine, t0, t1)
        try:
            curve = curve_from_functions(spine, "t", rational=True).segment(t0, t1)
            patch = blend_from_curve(ball_curve(curve, R), s0, s1, configuration=name)
            # the constant radius of a rational curve of spheres (R w / w) is not read off by blend_from_curve
            patch = dataclasses.replace(patch, radius=R, radius_curve=None)
        except SymgeomError as err:
            reasons.append(f"component {k}: {err}")
            continue
        cert = patch.verify()
        if not cert.passed:
            reasons.append(f"component {k}: {cert.failures()[0].name}")
            continue
        patch.parameters["special_case"] = sp.description
        patch.parameters["spine_component"] = f"{k} of {n}"
        patch.parameters["t0"], patch.parameters["t1"] = t0, t1
        for key, v in sp.data.items():
            patch.parameters[key] = str([str(x) for x in v])
        return patch
    raise DegenerateConfigurationError(
        f"{name}: no component of the spine gives a verified blend patch ({'; '.join(reasons)})"
    )


__all__ = [
    "SpecialPosition",
    "coaxial_spines",
    "common_axis",
    "common_direction",
    "configuration_name",
    "parallel_spines",
    "special_blend",
    "special_position",
]
