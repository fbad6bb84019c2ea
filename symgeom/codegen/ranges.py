"""Certified ranges of polynomials on boxes, from Bernstein coefficients (exact rationals).

On a box B = [a_1, b_1] x ... a polynomial P equals sum_k beta_k B_k(y) with y_i = (x_i - a_i)/(b_i - a_i) and
nonnegative tensor Bernstein polynomials B_k summing to 1, so min_k beta_k <= P <= max_k beta_k on B (the
convex-hull property; Farouki & Rajan 1987). :func:`upper_bound` returns max_k beta_k. :func:`net_lower_bound`
certifies that a denominator stays away from zero: it subdivides the Bernstein net (best first) until every
coefficient of every sub-box is positive, and returns that positive minimum, or raises when the denominator
vanishes (a corner value of a sub-box has the wrong sign) or cannot be separated from zero.

Coefficients in quadratic extensions are replaced by rational enclosures: with lo_k <= beta_k <= hi_k and
B_k >= 0, the nets (lo_k) and (hi_k) bound the polynomial from below and above everywhere, and their own
subdivisions are exact.

>>> x = context(1).gens()[0]
>>> upper_bound(x * (1 - x), [(fmpq(0), fmpq(1))])  # Bernstein coefficients 0, 1/2, 0
1/2
"""

from __future__ import annotations

import functools
import heapq
import math
import operator
from collections.abc import Sequence
from functools import reduce
from itertools import product
from math import comb
from typing import Any

from flint import fmpq, fmpq_mat, fmpq_mpoly, fmpq_mpoly_ctx

from symgeom.codegen.constants import magnitude_interval
from symgeom.errors import DegenerateConfigurationError, InputError

Net = dict[tuple[int, ...], fmpq]


def context(k: int) -> fmpq_mpoly_ctx:
    """The polynomial ring Q[x0, ..., x_{k-1}] of the error analysis (one variable per kernel input)."""
    return fmpq_mpoly_ctx.get(tuple(f"x{i}" for i in range(k)), "lex")


def to_box_coordinates(P: fmpq_mpoly, box: Sequence[tuple[fmpq, fmpq]]) -> fmpq_mpoly:
    """P(a + (b - a) y) as a polynomial in y (same ring)."""
    if all(a == 0 and b == 1 for a, b in box):
        return P
    return P.compose(*[a + (b - a) * g for g, (a, b) in zip(P.context().gens(), box)])


def bernstein_coefficients(P: fmpq_mpoly, box: Sequence[tuple[fmpq, fmpq]]) -> tuple[tuple[int, ...], Net]:
    """The tensor Bernstein coefficients of P on ``box`` at P's own degrees: (degrees, {index: coefficient}).

    Along each direction of degree n the power coefficients a_e become b_k = sum_{e <= k} C(k, e)/C(n, e) a_e,
    one exact matrix product (flint's ``fmpq_mat``) per direction."""
    k = len(box)
    if P.is_zero():
        return (0,) * k, {(0,) * k: fmpq(0)}
    Q = to_box_coordinates(P, box)
    terms = {tuple(int(e) for e in m): c for m, c in zip(Q.monoms(), Q.coeffs())}
    degs = tuple(max(m[i] for m in terms) for i in range(k))
    cur: Net = dict(terms)
    for d in range(k):
        n = degs[d]
        if n == 0:
            continue
        others = sorted({(*idx[:d], *idx[d + 1 :]) for idx in cur})
        col = {o: j for j, o in enumerate(others)}
        A = fmpq_mat(n + 1, len(others))
        for idx, c in cur.items():
            A[idx[d], col[(*idx[:d], *idx[d + 1 :])]] = c
        B = _to_bernstein_matrix(n) * A
        cur = {}
        for j, o in enumerate(others):
            for kk in range(n + 1):
                v = B[kk, j]
                if v != 0:
                    cur[(*o[:d], kk, *o[d:])] = v
    return degs, {idx: cur.get(idx, fmpq(0)) for idx in _indices(degs)}


@functools.lru_cache(maxsize=128)
def _to_bernstein_matrix(n: int) -> fmpq_mat:
    """M[k, e] = C(k, e) / C(n, e) for e <= k: power to Bernstein coefficients of degree n on [0, 1]."""
    M = fmpq_mat(n + 1, n + 1)
    for kk in range(n + 1):
        for e in range(kk + 1):
            M[kk, e] = fmpq(comb(kk, e), comb(n, e))
    return M


def _indices(degs: Sequence[int]) -> list[tuple[int, ...]]:
    return list(product(*(range(n + 1) for n in degs)))


def upper_bound(P: fmpq_mpoly, box: Sequence[tuple[fmpq, fmpq]]) -> fmpq:
    """A rational >= max of P on the box (the largest Bernstein coefficient)."""
    return max(bernstein_coefficients(P, box)[1].values())


def crude_upper_bound(P: fmpq_mpoly, box: Sequence[tuple[fmpq, fmpq]]) -> fmpq:
    """sum |c| prod max(|a_i|, |b_i|)^e: a cheap bound of |P| on the box (for the overflow check)."""
    r = [max(abs(a), abs(b)) for a, b in box]
    total = fmpq(0)
    for m, c in zip(P.monoms(), P.coeffs()):
        total += abs(c) * math.prod(r[i] ** int(e) for i, e in enumerate(m) if e)
    return total


# -- nets and subdivision ------------------------------------------------------------------------------------
def net_from_nested(nested: Any, k: int) -> tuple[tuple[int, ...], dict[tuple[int, ...], Any]]:
    """A dense nested list (depth k) of scalars as (degrees, {index: scalar})."""
    degs: list[int] = []
    node = nested
    for _ in range(k):
        if not isinstance(node, (list, tuple)) or not node:
            raise InputError("a Bernstein net must be a non-empty nested list")
        degs.append(len(node) - 1)
        node = node[0]
    return tuple(degs), {idx: reduce(operator.getitem, idx, nested) for idx in _indices(degs)}


def _split(net: Net, degs: tuple[int, ...], d: int) -> tuple[Net, Net]:
    """de Casteljau subdivision at 1/2 along direction d."""
    n = degs[d]
    left: Net = {}
    right: Net = {}
    others = _indices(tuple(x for j, x in enumerate(degs) if j != d))
    half = fmpq(1, 2)
    for o in others:
        keys = [(*o[:d], i, *o[d:]) for i in range(n + 1)]
        levels = [[net[key] for key in keys]]
        for _r in range(n):
            levels.append([(x + y) * half for x, y in zip(levels[-1], levels[-1][1:])])
        for i, key in enumerate(keys):
            left[key], right[key] = levels[i][0], levels[n - i][-1]
    return left, right


def _corners(net: Net, degs: tuple[int, ...]) -> list[fmpq]:
    return [net[c] for c in product(*((0, n) for n in degs))]


def subdivide_net(net: dict, degs: tuple[int, ...], levels: int) -> dict[tuple[int, ...], dict]:
    """The nets of the 2^levels x ... sub-boxes (index (i, j, ...), i along direction 0) by repeated halving."""
    cur = {(0,) * len(degs): net}
    for d in range(len(degs)):
        for _ in range(levels):
            nxt = {}
            for key, sub in cur.items():
                a, b = _split(sub, degs, d)
                nxt[(*key[:d], 2 * key[d], *key[d + 1 :])] = a
                nxt[(*key[:d], 2 * key[d] + 1, *key[d + 1 :])] = b
            cur = nxt
    return cur


def net_lower_bound(nested: Any, k: int, what: str = "denominator", budget: int = 4096) -> tuple[int, fmpq]:
    """Certify that the polynomial with Bernstein net ``nested`` (over [0, 1]^k, exact scalars; or a pair
    (degrees, {index: scalar})) has no zero: returns (sign, lower) with sign * W >= lower > 0 on the whole box
    (lower at least half the smallest sampled value of sign * W, or the best found within ``budget``
    sub-boxes)."""
    if isinstance(nested, tuple) and len(nested) == 2 and isinstance(nested[1], dict):
        degs, raw = nested
    else:
        degs, raw = net_from_nested(nested, k)
    ends = {idx: magnitude_interval(v) for idx, v in raw.items()}
    lo: Net = {idx: a for idx, (a, _b) in ends.items()}
    hi: Net = {idx: b for idx, (_a, b) in ends.items()}
    corner = _corners(lo, degs)[0], _corners(hi, degs)[0]
    if corner[0] > 0:
        sign = 1
    elif corner[1] < 0:
        sign = -1
        lo, hi = {i: -v for i, v in hi.items()}, {i: -v for i, v in lo.items()}
    else:
        raise DegenerateConfigurationError(
            f"the {what} vanishes at a corner of the domain: the kernel would divide by 0"
        )
    counter = 0
    heap = [(min(lo.values()), counter, lo, hi, (fmpq(0),) * k, (fmpq(1),) * k)]
    smallest_value = min(_corners(hi, degs))
    splits = 0
    while True:
        m, _c, L, H, a, b = heap[0]
        if m > 0 and (2 * m >= smallest_value or splits >= budget):
            return sign, m
        if splits >= budget:
            raise DegenerateConfigurationError(
                f"could not bound the {what} away from zero in {budget} subdivisions: it may vanish in the domain"
            )
        heapq.heappop(heap)
        widths = [bb - aa for aa, bb in zip(a, b)]
        d = max(range(k), key=lambda j: (degs[j] > 0, widths[j]))
        L1, L2 = _split(L, degs, d)
        H1, H2 = _split(H, degs, d)
        mid = (a[d] + b[d]) / 2
        for LL, HH, aa, bb in ((L1, H1, a, (*b[:d], mid, *b[d + 1 :])), (L2, H2, (*a[:d], mid, *a[d + 1 :]), b)):
            cmax = min(_corners(HH, degs))
            if cmax <= 0:
                where = ", ".join(str(x) for x in aa)
                raise DegenerateConfigurationError(
                    f"the {what} changes sign or vanishes in the domain (near the local parameter ({where})): "
                    "the kernel would divide by zero"
                )
            smallest_value = min(smallest_value, cmax)
            counter += 1
            heapq.heappush(heap, (min(LL.values()), counter, LL, HH, aa, bb))
        splits += 1


__all__ = [
    "bernstein_coefficients",
    "context",
    "crude_upper_bound",
    "net_from_nested",
    "net_lower_bound",
    "subdivide_net",
    "to_box_coordinates",
    "upper_bound",
]
