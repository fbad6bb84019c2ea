"""A rolling-ball blend patch with everything needed to verify, export and reproduce it."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from symgeom import io
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.errors import DegenerateConfigurationError, FieldError, InputError
from symgeom.exact.field import exact, shrink
from symgeom.exact.vectors import sign
from symgeom.laguerre.regularity import describe_root, poles_in
from symgeom.laguerre.surfaces import NaturalQuadric


def parameter_interval(t0: Any, t1: Any, default: tuple[Any, Any] = (-1, 1), what: str = "parameter interval") -> tuple:
    """The exact interval [t0, t1] of the spine parameter (None: the default end), refused unless t0 < t1: a
    zero-width interval would give a curve, not a patch, and a reversed one is not an interval.

    >>> parameter_interval("1/2", None)
    (1/2, 1)
    """
    a = exact(default[0]) if t0 is None else shrink(exact(t0))
    b = exact(default[1]) if t1 is None else shrink(exact(t1))
    try:
        s = sign(shrink(b - a))
    except FieldError:
        return a, b  # symbolic ends: nothing to compare
    if s == 0:
        raise InputError(
            f"the {what} [{a}, {b}] has zero width (t0 = t1): the patch would be a single curve; give t0 < t1"
        )
    if s < 0:
        raise InputError(f"the {what} [{a}, {b}] is reversed (t0 > t1): give t0 < t1")
    return a, b


def check_spine_poles(spine: Any, t0: Any, t1: Any, var: str = "t") -> None:
    """Refuse a spine (exact rational functions of ``var``) with a pole in the closed interval [t0, t1]: the
    rolling ball would run off to infinity inside the blend. Decided exactly (root isolation of the
    denominators); symbolic or irrational data are left to the exact patch verification."""
    try:
        roots = poles_in(spine, var, t0, t1)
    except (FieldError, InputError):
        return
    if roots:
        raise DegenerateConfigurationError(
            f"the spine has a pole at {describe_root(roots[0], var)} in the parameter interval [{t0}, {t1}]: the "
            "blend would pass through infinity; choose an interval without poles"
        )


@dataclass
class BlendPatch:
    """A blend ``surface`` (rational Bezier, points[i][j]: i along the spine parameter t, j along u; u = 0 on
    ``surfaces[0]``), its ``spine`` (in the same t), ``radius`` or ``radius_curve``, the configuration name and
    the minimal bidegree the theory gives."""

    surface: BezierSurface
    spine: BezierCurve
    radius: Any
    surfaces: tuple[NaturalQuadric, NaturalQuadric]
    configuration: str
    bidegree_minimal: tuple[int, int] | None = None
    parameters: dict = field(default_factory=dict)
    radius_curve: BezierCurve | None = None
    bidegree_claimed: tuple[int, int] | None = None
    """The bidegree the construction claims to produce (defaults to ``bidegree_minimal``)."""

    @property
    def bidegree(self) -> tuple[int, int]:
        return self.surface.degree

    def verify(self, **kwargs: Any):
        """Run :func:`symgeom.canal.verify.verify_blend_patch` on this patch."""
        from symgeom.canal.verify import verify_blend_patch

        return verify_blend_patch(
            self.surface,
            self.spine,
            self.radius,
            self.surfaces[0],
            self.surfaces[1],
            bidegree=self.bidegree_claimed or self.bidegree_minimal,
            radius_curve=self.radius_curve,
            **kwargs,
        )

    def to_json(self) -> dict:
        d = io.to_dict(self.surface)
        d["spine"] = io.to_dict(self.spine)
        d["surfaces"] = [s.to_json() for s in self.surfaces]
        d["configuration"] = self.configuration
        d["bidegree_minimal"] = list(self.bidegree_minimal) if self.bidegree_minimal else None
        if self.radius is not None:
            d["radius"] = io.number_to_string(self.radius)
        if self.radius_curve is not None:
            d["radius_curve"] = io.to_dict(self.radius_curve)
        d["parameters"] = {
            k: io.number_to_string(v) if not isinstance(v, str) else v for k, v in self.parameters.items()
        }
        return d


__all__ = ["BlendPatch", "check_spine_poles", "parameter_interval"]
