"""The CAD example shipped in examples/ is reproducible, small, and reads back as the exact ring of patches."""

from __future__ import annotations

import json

from symgeom import io
from symgeom.cli.main import main
from symgeom.patchset import SurfaceSet

from .make_examples import TARGET, build, without_timestamp


def test_shipped_step_example_is_what_the_script_writes(tmp_path, capsys):
    assert TARGET.stat().st_size < 100_000
    fresh = build(tmp_path / "ring.step")
    capsys.readouterr()
    assert without_timestamp(fresh.read_text()) == without_timestamp(TARGET.read_text())


def test_import_of_the_shipped_example(tmp_path, capsys):
    out = tmp_path / "ring.json"
    assert main(["import", "--input", str(TARGET), "-o", str(out), "--json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["faces"] == 4 and rep["face_types"] == {"bspline": 4} and rep["max_perturbation"] <= 1e-12
    back = io.load(out)
    assert isinstance(back, SurfaceSet) and len(back.patches) == 4
    assert all(p.rational and p.degree == (4, 2) for p in back.patches)
    # the shared sides come back as seams where the boundary rows read are exactly the same curve: all but the
    # one that closes the ring (its weights are proportional, not equal; see equalize_seam_weights)
    assert rep["shared_sides"] == 4 and rep["exact_seams"] == 3 and len(back.seams) == 3
    back.check_seams()
