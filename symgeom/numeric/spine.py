"""Algorithm *Spine* of Jaiswal, Ghosal and Gurumoorthy 2001: from a point of the edge to a point of the spine.

Points in assignment (:class:`Assignment`): p with its feet on both faces, normals n1, n2 and signed distances r1,
r2 (p = f_i + r_i n_i); on the spine of radius R, r1 = r2 = R.

* eq. (4): dT = (n1 + n2) / (1 + n1 . n2) dr raises both distances by dr (n_i . dT = dr), in the tangent plane
  of the Voronoi surface;
* Algorithm Spine: fourth-order Runge-Kutta on dp/dr = (n1 + n2)/(1 + n1 . n2) from the edge, dr = R/5, rolled
  back and reduced by linear interpolation on overshoot, dr = R - r near the end, until dr < TOL;
* point refinement: p' = p - d n1, d = (r1 - r2) / (1 - n1 . n2); followed by eq. (4) to R it is the minimum-norm
  Newton step Delta = -d n1 + (R - r1 + d)(n1 + n2)/(1 + n1 . n2) for (r1, r2) = (R, R) (re-derived in
  ``derivations/jaiswal2001.py``), iterated with a safeguard by :func:`correct`;
* variable radius r = rho(theta): the paper's fixed-point iteration converges only if |rho' dtheta/dr| < 1;
  :func:`correct_law` solves rho(theta(p(r))) = r by the secant method (``method="paper"``: the paper's).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from symgeom.errors import MarchingError
from symgeom.numeric.context import add, angle, dot, scale, sub, to_floats
from symgeom.numeric.faces import Face, Foot, FootError
from symgeom.numeric.radius import RadiusLaw


@dataclass
class Assignment:
    """A point p and its two foot points ("points in assignment")."""

    p: tuple
    f1: Foot
    f2: Foot

    @property
    def n1(self) -> tuple:
        return self.f1.normal

    @property
    def n2(self) -> tuple:
        return self.f2.normal

    @property
    def r1(self):
        return self.f1.distance

    @property
    def r2(self):
        return self.f2.distance

    @property
    def radius(self):
        """Step 4 of Algorithm Spine: the mean of the two distances."""
        return (self.f1.distance + self.f2.distance) / 2

    def cos(self):
        return dot(self.f1.normal, self.f2.normal)

    def theta(self, ctx: Any):
        """The angle between the normals."""
        return angle(ctx, self.f1.normal, self.f2.normal)

    def state(self) -> dict:
        """Plain floats, for diagnostics and JSON."""
        return {
            "point": to_floats(self.p),
            "foot1": to_floats(self.f1.point),
            "foot2": to_floats(self.f2.point),
            "normal1": to_floats(self.f1.normal),
            "normal2": to_floats(self.f2.normal),
            "distance1": float(self.f1.distance),
            "distance2": float(self.f2.distance),
        }


class Pair:
    """Two faces and a number context; computes points in assignment."""

    def __init__(self, face1: Face, face2: Face, ctx: Any):
        self.faces = (face1, face2)
        self.ctx = ctx
        self.evaluations = 0

    def assign(self, p: tuple, near: Assignment | None = None) -> Assignment:
        """Drop normals from p to both faces (step 1); local projections from ``near``'s feet if given."""
        self.evaluations += 1
        feet = []
        for k, face in enumerate(self.faces):
            try:
                hint = (near.f1, near.f2)[k] if near is not None else None
                feet.append(face.foot(p, self.ctx, hint))
            except (FootError, ZeroDivisionError) as err:
                on = f"surface {k + 1} ({face.label})"
                what = f"no foot point on {on} at" if isinstance(err, FootError) else f"the foot point on {on} of"
                raise MarchingError(
                    "foot-undefined",
                    f"{what} {_fmt(p)}{'' if isinstance(err, FootError) else ' is undefined'}: {err}",
                    where={"point": to_floats(p), "surface": k + 1},
                    state=near.state() if near is not None else None,
                ) from None
        return Assignment(p, feet[0], feet[1])

    def global_assign(self, p: tuple) -> Assignment:
        return self.assign(p, None)


def _fmt(p) -> str:
    return "(" + ", ".join(f"{float(x):.6g}" for x in p) + ")"


# -- eq. (4) ----------------------------------------------------------------------------------------------------
def step_direction(a: Assignment, ctx: Any) -> tuple:
    """(n1 + n2) / (1 + n1 . n2): the step vector of eq. (4) per unit dr."""
    c = a.cos()
    if 1 + c <= 1e4 * ctx.eps:
        raise MarchingError(
            "ball-does-not-fit",
            f"the normals are opposite (n1 . n2 = {float(c):.3g}) at {_fmt(a.p)}, distance r = {float(a.radius):.6g}:"
            " the surfaces face each other there and no larger ball touches both (eq. (4) divides by 1 + n1 . n2)",
            where={"point": to_floats(a.p), "radius": float(a.radius)},
            state=a.state(),
        )
    return scale(1 / (1 + c), add(a.n1, a.n2))


def rk4_step(pair: Pair, a: Assignment, dr: Any) -> Assignment:
    """Step 2 of Algorithm Spine: dT = (A + 2B + 2C + D)/6 with A..D the step vectors of eq. (4) at
    p, p + A/2, p + B/2, p + C; returns the points in assignment of p + dT (step 3)."""
    ctx = pair.ctx
    A = scale(dr, step_direction(a, ctx))
    b = pair.assign(add(a.p, scale(ctx.const("1/2"), A)), a)
    B = scale(dr, step_direction(b, ctx))
    c = pair.assign(add(a.p, scale(ctx.const("1/2"), B)), a)
    C = scale(dr, step_direction(c, ctx))
    d = pair.assign(add(a.p, C), a)
    D = scale(dr, step_direction(d, ctx))
    dT = tuple((A[i] + 2 * B[i] + 2 * C[i] + D[i]) / 6 for i in range(3))
    return pair.assign(add(a.p, dT), a)


def refine(pair: Pair, a: Assignment) -> Assignment:
    """The paper's point refinement: p' = p - d n1, d = (r1 - r2) / (1 - n1 . n2)."""
    c = a.cos()
    if 1 - c <= 1e4 * pair.ctx.eps:
        return a  # parallel normals: the distances cannot be separated along n1
    d = (a.r1 - a.r2) / (1 - c)
    return pair.assign(sub(a.p, scale(d, a.n1)), a)


def newton_delta(a: Assignment, R: Any, ctx: Any) -> tuple:
    """The refinement followed by the eq. (4) step to radius R, as one displacement:
    Delta = -d n1 + (R - r1 + d)(n1 + n2)/(1 + n1 . n2), which solves n_i . Delta = R - r_i."""
    c = a.cos()
    d = (a.r1 - a.r2) / (1 - c) if 1 - c > 1e4 * ctx.eps else 0 * c
    k = (R - a.r1 + d) / (1 + c)
    return add(scale(-d, a.n1), scale(k, add(a.n1, a.n2)))


def residual(a: Assignment, R: Any):
    return max(abs(a.r1 - R), abs(a.r2 - R))


def correct(pair: Pair, a: Assignment, R: Any, tol: Any, max_iter: int = 40) -> Assignment:
    """Newton iteration in the plane of the normals (refinement + eq. (4)) until |r_i - R| <= tol; raises
    :class:`MarchingError` ('corrector') if it does not converge."""
    ctx = pair.ctx
    if 1 + a.cos() <= 1e4 * ctx.eps:
        step_direction(a, ctx)  # raises the diagnostic
    res = residual(a, R)
    floor = 1e4 * tol  # rounding floor: a stagnating residual below it is accepted
    for _ in range(max_iter):
        if res <= tol:
            return a
        delta = newton_delta(a, R, ctx)
        lam = 1
        for _ in range(12):
            b = pair.assign(add(a.p, scale(lam, delta)), a)
            rb = residual(b, R)
            if rb < res:
                break
            lam /= 2
        else:
            break
        a, res_old, res = b, res, rb
        if res > res_old / 4 and res <= floor:
            return a  # stagnation at rounding level
    if res <= floor:
        return a
    raise MarchingError(
        "corrector",
        f"the corrector did not converge to radius {float(R):.6g} near {_fmt(a.p)} (residual {float(res):.3g})",
        where={"point": to_floats(a.p), "radius": float(R)},
        state=a.state(),
    )


def check_concave_radius(pair: Pair, a: Assignment, R: Any) -> None:
    """Raise 'concave-radius' unless R is below the smallest concave principal radius of both faces at the
    feet of a (Jaiswal et al. 2001, after Lukacs 1998: the offset is singular where r k = 1)."""
    for k, (face, ft) in enumerate(zip(pair.faces, (a.f1, a.f2))):
        kmax = max(face.curvatures(ft, pair.ctx))
        if kmax > 0 and R * kmax >= 1 - 1e-9:
            raise MarchingError(
                "concave-radius",
                f"the radius {float(R):.6g} is not below the smallest concave principal radius "
                f"{float(1 / kmax):.6g} of surface {k + 1} ({face.label}) at its foot point {_fmt(ft.point)}: the "
                "offset surface is singular there and the ball cannot roll",
                where={
                    "point": to_floats(a.p),
                    "surface": k + 1,
                    "radius": float(R),
                    "concave_radius": float(1 / kmax),
                },
                state=a.state(),
            )


def target_radius(law: RadiusLaw, a: Assignment, ctx: Any):
    try:
        return law(a.theta(ctx), ctx)
    except ZeroDivisionError as err:
        raise MarchingError(
            "radius-law",
            f"the radius law {law.describe()} is undefined at {_fmt(a.p)}: {err}",
            where={"point": to_floats(a.p)},
            state=a.state(),
        ) from None


def correct_law(
    pair: Pair, a: Assignment, law: RadiusLaw, tol: Any, method: str = "secant", max_iter: int = 60
) -> tuple[Assignment, Any]:
    """A point of the spine of the radius law near ``a``: returns (assignment, radius). For a constant law
    this is :func:`correct`; for r = rho(theta) the equation rho(theta(p(r))) = r is solved by the secant method
    (``method="paper"``: the paper's fixed-point iteration, which may diverge)."""
    ctx = pair.ctx
    if law.constant:
        R = law(None, ctx)
        return correct(pair, a, R, tol), R
    r0 = target_radius(law, a, ctx)
    b0 = correct(pair, a, r0, tol)
    g0 = target_radius(law, b0, ctx) - r0
    if abs(g0) <= tol:
        return b0, r0
    if method == "paper":
        b, r = b0, r0 + g0
        for _ in range(max_iter):
            b = correct(pair, b, r, tol)
            g = target_radius(law, b, ctx) - r
            if abs(g) <= tol:
                return b, r
            r = r + g
        raise MarchingError(
            "radius-law",
            f"the paper's fixed-point iteration for r = {law.describe()} did not converge in {max_iter} steps "
            f"near {_fmt(b.p)} (last change {float(g):.3g})",
            where={"point": to_floats(b.p)},
            state=b.state(),
        )
    r1 = r0 + g0
    b1 = correct(pair, b0, r1, tol)
    g1 = target_radius(law, b1, ctx) - r1
    for _ in range(max_iter):
        if abs(g1) <= tol:
            return b1, r1
        if g1 == g0:
            break
        r2 = r1 - g1 * (r1 - r0) / (g1 - g0)
        if r2 <= 0:
            r2 = r1 / 2
        b2 = correct(pair, b1, r2, tol)
        g2 = target_radius(law, b2, ctx) - r2
        r0, g0, r1, b1, g1 = r1, g1, r2, b2, g2
    if abs(g1) <= 100 * tol:
        return b1, r1
    raise MarchingError(
        "radius-law",
        f"no point with r = {law.describe()} near {_fmt(b1.p)} (residual {float(g1):.3g})",
        where={"point": to_floats(b1.p)},
        state=b1.state(),
    )


def spine_from_edge(
    pair: Pair,
    edge: Assignment,
    law: RadiusLaw,
    tol: Any,
    refine_tol: Any | None = None,
    point_tol: Any | None = None,
    max_steps: int = 2000,
    trace: list | None = None,
) -> tuple[Assignment, Any]:
    """Algorithm Spine: from a point on the edge to a point on the spine (within ``tol`` in radius, the
    paper's TOL), then the corrector to ``point_tol``. ``trace`` (a list) receives (r, point) after every
    accepted step.

    >>> from symgeom.laguerre import OrientedPlane
    >>> from symgeom.numeric import FLOAT, as_law, quadric_face
    >>> pair = Pair(quadric_face(OrientedPlane((0, 0, 1), 0)), quadric_face(OrientedPlane((0, 1, 0), 0)), FLOAT)
    >>> a, R = spine_from_edge(pair, pair.assign((0.0, 0.0, 0.0)), as_law("1/2"), 1e-12)
    >>> [round(x, 12) for x in a.p], R                           # the ball of radius 1/2 in the corner
    ([0.0, 0.5, 0.5], 0.5)
    """
    ctx = pair.ctx
    a = edge
    ptol = point_tol if point_tol is not None else tol
    R = target_radius(law, a, ctx)
    check_concave_radius(pair, a, R)
    if R <= tol:
        return correct_law(pair, a, law, ptol)
    eps_ref = refine_tol if refine_tol is not None else tol
    dr = R / 5
    r = a.radius
    dr_min = R * ctx.const("1e-13")
    for _ in range(max_steps):
        b = rk4_step(pair, a, dr)
        if abs(b.r1 - b.r2) > eps_ref:
            b = refine(pair, b)
        Rb = target_radius(law, b, ctx)
        rb = b.radius
        if rb > Rb + tol:
            # step 5: roll back and reduce dr by linear interpolation
            new = dr * (Rb - r) / (rb - r) if rb != r else dr / 2
            dr = min(max(new, dr / 16), dr * ctx.const("9/10"))
            if dr < dr_min:
                raise MarchingError(
                    "step-underflow",
                    f"Algorithm Spine: the step dr fell below {float(dr_min):.3g} at r = {float(r):.6g} < R",
                    where={"point": to_floats(a.p), "radius": float(r)},
                    state=a.state(),
                )
            continue
        if rb <= r - tol and R - r > tol:
            # no progress: the path turned back (the ball stopped growing); roll back with a smaller step
            dr = dr / 4
            if dr < dr_min or 1 + a.cos() < ctx.const("1e-6"):
                if 1 + a.cos() < ctx.const("1/10"):
                    raise MarchingError(
                        "ball-does-not-fit",
                        f"Algorithm Spine: the ball stops growing at r = {float(r):.6g} < R = {float(R):.6g} near "
                        f"{_fmt(a.p)}, where the normals become opposite (n1 . n2 = {float(a.cos()):.4f}): the largest "
                        "ball touching both surfaces here is smaller than the requested radius",
                        where={"point": to_floats(a.p), "radius": float(r), "target": float(R)},
                        state=a.state(),
                    )
                raise MarchingError(
                    "step-underflow",
                    f"Algorithm Spine makes no progress at {_fmt(a.p)}: the distance falls from {float(r):.6g} "
                    f"(target {float(R):.6g}) for every step down to dr = {float(dr):.3g}",
                    where={"point": to_floats(a.p), "radius": float(r)},
                    state=a.state(),
                )
            continue
        a, r, R = b, rb, Rb
        check_concave_radius(pair, a, R)
        if trace is not None:
            trace.append((float(r), to_floats(a.p)))
        if R - r < dr:
            dr = R - r
            if dr < tol:
                return correct_law(pair, a, law, ptol)
    raise MarchingError(
        "step-underflow",
        f"Algorithm Spine did not reach the radius in {max_steps} steps (r = {float(r):.6g}, target {float(R):.6g})",
        where={"point": to_floats(a.p), "radius": float(r)},
        state=a.state(),
    )


__all__ = [
    "Assignment",
    "Pair",
    "correct",
    "correct_law",
    "newton_delta",
    "refine",
    "rk4_step",
    "spine_from_edge",
    "step_direction",
]
