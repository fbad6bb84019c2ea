"""Every notebook under notebooks/ runs top to bottom without error, is committed with its pictures, made by the
committed code (the code-cell hash that ``tools/refresh_notebooks.py`` stores), and draws 3-D plots to scale."""

import importlib.util
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
_spec = importlib.util.spec_from_file_location("refresh_notebooks", ROOT / "tools" / "refresh_notebooks.py")
refresh_notebooks = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(refresh_notebooks)


@pytest.mark.notebook
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_executes(path):
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.output_type == "error"]
    assert not errors


def test_there_are_notebooks():
    assert NOTEBOOKS


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_is_committed_with_its_pictures(path):
    """A reader sees the pictures without running anything: the committed outputs hold at least one image."""
    nb = nbformat.read(path, as_version=4)
    images = [
        o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if "image/png" in o.get("data", {})
    ]
    assert images, f"{path.name} is committed without pictures: execute it and commit it with its outputs"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_outputs_come_from_its_code(path):
    """The committed outputs were made by the committed code cells (hash stored when the notebook was run)."""
    nb = nbformat.read(path, as_version=4)
    stored = nb.metadata.get("symgeom", {}).get("code_sha256")
    assert stored == refresh_notebooks.code_hash(nb), (
        f"{path.name}: its code changed since its outputs were made; run .venv/bin/python tools/refresh_notebooks.py "
        f"notebooks/{path.name} and commit it"
    )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_3d_plots_are_to_scale(path):
    """Every cell that draws a 3-D plot gives its axes equal scale (``equal_3d()``), so circles look round."""
    nb = nbformat.read(path, as_version=4)
    bad = [
        i
        for i, c in enumerate(nb.cells)
        if c.cell_type == "code" and 'projection="3d"' in c.source and "equal_3d()" not in c.source
    ]
    assert not bad, f"{path.name}: cells {bad} draw 3-D plots without equal_3d()"
