"""Laguerre geometry (Dahl 2014, sec. 2.2, 3.3, 3.4.5): oriented spheres as points of R^{3,1} (:mod:`.minkowski`),
natural quadrics with their isotropic hypersurfaces, Lemma 2.4, Cor. 2.5 (:mod:`.surfaces`), touching curves
(:mod:`.contact`), focal spheres (:mod:`.dandelin`), curves of spheres and their Frenet invariants (:mod:`.curves`)
and the exact regularity tests (3.45)-(3.47), Thms 3.25-3.26 (:mod:`.regularity`).

>>> from symgeom.laguerre import OrientedSphere, causal_character
>>> causal_character((3, 0, 0, 5)), OrientedSphere((0, 0, 1), 1).tangential_distance_squared((0, 0, -1, -1))
('time-like', 0)
"""

from __future__ import annotations

from symgeom.lazy import lazy_names

_LAZY = {
    "contact_residual": "symgeom.laguerre.contact",
    "point_residual": "symgeom.laguerre.contact",
    "touching_curve": "symgeom.laguerre.contact",
    "SphereCurve": "symgeom.laguerre.curves",
    "FocalSpheres": "symgeom.laguerre.dandelin",
    "focal_spheres": "symgeom.laguerre.dandelin",
    "foci": "symgeom.laguerre.dandelin",
    "OrientedSphere": "symgeom.laguerre.minkowski",
    "causal_character": "symgeom.laguerre.minkowski",
    "minkowski_norm_squared": "symgeom.laguerre.minkowski",
    "minkowski_product": "symgeom.laguerre.minkowski",
    "canal_is_developable": "symgeom.laguerre.regularity",
    "canal_radius_is_regular": "symgeom.laguerre.regularity",
    "curvature_squared": "symgeom.laguerre.regularity",
    "pipe_radius_is_regular": "symgeom.laguerre.regularity",
    "Cone": "symgeom.laguerre.surfaces",
    "NaturalQuadric": "symgeom.laguerre.surfaces",
    "OrientedPlane": "symgeom.laguerre.surfaces",
    "SphereSurface": "symgeom.laguerre.surfaces",
    "quadric_from_json": "symgeom.laguerre.surfaces",
}
"""Each public name and the module that defines it, imported on first use (PEP 562 ``__getattr__``): importing
one submodule of the package does not import the others."""


__getattr__, __dir__ = lazy_names(globals(), _LAZY)


__all__ = [
    "Cone",
    "FocalSpheres",
    "NaturalQuadric",
    "OrientedPlane",
    "OrientedSphere",
    "SphereCurve",
    "SphereSurface",
    "canal_is_developable",
    "canal_radius_is_regular",
    "causal_character",
    "contact_residual",
    "curvature_squared",
    "focal_spheres",
    "foci",
    "minkowski_norm_squared",
    "minkowski_product",
    "pipe_radius_is_regular",
    "point_residual",
    "quadric_from_json",
    "touching_curve",
]
