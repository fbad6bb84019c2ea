"""Exact real roots of univariate rational polynomials: isolation (rational roots exactly, the others in
intervals with rational ends, by the Bernstein form of Descartes' rule of signs on the square-free factors),
counting on the whole real line or on an interval, and exact positivity tests built on them.

Used for the global conditions of Dahl 2014 that sampling cannot certify: R^2 kappa(t)^2 < 1 for all t
(Thm 3.26, (3.47)) and ||f'(t)||^2 > 0 (Rem. 1.2).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from flint import fmpq, fmpq_poly

from symgeom.errors import InputError
from symgeom.exact.bernstein import power_to_bernstein
from symgeom.exact.coerce import to_rational
from symgeom.exact.field import Scalar
from symgeom.exact.vectors import sign


def sign_variations(coeffs: list[Scalar]) -> int:
    """Number of sign changes in a coefficient sequence (zeros skipped)."""
    signs = [s for s in (sign(c) for c in coeffs) if s]
    return sum(1 for a, b in zip(signs, signs[1:]) if a != b)


def split_half(c: list) -> tuple[list, list]:
    """Split Bernstein coefficients at 1/2 (exact de Casteljau).

    >>> split_half([0, 1])
    ([0, 1/2], [1/2, 1])
    """
    left, right = [c[0]], [c[-1]]
    level = list(c)
    half = fmpq(1, 2)
    while len(level) > 1:
        level = [(x + y) * half for x, y in zip(level, level[1:])]
        left.append(level[0])
        right.append(level[-1])
    right.reverse()
    return left, right


class UndecidedRootError(InputError):
    """Bernstein subdivision reached its depth without separating the roots (a double root or two roots closer
    than the requested width); ``at`` is the left end of the interval where it stopped."""

    def __init__(self, at: Any) -> None:
        super().__init__(f"roots not separated near {at}")
        self.at = at


def bernstein_root_intervals(
    c: list, width: Any = None, max_depth: int = 48, lo: Any = 0, hi: Any = 1
) -> list[tuple[Any, Any]]:
    """The real roots in [lo, hi] of a polynomial given by its Bernstein coefficients ``c`` on [lo, hi], over any
    exact ordered field (rationals, Q(sqrt d)), in increasing order: exact roots as (x, x) at the ends and at
    dyadic points, the others in intervals (a, b) holding exactly one root (one sign variation, Descartes' rule on
    the Bernstein form) of width at most ``width`` (None: as isolated as the rule first says). The zero polynomial
    has none; :class:`UndecidedRootError` when ``max_depth`` halvings do not separate them (a multiple root, or
    roots closer than ``width``).

    >>> bernstein_root_intervals([1, -2, 1], "1/4")  # 6 t^2 - 6 t + 1: roots (3 -+ sqrt 3)/6
    [(0, 1/4), (3/4, 1)]
    >>> bernstein_root_intervals([1, -1, 1], "1/4")  # (1 - 2 t)^2: the double root, exactly
    [(1/2, 1/2)]
    """
    w = None if width is None else to_rational(width)
    lo, hi = to_rational(lo), to_rational(hi)
    if all(sign(x) == 0 for x in c):
        return []
    out: list[tuple[Any, Any]] = [(lo, lo)] if sign(c[0]) == 0 else []
    stack: list = [(lo, hi, c, 0)]  # pieces to look at, and exact roots (a, a) in their place in the order
    while stack:
        item = stack.pop()
        if len(item) == 2:
            out.append(item)
            continue
        a, b, cc, depth = item
        v = sign_variations(cc)
        if v == 0:
            continue
        if v == 1 and (w is None or b - a <= w):
            out.append((a, b))
            continue
        if depth >= max_depth:
            raise UndecidedRootError(a)
        left, right = split_half(cc)
        mid = (a + b) / 2
        stack.append((mid, b, right, depth + 1))
        if sign(left[-1]) == 0:
            stack.append((mid, mid))
        stack.append((a, mid, left, depth + 1))
    if sign(c[-1]) == 0:
        out.append((hi, hi))
    return out


@dataclass
class Root:
    """A real root in [0, 1] of a scalar curve: exact (``lo == hi``, a rational) or isolated in ``(lo, hi)``
    as the only root there of the square-free polynomial ``poly`` (in the curve parameter)."""

    lo: fmpq
    hi: fmpq
    multiplicity: int
    poly: fmpq_poly = field(repr=False)

    @property
    def is_exact(self) -> bool:
        return self.lo == self.hi

    @property
    def value(self) -> fmpq:
        if not self.is_exact:
            raise InputError("the root is irrational: use .refine(width) / float(root) / .interval")
        return self.lo

    @property
    def interval(self) -> tuple[fmpq, fmpq]:
        return self.lo, self.hi

    def refine(self, width: Any) -> Root:
        """Shrink the isolating interval to width <= ``width`` by exact bisection (in place; returns self)."""
        w = to_rational(width, "width")
        if w <= 0:
            raise InputError("width must be positive")
        if self.is_exact:
            return self
        p = self.poly
        slo = sign(p(self.lo))
        while self.hi - self.lo > w:
            mid = (self.lo + self.hi) / 2
            sm = sign(p(mid))
            if sm == 0:
                self.lo = self.hi = mid
                break
            if sm == slo:
                self.lo = mid
            else:
                self.hi = mid
        return self

    def __float__(self) -> float:
        if self.is_exact:
            return int(self.lo.p) / int(self.lo.q)
        self.refine(fmpq(1, 2**60))
        m = (self.lo + self.hi) / 2
        return int(m.p) / int(m.q)

    def to_mpmath(self, dps: int = 30):
        import mpmath

        if not self.is_exact:
            self.refine(fmpq(1, 10 ** (dps + 5)))
        m = (self.lo + self.hi) / 2
        with mpmath.workdps(dps + 5):
            return mpmath.mpf(int(m.p)) / int(m.q)


def isolate_roots(p: fmpq_poly, lo: fmpq, hi: fmpq) -> list[Root]:
    """Roots of ``p`` in the closed interval [lo, hi], exact or isolated."""
    out: list[Root] = []
    if p.degree() <= 0:
        return out
    # rational roots first, exactly
    rest = p
    for r, m in p.roots():
        if lo <= r <= hi:
            out.append(Root(r, r, int(m), fmpq_poly([-r, 1])))
        rest = rest / fmpq_poly([-r, 1]) ** int(m)
    if rest.degree() > 0:
        _c, factors = rest.factor_squarefree()
        for f, m in factors:
            for a, b in _isolate_squarefree(f, lo, hi):
                out.append(Root(a, b, int(m), f))
    _separate(out)
    out.sort(key=lambda r: (r.lo, r.hi))
    return out


def _overlaps(r: Root, s: Root) -> bool:
    if r.is_exact and s.is_exact:
        return r.lo == s.lo
    if r.is_exact:
        return s.lo <= r.lo <= s.hi
    if s.is_exact:
        return r.lo <= s.lo <= r.hi
    return r.lo < s.hi and s.lo < r.hi


def _separate(roots: list[Root]) -> None:
    """Refine isolating intervals until all roots have pairwise disjoint intervals."""
    changed = True
    while changed:
        changed = False
        for i, r in enumerate(roots):
            if r.is_exact:
                continue
            for j, s in enumerate(roots):
                if i != j and _overlaps(r, s):
                    r.refine((r.hi - r.lo) / 2)
                    if not s.is_exact:
                        s.refine((s.hi - s.lo) / 2)
                    changed = True


def _bernstein_on(p: fmpq_poly, lo: fmpq, hi: fmpq) -> list[fmpq]:
    """Bernstein coefficients of p(lo + (hi - lo) s) on s in [0, 1]."""
    n = p.degree()
    q = p(fmpq_poly([lo, hi - lo]))
    coeffs = [q[k] for k in range(n + 1)]
    return power_to_bernstein(coeffs, n)


def _isolate_squarefree(f: fmpq_poly, lo: fmpq, hi: fmpq) -> list[tuple[fmpq, fmpq]]:
    """Isolating intervals in (lo, hi) for the roots of a square-free f without rational roots."""
    # square-free: Descartes bisection terminates; the depth bound is only a guard
    return bernstein_root_intervals(_bernstein_on(f, lo, hi), None, 100_000, lo, hi)


def _reverse(p: fmpq_poly) -> fmpq_poly:
    n = p.degree()
    return fmpq_poly([p[n - k] for k in range(n + 1)])


def _count_closed(p: fmpq_poly, lo: fmpq, hi: fmpq) -> list[fmpq | None]:
    """Roots of p in [lo, hi] (exact rational roots as values, irrational ones as None)."""
    return [r.lo if r.is_exact else None for r in isolate_roots(p, lo, hi)]


def _count(p: fmpq_poly, a: fmpq, b: fmpq, inc_a: bool, inc_b: bool) -> int:
    """Distinct roots of p in the interval from a to b (a <= b) with the given end inclusions."""
    if b < a or (a == b and not (inc_a and inc_b)):
        return 0
    rs = _count_closed(p, a, b)
    n = len(rs)
    if not inc_a and any(r is not None and r == a for r in rs):
        n -= 1
    if not inc_b and b != a and any(r is not None and r == b for r in rs):
        n -= 1
    return n


def real_root_count(p: fmpq_poly, lo: Any = None, hi: Any = None) -> int:
    """Number of distinct real roots of p in (lo, hi] (None: -infinity / +infinity).

    Exact Bernstein root isolation (:mod:`symgeom.bezier.zeros`) on the pieces (lo, hi] of (-inf, -1],
    (-1, 1] and (1, inf); the unbounded pieces go to [-1, 0) and (0, 1] through t -> 1/t."""
    if p.degree() <= 0:
        return 0
    lo_q = None if lo is None else lo if isinstance(lo, fmpq) else fmpq(lo)
    hi_q = None if hi is None else hi if isinstance(hi, fmpq) else fmpq(hi)
    if lo_q is not None and hi_q is not None and hi_q <= lo_q:
        return 0
    rev = _reverse(p)
    one, m1 = fmpq(1), fmpq(-1)
    count = 0
    # middle piece (max(lo, -1), min(hi, 1)]
    a = m1 if lo_q is None or lo_q < m1 else lo_q
    b = one if hi_q is None or hi_q > one else hi_q
    inc_a = lo_q is None or lo_q < m1  # -1 itself belongs to the left piece
    if a < b:
        count += _count(p, a, b, False, True)
    # left piece (lo, min(hi, -1)]: s = 1/t in [1/th, 1/lo)
    th = m1 if hi_q is None or hi_q > m1 else hi_q
    if lo_q is None or lo_q < th:
        s_lo = 1 / th
        s_hi = fmpq(0) if lo_q is None else 1 / lo_q
        count += _count(rev, s_lo, s_hi, True, False)
    # right piece (max(lo, 1), hi]: s = 1/t in [1/hi, 1/tl) (s > 0)
    tl = one if lo_q is None or lo_q < one else lo_q
    if hi_q is None or hi_q > tl:
        s_hi = 1 / tl
        s_lo = fmpq(0) if hi_q is None else 1 / hi_q
        count += _count(rev, s_lo, s_hi, hi_q is not None, False)
    del inc_a
    return count


def positive_on(p: fmpq_poly, lo: Any = None, hi: Any = None, open_ends: bool = True) -> bool:
    """True if p > 0 on the interval (lo, hi) (on [lo, hi] if ``open_ends`` is False), exactly.
    None stands for -infinity / +infinity."""
    if p.is_zero():
        return False
    lo_q = None if lo is None else lo if isinstance(lo, fmpq) else fmpq(lo)
    hi_q = None if hi is None else hi if isinstance(hi, fmpq) else fmpq(hi)
    inner = real_root_count(p, lo_q, hi_q)  # roots in (lo, hi]
    if hi_q is not None and p(hi_q) == 0:
        inner -= 1
        if not open_ends:
            return False
    if lo_q is not None and not open_ends and p(lo_q) == 0:
        return False
    if inner > 0:
        return False
    if lo_q is not None and hi_q is not None:
        x = (lo_q + hi_q) / 2
    elif lo_q is not None:
        x = lo_q + 1
    elif hi_q is not None:
        x = hi_q - 1
    else:
        x = fmpq(0)
    return p(x) > 0


__all__ = [
    "Root",
    "UndecidedRootError",
    "bernstein_root_intervals",
    "isolate_roots",
    "positive_on",
    "real_root_count",
    "sign_variations",
    "split_half",
]
