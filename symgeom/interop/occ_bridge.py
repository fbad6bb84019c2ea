"""symgeom curves and surfaces to and from OCCT geometry (``Geom_BezierCurve``, ``Geom_BSplineCurve``,
``Geom_BezierSurface``, ``Geom_BSplineSurface`` of OCP), through the CAD bridge :mod:`symgeom.cad` (the CAD extra,
``pip install "symgeom[cad]"``).

OCCT's conventions: Cartesian 3-D poles (``gp_Pnt``) with separate weights, 1-based, ``Pole(i, j)`` with i along
u; distinct knots with multiplicities (at most the degree inside the domain); no weights kept when they are all
equal. :func:`to_occ` checks the multiplicities and calls :func:`symgeom.cad.occ.to_occ` (Cartesian ``(w x) / w``
divided exactly and rounded once; 2-D objects in the plane z = 0; weights must be positive and degrees between 1
and 25); :func:`from_occ` makes periodic B-splines non-periodic (on a copy), reads them with
:mod:`symgeom.cad.reading` (full knot vectors, each double through a :class:`~symgeom.cad.rationals.Rationalizer`:
exact value, or simplest rational within ``tolerance``) and builds the symgeom object; the weight point
``(w, w x, w y, w z)`` is the exact product of the weight and the pole read.

>>> from symgeom.bezier import BezierCurve
>>> g = to_occ(BezierCurve([[1, 0, 0], [1, 1, 1], [2, 0, 2]], rational=True))
>>> type(g).__name__, g.Weight(3), g.Pole(3).Y()
('Geom_BezierCurve', 2.0, 1.0)
>>> from_occ(g, dimension=2).points
[[1, 0, 0], [1, 1, 1], [2, 0, 2]]
"""

from __future__ import annotations

from typing import Any

from flint import fmpq

from symgeom.errors import InputError
from symgeom.exact.coerce import to_rational
from symgeom.interop.floats import check_tolerance
from symgeom.interop.require import require_occ
from symgeom.interop.splines import Spline, bezier_knots, build, describe


def to_occ(obj: Any) -> Any:
    """A symgeom Bezier or B-spline curve or surface as the matching OCCT ``Geom_`` object
    (:func:`symgeom.cad.occ.to_occ`: each number the nearest double; 2-D objects at z = 0).

    >>> from symgeom.bspline import BSplineSurface
    >>> g = to_occ(BSplineSurface((1, 1), ([0, 0, 2, 2], [0, 0, 1, 1]), [[[0, 0], [0, 1]], [[1, 0], [1, "1/3"]]]))
    >>> type(g).__name__, g.UKnot(2), g.Pole(2, 2).Y(), g.Value(2.0, 1.0).Z()
    ('Geom_BSplineSurface', 2.0, 0.3333333333333333, 0.0)
    """
    require_occ("to_occ")
    from symgeom.cad.occ import to_occ as cad_to_occ

    s = describe(obj, "to_occ")
    for k, d in zip(s.knots, s.degree):
        inner = [x for x in k[d + 1 : len(k) - d - 1] if k[d] < x < k[len(k) - d - 1]]
        for x in sorted(set(inner)):
            if k.count(x) > d:
                raise InputError(
                    f"to_occ: the knot {x} has multiplicity {k.count(x)}; OCCT allows at most the degree {d} inside "
                    "the domain (split the object there, e.g. with bezier_pieces / bezier_patches)"
                )
    return cad_to_occ(obj, "to_occ")


def _net(points: Any, where: str) -> Any:
    if isinstance(points, list):
        return [_net(p, where) for p in points]
    return to_rational(points, where)


def _flatten_z(net: list, surface: bool, rational: bool, what: str) -> list:
    """Drop the z coordinate (the last of each point), refusing it where it is not 0."""

    def point(p: list) -> list:
        if p[-1] != 0:
            raise InputError(f"{what}: dimension=2 but a control point has z = {p[-1] / p[0] if rational else p[-1]}")
        return p[:-1]

    return [[point(p) for p in row] for row in net] if surface else [point(p) for p in net]


def _not_periodic(geom: Any, curve_type: Any, surface_type: Any) -> Any:
    """A periodic B-spline as the same non-periodic one, on a copy (OCCT's ``SetNotPeriodic``)."""
    if isinstance(geom, curve_type) and geom.IsPeriodic():
        geom = geom.Copy()
        geom.SetNotPeriodic()
    elif isinstance(geom, surface_type) and (geom.IsUPeriodic() or geom.IsVPeriodic()):
        geom = geom.Copy()
        if geom.IsUPeriodic():
            geom.SetUNotPeriodic()
        if geom.IsVPeriodic():
            geom.SetVNotPeriodic()
    return geom


def from_occ(geom: Any, *, tolerance: float | None = None, bezier: bool = False, dimension: int = 3) -> Any:
    """An OCCT ``Geom_BezierCurve``/``Geom_BezierSurface`` as a symgeom ``BezierCurve``/``BezierSurface``, a
    ``Geom_BSplineCurve``/``Geom_BSplineSurface`` as a ``BSplineCurve``/``BSplineSurface`` (with ``bezier=True``
    one clamped span on [0, 1] gives a Bezier object). Rational OCCT objects (Cartesian poles, weights) give
    rational symgeom objects, weight points ``(w, w x, w y, w z)``. Doubles are read as their exact value, or with
    ``tolerance`` as the simplest rational within it. OCCT geometry is 3-D; ``dimension=2`` drops z (which must
    be 0: what :func:`to_occ` makes of a 2-D object). OCCT keeps no weights when they are all equal: such an
    object comes back polynomial (the same function).

    >>> from symgeom.bspline import BSplineCurve
    >>> net = [[2, 0, 0, 1], [2, 2, 2, 0], [2, 4, 0, 0], [2, 6, 2, 0]]  # weight points, all weights 2
    >>> g = to_occ(BSplineCurve(2, [0, 0, 0, "1/2", 1, 1, 1], net, rational=True)); g.IsRational()
    False
    >>> C = from_occ(g); C, C.knots, C.points[0]
    (<BSplineCurve degree 2, 4 points, dimension 3>, KnotVector([0, 0, 0, 1/2, 1, 1, 1], degree=2), [0, 0, 1/2])
    """
    require_occ("from_occ")
    from OCP.Geom import Geom_BezierCurve, Geom_BezierSurface, Geom_BSplineCurve, Geom_BSplineSurface

    from symgeom.cad import reading
    from symgeom.cad.rationals import Rationalizer

    what = "from_occ"
    if dimension not in (2, 3) or isinstance(dimension, bool):
        raise InputError(f"{what}: dimension must be 2 or 3, got {dimension!r}")
    r = Rationalizer(check_tolerance(tolerance, what))
    geom = _not_periodic(geom, Geom_BSplineCurve, Geom_BSplineSurface)
    if isinstance(geom, Geom_BSplineCurve):
        d, keep_bspline = reading.bspline_curve_json(geom, r), True
    elif isinstance(geom, Geom_BezierCurve):
        d, keep_bspline = reading.bezier_curve_json(geom, r), False
    elif isinstance(geom, Geom_BSplineSurface):
        d, keep_bspline = reading.bspline_surface_json(geom, r), True
    elif isinstance(geom, Geom_BezierSurface):
        d, keep_bspline = reading.bezier_surface_json(geom, r), False
    else:
        raise InputError(
            f"{what}: {type(geom).__name__} is not a Geom_BezierCurve, Geom_BSplineCurve, Geom_BezierSurface or "
            "Geom_BSplineSurface"
        )
    surface = d["type"].endswith("surface")
    degrees = tuple(d["degree"]) if surface else (d["degree"],)
    rational = bool(d["rational"])
    net = _net(d["points"], what)
    if dimension == 2:
        net = _flatten_z(net, surface, rational, what)
    if "knots" in d:
        knots = tuple(_net(k, what) for k in d["knots"]) if surface else (_net(d["knots"], what),)
    else:
        knots = tuple(bezier_knots(k) for k in degrees)
    is_bezier = (not keep_bspline) or bezier
    knots = tuple([fmpq(x) for x in k] for k in knots)
    return build(Spline(degrees, knots, net, rational, is_bezier), what)


__all__ = ["from_occ", "to_occ"]
