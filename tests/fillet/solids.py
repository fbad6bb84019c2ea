"""The test solids of issue 15 (item 9), built with OCCT in the test itself and written as STEP.

* :func:`box_with_cone`: a 10 x 10 x 5 box with a cone through its top face, upright or with its axis tilted
  (``tilt`` degrees about the x axis). ``hole=True`` (default) cuts a conical hole through the box: the rings
  where the cone meets the top and bottom faces are convex plane/cone edges. ``hole=False`` fuses a truncated
  cone that rises through the top face: that ring is concave.
* :func:`box_with_cylinder`: the same box with a cylindrical hole (convex plane/cylinder rings).
* :func:`box_with_boss`: the box with a cylindrical boss fused on top; the ring where they meet is concave.
* :func:`box`: the plain box (12 convex plane/plane edges).

Every builder returns a ``TopoDS_Shape``; :func:`write_step` writes one with symgeom's STEP writer (millimetres)
and :func:`write_all` writes them all to a folder. Ring edges are found by :func:`ring_edges` (closed edges that
are not seams, with the height of their middle point), so tests need not hard-code OCCT's numbering.

>>> shape = box_with_cone()
>>> shape.IsNull()
False
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

SIZE = (10.0, 10.0, 5.0)
CENTRE = (5.0, 5.0)


def box() -> Any:
    """The box [0, 10] x [0, 10] x [0, 5]."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox

    return BRepPrimAPI_MakeBox(*SIZE).Shape()


def _axis(tilt: float, z: float) -> Any:
    """The axis through (5, 5, 5) (the centre of the top face), tilted by ``tilt`` degrees about the x axis,
    placed at the point of height ``z`` on it."""
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    t = math.radians(tilt)
    d = (0.0, -math.sin(t), math.cos(t))
    s = (z - SIZE[2]) / d[2]
    p = gp_Pnt(CENTRE[0] + s * d[0], CENTRE[1] + s * d[1], SIZE[2] + s * d[2])
    return gp_Ax2(p, gp_Dir(*d))


def _boolean(a: Any, b: Any, cut: bool) -> Any:
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut, BRepAlgoAPI_Fuse

    op = BRepAlgoAPI_Cut(a, b) if cut else BRepAlgoAPI_Fuse(a, b)
    if not op.IsDone():
        raise RuntimeError("OCCT boolean failed")
    if not cut:
        op.SimplifyResult()
    return _only_solid(op.Shape())


def _only_solid(shape: Any) -> Any:
    """The one solid of a boolean's result (OCCT returns a compound holding it)."""
    from symgeom.cad.shape import subshapes

    solids = subshapes(shape, "solid")
    if len(solids) != 1:
        raise RuntimeError(f"OCCT boolean gave {len(solids)} solids")
    return solids[0]


def box_with_cone(tilt: float = 0.0, hole: bool = True) -> Any:
    """The box with a cone through its top face (see the module docstring). The hole's cone has radius 1.5 at
    height -1 and 3 at height 6 (measured along the axis from the plane of the box's top); the fused cone has
    radius 3 at height 2 and 1 at height 8."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCone

    if hole:
        z0, r0, r1, h = -1.0, 1.5, 3.0, 7.0
    else:
        z0, r0, r1, h = 2.0, 3.0, 1.0, 6.0
    cone = BRepPrimAPI_MakeCone(_axis(tilt, z0), r0, r1, h).Shape()
    return _boolean(box(), cone, hole)


def box_with_cylinder(radius: float = 2.0) -> Any:
    """The box with a cylindrical hole of ``radius`` along the vertical axis through its centre."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder

    cyl = BRepPrimAPI_MakeCylinder(_axis(0.0, -1.0), radius, 7.0).Shape()
    return _boolean(box(), cyl, True)


def box_with_boss(radius: float = 2.0) -> Any:
    """The box with a cylindrical boss of ``radius`` fused on its top face (from height 2 to 8): the ring at
    height 5 is concave, the ring at height 8 convex."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder

    cyl = BRepPrimAPI_MakeCylinder(_axis(0.0, 2.0), radius, 6.0).Shape()
    return _boolean(box(), cyl, False)


SOLIDS = {
    "box": box,
    "cone-upright": lambda: box_with_cone(0.0),
    "cone-tilted": lambda: box_with_cone(10.0),
    "cone-fused-upright": lambda: box_with_cone(0.0, hole=False),
    "cone-fused-tilted": lambda: box_with_cone(10.0, hole=False),
    "cylinder": box_with_cylinder,
    "boss": box_with_boss,
}


def write_step(shape: Any, path: Any) -> Path:
    """Write ``shape`` as STEP (millimetres) with :func:`symgeom.cad.files.write_shape`."""
    from symgeom.cad.files import write_shape

    write_shape(shape, Path(path), "step")
    return Path(path)


def write_all(folder: Any) -> dict[str, Path]:
    """Every solid of :data:`SOLIDS` written as ``folder/<name>.step``."""
    return {name: write_step(build(), Path(folder) / f"{name}.step") for name, build in SOLIDS.items()}


def ring_edges(shape: Any) -> list[tuple[int, float]]:
    """``(number, z)`` of the closed edges that are not seams, in MapShapes numbering (1-based), with the height
    of the point at the middle parameter."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as ShapeMap
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp, TopExp_Explorer
    from OCP.TopoDS import TopoDS

    edges = ShapeMap()
    TopExp.MapShapes_s(shape, TopAbs_EDGE, edges)
    out = []
    for n in range(1, edges.Extent() + 1):
        e = TopoDS.Edge(edges.FindKey(n))
        if not BRep_Tool.IsClosed_s(e) or BRep_Tool.Degenerated_s(e):
            continue
        seam = False
        ex = TopExp_Explorer(shape, TopAbs_FACE)
        while ex.More():
            if BRep_Tool.IsClosed_s(e, TopoDS.Face(ex.Current())):
                seam = True
            ex.Next()
        if seam:
            continue
        c = BRepAdaptor_Curve(e)
        p = c.Value((c.FirstParameter() + c.LastParameter()) / 2)
        out.append((n, p.Z()))
    return out


__all__ = [
    "SOLIDS",
    "box",
    "box_with_boss",
    "box_with_cone",
    "box_with_cylinder",
    "ring_edges",
    "write_all",
    "write_step",
]
