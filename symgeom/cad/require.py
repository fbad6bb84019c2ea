"""The check that the optional CAD extra (OCCT's Python binding, ``cadquery-ocp-novtk``) is installed.

``symgeom`` itself never imports OCP; the CAD commands call :func:`require_ocp` first, so that without the extra
they fail with one line saying how to install it (issue 14, item 1).

>>> require_ocp("export") is None  # the test environment installs the extra
True
"""

from __future__ import annotations

from symgeom.errors import InputError

INSTALL_HINT = 'pip install "symgeom[cad]"'


class MissingExtraError(InputError):
    """The optional CAD extra is not installed."""


def require_ocp(command: str) -> None:
    """Raise :class:`MissingExtraError` unless ``import OCP`` works."""
    try:
        import OCP  # noqa: F401
        from OCP import gp  # noqa: F401
    except ImportError:
        raise MissingExtraError(f"{command} needs the optional CAD extra: {INSTALL_HINT}") from None


__all__ = ["INSTALL_HINT", "MissingExtraError", "require_ocp"]
