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

from symgeom.isotropic.classify import classify  # a name that is also a submodule's: imported eagerly
from symgeom.lazy import lazy_names

_LAZY = {
    "IMCircle": "symgeom.isotropic.circles",
    "classify_curve": "symgeom.isotropic.circles",
    "is_im_circle": "symgeom.isotropic.circles",
    "Classification": "symgeom.isotropic.classify",
    "count_types": "symgeom.isotropic.classify",
    "DualSurface": "symgeom.isotropic.duality",
    "dual_surface": "symgeom.isotropic.duality",
    "isotropic_surface": "symgeom.isotropic.duality",
    "plane_of_point": "symgeom.isotropic.duality",
    "point_of_plane": "symgeom.isotropic.duality",
    "undual": "symgeom.isotropic.duality",
    "CircleFamily": "symgeom.isotropic.families",
    "im_circle_families": "symgeom.isotropic.families",
    "FORMS": "symgeom.isotropic.forms",
    "CanonicalForm": "symgeom.isotropic.forms",
    "form": "symgeom.isotropic.forms",
    "PolyVector": "symgeom.isotropic.polymap",
    "Quadric": "symgeom.isotropic.quadric",
    "IsotropicIsometry": "symgeom.isotropic.space",
    "isotropic_distance_squared": "symgeom.isotropic.space",
    "isotropic_product": "symgeom.isotropic.space",
    "IMSphere": "symgeom.isotropic.spheres",
}
"""Each public name and the module that defines it, imported on first use (PEP 562 ``__getattr__``): importing
one submodule of the package does not import the others."""


__getattr__, __dir__ = lazy_names(globals(), _LAZY)


__all__ = [
    "FORMS",
    "CanonicalForm",
    "CircleFamily",
    "Classification",
    "DualSurface",
    "IMCircle",
    "IMSphere",
    "IsotropicIsometry",
    "PolyVector",
    "Quadric",
    "classify",
    "classify_curve",
    "count_types",
    "dual_surface",
    "form",
    "im_circle_families",
    "is_im_circle",
    "isotropic_distance_squared",
    "isotropic_product",
    "isotropic_surface",
    "plane_of_point",
    "point_of_plane",
    "undual",
]
