"""Closed-form rolling-ball blends between natural quadrics, and their exact verification (Dahl 2014, ch. 2):
one patch (:func:`plane_cone_blend`, :func:`~symgeom.blends.spec.blend_from_spec`), the special positions with
torus and cylinder blends (:func:`special_blend`), and whole blends as surface sets (:func:`whole_blend`).

>>> from symgeom.blends import plane_cone_blend
>>> patch = plane_cone_blend("parabolic", 1, None, "1/4", 1)      # a = 1, R = 1/4, v0 = 1
>>> patch.configuration, patch.bidegree, patch.verify().passed
('plane/cone, parabolic spine', (4, 2), True)
"""

from __future__ import annotations

from symgeom.lazy import lazy_names

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "plane_cone": ["plane_cone_blend", "plane_cone_blend_general"],
        "special": ["special_blend", "special_position"],
        "whole": ["WholeBlend", "whole_blend"],
        "symgeom.canal.patch": ["BlendPatch"],
        "symgeom.canal.verify": ["Certificate", "verify_blend_patch"],
    },
)
