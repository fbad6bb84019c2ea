"""The JSON Schemas (draft 2020-12) of every JSON document symgeom reads or writes, shipped with the package.

One schema per JSON ``"type"`` (``bezier-curve``, ``bezier-surface``, ``bspline-curve``, ``bspline-surface``,
``surface-set``, ``expression``, the Laguerre surfaces ``plane``, ``sphere``, ``cone``, ``cylinder``, ``cad-import``)
and one per untyped document (``blend-spec``, ``march-spec``) or output (``blend-patch``, ``whole-blend``,
``march-result``, ``oracle``, ``codegen-report``, ``export-report``); ``common`` holds the shared definitions.
They live in ``symgeom/schema/NAME.json`` with ``$id`` ``https://symgeom.example/schema/NAME.json`` and refer
to each other by relative ``$ref`` (``"bezier-curve.json"``), so a validator needs them all (:func:`all_schemas`).

Unknown keys are errors in every object, except inside the free ``"meta"`` object; symgeom's own readers check
the same keys themselves (:func:`symgeom.exact.jsondata.check_keys`: this module is not needed to read input,
and the ``jsonschema`` package is only a test dependency). ``symgeom schema NAME`` prints a schema.

>>> "blend-spec" in names() and "bezier-curve" in names()
True
>>> s = schema("blend-spec")
>>> s["$schema"], s["additionalProperties"], sorted(s["properties"])[:3]
('https://json-schema.org/draft/2020-12/schema', False, ['bounds', 'component', 'meta'])
>>> schema("bezier-curv")
Traceback (most recent call last):
...
symgeom.errors.InputError: no schema 'bezier-curv' (did you mean 'bezier-curve'?); symgeom schema --list names them
"""

from __future__ import annotations

import difflib
import json
from functools import cache
from importlib.resources import files

from symgeom.errors import InputError
from symgeom.exact.jsondata import shown

BASE = "https://symgeom.example/schema/"
"""The base of every schema's ``$id``."""


@cache
def names() -> tuple[str, ...]:
    """The names of the shipped schemas, sorted."""
    folder = files("symgeom").joinpath("schema")
    return tuple(sorted(p.name[: -len(".json")] for p in folder.iterdir() if p.name.endswith(".json")))


def text(name: str) -> str:
    """The text of the schema ``name`` as shipped (InputError naming the closest schema for an unknown name)."""
    if not isinstance(name, str) or name not in names():
        near = difflib.get_close_matches(str(name), names(), n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        raise InputError(f"no schema {shown(repr(name))}{hint}; symgeom schema --list names them")
    return files("symgeom").joinpath("schema", f"{name}.json").read_text(encoding="utf-8")


def schema(name: str) -> dict:
    """The schema ``name`` as a dict (a fresh copy)."""
    return json.loads(text(name))


def all_schemas() -> dict[str, dict]:
    """Every schema by its ``$id`` (what a validator's registry needs to resolve the relative ``$ref``)."""
    out = {}
    for n in names():
        s = schema(n)
        out[s["$id"]] = s
    return out


def title(name: str) -> str:
    """The schema's title (one line, what ``symgeom schema --list`` prints next to the name).

    >>> title("march-spec")
    'symgeom march --spec'
    """
    return str(schema(name).get("title", name))


__all__ = ["BASE", "all_schemas", "names", "schema", "text", "title"]
