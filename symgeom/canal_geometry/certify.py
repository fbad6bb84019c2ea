"""kappa_1 of a rational canal patch certified two independent ways, identically in (t, u): from the patch alone,
tr S - 1/r of its exact shape operator (:func:`symgeom.canal_geometry.shape.canal_curvature_certificate`), and from
the curve f = (s; r) alone, the rational form of (3.28) with the corrected Lambda_2
(:func:`symgeom.canal_geometry.curvature.kappa1_from_normal`) at N = (F - s)/r. Equal rational functions prove both
the patch and (3.28).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from symgeom.canal.verify import check_not_degenerate
from symgeom.canal_geometry.curvature import kappa1_from_normal
from symgeom.canal_geometry.cyclide import patch_curve
from symgeom.canal_geometry.functions import curve_functions, radius_function, surface_functions
from symgeom.canal_geometry.shape import CurvatureCertificate, canal_curvature_certificate
from symgeom.errors import VerificationError
from symgeom.exact.field import shrink


@dataclass
class Kappa1Agreement:
    certificate: CurvatureCertificate
    formula: Any
    agree: bool


def certify_kappa1(surface: Any, spine: Any, radius: Any) -> Kappa1Agreement:
    """Both routes of the module docstring; raises :class:`VerificationError` if they disagree (and
    :class:`~symgeom.errors.DegenerateConfigurationError` for a patch that is a point or a curve)."""
    check_not_degenerate(surface)
    cert = canal_curvature_certificate(surface, spine, radius)
    curve = patch_curve(spine, radius)
    F = surface_functions(surface, ("t", "u"))
    s = curve_functions(spine, "t")
    r = radius_function(radius)
    N = [shrink((a - b) / r) for a, b in zip(F, s)]
    k1 = kappa1_from_normal(curve, N, r)
    agree = shrink(k1 - cert.kappa1) == 0
    if not agree:
        raise VerificationError("tr S - 1/r of the patch differs from (3.28) with the corrected Lambda_2")
    return Kappa1Agreement(cert, k1, agree)


def certify_patch(patch: Any) -> Kappa1Agreement:
    """:func:`certify_kappa1` of a :class:`~symgeom.canal.patch.BlendPatch`.

    >>> from symgeom.bezier import BezierCurve
    >>> from symgeom.canal.algorithm import ball_curve, blend_from_curve
    >>> from symgeom.laguerre import OrientedPlane
    >>> f = ball_curve(BezierCurve([[0, 1, 1], [1, 1, 1]]), 1)     # a quarter cylinder: kappa_1 = 0
    >>> certify_patch(blend_from_curve(f, OrientedPlane((0, 0, 1), 0), OrientedPlane((0, 1, 0), 0))).formula
    0
    """
    radius = patch.radius_curve if patch.radius_curve is not None else patch.radius
    return certify_kappa1(patch.surface, patch.spine, radius)


__all__ = ["Kappa1Agreement", "certify_kappa1", "certify_patch"]
