"""Closed-form rolling-ball blends between natural quadrics, and their exact verification (Dahl 2014, ch. 2).

>>> patch = plane_cone_blend("parabolic", 1, None, "1/4", 1)      # a = 1, R = 1/4, v0 = 1
>>> patch.configuration, patch.bidegree, patch.verify().passed
('plane/cone, parabolic spine', (4, 2), True)
"""

from symgeom.blends.plane_cone import plane_cone_blend, plane_cone_blend_general
from symgeom.canal.patch import BlendPatch
from symgeom.canal.verify import Certificate, verify_blend_patch

__all__ = ["BlendPatch", "Certificate", "plane_cone_blend", "plane_cone_blend_general", "verify_blend_patch"]
