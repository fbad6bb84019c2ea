"""The marching algorithm end to end: starting point on the edge, Algorithm Spine, tracing in both directions,
and (optionally) every further component of the edge. The radius is a constant ("1/2"), a law ("arc-length:1",
r = 1/theta) or 0 (the intersection curve, SSI):

>>> from symgeom.laguerre import OrientedPlane, SphereSurface
>>> plane = face_from(OrientedPlane((0, 0, 1), 0), bounds=((-2, -2, -2), (2, 2, 2)))
>>> result = march(plane, face_from(SphereSurface((0, 0, 0, -1))), 0)          # plane z = 0 and the unit sphere
>>> result.branches[0].closed, max(abs(x * x + y * y - 1) + abs(z) for x, y, z in result.points()) < 1e-12
(True, True)

The faces are :class:`~symgeom.numeric.faces.Face` objects (:func:`face_from` builds them from Laguerre
quadrics and Bezier / B-spline surfaces). The result holds the traced branches; :mod:`symgeom.numeric.fit` and
:mod:`symgeom.numeric.blend` turn them into exact rational curves and the blend surface, and
:mod:`symgeom.numeric.residuals` measures them.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

from symgeom.bezier import BezierSurface
from symgeom.bspline import BSplineSurface
from symgeom.errors import InputError, MarchingError
from symgeom.laguerre.surfaces import NaturalQuadric
from symgeom.numeric.context import FLOAT, context_for, dist, smallest_tolerance, to_floats, vec
from symgeom.numeric.edge import edge_points
from symgeom.numeric.faces import Face
from symgeom.numeric.parametric import ParametricFace
from symgeom.numeric.quadrics import quadric_face
from symgeom.numeric.radius import RadiusLaw, as_law
from symgeom.numeric.spine import Pair, spine_from_edge
from symgeom.numeric.trace import Branch, MarchOptions, point_tolerance, trace_branch


def face_from(obj: Any, orientation: int = 1, bounds: tuple | None = None, label: str | None = None) -> Face:
    """A face from a Laguerre quadric (with optional bounds) or a Bezier / B-spline surface (orientation +-1)."""
    if isinstance(obj, Face):
        return obj
    if isinstance(obj, NaturalQuadric):
        return quadric_face(obj, bounds, label)
    if isinstance(obj, (BezierSurface, BSplineSurface)):
        return ParametricFace(obj, orientation, label)
    raise InputError(f"not a surface: {type(obj).__name__} (give a plane, sphere, cone, cylinder or surface)")


@dataclass
class MarchResult:
    faces: tuple[Face, Face]
    law: RadiusLaw
    ctx: Any
    options: MarchOptions
    branches: list[Branch]
    edge_candidates: int
    seconds: float
    notes: list[str] = field(default_factory=list)
    failures: list[dict] = field(default_factory=list)
    """Components (with components='all') whose march failed: edge point and the MarchingError as JSON."""

    @property
    def samples(self):
        return [s for b in self.branches for s in b.samples]

    def points(self) -> list[list[float]]:
        return [to_floats(s.a.p) for s in self.samples]


def march(
    face1: Any,
    face2: Any,
    radius: Any,
    *,
    tolerance: float = 1e-8,
    precision: Any = None,
    start: Any = None,
    components: str = "first",
    angle_tolerance: float | None = None,
    options: MarchOptions | None = None,
    progress: Any = None,
) -> MarchResult:
    """March the rolling-ball spine of the two faces for a radius or radius law (``radius=0``: the edge) from the
    edge point nearest ``start`` (default: the first found), for the ``"first"`` or ``"all"`` ``components`` the grid
    search meets, in ``"float"`` or mpmath ``precision`` (digits); ``angle_tolerance`` (radians, default 100 x
    tolerance), the target angle between the fitted blend's and the base normals, also bounds the step."""
    t0 = time.perf_counter()
    f1, f2 = face_from(face1), face_from(face2)
    law = as_law(radius)
    opts = options or MarchOptions(tolerance=float(tolerance))
    if options is not None and tolerance != 1e-8:
        opts.tolerance = float(tolerance)
    ctx = context_for(precision)
    lo = smallest_tolerance(ctx)
    if angle_tolerance is not None:
        if not lo <= angle_tolerance <= 1:
            raise InputError(
                f"the angle tolerance must be from {lo:g} to 1 radian at this precision, got {angle_tolerance:g}"
            )
        opts.angle_tolerance = float(angle_tolerance)
    if not lo <= opts.tolerance <= 1:
        raise InputError(
            f"the tolerance must be from {lo:g} to 1 at this precision ({ctx.name}), got {opts.tolerance:g}; "
            "smaller tolerances need more digits (precision)"
        )
    if components not in ("first", "all"):
        raise InputError("components must be 'first' or 'all'")
    pair = Pair(f1, f2, ctx)
    edges = edge_points(pair, opts.edge_grid)
    if start is not None:
        target = vec(FLOAT, start)
        edges.sort(key=lambda a: float(dist(FLOAT, tuple(float(x) for x in a.p), target)))
    branches: list[Branch] = []
    tol = ctx.num(max(opts.tolerance, 1e-14))
    failures: list[dict] = []
    first_error: MarchingError | None = None
    for e in edges:
        if branches and _near_trimlines(e, branches):
            continue
        if any(polyline_distance(e.p, [f["edge_point"]]) < 1e-9 for f in failures):
            continue
        try:
            path: list = []
            first, R = spine_from_edge(pair, e, law, tol, point_tol=point_tolerance(opts, ctx, f1, f2), trace=path)
            if branches and _near_spines(first, branches):
                continue
            br = trace_branch(pair, law, first, R, opts, progress)
        except MarchingError as err:
            if components == "first":
                raise
            first_error = first_error or err
            failures.append({"edge_point": to_floats(e.p), **err.to_json()})
            if len(failures) >= 4:
                break
            continue
        br.edge_point = to_floats(e.p)
        br.spine_path = path
        branches.append(br)
        if components == "first":
            break
    if not branches:
        if first_error is not None:
            raise first_error
        raise MarchingError("no-start", "no edge point led to a spine")
    return MarchResult((f1, f2), law, ctx, opts, branches, len(edges), time.perf_counter() - t0, failures=failures)


def polyline_distance(q: Any, pts: Any) -> float:
    """The distance from q to the polyline through pts (an (N, 3) array)."""
    import numpy as np

    P = np.asarray(pts, dtype=float)
    q = np.asarray([float(x) for x in q])
    if len(P) == 1:
        return float(np.linalg.norm(P[0] - q))
    a, b = P[:-1], P[1:]
    ab = b - a
    L2 = np.maximum((ab * ab).sum(axis=1), 1e-300)
    t = np.clip(((q - a) * ab).sum(axis=1) / L2, 0, 1)
    return float(np.min(np.linalg.norm(a + t[:, None] * ab - q, axis=1)))


def _near_trimlines(edge, branches: list[Branch]) -> bool:
    """Is this edge point obviously accounted for by a traced branch: closer to one of its trimlines than the
    range distance r tan(theta/2) (the distance from the edge to the contact points)?"""
    import math

    for br in branches:
        rmax = max(float(s.radius) * math.tan(min(float(s.a.theta(FLOAT)), 3.0) / 2) for s in br.samples)
        for k in (0, 1):
            pts = [[float(x) for x in (s.a.f1.point if k == 0 else s.a.f2.point)] for s in br.samples]
            if polyline_distance(edge.p, pts) <= 1.5 * rmax + 1e-9:
                return True
    return False


def _near_spines(first, branches: list[Branch]) -> bool:
    """Does the spine point found from a new edge point lie on an already traced spine?"""
    for br in branches:
        pts = [[float(x) for x in s.a.p] for s in br.samples]
        seg = max((sum((a - b) ** 2 for a, b in zip(p, q)) ** 0.5 for p, q in zip(pts, pts[1:])), default=0.0)
        if polyline_distance(first.p, pts) <= 0.05 * seg + 1e-9:
            return True
    return False


__all__ = ["MarchResult", "face_from", "march"]
