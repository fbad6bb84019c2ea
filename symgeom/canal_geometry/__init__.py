"""Differential geometry of canal surfaces from their curves in R^{3,1} (Dahl 2014, sec. 3.3-3.5), on top of
:mod:`symgeom.canal` and :mod:`symgeom.blends`: Bezier objects as rational functions (:mod:`.functions`), the exact
2-jet, shape operator and Weingarten tensor (:mod:`.shape`), (3.28) with the corrected Lambda_2, K and H
(:mod:`.curvature`), the envelope differentiated numerically (:mod:`.envelope`), tr S - 1/r = (3.28) on a patch
(:mod:`.certify`), G1/G2 joins (Thms 3.11, 3.15, 3.17, Cor. 3.19, :mod:`.continuity`), osculating PE circles,
spheres and Dupin cyclides (Thms 3.20-3.23, :mod:`.cyclide`) and corner blends (sec. 3.5, Thm 3.27,
:mod:`.corner`). Curves of spheres are :class:`symgeom.laguerre.curves.SphereCurve`; the regularity tests are in
:mod:`symgeom.laguerre.regularity`.

>>> from symgeom.canal_geometry import osculating_pe_circle
>>> from symgeom.laguerre.curves import SphereCurve
>>> osculating_pe_circle(SphereCurve(["t", "t**2/2", "0"], "1/2"), 0).radius_squared   # kappa_m = 1 at the vertex
1
"""

from __future__ import annotations

from symgeom.lazy import lazy_names

_LAZY = {
    "certify_kappa1": "symgeom.canal_geometry.certify",
    "certify_patch": "symgeom.canal_geometry.certify",
    "bezier_join_conditions": "symgeom.canal_geometry.continuity",
    "curve_join": "symgeom.canal_geometry.continuity",
    "end_sphere_contact": "symgeom.canal_geometry.continuity",
    "sphere_contact_along": "symgeom.canal_geometry.continuity",
    "surface_join": "symgeom.canal_geometry.continuity",
    "endpoint_curvature_squared": "symgeom.canal_geometry.corner",
    "sequential_corner_blend": "symgeom.canal_geometry.corner",
    "spherical_corner_blend": "symgeom.canal_geometry.corner",
    "thm_3_27_conditions": "symgeom.canal_geometry.corner",
    "fundamental_forms_at": "symgeom.canal_geometry.curvature",
    "kappa1_from_normal": "symgeom.canal_geometry.curvature",
    "principal_curvatures_at": "symgeom.canal_geometry.curvature",
    "dupin_cyclide_patch": "symgeom.canal_geometry.cyclide",
    "osculating_cyclide": "symgeom.canal_geometry.cyclide",
    "osculating_pe_circle": "symgeom.canal_geometry.cyclide",
    "osculating_spheres": "symgeom.canal_geometry.cyclide",
    "patch_curve": "symgeom.canal_geometry.cyclide",
    "envelope_geometry": "symgeom.canal_geometry.envelope",
    "canal_curvature_certificate": "symgeom.canal_geometry.shape",
    "patch_curvature_certificate": "symgeom.canal_geometry.shape",
    "surface_jet": "symgeom.canal_geometry.shape",
}
"""Each public name and the module that defines it, imported on first use (PEP 562 ``__getattr__``): importing
one submodule of the package does not import the others."""


__getattr__, __dir__ = lazy_names(globals(), _LAZY)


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
