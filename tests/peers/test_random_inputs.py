"""The peers' derivatives against the oracle on random exact inputs (hypothesis; symgeom.testing.strategies):
Bezier and B-spline curves and surfaces, polynomial and rational, with repeated knots, at random doubles, at the
knots and at the doubles next to them. The same operations and measure as the fixed set (compare.py)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from symgeom.testing import strategies as sgst
from tests.peers import compare
from tests.peers.conftest import RTOL, need

DERIVATIVES = ("evaluate", "derivative", "derivatives", "D0", "D3")


def _ops(peer: str, k: int) -> list[compare.Operation]:
    return [op for op in compare.operations(peer) if op.k == k and not op.defect and op.name.startswith(DERIVATIVES)]


def _check(peer: str, obj, at) -> None:
    case = compare.Case.of(obj, at, quantities=("point", "d1", "d2", "d3"))
    for op in _ops(peer, case.k):
        if op.applies(case):
            r = compare.compare(op, [case])
            assert not r.errors, r.errors[:3]
            assert r.max_error <= RTOL, f"{op.id}: relative error {r.max_error:.3g} at {r.worst}: {obj!r}"


def _normal(p: tuple[float, ...]) -> bool:
    """No subnormal parameters: there the oracle's exact values of a rational surface have more than 4300 digits
    (Python's int-to-string limit stops it), and a peer has no relative precision left."""
    return all(x == 0 or abs(x) >= 2.0**-64 for x in p)


def with_parameters(objects, max_size: int):
    return objects.flatmap(
        lambda obj: st.tuples(
            st.just(obj), st.lists(sgst.parameters(obj).filter(_normal), min_size=1, max_size=max_size)
        )
    )


FEW = settings(deadline=None, suppress_health_check=[HealthCheck.too_slow])  # examples: the hypothesis profile


@pytest.mark.parametrize("peer", compare.PEERS)
def test_curve_derivatives_on_random_inputs(peer):
    need(peer)

    @FEW
    @given(with_parameters(sgst.curves(dimensions=(2, 3)), max_size=4))
    def run(pair):
        _check(peer, *pair)

    run()


@pytest.mark.parametrize("peer", compare.PEERS)
def test_surface_derivatives_on_random_inputs(peer):
    need(peer)

    @FEW
    @given(with_parameters(sgst.surfaces(max_degree=2), max_size=3))
    def run(pair):
        _check(peer, *pair)

    run()
