"""The records of ``symgeom verify`` run in parallel: on a process pool of this machine, or on a Dask cluster.

A task is a run of consecutive records of one derivation module (:func:`task_groups`: they share the module's
caches, which a serial run computes once), split further when there would be fewer than two tasks per worker. A
worker runs its records in order with :func:`~symgeom.verify.registry.run_record`, under the size limits of the
command that submitted them (``--limit``, ``SYMGEOM_LIMITS``), and sends back a plain :class:`Finished` per record
(status, seconds, verdict, error); the parent rebuilds each :class:`~symgeom.verify.record.Outcome` around its own
record. Outcomes are yielded in record order, each as soon as it and every record before it have finished, so the
output is the serial run's apart from the timings.

* **process pool** (``--jobs N``): :class:`concurrent.futures.ProcessPoolExecutor` with the ``forkserver`` start
  method. Not ``fork``: the parent may already run threads (tqdm's monitor of the progress bar, Python's
  executor threads) and holds FLINT/GMP state, and forking a process with threads copies locks held by the other
  threads (CPython 3.12 warns about it, 3.14 no longer forks by default). The fork server is a fresh,
  single-threaded interpreter that imports symgeom, FLINT and the derivations once; each worker is forked from
  it, so workers start in milliseconds with the modules loaded, and nothing of the parent's threads is copied.
  (``spawn`` is as safe, but imports everything again in every worker.) At most ``jobs`` tasks are in flight, so
  when a worker process dies (a crash in C code, the out-of-memory killer) the suspects are the records of the
  tasks in flight: each is run again alone, and a record whose worker dies again is failed, with the cause. Workers
  ignore Ctrl-C: the command stops them. As with any ``forkserver`` or ``spawn`` pool, a script that calls
  :func:`outcomes` with more than one job needs the ``if __name__ == "__main__":`` guard (workers import it).
* **Dask** (``--scheduler ADDRESS``): the same tasks on an existing ``dask.distributed`` cluster, whose workers
  must have symgeom installed (optional extra ``symgeom[distributed]``). A record whose worker dies (Dask retries
  it on other workers first) is failed in the same way.

>>> from symgeom.verify.registry import select
>>> recs = select(["dahl2014.rem1.8", "jaiswal2001.eq3"])
>>> [o.status for o in outcomes(recs, jobs=1)]  # one job: in this process, as ``run`` does
['erratum', 'proved']
>>> check_jobs(0)
Traceback (most recent call last):
...
symgeom.errors.InputError: --jobs: must be from 1 to 256, got 0
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import sys
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

from symgeom.errors import InputError
from symgeom.verify.record import Outcome, Record, Verdict
from symgeom.verify.registry import load_all, run_record

MAX_JOBS = 256
"""The most worker processes ``--jobs`` starts."""

CONNECT_TIMEOUT = 5.0
"""Seconds to wait for a Dask scheduler to answer, and for its first worker."""

EXTRA_MISSING = '--scheduler needs the optional extra: pip install "symgeom[distributed]"'


def default_jobs() -> int:
    """The CPUs this process may run on (``len(os.sched_getaffinity(0))``, else ``os.cpu_count()``), at least 1."""
    try:
        n = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # no sched_getaffinity (macOS, Windows)
        n = os.cpu_count() or 1
    return max(1, min(n, MAX_JOBS))


def check_jobs(jobs: object) -> int:
    """``jobs`` if it is a whole number from 1 to :data:`MAX_JOBS`, else :class:`~symgeom.errors.InputError`."""
    if not isinstance(jobs, int) or isinstance(jobs, bool):
        raise InputError(f"--jobs: expected a whole number from 1 to {MAX_JOBS}, got {jobs!r}")
    if not 1 <= jobs <= MAX_JOBS:
        raise InputError(f"--jobs: must be from 1 to {MAX_JOBS}, got {jobs}")
    return jobs


def parse_jobs(text: str | int | None) -> int | None:
    """The value of ``--jobs`` (ASCII digits, 1 to :data:`MAX_JOBS`), None if not given.

    >>> parse_jobs("2"), parse_jobs(None)
    (2, None)
    """
    if text is None or isinstance(text, int):
        return None if text is None else check_jobs(text)
    s = str(text).strip()
    if not (s.isascii() and s.isdigit()) or len(s) > 20:
        raise InputError(f"--jobs: expected a whole number from 1 to {MAX_JOBS}, got {text!r}")
    return check_jobs(int(s))


@dataclass(frozen=True)
class Finished:
    """What a worker sends back for one record: everything of its :class:`Outcome` but the record itself."""

    id: str
    status: str
    seconds: float
    verdict: Verdict | None = None
    error: str | None = None

    def outcome(self, record: Record) -> Outcome:
        return Outcome(record, self.status, self.seconds, self.verdict, self.error)


def current_limits() -> dict[str, int]:
    """The size limits in force (:data:`symgeom.exact.guards.LIMITS`), to be set again in the workers."""
    from symgeom.exact.guards import LIMITS

    return dataclasses.asdict(LIMITS)


def run_one(record_id: str, limits: dict[str, int] | None = None) -> Finished:
    """Run one registered record in this process under ``limits`` (the task of a worker).

    >>> run_one("jaiswal2001.eq3").status
    'proved'
    """
    from symgeom.exact.guards import limits as limits_in

    sys.set_int_max_str_digits(0)  # as the command does: exact results may have many digits
    record = load_all()[record_id]
    with limits_in(**(limits or {})):
        o = run_record(record)
    return Finished(record_id, o.status, o.seconds, o.verdict, o.error)


def run_many(record_ids: Sequence[str], limits: dict[str, int] | None = None) -> list[Finished]:
    """Run registered records one after another in this process, in the order given (the task of a worker)."""
    return [run_one(rid, limits) for rid in record_ids]


def _module(record: Record) -> str | None:
    return getattr(record.derive, "__module__", None)


def task_groups(records: Sequence[Record], jobs: int) -> list[list[int]]:
    """The tasks for ``jobs`` workers, as lists of indices into ``records``, in record order: runs of consecutive
    records of one derivation module, which share that module's caches (in a serial run the first of them
    computes what the others reuse, e.g. the Table 5.2 reports of ``dahl2014.sec5``), so a worker runs a run in
    order; the longest run is halved until there are ``2 * jobs`` tasks or a run has one record.

    >>> from symgeom.verify.registry import select
    >>> recs = select(["jaiswal2001", "dahl2014.rem1"])
    >>> [len(g) for g in task_groups(recs, 1)], [len(g) for g in task_groups(recs, 2)]
    ([13, 2], [6, 3, 4, 2])
    """
    groups: list[list[int]] = []
    for i, rec in enumerate(records):
        if groups and _module(rec) is not None and _module(records[groups[-1][-1]]) == _module(rec):
            groups[-1].append(i)
        else:
            groups.append([i])
    while len(groups) < 2 * jobs:
        k = max(range(len(groups)), key=lambda j: len(groups[j]))
        g = groups[k]
        if len(g) < 2:
            break
        groups[k : k + 1] = [g[: len(g) // 2], g[len(g) // 2 :]]
    return groups


def _died(record: Record, cause: str) -> Outcome:
    return Outcome(record, "failed", 0.0, None, f"the worker process running it died ({cause})")


def _failed(record: Record, err: BaseException) -> Outcome:
    """An error of the machinery around a record (its result could not be sent back, say), as its failure."""
    return Outcome(record, "failed", 0.0, None, f"{type(err).__name__}: {err}")


def _fork_server_context():
    """The ``forkserver`` multiprocessing context (see the module docstring), its server preloading symgeom's
    verification modules and the derivations."""
    import multiprocessing
    import pkgutil

    import derivations

    if "forkserver" not in multiprocessing.get_all_start_methods():  # pragma: no cover - Windows
        return multiprocessing.get_context("spawn")
    ctx = multiprocessing.get_context("forkserver")
    mods = [f"derivations.{m.name}" for m in pkgutil.iter_modules(derivations.__path__) if not m.name.startswith("_")]
    ctx.set_forkserver_preload(["symgeom.verify.parallel", *sorted(mods)])
    return ctx


def warm_up(jobs: int | None = None) -> None:
    """Start the fork server now if ``jobs`` (default :func:`default_jobs`) asks for more than one process: it
    imports symgeom and the derivations while this process loads the records, instead of after."""
    import multiprocessing.forkserver

    if (default_jobs() if jobs is None else check_jobs(jobs)) > 1:
        if _fork_server_context().get_start_method() == "forkserver":
            multiprocessing.forkserver.ensure_running()


def pool_outcomes(
    records: Sequence[Record],
    jobs: int,
    starting: Callable[[Record], None] | None = None,
    limits: dict[str, int] | None = None,
    task: Callable[[Sequence[str], dict[str, int]], list[Finished]] = run_many,
) -> Iterator[Outcome]:
    """The outcomes of ``records`` run on a pool of ``jobs`` processes (the tasks of :func:`task_groups`), yielded
    in record order; ``task`` (a module-level function, default :func:`run_many`) runs a task in a worker."""
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    limits = current_limits() if limits is None else limits
    n = len(records)
    todo = deque(task_groups(records, jobs))
    suspects: deque[int] = deque()  # in a task whose worker died: run again alone, one at a time
    done: dict[int, Outcome] = {}
    inflight: dict = {}  # future -> (indices, run alone)
    pool = None
    head = 0
    if starting and n:
        starting(records[0])
    try:
        while head < n:
            if pool is None:
                pool = ProcessPoolExecutor(
                    max_workers=min(jobs, len(todo) or 1), mp_context=_fork_server_context(), initializer=_worker_setup
                )
            if suspects:
                if not inflight:
                    group = [suspects.popleft()]
                    inflight[pool.submit(task, [records[i].id for i in group], limits)] = (group, True)
            else:
                while todo and len(inflight) < jobs:
                    group = todo.popleft()
                    inflight[pool.submit(task, [records[i].id for i in group], limits)] = (group, False)
            finished, _ = wait(list(inflight), return_when=FIRST_COMPLETED)
            broken = False
            for f in finished:
                broken |= _collect(f, *inflight.pop(f), records, done, suspects)
            if broken:  # every other task of this pool fails too: its records are suspects as well
                for f in wait(list(inflight)).done:
                    _collect(f, *inflight.pop(f), records, done, suspects)
                suspects = deque(sorted(suspects))
                pool.shutdown(wait=True)
                pool = None
            while head in done:
                yield done.pop(head)
                head += 1
                if starting and head < n:
                    starting(records[head])
        if pool is not None:
            pool.shutdown(wait=True)
            pool = None
    finally:  # stopped early (an interrupt, or the consumer stopped reading): stop the workers too
        if pool is not None:
            workers = list(getattr(pool, "_processes", {}).values())
            pool.shutdown(wait=False, cancel_futures=True)
            for w in workers:
                w.terminate()


def _worker_setup() -> None:
    """In each worker: Ctrl-C (SIGINT, sent to the whole process group) is the command's to handle -- it stops
    the workers -- so a worker does not print a traceback of its own."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _collect(future, group: list[int], alone: bool, records, done: dict, suspects: deque) -> bool:
    """File the outcomes of a finished task under their indices; a task of several records that failed as a whole
    puts them among the suspects, a record run alone is failed. True if the task's worker died."""
    from concurrent.futures.process import BrokenProcessPool

    try:
        finished = future.result()
    except BrokenProcessPool as err:
        if alone:
            done[group[0]] = _died(records[group[0]], _cause(err))
        else:
            suspects.extend(group)
        return True
    except Exception as err:  # the results could not come back (one that cannot be pickled, say)
        if alone:
            done[group[0]] = _failed(records[group[0]], err)
        else:
            suspects.extend(group)
        return False
    for i, fin in zip(group, finished):
        done[i] = fin.outcome(records[i])
    return False


def _cause(err: BaseException) -> str:
    text = str(err).splitlines()[0] if str(err) else type(err).__name__
    return text.rstrip(".")


def connect(address: str, timeout: float = CONNECT_TIMEOUT):
    """A ``distributed.Client`` of the scheduler at ``address`` with at least one worker; an unreadable or
    unreachable address, or a cluster without workers, is :class:`~symgeom.errors.InputError` (one line, exit 2).

    The address is probed first with ``distributed.comm.connect`` (no client is made for an address that does
    not answer, so nothing is left to print at exit)."""
    try:
        import distributed
        from distributed.comm import connect as comm_connect
    except ImportError as err:
        raise InputError(EXTRA_MISSING) from err
    import asyncio
    import logging

    logging.getLogger("distributed").setLevel(logging.ERROR)  # a refused connection is our one-line error
    if not isinstance(address, str) or not address.strip():
        raise InputError("--scheduler: give the address of a Dask scheduler, e.g. tcp://127.0.0.1:8786")
    address = address.strip()

    async def probe():
        comm = await asyncio.wait_for(comm_connect(address, timeout=timeout), timeout + 1)
        await comm.close()

    try:
        asyncio.run(probe())
    except (TimeoutError, OSError, ValueError, TypeError) as err:
        raise InputError(f"--scheduler {address!r}: cannot connect ({_cause(err)})") from err
    try:
        client = distributed.Client(address, timeout=timeout, set_as_default=False)
    except (OSError, ValueError, TypeError) as err:  # pragma: no cover - it answered the probe just before
        raise InputError(f"--scheduler {address!r}: cannot connect ({_cause(err)})") from err
    try:
        client.wait_for_workers(1, timeout=timeout)
    except (OSError, TimeoutError) as err:
        client.close()
        raise InputError(f"--scheduler {address!r}: the cluster has no workers (waited {timeout:g} s)") from err
    return client


def dask_outcomes(
    client,
    records: Sequence[Record],
    starting: Callable[[Record], None] | None = None,
    limits: dict[str, int] | None = None,
) -> Iterator[Outcome]:
    """The outcomes of ``records`` run as tasks of the Dask ``client``'s cluster (the tasks of :func:`task_groups`
    for its worker threads), yielded in record order. A task whose workers died (Dask retries a task on other
    workers first) is run again record by record, and a record whose workers die again is failed."""
    from distributed import KilledWorker

    limits = current_limits() if limits is None else limits
    threads = sum(client.nthreads().values()) or 1
    groups = task_groups(records, threads)
    futures = [client.submit(run_many, [records[i].id for i in g], limits, pure=False) for g in groups]
    try:
        for group, fut in zip(groups, futures):
            if starting:
                starting(records[group[0]])
            try:
                for i, fin in zip(group, fut.result()):
                    yield fin.outcome(records[i])
                continue
            except KilledWorker as err:
                if len(group) == 1:
                    yield _died(records[group[0]], _cause(err))
                    continue
            except Exception as err:  # the task could not run, or its results not come back
                if len(group) == 1:
                    yield _failed(records[group[0]], err)
                    continue
            for i in group:  # run again alone, to find the record that kills its workers
                try:
                    yield client.submit(run_many, [records[i].id], limits, pure=False).result()[0].outcome(records[i])
                except KilledWorker as err:
                    yield _died(records[i], _cause(err))
                except Exception as err:
                    yield _failed(records[i], err)
    finally:
        client.cancel([f for f in futures if not f.done()])


@contextlib.contextmanager
def executor(
    records: Sequence[Record], jobs: int | None = None, scheduler: str | None = None
) -> Iterator[Callable[..., Iterator[Outcome]]]:
    """Ready to run ``records``: yields ``outcomes(starting=None) -> Iterator[Outcome]`` (in record order).

    ``scheduler``: a Dask scheduler address (connected here, so a bad address fails before anything is printed);
    else ``jobs`` processes (default :func:`default_jobs`), and with one job, or one record, the records run in
    this process. ``jobs`` and ``scheduler`` exclude each other."""
    limits = current_limits()
    if scheduler is not None:
        if jobs is not None:
            raise InputError("--jobs and --scheduler exclude each other")
        client = connect(scheduler)
        try:
            yield lambda starting=None: dask_outcomes(client, records, starting, limits)
        finally:
            client.close()
        return
    jobs = default_jobs() if jobs is None else check_jobs(jobs)
    if min(jobs, len(records)) <= 1:
        yield lambda starting=None: _serial(records, starting)
    else:
        yield lambda starting=None: pool_outcomes(records, jobs, starting, limits)


def _serial(records: Sequence[Record], starting: Callable[[Record], None] | None) -> Iterator[Outcome]:
    for rec in records:
        if starting:
            starting(rec)
        yield run_record(rec)


def outcomes(
    records: Sequence[Record],
    jobs: int | None = None,
    scheduler: str | None = None,
    starting: Callable[[Record], None] | None = None,
) -> list[Outcome]:
    """The outcomes of ``records`` in record order (see :func:`executor` for ``jobs`` and ``scheduler``)."""
    with executor(records, jobs, scheduler) as run:
        return list(run(starting))


__all__ = [
    "CONNECT_TIMEOUT",
    "EXTRA_MISSING",
    "MAX_JOBS",
    "Finished",
    "check_jobs",
    "connect",
    "dask_outcomes",
    "default_jobs",
    "executor",
    "outcomes",
    "parse_jobs",
    "pool_outcomes",
    "run_many",
    "run_one",
    "task_groups",
    "warm_up",
]
