"""Degenerate input is refused, not answered (issue "Input is data, never code", point 4).

Each degenerate configuration raises the right :mod:`symgeom.errors` exception with a one-line message that says
what is degenerate (CLI: exit 2, one line ``symgeom: error: ...`` on stderr, never the internal error of exit 70,
never a "passed" verification), and the valid near-special cases next to them still work.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from flint import fmpq

from symgeom.analysis.trichotomy import curvature_regions, trichotomy
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.blends.catalogue import build, quadratic_cone_cone
from symgeom.blends.plane_cone import plane_cone_blend, plane_cone_blend_general
from symgeom.blends.spec import blend_from_spec, blend_two_surfaces
from symgeom.canal.algorithm import blend_from_curve
from symgeom.canal.verify import verify_blend_patch
from symgeom.canal_geometry.curvature import principal_curvatures_at
from symgeom.canal_geometry.envelope import envelope_geometry
from symgeom.cli.main import main
from symgeom.errors import DegenerateConfigurationError, InputError, NotRationalError, SymgeomError
from symgeom.exact.field import exact
from symgeom.laguerre.curves import SphereCurve
from symgeom.laguerre.surfaces import Cone, OrientedPlane, SphereSurface
from symgeom.numeric.parametric import ParametricFace

PLANE = {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}
README_CONE = {"type": "cone", "spheres": [["1", "2", "3", "2"], ["2", "1", "5", "3"]]}
UPRIGHT_CONE = {"type": "cone", "spheres": [["0", "0", "3", "1"], ["0", "0", "5", "2"]]}


def _cone(*spheres: list[str]) -> dict:
    return {"type": "cone", "spheres": [list(s) for s in spheres]}


def _surface(points: list, rational: bool = False) -> dict:
    return {
        "type": "bezier-surface",
        "rational": rational,
        "degree": [len(points) - 1, len(points[0]) - 1],
        "points": points,
    }


POINT_SURFACE = _surface([[["1", "2", "3"], ["1", "2", "3"]], [["1", "2", "3"], ["1", "2", "3"]]])
CURVE_SURFACE = _surface([[["0", "0", "0"], ["1", "0", "0"]], [["1", "0", "0"], ["2", "0", "0"]]])  # x = u + v
POLE_SURFACE = _surface(  # weights 1, -1, 1, 1: the weight changes sign inside the domain
    [[["1", "0", "0", "0"], ["-1", "0", "1", "0"]], [["1", "1", "0", "0"], ["1", "1", "1", "1"]]], rational=True
)


def _write(tmp_path: Path, name: str, data: Any) -> str:
    f = tmp_path / name
    f.write_text(json.dumps(data))
    return str(f)


def _refused(capsys: pytest.CaptureFixture, argv: list[str], *fragments: str) -> str:
    """Run the CLI in process: exit 2, exactly one line on stderr starting with 'symgeom: error: ', containing
    every fragment; returns the message."""
    rc = main(argv)
    err = capsys.readouterr().err
    assert rc == 2, err
    assert err.endswith("\n") and err.count("\n") == 1, err
    assert err.startswith("symgeom: error: "), err
    for frag in fragments:
        assert frag in err, (frag, err)
    return err


def _spec(tmp_path: Path, spec: dict) -> list[str]:
    return ["blend", "--spec", _write(tmp_path, "spec.json", spec)]


# ------------------------------------------------------------------------------------------------------------
# 1. zero-width parameter ranges and patches that are curves or points
# ------------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("interval", "fragment"), [(["1/2", "1/2"], "zero width (t0 = t1)"), (["1", "-1"], "reversed (t0 > t1)")]
)
def test_blend_spec_refuses_empty_or_reversed_interval(tmp_path, capsys, interval, fragment):
    spec = {"surfaces": [PLANE, README_CONE], "radius": "1/10", "parameter_interval": interval}
    _refused(capsys, _spec(tmp_path, spec), fragment, "give t0 < t1")
    planes = {"surfaces": [PLANE, {"type": "plane", "normal": ["1", "0", "0"], "offset": "0"}], "radius": "1/2"}
    with pytest.raises(InputError, match="t0 < t1"):
        blend_from_spec(dict(planes, parameter_interval=interval))


def test_blend_spec_accepts_a_proper_interval(tmp_path, capsys):
    spec = {"surfaces": [PLANE, README_CONE], "radius": "1/10", "parameter_interval": ["0", "1/2"]}
    assert main([*_spec(tmp_path, spec), "--format", "text"]) == 0
    out = capsys.readouterr().out
    assert "14/14 checks passed" in out


def test_plane_cone_command_refuses_zero_width(capsys):
    base = ["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "1", "--v0", "7/20"]
    _refused(capsys, [*base, "--t0", "1/2", "--t1", "1/2"], "1/2")
    with pytest.raises(InputError, match="zero width"):
        plane_cone_blend("elliptic", 5, 3, 1, "7/20", "1/2", "1/2")
    with pytest.raises(InputError, match="reversed"):
        plane_cone_blend("elliptic", 5, 3, 1, "7/20", 1, -1)
    assert plane_cone_blend("elliptic", 5, 3, 1, "7/20", "-1/2", "1/2").verify().passed


def test_catalogue_build_refuses_zero_width():
    conf = quadratic_cone_cone("elliptic", 5, 3, 1, "1/2", 3)
    with pytest.raises(InputError, match="zero width"):
        build(conf, "1/3", "1/3")  # was ZeroDivisionError (root hints divide by t1 - t0)


def test_verifier_refuses_patches_that_are_curves_or_points():
    P = plane_cone_blend("elliptic", 5, 3, 1, "7/20")
    curve = P.surface.segment(0, fmpq(1, 3), fmpq(1, 3))  # zero width in t: F_t = 0
    with pytest.raises(DegenerateConfigurationError, match="is a curve"):
        verify_blend_patch(curve, P.spine, 1, *P.surfaces)
    point = BezierSurface([[[0, 0, 0], [0, 0, 0]], [[0, 0, 0], [0, 0, 0]]])
    with pytest.raises(DegenerateConfigurationError, match="single point"):
        verify_blend_patch(point, P.spine, 1, *P.surfaces)
    assert P.verify().passed  # the patch itself: 14/14


def test_a_single_sphere_sweeps_nothing():
    P0, P1 = OrientedPlane([0, 0, 1], 0), OrientedPlane([1, 0, 0], 0)
    f = BezierCurve([[1, 0, 1, 1]] * 3)
    with pytest.raises(DegenerateConfigurationError, match="single sphere"):
        blend_from_curve(f, P0, P1)
    points = BezierCurve([[0, 0, 0, 0], [0, 1, 0, 0]])  # radius 0: the spheres are points of the edge
    with pytest.raises(DegenerateConfigurationError, match="radius of the curve of spheres is 0"):
        blend_from_curve(points, P0, P1)


# ------------------------------------------------------------------------------------------------------------
# 2. surfaces that are points or curves are not "flat"
# ------------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("surface", "fragment"),
    [
        (POINT_SURFACE, "is a single point"),
        (CURVE_SURFACE, "degenerates to a curve"),
        (POLE_SURFACE, "changes sign"),
    ],
)
def test_analyze_curvature_refuses_degenerate_surfaces(tmp_path, capsys, surface, fragment):
    _refused(capsys, ["analyze", "curvature", "--input", _write(tmp_path, "s.json", surface)], fragment)
    _refused(capsys, ["analyze", "curvature", "--input", _write(tmp_path, "s.json", surface), "--levels", "1"])


def test_trichotomy_api_refuses_points_and_curves_and_keeps_planes():
    from symgeom import io

    with pytest.raises(DegenerateConfigurationError, match="single point"):
        trichotomy(io.from_dict(POINT_SURFACE))
    with pytest.raises(DegenerateConfigurationError, match="curve"):
        curvature_regions(io.from_dict(CURVE_SURFACE), ["1"])
    plane = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])
    assert trichotomy(plane).labels()["flat"] == 1  # a genuine plane is flat


# ------------------------------------------------------------------------------------------------------------
# 3. cones from coincident spheres or two points; offsets that collapse
# ------------------------------------------------------------------------------------------------------------


def test_cone_of_two_points_is_refused(tmp_path, capsys):
    line = _cone(["0", "0", "1", "0"], ["1", "0", "1", "0"])
    _refused(capsys, _spec(tmp_path, {"surfaces": [PLANE, line], "radius": "1/10"}), "two points give a line")
    with pytest.raises(DegenerateConfigurationError, match="at least one sphere of nonzero radius"):
        Cone([0, 0, 0, 0], [1, 0, 0, 0])


def test_coincident_spheres_are_refused(tmp_path, capsys):
    same = _cone(["0", "0", "3", "1"], ["0", "0", "3", "1"])
    _refused(capsys, _spec(tmp_path, {"surfaces": [PLANE, same], "radius": "1/10"}), "coincide")
    with pytest.raises(DegenerateConfigurationError, match="coincide"):
        Cone([1, 2, 3, "1/2"], [1, 2, 3, "1/2"])
    spheres = {"type": "sphere", "sphere": ["0", "0", "0", "1"]}
    _refused(capsys, _spec(tmp_path, {"surfaces": [spheres, spheres], "radius": "1/10"}), "same oriented sphere")


def test_cone_with_one_vertex_sphere_is_valid():
    C = Cone([0, 0, 0, 0], [0, 0, 2, 1])  # the vertex and one sphere
    assert C.apex() == (0, 0, 0)
    B = plane_cone_blend_general(OrientedPlane([0, 0, 1], 0), Cone([0, 0, 1, 0], [1, 0, 2, "1/2"]), "1/10")
    assert B.verify().passed


def test_offsets_that_collapse_are_refused():
    with pytest.raises(DegenerateConfigurationError, match="its axis, a line"):
        Cone([0, 0, 0, 1], [0, 1, 0, 1]).offset(1)
    with pytest.raises(DegenerateConfigurationError, match="its centre, a point"):
        SphereSurface([0, 0, 0, 1]).offset(1)
    with pytest.raises(DegenerateConfigurationError, match="its centre, a point"):
        blend_two_surfaces(OrientedPlane([0, 0, 1], 0), SphereSurface([0, 0, 0, 1]), 1)


def test_same_cone_with_opposite_orientations(tmp_path, capsys):
    a = _cone(["0", "0", "0", "0"], ["0", "0", "1", "1/2"])
    b = _cone(["0", "0", "0", "0"], ["0", "0", "-1", "1/2"])  # was ValueError: not enough values to unpack
    _refused(capsys, _spec(tmp_path, {"surfaces": [a, b], "radius": "1/10"}), "opposite orientations")


def test_cones_with_a_common_apex():
    P = Cone([0, 0, 0, 0], [0, 0, 1, "1/2"])
    Q = Cone([0, 0, 0, 0], [1, 0, 0, "1/2"])  # the ball reaches the apex at the middle of [-1, 1]
    with pytest.raises(DegenerateConfigurationError, match="share their apex"):
        blend_two_surfaces(P, Q, "1/10")
    assert blend_two_surfaces(P, Q, "1/10", 0, 1).verify().passed  # an interval that ends at the apex
    R = Cone([0, 0, 0, 0], ["4/5", 0, "-3/5", "1/2"])  # common apex, never reached by the ball
    assert blend_two_surfaces(P, R, "1/10").verify().passed


def test_catalogue_parameters_that_divide_by_zero():
    with pytest.raises(DegenerateConfigurationError, match="v0 = 0"):
        quadratic_cone_cone("elliptic", 5, 3, 1, 0, 3)


# ------------------------------------------------------------------------------------------------------------
# 4. poles of spines and radius functions
# ------------------------------------------------------------------------------------------------------------


def test_canal_curvature_at_a_pole_of_the_spine(capsys):
    argv = ["canal", "curvature", "--spine", "[1/t, t, 0]", "--radius", "1", "--t", "0", "--theta", "0"]
    _refused(capsys, argv, "the spine has a pole at t = 0")
    _refused(capsys, [*argv, "--check"], "the spine has a pole at t = 0")
    argv = ["canal", "curvature", "--spine", "[t, t**2, 0]", "--radius", "1/(t - 1)", "--t", "1", "--theta", "0"]
    _refused(capsys, argv, "the radius function has a pole at t = 1")


def test_curve_api_refuses_poles_and_works_next_to_them():
    f = SphereCurve(["1/t", "t", "0"], "1/10")
    for call in (
        lambda: principal_curvatures_at(f, 0, "0"),
        lambda: envelope_geometry(f, 0, "0"),
        lambda: f.minkowski_frenet(0),
        lambda: f.frenet_frame(0),
        lambda: f.lambda2_at(0),
    ):
        with pytest.raises(DegenerateConfigurationError, match="pole at t = 0"):
            call()
    pc = principal_curvatures_at(f, 1, "0")  # away from the pole: exact values
    assert pc.exact and pc.kappa2 == 10


def test_spine_poles_inside_the_parameter_interval(tmp_path, capsys):
    with pytest.raises(DegenerateConfigurationError, match="pole at t = 0, inside"):
        plane_cone_blend("hyperbolic", "2/5", "3/10", "1/5", "3/10", -1, 1)
    P0, P1 = OrientedPlane([0, 0, 1], 0), OrientedPlane([1, 0, 0], 0)
    # a rational curve of spheres in contact with both planes whose weight (1 - 2t)^2 vanishes at t = 1/2
    spheres = [[1, 0, 1, 1], [2, exact("1/2"), 2, 2], [exact("3/2"), 1, exact("3/2"), exact("3/2")]]
    weights = [1, -1, 1]
    f = BezierCurve([[w, *[w * x for x in s]] for w, s in zip(weights, spheres)], rational=True)
    with pytest.raises(DegenerateConfigurationError, match="pole at t = 1/2"):
        blend_from_curve(f, P0, P1)
    spine = {
        "type": "bezier-curve",
        "rational": True,
        "degree": 2,
        "points": [[str(x) for x in p] for p in f.points],
    }
    _refused(
        capsys,
        _spec(tmp_path, {"surfaces": [PLANE, {**PLANE, "normal": ["1", "0", "0"]}], "spine": spine}),
        "pole at t = 1/2",
    )


def test_march_refuses_degenerate_parametric_surfaces(tmp_path, capsys):
    plane = {"type": "plane", "normal": ["0", "0", "1"], "offset": "-1"}
    bounds = [["-12", "-12", "-12"], ["12", "12", "12"]]
    for surface, fragment in (
        (CURVE_SURFACE, "degenerates to a curve"),  # was FootError (exit 70)
        (POLE_SURFACE, "the surface has a pole"),  # was ZeroDivisionError: weight zero (exit 70)
    ):
        spec = {"surfaces": [plane, surface], "radius": "1/10", "bounds": bounds}
        _refused(capsys, ["march", "--spec", _write(tmp_path, "m.json", spec), "--no-surface"], fragment)
    from symgeom import io

    with pytest.raises(DegenerateConfigurationError, match="single point"):
        ParametricFace(io.from_dict(POINT_SURFACE))


# ------------------------------------------------------------------------------------------------------------
# 5. special positions with an exact answer: a clear message, not a crash
# ------------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "cone, name",
    [
        (UPRIGHT_CONE, "plane/cone, coaxial: torus"),
        (_cone(["0", "0", "3", "1"], ["0", "0", "5", "1"]), "plane/cylinder, coaxial: torus"),  # an upright cylinder
        (_cone(["0", "0", "1", "0"], ["0", "0", "2", "1/2"]), "plane/cone, coaxial: torus"),  # given by its vertex
    ],
)
def test_coaxial_plane_cone_is_a_torus(tmp_path, capsys, cone, name):
    # the coaxial case used to be refused (ZeroDivisionError, then "not yet built"): now the exact torus patch
    assert main(_spec(tmp_path, {"surfaces": [PLANE, cone], "radius": "1/10"})) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["configuration"] == name and out["verification"]["passed"]
    patch = blend_from_spec({"surfaces": [PLANE, cone], "radius": "1/10"})
    assert patch.configuration == name and patch.bidegree == (2, 2) and patch.verify().passed


def test_coaxial_canonical_parameters(capsys):
    argv = ["blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "5", "--R", "1", "--v0", "7/20"]
    _refused(capsys, argv, "coaxial case", "torus")


def test_coaxial_march_still_runs(tmp_path, capsys):
    spec = {"surfaces": [PLANE, UPRIGHT_CONE], "radius": "1/10", "bounds": [["-9", "-9", "-9"], ["9", "9", "9"]]}
    assert main(["march", "--spec", _write(tmp_path, "m.json", spec), "--no-surface", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert "coaxial" in out["exact_comparison"]["error"]


@pytest.mark.parametrize(
    ("second", "error", "fragment"),
    [
        ({"type": "plane", "normal": ["0", "0", "1"], "offset": "1"}, NotRationalError, "same orientation"),
        ({"type": "plane", "normal": ["0", "0", "-1"], "offset": "-1"}, NotRationalError, "only for R = 1/2"),
        ({"type": "plane", "normal": ["0", "0", "-1"], "offset": "-1/5"}, DegenerateConfigurationError, "2R"),
        ({"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}, DegenerateConfigurationError, "same oriented"),
        ({"type": "plane", "normal": ["0", "0", "-1"], "offset": "0"}, DegenerateConfigurationError, "opposite"),
    ],
)
def test_parallel_planes_get_an_exact_answer(tmp_path, capsys, second, error, fragment):
    spec = {"surfaces": [PLANE, second], "radius": "1/10"}
    _refused(capsys, _spec(tmp_path, spec), fragment)
    with pytest.raises(error, match=fragment):
        blend_from_spec(spec)


def test_every_refusal_is_a_symgeom_error():
    """The API raises SymgeomError subclasses (exit 2 in the CLI), never ZeroDivisionError or TypeError."""
    cases = [
        lambda: Cone([0, 0, 0, 0], [1, 0, 0, 0]),
        lambda: SphereCurve(["t", "t**2", "0"], "1/t").at(0),
        # the coaxial pair has no canonical frame (blend --spec builds its torus through symgeom.blends.special)
        lambda: plane_cone_blend_general(OrientedPlane([0, 0, 1], 0), Cone([0, 0, 3, 1], [0, 0, 5, 2]), "1/10"),
    ]
    for case in cases:
        with pytest.raises(SymgeomError):
            case()
