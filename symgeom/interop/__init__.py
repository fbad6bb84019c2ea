"""Converters between symgeom's exact curves and surfaces and the float objects of spline libraries (issue 20,
item 3): splipy, geomdl (NURBS-Python), numpy arrays and OCCT (through the CAD bridge, :mod:`symgeom.cad`).

Floats coming in are read as the exact value of each double, or with ``tolerance=`` as the simplest rational
within it; exact values going out become their nearest double. Each library's conventions are handled:

* symgeom: weight points, weight FIRST, premultiplied ``(w, w x, w y, w z)``; surface net ``points[i][j]``, i
  along u;
* splipy (``Curve``, ``Surface``): weight LAST, premultiplied ``(w x, w y, w z, w)``; ``controlpoints[i, j]``,
  i along u;
* geomdl (``BSpline``, ``NURBS``): ``ctrlptsw`` weight LAST, premultiplied; one flat list, v fastest
  (``i * nv + j``);
* numpy arrays: Cartesian points and separate weights; ``points[i, j]``, i along u;
* OCCT (``Geom_BezierCurve`` ... ``Geom_BSplineSurface``): Cartesian poles and separate weights; ``Pole(i, j)``,
  1-based, i along u.

Modules (splipy, geomdl and OCP are imported inside the functions; importing this package needs none of them):
:mod:`~symgeom.interop.splipy_bridge`, :mod:`~symgeom.interop.geomdl_bridge`, :mod:`~symgeom.interop.arrays`,
:mod:`~symgeom.interop.occ_bridge`; :mod:`~symgeom.interop.splines` (the neutral exact form) and
:mod:`~symgeom.interop.floats` (floats in, doubles out). Without a library a converter raises
:class:`~symgeom.cad.require.MissingExtraError` naming ``pip install "symgeom[interop]"`` (splipy, geomdl) or
``pip install "symgeom[cad]"`` (OCCT).

>>> from symgeom.interop import from_arrays, to_arrays
>>> C = from_arrays([[0.0, 0.0], [0.5, 1.0], [1.0, 0.0]], weights=[1.0, 2.0, 1.0])
>>> C, C.points[1], C("1/2")
(<rational BezierCurve degree 2, dimension 2, over QQ>, [2, 1, 2], (1/2, 2/3))
>>> to_arrays(C).weights.tolist()
[1.0, 2.0, 1.0]
"""

from __future__ import annotations

from symgeom.lazy import lazy_names

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "arrays": ["SplineArrays", "from_arrays", "to_arrays"],
        "geomdl_bridge": ["from_geomdl", "to_geomdl"],
        "occ_bridge": ["from_occ", "to_occ"],
        "require": ["INTEROP_HINT", "MissingExtraError"],
        "splipy_bridge": ["from_splipy", "to_splipy"],
    },
)
