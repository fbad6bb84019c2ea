"""A kernel: the program of an exact object, its strategy, its proof and its error bound, for every target.

:func:`build_kernel` takes a Bezier curve or surface, a B-spline curve or surface (polynomial or rational) or an
:class:`~symgeom.codegen.expression.Expression`, a quantity (:mod:`symgeom.codegen.quantities`) and a strategy,
and returns a :class:`Kernel`:

1. the domain is cut into the Bezier pieces of the object (one piece for Bezier objects and expressions); each
   piece gets a program over the *global* parameters, beginning with its local parameters
   s = (t - a) * (1 / (b - a)) and the complements 1 - s;
2. **proof**: on every piece the program, evaluated in exact arithmetic with its exact constants, is compared
   with the exact quantity (symgeom's Bezier algebra) as polynomials: X_prog W_ref - X_ref W_prog vanishes on a
   tensor grid of (degree + 1) distinct points per direction, hence identically. The kernel computes the
   object up to floating-point rounding only;
3. **bound**: :func:`symgeom.codegen.bounds.uniform_bound` on every piece; the kernel promises the largest;
4. **strategy**: ``auto`` builds every applicable strategy and takes the one with the fewest floating-point
   operations (a division counted as 4) among those whose bound, relative to the size of the output (the
   largest exact |value| on a 5 x 5 grid of every piece), is at most ``tolerance`` (default 1e-11: eleven
   digits relative to the output's scale); when none qualifies, the most accurate one. A strategy whose error
   cannot be bounded (a denominator's rounding error reaching its smallest value) is left out with the reason.
   The candidates, their costs and bounds are recorded in ``kernel.choice``.

>>> k = build_kernel(BezierCurve([[0, 0], [1, 3]]))
>>> k.strategy, k.outputs, k.proof["program_equals_object"], [float(b) for b in k.absolute_bound]
('de-casteljau', ('x', 'y'), True, [0.0, 3.3306690738754696e-16])
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from itertools import product
from typing import Any

from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bezier.form import BernsteinForm
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.codegen.bounds import PieceBound, uniform_bound
from symgeom.codegen.constants import magnitude
from symgeom.codegen.expression import Expression
from symgeom.codegen.ir import Box, Piece, Piecewise, Program
from symgeom.codegen.quantities import (
    CartesianJets,
    Quantity,
    factored_strategies,
    factored_sub_strategy,
    quantity,
)
from symgeom.codegen.strategies import BASIC_STRATEGIES, net_program, weight_grid
from symgeom.errors import DegenerateConfigurationError, InputError, ResourceLimitError, VerificationError
from symgeom.exact.field import FieldElement, Scalar, exact

STRATEGIES = ("auto", *BASIC_STRATEGIES, "factored", "factored-horner")
MAX_PIECES = 1024
DIVISION_COST = 4
DERIVED = ("normal", "gaussian-curvature-numerator", "curvature-numerator")


@dataclass
class SourcePiece:
    index: tuple[int, ...]
    box: Box
    bezier: BernsteinForm | None


@dataclass
class Source:
    """A normalized view of the input object."""

    kind: str  # "curve" | "surface" | "expression"
    k: int
    dimension: int
    rational: bool
    description: dict
    domain: Box
    breakpoints: tuple[tuple[fmpq, ...], ...]
    pieces: list[SourcePiece]
    obj: Any

    def check_regular(self, quantity: str) -> None:
        """Refuse a normal or a curvature of a degenerate object: a surface whose S_u x S_v vanishes identically
        (a point or a curve), a curve whose C' vanishes identically (a point)."""
        if self.kind == "expression" or ("normal" not in quantity and "curvature" not in quantity):
            return
        if self.k == 2 and all(p.bezier.derivative(0).cross(p.bezier.derivative(1)).is_zero() for p in self.pieces):
            raise DegenerateConfigurationError(
                f"the surface is a point or a curve (S_u x S_v = 0 identically): it has no {quantity}"
            )
        if self.k == 1 and all(p.bezier.derivative(0).is_zero() for p in self.pieces):
            raise DegenerateConfigurationError(
                f"the curve is a single point (C' = 0 identically): it has no {quantity}"
            )

    @property
    def inputs(self) -> tuple[str, ...]:
        """The kernel's parameter names: the expression's variables, ``t`` (curves) or ``u, v`` (surfaces)."""
        return self.obj.variables if self.kind == "expression" else ("t",) if self.k == 1 else ("u", "v")


def source_of(obj: Any) -> Source:
    """Pieces, domain and description of a supported object (InputError for anything else)."""
    if isinstance(obj, Expression):
        k = len(obj.variables)
        pieces = [SourcePiece((0,) * k, obj.domain, None)]
        return Source("expression", k, obj.dimension, obj.rational, obj.describe(), obj.domain, ((),) * k, pieces, obj)
    extra: dict = {}
    if isinstance(obj, (BezierCurve, BezierSurface)):
        if obj.field.params:
            raise InputError(
                f"the object depends on the parameters {obj.field.params}: substitute values (.subs) before "
                "generating code"
            )
        kind, k, domain = "bezier", obj.k, ((fmpq(0), fmpq(1)),) * obj.k
        pieces, bps = [SourcePiece((0,) * k, domain, obj)], ((),) * k
    elif isinstance(obj, BSplineCurve):
        raw = obj.bezier_pieces()
        kind, k, domain = "bspline", 1, (obj.domain,)
        pieces = [SourcePiece((i,), ((a, b),), C) for i, (a, b, C) in enumerate(raw)]
        bps = (tuple(a for a, _b, _C in raw[1:]),)
        extra["knots"] = [str(x) for x in obj.knots]
    elif isinstance(obj, BSplineSurface):
        patches = obj.bezier_patches()
        us = sorted({d[0] for d, _S in patches})
        vs = sorted({d[2] for d, _S in patches})
        kind, k, domain = "bspline", 2, tuple(obj.domain)
        pieces = [SourcePiece((us.index(d[0]), vs.index(d[2])), ((d[0], d[1]), (d[2], d[3])), S) for d, S in patches]
        bps = (tuple(us[1:]), tuple(vs[1:]))
        extra["knots"] = [[str(x) for x in obj.knots_u], [str(x) for x in obj.knots_v]]
    else:
        raise InputError(
            f"cannot generate a kernel for {type(obj).__name__}: give a Bezier or B-spline curve or surface, or an "
            "Expression"
        )
    for p in pieces:
        if p.bezier.field.params:
            raise InputError(f"the object depends on the parameters {p.bezier.field.params}: substitute values first")
    desc = {
        "type": f"{kind}-{'curve' if k == 1 else 'surface'}",
        "rational": obj.rational,
        "degree": obj.degree if k == 1 else list(obj.degree),
        **extra,
        "dimension": obj.dimension,
        "field": repr(pieces[0].bezier.field),
    }
    return Source("curve" if k == 1 else "surface", k, obj.dimension, obj.rational, desc, domain, bps, pieces, obj)


@dataclass
class Kernel:
    """A generated kernel, independent of the target language (see the module docstring)."""

    source: Source
    quantity: str
    strategy: str
    choice: dict
    piecewise: Piecewise
    bounds: dict[tuple[int, ...], PieceBound]
    forms: dict[tuple[int, ...], Any]
    proof: dict = field(default_factory=dict)
    _jets: dict = field(default_factory=dict, repr=False)

    @property
    def inputs(self) -> tuple[str, ...]:
        return self.piecewise.inputs

    @property
    def outputs(self) -> tuple[str, ...]:
        return self.piecewise.outputs

    @property
    def domain(self) -> Box:
        return self.piecewise.domain

    @property
    def absolute_bound(self) -> list[fmpq]:
        """The promised bound per output: the largest over the pieces."""
        return [max(col) for col in zip(*(b.absolute for b in self.bounds.values()))]

    def operation_counts(self) -> dict[str, int]:
        return self.piecewise.operation_counts()

    def reference(self, point: Sequence[fmpq]) -> list[Scalar]:
        """The exact output values at a point of the domain (independent of the program)."""
        if any(not a <= x <= b for x, (a, b) in zip(point, self.domain)):
            raise InputError(f"{tuple(str(p) for p in point)} is outside the domain")
        obj, q = self.source.obj, self.quantity
        if self.source.kind == "expression":
            return obj.value(point)
        if isinstance(obj, (BSplineCurve, BSplineSurface)) and q in (
            "point",
            "derivative",
            "derivative-u",
            "derivative-v",
        ):
            if q != "point":
                obj = obj.derivative() if isinstance(obj, BSplineCurve) else obj.derivative(0 if q[-1] == "u" else 1)
            v = obj(*point)
            return list(v) if isinstance(v, tuple) else [v]
        idx = self.piecewise.piece_index(point)
        local = _local(point, self.piecewise.pieces[idx].box)
        if self.source.rational and q in DERIVED:
            # from the Cartesian derivatives, independent of the homogeneous forms the program was built from
            if idx not in self._jets:
                sp = next(p for p in self.source.pieces if p.index == idx)
                self._jets[idx] = CartesianJets(sp.bezier, [b - a for a, b in sp.box])
            return self._jets[idx].value(q, local)
        return self.forms[idx].point(local)

    def describe(self) -> dict:
        return {
            "object": dict(self.source.description),
            "quantity": self.quantity,
            "inputs": list(self.inputs),
            "outputs": list(self.outputs),
            "domain": [[str(a), str(b)] for a, b in self.domain],
            "pieces": len(self.piecewise.pieces),
            "breakpoints": [[str(x) for x in bp] for bp in self.piecewise.breakpoints],
        }


# -- building ------------------------------------------------------------------------------------------------
def _local_parameters(prog: Program, box: Box) -> tuple[list[int], list[int]]:
    params, comps = [], []
    for d, (a, b) in enumerate(box):
        x = prog.input(d)
        s = prog.mul(prog.sub(x, prog.const(a)), prog.const(1 / (b - a)))
        params.append(s)
        comps.append(prog.sub(prog.const(1), s))
    return params, comps


def _build_pieces(source: Source, q: Quantity | None, strategy: str) -> tuple[Piecewise, dict]:
    inputs = source.inputs
    pieces: dict[tuple[int, ...], Piece] = {}
    forms: dict[tuple[int, ...], Any] = {}
    outputs = source.obj.names if source.kind == "expression" else q.components(source.dimension, source.k)
    for sp in source.pieces:
        prog = Program(inputs)
        params, comps = _local_parameters(prog, sp.box)
        if source.kind == "expression":
            outs, dens = source.obj.build(prog, strategy, params, comps)
            forms[sp.index] = None
        else:
            if sp is source.pieces[0]:
                source.check_regular(q.name)
            widths = [b - a for a, b in sp.box]
            forms[sp.index] = form = q.form(sp.bezier, widths)
            dens = {}
            if strategy in ("factored", "factored-horner"):
                outs, dens = q.factored(prog, sp.bezier, widths, params, comps, factored_sub_strategy(strategy))
            else:
                net = form.control_net()
                outs, W = net_program(prog, net, source.k, form.rational, strategy, params, comps)
                dens = {W: weight_grid(net, source.k)} if W is not None else {}
        prog.outputs = list(outs)
        pruned, remap = prog.pruned_with_map()
        pruned.validate()
        pieces[sp.index] = Piece(sp.box, pruned, {remap[w]: net for w, net in dens.items() if w in remap})
    pw = Piecewise(inputs, tuple(outputs), source.domain, source.breakpoints, pieces)
    return pw, forms


def available_strategies(source: Source, q: Quantity | None) -> list[str]:
    if source.kind == "expression":
        return [*BASIC_STRATEGIES, "factored"]
    basic = BASIC_STRATEGIES if q is None or not source.rational or q.basic_for_rational else ()
    return [*basic, *(factored_strategies(q) if q is not None else ())]


def _cost(pw: Piecewise) -> int:
    c = pw.operation_counts()
    return c["add"] + c["mul"] + DIVISION_COST * c["div"]


def _output_scale(source: Source, forms: dict, pw: Piecewise) -> fmpq:
    """The largest exact |output| on a 5 x 5 grid of every piece (1 if the output vanishes there)."""
    best = fmpq(0)
    for idx, piece in pw.pieces.items():
        for p in _grid(piece.box, [4] * source.k):
            try:
                vals = source.obj.value(p) if source.kind == "expression" else forms[idx].point(_local(p, piece.box))
            except InputError:
                continue  # a point at infinity of a rational object: not a sample of its size
            best = max([best, *map(magnitude, vals)])
    return best if best > 0 else fmpq(1)


DEFAULT_TOLERANCE = fmpq(1, 10**11)


def build_kernel(
    obj: Any, quantity_name: str = "point", strategy: str = "auto", prove: bool = True, tolerance: Any = None
) -> Kernel:
    """The kernel of ``quantity_name`` of ``obj`` with the given strategy (see the module docstring)."""
    tol = DEFAULT_TOLERANCE if tolerance is None else exact(tolerance)
    if isinstance(tol, FieldElement) or not tol > 0:
        raise InputError(f"the tolerance must be a positive rational, got {tolerance!r}")
    if strategy not in STRATEGIES:
        raise InputError(f"unknown strategy {strategy!r}; use one of {', '.join(STRATEGIES)}")
    source = source_of(obj)
    if source.kind == "expression":
        if quantity_name != "point":
            raise InputError("expression inputs have the quantity 'point' only (the expressions themselves)")
        q = None
    else:
        q = quantity(quantity_name)
        q.check(source.k, source.dimension, source.rational)
    if len(source.pieces) > MAX_PIECES:
        raise ResourceLimitError(
            f"{len(source.pieces)} pieces: kernels are straight-line per piece (at most {MAX_PIECES})"
        )
    avail = available_strategies(source, q)
    if strategy != "auto" and strategy not in avail:
        raise InputError(f"the strategy {strategy!r} does not apply here; available: {', '.join(avail)}")
    names = avail if strategy == "auto" else [strategy]
    built, exact_relative, scale, unbounded = {}, {}, None, {}
    for s in names:
        pw, forms = _build_pieces(source, q, s)
        scale = _output_scale(source, forms, pw) if scale is None else scale
        try:
            bounds = {idx: uniform_bound(p) for idx, p in pw.pieces.items()}
        except DegenerateConfigurationError as err:
            if len(names) == 1:
                raise
            unbounded[s] = str(err)  # e.g. a denominator's rounding error reaching its size: not a candidate
            continue
        built[s] = (pw, forms, bounds)
        exact_relative[s] = max(max(b.absolute) for b in bounds.values()) / scale
    if not built:
        raise DegenerateConfigurationError(f"no strategy has an error bound: {next(iter(unbounded.values()))}")
    names = [s for s in names if s in built]
    cost = {s: _cost(built[s][0]) for s in names}
    ok = [s for s in names if exact_relative[s] <= tol]
    if strategy != "auto":
        s, reason = strategy, "requested"
    elif ok:
        s = min(ok, key=lambda c: cost[c])
        reason = (
            f"fewest operations ({cost[s]}, a division counted as {DIVISION_COST}) among the strategies "
            f"whose bound is at most {float(tol):.0e} of the output scale {float(scale):.3e}"
        )
    else:
        s = min(names, key=lambda c: (exact_relative[c], cost[c]))
        reason = f"no strategy reaches the tolerance {float(tol):.0e}: the most accurate one"
    choice = {
        "chosen_by": "auto" if strategy == "auto" else "user",
        "reason": reason,
        "output_scale": float(scale),
        "tolerance": float(tol),
        "candidates": [
            {
                "strategy": c,
                "cost": cost[c],
                "operations": built[c][0].operation_counts(),
                "uniform_bound": float(exact_relative[c] * scale),
                "relative_to_scale": float(exact_relative[c]),
            }
            for c in names
        ]
        + [{"strategy": c, "skipped": why} for c, why in unbounded.items()],
    }
    pw, forms, bounds = built[s]
    kernel = Kernel(source, quantity_name, s, choice, pw, bounds, forms)
    if prove:
        kernel.proof = prove_kernel(kernel)
    return kernel


# -- exact reference values ----------------------------------------------------------------------------------
def _local(point: Sequence[fmpq], box: Box) -> list[fmpq]:
    return [(x - a) / (b - a) for x, (a, b) in zip(point, box)]


# -- the proof -----------------------------------------------------------------------------------------------
def _grid(box: Box, degrees: Sequence[int]) -> list[tuple[fmpq, ...]]:
    axes = [
        [a + (b - a) * fmpq(i, d) for i in range(d + 1)] if d > 0 else [(a + b) / 2] for (a, b), d in zip(box, degrees)
    ]
    return list(product(*axes))


def _homogeneous_reference(kernel: Kernel, idx):
    """(point -> (numerators, denominators), numerator degrees, denominator degrees) of the exact quantity on a
    piece."""
    src = kernel.source
    box = kernel.piecewise.pieces[idx].box
    k = src.k
    if src.kind == "expression":
        fr = src.obj.fractions

        def ev(p):
            return [n(*p) for n, _d in fr], [d(*p) for _n, d in fr]

        nd = [max([0, *(int(n.degrees()[i]) for n, _d in fr if not n.is_zero())]) for i in range(k)]
        return ev, nd, [max([0, *(int(d.degrees()[i]) for _n, d in fr)]) for i in range(k)]
    form = kernel.forms[idx]

    def evh(p):
        h = form.evaluate_exact(_local(p, box))
        return (h[1:], [h[0]] * (len(h) - 1)) if form.rational else (h, [fmpq(1)] * len(h))

    degs = list(form.degrees)
    return evh, degs, (degs if form.rational else [0] * k)


def prove_kernel(kernel: Kernel) -> dict:
    """Prove that every piece's program equals the exact quantity (see the module docstring); raises
    VerificationError otherwise.

    When the program's numerators and denominators are those of the reference (the same homogeneous
    coordinates), the identities X_prog = X_ref and W_prog = W_ref are checked on a grid of the larger of their
    degrees + 1 points per direction; otherwise (or if that fails) the cross-multiplied identity
    X_prog W_ref = X_ref W_prog on the grid of its degree."""
    checked = 0
    for idx, piece in kernel.piecewise.pieces.items():
        prog = piece.program
        ref, num_degs, den_degs = _homogeneous_reference(kernel, idx)
        pdeg = prog.degrees()
        k = len(num_degs)
        zero = (0,) * k
        parts = []
        for o in prog.outputs:
            n = prog.nodes[o]
            parts.append(n.args if n.op == "div" else (o, None))
        known = kernel.bounds[idx].values if idx in kernel.bounds else {}
        needed = {X for X, _W in parts} | {W for _X, W in parts if W is not None}
        symbolic = needed <= set(known)

        embed = _common_field_embedding(prog)

        def values(p, symbolic=symbolic, known=known, needed=needed, prog=prog, embed=embed):
            # the program's exact value: computed symbolically over Q[x] by the analysis, or evaluated here (with
            # every constant in one field, so that no operation has to join fields)
            return {j: known[j](*p) for j in needed} if symbolic else prog.evaluate(list(p), embed)

        def wdeg(W, pdeg=pdeg, zero=zero):
            return pdeg[W] if W is not None else zero

        separate = [
            max([num_degs[i], den_degs[i], *(pdeg[X][i] for X, _W in parts), *(wdeg(W)[i] for _X, W in parts)])
            for i in range(k)
        ]
        grid = _grid(piece.box, separate)
        ok = True
        for p in grid:
            vals, (nums, dens) = values(p), ref(p)
            for c, (X, W) in enumerate(parts):
                if not (_equal(vals[X], nums[c]) and _equal(vals[W] if W is not None else 1, dens[c])):
                    ok = False
                    break
            if not ok:
                break
        if ok:
            checked += len(grid)
            continue
        bound = [0] * k
        for X, W in parts:
            bound = [max(b, x + rd, w + rn) for b, x, w, rd, rn in zip(bound, pdeg[X], wdeg(W), den_degs, num_degs)]
        for p in _grid(piece.box, bound):
            vals, (nums, dens) = values(p), ref(p)
            for c, (X, W) in enumerate(parts):
                if not _equal(vals[X] * dens[c], nums[c] * (vals[W] if W is not None else 1)):
                    raise VerificationError(
                        f"the program of piece {idx} differs from the exact {kernel.quantity} at "
                        f"{tuple(str(x) for x in p)} (output {kernel.outputs[c]})"
                    )
            checked += 1
    return {
        "program_equals_object": True,
        "method": "every piece's program with its exact constants (evaluated symbolically over Q[u, v], or in "
        "exact field arithmetic for algebraic constants) equals the exact quantity on a tensor grid of degree + 1 "
        "distinct rational points per direction (its numerators and denominators those of the exact quantity, or "
        "cross-multiplied numerators and denominators): a polynomial identity",
        "points": checked,
    }


def _common_field_embedding(prog: Program):
    """A map of the program's exact constants into the field they generate together (the identity when they
    are rational)."""
    fields = {c.field for c in prog.constants() if isinstance(c, FieldElement)}
    if not fields:
        return lambda c: c
    first, *rest = fields
    F = first.join(*rest)
    return lambda c: F(c) if isinstance(c, FieldElement) else c


def _equal(a: Any, b: Any) -> bool:
    d = a - b
    return d.is_zero() if isinstance(d, FieldElement) else d == 0


__all__ = ["MAX_PIECES", "STRATEGIES", "Kernel", "Source", "available_strategies", "build_kernel", "source_of"]
