"""Execute notebooks in place and record the hash of their code cells, so that the committed outputs (pictures
included) are known to come from the committed code (``tests/test_notebooks.py`` checks the hash).

    .venv/bin/python tools/refresh_notebooks.py                   # every notebook under notebooks/
    .venv/bin/python tools/refresh_notebooks.py notebooks/x.ipynb  # some of them
"""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]


def code_hash(nb: nbformat.NotebookNode) -> str:
    """sha256 of the code cells' sources, in order (outputs, timings and metadata do not count)."""
    h = hashlib.sha256()
    for c in nb.cells:
        if c.cell_type == "code":
            h.update(c.source.encode("utf-8") + b"\x00")
    return h.hexdigest()


def refresh(path: Path) -> None:
    """Run the notebook top to bottom in its folder, store the outputs and the code hash."""
    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=900, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}).execute()
    nb.metadata.setdefault("symgeom", {})["code_sha256"] = code_hash(nb)
    nbformat.write(nb, path)


if __name__ == "__main__":
    paths = [Path(p) for p in sys.argv[1:]] or sorted((ROOT / "notebooks").glob("*.ipynb"))
    for p in paths:
        print(f"executing {p}", flush=True)
        refresh(p)
