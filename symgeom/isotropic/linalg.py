"""Exact linear algebra over the coefficient fields: rank, row echelon form and nullspace.

Entries are exact scalars (``fmpq`` or elements of one :class:`~symgeom.exact.field.Field`, possibly with
symbolic parameters, in which case the rank is the *generic* rank over Q(params)). Matrices over Q go to
FLINT's ``fmpq_mat``; the rest uses fraction-free Gaussian elimination with the field's exact zero test.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from flint import fmpq, fmpq_mat

from symgeom.exact.field import FieldElement, Scalar, exact, shrink


def _all_rational(rows: Sequence[Sequence[Scalar]]) -> bool:
    return all(not isinstance(x, FieldElement) for row in rows for x in row)


def echelon(rows: Sequence[Sequence[Any]]) -> tuple[list[list[Scalar]], list[int]]:
    """Reduced row echelon form and pivot columns."""
    A = [[exact(x) for x in row] for row in rows]
    if not A:
        return [], []
    ncols = len(A[0])
    if _all_rational(A):
        M = fmpq_mat(len(A), ncols, [x for row in A for x in row])
        R, rank = M.rref()
        out = [[R[i, j] for j in range(ncols)] for i in range(rank)]
        piv = [next(j for j in range(ncols) if out[i][j] != 0) for i in range(rank)]
        return out, piv
    A = [[shrink(x) for x in row] for row in A]
    piv = []
    r = 0
    for c in range(ncols):
        p = next((i for i in range(r, len(A)) if A[i][c] != 0), None)
        if p is None:
            continue
        A[r], A[p] = A[p], A[r]
        inv = 1 / A[r][c]
        A[r] = [shrink(x * inv) for x in A[r]]
        for i in range(len(A)):
            if i != r and A[i][c] != 0:
                f = A[i][c]
                A[i] = [shrink(a - f * b) for a, b in zip(A[i], A[r])]
        piv.append(c)
        r += 1
        if r == len(A):
            break
    return A[:r], piv


def rank(rows: Sequence[Sequence[Any]]) -> int:
    return len(echelon(rows)[1])


def nullspace(rows: Sequence[Sequence[Any]], ncols: int | None = None) -> list[list[Scalar]]:
    """A basis of {v : rows . v = 0} (one vector per free column, with a 1 there).

    >>> rank([[1, 2], [2, 4]]), nullspace([[1, 2], [2, 4]])
    (1, [[-2, 1]])
    """
    R, piv = echelon(rows)
    n = ncols if ncols is not None else (len(rows[0]) if rows else 0)
    free = [j for j in range(n) if j not in piv]
    basis = []
    for f in free:
        v: list[Scalar] = [fmpq(0)] * n
        v[f] = fmpq(1)
        for i, p in enumerate(piv):
            v[p] = shrink(-R[i][f])
        basis.append(v)
    return basis


def mat_mul(A: Sequence[Sequence[Scalar]], B: Sequence[Sequence[Scalar]]) -> list[list[Scalar]]:
    n, m, p = len(A), len(B), len(B[0])
    return [[shrink(sum((A[i][k] * B[k][j] for k in range(m)), fmpq(0))) for j in range(p)] for i in range(n)]


def transpose(A: Sequence[Sequence[Scalar]]) -> list[list[Scalar]]:
    return [list(r) for r in zip(*A)]


def identity(n: int) -> list[list[Scalar]]:
    """The n x n identity matrix (exact)."""
    return [[fmpq(1) if i == j else fmpq(0) for j in range(n)] for i in range(n)]


def coefficient_rows(vec, variable: str) -> list[list[Scalar]]:
    """The coefficient matrix of a one-variable PolyVector: row k = the coefficients of variable^k in every
    coordinate (each coordinate is a column). Coefficients are exact scalars of the field without the
    variable."""
    cols = [vec.split(c)[0] for c in vec.coords]
    deg = max((k[0] for d in cols for k in d), default=0)
    return [[d.get((k,), fmpq(0)) for d in cols] for k in range(deg + 1)]


__all__ = ["coefficient_rows", "echelon", "identity", "mat_mul", "nullspace", "rank", "transpose"]
