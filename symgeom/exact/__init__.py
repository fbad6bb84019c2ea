"""The exact core: rationals, coefficient fields Q(params)(radicals), polynomials over Q(i), sympy bridge.

Layer rule: nothing here imports from the rest of symgeom except :mod:`symgeom.errors` and :mod:`symgeom.lazy`.

The names below are loaded on first use (PEP 562 ``__getattr__``), so importing a light submodule such as
:mod:`symgeom.exact.guards` (the command line does, before every verb) does not load FLINT or the field code.

>>> from symgeom.exact import exact, field_of
>>> x = exact("sqrt(2)")
>>> x * x, (x + 1).sign(), field_of(x)
(2, 1, QQ(sqrt(2)))
"""

from __future__ import annotations

from symgeom.lazy import lazy_names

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


__getattr__, __dir__ = lazy_names(globals(), _LAZY, submodules=True)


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
