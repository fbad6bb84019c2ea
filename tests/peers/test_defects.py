"""The peer defects the oracle found, each as a minimal reproduction ready for an upstream bug report: the
smallest exact input, the call, and the exact expected value (which ``test_the_expected_values_are_the_oracles``
checks against symgeom's oracle). They are expected failures, strict: when upstream fixes one, its test passes
and the suite says so (then remove the mark, and the ``defect`` of the operation in compare.py).

Found with splipy 1.10.1 and OCCT 8.0.1 (cadquery-ocp-novtk); geomdl 5.4 showed none.
"""

from __future__ import annotations

import inspect
import sys

import numpy as np
import pytest

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineSurface
from symgeom.codegen.oracle import oracle
from tests.peers import compare
from tests.peers.conftest import need

# The cubic (1 - t)^3 P0 + ... with P = (0,0,0), (1,0,0), (1,1,0), (1,1,1): at t = 1/2 the torsion is 16/9,
# the point (7/8, 1/2, 1/8).
CUBIC = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [1, 1, 1]]
CUBIC_TORSION = 16 / 9
CUBIC_POINT = [7 / 8, 1 / 2, 1 / 8]

# The rational bilinear patch with corners (0,0,0), (1,0,0) of weight 2, (0,1,0), (1,1,1) (splipy's control
# points u fastest, weight last, premultiplied): at (1/2, 1/2), S_uv = (16/125, -16/125, 112/125).
PATCH = [[0, 0, 0, 1], [2, 0, 0, 2], [0, 1, 0, 1], [1, 1, 1, 1]]
PATCH_DUV = [16 / 125, -16 / 125, 112 / 125]

# A quadratic-by-linear surface with unit weights and a simple knot at u = 1/2 (S_uu jumps there):
# points (i, j, z_i), z = 0, 1, 0, 1; S_uu at (1/2, 1/4) is (-4, 0, -12) from the left, (4, 0, 12) from the right.
KNOTTED = [[i, j, [0, 1, 0, 1][i], 1] for j in range(2) for i in range(4)]
KNOTTED_DUU_LEFT = [-4.0, 0.0, -12.0]

# The hyperbolic paraboloid z = u v as a bilinear Bezier patch: at (1/2, 1/2) K = -4/9.
SADDLE = [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]
SADDLE_K = -4 / 9

# (exact symgeom object, parameter, side, column, the exact value the reproductions above state)
EXPECTED = [
    (BezierCurve(CUBIC), ("1/2",), "right", "torsion", "16/9"),
    (BezierCurve([[1, *p] for p in CUBIC], rational=True), ("1/2",), "right", "torsion", "16/9"),
    (BezierCurve([[1, *p] for p in CUBIC], rational=True), ("1/2",), "right", "x", "7/8"),
    (
        BezierSurface([[[1, 0, 0, 0], [1, 0, 1, 0]], [[2, 2, 0, 0], [1, 1, 1, 1]]], rational=True),
        ("1/2", "1/2"),
        "right",
        "duv_z",
        "112/125",
    ),
    (
        BSplineSurface(
            (2, 1),
            ([0, 0, 0, "1/2", 1, 1, 1], [0, 0, 1, 1]),
            [[[1, i, j, [0, 1, 0, 1][i]] for j in range(2)] for i in range(4)],
            rational=True,
        ),
        ("1/2", "1/4"),
        "left",
        "duu_z",
        "-12",
    ),
    (BezierSurface(SADDLE), ("1/2", "1/2"), "right", "K", "-4/9"),
]


@pytest.mark.parametrize("obj, at, side, column, exact", EXPECTED)
def test_the_expected_values_are_the_oracles(obj, at, side, column, exact):
    quantities = list(dict.fromkeys([compare_quantity(column), "d1"]))
    (sample,) = oracle(obj, at=[at], side=side, quantities=quantities)["samples"]
    assert sample["values"][column]["exact"] == exact


def compare_quantity(column: str) -> str:
    if column in ("x", "y", "z"):
        return "point"
    if column.startswith("d"):
        return f"d{len(column.split('_')[0]) - 1}"
    return column


# -- splipy ---------------------------------------------------------------------------------------------------


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="splipy 1.10: Curve.torsion(t) dots v x a with a")
def test_splipy_torsion_at_a_scalar_parameter_is_zero():
    """``Curve.torsion(t)`` at a scalar t returns 0 for every curve: the single-point branch computes
    ``np.dot(w, a)`` (w = v x a, so always 0) where the list branch uses ``np.dot(w, da)``."""
    splipy = need("splipy")
    curve = splipy.Curve(splipy.BSplineBasis(4), CUBIC)
    assert curve.torsion(0.5) == pytest.approx(CUBIC_TORSION, rel=1e-12)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="splipy 1.10: rational derivative shapes differ")
def test_splipy_rational_curve_torsion_at_a_one_element_list():
    """``Curve.torsion([t])`` on a rational curve returns three wrong numbers: ``derivative([t], d=1)`` is
    (1, 3) but the rational ``derivative([t], d=2)`` and ``d=3`` are squeezed to (3,), so the cross and dot
    products broadcast wrongly. (Unit weights suffice; a polynomial curve is right.)"""
    splipy = need("splipy")
    curve = splipy.Curve(splipy.BSplineBasis(4), [[*p, 1] for p in CUBIC], rational=True)
    result = np.asarray(curve.torsion([0.5]))
    assert result.shape == (1,) and result[0] == pytest.approx(CUBIC_TORSION, rel=1e-12)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="splipy 1.10: quotient rule applied to d=0")
def test_splipy_rational_curve_derivative_of_order_zero_is_zero():
    """``Curve.derivative(t, d=0)`` on a rational curve returns 0: SplineObject.derivative applies the quotient
    rule (x/W)' = x'/W - x W'/W^2 with x' = x and W' = W. A polynomial curve returns the point."""
    splipy = need("splipy")
    curve = splipy.Curve(splipy.BSplineBasis(4), [[*p, 1] for p in CUBIC], rational=True)
    assert curve.derivative(0.5, d=0) == pytest.approx(CUBIC_POINT, rel=1e-12)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="splipy 1.10: d=[1, 1] compared with tuples")
def test_splipy_rational_surface_derivative_with_d_as_a_list_is_zero():
    """``Surface.derivative(u, v, d=[1, 1])`` (the documented type ``[int]``) on a rational surface returns
    zeros for every order 2 and 3: the rational branch compares ``derivs == (1, 1)``, a list with a tuple.
    ``d=(1, 1)`` gives the right value."""
    splipy = need("splipy")
    patch = splipy.Surface(splipy.BSplineBasis(2), splipy.BSplineBasis(2), PATCH, rational=True)
    assert patch.derivative(0.5, 0.5, d=[1, 1]) == pytest.approx(PATCH_DUV, rel=1e-12)


@pytest.mark.xfail(strict=True, raises=IndexError, reason="splipy 1.10: rational branch indexes [:, :, -1]")
def test_splipy_rational_surface_derivative_with_tensor_false_crashes():
    """``Surface.derivative(u, v, d=(1, 1), tensor=False)`` on a rational surface raises IndexError ("too many
    indices for array"): the rational branch of orders 2 and 3 indexes the result as a tensor grid."""
    splipy = need("splipy")
    patch = splipy.Surface(splipy.BSplineBasis(2), splipy.BSplineBasis(2), PATCH, rational=True)
    result = patch.derivative([0.5], [0.5], d=(1, 1), tensor=False)
    assert np.asarray(result).reshape(-1) == pytest.approx(PATCH_DUV, rel=1e-12)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="splipy 1.10: above=(a, b) used as one bool")
def test_splipy_rational_surface_derivative_ignores_above_per_direction():
    """``Surface.derivative(u, v, d=(2, 0), above=(False, True))`` on a rational surface returns the limit
    from above in u: the rational branch of orders 2 and 3 passes the tuple as ``from_right`` to each basis,
    where any tuple is true (``above=(False, False)`` too). A polynomial surface, or ``above=False``, is right."""
    splipy = need("splipy")
    surface = splipy.Surface(
        splipy.BSplineBasis(3, [0, 0, 0, 0.5, 1, 1, 1]), splipy.BSplineBasis(2), KNOTTED, rational=True
    )
    assert surface.derivative(0.5, 0.25, d=(2, 0), above=(False, True)) == pytest.approx(KNOTTED_DUU_LEFT)


# -- OCCT -----------------------------------------------------------------------------------------------------


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="OCCT 8.0.1: RequireCurvature reads a stale value")
def test_occt_surface_curvature_first_query_returns_zero():
    """``GeomLProp_SLProps(S, u, v, 2, tol).GaussianCurvature()`` as the first query returns 0.0 (likewise
    MeanCurvature, MaxCurvature, MinCurvature): ``RequireCurvature(*this, myGausCurv)`` takes the member by
    value, read before it calls ``IsCurvatureDefined()``, which computes it. Calling ``IsCurvatureDefined()``
    first gives -4/9."""
    need("OCCT")
    from OCP.collections import Array2_gp_Pnt  # TColgp_Array2OfPnt
    from OCP.Geom import Geom_BezierSurface
    from OCP.GeomLProp import GeomLProp_SLProps
    from OCP.gp import gp_Pnt

    poles = Array2_gp_Pnt(1, 2, 1, 2)
    for i in range(2):
        for j in range(2):
            poles.SetValue(i + 1, j + 1, gp_Pnt(*map(float, SADDLE[i][j])))
    props = GeomLProp_SLProps(Geom_BezierSurface(poles), 0.5, 0.5, 2, 1e-9)
    assert props.GaussianCurvature() == pytest.approx(SADDLE_K, rel=1e-12)


def test_every_defect_of_compare_is_a_strict_expected_failure_here():
    here = sys.modules[__name__]
    for op in compare.OPERATIONS:
        if op.defect:
            fn = getattr(here, op.defect)
            (mark,) = [m for m in getattr(fn, "pytestmark", []) if m.name == "xfail"]
            assert mark.kwargs["strict"] is True
            assert inspect.getdoc(fn)


def _saddle_props():
    from OCP.collections import Array2_gp_Pnt
    from OCP.Geom import Geom_BezierSurface
    from OCP.GeomLProp import GeomLProp_SLProps
    from OCP.gp import gp_Pnt

    poles = Array2_gp_Pnt(1, 2, 1, 2)
    for i in range(2):
        for j in range(2):
            poles.SetValue(i + 1, j + 1, gp_Pnt(*map(float, SADDLE[i][j])))
    return GeomLProp_SLProps(Geom_BezierSurface(poles), 0.5, 0.5, 2, 1e-9)


def test_the_splipy_workarounds_give_the_expected_values():
    """The same inputs through the call styles that work: the reproductions' data and expected values are right,
    only the failing call is wrong."""
    splipy = need("splipy")
    cubic = splipy.Curve(splipy.BSplineBasis(4), CUBIC)
    rational_cubic = splipy.Curve(splipy.BSplineBasis(4), [[*p, 1] for p in CUBIC], rational=True)
    patch = splipy.Surface(splipy.BSplineBasis(2), splipy.BSplineBasis(2), PATCH, rational=True)
    knotted = splipy.Surface(
        splipy.BSplineBasis(3, [0, 0, 0, 0.5, 1, 1, 1]), splipy.BSplineBasis(2), KNOTTED, rational=True
    )
    assert cubic.torsion([0.5, 0.5])[0] == pytest.approx(CUBIC_TORSION, rel=1e-12)
    assert rational_cubic.torsion([0.5, 0.5])[0] == pytest.approx(CUBIC_TORSION, rel=1e-12)
    assert rational_cubic(0.5) == pytest.approx(CUBIC_POINT, rel=1e-12)
    assert patch.derivative(0.5, 0.5, d=(1, 1)) == pytest.approx(PATCH_DUV, rel=1e-12)
    assert knotted.derivative(0.5, 0.25, d=(2, 0), above=False) == pytest.approx(KNOTTED_DUU_LEFT)


def test_the_occt_workaround_gives_the_expected_value():
    """``IsCurvatureDefined()`` first, then the curvature: the reproduction's input and value are right."""
    need("OCCT")
    props = _saddle_props()
    assert props.IsCurvatureDefined()
    assert props.GaussianCurvature() == pytest.approx(SADDLE_K, rel=1e-12)
