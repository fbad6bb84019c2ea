"""Certified sign classification of parameter domains by exact subdivision (Elber 1992, sec. 2.2.1 and 4.2).

The convex hull property of the Bernstein basis decides signs: if every Bernstein coefficient of a polynomial
scalar patch is > 0 it is positive on the closed cell; if all are >= 0 and one is > 0 it is positive on the open
cell (every product B_i(u) B_j(v) is > 0 inside), so zeros can only lie on the cell's boundary; if all vanish the
patch vanishes identically. A quadtree (split at the midpoint of the longer side, as in Alg. 2.1) refines the
cells whose coefficients have mixed signs until a decision function labels them or they reach the tolerance,
where they are labelled ``"boundary"``: the union of boundary cells encloses every zero of the sign polynomials
(curves, isolated zeros, singular points), so a point outside them lies in a certified cell. Nothing here can
hang: the number of cells is bounded by ``max_cells`` and the tolerance.

Coefficients are kept as Python integers (the grid times a positive integer, which keeps every sign), and
the split at 1/2 is the de Casteljau algorithm without divisions.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from flint import fmpq

from symgeom.bezier.contour import split_grid
from symgeom.bezier.form import BernsteinForm
from symgeom.errors import FieldError, InputError, ResourceLimitError

POS, NEG, POS_OPEN, NEG_OPEN, ZERO, MIXED = "pos", "neg", "pos-open", "neg-open", "zero", "mixed"


class IntGrid:
    """Bernstein coefficients c[i][j] of a scalar polynomial patch on a cell, times a positive integer."""

    __slots__ = ("_status", "c")

    def __init__(self, c: list[list[int]]):
        self.c = c
        self._status: str | None = None

    @classmethod
    def from_form(cls, form: BernsteinForm) -> IntGrid:
        """From a polynomial scalar Bezier surface over Q (a rational surface: its numerator, positive weights
        required)."""
        if form.k != 2 or not form.is_scalar:
            raise InputError("sign grids are built from scalar Bezier surfaces")
        if not form.field.is_rational:
            raise FieldError(f"certified sign classification needs rational coefficients, not {form.field}")
        net = form.control_net()
        col = 1 if form.rational else 0
        if form.rational and any(p[0] <= 0 for row in net for p in row):
            raise InputError("the sign of a rational scalar surface is that of its numerator only for weights > 0")
        return cls(_integers([[p[col] for p in row] for row in net])[0])

    def status(self) -> str:
        """One of pos, neg (strict on the closed cell), pos-open, neg-open (strict on the open cell), zero
        (identically zero), mixed."""
        if self._status is None:
            has_pos = has_neg = has_zero = False
            for row in self.c:
                for x in row:
                    if x > 0:
                        has_pos = True
                    elif x < 0:
                        has_neg = True
                    else:
                        has_zero = True
                if has_pos and has_neg:
                    break
            if has_pos and has_neg:
                s = MIXED
            elif has_pos:
                s = POS_OPEN if has_zero else POS
            elif has_neg:
                s = NEG_OPEN if has_zero else NEG
            else:
                s = ZERO
            self._status = s
        return self._status

    def sign(self) -> int | None:
        """+1 / -1 if the patch has that strict sign inside the cell, 0 if it vanishes identically, else None."""
        return {POS: 1, POS_OPEN: 1, NEG: -1, NEG_OPEN: -1, ZERO: 0}.get(self.status())

    @staticmethod
    def _split(col: list[int]) -> tuple[list[int], list[int]]:
        n = len(col) - 1
        left = [0] * (n + 1)
        right = [0] * (n + 1)
        level = list(col)
        left[0] = level[0] << n
        right[n] = level[n] << n
        for r in range(1, n + 1):
            level = [level[k] + level[k + 1] for k in range(n + 1 - r)]
            left[r] = level[0] << (n - r)
            right[n - r] = level[-1] << (n - r)
        return left, right

    def split_u(self) -> tuple[IntGrid, IntGrid]:
        return tuple(IntGrid(*_reduced(h)) for h in split_grid(self.c, 0, IntGrid._split))

    def split_v(self) -> tuple[IntGrid, IntGrid]:
        return tuple(IntGrid(*_reduced(h)) for h in split_grid(self.c, 1, IntGrid._split))


class RatioGrid:
    """Numerator and weight coefficients (n_ij, w_ij) of a rational scalar patch on a cell, both times one
    positive integer, so that the ratios n_ij / w_ij are exact: with every w_ij > 0 the patch lies between the
    smallest and the largest ratio on the cell (Elber's coefficient bound)."""

    __slots__ = ("den", "num")

    def __init__(self, num: list[list[int]], den: list[list[int]]):
        self.num = num
        self.den = den

    @classmethod
    def from_form(cls, form: BernsteinForm) -> RatioGrid:
        if form.k != 2 or not form.is_scalar or not form.rational or not form.field.is_rational:
            raise InputError("ratio grids are built from rational scalar Bezier surfaces over Q")
        net = form.control_net()
        W, X = _integers([[p[0] for p in row] for row in net], [[p[1] for p in row] for row in net])
        return cls(X, W)

    def _split(self, direction: int) -> tuple[RatioGrid, RatioGrid]:
        (n0, n1), (d0, d1) = (split_grid(g, direction, IntGrid._split) for g in (self.num, self.den))
        return RatioGrid(*_reduced(n0, d0)), RatioGrid(*_reduced(n1, d1))

    def split_u(self) -> tuple[RatioGrid, RatioGrid]:
        return self._split(0)

    def split_v(self) -> tuple[RatioGrid, RatioGrid]:
        return self._split(1)

    def upper(self) -> fmpq | None:
        """max n_ij / w_ij if every weight coefficient is positive, else None."""
        best = None
        for rn, rd in zip(self.num, self.den):
            for n, d in zip(rn, rd):
                if d <= 0:
                    return None
                q = fmpq(n, d)
                if best is None or q > best:
                    best = q
        return best


def _integers(*grids: list[list[fmpq]]) -> list[list[list[int]]]:
    """The grids of rationals times the least common denominator of all their entries (signs and ratios kept)."""
    den = math.lcm(*(int(x.q) for g in grids for row in g for x in row))
    return [[[int(x.p) * (den // int(x.q)) for x in row] for row in g] for g in grids]


def _reduced(*grids: list[list[int]]) -> tuple[list[list[int]], ...]:
    """The integer grids divided by the gcd of all their entries."""
    g = 0
    for row in (row for grid in grids for row in grid):
        g = math.gcd(g, *row)
        if g == 1:
            return grids
    return tuple([[x // g for x in row] for row in grid] for grid in grids) if g > 1 else grids


@dataclass
class Cell:
    """A leaf of the classification: the exact cell [u0, u1] x [v0, v1] of the patch's unit square, its label
    and the signs that certify it (name -> +1, -1 or 0 for the sign polynomials that were decided)."""

    u0: fmpq
    u1: fmpq
    v0: fmpq
    v1: fmpq
    label: str
    signs: dict[str, int]

    @property
    def area(self) -> fmpq:
        return (self.u1 - self.u0) * (self.v1 - self.v0)

    @property
    def center(self) -> tuple[fmpq, fmpq]:
        return (self.u0 + self.u1) / 2, (self.v0 + self.v1) / 2


Decide = Callable[[Callable[[str], int | None]], str | None]


def classify_cells(
    polynomials: dict[str, BernsteinForm],
    decide: Decide,
    tolerance: fmpq,
    max_cells: int = 200_000,
) -> list[Cell]:
    """Subdivide the unit square until ``decide`` labels every cell or a cell is narrower than ``tolerance``
    (label ``"boundary"``).

    ``decide(sign)`` gets ``sign(name)`` (+1 / -1: that strict sign inside the cell, 0: identically zero, None:
    undecided on this cell) and returns a label or None (subdivide)."""
    if tolerance <= 0:
        raise InputError("the tolerance must be positive")
    roots = {k: IntGrid.from_form(p) for k, p in polynomials.items()}
    out: list[Cell] = []
    stack = [(fmpq(0), fmpq(1), fmpq(0), fmpq(1), roots)]
    count = 0
    while stack:
        u0, u1, v0, v1, grids = stack.pop()
        count += 1
        if count > max_cells:
            raise ResourceLimitError(f"classification exceeded {max_cells} cells; use a larger tolerance")
        used: dict[str, int | None] = {}

        def sign(name: str, grids=grids, used=used) -> int | None:
            s = grids[name].sign()
            used[name] = s
            return s

        label = decide(sign)
        if label is not None:
            out.append(Cell(u0, u1, v0, v1, label, {k: v for k, v in used.items() if v is not None}))
            continue
        if max(u1 - u0, v1 - v0) <= tolerance:
            out.append(Cell(u0, u1, v0, v1, "boundary", {k: v for k, v in used.items() if v is not None}))
            continue
        if u1 - u0 >= v1 - v0:
            um = (u0 + u1) / 2
            halves = {k: g.split_u() for k, g in grids.items()}
            stack.append((um, u1, v0, v1, {k: h[1] for k, h in halves.items()}))
            stack.append((u0, um, v0, v1, {k: h[0] for k, h in halves.items()}))
        else:
            vm = (v0 + v1) / 2
            halves = {k: g.split_v() for k, g in grids.items()}
            stack.append((u0, u1, vm, v1, {k: h[1] for k, h in halves.items()}))
            stack.append((u0, u1, v0, vm, {k: h[0] for k, h in halves.items()}))
    return out


def find_zero(form: BernsteinForm, max_level: int = 12, max_cells: int = 20_000) -> tuple[str, tuple] | None:
    """Exactly: does the polynomial scalar patch ``form`` (over Q) vanish somewhere on the closed unit square?

    None when it has one strict sign there (certified by the Bernstein coefficients of a subdivision). Otherwise
    ``(kind, (u, v))``: ``"zero"`` with an exact point where it vanishes (a cell corner, or a corner of a cell on
    which it vanishes identically), ``"sign change"`` with the centre of a cell where both signs have been seen
    (a continuous function of both signs on the connected square has a zero), or ``"undecided"`` with the centre
    of a cell still undecided at ``max_level`` (a zero of even order off the dyadic points, typically)."""
    root = IntGrid.from_form(form)
    stack = [(fmpq(0), fmpq(1), fmpq(0), fmpq(1), root, 0)]
    seen: set[int] = set()
    count = 0
    while stack:
        u0, u1, v0, v1, g, level = stack.pop()
        count += 1
        centre = ((u0 + u1) / 2, (v0 + v1) / 2)
        st = g.status()
        if st == ZERO:
            return "zero", (u0, v0)
        if st in (POS, NEG):
            seen.add(1 if st == POS else -1)
            if len(seen) > 1:
                return "sign change", centre
            continue
        c = g.c
        for val, pt in ((c[0][0], (u0, v0)), (c[-1][0], (u1, v0)), (c[0][-1], (u0, v1)), (c[-1][-1], (u1, v1))):
            if val == 0:
                return "zero", pt
            seen.add(1 if val > 0 else -1)
        if len(seen) > 1:
            return "sign change", centre
        if level >= max_level or count > max_cells:
            return "undecided", centre
        um, vm = (u0 + u1) / 2, (v0 + v1) / 2
        lo_u, hi_u = g.split_u()
        for (a, b), h in (((u0, um), lo_u), ((um, u1), hi_u)):
            lo_v, hi_v = h.split_v()
            stack.append((a, b, v0, vm, lo_v, level + 1))
            stack.append((a, b, vm, v1, hi_v, level + 1))
    return None


def _ratios(form: BernsteinForm) -> list[tuple[tuple[int, ...], fmpq]]:
    """(index, c / w) of every control coefficient of a scalar Bezier object (c for polynomial ones)."""
    out = []

    def walk(node, idx):
        if len(idx) == form.k:
            if form.rational and node[0] <= 0:
                raise InputError("coefficient bounds of a rational scalar need positive weights")
            out.append((idx, node[1] / node[0] if form.rational else node[0]))
            return
        for i, x in enumerate(node):
            walk(x, (*idx, i))

    walk(form.control_net(), ())
    return out


def coefficient_range(form: BernsteinForm) -> tuple[fmpq, fmpq]:
    """(min, max) of the control coefficients of a scalar Bezier object over Q (rational: of c_j / w_j, weights
    positive) -- a certified enclosure of its values on the whole cell.

    >>> from symgeom.bezier import BezierCurve
    >>> coefficient_range(BezierCurve([[1], [-2], ["1/2"]]))
    (-2, 1)
    """
    vals = [v for _, v in _ratios(form)]
    return min(vals), max(vals)


def split_point(form: BernsteinForm, domain: tuple[fmpq, ...]) -> tuple[fmpq, ...]:
    """Where Alg. 3.1 and Alg. 6.1 subdivide a piece over ``domain`` = (a_0, b_0, a_1, b_1, ...): at the node
    i / n of the control coefficient of largest magnitude (the first of equals), kept in the middle half."""
    idx, _ = max(_ratios(form), key=lambda e: abs(e[1]))
    out = []
    for i, n, a, b in zip(idx, form.degrees, domain[::2], domain[1::2]):
        out.append(a + (b - a) * min(max(fmpq(i, max(n, 1)), fmpq(1, 4)), fmpq(3, 4)))
    return tuple(out)


__all__ = [
    "MIXED",
    "NEG",
    "NEG_OPEN",
    "POS",
    "POS_OPEN",
    "ZERO",
    "Cell",
    "IntGrid",
    "RatioGrid",
    "classify_cells",
    "coefficient_range",
    "find_zero",
    "split_point",
]
