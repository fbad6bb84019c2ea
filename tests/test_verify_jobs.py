"""``symgeom verify --jobs N`` and ``--scheduler ADDRESS``: the verdicts of the serial run, in the same order, on a
process pool and on a Dask cluster; a worker that dies fails its record only; hostile values exit 2 in one line."""

import json
import os
import socket
import subprocess
import sys

import pytest

from symgeom.cli.main import main
from symgeom.verify import select
from symgeom.verify.parallel import EXTRA_MISSING, Finished, executor, pool_outcomes, run_many

# a few seconds of work in all: proved records and errata, all four methods; the slow one first, so a parallel
# run finishes later records before it and must hold them back to keep the order
SUBSET = [
    "elber1992.eq4",
    "dahl2014.rem1",
    "elber1992.alg2.2",
    "dahl2014.eq2",
    "jaiswal2001.refinement",
    "jaiswal2001.alg-spine",
]
FEW = ["dahl2014.rem1.8", "jaiswal2001.refinement", "elber1992.alg2.2", "jaiswal2001.alg-spine"]


def _verify(*args, before=()):
    return subprocess.run(
        [sys.executable, "-m", "symgeom", *before, "verify", *args], capture_output=True, text=True, timeout=600
    )


def _without_timings(rows: list[dict]) -> list[dict]:
    return [{k: v for k, v in r.items() if k != "seconds"} for r in rows]


@pytest.fixture(scope="module")
def serial_json():
    r = _verify("--json", "--jobs", "1", *SUBSET)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def test_jobs_2_gives_the_serial_verdicts_in_the_same_order(serial_json):
    r = _verify("--json", "--jobs", "2", *SUBSET)
    assert r.returncode == 0, r.stderr
    rows = json.loads(r.stdout)
    assert _without_timings(rows) == _without_timings(serial_json)
    assert [d["id"] for d in rows] == [rec.id for rec in select(SUBSET)]  # the order of the selection
    assert rows[0]["id"].startswith("elber1992.eq4") and len(rows) > 12
    assert {d["status"] for d in rows} == {"proved", "erratum"}
    assert {d["method"] for d in rows} == {"identity", "sampled", "interval", "numeric"}


def test_jobs_2_prints_the_serial_table_with_a_progress_bar(serial_json):
    r = _verify("--progress", "--jobs", "2", *SUBSET)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].split()[:4] == ["id", "status", "method", "time"]
    rows = [x.split() for x in lines[1:] if x and not x.startswith(" ") and " results: " not in x]
    assert [x[:3] for x in rows] == [[d["id"], d["status"], d["method"]] for d in serial_json]  # in the same order
    proved = sum(d["status"] == "proved" for d in serial_json)
    n = len(serial_json)
    assert f"{n} results: {proved} proved, {n - proved} errata, 0 failed" in r.stdout
    assert f"{n}/{n} results" in r.stderr and "verify:" not in r.stdout  # the bar, on stderr only


def test_failed_records_fail_the_same_way_and_the_workers_keep_the_limits():
    # under --limit max_degree=2 some records fail (ResourceLimitError): the workers run under the parent's limits
    ids = ["dahl2014.rem1", "elber1992.alg2.2", "jaiswal2001.refinement"]
    tight = ("--limit", "max_degree=2")
    serial, parallel = (
        _verify("--json", "--jobs", "1", *ids, before=tight),
        _verify("--json", "-j", "2", *ids, before=tight),
    )
    assert serial.returncode == parallel.returncode == 1, parallel.stderr
    rows = json.loads(parallel.stdout)
    assert _without_timings(rows) == _without_timings(json.loads(serial.stdout))
    failed = [d for d in rows if d["status"] == "failed"]
    assert failed and all("above the limit 2" in d["error"] for d in failed)
    assert any(d["status"] != "failed" for d in rows)


@pytest.mark.slow
@pytest.mark.skipif(
    not os.environ.get("SYMGEOM_VERIFY_ALL"),
    reason="every record twice takes minutes on 2 cores: set SYMGEOM_VERIFY_ALL=1 (the subset runs always)",
)
def test_jobs_2_on_every_record_gives_the_serial_verdicts():
    serial = _verify("--json", "--jobs", "1")
    parallel = _verify("--json", "--jobs", "2")
    assert serial.returncode == parallel.returncode == 0, parallel.stderr
    assert _without_timings(json.loads(parallel.stdout)) == _without_timings(json.loads(serial.stdout))


# -- a worker that dies ---------------------------------------------------------------------------------------

DIES = "jaiswal2001.refinement"


def dying_task(record_ids: list[str], limits: dict) -> list[Finished]:
    """A worker task that kills its process on one record, as a crash in C code would."""
    if DIES in record_ids:
        os._exit(3)
    return run_many(record_ids, limits)


def test_a_record_whose_worker_dies_is_failed_and_the_others_are_not():
    records = select(FEW)
    got = list(pool_outcomes(records, jobs=2, task=dying_task))
    assert [o.record.id for o in got] == [r.id for r in records]
    dead = next(o for o in got if o.record.id == DIES)
    assert dead.status == "failed" and "worker process running it died" in dead.error
    with executor(records, jobs=1) as run:
        serial = {o.record.id: o.to_json() for o in run()}
    for o in got:
        if o.record.id != DIES:
            assert _without_timings([o.to_json()]) == _without_timings([serial[o.record.id]])


# -- hostile values ---------------------------------------------------------------------------------------------


def _refused(argv, capsys, *names):
    assert main(argv) == 2
    err = capsys.readouterr()
    lines = err.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("symgeom: error: "), err.err
    assert "Traceback" not in err.err and err.out == ""
    for name in names:
        assert name in lines[0]
    return lines[0]


@pytest.mark.parametrize(
    "value",
    [
        *["0", "-1", "x", "", " ", "1.5", "1e3", "0x10", "²", "257", "99999999999999999999999", "9" * 5000],
        *["__import__('os').system('true')", "1\n2", "a\x00b", "2; rm -rf /"],
    ],
)
def test_bad_jobs_values_exit_2_naming_jobs(capsys, value):
    _refused(["verify", "--jobs", value, *FEW], capsys, "--jobs")
    _refused(["verify", "--list", f"--jobs={value}"], capsys, "--jobs")  # refused also when nothing runs


def test_jobs_without_a_value_and_jobs_with_scheduler_exit_2(capsys):
    _refused(["verify", *FEW, "--jobs"], capsys, "--jobs")
    _refused(["verify", "--jobs", "2", "--scheduler", "tcp://127.0.0.1:1", *FEW], capsys, "--jobs", "--scheduler")


def test_scheduler_without_the_extra_says_how_to_install_it(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "distributed", None)  # as if not installed: importing it fails
    line = _refused(["verify", "--scheduler", "tcp://127.0.0.1:1", *FEW], capsys, "--scheduler")
    assert line == f"symgeom: error: {EXTRA_MISSING}"
    assert line == 'symgeom: error: --scheduler needs the optional extra: pip install "symgeom[distributed]"'


def _closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("address", ["garbage", "http://127.0.0.1:1", "", "inproc://x", "tcp://127.0.0.1:8786;ls"])
def test_unreadable_scheduler_addresses_exit_2(capsys, address):
    pytest.importorskip("distributed", reason="the optional extra symgeom[distributed] is not installed")
    _refused(["verify", "--scheduler", address, *FEW], capsys, "--scheduler")


def test_an_unreachable_scheduler_exits_2_after_the_short_timeout(capsys):
    pytest.importorskip("distributed", reason="the optional extra symgeom[distributed] is not installed")
    address = f"tcp://127.0.0.1:{_closed_port()}"
    line = _refused(["verify", "--scheduler", address, *FEW], capsys, "--scheduler", address)
    assert "cannot connect" in line


# -- a Dask cluster ---------------------------------------------------------------------------------------------


def test_a_local_dask_cluster_gives_the_serial_verdicts(capsys):
    distributed = pytest.importorskip("distributed", reason="the optional extra symgeom[distributed] is not installed")
    with executor(select(FEW), jobs=1) as run:  # in this process: the serial verdicts
        serial = [o.to_json() for o in run()]
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cluster:
        r = _verify("--json", "--scheduler", cluster.scheduler_address, *FEW)
        assert r.returncode == 0, r.stderr
        assert _without_timings(json.loads(r.stdout)) == _without_timings(serial)
        assert r.stderr == ""
    with distributed.LocalCluster(n_workers=0, processes=True, dashboard_address=None) as empty:
        line = _refused(["verify", "--scheduler", empty.scheduler_address, *FEW], capsys, "--scheduler")
        assert "no workers" in line
