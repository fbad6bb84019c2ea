"""The compiler flags a user may give (``symgeom codegen --flags``, ``flags=`` of :func:`~symgeom.codegen.verify`
and :func:`~symgeom.codegen.generate`): one whitelist, used by every path that builds a compiler's argv.

Flags go into an argv list, never through a shell, but a compiler flag can still run a program (``-wrapper``,
``-fplugin=``, ``-B``, ``-specs=``, rustc's ``-C linker=``), read a file of more flags (``@file``) or write
elsewhere (``-o``). So every flag must have one of the forms below (values plain: letters, digits, ``_ . + -``;
paths also ``/``, never starting with ``-``); anything else raises :class:`~symgeom.errors.InputError` naming
the flag.

``cc`` (C):
    ``-O0 -O1 -O2 -O3 -Os -Oz -Ofast -Og``, ``-march= -mtune= -mcpu=`` a plain value, ``-g -g0``,
    ``-std=c99|c11|c17|gnu99|gnu11|gnu17``, the code-generation ``-f`` options of :data:`CC_F_OPTIONS`,
    ``-DNAME`` / ``-DNAME=VALUE`` (also ``-D NAME``), ``-IPATH`` (also ``-I PATH``),
    ``-Wall -Wextra -Werror -w -pedantic``, ``-m64 -mavx -mavx2 -mfma -msse2 -msse4.2 -mavx512f -mfpmath=sse``.
``nvcc`` (CUDA):
    ``-O0``..``-O3``, ``-g``, ``-lineinfo``, ``-arch=sm_NN`` / ``compute_NN`` (also ``--gpu-architecture=``),
    ``--use_fast_math``, ``-fmad= -ftz= -prec-div= -prec-sqrt=`` ``true|false``, ``-std=c++11|14|17|20``,
    ``-D``, ``-I`` and ``-w`` as for cc, and ``-Xcompiler FLAGS`` (also ``-Xcompiler=FLAGS``) whose
    comma-separated flags are allowed for cc.
``rustc`` (Rust):
    ``-O``, ``-g``, ``--edition 2015|2018|2021|2024`` (also ``--edition=``), and ``-C`` (also ``-CX``,
    ``--codegen X``) with ``opt-level=0|1|2|3|s|z``, ``target-cpu=VALUE``, ``target-feature=+F,-G,...``,
    ``debuginfo=0|1|2|none|limited|full``, ``codegen-units=N``.

The numpy target is not compiled and takes no flags.

>>> check_flags(["-O3", "-march=native", "-DNDEBUG", "-I", "include"], "cc")
['-O3', '-march=native', '-DNDEBUG', '-I', 'include']
>>> check_flags(["--edition", "2021", "-C", "opt-level=3", "-C", "target-cpu=native"], "rustc")
['--edition', '2021', '-C', 'opt-level=3', '-C', 'target-cpu=native']
>>> check_flags(["-O2", "-fplugin=./evil.so"], "cc")
Traceback (most recent call last):
...
symgeom.errors.InputError: --flags: '-fplugin=./evil.so' is not an allowed flag for cc (allowed: -O0..-O3, ...)
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from symgeom.errors import InputError

KINDS = ("cc", "nvcc", "rustc")

_VALUE = r"[A-Za-z0-9_.+-]+"
_NAME_VALUE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(=[A-Za-z0-9_.+-]*)?")  # -D NAME[=VALUE]
_PATH = re.compile(r"[A-Za-z0-9_./][A-Za-z0-9_./-]*")  # -I PATH: plain, never an option

CC_F_OPTIONS = frozenset(
    """-ffast-math -fno-fast-math -ffp-contract=off -ffp-contract=on -ffp-contract=fast -funroll-loops
    -fno-unroll-loops -fomit-frame-pointer -fno-omit-frame-pointer -fvectorize -fno-vectorize -ftree-vectorize
    -fno-tree-vectorize -fno-math-errno -fmath-errno -fno-trapping-math -fexcess-precision=standard
    -fexcess-precision=fast -frounding-math -fsignaling-nans -fPIC -fpic -fno-strict-aliasing -ffloat-store""".split()
)
"""The ``-f`` options of cc that only change the generated code."""

_CC_EXACT = CC_F_OPTIONS | frozenset(
    """-O0 -O1 -O2 -O3 -Os -Oz -Ofast -Og -g -g0 -std=c99 -std=c11 -std=c17 -std=gnu99 -std=gnu11 -std=gnu17
    -Wall -Wextra -Werror -w -pedantic -m64 -mavx -mavx2 -mfma -msse2 -msse4.2 -mavx512f -mfpmath=sse""".split()
)
_D_I = (re.compile(r"-D" + _NAME_VALUE.pattern), re.compile(r"-I" + _PATH.pattern))
_CC_PATTERNS = (re.compile(rf"-m(arch|tune|cpu)={_VALUE}"), *_D_I)

_NVCC_EXACT = frozenset(
    """-O0 -O1 -O2 -O3 -g -lineinfo -w --use_fast_math -std=c++11 -std=c++14 -std=c++17 -std=c++20
    -fmad=true -fmad=false -ftz=true -ftz=false -prec-div=true -prec-div=false -prec-sqrt=true
    -prec-sqrt=false""".split()
)
_NVCC_PATTERNS = (re.compile(r"(-arch|--gpu-architecture)=(sm|compute)_[0-9]{2,3}[af]?"), *_D_I)

_RUSTC_EXACT = frozenset("-O -g --edition=2015 --edition=2018 --edition=2021 --edition=2024".split())
_RUSTC_CODEGEN = re.compile(
    r"opt-level=[0123sz]|target-cpu=[A-Za-z0-9_.+-]+|target-feature=[+-][A-Za-z0-9_.]+(,[+-][A-Za-z0-9_.]+)*"
    r"|debuginfo=(0|1|2|none|limited|full)|codegen-units=[0-9]{1,4}"
)
_EDITION = re.compile(r"2015|2018|2021|2024")

ALLOWED = {
    "cc": "-O0..-O3, -Os, -Oz, -Ofast, -Og, -march=/-mtune=/-mcpu=CPU, -g, -g0, -std=c99|c11|c17|gnu99|gnu11|gnu17, "
    "code-generation -f options (-ffast-math, -ffp-contract=..., -funroll-loops, -fPIC, ...), -DNAME[=VALUE], "
    "-IPATH, -Wall, -Wextra, -Werror, -w, -pedantic, -m64, -mavx, -mavx2, -mfma, -msse2, -msse4.2, -mavx512f, "
    "-mfpmath=sse",
    "nvcc": "-O0..-O3, -g, -lineinfo, -arch=sm_NN, --use_fast_math, -fmad=/-ftz=/-prec-div=/-prec-sqrt=true|false, "
    "-std=c++11|14|17|20, -DNAME[=VALUE], -IPATH, -w, -Xcompiler CC-FLAGS",
    "rustc": "-O, -g, --edition 2015|2018|2021|2024, -C opt-level=N, -C target-cpu=CPU, -C target-feature=+F, "
    "-C debuginfo=N, -C codegen-units=N",
}
"""One-line summaries of the whitelists, for the messages."""


def _shown(flag: str) -> str:
    return ascii(flag) if len(flag) <= 80 else ascii(flag[:80]) + "..."


def _refuse(flag: str, kind: str, option: str, why: str = "") -> InputError:
    if why:
        return InputError(f"{option}: {_shown(flag)} {why}")
    return InputError(
        f"{option}: {_shown(flag)} is not an allowed flag for {kind} (allowed: {ALLOWED[kind]}; see "
        "symgeom.codegen.flags)"
    )


def check_flags(flags: Sequence[str], kind: str | None, option: str = "--flags") -> list[str]:
    """``flags`` as a list if every flag is allowed for the compiler ``kind`` ("cc", "nvcc", "rustc"; None for a
    target that is not compiled, which takes no flags), else InputError naming the first refused flag and
    ``option`` (see the module docstring for what is allowed)."""
    if isinstance(flags, (str, bytes)) or not isinstance(flags, Sequence):
        raise InputError(f"{option}: give the compiler flags as a list of strings, got {type(flags).__name__}")
    out = list(flags)
    if kind is not None and kind not in KINDS:
        raise InputError(f"unknown compiler kind {kind!r}; use one of {', '.join(KINDS)}")
    i = 0
    while i < len(out):
        f = _plain(out[i], kind, option)
        if kind is None:
            raise _refuse(f, "", option, "is refused: the numpy target is not compiled and takes no flags")
        if f in _PAIRS[kind]:  # the flag takes its value as the next argument
            if i + 1 == len(out):
                raise _refuse(f, kind, option, "needs a value after it")
            _PAIRS[kind][f](f, _plain(out[i + 1], kind, option), option)
            i += 2
        else:
            if not _single_ok(f, kind, option):
                raise _refuse(f, kind, option)
            i += 1
    return out


def _plain(f: object, kind: str | None, option: str) -> str:
    """``f`` if it is a nonempty string of printable characters without whitespace."""
    if not isinstance(f, str):
        raise InputError(f"{option}: compiler flags must be strings, got {type(f).__name__}")
    if not f or any(c.isspace() or not c.isprintable() for c in f):
        raise _refuse(f, kind or "", option, "is empty or contains whitespace or control characters")
    return f


def _cc_single(flag: str) -> bool:
    return flag in _CC_EXACT or any(p.fullmatch(flag) for p in _CC_PATTERNS)


def _check_xcompiler(flag: str, value: str, option: str) -> None:
    """``-Xcompiler A,B``: nvcc passes A and B to the host compiler, so each must be allowed for cc."""
    for part in value.split(","):
        if not _cc_single(part):
            why = f"passes {_shown(part)} to the host compiler, which is not an allowed flag for cc"
            raise _refuse(f"{flag} {value}", "nvcc", option, why)


def _value(kind: str, pattern: re.Pattern):
    def check(flag: str, value: str, option: str) -> None:
        if not pattern.fullmatch(value):
            raise _refuse(f"{flag} {value}", kind, option)

    return check


_PAIRS = {
    "cc": {"-D": _value("cc", _NAME_VALUE), "-I": _value("cc", _PATH)},
    "nvcc": {"-D": _value("nvcc", _NAME_VALUE), "-I": _value("nvcc", _PATH), "-Xcompiler": _check_xcompiler},
    "rustc": {
        "-C": _value("rustc", _RUSTC_CODEGEN),
        "--codegen": _value("rustc", _RUSTC_CODEGEN),
        "--edition": _value("rustc", _EDITION),
    },
}


def _single_ok(flag: str, kind: str, option: str) -> bool:
    if kind == "cc":
        return _cc_single(flag)
    if kind == "nvcc":
        if flag.startswith("-Xcompiler="):
            _check_xcompiler("-Xcompiler", flag[len("-Xcompiler=") :], option)
            return True
        return flag in _NVCC_EXACT or any(p.fullmatch(flag) for p in _NVCC_PATTERNS)
    return flag in _RUSTC_EXACT or (flag.startswith("-C") and bool(_RUSTC_CODEGEN.fullmatch(flag[2:])))


__all__ = ["ALLOWED", "CC_F_OPTIONS", "KINDS", "check_flags"]
