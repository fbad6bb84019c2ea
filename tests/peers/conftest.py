"""The peers suite (issue 20, item 6): splipy, geomdl and OCCT against symgeom's exact oracle.

A peer library that is not installed is skipped (``pytest.importorskip``): splipy and geomdl come with the
``interop`` extra, OCCT (OCP) with the ``cad`` extra. The comparisons themselves live in
:mod:`tests.peers.compare`, shared with ``tools/peers_table.py``.
"""

from __future__ import annotations

from types import ModuleType

import pytest

from tests.peers import compare

MODULES = {"splipy": "splipy", "geomdl": "geomdl", "OCCT": "OCP"}
RTOL = 1e-12
"""The largest relative error (against the oracle's scale) a correct peer operation may have: the peers measure
1e-16 to 2e-15 on the fixed set, so this catches every wrong formula while leaving room for rounding."""


def need(peer: str) -> ModuleType:
    """The peer's module, or skip the test when the peer is not installed."""
    return pytest.importorskip(MODULES[peer])


@pytest.fixture(scope="session")
def seeded_cases() -> tuple[compare.Case, ...]:
    """The fixed seeded set of exact objects (the one ``tools/peers_table.py`` reports on)."""
    return compare.cases(0)
