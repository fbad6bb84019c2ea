"""Write the example solids of ``symgeom fillet`` (run from the repository root; needs the CAD extra):

    python examples/make-fillet-examples.py [FOLDER]

* examples/fillet-cone.step: a 10 x 10 x 5 mm box with a conical hole through it whose axis is tilted 10 degrees
  from the vertical; the hole meets the top face in a closed convex plane/cone edge (an ellipse-like ring);
* examples/fillet-boss.step: the same box with a cylindrical boss (radius 2 mm) on top; the ring where the boss
  meets the top face is a concave plane/cylinder edge, the boss's top ring a convex one.

Both are made with OCCT's primitives and booleans (OCP) and written as STEP AP214 in millimetres by symgeom's
writer (``symgeom.cad.files.write_shape``). List their edges with ``symgeom fillet --input
examples/fillet-cone.step --list-edges``.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut, BRepAlgoAPI_Fuse
from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCone, BRepPrimAPI_MakeCylinder
from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt
from OCP.TopAbs import TopAbs_SOLID
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS

from symgeom.cad.files import write_shape

HERE = Path(__file__).resolve().parent


def axis(tilt_degrees: float, height: float) -> gp_Ax2:
    """The axis through the centre (5, 5, 5) of the box's top face, tilted about the x axis, placed at the point
    of the given height on it."""
    t = math.radians(tilt_degrees)
    d = (0.0, -math.sin(t), math.cos(t))
    s = (height - 5.0) / d[2]
    return gp_Ax2(gp_Pnt(5.0 + s * d[0], 5.0 + s * d[1], 5.0 + s * d[2]), gp_Dir(*d))


def one_solid(shape):
    """The solid of a boolean's result (OCCT returns a compound holding it)."""
    ex = TopExp_Explorer(shape, TopAbs_SOLID)
    solid = TopoDS.Solid(ex.Current())
    ex.Next()
    assert not ex.More(), "the boolean gave several solids"
    return solid


def cone_part():
    """The box with the tilted conical hole (radius 1.5 mm at height -1, 3 mm at height 6 along the axis)."""
    box = BRepPrimAPI_MakeBox(10.0, 10.0, 5.0).Shape()
    cone = BRepPrimAPI_MakeCone(axis(10.0, -1.0), 1.5, 3.0, 7.0).Shape()
    return one_solid(BRepAlgoAPI_Cut(box, cone).Shape())


def boss_part():
    """The box with a cylindrical boss of radius 2 mm from height 2 to 8 (3 mm above the top face)."""
    box = BRepPrimAPI_MakeBox(10.0, 10.0, 5.0).Shape()
    boss = BRepPrimAPI_MakeCylinder(axis(0.0, 2.0), 2.0, 6.0).Shape()
    fuse = BRepAlgoAPI_Fuse(box, boss)
    fuse.SimplifyResult()
    return one_solid(fuse.Shape())


PARTS = {"fillet-cone.step": cone_part, "fillet-boss.step": boss_part}


def build(folder: Path = HERE) -> list[Path]:
    """Write every example part to ``folder``."""
    out = []
    for name, make in PARTS.items():
        write_shape(make(), Path(folder) / name, "step")
        out.append(Path(folder) / name)
    return out


if __name__ == "__main__":
    for path in build(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE):
        print(path)
