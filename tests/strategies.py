"""Hypothesis strategies for exact rational data, and exact test placements."""

from fractions import Fraction

from flint import fmpq
from hypothesis import strategies as st

rationals = st.fractions(min_value=-50, max_value=50, max_denominator=60).map(
    lambda f: fmpq(f.numerator, f.denominator)
)
unit_rationals = st.fractions(min_value=0, max_value=1, max_denominator=64).map(
    lambda f: fmpq(f.numerator, f.denominator)
)
positive_rationals = st.fractions(min_value=Fraction(1, 10), max_value=20, max_denominator=30).map(
    lambda f: fmpq(f.numerator, f.denominator)
)


@st.composite
def curves(draw, max_degree=6, dim=None, rational=None):
    from symgeom.bezier import BezierCurve

    n = draw(st.integers(0, max_degree))
    d = dim if dim is not None else draw(st.integers(1, 3))
    rat = draw(st.booleans()) if rational is None else rational
    pts = []
    for _ in range(n + 1):
        p = [draw(rationals) for _ in range(d)]
        if rat:
            p = [draw(positive_rationals), *p]
        pts.append(p)
    return BezierCurve(pts, rational=rat)


@st.composite
def surfaces(draw, max_degree=3, dim=None, rational=None):
    from symgeom.bezier import BezierSurface

    m = draw(st.integers(0, max_degree))
    n = draw(st.integers(0, max_degree))
    d = dim if dim is not None else draw(st.integers(1, 3))
    rat = draw(st.booleans()) if rational is None else rational
    net = []
    for _ in range(m + 1):
        row = []
        for _ in range(n + 1):
            p = [draw(rationals) for _ in range(d)]
            if rat:
                p = [draw(positive_rationals), *p]
            row.append(p)
        net.append(row)
    return BezierSurface(net, rational=rat)


def moved_spec(conf):
    """A catalogue configuration moved by an exact rotation (Cayley) and a translation, as a blend spec."""
    from flint import fmpq_mat

    p, q, r = fmpq(2, 7), fmpq(1, 3), fmpq(-1, 4)
    A = fmpq_mat(3, 3, [0, -r, q, r, 0, -p, -q, p, 0])
    Id = fmpq_mat(3, 3, [1, 0, 0, 0, 1, 0, 0, 0, 1])
    M = (Id - A) * (Id + A).inv()
    M = [[M[i, j] for j in range(3)] for i in range(3)]
    tr = [2, fmpq(-1, 3), fmpq(5, 2)]
    return {"surfaces": [s.transform(M, tr).to_json() for s in conf.surfaces], "radius": str(conf.radius)}
