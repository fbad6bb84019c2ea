"""Straight-line programs: the one target-independent form of every generated kernel.

A :class:`Program` is a DAG of binary64 operations in static single assignment form over named inputs: each
node is an input, an exact constant (printed as its correctly rounded double), or one of ``neg``, ``add``,
``sub``, ``mul``, ``div`` applied to earlier nodes, or ``dot``: sum_k a_k b_k over pairs of earlier nodes, with
no prescribed order of summation and fused multiply-adds allowed (so an array target may hand it to BLAS; its
error rule, Higham 2002, sec. 3.1, holds for every order). Every backend prints the same nodes in the same order, so
one error analysis (:mod:`symgeom.codegen.bounds`) covers every target, and one exact evaluation (with the
constants left exact) proves that the program computes the object it was generated from.

The builder methods hash-cons (a node is created once: common subexpressions are shared) and simplify only
where the simplification is exact in IEEE arithmetic for finite values: ``x + 0 = x``, ``x * 1 = x``,
``x * 0 = 0``, ``x * (-1) = -x``, ``x - x = 0``, the sign moved out of products and sums (round to nearest is
symmetric), and constants folded exactly (the folded constant is rounded once, which changes no bound: the
analysis runs on the program as printed). Commutative operands are put in a canonical order (``a*b`` and
``b*a`` are the same double).

A :class:`Piecewise` program holds one program per box of a tensor-product subdivision of the domain (the
Bezier pieces of a B-spline); kernels select the piece with exact comparisons against the breakpoints
(see :func:`selection_threshold`).
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import reduce
from typing import Any

from flint import fmpq

from symgeom.codegen.constants import round_up
from symgeom.errors import FieldError, InputError
from symgeom.exact.coerce import is_float_like, refuse_float
from symgeom.exact.field import FieldElement, Scalar, exact, shrink

_BINARY = {"add": operator.add, "sub": operator.sub, "mul": operator.mul, "div": operator.truediv}


@dataclass(frozen=True)
class Node:
    """One operation: ``op`` on the nodes ``args``; ``value`` is the exact scalar of a constant or the index
    of an input."""

    op: str
    args: tuple[int, ...] = ()
    value: Any = None


class Program:
    """A straight-line program over ``inputs`` (names); ``outputs`` lists one node per output component.

    >>> p = Program(["u", "v"])
    >>> p.outputs = [p.add(p.mul(p.input(0), p.const(1)), p.sub(p.input(1), p.input(1)))]  # u * 1 + (v - v)
    >>> p.outputs, p.evaluate_outputs([3, 4]), p.operation_counts()["flops"]
    ([0], [3], 0)
    """

    def __init__(self, inputs: Sequence[str]):
        self.inputs = tuple(inputs)
        self.nodes: list[Node] = []
        self._index: dict = {}
        self.outputs: list[int] = []
        for i in range(len(self.inputs)):
            self._make(Node("input", (), i))

    # -- creation ---------------------------------------------------------------------------------------
    def _make(self, node: Node) -> int:
        key = (node.op, node.args, node.value if node.op != "const" else ("c", node.value))
        if key not in self._index:
            self.nodes.append(node)
            self._index[key] = len(self.nodes) - 1
        return self._index[key]

    def input(self, i: int) -> int:
        if not 0 <= i < len(self.inputs):
            raise InputError(f"input index {i} out of range")
        return i

    def const(self, c: Any) -> int:
        if is_float_like(c):
            refuse_float(c, "kernel constant")
        v = shrink(exact(c))
        if isinstance(v, FieldElement):
            if v.free_params:
                raise FieldError(
                    f"the constant {v} depends on the parameters {v.free_params}: substitute values (.subs) first"
                )
            if v.field.has_imaginary_unit and v.imag != 0:
                raise FieldError(f"the constant {v} is not real; kernels compute real doubles")
        return self._make(Node("const", (), v))

    def is_const(self, a: int) -> bool:
        return self.nodes[a].op == "const"

    def value_of(self, a: int) -> Scalar:
        return self.nodes[a].value

    def _is(self, a: int, v: int) -> bool:
        return self.is_const(a) and self.nodes[a].value == v

    def neg(self, a: int) -> int:
        n = self.nodes[a]
        if n.op == "const":
            return self.const(-n.value)
        return n.args[0] if n.op == "neg" else self._make(Node("neg", (a,)))

    def _unneg(self, a: int) -> tuple[int, bool]:
        n = self.nodes[a]
        return (n.args[0], True) if n.op == "neg" else (a, False)

    def add(self, a: int, b: int) -> int:
        if self._is(a, 0):
            return b
        if self._is(b, 0):
            return a
        if self.is_const(a) and self.is_const(b):
            return self.const(self.value_of(a) + self.value_of(b))
        x, na = self._unneg(a)
        y, nb = self._unneg(b)
        if na and nb:
            return self.neg(self.add(x, y))
        if nb:
            return self.sub(a, y)
        return self.sub(b, x) if na else self._make(Node("add", (min(a, b), max(a, b))))

    def sub(self, a: int, b: int) -> int:
        if self._is(b, 0):
            return a
        if self._is(a, 0):
            return self.neg(b)
        if a == b:
            return self.const(0)
        if self.is_const(a) and self.is_const(b):
            return self.const(self.value_of(a) - self.value_of(b))
        y, nb = self._unneg(b)
        if nb:
            return self.add(a, y)
        x, na = self._unneg(a)
        return self.neg(self.add(x, b)) if na else self._make(Node("sub", (a, b)))

    def mul(self, a: int, b: int) -> int:
        if self._is(a, 0) or self._is(b, 0):
            return self.const(0)
        if self._is(a, 1):
            return b
        if self._is(b, 1):
            return a
        if self._is(a, -1):
            return self.neg(b)
        if self._is(b, -1):
            return self.neg(a)
        if self.is_const(a) and self.is_const(b):
            return self.const(self.value_of(a) * self.value_of(b))
        x, na = self._unneg(a)
        y, nb = self._unneg(b)
        if self.is_const(x) and self.value_of(x) < 0:
            x, na = self.const(-self.value_of(x)), not na
        if self.is_const(y) and self.value_of(y) < 0:
            y, nb = self.const(-self.value_of(y)), not nb
        p = self._make(Node("mul", (min(x, y), max(x, y))))
        return self.neg(p) if na != nb else p

    def div(self, a: int, b: int) -> int:
        if self._is(b, 0):
            raise InputError("division by the constant zero")
        if self._is(b, 1):
            return a
        if self._is(a, 0):
            return self.const(0)
        if self.is_const(a) and self.is_const(b):
            return self.const(self.value_of(a) / self.value_of(b))
        return self._make(Node("div", (a, b)))

    def dot_products(self, pairs: Sequence[tuple[int, int]]) -> int:
        """sum_k a_k b_k as one ``dot`` node (pairs with a zero constant dropped; 0 or 1 pair simplified)."""
        keep = [(a, b) for a, b in pairs if not (self._is(a, 0) or self._is(b, 0))]
        if not keep:
            return self.const(0)
        return self.mul(*keep[0]) if len(keep) == 1 else self._make(Node("dot", tuple(x for ab in keep for x in ab)))

    # -- compound helpers -------------------------------------------------------------------------------
    def lerp(self, s: int, t: int, a: int, b: int) -> int:
        """s * a + t * b (one de Casteljau step with s = 1 - t computed once)."""
        return self.add(self.mul(s, a), self.mul(t, b))

    def total(self, terms: Sequence[int]) -> int:
        """Left-to-right sum."""
        return reduce(self.add, terms, self.const(0))

    def dot(self, a: Sequence[int], b: Sequence[int]) -> int:
        return self.total([self.mul(x, y) for x, y in zip(a, b)])

    def cross(self, a: Sequence[int], b: Sequence[int]) -> list[int]:
        return [
            self.sub(self.mul(a[1], b[2]), self.mul(a[2], b[1])),
            self.sub(self.mul(a[2], b[0]), self.mul(a[0], b[2])),
            self.sub(self.mul(a[0], b[1]), self.mul(a[1], b[0])),
        ]

    # -- structure --------------------------------------------------------------------------------------
    def pruned(self) -> Program:
        """The same program with the nodes no output depends on removed (inputs are always kept)."""
        return self.pruned_with_map()[0]

    def pruned_with_map(self) -> tuple[Program, dict[int, int]]:
        """:meth:`pruned` and the map from the old node ids to the new ones (live nodes only)."""
        live = set(range(len(self.inputs)))
        stack = list(self.outputs)
        while stack:
            i = stack.pop()
            if i not in live:
                live.add(i)
                stack.extend(self.nodes[i].args)
        out = Program(self.inputs)
        remap = {i: i for i in range(len(self.inputs))}
        for i, n in enumerate(self.nodes):
            if i >= len(self.inputs) and i in live:
                remap[i] = out._make(Node(n.op, tuple(remap[a] for a in n.args), n.value))
        out.outputs = [remap[i] for i in self.outputs]
        return out, remap

    def validate(self) -> None:
        """Divisions may only produce outputs (the error analysis bounds the denominator over the domain)."""
        outs = set(self.outputs)
        for i, n in enumerate(self.nodes):
            if n.op == "div" and i not in outs:
                raise InputError("internal: a division inside a kernel program (only outputs may divide)")
            if any(self.nodes[a].op == "div" for a in n.args):
                raise InputError("internal: a quotient used as an operand")

    def operation_counts(self) -> dict[str, int]:
        """Floating-point operations per evaluation (negations are sign flips and counted apart)."""
        c = {"add": 0, "mul": 0, "div": 0, "neg": 0, "dot": 0}
        for n in self.nodes:
            if n.op in ("add", "sub"):
                c["add"] += 1
            elif n.op in ("mul", "div", "neg"):
                c[n.op] += 1
            elif n.op == "dot":
                pairs = len(n.args) // 2
                c["mul"] += pairs
                c["add"] += pairs - 1
                c["dot"] += 1
        c["flops"] = c["add"] + c["mul"] + c["div"]
        return c

    def degrees(self) -> list[tuple[int, ...] | None]:
        """Static degree of every node in each input (None for quotients)."""
        k = len(self.inputs)
        out: list[tuple[int, ...] | None] = []
        for n in self.nodes:
            d = [out[a] for a in n.args]
            if n.op == "input":
                out.append(tuple(1 if j == n.value else 0 for j in range(k)))
            elif n.op == "const":
                out.append((0,) * k)
            elif n.op == "neg":
                out.append(d[0])
            elif n.op in ("add", "sub"):
                out.append(tuple(map(max, d[0], d[1])))
            elif n.op in ("mul", "dot"):
                terms = [tuple(map(operator.add, x, y)) for x, y in zip(d[::2], d[1::2])]
                out.append(tuple(max(t[j] for t in terms) for j in range(k)))
            else:
                out.append(None)
        return out

    def evaluate(self, inputs: Sequence[Any], const: Callable[[Scalar], Any] = lambda c: c) -> list[Any]:
        """Values of every node for the given input values; ``const`` maps exact constants to the arithmetic
        wanted (identity: exact; ``to_double``: the kernel's floating-point semantics; ``enclosure``: balls)."""
        vals: list[Any] = []
        for n in self.nodes:
            x = [vals[a] for a in n.args]
            if n.op == "input":
                vals.append(inputs[n.value])
            elif n.op == "const":
                vals.append(const(n.value))
            elif n.op == "neg":
                vals.append(-x[0])
            elif n.op == "dot":  # left to right (not sum(): it compensates floats since Python 3.12)
                vals.append(reduce(operator.add, (x[i] * x[i + 1] for i in range(2, len(x), 2)), x[0] * x[1]))
            else:
                vals.append(_BINARY[n.op](x[0], x[1]))
        return vals

    def evaluate_outputs(self, inputs: Sequence[Any], const: Callable[[Scalar], Any] = lambda c: c) -> list[Any]:
        vals = self.evaluate(inputs, const)
        return [vals[o] for o in self.outputs]

    def constants(self) -> list[Scalar]:
        return [n.value for n in self.nodes if n.op == "const"]

    def __len__(self) -> int:
        return len(self.nodes)

    def __repr__(self) -> str:
        c = self.operation_counts()
        return f"<Program inputs {self.inputs}, {len(self.outputs)} outputs, {c['flops']} flops>"


Box = tuple[tuple[fmpq, fmpq], ...]


@dataclass(frozen=True)
class PowerNet:
    """A denominator that is the ``power``-th power of the polynomial with the Bernstein net ``net``: it is
    bounded below by the power of that polynomial's lower bound (sharper than the net of the power, whose
    coefficients can vanish where the base net has a zero coefficient)."""

    net: Any
    power: int


@dataclass
class Piece:
    """The program of one box of the domain; ``denominators`` maps a denominator node to the exact
    Bernstein net (over the box, local parameters in [0, 1]) of its value, or to a :class:`PowerNet`, used to
    bound it away from zero."""

    box: Box
    program: Program
    denominators: dict[int, Any] = field(default_factory=dict)


@dataclass
class Piecewise:
    """Programs on the boxes of a tensor subdivision of ``domain``: ``breakpoints[d]`` are the interior
    breakpoints in direction d (exact, increasing) and ``pieces[(i, j, ...)]`` the program of box (i, j, ...)."""

    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    domain: Box
    breakpoints: tuple[tuple[fmpq, ...], ...]
    pieces: dict[tuple[int, ...], Piece]

    def piece_index(self, point: Sequence[fmpq]) -> tuple[int, ...]:
        """The box of an exact point: in each direction the number of breakpoints <= the coordinate."""
        return tuple(sum(1 for b in bps if x >= b) for x, bps in zip(point, self.breakpoints))

    def piece_at(self, point: Sequence[fmpq]) -> Piece:
        return self.pieces[self.piece_index(point)]

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(b) + 1 for b in self.breakpoints)

    def operation_counts(self) -> dict[str, int]:
        """The counts of the most expensive piece (what one evaluation costs at most)."""
        counts = (p.program.operation_counts() for p in self.pieces.values())
        return max(counts, key=lambda c: c["flops"], default={})


def selection_threshold(b: Scalar) -> float:
    """The double ``d`` with ``x >= d  <=>  x >= b`` for every double x: b itself when representable, else the
    next double above it. Kernels compare against it, so they pick the same piece as exact arithmetic."""
    return round_up(b)


__all__ = ["Box", "Node", "Piece", "Piecewise", "PowerNet", "Program", "selection_threshold"]
