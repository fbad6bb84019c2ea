"""Exact oracles: the values are exact, the decimals correctly rounded, curvature right on known surfaces."""

import csv
import io

from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.codegen.golden import BICUBIC
from symgeom.codegen.oracle import oracle, to_csv
from symgeom.codegen.quantities import gaussian_curvature_numerator
from symgeom.exact import exact


def _q(s):
    return exact(s)


OCTANT = BezierSurface(  # the octant of the unit sphere as a rational biquadratic patch (degenerate at the pole)
    [
        [[1, 1, 0, 0], [1, 1, 1, 0], [2, 0, 2, 0]],
        [[1, 1, 0, 1], [1, 1, 1, 1], [2, 0, 2, 2]],
        [[2, 0, 0, 2], [2, 0, 0, 2], [4, 0, 0, 4]],
    ],
    rational=True,
)


def test_points_are_exact_and_decimals_rounded():
    d = oracle(OCTANT, 20, 3, 25, ["point"])
    assert d["format"] == "symgeom-oracle/2" and d["points"] == 20
    for s in d["samples"]:
        p = [_q(x) for x in s["parameters"]["exact"]]
        assert [float(x) for x in s["parameters"]["double"]] == [float(x) for x in p]
        want = OCTANT.point(p)
        got = [_q(s["values"][c]["exact"]) for c in "xyz"]
        assert got == want
        assert sum(x * x for x in got) == 1  # on the unit sphere, exactly
        for c, w in zip("xyz", want):
            dec = s["values"][c]["decimal"]
            assert abs(fmpq(*[int(x) for x in _frac(dec)]) - w) <= fmpq(1, 10**23) or w == 0


def _frac(dec):
    from fractions import Fraction

    f = Fraction(dec)
    return f.numerator, f.denominator


def test_sphere_curvature_and_singular_corners():
    d = oracle(OCTANT, 30, 1, 12, ["curvature", "normal"])
    undefined = [s for s in d["samples"] if s.get("undefined")]
    assert undefined and all(s["values"]["K"] is None for s in undefined)
    for s in d["samples"]:
        if not s.get("undefined"):
            assert s["values"]["K"]["exact"] == "1" and s["values"]["H2"]["exact"] == "1"
            assert abs(float(s["values"]["H"]["decimal"])) == 1.0


def test_gaussian_curvature_agrees_with_the_bezier_algebra():
    S = BezierSurface(BICUBIC)
    Kn = gaussian_curvature_numerator(S)
    n = S.derivative(0).cross(S.derivative(1))
    d = oracle(S, 12, 2, 10, ["curvature", "d1", "d2"])
    for s in d["samples"]:
        p = [_q(x) for x in s["parameters"]["exact"]]
        nn = n.norm_squared().point(p)[0]
        if nn == 0:
            continue
        assert _q(s["values"]["K"]["exact"]) == Kn.point(p)[0] / nn**2
        assert [_q(s["values"][f"du_{c}"]["exact"]) for c in "xyz"] == S.derivative(0).point(p)
        assert [_q(s["values"][f"duv_{c}"]["exact"]) for c in "xyz"] == S.derivative(0).derivative(1).point(p)


def test_rational_derivatives_agree_with_the_quotient_rule_objects():
    Q = BezierCurve([[1, 1, 0], [1, 1, 1], [2, 0, 2]], rational=True)
    d = oracle(Q, 10, 0, 10, ["d1", "d2", "curvature"])
    D1, D2 = Q.derivative(), Q.derivative().derivative()
    for s in d["samples"]:
        t = _q(s["parameters"]["exact"][0])
        assert [_q(s["values"][f"dt_{c}"]["exact"]) for c in "xy"] == list(D1(t))
        assert [_q(s["values"][f"dtt_{c}"]["exact"]) for c in "xy"] == list(D2(t))
        assert s["values"]["kappa2"]["exact"] == "1"  # the unit circle
        assert s["values"]["kappa"]["decimal"] == "1.000000000e+00"


def test_csv_matches_json():
    d = oracle(OCTANT, 6, 0, 8, ["point", "curvature"])
    rows = list(csv.reader(io.StringIO(to_csv(d))))
    head = rows[0]
    assert head[:7] == ["kind", "side_u", "side_v", "u", "v", "u_exact", "v_exact"]
    assert {"x", "x_decimal", "x_scale", "H", "H_decimal", "H_scale"} <= set(head)
    for r, s in zip(rows[1:], d["samples"]):
        rec = dict(zip(head, r))
        assert rec["kind"] == s["kind"] and rec["u_exact"] == s["parameters"]["exact"][0]
        assert rec["x"] == s["values"]["x"]["exact"]


def test_blend_curvatures_satisfy_canal_surface_theory():
    """A canal surface of radius R has the principal curvature 1/R (up to orientation) along its characteristic
    circles (Dahl 2014, sec. 3.3), so H^2 = (K R + 1/R)^2 / 4 exactly: an independent check of K and H."""
    from symgeom.blends.plane_cone import plane_cone_blend

    S = plane_cone_blend("elliptic", 5, 3, 1, "7/20").surface
    d = oracle(S, 30, 5, 10, ["curvature"])
    for s in d["samples"]:
        K, H2 = _q(s["values"]["K"]["exact"]), _q(s["values"]["H2"]["exact"])
        assert H2 == (K + 1) ** 2 / 4
