"""Shared helpers of the CAD bridge tests: OCCT read-back, sampling, exact comparison, mesh checks."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import numpy as np

from symgeom.cad.measure import faces_of
from symgeom.exact.field import to_mp

GRID = [Fraction(k, 6) for k in range(7)]


def face_surface(face):
    from OCP.BRep import BRep_Tool

    return BRep_Tool.Surface_s(face)


def exact_point(S, u, v) -> np.ndarray:
    """The exact point S(u, v) as 30-digit mpmath values (for differences far below 1e-15)."""
    with mpmath.workdps(30):
        return [to_mp(x, 30) for x in S(f"{u.numerator}/{u.denominator}", f"{v.numerator}/{v.denominator}")]


def _fraction(x) -> Fraction:
    if isinstance(x, float):
        return Fraction(x)
    if hasattr(x, "p") and hasattr(x, "q"):
        return Fraction(int(x.p), int(x.q))
    return Fraction(x)


def distance(p, e) -> float:
    """|p - e| for doubles p and 30-digit e, computed at 30 digits."""
    with mpmath.workdps(30):
        return float(mpmath.sqrt(sum((mpmath.mpf(x) - y) ** 2 for x, y in zip(p, e))))


def max_deviation(occ_surface, S, grid=GRID, domain=((0, 1), (0, 1))) -> float:
    """max |OCCT point - exact point| on a grid of (u, v) (exact parameters, as doubles for OCCT)."""
    (a, b), (c, d) = [[_fraction(x) for x in r] for r in domain]
    worst = 0.0
    for s in grid:
        for t in grid:
            u, v = a + (b - a) * s, c + (d - c) * t
            p = occ_surface.Value(float(u), float(v))
            worst = max(worst, distance((p.X(), p.Y(), p.Z()), exact_point(S, u, v)))
    return worst


def best_match_deviation(shape, patches, grid=GRID) -> tuple[float, list[int]]:
    """For every face read back, the exact patch it came from (the best at the middle point), and the largest
    deviation over all faces."""
    worst, match = 0.0, []
    for f in faces_of(shape):
        srf = face_surface(f)
        u0, u1, v0, v1 = srf.Bounds()
        mid = [(u0 + u1) / 2, (v0 + v1) / 2]
        p = srf.Value(*mid)
        dists = []
        for S in patches:
            dists.append(distance((p.X(), p.Y(), p.Z()), exact_point(S, Fraction(1, 2), Fraction(1, 2))))
        k = int(np.argmin(dists))
        match.append(k)
        worst = max(worst, max_deviation(srf, patches[k], grid, ((u0, u1), (v0, v1))))
    return worst, match


def edge_use(triangles: np.ndarray) -> dict:
    """Directed edge -> count: an oriented manifold mesh uses each directed edge at most once."""
    use: dict = {}
    for a, b, c in triangles.tolist():
        for e in ((a, b), (b, c), (c, a)):
            use[e] = use.get(e, 0) + 1
    return use


def check_mesh(points: np.ndarray, triangles: np.ndarray) -> dict:
    """Degenerate triangles and orientation: returns counts (the caller asserts)."""
    p = points.astype(np.float64)
    a, b, c = p[triangles[:, 0]], p[triangles[:, 1]], p[triangles[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    use = edge_use(triangles)
    repeated = sum(1 for n in use.values() if n > 1)
    undirected: dict = {}
    for a_, b_ in use:
        k = (min(a_, b_), max(a_, b_))
        undirected[k] = undirected.get(k, 0) + 1
    boundary = sum(1 for n in undirected.values() if n == 1)
    return {
        "triangles": len(triangles),
        "min_area": float(area.min()),
        "same_direction_edges": repeated,
        "boundary_edges": boundary,
    }


def read_stl(path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Binary STL -> (unique points, triangles, stored normals)."""
    data = open(path, "rb").read()
    n = int.from_bytes(data[80:84], "little")
    assert len(data) == 84 + 50 * n
    rec = np.frombuffer(data[84:], dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")], count=n)
    verts = rec["v"].reshape(-1, 3)
    uniq, inv = np.unique(verts, axis=0, return_inverse=True)
    return uniq, inv.reshape(-1, 3), rec["n"]
