"""Public names of a package imported on first use (PEP 562): the one ``__getattr__`` / ``__dir__`` pair every
package ``__init__`` uses, so that importing one submodule (``symgeom --help``, ``symgeom blend``) does not import
the whole package.

>>> namespace = {"__name__": "demo"}
>>> getattr_, dir_ = lazy_names(namespace, {"sqrt": "math"})
>>> getattr_("sqrt")(4.0), "sqrt" in dir_(), "sqrt" in namespace
(2.0, True, True)
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any


def lazy_names(
    namespace: dict[str, Any], names: Mapping[str, str], submodules: bool = False
) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``(__getattr__, __dir__)`` for a package whose ``globals()`` is ``namespace``: each name of ``names`` is
    imported from its module (absolute, or relative to the package) on first use and kept in the namespace; with
    ``submodules``, any other name that is a submodule of the package is imported as one."""
    package = namespace["__name__"]

    def module_path(module: str) -> str:
        return module if module.startswith("symgeom.") or "." not in package else f"{package}.{module}"

    def getattr_(name: str) -> Any:
        module = names.get(name)
        if module is None:
            if submodules:
                try:
                    return importlib.import_module(f"{package}.{name}")
                except ModuleNotFoundError as err:
                    if err.name != f"{package}.{name}":
                        raise
            raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        value = getattr(importlib.import_module(module_path(module)), name)
        namespace[name] = value
        return value

    def dir_() -> list[str]:
        return sorted(set(namespace) | set(names))

    return getattr_, dir_


__all__ = ["lazy_names"]
