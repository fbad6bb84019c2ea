"""Laguerre geometry (Dahl 2014, sec. 2.2, 3.3, 3.4.5): oriented spheres as points of R^{3,1} (:mod:`.minkowski`),
natural quadrics with their isotropic hypersurfaces, Lemma 2.4, Cor. 2.5 (:mod:`.surfaces`), touching curves
(:mod:`.contact`), focal spheres (:mod:`.dandelin`), curves of spheres and their Frenet invariants (:mod:`.curves`)
and the exact regularity tests (3.45)-(3.47), Thms 3.25-3.26 (:mod:`.regularity`).

>>> causal_character((3, 0, 0, 5)), OrientedSphere((0, 0, 1), 1).tangential_distance_squared((0, 0, -1, -1))
('time-like', 0)
"""

from symgeom.laguerre.contact import contact_residual, point_residual, touching_curve
from symgeom.laguerre.curves import SphereCurve
from symgeom.laguerre.dandelin import FocalSpheres, focal_spheres, foci
from symgeom.laguerre.minkowski import (
    OrientedSphere,
    causal_character,
    minkowski_norm_squared,
    minkowski_product,
)
from symgeom.laguerre.regularity import (
    canal_is_developable,
    canal_radius_is_regular,
    curvature_squared,
    pipe_radius_is_regular,
)
from symgeom.laguerre.surfaces import Cone, NaturalQuadric, OrientedPlane, SphereSurface, quadric_from_json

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
