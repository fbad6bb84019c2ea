"""Numeric rolling-ball blending by spine marching on the Voronoi surface (Jaiswal, Ghosal, Gurumoorthy 2001),
measured against symgeom's exact blends: floats (or mpmath at a chosen precision) are allowed here, and every
result is measured (residuals) and, where the exact blend exists, compared with it. Faces: :mod:`.quadrics`
(closed-form foot points) and :mod:`.parametric` (Bezier / B-spline surfaces), built by :func:`face_from`; the
algorithm: :mod:`.spine` (eq. (4), Algorithm Spine, the corrector), :mod:`.edge`, :mod:`.trace` (eqs. (6)-(7)),
:mod:`.march`; exact results: :mod:`.fit`, :mod:`.blend` (eq. (5)); measures: :mod:`.residuals`,
:mod:`.exact_spine`; :mod:`.result` (``symgeom march``), :mod:`.spec`. Failures are
:class:`symgeom.errors.MarchingError` with a reason, where, and the last good state.

>>> from symgeom.numeric import FLOAT, as_law, context_for
>>> context_for(40).dps, context_for("float") is FLOAT, as_law("range:1/2").describe()
(40, True, 'range:1/2')
"""

from __future__ import annotations

from symgeom.lazy import lazy_names
from symgeom.numeric.march import march  # a name that is also a submodule's: imported eagerly

_LAZY = {
    "FLOAT": "symgeom.numeric.context",
    "MPContext": "symgeom.numeric.context",
    "context_for": "symgeom.numeric.context",
    "mp": "symgeom.numeric.context",
    "edge_points": "symgeom.numeric.edge",
    "Face": "symgeom.numeric.faces",
    "Foot": "symgeom.numeric.faces",
    "FootError": "symgeom.numeric.faces",
    "parse_bounds": "symgeom.numeric.faces",
    "MarchResult": "symgeom.numeric.march",
    "face_from": "symgeom.numeric.march",
    "ParametricFace": "symgeom.numeric.parametric",
    "ConeFace": "symgeom.numeric.quadrics",
    "PlaneFace": "symgeom.numeric.quadrics",
    "SphereFace": "symgeom.numeric.quadrics",
    "quadric_face": "symgeom.numeric.quadrics",
    "ArcLengthRadius": "symgeom.numeric.radius",
    "ConstantRadius": "symgeom.numeric.radius",
    "GeneralRadius": "symgeom.numeric.radius",
    "RadiusLaw": "symgeom.numeric.radius",
    "RangeRadius": "symgeom.numeric.radius",
    "as_law": "symgeom.numeric.radius",
    "parse_radius_law": "symgeom.numeric.radius",
    "MarchedBlend": "symgeom.numeric.result",
    "marched_blend": "symgeom.numeric.result",
    "Assignment": "symgeom.numeric.spine",
    "Pair": "symgeom.numeric.spine",
    "spine_from_edge": "symgeom.numeric.spine",
    "Branch": "symgeom.numeric.trace",
    "MarchOptions": "symgeom.numeric.trace",
    "Sample": "symgeom.numeric.trace",
    "Termination": "symgeom.numeric.trace",
}
"""Each public name and the module that defines it, imported on first use (PEP 562 ``__getattr__``): importing
one submodule of the package does not import the others."""


__getattr__, __dir__ = lazy_names(globals(), _LAZY)


__all__ = [
    "FLOAT",
    "ArcLengthRadius",
    "Assignment",
    "Branch",
    "ConeFace",
    "ConstantRadius",
    "Face",
    "Foot",
    "FootError",
    "GeneralRadius",
    "MPContext",
    "MarchOptions",
    "MarchResult",
    "MarchedBlend",
    "Pair",
    "ParametricFace",
    "PlaneFace",
    "RadiusLaw",
    "RangeRadius",
    "Sample",
    "SphereFace",
    "Termination",
    "as_law",
    "context_for",
    "edge_points",
    "face_from",
    "march",
    "marched_blend",
    "mp",
    "parse_bounds",
    "parse_radius_law",
    "quadric_face",
    "spine_from_edge",
]
