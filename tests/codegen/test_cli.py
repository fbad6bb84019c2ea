"""``symgeom codegen`` and ``symgeom oracle`` from the command line: files, reports, exit codes, one-line errors."""

import json
import subprocess
import sys

import pytest
from flint import fmpq

from symgeom import io
from symgeom.blends.plane_cone import plane_cone_blend
from symgeom.cli.main import main
from symgeom.codegen import bounds


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "symgeom", *args], capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def blend_json(tmp_path_factory):
    p = plane_cone_blend("elliptic", 5, 3, 1, "7/20")
    d = p.to_json()
    f = tmp_path_factory.mktemp("blend") / "blend.json"
    f.write_text(json.dumps(d))
    return f


def test_codegen_numpy_writes_source_and_report(tmp_path, blend_json):
    r = _cli(
        "codegen", "--target", "numpy", "-i", str(blend_json), "--name", "bl", "-o", str(tmp_path), "--points", "48"
    )
    assert r.returncode == 0, r.stderr
    assert "proved: program equals the exact object" in r.stdout and "numpy: passed" in r.stdout
    rep = json.loads((tmp_path / "report.json").read_text())
    assert rep["format"] == "symgeom-codegen-report/1" and rep["target"] == "numpy"
    assert rep["verification"]["points"] == 48 and rep["verification"]["max_rel_error"] < 1e-13
    assert (tmp_path / "bl.py").exists()


def test_codegen_no_verify_and_json(tmp_path, blend_json):
    r = _cli(
        "codegen",
        "--target",
        "rust",
        "-i",
        str(blend_json),
        "--name",
        "bl",
        "-o",
        str(tmp_path),
        "--no-verify",
        "--json",
    )
    assert r.returncode == 0, r.stderr
    rep = json.loads(r.stdout)
    assert rep["verification"] == {"status": "not run"} and rep["files"] == ["bl.rs"]


def test_codegen_expression_input(tmp_path):
    f = tmp_path / "e.json"
    f.write_text(
        json.dumps({"type": "expression", "variables": ["x"], "domain": [["0", "1"]], "expressions": ["x**3 - x/3"]})
    )
    r = _cli(
        "codegen", "--target", "numpy", "-i", str(f), "--name", "cubic", "-o", str(tmp_path / "o"), "--points", "20"
    )
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize(
    "extra, word",
    [
        (["--name", "1abc"], "not an identifier"),
        (["--name", "ok", "--quantity", "curvature-numerator"], "curves only"),
        (["--name", "ok", "--points", "0"], "--points"),
        (["--name", "ok", "--tolerance", "0.1.2"], "tolerance"),
    ],
)
def test_codegen_bad_input_is_one_line(tmp_path, blend_json, extra, word):
    r = _cli("codegen", "--target", "c", "-i", str(blend_json), "-o", str(tmp_path), *extra)
    assert r.returncode == 2 and r.stderr.startswith("symgeom: error:") and r.stderr.count("\n") == 1, r.stderr
    assert word in r.stderr


def test_codegen_curvature_numerator_of_a_rational_blend(tmp_path, blend_json):
    """The README's ``--quantity gaussian-curvature-numerator`` on the rational Fig. 2.6 blend: L N - M^2 of the
    Cartesian surface (K = it / |S_u x S_v|^4), a quotient by w^8 (it used to be refused as 'polynomial only')."""
    out = tmp_path / "out"
    args = ["--quantity", "gaussian-curvature-numerator", "--points", "12", "--time-points", "0", "--json"]
    r = _cli("codegen", "--target", "numpy", "-i", str(blend_json), "--name", "knum", "-o", str(out), *args)
    assert r.returncode == 0, r.stderr
    rep = json.loads(r.stdout)
    assert rep["verification"]["status"] == "passed" and rep["strategy"]["name"] == "factored"
    assert rep["outputs"] == ["K_numerator"] and rep["proof"]["program_equals_object"]
    assert "np.divide" in (out / "knum.py").read_text()  # the quotient by w^8


def test_codegen_refuses_floats_and_missing_files(tmp_path):
    f = tmp_path / "f.json"
    f.write_text('{"type": "bezier-curve", "points": [[0.5], [1]]}')
    for path in (f, tmp_path / "missing.json"):
        r = _cli("codegen", "--target", "c", "-i", str(path), "--name", "kern", "-o", str(tmp_path / "out"))
        assert r.returncode == 2 and r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
        assert ("float" if path == f else "cannot read") in r.stderr, r.stderr


def test_codegen_exit_1_when_the_bound_is_exceeded(tmp_path, blend_json, monkeypatch, capsys):
    monkeypatch.setattr(bounds, "U", fmpq(0))  # a wrong analysis: the harness must catch it
    out = tmp_path / "out"  # a new folder: the failed kernel is written there (an existing one stays untouched)
    rc = main(
        [
            "codegen",
            "--target",
            "numpy",
            "-i",
            str(blend_json),
            "--name",
            "bad",
            "-o",
            str(out),
            "--strategy",
            "horner",
            "--points",
            "64",
            "--time-points",
            "0",
        ]
    )
    assert rc == 1
    err = capsys.readouterr().err
    assert "failed verification" in err and err.count("\n") == 1
    assert json.loads((out / "report.json").read_text())["verification"]["status"] == "failed"


def test_oracle_json_and_csv(tmp_path, blend_json):
    r = _cli(
        "oracle",
        "-i",
        str(blend_json),
        "--points",
        "9",
        "--seed",
        "4",
        "--digits",
        "12",
        "--quantity",
        "point,curvature",
    )
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["points"] == 9 and d["digits"] == 12 and d["quantities"] == ["point", "curvature"]
    S = io.load(blend_json)
    for s in d["samples"]:
        p = [io.number_from_json(x) for x in s["parameters"]["exact"]]
        assert [io.number_from_json(s["values"][c]["exact"]) for c in "xyz"] == S.point(p)
    out = tmp_path / "o.csv"
    r = _cli("oracle", "-i", str(blend_json), "--points", "5", "--format", "csv", "-o", str(out))
    assert r.returncode == 0 and out.read_text().startswith(
        "kind,side_u,side_v,u,v,u_exact,v_exact,x,x_decimal,x_scale"
    )
    assert len(out.read_text().splitlines()) == 6


@pytest.mark.parametrize("extra", [["--digits", "0"], ["--quantity", "torsion"], ["--points", "-3"]])
def test_oracle_bad_input(blend_json, extra):
    args = (
        ["oracle", "-i", str(blend_json), "--points", "4", *extra]
        if "--points" not in extra
        else ["oracle", "-i", str(blend_json), *extra]
    )
    r = _cli(*args)
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
