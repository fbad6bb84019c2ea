"""Every registered published result re-derives without failure, and the records are well formed: each carries
how it was established (its method), and the method reaches the JSON output of ``symgeom verify``."""

import json
import subprocess
import sys

import pytest

from symgeom.errors import InputError
from symgeom.verify import METHODS, Erratum, Outcome, Proved, Record, load_all, result, run_record
from symgeom.verify.registry import _REGISTRY

RECORDS = sorted(load_all().values(), key=lambda r: r.id)


@pytest.mark.parametrize("record", RECORDS, ids=[r.id for r in RECORDS])
def test_record(record):
    assert record.source and record.printed and record.title
    assert record.method in METHODS
    out = run_record(record)
    assert out.status in ("proved", "erratum"), out.error
    assert out.method in METHODS
    if out.status == "erratum":
        assert out.verdict.wrong and out.verdict.corrected and out.verdict.evidence
    if out.method == "sampled":  # the evidence says how many points and the degree bound (or that it is unknown)
        assert "sampled: " in out.verdict.evidence and "degree bound" in out.verdict.evidence, out.verdict.evidence


def test_every_record_has_a_method():
    assert len(RECORDS) > 100
    missing = [r.id for r in RECORDS if r.method not in METHODS]
    assert not missing, missing
    # all four methods are in use, and the declared method is what the outcome reports unless the verdict overrides
    assert {r.method for r in RECORDS} == set(METHODS)


@pytest.mark.parametrize("bad", [None, "", "guess", "Identity", 3])
def test_registering_a_record_with_a_bad_or_missing_method_raises(bad):
    kwargs = {"title": "t", "source": "s", "printed": "p"}
    if bad is not None:
        kwargs["method"] = bad
    with pytest.raises(InputError, match="method must be one of"):

        @result("test.bad-method", **kwargs)
        def derive():  # pragma: no cover - never registered
            return Proved("x")

    assert "test.bad-method" not in _REGISTRY
    with pytest.raises(InputError):
        Record(id="test.bad-method", title="t", source="s", printed="p", derive=lambda: Proved("x"), method=bad)
    with pytest.raises(TypeError):  # no default: a Record cannot be built without a method
        Record(id="test.bad-method", title="t", source="s", printed="p", derive=lambda: Proved("x"))


def test_verdict_method_overrides_and_failed_records_keep_theirs():
    rec = Record(id="test.m", title="t", source="s", printed="p", derive=lambda: Proved("x"), method="identity")
    assert Outcome(rec, "proved", 0.0, Proved("x")).to_json()["method"] == "identity"
    assert Outcome(rec, "proved", 0.0, Proved("x", method="numeric")).to_json()["method"] == "numeric"
    err = Erratum(wrong="w", corrected="c", evidence="e", method="interval")
    assert Outcome(rec, "erratum", 0.0, err).method == "interval"
    failed = Outcome(rec, "failed", 0.0, None, "VerificationError: no")
    assert failed.method == "identity" and failed.to_json()["method"] == "identity"
    with pytest.raises(InputError):
        Proved("x", method="exact")
    with pytest.raises(InputError):
        Erratum(wrong="w", corrected="c", evidence="e", method="exact")
    # a derivation that raises is failed, with the record's method
    boom = Record(id="test.boom", title="t", source="s", printed="p", derive=lambda: 1 / 0, method="sampled")
    out = run_record(boom)
    assert out.status == "failed" and out.to_json()["method"] == "sampled"


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "symgeom", "verify", *args], capture_output=True, text=True)


CHEAP = ["dahl2014.rem1.8", "jaiswal2001.refinement", "elber1992.alg2.2", "jaiswal2001.alg-spine"]


def test_json_rows_carry_the_method():
    r = _cli("--json", *CHEAP)
    assert r.returncode == 0, r.stderr
    rows = json.loads(r.stdout)
    reg = load_all()
    assert sorted(d["id"] for d in rows) == sorted(CHEAP)
    assert all(d["method"] == reg[d["id"]].method for d in rows)
    assert {d["method"] for d in rows} == set(METHODS)


def test_table_has_a_method_column_and_the_summary_counts_methods():
    r = _cli(*CHEAP)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].split()[:4] == ["id", "status", "method", "time"]
    reg = load_all()
    for rid in CHEAP:
        row = next(x for x in lines if x.startswith(rid + " "))
        assert row.split()[2] == reg[rid].method
    assert "4 results: 2 proved, 2 errata, 0 failed; methods: 1 identity, 1 sampled, 1 interval, 1 numeric" in r.stdout
