"""The rolling-ball condition measured on OCCT faces: the ball-centre error of a blend face (its own, or one read
back from a file symgeom wrote), the same code for OCCT's fillets and symgeom's exported surfaces (issue 14,
items 7 and 8).

For a face and the two original surfaces S_i of a blend of radius R: max over a grid of the face's UV bounds of
``| dist(P + R n, S_i) - R |``, n the unit face normal on the side of the ball centre, distances to planes, cones
and cylinders in closed form (:class:`Analytic`).

>>> S = Analytic.from_json({"type": "plane", "normal": ["0", "0", "1"], "offset": "1/2"})
>>> float(S.distance(np.array([[0.0, 0.0, 2.0]]))[0])
1.5
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgeom.exact.doubles import nearest_double
from symgeom.exact.jsondata import number_from_json

GRID = 21


def _double(x: Any, where: str) -> float:
    return nearest_double(number_from_json(x, where), where)


@dataclass
class Analytic:
    """A plane, cone or cylinder of a blend spec (its Laguerre JSON) in doubles, for distances: ``kind`` plane
    (normal, h), cone (apex, unit axis e, sin and cos of the half-angle) or cylinder (point, unit axis e, radius);
    ``c0``, ``r0``, ``k``: the first sphere and the radius change per unit of axial position."""

    kind: str
    data: dict = field(default_factory=dict)

    @classmethod
    def from_json(cls, d: dict) -> Analytic:
        if d["type"] == "plane":
            n = np.array([_double(x, f"/normal/{i}") for i, x in enumerate(d["normal"])])
            return cls("plane", {"normal": n, "h": _double(d["offset"], "/offset")})
        (c0, r0), (c1, r1) = (
            (np.array([_double(x, f"/spheres/{k}/{i}") for i, x in enumerate(s[:3])]), _double(s[3], f"/spheres/{k}/3"))
            for k, s in enumerate(d["spheres"])
        )
        L = float(np.linalg.norm(c1 - c0))
        e = (c1 - c0) / L
        k = (r1 - r0) / L
        if k == 0:
            return cls("cylinder", {"point": c0, "axis": e, "radius": abs(r0), "c0": c0, "r0": r0, "k": 0.0})
        apex = c0 - (r0 / k) * e
        return cls(
            "cone",
            {"apex": apex, "axis": e, "sin": abs(k), "cos": math.sqrt(1 - k * k), "c0": c0, "r0": r0, "k": k},
        )

    def axial_frame(self, s: float) -> tuple[np.ndarray, float]:
        """The axis point at axial position s (from the first sphere) and the surface's radius there."""
        c = self.data["c0"] + s * self.data["axis"]
        r = abs(self.data["r0"] + self.data["k"] * s)
        return c, (r if self.kind == "cylinder" else r / self.data["cos"])

    def distance(self, pts: np.ndarray) -> np.ndarray:
        """Unsigned distance of points (..., 3) from the surface (both nappes of a cone)."""
        d = self.data
        if self.kind == "plane":
            return np.abs(pts @ d["normal"] - d["h"])
        base = d["point"] if self.kind == "cylinder" else d["apex"]
        x = pts - base
        a = x @ d["axis"]
        rho = np.linalg.norm(x - a[..., None] * d["axis"], axis=-1)
        if self.kind == "cylinder":
            return np.abs(rho - d["radius"])
        out = None
        for g in ((d["cos"], d["sin"]), (-d["cos"], d["sin"])):
            t = a * g[0] + rho * g[1]
            line = np.abs(a * g[1] - rho * g[0])
            dist = np.where(t >= 0, line, np.hypot(a, rho))
            out = dist if out is None else np.minimum(out, dist)
        return out


# ----------------------------------------------------------------------------------------------------------------
# the measure, the same for OCCT's fillet faces and symgeom's faces read back


@dataclass
class FaceError:
    """The ball-centre error of one face: ``max_error`` over the grid points with a defined normal, how many
    points had none, at how many the ball was on the side opposite to the face's orientation (``flipped``)."""

    max_error: float
    points: int
    undefined: int
    flipped: int
    surface_type: str
    poles: tuple | None
    centres: np.ndarray | None = None
    """The ball centres P + R n (n on the ball's side), one per point with a normal."""


def face_distance(face: Any, S: Analytic, grid: int = 9) -> float:
    """The largest distance from a ``grid`` x ``grid`` sample of the face's UV bounds to the surface ``S`` (is the
    face on S, as read?)."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.BRepTools import BRepTools

    u0, u1, v0, v1 = BRepTools.UVBounds_s(face)
    ad = BRepAdaptor_Surface(face)
    pts = []
    for u in np.linspace(u0, u1, grid):
        for v in np.linspace(v0, v1, grid):
            p = ad.Value(float(u), float(v))
            pts.append((p.X(), p.Y(), p.Z()))
    return float(np.max(S.distance(np.array(pts))))


def face_description(face: Any) -> tuple[str, tuple | None]:
    """OCCT's type of the face's surface, and (degree u, degree v, poles u, poles v) for Bezier/B-spline."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.GeomAbs import GeomAbs_SurfaceType as T

    ad = BRepAdaptor_Surface(face)
    t = ad.GetType()
    name = str(t).rsplit(".", 1)[-1].replace("GeomAbs_", "")
    if t in (T.GeomAbs_BSplineSurface, T.GeomAbs_BezierSurface):
        return name, (ad.UDegree(), ad.VDegree(), ad.NbUPoles(), ad.NbVPoles())
    return name, None


def ball_centre_error(face: Any, surfaces: list[Analytic], R: float, grid: int = GRID) -> FaceError:
    """max over a grid x grid sample of the face's UV bounds of | dist(P + R n, S_i) - R | over the surfaces S_i,
    n the unit face normal (face orientation applied) oriented towards the ball centre: the face's side (the one
    with the smaller error at most points), and at a point the other side where it has at most half the error (a
    blend through a touching point of the surfaces turns its normal over there); ``flipped`` counts the points
    where the side taken is against the face's orientation."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.BRepLProp import BRepLProp_SLProps
    from OCP.BRepTools import BRepTools
    from OCP.TopAbs import TopAbs_REVERSED

    umin, umax, vmin, vmax = BRepTools.UVBounds_s(face)
    ad = BRepAdaptor_Surface(face)
    props = BRepLProp_SLProps(ad, 1, 1e-12)
    sgn = -1.0 if face.Orientation() == TopAbs_REVERSED else 1.0
    P, N = [], []
    undefined = 0
    for u in np.linspace(umin, umax, grid):
        for v in np.linspace(vmin, vmax, grid):
            props.SetParameters(float(u), float(v))
            if not props.IsNormalDefined():
                undefined += 1
                continue
            p, n = props.Value(), props.Normal()
            P.append((p.X(), p.Y(), p.Z()))
            N.append((sgn * n.X(), sgn * n.Y(), sgn * n.Z()))
    kind, poles = face_description(face)
    if not P:
        return FaceError(math.inf, 0, undefined, 0, kind, poles)
    P, N = np.array(P), np.array(N)
    per_sign = []
    for s in (1.0, -1.0):
        centres = P + s * R * N
        per_sign.append(np.max([np.abs(S.distance(centres) - R) for S in surfaces], axis=0))
    # the face's side: the one giving the smaller error at most points; a point takes the other side only where it
    # is a clear win (at most half the error), so ties (a contact where both balls fit) keep the face's side
    major = 0 if np.sum(per_sign[1] < per_sign[0]) <= len(P) / 2 else 1
    switch = per_sign[1 - major] < 0.5 * per_sign[major]
    side = np.where(switch, 1 - major, major)
    err = np.where(side == 1, per_sign[1], per_sign[0])
    centres = P + np.where(side == 1, -1.0, 1.0)[:, None] * R * N
    return FaceError(float(np.max(err)), len(P), undefined, int(np.sum(side == 1)), kind, poles, centres)


def faces_of(shape: Any) -> list:
    """The faces of a shape (:func:`symgeom.cad.shape.subshapes`)."""
    from symgeom.cad.shape import subshapes

    return subshapes(shape, "face")


def centres_inside(solid: Any, centres: np.ndarray, every: int = 4) -> tuple[int, int]:
    """How many of the ball centres (every ``every``-th) lie inside or on the solid, of how many classified
    (``BRepClass3d_SolidClassifier``): 0 when the balls roll outside the fused solid, as OCCT's fillet does."""
    from OCP.BRepClass3d import BRepClass3d_SolidClassifier
    from OCP.gp import gp_Pnt
    from OCP.TopAbs import TopAbs_OUT

    cls = BRepClass3d_SolidClassifier(solid)
    pts = centres[::every]
    bad = 0
    for c in pts:
        cls.Perform(gp_Pnt(*(float(x) for x in c)), 1e-7)
        bad += cls.State() != TopAbs_OUT
    return bad, len(pts)


def measure_faces(faces: list, surfaces: list[Analytic], R: float, grid: int = GRID, solid: Any = None) -> dict:
    """The errors of a list of faces: the worst, per face, and a summary of the faces' surface types; with
    ``solid``, how many ball centres are not outside it (the ball must roll outside the fused solid)."""
    errs = [ball_centre_error(f, surfaces, R, grid) for f in faces]
    side = None
    if solid is not None:
        counts = [centres_inside(solid, e.centres) for e in errs if e.centres is not None]
        side = {"inside": sum(c[0] for c in counts), "classified": sum(c[1] for c in counts)}
    types: dict[str, int] = {}
    for e in errs:
        key = (
            e.surface_type
            if e.poles is None
            else f"{e.surface_type} ({e.poles[0]},{e.poles[1]}) {e.poles[2]}x{e.poles[3]}"
        )
        types[key] = types.get(key, 0) + 1
    return {
        "max_error": max((e.max_error for e in errs), default=math.inf),
        "faces": len(errs),
        "points": sum(e.points for e in errs),
        "undefined_normals": sum(e.undefined for e in errs),
        "flipped_points": sum(e.flipped for e in errs),
        "centres_not_outside_solid": side,
        "types": types,
    }


__all__ = [
    "GRID",
    "Analytic",
    "FaceError",
    "ball_centre_error",
    "centres_inside",
    "face_distance",
    "faces_of",
    "measure_faces",
]
