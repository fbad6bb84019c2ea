"""Numeric rolling-ball blending by spine marching on the Voronoi surface (Jaiswal, Ghosal, Gurumoorthy 2001),
measured against symgeom's exact blends: floats (or mpmath at a chosen precision) are allowed here, and every
result is measured (residuals) and, where the exact blend exists, compared with it. Faces: :mod:`.quadrics`
(closed-form foot points) and :mod:`.parametric` (Bezier / B-spline surfaces), built by :func:`face_from`; the
algorithm: :mod:`.spine` (eq. (4), Algorithm Spine, the corrector), :mod:`.edge`, :mod:`.trace` (eqs. (6)-(7)),
:mod:`.march`; exact results: :mod:`.fit`, :mod:`.blend` (eq. (5)); measures: :mod:`.residuals`,
:mod:`.exact_spine`; :mod:`.result` (``symgeom march``), :mod:`.spec`. Failures are
:class:`symgeom.errors.MarchingError` with a reason, where, and the last good state.

>>> context_for(40).dps, context_for("float") is FLOAT, as_law("range:1/2").describe()
(40, True, 'range:1/2')
"""

from symgeom.numeric.context import FLOAT, MPContext, context_for, mp
from symgeom.numeric.edge import edge_points
from symgeom.numeric.faces import Face, Foot, FootError, parse_bounds
from symgeom.numeric.march import MarchResult, face_from, march
from symgeom.numeric.parametric import ParametricFace
from symgeom.numeric.quadrics import ConeFace, PlaneFace, SphereFace, quadric_face
from symgeom.numeric.radius import (
    ArcLengthRadius,
    ConstantRadius,
    GeneralRadius,
    RadiusLaw,
    RangeRadius,
    as_law,
    parse_radius_law,
)
from symgeom.numeric.result import MarchedBlend, marched_blend
from symgeom.numeric.spine import Assignment, Pair, spine_from_edge
from symgeom.numeric.trace import Branch, MarchOptions, Sample, Termination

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
