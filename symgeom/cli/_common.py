"""What every ``symgeom`` command shares: exact options, bounded numeric options, JSON input, safe output.

One error path: every helper raises :class:`~symgeom.errors.InputError` with a message that names the option
(``--at``) or the JSON Pointer (``/points/1/0``); ``symgeom.cli.main`` prints it as one line
``symgeom: error: ...`` and exits 2.

Outputs are written atomically (a temporary file in the same folder, then a rename), never onto an input file.
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

from symgeom.errors import InputError


def exact_option(text: Any, option: str, variables: Sequence[str] | None = ()) -> Any:
    """A real exact number (or, with ``variables``, a real expression in them) given on the command line;
    values with an imaginary part (``I``, ``sqrt(-2)``) are refused.

    >>> exact_option("7/20", "--v0")
    7/20
    """
    from symgeom.exact.field import FieldElement, exact_expression

    v = exact_expression(text, variables, what=option)
    if isinstance(v, FieldElement) and v.field.has_imaginary_unit and v.imag != 0:
        raise InputError(f"{option}: {text!r:.60} is not a real number")
    return v


def list_option(text: Any, option: str, most: int = 32) -> list[str]:
    """A comma-separated list given on the command line: no empty item, no repeated item, at most ``most``.

    >>> list_option("point, d1", "--quantity")
    ['point', 'd1']
    """
    if not isinstance(text, str):
        raise InputError(f"{option}: expected a comma-separated list")
    items = [s.strip() for s in text.split(",")]
    if not all(items):
        raise InputError(f"{option}: an empty item in {text!r:.60}")
    if len(set(items)) != len(items):
        raise InputError(f"{option}: an item appears twice in {text!r:.60}")
    if len(items) > most:
        raise InputError(f"{option}: at most {most} items")
    return items


def rational_option(text: Any, option: str) -> Any:
    """An exact rational number given on the command line (``"7/20"``, ``"0.35"``, ``"1e-3"``).

    >>> rational_option("1e-3", "--tolerance")
    1/1000
    """
    from symgeom.exact.coerce import to_rational

    if not isinstance(text, str):
        raise InputError(f"{option}: expected a number, got {text!r}")
    return to_rational(text, option)


def positive_rational_option(text: Any, option: str, upper: Any = None) -> Any:
    """A rational in (0, upper] given on the command line.

    >>> positive_rational_option("1/100", "--tolerance", 1)
    1/100
    """
    q = rational_option(text, option)
    if q <= 0:
        raise InputError(f"{option}: must be positive, got {text}")
    if upper is not None and q > upper:
        raise InputError(f"{option}: must be at most {upper}, got {text}")
    return q


def bounded_int(lo: int, hi: int) -> Callable[[str], int]:
    """An argparse ``type`` for whole numbers in [lo, hi] (ASCII digits only).

    >>> bounded_int(1, 10)("7")
    7
    """

    def parse(text: str) -> int:
        s = text.strip()
        body = s[1:] if s[:1] in "+-" else s
        if not (body.isascii() and body.isdigit()) or len(body) > 20:
            raise argparse.ArgumentTypeError(f"expected a whole number from {lo} to {hi}, got {text!r}")
        v = int(s)
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"must be from {lo} to {hi}, got {v}")
        return v

    parse.__name__ = f"whole number from {lo} to {hi}"
    return parse


def read_json_option(path: Any, option: str) -> Any:
    """The JSON document of a file given as an option (bounded, strict; see :mod:`symgeom.exact.jsondata`)."""
    from symgeom.exact.jsondata import read_json

    if not isinstance(path, str) or not path:
        raise InputError(f"{option}: expected a file name")
    return read_json(path, f"{option} {path}")


def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.resolve() == b.resolve() or (a.exists() and b.exists() and os.path.samefile(a, b))
    except (OSError, ValueError):  # ValueError: a NUL in a name
        return False


def check_output(output: Any, inputs: Iterable[Any], option: str = "-o") -> Path:
    """The output path, refused when it is (or, for folders, contains) an input file."""
    if not isinstance(output, str) or not output or "\x00" in output:
        raise InputError(f"{option}: expected a file name")
    out = Path(output)
    for i in inputs:
        if i is None:
            continue
        if "\x00" in str(i):
            raise InputError(f"cannot read {ascii(str(i))[1:-1]}: a file name has no NUL character")
        ip = Path(i)
        if _same_file(out, ip):
            raise InputError(f"{option} {output}: is the input file {i}; symgeom never writes over its input")
        try:
            if out.exists() and out.is_dir() and ip.resolve().is_relative_to(out.resolve()):
                raise InputError(f"{option} {output}: contains the input file {i}; choose another output")
        except OSError:
            pass
    try:
        if out.exists() and out.is_dir():
            raise InputError(f"{option} {output}: is a folder; give a file name")
        parent = out.parent if str(out.parent) else Path(".")
        if not parent.is_dir():
            raise InputError(f"{option} {output}: the folder {parent} does not exist")
    except OSError as err:  # e.g. a name too long for the file system
        raise InputError(f"{option} {output!r:.60}: {err.strerror or err}") from None
    return out


def write_output(output: Any, text: str, inputs: Iterable[Any] = (), option: str = "-o") -> Path:
    """Write ``text`` to ``output`` atomically: a temporary file in the same folder, then a rename. An existing
    file is replaced only when the whole text was written; an input file is never written."""
    out = check_output(output, inputs, option)
    from symgeom.io import atomic_path

    with atomic_path(out) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return out


__all__ = [
    "bounded_int",
    "check_output",
    "exact_option",
    "list_option",
    "positive_rational_option",
    "rational_option",
    "read_json_option",
    "write_output",
]
