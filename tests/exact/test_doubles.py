"""float() of an exact real is the nearest double, also under cancellation; nearest_double adds the export's
refusals."""

from __future__ import annotations

from fractions import Fraction
from math import isqrt

import mpmath
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.errors import InputError, ResourceLimitError
from symgeom.exact.doubles import nearest_double
from symgeom.exact.field import exact


def _reference(a: int, b: int, d: int) -> float:
    with mpmath.workdps(80):
        return float(mpmath.mpf(a) / b + mpmath.sqrt(d))


@settings(max_examples=60, deadline=None)
@given(st.integers(-(10**9), 10**9), st.integers(1, 10**9), st.integers(2, 10**6).filter(lambda d: isqrt(d) ** 2 != d))
def test_float_of_a_quadratic_irrational_is_correctly_rounded(a, b, d):
    x = exact(f"{a}/{b} + sqrt({d})")
    assert float(x) == _reference(a, b, d) == nearest_double(x)


def test_cancellation_still_rounds_to_nearest():
    """q + sqrt(10) * 3/20 with q the double nearest to -3 sqrt(10)/20: the value is about 4.7e-18."""
    q = Fraction(-3 * 10**0.5 / 20)
    x = exact(f"{q.numerator}/{q.denominator} + 3*sqrt(10)/20")
    with mpmath.workdps(120):
        ref = float(mpmath.mpf(q.numerator) / q.denominator + 3 * mpmath.sqrt(10) / 20)
    assert float(x) == ref and 0 < ref < 1e-16


def test_export_refusals():
    with pytest.raises(ResourceLimitError):
        nearest_double(exact("10**400*sqrt(2)"))
    with pytest.raises(InputError, match="parameters"):
        nearest_double(exact("a*sqrt(2)"))
    with pytest.raises(InputError, match="not a real number"):
        nearest_double(exact("1 + I"))
