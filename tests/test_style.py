"""The code base is ruff clean (lint rules in pyproject.toml), and the exact layers hold no float literals."""

import ast
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _ruff() -> list[str] | None:
    exe = shutil.which("ruff") or str(Path(sys.executable).parent / "ruff")
    return [exe] if Path(exe).exists() else None


@pytest.mark.skipif(_ruff() is None, reason="ruff is not installed")
def test_ruff_clean():
    paths = ["symgeom", "derivations", "tests", "notebooks", "tools"]
    r = subprocess.run([*_ruff(), "check", *paths], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:]
    r = subprocess.run([*_ruff(), "format", "--check", *paths], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:]


def test_no_float_literals_in_exact_layers():
    offenders = []
    for sub in ("exact", "bezier/form.py", "bezier/monomial.py", "bspline/blossom.py", "bspline/knots.py"):
        base = ROOT / "symgeom" / sub
        files = [base] if base.is_file() else sorted(base.glob("*.py"))
        for f in files:
            if f.name == "doubles.py":  # the one module whose job is to make doubles (the nearest one, exactly)
                continue
            for node in ast.walk(ast.parse(f.read_text())):
                if isinstance(node, ast.Constant) and isinstance(node.value, float):
                    offenders.append(f"{f.relative_to(ROOT)}:{node.lineno}")
    assert not offenders, offenders


def test_no_links_outside_the_repository():
    """A user of the package has only the repository: no README, doc or docstring points into ``../shared``."""
    files = [ROOT / "README.md", ROOT / "ARCHITECTURE.md", *sorted((ROOT / "symgeom").rglob("*.py"))]
    files += sorted((ROOT / "docs").rglob("*.md")) if (ROOT / "docs").exists() else []
    bad = [str(f.relative_to(ROOT)) for f in files if "../shared" in f.read_text(encoding="utf-8")]
    assert not bad, bad
