"""Fitting the marched spine and trimlines as exact rational curves (Jaiswal et al. 2001, "Construction of
blend surface": "These data points are required to be fitted in smooth curves").

The spine points and the foot points (trimlines I and II) are interpolated by C^2 cubic B-splines on the common
chord-length parameter of the spine (clamped, end tangents from the cubic through four end points; periodic for a
closed spine), whose float knots and control points become exact decimals (the shortest that read back as the same
float): exact :class:`~symgeom.bspline.BSplineCurve` objects, for the exact eq. (5) and the JSON. At the midpoint
of every interval the fitted spine point is corrected onto the spine: the distances are the measured fitting
errors, and where one exceeds the tolerance the corrected point is inserted and the curves refitted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgeom.bspline import BSplineCurve
from symgeom.errors import MarchingError
from symgeom.exact.field import exact
from symgeom.exact.vectors import cross
from symgeom.numeric.spine import Pair, correct_law
from symgeom.numeric.trace import Branch, Sample


def exact_decimal(x: float):
    """The shortest decimal string that reads back as the float x, as an exact rational.

    >>> exact_decimal(0.1), exact_decimal(1e-20)
    (1/10, 1/100000000000000000000)
    """
    x = float(x)
    if x != x or x in (float("inf"), float("-inf")):
        raise MarchingError("no-fit", f"cannot write the non-finite value {x} exactly")
    return exact(repr(x))


# -- cubic B-spline interpolation (floats) -------------------------------------------------------------------------
def _basis(knots: np.ndarray, k: int, x: float, deriv: int = 0) -> tuple[int, np.ndarray]:
    """(span index j, values of the k+1 nonzero basis functions N_{j-k..j} or their derivative) at x."""
    n = len(knots) - k - 1
    j = int(np.searchsorted(knots, x, side="right") - 1)
    j = min(max(j, k), n - 1)
    # Cox-de Boor triangle (de Boor's BSPLVB), with the derivative by differencing the order-k basis
    N = np.zeros(k + 1)
    N[0] = 1.0
    left = np.zeros(k + 1)
    right = np.zeros(k + 1)
    order = k - deriv
    for r in range(1, order + 1):
        left[r] = x - knots[j + 1 - r]
        right[r] = knots[j + r] - x
        saved = 0.0
        for s in range(r):
            den = right[s + 1] + left[r - s]
            tmp = N[s] / den if den != 0 else 0.0
            N[s] = saved + right[s + 1] * tmp
            saved = left[r - s] * tmp
        N[r] = saved
    if deriv == 0:
        return j, N
    # derivative of order 1: k * (N_{i,k-1}/(t_{i+k}-t_i) - N_{i+1,k-1}/(t_{i+k+1}-t_{i+1}))
    lower = N[:k].copy()  # order k-1 functions N_{j-k+1..j}
    D = np.zeros(k + 1)
    for s in range(k + 1):
        i = j - k + s
        a = lower[s - 1] if 1 <= s <= k else 0.0
        b = lower[s] if s < k else 0.0
        d1 = knots[i + k] - knots[i]
        d2 = knots[i + k + 1] - knots[i + 1]
        D[s] = k * ((a / d1 if d1 else 0.0) - (b / d2 if d2 else 0.0))
    return j, D


def banded_solve(rows: list[tuple[int, np.ndarray]], rhs: np.ndarray, kl: int = 3, ku: int = 3) -> np.ndarray:
    """Solve A x = rhs for a banded A given as rows (first column, values); Gaussian elimination without
    pivoting, which is stable for B-spline collocation matrices (totally positive, de Boor 1978)."""
    n = len(rows)
    w = kl + ku + 1
    ab = np.zeros((n, w))
    for r, (c0, vals) in enumerate(rows):
        for k, v in enumerate(vals):
            c = c0 + k
            off = c - r + kl
            if not 0 <= off < w or not 0 <= c < n:
                if v != 0:
                    raise ValueError("entry outside the band")
                continue
            ab[r, off] = v
    x = np.array(rhs, dtype=float, copy=True)
    for r in range(n):
        piv = ab[r, kl]
        if piv == 0:
            raise np.linalg.LinAlgError("zero pivot in the banded solve")
        for i in range(1, kl + 1):
            rr = r + i
            if rr >= n:
                break
            f = ab[rr, kl - i] / piv
            if f == 0:
                continue
            # row rr -= f * row r over columns r .. r + ku
            ab[rr, kl - i : kl - i + ku + 1] -= f * ab[r, kl : kl + ku + 1]
            x[rr] -= f * x[r]
    for r in range(n - 1, -1, -1):
        acc = x[r].copy()
        for k in range(1, ku + 1):
            if r + k < n:
                acc -= ab[r, kl + k] * x[r + k]
        x[r] = acc / ab[r, kl]
    return x


def interpolate_open(lam: np.ndarray, P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cubic interpolating B-spline (knots, control points) through P at lam, clamped, with end derivatives
    from the cubic through the first / last four points."""
    N = len(lam) - 1
    k = 3
    if N < 1:
        raise MarchingError("no-fit", "a curve needs at least two points")
    knots = np.concatenate([[lam[0]] * 4, lam[1:-1], [lam[-1]] * 4])
    m = N + 3
    rhs = np.zeros((m, P.shape[1]))
    d0 = _end_derivative(lam[:4], P[:4], 0)
    d1 = _end_derivative(lam[-4:], P[-4:], -1)
    conds = [(lam[0], 0, P[0]), (lam[0], 1, d0)] + [(lam[i], 0, P[i]) for i in range(1, N)]
    conds += [(lam[-1], 1, d1), (lam[-1], 0, P[-1])]
    rows = []
    for r, (x, der, val) in enumerate(conds):
        j, vals = _basis(knots, k, x, der)
        rows.append((j - k, vals))
        rhs[r] = val
    ctrl = banded_solve(rows, rhs)
    return knots, ctrl


def _end_derivative(lam: np.ndarray, P: np.ndarray, at: int) -> np.ndarray:
    """Derivative at lam[at] of the Lagrange interpolant through (lam, P) (up to 4 points)."""
    x0 = lam[at]
    n = len(lam)
    D = np.zeros(P.shape[1])
    for i in range(n):
        # d/dx L_i(x) at x0
        s = 0.0
        for m in range(n):
            if m == i:
                continue
            term = 1.0 / (lam[i] - lam[m])
            for q in range(n):
                if q not in (i, m):
                    term *= (x0 - lam[q]) / (lam[i] - lam[q])
            s += term
        D += s * P[i]
    return D


def interpolate_periodic(lam: np.ndarray, P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Periodic cubic interpolating B-spline through P[0..N-1] at lam[0..N-1] with period lam[N] - lam[0]
    (P[N] = P[0] is the closing point). Returns the unclamped knots (N + 7) and the N + 3 control points
    (the last three repeat the first three)."""
    N = len(lam) - 1
    k = 3
    if N < 4:
        raise MarchingError("no-fit", "a closed curve needs at least four points")
    L = lam[-1] - lam[0]
    knots = np.concatenate([lam[N - 3 : N] - L, lam, lam[1:4] + L])
    # cyclic system: at lam_r the nonzero basis functions are N_r, N_{r+1}, N_{r+2} (indices mod N); with the
    # unknowns shifted by one (x_u = d_{u+1}) it is tridiagonal and diagonally dominant, plus the two wrapped
    # corner entries U V^T (Sherman-Morrison-Woodbury)
    rows = []
    corner = []
    for r in range(N):
        j, vals = _basis(knots, k, lam[r], 0)
        band = np.zeros(3)
        for s_ in range(k + 1):
            if vals[s_] == 0:
                continue
            u = j - k + s_ - 1  # shifted unknown index
            if 0 <= u < N and abs(u - r) <= 1:
                band[u - r + 1] = vals[s_]
            else:
                corner.append((r, u % N, vals[s_]))
        rows.append((r - 1, band))
    b = P[:N]
    if not corner:
        x = banded_solve(rows, b, 1, 1)
    else:
        m = len(corner)
        U = np.zeros((N, m))
        V = np.zeros((N, m))
        for q, (r, c, v) in enumerate(corner):
            U[r, q] = v
            V[c, q] = 1.0
        Z = banded_solve(rows, np.concatenate([b, U], axis=1), 1, 1)
        y, Y = Z[:, : b.shape[1]], Z[:, b.shape[1] :]
        M = np.eye(m) + V.T @ Y
        x = y - Y @ np.linalg.solve(M, V.T @ y)
    base = np.roll(x, 1, axis=0)  # d_c = x_{c - 1}
    ctrl = np.concatenate([base, base[:3]])
    return knots, ctrl


def evaluate_spline(knots: np.ndarray, ctrl: np.ndarray, xs: np.ndarray, deriv: int = 0) -> np.ndarray:
    out = np.zeros((len(xs), ctrl.shape[1]))
    for i, x in enumerate(xs):
        j, vals = _basis(knots, 3, float(x), deriv)
        out[i] = vals @ ctrl[j - 3 : j + 1]
    return out


# -- fitted branch ------------------------------------------------------------------------------------------------
@dataclass
class FittedBranch:
    """The cubic fits of one branch: float knots and control points, and the exact B-spline curves."""

    closed: bool
    lam: np.ndarray
    knots: np.ndarray
    ctrl: dict
    """'spine', 'trim1', 'trim2' (3-D) and 'radius' (1-D) float control points."""
    samples: list[Sample]
    fit_error: dict = field(default_factory=dict)
    rounds: int = 0

    def evaluate(self, name: str, xs: Any, deriv: int = 0) -> np.ndarray:
        return evaluate_spline(self.knots, self.ctrl[name], np.asarray(xs, dtype=float), deriv)

    def frames(self, xs: Any) -> tuple:
        """(spine, trimline 1, trimline 2, trimline 1', trimline 2') at the parameters xs: what the normals of the
        eq. (5) blend need (:func:`blend_normal_angles`)."""
        return (
            *(self.evaluate(k, xs) for k in ("spine", "trim1", "trim2")),
            *(self.evaluate(k, xs, 1) for k in ("trim1", "trim2")),
        )

    @property
    def domain(self) -> tuple[float, float]:
        return float(self.lam[0]), float(self.lam[-1])

    def exact_curve(self, name: str) -> BSplineCurve:
        """The fitted curve as an exact B-spline (decimal knots and control points). An open branch has a clamped
        knot vector; a closed one is periodic (unclamped knots, exactly C^2 across the seam; ``.clamp()`` gives
        the same curve on a clamped knot vector)."""
        key = "_exact_" + name
        if key not in self.__dict__:
            ks = [exact_decimal(x) for x in self.knots]
            if self.closed:
                # make the knot vector exactly periodic: extended knots = interior ones -/+ the exact period
                n = len(self.lam) - 1
                lamx = [exact_decimal(x) for x in self.lam]
                Lx = lamx[-1] - lamx[0]
                ks = [*(x - Lx for x in lamx[n - 3 : n]), *lamx, *(x + Lx for x in lamx[1:4])]
            pts = [[exact_decimal(x) for x in row] for row in self.ctrl[name]]
            if self.closed:
                pts = pts[:-3] + pts[:3]  # the repeated control points exactly equal
            self.__dict__[key] = BSplineCurve(3, ks, pts)
        return self.__dict__[key]


def _clean(samples: list[Sample], closed: bool) -> list[Sample]:
    """Drop samples closer than 1e-6 of the typical spacing to their predecessor (a boundary point landing on
    a sample), keeping the end points."""
    if len(samples) < 3:
        return samples
    gaps = [b.lam - a.lam for a, b in zip(samples, samples[1:])]
    typical = float(np.median(gaps))
    out = [samples[0]]
    for s in samples[1:-1]:
        if s.lam - out[-1].lam > 1e-6 * typical:
            out.append(s)
    if samples[-1].lam - out[-1].lam <= 1e-3 * typical and len(out) > 1:
        out.pop()
    out.append(samples[-1])
    return out


def _arrays(samples: list[Sample]):
    pts = {
        "spine": np.array([[float(x) for x in s.a.p] for s in samples]),
        "trim1": np.array([[float(x) for x in s.a.f1.point] for s in samples]),
        "trim2": np.array([[float(x) for x in s.a.f2.point] for s in samples]),
        "radius": np.array([[float(s.radius)] for s in samples]),
    }
    lam = np.zeros(len(samples))
    for i in range(1, len(samples)):
        lam[i] = lam[i - 1] + float(np.linalg.norm(pts["spine"][i] - pts["spine"][i - 1]))
    return lam, pts


def _fit_all(samples: list[Sample], closed: bool):
    lam, pts = _arrays(samples)
    ctrl = {}
    knots = None
    for name, P in pts.items():
        if closed:
            knots, ctrl[name] = interpolate_periodic(lam, P)
        else:
            knots, ctrl[name] = interpolate_open(lam, P)
    return lam, knots, ctrl


def fit_branch(
    pair: Pair,
    law: Any,
    branch: Branch,
    tolerance: float,
    rounds: int = 8,
    point_tol: Any = None,
    angle_tolerance: float | None = None,
) -> FittedBranch:
    """Fit the branch and refine it until the midpoint errors are within ``tolerance`` and the angle between
    the blend's and the base normals along the trimlines within ``angle_tolerance`` (radians; default
    100 x tolerance), or ``rounds`` refinements pass."""
    atol = angle_tolerance if angle_tolerance is not None else 100 * tolerance
    ctx = pair.ctx
    samples = _clean(list(branch.samples), branch.closed)
    ptol = point_tol if point_tol is not None else 4 * ctx.eps * ctx.num(max(f.scale() for f in pair.faces))
    fitted = None
    for rnd in range(rounds + 1):
        lam, knots, ctrl = _fit_all(samples, branch.closed)
        fitted = FittedBranch(branch.closed, lam, knots, ctrl, samples, rounds=rnd)
        errs, inserts = _midpoint_errors(pair, law, fitted, ptol)
        fitted.fit_error = errs
        if not any(e > tolerance or ang > atol for _i, _q, e, ang in inserts) or rnd == rounds:
            break
        # refine every interval above half the tolerances, so that the refined region has a margin (inserting
        # only the failing intervals makes the error move to their neighbours, one interval per round)
        bad = [(i, q) for i, q, e, ang in inserts if e > tolerance / 2 or ang > atol / 2]
        new = list(samples)
        for i, q in sorted(bad, key=lambda x: -x[0]):
            new.insert(i + 1, q)
        samples = new
    return fitted


def _midpoint_errors(pair: Pair, law: Any, fb: FittedBranch, ptol: Any):
    """Max fitting errors at the interval midpoints; and for each interval the corrected sample and its error."""
    ctx = pair.ctx
    lam = fb.lam
    mids = (lam[:-1] + lam[1:]) / 2
    C, A, B, dA, dB = fb.frames(mids)
    e_s = e_1 = e_2 = g_1 = g_2 = 0.0
    inserts = []
    for i, x in enumerate(mids):
        near = fb.samples[i]
        q = tuple(ctx.num(float(v)) for v in C[i])
        try:
            a = pair.assign(q, near.a)
            a, R = correct_law(pair, a, law, ptol)
        except MarchingError:
            inserts.append((i, None, float("inf"), float("inf")))
            e_s = float("inf")
            continue
        es = float(np.linalg.norm(np.array([float(v) for v in a.p]) - C[i]))
        e1 = float(np.linalg.norm(np.array([float(v) for v in a.f1.point]) - A[i]))
        e2 = float(np.linalg.norm(np.array([float(v) for v in a.f2.point]) - B[i]))
        e_s, e_1, e_2 = max(e_s, es), max(e_1, e1), max(e_2, e2)
        if float(R) == 0:
            ang = (0.0, 0.0)  # the edge itself (r = 0): there is no blend surface
        else:
            ang = blend_normal_angles(A[i], B[i], C[i], dA[i], dB[i], a.n1, a.n2, float(R) if law.constant else None)
            g_1, g_2 = max(g_1, ang[0]), max(g_2, ang[1])
        tan = near.tangent
        inserts.append((i, Sample(float(x), a, R, tan), max(es, e1, e2), max(ang)))
    inserts = [x for x in inserts if x[1] is not None]
    errs = {"spine": e_s, "trimline1": e_1, "trimline2": e_2, "normal_angle1": g_1, "normal_angle2": g_2}
    return errs, inserts


def blend_normal_angles(a, b, c, da, db, n1, n2, r: float | None) -> tuple[float, float]:
    """Angles between the normal of the eq. (5) blend and the base normals n1, n2 at mu = 0 and mu = 1: the
    blend's tangents there are a'(lambda), s - a and b'(lambda), b - s, with s = c + r^2 (A + B)/(r^2 + A.B)
    the middle control point (A = a - c, B = b - c; r^2 = (|A|^2 + |B|^2)/2 for a variable radius)."""
    A, B = a - c, b - c
    r2 = r * r if r is not None else (A @ A + B @ B) / 2
    s = c + r2 * (A + B) / (r2 + A @ B)
    out = []
    for n_blend, n_base in ((cross(da, s - a), n1), (cross(db, b - s), n2)):
        m = [float(v) for v in n_base]
        c = cross(n_blend, m)
        out.append(
            math.atan2(math.sqrt(c[0] ** 2 + c[1] ** 2 + c[2] ** 2), abs(sum(x * y for x, y in zip(n_blend, m))))
        )
    return out[0], out[1]


__all__ = ["FittedBranch", "evaluate_spline", "exact_decimal", "fit_branch", "interpolate_open", "interpolate_periodic"]
