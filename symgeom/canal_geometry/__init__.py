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

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "certify": ["certify_kappa1", "certify_patch"],
        "continuity": [
            "bezier_join_conditions",
            "curve_join",
            "end_sphere_contact",
            "sphere_contact_along",
            "surface_join",
        ],
        "corner": [
            "endpoint_curvature_squared",
            "sequential_corner_blend",
            "spherical_corner_blend",
            "thm_3_27_conditions",
        ],
        "curvature": ["fundamental_forms_at", "kappa1_from_normal", "principal_curvatures_at"],
        "cyclide": [
            "dupin_cyclide_patch",
            "osculating_cyclide",
            "osculating_pe_circle",
            "osculating_spheres",
            "patch_curve",
        ],
        "envelope": ["envelope_geometry"],
        "shape": ["canal_curvature_certificate", "patch_curvature_certificate", "surface_jet"],
    },
)
