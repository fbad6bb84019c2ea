"""``symgeom fillet``: round the edges of a real CAD solid with exact rolling-ball blends (issue 15), an optional
part that needs the CAD extra (``pip install "symgeom[cad]"``).

Modules (each imports OCP only inside its functions; importing this package does not need the extra):

* :mod:`~symgeom.fillet.edges`: the edge table (OCCT's ``TopExp::MapShapes`` numbering, FreeCAD's ``EdgeN``):
  face types, convex or concave, length, a point, seam and degenerate edges, whether symgeom rounds it exactly;
* :mod:`~symgeom.fillet.rounding`: the rounding of chosen edges with exact blends, and its report;
* :mod:`~symgeom.fillet.faces`: the two faces of an edge read as exact Laguerre data (rational unit vectors,
  Pythagorean half-angles), and the edge's convexity;
* :mod:`~symgeom.fillet.canonical`: a plane and a cone moved (by at most 1e-9, reported) into the exact canonical
  placement of the plane/cone closed form, or a coaxial ring into a rational local frame;
* :mod:`~symgeom.fillet.solid`: trimming the faces at the contact curves, sewing, validity, volume, OCCT's fillet;
* :mod:`~symgeom.fillet.document`: rounding inside an XDE document (names, colours, layers, assembly kept).

>>> import symgeom.fillet as fillet
>>> "edge_table" in dir(fillet)
True
"""

from __future__ import annotations

from symgeom.lazy import lazy_names

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "document": ["read_document", "round_in_document", "write_document"],
        "edges": ["EdgeInfo", "edge_by_number", "edge_table"],
        "rounding": ["FilletResult", "remeasure", "round_edges"],
    },
    submodules=True,
)
