"""The error bounds: never below the error of the printed program in IEEE arithmetic (emulated here with Python
floats, so no compiler is needed), the pointwise bound below the uniform one, and failures that are loud."""

import random
from fractions import Fraction

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.codegen import bounds, build_kernel, verify
from symgeom.codegen.bounds import PointwiseAnalyzer, upper_of
from symgeom.codegen.constants import UNIT_ROUNDOFF, double_to_fmpq, to_double
from symgeom.codegen.kernel import prove_kernel
from symgeom.codegen.ranges import net_lower_bound
from symgeom.codegen.sampling import sample_points
from symgeom.errors import DegenerateConfigurationError, ResourceLimitError, VerificationError

coef = st.fractions(min_value=-50, max_value=50, max_denominator=40).map(lambda f: fmpq(f.numerator, f.denominator))
weight = st.fractions(min_value=Fraction(1, 4), max_value=4, max_denominator=20).map(
    lambda f: fmpq(f.numerator, f.denominator)
)


def _check_emulated(kernel, n=24, seed=0):
    """IEEE evaluation of every piece's program (Python floats) against the exact values and both bounds."""
    worst = 0.0
    for s in sample_points(kernel.domain, n, seed, kernel.piecewise.breakpoints):
        piece = kernel.piecewise.piece_at(s.point)
        got = piece.program.evaluate_outputs([float(x) for x in s.point], to_double)
        exact = kernel.reference(s.point)
        _vals, pb = PointwiseAnalyzer(piece.program).run(s.point)
        for c, (g, q, b) in enumerate(zip(got, exact, pb)):
            err = abs(double_to_fmpq(g) - q)
            assert err <= upper_of(b) <= kernel.absolute_bound[c], (s.point, c, float(err), float(upper_of(b)))
            if upper_of(b):
                worst = max(worst, float(err / upper_of(b)))
    return worst


@settings(max_examples=15, deadline=None)
@given(
    st.lists(st.tuples(weight, coef, coef), min_size=2, max_size=7),
    st.sampled_from(["de-casteljau", "horner", "expanded"]),
)
def test_rational_curves_within_bounds(pts, strategy):
    C = BezierCurve([list(p) for p in pts], rational=True)
    _check_emulated(build_kernel(C, strategy=strategy))


@settings(max_examples=10, deadline=None)
@given(
    st.integers(1, 3), st.integers(1, 3), st.randoms(use_true_random=False), st.sampled_from(["de-casteljau", "horner"])
)
def test_polynomial_surfaces_within_bounds(m, n, rnd, strategy):
    net = [
        [[fmpq(rnd.randint(-90, 90), rnd.randint(1, 30)) for _ in range(3)] for _ in range(n + 1)] for _ in range(m + 1)
    ]
    _check_emulated(build_kernel(BezierSurface(net), strategy=strategy))


def test_bound_is_not_vacuous():
    """On the blend the error reaches a sizeable fraction of the pointwise bound, so a wrong bound would show."""
    from symgeom.blends.plane_cone import plane_cone_blend

    k = build_kernel(plane_cone_blend("elliptic", 5, 3, 1, "7/20").surface)
    assert _check_emulated(k, 200, 3) > 0.05
    assert max(float(b) for b in k.absolute_bound) < 2e-13


def test_a_wrong_bound_fails_loudly(monkeypatch):
    """With the unit roundoff replaced by 0 the analysis claims exactness; the harness must refuse the kernel."""
    from symgeom.blends.plane_cone import plane_cone_blend

    monkeypatch.setattr(bounds, "U", fmpq(0))
    k = build_kernel(plane_cone_blend("elliptic", 5, 3, 1, "7/20").surface, strategy="horner")
    with pytest.raises(VerificationError, match="exceeds"):
        verify(k, "numpy", "bad", points=64, time_points=0)
    rep = verify(k, "numpy", "bad", points=64, time_points=0, raise_on_failure=False)
    assert rep.status == "failed" and rep.violations


def test_a_wrong_program_is_caught_by_the_proof():
    C = BezierCurve([[0], [1], [3]])
    k = build_kernel(C, strategy="horner")
    prog = k.piecewise.pieces[(0,)].program
    i = next(j for j, n in enumerate(prog.nodes) if n.op == "const" and n.value == 2)
    node = prog.nodes[i]
    prog.nodes[i] = type(node)("const", (), fmpq(2) + fmpq(1, 10**30))
    k.bounds = {idx: bounds.uniform_bound(p) for idx, p in k.piecewise.pieces.items()}
    with pytest.raises(VerificationError, match="differs"):
        prove_kernel(k)  # through the symbolic values of the analysis
    for b in k.bounds.values():
        b.values.clear()
    with pytest.raises(VerificationError, match="differs"):
        prove_kernel(k)  # through exact evaluation of the program


def test_vanishing_weight_is_refused():
    C = BezierCurve([[1, 0], [-3, 1], [1, 2]], rational=True)  # W(t) = 1 - 8t + 8t^2 has roots in (0, 1)
    with pytest.raises(DegenerateConfigurationError, match=r"vanish|changes sign"):
        build_kernel(C)


def test_denominator_lower_bound_is_certified():
    # W = (1 - t)^2 + t^2 >= 1/2, Bernstein net (1, 0, 1): the lower bound needs subdivision
    sign, low = net_lower_bound([1, 0, 1], 1)
    assert sign == 1 and 0 < low <= fmpq(1, 2) and low >= fmpq(1, 4)
    sign, low = net_lower_bound([-2, -1, -3], 1)
    assert sign == -1 and 0 < low <= 1


def test_overflow_is_refused():
    from symgeom.codegen.expression import Expression

    E = Expression(["u*v + 1"], ["u", "v"], [["0", "10**200"], ["0", "10**200"]])
    with pytest.raises(ResourceLimitError, match="overflow"):
        build_kernel(E, strategy="factored")
    with pytest.raises(ResourceLimitError, match="beyond the range of doubles"):
        build_kernel(BezierCurve([[10**400], [1]]))


def test_horner_bound_is_at_most_higham():
    """Higham 2002, eq. (5.3): |p - fl(p)| <= gamma_2n sum |a_i| |x|^i; with dyadic coefficients on [0, 1]."""
    rng = random.Random(4)
    u = UNIT_ROUNDOFF
    for n in range(1, 9):
        a = [fmpq(rng.randint(-64, 64), 8) for _ in range(n + 1)]
        C = BezierCurve.from_monomial([a])
        k = build_kernel(C, strategy="horner")
        gamma = 2 * n * u / (1 - 2 * n * u)
        assert k.absolute_bound[0] <= gamma * sum(abs(x) for x in a) + bounds.ETA * 4 * n
