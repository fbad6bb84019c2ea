"""Regenerate the CAD example shipped in examples/ (run from the repository root):

    python -m tests.cad.make_examples

examples/blend-ring.step is the whole rolling-ball blend of examples/blend-plane-cone.json (a plane and a tilted cone,
radius 1/10), prepared exactly and written by ``symgeom export`` as STEP AP214 in mm: the input of the README's
``symgeom import`` example. tests/cad/test_examples.py checks that the shipped file is what this script writes
(apart from the time stamp in the STEP header).
"""

from __future__ import annotations

import re
import sys
import tempfile
from pathlib import Path

from symgeom.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
TARGET = EXAMPLES / "blend-ring.step"


def build(target: Path = TARGET) -> Path:
    """Write the example STEP file to ``target``."""
    with tempfile.TemporaryDirectory() as d:
        ring = Path(d) / "ring.json"
        if main(["blend", "--spec", str(EXAMPLES / "blend-plane-cone.json"), "--whole", "-o", str(ring)]) != 0:
            raise SystemExit("blend --whole failed")
        if main(["export", "--input", str(ring), "-o", str(target), "--json"]) != 0:
            raise SystemExit("export failed")
    return target


def without_timestamp(text: str) -> str:
    """The STEP text without its FILE_NAME header entry (it holds the time of writing) and without the number
    OCCT appends to the product's name (it counts the STEP writes of the process)."""
    start = text.index("FILE_NAME(")
    end = text.index(";", start)
    return re.sub(r"'symgeom export \d+'", "'symgeom export'", text[:start] + text[end + 1 :])


if __name__ == "__main__":  # pragma: no cover
    print(build(Path(sys.argv[1]) if len(sys.argv) > 1 else TARGET), file=sys.stderr)
