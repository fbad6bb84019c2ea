"""The one input grammar: every string a user gives symgeom (an option, a JSON field, a file) is read here.

User text is data, never code: no ``sympify``, ``parse_expr``, ``eval`` or ``exec`` ever sees it. This module
reads it with its own small recursive-descent parser and builds sympy objects directly from the parse (or, through
:func:`parse_with`, other values: :func:`symgeom.exact.field.exact` builds exact scalars without importing sympy),
with the size of everything it builds bounded *before* it is built, so no input can hang the process or abort it
inside FLINT.

The grammar (ASCII only; white space is spaces, tabs and line breaks)::

    vector   := "[" expr ("," expr)* "]"
    expr     := term (("+" | "-") term)*
    term     := unary (("*" | "/") unary)*
    unary    := ("+" | "-") unary | power
    power    := atom ("**" unary)?              right-associative: 2**3**2 = 2**9; -x**2 = -(x**2)
    atom     := number | name | name "(" expr ")" | "(" expr ")"
    number   := digits ["." digits] [("e" | "E") ["+" | "-"] digits]     read exactly: 0.1 is 1/10
    name     := letter (letter | digit | "_")*

Names are the variables (or parameters) a command declares, and the constants and functions it allows:
``I`` (the imaginary unit, for Q(i)), ``sqrt`` (square roots, for number fields), ``pi`` and ``sin``, ``cos``,
``tan``, ``asin``, ``acos``, ``atan`` (angles). Exponents are integer constants (or halves of them:
``x**(1/2)`` is ``sqrt(x)``). Everything symgeom writes (``16/9 - 2*sqrt(10)/9``, ``a/(a**2 + 1)``, ``I``)
is valid input.

Size limits (attributes of :data:`symgeom.exact.guards.LIMITS`, changed with
:func:`~symgeom.exact.guards.set_limits`, the context manager :func:`~symgeom.exact.guards.limits`, the
environment variable ``SYMGEOM_LIMITS`` or the command-line option ``--limit NAME=N``): ``max_text_length``
characters, ``max_literal_digits`` digits of one number, ``max_decimal_exponent`` for ``1e-N``,
``max_input_power`` for ``x**n``, ``max_input_degree`` of the result, ``max_input_bits`` of its constants,
``max_nesting`` of parentheses and signs.

>>> parse_expression("16/9 - 2*sqrt(10)/9")
16/9 - 2*sqrt(10)/9
>>> parse_expression("1.5e-3")
3/2000
>>> parse_vector("[t, t**2/2, 1 - t]", variables=("t",))
[t, t**2/2, 1 - t]
>>> parse_expression("__import__('os')")
Traceback (most recent call last):
...
symgeom.errors.InputError: expression: unexpected character '_' at position 0 in "__import__('os')"
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import Any, NamedTuple

from flint import fmpq

from symgeom.errors import InputError, NotRationalError, ResourceLimitError, SymgeomError
from symgeom.exact.coerce import decimal_literal, refuse_float
from symgeom.exact.guards import LIMITS

FUNCTIONS_ALGEBRAIC = ("sqrt",)
"""The functions of exact numbers: square roots."""
FUNCTIONS_ANGLE = ("sqrt", "sin", "cos", "tan", "asin", "acos", "atan")
"""The functions allowed in angles (with the constant ``pi``)."""
RESERVED = frozenset(
    {"I", "E", "pi", "oo", "zoo", "nan", "sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "exp", "log"}
)
"""Names that are never variables (sympy would read them as constants or functions)."""
MAX_NAME_LENGTH = 64
_HALF = fmpq(1, 2)

_TOKEN = re.compile(
    r"(?P<ws>[ \t\r\n]+)"
    r"|(?P<num>(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)"
    r"|(?P<name>[A-Za-z][A-Za-z0-9_]*)"
    r"|(?P<op>\*\*|[-+*/(),\[\]])",
    re.ASCII,
)


class _Tok(NamedTuple):
    kind: str  # "num", "name", "op", "end"
    text: str
    pos: int


class _Node(NamedTuple):
    """A parsed value: the sympy expression, bounds on its degree, on the bit size of its constants and on its
    number of terms (once expanded), and the names it uses."""

    expr: Any
    degree: int
    bits: int
    terms: int = 1
    names: frozenset = frozenset()


def _show(text: str) -> str:
    """The input as it appears in a message: quoted, escaped, shortened."""
    s = text if len(text) <= 80 else text[:60] + "..." + text[-12:]
    r = repr(s)
    if r.startswith("'") and '"' not in s:
        r = '"' + r[1:-1].replace("\\'", "'") + '"'
    return r


class SympyValues:
    """What the parser builds: sympy expressions (the default of :func:`parse_expression`). Another class with
    these methods builds other values from the same parse (:func:`symgeom.exact.field.exact` builds exact
    scalars directly, without importing sympy); a method may raise to refuse a value it cannot build."""

    @property
    def sympy(self) -> Any:
        """The sympy module, imported when the first value is built (a text the tokenizer refuses needs none)."""
        import sympy

        return sympy

    def number(self, q: Any) -> Any:
        """The rational ``q`` (an ``fmpq``)."""
        return self.sympy.Rational(int(q.p), int(q.q))

    def constant(self, name: str) -> Any:
        """``I`` or ``pi``."""
        return self.sympy.I if name == "I" else self.sympy.pi

    def symbol(self, name: str) -> Any:
        return self.sympy.Symbol(name)

    def function(self, name: str, arg: Any) -> Any:
        """A trigonometric function or its inverse (``sqrt`` is a power, :meth:`power`)."""
        sp = self.sympy
        fn = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "asin": sp.asin, "acos": sp.acos, "atan": sp.atan}[name]
        return fn(arg)

    def neg(self, a: Any) -> Any:
        return -a

    def add(self, a: Any, b: Any) -> Any:
        return a + b

    def sub(self, a: Any, b: Any) -> Any:
        return a - b

    def mul(self, a: Any, b: Any) -> Any:
        return a * b

    def div(self, a: Any, b: Any) -> Any:
        return a / b

    def is_zero(self, a: Any) -> Any:
        """True when ``a`` is known to be zero (a false value otherwise)."""
        return a.is_zero

    def is_number(self, a: Any) -> Any:
        """True when ``a`` has no parameters."""
        return a.is_number

    def rational(self, a: Any) -> tuple[int, int] | None:
        """``(p, q)`` when ``a`` is the rational constant p/q (q > 0), else None (exponents must be such)."""
        return (int(a.p), int(a.q)) if a.is_Rational else None

    def power(self, base: Any, exponent: Any) -> Any:
        """``base ** exponent`` for a rational constant exponent with denominator 1 or 2."""
        return self.sympy.Pow(base, exponent)


class _Parser:
    def __init__(
        self,
        text: str,
        what: str,
        variables: Iterable[str] | None,
        functions: Iterable[str],
        constants: Iterable[str],
        values: Any = None,
    ):
        self.values = SympyValues() if values is None else values
        self.text = text
        self.what = what
        self.variables = None if variables is None else frozenset(variables)
        self.functions = frozenset(functions)
        self.constants = frozenset(constants)
        self.tokens = self._tokenize()
        self.i = 0
        self.depth = 0

    # -- errors ---------------------------------------------------------------------------------------------
    def fail(self, problem: str, pos: int | None = None, cls: type[SymgeomError] = InputError) -> SymgeomError:
        at = f" at position {pos}" if pos is not None else ""
        return cls(f"{self.what}: {problem}{at} in {_show(self.text)}")

    # -- tokens ---------------------------------------------------------------------------------------------
    def _tokenize(self) -> list[_Tok]:
        text = self.text
        out: list[_Tok] = []
        pos = 0
        n = len(text)
        while pos < n:
            m = _TOKEN.match(text, pos)
            if m is None:
                ch = text[pos]
                if ch == "^":
                    raise self.fail("'^' is not a power here; write powers with '**'", pos)
                if ch == "_":
                    raise self.fail("unexpected character '_'", pos)
                raise self.fail(f"unexpected character {ch!r}", pos)
            kind = m.lastgroup
            if kind != "ws":
                out.append(_Tok(kind, m.group(), pos))
            pos = m.end()
        out.append(_Tok("end", "", n))
        return out

    def peek(self) -> _Tok:
        return self.tokens[self.i]

    def take(self) -> _Tok:
        t = self.tokens[self.i]
        self.i += 1
        return t

    def expect(self, op: str) -> None:
        t = self.take()
        if t.kind != "op" or t.text != op:
            got = "the end" if t.kind == "end" else repr(t.text)
            raise self.fail(f"expected {op!r}, found {got}", t.pos)

    def enter(self, pos: int) -> None:
        self.depth += 1
        if self.depth > LIMITS.max_nesting:
            raise self.fail(
                f"nested deeper than the limit max_nesting = {LIMITS.max_nesting} (--limit max_nesting=N raises it)",
                pos,
                ResourceLimitError,
            )

    # -- grammar --------------------------------------------------------------------------------------------
    def parse_sum(self) -> _Node:
        left = self.parse_term()
        while True:
            t = self.peek()
            if t.kind == "op" and t.text in "+-" and len(t.text) == 1:
                self.take()
                right = self.parse_term()
                left = self.add(left, right, t.text == "-", t.pos)
            else:
                return left

    def parse_term(self) -> _Node:
        left = self.parse_unary()
        while True:
            t = self.peek()
            if t.kind == "op" and t.text in ("*", "/"):
                self.take()
                right = self.parse_unary()
                left = self.mul(left, right, t.text == "/", t.pos)
            elif t.kind in ("num", "name") or (t.kind == "op" and t.text in "(["):
                raise self.fail(f"missing operator before {t.text!r} (write products with '*')", t.pos)
            else:
                return left

    def parse_unary(self) -> _Node:
        t = self.peek()
        if t.kind == "op" and t.text in ("+", "-"):
            self.take()
            self.enter(t.pos)
            v = self.parse_unary()
            self.depth -= 1
            if t.text == "-":
                return v._replace(expr=self.values.neg(v.expr))
            return v
        return self.parse_power()

    def parse_power(self) -> _Node:
        base = self.parse_atom()
        t = self.peek()
        if t.kind == "op" and t.text == "**":
            self.take()
            self.enter(t.pos)
            exponent = self.parse_unary()
            self.depth -= 1
            return self.power(base, exponent, t.pos)
        return base

    def parse_atom(self) -> _Node:
        t = self.take()
        if t.kind == "num":
            return self.number(t)
        if t.kind == "name":
            nxt = self.peek()
            if nxt.kind == "op" and nxt.text == "(":
                return self.call(t)
            return self.name(t)
        if t.kind == "op" and t.text == "(":
            self.enter(t.pos)
            v = self.parse_sum()
            self.expect(")")
            self.depth -= 1
            return v
        if t.kind == "end":
            raise self.fail("unexpected end of input", t.pos)
        raise self.fail(f"unexpected {t.text!r}", t.pos)

    # -- values ---------------------------------------------------------------------------------------------
    def number(self, t: _Tok) -> _Node:
        try:
            q = decimal_literal(t.text)
        except ResourceLimitError as err:
            raise self.fail(str(err), t.pos, ResourceLimitError) from None
        return _Node(self.values.number(q), 0, _bits(q))

    def name(self, t: _Tok) -> _Node:
        s = t.text
        if s in self.constants:
            return _Node(self.values.constant(s), 0, 2)
        if s in RESERVED:
            allowed = ", ".join(sorted(self.constants)) or "none"
            if s in ("pi", "E"):
                raise self.fail(
                    f"{s!r} is transcendental, not exact algebraic data (constants allowed here: {allowed})",
                    t.pos,
                    NotRationalError,
                )
            raise self.fail(f"{s!r} is not allowed here (constants allowed: {allowed})", t.pos)
        if len(s) > MAX_NAME_LENGTH:
            raise self.fail(f"the name {s[:20]}... is longer than {MAX_NAME_LENGTH} characters", t.pos)
        if self.variables is not None and s not in self.variables:
            vs = sorted(self.variables)
            if not vs:
                raise self.fail(f"unknown name {s!r} (a number is expected here)", t.pos)
            allowed = ("the parameter " if len(vs) == 1 else "the parameters ") + ", ".join(vs)
            raise self.fail(f"unknown name {s!r} (allowed: {allowed})", t.pos)
        return _Node(self.values.symbol(s), 1, 1, 1, frozenset((s,)))

    def call(self, t: _Tok) -> _Node:
        f = t.text
        if f not in self.functions:
            allowed = ", ".join(sorted(self.functions)) or "none"
            raise self.fail(f"{f}(...) is not allowed here (functions allowed: {allowed})", t.pos)
        self.expect("(")
        self.enter(t.pos)
        arg = self.parse_sum()
        self.expect(")")
        self.depth -= 1
        if f == "sqrt":
            return self.power(arg, _Node(self.values.number(_HALF), 0, 1), t.pos)
        return arg._replace(expr=self.values.function(f, arg.expr))

    def add(self, a: _Node, b: _Node, minus: bool, pos: int) -> _Node:
        expr = self.values.sub(a.expr, b.expr) if minus else self.values.add(a.expr, b.expr)
        v = _Node(expr, max(a.degree, b.degree), max(a.bits, b.bits) + 1, a.terms + b.terms, a.names | b.names)
        return self.bounded(v, pos)

    def mul(self, a: _Node, b: _Node, divide: bool, pos: int) -> _Node:
        if divide:
            if self.values.is_zero(b.expr):
                raise self.fail("division by zero", pos)
            expr = self.values.div(a.expr, b.expr)
        else:
            expr = self.values.mul(a.expr, b.expr)
        v = _Node(expr, a.degree + b.degree, a.bits + b.bits, a.terms * b.terms, a.names | b.names)
        return self.bounded(v, pos)

    def power(self, base: _Node, exponent: _Node, pos: int) -> _Node:
        x = exponent.expr
        pq = self.values.rational(x)
        if pq is None or pq[1] not in (1, 2):
            raise self.fail("exponents must be integer constants (or halves, for square roots)", pos)
        p, q = pq
        n = abs(p)
        if n > LIMITS.max_input_power:
            shown = str(p) if q == 1 else f"{p}/{q}"
            raise self.fail(
                f"the exponent {shown} is beyond the limit max_input_power = {LIMITS.max_input_power} "
                "(--limit max_input_power=N raises it)",
                pos,
                ResourceLimitError,
            )
        if p < 0 and self.values.is_zero(base.expr):
            raise self.fail("division by zero (a negative power of 0)", pos)
        if q == 2:
            if base.degree == 0 and self.values.is_number(base.expr) and base.bits > LIMITS.max_radicand_bits:
                raise self.fail(
                    f"the radicand has about {base.bits} bits, above the limit max_radicand_bits = "
                    f"{LIMITS.max_radicand_bits} (square roots of numbers are factored; "
                    "--limit max_radicand_bits=N raises it)",
                    pos,
                    ResourceLimitError,
                )
            degree, bits = -(-base.degree * n // 2), -(-base.bits * n // 2)
            terms = _power_terms(base.terms, -(-n // 2))
        else:
            degree, bits = base.degree * n, base.bits * n
            terms = _power_terms(base.terms, n)
        self.bounded(_Node(None, degree, bits, terms, base.names), pos)
        return _Node(self.values.power(base.expr, x), degree, bits, terms, base.names)

    def bounded(self, v: _Node, pos: int) -> _Node:
        if v.degree > LIMITS.max_input_degree:
            raise self.fail(
                f"the result would have degree up to {v.degree}, above the limit max_input_degree = "
                f"{LIMITS.max_input_degree} (--limit max_input_degree=N raises it)",
                pos,
                ResourceLimitError,
            )
        if v.terms > LIMITS.max_input_terms and _dense_terms(v.degree, len(v.names)) > LIMITS.max_input_terms:
            raise self.fail(
                f"the result could have more than {LIMITS.max_input_terms} terms once expanded (limit "
                "max_input_terms; --limit max_input_terms=N raises it)",
                pos,
                ResourceLimitError,
            )
        if v.bits > LIMITS.max_input_bits:
            raise self.fail(
                f"the result would have numbers of up to {v.bits} bits, above the limit max_input_bits = "
                f"{LIMITS.max_input_bits} (--limit max_input_bits=N raises it)",
                pos,
                ResourceLimitError,
            )
        return v

    def parse_all(self) -> _Node:
        v = self.parse_sum()
        t = self.peek()
        if t.kind != "end":
            raise self.fail(f"unexpected {t.text!r}", t.pos)
        return v


def _dense_terms(degree: int, nvars: int) -> int:
    """The number of monomials of total degree at most ``degree`` in ``nvars`` variables (numerator and
    denominator of a rational function together)."""
    import math

    return 2 * math.comb(degree + nvars, nvars)


def _power_terms(terms: int, n: int) -> int:
    """A bound on the terms of a power (capped at 2**128: it is compared with a limit only)."""
    if terms <= 1 or n <= 1:
        return terms if n >= 1 else 1
    return terms**n if n * terms.bit_length() < 128 else 2**128


def _bits(q: Any) -> int:
    return max(int(q.p).bit_length(), int(q.q).bit_length(), 1)


def _check_text(text: Any, what: str) -> str:
    if isinstance(text, bool) or not isinstance(text, str):
        raise InputError(f"{what}: expected a string, got {type(text).__name__} {text!r:.40}")
    if len(text) > LIMITS.max_text_length:
        raise ResourceLimitError(
            f"{what}: the text has {len(text)} characters, above the limit max_text_length = "
            f"{LIMITS.max_text_length} (--limit max_text_length=N raises it)"
        )
    if not text.strip():
        raise InputError(f"{what}: empty text, expected an expression")
    return text


def parse_expression(
    text: str,
    variables: Iterable[str] | None = None,
    *,
    functions: Iterable[str] = FUNCTIONS_ALGEBRAIC,
    constants: Iterable[str] = ("I",),
    what: str = "expression",
) -> Any:
    """Read ``text`` with the grammar of this module and return the sympy expression it denotes.

    ``variables``: the names allowed (``None``: any name is a parameter, as in geometry JSON). ``functions`` and
    ``constants``: those allowed (defaults: ``sqrt`` and ``I``; angles also take ``pi``, ``sin``, ``cos``,
    ``tan``). ``what`` names the input in error messages (an option such as ``--at``, or a JSON Pointer such as
    ``/points/1/0``). Raises :class:`~symgeom.errors.InputError` (or its subclass
    :class:`~symgeom.errors.ResourceLimitError` for a limit) with one line saying what and where.

    >>> parse_expression("a/(1 + a**2)")
    a/(a**2 + 1)
    >>> parse_expression("2*t", variables=("s",), what="--spine")
    Traceback (most recent call last):
    ...
    symgeom.errors.InputError: --spine: unknown name 't' (allowed: the parameter s) at position 2 in "2*t"
    >>> parse_expression("9**9**9**9")
    Traceback (most recent call last):
    ...
    symgeom.errors.ResourceLimitError: expression: the exponent 387420489 is beyond the limit ...
    """
    return parse_with(SympyValues(), text, variables, functions=functions, constants=constants, what=what)


def parse_with(
    values: Any,
    text: str,
    variables: Iterable[str] | None = None,
    *,
    functions: Iterable[str] = FUNCTIONS_ALGEBRAIC,
    constants: Iterable[str] = ("I",),
    what: str = "expression",
) -> Any:
    """:func:`parse_expression` building its value with ``values`` (an object with the methods of
    :class:`SympyValues`) instead of sympy: the same grammar, checks and limits.

    >>> parse_with(SympyValues(), "2**-3")
    1/8
    """
    text = _check_text(text, what)
    return _Parser(text, what, variables, functions, constants, values).parse_all().expr


def parse_vector(
    text: str,
    variables: Iterable[str] | None = None,
    *,
    functions: Iterable[str] = FUNCTIONS_ALGEBRAIC,
    constants: Iterable[str] = ("I",),
    what: str = "vector",
) -> list:
    """Read a vector written as a list, ``"[t, t**2, t**3]"``, to a list of sympy expressions.

    >>> parse_vector("[1/2, sqrt(2), 0.25]")
    [1/2, sqrt(2), 1/4]
    """
    text = _check_text(text, what)
    p = _Parser(text, what, variables, functions, constants)
    t = p.peek()
    if not (t.kind == "op" and t.text == "["):
        raise p.fail("a vector is written as a list such as [x, y, z]", t.pos)
    p.take()
    out = [p.parse_sum().expr]
    while True:
        t = p.take()
        if t.kind == "op" and t.text == ",":
            out.append(p.parse_sum().expr)
            continue
        if t.kind == "op" and t.text == "]":
            break
        got = "the end" if t.kind == "end" else repr(t.text)
        raise p.fail(f"expected ',' or ']', found {got}", t.pos)
    t = p.peek()
    if t.kind != "end":
        raise p.fail(f"unexpected {t.text!r} after the vector", t.pos)
    return out


def as_sympy(x: Any, what: str = "value") -> Any:
    """A sympy object for an exact value, never by parsing code: strings go through :func:`parse_expression`,
    sympy objects pass, ints, ``Fraction``, ``fmpz``/``fmpq`` and exact field elements are converted, floats
    and everything else are refused. The safe replacement of ``sympy.sympify``.

    >>> as_sympy(3), as_sympy("x/2")
    (3, x/2)
    """
    import numbers
    from fractions import Fraction

    import sympy
    from flint import fmpq, fmpz

    if isinstance(x, str):
        return parse_expression(x, what=what)
    if isinstance(x, sympy.Basic):
        return x
    if isinstance(x, bool):
        raise InputError(f"{what}: {x!r} is a bool, not a number")
    if isinstance(x, (int, fmpz)):
        return sympy.Integer(int(x))
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator)
    if isinstance(x, fmpq):
        return sympy.Rational(int(x.p), int(x.q))
    if hasattr(x, "to_sympy") and hasattr(x, "field"):
        return x.to_sympy()
    refuse_float(x, what)
    if isinstance(x, numbers.Integral):
        return sympy.Integer(int(x))
    raise InputError(f"{what}: {type(x).__name__} {x!r:.40} is not an exact value")


def number_to_string(x: Any) -> str:
    """An exact scalar as text that :func:`parse_expression` reads back to the same value (sympy's printer:
    ``16/9 - 2*sqrt(10)/9``, ``a/(a**2 + 1)``, ``I``).

    Rationals (``int``, ``fmpz``, ``fmpq``, ``Fraction`` and rational field elements) are written here directly,
    ``p`` or ``p/q`` in lowest terms as sympy's printer writes them, without importing sympy, and so are the field
    elements that :meth:`symgeom.exact.field.FieldElement.__repr__` writes itself (one term, or a real sum of
    square roots of numbers); every other value goes through sympy's printer, byte for byte as before.

    >>> number_to_string(parse_expression("(5 + 2*sqrt(2))/3"))
    '2*sqrt(2)/3 + 5/3'
    >>> number_to_string(fmpq(-7, 20)), number_to_string(2**70), len(number_to_string(fmpq(1, 10**5000)))
    ('-7/20', '1180591620717411303424', 5003)
    """
    q = _rational_or_none(x)
    if q is not None:
        p, d = q
        return str(p) if d == 1 else f"{p}/{d}"
    if hasattr(x, "to_sympy") and hasattr(x, "field"):
        return repr(x)  # a field element: sympy's text of x.to_sympy(), written directly where it can be
    import sympy

    return sympy.sstr(as_sympy(x))


def _rational_or_none(x: Any) -> tuple[Any, Any] | None:
    """``(p, q)`` as FLINT integers (lowest terms, q > 0; their text has no length limit, unlike Python's ``int``)
    for the exact rationals :func:`number_to_string` writes itself, else None."""
    from fractions import Fraction

    from flint import fmpz

    if isinstance(x, fmpq):
        return x.p, x.q
    if isinstance(x, (int, fmpz)) and not isinstance(x, bool):
        return fmpz(x), fmpz(1)
    if isinstance(x, Fraction):
        return fmpz(x.numerator), fmpz(x.denominator)
    is_rational = getattr(x, "is_rational", None)
    if hasattr(x, "to_sympy") and hasattr(x, "field") and callable(is_rational) and is_rational():
        q = x.to_rational()
        return q.p, q.q
    return None


def parse_angle(text: str, what: str = "angle") -> Any:
    """An angle in radians: rationals, ``pi``, and ``sqrt`` and the trigonometric functions and their inverses of
    such (``"pi/3"``, ``"7/10"``, ``"atan(3/4)"``).

    >>> parse_angle("2*pi/3")
    2*pi/3
    """
    import sympy

    e = parse_expression(text, variables=(), functions=FUNCTIONS_ANGLE, constants=("pi",), what=what)
    if e.has(sympy.zoo, sympy.oo, sympy.nan) or e.is_finite is False:
        raise InputError(f"{what}: {_show(text)} is not a finite angle")
    if e.is_real is not True:
        raise InputError(f"{what}: {_show(text)} is not a real angle (radians)")
    return e


__all__ = [
    "FUNCTIONS_ALGEBRAIC",
    "FUNCTIONS_ANGLE",
    "RESERVED",
    "SympyValues",
    "as_sympy",
    "number_to_string",
    "parse_angle",
    "parse_expression",
    "parse_vector",
    "parse_with",
]
