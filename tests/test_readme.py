"""The README works as pasted: every command in its bash blocks (the two set-up commands aside) runs in a fresh
copy of the repository with exit 0, within three minutes, and every verb of ``symgeom --help`` is shown by one.

Each bash block runs in its own copy, its lines one after another (a block may use what an earlier line wrote);
the blocks run in parallel under xdist.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")
SECONDS = 180
SKIP_MARKERS = ("<!-- main-command -->", "<!-- test-command -->")
IGNORE = shutil.ignore_patterns(".git", ".venv", "__pycache__", ".hypothesis", ".pytest_cache", "*.egg-info", "build")


def bash_blocks(text: str) -> list[list[str]]:
    """The bash blocks of a Markdown text as lists of command lines (blank and comment-only lines dropped; a line
    ending in a backslash continues on the next), except the blocks right after a set-up marker."""
    blocks, lines, inside, skip, prev = [], [], False, False, ""
    for line in text.splitlines():
        if not inside and line.strip() == "```bash":
            inside, lines, skip = True, [], prev.strip() in SKIP_MARKERS
        elif inside and line.strip() == "```":
            inside = False
            if not skip and lines:
                blocks.append(lines)
        elif inside:
            if lines and lines[-1].endswith("\\"):
                lines[-1] = lines[-1][:-1] + " " + line.strip()
            elif line.strip() and not line.strip().startswith("#"):
                lines.append(line)
        if line.strip():
            prev = line
    return blocks


BLOCKS = bash_blocks(README)


def test_the_readme_has_commands():
    assert len(BLOCKS) >= 10


def test_every_verb_is_shown():
    """Every verb that ``symgeom --help`` lists appears in a README command (as ``symgeom VERB``)."""
    out = subprocess.run([sys.executable, "-m", "symgeom", "--help"], capture_output=True, text=True, check=True)
    listed = out.stdout.split("positional arguments:", 1)[1].split("options:", 1)[0]
    verbs = set(re.findall(r"^    ([a-z][a-z-]*)(?:\s|$)", listed, flags=re.M))
    assert {"verify", "blend", "export"} <= verbs, listed
    shown = {m.group(1) for b in BLOCKS for line in b for m in re.finditer(r"symgeom (?:--limit \S+ )?([a-z-]+)", line)}
    assert verbs <= shown, f"no README command for {sorted(verbs - shown)}"


@pytest.mark.parametrize("block", BLOCKS, ids=[b[0][:60] for b in BLOCKS])
def test_readme_block_runs_as_pasted(block, tmp_path):
    copy = tmp_path / "repo"
    shutil.copytree(ROOT, copy, ignore=IGNORE, symlinks=True)
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    env.pop("SYMGEOM_LIMITS", None)
    for line in block:
        try:
            r = subprocess.run(["bash", "-c", line], cwd=copy, env=env, capture_output=True, text=True, timeout=SECONDS)
        except subprocess.TimeoutExpired:
            pytest.fail(f"took more than {SECONDS} s: {line}")
        assert r.returncode == 0, f"exit {r.returncode}: {line}\n{r.stderr[-2000:]}"
