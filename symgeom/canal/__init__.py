"""Rational patches on canal surfaces (Dahl 2014, sec. 2.4 and 3.2): the generalized stereographic projection,
the lifting to C^2, the lifting coefficient and its split, Algs 2.13, 3.5 and 3.8.

>>> from symgeom.canal import ball_curve
>>> from symgeom.bezier import BezierCurve
>>> spine = BezierCurve([[0, 0, 0], [1, 0, 0]])                  # the x-axis, radius 1
>>> ball_curve(spine, 1).points
[[1, 0, 0, 0, 1], [1, 1, 0, 0, 1]]
"""

from __future__ import annotations

from symgeom.lazy import lazy_names

_LAZY = {
    "ball_curve": "symgeom.canal.algorithm",
    "blend_from_curve": "symgeom.canal.algorithm",
    "canal_patch": "symgeom.canal.algorithm",
    "lift": "symgeom.canal.stereographic",
    "stereographic_projection": "symgeom.canal.stereographic",
}
"""Each public name and the module that defines it, imported on first use (PEP 562 ``__getattr__``): importing
one submodule of the package does not import the others."""


__getattr__, __dir__ = lazy_names(globals(), _LAZY)


__all__ = [
    "ball_curve",
    "blend_from_curve",
    "canal_patch",
    "lift",
    "stereographic_projection",
]
