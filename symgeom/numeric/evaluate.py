"""Point, first and second partial derivatives of Bezier and B-spline surfaces (polynomial or rational), in
floats (numpy) or mpmath, from the exact control points: each Bezier patch (knot cell) is converted exactly to the
power basis on [0, 1]^2, then to the context's numbers; rational surfaces are differentiated on the homogeneous
coordinates (w, w x, w y, w z) by the quotient rule

    S = h/w, S_u = (h_u - w_u S)/w, S_uu = (h_uu - 2 w_u S_u - w_uu S)/w, S_uv = (h_uv - w_u S_v - w_v S_u - w_uv S)/w.

Outside the domain the end patches' polynomials extend the surface (for the Newton iteration only).
"""

from __future__ import annotations

import bisect
from typing import Any

import numpy as np

from symgeom.bezier import BezierSurface
from symgeom.bspline import BSplineSurface
from symgeom.errors import InputError


class SurfaceEvaluator:
    """Derivatives of a Bezier or B-spline surface up to order 2, at one parameter pair at a time.

    >>> from symgeom.numeric.context import FLOAT
    >>> ev = SurfaceEvaluator(BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]))   # (u, v, u v)
    >>> ev.derivatives(0.5, 0.5, FLOAT)[:3]
    ((0.5, 0.5, 0.25), (1.0, 0.0, 0.5), (0.0, 1.0, 0.5))
    """

    def __init__(self, surface: BezierSurface | BSplineSurface):
        if isinstance(surface, BezierSurface):
            cells = [((0, 1, 0, 1), surface)]
            self.domain = (0.0, 1.0, 0.0, 1.0)
            self.exact_domain = (0, 1, 0, 1)
        elif isinstance(surface, BSplineSurface):
            cells = surface.bezier_patches()
            (u0, u1), (v0, v1) = surface.domain
            self.domain = (float(u0), float(u1), float(v0), float(v1))
            self.exact_domain = (u0, u1, v0, v1)
        else:
            raise InputError(f"not a Bezier or B-spline surface: {type(surface).__name__}")
        if surface.dimension != 3:
            raise InputError(f"a base surface must lie in space (dimension 3), got dimension {surface.dimension}")
        params = sorted({x for _b, S in cells for x in S.field.params})
        if params:
            raise InputError(f"the surface depends on the parameters {params}: substitute values first")
        self.surface = surface
        self.rational = surface.rational
        self.cells = cells
        self.ubreaks = sorted({float(c[0][0]) for c in cells} | {float(c[0][1]) for c in cells})
        self.vbreaks = sorted({float(c[0][2]) for c in cells} | {float(c[0][3]) for c in cells})
        self._index = {(float(b[0]), float(b[2])): k for k, (b, _S) in enumerate(cells)}
        self._mono: dict = {}

    # -- coefficients ------------------------------------------------------------------------------------------
    def _coeffs(self, k: int, ctx: Any):
        key = (k, ctx.name, ctx.dps)
        c = self._mono.get(key)
        if c is not None:
            return c
        box, S = self.cells[k]
        m, n = S.degree
        mono = S.to_monomial()  # one dict {(i, j): c} per homogeneous coordinate
        if ctx.is_mp():
            c = [[[ctx.num(d.get((i, j), 0)) for j in range(n + 1)] for i in range(m + 1)] for d in mono]
        else:
            c = np.zeros((len(mono), m + 1, n + 1))
            for ci, d in enumerate(mono):
                for (i, j), v in d.items():
                    c[ci, i, j] = ctx.num(v)
        fbox = tuple(float(x) for x in box)
        self._mono[key] = (c, fbox, (m, n))
        return self._mono[key]

    def cell_of(self, u: float, v: float) -> int:
        iu = min(max(bisect.bisect_right(self.ubreaks, float(u)) - 1, 0), len(self.ubreaks) - 2)
        iv = min(max(bisect.bisect_right(self.vbreaks, float(v)) - 1, 0), len(self.vbreaks) - 2)
        return self._index[(self.ubreaks[iu], self.vbreaks[iv])]

    # -- evaluation --------------------------------------------------------------------------------------------
    def derivatives(self, u: Any, v: Any, ctx: Any) -> tuple:
        """(S, S_u, S_v, S_uu, S_uv, S_vv) as 3-tuples in the global parameters."""
        k = self.cell_of(u, v)
        c, (u0, u1, v0, v1), (m, n) = self._coeffs(k, ctx)
        du, dv = u1 - u0, v1 - v0
        s = (u - u0) / du
        t = (v - v0) / dv
        if ctx.is_mp():
            H = _homogeneous_mp(c, s, t, m, n)
        else:
            H = _homogeneous_np(c, float(s), float(t), m, n)
        # H[ci][a][b] = d^a/ds^a d^b/dt^b of coordinate ci; scale to (u, v)
        iu, iv = 1 / du, 1 / dv
        scale = ((1, iv, iv * iv), (iu, iu * iv, 0), (iu * iu, 0, 0))
        if not self.rational:
            comp = [[[H[ci][a][b] * scale[a][b] for b in range(3)] for a in range(3)] for ci in range(3)]
            return _pack(comp)
        w = [[H[0][a][b] * scale[a][b] for b in range(3)] for a in range(3)]
        h = [[[H[ci][a][b] * scale[a][b] for b in range(3)] for a in range(3)] for ci in range(1, 4)]
        return _quotient(w, h)

    def point(self, u: Any, v: Any, ctx: Any) -> tuple:
        return self.derivatives(u, v, ctx)[0]


def _homogeneous_np(c: np.ndarray, s: float, t: float, m: int, n: int):
    """Values and derivatives (orders a, b <= 2, a + b <= 2) of power-basis polynomials, vectorized."""
    U = np.zeros((3, m + 1))
    V = np.zeros((3, n + 1))
    for A, x, deg in ((U, s, m), (V, t, n)):
        p = np.array([x**i for i in range(deg + 1)])
        A[0] = p
        if deg >= 1:
            A[1, 1:] = np.arange(1, deg + 1) * p[:-1]
        if deg >= 2:
            A[2, 2:] = np.arange(2, deg + 1) * np.arange(1, deg) * p[:-2]
    H = np.einsum("ai,cij,bj->cab", U, c, V, optimize=False)
    return H.tolist()


def _homogeneous_mp(c: list, s: Any, t: Any, m: int, n: int):
    def basis(x, deg):
        p = [x**0 * 1]
        for _ in range(deg):
            p.append(p[-1] * x)
        d1 = [0 * x] + [i * p[i - 1] for i in range(1, deg + 1)]
        d2 = [0 * x, 0 * x][: min(2, deg + 1)] + [i * (i - 1) * p[i - 2] for i in range(2, deg + 1)]
        return (p, d1, d2)

    U = basis(s, m)
    V = basis(t, n)

    def entry(cc, a, b):  # d^a/ds^a d^b/dt^b of one coordinate
        tot = 0 * s
        for i in range(m + 1):
            if a + b <= 2 and U[a][i] != 0:
                tot += U[a][i] * sum((cc[i][j] * V[b][j] for j in range(n + 1)), 0 * s)
        return tot

    return [[[entry(cc, a, b) for b in range(3)] for a in range(3)] for cc in c]


def _pack(comp):
    def g(a, b):
        return (comp[0][a][b], comp[1][a][b], comp[2][a][b])

    return (g(0, 0), g(1, 0), g(0, 1), g(2, 0), g(1, 1), g(0, 2))


def _quotient(w, h):
    W = w[0][0]
    if W == 0:
        raise ZeroDivisionError("weight zero: a point at infinity of the rational surface")

    def hv(a, b):
        return (h[0][a][b], h[1][a][b], h[2][a][b])

    S = tuple(x / W for x in hv(0, 0))
    Su = tuple((x - w[1][0] * s) / W for x, s in zip(hv(1, 0), S))
    Sv = tuple((x - w[0][1] * s) / W for x, s in zip(hv(0, 1), S))
    Suu = tuple((x - 2 * w[1][0] * su - w[2][0] * s) / W for x, su, s in zip(hv(2, 0), Su, S))
    Suv = tuple((x - w[1][0] * sv - w[0][1] * su - w[1][1] * s) / W for x, su, sv, s in zip(hv(1, 1), Su, Sv, S))
    Svv = tuple((x - 2 * w[0][1] * sv - w[0][2] * s) / W for x, sv, s in zip(hv(0, 2), Sv, S))
    return (S, Su, Sv, Suu, Suv, Svv)


__all__ = ["SurfaceEvaluator"]
