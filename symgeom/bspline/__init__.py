"""B-spline and NURBS curves and surfaces with exact knots and control points (Elber 1992, sec. 2.1).

Knot insertion, Bezier extraction, derivative (with the corrected eq. (2.4)), degree elevation, sum and
product (Elber's knot rule, verified exactly through blossoms).

>>> product_knots(KnotVector.clamped(2, [0, 1, 2]), KnotVector.clamped(1, [0, 1, 2]))  # C^1 times C^0: C^0
KnotVector([0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2], degree=3)
"""

from symgeom.bspline.curve import BSplineCurve
from symgeom.bspline.knots import KnotVector, product_knots
from symgeom.bspline.surface import BSplineSurface

__all__ = ["BSplineCurve", "BSplineSurface", "KnotVector", "product_knots"]
