"""Unrolling a ruled piece into a flat pattern by a triangle strip (Elber 1992, sec. 5.3.1, Fig. 5.12).

Both rails C1(u), C2(u) of the piece get the *identical* refinement (the same parameters u_0 < ... < u_n, refined
until the chords of both stay within ``chord`` of the rails, measured at three interior points per chord); each
pair of corresponding chords spans a quad a_k b_k b_{k+1} a_{k+1} of the ruled piece (a_k = C1(u_k),
b_k = C2(u_k): the rulings are straight), cut along its shorter diagonal into two triangles that are laid out
one after the other with their 3-D edge lengths. Floats only: edge lengths are square roots.

The layout distortion is the largest relative change |L_flat - L| / L, over every quad, of its four edges, both
diagonals and the segments joining the points at 1/4, 1/2 and 3/4 of consecutive rulings, between the ruled piece
and its flat image. The triangles keep their own lengths (to rounding), so the distortion is carried by the other
diagonal and the cross segments: about 1e-15 for a developable piece whose quads are planar (a cone), small and
shrinking with the chords for any developable piece, and of first order for a twisted (non-developable) one.

>>> from symgeom.bspline import BSplineCurve
>>> C1 = BSplineCurve(2, [0, 0, 0, 1, 1, 1], [[1, 0, 0], [1, 1, 0], [0, 1, 0]])
>>> C2 = BSplineCurve(2, [0, 0, 0, 1, 1, 1], [[2, 0, 1], [2, 2, 1], [0, 2, 1]])  # a cone piece
>>> F = unroll(C1, C2, chord="1/100")
>>> F.distortion < 1e-9, len(F.params) > 4
(True, True)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from flint import fmpq

from symgeom.bspline import BSplineCurve
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.coerce import to_rational

MAX_SEGMENTS = 4096
"""Most chords per rail."""
CROSS = (0.25, 0.5, 0.75)
"""Fractions along the rulings where the cross segments of the distortion measure start and end."""


@dataclass(frozen=True)
class FlatPiece:
    """The flat image of a ruled piece: ``params`` (exact u_k), the 3-D rail points ``rail1_3d``, ``rail2_3d``
    (n + 1, 3), their flat images ``rail1``, ``rail2`` (n + 1, 2), the diagonal used per quad (0: a_k b_{k+1},
    1: b_k a_{k+1}), the measured ``distortion`` and the length it comes from, and the measured chord error."""

    params: list[fmpq]
    rail1_3d: np.ndarray
    rail2_3d: np.ndarray
    rail1: np.ndarray
    rail2: np.ndarray
    diagonals: list[int]
    distortion: float
    worst: str
    chord_error: float

    def outline(self) -> np.ndarray:
        """The closed cutting outline: rail 1 forward, then rail 2 backward (first point not repeated)."""
        return np.vstack([self.rail1, self.rail2[::-1]])

    def size(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the flat piece."""
        o = self.outline()
        return float(o[:, 0].min()), float(o[:, 1].min()), float(o[:, 0].max()), float(o[:, 1].max())


def _chord_errors(r1: BSplineCurve, r2: BSplineCurve, ts: list[fmpq]) -> np.ndarray:
    """Per interval [t_k, t_k+1], the largest distance of either rail from its chord at 1/4, 1/2, 3/4."""
    t = np.array([float(x) for x in ts])
    a, b = t[:-1], t[1:]
    errs = np.zeros(len(a))
    for C in (r1, r2):
        ends = C.evaluate(t)
        for f in CROSS:
            mid = C.evaluate(a + f * (b - a))
            line = ends[:-1] + f * (ends[1:] - ends[:-1])
            errs = np.maximum(errs, np.linalg.norm(mid - line, axis=1))
    return errs


def rail_parameters(
    rail1: BSplineCurve, rail2: BSplineCurve, chord: Any, max_segments: int = MAX_SEGMENTS
) -> tuple[list[fmpq], float]:
    """The identical refinement of both rails: the knot breakpoints, each span cut in degree + 1 equal parts,
    then every chord whose measured error exceeds ``chord`` bisected (exact midpoints) until none does or
    ``max_segments`` is reached; returns (parameters, the largest measured chord error)."""
    tol = float(to_rational(chord, "--chord"))
    if rail1.knots.domain != rail2.knots.domain:
        raise InputError("the rails need a common domain")
    bps = sorted(set(rail1.knots.breakpoints()) | set(rail2.knots.breakpoints()))
    k = max(rail1.degree, rail2.degree)
    ts: list[fmpq] = []
    for a, b in zip(bps, bps[1:]):
        ts += [a + (b - a) * fmpq(i, k + 1) for i in range(k + 1)]
    ts.append(bps[-1])
    if len(ts) - 1 > max_segments:
        raise InputError(
            f"--max-segments: the rails have {len(ts) - 1} knot spans x (degree + 1), more than {max_segments}"
        )
    while True:
        errs = _chord_errors(rail1, rail2, ts)
        bad = [i for i in np.argsort(-errs) if errs[i] > tol]
        room = max_segments - (len(ts) - 1)
        if not bad or room <= 0:
            return ts, float(errs.max()) if len(errs) else 0.0
        cut = set(int(i) for i in bad[:room])
        new = []
        for i in range(len(ts) - 1):
            new.append(ts[i])
            if i in cut:
                new.append((ts[i] + ts[i + 1]) / 2)
        new.append(ts[-1])
        ts = new


def _place(p: np.ndarray, q: np.ndarray, dp: float, dq: float, away: np.ndarray | None) -> np.ndarray:
    """The point at distances dp from p and dq from q, on the other side of the line pq from ``away`` (or on the
    right of p -> q, i.e. forward along +x for the first triangle)."""
    e = q - p
    d = float(np.hypot(*e))
    if d == 0.0:
        raise DegenerateConfigurationError("layout: a ruling or diagonal of the piece has length 0 (the rails meet)")
    e = e / d
    x = (dp * dp - dq * dq + d * d) / (2 * d)
    h = np.sqrt(max(dp * dp - x * x, 0.0))
    perp = np.array([e[1], -e[0]])  # right of p -> q
    if away is not None:
        side = float(np.dot(away - p, perp))
        if side > 0:
            perp = -perp
    return p + x * e + h * perp


def unroll(
    rail1: BSplineCurve, rail2: BSplineCurve, chord: Any = "1/100", max_segments: int = MAX_SEGMENTS
) -> FlatPiece:
    """The flat image of the ruled piece between ``rail1`` and ``rail2`` (module docstring)."""
    ts, cerr = rail_parameters(rail1, rail2, chord, max_segments)
    t = np.array([float(x) for x in ts])
    A, B = rail1.evaluate(t), rail2.evaluate(t)
    n = len(ts) - 1
    fa, fb = np.zeros((n + 1, 2)), np.zeros((n + 1, 2))
    scale = max(float(np.ptp(np.vstack([A, B]), axis=0).max()), 1e-300)
    rulings = np.linalg.norm(B - A, axis=1)
    tiny = rulings <= 1e-12 * scale
    if tiny[1:-1].any():
        k = int(np.flatnonzero(tiny[1:-1])[0]) + 1
        raise DegenerateConfigurationError(
            f"layout: the rails of a piece meet at the interior parameter {ts[k]} (a ruling of length 0); "
            "split the surface there or lay it out in the other --direction"
        )
    if tiny[0] and tiny[-1] and n == 1:
        raise DegenerateConfigurationError("layout: the rails of a piece meet at both ends of one chord")
    diags = []
    start = 0
    if tiny[0]:  # the rails start at one point (a pole): the first quad is the triangle (p, a_1, b_1)
        fa[1] = (float(np.linalg.norm(A[1] - A[0])), 0.0)
        fb[1] = _place(fa[0], fa[1], float(np.linalg.norm(B[1] - A[0])), float(rulings[1]), np.array([0.0, -1.0]))
        diags.append(0)
        start = 1
    else:
        fb[0] = (0.0, float(rulings[0]))
    prev = None if start == 0 else fa[0]  # a flat vertex behind the current ruling
    for k in range(start, n):
        a0, b0, a1, b1 = A[k], B[k], A[k + 1], B[k + 1]
        d0, d1 = np.linalg.norm(b1 - a0), np.linalg.norm(a1 - b0)
        if d0 <= d1:  # triangles (a0, b0, b1) and (a0, b1, a1)
            fb[k + 1] = _place(fa[k], fb[k], float(d0), float(np.linalg.norm(b1 - b0)), prev)
            fa[k + 1] = _place(fa[k], fb[k + 1], float(np.linalg.norm(a1 - a0)), float(np.linalg.norm(a1 - b1)), fb[k])
            diags.append(0)
        else:  # triangles (a0, b0, a1) and (b0, a1, b1)
            fa[k + 1] = _place(fa[k], fb[k], float(np.linalg.norm(a1 - a0)), float(d1), prev)
            fb[k + 1] = _place(fb[k], fa[k + 1], float(np.linalg.norm(b1 - b0)), float(np.linalg.norm(b1 - a1)), fa[k])
            diags.append(1)
        prev = (fa[k] + fb[k]) / 2
    dist, worst = distortion(A, B, fa, fb)
    return FlatPiece(ts, A, B, fa, fb, diags, dist, worst, cerr)


def distortion(A: np.ndarray, B: np.ndarray, fa: np.ndarray, fb: np.ndarray) -> tuple[float, str]:
    """The largest relative length change between the ruled piece (rails ``A``, ``B`` in 3-D) and its flat image
    (``fa``, ``fb``) over the lengths of the module docstring, and which length it is."""
    scale = max(float(np.ptp(np.vstack([A, B]), axis=0).max()), 1e-300)
    best, where = 0.0, "none"

    def seg3(p, q):
        return np.linalg.norm(q - p, axis=1)

    pairs = {
        "rail 1 chord": (A[:-1], A[1:], fa[:-1], fa[1:]),
        "rail 2 chord": (B[:-1], B[1:], fb[:-1], fb[1:]),
        "ruling": (A, B, fa, fb),
        "diagonal a_k b_k+1": (A[:-1], B[1:], fa[:-1], fb[1:]),
        "diagonal b_k a_k+1": (B[:-1], A[1:], fb[:-1], fa[1:]),
    }
    for f in CROSS:
        p3, p2 = A + f * (B - A), fa + f * (fb - fa)
        pairs[f"cross segment at {f}"] = (p3[:-1], p3[1:], p2[:-1], p2[1:])
    for name, (p3, q3, p2, q2) in pairs.items():
        L3, L2 = seg3(p3, q3), seg3(p2, q2)
        ok = L3 > 1e-12 * scale
        if not ok.any():
            continue
        rel = np.abs(L2[ok] - L3[ok]) / L3[ok]
        i = int(np.argmax(rel))
        if rel[i] > best:
            best, where = float(rel[i]), f"{name} {int(np.flatnonzero(ok)[i])}"
    return best, where


__all__ = ["CROSS", "FlatPiece", "distortion", "rail_parameters", "unroll"]
