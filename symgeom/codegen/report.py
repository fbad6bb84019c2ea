"""A generated kernel with its files and its report (``report.json``), and :func:`generate`, the one call.

``report.json`` (format ``symgeom-codegen-report/1``, :meth:`GeneratedKernel.report`) holds what was generated,
the strategy and why, the operation counts, the proof, the promised bound with its model and derivation, and the
verification (compiler, flags, test points, measured errors, error / bound ratios, timing).
:meth:`GeneratedKernel.write` writes the folder atomically (:func:`write_folder`).

>>> float_up(fmpq(1, 3)) == math.nextafter(1 / 3, 1), float_up(fmpq(1, 10)) == 0.1
(True, True)
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import secrets
import shutil
import signal
import stat
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from flint import fmpq

import symgeom
from symgeom.codegen.backends import backend
from symgeom.codegen.expression import check_identifier
from symgeom.codegen.harness import VerificationReport, check_kernel_name, verify
from symgeom.codegen.kernel import Kernel, build_kernel
from symgeom.errors import InputError

FORMAT = "symgeom-codegen-report/1"

MODEL = (
    "IEEE 754 binary64, round to nearest: fl(x op y) = (x op y)(1 + d) + e, |d| <= 2^-53, e = 0 for + and -, "
    "|e| <= 2^-1074 for * and / (gradual underflow); constants rounded once to nearest; no overflow (every "
    "intermediate magnitude is bounded below 2^1000); no reassociation; FMA contraction allowed"
)

DERIVATION = (
    "forward error analysis of the printed program from its exact constants: every node z carries an error "
    "bound E_z >= |computed z - exact z| and a magnitude M_z >= |z|, with E = (E_a + E_b)(1 + u) + u M_z for "
    "sums, E = (M_a E_b + M_b E_a + E_a E_b)(1 + u) + u M_a M_b + eta for products (exact for powers of two), "
    "and E = [(E_X |W| + |X| E_W) / (|W| (|W| - E_W))](1 + u) + u |X/W| + eta for the final quotients; E and M "
    "are polynomials in the parameters, bounded on the domain by their Bernstein coefficients on 4 x 4 "
    "sub-boxes, and |W| from below by a certified subdivision of its Bernstein net (symgeom.codegen.bounds; "
    "the rules are proved by `symgeom verify higham2002 symgeom.codegen`)"
)


def float_up(x: fmpq) -> float:
    """The smallest double >= x (a bound printed as a float stays a bound)."""
    f = float(x)
    return math.nextafter(f, math.inf) if fmpq(*f.as_integer_ratio()) < x else f


@dataclass
class GeneratedKernel:
    kernel: Kernel
    target: str
    name: str
    files: dict[str, str]
    verification: VerificationReport | None = None

    def report(self) -> dict:
        k = self.kernel
        be = backend(self.target)
        return {
            "format": FORMAT,
            "symgeom": symgeom.__version__,
            "name": self.name,
            "target": self.target,
            "language": be.language,
            "files": sorted(self.files),
            "build": be.compile_hint(self.name),
            **k.describe(),
            "strategy": {"name": k.strategy, **k.choice},
            "operations": k.operation_counts(),
            "proof": k.proof,
            "bound": {
                "absolute": [float_up(x) for x in k.absolute_bound],
                "outputs": list(k.outputs),
                "meaning": "for every point of the domain, |computed - exact| <= absolute[c] for output c",
                "model": MODEL,
                "derivation": DERIVATION,
                "per_piece": {
                    ",".join(str(i) for i in idx): [float_up(x) for x in b.absolute]
                    for idx, b in sorted(k.bounds.items())
                },
            },
            "verification": self.verification.to_json() if self.verification else {"status": "not run"},
        }

    def write(self, directory: str | Path) -> list[Path]:
        """Write the source files and ``report.json`` into the folder ``directory`` with :func:`write_folder`; its
        parents are created if needed. Returns the paths written."""
        write_folder(directory, {**self.files, "report.json": json.dumps(self.report(), indent=2) + "\n"})
        out = Path(directory)
        return [out / f for f in sorted(self.files)] + [out / "report.json"]


def shown_path(p: str | Path) -> str:
    """A path as text for a one-line message (escaped when it holds line breaks or other control characters)."""
    t = str(p)
    return t if t.isprintable() else ascii(t)


def check_output_folder(directory: str | Path) -> Path:
    """The resolved path of ``directory`` if :func:`write_folder` may write it: not the file system root, not a
    file, not holding the current folder, and new, empty or an earlier output of ``symgeom codegen`` (a
    ``report.json`` of this format), so that replacing it loses nothing else. InputError otherwise."""
    what = f"the output folder {shown_path(directory)}"
    try:
        target = Path(directory).resolve()
    except (OSError, RuntimeError) as err:  # RuntimeError: a loop of symbolic links
        raise InputError(f"{what} cannot be resolved: {err}") from None
    if target.parent == target:
        raise InputError(f"{what} is the root of the file system; choose a new folder")
    with contextlib.suppress(OSError):
        cwd = Path.cwd().resolve()
        if cwd == target or target in cwd.parents:
            raise InputError(f"{what} holds the current folder, which it would replace; choose a new folder")
    if os.path.lexists(target):
        if not target.is_dir():
            raise InputError(f"{what} exists and is not a folder; choose a new folder")
        try:
            with os.scandir(target) as it:
                empty = next(it, None) is None
        except OSError as err:
            raise InputError(f"cannot read {what}: {err.strerror}") from None
        if not empty and not _is_earlier_output(target):
            raise InputError(
                f"{what} exists and is not an output of symgeom codegen (no report.json), so it is not replaced; "
                "choose a new or empty folder"
            )
    return target


def _is_earlier_output(folder: Path) -> bool:
    try:
        d = json.loads((folder / "report.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return isinstance(d, dict) and d.get("format") == FORMAT


def write_folder(directory: str | Path, texts: dict[str, str]) -> Path:
    """Create the folder ``directory`` holding the files ``texts`` ({plain file name: text}, UTF-8), atomically:
    the files are written into a fresh temporary folder in the same parent, which is then renamed to
    ``directory``; an existing ``directory`` (see :func:`check_output_folder`) is renamed aside first and removed
    once the new one is in place. On any error or interrupt the destination is left as it was (put back if it
    was moved) and the temporary folders are removed. Returns the resolved destination."""
    for name in texts:
        if not name or Path(name).name != name or name in (".", "..") or not name.isprintable():
            raise InputError(f"internal: {name!r} is not a plain file name")
    target = check_output_folder(directory)
    parent = target.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise InputError(f"cannot create {shown_path(parent)}: {err.strerror}") from None
    new = _fresh_folder(parent, target.name, "new")
    try:
        try:
            if target.is_dir():
                os.chmod(new, stat.S_IMODE(target.stat().st_mode))
            for name, text in texts.items():
                (new / name).write_text(text, encoding="utf-8")
        except OSError as err:
            raise InputError(f"cannot write {shown_path(directory)}: {err.strerror or err}") from None
        with _interrupts_deferred():
            _install(new, target)
    finally:
        if new.exists():
            shutil.rmtree(new, ignore_errors=True)
    return target


def _fresh_folder(parent: Path, name: str, tag: str) -> Path:
    """A new empty folder ``.NAME.symgeom-TAG-XXXXXXXX`` in ``parent`` (created with the process's umask)."""
    for _ in range(64):
        p = parent / f".{name[:96]}.symgeom-{tag}-{secrets.token_hex(4)}"
        try:
            os.mkdir(p)
        except FileExistsError:
            continue
        except OSError as err:
            raise InputError(f"cannot create a folder in {shown_path(parent)}: {err.strerror}") from None
        return p
    raise InputError(f"cannot create a temporary folder in {shown_path(parent)}")


def _install(new: Path, target: Path) -> None:
    """Rename ``new`` to ``target``, replacing an existing ``target`` (moved aside, then removed)."""
    if not os.path.lexists(target):
        try:
            os.rename(new, target)
        except OSError as err:
            raise InputError(f"cannot create {shown_path(target)}: {err.strerror}") from None
        return
    holder = _fresh_folder(target.parent, target.name, "old")
    previous = holder / "previous"
    try:
        os.rename(target, previous)
        os.rename(new, target)
    except BaseException as err:
        if os.path.lexists(previous) and not os.path.lexists(target):
            os.rename(previous, target)
        shutil.rmtree(holder, ignore_errors=True)
        if isinstance(err, OSError):
            raise InputError(f"cannot replace {shown_path(target)}: {err.strerror}") from None
        raise
    shutil.rmtree(holder, ignore_errors=True)


@contextlib.contextmanager
def _interrupts_deferred() -> Iterator[None]:
    """Hold back SIGINT (KeyboardInterrupt) until the block is done, when running in the main thread: the
    renames that replace a folder are not cut in half."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    try:
        old = signal.signal(signal.SIGINT, lambda signum, frame: caught.append(signum))
    except (ValueError, OSError):  # no signal handling here (e.g. an embedded interpreter)
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)
    if caught:  # deliver it now, as the previous handler would have
        if callable(old):
            old(signal.SIGINT, None)
        elif old == signal.SIG_DFL:
            os.kill(os.getpid(), signal.SIGINT)


def generate(
    obj: Any,
    target: str = "c",
    name: str = "kernel",
    quantity: str = "point",
    strategy: str = "auto",
    tolerance: Any = None,
    check: bool = True,
    points: int = 512,
    seed: int = 0,
    flags: list[str] | None = None,
    time_points: int = 200_000,
    raise_on_failure: bool = True,
    on_stage: Callable[[str], None] | None = None,
) -> GeneratedKernel:
    """Build the kernel, print it for ``target`` and (``check``) verify it: compile, run at ``points`` test
    points against the exact values and time it. A kernel whose error exceeds its bound raises
    VerificationError (or, with ``raise_on_failure=False``, carries ``status: "failed"``). ``on_stage`` is told
    what starts (progress)."""
    check_identifier(name, "kernel name")
    be = backend(target)
    if on_stage is not None:
        on_stage(f"{name}: building, proving and bounding the kernel")
    kernel = build_kernel(obj, quantity, strategy, tolerance=tolerance)
    check_kernel_name(name, kernel, target)
    files = be.render(kernel, name)
    rep = None
    if check:
        if on_stage is not None:
            on_stage(f"{name}: compiling and measuring on {points} points")
        rep = verify(kernel, target, name, files, points, seed, flags, time_points, raise_on_failure=raise_on_failure)
    return GeneratedKernel(kernel, target, name, files, rep)


__all__ = [
    "DERIVATION",
    "FORMAT",
    "MODEL",
    "GeneratedKernel",
    "check_output_folder",
    "float_up",
    "generate",
    "shown_path",
    "write_folder",
]
