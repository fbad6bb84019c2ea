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

# the names that are also a submodule's are imported eagerly (Python would replace them by the submodule)
from symgeom.analysis.offset_surface import offset_surface as offset_surface
from symgeom.analysis.trichotomy import trichotomy as trichotomy
from symgeom.lazy import lazy_names

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "cubic": ["cubic_approximation"],
        "exact_offset": ["exact_offset_curve", "exact_offset_surface"],
        "offset": ["CurveOffset", "offset_curve", "offset_error"],
        "offset_surface": ["SurfaceOffset", "self_intersection_regions"],
        "properties": ["SurfaceAnalysis"],
        "trichotomy": ["curvature_regions"],
    },
    eager=("offset_surface", "trichotomy"),
)
