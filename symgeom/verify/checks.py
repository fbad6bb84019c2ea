"""Helpers for derivations and tests: exact checks that raise, and reproducible random rational data.

>>> src = RationalSource(7)
>>> agree_at(lambda x: (x + 1) ** 2, lambda x: x * x + 2 * x + 1, [[src.rational()] for _ in range(5)], "square")
5
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from typing import Any

from flint import fmpq

from symgeom.errors import VerificationError


def check(condition: bool, message: str) -> None:
    """Raise :class:`VerificationError` with ``message`` unless ``condition`` holds."""
    if not condition:
        raise VerificationError(message)


def check_equal(a: Any, b: Any, what: str) -> None:
    if not a == b:
        raise VerificationError(f"{what}: {a} != {b}")


class RationalSource:
    """Reproducible random rationals (seeded), for Schwartz-Zippel style identity checks."""

    def __init__(self, seed: int = 20261213, num: int = 1000, den: int = 1000):
        self.rng = random.Random(seed)
        self.num = num
        self.den = den

    def rational(self) -> fmpq:
        return fmpq(self.rng.randint(-self.num, self.num), self.rng.randint(1, self.den))

    def unit(self) -> fmpq:
        """A random rational in [0, 1]."""
        d = self.rng.randint(1, self.den)
        return fmpq(self.rng.randint(0, d), d)

    def positive(self) -> fmpq:
        return fmpq(self.rng.randint(1, self.num), self.rng.randint(1, self.den))

    def vector(self, n: int) -> list[fmpq]:
        return [self.rational() for _ in range(n)]

    def points(self, count: int, dim: int) -> list[list[fmpq]]:
        return [self.vector(dim) for _ in range(count)]

    def net(self, m: int, n: int, dim: int) -> list[list[list[fmpq]]]:
        return [[self.vector(dim) for _ in range(n + 1)] for _ in range(m + 1)]

    def weight_points(self, count: int, dim: int) -> list[list[fmpq]]:
        return [[self.positive(), *self.vector(dim)] for _ in range(count)]


def agree_at(f: Callable[..., Any], g: Callable[..., Any], params: Sequence[Sequence[Any]], what: str) -> int:
    """Check f(*p) == g(*p) exactly at every parameter tuple; returns the number of points checked."""
    for p in params:
        a, b = f(*p), g(*p)
        if a != b:
            raise VerificationError(f"{what}: differs at {tuple(str(x) for x in p)}: {a} != {b}")
    return len(params)


def sampled_note(count: int, what: str = "random rational points", degree: int | str | None = None) -> str:
    """The phrase the evidence of a ``sampled`` verdict carries: how many points (or instances) were evaluated
    exactly and the degree bound that makes that convincing (Schwartz-Zippel: a nonzero polynomial of degree <= D
    vanishes at a random point of S^n with probability <= D/|S|), or that the bound is not computed."""
    bound = f"degree bound {degree}" if degree is not None else "degree bound not computed"
    return f"sampled: {count} {what}, {bound}"


__all__ = ["RationalSource", "agree_at", "check", "check_equal", "sampled_note"]
