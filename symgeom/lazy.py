"""Public names of a package imported on first use (PEP 562): the one ``__getattr__`` / ``__dir__`` / ``__all__``
every package ``__init__`` uses, so that importing one submodule (``symgeom --help``, ``symgeom blend``) does not
import the whole package.

>>> namespace = {"__name__": "demo"}
>>> getattr_, dir_, all_ = lazy_names(namespace, {"math": ["sqrt"]})
>>> getattr_("sqrt")(4.0), "sqrt" in dir_(), "sqrt" in namespace, all_
(2.0, True, True, ['sqrt'])
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping, Sequence
from typing import Any


def lazy_names(
    namespace: dict[str, Any],
    modules: Mapping[str, Sequence[str]],
    eager: Sequence[str] = (),
    submodules: bool = False,
) -> tuple[Callable[[str], Any], Callable[[], list[str]], list[str]]:
    """``(__getattr__, __dir__, __all__)`` for the package whose ``globals()`` is ``namespace``.

    ``modules`` maps each module (absolute, or relative to the package) to the public names it defines; each name
    is imported on first use and then kept in the namespace. ``eager`` are public names the package imports itself
    (those that are also a submodule's name: Python would otherwise replace them by the submodule). With
    ``submodules``, any other name that is a submodule of the package is imported as one."""
    package = namespace["__name__"]
    where = {
        name: module if module.startswith("symgeom.") or "." not in package else f"{package}.{module}"
        for module, names in modules.items()
        for name in names
    }

    def getattr_(name: str) -> Any:
        module = where.get(name)
        if module is None:
            if submodules:
                try:
                    return importlib.import_module(f"{package}.{name}")
                except ModuleNotFoundError as err:
                    if err.name != f"{package}.{name}":
                        raise
            raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        value = getattr(importlib.import_module(module), name)
        namespace[name] = value
        return value

    def dir_() -> list[str]:
        return sorted(set(namespace) | set(where))

    return getattr_, dir_, sorted({*where, *eager})


__all__ = ["lazy_names"]
