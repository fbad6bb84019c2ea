"""Rational functions of named variables as kernel inputs: scalar fields and vector expressions.

``Expression(["u**2 - v", "u*v/(1 + u**2)"], ["u", "v"], [["0", "1"], ["0", "1"]])`` is a vector of exact
rational functions on a box. The exact values come from symgeom's exact core (each component a quotient of
FLINT polynomials); sympy is used only to read the text and to find common subexpressions (``sympy.cse``) for
the ``factored`` strategy, which keeps the structure the user wrote. Divisions are lifted out of that structure
(a/b + c/d -> (a d + c b) / (b d)), so the program divides once per component at the end and the error analysis
can bound the denominator over the box. The other strategies evaluate the numerator and denominator
polynomials in the Bernstein basis of the box (``de-casteljau``) or in the power basis of the box's local
coordinates (``horner``, ``expanded``).

JSON form (accepted by ``symgeom codegen`` and ``symgeom oracle`` besides the geometry schema)::

    {"type": "expression", "variables": ["u", "v"], "domain": [["0", "1"], ["0", "1"]],
     "expressions": ["u**2 - v", "u*v/(1 + u**2)"], "names": ["f", "g"]}

Unknown keys are errors naming their JSON Pointer (:data:`EXPRESSION_KEYS`), except inside a free ``"meta"``
object (``symgeom schema expression`` prints the JSON Schema).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

from flint import fmpq, fmpq_mpoly

from symgeom.codegen.backends.base import reserved_in
from symgeom.codegen.ir import Program
from symgeom.codegen.ranges import bernstein_coefficients, context, net_lower_bound
from symgeom.codegen.strategies import scalar_program
from symgeom.errors import DegenerateConfigurationError, InputError, ResourceLimitError
from symgeom.exact.field import FieldElement, exact, from_sympy, parse_expression
from symgeom.exact.grammar import as_sympy
from symgeom.exact.jsondata import check_keys, number_from_json

EXPRESSION_KEYS = ("type", "variables", "domain", "expressions", "names")
"""The keys of an expression input (besides ``"meta"``, the free object)."""

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")  # used with fullmatch: no "$" that would let "kern\n" through
_IDENT_MAX = 63  # C99's significant length of an internal identifier
_TEMPORARY = re.compile(r"[tirGH][0-9]+")  # t<i> temporaries, i<d> piece indices, numpy's registers r, G, H


def check_identifier(name: str, what: str) -> str:
    """``name`` if it is usable as an identifier in the C, CUDA, Rust and Python (numpy) code, else InputError.

    The name must be 1 to 63 ASCII letters, digits and underscores, not starting with a digit (the whole
    string: no trailing newline, no look-alike letters), not a keyword, standard-library or built-in name of
    any target (:data:`symgeom.codegen.backends.base.RESERVED_BY_LANGUAGE`), and not one of the names the
    generator uses for its temporaries (``t<i>``, ``i<d>``, ``r<i>``, ``G<i>``, ``H<i>``, anything starting
    with ``_``). ``what`` names the option or field in the message (``--name``, ``variable``, ...).

    >>> check_identifier("blend", "--name")
    'blend'
    >>> check_identifier("free", "--name")
    Traceback (most recent call last):
    ...
    symgeom.errors.InputError: --name 'free' is reserved: a keyword, standard-library or built-in name of C; \
choose another name
    """
    rule = f"use 1 to {_IDENT_MAX} ASCII letters, digits and _, not starting with a digit"
    if not isinstance(name, str):
        raise InputError(f"{what} must be a string ({rule}), got {type(name).__name__}")
    shown = ascii(name if len(name) <= 80 else name[:80]) + ("..." if len(name) > 80 else "")
    if len(name) > _IDENT_MAX:
        raise InputError(f"{what} {shown} has {len(name)} characters: {rule}")
    if not _IDENT.fullmatch(name):
        raise InputError(f"{what} {shown} is not an identifier: {rule}")
    langs = reserved_in(name)
    if langs:
        kinds = [x for x in langs if x != "the generated code"]
        why = [f"a keyword, standard-library or built-in name of {', '.join(kinds)}"] if kinds else []
        if len(kinds) < len(langs):
            why.append("a name the generated code uses itself")
        raise InputError(f"{what} {name!r} is reserved: {' and '.join(why)}; choose another name")
    if _TEMPORARY.fullmatch(name) or name.startswith("_"):
        raise InputError(
            f"{what} {name!r} collides with the names of generated temporaries (t<i>, i<d>, r<i>, G<i>, H<i>, "
            "names starting with _); choose another name"
        )
    return name


class Expression:
    """A scalar or vector rational function of 1 or 2 variables on a box (see the module docstring)."""

    def __init__(
        self,
        expressions: Sequence[Any],
        variables: Sequence[str],
        domain: Sequence[Sequence[Any]],
        names: Sequence[str] | None = None,
    ):
        import sympy

        if isinstance(expressions, (str, sympy.Basic)):
            expressions = [expressions]
        if not expressions:
            raise InputError("an expression input needs at least one expression")
        vs = [check_identifier(v, "variable") for v in variables]
        if len(vs) not in (1, 2) or len(set(vs)) != len(vs):
            raise InputError("give one or two distinct variables (the kernel's parameters)")
        if len(domain) != len(vs):
            raise InputError(f"the domain needs one interval per variable ({len(vs)})")
        box = []
        for v, iv in zip(vs, domain):
            if not isinstance(iv, (list, tuple)) or len(iv) != 2:
                raise InputError(f"the domain of {v} must be [lo, hi]")
            lo, hi = exact(iv[0]), exact(iv[1])
            if isinstance(lo, FieldElement) or isinstance(hi, FieldElement):
                raise InputError(f"the domain of {v} must have rational ends")
            if not lo < hi:
                raise InputError(f"the domain of {v} must have lo < hi, got [{lo}, {hi}]")
            box.append((fmpq(lo), fmpq(hi)))
        self.variables = tuple(vs)
        self.domain = tuple(box)
        self.sympy_exprs = []
        for e in expressions:
            se = _parse(e, "expression")
            if se.has(sympy.Float):
                from symgeom.errors import ExactnessError

                raise ExactnessError(f"{se} contains a floating point number; write it as an exact rational")
            extra = {s.name for s in se.free_symbols} - set(vs)
            if extra:
                raise InputError(f"the expression {se} uses {sorted(extra)}, which are not among the variables {vs}")
            self.sympy_exprs.append(se)
        if names is None:
            names = ["f"] if len(self.sympy_exprs) == 1 else [f"f{i}" for i in range(len(self.sympy_exprs))]
        if len(names) != len(self.sympy_exprs):
            raise InputError("give one name per expression")
        self.names = tuple(check_identifier(n, "output name") for n in names)
        self.ctx = context(len(vs))
        self.fractions = [self._fraction(e) for e in self.sympy_exprs]
        for (_num, den), e in zip(self.fractions, self.sympy_exprs):
            self._check_no_pole(den, e)

    # -- exact values -------------------------------------------------------------------------------------
    def _fraction(self, e) -> tuple[fmpq_mpoly, fmpq_mpoly]:
        from symgeom.errors import NotRationalError

        try:
            v = from_sympy(e)
        except NotRationalError:
            raise InputError(
                f"{e} is not a rational function of the variables (use + - * / and integer powers)"
            ) from None
        if not isinstance(v, FieldElement):
            return self.ctx.constant(v), self.ctx.constant(1)
        if v.used_radicals or v.field.has_imaginary_unit:
            raise InputError(f"{e} is not a rational function with rational coefficients (it has radicals or I)")
        to = {n: f"x{self.variables.index(n)}" for n in v.field.ctx.names() if n in self.variables}
        return v.num.project_to_context(self.ctx, to), v.den.project_to_context(self.ctx, to)

    def _check_no_pole(self, den: fmpq_mpoly, e) -> None:
        if den.is_constant():
            return
        try:
            net_lower_bound(bernstein_coefficients(den, self.domain), len(self.variables), "denominator")
        except DegenerateConfigurationError as err:
            raise DegenerateConfigurationError(f"{e}: {err}") from None

    def value(self, point: Sequence[Any]) -> list[fmpq]:
        """Exact values of every component at a rational point."""
        xs = [fmpq(exact(x)) for x in point]
        if any(den(*xs) == 0 for _num, den in self.fractions):
            raise InputError(f"the expression has a pole at {tuple(str(x) for x in xs)}")
        return [num(*xs) / den(*xs) for num, den in self.fractions]

    @property
    def dimension(self) -> int:
        return len(self.sympy_exprs)

    @property
    def rational(self) -> bool:
        return any(not den.is_constant() for _n, den in self.fractions)

    def describe(self) -> dict:
        return {
            "type": "expression",
            "variables": list(self.variables),
            "domain": [[str(a), str(b)] for a, b in self.domain],
            "expressions": [str(e) for e in self.sympy_exprs],
            "names": list(self.names),
            "field": "QQ",
        }

    # -- programs -----------------------------------------------------------------------------------------
    def build(self, prog: Program, strategy: str, params: Sequence[int], comps: Sequence[int]) -> tuple[list, dict]:
        """Output nodes and {denominator node: Bernstein net over the box} for the given strategy."""
        if strategy == "factored":
            return self._build_factored(prog)
        k = len(self.variables)
        outs = []
        dens = {}
        for num, den in self.fractions:
            n_node = scalar_program(prog, self._grid(num), k, strategy, params, comps)
            if den.is_constant() and den.leading_coefficient() == 1:
                outs.append(n_node)
                continue
            if den.is_constant():
                d_node = prog.const(den.leading_coefficient())
            else:
                d_node = scalar_program(prog, self._grid(den), k, strategy, params, comps)
            outs.append(prog.div(n_node, d_node))
            dens[d_node] = self._grid(den)
        return outs, dens

    def _grid(self, p: fmpq_mpoly) -> Any:
        degs, coeffs = bernstein_coefficients(p, self.domain)
        return nest(coeffs, degs)

    def _build_factored(self, prog: Program) -> tuple[list, dict]:
        import sympy

        env: dict = {sympy.Symbol(v): (prog.input(i), None) for i, v in enumerate(self.variables)}
        repl, reduced = sympy.cse(self.sympy_exprs)
        for s, e in repl:
            env[s] = _lift(prog, e, env)
        outs = []
        for e in reduced:  # each quotient right after its numerator and denominator
            n, d = _lift(prog, e, env)
            outs.append(prog.div(n, d) if d is not None else n)
        return outs, {}


def nest(coeffs: dict, degs: tuple[int, ...]) -> Any:
    """A dense nested list from {index: value} at the given degrees."""

    def build(prefix, d):
        return coeffs[prefix] if d == len(degs) else [build((*prefix, i), d + 1) for i in range(degs[d] + 1)]

    return build((), 0)


Frac = tuple[int, int | None]


def _mul_den(prog: Program, a: int | None, b: int | None) -> int | None:
    return b if a is None else a if b is None else prog.mul(a, b)


def _power(prog: Program, x: int, k: int) -> int:
    """x^k (k >= 1) by repeated squaring."""
    result = None
    base = x
    while k:
        if k & 1:
            result = base if result is None else prog.mul(result, base)
        k >>= 1
        if k:
            base = prog.mul(base, base)
    return result


def _lift(prog: Program, e: Any, env: dict) -> Frac:
    """The (numerator, denominator) nodes of a sympy expression (denominator None for 1)."""
    import sympy

    if e in env:
        return env[e]
    if e.is_Rational:
        return prog.const(fmpq(int(e.p), int(e.q))), None
    if e.is_Add:
        acc = _lift(prog, e.args[0], env)
        for a in e.args[1:]:
            n2, d2 = _lift(prog, a, env)
            n1, d1 = acc
            if d1 == d2:
                acc = (prog.add(n1, n2), d1)
            else:
                x = prog.mul(n1, d2) if d2 is not None else n1
                y = prog.mul(n2, d1) if d1 is not None else n2
                acc = (prog.add(x, y), _mul_den(prog, d1, d2))
        return acc
    if e.is_Mul:
        n, d = _lift(prog, e.args[0], env)
        for a in e.args[1:]:
            n2, d2 = _lift(prog, a, env)
            n, d = prog.mul(n, n2), _mul_den(prog, d, d2)
        return n, d
    if e.is_Pow:
        base, ex = e.args
        if not (ex.is_Integer and int(ex) != 0):
            raise InputError(f"{e} is not a rational function (only integer powers are allowed)")
        k = int(ex)
        n, d = _lift(prog, base, env)
        pn = _power(prog, n, abs(k))
        pd = _power(prog, d, abs(k)) if d is not None else None
        return (pn, pd) if k > 0 else ((pd if pd is not None else prog.const(1)), pn)
    if isinstance(e, sympy.Symbol):
        raise InputError(f"unknown symbol {e} in the expression")
    raise InputError(f"{e} is not a rational function of the variables (function {type(e).__name__})")


def expression_from_json(d: dict) -> Expression:
    """The :class:`Expression` of its JSON form (see the module docstring); messages name the place as a JSON
    Pointer (``/expressions/1``, ``/domain/0/1``).

    >>> expression_from_json({"type": "expression", "variables": ["u"], "domain": [["0", "1"]], "expresions": []})
    Traceback (most recent call last):
    ...
    symgeom.errors.InputError: /expresions: unknown key 'expresions' of an expression (did you mean 'expressions'? \
known: type, variables, domain, expressions, names, meta)
    """
    if not isinstance(d, dict):
        raise InputError("/: an expression input is a JSON object")
    check_keys(d, EXPRESSION_KEYS, "", "an expression")
    for key in ("variables", "domain", "expressions"):
        if key not in d:
            raise InputError(f"/{key}: an expression input needs {key!r}")
    exprs = d["expressions"]
    if not isinstance(exprs, list) or not exprs:
        raise InputError("/expressions: must be a non-empty list of strings")
    for i, x in enumerate(exprs):
        if not isinstance(x, str):
            raise InputError(f'/expressions/{i}: must be a string such as "u**2 - v"')
    for key, what in (("variables", "variable"), ("names", "output name")):  # names are optional
        if key == "variables" or d.get(key) is not None:
            if not isinstance(d[key], list):
                raise InputError(f"/{key}: must be a list of names")
            for i, v in enumerate(d[key]):
                _at(f"/{key}/{i}", check_identifier, v, what)
    variables, names = d["variables"], d.get("names")
    if not isinstance(d["domain"], list):
        raise InputError("/domain: must be a list of [lo, hi] pairs")
    domain = []
    for k, iv in enumerate(d["domain"]):
        if not isinstance(iv, list) or len(iv) != 2:
            raise InputError(f"/domain/{k}: each domain interval must be [lo, hi]")
        domain.append([number_from_json(x, f"/domain/{k}/{j}") for j, x in enumerate(iv)])
    parsed = [_parse(e, f"/expressions/{i}", [str(v) for v in variables]) for i, e in enumerate(exprs)]
    return Expression(parsed, variables, domain, names)


def _parse(e: Any, what: str, variables: list[str] | None = None) -> Any:
    """The sympy expression of a text or a sympy object (InputError when it is not a rational function)."""
    try:
        return parse_expression(e, variables, what=what) if isinstance(e, str) else as_sympy(e, what)
    except ResourceLimitError:
        raise
    except InputError as err:
        raise InputError(f"not a rational function of the variables: {err}") from None


def _at(where: str, fn, *args):
    """``fn(*args)`` with ``where`` put in front of the message of an :class:`InputError`."""
    try:
        return fn(*args)
    except InputError as err:
        raise InputError(f"{where}: {err}") from None


__all__ = ["EXPRESSION_KEYS", "Expression", "check_identifier", "expression_from_json", "nest"]
