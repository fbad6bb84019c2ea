"""The README's errata tables agree with the erratum records: every row names errata of the registry
(:mod:`symgeom.verify.registry`), its ``kind`` column is the records' ``kind`` (thesis, extraction, notation), its
``decided by`` column starts with the records' method; every erratum of the registry is in a table; and the
sentence of "Published results and their verdicts" counting the kinds gives the registry's counts.

The records that can return an :class:`~symgeom.verify.record.Erratum` are found in the derivation modules' source
(a ``@result`` function whose body calls ``Erratum``; a call outside such a function fails the test) and run.
"""

from __future__ import annotations

import ast
import inspect
import re
import textwrap
from collections import Counter
from pathlib import Path

import pytest

from symgeom.verify import load_all, run_record

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")
KINDS = ("thesis", "extraction", "notation")
COUNT_SENTENCE = re.compile(
    r"Of the (\d+) errata, (\d+) are `thesis`, (\d+) `extraction` and (\d+) `notation`", flags=re.S
)


def _calls_erratum(node: ast.AST) -> list[ast.Call]:
    return [n for n in ast.walk(node) if isinstance(n, ast.Call) and getattr(n.func, "id", None) == "Erratum"]


def erratum_candidates(registry: dict) -> set[str]:
    """The ids of the records whose derivation calls ``Erratum`` (from its source); every ``Erratum`` call in
    ``derivations/*.py`` must sit in a ``@result`` function, so that no record returns one built elsewhere."""
    for path in sorted((ROOT / "derivations").glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        inside = {
            id(c)
            for fn in ast.walk(tree)
            if isinstance(fn, ast.FunctionDef)
            and any(isinstance(d, ast.Call) and getattr(d.func, "id", None) == "result" for d in fn.decorator_list)
            for c in _calls_erratum(fn)
        }
        stray = [c.lineno for c in _calls_erratum(tree) if id(c) not in inside]
        assert not stray, f"{path.name}: Erratum built outside a @result function (lines {stray})"
    return {
        rid
        for rid, rec in registry.items()
        if _calls_erratum(ast.parse(textwrap.dedent(inspect.getsource(rec.derive))))
    }


def split_row(row: str) -> list[str]:
    """The cells of a Markdown table row: split at ``|`` outside code spans and not escaped as ``\\|``."""
    cells, cur, code, prev = [], "", False, ""
    for ch in row.strip()[1:]:
        if ch == "`":
            code = not code
        if ch == "|" and not code and prev != "\\":
            cells.append(cur.strip())
            cur = ""
        else:
            cur += ch
        prev = ch
    return cells


def readme_errata_rows(text: str) -> list[dict]:
    """The rows of every Markdown table whose header starts with ``| id |`` and has a ``corrected`` column: the
    ids of the first cell (`` `paper.x` ``, and `` `.y` `` for ``paper.y``), and the cells by header name."""
    rows: list[dict] = []
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if not line.startswith("| id |"):
            continue
        header = split_row(line)
        if "corrected" not in header:
            continue
        for row in lines[i + 2 :]:
            if not row.startswith("|"):
                break
            parts = split_row(row)
            ids, paper = [], None
            for code in re.findall(r"`([^`]+)`", parts[0]):
                if code.startswith(".") and paper:
                    code = paper + code
                paper = code.split(".", 1)[0]
                ids.append(code)
            rows.append({"line": row, "ids": ids, **dict(zip(header, parts))})
    return rows


@pytest.fixture(scope="module")
def errata() -> dict:
    """id -> (kind, method) of every record that returns an erratum."""
    reg = load_all()
    out = {}
    for rid in sorted(erratum_candidates(reg)):
        o = run_record(reg[rid])
        assert o.status in ("proved", "erratum"), f"{rid}: {o.error}"
        if o.status == "erratum":
            out[rid] = (o.verdict.kind, o.method)
    return out


def test_the_parser_reads_the_tables():
    rows = readme_errata_rows(README)
    assert len(rows) >= 40
    assert {"`dahl2014.alg2.13`, `.alg3.8`"} <= {r["id"] for r in rows}
    row = next(r for r in rows if "dahl2014.alg3.8" in r["ids"])
    assert row["ids"] == ["dahl2014.alg2.13", "dahl2014.alg3.8"]


def test_every_table_has_kind_and_decided_by_columns():
    rows = readme_errata_rows(README)
    missing = [r["line"][:60] for r in rows if "kind" not in r or "decided by" not in r]
    assert not missing, missing


def test_rows_agree_with_the_records(errata):
    for r in readme_errata_rows(README):
        assert r["ids"], r["line"]
        for rid in r["ids"]:
            assert rid in errata, f"{rid} is in a README errata table but its record is not an erratum"
            kind, method = errata[rid]
            assert r["kind"] == kind, f"{rid}: README kind {r['kind']!r}, record kind {kind!r}"
            assert r["decided by"].split(":", 1)[0].strip("` ") == method, f"{rid}: method {method}"


def test_every_erratum_is_in_a_table(errata):
    shown = Counter(rid for r in readme_errata_rows(README) for rid in r["ids"])
    missing = sorted(set(errata) - set(shown))
    assert not missing, f"errata missing from the README tables: {missing}"
    assert all(n == 1 for n in shown.values()), [rid for rid, n in shown.items() if n > 1]


def test_the_counts_sentence(errata):
    section = README.split("## Published results and their verdicts", 1)[1].split("\n## ", 1)[0]
    m = COUNT_SENTENCE.search(section)
    assert m, "the sentence counting the errata by kind is missing"
    total, *by_kind = (int(x) for x in m.groups())
    counts = Counter(kind for kind, _method in errata.values())
    assert set(counts) <= set(KINDS)
    want = (len(errata), *(counts[k] for k in KINDS))
    assert (total, *by_kind) == want, (
        "the README should say: Of the {} errata, {} are `thesis`, {} `extraction` and {} `notation`".format(*want)
    )
