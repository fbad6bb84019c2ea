"""No code-executing parser anywhere in the package: user text is read by symgeom.exact.grammar only.

The scan walks the syntax tree of every module of ``symgeom`` and ``derivations`` and fails on a call of
``sympify``, ``parse_expr``, ``eval``, ``exec``, ``compile``, ``__import__``, ``literal_eval`` or
``sympy.S(...)``, and on any import from ``sympy.parsing``. The allow-list is empty: even the numpy backend
imports the module it has generated from its file, as a user would.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SINKS = {"sympify", "parse_expr", "eval", "exec", "compile", "__import__", "literal_eval", "S"}
ALLOWED: set[tuple[str, str]] = set()


def _modules() -> list[Path]:
    return sorted([*(ROOT / "symgeom").rglob("*.py"), *(ROOT / "derivations").rglob("*.py")])


def _sinks(path: Path, root: Path = ROOT) -> list[tuple[str, int, str]]:
    tree = ast.parse(path.read_text(), str(path))
    rel = path.relative_to(root).as_posix()
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            f = node.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else None
            if name == "compile" and isinstance(f, ast.Attribute):
                continue  # re.compile and friends
            if name == "S" and not isinstance(f, ast.Attribute):
                continue
            if name in SINKS and (rel, name) not in ALLOWED:
                found.append((rel, node.lineno, name))
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("sympy.parsing"):
            found.append((rel, node.lineno, node.module))
        elif isinstance(node, ast.ImportFrom) and node.module == "sympy":
            for a in node.names:
                if a.name in ("sympify", "S", "parse_expr"):
                    found.append((rel, node.lineno, f"from sympy import {a.name}"))
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("sympy.parsing"):
                    found.append((rel, node.lineno, a.name))
    return found


def test_no_code_executing_parser_in_the_package():
    found = [s for p in _modules() for s in _sinks(p)]
    assert not found, "code-executing parsers reach the package (use symgeom.exact.grammar): " + ", ".join(
        f"{p}:{n} {what}" for p, n, what in found
    )


def test_the_scan_finds_a_sink(tmp_path):
    """The scanner itself can fail: a planted sink is found."""
    bad = tmp_path / "bad.py"
    bad.write_text("import sympy\nx = sympy.sympify(input())\ny = eval('1')\nfrom sympy.parsing import sympy_parser\n")
    names = sorted(w for _, _, w in _sinks(bad, tmp_path))
    assert names == ["eval", "sympify", "sympy.parsing"]


@pytest.mark.parametrize(
    "text",
    [
        "__import__('os').system('touch /tmp/symgeom-pwned')",
        "1/3 + __import__('os').getcwd()",
        "().__class__.__bases__[0]",
        "lambda: 0",
        "exec('1')",
        "Symbol('x')",
        "x.__class__",
        "Integer(1)",
        "S(1)",
        "N(pi)",
    ],
)
def test_code_payloads_are_refused_by_the_grammar(text):
    from symgeom.errors import InputError
    from symgeom.exact import exact

    with pytest.raises(InputError):
        exact(text)
