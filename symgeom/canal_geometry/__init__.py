"""Differential geometry of canal surfaces from their curves in R^{3,1} (Dahl 2014, sec. 3.3-3.5), on top of
:mod:`symgeom.canal` and :mod:`symgeom.blends` (the corner blends use the variable-radius plane/plane blends).

* :mod:`.functions` -- Bezier objects as exact rational functions; :mod:`.shape` -- the exact 2-jet, fundamental
  forms, shape operator and Weingarten tensor of rational patches, and the kappa_1 certificate of canal patches;
* :mod:`.curvature` -- (3.28) with the corrected Lambda_2 (rational form), K, H, values at (t, theta);
  :mod:`.envelope` -- the envelope differentiated numerically at high precision (the independent route);
  :mod:`.certify` -- tr S - 1/r = (3.28) identically on a patch;
* :mod:`.continuity` -- G1/G2 of curves (Thms 3.11, 3.15), Bezier joins (Cor. 3.19), end spheres (Thm 3.17), and
  the exact surface-level join check;
* :mod:`.cyclide` -- osculating PE circle, osculating spheres, the (2, 2) osculating Dupin cyclide (Thms 3.20-3.23);
* :mod:`.corner` -- sequential and spherical corner blends of three planes (sec. 3.5, Thm 3.27, (3.48)).

Curves in R^{3,1} themselves are :class:`symgeom.laguerre.curves.SphereCurve`; the regularity tests
((3.45)-(3.47), Thms 3.25-3.26) are in :mod:`symgeom.laguerre.regularity`.

>>> from symgeom.laguerre.curves import SphereCurve
>>> osculating_pe_circle(SphereCurve(["t", "t**2/2", "0"], "1/2"), 0).radius_squared   # kappa_m = 1 at the vertex
1
"""

from symgeom.canal_geometry.certify import certify_kappa1, certify_patch
from symgeom.canal_geometry.continuity import (
    bezier_join_conditions,
    curve_join,
    end_sphere_contact,
    sphere_contact_along,
    surface_join,
)
from symgeom.canal_geometry.corner import (
    endpoint_curvature_squared,
    sequential_corner_blend,
    spherical_corner_blend,
    thm_3_27_conditions,
)
from symgeom.canal_geometry.curvature import fundamental_forms_at, kappa1_from_normal, principal_curvatures_at
from symgeom.canal_geometry.cyclide import (
    dupin_cyclide_patch,
    osculating_cyclide,
    osculating_pe_circle,
    osculating_spheres,
    patch_curve,
)
from symgeom.canal_geometry.envelope import envelope_geometry
from symgeom.canal_geometry.shape import canal_curvature_certificate, patch_curvature_certificate, surface_jet

__all__ = [
    "bezier_join_conditions",
    "canal_curvature_certificate",
    "certify_kappa1",
    "certify_patch",
    "curve_join",
    "dupin_cyclide_patch",
    "end_sphere_contact",
    "endpoint_curvature_squared",
    "envelope_geometry",
    "fundamental_forms_at",
    "kappa1_from_normal",
    "osculating_cyclide",
    "osculating_pe_circle",
    "osculating_spheres",
    "patch_curvature_certificate",
    "patch_curve",
    "principal_curvatures_at",
    "sequential_corner_blend",
    "sphere_contact_along",
    "spherical_corner_blend",
    "surface_jet",
    "surface_join",
    "thm_3_27_conditions",
]
