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

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "algorithm": ["ball_curve", "blend_from_curve", "canal_patch"],
        "stereographic": ["lift", "stereographic_projection"],
    },
)
