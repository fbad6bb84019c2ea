"""Start-up (issue 18): the light commands import no sympy, and the sympy-free writers and readers of the exact core
give exactly what the sympy route gave.

The import tests run each command through ``symgeom.cli.main.main`` in a fresh interpreter (``python -c``) and
look at ``sys.modules`` afterwards; the commands are the README's. Speed itself is measured by ``symgeom bench
startup``, never asserted here.
"""

from __future__ import annotations

import json
import pickle
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
import sympy
from flint import fmpq, fmpz
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.errors import SymgeomError
from symgeom.exact.field import FieldElement, exact, exact_expression, from_sympy
from symgeom.exact.grammar import as_sympy, number_to_string, parse_expression

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
FIG_2_6 = ["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "1", "--v0", "7/20"]
ORACLE = ["oracle", "--input", "blend.json", "--points", "100", "--seed", "1", "--digits", "20"]
ORACLE += ["--quantity", "point,d1,curvature", "--format", "csv", "-o", "o.csv"]

_RUN = """
import contextlib, io, json, sys
from symgeom.cli.main import main
codes = []
for argv in json.loads(sys.argv[1]):
    with contextlib.redirect_stdout(io.StringIO()):
        try:
            codes.append(main(argv))
        except SystemExit as stop:
            codes.append(stop.code)
print(json.dumps({"codes": codes, "modules": sorted(m for m in ("sympy", "numpy", "mpmath", "flint")
                                                    if m in sys.modules)}))
"""


def _run_fresh(commands: list[list[str]], cwd: Path) -> dict:
    """Run the commands one after the other in one fresh interpreter; their exit codes and the heavy modules
    imported by then."""
    p = subprocess.run(
        [sys.executable, "-c", _RUN, json.dumps(commands)], cwd=cwd, capture_output=True, text=True, timeout=600
    )
    assert p.returncode == 0, p.stderr[-2000:]
    return json.loads(p.stdout.strip().splitlines()[-1])


def _subcommand_helps() -> list[list[str]]:
    from symgeom.cli.main import _parser

    sub = next(a for a in _parser()._actions if a.dest == "command")
    out = []
    for name, p in sub.choices.items():
        out.append([name, "--help"])
        for a in p._actions:
            if a.choices and isinstance(a.choices, dict):  # nested subcommands (canal curvature, isotropic ...)
                out += [[name, inner, "--help"] for inner in a.choices]
    return out


def test_help_imports_neither_sympy_nor_numpy_nor_flint(tmp_path):
    r = _run_fresh([["--help"]], tmp_path)
    assert r == {"codes": [0], "modules": []}


def test_every_subcommand_help_imports_no_sympy(tmp_path):
    helps = _subcommand_helps()
    assert len(helps) >= 14
    r = _run_fresh(helps, tmp_path)
    assert r["codes"] == [0] * len(helps)
    assert "sympy" not in r["modules"] and "numpy" not in r["modules"]


@pytest.mark.parametrize(
    "commands",
    [
        [FIG_2_6],
        [["blend", "--spec", str(EXAMPLES / "blend-plane-cone.json")]],
        [
            ["eval", "--input", str(EXAMPLES / "curve.json"), "--at", "1/2", "--json"],
            ["eval", "--input", str(EXAMPLES / "surface.json"), "--at", "1/2,1/3"],
            ["eval", "--input", str(EXAMPLES / "surface-set.json"), "--at", "1/2,1/2", "--patch", "1"],
        ],
        [
            [*FIG_2_6, "-o", "blend.json"],
            ORACLE,
        ],
        [["march", "--spec", str(EXAMPLES / "march-plane-cone.json"), "--json", "-o", "march.json"]],
    ],
    ids=["blend-fig-2.6", "blend-spec", "eval", "oracle", "march"],
)
def test_command_imports_no_sympy(commands, tmp_path):
    r = _run_fresh(commands, tmp_path)
    assert r["codes"] == [0] * len(commands)
    assert "sympy" not in r["modules"]


def test_limits_of_a_call_are_undone_without_guards_imported_before(tmp_path):
    code = (
        "import sys\nfrom symgeom.cli.main import main\nassert 'symgeom.exact.guards' not in sys.modules\n"
        f"rc = main(['--limit', 'max_input_power=30000', 'eval', '--input', {str(EXAMPLES / 'curve.json')!r}, "
        "'--at', '2**20000/2**20001'])\n"
        "from symgeom.exact.guards import LIMITS, Limits\nprint(rc, LIMITS == Limits())"
    )
    p = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert p.stdout.split()[-2:] == ["0", "True"], p.stderr[-2000:]


# -- number_to_string: the same text as sympy's printer ------------------------------------------------------------


def _sympy_text(x) -> str:
    """What number_to_string wrote before issue 18: sympy's printer on the sympy form."""
    return sympy.sstr(as_sympy(x))


TABLE = [
    (0, "0"),
    (-3, "-3"),
    (2**200, str(2**200)),
    (-(10**60) - 7, str(-(10**60) - 7)),
    (fmpz(-12), "-12"),
    (fmpq(-7, 20), "-7/20"),
    (fmpq(3, 1), "3"),
    (fmpq(-(2**100), 3**50), f"-{2**100}/{3**50}"),
    (Fraction(-22, 7), "-22/7"),
    (Fraction(4, 2), "2"),
    ("(5 + 2*sqrt(2))/3", "2*sqrt(2)/3 + 5/3"),
    ("16/9 - 2*sqrt(10)/9", "16/9 - 2*sqrt(10)/9"),
    ("-3/10 + 3*sqrt(10)/20", "-3/10 + 3*sqrt(10)/20"),
    ("-3*sqrt(6)/40", "-3*sqrt(6)/40"),
    ("sqrt(2) + sqrt(3) - sqrt(6)", None),
    ("1 - sqrt(7)", "1 - sqrt(7)"),
    ("I", "I"),
    ("-3*I/2", "-3*I/2"),
    ("1 + I", None),
    ("a", "a"),
    ("-a**2/3", "-a**2/3"),
    ("a/(a**2 + 1)", "a/(a**2 + 1)"),
    ("sqrt(a**2 - b**2)", None),
    (exact("a") - exact("a") + fmpq(5, 2), "5/2"),  # a rational element of Q(a)
]


@pytest.mark.parametrize(("value", "text"), TABLE, ids=[str(v) for v, _ in TABLE])
def test_number_to_string_is_sympys_text(value, text):
    x = exact(value) if isinstance(value, str) else value
    got = number_to_string(x)
    assert got == _sympy_text(x)
    if text is not None:
        assert got == text
    assert exact(got) == exact(x)  # and it reads back


def test_number_to_string_refuses_what_it_refused():
    for bad in (0.5, True, None, [1]):
        with pytest.raises(SymgeomError) as new:
            number_to_string(bad)
        with pytest.raises(SymgeomError) as old:
            _sympy_text(bad)
        assert type(new.value) is type(old.value) and str(new.value) == str(old.value)


_RADICALS = ["1", "sqrt(2)", "sqrt(3)", "sqrt(5)", "sqrt(6)", "sqrt(10)", "sqrt(15)", "sqrt(30)", "sqrt(7)"]
_OTHERS = ["I", "a", "b", "a**2", "a*b", "I*sqrt(2)", "1/(1 + a)"]
_coefficients = st.builds(
    fmpq,
    st.integers(-(10**25), 10**25).filter(bool),
    st.sampled_from([1, 2, 3, 7, 20, 10**6, 10**22]),
)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(_coefficients, st.sampled_from(_RADICALS + _OTHERS)), min_size=1, max_size=5))
def test_number_to_string_of_field_elements_is_sympys_text(terms):
    x = fmpq(0)
    for c, g in terms:
        x = x + c * exact(g)
    assert number_to_string(x) == _sympy_text(x)
    if isinstance(x, FieldElement):
        assert repr(x) == sympy.sstr(x.to_sympy())


# -- exact_expression: the value, field and errors of from_sympy(parse_expression(...)) --------------------------


def _old(text: str, variables=None):
    return from_sympy(parse_expression(text, variables, what="value"))


def _same(text: str, variables=None) -> None:
    try:
        want = _old(text, variables)
    except Exception as err:  # the error itself is what is compared
        with pytest.raises(type(err)) as got:
            exact_expression(text, variables)
        assert str(got.value) == str(err)
        return
    got = exact_expression(text, variables)
    assert type(got) is type(want)
    assert got == want
    if isinstance(want, FieldElement):
        assert got.field is want.field and got.num == want.num and got.den == want.den
    assert repr(got) == repr(want)


TRICKY = [
    "7/20",
    "0.35",
    "1e-3",
    "I",
    "I**2",
    "(1 + I)*(1 - I)",
    "a - a",
    "a/a",
    "a**0",
    "0*a + sqrt(2)",
    "(a + 1)**2 - a**2 - 2*a",
    "sqrt(8)",
    "sqrt(-2)",
    "sqrt(1/2)",
    "sqrt(4)",
    "sqrt(2)*sqrt(3)",
    "sqrt(2)**2",
    "sqrt(a)*sqrt(a)",
    "sqrt(a**2)",
    "sqrt(4*a**2 - 4*b**2)",
    "sqrt(-a)",
    "sqrt(sqrt(2))",
    "2**(1/4)",
    "2**-3",
    "(-8)**(1/2)",
    "1/0",
    "1/(a - a)",
    "0**-1",
    "(1 - 1)**-2",
    "pi",
    "sin(1)",
    "2t",
    "9**9**9**9",
    "a/(1 + a**2)",
    "(5 + 2*sqrt(2))/3",
    "x**(1/2)",
    "(2**300 + 1)**(1/2)",
]


@pytest.mark.parametrize("text", TRICKY)
def test_exact_expression_matches_the_sympy_route(text):
    _same(text)


def test_exact_expression_keeps_the_variables_check():
    _same("2*t", variables=("s",))
    _same("s**2/2 - s", variables=("s",))


_atoms = st.sampled_from(["1", "2", "1/3", "0", "a", "b", "I", "sqrt(2)", "sqrt(3)", "sqrt(a)", "(a - a)", "t"])


def _expressions():
    return st.recursive(
        _atoms,
        lambda inner: st.one_of(
            st.builds(lambda x, y, op: f"({x} {op} {y})", inner, inner, st.sampled_from(["+", "-", "*", "/"])),
            st.builds(lambda x, n: f"({x})**{n}", inner, st.sampled_from(["0", "2", "-1", "(1/2)"])),
            st.builds(lambda x: f"sqrt({x})", inner),
            st.builds(lambda x: f"-{x}", inner),
        ),
        max_leaves=6,
    )


@settings(max_examples=300, deadline=None)
@given(_expressions())
def test_exact_expression_matches_the_sympy_route_on_generated_text(text):
    _same(text)


def test_a_deferred_message_reads_and_pickles_as_text():
    from symgeom.errors import FieldError

    with pytest.raises(FieldError) as err:
        exact("a").sign()
    assert str(err.value) == "the sign of a depends on the parameters ('a',)"
    again = pickle.loads(pickle.dumps(err.value))
    assert again.args == ("the sign of a depends on the parameters ('a',)",)


# -- the parser tree without the implementations -------------------------------------------------------------------


def test_command_table_is_the_command_modules():
    from symgeom.cli.main import COMMANDS, _command_modules, _parser

    modules = {m.COMMAND: m.__name__.rsplit(".", 1)[1] for m in _command_modules()}
    assert {verb: module for verb, (module, _help) in COMMANDS.items()} == modules
    assert list(COMMANDS) == sorted(COMMANDS, key=lambda verb: COMMANDS[verb][0])  # the order of the --help list
    full = next(a for a in _parser()._actions if a.dest == "command")
    light = next(a for a in _parser(None)._actions if a.dest == "command")
    helps = {c.dest: c.help for c in full._choices_actions}
    assert helps == {c.dest: c.help for c in light._choices_actions}
    assert all(helps[verb] == text for verb, (_module, text) in COMMANDS.items())
    assert _parser(None).format_help() == _parser().format_help()


def test_a_verb_imports_only_its_own_command_module(tmp_path):
    code = (
        "import contextlib, io, json, sys\nfrom symgeom.cli.main import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        f"    rc = main({FIG_2_6!r})\n"
        "print(rc, json.dumps(sorted(m for m in sys.modules if m.startswith('symgeom.cli.'))))"
    )
    p = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    rc, _, mods = p.stdout.strip().partition(" ")
    assert rc == "0", p.stderr[-2000:]
    assert json.loads(mods) == ["symgeom.cli._common", "symgeom.cli.blend", "symgeom.cli.main", "symgeom.cli.progress"]


def test_codegen_choices_are_the_code_generators():
    from symgeom.cli import codegen as cli
    from symgeom.codegen.backends import BACKENDS
    from symgeom.codegen.kernel import STRATEGIES
    from symgeom.codegen.quantities import QUANTITIES

    assert cli.TARGETS == tuple(BACKENDS)
    assert cli.STRATEGIES == tuple(STRATEGIES)
    assert cli.QUANTITIES == tuple(QUANTITIES)


LAZY_PACKAGES = ["exact", "isotropic", "laguerre", "blends", "canal", "numeric", "canal_geometry", "analysis"]


@pytest.mark.parametrize("name", LAZY_PACKAGES)
def test_lazy_package_names_resolve(name):
    import importlib

    pkg = importlib.import_module(f"symgeom.{name}")
    for public in pkg.__all__:
        value = getattr(pkg, public)
        assert not (hasattr(value, "__path__") or type(value).__name__ == "module"), public
        assert public in dir(pkg)
    with pytest.raises(AttributeError):
        pkg.no_such_name  # noqa: B018


def test_names_that_are_also_submodules_stay_the_functions():
    import symgeom.analysis.trichotomy
    import symgeom.isotropic.classify
    import symgeom.numeric.march  # noqa: F401 - imported for the attribute the import system sets
    from symgeom.analysis import trichotomy
    from symgeom.isotropic import classify
    from symgeom.numeric import march

    assert callable(classify) and callable(march) and callable(trichotomy)
