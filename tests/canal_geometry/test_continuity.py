"""G1/G2 joins of curves and of canal patches, the osculating cyclide and the corner blends."""

import pytest
from flint import fmpq

from symgeom.bezier import BezierCurve
from symgeom.blends.variable import control_spheres, variable_radius_blend
from symgeom.canal_geometry.continuity import (
    bezier_join_conditions,
    curve_join,
    end_sphere_contact,
    sphere_contact_along,
    surface_join,
)
from symgeom.canal_geometry.corner import (
    endpoint_curvature_squared,
    sequential_corner_blend,
    spherical_corner_blend,
    thm_3_27_conditions,
)
from symgeom.canal_geometry.cyclide import osculating_cyclide, osculating_pe_circle, patch_curve
from symgeom.canal_geometry.functions import curve_functions
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import shrink
from symgeom.laguerre import OrientedPlane
from symgeom.laguerre.curves import SphereCurve, value_at
from symgeom.laguerre.minkowski import minkowski_product
from symgeom.laguerre.regularity import curvature_squared

N0, N1 = OrientedPlane(["3/13", "4/13", "12/13"], 0), OrientedPlane(["2/3", "2/3", "1/3"], 0)
P = [(fmpq(0), fmpq(1)), (fmpq(1), fmpq(3, 2)), (fmpq(2), fmpq(6, 5)), (fmpq(3), fmpq(7, 4))]


def _continue(P, bump=0):
    p1, p2, p3 = P[1], P[2], P[3]
    q1 = (2 * p3[0] - p2[0], 2 * p3[1] - p2[1])
    q2 = (4 * p3[0] - 4 * p2[0] + p1[0], 4 * p3[1] - 4 * p2[1] + p1[1] + bump)
    return [p3, q1, q2, (fmpq(7), fmpq(2))]


@pytest.fixture(scope="module")
def blends():
    A = variable_radius_blend(N0, N1, control_spheres(N0, N1, P))
    B = variable_radius_blend(N0, N1, control_spheres(N0, N1, _continue(P)))
    C = variable_radius_blend(N0, N1, control_spheres(N0, N1, _continue(P, fmpq(1, 3))))
    return A, B, C


def _curve(pts):
    return SphereCurve.from_bezier(BezierCurve([list(s.vector) for s in control_spheres(N0, N1, pts)]))


def test_curve_joins():
    f, g, h = _curve(P), _curve(_continue(P)), _curve(_continue(P, fmpq(1, 3)))
    j = curve_join(f, 1, g, 0)
    assert j.g0 and j.g1 and j.g2
    j = curve_join(f, 1, h, 0)
    assert j.g1 and not j.g2
    j = curve_join(f, 1, _curve([(3, "7/4"), (4, "3/2"), (5, 2)]), 0)
    assert j.g0 and not j.g1
    assert not curve_join(f, 1, f, 0).g0


def test_lemma_3_14_invariants_at_joins():
    from symgeom.canal_geometry.continuity import lambda_join

    f, g, h = _curve(P), _curve(_continue(P)), _curve(_continue(P, fmpq(1, 3)))
    assert lambda_join(f, 1, g, 0).g2
    lj = lambda_join(f, 1, h, 0)
    assert lj.frame is False or not (lj.lambda1 and lj.lambda2)
    assert not lj.g2


def test_surface_joins_g2_g1_and_none(blends):
    A, B, C = blends
    jb = surface_join(A.surface, ("t", 1), B.surface, ("t", 0))
    assert jb.level == "G2"
    for _x, ka, kb in jb.samples:
        assert abs(ka[0] - kb[0]) < 1e-9 and abs(ka[1] - kb[1]) < 1e-9
    jc = surface_join(A.surface, ("t", 1), C.surface, ("t", 0))
    assert jc.level == "G1"
    assert surface_join(A.surface, ("t", 1), A.surface, ("t", 0)).level == "none"
    # reversed parametrization of the boundary: still matched (Moebius with negative orientation)
    Br = B.surface.segment(1, 1, 0)
    assert surface_join(A.surface, ("t", 1), Br, ("t", 0)).level == "G2"
    with pytest.raises(InputError):
        surface_join(A.surface, ("x", 1), B.surface, ("t", 0))


def test_bezier_join_conditions_and_end_spheres():
    sp = control_spheres(N0, N1, [(0, 1), (1, "3/2"), (2, "7/5"), (2, "7/5")])
    sq = control_spheres(N0, N1, [(2, "7/5"), (2, "7/5"), (3, "13/10"), (4, "9/5")])
    c = bezier_join_conditions([s.vector for s in sp], [s.vector for s in sq])
    assert c.collinear and c.coplanar and c.double
    with pytest.raises(InputError):
        bezier_join_conditions([s.vector for s in sp], [[9, 9, 9, 9], *[s.vector for s in sq[1:]]])
    f = SphereCurve.from_bezier(BezierCurve([list(s.vector) for s in sp]))
    e = end_sphere_contact(f, 1)
    assert e.spine_stationary and e.predicted_g2 and not e.light_like
    with pytest.raises(DegenerateConfigurationError):
        curve_join(f, 1, f, 1)
    A = variable_radius_blend(N0, N1, sp, endpoint_factors=True)
    B = variable_radius_blend(N0, N1, sq, endpoint_factors=True)
    assert surface_join(A.surface, ("t", 1), B.surface, ("t", 0)).level == "G2"
    end = sp[-1]
    assert sphere_contact_along(A.surface, ("t", 1), end.center, end.radius).level == "G2"
    start = sp[0]
    assert sphere_contact_along(A.surface, ("t", 0), start.center, start.radius).level == "G1"


def test_osculating_pe_circle_and_cyclide(blends):
    A = blends[0]
    f = patch_curve(A.spine, A.radius_curve)
    c = osculating_pe_circle(f, "1/2")
    d = [shrink(x - y) for x, y in zip(c.functions, c.centre)]
    assert shrink(minkowski_product(d, d) - c.radius_squared) == 0
    cy = osculating_cyclide(A.surface, A.spine, A.radius_curve, f, "1/2")
    assert cy.surface.degree == (2, 2) and cy.zero_distance
    assert surface_join(A.surface, ("t", "1/2"), cy.surface, ("t", 0)).level == "G2"
    # the osculating cyclide at t = 1/2 is not G2 with the canal surface at another circle
    cy2 = osculating_cyclide(A.surface, A.spine, A.radius_curve, f, "1/3")
    assert surface_join(A.surface, ("t", "1/2"), cy2.surface, ("t", 0)).level == "none"


def test_endpoint_curvature_3_48():
    C = BezierCurve([[1, 0, 0, 0], [2, 2, 0, 0], [3, 3, 3, 0], [1, 2, 1, 1]], rational=True)
    k2 = curvature_squared(curve_functions(C, "t"))
    assert value_at(k2, "t", fmpq(0)) == endpoint_curvature_squared(C, 0)
    assert value_at(k2, "t", fmpq(1)) == endpoint_curvature_squared(C, 1)
    with pytest.raises(InputError):
        endpoint_curvature_squared(BezierCurve([[0, 0], [1, 1], [2, 0]]))


def test_thm_3_27_conditions_detect_each_violation():
    V = [fmpq(3, 2)] * 4
    good = [[5, 1, 1, 1], [4, 1, 1, 1], [3, 1, 1, 1], V, V]
    c = thm_3_27_conditions(good[0], [1, 0, 0], 0, good, edge_axis=0)
    assert c.tangent and c.double_end and c.curvature and c.overlap_ok
    assert not thm_3_27_conditions(good[0], [1, 0, 0], 0, [good[0], [4, 1, "11/10", 1], *good[2:]]).tangent
    assert not thm_3_27_conditions(good[0], [1, 0, 0], 0, [*good[:3], [2, 2, 2, 2], V]).double_end
    assert not thm_3_27_conditions(good[0], [1, 0, 0], 0, [*good[:2], [3, "13/10", "13/10", "13/10"], V, V]).curvature


def test_spherical_corner_blend_is_g2_across_every_join():
    b = spherical_corner_blend()
    assert len(b.joins) == 12 and b.passed
    assert all(j.result.level == "G2" for j in b.joins)
    assert {p.bidegree if hasattr(p, "bidegree") else p.degree for p in b.patches.values()} >= {(2, 2)}


def test_sequential_corner_blend_is_g1():
    b = sequential_corner_blend(1, 3)
    levels = [j.result.level for j in b.joins]
    assert levels[:3] == ["G1"] * 3 and levels[3:] == ["G2"] * 3
    with pytest.raises(InputError):
        sequential_corner_blend(1, "1/2")
    t = sequential_corner_blend(("1/2", "1/2", 2), 4)
    assert t.patches["torus"].bidegree == (2, 2) and t.patches["torus"].verify().passed
    assert [j.result.level for j in t.joins] == ["G1"] * 3
    with pytest.raises(InputError):
        sequential_corner_blend((1, 2, 3), 4)  # three different radii: not built
    with pytest.raises(InputError):
        sequential_corner_blend((2, 2, 1), 4)  # odd radius smaller: the ball cannot roll inside


def test_surface_join_over_a_field_with_square_roots():
    """A general-position plane/cone blend (coefficients in Q(sqrt 2, sqrt 3, sqrt 5)) split at t = 1/2: the
    halves join G2 (same surface), also with one boundary reversed."""
    from symgeom.blends.spec import blend_from_spec

    spec = {
        "surfaces": [
            {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"},
            {"type": "cone", "spheres": [["1", "2", "3", "2"], ["2", "1", "5", "3"]]},
        ],
        "radius": "1/10",
    }
    p = blend_from_spec(spec)
    a, b = p.surface.subdivide(0, "1/2")
    assert surface_join(a, ("t", 1), b, ("t", 0)).level == "G2"
    assert surface_join(a, ("t", 1), b.segment(1, 1, 0), ("t", 0)).level == "G2"
    assert surface_join(a, ("t", 1), b, ("t", 1)).level == "none"


def test_dupin_cyclide_patch_needs_zero_distance(blends):
    from symgeom.canal_geometry.cyclide import dupin_cyclide_patch, osculating_spheres

    A = blends[0]
    f = patch_curve(A.spine, A.radius_curve)
    c = osculating_pe_circle(f, "1/2")
    good = osculating_spheres(A.surface, A.spine, A.radius_curve, f, "1/2")
    assert dupin_cyclide_patch(c.functions, good.functions).degree == (2, 2)
    other = osculating_spheres(A.surface, A.spine, A.radius_curve, f, "1/3")
    with pytest.raises(DegenerateConfigurationError):
        dupin_cyclide_patch(c.functions, other.functions)
