"""Knot vectors with exact rational knots, and Elber's knot rule for products (Elber 1992, sec. 2.1.3).

Conventions (elber.md, "Notation"): 0-based knots t_0 <= ... <= t_{n+k} for n control points of degree k;
B_{i,k} is supported on [t_i, t_{i+k+1}); the domain is [t_k, t_n]. The node (Greville) values are
xi_i = (t_{i+1} + ... + t_{i+k}) / k.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import fmpq

from symgeom.errors import InputError
from symgeom.exact.coerce import to_rational


class KnotVector:
    """A non-decreasing sequence of exact rational knots for splines of a given degree."""

    __slots__ = ("degree", "knots")

    def __init__(self, knots: Sequence[Any], degree: int):
        if not isinstance(degree, int) or isinstance(degree, bool) or degree < 0:
            raise InputError(f"degree must be a non-negative int, got {degree!r}")
        ks = [to_rational(x, "knot") for x in knots]
        if len(ks) < 2 * (degree + 1):
            raise InputError(f"a degree-{degree} knot vector needs at least {2 * (degree + 1)} knots, got {len(ks)}")
        for a, b in zip(ks, ks[1:]):
            if b < a:
                raise InputError(f"knots must be non-decreasing ({a} > {b})")
        self.knots = tuple(ks)
        self.degree = degree
        for x in self.distinct():
            if self.multiplicity(x) > degree + 1:
                raise InputError(f"knot {x} has multiplicity {self.multiplicity(x)} > degree + 1 = {degree + 1}")
        if not self.domain[0] < self.domain[1]:
            raise InputError("the spline domain [t_k, t_n] is empty")

    # -- structure -----------------------------------------------------------------------------------------
    def __len__(self) -> int:
        return len(self.knots)

    def __getitem__(self, i):
        return self.knots[i]

    def __iter__(self):
        return iter(self.knots)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, KnotVector) and self.knots == other.knots and self.degree == other.degree

    def __hash__(self) -> int:
        return hash((self.knots, self.degree))

    def __repr__(self) -> str:
        return f"KnotVector([{', '.join(str(k) for k in self.knots)}], degree={self.degree})"

    @property
    def num_points(self) -> int:
        """Number of control points (basis functions) n."""
        return len(self.knots) - self.degree - 1

    @property
    def domain(self) -> tuple[fmpq, fmpq]:
        return self.knots[self.degree], self.knots[len(self.knots) - self.degree - 1]

    def distinct(self) -> list[fmpq]:
        out: list[fmpq] = []
        for k in self.knots:
            if not out or out[-1] != k:
                out.append(k)
        return out

    def multiplicity(self, x: Any) -> int:
        v = to_rational(x, "knot")
        return sum(1 for k in self.knots if k == v)

    def breakpoints(self) -> list[fmpq]:
        """Distinct knot values inside the domain, end points included."""
        a, b = self.domain
        return [x for x in self.distinct() if a <= x <= b]

    def span_index(self, t: Any) -> int:
        """The index j with t_j <= t < t_{j+1} (the last span for t at the right end of the domain)."""
        v = to_rational(t, "parameter")
        a, b = self.domain
        if not a <= v <= b:
            raise InputError(f"parameter {v} outside the domain [{a}, {b}]")
        k, n = self.degree, self.num_points
        if v == b:
            j = n - 1
            while self.knots[j] == self.knots[j + 1]:
                j -= 1
            return j
        for j in range(k, n):
            if self.knots[j] <= v < self.knots[j + 1]:
                return j
        raise InputError(f"no knot span holds {v}")  # pragma: no cover

    def greville(self) -> list[fmpq]:
        """Node values xi_i = (t_{i+1} + ... + t_{i+k}) / k (for k = 0 the span mid points).

        >>> KnotVector.clamped(2, [0, 1, 2]).greville()
        [0, 1/2, 3/2, 2]
        """
        k = self.degree
        if k == 0:
            return [(self.knots[i] + self.knots[i + 1]) / 2 for i in range(self.num_points)]
        return [sum(self.knots[i + 1 : i + k + 1], fmpq(0)) / k for i in range(self.num_points)]

    def is_clamped(self) -> bool:
        """True if both end knots have multiplicity degree + 1 (an open knot vector)."""
        k = self.degree
        return self.knots[0] == self.knots[k] and self.knots[-1] == self.knots[-1 - k]

    @classmethod
    def clamped(cls, degree: int, breakpoints: Sequence[Any], multiplicities: Sequence[int] | None = None):
        """Open knot vector with end multiplicity degree + 1 and the given interior multiplicities (default 1)."""
        bp = [to_rational(x, "breakpoint") for x in breakpoints]
        if len(bp) < 2:
            raise InputError("need at least two breakpoints")
        mults = list(multiplicities) if multiplicities is not None else [1] * (len(bp) - 2)
        if len(mults) != len(bp) - 2:
            raise InputError("one multiplicity per interior breakpoint")
        ks = [bp[0]] * (degree + 1)
        for x, m in zip(bp[1:-1], mults):
            ks += [x] * m
        ks += [bp[-1]] * (degree + 1)
        return cls(ks, degree)

    @classmethod
    def bezier(cls, degree: int, a: Any = 0, b: Any = 1):
        return cls([a] * (degree + 1) + [b] * (degree + 1), degree)


def product_knots(t1: KnotVector, t2: KnotVector) -> KnotVector:
    """Elber's knot rule for the product of splines (sec. 2.1.3), with the omission fixed.

    Order O = O1 + O2 - 1. At each distinct knot value, the continuity of the product is the minimum of the
    factors' continuities C^i = O^i - mu^i - 1 (a value that is a knot of only one factor takes that factor's
    continuity: the other is C^infinity there); its multiplicity in the product is O - C - 1. Both factors must
    be clamped and share their domain."""
    if not (t1.is_clamped() and t2.is_clamped()):
        raise InputError("the knot rule needs clamped (open) knot vectors; clamp them first")
    if t1.domain != t2.domain:
        raise InputError(f"factors have different domains {t1.domain} and {t2.domain}")
    k = t1.degree + t2.degree
    order = k + 1
    values = sorted(set(t1.distinct()) | set(t2.distinct()))
    a, b = t1.domain
    knots: list[fmpq] = []
    for lam in values:
        if lam in (a, b):
            knots += [lam] * order
            continue
        cs = []
        for t in (t1, t2):
            mu = t.multiplicity(lam)
            if mu:
                cs.append(t.degree + 1 - mu - 1)
        c = min(cs)
        knots += [lam] * (order - c - 1)
    return KnotVector(knots, k)


__all__ = ["KnotVector", "product_knots"]
