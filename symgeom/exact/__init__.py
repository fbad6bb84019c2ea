"""The exact core: rationals, coefficient fields Q(params)(radicals), polynomials over Q(i), sympy bridge.

Layer rule: nothing here imports from the rest of symgeom except :mod:`symgeom.errors`.

The names below are loaded on first use (PEP 562 ``__getattr__``), so importing a light submodule such as
:mod:`symgeom.exact.guards` (the command line does, before every verb) does not load FLINT or the field code.

>>> from symgeom.exact import exact, field_of
>>> x = exact("sqrt(2)")
>>> x * x, (x + 1).sign(), field_of(x)
(2, 1, QQ(sqrt(2)))
"""

from __future__ import annotations

import importlib
from typing import Any

_LAZY = {
    "from_float": "coerce",
    "is_float_like": "coerce",
    "rationalize": "coerce",
    "refuse_float": "coerce",
    "to_rational": "coerce",
    "QQ": "field",
    "Field": "field",
    "FieldElement": "field",
    "Radical": "field",
    "Scalar": "field",
    "exact": "field",
    "field_of": "field",
    "from_sympy": "field",
    "parse_expression": "field",
    "sqrt_of": "field",
    "to_sympy": "field",
}
"""Each public name of the package and the submodule that defines it."""


def __getattr__(name: str) -> Any:
    """The public names of :data:`_LAZY` (imported from their submodule on first use), and the submodules."""
    module = _LAZY.get(name)
    if module is None:
        try:
            return importlib.import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as err:
            if err.name != f"{__name__}.{name}":
                raise
            raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


__all__ = [
    "QQ",
    "Field",
    "FieldElement",
    "Radical",
    "Scalar",
    "exact",
    "field_of",
    "from_float",
    "from_sympy",
    "is_float_like",
    "parse_expression",
    "rationalize",
    "refuse_float",
    "sqrt_of",
    "to_rational",
    "to_sympy",
]
