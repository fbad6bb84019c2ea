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

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "contact": ["contact_residual", "point_residual", "touching_curve"],
        "curves": ["SphereCurve"],
        "dandelin": ["FocalSpheres", "focal_spheres", "foci"],
        "minkowski": [
            "OrientedSphere",
            "causal_character",
            "minkowski_norm_squared",
            "minkowski_product",
        ],
        "regularity": [
            "canal_is_developable",
            "canal_radius_is_regular",
            "curvature_squared",
            "pipe_radius_is_regular",
        ],
        "surfaces": ["Cone", "NaturalQuadric", "OrientedPlane", "SphereSurface", "quadric_from_json"],
    },
)
