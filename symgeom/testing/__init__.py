"""symgeom as the test oracle of a float spline library: compare its results with exact values.

* :func:`reference` gives the oracle's samples (exact values, correctly rounded decimals and reference
  scales) at the parameters a peer library was evaluated at (doubles read exactly), on either side of a knot;
* :func:`assert_matches_oracle` checks a peer's float result against a sample, ``|r - exact| <= rtol * scale``,
  and fails with a message naming the column, the parameter, the side, the exact and the peer's values;
  :func:`relative_errors` and :class:`ErrorTable` measure instead of asserting;
* :func:`to_fraction` / :func:`from_fraction`, :func:`value_fraction`, :func:`parameter_fractions`: exact values
  as :class:`fractions.Fraction` (``flint.fmpq`` does not compare equal to a Fraction, nor mix with one);
* :mod:`symgeom.testing.strategies`: hypothesis strategies of exact curves and surfaces a float library gets
  without rounding, their parameters, and the pairs (exact object, peer object);
* :mod:`symgeom.testing.plugin`: pytest fixtures ``symgeom_oracle``, ``assert_oracle`` and ``symgeom_errors``,
  enabled by ``pytest_plugins = ["symgeom.testing.plugin"]`` in a conftest.py.

Names are imported on first use: ``import symgeom.testing`` needs neither hypothesis nor pytest.

>>> from fractions import Fraction
>>> from symgeom.testing import assert_matches_oracle, reference, value_fraction
>>> from symgeom.bezier import BezierCurve
>>> (s,) = reference(BezierCurve([[0, 0], [1, 3]]), [0.25], "point")
>>> assert_matches_oracle([0.25, 0.75], s, quantity="point")
>>> value_fraction(s, "y") == Fraction(3, 4)
True
"""

from __future__ import annotations

from symgeom.lazy import lazy_names

__getattr__, __dir__, __all__ = lazy_names(
    globals(),
    {
        "matching": [
            "DEFAULT_RTOL",
            "ErrorTable",
            "assert_matches_oracle",
            "columns_of",
            "compare",
            "relative_errors",
        ],
        "rationals": ["from_fraction", "parameter_fractions", "to_fraction", "value_fraction"],
        "samples": ["reference"],
    },
    submodules=True,
)
