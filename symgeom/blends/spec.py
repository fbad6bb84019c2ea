"""The blend spec of ``symgeom blend --spec``: two surfaces as Laguerre data and a radius (or a spine),

    {"surfaces": [{"type": "plane", "normal": [nx, ny, nz], "offset": h},
                  {"type": "cone", "spheres": [[x, y, z, r], [x, y, z, r]]}],
     "radius": "1", "parameter_interval": ["-1", "1"]}                 (the interval is optional)

(optional: ``"bounds": [[xmin, ymin, zmin], [xmax, ymax, zmax]]``, the box that cuts an unbounded whole blend,
:mod:`symgeom.blends.whole`; ``"component"``: which real component of a special position's spine, 0-based)
with the surface types ``plane`` (n . x = h, n a unit vector), ``sphere`` ({"sphere": [x, y, z, r]}), ``cone`` and
``cylinder`` ({"spheres": two inscribed oriented spheres}); u = 0 on the first surface, u = 1 on the second.
Unknown keys are errors naming their JSON Pointer (:data:`SPEC_KEYS`), except inside a free ``"meta"`` object
(``symgeom schema blend-spec`` prints the JSON Schema).

>>> blend_from_spec({"surfaces": [], "raduis": "1"})
Traceback (most recent call last):
...
symgeom.errors.InputError: /raduis: unknown key 'raduis' of a blend spec (did you mean 'radius'? known: surfaces, \
radius, spine, parameter_interval, bounds, component, meta)

>>> plane = {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}
>>> patch = blend_from_spec({"surfaces": [plane, {**plane, "normal": ["0", "1", "0"]}], "radius": "1"})
>>> patch.configuration, patch.bidegree, patch.verify().passed
('plane/plane: plane/plane', (1, 2), True)
"""

from __future__ import annotations

import dataclasses
from math import gcd, lcm
from typing import Any

from flint import fmpq_poly

from symgeom import io
from symgeom.bezier import BezierCurve
from symgeom.bezier.convert import curve_from_functions
from symgeom.bezier.zeros import isolate_roots
from symgeom.blends.catalogue import build, quadratic_cone_cone
from symgeom.blends.classify import classify, classify_at_radius
from symgeom.blends.plane_cone import DEFAULT_T_RANGE, canonical_frame, plane_cone_blend_general
from symgeom.blends.special import special_blend, special_position
from symgeom.blends.spine import (
    NODE_CASES,
    find_spine,
    normalize_parameter,
    spine_components,
    square_root,
)
from symgeom.canal.algorithm import ball_curve, blend_from_curve
from symgeom.canal.patch import BlendPatch, check_spine_poles, parameter_interval
from symgeom.errors import DegenerateConfigurationError, FieldError, InputError, NotRationalError, SymgeomError
from symgeom.exact.field import FieldElement, exact, shrink
from symgeom.exact.guards import check_construction_size
from symgeom.exact.jsondata import check_keys, number_from_json
from symgeom.exact.vectors import cross, dot3, sign, sub
from symgeom.laguerre.curves import value_at
from symgeom.laguerre.regularity import describe_root, pipe_radius_is_regular
from symgeom.laguerre.surfaces import Cone, OrientedPlane, check_quadric_keys, quadric_from_json

SPEC_KEYS = ("surfaces", "radius", "spine", "parameter_interval", "bounds", "component")
"""The keys of a blend spec (besides ``"meta"``, the free object)."""


def _check_curve_poles(f: Any, t0: Any, t1: Any) -> None:
    """Refuse a rational curve of spheres whose weight vanishes in [t0, t1] (a pole: the spheres run off to
    infinity inside the blend), exactly (Bernstein root isolation of the weight)."""
    if not f.rational:
        return
    mono = f.to_monomial()[0]  # the weight, in the curve's own parameter
    if any(isinstance(c, FieldElement) for c in (*mono, t0, t1)):
        return  # irrational or symbolic data: the exact patch verification still applies
    roots = isolate_roots(fmpq_poly(list(mono)), min(t0, t1), max(t0, t1))
    if roots:
        raise DegenerateConfigurationError(
            f"the spine has a pole at {describe_root(roots[0])} in the parameter interval [{t0}, {t1}] (the weight "
            "of the curve of spheres vanishes there): choose an interval where the weight has no zero"
        )


def _parallel_planes(P0: OrientedPlane, P1: OrientedPlane, R: Any) -> Exception:
    """The exact answer for two parallel planes, as the error to raise: the same plane (degenerate), facing
    planes at distance 2R (degenerate: every ball between them touches both, at antipodal points, so neither the
    spine nor the arc is determined), or no ball of radius R touching both (no blend)."""
    same = all(a == b for a, b in zip(P0.normal, P1.normal))
    h1 = P1.h if same else shrink(-P1.h)  # P1 as n0 . x = h1
    gap = shrink(h1 - P0.h)
    if gap == 0:
        how = "the same oriented plane" if same else "one plane with opposite orientations"
        return DegenerateConfigurationError(f"the two surfaces are {how}: there is nothing to blend")
    if same:
        return NotRationalError(
            f"parallel planes with the same orientation ({abs(gap)} apart): no ball touches both with matching "
            "normals, so there is no rolling-ball blend; reverse the orientation of one plane"
        )
    try:
        apart = gap.sign() < 0 if isinstance(gap, FieldElement) else gap < 0
    except FieldError:  # symbolic offsets: no sign to decide
        return NotRationalError("parallel planes: their offsets do not meet in a curve, so no fixed-radius spine")
    if apart:
        return NotRationalError(
            f"parallel planes {-gap} apart whose normals point away from each other: no ball touches both, so there "
            "is no rolling-ball blend; reverse the orientations"
        )
    if shrink(gap - 2 * R) == 0:
        return DegenerateConfigurationError(
            f"the parallel planes face each other at distance 2R = {gap}: every ball of radius {R} centred on the "
            "middle plane touches both, at antipodal points, so neither the spine nor the arc of the blend is "
            "determined"
        )
    return NotRationalError(
        f"parallel planes facing each other at distance {gap}: a ball touches both only for R = {shrink(gap / 2)}, "
        f"not R = {R}, so there is no rolling-ball blend of this radius"
    )


def _swap(patch: BlendPatch) -> BlendPatch:
    """The same blend with u reversed (u = 0 on the other surface)."""
    return dataclasses.replace(patch, surface=patch.surface.segment(1, 1, 0), surfaces=patch.surfaces[::-1])


def parse_bounds(b: Any, where: str = "/bounds") -> tuple:
    """The box [[xmin, ymin, zmin], [xmax, ymax, zmax]] of a spec, exact numbers with min < max and magnitudes at
    most 10^6.

    >>> parse_bounds([["-1", "-2", "-3"], ["1", "2", "3"]])
    ((-1, -2, -3), (1, 2, 3))
    """
    if not (isinstance(b, list) and len(b) == 2 and all(isinstance(x, list) and len(x) == 3 for x in b)):
        raise InputError(f"{where}: a box is [[xmin, ymin, zmin], [xmax, ymax, zmax]] (two lists of three numbers)")
    box = tuple(tuple(number_from_json(x, f"{where}/{i}/{j}") for j, x in enumerate(c)) for i, c in enumerate(b))
    for i in range(2):
        for j in range(3):
            v = box[i][j]
            if isinstance(v, FieldElement) and v.field.params:
                raise InputError(f"{where}/{i}/{j}: a box takes numbers, not the parameters {v.field.params}")
            check_construction_size([v], 0, f"{where}/{i}/{j}")
            if sign(shrink(v * v - 10**12)) > 0:
                raise InputError(f"{where}/{i}/{j}: at most 10^6 in magnitude")
    for j in range(3):
        if sign(shrink(box[1][j] - box[0][j])) <= 0:
            raise InputError(f"{where}/1/{j}: the maximum {box[1][j]} must be larger than the minimum {box[0][j]}")
    return box


def check_spec_size(spec: dict) -> None:
    """Refuse, before any work, a spec too large or too symbolic to blend: symbolic parameters in the surfaces or
    the radius (the classification needs exact signs), and the size checks of
    :func:`~symgeom.exact.guards.check_construction_size` on the curve of spheres and the parameter interval (a
    huge interval makes every patch check expensive)."""

    def numbers(v: Any, where: str):
        if isinstance(v, dict):
            for k, x in v.items():
                if k not in ("type", "meta"):  # "meta" holds free notes, not numbers
                    yield from numbers(x, f"{where}/{k}")
        elif isinstance(v, list):
            for i, x in enumerate(v):
                yield from numbers(x, f"{where}/{i}")
        else:
            yield number_from_json(v, where), where

    for x, where in numbers({k: spec[k] for k in ("surfaces", "radius") if k in spec}, ""):
        if isinstance(x, FieldElement) and x.field.params:
            raise InputError(f"{where}: a blend spec takes numbers, not the parameters {x.field.params}")
    spine = spec.get("spine")
    if isinstance(spine, dict) and isinstance(spine.get("points"), list):
        n = len(spine["points"]) - 1
        check_construction_size([], n, "/spine")
    if "bounds" in spec:
        parse_bounds(spec["bounds"])
    if "component" in spec:
        c = spec["component"]
        if not (isinstance(c, int) and not isinstance(c, bool) and 0 <= c <= 16):
            raise InputError(f"/component: the index of a spine component, a whole number 0..16, got {c!r:.40}")
    iv = spec.get("parameter_interval")
    if isinstance(iv, list):
        for i, x in enumerate(iv):
            v = number_from_json(x, f"/parameter_interval/{i}")
            check_construction_size([v], 0, f"/parameter_interval/{i}")
            if not -(10**6) <= v <= 10**6:
                raise InputError(f"/parameter_interval/{i}: at most 10^6 in magnitude")


def blend_from_spec(spec: Any) -> BlendPatch:
    """Build the blend described by a spec dict (see the module docstring)."""
    if not isinstance(spec, dict):
        raise InputError("a blend spec is a JSON object")
    check_keys(spec, SPEC_KEYS, "", "a blend spec")
    if isinstance(spec.get("surfaces"), list):  # unknown keys first: a typo is named before its value is read
        for k, s in enumerate(spec["surfaces"]):
            check_quadric_keys(s, f"/surfaces/{k}")
    check_spec_size(spec)
    surfs = spec.get("surfaces")
    if not isinstance(surfs, list) or len(surfs) != 2:
        raise InputError("the spec needs 'surfaces': a list of two surfaces")
    s0, s1 = (quadric_from_json(s, f"/surfaces/{k}") for k, s in enumerate(surfs))
    interval = spec.get("parameter_interval")
    t0 = t1 = None
    if interval is not None:
        if not isinstance(interval, list) or len(interval) != 2:
            raise InputError("'parameter_interval' must be [t0, t1]")
        t0, t1 = (number_from_json(x, f"/parameter_interval/{i}") for i, x in enumerate(interval))
        t0, t1 = parameter_interval(t0, t1, what="'parameter_interval'")
    if "radius" in spec and "spine" in spec:
        raise InputError("give either 'radius' (fixed radius) or 'spine' (variable radius), not both")
    if "spine" in spec:
        f = io.from_dict(spec["spine"], "/spine")
        if not isinstance(f, BezierCurve) or f.dimension != 4:
            raise InputError("'spine' must be a bezier-curve of dimension 4: spheres (x, y, z; r) in R^{3,1}")
        _check_curve_poles(f, exact(0) if t0 is None else t0, exact(1) if t1 is None else t1)
        if t0 is not None:
            f = f.segment(t0, t1)
        return blend_from_curve(f, s0, s1, configuration=f"variable-radius {s0.kind}/{s1.kind} blend")
    if "radius" not in spec:
        raise InputError("the spec needs 'radius' (fixed radius) or 'spine' (a curve of spheres, variable radius)")
    R = number_from_json(spec["radius"], "/radius")
    if sign(R) <= 0:
        raise InputError(f"/radius: the radius must be positive, got {R}")
    special = special_position(s0, s1, R)
    if special is not None:
        return special_blend(s0, s1, R, t0, t1, spec.get("component"), special)
    if "component" in spec:
        raise InputError("/component: only for special positions whose spine has several components")
    if isinstance(s0, OrientedPlane) and isinstance(s1, Cone):
        return plane_cone_blend_general(s0, s1, R, t0, t1)
    if isinstance(s0, Cone) and isinstance(s1, OrientedPlane):
        return _swap(plane_cone_blend_general(s1, s0, R, t0, t1))
    return blend_two_surfaces(s0, s1, R, t0, t1)


def blend_two_surfaces(s0, s1, R, t0=None, t1=None) -> BlendPatch:
    """Fixed-radius blend of any rationally stable pair: classification (Thm 2.15; cases 2 and 3 decided on the
    R-offsets, whose isolated point is refused with :func:`~symgeom.blends.classify.isolated_point_error`), the
    spine as a rational curve (:mod:`symgeom.blends.spine`), Alg. 2.13."""
    R = exact(R)
    if sign(R) <= 0:
        raise InputError(f"the radius must be positive, got {R}")
    given = (t0, t1)
    t0, t1 = parameter_interval(t0, t1)
    cl = classify(s0, s1)
    if cl.configuration == "parallel planes":
        raise _parallel_planes(s0, s1, R)
    if not cl.stable:
        if cl.degenerate:
            raise DegenerateConfigurationError(f"no blend for this pair: {cl.configuration} ({cl.reason})")
        raise NotRationalError(f"no rational blend for this pair: {cl.configuration} ({cl.reason})")
    if cl.configuration == "two touching points":
        canon = _two_point_cones_canonical(s0, s1, R, *given)
        if canon is not None:
            return _check_common_apex(canon, cl)
    if cl.configuration in NODE_CASES:  # the touching point's case is the R-offsets' one (it depends on R)
        cl = classify_at_radius(s0, s1, R)
    spine = normalize_parameter(find_spine(s0, s1, R))
    check_spine_poles(spine, t0, t1)
    try:
        regular = pipe_radius_is_regular(spine, R, "t", t0, t1)
    except Exception:
        regular = None  # irrational spine data: not decided here
    curve = curve_from_functions(spine, "t", rational=True).segment(t0, t1)
    patch = blend_from_curve(ball_curve(curve, R), s0, s1, configuration=f"{s0.kind}/{s1.kind}: {cl.configuration}")
    patch.parameters["classification"] = cl.reason
    if regular is False:
        # Thm 3.26 is sufficient, not necessary, for the patch: the thesis's own Thm 2.21 example (R = 1/4,
        # minimal radius of curvature 0.2315 on t in [-1, 1]) is such a case; report it, do not refuse
        patch.parameters["warning"] = (
            f"R = {R} is at or above the minimal radius of curvature of the spine on [{t0}, {t1}]: the full pipe "
            "surface self-intersects locally there (Dahl 2014, Thm 3.26); check that the blend arc avoids it"
        )
    return _check_common_apex(patch, cl)


def _check_common_apex(patch: BlendPatch, cl: Any) -> BlendPatch:
    """Cones with a common apex whose lines span a space-like plane of R^{3,1} (A < 0 in (2.48)): two balls of
    the spine touch both cones at the apex, where neither has a normal; refuse the patch if it reaches one inside
    (its exact verification fails there), keep it otherwise."""
    apex = cl.data.get("common_apex")
    if apex is None:
        return patch
    if sign(shrink(cl.data["A"])) >= 0:
        return patch
    cert = patch.verify()
    if not cert.passed:
        raise DegenerateConfigurationError(
            f"the cones share their apex ({', '.join(str(x) for x in apex)}) and the rolling ball reaches it inside "
            "the parameter interval, where neither cone has a normal (Thm 2.15, case 1 with a common sphere of "
            "radius 0); choose a 'parameter_interval' that ends at it or avoids it"
        )
    return patch


def _two_point_cones_canonical(P, Q, R, t0, t1) -> BlendPatch | None:
    """Cones with two touching points (Thm 2.15, case 1) in general position: the conic of the offsets moved to the
    canonical placement of Thms 2.16-2.18, the cones identified in the two families (v0, v1), the closed form built
    there (bidegree (6, 2)) and moved back; None when the data do not fit (the generic path is used)."""
    best = None
    try:
        for sp in spine_components(P, Q, R):
            out = _canonical_from_conic(sp, P, Q, R, t0, t1)
            if out is not None and (
                best is None
                or (out.surface.degree[0], len(out.surface.field.radicals))
                < (best.surface.degree[0], len(best.surface.field.radicals))
            ):
                best = out
    except SymgeomError:
        return best
    return best


def _canonical_from_conic(sp, P, Q, R, t0, t1) -> BlendPatch | None:
    try:
        pts = [[value_at(x, "t", tv) for x in sp] for tv in ("0", "1", "-1")]
        n = cross(sub(pts[1], pts[0]), sub(pts[2], pts[0]))
        if not any(isinstance(x, FieldElement) for x in n):  # a primitive integer normal keeps |n| small
            den = lcm(*[int(x.q) for x in n])
            ints = [int(x * den) for x in n]
            g = gcd(*ints)
            n = [shrink(exact_int // g) for exact_int in ints]
        ln = square_root(dot3(n, n))
        for sg in (1, -1):
            nn = [shrink(sg * x / ln) for x in n]
            try:
                fr = canonical_frame(OrientedPlane(nn, shrink(dot3(nn, pts[0]) - R)), P, R)
            except SymgeomError:
                continue
            if sign(fr["v0"]) <= 0:
                continue
            M, O = fr["rotation"], fr["origin"]
            tr = [-dot3(M[i], O) for i in range(3)]
            Qc = Q.transform(M, tr)
            v1 = _family_minus_parameter(Qc, fr)
            if v1 is None:
                continue
            conf = quadratic_cone_cone(fr["spine"], fr["a"], fr["b"], R, fr["v0"], v1)
            Pc = P.transform(M, tr)
            if not (conf.surfaces[0].same_surface(Pc) and conf.surfaces[1].same_surface(Qc)):
                continue
            d0, d1 = DEFAULT_T_RANGE[fr["spine"]]
            patch = build(conf, d0 if t0 is None else t0, d1 if t1 is None else t1)
            Mt = [[M[j][i] for j in range(3)] for i in range(3)]
            surf = patch.surface.transform(Mt, O)
            spine = patch.spine.transform(Mt, O)
            params = dict(patch.parameters)
            params["canonical"] = f"{fr['spine']} spine, v0 = {fr['v0']}, v1 = {v1} (Thms 2.16-2.18)"
            name = f"cone/cone: two touching points, {fr['spine']} spine"
            return BlendPatch(surf, spine, R, (P, Q), name, (6, 2), params, bidegree_claimed=patch.bidegree_claimed)
    except SymgeomError:
        return None
    return None


def _family_minus_parameter(Qc: Cone, fr: dict):
    """v1 with Qc = the cone of parameter v1 of the '-' family (2.51), (2.62), (2.66), or None."""
    d = Qc.direction
    p0 = Qc.p0.vector
    target_x = fr["c"] if fr["spine"] != "parabolic" else fr["a"]
    if d[0] == 0:
        return None
    uu = shrink((target_x - p0[0]) / d[0])
    sph = Qc.sphere_at(uu)
    if sph.center[1] != 0:
        return None
    v1 = shrink(-sph.center[2])
    return v1 if v1 != 0 else None


__all__ = ["SPEC_KEYS", "blend_from_spec", "blend_two_surfaces", "check_spec_size", "parse_bounds"]
