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

_LAZY = {
    "plane_cone_blend": "symgeom.blends.plane_cone",
    "plane_cone_blend_general": "symgeom.blends.plane_cone",
    "special_blend": "symgeom.blends.special",
    "special_position": "symgeom.blends.special",
    "WholeBlend": "symgeom.blends.whole",
    "whole_blend": "symgeom.blends.whole",
    "BlendPatch": "symgeom.canal.patch",
    "Certificate": "symgeom.canal.verify",
    "verify_blend_patch": "symgeom.canal.verify",
}
"""Each public name and the module that defines it, imported on first use (PEP 562 ``__getattr__``): importing
one submodule of the package does not import the others."""


__getattr__, __dir__ = lazy_names(globals(), _LAZY)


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
