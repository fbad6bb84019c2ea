"""Reading kernel and oracle inputs: the geometry JSON schema of :mod:`symgeom.io` (the keys that symgeom's
commands write, such as those of ``symgeom blend`` output, are accepted and not read; unknown keys are errors
naming their JSON Pointer) or an expression object (:mod:`symgeom.codegen.expression`).

>>> from_json_data({"type": "expression", "variables": ["u"], "domain": [["0", "1"]], "expressions": ["u**2"]}).names
('f',)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from symgeom import io
from symgeom.codegen.expression import expression_from_json
from symgeom.exact.jsondata import read_json


def from_json_data(d: Any) -> Any:
    return expression_from_json(d) if isinstance(d, dict) and d.get("type") == "expression" else io.from_dict(d)


def load_input(path: str | Path) -> Any:
    """The object described by the JSON file at ``path`` (read bounded and strict by
    :func:`symgeom.exact.jsondata.read_json`)."""
    return from_json_data(read_json(path))


__all__ = ["from_json_data", "load_input"]
