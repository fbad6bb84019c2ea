"""Hypothesis strategies: random exact curves and surfaces that a float library receives without rounding, and
the parameters to test them at.

Every coordinate, weight and knot is a dyadic rational k / 2^b with a small numerator, so it is a double
exactly, and so are the premultiplied coordinates w x of a rational object: the peer library gets exactly the
object symgeom knows. Rational objects have positive weights and weight points (w, w x, w y, w z), weight first
(symgeom's convention). B-splines are clamped by default (unclamped on request), with interior knots of
multiplicity up to the degree (a C^0 join: the first derivative jumps) by default, or up to degree + 1 (the
curve itself jumps) on request.

* scalars: :func:`dyadics`, :func:`weights`; :func:`knot_vectors`;
* objects: :func:`bezier_curves`, :func:`bezier_surfaces`, :func:`bspline_curves`, :func:`bspline_surfaces`,
  :func:`nurbs_curves`, :func:`nurbs_surfaces`, and :func:`curves` / :func:`surfaces` (any of those);
* parameters: :func:`parameters` (random doubles in the domain, the breakpoints, and the doubles next to them),
  :func:`with_parameters`;
* the peer's object: :func:`exported` gives ``(exact object, peer object)`` pairs through
  :mod:`symgeom.interop` (``to_splipy``, ``to_geomdl``, ``to_arrays``).

This is the only module of :mod:`symgeom.testing` that imports hypothesis.

>>> from hypothesis import find
>>> c = find(bspline_curves(min_pieces=2, max_multiplicity=2), lambda c: c.degree == 2)
>>> c.degree, len(c.knots.breakpoints()) >= 3, all(from_float(float(k)) == k for k in c.knots)
(2, True, True)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from flint import fmpq
from hypothesis import strategies as st

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface, KnotVector
from symgeom.exact.coerce import from_float

COORDINATE_BITS = 6
"""Coordinates are multiples of 2^-6 ..."""
COORDINATE_RANGE = 4
"""... in [-4, 4]."""
WEIGHT_BITS = 3
"""Weights are multiples of 2^-3 in [1/4, 4]."""
KNOT_BITS = 5
"""Interior knots are at multiples of 2^-5 of the domain's length."""


def dyadics(min_value: int = -COORDINATE_RANGE, max_value: int = COORDINATE_RANGE, bits: int = COORDINATE_BITS):
    """Rationals k / 2^bits in [min_value, max_value] (doubles exactly, for bits + log2(range) <= 53).

    >>> from hypothesis import find
    >>> find(dyadics(), lambda x: x > 1)
    65/64
    """
    d = 2**bits
    return st.integers(min_value * d, max_value * d).map(lambda k: fmpq(k, d))


def weights(bits: int = WEIGHT_BITS):
    """Positive weights k / 2^bits in [1/4, 4].

    >>> from hypothesis import find
    >>> find(weights(), lambda w: True)
    1/4
    """
    d = 2**bits
    return st.integers(max(1, d // 4), 4 * d).map(lambda k: fmpq(k, d))


@st.composite
def _point(draw, dimension: int, rational: bool) -> list[fmpq]:
    xs = [draw(dyadics()) for _ in range(dimension)]
    if not rational:
        return xs
    w = draw(weights())
    return [w, *(w * x for x in xs)]


@st.composite
def knot_vectors(
    draw,
    degree: int,
    min_pieces: int = 1,
    max_pieces: int = 4,
    max_multiplicity: int | None = None,
    domain: tuple[Any, Any] | None = (0, 1),
    clamped: bool | None = True,
) -> KnotVector:
    """Knot vectors of ``degree`` with ``min_pieces`` to ``max_pieces`` polynomial pieces; interior knot
    multiplicities from 1 to ``max_multiplicity`` (default: the degree, at least 1; at most degree + 1). The
    domain is ``domain`` (dyadic ends), or a random dyadic interval when None. Clamped (end knots of multiplicity
    degree + 1) by default; ``clamped=False``: the end knots spaced out beyond the domain; None: either.

    >>> from hypothesis import find
    >>> find(knot_vectors(3, min_pieces=3), lambda kv: True).breakpoints()
    [0, 1/32, 1/16, 1]
    >>> find(knot_vectors(2, clamped=False), lambda kv: True)
    KnotVector([-1/16, -1/32, 0, 1, 33/32, 17/16], degree=2)
    """
    top = max(1, degree) if max_multiplicity is None else max_multiplicity
    if not 1 <= top <= degree + 1:
        raise ValueError(f"max_multiplicity {top} is not between 1 and degree + 1 = {degree + 1}")
    if domain is None:
        a = draw(dyadics(-2, 2, 3))
        domain = (a, a + fmpq(draw(st.integers(1, 32)), 8))
    a, b = (x if isinstance(x, fmpq) else fmpq(x) for x in domain)
    n = 2**KNOT_BITS
    cuts = draw(st.sets(st.integers(1, n - 1), min_size=min_pieces - 1, max_size=max_pieces - 1))
    inner = [a + (b - a) * fmpq(k, n) for k in sorted(cuts)]
    mults = [draw(st.integers(1, top)) for _ in inner]
    if draw(st.booleans()) if clamped is None else clamped:
        return KnotVector.clamped(degree, [a, *inner, b], mults)
    h = (b - a) / n
    ks = [a - h * (degree - i) for i in range(degree + 1)]
    for x, m in zip(inner, mults):
        ks += [x] * m
    return KnotVector(ks + [b + h * i for i in range(degree + 1)], degree)


def _dimensions(dimensions: Sequence[int]):
    return st.sampled_from(list(dimensions))


def _rational(rational: bool | None):
    return st.booleans() if rational is None else st.just(bool(rational))


@st.composite
def bezier_curves(
    draw, min_degree: int = 1, max_degree: int = 4, dimensions: Sequence[int] = (2, 3), rational: bool | None = None
) -> BezierCurve:
    """Bezier curves, polynomial or rational (``rational=None``: either), in one of ``dimensions``.

    >>> from hypothesis import find
    >>> c = find(bezier_curves(rational=True), lambda c: True)
    >>> c.rational, c.degree, len(c.points[0]) in (3, 4)
    (True, 1, True)
    """
    n, d, r = draw(st.integers(min_degree, max_degree)), draw(_dimensions(dimensions)), draw(_rational(rational))
    return BezierCurve([draw(_point(d, r)) for _ in range(n + 1)], rational=r)


@st.composite
def bezier_surfaces(
    draw, min_degree: int = 1, max_degree: int = 3, dimensions: Sequence[int] = (3,), rational: bool | None = None
) -> BezierSurface:
    """Tensor-product Bezier surfaces of degrees ``min_degree`` to ``max_degree`` in each direction.

    >>> from hypothesis import find
    >>> s = find(bezier_surfaces(), lambda s: True)
    >>> s.degree, s.ncoords
    ((1, 1), 3)
    """
    m, n = draw(st.integers(min_degree, max_degree)), draw(st.integers(min_degree, max_degree))
    d, r = draw(_dimensions(dimensions)), draw(_rational(rational))
    net = [[draw(_point(d, r)) for _ in range(n + 1)] for _ in range(m + 1)]
    return BezierSurface(net, rational=r)


@st.composite
def bspline_curves(
    draw,
    min_degree: int = 1,
    max_degree: int = 3,
    min_pieces: int = 1,
    max_pieces: int = 4,
    max_multiplicity: int | None = None,
    dimensions: Sequence[int] = (2, 3),
    rational: bool | None = False,
    domain: tuple[Any, Any] | None = (0, 1),
    clamped: bool | None = True,
) -> BSplineCurve:
    """B-spline curves (``rational=True``: NURBS; None: either) on knot vectors of :func:`knot_vectors`
    (clamped by default).

    >>> from hypothesis import find
    >>> c = find(bspline_curves(min_pieces=3), lambda c: True)
    >>> c.degree, [str(k) for k in c.knots]
    (1, ['0', '0', '1/32', '1/16', '1', '1'])
    """
    k = draw(st.integers(min_degree, max_degree))
    top = None if max_multiplicity is None else min(max_multiplicity, k + 1)
    kv = draw(knot_vectors(k, min_pieces, max_pieces, top, domain, clamped))
    d, r = draw(_dimensions(dimensions)), draw(_rational(rational))
    return BSplineCurve(k, kv, [draw(_point(d, r)) for _ in range(kv.num_points)], rational=r)


@st.composite
def bspline_surfaces(
    draw,
    min_degree: int = 1,
    max_degree: int = 3,
    min_pieces: int = 1,
    max_pieces: int = 3,
    max_multiplicity: int | None = None,
    dimensions: Sequence[int] = (3,),
    rational: bool | None = False,
    domain: tuple[Any, Any] | None = (0, 1),
    clamped: bool | None = True,
) -> BSplineSurface:
    """Tensor-product B-spline surfaces (``rational=True``: NURBS) on knot vectors of :func:`knot_vectors`,
    pieces counted per direction.

    >>> from hypothesis import find
    >>> s = find(bspline_surfaces(rational=True), lambda s: True)
    >>> s.rational, s.degree, len(s.points), len(s.points[0][0])
    (True, (1, 1), 2, 4)
    """
    ku, kv = (
        draw(
            st.integers(min_degree, max_degree).flatmap(
                lambda k: knot_vectors(
                    k,
                    min_pieces,
                    max_pieces,
                    None if max_multiplicity is None else min(max_multiplicity, k + 1),
                    domain,
                )
            )
        )
        for _ in range(2)
    )
    d, r = draw(_dimensions(dimensions)), draw(_rational(rational))
    net = [[draw(_point(d, r)) for _ in range(kv.num_points)] for _ in range(ku.num_points)]
    return BSplineSurface([ku.degree, kv.degree], [ku, kv], net, rational=r)


def nurbs_curves(**kwargs: Any):
    """:func:`bspline_curves` with positive weights (rational).

    >>> from hypothesis import find
    >>> find(nurbs_curves(), lambda c: True).rational
    True
    """
    return bspline_curves(rational=True, **kwargs)


def nurbs_surfaces(**kwargs: Any):
    """:func:`bspline_surfaces` with positive weights (rational).

    >>> from hypothesis import find
    >>> find(nurbs_surfaces(), lambda s: True).rational
    True
    """
    return bspline_surfaces(rational=True, **kwargs)


def curves(dimensions: Sequence[int] = (2, 3), rational: bool | None = None, max_degree: int = 3):
    """Any of the curves above: Bezier or B-spline, polynomial or rational (``rational=None``).

    >>> from hypothesis import find
    >>> isinstance(find(curves(), lambda c: isinstance(c, BSplineCurve)), BSplineCurve)
    True
    """
    return st.one_of(
        bezier_curves(max_degree=max_degree, dimensions=dimensions, rational=rational),
        bspline_curves(max_degree=max_degree, dimensions=dimensions, rational=rational),
    )


def surfaces(dimensions: Sequence[int] = (3,), rational: bool | None = None, max_degree: int = 3):
    """Any of the surfaces above: Bezier or B-spline, polynomial or rational (``rational=None``).

    >>> from hypothesis import find
    >>> isinstance(find(surfaces(), lambda s: isinstance(s, BezierSurface)), BezierSurface)
    True
    """
    return st.one_of(
        bezier_surfaces(max_degree=max_degree, dimensions=dimensions, rational=rational),
        bspline_surfaces(max_degree=max_degree, dimensions=dimensions, rational=rational),
    )


def _domains(obj: Any) -> list[tuple[fmpq, fmpq, list[fmpq]]]:
    """(a, b, breakpoints with the ends) per parameter direction."""
    if isinstance(obj, BezierCurve):
        return [(fmpq(0), fmpq(1), [fmpq(0), fmpq(1)])]
    if isinstance(obj, BezierSurface):
        return [(fmpq(0), fmpq(1), [fmpq(0), fmpq(1)])] * 2
    if isinstance(obj, BSplineCurve):
        return [(*obj.domain, obj.knots.breakpoints())]
    if isinstance(obj, BSplineSurface):
        return [(*kv.domain, kv.breakpoints()) for kv in (obj.knots_u, obj.knots_v)]
    raise TypeError(f"no parameter domain for {type(obj).__name__}")


def _direction(a: fmpq, b: fmpq, knots: list[fmpq]):
    """One parameter: a random double in [a, b], a breakpoint, or a double next to one (inside [a, b])."""
    lo, hi = float(a), float(b)
    near = sorted(
        {x for k in map(float, knots) for x in (math.nextafter(k, -math.inf), math.nextafter(k, math.inf))}
        - set(map(float, knots))
    )
    near = [x for x in near if a <= from_float(x) <= b]
    return st.one_of(
        st.floats(lo, hi, allow_nan=False, allow_infinity=False),
        st.sampled_from([float(k) for k in knots]),
        st.sampled_from(near),
    ).map(lambda x: x + 0.0)  # no -0.0


def parameters(obj: Any):
    """Parameters of ``obj`` as a tuple of doubles (``(t,)`` or ``(u, v)``), each drawn from random doubles in
    the domain, the breakpoints (knots: where a peer's span search and the oracle's ``side`` matter), and the
    doubles just below and above them. The oracle reads each double exactly (:func:`symgeom.testing.reference`);
    a breakpoint that is not a double (not from these strategies) is rounded to the nearest one.

    >>> from hypothesis import find
    >>> c = BSplineCurve(1, [0, 0, "1/2", 1, 1], [[0], [1], [0]])
    >>> find(parameters(c), lambda p: 0 < abs(p[0] - 0.5) < 1e-15)
    (0.49999999999999994,)
    """
    return st.tuples(*(_direction(a, b, ks) for a, b, ks in _domains(obj)))


def with_parameters(objects, min_size: int = 1, max_size: int = 6):
    """``(object, [parameters, ...])`` pairs: an object of the strategy ``objects`` and a list of its
    :func:`parameters`.

    >>> from hypothesis import find
    >>> obj, at = find(with_parameters(bezier_curves()), lambda pair: True)
    >>> isinstance(obj, BezierCurve), at
    (True, [(0.0,)])
    """
    return objects.flatmap(
        lambda obj: st.tuples(st.just(obj), st.lists(parameters(obj), min_size=min_size, max_size=max_size))
    )


def exported(objects, peer: str = "splipy"):
    """``(exact object, the peer's object)`` pairs: ``peer`` is ``splipy``, ``geomdl``, ``arrays`` or ``occ``
    (the converters ``to_splipy``, ``to_geomdl``, ``to_arrays``, ``to_occ`` of :mod:`symgeom.interop`; the peer's
    package is imported when the first example is drawn; ``occ`` needs the ``cad`` extra).

    >>> from hypothesis import find
    >>> obj, peer = find(exported(bspline_curves(), "splipy"), lambda pair: True)
    >>> type(peer).__name__, float(peer(0.5)[0]) == float(obj(fmpq(1, 2))[0])
    ('Curve', True)
    """
    if peer not in ("splipy", "geomdl", "arrays", "occ"):
        raise ValueError(f"unknown peer {peer!r}: splipy, geomdl, arrays or occ")

    def pair(obj: Any) -> tuple[Any, Any]:
        from symgeom import interop

        return obj, getattr(interop, f"to_{peer}")(obj)

    return objects.map(pair)


__all__ = [
    "bezier_curves",
    "bezier_surfaces",
    "bspline_curves",
    "bspline_surfaces",
    "curves",
    "dyadics",
    "exported",
    "knot_vectors",
    "nurbs_curves",
    "nurbs_surfaces",
    "parameters",
    "surfaces",
    "weights",
    "with_parameters",
]
