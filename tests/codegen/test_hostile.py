"""Input is data, never code: hostile names, compiler flags, output folders and numbers given to ``symgeom codegen``.

Every refusal is an InputError; on the command line it is exit status 2 and exactly one line on stderr, given
before any work (so the checks run even with an input file that does not exist). Output folders are written
atomically: a failing or interrupted run leaves an existing folder as it was and no temporary folder behind.
"""

import json
import os
import re
from pathlib import Path

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.blends.plane_cone import plane_cone_blend
from symgeom.cli.main import main
from symgeom.codegen import Expression, bounds, build_kernel, generate, toolchain, verify
from symgeom.codegen.backends.base import RESERVED, RESERVED_BY_LANGUAGE, reserved_in
from symgeom.codegen.expression import check_identifier
from symgeom.codegen.flags import check_flags
from symgeom.codegen.report import write_folder
from symgeom.errors import InputError
from tests.codegen.conftest import need

IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
EXPRESSION = {"type": "expression", "variables": ["x"], "domain": [["0", "1"]], "expressions": ["x**3 - x/3"]}


@pytest.fixture
def expr_json(tmp_path):
    f = tmp_path / "expr.json"
    f.write_text(json.dumps(EXPRESSION))
    return f


@pytest.fixture(scope="module")
def blend_json(tmp_path_factory):
    f = tmp_path_factory.mktemp("blend") / "blend.json"
    f.write_text(json.dumps(plane_cone_blend("elliptic", 5, 3, 1, "7/20").to_json()))
    return f


def codegen(capsys, *args):
    """Run ``symgeom codegen ARGS`` in process: (exit status, stdout, stderr)."""
    rc = main(["codegen", *[str(a) for a in args]])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def refused(capsys, *args, words=()):
    """Assert that ``symgeom codegen ARGS`` exits 2 with one error line holding every word; return the line."""
    rc, _out, err = codegen(capsys, *args)
    assert rc == 2, err
    assert err.startswith("symgeom: error: ") and err.endswith("\n") and err.count("\n") == 1, err
    for w in words:
        assert w in err, err
    return err


def base_args(inp, out, name="kern", target="numpy"):
    return ["--target", target, "-i", inp, "--name", name, "-o", out]


def stray(parent: Path) -> list[str]:
    """Temporary folders left in ``parent`` by the atomic writer."""
    return [p.name for p in parent.iterdir() if ".symgeom-" in p.name]


def snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


# ------------------------------------------------------------------------------------------------------------
# names
# ------------------------------------------------------------------------------------------------------------
HOSTILE_NAMES = [
    ("kern\n", "not an identifier"),
    ("kern\r", "not an identifier"),
    ("\uff4b\uff45\uff52\uff4e", "not an identifier"),  # full-width "kern"
    ("k\u0435rn", "not an identifier"),  # Cyrillic e
    ("a" * 64, "64 characters"),
    ("kern;system", "not an identifier"),
    ("kern name", "not an identifier"),
    ("1abc", "not an identifier"),
    ("", "not an identifier"),
    ("free", "of C"),
    ("exit", "of C"),
    ("malloc", "of C"),
    ("sqrt", "of C"),
    ("memcpy", "of C"),
    ("NULL", "of C"),
    ("main", "of C"),
    ("errno", "of C"),
    ("threadIdx", "C++/CUDA"),
    ("blockDim", "C++/CUDA"),
    ("__global__", "C++/CUDA"),
    ("fn", "Rust"),
    ("match", "Rust"),
    ("type", "Rust"),
    ("abstract", "Rust"),
    ("lambda", "Python"),
    ("print", "Python"),
    ("np", "numpy"),
    ("numpy", "numpy"),
    ("t3", "temporaries"),
    ("r0", "temporaries"),
    ("_k", "temporaries"),
]


@pytest.mark.parametrize("name, word", HOSTILE_NAMES)
def test_hostile_kernel_names_are_refused(capsys, tmp_path, name, word):
    out = tmp_path / "out"
    refused(capsys, *base_args(tmp_path / "missing.json", out, name), words=("--name", word))
    assert not out.exists()


def test_longest_name_and_reserved_word_classes():
    assert check_identifier("k" * 63, "--name") == "k" * 63
    for name in ("blend", "kern_1", "y0", "surface", "x0"):
        assert check_identifier(name, "--name") == name
    expected = {"free": "C", "exit": "C", "threadIdx": "C++/CUDA", "fn": "Rust", "lambda": "Python", "np": "numpy"}
    for name, lang in expected.items():
        assert lang in reserved_in(name) and name in RESERVED
    assert {"C", "C++/CUDA", "Rust", "Python", "numpy"} <= set(RESERVED_BY_LANGUAGE)


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=80).filter(lambda s: not IDENT.fullmatch(s)))
def test_any_non_identifier_is_refused(name):
    with pytest.raises(InputError, match="--name"):
        check_identifier(name, "--name")


@settings(max_examples=200, deadline=None)
@given(st.from_regex(IDENT, fullmatch=True), st.sampled_from(["\n", "\r\n", " ", "\x00", "\t", "\u00a0", ";"]))
def test_an_identifier_with_a_trailing_character_is_refused(name, tail):
    with pytest.raises(InputError, match=r"not an identifier|characters"):
        check_identifier(name + tail, "--name")


@settings(max_examples=200, deadline=None)
@given(st.from_regex(IDENT, fullmatch=True))
def test_identifiers_are_accepted_or_refused_cleanly(name):
    try:
        assert check_identifier(name, "--name") == name
    except InputError as err:
        assert "\n" not in str(err)
        assert len(name) > 63 or name in RESERVED or name.startswith("_") or re.fullmatch(r"[tirGH][0-9]+", name)


@pytest.mark.parametrize(
    "variables, names, word",
    [
        (["x\n"], None, "variable"),
        (["\uff58"], None, "variable"),
        (["free"], None, "variable"),
        (["s"], None, "variable"),  # the numpy chunk loop's index
        (["r1"], None, "variable"),  # a numpy register
        (["x"], ["f\n"], "output name"),
        (["x"], ["main"], "output name"),
        (["x"], ["x" * 64], "output name"),
    ],
)
def test_hostile_expression_names_are_refused(variables, names, word):
    with pytest.raises(InputError, match=word):
        Expression(["1/2"], variables, [["0", "1"]], names)


def test_hostile_names_in_the_input_file(capsys, tmp_path):
    for key, value in (("variables", ["x\n"]), ("names", ["exit"])):
        d = dict(EXPRESSION, **{key: value})
        if key == "variables":
            d["expressions"] = ["1/2"]
        f = tmp_path / f"{key}.json"
        f.write_text(json.dumps(d))
        refused(capsys, *base_args(f, tmp_path / "out"), words=("variable" if key == "variables" else "output name",))
    assert not (tmp_path / "out").exists()


def test_kernel_name_colliding_with_generated_names():
    E = Expression(["u + blend_x"], ["u", "blend_x"], [["0", "1"], ["0", "1"]])
    with pytest.raises(InputError, match="collides with the kernel's variable"):
        generate(E, "c", "blend", check=False)
    x = Expression(["x"], ["x"], [["0", "1"]])
    with pytest.raises(InputError, match="standard library"):
        generate(x, "numpy", "json", check=False)  # json.py would shadow the module
    assert "json.c" in generate(x, "c", "json", check=False).files
    with pytest.raises(InputError, match=r"kernel name"):
        verify(build_kernel(x), "numpy", "kern\n", points=4, time_points=0)


# ------------------------------------------------------------------------------------------------------------
# compiler flags
# ------------------------------------------------------------------------------------------------------------
HOSTILE_FLAGS = [
    (["-wrapper", "/bin/sh,-c,touch x"], "-wrapper"),
    (["-fplugin=x.so"], "-fplugin=x.so"),
    (["-B/tmp"], "-B/tmp"),
    (["-B", "/tmp"], "-B"),
    (["@file"], "@file"),
    (["-O2 ; rm -rf"], "-O2 ; rm -rf"),
    (["-O2", ";", "rm", "-rf"], "';'"),
    (["-specs=x"], "-specs=x"),
    (["-o", "/tmp/x"], "-o"),
    (["-x", "c"], "-x"),
    (["--"], "--"),
    (["-O2\x00"], "-O2\\x00"),
    (["-Wl,-rpath,/tmp"], "-Wl,-rpath,/tmp"),
    (["-I", "-fplugin=x.so"], "-fplugin=x.so"),
    (["-I"], "needs a value"),
    (["-DX=$(id)"], "-DX=$(id)"),
    (["-march=$(id)"], "-march=$(id)"),
    (["-fprofile-generate=/tmp"], "-fprofile-generate"),
    (["-save-temps"], "-save-temps"),
    (["-MF", "/etc/passwd"], "-MF"),
]


@pytest.mark.parametrize("flags, word", HOSTILE_FLAGS)
def test_hostile_flags_are_refused(flags, word):
    with pytest.raises(InputError, match="--flags") as err:
        check_flags(flags, "cc")
    assert word in str(err.value) and "\n" not in str(err.value)


@pytest.mark.parametrize(
    "kind, flags",
    [
        ("nvcc", ["-Xcompiler", "-fPIC,-fplugin=x.so"]),
        ("nvcc", ["-Xcompiler=-wrapper"]),
        ("nvcc", ["-ccbin=/tmp/evil"]),
        ("nvcc", ["--compiler-bindir", "/tmp"]),
        ("rustc", ["-C", "linker=/bin/sh"]),
        ("rustc", ["-Clink-arg=-Wl,-rpath"]),
        ("rustc", ["-L", "/tmp"]),
        ("rustc", ["--extern", "x=/tmp/x.rlib"]),
        ("rustc", ["-o", "x"]),
        (None, ["-O2"]),  # numpy: not compiled
    ],
)
def test_hostile_flags_of_other_compilers(kind, flags):
    with pytest.raises(InputError, match="--flags"):
        check_flags(flags, kind)


def test_allowed_flags():
    ok = ["-O3", "-march=native", "-mtune=generic", "-g", "-std=c11", "-ffp-contract=fast", "-fno-math-errno"]
    ok += ["-DNDEBUG", "-DN=3", "-D", "M=x.y", "-Iinclude", "-I", "/usr/include", "-Wall", "-mavx2", "-ffloat-store"]
    assert check_flags(ok, "cc") == ok
    nv = ["-O3", "-arch=sm_80", "--use_fast_math", "-Xcompiler", "-fPIC,-march=native", "-DNDEBUG"]
    assert check_flags(nv, "nvcc") == nv
    rs = ["--edition", "2021", "-O", "-C", "opt-level=3", "-C", "target-cpu=native", "-Ctarget-feature=+avx2"]
    assert check_flags(rs, "rustc") == rs
    from symgeom.codegen.backends import BACKENDS

    for be in BACKENDS.values():  # the defaults pass their own whitelist
        assert check_flags(be.default_flags, be.toolchain_kind) == list(be.default_flags)


@settings(max_examples=300, deadline=None)
@given(st.text(min_size=1, max_size=30), st.sampled_from([*";|&$`<>(){}*?!~#'\"\\ \n\t\x00", "\u00e9"]))
def test_any_flag_with_a_shell_metacharacter_is_refused(flag, bad):
    for kind in ("cc", "nvcc", "rustc"):
        for f in (flag + bad, bad + flag, "-O" + bad):
            with pytest.raises(InputError):
                check_flags([f], kind)


@pytest.mark.parametrize(
    "flags, word",
    [
        ("-O2 -wrapper /bin/sh", "'-wrapper'"),
        ("-fplugin=x.so", "-fplugin=x.so"),
        ("-B/tmp", "-B/tmp"),
        ("@file", "@file"),
        ("-O2 ; rm -rf /", "';'"),
        ("-specs=x", "-specs=x"),
        ("-O2 $(touch x)", "$(touch"),
        ("-O2 'unbalanced", "cannot be split"),
    ],
)
def test_hostile_flags_on_the_command_line(capsys, tmp_path, flags, word):
    refused(
        capsys,
        *base_args(tmp_path / "missing.json", tmp_path / "out", target="c"),
        f"--flags={flags}",
        words=("--flags", word),
    )
    assert not (tmp_path / "out").exists()


def test_numpy_takes_no_flags(capsys, tmp_path, expr_json):
    refused(capsys, *base_args(expr_json, tmp_path / "out"), "--flags=-O2", words=("--flags", "numpy"))


def test_flags_are_checked_without_a_compiler_and_before_the_compiler(monkeypatch):
    x = build_kernel(Expression(["x"], ["x"], [["0", "1"]]))
    monkeypatch.setitem(toolchain._FOUND, "cc", None)
    with pytest.raises(InputError, match="-fplugin"):
        verify(x, "c", "kern", points=4, flags=["-fplugin=x.so"], time_points=0)
    tool = toolchain.Toolchain("cc", "/bin/false", "a compiler that must never run")
    with pytest.raises(InputError, match="-wrapper"):
        toolchain.build_shared(tool, {"kern.c": ""}, "kern.c", ["-wrapper", "/bin/sh"])


def test_accepted_flags_compile(capsys, tmp_path, expr_json):
    need("cc")
    out = tmp_path / "out"
    rc, _stdout, err = codegen(
        capsys,
        *base_args(expr_json, out, target="c"),
        "--flags=-O3 -march=native",
        "--points",
        32,
        "--time-points",
        0,
    )
    assert rc == 0, err
    rep = json.loads((out / "report.json").read_text())
    assert rep["verification"]["status"] == "passed" and rep["verification"]["flags"] == ["-O3", "-march=native"]
    assert sorted(p.name for p in out.iterdir()) == ["kern.c", "kern.h", "report.json"]


def test_accepted_rust_flags_compile(capsys, tmp_path, expr_json):
    need("rustc")
    out = tmp_path / "out"
    flags = "--edition 2021 -C opt-level=3 -C target-cpu=native"
    rc, _stdout, err = codegen(
        capsys, *base_args(expr_json, out, target="rust"), f"--flags={flags}", "--points", 16, "--time-points", 0
    )
    assert rc == 0, err
    assert json.loads((out / "report.json").read_text())["verification"]["status"] == "passed"


# ------------------------------------------------------------------------------------------------------------
# output folders
# ------------------------------------------------------------------------------------------------------------
@pytest.fixture
def earlier_output(capsys, tmp_path, expr_json):
    """A folder holding an earlier output of symgeom codegen, plus a marker file."""
    out = tmp_path / "out"
    rc, _o, err = codegen(capsys, *base_args(expr_json, out), "--points", 8, "--time-points", 0)
    assert rc == 0, err
    (out / "marker.txt").write_text("keep me")
    return out


def test_a_bad_name_leaves_an_existing_output_untouched(capsys, earlier_output, expr_json):
    before = snapshot(earlier_output)
    refused(capsys, *base_args(expr_json, earlier_output, "kern\n"), words=("--name",))
    assert snapshot(earlier_output) == before and stray(earlier_output.parent) == []


def test_a_failing_verification_leaves_an_existing_output_untouched(capsys, monkeypatch, earlier_output, blend_json):
    before = snapshot(earlier_output)
    monkeypatch.setattr(bounds, "U", fmpq(0))  # a wrong analysis: the verification fails
    rc, _out, err = codegen(
        capsys,
        *base_args(blend_json, earlier_output, "bad"),
        "--strategy",
        "horner",
        "--points",
        64,
        "--time-points",
        0,
    )
    assert rc == 1 and err.count("\n") == 1 and "failed verification" in err and "left unchanged" in err, err
    assert snapshot(earlier_output) == before and stray(earlier_output.parent) == []


def test_a_successful_run_replaces_an_earlier_output(capsys, earlier_output, expr_json):
    rc, _o, err = codegen(capsys, *base_args(expr_json, earlier_output, "kern2"), "--points", 8, "--time-points", 0)
    assert rc == 0, err
    assert sorted(p.name for p in earlier_output.iterdir()) == ["kern2.py", "report.json"]
    assert json.loads((earlier_output / "report.json").read_text())["name"] == "kern2"
    assert stray(earlier_output.parent) == []


def test_a_folder_that_is_not_an_output_is_never_replaced(capsys, tmp_path, expr_json):
    d = tmp_path / "mine"
    d.mkdir()
    (d / "marker.txt").write_text("keep me")
    refused(capsys, *base_args(expr_json, d), words=("not an output of symgeom codegen",))
    assert snapshot(d) == {"marker.txt": b"keep me"} and stray(tmp_path) == []
    f = tmp_path / "afile"
    f.write_text("x")
    refused(capsys, *base_args(expr_json, f), words=("not a folder",))
    assert f.read_text() == "x"


def test_the_current_folder_is_never_replaced(capsys, monkeypatch, earlier_output, expr_json):
    monkeypatch.chdir(earlier_output)
    refused(capsys, *base_args(expr_json, "."), words=("current folder",))
    assert (earlier_output / "marker.txt").exists()


def test_output_onto_the_input_is_refused(capsys, tmp_path, expr_json):
    original = expr_json.read_bytes()
    refused(capsys, *base_args(expr_json, expr_json), words=("-o", "is the input file"))
    refused(capsys, *base_args(expr_json, expr_json.parent), words=("-o", "input file"))
    link = tmp_path / "link.json"
    link.symlink_to(expr_json)
    refused(capsys, *base_args(expr_json, link), words=("is the input file",))
    refused(capsys, *base_args(link, expr_json), words=("is the input file",))
    refused(capsys, *base_args(expr_json, tmp_path / ".." / tmp_path.name / "expr.json"), words=("is the input file",))
    assert expr_json.read_bytes() == original


def test_an_error_while_replacing_puts_the_old_folder_back(monkeypatch, earlier_output):
    before = snapshot(earlier_output)
    real = os.rename
    calls = []

    def failing_second_rename(src, dst):
        calls.append((src, dst))
        if len(calls) == 2:  # the new folder into place
            raise OSError(28, "No space left on device")
        return real(src, dst)

    monkeypatch.setattr(os, "rename", failing_second_rename)
    with pytest.raises(InputError, match="cannot replace"):
        write_folder(earlier_output, {"a.py": "x = 1\n", "report.json": "{}\n"})
    monkeypatch.undo()
    assert (
        len(calls) == 3 and snapshot(earlier_output) == before
    )  # aside, (failed) into place, back and stray(earlier_output.parent) == []


def test_an_interrupt_while_writing_leaves_nothing(monkeypatch, earlier_output, tmp_path):
    before = snapshot(earlier_output)
    real = Path.write_text
    count = []

    def interrupted(self, *args, **kwargs):
        count.append(self)
        if len(count) == 2:
            raise KeyboardInterrupt
        return real(self, *args, **kwargs)

    monkeypatch.setattr(Path, "write_text", interrupted)
    for target in (earlier_output, tmp_path / "fresh"):
        count.clear()
        with pytest.raises(KeyboardInterrupt):
            write_folder(target, {"a.py": "x = 1\n", "b.py": "y = 2\n", "report.json": "{}\n"})
    monkeypatch.undo()
    assert snapshot(earlier_output) == before and not (tmp_path / "fresh").exists() and stray(tmp_path) == []


def test_a_failed_kernel_goes_to_a_new_folder_only(capsys, monkeypatch, tmp_path, blend_json):
    monkeypatch.setattr(bounds, "U", fmpq(0))
    out = tmp_path / "new" / "out"
    rc, _o, err = codegen(
        capsys, *base_args(blend_json, out, "bad"), "--strategy", "horner", "--points", 32, "--time-points", 0
    )
    assert rc == 1 and err.count("\n") == 1 and "left unchanged" not in err
    assert json.loads((out / "report.json").read_text())["verification"]["status"] == "failed"
    assert stray(out.parent) == []


# ------------------------------------------------------------------------------------------------------------
# numbers
# ------------------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "option, value",
    [
        ("--points", "0"),
        ("--points", "-1"),
        ("--points", "1000001"),
        ("--points", "abc"),
        ("--points", "1e3"),
        ("--points", "\u0661\u0662"),  # Arabic-Indic digits: int() would take them
        ("--points", "9" * 5000),
        ("--time-points", "-1"),
        ("--time-points", "10000001"),
        ("--seed", "-1"),
        ("--seed", str(2**63)),
        ("--seed", "0x10"),
        ("--tolerance", "0"),
        ("--tolerance", "-1e-3"),
        ("--tolerance", "-1/2"),
        ("--tolerance", "0.1.2"),
    ],
)
def test_numbers_out_of_range_are_refused_before_any_work(capsys, tmp_path, option, value):
    refused(capsys, *base_args(tmp_path / "missing.json", tmp_path / "out"), option, value, words=(option,))
    assert not (tmp_path / "out").exists()


def test_numbers_at_the_ends_of_their_ranges(capsys, tmp_path, expr_json):
    out = tmp_path / "out"
    rc, _o, err = codegen(
        capsys,
        *base_args(expr_json, out),
        "--points",
        1,
        "--time-points",
        0,
        "--seed",
        2**63 - 1,
        "--tolerance",
        "1/1000",
    )
    assert rc == 0, err
    v = json.loads((out / "report.json").read_text())["verification"]
    assert v["seed"] == 2**63 - 1 and v["timing"] == {}  # --time-points 0: no timing
    for what, kwargs in (("points", {"points": 0}), ("seed", {"seed": -1}), ("time_points", {"time_points": -1})):
        with pytest.raises(InputError, match=what):
            verify(build_kernel(Expression(["x"], ["x"], [["0", "1"]])), "numpy", "kern", **kwargs)
