"""Published results as records, and their verdicts.

A record is one published result: an id (``elber1992.eq2.13``), its source (seed file and equation or
theorem), the statement as printed, the method by which its derivation establishes the verdict, and the derivation
itself, through symgeom's public API, which returns a verdict:

* :class:`Proved` -- the statement holds; the evidence says how it was shown (exact expansion, random
  rational points, ...);
* :class:`Erratum` -- the printed statement is wrong: what is wrong, the corrected form, the evidence;
* failed -- the derivation raised (any exception, including :class:`~symgeom.errors.VerificationError`),
  i.e. symgeom could not confirm the result or its correction.

The method (:data:`METHODS`) is declared with the record, next to its derivation; a verdict may override it when
the derivation decides at run time how it established the result. An erratum carries the method that established
its corrected form, a failed record the method that failed.

>>> Proved("expanded to zero", method="identity").method
'identity'
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from symgeom.errors import InputError

METHODS = ("identity", "sampled", "interval", "numeric")
"""How a verdict was established, from the strongest kind of certificate to the weakest:

* ``identity`` -- exact expansion or exact algebra: an identity expanded to zero, an exact equality of
  polynomials or rational functions, an exact symbolic derivation, or an exact computation on the data the statement
  (or the verdict) is about;
* ``sampled`` -- exact evaluation at random rational points or instances (Schwartz-Zippel), or at a few chosen
  points; the evidence says how many and gives the degree bound that makes that convincing, or says it is not
  computed;
* ``interval`` -- a certified interval or ball-arithmetic bound, certified signs, Sturm sequences or exact root
  isolation;
* ``numeric`` -- floating-point or multi-precision evidence only, no certificate.
"""


def check_method(method: object, where: str) -> str:
    """``method`` if it is one of :data:`METHODS`, else :class:`~symgeom.errors.InputError`."""
    if not isinstance(method, str) or method not in METHODS:
        raise InputError(f"{where}: method must be one of {', '.join(METHODS)}, got {method!r}")
    return method


@dataclass
class Proved:
    """The printed statement is right; ``evidence`` says how it was checked. ``method`` (optional) overrides the
    record's method when the derivation decides at run time how it established the result."""

    evidence: str
    method: str | None = None
    status: str = field(default="proved", init=False)

    def __post_init__(self) -> None:
        if self.method is not None:
            check_method(self.method, "Proved")


@dataclass
class Erratum:
    """The printed statement is wrong. ``wrong``: what is wrong; ``corrected``: the right form;
    ``evidence``: how both were checked; ``kind``: 'extraction' (a PDF-to-text artefact), 'thesis' (in
    the source itself) or 'notation'; ``method`` (optional): how the corrected form was established, overriding
    the record's method."""

    wrong: str
    corrected: str
    evidence: str
    kind: str = "thesis"
    method: str | None = None
    status: str = field(default="erratum", init=False)

    def __post_init__(self) -> None:
        if self.method is not None:
            check_method(self.method, "Erratum")


Verdict = Proved | Erratum


@dataclass
class Record:
    """One published result, the method by which its derivation establishes it, and the derivation."""

    id: str
    title: str
    source: str
    printed: str
    derive: Callable[[], Verdict]
    method: str
    tags: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        check_method(self.method, f"record {self.id}")

    @property
    def paper(self) -> str:
        return self.id.split(".", 1)[0]


@dataclass
class Outcome:
    """The result of running one record."""

    record: Record
    status: str
    seconds: float
    verdict: Verdict | None = None
    error: str | None = None

    @property
    def method(self) -> str:
        """The verdict's method if it overrides the record's, else the record's (also for a failed record)."""
        v = self.verdict
        if v is not None and v.method is not None:
            return v.method
        return self.record.method

    def to_json(self) -> dict:
        d = {
            "id": self.record.id,
            "title": self.record.title,
            "source": self.record.source,
            "printed": self.record.printed,
            "status": self.status,
            "method": self.method,
            "seconds": round(self.seconds, 4),
        }
        v = self.verdict
        if isinstance(v, Proved):
            d["evidence"] = v.evidence
        elif isinstance(v, Erratum):
            d.update({"wrong": v.wrong, "corrected": v.corrected, "evidence": v.evidence, "kind": v.kind})
        if self.error:
            d["error"] = self.error
        return d


__all__ = ["METHODS", "Erratum", "Outcome", "Proved", "Record", "Verdict", "check_method"]
