"""Compilers found on the machine, compilation of generated sources into shared libraries, ctypes loading.

* C: ``$CC``, else ``cc``, ``gcc``, ``clang`` on the PATH;
* CUDA: ``$NVCC``, else ``nvcc`` on the PATH, ``/usr/local/cuda/bin/nvcc``, ``/usr/local/bin/nvcc`` (the host
  build of the generated ``.cu`` is what can be run without a GPU);
* Rust: ``$RUSTC``, else ``rustc`` on the PATH, ``~/.cargo/bin/rustc``.

A missing compiler is not an error of the kernel: :func:`find` returns None and the harness reports the
verification as skipped, with the reason. A compiler that rejects a generated source is an error
(:class:`~symgeom.errors.VerificationError` with the compiler's first message). Loading uses ctypes (cffi is
not required). Only the first word of ``$CC``, ``$NVCC`` and ``$RUSTC`` is used (the compiler, never flags), and
the flags of every build pass :func:`symgeom.codegen.flags.check_flags` (a whitelist) before they reach argv.
"""

from __future__ import annotations

import atexit
import ctypes
import functools
import hashlib
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from symgeom.codegen.flags import check_flags
from symgeom.errors import VerificationError


@dataclass(frozen=True)
class Toolchain:
    """A compiler found on this machine.

    >>> Toolchain("cc", "/usr/bin/cc", "cc (GCC) 13.2.0").describe()
    '/usr/bin/cc (cc (GCC) 13.2.0)'
    """

    kind: str  # "cc" | "nvcc" | "rustc"
    path: str
    version: str

    def describe(self) -> str:
        return f"{self.path} ({self.version})"


_CANDIDATES = {
    "cc": ("CC", ["cc", "gcc", "clang"], []),
    "nvcc": ("NVCC", ["nvcc"], ["/usr/local/cuda/bin/nvcc", "/usr/local/bin/nvcc"]),
    "rustc": ("RUSTC", ["rustc"], [str(Path.home() / ".cargo" / "bin" / "rustc")]),
}

_FOUND: dict[str, Toolchain | None] = {}


def _version(path: str) -> str | None:
    try:
        r = subprocess.run([path, "--version"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        return None
    if r.returncode != 0:
        return None
    lines = [x.strip() for x in (r.stdout or r.stderr).splitlines() if x.strip()]
    # nvcc prints a banner; its last line names the release
    return "unknown version" if not lines else lines[-1] if "nvcc" in path else lines[0]


def find(kind: str) -> Toolchain | None:
    """The toolchain of ``kind`` ("cc", "nvcc", "rustc") found on this machine, or None."""
    if kind in _FOUND:
        return _FOUND[kind]
    env, names, extra = _CANDIDATES[kind]
    # the compiler of $ENV only (flags in the variable are not passed), then the names on the PATH, then paths
    words = os.environ.get(env, "").split()
    paths = words[:1] + [p for p in map(shutil.which, names) if p] + [p for p in extra if os.path.exists(p)]
    found = ((exe, _version(exe)) for p in paths if (exe := shutil.which(p) or (p if os.path.exists(p) else None)))
    _FOUND[kind] = next((Toolchain(kind, exe, v) for exe, v in found if v is not None), None)
    return _FOUND[kind]


@functools.cache
def workdir() -> Path:
    """The one temporary folder of this process's builds, removed at exit."""
    d = tempfile.mkdtemp(prefix="symgeom-codegen-")
    atexit.register(shutil.rmtree, d, True)
    return Path(d)


_LIBS: dict[str, ctypes.CDLL] = {}


def build_shared(tool: Toolchain, files: dict[str, str], source: str, flags: list[str]) -> ctypes.CDLL:
    """Write ``files`` to a fresh directory, compile ``source`` (one of them) into a shared library with
    ``flags`` and load it (cached by content and flags). ``flags`` must pass the whitelist of
    :mod:`symgeom.codegen.flags` (InputError otherwise); ``files`` are plain file names."""
    flags = check_flags(flags, tool.kind)
    for k in files:
        if Path(k).name != k or k in (".", "..") or k.startswith("-"):
            raise VerificationError(f"internal: {k!r} is not a plain file name")
    if Path(source).name != source or source not in files:
        raise VerificationError(f"internal: the source {source!r} is not one of the files")
    h = hashlib.sha256(tool.path.encode())
    for k in sorted(files):
        h.update(k.encode())
        h.update(files[k].encode())
    h.update(" ".join(flags).encode())
    key = h.hexdigest()[:20]
    if key in _LIBS:
        return _LIBS[key]
    d = workdir() / key
    d.mkdir(parents=True, exist_ok=True)
    for k, text in files.items():
        (d / k).write_text(text)
    lib = d / f"lib{Path(source).stem}.so"
    link = {"cc": ["-shared", "-fPIC"], "nvcc": ["-shared", "-Xcompiler", "-fPIC"], "rustc": ["--crate-type", "cdylib"]}
    cmd = [tool.path, *flags, *link[tool.kind], source, "-o", str(lib)]
    try:
        r = subprocess.run(cmd, cwd=d, capture_output=True, text=True, timeout=600)
    except subprocess.TimeoutExpired:
        raise VerificationError(f"{tool.kind} timed out compiling {source}") from None
    if r.returncode != 0:
        msg = next((x for x in (r.stderr + r.stdout).splitlines() if "error" in x.lower()), r.stderr.strip()[:300])
        raise VerificationError(f"{tool.kind} could not compile the generated {source}: {msg}")
    handle = ctypes.CDLL(str(lib))
    _LIBS[key] = handle
    return handle


_DP = ctypes.POINTER(ctypes.c_double)


def batch_function(lib: ctypes.CDLL, symbol: str, ninputs: int):
    """The C-ABI batch function ``void symbol(size_t n, const double *x1, ..., double *out)`` as a Python
    callable ``f(inputs: list of float64 arrays, out: (n, d) float64 array)``."""
    fn = getattr(lib, symbol)
    fn.argtypes = [ctypes.c_size_t] + [_DP] * (ninputs + 1)
    fn.restype = None

    def call(inputs: list[np.ndarray], out: np.ndarray) -> None:
        n = inputs[0].shape[0]
        arrs = [np.ascontiguousarray(x, dtype=np.float64) for x in inputs]
        if not out.flags["C_CONTIGUOUS"] or out.dtype != np.float64:
            raise VerificationError("internal: the output array must be C-contiguous float64")
        fn(n, *[a.ctypes.data_as(_DP) for a in arrs], out.ctypes.data_as(_DP))

    return call


__all__ = ["Toolchain", "batch_function", "build_shared", "find", "workdir"]
