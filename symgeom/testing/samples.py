"""The oracle's samples at chosen parameters, from Python: a thin wrapper over :func:`symgeom.codegen.oracle.oracle`.

:func:`reference` takes the parameters a peer library was evaluated at (a double is read as the exact value of
its binary representation, so the oracle evaluates at exactly the peer's parameter) and returns one sample per
parameter, two at a curve's interior knot with ``side="both"``. Each sample is the oracle's (see
:mod:`symgeom.testing.matching`) with two more keys: ``"columns"`` (quantity -> its column names) and
``"parameter_names"``.

>>> from symgeom.bezier import BezierCurve
>>> (s,) = reference(BezierCurve([[0, 0], [1, 3]]), [0.25], ["point", "d1"])
>>> s["parameters"]["exact"], s["values"]["y"]["exact"], s["columns"]["d1"]
(['1/4'], '3/4', ['dt_x', 'dt_y'])
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from symgeom.codegen.oracle import oracle
from symgeom.exact.coerce import from_float, is_float_like


def _exact(x: Any) -> Any:
    """A parameter as the oracle reads it: floats (Python and numpy) by their exact binary value."""
    return from_float(float(x)) if is_float_like(x) else x


def as_parameters(at: Any) -> list[tuple[Any, ...]]:
    """``at`` as the oracle's list of parameter tuples: a number is one curve parameter, a sequence holds
    numbers (curve parameters) or ``(u, v)`` pairs (surface parameters); floats become their exact values.

    >>> as_parameters(0.5), as_parameters(["1/3", 1]), as_parameters([(0.5, "1/3")])
    ([(1/2,)], [('1/3',), (1,)], [(1/2, '1/3')])
    """
    if hasattr(at, "tolist"):  # numpy arrays
        at = at.tolist()
    if not isinstance(at, (list, tuple)):
        at = [at]
    out = []
    for p in at:
        p = p.tolist() if hasattr(p, "tolist") else p
        out.append(tuple(_exact(x) for x in p) if isinstance(p, (list, tuple)) else (_exact(p),))
    return out


def reference(
    obj: Any,
    at: Any,
    quantities: Sequence[str] | str = ("point",),
    side: str = "right",
    digits: int = 17,
) -> list[dict]:
    """The oracle samples of ``obj`` (a Bezier or B-spline curve or surface, polynomial or rational: the
    objects :func:`symgeom.codegen.oracle.oracle` takes) at the parameters ``at`` (see :func:`as_parameters`), for
    ``quantities`` (a list, or a comma-separated string such as ``"point,d1,d2"``). ``side`` (``left``,
    ``right``, ``both``) chooses the piece at an interior breakpoint; ``digits`` the decimals' significant
    digits.

    >>> from symgeom.bspline import BSplineCurve
    >>> c = BSplineCurve(1, [0, 0, "1/2", 1, 1], [[0, 0], [1, 1], [2, 0]])
    >>> [(s["side"], s["values"]["dt_y"]["exact"]) for s in reference(c, [0.5], "d1", side="both")]
    [(['left'], '2'), (['right'], '-2')]
    """
    qs = [q.strip() for q in quantities.split(",")] if isinstance(quantities, str) else list(quantities)
    data = oracle(obj, at=as_parameters(at), side=side, quantities=qs, digits=digits)
    by_quantity: dict[str, list[str]] = {}
    for col in data["columns"]:
        by_quantity.setdefault(col.get("quantity", col["name"]), []).append(col["name"])
    samples = data["samples"]
    for s in samples:
        s.setdefault("columns", by_quantity)
        s.setdefault("parameter_names", list(data["parameters"]))
    return samples


__all__ = ["as_parameters", "reference"]
