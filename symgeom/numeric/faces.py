"""Base surfaces ("faces") of the numeric layer and their foot points.

The foot point of p on a face is its closest point f, with the oriented unit normal n and the signed distance d,
``p = f + d n`` (Jaiswal et al. 2001, "dropping normals"; the ball lies on the side the normals point to,
``d = r > 0``), the orientations being those of :mod:`symgeom.laguerre`. :class:`Foot` is the result;
:class:`Face` the interface of :mod:`symgeom.numeric.quadrics` and :mod:`symgeom.numeric.parametric`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from symgeom.errors import InputError
from symgeom.numeric.context import real_value


class FootError(ArithmeticError):
    """A foot point is undefined or not unique (a point on a cone's axis, at a sphere's centre, a singular
    parametrization); the marcher turns it into a :class:`~symgeom.errors.MarchingError`."""


@dataclass
class Foot:
    """The foot point of ``query`` on a face: ``point``, oriented unit ``normal``, signed ``distance`` (query = point
    + distance * normal), surface ``params`` and ``excess`` (> 0: outside the domain by that much, relative)."""

    query: tuple
    point: tuple
    normal: tuple
    distance: Any
    params: tuple
    excess: float = 0.0
    iterations: int = 0
    extra: dict = field(default_factory=dict)

    @property
    def inside(self) -> bool:
        return self.excess <= 0

    def gap(self) -> float:
        """The unsigned distance |query - point| as a float."""
        return sum((float(a) - float(b)) ** 2 for a, b in zip(self.query, self.point)) ** 0.5


class Face:
    """Interface of an oriented base surface with a (possibly unbounded) domain."""

    kind: str = "face"
    label: str = "face"

    def foot(self, p: tuple, ctx: Any, hint: Foot | None = None) -> Foot:
        """The foot point of p; ``hint`` (a previous foot nearby) makes a local projection fast."""
        raise NotImplementedError

    def global_foot(self, p: tuple, ctx: Any) -> Foot:
        """The closest point of the whole face (not a local one)."""
        return self.foot(p, ctx)

    def curvatures(self, foot: Foot, ctx: Any) -> tuple:
        """The principal curvatures at the foot point, positive where the face bends towards its normal
        (concave as seen from the ball): a ball of radius r fits locally iff r * max(k) < 1."""
        raise NotImplementedError

    def excess_at(self, point: tuple, params: tuple) -> float:
        """How far (params, point) lies outside the domain (> 0 outside), in units of the domain size."""
        return 0.0

    def samples(self, n: int, ctx: Any) -> list[list[tuple]]:
        """An n x n grid of (params, point) over the domain, for the search of a starting point."""
        raise NotImplementedError

    def grid(self, us: Any, vs: Any, ctx: Any) -> list[list[tuple]]:
        """The samples (params, point) at the parameters us x vs."""
        return [[((u, v), self.evaluate((u, v), ctx)[0]) for v in vs] for u in us]

    def evaluate(self, params: tuple, ctx: Any) -> tuple[tuple, tuple]:
        """(point, oriented unit normal) at surface parameters."""
        raise NotImplementedError

    def scale(self) -> float:
        """A characteristic length of the face (for relative tolerances)."""
        return 1.0

    def bounded(self) -> bool:
        return True

    def describe(self) -> dict:
        raise NotImplementedError


def box_excess(point: tuple, bounds: tuple | None) -> float:
    """How far a point lies outside an axis-parallel box ((lo), (hi)), relative to the box's diagonal."""
    if bounds is None:
        return -1.0
    lo, hi = bounds
    diag = max(sum((float(h) - float(l)) ** 2 for l, h in zip(lo, hi)) ** 0.5, 1e-300)
    e = max(max(float(l) - float(x), float(x) - float(h)) for x, l, h in zip(point, lo, hi))
    return e / diag


def parse_bounds(b: Any, where: str = "bounds") -> tuple | None:
    """``[[xmin, ymin, zmin], [xmax, ymax, zmax]]`` (exact strings or ints) as a pair of float tuples; ``where``
    names the value in messages (a JSON Pointer).

    >>> bounds = parse_bounds([["-1", "-1", "-1"], ["1", "1", "1"]])
    >>> bounds, box_excess((3, 0, 0), bounds) > 0
    (((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0)), True)
    """
    if b is None:
        return None
    if not isinstance(b, (list, tuple)) or len(b) != 2 or any(not isinstance(x, list) or len(x) != 3 for x in b):
        raise InputError(f"{where}: must be [[xmin, ymin, zmin], [xmax, ymax, zmax]]")
    lo = tuple(real_value(x, f"{where}/0/{i}") for i, x in enumerate(b[0]))
    hi = tuple(real_value(x, f"{where}/1/{i}") for i, x in enumerate(b[1]))
    if any(not h > lo_ for lo_, h in zip(lo, hi)):
        raise InputError(f"{where}: every minimum must be below its maximum")
    if any(abs(x) > 1e12 for x in (*lo, *hi)):
        raise InputError(f"{where}: coordinates beyond 1e12 (the marcher works in floats)")
    return lo, hi


__all__ = ["Face", "Foot", "FootError", "box_excess", "parse_bounds"]
