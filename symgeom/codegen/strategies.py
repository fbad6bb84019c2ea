"""Evaluation strategies: exact Bernstein nets turned into straight-line programs.

A scalar tensor-product polynomial sum_ij b_ij B_i^m(s) B_j^n(r) (a homogeneous coordinate of a curve or
surface, in the local parameters s, r of its box) is written as a program in one of four ways:

* ``de-casteljau``: repeated convex combinations (1 - s) b_i + s b_{i+1}, with 1 - s computed once; the
  direction with the cheaper reduction goes first. Stable: its error bound is a small multiple of
  u sum |b_ij| B_ij, the condition number of the Bernstein form (Farouki & Rajan 1987).
* ``horner``: the exact power-basis coefficients (converted from the Bernstein ones in exact arithmetic)
  evaluated by nested Horner: p = sum_i s^i (sum_j a_ij r^j). Fewest operations, bound u sum |a_ij| s^i r^j,
  larger when the power basis is ill conditioned.
* ``basis``: the Bernstein basis values B_i^n(s) by the same stable recurrence
  B_i^r = (1 - s) B_i^{r-1} + s B_{i-1}^{r-1} (shared by all coordinates), their tensor products, and one
  ``dot`` node sum_ij b_ij B_i(s) B_j(r) per coordinate: as stable as de Casteljau, and the form an array target
  evaluates fastest (one matrix product with the control points for all coordinates: BLAS);
* ``expanded``: the power-basis sum with explicit powers (s^i by repeated multiplication, never ``pow``), the
  form a computer algebra system prints after ``expand``; kept as the baseline the others are measured against.

Quotients (rational objects, weight first) divide once per Cartesian coordinate at the end; ``factored``
strategies for derived quantities (normals, curvature numerators) live in :mod:`symgeom.codegen.quantities`.

>>> p = Program(["t"])
>>> p.outputs = [de_casteljau_1d(p, [p.const(c) for c in (0, 1, 4)], p.sub(p.const(1), p.input(0)), p.input(0))]
>>> p.evaluate_outputs([2])  # 0 (1 - t)^2 + 1 * 2 t (1 - t) + 4 t^2 at t = 2
[12]
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from symgeom.codegen.ir import Program
from symgeom.errors import InputError
from symgeom.exact.bernstein import bernstein_to_power

BASIC_STRATEGIES = ("de-casteljau", "basis", "horner", "expanded")


def de_casteljau_1d(prog: Program, coeffs: Sequence[int], s: int, t: int) -> int:
    """Reduce node values b_0..b_n with (s, t) = (1 - x, x) to the value at x."""
    level = list(coeffs)
    while len(level) > 1:
        level = [prog.lerp(s, t, a, b) for a, b in zip(level, level[1:])]
    return level[0]


def bernstein_basis(prog: Program, n: int, s: int, t: int) -> list[int]:
    """Nodes B_0^n .. B_n^n at t, with s = 1 - t, by B_i^r = s B_i^{r-1} + t B_{i-1}^{r-1}."""
    level = [prog.const(1)]
    for _r in range(n):
        lerps = (prog.lerp(s, t, level[i], level[i - 1]) for i in range(1, len(level)))  # after s * B_0
        level = [prog.mul(s, level[0]), *lerps, prog.mul(t, level[-1])]
    return level


def horner_1d(prog: Program, coeffs: Sequence[int], x: int) -> int:
    """sum_k c_k x^k by Horner's rule (c given as nodes, increasing degree)."""
    acc = coeffs[-1]
    for c in reversed(coeffs[:-1]):
        acc = prog.add(prog.mul(acc, x), c)
    return acc


def powers(prog: Program, x: int, n: int) -> list[int]:
    """[1, x, x^2, ..., x^n] by repeated multiplication."""
    out = [prog.const(1), x]
    for _ in range(2, n + 1):
        out.append(prog.mul(out[-1], x))
    return out[: n + 1]


def _grid(net: Any, k: int, c: int) -> Any:
    """Coordinate c of a nested net of points (depth k, then coordinates)."""
    return net[c] if k == 0 else [_grid(x, k - 1, c) for x in net]


def _to_power(grid: Any, k: int) -> Any:
    """Exact power-basis coefficients of a scalar Bernstein grid (nested lists, depth k)."""
    if k == 1:
        return bernstein_to_power(list(grid))
    m, n = len(grid) - 1, len(grid[0]) - 1
    rows = [bernstein_to_power(list(r)) for r in grid]  # power basis in the second parameter, per i
    cols = [bernstein_to_power([rows[i][j] for i in range(m + 1)]) for j in range(n + 1)]
    return [[cols[j][i] for j in range(n + 1)] for i in range(m + 1)]


def scalar_program(prog: Program, grid: Any, k: int, strategy: str, params: Sequence[int], comps: Sequence[int]) -> int:
    """The node computing one scalar Bernstein polynomial (``grid`` nested depth k over [0, 1]^k)."""
    if strategy in ("de-casteljau", "horner"):
        g = grid if strategy == "de-casteljau" else _to_power(grid, k)

        def one(nodes: list[int], d: int) -> int:
            if strategy == "horner":
                return horner_1d(prog, nodes, params[d])
            return de_casteljau_1d(prog, nodes, comps[d], params[d])

        if k == 1:
            return one([prog.const(x) for x in g], 0)
        m, n = len(g) - 1, len(g[0]) - 1
        # de Casteljau reduces first in the direction that makes the whole cheaper
        if strategy == "horner" or (m + 1) * n * (n + 1) + m * (m + 1) <= (n + 1) * m * (m + 1) + n * (n + 1):
            return one([one([prog.const(x) for x in row], 1) for row in g], 0)
        return one([one([prog.const(g[i][j]) for i in range(m + 1)], 0) for j in range(n + 1)], 1)
    if strategy == "basis":
        if k == 1:
            B = bernstein_basis(prog, len(grid) - 1, comps[0], params[0])
            return prog.dot_products([(B[i], prog.const(c)) for i, c in enumerate(grid)])
        m, n = len(grid) - 1, len(grid[0]) - 1
        Bu = bernstein_basis(prog, m, comps[0], params[0])
        Bv = bernstein_basis(prog, n, comps[1], params[1])
        ij = [(i, j) for i in range(m + 1) for j in range(n + 1) if grid[i][j] != 0]
        return prog.dot_products([(prog.mul(Bu[i], Bv[j]), prog.const(grid[i][j])) for i, j in ij])
    if strategy == "expanded":
        power = _to_power(grid, k)
        if k == 1:
            pw = powers(prog, params[0], len(power) - 1)
            return prog.total([prog.mul(prog.const(c), pw[i]) for i, c in enumerate(power)])
        m, n = len(power) - 1, len(power[0]) - 1
        pu, pv = powers(prog, params[0], m), powers(prog, params[1], n)
        ij = [(i, j) for i in range(m + 1) for j in range(n + 1) if power[i][j] != 0]
        return prog.total([prog.mul(prog.const(power[i][j]), prog.mul(pu[i], pv[j])) for i, j in ij])
    raise InputError(f"unknown evaluation strategy {strategy!r}; use one of {', '.join(BASIC_STRATEGIES)}")


def vector_program(prog: Program, net: Any, k: int, strategy: str, params: Sequence[int], comps: Sequence[int]):
    """One node per coordinate of a nested net of points (depth k, then coordinates)."""
    first = net
    for _ in range(k):
        first = first[0]
    return [scalar_program(prog, _grid(net, k, c), k, strategy, params, comps) for c in range(len(first))]


def net_program(
    prog: Program, net: Any, k: int, rational: bool, strategy: str, params: Sequence[int], comps: Sequence[int]
) -> tuple[list[int], int | None]:
    """Output nodes (Cartesian coordinates) of a Bezier net of points (weight points if ``rational``) and the
    denominator node (None for polynomial nets)."""
    values = vector_program(prog, net, k, strategy, params, comps)
    return ([prog.div(x, values[0]) for x in values[1:]], values[0]) if rational else (values, None)


def weight_grid(net: Any, k: int) -> Any:
    """The weights (first coordinates) of a net of weight points."""
    return _grid(net, k, 0)


__all__ = [
    "BASIC_STRATEGIES",
    "bernstein_basis",
    "de_casteljau_1d",
    "horner_1d",
    "net_program",
    "powers",
    "scalar_program",
    "vector_program",
    "weight_grid",
]
