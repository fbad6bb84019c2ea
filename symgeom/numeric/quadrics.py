"""Natural quadrics as faces: closed-form foot points of oriented planes, spheres, cones and cylinders.

The data are exact Laguerre objects; only the feet are numeric. On a cone through p0 = (c0; r0), p1 (direction
d = (dc; dr)) the signed distance delta of p is the radius for which (p; delta) touches the cone (Cor. 2.5), computed
without the cancellation of Lemma 2.4 near the axis: every oriented normal has n . dc = dr, so in the plane of p
and the axis n = alpha e +- sqrt(1 - alpha^2) u (alpha = dr/|dc|), each constant along its generator
(c0 - r0 n) + t (dc - dr n); the foot is the projection of p on it, delta = (p - f) . n, and the smaller |delta|
wins (on the nappe of the previous foot if given). A point on the axis has a circle of feet (``FootError``).
"""

from __future__ import annotations

from typing import Any

from symgeom.laguerre.surfaces import Cone, NaturalQuadric, OrientedPlane, SphereSurface
from symgeom.numeric.context import add, cross, dot, norm, scale, sub, unit, vec
from symgeom.numeric.faces import Face, Foot, FootError, box_excess


def _frame(ctx: Any, n: tuple) -> tuple[tuple, tuple]:
    """Two unit vectors e1, e2 with (e1, e2, n) a right-handed orthonormal frame."""
    a = (1, 0, 0) if abs(float(n[0])) < 0.9 else (0, 1, 0)
    a = tuple(ctx.num(x) for x in a)
    e1 = unit(ctx, cross(a, n))
    e2 = cross(n, e1)
    return e1, e2


class _QuadricFace(Face):
    """Shared parts: exact Laguerre data, optional bounding box (the domain), cached numeric data per context."""

    def __init__(self, surface: NaturalQuadric, bounds: tuple | None = None, label: str | None = None):
        self.surface = surface
        self.bounds = bounds
        self.label = label or surface.kind
        self._cache: dict = {}

    def _data(self, ctx: Any) -> dict:
        key = (ctx.name, ctx.dps)
        d = self._cache.get(key)
        if d is None:
            d = self._cache[key] = self._make_data(ctx)
        return d

    def _make_data(self, ctx: Any) -> dict:
        raise NotImplementedError

    def excess_at(self, point: tuple, params: tuple) -> float:
        return box_excess(point, self.bounds)

    def bounded(self) -> bool:
        return self.bounds is not None

    def describe(self) -> dict:
        d = self.surface.to_json()
        if self.bounds is not None:
            d["bounds"] = [list(self.bounds[0]), list(self.bounds[1])]
        return d

    def _foot(self, p, point, normal, distance, params) -> Foot:
        return Foot(p, point, normal, distance, params, box_excess(point, self.bounds))


class PlaneFace(_QuadricFace):
    """The oriented plane n . x = h (normal n); parameters are coordinates in an orthonormal frame of the plane."""

    kind = "plane"

    def _make_data(self, ctx):
        n = vec(ctx, self.surface.normal)
        h = ctx.num(self.surface.h)
        e1, e2 = _frame(ctx, n)
        return {"n": n, "h": h, "o": scale(h, n), "e1": e1, "e2": e2}

    def foot(self, p, ctx, hint=None) -> Foot:
        D = self._data(ctx)
        n = D["n"]
        d = dot(n, p) - D["h"]
        f = sub(p, scale(d, n))
        q = sub(f, D["o"])
        return self._foot(p, f, n, d, (dot(q, D["e1"]), dot(q, D["e2"])))

    def curvatures(self, foot, ctx):
        z = ctx.num(0)
        return (z, z)

    def evaluate(self, params, ctx):
        D = self._data(ctx)
        pt = add(D["o"], add(scale(params[0], D["e1"]), scale(params[1], D["e2"])))
        return pt, D["n"]

    def samples(self, n, ctx):
        if self.bounds is None:
            raise FootError("a plane without bounds has no finite grid of samples")
        D = self._data(ctx)
        lo, hi = self.bounds
        centre = tuple(ctx.num((a + b) / 2) for a, b in zip(lo, hi))
        half = ctx.num(sum((b - a) ** 2 for a, b in zip(lo, hi)) ** 0.5 / 2)
        c = sub(centre, scale(dot(D["n"], centre) - D["h"], D["n"]))
        cq = sub(c, D["o"])
        s0, t0 = dot(cq, D["e1"]), dot(cq, D["e2"])
        ss = [s0 - half + 2 * half * i / (n - 1) for i in range(n)]
        return self.grid(ss, [t0 - half + 2 * half * j / (n - 1) for j in range(n)], ctx)

    def scale(self) -> float:
        return max(1.0, abs(float(self.surface.h)))


class SphereFace(_QuadricFace):
    """An oriented sphere (c; rho): positive rho means normals pointing to the centre. Parameters are
    (polar angle, azimuth) of the direction from the centre."""

    kind = "sphere"

    def _make_data(self, ctx):
        s = self.surface.sphere
        return {"c": vec(ctx, s.center), "rho": ctx.num(s.radius)}

    def foot(self, p, ctx, hint=None) -> Foot:
        D = self._data(ctx)
        c, rho = D["c"], D["rho"]
        v = sub(p, c)
        nv = norm(ctx, v)
        if nv <= 64 * ctx.eps * abs(rho):
            raise FootError("the point is the centre of the sphere: every point of the sphere is a foot point")
        u = scale(1 / nv, v)
        f = add(c, scale(abs(rho), u))
        n = scale(-1 if rho > 0 else 1, u)
        d = dot(sub(p, f), n)
        return self._foot(p, f, n, d, (ctx.atan2(ctx.sqrt(u[0] ** 2 + u[1] ** 2), u[2]), ctx.atan2(u[1], u[0])))

    def curvatures(self, foot, ctx):
        k = 1 / self._data(ctx)["rho"]
        return (k, k)

    def evaluate(self, params, ctx):
        D = self._data(ctx)
        th, ph = params
        u = (ctx.sin(th) * ctx.cos(ph), ctx.sin(th) * ctx.sin(ph), ctx.cos(th))
        rho = D["rho"]
        return add(D["c"], scale(abs(rho), u)), scale(-1 if rho > 0 else 1, u)

    def samples(self, n, ctx):
        ths = [ctx.pi * (i + ctx.const("1/2")) / n for i in range(n)]
        return self.grid(ths, [2 * ctx.pi * j / n for j in range(n)], ctx)

    def bounded(self) -> bool:
        return True

    def scale(self) -> float:
        return abs(float(self.surface.sphere.radius))


class ConeFace(_QuadricFace):
    """A cone or cylinder through two inscribed oriented spheres (Dahl 2014, eq. (2.3)). Parameters are
    (axial coordinate of the foot, angle around the axis)."""

    kind = "cone"

    def __init__(self, surface: Cone, bounds: tuple | None = None, label: str | None = None):
        super().__init__(surface, bounds, label or surface.kind_name)

    def _make_data(self, ctx):
        c0 = vec(ctx, self.surface.p0.center)
        r0 = ctx.num(self.surface.p0.radius)
        dc = vec(ctx, self.surface.direction[:3])
        dr = ctx.num(self.surface.direction[3])
        dc2 = dot(dc, dc)
        e = scale(1 / ctx.sqrt(dc2), dc)
        e1, e2 = _frame(ctx, e)
        return {
            "c0": c0,
            "r0": r0,
            "dc": dc,
            "dr": dr,
            "dc2": dc2,
            "e": e,
            "e1": e1,
            "e2": e2,
        }

    def foot(self, p, ctx, hint=None) -> Foot:
        D = self._data(ctx)
        e, dc, dr = D["e"], D["dc"], D["dr"]
        q = sub(p, D["c0"])
        qperp = sub(q, scale(dot(q, e), e))
        w = norm(ctx, qperp)
        if w <= ctx.const("1e-10") * (ctx.sqrt(dot(q, q)) + abs(D["r0"])):
            raise FootError(
                "the point lies on the axis of the cone/cylinder: a whole circle of points is (almost) equally close"
            )
        u = scale(1 / w, qperp)
        u = sub(u, scale(dot(u, e), e))  # re-orthogonalize: near the axis q - (q.e)e keeps a component along e
        u = scale(1 / norm(ctx, u), u)
        want = None
        if hint is not None and "sphere_radius" in hint.extra:
            want = 1 if hint.extra["sphere_radius"] > 0 else -1  # stay on the nappe of the previous foot
        alpha = dr / ctx.sqrt(D["dc2"])  # n . e for every oriented normal (n . c' = r')
        k = ctx.sqrt(1 - alpha * alpha)
        best = None
        for sgn in (1, -1):
            # the two generators in the plane of p and the axis: normal n, points (c0 - r0 n) + t (dc - dr n)
            n = add(scale(alpha, e), scale(sgn * k, u))
            base = sub(D["c0"], scale(D["r0"], n))
            g = sub(dc, scale(dr, n))
            t = dot(sub(p, base), g) / dot(g, g)
            f = add(base, scale(t, g))
            rp = D["r0"] + t * dr  # radius of the inscribed sphere touching along the circle through f
            delta = dot(sub(p, f), n)
            same = want is None or (rp > 0) == (want > 0)
            key = (0 if same else 1, abs(delta))
            if best is None or key < best[0]:
                best = (key, f, n, delta, rp)
        key, f, n, delta, rp = best
        if key[0] == 1:
            raise FootError(
                "the foot point would pass through the apex of the cone onto its other nappe "
                "(the ball reaches the apex)"
            )
        if abs(rp) <= 256 * ctx.eps * (ctx.sqrt(dot(q, q)) + abs(D["r0"]) + 1):
            raise FootError("the foot point is the apex of the cone, where the normal is undefined")
        fr = sub(f, D["c0"])
        params = (dot(fr, e), ctx.atan2(dot(fr, D["e2"]), dot(fr, D["e1"])))
        out = self._foot(p, f, n, delta, params)
        out.extra["sphere_radius"] = rp
        return out

    def curvatures(self, foot, ctx):
        rp = foot.extra.get("sphere_radius")
        if rp is None:
            rp = self.foot(foot.point, ctx).extra["sphere_radius"]
        return (ctx.num(0), 1 / rp)

    def _circle_point(self, u, phi, ctx):
        """The point of angle phi on the characteristic circle of the sphere p(u) (n . c' = r')."""
        D = self._data(ctx)
        c = add(D["c0"], scale(u, D["dc"]))
        r = D["r0"] + u * D["dr"]
        a = D["dr"] / D["dc2"]
        b = ctx.sqrt(1 - D["dr"] ** 2 / D["dc2"])
        n = add(scale(a, D["dc"]), scale(b, add(scale(ctx.cos(phi), D["e1"]), scale(ctx.sin(phi), D["e2"]))))
        return sub(c, scale(r, n)), n

    def evaluate(self, params, ctx):
        """(axial coordinate s of the point, angle phi) -> point, normal."""
        D = self._data(ctx)
        s, phi = params
        # the axial coordinate of the circle point of p(u) is affine in u: solve for u
        p0, _ = self._circle_point(ctx.num(0), phi, ctx)
        p1, _ = self._circle_point(ctx.num(1), phi, ctx)
        s0, s1 = dot(sub(p0, D["c0"]), D["e"]), dot(sub(p1, D["c0"]), D["e"])
        u = (s - s0) / (s1 - s0)
        return self._circle_point(u, phi, ctx)

    def samples(self, n, ctx):
        if self.bounds is None:
            raise FootError("a cone without bounds has no finite grid of samples")
        D = self._data(ctx)
        lo, hi = self.bounds
        corners = [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
        ss = [dot(sub(tuple(ctx.num(c) for c in k), D["c0"]), D["e"]) for k in corners]
        smin, smax = min(ss), max(ss)
        us = [smin + (smax - smin) * i / (n - 1) for i in range(n)]
        return self.grid(us, [2 * ctx.pi * j / n for j in range(n)], ctx)

    def scale(self) -> float:
        return max(abs(float(self.surface.p0.radius)), abs(float(self.surface.p1.radius)), 1e-3)


def quadric_face(surface: NaturalQuadric, bounds: tuple | None = None, label: str | None = None) -> Face:
    """The face of a Laguerre natural quadric (plane, sphere, cone or cylinder).

    >>> from symgeom.numeric.context import FLOAT
    >>> ft = quadric_face(SphereSurface((0, 0, 0, -1))).foot((0.0, 0.0, 3.0), FLOAT)   # normals point outwards
    >>> ft.point, ft.normal, ft.distance
    ((0.0, 0.0, 1.0), (0.0, 0.0, 1.0), 2.0)
    """
    if isinstance(surface, OrientedPlane):
        return PlaneFace(surface, bounds, label)
    if isinstance(surface, SphereSurface):
        return SphereFace(surface, bounds, label)
    if isinstance(surface, Cone):
        return ConeFace(surface, bounds, label)
    raise TypeError(f"not a natural quadric: {surface!r}")


__all__ = ["ConeFace", "PlaneFace", "SphereFace", "quadric_face"]
