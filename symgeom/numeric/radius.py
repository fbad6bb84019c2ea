"""Radius laws r(theta) = c / f(theta) of Jaiswal et al. 2001, eq. (8) (after Chuang and Hwang 1997), theta the
angle between the normals dropped from the ball centre: ``constant:R`` (r = R), ``arc-length:C`` (r = C / theta:
the cross-section arc between the contact points has length C) and ``range:C`` (r = C / tan(theta / 2): the
contact points lie at distance C from the edge of the tangent planes), re-derived in ``derivations/jaiswal2001.py``.
The constant is exact (written to the output exactly); the law is evaluated in the marching context's numbers.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from symgeom.errors import InputError
from symgeom.exact.field import exact
from symgeom.exact.grammar import number_to_string


class RadiusLaw:
    """r as a function of the angle theta between the normals (radians, 0 < theta < pi)."""

    kind = "law"

    def __init__(self, c: Any):
        try:
            self.c = exact(c) if not isinstance(c, float) else c
        except Exception as err:  # pragma: no cover - exact() gives InputError with a message
            raise InputError(f"radius constant {c!r}: {err}") from None
        if float(self.c) < 0:
            raise InputError(f"the radius constant must not be negative, got {c}")

    @property
    def constant(self) -> bool:
        return False

    def __call__(self, theta: Any, ctx: Any):
        raise NotImplementedError

    def derivative(self, theta: Any, ctx: Any):
        """dr/dtheta (for the marcher's diagnostics)."""
        raise NotImplementedError

    def describe(self) -> str:
        c = self.c if isinstance(self.c, float) else number_to_string(self.c)
        return f"{self.kind}:{c}"

    def __repr__(self) -> str:
        return f"RadiusLaw({self.describe()})"


class ConstantRadius(RadiusLaw):
    kind = "constant"

    @property
    def constant(self) -> bool:
        return True

    def __call__(self, theta, ctx):
        return ctx.num(self.c)

    def derivative(self, theta, ctx):
        return ctx.num(0)


class ArcLengthRadius(RadiusLaw):
    """r = c / theta (constant arc length of the cross-section)."""

    kind = "arc-length"

    def __call__(self, theta, ctx):
        if theta <= 0:
            raise ZeroDivisionError("the normals are parallel (theta = 0): r = c/theta is infinite")
        return ctx.num(self.c) / theta

    def derivative(self, theta, ctx):
        return -ctx.num(self.c) / theta**2


class RangeRadius(RadiusLaw):
    """r = c / tan(theta / 2) (constant range distance)."""

    kind = "range"

    def __call__(self, theta, ctx):
        if theta <= 0:
            raise ZeroDivisionError("the normals are parallel (theta = 0): r = c/tan(theta/2) is infinite")
        return ctx.num(self.c) / ctx.tan(theta / 2)

    def derivative(self, theta, ctx):
        t = ctx.tan(theta / 2)
        return -ctx.num(self.c) * (1 + t * t) / (2 * t * t)


class GeneralRadius(RadiusLaw):
    """r = c / f(theta) for a user function f (Python API), eq. (8)."""

    kind = "general"

    def __init__(self, c: Any, f: Callable[[Any, Any], Any], df: Callable[[Any, Any], Any] | None = None):
        super().__init__(c)
        self.f = f
        self.df = df

    def __call__(self, theta, ctx):
        v = self.f(theta, ctx)
        if v <= 0:
            raise ZeroDivisionError(f"f(theta) = {v} is not positive")
        return ctx.num(self.c) / v

    def derivative(self, theta, ctx):
        if self.df is None:
            h = ctx.const("1e-6")
            return (self(theta + h, ctx) - self(theta - h, ctx)) / (2 * h)
        return -ctx.num(self.c) * self.df(theta, ctx) / self.f(theta, ctx) ** 2


_LAWS = {"constant": ConstantRadius, "arc-length": ArcLengthRadius, "range": RangeRadius}


def parse_radius_law(text: str, what: str = "radius law") -> RadiusLaw:
    """``"arc-length:1"``, ``"range:1/2"`` or ``"constant:3/10"`` (the constant is exact, read by the input
    grammar); ``what`` names the option or JSON Pointer in messages.

    >>> from symgeom.numeric.context import FLOAT
    >>> law = parse_radius_law("arc-length:1")
    >>> law.describe(), abs(law(FLOAT.pi / 2, FLOAT) - 2 / FLOAT.pi) < 1e-15      # r = 1 / theta
    ('arc-length:1', True)
    """
    if not isinstance(text, str) or ":" not in text:
        raise InputError(f"{what}: a radius law is 'arc-length:C', 'range:C' or 'constant:R', got {text!r:.60}")
    kind, _, c = text.partition(":")
    kind = kind.strip()
    if kind not in _LAWS:
        raise InputError(
            f"{what}: unknown radius law {kind!r:.40}: use arc-length:C (r = C/theta), range:C (r = C/tan(theta/2)) "
            "or constant:R"
        )
    if not c.strip():
        raise InputError(f"{what}: the radius law {kind} needs a constant, e.g. {kind}:1")
    value = exact(c.strip(), what=what)
    if kind != "constant" and not value > 0:
        raise InputError(f"{what}: the constant of the radius law {kind} must be positive, got {c.strip()}")
    return _LAWS[kind](value)


def as_law(radius: Any) -> RadiusLaw:
    """A number (the constant radius) or a law."""
    if isinstance(radius, RadiusLaw):
        return radius
    if isinstance(radius, str) and ":" in radius:
        return parse_radius_law(radius)
    return ConstantRadius(radius)


__all__ = [
    "ArcLengthRadius",
    "ConstantRadius",
    "GeneralRadius",
    "RadiusLaw",
    "RangeRadius",
    "as_law",
    "parse_radius_law",
]
