"""Isotropic space R^3_{++0} and PN surfaces as duals (Dahl 2014, sec. 1.2, ch. 5-6, derived from first principles).

* :mod:`.space` -- the metric (1.7)-(1.8) and the isometries; :mod:`.polymap` -- exact homogeneous polynomial maps;
* :mod:`.spheres`, :mod:`.circles`, :mod:`.blaschke` -- i-M spheres, i-M circles, the Blaschke cylinder (1.11)-(1.13);
* :mod:`.duality` -- the dual PN surface (1.9)-(1.10), its inverse, the PN certificate, offsets;
* :mod:`.quadric`, :mod:`.forms`, :mod:`.classify` -- quadrics, the canonical forms, the classifier and the count;
* :mod:`.families`, :mod:`.cones`, :mod:`.canal`, :mod:`.implicit`, :mod:`.table` -- families of i-M circles,
  tangent cones, canal duals, implicit degrees, the reconstructed Table 5.2;
* :mod:`.blend` -- PN blends of cones and planes (sec. 5.6); :mod:`.moebius` -- isotropic Moebius geometry (ch. 6).

Layer rule: this package uses :mod:`symgeom.exact`, :mod:`symgeom.bezier` and :mod:`symgeom.laguerre` only.


>>> from symgeom.isotropic import dual_surface
>>> dual_surface(["s", "t", "s**2 + t**2"]).surface.affine_sympy()  # the i-M sphere z = x^2 + y^2: a sphere
[-2*s/(s**2 + t**2 + 1), -2*t/(s**2 + t**2 + 1), -2*(s**2 + t**2)/(s**2 + t**2 + 1)]
"""

from __future__ import annotations

# the names that are also a submodule's are imported eagerly (Python would replace them by the submodule)
from symgeom.isotropic.classify import classify as classify
from symgeom.lazy import lazy_names

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "circles": ["IMCircle", "classify_curve", "is_im_circle"],
        "classify": ["Classification", "count_types"],
        "duality": [
            "DualSurface",
            "dual_surface",
            "isotropic_surface",
            "plane_of_point",
            "point_of_plane",
            "undual",
        ],
        "families": ["CircleFamily", "im_circle_families"],
        "forms": ["FORMS", "CanonicalForm", "form"],
        "polymap": ["PolyVector"],
        "quadric": ["Quadric"],
        "space": ["IsotropicIsometry", "isotropic_distance_squared", "isotropic_product"],
        "spheres": ["IMSphere"],
    },
    eager=("classify",),
)
