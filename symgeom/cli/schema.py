"""``symgeom schema``: the JSON Schema (draft 2020-12) of a JSON document symgeom reads or writes.

    symgeom schema NAME        # print the schema, e.g. symgeom schema blend-spec
    symgeom schema --list      # every name with its title

The names are the JSON ``"type"`` values (``bezier-curve``, ``surface-set``, ``plane``, ``expression``, ...) and
the untyped documents (``blend-spec``, ``march-spec``) and outputs (``blend-patch``, ``whole-blend``,
``march-result``, ``oracle``, ``codegen-report``, ``export-report``); :mod:`symgeom.io_schema`. An unknown name
exits 2 with one line.

>>> from symgeom.cli.main import main
>>> main(["schema", "--list"])  # doctest: +ELLIPSIS
bezier-curve     symgeom geometry: bezier-curve
...
0
>>> main(["schema", "plane"])  # doctest: +ELLIPSIS
{
  "$schema": "https://json-schema.org/draft/2020-12/schema",
  "$id": "https://symgeom.example/schema/plane.json",
...
0
>>> main(["schema", "blend-specs"])  # one line on stderr: no schema 'blend-specs' (did you mean 'blend-spec'?)
2
"""

from __future__ import annotations

import argparse
from typing import Any

from symgeom.errors import InputError

COMMAND = "schema"


def add_parser(sub: Any) -> None:
    p = sub.add_parser("schema", help="print the JSON Schema of an input or output format (--list: every name)")
    p.add_argument("name", nargs="?", metavar="NAME", help="a JSON type or document name, e.g. blend-spec")
    p.add_argument("--list", action="store_true", help="list the schema names with their titles")


def run(args: argparse.Namespace) -> int:
    from symgeom import io_schema

    if args.list:
        if args.name is not None:
            raise InputError("give either a schema NAME or --list, not both")
        for n in io_schema.names():
            print(f"{n:16s} {io_schema.title(n)}")
        return 0
    if args.name is None:
        raise InputError("give a schema NAME (e.g. blend-spec) or --list")
    print(io_schema.text(args.name), end="")
    return 0


__all__ = ["COMMAND", "add_parser", "run"]
