"""The closed-form blends of Dahl 2014, sec. 2.6, in the thesis's canonical placements, with the spines as printed
(2.8), (2.16), (2.19), (2.69), (2.74)-(2.75), (2.80): each function returns a :class:`Configuration` (surfaces,
u = 0 on the first, radius, spine as exact rational functions of t, claimed minimal bidegree); :func:`build` runs
Alg. 2.13 on it, which derives X, Y and lambda independently of the printed closed forms (the derivations compare).

>>> conf = quadratic_cone_cone("parabolic", 1, None, "1/4", 1, 2)
>>> conf.name, conf.spine, conf.bidegree_minimal
('cone/cone, parabolic spine (Thm 2.18)', [t**2, 2*t, 0], (6, 2))
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from symgeom.bezier.convert import curve_from_functions
from symgeom.blends.plane_cone import focal_distance, spine_functions
from symgeom.blends.spine import square_root as _sqrt
from symgeom.canal.algorithm import ball_curve, blend_from_curve
from symgeom.canal.patch import BlendPatch, check_spine_poles, parameter_interval
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import exact, shrink
from symgeom.laguerre.surfaces import Cone, NaturalQuadric, SphereSurface


@dataclass
class Configuration:
    name: str
    surfaces: tuple[NaturalQuadric, NaturalQuadric]
    radius: Any
    spine: list
    """The spine as exact rational functions of t."""
    bidegree_minimal: tuple[int, int]
    constants: dict

    def spine_curve(self, t0: Any = -1, t1: Any = 1):
        return curve_from_functions(self.spine, "t", rational=True).segment(t0, t1)


def _nonzero(*items: tuple[str, Any, str]) -> None:
    """Refuse parameters that are exactly 0 where the closed forms divide by them (or degenerate)."""
    for name, x, why in items:
        if x is not None and shrink(exact(x)) == 0:
            raise DegenerateConfigurationError(f"{name} = 0: {why}; give {name} != 0")


def quadratic_cone_cone(spine: str, a: Any, b: Any, R: Any, v0: Any, v1: Any) -> Configuration:
    """Thms 2.16-2.18: cones of the two families through the spine conic (2.50)-(2.51), (2.61)-(2.62),
    (2.65)-(2.66); u = 0 on the cone P (parameter v0), u = 1 on the cone Q (parameter v1)."""
    a, R, v0, v1 = exact(a), exact(R), exact(v0), exact(v1)
    b = exact(b) if b is not None else None
    _nonzero(
        ("a", a, "the spine conic degenerates (a = 0)"),
        ("b", b if spine != "parabolic" else 1, "the spine conic degenerates (b = 0)"),
        ("v0", v0, "(2.51), (2.62), (2.66) put the cone's second sphere at infinity (they divide by v0)"),
        ("v1", v1, "(2.51), (2.62), (2.66) put the cone's second sphere at infinity (they divide by v1)"),
    )
    if spine == "elliptic":
        c = focal_distance(spine, a, b)
        P = Cone([c, 0, v0, R - v0], [-c, 0, -b * b / v0, R - b * b / v0])
        Q = Cone([c, 0, -v1, R - v1], [-c, 0, b * b / v1, R - b * b / v1])
        consts = {"c": c, "alpha": shrink((c + b * exact("I")) / a)}
    elif spine == "hyperbolic":
        c = focal_distance(spine, a, b)
        P = Cone([c, 0, v0, R - v0], [-c, 0, b * b / v0, R + b * b / v0])
        Q = Cone([c, 0, -v1, R - v1], [-c, 0, -b * b / v1, R + b * b / v1])
        consts = {"c": c, "alpha": shrink((a + b * exact("I")) / c)}
    elif spine == "parabolic":
        P = Cone([a, 0, v0, R - v0], [a - v0 * v0 / a, 0, 2 * v0, R])
        Q = Cone([a, 0, -v1, R - v1], [a - v1 * v1 / a, 0, -2 * v1, R])
        consts = {}
    else:
        raise InputError(f"unknown spine {spine!r}")
    consts.update({"a": a, "b": b, "R": R, "v0": v0, "v1": v1})
    return Configuration(
        f"cone/cone, {spine} spine (Thm 2.1{6 + ('elliptic', 'hyperbolic', 'parabolic').index(spine)})",
        (P, Q),
        R,
        spine_functions(spine, a, b),
        (6, 2),
        consts,
    )


def cylinder_cylinder(a: Any, b: Any, r0: Any, r1: Any, R: Any) -> Configuration:
    """Thm 2.19: offset cylinders p0 = (a, b, -r0; -r0), p1 = (0, 0, -r0; -r0), q0 = (1, 0, -r1; -r1),
    q1 = (0, 0, -r1; -r1) touching at the origin; spine (2.69); a^2 + b^2 = 1, r1 > r0 > 0."""
    a, b, r0, r1, R = (exact(x) for x in (a, b, r0, r1, R))
    if a * a + b * b != 1:
        raise InputError("Thm 2.19 needs a^2 + b^2 = 1")
    _nonzero(
        ("r0", r0, "the first offset cylinder is a line (radius 0)"),
        ("r1", r1, "the second offset cylinder is a line (radius 0)"),
        ("b", b, "the two cylinders' axes are parallel and the spine (2.69) vanishes"),
    )
    P = Cone([a, b, -r0, R - r0], [0, 0, -r0, R - r0])
    Q = Cone([1, 0, -r1, R - r1], [0, 0, -r1, R - r1])
    al0 = _sqrt((r1 - r0) / r0)
    al1 = _sqrt((r1 - r0) / r1)
    t = exact("t")
    w = -b * (r1 * (1 + t**4) + 2 * (r1 - 2 * r0) * t**2)
    x = 2 * r0 * r1 * (a * al0 * (1 + t**2) + 2 * al1 * t) * (1 - t**2)
    y = 2 * r0 * r1 * al0 * b * (1 - t**4)
    z = 2 * r0 * r1 * b * (1 - t**2) ** 2
    alpha = shrink((a + b * exact("I")) * al0 * al1)
    return Configuration(
        "cylinder/cylinder, quartic spine (Thm 2.19)",
        (P, Q),
        R,
        [x / w, y / w, z / w],
        (12, 2),
        {"alpha0": al0, "alpha1": al1, "alpha": alpha, "a": a, "b": b, "r0": r0, "r1": r1, "R": R},
    )


def quartic_cone_cone(a: Any, b: Any, A: Any, r: Any, R: Any) -> Configuration:
    """Thm 2.21: offset cones p0 = (0, 0, -r; -r), p1 = (a, b, 0; 0) and q0 = (0, 0, -1; -1), q1 = (A, 0, 0; 0),
    touching at the origin; spine (2.74)-(2.75); 0 < r < 1, b > 0, A > 0."""
    a, b, A, r, R = (exact(x) for x in (a, b, A, r, R))
    _nonzero(
        ("r", r, "the first offset cone is a line (Thm 2.21 needs 0 < r < 1)"),
        ("b", b, "the cones' touching point degenerates (Thm 2.21 needs b > 0)"),
        ("A", A, "the second offset cone degenerates (Thm 2.21 needs A > 0)"),
    )
    I = exact("I")
    P = Cone([0, 0, -r, R - r], [a, b, 0, R])
    Q = Cone([0, 0, -1, R - 1], [A, 0, 0, R])
    v0 = a + b * I
    v1 = A - a - b * I
    av0 = _sqrt(a * a + b * b)
    av1_2 = shrink((A - a) ** 2 + b * b)
    al1 = shrink(r * av1_2 + A * A * b * b)
    sr = _sqrt(r)
    al0 = shrink(_sqrt(1 - r) * sr * _sqrt(al1))
    al2 = shrink(2 * sr * av0 * al0)
    al3p, al3m = shrink(al0 + r * (A - a)), shrink(al0 - r * (A - a))
    v02 = a * a + b * b
    al4p = shrink(a * al3p + r * r * (v02 - a * A))
    al4m = shrink(a * al3m - r * r * (v02 - a * A))
    half = exact("1/2")
    al5p = shrink(half * ((v02 - A * A) * r * (1 - r) - al1) + al0 * A)
    al5m = shrink(half * ((v02 - A * A) * r * (1 - r) - al1) - al0 * A)
    t = exact("t")
    w = al5p + al2 * (1 - t**2) * t - (al5p + al5m + 2 * (1 - r) * al1) * t**2 + al5m * t**4
    x = A * (al4m + al2 * t + al4p * t**2) * (1 - t**2)
    y = A * b * (al3m + al3p * t**2) * (1 - t**2)
    z = A * A * b * b * r * (1 - t**2) ** 2
    consts = {
        "v0": v0,
        "v1": v1,
        "alpha0": al0,
        "alpha1": al1,
        "alpha2": al2,
        "alpha3+": al3p,
        "alpha3-": al3m,
        "alpha4+": al4p,
        "alpha4-": al4m,
        "alpha5+": al5p,
        "alpha5-": al5m,
        "|v0|": av0,
        "sqrt_r": sr,
        "a": a,
        "b": b,
        "A": A,
        "r": r,
        "R": R,
    }
    return Configuration("cone/cone, quartic spine (Thm 2.21)", (P, Q), R, [x / w, y / w, z / w], (12, 2), consts)


def viviani(r: Any, R: Any) -> Configuration:
    """Thm 2.22: sphere S = (0, 0, -1; R - 1) and cylinder p0 = (0, 0, -r; R - r), p1 = (1, 0, -r; R - r),
    0 < r < 1; spine (2.80). u = 0 on the cylinder, u = 1 on the sphere (X is the cylinder's Gaussian image)."""
    r, R = exact(r), exact(R)
    _nonzero(
        ("r", r, "the cylinder is a line (Thm 2.22 needs 0 < r < 1)"),
        ("1 - r", shrink(1 - r), "the Viviani spine (2.80) degenerates (Thm 2.22 needs 0 < r < 1)"),
    )
    S = SphereSurface([0, 0, -1, R - 1])
    C = Cone([0, 0, -r, R - r], [1, 0, -r, R - r])
    t = exact("t")
    q = _sqrt(r * (1 - r))
    x = -2 * q * (1 - t**2) / (1 + t**2)
    y = -4 * r * t * (1 - t**2) / (1 + t**2) ** 2
    z = -2 * r * (1 - t**2) ** 2 / (1 + t**2) ** 2
    return Configuration(
        "sphere/cylinder, Viviani spine (Thm 2.22)",
        (C, S),
        R,
        [x, y, z],
        (8, 2),
        {"sqrt_r": _sqrt(r), "sqrt_1_r": _sqrt(1 - r), "r": r, "R": R},
    )


def build(conf: Configuration, t0: Any = -1, t1: Any = 1) -> BlendPatch:
    """Alg. 2.13 on the configuration's spine over t in [t0, t1]."""
    t0, t1 = parameter_interval(t0, t1)
    check_spine_poles(conf.spine, t0, t1)
    f = ball_curve(conf.spine_curve(t0, t1), conf.radius)
    hints = None
    al = conf.constants.get("alpha")
    if al is not None and "cone/cone" in conf.name:
        # the roots of lambda0 conj(lambda1) of Thms 2.16-2.17, in the parameter of the interval [t0, t1]
        # (t = t0 + (t1 - t0) s); each hint is checked exactly before use
        ab = al.conjugate() if hasattr(al, "conjugate") else al
        t0e, t1e = exact(t0), exact(t1)
        hints = [shrink((r - t0e) / (t1e - t0e)) for r in (ab, -ab, al, -al)]
    return blend_from_curve(f, *conf.surfaces, configuration=conf.name, root_hints=hints)


__all__ = ["Configuration", "build", "cylinder_cylinder", "quadratic_cone_cone", "quartic_cone_cone", "viviani"]
