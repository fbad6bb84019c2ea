"""The command line run in this process: output captured, refusals checked (one line, exit 2)."""

from __future__ import annotations

import contextlib
import io as _io
from pathlib import Path

from symgeom.cli.main import main

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run(argv: list[str]) -> tuple[int, str, str]:
    """``symgeom argv``: exit code, stdout, stderr."""
    out, err = _io.StringIO(), _io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(argv)
    return rc, out.getvalue(), err.getvalue()


def refused(argv: list[str], *fragments: str) -> str:
    """The command exits 2 with one line ``symgeom: error: ...`` containing every fragment; returns that line."""
    rc, _out, err = run(argv)
    assert rc == 2, err
    assert err.startswith("symgeom: error: ") and err.count("\n") == 1, err
    for f in fragments:
        assert f in err, err
    return err


def refused_fd(capfd, argv: list[str], match: str) -> None:
    """Like :func:`refused`, read from the file descriptors (``capfd``: OCCT's C++ code prints there too): exit 2,
    nothing on stdout, one line ``symgeom: error: ...`` containing ``match``."""
    capfd.readouterr()
    assert main(argv) == 2
    out, err = capfd.readouterr()
    lines = err.splitlines()
    assert out == "" and len(lines) == 1 and lines[0].startswith("symgeom: error: "), (out, err)
    assert match in lines[0], lines[0]
