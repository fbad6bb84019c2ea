"""Progress bars for long work (``verify``, ``bench``, ``march``): one shared helper around ``tqdm``, on stderr.

When a bar shows: stderr is a terminal and ``--quiet`` (``-q``) is not given, or ``--progress`` forces it (for a
log file, say). Otherwise nothing at all is written to stderr, so pipes, files and tests see the same output as
without a bar. Both options go before the verb (``symgeom --quiet verify``) or after the verbs that show progress
(``symgeom verify -q``); they exclude each other. The bar is cleared when the work ends or raises, before anything
else is printed, so on an error the last line on stderr is still the one line ``symgeom: error: ...``.

Use it as a context manager: ``update`` (or ``to`` with an absolute count) moves the bar, ``note`` says what runs
now, ``write`` prints a result line on stdout above the bar (a plain ``print`` when the bar is off)::

    with Progress(args, total=len(records), desc="verify", unit="results") as bar:
        for rec in records:
            bar.note(rec.id)
            ...
            bar.write(row)
            bar.update()

>>> import argparse, io
>>> err = io.StringIO()
>>> with Progress(argparse.Namespace(progress=True), total=3, desc="demo", unit="step", file=err) as bar:
...     for k in bar.iter(range(3)):
...         bar.note(f"step {k}")
>>> bar.enabled, err.getvalue().startswith("\\rdemo:   0%|")
(True, True)
>>> with Progress(argparse.Namespace(quiet=True), total=3, file=err) as bar:  # off: writes nothing
...     bar.enabled
False
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Iterable, Iterator
from typing import IO, Any, TypeVar

from symgeom.errors import InputError

T = TypeVar("T")

QUIET_HELP = "no progress bar on stderr (results and errors still print)"
PROGRESS_HELP = "show the progress bar on stderr even when it is not a terminal"


def add_options(parser: argparse.ArgumentParser, *, top: bool = False) -> None:
    """Add ``--quiet``/``-q`` and ``--progress`` to ``parser``. On the top-level parser (``top=True``) they default
    to False; on a verb's parser they default to nothing at all (``argparse.SUPPRESS``), so a verb's parser never
    overwrites what was given before the verb."""
    default = False if top else argparse.SUPPRESS
    g = parser.add_mutually_exclusive_group()
    g.add_argument("--quiet", "-q", action="store_true", default=default, help=QUIET_HELP)
    g.add_argument("--progress", action="store_true", default=default, help=PROGRESS_HELP)


def wanted(args: Any = None, stream: IO[str] | None = None) -> bool:
    """Whether to draw a bar on ``stream`` (default ``sys.stderr``) for the options in ``args`` (an argparse
    namespace or None): ``--progress`` forces it, ``--quiet`` turns it off, else only on a terminal.

    >>> import argparse, io
    >>> wanted(argparse.Namespace(), io.StringIO()), wanted(argparse.Namespace(progress=True), io.StringIO())
    (False, True)
    """
    quiet = bool(getattr(args, "quiet", False))
    forced = bool(getattr(args, "progress", False))
    if quiet and forced:
        raise InputError("--quiet and --progress exclude each other")
    if forced:
        return True
    if quiet:
        return False
    stream = sys.stderr if stream is None else stream
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError, OSError):  # no isatty, or a closed stream
        return False


class Progress:
    """A progress bar on stderr (``file``), drawn only if :func:`wanted`; a context manager that clears the bar on
    exit, also when the work raises. ``total`` None: a counter without a bar (unknown amount of work)."""

    MIN_INTERVAL = 0.1

    def __init__(
        self,
        args: Any = None,
        *,
        total: int | None = None,
        desc: str = "",
        unit: str = "it",
        file: IO[str] | None = None,
    ):
        self.file = sys.stderr if file is None else file
        self.enabled = wanted(args, self.file)
        self._bar: Any = None
        self._count = 0
        self._shown = 0.0
        if self.enabled:
            from tqdm import tqdm

            known = "{desc}: {percentage:3.0f}%|{bar}| {n_fmt}/{total_fmt}{unit} [{elapsed}<{remaining}{postfix}]"
            unknown = "{desc} [{n_fmt}{unit}, {elapsed}, {rate_fmt}{postfix}]"
            self._bar = tqdm(
                total=total,
                desc=desc,
                unit=f" {unit}",
                file=self.file,
                leave=False,
                dynamic_ncols=True,
                mininterval=self.MIN_INTERVAL,
                bar_format=known if total is not None else unknown,
            )

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def update(self, n: int = 1) -> None:
        """Advance the bar by ``n``."""
        self._count += n
        if self._bar is not None:
            self._bar.update(n)

    def to(self, count: int) -> None:
        """Move the bar to the absolute ``count`` (never backwards)."""
        if count > self._count:
            self.update(count - self._count)

    def note(self, text: str) -> None:
        """Say what runs now, after the counts (cut to fit the terminal; redrawn at most every 0.1 s)."""
        if self._bar is not None:
            now = time.monotonic()
            self._bar.set_postfix_str(text, refresh=now - self._shown >= self.MIN_INTERVAL)
            if now - self._shown >= self.MIN_INTERVAL:
                self._shown = now

    def write(self, line: str = "", file: IO[str] | None = None) -> None:
        """Print ``line`` (default on stdout, flushed) without breaking the bar: it is cleared, the line printed, the
        bar drawn again below it."""
        out = sys.stdout if file is None else file
        if self._bar is None:
            print(line, file=out, flush=True)
            return
        with self._bar.external_write_mode(file=out):
            print(line, file=out, flush=True)

    def iter(self, items: Iterable[T]) -> Iterator[T]:
        """Yield the items, advancing the bar after each."""
        for item in items:
            yield item
            self.update()

    def close(self) -> None:
        """Clear the bar from the terminal (idempotent)."""
        if self._bar is not None:
            bar, self._bar = self._bar, None
            bar.close()
            try:
                self.file.flush()
            except (ValueError, OSError):  # a closed stream: nothing left to clear
                pass


__all__ = ["PROGRESS_HELP", "QUIET_HELP", "Progress", "add_options", "wanted"]
