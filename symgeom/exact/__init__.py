"""The exact core: rationals, coefficient fields Q(params)(radicals), polynomials over Q(i), sympy bridge.

Layer rule: nothing here imports from the rest of symgeom except :mod:`symgeom.errors`.

>>> x = exact("sqrt(2)")
>>> x * x, (x + 1).sign(), field_of(x)
(2, 1, QQ(sqrt(2)))
"""

from symgeom.exact.coerce import from_float, is_float_like, rationalize, refuse_float, to_rational
from symgeom.exact.field import (
    QQ,
    Field,
    FieldElement,
    Radical,
    Scalar,
    exact,
    field_of,
    from_sympy,
    parse_expression,
    sqrt_of,
    to_sympy,
)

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
