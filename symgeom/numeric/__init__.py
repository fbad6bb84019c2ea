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

# the names that are also a submodule's are imported eagerly (Python would replace them by the submodule)
from symgeom.lazy import lazy_names
from symgeom.numeric.march import march as march

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "context": ["FLOAT", "MPContext", "context_for", "mp"],
        "edge": ["edge_points"],
        "faces": ["Face", "Foot", "FootError", "parse_bounds"],
        "march": ["MarchResult", "face_from"],
        "parametric": ["ParametricFace"],
        "quadrics": ["ConeFace", "PlaneFace", "SphereFace", "quadric_face"],
        "radius": [
            "ArcLengthRadius",
            "ConstantRadius",
            "GeneralRadius",
            "RadiusLaw",
            "RangeRadius",
            "as_law",
            "parse_radius_law",
        ],
        "result": ["MarchedBlend", "marched_blend"],
        "spine": ["Assignment", "Pair", "spine_from_edge"],
        "trace": ["Branch", "MarchOptions", "Sample", "Termination"],
    },
    eager=("march",),
)
