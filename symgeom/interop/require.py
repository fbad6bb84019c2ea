"""The check that a peer library of :mod:`symgeom.interop` is installed: splipy and geomdl come with the optional
extra ``interop`` (``pip install "symgeom[interop]"``), OCCT's binding OCP with the CAD extra
(``pip install "symgeom[cad]"``, :func:`symgeom.cad.require.require_ocp`). Without it a converter raises
:class:`~symgeom.cad.require.MissingExtraError` (an :class:`~symgeom.errors.InputError`) saying what to install.

>>> require("splipy", "to_splipy").__name__
'splipy'
>>> require("no_such_spline_library", "to_nothing")  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
symgeom.cad.require.MissingExtraError: to_nothing needs no_such_spline_library, ...: pip install "symgeom[interop]"
"""

from __future__ import annotations

import importlib
from types import ModuleType

from symgeom.cad.require import MissingExtraError, require_ocp

INTEROP_HINT = 'pip install "symgeom[interop]"'


def require(library: str, what: str) -> ModuleType:
    """Import ``library`` (splipy, geomdl) or raise :class:`MissingExtraError` naming the extra.

    >>> require("geomdl", "to_geomdl").__name__
    'geomdl'
    """
    try:
        return importlib.import_module(library)
    except ImportError as err:
        why = "" if err.name in (None, library) else f" (importing it failed: {err})"
        raise MissingExtraError(f"{what} needs {library}, of the optional extra interop: {INTEROP_HINT}{why}") from None


def require_occ(what: str) -> None:
    """Raise :class:`MissingExtraError` (``pip install "symgeom[cad]"``) unless OCP imports.

    >>> require_occ("to_occ") is None  # the test environment installs the CAD extra
    True
    """
    require_ocp(what)


__all__ = ["INTEROP_HINT", "MissingExtraError", "require", "require_occ"]
