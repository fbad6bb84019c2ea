"""``symgeom layout``: outputs, exit codes, and hostile input (every option: exit 2 with one line)."""

import json
import sys

import pytest

from symgeom.cli import main as cli_main
from symgeom.cli.layout import HELP, round_up
from symgeom.exact.coerce import to_rational

PANEL = "examples/layout-surface.json"
CONE = "examples/layout-cone.json"


@pytest.fixture
def run(monkeypatch, capsys):
    """``symgeom layout ...`` through the one error path of ``symgeom.cli.main`` (the verb is registered for the
    test when ``COMMANDS`` does not list it yet)."""
    if "layout" not in cli_main.COMMANDS:
        monkeypatch.setitem(cli_main.COMMANDS, "layout", ("layout", HELP))

    def go(*args):
        rc = cli_main.main(["layout", *args])
        out, err = capsys.readouterr()
        return rc, out, err

    return go


def test_json_report(run, tmp_path):
    out = tmp_path / "pieces.json"
    rc, text, err = run("--input", PANEL, "--tolerance", "1/2", "-o", str(out))
    assert rc == 0 and err == ""
    assert text.startswith("layout: ") and "developable" in text
    d = json.loads(out.read_text())
    assert d["type"] == "layout" and d["tolerance_met"] and d["direction"] == "u"
    assert d["pieces_count"] == len(d["pieces"]) > 1
    for p in d["pieces"]:
        assert to_rational(p["bound_squared"]["exact"]) <= to_rational("1/4")
        assert p["distortion"] >= 0 and p["segments"] >= 2 and not p["developable"]
        assert len(p["flat"]["rail1"]) == len(p["flat"]["rail2"]) == p["segments"] + 1


def test_cone_is_one_developable_piece(run, tmp_path):
    out = tmp_path / "cone.json"
    rc, _text, _err = run("--input", CONE, "--tolerance", "1/100", "-o", str(out))
    d = json.loads(out.read_text())
    assert rc == 0 and d["pieces_count"] == 1 and d["all_developable"]
    assert d["pieces"][0]["bound_squared"]["exact"] == "0" and d["max_distortion"] < 1e-9


def test_svg_and_dxf(run, tmp_path):
    rc, _t, _e = run("--input", PANEL, "--tolerance", "1/2", "--direction", "v", "-o", str(tmp_path / "p.svg"))
    assert rc == 0 and (tmp_path / "p.svg").read_text().count("<polygon") > 1
    ezdxf = pytest.importorskip("ezdxf")
    rc, _t, _e = run("--input", PANEL, "--tolerance", "1/2", "-o", str(tmp_path / "p.dxf"))
    assert rc == 0
    doc = ezdxf.readfile(str(tmp_path / "p.dxf"))
    assert len(doc.modelspace().query('LWPOLYLINE[layer=="CUT"]')) > 1


def test_max_pieces_exhausted_writes_and_exits_1(run, tmp_path):
    out = tmp_path / "p.json"
    rc, _text, err = run(
        "--input", CONE, "--tolerance", "1/100", "--direction", "v", "--max-pieces", "3", "-o", str(out)
    )
    assert rc == 1 and "warning: tolerance not met" in err
    assert json.loads(out.read_text())["pieces_count"] == 3


def test_options_change_the_result(run, tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    run("--input", PANEL, "--tolerance", "1/2", "--direction", "v", "--split", "midpoint", "-o", str(a))
    run(
        "--input",
        PANEL,
        "--tolerance",
        "1/2",
        "--direction",
        "v",
        "--speed",
        "greville",
        "--chord",
        "1/10",
        "-o",
        str(b),
    )
    da, db = json.loads(a.read_text()), json.loads(b.read_text())
    assert all(p["speed"] == "greville" for p in db["pieces"])
    assert da["pieces_count"] != db["pieces_count"] or da["splits"] != db["splits"]
    assert all(p["chord_error"] <= 0.1 for p in db["pieces"])


def test_round_up_never_below():
    assert round_up(to_rational("2")) == "1.42" and round_up(to_rational("1/4")) == "0.5"


def test_dxf_without_ezdxf(run, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "ezdxf", None)
    rc, _t, err = run("--input", PANEL, "--tolerance", "1/2", "-o", str(tmp_path / "p.dxf"))
    assert rc == 2 and "symgeom[cam]" in err and not (tmp_path / "p.dxf").exists()


def _surface(tmp_path, text, name="s.json"):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


HOSTILE = [
    (["--tolerance", "0"], "--tolerance"),
    (["--tolerance", "-1"], "--tolerance"),
    (["--tolerance", "abc"], "--tolerance"),
    (["--tolerance", "__import__('os')"], "--tolerance"),
    (["--tolerance", "1e999999"], "--tolerance"),
    (["--tolerance", "1/2", "--direction", "w"], "--direction"),
    (["--tolerance", "1/2", "--split", "random"], "--split"),
    (["--tolerance", "1/2", "--speed", "fast"], "--speed"),
    (["--tolerance", "1/2", "--max-pieces", "0"], "--max-pieces"),
    (["--tolerance", "1/2", "--max-pieces", "5000"], "--max-pieces"),
    (["--tolerance", "1/2", "--max-pieces", "x"], "--max-pieces"),
    (["--tolerance", "1/2", "--chord", "0"], "--chord"),
    (["--tolerance", "1/2", "--chord", "-1/2"], "--chord"),
    (["--tolerance", "1/2", "--chord", "sqrt(2)"], "--chord"),
    (["--tolerance", "1/2", "--max-segments", "1"], "--max-segments"),
    (["--tolerance", "1/2", "--max-segments", "99999"], "--max-segments"),
    ([], "--tolerance"),
]


@pytest.mark.parametrize("extra, name", HOSTILE)
def test_hostile_options(run, tmp_path, extra, name):
    rc, out, err = run("--input", PANEL, "-o", str(tmp_path / "p.json"), *extra)
    assert rc == 2 and out == ""
    assert err.startswith("symgeom: error:") and err.count("\n") == 1 and name in err
    assert not (tmp_path / "p.json").exists()


def test_hostile_outputs(run, tmp_path):
    for o, msg in (
        (str(tmp_path / "p.txt"), "suffix"),
        (PANEL, "input file"),
        (str(tmp_path / "missing" / "p.json"), "does not exist"),
        (str(tmp_path), "folder"),
    ):
        rc, _out, err = run("--input", PANEL, "--tolerance", "1/2", "-o", o)
        assert rc == 2 and err.startswith("symgeom: error:") and err.count("\n") == 1 and msg in err, (o, err)
    rc, _o, err = run("--input", PANEL, "--tolerance", "1/2")
    assert rc == 2 and "-o" in err and err.count("\n") == 1


BAD_INPUTS = [
    ("", "JSON"),
    ('{"type": "bezier-curve", "points": [["0", "0", "0"], ["1", "0", "0"]]}', "bezier-surface"),
    (
        '{"type": "bezier-surface", "degree": [1, 1], "points": [[["0","0"],["0","1"]], [["1","0"],["1","1"]]]}',
        "3-space",
    ),
    (
        '{"type": "bezier-surface", "degree": [1, 1], "points": [[["0","0","0"],["0","1","sqrt(2)"]], '
        '[["1","0","0"],["1","1","0"]]]}',
        "rational control points",
    ),
    (
        '{"type": "bezier-surface", "rational": true, "degree": [1, 1], "points": '
        '[[["1","0","0","0"],["-1","0","1","0"]], [["1","1","0","0"],["1","1","1","0"]]]}',
        "positive weights",
    ),
    (
        '{"type": "bezier-surface", "degree": [1, 1], "points": '
        '[[["0","0","0"],["0","1",0.5]], [["1","0","0"],["1","1","0"]]]}',
        "float",
    ),
    (
        '{"type": "bezier-surface", "degree": [0, 1], "points": [[["0","0","0"],["0","1","0"]]]}',
        "degree >= 1",
    ),
    (
        '{"type": "bezier-surface", "degree": [1, 1], "points": '
        '[[["0","0","0"],["0","0","0"]], [["1","0","0"],["1","0","0"]]]}',
        "length 0",
    ),
]


@pytest.mark.parametrize("text, msg", BAD_INPUTS)
def test_hostile_inputs(run, tmp_path, text, msg):
    rc, _out, err = run("--input", _surface(tmp_path, text), "--tolerance", "1/2", "-o", str(tmp_path / "p.json"))
    assert rc == 2 and err.startswith("symgeom: error:") and err.count("\n") == 1 and msg in err, err


def test_missing_input_file(run, tmp_path):
    rc, _o, err = run("--input", str(tmp_path / "none.json"), "--tolerance", "1/2", "-o", str(tmp_path / "p.json"))
    assert rc == 2 and err.startswith("symgeom: error:") and err.count("\n") == 1


def test_direction_v_report_is_in_the_input_parameters(run, tmp_path):
    from flint import fmpq

    from symgeom import io

    out = tmp_path / "v.json"
    rc, _t, _e = run("--input", PANEL, "--tolerance", "1/2", "--direction", "v", "-o", str(out))
    d = json.loads(out.read_text())
    S = io.load(PANEL)
    assert rc == 0 and d["pieces"][0]["range"]["parameter"] == "u"
    for p in d["pieces"]:
        R = io.from_dict(p["ruled_surface"])
        a, b = to_rational(p["range"]["start"]["exact"]), to_rational(p["range"]["end"]["exact"])
        assert R.domain[0] == (a, b)
        for v in (fmpq(0), fmpq(2, 7), fmpq(1)):  # the rails are the input's v-isocurves, exactly
            assert R(a, v) == S(a, v) and R(b, v) == S(b, v)
