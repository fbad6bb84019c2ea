"""The layers of ARCHITECTURE.md hold in the code: imports flow down only, with no cycle anywhere.

``lint-imports`` checks the contract of ``pyproject.toml`` (function-local imports count); the tests below also
check, with the same import graph (grimp), that no two modules import each other through any chain, and that
both checks can fail (a planted upward import and a planted cycle are caught).
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import grimp
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _contract() -> dict:
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())
    (contract,) = [c for c in data["tool"]["importlinter"]["contracts"] if c["type"] == "layers"]
    return contract


def _layers() -> list[grimp.Layer]:
    out = []
    for raw in _contract()["layers"]:
        names = [n.strip() for n in raw.split("|")]
        out.append(grimp.Layer(*names, independent=True))
    return out


@pytest.fixture(scope="module")
def graph() -> grimp.ImportGraph:
    return grimp.build_graph("symgeom")


def _cycles(g: grimp.ImportGraph) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iterative)."""
    mods = sorted(g.modules)
    edges = {m: sorted(g.find_modules_directly_imported_by(m)) for m in mods}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out = []
    counter = 0
    for root in mods:
        if root in index:
            continue
        work = [(root, 0)]
        while work:
            v, i = work.pop()
            if i == 0:
                index[v] = low[v] = counter
                counter += 1
                stack.append(v)
                on.add(v)
            if i < len(edges[v]):
                work.append((v, i + 1))
                w = edges[v][i]
                if w not in index:
                    work.append((w, 0))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            for w in edges[v]:
                if w in on:
                    low[v] = min(low[v], low[w])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))
    return out


def test_lint_imports_keeps_the_contract():
    exe = shutil.which("lint-imports", path=str(Path(sys.executable).parent)) or shutil.which("lint-imports")
    assert exe, "import-linter is part of the test extra"
    r = subprocess.run([exe], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-2000:]
    assert "0 broken" in r.stdout


def test_every_package_has_a_layer(graph):
    listed = {n.strip() for raw in _contract()["layers"] for n in raw.split("|")}
    children = {m.split(".")[1] for m in graph.modules if m.count(".") >= 1}
    assert children <= listed, f"packages without a layer in pyproject.toml: {sorted(children - listed)}"


def test_no_upward_import(graph):
    assert not graph.find_illegal_dependencies_for_layers(layers=_layers(), containers={"symgeom"})


def test_no_import_cycle_between_modules(graph):
    assert _cycles(graph) == []


def test_the_checks_can_fail():
    g = grimp.build_graph("symgeom")
    g.add_import(importer="symgeom.exact.field", imported="symgeom.cli.main")
    assert g.find_illegal_dependencies_for_layers(layers=_layers(), containers={"symgeom"})
    g.remove_import(importer="symgeom.exact.field", imported="symgeom.cli.main")
    g.add_import(importer="symgeom.exact.coerce", imported="symgeom.exact.field")
    assert {"symgeom.exact.coerce", "symgeom.exact.field"} <= set(max(_cycles(g), key=len))


def _private_imports(root: Path) -> list[str]:
    """``from symgeom.P... import _name`` in a module of another package (private names stay home)."""
    import ast

    out = []
    for path in sorted((root / "symgeom").rglob("*.py")):
        parts = path.relative_to(root).with_suffix("").parts
        home = parts[1] if len(parts) > 2 else None
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("symgeom."):
                pkg = node.module.split(".")[1]
                for a in node.names:
                    if a.name.startswith("_") and pkg != home:
                        out.append(f"{path.relative_to(root)}: {node.module}.{a.name}")
    return out


def test_no_package_imports_another_packages_private_names(tmp_path):
    assert _private_imports(ROOT) == []
    (tmp_path / "symgeom" / "cli").mkdir(parents=True)
    (tmp_path / "symgeom" / "cli" / "x.py").write_text("from symgeom.exact.field import _PLAIN_RATIONAL\n")
    assert _private_imports(tmp_path) == ["symgeom/cli/x.py: symgeom.exact.field._PLAIN_RATIONAL"]
