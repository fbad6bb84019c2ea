"""Tracing of the spine (Jaiswal et al. 2001, "Tracing of the spine curve", eqs. (6)-(7), "Variable radius
blending", "Point refinement and blend termination").

The next point is predicted along the tangent of the Voronoi surface normal to the plane of reference, eq. (6),
p_{k+1}^0 = p_k + dlambda (n1 x n2) / |n1 x n2|, and corrected onto the spine by
:func:`~symgeom.numeric.spine.correct_law`. A step is accepted when the corrector converged, eq. (7) holds,
|(p - p_k) . t - dlambda| < epsilon, the tangent turned by at most ``max_turn`` and the feet moved continuously;
else it is halved. The next step keeps the cubic fit within the tolerance ((5/384) h^4 kappa^3 <= tol).
Termination: the spine closes, a foot leaves its face's domain (the boundary point found by bisection), or the
length / point limits. Through a *singular point* (the faces touch, n1 = n2, n1 x n2 changes sign) the march
steps across and records it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from symgeom.errors import MarchingError
from symgeom.numeric.context import add, angle, cross, dist, dot, norm, scale, sub, to_floats
from symgeom.numeric.faces import Face
from symgeom.numeric.radius import RadiusLaw
from symgeom.numeric.spine import Assignment, Pair, _fmt, check_concave_radius, correct_law


@dataclass
class MarchOptions:
    """Controls of the march. Lengths are absolute; ``None`` means derived from the faces' scale."""

    tolerance: float = 1e-8
    """Target accuracy of the fitted spine and trimlines (distance)."""
    angle_tolerance: float | None = None
    """Target angle (radians) between the fitted blend's normals and the base normals (default 100 x tolerance)."""
    point_tolerance: float | None = None
    """Accuracy of each spine point in radius (default: 64 eps x scale, i.e. to rounding)."""
    step: float | None = None
    max_step: float | None = None
    min_step: float | None = None
    max_turn: float = 0.15
    chord_tolerance: float | None = None
    """epsilon of eq. (7) (default: a quarter of the step)."""
    max_points: int = 20000
    max_length: float | None = None
    global_check_every: int = 8
    node_angle: float = 0.05
    radius_method: str = "secant"
    edge_grid: int = 24


def point_tolerance(opts: MarchOptions, ctx: Any, f1: Face, f2: Face):
    """The corrector's target |r_i - R| for every spine point: 4 eps x scale (Newton runs to rounding)."""
    L = max(f1.scale(), f2.scale())
    if opts.point_tolerance is not None:
        return ctx.num(opts.point_tolerance)
    return 4 * ctx.eps * ctx.num(L)


@dataclass
class Sample:
    """One point of the spine: arc length ``lam``, points in assignment ``a``, radius and oriented tangent."""

    lam: float
    a: Assignment
    radius: Any
    tangent: tuple


@dataclass
class Termination:
    reason: str
    """'closed', 'boundary', 'max-length', 'max-points'."""
    detail: str
    surface: int | None = None
    point: list | None = None

    def to_json(self) -> dict:
        return {"reason": self.reason, "detail": self.detail, "surface": self.surface, "point": self.point}


@dataclass
class Branch:
    """A traced spine: the samples in order, whether it closed, the terminations at both ends and the singular
    points crossed; ``spine_path`` is the path of Algorithm Spine from the edge point (r, point)."""

    samples: list[Sample]
    closed: bool
    ends: tuple[Termination | None, Termination]
    nodes: list[dict] = field(default_factory=list)
    edge_point: list | None = None
    spine_path: list = field(default_factory=list)
    evaluations: int = 0


def _raw_tangent(a: Assignment) -> tuple:
    return cross(a.n1, a.n2)


class Tracer:
    def __init__(self, pair: Pair, law: RadiusLaw, opts: MarchOptions, progress=None):
        self.pair = pair
        self.law = law
        self.opts = opts
        self.progress = progress
        ctx = pair.ctx
        self.ctx = ctx
        L = min(f.scale() for f in pair.faces)
        self.L = L
        self.h0 = opts.step if opts.step is not None else 0.02 * L
        self.hmax = opts.max_step if opts.max_step is not None else 0.1 * max(L, 1e-9)
        self.hmin = opts.min_step if opts.min_step is not None else 1e-9 * L
        self.max_length = opts.max_length if opts.max_length is not None else 200 * max(f.scale() for f in pair.faces)
        self.ptol = point_tolerance(opts, ctx, *pair.faces)

    # -- one corrected step ----------------------------------------------------------------------------------
    def step(self, cur: Sample, t: tuple, h: Any) -> tuple[Assignment, Any]:
        p0 = add(cur.a.p, scale(h, t))
        a = self.pair.assign(p0, cur.a)
        return correct_law(self.pair, a, self.law, self.ptol, self.opts.radius_method)

    def oriented(self, a: Assignment, ref: tuple) -> tuple | None:
        raw = _raw_tangent(a)
        nr = norm(self.ctx, raw)
        if nr <= 1e4 * self.ctx.eps:
            return None
        t = scale(1 / nr, raw)
        return t if dot(t, ref) >= 0 else scale(-1, t)

    def check_global(self, a: Assignment, R: Any, last_good: Sample) -> None:
        for k, (face, ft) in enumerate(zip(self.pair.faces, (a.f1, a.f2))):
            if face.kind != "parametric":
                continue
            g = face.global_foot(a.p, self.ctx)
            local = ft.gap()
            if g.gap() < local - 1e-9 * self.L - 1e-7 * local:
                raise MarchingError(
                    "foot-jump",
                    f"the foot point on surface {k + 1} ({face.label}) jumps: the ball centre {_fmt(a.p)} is at "
                    f"distance {g.gap():.6g} from {_fmt(g.point)} but the rolling ball touches at {_fmt(ft.point)} "
                    f"(distance {local:.6g}); a ball of radius {float(R):.6g} would cut the surface",
                    where={
                        "point": to_floats(a.p),
                        "surface": k + 1,
                        "foot": to_floats(ft.point),
                        "closer_point": to_floats(g.point),
                    },
                    state=last_good.a.state(),
                )

    # -- one direction -------------------------------------------------------------------------------------------
    def run(self, start: Sample, direction: int) -> tuple[list[Sample], Termination, list[dict]]:
        ctx, opts = self.ctx, self.opts
        samples = [start]
        nodes: list[dict] = []
        h = ctx.num(self.h0)
        hmax, hmin = ctx.num(self.hmax), ctx.num(self.hmin)
        tau = None
        count = 0
        theta_prev = None
        while True:
            cur = samples[-1]
            if len(samples) >= opts.max_points:
                return samples, Termination("max-points", f"{opts.max_points} points reached"), nodes
            if cur.lam >= self.max_length:
                return samples, Termination("max-length", f"arc length {self.max_length:.6g} reached"), nodes
            ref = tau if tau is not None else scale(direction, _raw_tangent(cur.a))
            t = self.oriented(cur.a, ref)
            if t is None:
                if tau is None:
                    raise MarchingError(
                        "singular-start",
                        f"the normals are parallel at the start {_fmt(cur.a.p)}: no tracing direction",
                        where={"point": to_floats(cur.a.p)},
                        state=cur.a.state(),
                    )
                t = tau
            # closure: the start point lies just ahead
            if len(samples) > 3 and cur.lam > 3 * float(h):
                v = sub(samples[0].a.p, cur.a.p)
                dv = norm(ctx, v)
                along = dot(v, t)
                if dv <= 1.5 * h and along > 0 and dv - along <= 0.5 * dv:
                    closing = Sample(cur.lam + float(dv), samples[0].a, samples[0].radius, samples[0].tangent)
                    samples.append(closing)
                    return samples, Termination("closed", "the spine returned to its start point"), nodes
            theta = cur.a.theta(ctx)
            h_try = h
            jump = False
            if theta_prev is not None and theta < opts.node_angle and theta < theta_prev and len(samples) > 1:
                dl = cur.lam - samples[-2].lam
                lam_star = float(theta) * dl / float(theta_prev - theta)
                if lam_star < 2 * float(h):
                    h_try = ctx.num(lam_star) + max(h, ctx.num(lam_star))
                    jump = True
            eps7 = ctx.num(opts.chord_tolerance) if opts.chord_tolerance is not None else None
            last_err = None
            while True:
                reason = None
                try:
                    a, R = self.step(cur, t, h_try)
                    t_new = self.oriented(a, t) or t
                    turn = angle(ctx, t, t_new)
                    adv = dot(sub(a.p, cur.a.p), t)
                    e7 = eps7 if eps7 is not None else h_try / 4
                    if turn > opts.max_turn and not jump:
                        reason = f"the tangent turned by {float(turn):.3g} rad"
                    elif abs(adv - h_try) >= e7:
                        reason = f"eq. (7) fails: advanced {float(adv):.3g} for a step {float(h_try):.3g}"
                    else:
                        for fo, fn in ((cur.a.f1, a.f1), (cur.a.f2, a.f2)):
                            if float(dist(ctx, fo.point, fn.point)) > 20 * float(h_try) + 1e-9 * self.L:
                                reason = "a foot point jumped"
                except MarchingError as err:
                    if err.reason in ("concave-radius", "ball-does-not-fit"):
                        raise
                    reason = str(err)
                    last_err = err
                if reason is None:
                    break
                h_try = h_try / 2
                jump = False
                if h_try < hmin:
                    if last_err is not None and last_err.reason == "foot-undefined":
                        raise MarchingError(
                            last_err.reason,
                            f"marching stopped at arc length {cur.lam:.6g}, {_fmt(cur.a.p)}: "
                            + str(last_err).rsplit(" [", 1)[0],
                            where={"point": to_floats(cur.a.p), "arc_length": cur.lam, **last_err.where},
                            state=cur.a.state(),
                        )
                    raise MarchingError(
                        "step-underflow",
                        f"the step fell below {float(hmin):.3g} at arc length {cur.lam:.6g}, {_fmt(cur.a.p)}: {reason}",
                        where={"point": to_floats(cur.a.p), "arc_length": cur.lam, "radius": float(cur.radius)},
                        state=cur.a.state(),
                    )
            # boundary of a face
            if a.f1.excess > 0 or a.f2.excess > 0:
                b, Rb, which = self._to_boundary(cur, t, h_try)
                tb = self.oriented(b, t) or t
                samples.append(Sample(cur.lam + float(dist(ctx, b.p, cur.a.p)), b, Rb, tb))
                face = self.pair.faces[which]
                return (
                    samples,
                    Termination(
                        "boundary",
                        f"the foot point reached the boundary of surface {which + 1} ({face.label})",
                        which + 1,
                        to_floats(b.f1.point if which == 0 else b.f2.point),
                    ),
                    nodes,
                )
            check_concave_radius(self.pair, a, R)
            count += 1
            if opts.global_check_every and count % opts.global_check_every == 0:
                self.check_global(a, R, cur)
            raw_new = _raw_tangent(a)
            new = Sample(cur.lam + float(dist(ctx, a.p, cur.a.p)), a, R, t_new)
            if dot(raw_new, t) * dot(_raw_tangent(cur.a), t) < 0:
                th0, th1 = float(theta), float(a.theta(ctx))
                lam_node = cur.lam + (new.lam - cur.lam) * th0 / (th0 + th1) if th0 + th1 > 0 else cur.lam
                nodes.append({"arc_length": lam_node, "angle_before": th0, "angle_after": th1})
            samples.append(new)
            tau = t_new
            theta_prev = theta
            if self.progress is not None:
                self.progress(len(samples), new.lam)
            # next step: curvature-based bound for the cubic fit, growth when the step was easy
            if not jump:
                kappa = float(turn) / float(h_try) if float(h_try) > 0 else 0.0
                atol = opts.angle_tolerance if opts.angle_tolerance is not None else 100 * opts.tolerance
                # cubic spline errors: (5/384) h^4 kappa^3 in position, about h^3 kappa^3 / 24 in direction
                h_fit = (
                    min((76.8 * opts.tolerance / kappa**3) ** 0.25, (24 * atol / kappa**3) ** (1 / 3)) * 0.75
                    if kappa > 0
                    else float(hmax)
                )
                h = ctx.num(min(float(h_try) * (1.6 if float(turn) < opts.max_turn / 3 else 1.0), h_fit, float(hmax)))
                h = max(h, 4 * hmin)

    def _to_boundary(self, cur: Sample, t: tuple, h_out: Any):
        """Bisection on the step length for the point whose foot lies on a face's boundary."""
        lo, hi = self.ctx.num(0), h_out
        best = None
        for _ in range(60):
            m = (lo + hi) / 2
            a, R = self.step(cur, t, m)
            ex = max(a.f1.excess, a.f2.excess)
            which = 0 if a.f1.excess >= a.f2.excess else 1
            if ex > 0:
                hi = m
            else:
                lo = m
                best = (a, R, which)
            if abs(ex) < 1e-12 or float(hi - lo) < 1e-15 * self.L:
                best = (a, R, which)
                break
        if best is None:
            a, R = self.step(cur, t, lo)
            best = (a, R, 0 if a.f1.excess >= a.f2.excess else 1)
        return best


def trace_branch(
    pair: Pair,
    law: RadiusLaw,
    first: Assignment,
    R: Any,
    opts: MarchOptions,
    progress=None,
) -> Branch:
    """Trace the spine through ``first`` in both directions (one direction if it closes).

    >>> from symgeom.laguerre import OrientedPlane, SphereSurface
    >>> from symgeom.numeric import FLOAT, as_law, quadric_face
    >>> pair = Pair(quadric_face(OrientedPlane((0, 0, 1), 0)), quadric_face(SphereSurface((0, 0, 0, -1))), FLOAT)
    >>> branch = trace_branch(pair, as_law(0), pair.assign((1.0, 0.0, 0.0)), 0.0, MarchOptions())
    >>> branch.closed, abs(branch.samples[-1].lam - 2 * FLOAT.pi) < 1e-3     # the unit circle
    (True, True)
    """
    tr = Tracer(pair, law, opts, progress)
    check_concave_radius(pair, first, R)
    tr.check_global(first, R, Sample(0.0, first, R, (0, 0, 0)))
    t0 = tr.oriented(first, _raw_tangent(first))
    if t0 is None:
        raise MarchingError(
            "singular-start",
            f"the normals are parallel at the first spine point {_fmt(first.p)}: no tracing direction",
            where={"point": to_floats(first.p)},
            state=first.state(),
        )
    start = Sample(0.0, first, R, t0)
    fwd, end_f, nodes_f = tr.run(start, 1)
    if end_f.reason == "closed":
        return Branch(fwd, True, (None, end_f), nodes_f, evaluations=pair.evaluations)
    bwd, end_b, nodes_b = tr.run(start, -1)
    # reverse the backward part and shift the arc lengths to start at 0
    total_b = bwd[-1].lam
    rev = [Sample(total_b - s.lam, s.a, s.radius, scale(-1, s.tangent)) for s in reversed(bwd[1:])]
    samples = rev + [Sample(total_b + s.lam, s.a, s.radius, s.tangent) for s in fwd]
    nodes = [{**n, "arc_length": total_b - n["arc_length"]} for n in reversed(nodes_b)] + [
        {**n, "arc_length": total_b + n["arc_length"]} for n in nodes_f
    ]
    return Branch(samples, False, (end_b, end_f), nodes, evaluations=pair.evaluations)


__all__ = ["Branch", "MarchOptions", "Sample", "Termination", "Tracer", "trace_branch"]
