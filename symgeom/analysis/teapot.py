"""The Utah teapot as exact Bezier patches, consistently oriented outward (Elber 1992, Figs. 4.8, 4.13, 6.15).

The Newell data (:mod:`symgeom.analysis.teapot_data`) are decimals, read as exact rationals. Its patches are
not consistently oriented, so the convex/concave split (which depends on the normal's side, sec. 4.2.1) needs
an orientation first: :func:`outward_orientation` compares the normal at the patch centre with the direction
from a reference point inside the solid -- the z-axis for the surfaces of revolution (rim, body, lid, bottom)
and the centre of the tube's cross-section, the midpoint of S(u, 0) and S(u, 1), for handle and spout, whose
v-isocurves are half cross-sections. The sign is decided exactly.

>>> P = teapot_patches()
>>> len(P), P[0](0, 0), group_of(13), outward_orientation(13, P[13])
(32, (7/5, 0, 12/5), 'handle', -1)
"""

from __future__ import annotations

from flint import fmpq

from symgeom.analysis.properties import SurfaceAnalysis
from symgeom.analysis.teapot_data import GROUPS, NEWELL_PATCHES
from symgeom.bezier import BezierSurface
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.vectors import add, dot, scale, sign, sub


def teapot_patches() -> list[BezierSurface]:
    """The 32 bicubic Bezier patches of the Newell teapot, exact."""
    return [BezierSurface([[list(p) for p in row] for row in patch]) for patch in NEWELL_PATCHES]


def group_of(index: int) -> str:
    for name, rng in GROUPS.items():
        if index in rng:
            return name
    raise InputError(f"the teapot has 32 patches (0..31), not {index}")


def _reference(group: str, patch: BezierSurface, u: fmpq, v: fmpq, p) -> list:
    if group in ("handle", "spout"):  # v-isocurves are half cross-sections of a tube
        return scale(fmpq(1, 2), add(patch(u, 0), patch(u, 1)))
    if group == "rim":  # u-isocurves are the profile of the lip, a half tube
        return scale(fmpq(1, 2), add(patch(0, v), patch(1, v)))
    return [fmpq(0), fmpq(0), p[2]]  # surfaces of revolution: the axis at the same height


def outward_orientation(index: int, patch: BezierSurface) -> int:
    """+1 if n = F_u x F_v points out of the teapot, -1 if inward: the exact sign of <n, p - ref> at the patch
    centre (the first of a few interior points where it is nonzero), ref as in the module docstring."""
    g = group_of(index)
    A = SurfaceAnalysis(patch)
    for u, v in ((fmpq(1, 2), fmpq(1, 2)), (fmpq(1, 3), fmpq(1, 2)), (fmpq(2, 3), fmpq(1, 3))):
        p = patch(u, v)
        s = sign(dot(sub(p, _reference(g, patch, u, v, p)), A.normal(u, v)))
        if s:
            return s
    raise DegenerateConfigurationError(f"teapot patch {index}: the normal is tangent to the radius at every probe")


def oriented_teapot() -> tuple[list[BezierSurface], list[int]]:
    """The patches and their outward orientations (+1 / -1, one per patch)."""
    P = teapot_patches()
    return P, [outward_orientation(k, S) for k, S in enumerate(P)]


__all__ = ["GROUPS", "group_of", "oriented_teapot", "outward_orientation", "teapot_patches"]
