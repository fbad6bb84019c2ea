"""``symgeom toolpath``: outputs, the report, and hostile inputs (exit 2 with one line naming the option)."""

from __future__ import annotations

import json

import pytest
from flint import fmpq

import symgeom.cli.main as cli_main
from symgeom import io
from symgeom.cli.toolpath import HELP
from symgeom.machining.check import scallop_check
from symgeom.machining.gcode import ROUNDING

SMALL = (
    '{"type": "bezier-surface", "degree": [2, 2], "points": '
    '[[["0", "0", "0"], ["0", "5", "1"], ["0", "10", "0"]], '
    '[["5", "0", "1/2"], ["5", "5", "3/2"], ["5", "10", "1/2"]], '
    '[["10", "0", "0"], ["10", "5", "1"], ["10", "10", "0"]]]}'
)
WALL = (
    '{"type": "bezier-surface", "degree": [1, 1], "points": '
    '[[["0", "0", "0"], ["0", "0", "1"]], [["1", "0", "0"], ["1", "0", "1"]]]}'
)


@pytest.fixture(autouse=True)
def _verb(monkeypatch):
    monkeypatch.setitem(cli_main.COMMANDS, "toolpath", ("toolpath", HELP))


@pytest.fixture
def small(tmp_path):
    p = tmp_path / "s.json"
    p.write_text(SMALL)
    return p


def _run(args, capsys):
    code = cli_main.main(["toolpath", *map(str, args)])
    out, err = capsys.readouterr()
    return code, out, err


def test_gcode_and_json_outputs(small, tmp_path, capsys):
    nc, js = tmp_path / "p.nc", tmp_path / "p.json"
    args = ["--input", small, "--tool-radius", 2, "--scallop", "1/5", "-o", nc, "-o", js, "--check-samples", 40]
    code, out, err = _run(args, capsys)
    assert code == 0, err
    assert "certified max scallop" in out and "gouge check (5.2)" in out
    text = nc.read_text()
    assert text.splitlines()[2:6] == ["G21", "G90", "G17", "G94"]
    doc = json.loads(js.read_text())
    rep = doc["report"]
    assert rep["certified_max_scallop"] <= 0.2
    assert rep["measured"]["max_scallop"] <= 0.2
    first = doc["passes"][0]
    assert {"parameters", "contacts", "centres", "tips", "chord_deviation_bounds", "certified_clearance"} <= set(first)
    res = scallop_check(io.load(str(small)), text, 2, samples=60)
    assert res.max_scallop <= 0.2
    assert res.min_clearance >= 2 - 0.02 - ROUNDING


def test_json_report_on_stdout(small, tmp_path, capsys):
    code, out, _ = _run(
        [
            "--input",
            small,
            "--tool-radius",
            2,
            "--scallop",
            "1/5",
            "--json",
            "--check-samples",
            0,
            "-o",
            tmp_path / "x.ngc",
        ],
        capsys,
    )
    assert code == 0
    rep = json.loads(out)
    assert rep["passes"] >= 2 and rep["gouge"]["rejected_moves"] == 0 and "measured" not in rep


def test_rough_levels_come_before_the_finishing_passes(small, tmp_path, capsys):
    nc = tmp_path / "r.nc"
    args = [
        "--input",
        small,
        "--tool-radius",
        2,
        "--scallop",
        "1/5",
        "--rough-step",
        "1/2",
        "--rough-tool-radius",
        2,
        "--check-samples",
        0,
        "-o",
        nc,
    ]
    code, out, err = _run(args, capsys)
    assert code == 0, err
    text = nc.read_text()
    assert text.index("(rough cutting") < text.index("M0 (change to the finishing")
    assert "rough:" in out


BAD = [
    (["--tool-radius", "-1"], "--tool-radius"),
    (["--tool-radius", "0"], "--tool-radius"),
    (["--tool-radius", "1e9"], "--tool-radius"),
    (["--tool-radius", "__import__('os')"], "--tool-radius"),
    (["--scallop", "0"], "--scallop"),
    (["--scallop", "2"], "--scallop"),
    (["--scallop", "5"], "--scallop"),
    (["--tolerance", "0"], "--tolerance"),
    (["--tolerance", "1/5"], "--tolerance"),
    (["--direction", "w"], "--direction"),
    (["--feed", "0"], "--feed"),
    (["--feed", "1e12"], "--feed"),
    (["--plunge-feed", "-3"], "--plunge-feed"),
    (["--spindle", "1e99"], "--spindle"),
    (["--safe-z", "0"], "--safe-z"),
    (["--safe-z", "1e300"], "--safe-z"),
    (["--iso-distance", "-1"], "--iso-distance"),
    (["--check-samples", "100000"], "--check-samples"),
    (["--max-isocurves", "1"], "--max-isocurves"),
    (["--stock", "0,0,0,1,1,1"], "--stock"),
    (["--stepover", "1"], "--stepover"),
    (["--rough-step", "0"], "--rough-step"),
]


@pytest.mark.parametrize(("extra", "option"), BAD)
def test_bad_options_exit_2_with_one_line(small, tmp_path, capsys, extra, option):
    base = {"--tool-radius": "2", "--scallop": "1/5"}
    args = ["--input", str(small), "-o", str(tmp_path / "o.nc")]
    for k, v in base.items():
        if k not in extra:
            args += [k, v]
    code, _, err = _run(args + extra, capsys)
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("symgeom: error: ")
    assert option in err


@pytest.mark.parametrize(
    ("text", "word"),
    [
        ('{"type": "bezier-surface", "points": [[["0", "0", "0"]', "JSON"),
        ('{"type": "bezier-curve", "points": [["0", "0"], ["1", "1"]]}', "surface"),
        (
            '{"type": "bezier-surface", "degree": [1, 1], "points": '
            '[[["0", "0"], ["0", "1"]], [["1", "0"], ["1", "1"]]]}',
            "3-space",
        ),
        (WALL, "height field"),
        (SMALL.replace('"3/2"', '"sqrt(2)"'), "rational"),
        (SMALL.replace('"3/2"', '"10**9"'), "100000"),
    ],
)
def test_bad_inputs_exit_2(tmp_path, capsys, text, word):
    p = tmp_path / "bad.json"
    p.write_text(text)
    code, _, err = _run(["--input", p, "--tool-radius", 2, "--scallop", "1/5", "-o", tmp_path / "o.nc"], capsys)
    assert code == 2 and err.count("\n") == 1 and err.startswith("symgeom: error: ")
    assert word.lower() in err.lower()


def test_outputs_are_checked(small, tmp_path, capsys):
    base = ["--input", small, "--tool-radius", 2, "--scallop", "1/5"]
    for outs, word in [
        (["-o", small], "input"),
        (["-o", tmp_path / "x.txt"], ".json"),
        (["-o", tmp_path / "nofolder" / "x.nc"], "does not exist"),
        (["-o", tmp_path / "a.nc", "-o", tmp_path / "b.nc"], "two G-code"),
        (["-o", tmp_path / "a.nc", "-o", tmp_path / "b.json", "-o", tmp_path / "c.json"], "at most two"),
    ]:
        code, _, err = _run(base + outs, capsys)
        assert code == 2 and err.count("\n") == 1 and word in err, err
    assert small.read_text() == SMALL
    code, _, err = _run(
        ["--input", tmp_path / "missing.json", "--tool-radius", 2, "--scallop", "1/5", "-o", tmp_path / "m.nc"], capsys
    )
    assert code == 2 and err.count("\n") == 1


def test_a_scallop_needing_too_many_passes_is_refused_at_once(small, tmp_path, capsys):
    args = ["--input", small, "--tool-radius", 2, "--scallop", "1/1000", "--max-isocurves", 10, "-o", tmp_path / "o.nc"]
    code, _, err = _run(args, capsys)
    assert code == 2 and "--scallop" in err and "passes" in err


def test_a_tolerance_needing_too_many_points_is_refused(small, tmp_path, capsys):
    args = ["--input", small, "--tool-radius", 2, "--scallop", "1/5", "--tolerance", "1e-30", "-o", tmp_path / "o.nc"]
    code, _, err = _run(args, capsys)
    assert code == 2 and "--tolerance" in err


def _degree_16(tmp_path):
    n = 16
    pts = [[[str(i), str(j), str((i * j) % 3)] for j in range(n + 1)] for i in range(n + 1)]
    p = tmp_path / "d16.json"
    p.write_text(json.dumps({"type": "bezier-surface", "degree": [n, n], "points": pts}))
    return p


def test_sizes_are_bounded_before_the_work(tmp_path, capsys):
    # a degree above the limit, and a scallop below ten times the smallest tolerance: refused at once
    code, _, err = _run(
        ["--input", _degree_16(tmp_path), "--tool-radius", 2, "--scallop", "1/5", "-o", tmp_path / "o.nc"], capsys
    )
    assert code == 2 and err.count("\n") == 1 and "degree (16, 16)" in err and "limit 15" in err
    small = tmp_path / "s.json"
    small.write_text(SMALL)
    code, _, err = _run(["--input", small, "--tool-radius", 2, "--scallop", "1e-9", "-o", tmp_path / "o.nc"], capsys)
    assert code == 2 and err.count("\n") == 1 and err.startswith("symgeom: error: --scallop: at least")


def test_the_scallop_certificates_have_a_box_budget():
    from symgeom.errors import InputError
    from symgeom.machining.isocurves import adaptive_isocurves

    S = io.loads(SMALL)
    with pytest.raises(InputError, match=r"--scallop: .* more than 3 interval boxes"):
        adaptive_isocurves(S, scallop="1/5", tool_radius=2, max_total_boxes=3)
    assert adaptive_isocurves(S, scallop="1/5", tool_radius=2).max_scallop <= fmpq(1, 5)
