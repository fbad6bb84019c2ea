"""Test points for kernels and oracles: the domain's corners, points next to every breakpoint, points on the
boundary, and random dyadic points inside, all exactly representable doubles (so the exact value at the
kernel's input is the exact value at the point).

A random coordinate is lo + (hi - lo) m / 2^p with p uniform in 1..53 and m uniform in 0..2^p, rounded to the
nearest double in [lo, hi]: short dyadics such as 3/8 (where Bernstein bases take simple values) and long
ones (53 significant bits) both occur. Breakpoints of B-splines get the doubles just below and just above them
(or the breakpoint itself), which is where a kernel's piece selection could go wrong. ``random.Random(seed)``
makes every set reproducible on every platform.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import product

from flint import fmpq

from symgeom.codegen.constants import double_to_fmpq, round_down, round_up, to_double
from symgeom.errors import InputError


@dataclass(frozen=True)
class Sample:
    point: tuple[fmpq, ...]
    kind: str  # "corner" | "breakpoint" | "edge" | "interior"


def sample_points(
    domain: Sequence[tuple[fmpq, fmpq]], n: int, seed: int = 0, breakpoints: Sequence[Sequence[fmpq]] = ()
) -> list[Sample]:
    """``n`` distinct test points (fewer only when the domain has fewer doubles), in the order corners,
    breakpoint neighbours, boundary, interior.

    >>> pts = sample_points([(fmpq(0), fmpq(1))], 4, breakpoints=[[fmpq(1, 3)]])
    >>> [(s.kind, s.point[0] < fmpq(1, 3)) for s in pts]  # the doubles next to the breakpoint 1/3
    [('corner', True), ('corner', False), ('breakpoint', True), ('breakpoint', False)]
    """
    if not isinstance(n, int) or n < 1:
        raise InputError(f"the number of points must be a positive int, got {n!r}")
    if n > 10**7:
        raise InputError("at most 10^7 points")
    rng = random.Random(seed)
    k = len(domain)
    lo = [round_up(a) for a, _b in domain]
    hi = [round_down(b) for _a, b in domain]
    if any(a > b for a, b in zip(lo, hi)):
        raise InputError("the domain contains no double")
    found: dict[tuple[fmpq, ...], str] = {}  # point: kind, in the order found

    def rand_coord(d: int) -> fmpq:
        a, b = domain[d]
        p = rng.randint(1, 53)
        m = rng.randint(0, 2**p)
        return double_to_fmpq(min(max(to_double(a + (b - a) * fmpq(m, 2**p)), lo[d]), hi[d]))

    def add(pt: Sequence[fmpq], kind: str) -> None:
        if len(found) < n:
            found.setdefault(tuple(pt), kind)

    for c in product(*[(double_to_fmpq(lo[d]), double_to_fmpq(hi[d])) for d in range(k)]):
        add(c, "corner")
    bps = list(breakpoints) + [()] * (k - len(breakpoints))
    for d in range(k):
        for b in bps[d]:
            for x in sorted({round_down(b), round_up(b)}):
                pt = [rand_coord(e) for e in range(k)]
                pt[d] = double_to_fmpq(x)
                add(pt, "breakpoint")
    edges = max(0, (n - len(found)) // 4) if k else 0
    for i in range(edges):
        d = i % k
        pt = [rand_coord(e) for e in range(k)]
        pt[d] = double_to_fmpq(lo[d] if (i // k) % 2 == 0 else hi[d])
        add(pt, "edge")
    tries = 0
    while len(found) < n and tries < 20 * n:
        add([rand_coord(d) for d in range(k)], "interior")
        tries += 1
    return [Sample(pt, kind) for pt, kind in found.items()]


__all__ = ["Sample", "sample_points"]
