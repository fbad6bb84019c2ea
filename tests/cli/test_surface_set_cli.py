"""Surface sets on the command line: ``blend --whole`` writes them; ``eval``, ``oracle`` and ``codegen`` read them
(every patch, or ``--patch K``); hostile sets and options exit 2 with one line naming the option or JSON pointer."""

from __future__ import annotations

import contextlib
import json
import shutil
from pathlib import Path

import pytest

from symgeom import io
from symgeom.patchset import SurfaceSet
from tests.cli.inprocess import EXAMPLES, refused, run


@pytest.fixture(scope="module")
def whole(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("whole")
    shutil.copy(EXAMPLES / "blend-coaxial.json", d / "spec.json")
    rc, _out, err = run(["blend", "--spec", str(d / "spec.json"), "--whole", "-o", str(d / "w.json")])
    assert rc == 0, err
    return d / "w.json"


def test_blend_whole_writes_a_verified_surface_set(whole):
    d = json.loads(whole.read_text())
    assert d["type"] == "surface-set" and d["configuration"] == "plane/cone, coaxial: torus"
    assert d["verification"]["passed"] and d["closed"] and len(d["patches"]) == 2
    assert all(p["verification"]["passed"] for p in d["patches"])
    ss = io.from_dict(d)
    assert isinstance(ss, SurfaceSet)
    ss.check_seams()
    assert sorted(d["free_edges"]) == [[0, "v=0"], [0, "v=1"], [1, "v=0"], [1, "v=1"]]


def test_blend_whole_text(tmp_path):
    rc, out, _err = run(["blend", "--spec", str(EXAMPLES / "blend-plane-cone.json"), "--whole", "--format", "text"])
    assert rc == 0
    assert "whole blend, 2 patch(es)" in out and out.count("seam: ") == 2 and "FAIL" not in out


def test_blend_whole_needs_a_spec_and_a_box():
    refused(
        ["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "1", "--v0", "7/20", "--whole"],
        "--whole",
    )
    spec = json.loads((EXAMPLES / "blend-whole-cylinder.json").read_text())
    del spec["bounds"]
    with _tmpfile(spec) as f:
        refused(["blend", "--spec", f, "--whole"], "/bounds", "unbounded")


@contextlib.contextmanager
def _tmpfile(doc):
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "doc.json"
        p.write_text(json.dumps(doc))
        yield str(p)


@pytest.mark.parametrize("name, count", [("blend-whole-cylinder.json", 1), ("blend-whole-hyperbolic.json", 1)])
def test_bounded_examples(name, count):
    rc, out, err = run(["blend", "--spec", str(EXAMPLES / name), "--whole"])
    assert rc == 0, err
    d = json.loads(out)
    assert len(d["patches"]) == count and not d["closed"] and d["verification"]["passed"]
    lo, hi = (tuple(io.number_from_json(x, "") for x in c) for c in d["bounds"])
    for piece in d["spine_pieces"]:
        for end in ("start", "end"):
            p = [io.number_from_json(x, "") for x in piece[end]]
            assert all(lo[i] <= p[i] <= hi[i] for i in range(3))


def test_eval_every_patch_or_one(whole):
    rc, out, _ = run(["eval", "--input", str(whole), "--at", "1/2,1/2", "--json"])
    rows = json.loads(out)
    assert rc == 0 and [r["patch"] for r in rows] == [0, 1] and rows[0]["point"] != rows[1]["point"]
    rc, out, _ = run(["eval", "--input", str(whole), "--at", "1/2,1/2", "--patch", "1", "--json"])
    assert rc == 0 and json.loads(out) == [rows[1]]
    # the seam: patch 0 at u = 1 is patch 1 at u = 0
    rc, out, _ = run(["eval", "--input", str(whole), "--at", "1,1/3", "--patch", "0"])
    _rc2, out2, _ = run(["eval", "--input", str(whole), "--at", "0,1/3", "--patch", "1"])
    assert out.split(": ", 2)[-1] == out2.split(": ", 2)[-1]


def test_oracle_every_patch_or_one(whole):
    rc, out, _ = run(["oracle", "--input", str(whole), "--points", "3"])
    d = json.loads(out)
    assert rc == 0 and d["type"] == "surface-set" and [p["patch"] for p in d["patches"]] == [0, 1]
    assert all(p["points"] == 3 for p in d["patches"])
    rc, out, _ = run(["oracle", "--input", str(whole), "--points", "3", "--patch", "1"])
    assert rc == 0 and json.loads(out)["samples"] == d["patches"][1]["samples"]
    rc, out, _ = run(["oracle", "--input", str(whole), "--points", "2", "--format", "csv"])
    lines = out.splitlines()
    assert rc == 0 and lines[0].startswith("patch,kind,") and {x.split(",")[0] for x in lines[1:]} == {"0", "1"}


def test_codegen_every_patch_in_one_folder(tmp_path):
    # the tilted plane/cone ring: (the torus ring has rational coordinates, e.g. z = 1/20 at (0, 1), which the
    # harness's arb containment test at 53 bits rejects although the program is exact: a codegen.harness issue)
    whole = tmp_path / "w.json"
    rc, _o, err = run(["blend", "--spec", str(EXAMPLES / "blend-plane-cone.json"), "--whole", "-o", str(whole)])
    assert rc == 0, err
    out = tmp_path / "k"
    codegen = ["codegen", "--target", "numpy", "--input", str(whole), "--name", "torus", "-o", str(out)]
    rc, _text, err = run([*codegen, "--points", "16", "--time-points", "0"])
    assert rc == 0, err
    rep = json.loads((out / "report.json").read_text())
    assert rep["type"] == "surface-set" and [p["name"] for p in rep["patches"]] == ["torus_p0", "torus_p1"]
    assert rep["verification"]["status"] == "passed" and (out / "torus_p1.py").exists()
    # an earlier output is replaced by a run on one patch
    rc, _t, err = run([*codegen, "--patch", "1", "--no-verify"])
    assert rc == 0, err
    assert json.loads((out / "report.json").read_text())["name"] == "torus"


@pytest.mark.parametrize("value", ["2", "-1", "x", "1e9", "__import__('os')", "", "0x1"])
def test_patch_out_of_range(whole, tmp_path, value):
    for argv in (
        ["eval", "--input", str(whole), "--at", "1/2,1/2", "--patch", value],
        ["oracle", "--input", str(whole), "--points", "1", "--patch", value],
        [
            "codegen",
            "--target",
            "numpy",
            "--input",
            str(whole),
            "--name",
            "kern",
            "-o",
            str(tmp_path / "o"),
            "--patch",
            value,
        ],
    ):
        refused(argv, "--patch")
    assert not (tmp_path / "o").exists()


def test_patch_on_a_single_surface(tmp_path):
    refused(["eval", "--input", str(EXAMPLES / "surface.json"), "--at", "1/2,1/2", "--patch", "0"], "--patch")
    refused(["oracle", "--input", str(EXAMPLES / "surface.json"), "--points", "1", "--patch", "0"], "--patch")


def _mutated(whole: Path, change) -> dict:
    d = json.loads(whole.read_text())
    change(d)
    return d


@pytest.mark.parametrize(
    "change, pointer",
    [
        (lambda d: d.update(patches=[]), "/patches"),
        (lambda d: d.update(patches={}), "/patches"),
        (lambda d: d["seams"][0].update(edges=[[0, "u=2"], [1, "u=0"]]), "/seams/0/edges/0/1"),
        (lambda d: d["seams"][0].update(edges=[[5, "u=1"], [1, "u=0"]]), "/seams/0/edges/0/0"),
        (lambda d: d["seams"][0].update(edges=[[-1, "u=1"], [1, "u=0"]]), "/seams/0/edges/0/0"),
        (lambda d: d["seams"][0].update(edges=[[0, "u=1"]]), "/seams/0/edges"),
        (lambda d: d["seams"][0].update(reversed="no"), "/seams/0/reversed"),
        (lambda d: d.update(seams="all"), "/seams"),
        (lambda d: d["patches"][1].update(type="bezier-curve"), "/patches/1/type"),
        (lambda d: d["patches"][0]["points"][0][0].__setitem__(1, "__import__('os')"), "/patches/0/points/0/0/1"),
    ],
)
def test_hostile_surface_sets(whole, tmp_path, change, pointer):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(_mutated(whole, change)))
    for argv in (
        ["eval", "--input", str(bad), "--at", "1/2,1/2"],
        ["oracle", "--input", str(bad), "--points", "1"],
        ["codegen", "--target", "numpy", "--input", str(bad), "--name", "kern", "-o", str(tmp_path / "o")],
    ):
        refused(argv, pointer)


@pytest.mark.parametrize(
    "bounds, pointer",
    [
        ([["__import__('os')", "0", "0"], ["1", "1", "1"]], "/bounds/0/0"),
        ([["0", "0", "0"], ["1", "1", 1.5]], "/bounds/1/2"),
        ([["0", "0", "0"], ["0", "1", "1"]], "/bounds/1/0"),
        ("everywhere", "/bounds"),
    ],
)
def test_hostile_bounds(tmp_path, bounds, pointer):
    spec = json.loads((EXAMPLES / "blend-whole-cylinder.json").read_text())
    spec["bounds"] = bounds
    f = tmp_path / "s.json"
    f.write_text(json.dumps(spec))
    for argv in (["blend", "--spec", str(f), "--whole"], ["blend", "--spec", str(f)]):
        refused(argv, pointer)


def test_whole_output_never_overwrites_its_spec(tmp_path):
    f = tmp_path / "s.json"
    shutil.copy(EXAMPLES / "blend-coaxial.json", f)
    before = f.read_bytes()
    refused(["blend", "--spec", str(f), "--whole", "-o", str(f)])
    assert f.read_bytes() == before


def test_special_case_single_patch_text():
    rc, out, _ = run(["blend", "--spec", str(EXAMPLES / "blend-coaxial.json"), "--format", "text"])
    assert rc == 0 and out.startswith("plane/cone, coaxial: torus: bidegree (2, 2)") and "FAIL" not in out
