"""Hostile input to ``symgeom export`` and ``symgeom import``: every mistake exits 2 with one line
``symgeom: error: ...`` and nothing on stdout; without the CAD extra both commands say how to install it and every
other command still works (issue 14, item 1)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from symgeom.cli.main import main
from tests.cli.inprocess import refused_fd

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
SURFACE = str(EXAMPLES / "surface.json")
NEGATIVE = '{"type": "bezier-surface", "rational": true, "degree": [1, 1], "points": [[["1","0","0","0"], ["-1","0","1","0"]], [["1","1","0","0"], ["1","1","1","1"]]]}'  # noqa: E501


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("hostile")
    (d / "neg.json").write_text(NEGATIVE)
    (d / "junk.step").write_text("ISO-10303-21;\nthis is not a STEP file\n")
    (d / "empty.brep").write_bytes(b"")
    (d / "folder").mkdir()
    assert main(["export", "--input", SURFACE, "-o", str(d / "ok.brep")]) == 0
    return d


def _one_error(capfd, argv, match):
    refused_fd(capfd, argv, match)


EXPORT_CASES = [
    (["--input", "{d}/missing.json", "-o", "{d}/x.step"], "missing.json"),
    (["--input", "{d}/ok.brep", "-o", "{d}/x.step"], "ok.brep"),  # not JSON
    (["--input", SURFACE, "-o", "{d}/x.txt"], "cannot tell the format"),
    (["--input", SURFACE, "-o", "{d}/x"], "cannot tell the format"),
    (["--input", SURFACE, "-o", "{d}/x.step", "--format", "dwg"], "--format"),
    (["--input", SURFACE, "-o", "{d}/x.step", "--units", "furlong"], "--units"),
    (["--input", SURFACE, "-o", "{d}/x.step", "--schema", "ap203"], "--schema"),
    (["--input", SURFACE, "-o", "{d}/x.brep", "--schema", "ap242"], "only STEP files have a schema"),
    (["--input", SURFACE, "-o", "{d}/x.stl", "--deflection", "0"], "--deflection"),
    (["--input", SURFACE, "-o", "{d}/x.stl", "--deflection", "-1"], "--deflection"),
    (["--input", SURFACE, "-o", "{d}/x.stl", "--deflection", "1e6"], "larger than the model"),
    (["--input", SURFACE, "-o", "{d}/x.stl", "--deflection", "abc"], "--deflection"),
    (["--input", SURFACE, "-o", "{d}/x.stl", "--deflection", "1e-400"], "--deflection"),
    (["--input", SURFACE, "-o", "{d}/x.step", "--deflection", "1/10"], "only meshes"),
    (["--input", "{d}/neg.json", "-o", "{d}/x.step", "--no-prepare"], "patch 0: the weight at point [0][1] is -1"),
    (["--input", SURFACE, "-o", "{d}/folder"], "is a folder"),
    (["--input", SURFACE, "-o", SURFACE], "never writes over its input"),
    (["--input", SURFACE, "-o", "{d}/nofolder/x.step"], "does not exist"),
    (["--input", str(EXAMPLES / "quarter-circle.json"), "-o", "{d}/x.stl"], "a curve has no triangles"),
    (["--input", str(EXAMPLES / "blend-plane-cone.json"), "-o", "{d}/x.step"], "/type"),  # a spec, not geometry
]


@pytest.mark.parametrize(("argv", "match"), EXPORT_CASES)
def test_export_mistakes(files, capfd, argv, match):
    _one_error(capfd, ["export", *[a.format(d=files) for a in argv]], match)
    assert not (files / "x.step").exists() and not (files / "x.stl").exists()


IMPORT_CASES = [
    (["--input", "{d}/missing.step", "-o", "{d}/x.json"], "no such file"),
    (["--input", SURFACE, "-o", "{d}/x.json"], "use one of .step, .stp, .iges, .igs, .brep or --format"),
    (["--input", "{d}/junk.step", "-o", "{d}/x.json"], "could not read it as a STEP file"),
    (["--input", "{d}/empty.brep", "-o", "{d}/x.json"], "could not read it as a BREP file"),
    (["--input", "{d}/ok.brep", "-o", "{d}/x.json", "--rational-tolerance", "-1"], "--rational-tolerance"),
    (["--input", "{d}/ok.brep", "-o", "{d}/x.json", "--rational-tolerance", "2"], "--rational-tolerance"),
    (["--input", "{d}/ok.brep", "-o", "{d}/x.json", "--rational-tolerance", "x"], "--rational-tolerance"),
    (["--input", "{d}/ok.brep", "-o", "{d}/x.json", "--rational-tolerance", "0", "--exact-doubles"], "not both"),
    (["--input", "{d}/ok.brep", "-o", "{d}/x.json", "--units", "cubit"], "--units"),
    (["--input", "{d}/ok.brep", "-o", "{d}/x.json", "--format", "stl"], "is not one of step, iges, brep"),
    (["--input", "{d}/ok.brep", "-o", "{d}/ok.brep"], "never writes over its input"),
    (["--input", "{d}/ok.brep", "-o", "{d}/folder"], "is a folder"),
]


@pytest.mark.parametrize(("argv", "match"), IMPORT_CASES)
def test_import_mistakes(files, capfd, argv, match):
    _one_error(capfd, ["import", *[a.format(d=files) for a in argv]], match)
    assert not (files / "x.json").exists()


MISSING_OCP = """
import sys
sys.modules["OCP"] = None  # as if the extra were not installed
import symgeom
from symgeom.cli.main import main
sys.exit(main(sys.argv[1:]))
"""


def _without_ocp(*argv):
    return subprocess.run(
        [sys.executable, "-c", MISSING_OCP, *argv], capture_output=True, text=True, timeout=120, cwd=ROOT
    )


@pytest.mark.parametrize("command", ["export", "import"])
def test_without_the_extra_the_commands_say_how_to_install_it(tmp_path, command):
    src = SURFACE if command == "export" else str(tmp_path / "x.step")
    out = tmp_path / ("x.step" if command == "export" else "x.json")
    r = _without_ocp(command, "--input", src, "-o", str(out))
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr == f'symgeom: error: {command} needs the optional CAD extra: pip install "symgeom[cad]"\n'
    assert not out.exists()


def test_without_the_extra_everything_else_works():
    r = _without_ocp("eval", "--input", SURFACE, "--at", "1/2,1/2")
    assert r.returncode == 0 and "1/2,1/2:" in r.stdout, r.stderr
    r = _without_ocp("--help")
    assert r.returncode == 0 and "export" in r.stdout and "import" in r.stdout
    # nothing outside symgeom.cad imports OCP
    probe = "import sys; sys.modules['OCP'] = None; import symgeom.cad, symgeom.cli.export, symgeom.cli.import_cad"
    assert subprocess.run([sys.executable, "-c", probe], timeout=60).returncode == 0
