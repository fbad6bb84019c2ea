"""Target languages of ``symgeom.codegen``: one module per backend, a printer plus templates each.

=========  =======================  =====================================  ==================
target     files                    contract                               built with
=========  =======================  =====================================  ==================
``c``      ``NAME.c``, ``NAME.h``   ``void NAME(size_t n, ..., double*)``  ``cc`` (ctypes)
``numpy``  ``NAME.py``              ``NAME(u, v) -> ndarray (n, d)``       numpy
``cuda``   ``NAME.cu``, ``.cuh``    kernel + launcher + host ``NAME``      ``nvcc`` (host run)
``rust``   ``NAME.rs``              ``NAME_slice`` + C ABI ``NAME``        ``rustc`` (ctypes)
=========  =======================  =====================================  ==================

Adding a backend (compare SymForce's ``codegen/backends/README.md``):

1. write ``symgeom/codegen/backends/<target>.py`` with a :class:`~symgeom.codegen.backends.base.Backend`
   subclass: ``name``, ``language``, ``toolchain_kind`` (a key of :func:`symgeom.codegen.toolchain.find`, or
   None), ``default_flags``, ``extensions``, ``hint`` and ``render(kernel, name) -> {filename: text}``;
2. print programs with :func:`~symgeom.codegen.backends.base.print_program` and the target's literal function
   (exact: hexadecimal, or a decimal the target parses with correct rounding), one IEEE operation per
   statement, and select pieces with :func:`~symgeom.codegen.backends.base.piece_switch`;
3. register it in :data:`BACKENDS` below, and add a golden case in :mod:`symgeom.codegen.golden`;
4. refuse (``#error``) compilation modes that reassociate floating point, since the bound would not hold.

>>> sorted(BACKENDS), backend("cuda").files("blend")
(['c', 'cuda', 'numpy', 'rust'], ('blend.cu', 'blend.cuh'))
"""

from __future__ import annotations

from symgeom.codegen.backends.c import CBackend
from symgeom.codegen.backends.cuda import CudaBackend
from symgeom.codegen.backends.numpy_ import NumpyBackend
from symgeom.codegen.backends.rust import RustBackend
from symgeom.errors import InputError

BACKENDS = {b.name: b for b in (CBackend(), NumpyBackend(), CudaBackend(), RustBackend())}


def backend(name: str):
    try:
        return BACKENDS[name]
    except KeyError:
        raise InputError(f"unknown target {name!r}; available: {', '.join(BACKENDS)}") from None


__all__ = ["BACKENDS", "backend"]
