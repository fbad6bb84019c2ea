"""Vectorized float evaluation of Bernstein curves and tensor-product patches from their float control arrays.

Input: ``P`` of shape ``(n_0 + 1, ..., n_{k-1} + 1, ncoords)``, the control coefficients (weight first when
``rational``, as :meth:`~symgeom.bezier.form.BernsteinForm.float_control_net` returns them). Output: Cartesian
coordinates (the weight divided out; a zero weight gives inf or nan, as IEEE division does).

* :func:`evaluate_points`: one parameter array per direction, raveled and broadcast (length 1 or a common
  length N), giving an ``(N, dimension)`` array: ``BernsteinForm.evaluate_float``'s semantics.
* :func:`evaluate_grid`: the tensor grid of one array of values per direction, giving an
  ``(N_0, ..., N_{k-1}, dimension)`` array. It uses the tensor structure of ``sum_ij B_i(u) B_j(v) P_ij``: with
  the basis matrices ``B_d`` (N_d x (n_d + 1)), a surface is ``Bu @ P_c @ Bv^T`` per coordinate, two matrix
  products, so once the small basis matrices are known a point costs O(ncoords) operations.

The basis values are the explicit non-negative products ``binom(n, i) t^i (1 - t)^(n - i)``, the powers by
repeated multiplication: on [0, 1] each value has a relative error below (2 n + 3) u (u = 2^-53; ``1 - t`` is
exact for t >= 1/2) and all terms have one sign, so the sums are as stable as de Casteljau's algorithm, at
O(n) operations per value instead of O(n^2); nothing goes through the power basis, whose conditioning grows
exponentially with the degree. Above degree :data:`DIRECT_MAX_DEGREE` the basis comes from the non-negative
recurrence ``B_i^n = (1 - t) B_i^{n-1} + t B_{i-1}^{n-1}``.

>>> import numpy as np
>>> P = np.array([[1.0, 1.0, 0.0], [1.0, 1.0, 1.0], [2.0, 0.0, 2.0]])   # quarter circle, weight points
>>> evaluate_points(P, True, [np.array([0.0, 0.5, 1.0])]).round(12).tolist()
[[1.0, 0.0], [0.6, 0.8], [0.0, 1.0]]
>>> Q = np.array([[[0.0], [1.0]], [[2.0], [3.0]]])                     # 2 u + v
>>> evaluate_grid(Q, False, [np.array([0.0, 0.5]), np.array([0.0, 1.0, 0.25])])[..., 0].tolist()
[[0.0, 1.0, 0.25], [1.0, 2.0, 1.25]]
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from math import comb

import numpy as np

from symgeom.errors import InputError

DIRECT_MAX_DEGREE = 1000
"""Largest degree whose basis uses the explicit products (their mantissa products stay normal doubles)."""


@lru_cache(maxsize=256)
def _binomials(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """binom(n, i) as doubles (correctly rounded; finite for n <= 1000), and as m_i 2^e_i with m_i in [1/2, 1)."""
    b = np.array([float(comb(n, i)) for i in range(n + 1)])
    m, e = np.frexp(b)
    for a in (b, m, e):
        a.flags.writeable = False
    return b, m, e.astype(np.int64)


TINY = 2.0**-1000
"""Powers of a nonzero value below this may have left the normal range: the scaled products take over."""


def bernstein_rows(n: int, t: np.ndarray) -> np.ndarray:
    """Bernstein basis values as rows: ``out[i, k] = B_i^n(t_k)``, shape (n + 1, len(t)) (see the module
    docstring for the method and its error).

    When a power ``t^i`` or ``(1 - t)^(n - i)`` would leave the normal range (tiny t, high degree), the columns
    concerned are recomputed with every factor split into a mantissa in [1/2, 1) and a power of two
    (``np.frexp``): the mantissa products stay normal doubles, the exponents are added exactly, and only a final
    value below the normal range is rounded (as a subnormal).

    >>> bernstein_rows(2, np.array([0.0, 0.5])).tolist()
    [[1.0, 0.25], [0.0, 0.5], [0.0, 0.25]]
    """
    t = np.asarray(t, dtype=float).ravel()
    N = t.shape[0]
    s = 1.0 - t
    if n > DIRECT_MAX_DEGREE:
        B = np.zeros((n + 1, N))
        B[0] = 1.0
        for j in range(1, n + 1):
            last = t * B[j - 1]
            B[1:j] = s * B[1:j] + t * B[0 : j - 1]  # the right side is evaluated before the assignment
            B[0] *= s
            B[j] = last
        return B
    binom, bm, be = _binomials(n)
    tp = _powers(t, n)
    sp = _powers(s, n)
    small = _tiny(t, tp[n]) | _tiny(s, sp[n])
    tp *= binom[:, None]
    tp *= sp[::-1]
    if small.any():
        k = np.flatnonzero(small)
        tm, te = np.frexp(t[k])
        sm, se = np.frexp(s[k])
        M = bm[:, None] * _powers(tm, n) * _powers(sm, n)[::-1]
        i = np.arange(n + 1)[:, None]
        E = be[:, None] + i * te.astype(np.int64) + (n - i) * se.astype(np.int64)[None, :]
        tp[:, k] = np.ldexp(M, np.clip(E, -2000, 2000))
    return tp


def _powers(x: np.ndarray, n: int) -> np.ndarray:
    """Rows x^0 .. x^n by repeated multiplication."""
    P = np.empty((n + 1, x.shape[0]))
    P[0] = 1.0
    for i in range(1, n + 1):
        np.multiply(P[i - 1], x, out=P[i])
    return P


def _tiny(x: np.ndarray, power: np.ndarray) -> np.ndarray:
    """Where the power of a nonzero x is below :data:`TINY` (it may have lost bits or underflowed to 0)."""
    return (np.abs(power) < TINY) & (x != 0)


def split_net(P: np.ndarray, t: float = 0.5, axis: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """de Casteljau's subdivision of a float Bernstein control array at ``t`` along ``axis``: the control arrays
    of the pieces over [0, t] and [t, 1] (the other axes, batches or coordinates, are carried along; homogeneous
    coefficients subdivide the same way).

    >>> left, right = split_net(np.array([[0.0], [1.0], [0.0]]))   # the parabola 2t(1 - t) at t = 1/2
    >>> left.ravel().tolist(), right.ravel().tolist()
    ([0.0, 0.5, 0.5], [0.5, 0.5, 0.0])
    """
    A = np.moveaxis(np.asarray(P, dtype=float), axis, 0)
    n = A.shape[0] - 1
    left, right = np.empty_like(A), np.empty_like(A)
    Q = A
    for r in range(n + 1):
        left[r], right[n - r] = Q[0], Q[-1]
        if Q.shape[0] > 1:
            Q = (1 - t) * Q[:-1] + t * Q[1:]
    return np.moveaxis(left, 0, axis), np.moveaxis(right, 0, axis)


def bernstein_basis(n: int, t: np.ndarray) -> np.ndarray:
    """Bernstein basis values ``B_i^n(t_k)`` of shape (len(t), n + 1) (the transpose of :func:`bernstein_rows`).

    >>> bernstein_basis(2, np.array([0.5])).tolist()
    [[0.25, 0.5, 0.25]]
    """
    return bernstein_rows(n, t).T


def _control_array(P: np.ndarray, rational: bool) -> np.ndarray:
    P = np.asarray(P, dtype=float)
    if P.ndim < 2:
        raise InputError(f"the control array needs at least 2 axes (degrees..., coordinates), got shape {P.shape}")
    if any(s == 0 for s in P.shape):
        raise InputError(f"the control array has an empty axis: shape {P.shape}")
    if rational and P.shape[-1] < 2:
        raise InputError("a rational control array needs the weight and at least one coordinate")
    return P


def _cartesian(H: np.ndarray, rational: bool, out_shape: tuple[int, ...]) -> np.ndarray:
    """Homogeneous values laid out as (ncoords, points...) to a contiguous (points..., dimension) array."""
    nc = H.shape[0]
    dim = nc - 1 if rational else nc
    out = np.empty((*out_shape, dim))
    view = np.moveaxis(out, -1, 0)
    if rational:
        with np.errstate(divide="ignore", invalid="ignore"):
            np.divide(H[1:], H[0], out=view)
    else:
        view[...] = H
    return out


def _point_arrays(params: Sequence[np.ndarray], k: int) -> tuple[list[np.ndarray], int]:
    if len(params) != k:
        raise InputError(f"expected {k} parameter array(s), got {len(params)}")
    arrays = [np.asarray(p, dtype=float).ravel() for p in params]
    try:
        (N,) = np.broadcast_shapes(*(a.shape for a in arrays))
    except ValueError:
        lengths = ", ".join(str(a.shape[0]) for a in arrays)
        raise InputError(f"parameter arrays of lengths {lengths} do not broadcast (each needs 1 or N values)") from None
    return [np.broadcast_to(a, (N,)) if a.shape[0] != N else a for a in arrays], N


def homogeneous_points(P: np.ndarray, params: Sequence[np.ndarray]) -> np.ndarray:
    """Homogeneous values at parameter points (broadcast as in :func:`evaluate_points`), shape (ncoords, N)."""
    P = _control_array(P, False)
    k = P.ndim - 1
    arrays, N = _point_arrays(params, k)
    nc = P.shape[-1]
    if N == 0:
        return np.zeros((nc, 0))
    rows = [bernstein_rows(P.shape[d] - 1, arrays[d]) for d in range(k)]
    if k == 1:
        return P.T @ rows[0]
    # the first direction by one matrix product, then each further one by a pointwise sum over its basis
    T = np.moveaxis(P, 0, -1).reshape(-1, P.shape[0]) @ rows[0]  # (n_1+1, ..., nc) x N
    T = T.reshape(*P.shape[1:], N)
    for d in range(1, k):
        T = np.einsum("j...k,jk->...k", T, rows[d])
    return T


def evaluate_points(P: np.ndarray, rational: bool, params: Sequence[np.ndarray]) -> np.ndarray:
    """Cartesian values at parameter points: one array per direction, each raveled, of length 1 or a common N
    (InputError otherwise); shape (N, dimension). The semantics of ``BernsteinForm.evaluate_float``."""
    H = homogeneous_points(_control_array(P, rational), params)
    return _cartesian(H, rational, (H.shape[1],))


def homogeneous_grid(P: np.ndarray, axes: Sequence[np.ndarray]) -> np.ndarray:
    """Homogeneous values on the tensor grid of ``axes`` (one array of values per direction, each raveled),
    shape (ncoords, N_0, ..., N_{k-1}): one matrix product per direction."""
    P = _control_array(P, False)
    k = P.ndim - 1
    if len(axes) != k:
        raise InputError(f"expected {k} parameter array(s), got {len(axes)}")
    vals = [np.asarray(a, dtype=float).ravel() for a in axes]
    sizes = tuple(a.shape[0] for a in vals)
    H = P
    for d in range(k):
        # contract the leading degree axis with the basis of direction d; the new point axis goes last
        B = bernstein_rows(P.shape[d] - 1, vals[d])
        lead = H.shape[0]
        rest = H.shape[1:]
        H = (np.moveaxis(H, 0, -1).reshape(-1, lead) @ B).reshape(*rest, sizes[d])
    return H  # (nc, N_0, ..., N_{k-1})


def evaluate_grid(P: np.ndarray, rational: bool, axes: Sequence[np.ndarray]) -> np.ndarray:
    """Cartesian values on the tensor grid ``axes[0] x axes[1] x ...``: shape (N_0, ..., N_{k-1}, dimension)
    (for a curve the same as :func:`evaluate_points`)."""
    H = homogeneous_grid(_control_array(P, rational), axes)
    return _cartesian(H, rational, H.shape[1:])


def grid_axes(params: Sequence[np.ndarray]) -> tuple[list[np.ndarray], bool] | None:
    """The axes of a grid written out as two equal-shape 2-D arrays (``np.meshgrid`` with ``indexing="ij"`` or
    the default ``"xy"``), with True for ``"xy"`` (the grid's first axis runs along the arrays' second axis);
    None for anything else.

    >>> U, V = np.meshgrid([0.0, 1.0, 2.0], [5.0, 6.0], indexing="ij")
    >>> axes, xy = grid_axes([U, V])
    >>> [a.tolist() for a in axes], xy
    ([[0.0, 1.0, 2.0], [5.0, 6.0]], False)
    """
    if len(params) != 2:
        return None
    U, V = (np.asarray(p) for p in params)
    if U.ndim != 2 or U.shape != V.shape or U.size < 4:
        return None
    if np.array_equal(U, np.broadcast_to(U[:, :1], U.shape)) and np.array_equal(V, np.broadcast_to(V[:1, :], V.shape)):
        return [U[:, 0], V[0, :]], False
    if np.array_equal(U, np.broadcast_to(U[:1, :], U.shape)) and np.array_equal(V, np.broadcast_to(V[:, :1], V.shape)):
        return [U[0, :], V[:, 0]], True
    return None


__all__ = [
    "DIRECT_MAX_DEGREE",
    "bernstein_basis",
    "bernstein_rows",
    "evaluate_grid",
    "evaluate_points",
    "grid_axes",
    "homogeneous_grid",
    "homogeneous_points",
]
