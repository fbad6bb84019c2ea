"""The exact spines of symgeom's closed-form blends, as the oracle for the marched ones.

:func:`exact_spines` returns every real component of the exact spine (Dahl 2014, Thm 2.15: plane/plane,
plane/sphere, sphere/sphere, plane/cone, cone/cone with one or two touching points, Viviani) as a rational Bezier
curve. :func:`distances_to_curves` measures marched points against them on the whole projective line,
H(a, b) = sum binom(n, i) P_i a^(n-i) b^i at (a, b) = (cos phi, sin phi), phi in [0, pi) (so the parts outside the
patch's interval count too): an adaptive grid brackets the closest point, Gauss-Newton refines it in floats and
then in FLINT ball arithmetic (default 30 digits) from the exact control points and the exact marched numbers.
"""

from __future__ import annotations

from math import comb
from typing import Any

from flint import arb, fmpq
from flint import ctx as flint_ctx

from symgeom.bezier import BezierCurve
from symgeom.bezier.convert import curve_from_functions
from symgeom.blends.plane_cone import plane_cone_blend_general
from symgeom.blends.spine import spine_components
from symgeom.errors import NotRationalError, SymgeomError
from symgeom.exact.field import FieldElement, exact
from symgeom.laguerre.surfaces import Cone, NaturalQuadric, OrientedPlane


def exact_spines(s0: NaturalQuadric, s1: NaturalQuadric, R: Any) -> list[BezierCurve]:
    """Every real component of the exact spine of the radius-R blend, or raises NotRationalError."""
    R = exact(R)
    kinds = {type(s0), type(s1)}
    if kinds == {OrientedPlane, Cone}:
        pl, co = (s0, s1) if isinstance(s0, OrientedPlane) else (s1, s0)
        return [plane_cone_blend_general(pl, co, R).spine]
    try:
        comps = spine_components(s0, s1, R)
    except SymgeomError as err:
        raise NotRationalError(f"no exact spine for this pair: {err}") from None
    return [curve_from_functions(c, "t", rational=True) for c in comps]


def _to_arb(x: Any):
    """An exact conversion to a FLINT arb: floats, ints, fmpq and mpmath numbers (by mantissa and exponent)."""
    if type(x).__module__.startswith("mpmath"):
        man, exp = x.man_exp
        return arb(int(man)) * arb(2) ** int(exp)
    if isinstance(x, (int, float, fmpq)):
        return arb(x)
    return arb(float(x))


class ProjectiveCurve:
    """A rational (or polynomial) Bezier curve evaluated on the whole projective parameter line, in floats
    (numpy) and in FLINT ball arithmetic at about ``dps`` digits."""

    def __init__(self, curve: BezierCurve, dps: int = 30):
        self.n = curve.degree
        self.dps = dps
        self.prec = int(dps * 3.33) + 20
        pts = curve.points
        if not curve.rational:
            pts = [[1, *p] for p in pts]
        old = flint_ctx.prec
        flint_ctx.prec = self.prec
        try:
            self.P = [
                [(x._arb(self.prec) if isinstance(x, FieldElement) else arb(x)) * comb(self.n, i) for x in p]
                for i, p in enumerate(pts)
            ]
        finally:
            flint_ctx.prec = old
        self.Pf = [[float(x.mid()) for x in p] for p in self.P]

    def _eval(self, phi: Any, mp: bool):
        """(C, C') at phi, C' = dC/dphi, or None at a point at infinity (mp: arb balls)."""
        if mp:
            a, b = phi.cos(), phi.sin()
            P = self.P
        else:
            import math

            a, b = math.cos(phi), math.sin(phi)
            P = self.Pf
        n = self.n
        pa, pb = [a**0], [b**0]
        for _ in range(n + 1):
            pa.append(pa[-1] * a)
            pb.append(pb[-1] * b)
        H = [0 * a] * 4
        D = [0 * a] * 4
        for i, p in enumerate(P):
            c = pa[n - i] * pb[i]
            # d/dphi of a^(n-i) b^i with (a, b)' = (-b, a)
            dc = (-(n - i) * pa[n - i - 1] * pb[i + 1] if i < n else 0 * a) + (
                i * pa[n - i + 1] * pb[i - 1] if i else 0 * a
            )
            H = [h + c * x for h, x in zip(H, p)]
            D = [d + dc * x for d, x in zip(D, p)]
        w, dw = H[0], D[0]
        if (float(w.mid()) if mp else w) == 0:
            return None
        C = [h / w for h in H[1:]]
        dC = [(d - dw * c) / w for d, c in zip(D[1:], C)]
        return C, dC

    def _eval_np(self, phis):
        import numpy as np

        a, b = np.cos(phis), np.sin(phis)
        H = np.zeros((len(phis), 4))
        for i, p in enumerate(self.Pf):
            H += np.outer(a ** (self.n - i) * b**i, p)
        with np.errstate(divide="ignore", invalid="ignore"):
            return H[:, 1:] / H[:, :1]

    def _grid(self, grid: int):
        """Parameters phi whose curve points are at most 1/grid of the curve's extent apart (adaptive: a
        rational parametrization can crowd most of the curve into a tiny range of phi)."""
        import numpy as np

        if getattr(self, "_g", None) is not None:
            return self._g
        phis = np.linspace(0, np.pi, 513)
        pts = self._eval_np(phis)
        fin = np.isfinite(pts).all(axis=1)
        ext = float(np.max(np.linalg.norm(pts[fin] - pts[fin].mean(axis=0), axis=1))) if fin.any() else 1.0
        limit = 2 * ext / grid
        for _ in range(40):
            ch = np.linalg.norm(np.diff(pts, axis=0), axis=1)
            gap = np.diff(phis)
            need = (~np.isfinite(ch) | (ch > limit)) & (gap > 1e-13)
            if not need.any() or len(phis) > 400000:
                break
            mids = (phis[:-1] + phis[1:])[need] / 2
            phis = np.sort(np.concatenate([phis, mids]))
            pts = self._eval_np(phis)
        self._g = (phis, pts)
        return self._g

    def distance(self, q: Any, grid: int = 2000, start: float | None = None) -> tuple[float, float]:
        """(distance, phi) of the closest point to q: grid bracket (or ``start``, e.g. the previous point's phi
        along a marched curve), then Gauss-Newton on g(phi) = (C(phi) - q) . C'(phi) in floats and in ball
        arithmetic at the curve's precision; the distance is the midpoint of the final ball."""
        import math

        import numpy as np

        if start is None:
            phis, pts = self._grid(grid)
            qf = np.array([float(x) for x in q])
            d2 = np.nansum((pts - qf) ** 2, axis=1)
            d2[~np.isfinite(pts).all(axis=1)] = np.inf
            phi = float(phis[int(np.argmin(d2))])
        else:
            phi = float(start)
        qq = [float(x) for x in q]
        for _ in range(40):
            gg = self._newton_terms(phi, qq, False)
            if gg is None or gg[1] == 0:
                break
            step = gg[0] / gg[1]
            phi -= step
            if not math.isfinite(phi):
                return float("inf"), 0.0
            if abs(step) <= 4e-16 * (1 + abs(phi)):
                break
        old = flint_ctx.prec
        flint_ctx.prec = self.prec
        try:
            qa = [_to_arb(x) for x in q]
            ph = _to_arb(phi)
            tol = 10.0 ** (2 - self.dps)
            for _ in range(4):
                gg = self._newton_terms(ph, qa, True)
                if gg is None:
                    break
                step = gg[0] / gg[1]
                ph = arb((ph - step).mid())  # Newton's iterate is a point: drop the ball's radius
                if abs(float(step.mid())) <= tol * (1 + abs(phi)):
                    break
            e = self._eval(ph, True)
            if e is None:  # ran to a point at infinity of the curve (e.g. far from a hyperbola's branch)
                return float("inf"), float(ph.mid())
            d2 = sum((c - x) * (c - x) for c, x in zip(e[0], qa))  # not ** 2: a ball about 0 squares to nan
            return float(d2.mid()) ** 0.5 if float(d2.mid()) > 0 else 0.0, float(ph.mid())
        finally:
            flint_ctx.prec = old

    def _newton_terms(self, phi: Any, q: Any, mp: bool) -> tuple | None:
        """(g, g') of g(phi) = (C(phi) - q) . C'(phi) with g' ~ |C'|^2 (Gauss-Newton), None at infinity."""
        e = self._eval(phi, mp)
        if e is None:
            return None
        C, dC = e
        return sum((c - x) * y for c, x, y in zip(C, q, dC)), sum(y * y for y in dC)


def distances_to_curves(points: list, curves: list[BezierCurve], dps: int = 30) -> list[float]:
    """For each point, the distance to the nearest of the curves (floats, computed at ``dps`` digits). Points
    in order along a curve reuse the previous closest parameter as the start; the global grid search is used
    whenever that start does not lead to a close point (or a closer one might exist on another curve).

    >>> from symgeom.laguerre import OrientedPlane
    >>> spine = exact_spines(OrientedPlane((0, 0, 1), 0), OrientedPlane((0, 1, 0), 0), 1)   # the line y = z = 1
    >>> [round(d, 12) for d in distances_to_curves([(5.0, 1.0, 1.0), (0.0, 1.0, 2.0)], spine)]
    [0.0, 1.0]
    """
    pcs = [ProjectiveCurve(c, dps) for c in curves]
    out = []
    last: list = [None] * len(pcs)
    prev_q = None
    for q in points:
        best = None
        step = None if prev_q is None else sum((float(a) - float(b)) ** 2 for a, b in zip(q, prev_q)) ** 0.5
        for k, pc in enumerate(pcs):
            d = None
            if last[k] is not None and step is not None:
                d, phi = pc.distance(q, start=last[k])
                if not float(d) < 1e-3 * max(step, 1e-12):
                    d = None
            if d is None:
                d, phi = pc.distance(q)
            last[k] = float(phi)
            best = d if best is None or d < best else best
        prev_q = q
        out.append(float(best))
    return out


__all__ = ["ProjectiveCurve", "distances_to_curves", "exact_spines"]
