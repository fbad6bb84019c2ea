"""tools/peers_table.py prints the README's table from the same comparisons as the suite, and refuses arguments."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from tests.peers import compare

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("peers_table", ROOT / "tools" / "peers_table.py")
peers_table = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(peers_table)


def test_the_table_has_a_row_per_operation_of_every_installed_peer(capsys):
    assert peers_table.main([]) == 0
    out = capsys.readouterr().out
    rows = [line for line in out.splitlines() if line.startswith("| ") and not line.startswith("| peer ")]
    installed = [op for op in compare.OPERATIONS if compare.available(op.peer)]
    assert len(rows) == len(installed)
    for op, row in zip(installed, rows):
        assert row.startswith(f"| {op.peer} | `{op.name}` |")
        assert row.rstrip(" |").endswith(op.defect) if op.defect else row.endswith("|  |")


def test_the_table_refuses_arguments(capsys):
    assert peers_table.main(["--seed", "3"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("peers_table: error: takes no arguments")
