"""The two faces of an edge as exact Laguerre data for the blend spec (issue 15, item 2), and the edge's convexity
(item 3).

A face's plane, cylinder or cone is read by :func:`symgeom.cad.reading.analytic_json` (oriented by the face, so
the normal points out of the material) with the simplest rationals within ``tolerance``. Two values are then made
exactly consistent, so that the exact constructions see a true plane and a true circular cone, not a nearby
quadric with huge numbers:

* a unit vector (plane normal, cone axis) that is not exactly unit after rationalizing is replaced by the nearest
  rational unit vector found by inverse stereographic projection of the simplest rationals of its projection;
* a cone's (cos a, sin a) of the semi-angle a is the rational point ((1 - t^2) / (1 + t^2), 2 t / (1 + t^2)) of the
  unit circle with t the simplest rational within ``tolerance`` of tan(a / 2) (a Pythagorean angle such as
  asin(5/13) is read exactly, t = 1/5).

Every change is measured: ``perturbation`` is the largest change of a unit vector component or of cos a / sin a.

The side of the rolling ball (Dahl 2014, sec. 2.2): an oriented sphere (c; r) touches the oriented plane n . x = h
at c - r n, so the balls of radius R > 0 of the blend of the face-oriented surfaces have their centres on the
normals' side, outside the material: that is the fillet of a concave edge. A convex edge is rounded with both
orientations reversed (the ball inside the material).

>>> unit_rational([0.6, 0.8, 0.0], 1e-12)[0]
[3/5, 4/5, 0]
>>> pythagorean_angle(0.39479111969976155, 1e-12)[:2]
(12/13, 5/13)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from flint import fmpq

from symgeom.errors import InputError
from symgeom.exact.coerce import simplest_rational
from symgeom.exact.grammar import number_to_string

SUPPORTED = ("plane", "cylinder", "cone")
"""The face types an exactly rounded edge may have (one of the two faces a plane)."""


def _q(s: str) -> fmpq:
    from symgeom.exact.jsondata import number_from_json

    return fmpq(number_from_json(s, "face"))


def unit_rational(v: list[float], tol: float) -> tuple[list[fmpq], float]:
    """A rational unit vector near the unit vector v (exactly unit), and the largest component change: the
    simplest rationals if they are exactly unit, else inverse stereographic projection (from the pole opposite
    to v's largest component) of the simplest rationals of v's projection."""
    q = [simplest_rational(float(x), tol) for x in v]
    if sum(x * x for x in q) == 1:
        return q, max(abs(float(a) - b) for a, b in zip(q, v))
    k = max(range(3), key=lambda i: abs(v[i]))
    s = 1.0 if v[k] >= 0 else -1.0
    others = [i for i in range(3) if i != k]
    p = [simplest_rational(v[i] / (1.0 + s * v[k]), tol / 4) for i in others]
    n2 = p[0] * p[0] + p[1] * p[1]
    out = [fmpq(0)] * 3
    out[others[0]] = 2 * p[0] / (1 + n2)
    out[others[1]] = 2 * p[1] / (1 + n2)
    out[k] = (1 - n2) / (1 + n2) * int(s)
    return out, max(abs(float(a) - b) for a, b in zip(out, v))


def pythagorean_angle(a: float, tol: float) -> tuple[fmpq, fmpq, float]:
    """(cos a, sin a) as a rational point of the unit circle with t = tan(a/2) the simplest rational within
    ``tol``, and the largest change of cos or sin."""
    t = simplest_rational(math.tan(a / 2), tol)
    c, s = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
    return c, s, max(abs(float(c) - math.cos(a)), abs(float(s) - math.sin(a)))


@dataclass
class ExactFace:
    """A face read exactly: its type, its spec JSON (face-oriented: normal out of the material) and the change
    made to the doubles read."""

    kind: str
    spec: dict
    perturbation: float

    def reversed(self) -> dict:
        """The spec JSON with the opposite orientation."""
        if self.kind == "plane":
            return {
                "type": "plane",
                "normal": [number_to_string(-_q(x)) for x in self.spec["normal"]],
                "offset": number_to_string(-_q(self.spec["offset"])),
            }
        return {
            "type": self.spec["type"],
            "spheres": [[*s[:3], number_to_string(-_q(s[3]))] for s in self.spec["spheres"]],
        }


def surface_kind(face: Any) -> str:
    """ "plane", "cylinder", "cone", "sphere", "torus", "bspline", "bezier" or "other"."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface

    from symgeom.cad.reading import SURFACE_KINDS

    return SURFACE_KINDS.get(BRepAdaptor_Surface(face).GetType().name, "other")


def exact_face(face: Any, tolerance: float = 1e-12) -> ExactFace:
    """The exact, face-oriented Laguerre JSON of a plane, cylinder or cone face (see the module docstring)."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.TopAbs import TopAbs_REVERSED

    from symgeom.cad.rationals import Rationalizer
    from symgeom.cad.reading import analytic_json

    kind = surface_kind(face)
    if kind not in SUPPORTED:
        raise InputError(f"a {kind} face is not rounded exactly yet (planes, cylinders and cones are)")
    ad = BRepAdaptor_Surface(face)
    rev = face.Orientation() == TopAbs_REVERSED
    r = Rationalizer(tolerance)
    sgn = -1 if rev else 1
    if kind == "plane":
        ax3 = ad.Plane().Position()
        d, loc = ax3.Direction(), ax3.Location()
        s = sgn * (1 if ax3.Direct() else -1)
        n, pert = unit_rational([s * d.X(), s * d.Y(), s * d.Z()], tolerance)
        p = [r(loc.X()), r(loc.Y()), r(loc.Z())]
        h = sum((a * b for a, b in zip(n, p)), fmpq(0))
        spec = {"type": "plane", "normal": [number_to_string(x) for x in n], "offset": number_to_string(h)}
        return ExactFace(kind, spec, pert)
    js = analytic_json(ad, kind, rev, r, _NoDerived())
    gp = ad.Cylinder() if kind == "cylinder" else ad.Cone()
    ax3 = gp.Position()
    d = ax3.Direction()
    z, pert = unit_rational([d.X(), d.Y(), d.Z()], tolerance)
    o = [_q(x) for x in js["frame"]["location"]]
    s = sgn * (1 if ax3.Direct() else -1)
    radius = r(gp.Radius() if kind == "cylinder" else gp.RefRadius())
    if kind == "cylinder":
        r0 = r1 = -s * radius
    else:
        ca, sa, err = pythagorean_angle(gp.SemiAngle(), tolerance)
        pert = max(pert, err)
        r0, r1 = -s * radius * ca, -s * (radius * ca + sa)
    o1 = [a + b for a, b in zip(o, z)]
    spec = {
        "type": "cone",
        "spheres": [
            [*(number_to_string(x) for x in o), number_to_string(r0)],
            [*(number_to_string(x) for x in o1), number_to_string(r1)],
        ],
    }
    return ExactFace(kind, spec, pert)


class _NoDerived:
    """analytic_json's derived-value hook, unused here: the semi-angle is read by :func:`pythagorean_angle`."""

    max_error = 0.0

    def __call__(self, value_mp: Any) -> fmpq:
        return fmpq(0)


def convexity(edge: Any, face1: Any, face2: Any) -> str:
    """ "convex" (the material's angle at the edge is below 180 degrees) or "concave", at the edge's middle: with
    n1, n2 the outward normals and b1 the direction from the edge into face 1 (tangent to face 1, normal to the
    edge), convex iff b1 . n2 < 0; "tangent" when |b1 . n2| is below 1e-9."""
    import numpy as np
    from OCP.BRepAdaptor import BRepAdaptor_Curve, BRepAdaptor_Curve2d, BRepAdaptor_Surface
    from OCP.BRepLProp import BRepLProp_SLProps
    from OCP.TopAbs import TopAbs_REVERSED

    ad = BRepAdaptor_Curve(edge)
    t = 0.5 * (ad.FirstParameter() + ad.LastParameter())
    normals = []
    for f in (face1, face2):
        uv = BRepAdaptor_Curve2d(edge, f).Value(t)
        pr = BRepLProp_SLProps(BRepAdaptor_Surface(f), uv.X(), uv.Y(), 1, 1e-12)
        n = pr.Normal()
        s = -1.0 if f.Orientation() == TopAbs_REVERSED else 1.0
        normals.append(s * np.array([n.X(), n.Y(), n.Z()]))
    v = ad.DN(t, 1)
    tan = np.array([v.X(), v.Y(), v.Z()])
    # the edge's direction as face 1 uses it: OCCT's faces lie to the left of their oriented edges seen from the
    # outward normal
    sign1 = -1.0 if _orientation_in(edge, face1) == TopAbs_REVERSED else 1.0
    b1 = np.cross(normals[0], sign1 * tan)
    b1 /= np.linalg.norm(b1)
    x = float(b1 @ normals[1])
    if abs(x) < 1e-9:
        return "tangent"
    return "convex" if x < 0 else "concave"


def _orientation_in(edge: Any, face: Any) -> Any:
    from OCP.TopAbs import TopAbs_EDGE
    from OCP.TopExp import TopExp_Explorer

    ex = TopExp_Explorer(face, TopAbs_EDGE)
    while ex.More():
        if ex.Current().IsSame(edge):
            return ex.Current().Orientation()
        ex.Next()
    raise InputError("the edge is not on the face")  # pragma: no cover


__all__ = ["SUPPORTED", "ExactFace", "convexity", "exact_face", "pythagorean_angle", "surface_kind", "unit_rational"]
