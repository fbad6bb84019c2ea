"""Exact scalars and 3-vectors: the sign of an exact number and the vector algebra every geometry shares.

One home for what every package needs (``sign``, ``dot``, ``cross``, ...), on exact scalars (``int``,
``fmpq``, :class:`~symgeom.exact.field.FieldElement`) and on anything else with ``+ - *`` (polynomials,
mpmath numbers): the operations use only those, so one definition serves every ring; exact results are moved
to their smallest field (:func:`~symgeom.exact.field.shrink`). Vectors are sequences; results are lists.

>>> from flint import fmpq
>>> sign(fmpq(-1, 3)), dot((1, 2, 3), (4, 5, 6)), cross((1, 0, 0), (0, 1, 0))
(-1, 32, [0, 0, 1])
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from symgeom.exact.field import FieldElement, shrink


def sign(x: Any) -> int:
    """The exact sign (-1, 0, 1) of a real exact number: ``int``, ``fmpq`` or a real :class:`FieldElement`
    (decided exactly, see :meth:`FieldElement.sign`).

    >>> sign(0), sign(-7)
    (0, -1)
    """
    if isinstance(x, FieldElement):
        return x.sign()
    return (x > 0) - (x < 0)


def dot(a: Sequence[Any], b: Sequence[Any]) -> Any:
    """The Euclidean inner product sum a_i b_i (any length; exact results in their smallest field).

    >>> dot([1, 2], [3, 4])
    11
    """
    acc = a[0] * b[0]
    for x, y in zip(a[1:], b[1:]):
        acc = acc + x * y
    return shrink(acc)


def dot3(a: Sequence[Any], b: Sequence[Any]) -> Any:
    """The inner product of the first three coordinates: the spatial part of 4-vectors (x, y, z; r) of
    Minkowski space R^{3,1} (Dahl 2014, sec. 1.1), and the ordinary dot product of 3-vectors.

    >>> dot3((1, 2, 3, 10), (1, 1, 1, 10))
    6
    """
    return shrink(a[0] * b[0] + a[1] * b[1] + a[2] * b[2])


def cross(a: Sequence[Any], b: Sequence[Any]) -> list:
    """The cross product of two 3-vectors (exact results in their smallest field).

    >>> cross((0, 1, 0), (0, 0, 1))
    [1, 0, 0]
    """
    return [
        shrink(a[1] * b[2] - a[2] * b[1]),
        shrink(a[2] * b[0] - a[0] * b[2]),
        shrink(a[0] * b[1] - a[1] * b[0]),
    ]


def sub(a: Sequence[Any], b: Sequence[Any]) -> list:
    """a - b, componentwise.

    >>> sub((3, 2), (1, 1))
    [2, 1]
    """
    return [shrink(x - y) for x, y in zip(a, b)]


def add(a: Sequence[Any], b: Sequence[Any]) -> list:
    """a + b, componentwise.

    >>> add((3, 2), (1, 1))
    [4, 3]
    """
    return [shrink(x + y) for x, y in zip(a, b)]


def scale(s: Any, a: Sequence[Any]) -> list:
    """s a, componentwise.

    >>> scale(2, (1, -1))
    [2, -2]
    """
    return [shrink(s * x) for x in a]


def norm2(a: Sequence[Any]) -> Any:
    """The squared Euclidean norm a . a (exact: no square root).

    >>> norm2((3, 4))
    25
    """
    return dot(a, a)


__all__ = ["add", "cross", "dot", "dot3", "norm2", "scale", "sign", "sub"]
