"""Progress bars (``symgeom.cli.progress``): on a terminal only, never in a pipe or a file, off with ``--quiet``,
forced with ``--progress``; cleared before the one-line error of the error contract."""

from __future__ import annotations

import argparse
import fcntl
import io
import json
import os
import struct
import subprocess
import sys
import termios
import textwrap
from pathlib import Path

import pytest

from symgeom.cli.main import main
from symgeom.cli.march import _MarchProgress
from symgeom.cli.progress import Progress, wanted

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
RECORD = "elber1992.eq2.13"


def render(raw: str) -> list[str]:
    """The lines a terminal shows for ``raw``: each carriage return moves back to the start of the line, where the
    following text overwrites what was there (``\\r\\n`` of the terminal driver is a plain line break)."""
    out = []
    for line in raw.replace("\r\n", "\n").split("\n"):
        shown = ""
        for seg in line.split("\r"):
            shown = seg + shown[len(seg) :]
        out.append(shown.rstrip())
    while out and not out[-1]:
        out.pop()
    return out


def on_terminal(argv: list[str], code: str | None = None, timeout: float = 300) -> tuple[int, str, str]:
    """Run ``symgeom ARGV`` (or the Python ``code``) with stderr on a pseudo-terminal of 100 columns and stdout on a
    pipe; returns the exit status, stdout and everything written to the terminal."""
    master, slave = os.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 30, 100, 0, 0))
    cmd = [sys.executable, "-c", code] if code is not None else [sys.executable, "-m", "symgeom", *argv]
    env = {k: v for k, v in os.environ.items() if k != "SYMGEOM_DEBUG"}
    proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=slave, cwd=ROOT, env=env)
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not data:
            break
        chunks.append(data)
    os.close(master)
    out, _ = proc.communicate(timeout=timeout)
    return proc.returncode, out.decode(), b"".join(chunks).decode("utf-8", "replace")


def piped(argv: list[str], **kw) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "symgeom", *argv], capture_output=True, text=True, cwd=ROOT, timeout=300, **kw
    )


class FakeTerminal(io.StringIO):
    def isatty(self) -> bool:
        return True


# -- when a bar shows --------------------------------------------------------------------------------------


def test_wanted_follows_the_terminal_and_the_options():
    tty, pipe = FakeTerminal(), io.StringIO()
    assert wanted(argparse.Namespace(), tty) and not wanted(argparse.Namespace(), pipe)
    assert not wanted(argparse.Namespace(quiet=True), tty)
    assert wanted(argparse.Namespace(progress=True), pipe)
    assert not wanted(None, pipe) and wanted(None, tty)


def test_a_bar_that_is_off_writes_nothing_and_write_still_prints(capsys):
    err = io.StringIO()
    with Progress(argparse.Namespace(), total=2, desc="x", file=err) as bar:
        bar.note("now")
        bar.update()
        bar.write("row")
        bar.to(2)
    assert err.getvalue() == "" and not bar.enabled
    assert capsys.readouterr().out == "row\n"


@pytest.fixture
def every_step(monkeypatch):
    """Draw every step (the bar redraws at most every 0.1 s otherwise)."""
    monkeypatch.setattr(Progress, "MIN_INTERVAL", 0)


def test_the_bar_counts_and_is_cleared_at_the_end(capsys, every_step):
    err = io.StringIO()
    with Progress(argparse.Namespace(progress=True), total=4, desc="work", unit="things", file=err) as bar:
        for _ in bar.iter(range(3)):
            pass
        bar.to(4)
        bar.to(2)  # never backwards
        bar.write("a row")
    raw = err.getvalue()
    assert "work:" in raw and "4/4 things" in raw and "2/4" not in raw.split("4/4")[-1]
    assert render(raw) == []  # cleared: the terminal shows nothing of it afterwards
    assert capsys.readouterr().out == "a row\n"  # the row on stdout, not on the bar's stream


def test_the_bar_is_cleared_when_the_work_raises(every_step):
    err = io.StringIO()
    with pytest.raises(ZeroDivisionError), Progress(argparse.Namespace(progress=True), total=5, file=err) as bar:
        bar.update()
        1 / 0  # noqa: B018
    assert "1/5" in err.getvalue() and render(err.getvalue()) == []


def test_march_progress_adds_up_the_branches(every_step):
    err = io.StringIO()
    with Progress(argparse.Namespace(progress=True), desc="marching", unit="points", file=err) as bar:
        cb = _MarchProgress(bar)
        for k in range(1, 6):
            cb(k, 0.5 * k)
        for k in range(1, 4):  # a second branch starts again from 1
            cb(k, 0.25 * k)
        raw = err.getvalue()
    assert "marching [8 points" in raw and "arc length 0.75" in raw


# -- in process: a terminal stands in for stderr ----------------------------------------------------------


@pytest.mark.parametrize("before", [True, False])
def test_verify_draws_on_a_terminal_and_not_with_quiet(monkeypatch, capsys, before):
    tty = FakeTerminal()
    monkeypatch.setattr(sys, "stderr", tty)
    assert main(["verify", RECORD]) == 0
    raw = tty.getvalue()
    assert "verify:" in raw and "1/1 results" in raw and RECORD in raw and render(raw) == []
    out = capsys.readouterr().out
    assert RECORD in out and "\r" not in out and "results:" not in out.splitlines()[0]

    quiet = FakeTerminal()
    monkeypatch.setattr(sys, "stderr", quiet)
    assert main(["--quiet", "verify", RECORD] if before else ["verify", "-q", RECORD]) == 0
    assert quiet.getvalue() == ""
    again = capsys.readouterr().out.splitlines()
    assert again[0] == out.splitlines()[0] and again[1][:60] == out.splitlines()[1][:60]  # the same rows


def test_quiet_and_progress_exclude_each_other(capsys):
    assert main(["--quiet", "--progress", "verify", RECORD]) == 2
    assert main(["--quiet", "verify", "--progress", RECORD]) == 2
    err = capsys.readouterr()
    lines = err.err.splitlines()
    assert len(lines) == 2 and all(x.startswith("symgeom: error:") for x in lines)
    assert "--quiet" in lines[1] and "--progress" in lines[1] and err.out == ""


def test_bench_reports_every_timed_run(monkeypatch, capsys):
    from symgeom.bench import harness

    tty = FakeTerminal()
    monkeypatch.setattr(sys, "stderr", tty)
    assert main(["bench", "derivative", "--repeat", "2", "--json"]) == 0
    raw = tty.getvalue()
    assert "bench:" in raw and "1/1 cases" in raw and render(raw) == []
    assert "derivative: symgeom BezierSurface.derivative('u')" in raw
    assert json.loads(capsys.readouterr().out)["cases"][0]["case"] == "derivative"
    assert harness._PROGRESS.get() is None  # the callback does not outlive the run


# -- real terminals, pipes and files ------------------------------------------------------------------------


def test_verify_on_a_pseudo_terminal():
    rc, out, term = on_terminal(["verify", RECORD, "elber1992.eq2.1"])
    assert rc == 0, term
    assert "verify:" in term and "results" in term and "2/2" in term
    assert render(term) == []  # the bar is gone when the command ends
    assert RECORD in out and "2 results:" in out and "verify:" not in out


def test_march_on_a_pseudo_terminal():
    rc, out, term = on_terminal(["march", "--spec", str(EXAMPLES / "march-plane-cone.json"), "--no-surface"])
    assert rc == 0, term
    assert "marching [" in term and " points" in term and "arc length" in term and render(term) == []
    assert "marching [" not in out


def test_quiet_on_a_pseudo_terminal():
    rc, out, term = on_terminal(["--quiet", "verify", RECORD])
    assert rc == 0 and term == "" and RECORD in out
    rc, out, term = on_terminal(["march", "-q", "--spec", str(EXAMPLES / "march-plane-cone.json"), "--no-surface"])
    assert rc == 0 and term == "" and "closed" in out


def test_no_bar_when_stderr_is_a_file_or_a_pipe(tmp_path):
    with open(tmp_path / "err.txt", "w") as err:
        r = subprocess.run(
            [sys.executable, "-m", "symgeom", "verify", RECORD], stdout=subprocess.PIPE, stderr=err, cwd=ROOT
        )
    assert r.returncode == 0 and (tmp_path / "err.txt").read_text() == ""
    r = piped(["bench", "derivative", "--repeat", "1"])
    assert r.returncode == 0 and r.stderr == "" and "== derivative" in r.stdout


def test_progress_forces_the_bar_into_a_pipe():
    r = piped(["--progress", "verify", RECORD, "--json"])
    assert r.returncode == 0 and "verify:" in r.stderr and "1/1 results" in r.stderr
    assert json.loads(r.stdout)[0]["id"] == RECORD  # stdout is still clean JSON


BOOM = textwrap.dedent(
    """
    import sys
    import time
    from symgeom.bench.harness import case, time_call
    from symgeom.errors import InputError
    from symgeom.cli.main import main

    @case("boom")
    def boom(repeat):
        time_call("a first timing", lambda: time.sleep(0.15), 3)  # longer than the bar's 0.1 s redraw interval
        raise InputError("the case failed on purpose")

    sys.exit(main(sys.argv[1:]))
    """
)


@pytest.mark.parametrize("argv", [["bench", "boom"], ["bench", "--json", "boom"]])
def test_the_error_line_is_last_on_the_terminal(argv):
    rc, out, term = on_terminal([], code=BOOM.replace("sys.argv[1:]", repr(argv)))
    assert rc == 2 and out == "", term
    assert "bench:" in term and "a first timing" in term  # the bar was drawn ...
    assert render(term) == ["symgeom: error: the case failed on purpose"]  # ... and cleared before the error
    assert term.replace("\r\n", "\n").endswith("symgeom: error: the case failed on purpose\n")


def test_the_error_line_is_last_when_a_march_fails_with_the_bar_on(tmp_path):
    spec = json.loads((EXAMPLES / "march-plane-cone.json").read_text())
    spec["radius"] = "100"  # far larger than the cone allows: the march stops with a reason
    path = tmp_path / "big.json"
    path.write_text(json.dumps(spec))
    rc, out, term = on_terminal(["march", "--spec", str(path), "--no-surface"])
    lines = render(term)
    assert rc == 2 and out == "", term
    assert len(lines) == 1 and lines[0].startswith("symgeom: error: ")


def test_oracle_and_codegen_show_progress_when_asked(tmp_path):
    """``--progress`` draws the bar on stderr for oracle (points) and codegen (stages); the outputs are unchanged."""
    import subprocess
    import sys

    ex = Path(__file__).resolve().parent.parent / "examples"
    run = [sys.executable, "-m", "symgeom"]
    r = subprocess.run(
        [*run, "oracle", "--input", str(ex / "surface-set.json"), "--points", "3", "--progress"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert r.returncode == 0 and "oracle" in r.stderr and "point" in r.stderr
    assert json.loads(r.stdout)["type"] == "surface-set"
    r = subprocess.run(
        [
            *run,
            "codegen",
            "--target",
            "numpy",
            "--input",
            str(ex / "surface.json"),
            "--name",
            "kk",
            "-o",
            "out",
            "--points",
            "8",
            "--time-points",
            "0",
            "--progress",
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert r.returncode == 0 and "codegen" in r.stderr and "proving" in r.stderr  # notes redraw at most every 0.1 s
    quiet = subprocess.run(
        [*run, "oracle", "--input", str(ex / "surface.json"), "--points", "2"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert quiet.returncode == 0 and quiet.stderr == ""
