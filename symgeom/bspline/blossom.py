"""Blossoms: the exact bridge between B-spline control points and Bezier pieces.

For a spline of degree k on knots t, the polar form (blossom) of the polynomial on a span gives

* the Bezier control points of the span [a, b]:  P_i = blossom(a^(k-i), b^i)  (Bezier extraction), and
* the B-spline control points on any knot vector tau whose spline space contains the function (dual
  functional property):  c_i = blossom(tau_{i+1}, ..., tau_{i+k}), evaluated on any span in supp B_i.

symgeom builds every B-spline result (products, sums, degree elevation) from exact Bezier pieces with the
second rule; evaluating c_i on *every* span of supp B_i and comparing is an exact certificate that the result
lies in the spline space of tau, i.e. that the claimed continuity (Elber's knot rule) holds.

Control points are lists of exact scalars ("vectors"); the functions are generic in the coefficient field.
"""

from __future__ import annotations

from collections.abc import Sequence

from flint import fmpq

from symgeom.errors import InputError, VerificationError

Vector = list


def lincomb(p: Vector, q: Vector, alpha) -> Vector:
    """(1 - alpha) p + alpha q, elementwise."""
    if alpha == 0:
        return list(p)
    if alpha == 1:
        return list(q)
    beta = 1 - alpha
    return [x * beta + y * alpha for x, y in zip(p, q)]


def spline_blossom(knots: Sequence, degree: int, points: Sequence[Vector], j: int, xs: Sequence) -> Vector:
    """Blossom of the span-j polynomial (t_j <= t < t_{j+1}) at xs (len k), by de Boor's recurrence with the
    r-th argument at level r.

    >>> from symgeom.bspline.knots import KnotVector
    >>> knots, pts = KnotVector.clamped(2, [0, 1, 2]), [[0], [1], [3], [4]]
    >>> spline_blossom(knots, 2, pts, 2, [0, 1]), spline_blossom(knots, 2, pts, 2, [1, 1])  # P_1 of [0, 1], C(1)
    ([1], [2])
    """
    k = degree
    if len(xs) != k:
        raise InputError("a blossom takes degree-many arguments")
    d = [list(points[i]) for i in range(j - k, j + 1)]
    for r in range(1, k + 1):
        x = xs[r - 1]
        for i in range(k, r - 1, -1):
            ii = j - k + i
            left, right = knots[ii], knots[ii + k + 1 - r]
            denom = right - left
            alpha = (x - left) / denom
            d[i] = lincomb(d[i - 1], d[i], alpha)
    return d[k]


def spline_pieces(knots: Sequence, degree: int, points: Sequence[Vector]) -> list[tuple[int, fmpq, fmpq, list]]:
    """Bezier control vectors of every non-empty span in the domain: (j, a, b, [P_0..P_k])."""
    k = degree
    n = len(points)
    out = []
    for j in range(k, n):
        a, b = knots[j], knots[j + 1]
        if not a < b:
            continue
        if k == 0:
            out.append((j, a, b, [list(points[j])]))
            continue
        ctrl = [spline_blossom(knots, k, points, j, [a] * (k - i) + [b] * i) for i in range(k + 1)]
        out.append((j, a, b, ctrl))
    return out


def bezier_blossom(ctrl: Sequence[Vector], a, b, xs: Sequence) -> Vector:
    """Blossom of a Bezier piece on [a, b] (control vectors ctrl) at xs, by de Casteljau with local
    parameters (x_r - a) / (b - a)."""
    level = [list(p) for p in ctrl]
    span = b - a
    for x in xs:
        s = (x - a) / span
        level = [lincomb(p, q, s) for p, q in zip(level, level[1:])]
    if len(level) != 1:
        raise InputError("a Bezier blossom takes degree-many arguments")
    return level[0]


def points_from_pieces(knots: Sequence, degree: int, pieces: Sequence[tuple], check: bool = True) -> list[Vector]:
    """B-spline control vectors on ``knots`` of the function given by Bezier pieces [(a, b, ctrl), ...].

    The pieces must cover the domain [t_k, t_n] with break points among the knots. With ``check`` the dual
    functional is evaluated on every piece in the support of each basis function; any disagreement means the
    function is not in the spline space of ``knots`` and raises :class:`VerificationError`."""
    k = degree
    n = len(knots) - k - 1
    res = []
    for i in range(n):
        lo, hi = knots[i], knots[i + k + 1]
        xs = list(knots[i + 1 : i + k + 1])
        cands = [p for p in pieces if p[0] < hi and p[1] > lo]
        if not cands:
            raise InputError(f"no piece in the support of basis function {i}")
        first = bezier_blossom(cands[0][2], cands[0][0], cands[0][1], xs)
        if check:
            for p in cands[1:]:
                other = bezier_blossom(p[2], p[0], p[1], xs)
                if any(x != y for x, y in zip(first, other)):
                    raise VerificationError(
                        f"the pieces are not in the spline space of the knot vector: control point {i} differs "
                        f"between the spans [{cands[0][0]}, {cands[0][1]}] and [{p[0]}, {p[1]}]"
                    )
        res.append(first)
    return res


__all__ = ["bezier_blossom", "lincomb", "points_from_pieces", "spline_blossom", "spline_pieces"]
