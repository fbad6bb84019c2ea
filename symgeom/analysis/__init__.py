"""Exact global analysis of curves and surfaces (Elber 1992, ch. 3, 4 and 6).

A property of a curve or surface -- the offset error, the Gaussian curvature numerator, the slope, the twist --
is built as a Bezier/B-spline object in the same parameter domain, so that its control coefficients bound it on
the whole domain; in exact arithmetic these bounds are certified.

* :class:`SurfaceAnalysis` -- property surfaces (normal, fundamental forms, K, H^2, psi, phi, xi), ch. 4;
* :func:`trichotomy`, :func:`curvature_regions` -- convex / concave / saddle / flat regions and regions of
  bounded curvature with certified signs, sec. 4.2;
* :func:`offset_curve`, :func:`offset_surface` -- offsets with a certified global error bound (Alg. 3.1, 3.2,
  variable distance), ch. 3; :mod:`symgeom.analysis.loops` -- local and global loops, sec. 3.4;
* :func:`cubic_approximation` -- Alg. 6.1; :mod:`symgeom.analysis.measures` -- steepness, silhouettes, speed,
  twist, curves on surfaces, sec. 6.2-6.5.

>>> from symgeom.analysis import SurfaceAnalysis
>>> from symgeom.analysis.fixtures import stereographic_sphere
>>> SurfaceAnalysis(stereographic_sphere()).gaussian_curvature("1/2", "1/3")  # the unit sphere
1
"""

from __future__ import annotations

from symgeom.analysis.offset_surface import offset_surface  # a name that is also a submodule's: imported eagerly
from symgeom.analysis.trichotomy import trichotomy  # a name that is also a submodule's: imported eagerly
from symgeom.lazy import lazy_names

_LAZY = {
    "cubic_approximation": "symgeom.analysis.cubic",
    "exact_offset_curve": "symgeom.analysis.exact_offset",
    "exact_offset_surface": "symgeom.analysis.exact_offset",
    "CurveOffset": "symgeom.analysis.offset",
    "offset_curve": "symgeom.analysis.offset",
    "offset_error": "symgeom.analysis.offset",
    "SurfaceOffset": "symgeom.analysis.offset_surface",
    "self_intersection_regions": "symgeom.analysis.offset_surface",
    "SurfaceAnalysis": "symgeom.analysis.properties",
    "curvature_regions": "symgeom.analysis.trichotomy",
}
"""Each public name and the module that defines it, imported on first use (PEP 562 ``__getattr__``): importing
one submodule of the package does not import the others."""


__getattr__, __dir__ = lazy_names(globals(), _LAZY)


__all__ = [
    "CurveOffset",
    "SurfaceAnalysis",
    "SurfaceOffset",
    "cubic_approximation",
    "curvature_regions",
    "exact_offset_curve",
    "exact_offset_surface",
    "offset_curve",
    "offset_error",
    "offset_surface",
    "self_intersection_regions",
    "trichotomy",
]
