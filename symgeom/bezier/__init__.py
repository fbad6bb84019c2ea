"""Bezier curves and tensor-product surfaces, polynomial and rational, with exact coefficients.

Elber 1992, ch. 2 and sec. 6.2: derivative, sum and difference, degree elevation, product, composition;
evaluation, subdivision, reparametrization, monomial conversion, convex-hull bounds, zero sets (Alg. 2.2)
and contouring (Alg. 2.1). Internals in :mod:`symgeom.bezier.form` and :mod:`symgeom.bezier.basis`.

>>> t = BezierCurve([[0], [1]])  # the scalar curve t
>>> (t * t).points, (t * t - t).bounds(), BezierSurface([[[0], [1]], [[2], [3]]])("1/2", "1/3")
([[0], [0], [1]], (-1/2, 0), 4/3)
"""

from symgeom.bezier.curve import BezierCurve
from symgeom.bezier.surface import BezierSurface

__all__ = ["BezierCurve", "BezierSurface"]
