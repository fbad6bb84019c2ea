"""The RS-274 writer: header, rapids, plunges, four decimals, tool-tip coordinates, rough block, parser."""

from __future__ import annotations

import re
from types import SimpleNamespace

from flint import fmpq
from hypothesis import given
from hypothesis import strategies as st

from symgeom.machining.gcode import Program, RoughBlock, fmt, parse, round4, write

LINE = re.compile(
    r"^(\(.*\)|G21|G90|G17|G94|M3 S\d+|M5|M30|M0 \(.*\)|G0 Z-?\d+\.\d{4}|G0 X-?\d+\.\d{4} Y-?\d+\.\d{4}|"
    r"G1 Z-?\d+\.\d{4} F\d+|G1 X-?\d+\.\d{4} Y-?\d+\.\d{4} Z-?\d+\.\d{4} F\d+)$"
)


def _program(**kw):
    run1 = [(fmpq(0), fmpq(0), fmpq(1)), (fmpq(1, 3), fmpq(-1, 7), fmpq(2, 3)), (fmpq(1), fmpq(0), fmpq(1))]
    run2 = [(fmpq(5), fmpq(5), fmpq(-1, 20000)), (fmpq(6), fmpq(5), fmpq(0))]
    return Program(
        tool_radius=fmpq(3), safe_z=fmpq(8), feed=600, plunge_feed=150, spindle=12000, runs=[run1, run2], **kw
    )


def test_every_line_has_the_issue_format():
    text = write(_program())
    lines = text.splitlines()
    assert lines[2:8] == ["G21", "G90", "G17", "G94", "M3 S12000", "G0 Z8.0000"]
    assert lines[-2:] == ["M5", "M30"]
    for line in lines:
        assert LINE.match(line), line
    # each run: rapid above its start, plunge at the plunge feed, cutting moves at the feed, retract
    i = lines.index("G0 X5.0000 Y5.0000")
    assert lines[i + 1] == "G1 Z-0.0001 F150"  # half away from zero
    assert lines[i + 2] == "G1 X6.0000 Y5.0000 Z0.0000 F600"
    assert lines[i + 3] == "G0 Z8.0000"
    assert "-0.0000" not in text


def test_parse_reads_back_the_rounded_points():
    moves = parse(write(_program()))
    cuts = [(a, b) for kind, a, b in moves if kind == "G1"]
    assert cuts[1] == ((0.0, 0.0, 1.0), (0.3333, -0.1429, 0.6667))
    assert all(kind == "G0" for kind, a, b in moves if b[2] == 8.0 and a[2] != 8.0)


@given(st.fractions(min_value=-(10**6), max_value=10**6))
def test_round4_is_within_half_a_unit(x):
    q = fmpq(x.numerator, x.denominator)
    r = round4(q)
    assert abs(r - q) <= fmpq(1, 20000)
    assert (r * 10000).q == 1
    assert float(fmt(r)) == float(r)


def test_rough_block_comes_first_and_pauses_for_the_tool_change():
    level = SimpleNamespace(
        z=1.5,
        loops=[[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 0.0)], [(0.5, 0.5), (0.6, 0.5), (0.5, 0.5)]],
        links=[False, True],
    )
    text = write(_program(rough=RoughBlock([level], 2.0)))
    lines = text.splitlines()
    first_finish = lines.index(
        "G0 X0.0000 Y0.0000", lines.index("M0 (change to the finishing ball-end mill, then resume)")
    )
    rough = lines[:first_finish]
    assert "G1 Z1.5000 F150" in rough
    assert "G1 X0.5000 Y0.5000 Z1.5000 F600" in rough  # linked, no retract between the loops
    for line in lines:
        assert LINE.match(line), line
