"""Re-derivation of published results: records, verdicts, the registry and the runner of ``symgeom verify``.

>>> from symgeom.verify.registry import select
>>> rec = select(["elber1992.eq2.13"])[0]
>>> rec.method in METHODS
True
"""

from symgeom.verify.checks import RationalSource, agree_at, check, check_equal, sampled_note
from symgeom.verify.record import METHODS, Erratum, Outcome, Proved, Record
from symgeom.verify.registry import load_all, result, run, run_record, select

__all__ = [
    "METHODS",
    "Erratum",
    "Outcome",
    "Proved",
    "RationalSource",
    "Record",
    "agree_at",
    "check",
    "check_equal",
    "load_all",
    "result",
    "run",
    "run_record",
    "sampled_note",
    "select",
]
