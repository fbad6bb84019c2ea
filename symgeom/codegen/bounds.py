r"""The forward error bound every kernel ships with, derived from its program and its exact constants.

**Model** (IEEE 754 binary64, round to nearest; Higham 2002, sec. 2.2, with gradual underflow): for doubles
x, y and op in {+, -, *, /}, fl(x op y) = (x op y)(1 + delta) + eta with |delta| <= u = 2^-53, eta = 0 for
+ and -, |eta| <= 2^-1074 for * and /; a constant c is stored as fl(c), with |c - fl(c)| computed exactly. No
overflow (checked: every magnitude stays below 2^1000); no reassociation (so no -ffast-math); a fused
multiply-add contracted by the compiler removes one rounding, which every rule below allows (delta = 0).

**Rules.** Each node z gets an error bound E_z >= |z^ - z| (z^ computed, z exact with exact constants) and a
magnitude M_z >= |z|. With â = a + e_a, |e_a| <= E_a:

* sum or difference:  E_z = (E_a + E_b)(1 + u) + u M_z, since z^ - z = (e_a +- e_b)(1 + delta) + z delta;
* product:  E_z = (M_a E_b + M_b E_a + E_a E_b)(1 + u) + u M_a M_b + eta,
  since â b^ - a b = a e_b + b e_a + e_a e_b; exact (E_z = |c| E_a) when one factor is a constant +-2^k >= 1;
* dot product sum_k a_k b_k of n terms, summed in any order, with or without FMA (Higham 2002, sec. 3.1:
  every term passes through at most n roundings):
  E_z = (1 + gamma_n) sum_k (M_a E_b + M_b E_a + E_a E_b) + gamma_n sum_k M_a M_b + n eta, gamma_n = nu/(1 - nu);
* quotient (outputs only), |W| >= W_min > E_W:
  E_q = [(E_X |W| + |X| E_W) / (|W| (|W| - E_W))](1 + u) + u |q| + eta,
  since X^/W^ - X/W = ((X^ - X) W - X (W^ - W)) / (W^ W) and |W^| >= |W| - E_W.

These are proved in ``derivations/higham2002_ch3_ch5.py`` (``symgeom verify higham2002 symgeom.codegen``),
which also re-derives Higham's gamma lemmas, the dot-product and Horner bounds through :func:`analyze`, and
the de Casteljau bound gamma_3n sum |b_i| B_i(t).

**Two evaluations of the rules.**

* :func:`uniform_bound` (the bound a kernel promises, for every point of its domain): M_z and E_z are
  polynomials in the inputs, nonnegative on the box. Inputs: M = |x| (a polynomial of constant sign on the
  box, else its maximum), E = 0. Sums: M_z = +-z itself when z is multi-affine and of one sign at the box's
  corners (so ``1 - t`` has M = 1 - t, which makes de Casteljau's bound sum |b_i| B_i(t)), else M_a + M_b.
  Products: M_a M_b. The bound is the largest Bernstein coefficient of E_out over the 4^k sub-boxes of a
  2^SPLITS subdivision of the box; a quotient uses, on each sub-box, the largest coefficients of E_X, M_X,
  E_W and a certified lower bound W_min of |W| (:func:`symgeom.codegen.ranges.net_lower_bound`; w_min^n for
  a denominator W = w^n, as the rational normal and curvature numerators have) in the quotient rule, and the
  bound is the largest over the sub-boxes.
* :class:`PointwiseAnalyzer` (at one parameter point): the same rules with the exact values |z| for M_z, in
  exact rational arithmetic (arb balls of 192 bits when constants are algebraic). It is smaller, and the
  harness checks the measured error against it as well.

>>> gamma(2) == 2 * U / (1 - 2 * U), U == fmpq(1, 2**53)
(True, True)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from itertools import product
from typing import Any

from flint import arb, fmpq, fmpq_mpoly
from flint import ctx as flint_ctx

from symgeom.codegen.constants import (
    MAX_SAFE,
    UNDERFLOW,
    UNIT_ROUNDOFF,
    arb_upper,
    enclosure,
    is_power_of_two,
    magnitude,
    magnitude_interval,
    rounding_error,
)
from symgeom.codegen.ir import Piece, PowerNet, Program
from symgeom.codegen.ranges import (
    bernstein_coefficients,
    context,
    crude_upper_bound,
    net_from_nested,
    net_lower_bound,
    subdivide_net,
    upper_bound,
)
from symgeom.errors import DegenerateConfigurationError, ResourceLimitError
from symgeom.exact.field import FieldElement

U = UNIT_ROUNDOFF
ETA = UNDERFLOW


@dataclass
class PieceBound:
    """The uniform bound of one piece: ``absolute[c]`` >= |computed_c - exact_c| everywhere on the box."""

    absolute: list[fmpq]
    denominator_lower: dict[int, fmpq]
    max_magnitude: fmpq
    values: dict = field(default_factory=dict)
    """Exact values (polynomials in x0, x1, ...) of the output nodes and their numerators and denominators,
    when every constant is rational: the kernel's proof evaluates these instead of the program."""


def _one_sign_at_corners(P: fmpq_mpoly, box: Sequence[tuple[fmpq, fmpq]]) -> int:
    """+1 / -1 if the multi-affine P is >= 0 / <= 0 at every corner of the box (hence on the box), else 0."""
    vals = [P(*c) if P.context().nvars() else P.leading_coefficient() for c in product(*box)]
    return 1 if all(v >= 0 for v in vals) else (-1 if all(v <= 0 for v in vals) else 0)


def _exact_factor(prog: Program, n) -> tuple[fmpq, int] | None:
    """(|c|, the other factor) of a product by a constant c = +-2^k (exact in binary64), else None."""
    for p, q in (n.args, n.args[::-1]):
        if prog.is_const(p) and is_power_of_two(prog.value_of(p)):
            return abs(fmpq(prog.value_of(p))), q
    return None


def gamma(n: int) -> fmpq:
    """gamma_n = n u / (1 - n u) (Higham 2002, Lemma 3.1)."""
    return n * U / (1 - n * U)


SPLITS = 2
"""The box is cut into 2^SPLITS sub-boxes per direction for the final maximum (and the quotient rule)."""


@dataclass
class Analysis:
    """Per node: exact value V (None when a constant is algebraic), magnitude M >= |V| and error bound E, as
    polynomials in the inputs (variables x0, x1, ...), nonnegative on the box."""

    V: list
    M: list
    E: list
    max_magnitude: fmpq


def analyze(prog: Program, box, u: fmpq | None = None, eta: fmpq | None = None) -> Analysis:
    """The rules of the module docstring as polynomials over the box (u, eta: the model's unit roundoff and
    underflow term; the defaults are binary64's)."""
    u = U if u is None else u
    eta = ETA if eta is None else eta
    k = len(prog.inputs)
    ctx = context(k)
    g = ctx.gens()
    one = ctx.constant(1)
    zero = ctx.constant(0)
    u1 = one * (1 + u)
    V: list[fmpq_mpoly | None] = []
    M: list[fmpq_mpoly] = []
    E: list[fmpq_mpoly] = []
    worst = fmpq(0)
    for n in prog.nodes:
        op = n.op
        if op == "input":
            a, b = box[n.value]
            x = g[n.value]
            V.append(x)
            M.append(x if a >= 0 else (-x if b <= 0 else ctx.constant(max(abs(a), abs(b)))))
            E.append(zero)
        elif op == "const":
            c = n.value
            V.append(None if isinstance(c, FieldElement) else ctx.constant(c))
            M.append(ctx.constant(magnitude(c)))
            E.append(ctx.constant(rounding_error(c)))
        elif op == "neg":
            a = n.args[0]
            V.append(-V[a] if V[a] is not None else None)
            M.append(M[a])
            E.append(E[a])
        elif op in ("add", "sub"):
            a, b = n.args
            v = None if V[a] is None or V[b] is None else (V[a] + V[b] if op == "add" else V[a] - V[b])
            m = M[a] + M[b]
            if v is not None and (v.is_zero() or all(int(d) <= 1 for d in v.degrees())):  # multi-affine
                sgn = _one_sign_at_corners(v, box)
                if sgn:
                    m = v if sgn > 0 else -v
            V.append(v)
            M.append(m)
            E.append((E[a] + E[b]) * u1 + m * u)
        elif op == "mul":
            a, b = n.args
            V.append(V[a] * V[b] if V[a] is not None and V[b] is not None else None)
            exact_factor = _exact_factor(prog, n)
            if exact_factor is not None:
                c, q = exact_factor
                M.append(M[q] * c)
                E.append(E[q] * c + (eta if c < 1 else 0) * one)
            else:
                M.append(M[a] * M[b])
                E.append((M[a] * E[b] + M[b] * E[a] + E[a] * E[b]) * u1 + M[a] * M[b] * u + eta * one)
        elif op == "dot":
            pairs = [(n.args[i], n.args[i + 1]) for i in range(0, len(n.args), 2)]
            gm = len(pairs) * u / (1 - len(pairs) * u)
            v = zero if all(V[a] is not None and V[b] is not None for a, b in pairs) else None
            m = e = zero
            for a, b in pairs:
                if v is not None:
                    v = v + V[a] * V[b]
                m = m + M[a] * M[b]
                e = e + M[a] * E[b] + M[b] * E[a] + E[a] * E[b]
            V.append(v)
            M.append(m)
            E.append(e * (1 + gm) + m * gm + eta * len(pairs) * one)
        else:  # div: an output, bounded below
            V.append(None)
            M.append(zero)
            E.append(zero)
        if op in ("mul", "add", "sub", "dot"):
            mm = crude_upper_bound(M[-1], box)
            worst = max(worst, mm)
            if mm > MAX_SAFE:
                raise ResourceLimitError(
                    "an intermediate value of the kernel may exceed 2^1000 in magnitude: binary64 could overflow "
                    "(scale the geometry or split the domain)"
                )
    return Analysis(V, M, E, worst)


def uniform_bound(piece: Piece, splits: int = SPLITS) -> PieceBound:
    """The bound the kernel promises on the piece's box (see the module docstring)."""
    prog = piece.program
    prog.validate()
    box = piece.box
    an = analyze(prog, box)
    V, M, E, worst = an.V, an.M, an.E, an.max_magnitude
    absolute = []
    lows: dict[int, fmpq] = {}
    subs = _sub_boxes(box, splits)
    wnets: dict[int, dict] = {}
    for o in prog.outputs:
        n = prog.nodes[o]
        if n.op != "div":
            absolute.append(max(upper_bound(E[o], sb) for sb in subs.values()))
            continue
        X, W = n.args
        if W not in wnets:
            wnets[W] = _denominator_subnets(piece, W, V[W], box, splits)
        subnets, power = wnets[W]
        worst_c = fmpq(0)
        for key, sb in subs.items():
            wmin = net_lower_bound(subnets[key], len(box), "denominator (weight)")[1] ** power
            lows[W] = min(lows.get(W, wmin), wmin)
            ex, mx, ew = upper_bound(E[X], sb), upper_bound(M[X], sb), upper_bound(E[W], sb)
            if ew >= wmin:
                raise DegenerateConfigurationError(
                    "the rounding error of the denominator can reach its smallest value on the domain: no error bound"
                )
            core = ex / (wmin - ew) + mx * ew / (wmin * (wmin - ew))
            worst_c = max(worst_c, core * (1 + U) + U * mx / wmin + ETA)
        absolute.append(worst_c)
    used = [j for o in prog.outputs for j in ((o, *prog.nodes[o].args) if prog.nodes[o].op == "div" else (o,))]
    return PieceBound(absolute, lows, worst, {j: V[j] for j in used if V[j] is not None})


def _sub_boxes(box, levels: int) -> dict[tuple[int, ...], tuple[tuple[fmpq, fmpq], ...]]:
    m = 2**levels
    out = {(): ()}
    for a, b in box:
        w = (b - a) / m
        out = {(*key, i): (*sb, (a + w * i, a + w * (i + 1))) for key, sb in out.items() for i in range(m)}
    return out


def _denominator_subnets(piece: Piece, W: int, v: fmpq_mpoly | None, box, levels: int) -> tuple[dict, int]:
    """(the Bernstein nets on the sub-boxes (local coordinates of each), n) of the polynomial whose n-th power
    is the denominator (n = 1 unless the piece gives a :class:`~symgeom.codegen.ir.PowerNet`)."""
    net = piece.denominators.get(W)
    power = 1
    if isinstance(net, PowerNet):
        net, power = net.net, net.power
    if net is not None:
        degs, raw = net_from_nested(net, len(box))
        # rational enclosures of algebraic coefficients keep sub-box lower bounds rigorous (see ranges)
        lohi = {idx: magnitude_interval(c) for idx, c in raw.items()}
        if all(a == b for a, b in lohi.values()):
            coeffs = {idx: a for idx, (a, _b) in lohi.items()}
        else:  # algebraic weights: certify the sign once on the whole box, then subdivide the lower-bound net
            sign = net_lower_bound(net, len(box), "denominator (weight)")[0]
            coeffs = {idx: (a if sign > 0 else -b) for idx, (a, b) in lohi.items()}
    elif v is None:
        raise DegenerateConfigurationError("internal: no Bernstein net for an algebraic denominator")
    else:
        degs, coeffs = bernstein_coefficients(v, box)
    return {key: (degs, sub) for key, sub in subdivide_net(coeffs, degs, levels).items()}, power


# -- pointwise -----------------------------------------------------------------------------------------------
class PointwiseAnalyzer:
    """Evaluates a program exactly at points and the running form of the error rules there."""

    PREC = 192

    def __init__(self, program: Program):
        self.program = program
        self.exact = all(not isinstance(c, FieldElement) for c in program.constants())
        self._consts: dict[int, tuple[Any, Any]] = {
            i: (fmpq(n.value), rounding_error(n.value))
            if self.exact
            else (enclosure(n.value, self.PREC), self._ball(rounding_error(n.value)))
            for i, n in enumerate(program.nodes)
            if n.op == "const"
        }
        self._pow2 = {i: f for i, n in enumerate(program.nodes) if n.op == "mul" and (f := _exact_factor(program, n))}
        sizes = {len(n.args) // 2 for n in program.nodes if n.op == "dot"}
        self._gamma = {k: (gamma(k) if self.exact else self._ball(gamma(k))) for k in sizes}

    def _ball(self, q: fmpq) -> arb:
        return enclosure(q, self.PREC)

    def run(self, point: Sequence[fmpq]) -> tuple[list[Any], list[Any]]:
        """(exact output values, error bounds) at an exact point; balls when the constants are algebraic."""
        if self.exact:
            return self._run(point, fmpq(U), fmpq(ETA), [fmpq(x) for x in point])
        with flint_ctx.workprec(self.PREC):
            return self._run(point, self._ball(U), self._ball(ETA), [self._ball(fmpq(x)) for x in point])

    def _run(self, point, u, eta, xs):
        prog = self.program
        V: list[Any] = []
        E: list[Any] = []
        zero = xs[0] * 0 if xs else fmpq(0)
        u1 = 1 + u
        for i, n in enumerate(prog.nodes):
            op = n.op
            if op == "input":
                V.append(xs[n.value])
                E.append(zero)
            elif op == "const":
                V.append(self._consts[i][0])
                E.append(self._consts[i][1])
            elif op == "neg":
                V.append(-V[n.args[0]])
                E.append(E[n.args[0]])
            elif op in ("add", "sub"):
                a, b = n.args
                v = V[a] + V[b] if op == "add" else V[a] - V[b]
                V.append(v)
                E.append((E[a] + E[b]) * u1 + abs(v) * u)
            elif op == "dot":
                pairs = [(n.args[j], n.args[j + 1]) for j in range(0, len(n.args), 2)]
                g = self._gamma[len(pairs)]
                v = m = e = zero
                for a, b in pairs:
                    v = v + V[a] * V[b]
                    m = m + abs(V[a] * V[b])
                    e = e + abs(V[a]) * E[b] + abs(V[b]) * E[a] + E[a] * E[b]
                V.append(v)
                E.append(e * (1 + g) + m * g + eta * len(pairs))
            elif op == "mul":
                a, b = n.args
                v = V[a] * V[b]
                V.append(v)
                if i in self._pow2:
                    c, q = self._pow2[i]
                    E.append(E[q] * c + (eta if c < 1 else zero))
                else:
                    E.append((abs(V[a]) * E[b] + abs(V[b]) * E[a] + E[a] * E[b]) * u1 + abs(v) * u + eta)
            else:
                a, b = n.args
                w = abs(V[b])
                if not w - E[b] > 0:
                    raise DegenerateConfigurationError(
                        f"at {tuple(str(x) for x in point)} the denominator is within its rounding error of zero"
                    )
                v = V[a] / V[b]
                V.append(v)
                E.append((E[a] * w + abs(V[a]) * E[b]) / (w * (w - E[b])) * u1 + abs(v) * u + eta)
        return [V[o] for o in prog.outputs], [E[o] for o in prog.outputs]


def upper_of(x: Any) -> fmpq:
    """A rational upper bound of an exact rational or a ball."""
    return arb_upper(x) if isinstance(x, arb) else fmpq(x)


__all__ = ["Analysis", "PieceBound", "PointwiseAnalyzer", "analyze", "gamma", "uniform_bound", "upper_of"]
