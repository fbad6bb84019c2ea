"""Closed-form rolling-ball blends between natural quadrics, and their exact verification (Dahl 2014, ch. 2):
one patch (:func:`plane_cone_blend`, :func:`~symgeom.blends.spec.blend_from_spec`), the special positions with
torus and cylinder blends (:func:`special_blend`), and whole blends as surface sets (:func:`whole_blend`).

>>> patch = plane_cone_blend("parabolic", 1, None, "1/4", 1)      # a = 1, R = 1/4, v0 = 1
>>> patch.configuration, patch.bidegree, patch.verify().passed
('plane/cone, parabolic spine', (4, 2), True)
"""

from symgeom.blends.plane_cone import plane_cone_blend, plane_cone_blend_general
from symgeom.blends.special import special_blend, special_position
from symgeom.blends.whole import WholeBlend, whole_blend
from symgeom.canal.patch import BlendPatch
from symgeom.canal.verify import Certificate, verify_blend_patch

__all__ = [
    "BlendPatch",
    "Certificate",
    "WholeBlend",
    "plane_cone_blend",
    "plane_cone_blend_general",
    "special_blend",
    "special_position",
    "verify_blend_patch",
    "whole_blend",
]
