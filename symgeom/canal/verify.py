"""Exact verification of a rolling-ball blend patch (used by the tests, ``symgeom verify`` and the CLI).

A patch F(t, u) claimed to be the blend of radius R (or r(t)) with spine s(t) between surface0 (u = 0) and
surface1 (u = 1) passes these checks (dahl_blends.md sec. 4.2), identities decided exactly on the Bernstein
coefficients, signs exactly in the coefficient field:

1. bidegree: the claimed one;
2. pipe / canal: |F - s|^2 - r^2 = 0 identically;
3. characteristic plane: (F - s) . s' + r r' = 0 identically (every curve t = const is an arc of the ball's
   characteristic circle);
4. boundaries: F(t, 0) on surface0 and F(t, 1) on surface1; the balls (s(t); r(t)) in oriented contact with both;
   the boundary curves are their touching curves (Lemma 2.4);
5. normals: F_t x F_u parallel to F - s along both boundaries, and at samples the oriented normal of each surface
   equals the ball's (s - F)/r;
6. arc: at samples the patch is the minor arc the ball sweeps: with n0, n1, m from the circle's centre to F(t, 0),
   F(t, 1), F(t, 1/2), (n0 x m) . (n0 x n1) > 0 and (m x n1) . (n0 x n1) > 0;
7. random rational points: 2. and 3. evaluated exactly (a second look).

>>> from symgeom.laguerre import OrientedPlane
>>> from symgeom.canal.algorithm import blend_from_curve
>>> spine = BezierCurve([[0, 1, 1], [1, 1, 1]])
>>> patch = blend_from_curve(ball_curve(spine, 1), OrientedPlane((0, 0, 1), 0), OrientedPlane((0, 1, 0), 0))
>>> verify_blend_patch(patch.surface, spine, 1, *patch.surfaces).summary()
'13/13 checks passed'
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.errors import DegenerateConfigurationError, FieldError, InputError, VerificationError
from symgeom.exact.field import exact, shrink
from symgeom.exact.vectors import cross, dot3, sign, sub
from symgeom.laguerre.contact import contact_residual, point_residual, touching_curve
from symgeom.laguerre.surfaces import NaturalQuadric


@dataclass
class Check:
    name: str
    passed: bool
    method: str
    detail: str = ""


@dataclass
class Certificate:
    """The outcome of every check; ``passed`` is True only if all passed."""

    checks: list[Check] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)

    def add(self, name: str, passed: bool, method: str, detail: str = "") -> None:
        self.checks.append(Check(name, bool(passed), method, detail))

    def failures(self) -> list[Check]:
        return [c for c in self.checks if not c.passed]

    def raise_if_failed(self) -> Certificate:
        if not self.passed:
            msg = "; ".join(f"{c.name} ({c.detail})" if c.detail else c.name for c in self.failures())
            raise VerificationError(f"blend patch verification failed: {msg}")
        return self

    def to_json(self) -> dict:
        return {"passed": self.passed, "checks": [asdict(c) for c in self.checks]}

    def summary(self) -> str:
        ok = sum(c.passed for c in self.checks)
        return f"{ok}/{len(self.checks)} checks passed"


def on_minor_arc(n0: Sequence, m: Sequence, n1: Sequence) -> bool | None:
    """Is m between n0 and n1 on their minor arc (vectors from the centre of one circle)? Exact signs; None if n0
    and n1 are parallel."""
    w = cross(n0, n1)
    if all(shrink(x) == 0 for x in w):
        return None
    return sign(dot3(cross(n0, m), w)) > 0 and sign(dot3(cross(m, n1), w)) > 0


def ball_curve(spine: BezierCurve, radius: Any) -> BezierCurve:
    """f(t) = (s(t); R) for a spine and a constant radius, as a rational Bezier curve of dimension 4."""
    R = exact(radius)
    sp = spine.to_rational_form()
    return BezierCurve([[*p, p[0] * R] for p in sp.points], rational=True)


def extrude(curve: BezierCurve) -> BezierSurface:
    """The curve as a surface constant in the second parameter (degree 0 in u)."""
    return BezierSurface([[p] for p in curve.points], rational=curve.rational)


def check_not_degenerate(patch: BezierSurface) -> tuple:
    """Refuse a patch that is not a surface: F_t = F_u = 0 (a point) or F_t x F_u = 0 identically (a curve),
    exactly on the Bernstein coefficients. Returns (F_t, F_u, F_t x F_u)."""
    if patch.k != 2 or patch.dimension != 3:
        raise InputError(
            f"a blend patch is a surface in 3-space, got a {patch.k}-parameter object of dimension {patch.dimension}"
        )
    Ft, Fu = patch.derivative(0), patch.derivative(1)
    if Ft.is_zero() and Fu.is_zero():
        raise DegenerateConfigurationError(
            "the patch is a single point (F_t = F_u = 0 identically): there is no surface to verify; a blend patch "
            "needs a parameter interval of positive width and a nonzero radius"
        )
    Np = Ft.cross(Fu)
    if Np.is_zero():
        which = "t" if Ft.is_zero() else "u" if Fu.is_zero() else None
        why = f"F_{which} = 0: it does not depend on {which}" if which else "F_t x F_u = 0 identically"
        raise DegenerateConfigurationError(
            f"the patch is a curve, not a surface ({why}); a blend patch needs a parameter interval of positive "
            "width (t0 < t1) and characteristic arcs of positive length"
        )
    return Ft, Fu, Np


def verify_blend_patch(
    patch: BezierSurface,
    spine: BezierCurve,
    radius: Any,
    surface0: NaturalQuadric,
    surface1: NaturalQuadric,
    bidegree: tuple[int, int] | None = None,
    radius_curve: BezierCurve | None = None,
    samples: int = 5,
    seed: int = 2026,
    raise_on_failure: bool = False,
) -> Certificate:
    """Verify a blend patch exactly (see the module docstring); returns a :class:`Certificate`. A point or a curve
    (F_t x F_u = 0 identically, e.g. from a zero-width interval), on which every identity would hold trivially, is
    refused with :class:`~symgeom.errors.DegenerateConfigurationError`."""
    _ft, _fu, Np = check_not_degenerate(patch)
    cert = Certificate()
    rng = random.Random(seed)
    if bidegree is not None:
        cert.add(
            "bidegree",
            tuple(patch.degree) == tuple(bidegree),
            "exact",
            f"patch {tuple(patch.degree)}, claimed {tuple(bidegree)}",
        )
    S = extrude(spine)
    D = patch - S
    if radius_curve is None:
        r2 = exact(radius) ** 2
        rr = None
    else:
        rs = extrude(radius_curve)
        r2 = rs * rs
        rr = rs * extrude(radius_curve.derivative())
    on_pipe = D.dot(D) - r2
    cert.add("pipe: |F - s|^2 = r^2", on_pipe.is_zero(), "exact expansion")
    St = extrude(spine.derivative())
    char = D.dot(St) if rr is None else D.dot(St) + rr
    cert.add("characteristic plane: (F - s).s' + r r' = 0", char.is_zero(), "exact expansion")
    if radius_curve is None:
        ball = ball_curve(spine, radius)
    else:
        ball = BezierCurve.stack([spine.to_rational_form(), radius_curve.to_rational_form()])
    for u, surf, tag in ((0, surface0, "u=0"), (1, surface1, "u=1")):
        bc = patch.isocurve(1, u)
        cert.add(f"{tag} boundary lies on the {surf.kind}", point_residual(bc, surf).is_zero(), "exact expansion")
        cert.add(
            f"{tag} balls in oriented contact with the {surf.kind}",
            contact_residual(ball, surf).is_zero(),
            "exact expansion",
        )
        try:
            tc = touching_curve(ball, surf)
            same = bc.equals(tc)
        except Exception as err:  # a failing construction is a failed check
            same = False
            tc = None
            del err
        cert.add(f"{tag} boundary is the touching curve (Lemma 2.4)", same, "exact projective equality")
    # normals along the boundaries: (F_t x F_u) x (F - s) = 0
    for u, tag in ((0, "u=0"), (1, "u=1")):
        par = Np.isocurve(1, u).cross(D.isocurve(1, u))
        cert.add(f"{tag} patch normal parallel to the ball normal", par.is_zero(), "exact expansion")
    # sample parameters: orientation of normals, minor arc, random point identities
    ts = [fmpq(k, samples + 1) for k in range(1, samples + 1)]
    numeric = not patch.field.params
    if numeric:
        orient_ok = True
        arc_ok = True
        details = []
        for t in ts:
            try:
                s = spine(t)
                r = exact(radius) if radius_curve is None else radius_curve(t)
                F0, F1, Fm = patch(t, 0), patch(t, 1), patch(t, fmpq(1, 2))
            except InputError:  # a point at infinity at this sample
                continue
            for F, surf in ((F0, surface0), (F1, surface1)):
                try:
                    nrm = surf.oriented_normal(F)
                    ball_n = tuple(shrink((a - b) / r) for a, b in zip(s, F))
                    if tuple(shrink(x) for x in nrm) != ball_n:
                        orient_ok = False
                        details.append(f"normal mismatch at t={t}")
                except Exception:
                    orient_ok = False
                    details.append(f"no normal at t={t}")
            c = _circle_centre(spine, radius_curve, t)
            try:
                if on_minor_arc(sub(F0, c), sub(Fm, c), sub(F1, c)) is False:
                    arc_ok = False
                    details.append(f"complementary arc at t={t}")
            except FieldError:
                pass
        cert.add(
            "oriented normals agree with the surfaces (samples)",
            orient_ok,
            "exact at rational samples",
            "; ".join(d for d in details if "normal" in d),
        )
        cert.add(
            "minor arc: the patch is the swept arc, not its complement (samples)",
            arc_ok,
            "exact signs at rational samples",
            "; ".join(d for d in details if "arc" in d),
        )
    ok = True
    for _ in range(samples):
        t = fmpq(rng.randint(0, 1000), 1000)
        u = fmpq(rng.randint(0, 1000), 1000)
        try:
            F = patch(t, u)
        except Exception:
            continue
        s = spine(t)
        r = exact(radius) if radius_curve is None else radius_curve(t)
        d = [a - b for a, b in zip(F, s)]
        sd = spine.derivative()(t)
        rdot = 0 if radius_curve is None else radius_curve.derivative()(t)
        if shrink(dot3(d, d) - r * r) != 0 or shrink(dot3(d, sd) + r * rdot) != 0:
            ok = False
    cert.add("random rational points on the pipe and the characteristic circles", ok, "exact evaluation")
    if raise_on_failure:
        cert.raise_if_failed()
    return cert


def _circle_centre(spine: BezierCurve, radius_curve: BezierCurve | None, t: Any):
    """Centre of the characteristic circle: s for pipes, s - r r' s' / |s'|^2 for canal surfaces."""
    s = spine(t)
    if radius_curve is None:
        return s
    sd = spine.derivative()(t)
    r = radius_curve(t)
    rd = radius_curve.derivative()(t)
    k = r * rd / dot3(sd, sd)
    return tuple(shrink(a - k * b) for a, b in zip(s, sd))


__all__ = [
    "Certificate",
    "Check",
    "ball_curve",
    "check_not_degenerate",
    "extrude",
    "on_minor_arc",
    "verify_blend_patch",
]
