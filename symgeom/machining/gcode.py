"""An RS-274 (G-code) writer for 3-axis ball-end toolpaths, as LinuxCNC and grbl read it.

Format (issue 16): a header ``G21`` (millimetres; model units are taken as mm), ``G90`` (absolute), ``G17`` (XY
plane), ``G94`` (feed per minute), spindle on ``M3 S..``; rapid ``G0`` to the safe height between passes, the
plunge ``G1 Z.. F<plunge feed>``, cutting moves ``G1 X.. Y.. Z.. F<feed>`` with four decimals, ``M5`` and
``M30`` at the end. Coordinates are those of the **tool tip** (the lowest point of the ball: the ball centre
minus R in z). Coordinates are rounded exactly (from rationals) to multiples of 10^-4, half away from zero;
the rounding moves a point by at most 5e-5 sqrt(3) (:data:`ROUNDING`). Rough levels (if any) come first, each
loop entered by a rapid above its first point and a plunge (or linked straight from the previous loop),
then ``M5``, ``M0`` (a pause to change to the
finishing tool) and ``M3`` again.

>>> from flint import fmpq
>>> p = Program(tool_radius=fmpq(3), safe_z=fmpq(10), feed=600, plunge_feed=200, spindle=10000,
...             runs=[[(fmpq(0), fmpq(0), fmpq(1)), (fmpq(1, 3), fmpq(0), fmpq(1))]])
>>> print(write(p))  # doctest: +NORMALIZE_WHITESPACE
(symgeom toolpath: 3-axis ball-end mill, tool radius 3.0000 mm, tool-tip coordinates)
(shank out of scope: only the ball is checked against the part)
G21
G90
G17
G94
M3 S10000
G0 Z10.0000
G0 X0.0000 Y0.0000
G1 Z1.0000 F200
G1 X0.3333 Y0.0000 Z1.0000 F600
G0 Z10.0000
M5
M30
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from flint import fmpq, fmpz

ROUNDING = 5e-5 * 3**0.5
"""The largest displacement of a point by the rounding of its three coordinates to four decimals."""


def round4(x: Any) -> fmpq:
    """x rounded to a multiple of 10^-4, half away from zero (exact).

    >>> round4(fmpq(1, 3)), round4(fmpq(-1, 20000))
    (3333/10000, -1/10000)
    """
    q = fmpq(x) * 10000
    p, d = int(q.p), int(q.q)
    k, r = divmod(abs(p), d)
    if 2 * r >= d:
        k += 1
    return fmpq(fmpz(k if p >= 0 else -k), 10000)


def fmt(x: Any) -> str:
    """Four decimals of an exact multiple of 10^-4 (or any rational, rounded first); never ``-0.0000``."""
    q = round4(x)
    n = int(q * 10000)
    sign = "-" if n < 0 else ""
    n = abs(n)
    return f"{sign}{n // 10000}.{n % 10000:04d}"


@dataclass
class RoughBlock:
    """Rough levels to cut before the finishing passes (:class:`symgeom.machining.rough.RoughLevel`: tool-tip
    ``z``, closed tool-centre ``loops`` whose last point repeats the first, ``links``: go straight to the next
    loop at the level instead of retracting)."""

    levels: Sequence[Any]
    tool_radius: float
    note: str = ""


@dataclass
class Program:
    """A finishing program: runs of rounded tool-tip points (each run is cut without lifting)."""

    tool_radius: fmpq
    safe_z: fmpq
    feed: Any
    plunge_feed: Any
    spindle: Any
    runs: list[list[tuple[fmpq, fmpq, fmpq]]] = field(default_factory=list)
    rough: RoughBlock | None = None


def _num(x: Any) -> str:
    q = fmpq(x) if not isinstance(x, float) else None
    if q is not None and q.q == 1:
        return str(int(q))
    return fmt(q if q is not None else fmpq(round(x * 10000), 10000))


def write(program: Program) -> str:
    """The G-code text of a program (see the module docstring)."""
    R = program.tool_radius
    safe = fmt(program.safe_z)
    F, PF = _num(program.feed), _num(program.plunge_feed)
    lines = [
        f"(symgeom toolpath: 3-axis ball-end mill, tool radius {fmt(R)} mm, tool-tip coordinates)",
        "(shank out of scope: only the ball is checked against the part)",
        "G21",
        "G90",
        "G17",
        "G94",
        f"M3 S{_num(program.spindle)}",
        f"G0 Z{safe}",
    ]
    if program.rough is not None and program.rough.levels:
        rb = program.rough
        lines.append(f"(rough cutting: flat end mill, tool radius {_f(rb.tool_radius)} mm{rb.note})")
        for level in rb.levels:
            zt = _f(level.z)
            links = list(getattr(level, "links", [])) or [False] * len(level.loops)
            for i, loop in enumerate(level.loops):
                if not loop:
                    continue
                x0, y0 = loop[0]
                if i > 0 and links[i]:
                    lines.append(f"G1 X{_f(x0)} Y{_f(y0)} Z{zt} F{F}")
                else:
                    if i > 0:
                        lines.append(f"G0 Z{safe}")
                    lines.append(f"G0 X{_f(x0)} Y{_f(y0)}")
                    lines.append(f"G1 Z{zt} F{PF}")
                for x, y in loop[1:]:
                    lines.append(f"G1 X{_f(x)} Y{_f(y)} Z{zt} F{F}")
            lines.append(f"G0 Z{safe}")
        lines += ["M5", "M0 (change to the finishing ball-end mill, then resume)", f"M3 S{_num(program.spindle)}"]
        lines.append(f"G0 Z{safe}")
    for run in program.runs:
        if len(run) < 2:
            continue
        x, y, z = run[0]
        lines.append(f"G0 X{fmt(x)} Y{fmt(y)}")
        lines.append(f"G1 Z{fmt(z)} F{PF}")
        for x, y, z in run[1:]:
            lines.append(f"G1 X{fmt(x)} Y{fmt(y)} Z{fmt(z)} F{F}")
        lines.append(f"G0 Z{safe}")
    lines += ["M5", "M30"]
    return "\n".join(lines) + "\n"


def _f(x: float) -> str:
    return fmt(fmpq(round(float(x) * 10000), 10000))


def parse(text: str) -> list[tuple[str, tuple[float, float, float], tuple[float, float, float]]]:
    """The moves of a G-code text as (kind, from, to) with kind 'G0' or 'G1' (tool-tip coordinates; absolute
    mode, modal motion and coordinates). Comments in parentheses and unknown words are ignored.

    >>> parse("G0 Z5\\nG0 X1 Y2\\nG1 Z0 F100\\nG1 X2")[2:]
    [('G1', (1.0, 2.0, 5.0), (1.0, 2.0, 0.0)), ('G1', (1.0, 2.0, 0.0), (2.0, 2.0, 0.0))]
    """
    pos = [0.0, 0.0, 0.0]
    mode = "G0"
    moves = []
    for raw in text.splitlines():
        line = raw.split(";")[0]
        while "(" in line and ")" in line:
            a, b = line.index("("), line.index(")")
            line = line[:a] + " " + line[b + 1 :]
        words = line.upper().split()
        new = list(pos)
        moved = False
        for w in words:
            letter, value = w[:1], w[1:]
            if letter == "G" and value in ("0", "00", "1", "01"):
                mode = "G0" if value in ("0", "00") else "G1"
            elif letter in "XYZ" and value:
                new["XYZ".index(letter)] = float(value)
                moved = True
        if moved:
            moves.append((mode, tuple(pos), tuple(new)))
            pos = new
    return moves


__all__ = ["ROUNDING", "Program", "RoughBlock", "fmt", "parse", "round4", "write"]
