"""``symgeom bench`` reports honestly (issue 18, item 6): every figure is the median of at least five interleaved
runs, shown with its spread; the text, JSON and Markdown reports carry every timing, ratio and goal (met or not)
and a header naming the machine and the date; the algebra cases cross-check every method exactly; hostile
options exit 2 with one line. No timing is asserted (speed is measured only by ``symgeom bench`` itself)."""

from __future__ import annotations

import datetime
import inspect
import json
import re

import pytest
from flint import fmpq, fmpq_poly
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.bench import algebra, analysis, canal, canal_curvature, harness, isotropic, march, occt, report
from symgeom.bench.harness import MIN_RUNS, CaseResult, Timing, goal, time_interleaved
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.cli.main import main
from symgeom.errors import VerificationError


def _synthetic() -> list[CaseResult]:
    a = CaseResult(
        "alpha",
        "a synthetic case | with a pipe",
        [Timing("symgeom |L^| fast", 1.5, 1.25, 2.0, 5), Timing("baseline slow", 300.0, 250.0, 12500.0, 7)],
        {"baseline / symgeom": 200.0, "symgeom / flint": 2.5, "informative one": 0.5},
        {
            "baseline / symgeom >= 20": goal(200.0, ">=", 20, of="baseline / symgeom"),
            "symgeom / flint <= 2": goal(2.5, "<=", 2, of="symgeom / flint"),
            "time per spine <= 3 s": goal(4.0, "<=", 3, of="symgeom |L^| fast"),
        },
        ["a note"],
    )
    b = CaseResult("beta", "no goals", [Timing("only one", 0.01234, 0.01, 0.05, 5)], {}, {}, [])
    return [a, b]


def _rows(md: str) -> list[list[str]]:
    """The cells of the Markdown table rows (escaped pipes are not separators)."""
    rows = []
    for line in md.splitlines():
        if line.startswith("| ") and not line.startswith("|---"):
            cells = re.split(r"(?<!\\)\|", line.strip())[1:-1]
            rows.append([c.strip() for c in cells])
    return rows


META = {
    "date": "2026-12-21 18:00 UTC",
    "cpu": "Test CPU",
    "cores_available": 2,
    "cores_total": 4,
    "load_average": [0.5, 0.25, 0.1],
    "python": "3.11",
    "python-flint": "0.9",
    "numpy": "2.4",
    "sympy": "1.14",
    "symgeom": "0.1",
    "min_runs": 5,
    "rounds": 7,
    "command": "symgeom bench --markdown",
}


# -- the report formatter on synthetic results ------------------------------------------------------------------


def test_markdown_has_every_timing_ratio_and_goal_with_spread():
    md = report.markdown(_synthetic(), META)
    rows = _rows(md)
    assert rows[0] == ["case", "what", "median", "spread (min-max)", "runs", "goal"]
    assert all(len(r) == 6 for r in rows), rows  # the pipe in a name is escaped, not a new column
    body = {(r[0], r[1]): r for r in rows[1:]}
    assert body[("alpha", "symgeom \\|L^\\| fast")][2:5] == ["1.50 ms", "1.25-2.00 ms", "5"]
    assert body[("alpha", "baseline slow")][2:5] == ["300 ms", "0.250-12.5 s", "7"]
    assert body[("beta", "only one")][2:5] == ["0.0123 ms", "0.0100-0.0500 ms", "5"]
    # every ratio, with its goal; a missed goal is shown, never dropped
    assert body[("alpha", "ratio baseline / symgeom")][5] == ">= 20: met"
    assert body[("alpha", "ratio symgeom / flint")][5] == "<= 2: **not met**"
    assert body[("alpha", "ratio informative one")][5] == "informative"
    assert body[("alpha", "goal time per spine <= 3 s")][2] == "4.00"
    assert body[("alpha", "goal time per spine <= 3 s")][5] == "<= 3: **not met**"
    assert len(rows) == 1 + 2 + 3 + 1 + 1
    # the header: machine, versions, date, rounds, the command; the notes and the missed goals
    head = md.splitlines()[0]
    for text in ("2026-12-21 18:00 UTC", "Test CPU", "2 of 4 cores", "load average 0.5 0.25 0.1", "Python 3.11"):
        assert text in head
    for text in ("python-flint 0.9", "numpy 2.4", "sympy 1.14", "median of 7 interleaved rounds"):
        assert text in head
    assert "`symgeom bench --markdown`" in md and "  - a note" in md
    assert "Goals not met: alpha: symgeom / flint <= 2; alpha: time per spine <= 3 s." in md


def test_text_report_shows_every_timing_with_its_spread():
    a = _synthetic()[0]
    lines = report.text_lines(a)
    assert lines[0] == "== alpha: a synthetic case | with a pipe"
    assert "1.50 ms  [1.25-2.00 ms]  n=5" in lines[1] and "300 ms  [0.250-12.5 s]  n=7" in lines[2]
    assert any("ratio symgeom / flint" in x and "goal <= 2: NOT MET" in x for x in lines)
    assert any("ratio informative one" in x and "(informative)" in x for x in lines)
    assert any(x.startswith("   goal  time per spine <= 3 s") and "NOT MET" in x for x in lines)
    head = report.header_lines(META)
    assert "Test CPU" in head[0] and "2026-12-21 18:00 UTC" in head[0] and "numpy 2.4" in head[1]


def test_json_report_has_the_spread_of_every_timing_and_the_header():
    d = json.loads(json.dumps(report.to_json(_synthetic(), META)))
    assert d["meta"] == META
    timings = [t for c in d["cases"] for t in c["timings"]]
    assert len(timings) == 3
    for t in timings:
        assert set(t) == {"name", "median_ms", "min_ms", "max_ms", "runs"}
        assert t["min_ms"] <= t["median_ms"] <= t["max_ms"]
    assert d["cases"][0]["goals"]["symgeom / flint <= 2"] == {
        "value": 2.5,
        "target": "<= 2",
        "met": False,
        "of": "symgeom / flint",
    }


def test_machine_header_names_the_machine_and_the_date():
    m = report.machine(3, ["product", "--repeat", "3"])
    assert m["rounds"] == MIN_RUNS and report.machine(9)["rounds"] == 9
    assert m["cpu"] and m["cores_available"] >= 1 and m["command"] == "symgeom bench product --repeat 3"
    for k in ("python", "python-flint", "numpy", "sympy", "symgeom"):
        assert re.match(r"^\d+(\.\d+)*", m[k]), (k, m[k])
    when = datetime.datetime.strptime(m["date"], "%Y-%m-%d %H:%M UTC").replace(tzinfo=datetime.UTC)
    assert abs((datetime.datetime.now(datetime.UTC) - when).total_seconds()) < 600


def test_goals_are_matched_to_their_ratios():
    r = CaseResult(
        "c",
        "d",
        [],
        {"a / b": 2.0, "c / d": 2.0},
        {"a / b >= 3": goal(2.0, ">=", 3), "other": goal(2.0, "<=", 5), "named": goal(2.0, ">=", 1, of="c / d")},
    )
    ratios, free = report.goal_rows(r)
    assert [(k, g["target"] if g else None) for k, _v, g in ratios] == [("a / b", ">= 3"), ("c / d", ">= 1")]
    assert [k for k, _g in free] == ["other"]  # same value, but its key names no ratio: its own row
    with pytest.raises(ValueError):
        goal(1.0, "==", 1)


# -- the harness -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("repeat, rounds", [(1, MIN_RUNS), (MIN_RUNS, MIN_RUNS), (8, 8)])
def test_time_interleaved_rotates_the_order_and_runs_at_least_five_rounds(repeat, rounds):
    order: list[str] = []
    calls = [(name, lambda name=name: order.append(name) or name.upper()) for name in "abc"]
    timed = time_interleaved(calls, repeat)
    assert [(t.name, res) for t, res in timed] == [("a", "A"), ("b", "B"), ("c", "C")]
    assert all(t.runs == rounds and t.min_ms <= t.median_ms <= t.max_ms for t, _ in timed)
    assert order[:3] == ["a", "b", "c"]  # the warm-up
    firsts = [order[3 + 3 * r] for r in range(rounds)]
    assert set(firsts) == {"a", "b", "c"}  # no method always runs first
    assert all(sorted(order[3 + 3 * r : 6 + 3 * r]) == ["a", "b", "c"] for r in range(rounds))


OWNED = [algebra, analysis, canal, canal_curvature, isotropic, march, occt]


@pytest.mark.parametrize("module", OWNED, ids=lambda m: m.__name__)
def test_every_case_times_with_time_interleaved(module):
    src = inspect.getsource(module)
    assert "time_interleaved(" in src and "time_call" not in src and "perf_counter() - t0) * 1" not in src


# -- the algebra cases: exact cross-checks, at small sizes ---------------------------------------------------------

rationals = st.builds(fmpq, st.integers(-1000, 1000), st.integers(1, 1000))


@settings(max_examples=40, deadline=None)
@given(st.lists(rationals, min_size=1, max_size=12))
def test_power_from_bernstein_is_to_monomial(b):
    assert algebra.power_from_bernstein(b) == fmpq_poly(BezierCurve([[x] for x in b]).to_monomial()[0])


@settings(max_examples=20, deadline=None)
@given(st.integers(0, 4), st.integers(0, 4), st.data())
def test_power_from_bernstein_net_is_to_monomial(m, n, data):
    net = [[[data.draw(rationals)] for _ in range(n + 1)] for _ in range(m + 1)]
    expected = algebra.SURFACE_CTX.from_dict(dict(BezierSurface(net).to_monomial()[0].items()))
    assert algebra.power_from_bernstein_net(net) == expected


def _check_case(r: CaseResult, methods: int) -> None:
    assert len(r.timings) == methods and all(t.runs >= MIN_RUNS for t in r.timings)
    assert all(t.min_ms <= t.median_ms <= t.max_ms for t in r.timings)
    named = {g["of"] for g in r.goals.values()}
    assert named <= set(r.ratios), (named, r.ratios)
    assert _rows(report.markdown_table([r]))[1:][: len(r.timings)] != []


def test_small_algebra_cases_cross_check_every_method():
    r = algebra.bench_product_32(1, (3, 2))
    _check_case(r, 6)
    assert "symgeom / fmpq_mpoly <= 2" in r.goals and "nets in / product" in r.ratios
    r = algebra.bench_curve_product(1, (6, 9))
    _check_case(r, 10)
    assert list(r.goals) == ["symgeom / fmpq_poly (degree 6) <= 2"]
    r = algebra.bench_derivative(1, ((2, 3), (1, 1)))
    _check_case(r, 6)
    assert len(r.goals) == 2 and all(g["target"] == ">= 1" for g in r.goals.values())
    r = algebra.bench_composition(1, ((3, 2),))
    _check_case(r, 3)
    assert "sympy_poly / symgeom (degree 3 of degree 2) >= 1" in r.goals


def test_the_cross_check_catches_a_wrong_product(monkeypatch):
    monkeypatch.setattr(BezierCurve, "__mul__", lambda self, other: self.elevate(other.degree))
    with pytest.raises(VerificationError, match="curve product"):
        algebra.bench_curve_product(1, (3, 4))


def test_the_cross_check_catches_a_wrong_derivative(monkeypatch):
    real = BezierSurface.derivative
    monkeypatch.setattr(BezierSurface, "derivative", lambda self, d=0: real(self, d).scale(2))
    with pytest.raises(VerificationError, match="derivative"):
        algebra.bench_derivative(1, ((2, 2),))


@pytest.mark.skipif(not occt.have_ocp(), reason="needs the cad extra (OCP)")
def test_occt_rows_are_interleaved_medians(tmp_path):
    conf = next(c for c in occt.CONFIGURATIONS if c.name == "plane/cone coaxial")
    row = occt.run_configuration(conf, 1, tmp_path)
    for t in (row["occt"]["time"], row["symgeom"]["time"], row["symgeom"]["construct_time"]):
        assert t["runs"] == MIN_RUNS and t["min_ms"] <= t["median_ms"] <= t["max_ms"]


# -- the command line ----------------------------------------------------------------------------------------------


def test_bench_markdown_command_has_every_timing(capsys):
    assert main(["--quiet", "bench", "product", "--markdown", "--repeat", "1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("Measured ") and "cores available" in out and "python-flint" in out
    rows = _rows(out)
    timing_rows = [r for r in rows[1:] if r[4]]
    assert len(timing_rows) == 7 and all(r[0] == "product" and r[4] == str(MIN_RUNS) for r in timing_rows)
    assert all(re.fullmatch(r"[0-9.]+-[0-9.]+ (ms|s)", r[3]) for r in timing_rows)
    assert {r[1] for r in rows[1:] if r[1].startswith("ratio ")} == {f"ratio {k}" for k in _product_ratios()}


def _product_ratios() -> list[str]:
    return [
        "sympy_poly / symgeom",
        "symgeom / fmpq_mpoly",
        "nets in / product",
        "(product + net out) / product",
        "end to end / product",
        "symgeom end to end / FLINT with extraction",
    ]


def test_bench_json_and_text_commands_have_the_header_and_spreads(capsys):
    assert main(["--quiet", "bench", "derivative", "--json", "--repeat", "1"]) == 0
    d = json.loads(capsys.readouterr().out)
    for k in ("date", "cpu", "cores_available", "python", "python-flint", "numpy", "sympy", "rounds"):
        assert k in d["meta"], k
    assert all({"min_ms", "max_ms", "runs"} <= set(t) for c in d["cases"] for t in c["timings"])
    assert main(["--quiet", "bench", "composition", "--repeat", "1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("symgeom bench, ") and "python-flint" in out and "== composition" in out
    assert len(re.findall(r"\[[0-9.]+-[0-9.]+ m?s\]  n=5", out)) == 6


@pytest.mark.parametrize(
    "argv, option",
    [
        (["bench", "no-such-case"], "CASE"),
        (["bench", "product", "__import__('os')"], "CASE"),
        (["bench", "--repeat", "0"], "--repeat"),
        (["bench", "--repeat", "-3"], "--repeat"),
        (["bench", "--repeat", "1001"], "--repeat"),
        (["bench", "--repeat", "five"], "--repeat"),
        (["bench", "--repeat", "1e9"], "--repeat"),
        (["bench", "--repeat", ""], "--repeat"),
        (["bench", "--repeat"], "--repeat"),
        (["bench", "--json", "--markdown", "product"], "--markdown"),
        (["bench", "--markdown=yes"], "--markdown"),
        (["bench", "--no-such-option"], "--no-such-option"),
    ],
)
def test_hostile_bench_options_exit_2_with_one_line(argv, option, capsys):
    assert main(argv) == 2
    err = capsys.readouterr()
    lines = err.err.splitlines()
    assert err.out == "" and len(lines) == 1 and lines[0].startswith("symgeom: error: ") and option in lines[0]


def test_every_figure_has_at_least_five_runs():
    assert harness.MIN_RUNS >= 5
