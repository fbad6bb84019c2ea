"""Hostile input, as someone else's pipeline would feed it: every command-line option and every JSON field.

The contract (README, "Input is data"): whatever the text, a user mistake ends with exit 2 and exactly one line
``symgeom: error: ...`` on stderr, within a few seconds, without running any code of the input and without
touching any file but the requested output. The commands run in process (``main(argv)`` under a timer); the
inputs that once aborted the interpreter inside FLINT run in a subprocess.
"""

from __future__ import annotations

import contextlib
import io
import json
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from symgeom.cli.main import main

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
SECONDS = 5
PWNED = "symgeom-pwned"

# -- hostile text ------------------------------------------------------------------------------------------

CODE = [
    f"__import__('os').system('touch {PWNED}')",
    f"1/3 + __import__('os').system('touch {PWNED}')",
    "().__class__.__bases__[0].__subclasses__()",
    "lambda: 0",
    "exec('import os')",
    "eval('1')",
    "Symbol('x')",
    "S('1')",
    "Integer(1)",
    "x.__dict__",
    "f'{1}'",
    "[0][0]",
    "import os",
    "1; 2",
    "a if b else c",
    "{1: 2}",
    "'1'",
    "`1`",
]
BOMBS = [
    "9**9**9**9",
    "1e999999999",
    "1e-999999999",
    "(1+t)**1000000",
    "(1+a)**1000000",
    "2**99999999",
    "7" * 5000,
    "0." + "3" * 5000,
    "(" * 600 + "1" + ")" * 600,
    "-" * 600 + "1",
    "sqrt(" * 300 + "2" + ")" * 300,
    "(a+b+c+d)**400",
    "(x+y+z)**2000",
    "1" + "*t" * 3000,
]
MALFORMED = [
    "",
    " ",
    "1/0",
    "0**-1",
    "t**",
    "**2",
    "1 2",
    "2^3",
    "1,,2",
    "[1, 2",
    "nan",
    "inf",
    "-inf",
    "oo",
    "zoo",
    "true",
    "None",
    "１２",
    "1\x002",
    "1\n2",
    "\udcff\udcfe",
    "\u22121",
    "1e",
    "..1",
    "1..2",
    "t**t",
    "t**(1/3)",
    "pi**pi",
    "E",
    "\\1",
    "$HOME",
]
HOSTILE = CODE + BOMBS + MALFORMED


@st.composite
def hostile_text(draw) -> str:
    """A hostile string: a listed payload, a valid prefix before one, or a generated bomb or bad character."""
    kind = draw(st.integers(0, 6))
    if kind == 0:
        return draw(st.sampled_from(HOSTILE))
    if kind == 1:
        return draw(st.sampled_from(["1/3 + ", "(", "t*", "-", "[1, 2, "])) + draw(st.sampled_from(CODE + BOMBS))
    if kind == 2:
        n = draw(st.integers(10_001, 10**15))
        return draw(st.sampled_from(["(1+t)**{}", "2**{}", "a**{}", "(1+a)**-{}"])).format(n)
    if kind == 3:
        n = draw(st.integers(2_001, 10**12))
        return draw(st.sampled_from(["1e{}", "1e-{}", "3.5E+{}"])).format(n)
    if kind == 4:
        n = draw(st.integers(101, 5_000))
        return draw(st.sampled_from(["(" * n + "1" + ")" * n, "-" * n + "1", "+" * n + "1"]))
    if kind == 5:
        alphabet = "０１２３４５６７８９٣۴\u2212\u00b2\x00\x07\ufeff\u202e\udcff;`$|&@#!?~{}\"'"
        bad = draw(st.text(alphabet=alphabet, min_size=1))
        return draw(st.sampled_from(["", "1", "t+"])) + bad
    return draw(st.sampled_from(["_", "__class__", "__import__", "_x"])) + draw(st.sampled_from(["", "(1)", ".a"]))


# -- running a command in process ----------------------------------------------------------------------------


class _Timeout(BaseException):
    """Raised by the timer (a BaseException, so that no ``except Exception`` in the code under test hides it)."""


@contextlib.contextmanager
def _time_limit(seconds: float):
    def handler(signum, frame):
        raise _Timeout(f"no answer within {seconds} s")

    old = signal.signal(signal.SIGALRM, handler)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def run_cli(argv: list[str], cwd: Path) -> tuple[int, str, str, float]:
    """``symgeom argv`` in process, in folder ``cwd``: exit code, stdout, stderr, seconds."""
    out, err = io.StringIO(), io.StringIO()
    t = time.perf_counter()
    with contextlib.chdir(cwd), contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        with _time_limit(SECONDS * 3):
            try:
                rc = main(argv)
            except SystemExit as e:  # --help, --version
                rc = e.code if isinstance(e.code, int) else 2
    return rc, out.getvalue(), err.getvalue(), time.perf_counter() - t


@pytest.fixture
def work(tmp_path: Path) -> Path:
    """A folder with copies of the examples and a marker file."""
    for f in EXAMPLES.iterdir():
        if f.is_file():
            shutil.copy(f, tmp_path / f.name)
    (tmp_path / "marker.txt").write_text("untouched\n")
    return tmp_path


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def assert_refused(argv: list[str], folder: Path, must_mention: str | None = None) -> str:
    """The command exits 2 with one line ``symgeom: error: ...``, fast, no file changed, no code run."""
    before = _snapshot(folder)
    rc, _out, err, seconds = run_cli(argv, folder)
    assert rc == 2, f"exit {rc} for {argv!r}: {err!r}"
    assert err.startswith("symgeom: error: "), f"{argv!r}: {err!r}"
    assert err.count("\n") == 1 and err.endswith("\n"), f"not one line for {argv!r}: {err!r}"
    assert "Traceback" not in err and "internal error" not in err
    assert seconds < SECONDS, f"{argv!r} took {seconds:.1f} s"
    assert _snapshot(folder) == before, f"{argv!r} changed a file"
    assert not (folder / PWNED).exists(), f"{argv!r} ran code"
    if must_mention is not None:
        assert must_mention in err, f"{must_mention!r} not named in {err!r}"
    return err


# -- every option ---------------------------------------------------------------------------------------------
# Each case: the argv with X where the hostile text goes, and the name the message must give (None: any).

LAYOUT = ["layout", "--input", "layout-surface.json", "--tolerance", "1/2"]
LAYOUT_OPTIONS = ["--chord", "--direction", "--split", "--speed", "--max-pieces", "--max-segments"]
TOOLPATH = ["toolpath", "--input", "toolpath-surface.json", "--tool-radius", "3", "--scallop", "1/10"]
TOOLPATH_OPTIONS = [
    "--iso-distance",
    "--direction",
    "--tolerance",
    "--safe-z",
    "--feed",
    "--plunge-feed",
    "--spindle",
    "--rough-step",
    "--stock",
    "--rough-tool-radius",
    "--stock-to-leave",
    "--stepover",
    "--check-samples",
    "--max-isocurves",
]
OPTION_CASES = [
    (["layout", "--input", "layout-surface.json", "--tolerance=X", "-o", "p.json"], "--tolerance"),
    *[([*LAYOUT, f"{opt}=X", "-o", "p.json"], opt) for opt in LAYOUT_OPTIONS],
    (["layout", "--input=X", "--tolerance", "1/2", "-o", "p.json"], None),
    ([*LAYOUT, "--output=X"], None),
    (
        ["toolpath", "--input", "toolpath-surface.json", "--tool-radius=X", "--scallop", "1/10", "-o", "p.nc"],
        "--tool-radius",
    ),
    (["toolpath", "--input", "toolpath-surface.json", "--tool-radius", "3", "--scallop=X", "-o", "p.nc"], "--scallop"),
    *[([*TOOLPATH, f"{opt}=X", "-o", "p.nc"], opt) for opt in TOOLPATH_OPTIONS],
    (["toolpath", "--input=X", "--tool-radius", "3", "--scallop", "1/10", "-o", "p.nc"], None),
    ([*TOOLPATH, "--output=X"], None),
    (["verify", "--list", "--jobs=X"], "--jobs"),
    (["verify", "--list", "--jobs=0"], "--jobs"),
    (["bench", "product", "--repeat=X"], "--repeat"),
    (["eval", "--input", "curve.json", "--at=X"], "--at"),
    (["eval", "--input", "surface.json", "--at=1/2,X"], "--at"),
    (["eval", "--input=X", "--at", "1/2"], None),
    (["blend", "plane-cone", "--spine", "elliptic", "--a=X", "--b", "3", "--R", "1", "--v0", "7/20"], "--a"),
    (["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b=X", "--R", "1", "--v0", "7/20"], "--b"),
    (["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R=X", "--v0", "7/20"], "--R"),
    (["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "1", "--v0=X"], "--v0"),
    (
        ["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "1", "--v0", "7/20", "--t0=X"],
        "--t0",
    ),
    (
        ["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "1", "--v0", "7/20", "--t1=X"],
        "--t1",
    ),
    (["blend", "plane-cone", "--spine=X", "--a", "5", "--b", "3", "--R", "1", "--v0", "7/20"], "--spine"),
    (["blend", "--spec=X"], None),
    (["blend", "--spec", "blend-plane-cone.json", "--format=X"], "--format"),
    (["blend", "--spec", "blend-plane-cone.json", "--whole", "--format=X"], "--format"),
    (["eval", "--input", "surface-set.json", "--at", "1/2,1/2", "--patch=X"], "--patch"),
    (["oracle", "--input", "surface-set.json", "--points", "2", "--patch=X"], "--patch"),
    (
        ["codegen", "--target", "numpy", "--input", "surface-set.json", "--name", "kern", "-o", "out", "--patch=X"],
        "--patch",
    ),
    (["export", "--input=X", "-o", "out.brep"], None),
    (["export", "--input", "surface-set.json", "-o", "out.brep", "--format=X"], "--format"),
    (["export", "--input", "surface-set.json", "-o", "out.step", "--units=X"], "--units"),
    (["export", "--input", "surface-set.json", "-o", "out.step", "--schema=X"], "--schema"),
    (["export", "--input", "surface-set.json", "-o", "out.stl", "--deflection=X"], "--deflection"),
    (["import", "--input=X", "-o", "out.json"], None),
    (["import", "--input", "blend-ring.step", "-o", "out.json", "--rational-tolerance=X"], "--rational-tolerance"),
    (["import", "--input", "blend-ring.step", "-o", "out.json", "--format=X"], "--format"),
    (["import", "--input", "blend-ring.step", "-o", "out.json", "--units=X"], "--units"),
    (["canal", "curvature", "--spine=X", "--radius", "1/5", "--t", "3/10", "--theta", "7/10"], "--spine"),
    (["canal", "curvature", "--spine", "[t, t**2, 0]", "--radius=X", "--t", "3/10", "--theta", "7/10"], "--radius"),
    (["canal", "curvature", "--spine", "[t, t**2, 0]", "--radius", "1/5", "--t=X", "--theta", "7/10"], "--t"),
    (["canal", "curvature", "--spine", "[t, t**2, 0]", "--radius", "1/5", "--t", "3/10", "--theta=X"], "--theta"),
    (
        [
            "canal",
            "curvature",
            "--spine",
            "[t, t**2, 0]",
            "--radius",
            "1/5",
            "--t",
            "3/10",
            "--theta",
            "0",
            "--digits=X",
        ],
        "--digits",
    ),
    (["canal", "curvature", "--spec=X"], None),
    (["isotropic", "classify", "--quadric=X"], "--quadric"),
    (["isotropic", "dual", "--surface=X"], "--surface"),
    (["isotropic", "dual", "--surface", "[s, t, s**2 + t**2]", "--variables=X"], "--variables"),
    (["isotropic", "dual", "--input=X"], None),
    (["isotropic", "dual", "--input", "surface.json", "--inverse", "--orientation=X"], "--orientation"),
    (["march", "--spec", "march-plane-cone.json", "--radius=X"], "--radius"),
    (["march", "--spec", "march-plane-cone.json", "--radius-law=X"], None),
    (["march", "--spec", "march-plane-cone.json", "--radius-law=arc-length:X"], None),
    (["march", "--spec", "march-plane-cone.json", "--tolerance=X"], "--tolerance"),
    (["march", "--spec", "march-plane-cone.json", "--angle-tolerance=X"], "--angle-tolerance"),
    (["march", "--spec", "march-plane-cone.json", "--precision=X"], "--precision"),
    (["march", "--spec", "march-plane-cone.json", "--components=X"], "--components"),
    (["march", "--spec=X"], None),
    (["offset", "--input", "curve.json", "--distance=X", "--tolerance", "1/100"], "--distance"),
    (["offset", "--input", "curve.json", "--distance", "1/10", "--tolerance=X"], "--tolerance"),
    (["offset", "--input", "curve.json", "--distance", "1/10", "--tolerance", "1/100", "--bits=X"], "--bits"),
    (["offset", "--input", "curve.json", "--distance", "1/10", "--tolerance", "1/100", "--max-steps=X"], "--max-steps"),
    (["offset", "--input", "curve.json", "--distance", "1/10", "--tolerance", "1/100", "--method=X"], "--method"),
    (["offset", "--input", "curve.json", "--distance-function=X", "--tolerance", "1/100"], None),
    (["offset", "--input=X", "--distance", "1/10", "--tolerance", "1/100"], None),
    (["oracle", "--input", "expression.json", "--points=X"], "--points"),
    (["oracle", "--input", "expression.json", "--points", "2", "--seed=X"], "--seed"),
    (["oracle", "--input", "expression.json", "--points", "2", "--digits=X"], "--digits"),
    (["oracle", "--input", "expression.json", "--points", "2", "--quantity=X"], None),
    (["oracle", "--input", "expression.json", "--points", "2", "--format=X"], "--format"),
    (["oracle", "--input=X", "--points", "2"], None),
    (["oracle", "--input", "nurbs-curve.json", "--at=X"], "--at"),
    (["fillet", "--input", "fillet-cone.step", "--edges=X", "--radius", "1/3", "-o", "out.step"], "--edges"),
    (["fillet", "--input", "fillet-cone.step", "--edges", "10", "--radius=X", "-o", "out.step"], "--radius"),
    (
        ["fillet", "--input", "fillet-cone.step", "--edges", "10", "--radius", "1/3", "-o", "out.step", "--fallback=X"],
        "--fallback",
    ),
    (["fillet", "--input", "fillet-cone.step", "--list-edges", "--units=X"], "--units"),
    (["fillet", "--input=X", "--list-edges"], None),
    (["oracle", "--input", "nurbs-surface.json", "--at=1/2 X"], "--at"),
    (["oracle", "--input", "nurbs-curve.json", "--at-file=X"], "--at-file"),
    (["oracle", "--input", "nurbs-curve.json", "--at", "1/2", "--side=X"], "--side"),
    (["oracle", "--input", "nurbs-curve.json", "--at", "1/2", "--quantity=X"], None),
    (["eval", "--input", "nurbs-curve.json", "--at", "1/2", "--side=X"], "--side"),
    (["eval", "--input", "nurbs-curve.json", "--at", "1/2", "--digits=X"], "--digits"),
    (["eval", "--input", "nurbs-curve.json", "--at", "1/2", "--quantity=X"], None),
    (["analyze", "curvature", "--input", "surface.json", "--tolerance=X"], "--tolerance"),
    (["analyze", "curvature", "--input", "surface.json", "--levels=X"], "--levels"),
    (["analyze", "curvature", "--input", "surface.json", "--orientation=X"], "--orientation"),
    (["analyze", "curvature", "--input=X"], None),
    (["codegen", "--target", "numpy", "--input", "expression.json", "--name=X", "-o", "out"], "--name"),
    (["codegen", "--target", "c", "--input", "expression.json", "--name", "kern", "-o", "out", "--flags=X"], None),
    (
        ["codegen", "--target", "numpy", "--input", "expression.json", "--name", "kern", "-o", "out", "--tolerance=X"],
        "--tolerance",
    ),
    (
        ["codegen", "--target", "numpy", "--input", "expression.json", "--name", "kern", "-o", "out", "--points=X"],
        "--points",
    ),
    (
        ["codegen", "--target", "numpy", "--input", "expression.json", "--name", "kern", "-o", "out", "--seed=X"],
        "--seed",
    ),
    (["codegen", "--target", "numpy", "--input=X", "--name", "kern", "-o", "out"], None),
    (["codegen", "--target=X", "--input", "expression.json", "--name", "kern", "-o", "out"], "--target"),
    (["verify", "--", "X"], None),
    (["bench", "--repeat=X"], "--repeat"),
    (["bench", "--", "X"], None),
    (["--limit=X", "verify", "--list"], "--limit"),
    (["X"], None),
]


def _argv(template: list[str], text: str) -> list[str]:
    return [
        a.replace("X", text)
        if "X" in a and (a == "X" or a.endswith("=X") or a.endswith(":X") or a.endswith(",X"))
        else a
        for a in template
    ]


@pytest.mark.parametrize("template, name", OPTION_CASES, ids=lambda c: " ".join(c) if isinstance(c, list) else "")
@pytest.mark.parametrize("payload", [CODE[0], BOMBS[0], "1e999999999", "(" * 600 + "1" + ")" * 600, "1\n2", "a\x00b"])
def test_every_option_refuses_hostile_text(work, template, name, payload):
    assert_refused(_argv(template, payload), work, name if not payload.startswith("(((") else None)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=st.sampled_from(OPTION_CASES), payload=hostile_text())
def test_hostile_text_in_any_option(work, case, payload):
    # a plain name such as "inf" is a valid kernel name; --name's own tests cover reserved words
    assume(not (case[1] == "--name" and re.fullmatch(r"[A-Za-z][A-Za-z0-9_]{0,62}", payload)))
    assert_refused(_argv(case[0], payload), work)


# -- every JSON field ------------------------------------------------------------------------------------------

JSON_CASES = [
    ("curve.json", ["eval", "--input", "F", "--at", "1/2"]),
    ("surface.json", ["eval", "--input", "F", "--at", "1/2,1/3"]),
    ("surface.json", ["analyze", "curvature", "--input", "F"]),
    ("blend-plane-cone.json", ["blend", "--spec", "F"]),
    ("blend-coaxial.json", ["blend", "--spec", "F", "--whole"]),
    ("surface-set.json", ["eval", "--input", "F", "--at", "1/2,1/3"]),
    ("surface-set.json", ["export", "--input", "F", "-o", "out.brep"]),
    ("march-plane-cone.json", ["march", "--spec", "F", "--no-surface"]),
    ("expression.json", ["oracle", "--input", "F", "--points", "2"]),
    ("curve.json", ["offset", "--input", "F", "--distance", "1/10", "--tolerance", "1/100"]),
]


def _leaves(doc, path=()):
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _leaves(v, (*path, i))
    else:
        yield path


def _replace(doc, path, value):
    doc = json.loads(json.dumps(doc))
    node = doc
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value
    return doc


FIELD_CASES = [
    (name, argv, path) for name, argv in JSON_CASES for path in _leaves(json.loads((EXAMPLES / name).read_text()))
]
JSON_HOSTILE = [CODE[1], "9**9**9**9", "(1+a)**1000000", "1e-999999999", True, 0.5, None, [[[]]], {"a": "1"}]


def _run_field(work: Path, name: str, argv: list[str], path: tuple, value) -> str:
    doc = json.loads((work / name).read_text())
    (work / "hostile.json").write_text(json.dumps(_replace(doc, path, value)))
    err = assert_refused([("hostile.json" if a == "F" else a) for a in argv], work)
    return err


@pytest.mark.parametrize("name, argv, path", FIELD_CASES, ids=lambda c: str(c) if isinstance(c, tuple) else "")
def test_every_json_field_refuses_code(work, name, argv, path):
    err = _run_field(work, name, argv, path, CODE[1])
    if name != "march-plane-cone.json" or path[0] != "radius":
        pointer = "/" + "/".join(str(p) for p in path)
        assert pointer in err, f"the message does not name {pointer}: {err!r}"


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=st.sampled_from(FIELD_CASES), value=st.one_of(st.sampled_from(JSON_HOSTILE), hostile_text()))
def test_hostile_values_in_any_json_field(work, case, value):
    name, argv, path = case
    leaf = json.loads((EXAMPLES / name).read_text())
    for p in path:
        leaf = leaf[p]
    assume(not (isinstance(leaf, bool) and isinstance(value, bool)))  # a flag set the other way is valid data
    _run_field(work, name, argv, path, value)


@pytest.mark.parametrize(
    "text",
    [
        "{",
        "[1, 2]",
        '{"type": "bezier-curve", "points": [["0", "0"]], "points": []}',
        '{"type": "bezier-curve", "points": [[NaN]]}',
        '{"type": "bezier-curve", "points": [["1", "0"], ["1"]]}',
        '{"type": "bezier-curve", "points": ' + "[" * 5000 + "]" * 5000 + "}",
        '{"type": "bezier-curve", "points": [[' + "9" * 6000 + "]]}",
        "\ufeff{}",
        "",
    ],
)
def test_malformed_files(work, text):
    (work / "bad.json").write_text(text)
    assert_refused(["eval", "--input", "bad.json", "--at", "1/2"], work)


def test_invalid_utf8_file(work):
    (work / "bad.json").write_bytes(b'{"type": "bezier-curve", "points": [["\xff\xfe"]]}')
    assert_refused(["eval", "--input", "bad.json", "--at", "1/2"], work, "UTF-8")


def test_a_folder_is_not_a_file(work):
    assert_refused(["eval", "--input", ".", "--at", "1/2"], work)


# -- outputs ---------------------------------------------------------------------------------------------------

OUTPUT_CASES = [
    ["blend", "--spec", "blend-plane-cone.json", "-o", "blend-plane-cone.json"],
    ["march", "--spec", "march-plane-cone.json", "--no-surface", "-o", "march-plane-cone.json"],
    ["offset", "--input", "curve.json", "--distance", "1/10", "--tolerance", "1/100", "-o", "curve.json"],
    ["offset", "--input", "curve.json", "--distance", "1/10", "--tolerance", "1/100", "-o", "./curve.json"],
    ["oracle", "--input", "expression.json", "--points", "2", "-o", "expression.json"],
    ["codegen", "--target", "numpy", "--input", "expression.json", "--name", "kern", "-o", "expression.json"],
    ["codegen", "--target", "numpy", "--input", "expression.json", "--name", "kern", "-o", "."],
    ["blend", "--spec", "blend-coaxial.json", "--whole", "-o", "blend-coaxial.json"],
    ["export", "--input", "surface-set.json", "--format", "brep", "-o", "surface-set.json"],
    ["import", "--input", "blend-ring.step", "-o", "blend-ring.step"],
]


@pytest.mark.parametrize("argv", OUTPUT_CASES, ids=lambda a: " ".join(a))
def test_output_never_overwrites_an_input(work, argv):
    assert_refused(argv, work)


def test_output_through_a_link_to_the_input(work):
    (work / "link.json").symlink_to(work / "curve.json")
    assert_refused(
        ["offset", "--input", "curve.json", "--distance", "1/10", "--tolerance", "1/100", "-o", "link.json"], work
    )


def test_a_failing_run_leaves_an_existing_output_untouched(work):
    (work / "out.json").write_text("previous result\n")
    bad = json.loads((work / "blend-plane-cone.json").read_text())
    bad["radius"] = "-1"
    (work / "bad.json").write_text(json.dumps(bad))
    assert_refused(["blend", "--spec", "bad.json", "-o", "out.json"], work)
    assert (work / "out.json").read_text() == "previous result\n"


def test_a_good_run_replaces_the_output_atomically(work):
    (work / "out.json").write_text("previous result\n")
    rc, _out, err, _s = run_cli(["blend", "--spec", "blend-plane-cone.json", "-o", "out.json"], work)
    assert rc == 0, err
    assert json.loads((work / "out.json").read_text())["verification"]["passed"] is True
    assert not [p for p in work.iterdir() if p.name.startswith(".out.json")], "a temporary file was left"


# -- limits ----------------------------------------------------------------------------------------------------


def test_a_limit_names_its_override_and_the_override_works(work):
    argv = ["eval", "--input", "curve.json", "--at", "2**20000/2**20001"]
    err = assert_refused(argv, work, "max_input_power")
    assert "--limit max_input_power=N" in err
    rc, out, err, _s = run_cli(["--limit", "max_input_power=30000", *argv], work)
    assert rc == 0, err
    assert out.startswith("2**20000/2**20001: (1/2, 7/32)")
    # the override holds for that call only
    assert_refused(argv, work, "max_input_power")


def test_limits_from_the_environment(work, monkeypatch):
    monkeypatch.setenv("SYMGEOM_LIMITS", "max_input_power=30000")
    rc, _out, err, _s = run_cli(["eval", "--input", "curve.json", "--at", "2**20000/2**20001"], work)
    assert rc == 0, err
    monkeypatch.setenv("SYMGEOM_LIMITS", "max_input_power=abc")
    assert_refused(["eval", "--input", "curve.json", "--at", "1/2"], work, "SYMGEOM_LIMITS")


@pytest.mark.parametrize(
    "limit", ["max_input_power=0", "max_input_power=-1", "max_bogus=3", "max_nesting", "max_nesting=99999999999999999"]
)
def test_bad_limit_assignments(work, limit):
    assert_refused(["--limit", limit, "verify", "--list"], work, "--limit")


# -- what could abort the interpreter: in a subprocess -----------------------------------------------------


@pytest.mark.parametrize(
    "argv, doc",
    [
        (
            ["eval", "--input", "p.json", "--at", "1/2"],
            {"type": "bezier-curve", "points": [["(1+a)**1000000", "0"], ["1", "1"]]},
        ),
        (["isotropic", "classify", "--quadric", "(y+1)**200000"], None),
        (["isotropic", "classify", "--quadric", "(x+y+z+1)**999"], None),
        (
            ["eval", "--input", "p.json", "--at", "1/2"],
            {"type": "bezier-curve", "points": [["(1+a)**999*(1+b)**999", "0"], ["1", "1"]]},
        ),
    ],
)
def test_inputs_that_once_aborted_inside_flint(tmp_path, argv, doc):
    if doc is not None:
        (tmp_path / "p.json").write_text(json.dumps(doc))
    r = subprocess.run(
        [sys.executable, "-m", "symgeom", *argv], cwd=tmp_path, capture_output=True, text=True, timeout=60
    )
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert r.stderr.startswith("symgeom: error: ") and r.stderr.count("\n") == 1


# -- regressions from an independent probe -------------------------------------------------------------------

B = "--spine=[t, t**2/2 + t/3, t**3/5 - t/7]"
R = "--radius=1/5 + t/10 + t**2/20"
PROBE_CASES = [
    (["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "I", "--v0", "7/20"], "--R"),
    (["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "sqrt(-1)", "--v0", "7/20"], "--R"),
    (["eval", "--input", "curve.json", "--at", "I"], "--at"),
    (["canal", "curvature", B, R, "--t=3/10", "--theta=asin(2)"], "--theta"),
    (["canal", "curvature", B, R, "--t=3/10", "--theta=tan(pi/2)"], "--theta"),
    (["canal", "curvature", "--spine=[(1+t)**999, t, t]", R, "--t=3/10", "--theta=7/10"], "max_construction_degree"),
    (["isotropic", "dual", "--surface", "[s**500, t, s]"], "max_construction_degree"),
    (["isotropic", "dual", "--surface", "[s, t, (s**2+t**2)**50]"], "max_construction_degree"),
    (["isotropic", "dual", "--surface", "[1e300*s, t, s**2]"], "max_construction_bits"),
    (["march", "--spec", "march-plane-cone.json", "--no-surface", "--radius=1e-300"], "tolerance"),
    (["march", "--spec", "march-plane-cone.json", "-o", "march-plane-cone.json"], "-o"),
    (["march", "--spec", "march-plane-cone.json", "--no-surface", "--tolerance=1e-14"], "tolerance must be"),
    (["oracle", "--input", "expression.json", "--points", "2", "--quantity=point,,d1"], "--quantity"),
    (["oracle", "--input", "expression.json", "--points", "2", "--quantity=point,point"], "--quantity"),
    (["analyze", "curvature", "--input", "surface.json", "--levels=1,,4"], "--levels"),
    (
        [
            "codegen",
            "--target",
            "numpy",
            "--input",
            "expression.json",
            "--name",
            "kern",
            "-o",
            "out",
            "--tolerance=1e300",
        ],
        "--tolerance",
    ),
]


@pytest.mark.parametrize("argv, name", PROBE_CASES, ids=lambda c: " ".join(c) if isinstance(c, list) else "")
def test_probe_regressions(work, argv, name):
    assert_refused(argv, work, name)


@pytest.mark.parametrize(
    "change",
    [
        {"parameter_interval": ["0", "1" + "0" * 1999]},
        {"parameter_interval": ["-1e300", "1e300"]},
        {"parameter_interval": ["0", "1e-300"]},
    ],
)
@pytest.mark.parametrize("verb", [["blend", "--spec"], ["canal", "curvature", "--spec"]])
def test_blend_specs_too_large_to_check(work, change, verb):
    spec = json.loads((work / "blend-plane-cone.json").read_text())
    spec.update(change)
    (work / "big.json").write_text(json.dumps(spec))
    assert_refused([*verb, "big.json"], work, "/parameter_interval")


def test_a_spine_of_too_high_degree(work):
    spec = {
        "surfaces": [
            {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"},
            {"type": "plane", "normal": ["1", "0", "0"], "offset": "0"},
        ],
        "spine": {"type": "bezier-curve", "points": [["1", "0", "1", "1"]] * 3001},
    }
    (work / "big.json").write_text(json.dumps(spec))
    assert_refused(["blend", "--spec", "big.json"], work, "max_construction_degree")


def test_a_pipe_is_not_read(work):
    import os

    os.mkfifo(work / "pipe.json")
    assert_refused(["eval", "--input", "pipe.json", "--at", "1/2"], work, "not a regular file")


def test_values_beyond_floats_are_exact_and_printed(work):
    rc, out, err, _s = run_cli(["eval", "--input", "curve.json", "--at", "1e300", "--json"], work)
    assert rc == 0, err
    row = json.loads(out)[0]
    assert row["point"][0] == "1" + "0" * 300 and isinstance(row["decimal"][1], str)


@pytest.mark.parametrize(
    "argv",
    [
        ["oracle", "--input", "point.json", "--points", "3", "--quantity", "curvature"],
        ["oracle", "--input", "point.json", "--points", "3", "--quantity", "normal"],
        [
            "codegen",
            "--target",
            "numpy",
            "--input",
            "point.json",
            "-o",
            "out",
            "--name",
            "kern",
            "--quantity",
            "normal",
        ],
    ],
)
def test_a_point_surface_has_no_normal(work, argv):
    p = [["0", "0", "0"], ["0", "0", "0"]]
    (work / "point.json").write_text(json.dumps({"type": "bezier-surface", "degree": [1, 1], "points": [p, p]}))
    assert_refused(argv, work, "S_u x S_v = 0")


@pytest.mark.parametrize("path", [("radius",), ("surfaces", 0, "offset"), ("surfaces", 1, "spheres", 0, 3)])
def test_a_blend_spec_takes_numbers_not_parameters(work, path):
    _run_field(work, "blend-plane-cone.json", ["blend", "--spec", "F"], path, "(1+a)**999")
