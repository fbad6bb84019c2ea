"""Every peer operation against the oracle on the fixed seeded set of exact objects (Bezier, B-spline with
repeated knots, rational or not, 2-D and 3-D curves and 3-D surfaces; knots from both sides and points between):
the relative error against the oracle's scale stays below RTOL. The call styles that are wrong are expected
failures (strict: the suite notices an upstream fix); each has a minimal reproduction in test_defects.py."""

from __future__ import annotations

import pytest

from tests.peers import compare
from tests.peers.conftest import RTOL, need


def _params():
    for op in compare.OPERATIONS:
        marks = []
        if op.defect:
            marks = [pytest.mark.xfail(strict=True, reason=f"peer defect: test_defects.py::{op.defect}")]
        yield pytest.param(op, id=op.id, marks=marks)


@pytest.mark.parametrize("op", list(_params()))
def test_peer_operation_matches_the_oracle(op, seeded_cases):
    need(op.peer)
    r = compare.compare(op, seeded_cases)
    assert not r.errors, f"{op.id} raised: {r.errors[:3]}"
    assert r.samples > 0, f"{op.id} was compared on no sample"
    assert r.max_error <= RTOL, f"{op.id}: relative error {r.max_error:.3g} at {r.worst}"


@pytest.mark.parametrize("op", [op for op in compare.operations("splipy") if not op.defect], ids=lambda op: op.id)
def test_splipy_is_compared_from_both_sides_of_a_knot(op, seeded_cases):
    """splipy's ``above=`` gives either one-sided limit: both are compared with the oracle's."""
    need("splipy")
    assert compare.compare(op, seeded_cases).sides == {"left", "right"}


def _derivative(peer: str, order: int, k: int = 1) -> compare.Operation:
    (op,) = [
        op
        for op in compare.operations(peer)
        if op.k == k and not op.defect and (f"[{order}]" in op.name or f"D{order}" in op.name)
    ]
    return op


@pytest.mark.parametrize("peer", ["geomdl", "OCCT"])
@pytest.mark.parametrize("order", [1, 2])
def test_geomdl_and_occt_give_the_right_hand_limit_on_a_knot(peer, order, seeded_cases):
    """At the triple knot 3/4 of the cubic B-spline (C^0) and its double knot 1/2 (C^1) the derivative of that
    order jumps: geomdl and OCCT give the right-hand limit (and so are compared with the oracle's right side)."""
    need(peer)
    (case,) = [c for c in seeded_cases if c.label == "NURBS curve 3-D"]
    at = "3/4" if order == 1 else "1/2"
    errors = compare.side_errors(_derivative(peer, order), case, [at])
    assert errors[("right",)] <= RTOL
    assert errors[("left",)] > 1e-3


def test_every_peer_has_operations_on_curves_and_surfaces():
    for peer in compare.PEERS:
        assert {op.k for op in compare.operations(peer)} == {1, 2}
