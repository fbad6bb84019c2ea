"""``symgeom bench``: speed measured with the baseline in the same run, reported as ratios.

>>> {"product", "derivative", "canal", "march"} <= set(cases())
True
"""

from symgeom.bench.harness import CaseResult, Timing, cases

__all__ = ["CaseResult", "Timing", "cases"]
