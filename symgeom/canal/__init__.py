"""Rational patches on canal surfaces (Dahl 2014, sec. 2.4 and 3.2): the generalized stereographic projection,
the lifting to C^2, the lifting coefficient and its split, Algs 2.13, 3.5 and 3.8.

>>> from symgeom.canal import ball_curve
>>> from symgeom.bezier import BezierCurve
>>> spine = BezierCurve([[0, 0, 0], [1, 0, 0]])                  # the x-axis, radius 1
>>> ball_curve(spine, 1).points
[[1, 0, 0, 0, 1], [1, 1, 0, 0, 1]]
"""

from __future__ import annotations

import importlib
from typing import Any

_LAZY = {
    "ball_curve": "symgeom.canal.algorithm",
    "blend_from_curve": "symgeom.canal.algorithm",
    "canal_patch": "symgeom.canal.algorithm",
    "lift": "symgeom.canal.stereographic",
    "stereographic_projection": "symgeom.canal.stereographic",
}
"""Each public name and the module that defines it, imported on first use (PEP 562 ``__getattr__``): importing
one submodule of the package does not import the others."""


def __getattr__(name: str) -> Any:
    """A public name of :data:`_LAZY`, imported from its module on first use."""
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


__all__ = [
    "ball_curve",
    "blend_from_curve",
    "canal_patch",
    "lift",
    "stereographic_projection",
]
