"""The one exception hierarchy of symgeom.

Every error raised on purpose by symgeom is a :class:`SymgeomError`. Messages say what was wrong with the
input and what would be accepted; the command line turns them into one line on stderr and a non-zero exit.

Hierarchy::

    SymgeomError
     +-- InputError (also ValueError)            bad or unsupported input
     |    +-- ExactnessError (also TypeError)    a float (or other inexact value) given to an exact API
     |    +-- ResourceLimitError                 the result would be too large to compute safely
     |    +-- FieldError                         the operation is not defined over this coefficient field
     +-- DegenerateConfigurationError            the geometry is degenerate (parallel, coincident, ...)
     +-- NotRationalError                        the requested object has no rational representation
     +-- VerificationError                       an exact check of a claimed identity failed
     +-- MarchingError                           a numeric marching algorithm cannot continue (why, where,
                                                 and the last good state)

>>> from symgeom.exact import exact
>>> try:
...     exact(0.1)
... except ExactnessError as err:
...     print(type(err).__name__, isinstance(err, InputError))
ExactnessError True
"""

from __future__ import annotations


class SymgeomError(Exception):
    """Base class of all errors symgeom raises on purpose."""


class InputError(SymgeomError, ValueError):
    """The input is malformed or outside what the function accepts."""


class ExactnessError(InputError, TypeError):
    """An inexact value (a Python or numpy float, a sympy Float, ...) was given to an exact API."""


class ResourceLimitError(InputError):
    """The requested computation would exceed symgeom's size limits (degree, terms, memory)."""


class FieldError(InputError):
    """The operation is not defined over the coefficient field at hand (ordering of complex numbers,
    factorization over a field with symbolic radicals, dependent radicals, ...)."""


class DegenerateConfigurationError(SymgeomError):
    """The geometric configuration is degenerate: parallel, coincident, tangent or empty."""


class NotRationalError(SymgeomError):
    """The requested object exists but has no rational (or requested algebraic) representation."""


class VerificationError(SymgeomError):
    """An exact verification of a claimed identity or property failed."""


class MarchingError(SymgeomError):
    """A numeric marching algorithm (``symgeom.numeric``) cannot succeed or continue.

    ``reason`` is a short code (``"no-start"``, ``"foot-jump"``, ``"concave-radius"``, ``"step-underflow"``,
    ``"no-fit"``, ...), ``where`` a dict saying where it happened (point, arc length, radius) and ``state`` the
    last good state (a dict of plain numbers), so that a caller can report or resume."""

    def __init__(self, reason: str, message: str, where: dict | None = None, state: dict | None = None):
        super().__init__(f"{message} [{reason}]")
        self.reason = reason
        self.where = dict(where or {})
        self.state = dict(state or {})

    def to_json(self) -> dict:
        return {"reason": self.reason, "message": str(self), "where": self.where, "last_good_state": self.state}


__all__ = [
    "DegenerateConfigurationError",
    "ExactnessError",
    "FieldError",
    "InputError",
    "MarchingError",
    "NotRationalError",
    "ResourceLimitError",
    "SymgeomError",
    "VerificationError",
]
