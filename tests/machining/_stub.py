"""Test-only helpers: uniform isocurves in the shape of :class:`symgeom.machining.isocurves.Coverage`."""

from __future__ import annotations

from flint import fmpq

from symgeom.machining.isocurves import Coverage, Isocurve


def uniform_coverage(surface, n: int, direction: str = "u") -> Coverage:
    """n + 1 complete passes at levels k / n (the unit parameter square), no certified pairs."""
    curves = [Isocurve(fmpq(k, n), fmpq(0), fmpq(1), direction) for k in range(n + 1)]
    return Coverage(surface, direction, curves, [], None, None, None, fmpq(0))
