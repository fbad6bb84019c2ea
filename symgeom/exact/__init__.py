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

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "coerce": ["from_float", "is_float_like", "rationalize", "refuse_float", "to_rational"],
        "field": [
            "QQ",
            "Field",
            "FieldElement",
            "Radical",
            "Scalar",
            "exact",
            "field_of",
            "from_sympy",
            "parse_expression",
            "sqrt_of",
            "to_sympy",
        ],
    },
    submodules=True,
)
