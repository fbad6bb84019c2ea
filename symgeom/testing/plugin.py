"""A pytest plugin: symgeom's exact oracle as fixtures of another library's test suite.

Enable it in the peer library's ``conftest.py`` (there is no entry point: installing symgeom does not change any
other test suite)::

    pytest_plugins = ["symgeom.testing.plugin"]

Fixtures:

* ``symgeom_oracle``: :func:`symgeom.testing.reference`, ``symgeom_oracle(obj, at, quantities, side="right",
  digits=17)`` -> list of samples;
* ``assert_oracle``: :func:`symgeom.testing.assert_matches_oracle` that also records the relative errors of the
  comparison under the test's name (or ``operation=``) in the session's table;
* ``symgeom_errors``: that table (:class:`symgeom.testing.ErrorTable`, one per test session); its maximum
  relative errors are printed after the tests when any were recorded.

>>> from symgeom.bezier import BezierCurve
>>> table = ErrorTable()
>>> check = Checker(table, "demo")
>>> (s,) = reference(BezierCurve([[0, 0], [1, 3]]), [0.5], "point")
>>> check([0.5, 1.5], s, quantity="point")
>>> table.rows()
[('demo', 'x', 0.0, 't = 0.5'), ('demo', 'y', 0.0, 't = 0.5')]
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import pytest

from symgeom.testing.matching import DEFAULT_RTOL, ErrorTable, compare, errors_of, raise_if_differ
from symgeom.testing.samples import reference

_TABLE = pytest.StashKey[ErrorTable]()
_CHECKER = pytest.StashKey["Checker"]()


class Checker:
    """``assert_oracle``: asserts like :func:`~symgeom.testing.assert_matches_oracle` (same arguments) and adds
    the relative errors to ``table`` under ``operation`` (default: ``default_operation``, which the plugin sets
    to the running test's name)."""

    def __init__(self, table: ErrorTable, default_operation: str = "oracle"):
        self.table = table
        self.default_operation = default_operation

    def __call__(
        self,
        value: Any,
        oracle_sample: Mapping[str, Any],
        rtol: float = DEFAULT_RTOL,
        *,
        operation: str | None = None,
        **options: Any,
    ) -> None:
        """``options``: those of :func:`~symgeom.testing.matching.compare` (quantity, columns, skip_undefined,
        atol); one comparison gives both the recorded errors and the assertion."""
        results = compare(value, oracle_sample, rtol, **options)
        self.table.add(operation or self.default_operation, errors_of(results), oracle_sample)
        raise_if_differ(results, oracle_sample)


def pytest_configure(config: pytest.Config) -> None:
    """One error table and one checker per session."""
    config.stash[_TABLE] = table = ErrorTable()
    config.stash[_CHECKER] = Checker(table)


def pytest_runtest_setup(item: pytest.Item) -> None:
    """Name the errors recorded during this test after its function."""
    checker = item.config.stash.get(_CHECKER, None)
    if checker is not None:
        checker.default_operation = getattr(item, "originalname", item.name)


# The fixtures are session-scoped (hypothesis refuses function-scoped fixtures in @given tests).
@pytest.fixture(scope="session")
def symgeom_oracle() -> Callable[..., list[dict]]:
    """:func:`symgeom.testing.reference`: ``symgeom_oracle(obj, at, quantities, side="right", digits=17)``."""
    return reference


@pytest.fixture(scope="session")
def symgeom_errors(pytestconfig: pytest.Config) -> ErrorTable:
    """The session's table of maximum relative errors (:class:`symgeom.testing.ErrorTable`)."""
    return pytestconfig.stash[_TABLE]


@pytest.fixture(scope="session")
def assert_oracle(pytestconfig: pytest.Config) -> Checker:
    """``assert_oracle(value, sample, rtol=1e-12, *, quantity=None, columns=None, skip_undefined=False,
    atol=0.0, operation=None)``: assert, and record the relative errors (under the running test function's name
    unless ``operation`` is given)."""
    return pytestconfig.stash[_CHECKER]


def pytest_terminal_summary(terminalreporter: Any, exitstatus: int, config: pytest.Config) -> None:
    """Print the maximum relative errors recorded by ``assert_oracle``."""
    table = config.stash.get(_TABLE, None)
    if table:
        terminalreporter.section("symgeom oracle: maximum relative errors (against the scale)")
        terminalreporter.write_line(table.markdown())


__all__ = [
    "Checker",
    "assert_oracle",
    "pytest_configure",
    "pytest_terminal_summary",
    "symgeom_errors",
    "symgeom_oracle",
]
