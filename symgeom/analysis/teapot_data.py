"""The Utah teapot: Martin Newell's 32 bicubic Bezier patches (1975), the public data set.

Each patch is 16 control points, 4 rows of 4 (row i along u, column j along v), as three decimal coordinates; the
decimals are read as exact rationals. Transcribed from the widely distributed ``teapot.bpt`` text (one "3 3"
header per patch, then the 16 points), the same numbers as the public Newell data used by the GLUT and three.js
teapots; shipped as package data (``teapot.json``). Groups: rim 0-3, body 4-11, handle 12-15, spout 16-19, lid
20-27, bottom 28-31. The data set is not closed or consistently oriented (Elber 1992 uses it in Figs. 4.8, 4.13,
6.12, 6.15; elber.md sec. 7.2 item 7): patch orientations differ, and the lid top and the bottom have degenerate
rows (|F_u x F_v| = 0 on an edge).

>>> len(NEWELL_PATCHES), NEWELL_PATCHES[0][0][0], GROUPS["spout"]
(32, ('1.4', '0.0', '2.4'), range(16, 20))
"""

from __future__ import annotations

from importlib.resources import files

from symgeom.exact.jsondata import loads_json

_DATA = loads_json(files("symgeom.analysis").joinpath("teapot.json").read_text(encoding="utf-8"))
NEWELL_PATCHES = tuple(tuple(tuple(tuple(p) for p in row) for row in patch) for patch in _DATA["patches"])
GROUPS = {name: range(a, b) for name, (a, b) in _DATA["groups"].items()}

__all__ = ["GROUPS", "NEWELL_PATCHES"]
