"""Special positions (symgeom.blends.special): coaxial pairs (torus blends), parallel pairs (cylinder blends)."""

import pytest

from symgeom.blends.spec import blend_from_spec
from symgeom.blends.special import common_axis, common_direction, special_position
from symgeom.blends.whole import whole_blend
from symgeom.errors import DegenerateConfigurationError, InputError, NotRationalError
from symgeom.exact.field import shrink
from symgeom.exact.vectors import dot3, sub
from symgeom.laguerre.surfaces import quadric_from_json

PLANE = {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}
BOX = [["-3", "-3", "-3"], ["3", "3", "3"]]


def cyl(a, b):
    return {"type": "cylinder", "spheres": [a, b]}


CASES = [  # (surfaces, configuration, bidegree, whole patch count)
    (
        [
            {"type": "cone", "spheres": [["0", "0", "0", "1"], ["0", "0", "2", "2"]]},
            {"type": "cone", "spheres": [["0", "0", "0", "-3"], ["0", "0", "2", "-2"]]},
        ],
        "cone/cone, coaxial: torus",
        (2, 2),
        2,
    ),
    (
        [PLANE, {"type": "cone", "spheres": [["0", "0", "3", "1"], ["0", "0", "5", "2"]]}],
        "plane/cone, coaxial: torus",
        (2, 2),
        2,
    ),
    ([PLANE, cyl(["0", "0", "3", "1"], ["0", "0", "5", "1"])], "plane/cylinder, coaxial: torus", (2, 2), 2),
    ([PLANE, cyl(["0", "0", "1/2", "1"], ["1", "0", "1/2", "1"])], "plane/cylinder, parallel: cylinder", (1, 2), 1),
    ([PLANE, {"type": "sphere", "sphere": ["0", "0", "1/2", "-1"]}], "plane/sphere, coaxial: torus", (2, 2), 2),
    (
        [{"type": "sphere", "sphere": ["0", "0", "0", "-1"]}, {"type": "sphere", "sphere": ["3/2", "0", "0", "-1"]}],
        "sphere/sphere, coaxial: torus",
        (2, 2),
        2,
    ),
    (
        [cyl(["0", "0", "0", "-1"], ["0", "0", "1", "-1"]), cyl(["3/2", "0", "0", "-1"], ["3/2", "0", "1", "-1"])],
        "cylinder/cylinder, parallel: cylinder",
        (1, 2),
        1,
    ),
    (
        [
            {"type": "plane", "normal": ["3/5", "0", "4/5"], "offset": "0"},
            {"type": "cone", "spheres": [["0", "0", "1", "1"], ["3", "0", "5", "2"]]},
        ],
        "plane/cone, coaxial: torus",
        (2, 2),
        2,
    ),
]


@pytest.mark.parametrize("surfaces, name, bidegree, count", CASES)
def test_special_positions_blend_exactly(surfaces, name, bidegree, count):
    spec = {"surfaces": surfaces, "radius": "1/10"}
    patch = blend_from_spec(spec)
    assert patch.configuration == name and patch.bidegree == bidegree
    assert patch.verify().passed
    assert "special_case" in patch.parameters
    # the spine is a circle about the axis (torus) or a line along the direction (cylinder), exactly
    s = patch.spine
    if "torus" in name:
        c = [shrink((a + b) / 2) for a, b in zip(s(0), s(1))]  # t = -1 and t = 1 are antipodal
        r2 = {shrink(dot3(sub(s(t), c), sub(s(t), c))) for t in ("0", "1/3", "1/2", "1")}
        assert len(r2) == 1
    else:
        assert s.to_polynomial_form().reduce_degree().degree == 1
    w = whole_blend({**spec, "bounds": BOX} if count == 1 else spec)
    assert len(w.patches) == count and all(pc.certificate.passed for pc in w.pieces)
    w.surface_set().check_seams()
    assert w.closed == (count == 2)


def test_second_component_of_a_parallel_pair():
    spec = {"surfaces": next(c[0] for c in CASES if c[1] == "plane/cylinder, parallel: cylinder"), "radius": "1/10"}
    a, b = blend_from_spec(spec), blend_from_spec({**spec, "component": 1})
    assert a.parameters["spine_component"] == "0 of 2" and b.parameters["spine_component"] == "1 of 2"
    assert a.spine(0) != b.spine(0) and b.verify().passed
    with pytest.raises(InputError, match="/component"):
        blend_from_spec({**spec, "component": 2})
    with pytest.raises(InputError, match="/component"):
        blend_from_spec({"surfaces": [PLANE, {**PLANE, "normal": ["0", "1", "0"]}], "radius": "1", "component": 0})


def test_detection():
    P = quadric_from_json(PLANE)
    up = quadric_from_json(cyl(["0", "0", "3", "1"], ["0", "0", "5", "1"]))
    flat = quadric_from_json(cyl(["0", "0", "1/2", "1"], ["1", "0", "1/2", "1"]))
    tilted = quadric_from_json({"type": "cone", "spheres": [["0", "0", "1", "1"], ["1", "0", "3", "2"]]})
    assert common_axis(P, up) is not None and common_direction(P, up) is None
    assert common_axis(P, flat) is None and common_direction(P, flat) == [1, 0, 0]
    assert common_axis(P, tilted) is None and special_position(P, tilted, "1/10") is None


def test_no_ball_touches_both():
    far = {"type": "sphere", "sphere": ["0", "0", "5", "-1"]}  # the offsets (z = R, |x - c| = 1 + R) do not meet
    with pytest.raises(NotRationalError, match="do not meet"):
        blend_from_spec({"surfaces": [PLANE, far], "radius": "1/10"})


def test_nested_radicals_are_refused():
    cone = {"type": "cone", "spheres": [["0", "0", "0", "1"], ["0", "0", "2", "2"]]}
    with pytest.raises(NotRationalError, match="nested square roots"):
        blend_from_spec({"surfaces": [cone, {"type": "sphere", "sphere": ["0", "0", "1", "-7/5"]}], "radius": "1/10"})


def test_same_cone_opposite_orientations_is_not_special():
    a = {"type": "cone", "spheres": [["0", "0", "0", "0"], ["0", "0", "1", "1/2"]]}
    b = {"type": "cone", "spheres": [["0", "0", "0", "0"], ["0", "0", "-1", "1/2"]]}
    s0, s1 = quadric_from_json(a), quadric_from_json(b)
    assert common_axis(s0, s1) is not None and special_position(s0, s1, "1/10") is None
    with pytest.raises(DegenerateConfigurationError, match="opposite orientations"):
        blend_from_spec({"surfaces": [a, b], "radius": "1/10"})


def test_coaxial_cylinders_with_coincident_offsets():
    a = cyl(["0", "0", "0", "1"], ["0", "0", "1", "1"])
    b = cyl(["0", "0", "0", "-1"], ["0", "0", "1", "-1"])
    with pytest.raises((DegenerateConfigurationError, NotRationalError, InputError)):
        blend_from_spec({"surfaces": [a, b], "radius": "1/10"})
