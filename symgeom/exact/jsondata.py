"""JSON input, bounded and strict, with JSON Pointers (RFC 6901) to say where a value was wrong.

Every JSON document a user gives symgeom (a geometry file, a blend or march spec, a codegen input) is read by
:func:`read_json` or :func:`loads_json`: the file's size, the nesting depth, the number of values and the digits
of integers are bounded (:data:`symgeom.exact.guards.LIMITS`: ``max_json_bytes``, ``max_json_depth``,
``max_json_values``, ``max_literal_digits``) before anything is computed; ``NaN``/``Infinity`` and duplicate
keys are refused. Numbers that are not integers stay JSON floats, which the exact readers refuse (write exact
decimals as strings: ``"0.1"`` is 1/10).

Error messages name the place with a JSON Pointer, the form JSON Schema validators use: ``/points/1/0`` is
the first coordinate of the second point. Unknown keys are errors (:func:`check_keys`: a typo must not pass
silently), except inside a free ``"meta"`` object, which every input object may carry.

>>> loads_json('{"points": [["0", "1"], ["1/2", "1"]]}')
{'points': [['0', '1'], ['1/2', '1']]}
>>> pointer("points", 1, 0)
'/points/1/0'
>>> check_keys({"type": "bezier-curve", "ponts": []}, ("type", "points"))
Traceback (most recent call last):
...
symgeom.errors.InputError: /ponts: unknown key 'ponts' (did you mean 'points'? known: type, points, meta)
>>> loads_json('{"a": 1, "a": 2}')
Traceback (most recent call last):
...
symgeom.errors.InputError: JSON input: the key 'a' appears twice in one object
"""

from __future__ import annotations

import difflib
import json
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from symgeom.errors import InputError, ResourceLimitError
from symgeom.exact.guards import LIMITS


def pointer(*parts: Any) -> str:
    """The JSON Pointer of a path of keys and indices (``""`` is the whole document).

    >>> pointer("surfaces", 0, "a/b")
    '/surfaces/0/a~1b'
    """
    return "".join("/" + str(p).replace("~", "~0").replace("/", "~1") for p in parts)


def child(where: str, *parts: Any) -> str:
    """The pointer ``where`` extended by ``parts``.

    >>> child("/points", 2, 1)
    '/points/2/1'
    """
    return where + pointer(*parts)


META = "meta"
"""The one key every input object may carry whatever its type: a free object (notes, provenance) that no reader
looks into."""


def shown(text: str, limit: int = 80) -> str:
    """``text`` for a one-line message: cut to ``limit`` characters, control characters escaped.

    >>> shown("a\\nb")
    'a\\\\nb'
    """
    cut = text[:limit] + ("..." if len(text) > limit else "")
    return cut if cut.isprintable() else ascii(cut)[1:-1]


def check_keys(
    d: dict, known: Iterable[str], where: str = "", what: str | None = None, also: Iterable[str] = (), schema: str = ""
) -> None:
    """Refuse a key of the object ``d`` that is neither in ``known`` nor in ``also`` nor ``"meta"`` (the free
    object): the InputError names the key's JSON Pointer (``where`` is the pointer of ``d``), the closest known key
    and the keys of ``known`` (``also``: further accepted keys, e.g. those that symgeom's commands write next to a
    geometry, counted in the message and listed by ``symgeom schema SCHEMA``). ``"meta"``, when present, must be
    an object. ``what`` (e.g. ``"a bezier-curve"``) is added to the message.

    >>> check_keys({"radius": "1", "meta": {"anything": [1, 2]}}, ("surfaces", "radius"), "")
    >>> check_keys({"meta": 3}, ("radius",), "/surfaces/0")
    Traceback (most recent call last):
    ...
    symgeom.errors.InputError: /surfaces/0/meta: 'meta' must be an object (free notes: any keys), got int
    """
    names = [*dict.fromkeys([*known, META])]
    more = [k for k in dict.fromkeys(also) if k not in names]
    for k in d:
        if k in names or k in more:
            continue
        key = str(k)
        near = difflib.get_close_matches(key, names + more, n=1) if len(key) <= 64 else []
        hint = f"did you mean {near[0]!r}? " if near else ""
        of = f" of {what}" if what else ""
        tail = f"; and {len(more)} keys that symgeom's commands write: symgeom schema {schema}" if more else ""
        raise InputError(
            f"{shown(child(where, key))}: unknown key {shown(repr(key))}{of} ({hint}known: {', '.join(names)}{tail})"
        )
    if META in d and not isinstance(d[META], dict):
        raise InputError(
            f"{child(where, META)}: 'meta' must be an object (free notes: any keys), got {type(d[META]).__name__}"
        )


def number_from_json(v: Any, where: str = "number") -> Any:
    """An exact number of a JSON document: an int or a string of the input grammar (``where``: its JSON
    Pointer, for messages). JSON floats, booleans and other types are refused.

    >>> number_from_json("7/20", "/radius")
    7/20
    """
    from symgeom.errors import ExactnessError
    from symgeom.exact.field import exact

    if isinstance(v, bool):
        raise InputError(f"{where}: {v!r} is not a number")
    if isinstance(v, float):
        raise ExactnessError(f'{where}: {v!r} is a JSON float; write exact numbers as strings such as "7/20"')
    if isinstance(v, int):
        return exact(v)
    if isinstance(v, str):
        return exact(v, what=where)
    raise InputError(f"{where}: expected an exact number string, got {type(v).__name__}")


def _int(text: str) -> int:
    digits = text.lstrip("-").lstrip("0")
    if len(digits) > LIMITS.max_literal_digits:
        raise ResourceLimitError(
            f"a JSON integer has {len(digits)} digits, above the limit max_literal_digits = "
            f"{LIMITS.max_literal_digits} (--limit max_literal_digits=N raises it)"
        )
    return int(text)


def _constant(name: str) -> Any:
    raise InputError(f"{name} is not a JSON number; symgeom reads exact numbers only")


def _pairs(pairs: list[tuple[str, Any]]) -> dict:
    out: dict = {}
    for k, v in pairs:
        if k in out:
            raise InputError(f"the key {k!r} appears twice in one object")
        out[k] = v
    return out


def _check_shape(doc: Any, what: str) -> None:
    """Depth and number of values, walked without recursion."""
    stack = [(doc, 1)]
    count = 0
    while stack:
        v, depth = stack.pop()
        count += 1
        if count > LIMITS.max_json_values:
            raise ResourceLimitError(
                f"{what}: more than {LIMITS.max_json_values} JSON values (limit max_json_values; "
                "--limit max_json_values=N raises it)"
            )
        if isinstance(v, (list, dict)):
            if depth > LIMITS.max_json_depth:
                raise ResourceLimitError(
                    f"{what}: JSON nested deeper than the limit max_json_depth = {LIMITS.max_json_depth} "
                    "(--limit max_json_depth=N raises it)"
                )
            items = v.values() if isinstance(v, dict) else v
            stack.extend((x, depth + 1) for x in items)


def loads_json(text: str | bytes, what: str = "JSON input") -> Any:
    """Parse JSON text strictly and within the limits (see the module docstring)."""
    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as err:
            raise InputError(f"{what}: not UTF-8 text (byte {err.start})") from None
    if len(text) > LIMITS.max_json_bytes:
        raise ResourceLimitError(
            f"{what}: {len(text)} characters, above the limit max_json_bytes = {LIMITS.max_json_bytes} "
            "(--limit max_json_bytes=N raises it)"
        )
    try:
        doc = json.loads(text, parse_int=_int, parse_constant=_constant, object_pairs_hook=_pairs)
    except json.JSONDecodeError as err:
        raise InputError(f"{what}: not valid JSON: {err.msg} (line {err.lineno}, column {err.colno})") from None
    except RecursionError:
        raise ResourceLimitError(
            f"{what}: JSON nested deeper than the limit max_json_depth = {LIMITS.max_json_depth}"
        ) from None
    except ResourceLimitError as err:
        raise ResourceLimitError(f"{what}: {err}") from None
    except InputError as err:
        raise InputError(f"{what}: {err}") from None
    _check_shape(doc, what)
    return doc


def read_json(path: str | Path, what: str | None = None) -> Any:
    """Read a JSON file strictly and within the limits; ``what`` names it in messages (default: the path)."""
    what = what or str(path)
    return loads_json(read_input_file(path, what, "a JSON file"), what)


def read_input_file(path: str | Path, what: str, kind: str = "a file") -> bytes:
    """The bytes of an input file: a regular file of at most ``max_json_bytes``, else InputError naming ``what``.

    >>> read_input_file("/", "--at-file /", "a text file")
    Traceback (most recent call last):
    symgeom.errors.InputError: --at-file /: is a folder, not a text file
    """
    if "\x00" in str(path):
        raise InputError(f"cannot read {what}: a file name has no NUL character")
    p = Path(path)
    try:
        is_dir, is_file, size = p.is_dir(), p.is_file(), p.stat().st_size
    except OSError as err:
        raise InputError(f"cannot read {what}: {err.strerror or err}") from None
    if is_dir:
        raise InputError(f"{what}: is a folder, not {kind}")
    if not is_file:
        raise InputError(f"{what}: is not a regular file (a pipe or a device cannot be read safely)")
    if size > LIMITS.max_json_bytes:
        raise ResourceLimitError(
            f"{what}: {size} bytes, above the limit max_json_bytes = {LIMITS.max_json_bytes} "
            "(--limit max_json_bytes=N raises it)"
        )
    try:
        with p.open("rb") as f:
            data = f.read(LIMITS.max_json_bytes + 1)
    except OSError as err:
        raise InputError(f"cannot read {what}: {err.strerror or err}") from None
    return data


__all__ = [
    "META",
    "check_keys",
    "child",
    "loads_json",
    "number_from_json",
    "pointer",
    "read_input_file",
    "read_json",
    "shown",
]
