"""The registry of published results and the runner behind ``symgeom verify``.

Derivation modules live in the top-level package ``derivations`` (one module per paper section) and register
records with the :func:`result` decorator, which requires the record's ``method`` (one of
:data:`~symgeom.verify.record.METHODS`); :func:`load_all` imports them all.

>>> ids = [r.id for r in select(["elber1992"])]
>>> "elber1992.eq2.13" in ids and all(i.startswith("elber1992.") for i in ids)
True
>>> seen = []
>>> [o.status for o in run(["elber1992.eq2.13"], progress=lambda o: seen.append(o.status), starting=seen.append)]
['proved']
>>> [getattr(x, "id", x) for x in seen]
['elber1992.eq2.13', 'proved']
"""

from __future__ import annotations

import importlib
import pkgutil
import time
import traceback
from collections.abc import Callable, Iterable

from symgeom.errors import InputError
from symgeom.verify.record import Erratum, Outcome, Proved, Record, Verdict, check_method

_REGISTRY: dict[str, Record] = {}


def result(
    id: str, *, title: str, source: str, printed: str, method: str | None = None, tags: Iterable[str] = ()
) -> Callable:
    """Register the decorated function as the derivation of the published result ``id``.

    ``method`` is required: how the derivation establishes the verdict, one of
    :data:`~symgeom.verify.record.METHODS` (``identity``, ``sampled``, ``interval``, ``numeric``); a missing or
    unknown method raises :class:`~symgeom.errors.InputError` here, so no record is registered without one."""
    check_method(method, f"record {id}")

    def deco(fn: Callable[[], Verdict]) -> Callable[[], Verdict]:
        if id in _REGISTRY and _REGISTRY[id].derive is not fn:
            raise InputError(f"duplicate result id {id}")
        _REGISTRY[id] = Record(
            id=id, title=title, source=source, printed=printed, derive=fn, method=method, tags=tuple(tags)
        )
        return fn

    return deco


def load_all() -> dict[str, Record]:
    """Import every module of the ``derivations`` package; return the registry (id -> record)."""
    import derivations

    for mod in sorted(pkgutil.iter_modules(derivations.__path__), key=lambda m: m.name):
        if not mod.name.startswith("_"):
            importlib.import_module(f"derivations.{mod.name}")
    return dict(_REGISTRY)


def select(ids: Iterable[str] | None = None) -> list[Record]:
    """Records whose id equals or starts with one of ``ids`` (all records if none), in id order."""
    reg = load_all()
    recs = sorted(reg.values(), key=lambda r: _sort_key(r.id))
    wanted = list(ids or [])
    if not wanted:
        return recs
    out = []
    for w in wanted:
        hits = [r for r in recs if r.id == w or r.id.startswith(w + ".")]
        if not hits:
            raise InputError(f"no published result matches {w!r} (symgeom verify --list shows the ids)")
        out += [r for r in hits if r not in out]
    return out


def _sort_key(rid: str):
    parts = []
    for p in rid.replace("-", ".").split("."):
        parts.append((0, int(p), "") if p.isdigit() else (1, 0, p))
    return parts


def run_record(rec: Record) -> Outcome:
    t0 = time.perf_counter()
    try:
        v = rec.derive()
        dt = time.perf_counter() - t0
        if not isinstance(v, (Proved, Erratum)):
            return Outcome(rec, "failed", dt, None, f"derivation returned {type(v).__name__}, not a verdict")
        return Outcome(rec, v.status, dt, v)
    except Exception as err:  # a failed derivation is a result, not a crash
        dt = time.perf_counter() - t0
        tb = traceback.extract_tb(err.__traceback__)
        where = f" ({tb[-1].filename.rsplit('/', 1)[-1]}:{tb[-1].lineno})" if tb else ""
        return Outcome(rec, "failed", dt, None, f"{type(err).__name__}: {err}{where}")


def run(
    ids: Iterable[str] | None = None,
    progress: Callable[[Outcome], None] | None = None,
    starting: Callable[[Record], None] | None = None,
) -> list[Outcome]:
    """Run the records :func:`select` picks, in id order; ``starting(record)`` is called before each derivation and
    ``progress(outcome)`` after it (the caller's progress report: this layer prints nothing)."""
    outs = []
    for rec in select(ids):
        if starting:
            starting(rec)
        o = run_record(rec)
        outs.append(o)
        if progress:
            progress(o)
    return outs


__all__ = ["load_all", "result", "run", "run_record", "select"]
