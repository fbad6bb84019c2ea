"""``symgeom oracle --at / --at-file / --side`` and ``symgeom eval`` on the oracle's machinery: chosen exact
parameters (decimals read exactly), one-sided values on knots, the new quantities on the command line, and
hostile parameter lists refused with one line naming the option."""

from __future__ import annotations

import csv
import io as _io
import json

import pytest

from symgeom import io
from tests.cli.inprocess import EXAMPLES, refused, run

CURVE = str(EXAMPLES / "nurbs-curve.json")
SURFACE = str(EXAMPLES / "nurbs-surface.json")


def test_at_gives_the_chosen_parameters_and_both_sides_on_knots():
    rc, out, err = run(["oracle", "--input", CURVE, "--at", "1/3,0.4", "--side", "both", "--quantity", "d2"])
    assert rc == 0, err
    d = json.loads(out)
    assert [(s["parameters"]["exact"], s["side"]) for s in d["samples"]] == [
        (["1/3"], ["left"]),
        (["1/3"], ["right"]),
        (["2/5"], ["-"]),  # the decimal 0.4 read exactly
    ]
    assert d["samples"][0]["parameters"]["is_double"] == [False] and d["seed"] is None
    left, right = d["samples"][0]["values"], d["samples"][1]["values"]
    assert left["dtt_x"]["exact"] != right["dtt_x"]["exact"]  # the double knot 1/3: C1, not C2


def test_left_and_right_match_the_pieces_of_the_spline():
    """At the knot 1/2 the left value is the end of the piece [1/3, 1/2], the right one the start of [1/2, 1]."""
    from flint import fmpq

    C = io.load(CURVE)
    pieces = C.bezier_pieces()
    _rc, out, _ = run(["oracle", "--input", CURVE, "--at", "1/2", "--side", "both", "--quantity", "d1,d2"])
    left, right = json.loads(out)["samples"]
    for sample, (a, b, piece), s in ((left, pieces[1], 1), (right, pieces[2], 0)):
        assert (b if s else a) == fmpq(1, 2)
        d1 = [x / (b - a) for x in piece.derivative()(s)]
        d2 = [x / (b - a) ** 2 for x in piece.derivative().derivative()(s)]
        assert [io.number_from_json(sample["values"][f"dt_{c}"]["exact"]) for c in "xyz"] == d1
        assert [io.number_from_json(sample["values"][f"dtt_{c}"]["exact"]) for c in "xyz"] == d2


def test_at_file_reads_exact_parameters_and_comments(tmp_path):
    f = tmp_path / "at.txt"
    f.write_text("# chosen\n1/3 # a knot\n\n0.1\n")
    rc, out, err = run(["oracle", "--input", CURVE, "--at-file", str(f), "--format", "csv", "--quantity", "kappa"])
    assert rc == 0, err
    rows = list(csv.DictReader(_io.StringIO(out)))
    assert [r["t_exact"] for r in rows] == ["1/3", "1/10"] and [r["side_t"] for r in rows] == ["right", "-"]
    assert all(r["kappa"] and r["kappa_decimal"] for r in rows)
    assert all(float(r["kappa_scale"]) >= abs(float(r["kappa_decimal"])) for r in rows)


def test_surface_at_and_the_shipped_parameter_file():
    rc, out, err = run(
        ["oracle", "--input", SURFACE, "--at", "1/2 2/5;1/4 3/4", "--side", "left", "--quantity", "K,H,k1,k2"]
    )
    assert rc == 0, err
    d = json.loads(out)
    assert [s["side"] for s in d["samples"]] == [["left", "left"], ["-", "-"]]
    for s in d["samples"]:
        k1, k2 = (float(s["values"][n]["decimal"]) for n in ("k1", "k2"))
        K, H = float(s["values"]["K"]["decimal"]), float(s["values"]["H"]["decimal"])
        assert k1 >= k2 and k1 * k2 == pytest.approx(K, rel=1e-12) and (k1 + k2) / 2 == pytest.approx(H, rel=1e-12)
    rc, out, err = run(["oracle", "--input", CURVE, "--at-file", str(EXAMPLES / "oracle-params.txt")])
    assert rc == 0 and json.loads(out)["points"] == 5


def test_eval_shares_the_oracle():
    rc, out, err = run(["eval", "--input", CURVE, "--at", "1/3", "--side", "both", "--quantity", "torsion", "--json"])
    assert rc == 0, err
    rows = json.loads(out)
    assert [r["side"] for r in rows] == [["left"], ["right"]]
    assert all(isinstance(x, str) for r in rows for x in r["decimal"])
    assert rows[0]["values"]["torsion"]["exact"] != rows[1]["values"]["torsion"]["exact"]
    rc, out, err = run(["eval", "--input", CURVE, "--at", "1/3", "--quantity", "kappa"])
    assert rc == 0 and "kappa = " in out and "(right)" in out


@pytest.mark.parametrize(
    ("argv", "fragments"),
    [
        (["oracle", "--input", CURVE, "--at", "2"], ("--at", "outside the domain")),
        (["oracle", "--input", CURVE, "--at", "1/2", "--points", "3"], ("--points", "--at")),
        (["oracle", "--input", CURVE], ("--points", "--at-file")),
        (["oracle", "--input", CURVE, "--at", "1/2,,1/3"], ("--at",)),
        (["oracle", "--input", CURVE, "--at", "I"], ("--at",)),
        (["oracle", "--input", CURVE, "--at", "sqrt(2)/2", "--quantity", "d1"], ()),
        (["oracle", "--input", SURFACE, "--at", "1/2"], ("--at", "'u v'")),
        (["oracle", "--input", SURFACE, "--at", "1/2 1/2 1/2"], ("--at",)),
        (["oracle", "--input", CURVE, "--at", "1/2", "--quantity", "K"], ("K",)),
        (["oracle", "--input", CURVE, "--at", "1/2", "--quantity", "d9"], ("d9",)),
        (["oracle", "--input", SURFACE, "--at", "1/2 1/2", "--quantity", "torsion"], ("torsion",)),
        (["oracle", "--input", str(EXAMPLES / "curve.json"), "--at", "1/2", "--quantity", "torsion"], ("3-D",)),
        (["oracle", "--input", CURVE, "--at", "1/2", "--side", "middle"], ("--side",)),
        (["eval", "--input", CURVE, "--at", "1/2", "--quantity", "nope"], ("nope",)),
        (["eval", "--input", CURVE, "--at", "1/2", "--digits", "0"], ("--digits",)),
    ],
)
def test_hostile_parameters_are_refused(argv, fragments):
    if "sqrt(2)/2" in argv:  # an algebraic parameter is exact: accepted
        rc, out, _err = run(argv)
        assert rc == 0 and "sqrt(2)" in json.loads(out)["samples"][0]["parameters"]["exact"][0]
        return
    refused(argv, *fragments)


@pytest.mark.parametrize(
    ("content", "fragment"),
    [
        (b"", "no parameter"),
        (b"# only a comment\n", "no parameter"),
        (b"1/2\nabc\n", "line 2"),
        (b"\xff\xfe\n", "UTF-8"),
        (b"1/2\n" * 100_001, "at most"),
        (b"1 2\n", "line 1"),
    ],
)
def test_hostile_at_files_are_refused(tmp_path, content, fragment):
    f = tmp_path / "at.txt"
    f.write_bytes(content)
    refused(["oracle", "--input", CURVE, "--at-file", str(f)], "--at-file", fragment)


def test_at_file_that_is_missing_or_a_folder(tmp_path):
    refused(["oracle", "--input", CURVE, "--at-file", str(tmp_path / "none.txt")], "--at-file")
    refused(["oracle", "--input", CURVE, "--at-file", str(tmp_path)], "--at-file")
