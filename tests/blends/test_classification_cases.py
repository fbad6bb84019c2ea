"""Every case of Dahl 2014, Thm 2.15 (and the pairs :mod:`symgeom.blends.classify` tells apart), on exact data.

Case 1 (a common sphere: the offsets meet in two conics), case 2 (the offsets meet in an isolated point: refused
with that reason, no rolling ball of the radius exists), case 3 (a nodal quartic), the cone/sphere forms of cases 2
and 3, the pairs not in contact, the degenerate pairs, and the parallel / coaxial special positions. A buildable
pair must give a patch whose exact certificate passes: on the pipe, on the characteristic circles, the boundaries
on the surfaces and equal to the touching curves, the balls in oriented contact with both surfaces (identities
decided on the Bernstein coefficients, :func:`symgeom.canal.verify.verify_blend_patch`).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp
from flint import fmpq
from hypothesis import assume, event, given, settings
from hypothesis import strategies as st

from symgeom.blends.catalogue import cylinder_cylinder, quadratic_cone_cone, viviani
from symgeom.blends.classify import classify, classify_at_radius, singular_pencil_member
from symgeom.blends.spec import blend_from_spec, blend_two_surfaces
from symgeom.blends.spine import quadric_form
from symgeom.errors import DegenerateConfigurationError, NotRationalError
from symgeom.exact.field import to_sympy
from symgeom.laguerre.surfaces import Cone, OrientedPlane, SphereSurface

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "blend-isolated-point.json"
CASE2 = "the offsets meet in an isolated point (Thm 2.15, case 2)"
NO_BALL = "so no rolling ball of that radius exists"

# crossed cylinders of radius 1 in oriented contact at the origin (normal +z there): a rod below (normals out,
# Laguerre radius -1) and a bore above (normals in, +1); the touching radii have opposite signs
ROD = Cone([0, 0, -1, -1], [1, 0, -1, -1])
BORE = Cone([0, 0, 1, 1], [0, 1, 1, 1])
CYLX = Cone([0, 0, 1, 1], [1, 0, 1, 1])  # radius 1 about the line (t, 0, 1), normals towards the axis


def assert_exact_blend(patch) -> None:
    """The certificate passes, and it holds the exact contact and envelope identities (not only samples)."""
    cert = patch.verify()
    assert cert.passed, cert.failures()
    names = {c.name: c for c in cert.checks}
    for tag in ("u=0", "u=1"):
        contact = [c for n, c in names.items() if n.startswith(f"{tag} balls in oriented contact")]
        touching = names[f"{tag} boundary is the touching curve (Lemma 2.4)"]
        assert contact and contact[0].method == "exact expansion" and touching.method == "exact projective equality"
    assert names["pipe: |F - s|^2 = r^2"].method == "exact expansion"
    assert names["characteristic plane: (F - s).s' + r r' = 0"].method == "exact expansion"


# ---- case 1: a common sphere, two conics -------------------------------------------------------------------------


def test_case_1_common_sphere_two_conics():
    conf = quadratic_cone_cone("elliptic", 5, 3, 1, "1/2", 3)
    cl = classify(*conf.surfaces)
    assert cl.configuration == "two touching points" and cl.stable and "case 1" in cl.reason
    p, q = cl.touching_spheres
    assert p.vector == q.vector == (fmpq(20, 7), 0, fmpq(-15, 7), -2)  # the common sphere of the two lines
    assert classify_at_radius(*conf.surfaces, conf.radius).configuration == "two touching points"  # R-invariant
    patch = blend_two_surfaces(*conf.surfaces, conf.radius)
    assert patch.configuration.startswith("cone/cone: two touching points") and patch.bidegree == (6, 2)
    assert_exact_blend(patch)


# ---- case 2: an isolated point, refused -------------------------------------------------------------------------


def test_case_2_crossed_cylinders_are_refused_with_the_reason():
    R = fmpq(1, 2)
    assert classify(ROD, BORE).configuration == "isolated point"  # the surfaces themselves
    cl = classify_at_radius(ROD, BORE, R)  # ... and their 1/2-offsets (radii -3/2 and 1/2)
    assert cl.configuration == "isolated point" and cl.data["only_point"]
    assert cl.data["point"] == (0, 0, R) and cl.data["radii"] == (fmpq(-3, 2), R)
    with pytest.raises(DegenerateConfigurationError) as err:
        blend_two_surfaces(ROD, BORE, R)
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith("cylinder/cylinder, radius 1/2: ")
    assert CASE2 in msg and NO_BALL in msg and "at (0, 0, 1/2) and nowhere else" in msg
    assert "radii -3/2 and 1/2, of opposite signs" in msg and "R < 1" in msg


def test_the_isolated_point_is_the_only_common_point():
    """The certificate behind "nowhere else", rechecked independently with sympy: F0 - lambda F1 equals
    (X - T)^T K (X - T) identically, and K is definite (its eigenvalues have one sign), so a real common point of
    the offsets is T."""
    R = fmpq(1, 2)
    o0, o1 = ROD.offset(R), BORE.offset(R)
    T = classify_at_radius(ROD, BORE, R).data["point"]
    K = singular_pencil_member(o0, o1, T)
    X = sp.Matrix(sp.symbols("x y z"))
    d = X - sp.Matrix([to_sympy(t) for t in T])
    Ks = sp.Matrix(3, 3, lambda i, j: to_sympy(K[i][j]))

    def F(q):
        A, g, c = q
        As = sp.Matrix(3, 3, lambda i, j: to_sympy(A[i][j]))
        return (X.T * As * X)[0] + 2 * sum(to_sympy(g[i]) * X[i] for i in range(3)) + to_sympy(c)

    F0, F1 = F(quadric_form(o0)), F(quadric_form(o1))
    lam = sp.symbols("lam")
    eqs = sp.Poly(sp.expand(F0 - lam * F1 - (d.T * Ks * d)[0]), *X).coeffs()
    assert sp.solve(eqs, lam) != []  # one lambda makes the identity hold
    signs = {sp.sign(e) for e in Ks.eigenvals()}
    assert signs in ({1}, {-1})


def test_case_2_refused_through_the_spec_and_the_cli():
    spec = json.loads(EXAMPLE.read_text())
    with pytest.raises(DegenerateConfigurationError, match=r"Thm 2\.15, case 2"):
        blend_from_spec(spec)
    for extra in ([], ["--whole"], ["--format", "text"]):
        r = subprocess.run(
            [sys.executable, "-m", "symgeom", "blend", "--spec", str(EXAMPLE), *extra],
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert r.returncode == 2 and r.stdout == ""
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("symgeom: error: cylinder/cylinder, radius 1/2: ")
        assert CASE2 in lines[0] and NO_BALL in lines[0]


def test_case_2_depends_on_the_radius():
    """Offsetting subtracts R from both touching radii: the same crossed cylinders are in case 3 at R = 2 and
    blend (before, the surfaces' own case 2 refused every radius); and a pair in case 3 itself (radii 1/2, 2) is in
    case 2 at R = 1, between the radii."""
    assert classify_at_radius(ROD, BORE, 2).configuration == "one touching point"
    patch = blend_two_surfaces(ROD, BORE, fmpq(2))
    assert patch.configuration == "cone/cone: one touching point"
    assert_exact_blend(patch)
    P = Cone([0, 0, fmpq(-1, 2), fmpq(1, 2)], [1, 0, fmpq(-1, 2), fmpq(1, 2)])
    Q = Cone([0, 0, 1, 2], [0, 1, 1, 2])
    assert classify(P, Q).configuration == "one touching point"
    with pytest.raises(DegenerateConfigurationError, match=r"case 2 holds exactly for 1/2 < R < 2"):
        blend_two_surfaces(P, Q, 1)


def test_case_2_with_a_real_branch_elsewhere_is_blended_along_it():
    """Two cones (double cones) whose offsets have an isolated point at the touching point and meet again on the
    other nappes: Thm 2.15's "isolated point" is local; the pencil's cone at T has real generators, and the blend
    along the real branch is built and verifies."""
    P = Cone([0, 0, fmpq(1, 4), fmpq(5, 4)], [1, -3, fmpq(-3, 4), fmpq(1, 4)])
    Q = Cone([0, 0, fmpq(-5, 2), fmpq(-3, 2)], [-3, -3, fmpq(-11, 2), fmpq(-9, 2)])
    cl = classify_at_radius(P, Q, 1)
    assert cl.configuration == "isolated point" and cl.data["only_point"] is False
    assert "not definite" in cl.reason and "the blend runs along such a branch" in cl.reason
    patch = blend_two_surfaces(P, Q, fmpq(1))
    assert patch.configuration == "cone/cone: isolated point"
    assert_exact_blend(patch)
    T = cl.data["point"]
    assert all(patch.spine(t) != T for t in (fmpq(0), fmpq(1, 2), fmpq(1)))  # the spine avoids the isolated point


@pytest.mark.parametrize(
    "sphere, R, ratio",
    [
        ([0, 0, fmpq(1, 2), fmpq(1, 2)], fmpq(1, 4), "radius 1/4 and the offset cone's touching sphere's 3/4"),
        ([0, 0, -1, -1], fmpq(1, 4), "radius -5/4 and the offset cone's touching sphere's 3/4"),
    ],
    ids=["small sphere inside the cylinder", "sphere outside the cylinder"],
)
@pytest.mark.parametrize("swap", [False, True], ids=["cylinder first", "sphere first"])
def test_case_2_cone_and_sphere(sphere, R, ratio, swap):
    S = SphereSurface(sphere)
    pair = (S, CYLX) if swap else (CYLX, S)
    assert classify(*pair).configuration == "cone and sphere"
    cl = classify_at_radius(*pair, R)
    assert cl.configuration == "isolated point" and cl.data["only_point"]
    with pytest.raises(DegenerateConfigurationError) as err:
        blend_two_surfaces(*pair, R)
    msg = str(err.value)
    names = "sphere/cylinder" if swap else "cylinder/sphere"
    assert msg.startswith(f"{names}, radius 1/4: ") and CASE2 in msg and NO_BALL in msg and ratio in msg
    assert "nodal quartic for R > 1" in msg


# ---- case 3: one touching point, a nodal quartic ------------------------------------------------------------------


def test_case_3_offset_cylinders_thm_2_19():
    conf = cylinder_cylinder("3/5", "4/5", "16/25", 1, "3/10")
    cl = classify_at_radius(*conf.surfaces, conf.radius)
    assert cl.configuration == "one touching point" and "case 3" in cl.reason
    assert sorted(s.radius for s in cl.touching_spheres) == [-1, fmpq(-16, 25)]  # same sign, different
    patch = blend_two_surfaces(*conf.surfaces, conf.radius)
    assert patch.configuration == "cone/cone: one touching point"
    assert_exact_blend(patch)


def test_case_3_cone_and_sphere():
    vv = viviani("16/25", "1/2")  # the sphere on the cylinder's isotropic quadric, not on its line
    assert classify(*vv.surfaces).configuration == "cone and sphere"
    assert classify_at_radius(*vv.surfaces, vv.radius).configuration == "cone and sphere"
    assert_exact_blend(blend_two_surfaces(*vv.surfaces, vv.radius))
    # the small sphere inside the cylinder: case 2 at R = 1/4 (above), a nodal quartic at R = 2 (ratio 3/2 > 1)
    S = SphereSurface([0, 0, fmpq(1, 2), fmpq(1, 2)])
    assert classify_at_radius(CYLX, S, 2).configuration == "cone and sphere"
    assert_exact_blend(blend_two_surfaces(CYLX, S, fmpq(2)))


# ---- not in contact, degenerate ----------------------------------------------------------------------------------


def test_cones_not_in_contact():
    c1, c2 = Cone([0, 0, 0, 1], [0, 0, 5, 3]), Cone([3, 1, 0, 1], [2, 1, 4, 2])
    cl = classify(c1, c2)
    assert cl.configuration == "not rationally stable" and not cl.stable and cl.data["discriminant"] != 0
    with pytest.raises(NotRationalError, match="not in oriented contact"):
        blend_two_surfaces(c1, c2, fmpq(1, 10))


def test_sphere_not_in_contact_with_the_cone():
    S = SphereSurface([0, 3, 1, 1])
    assert classify(CYLX, S).configuration == "not rationally stable"
    with pytest.raises(NotRationalError, match="isotropic quadric"):
        blend_two_surfaces(CYLX, S, fmpq(1, 2))


def test_degenerate_leading_coefficient():
    conf = quadratic_cone_cone("elliptic", 5, 3, 1, "1/2", 2)  # v0 v1 = 1: (2.48) vanishes identically
    cl = classify(*conf.surfaces)
    assert cl.degenerate and (cl.data["A"], cl.data["B"], cl.data["C"]) == (0, 0, 0)
    with pytest.raises(DegenerateConfigurationError, match="vanishes identically"):
        blend_two_surfaces(*conf.surfaces, conf.radius)


def test_one_cone_with_opposite_orientations():
    P, Q = Cone([0, 0, 0, 1], [0, 0, 5, 3]), Cone([0, 0, 0, -1], [0, 0, 5, -3])
    assert classify(P, Q).configuration == "degenerate: the same cone with opposite orientations"
    with pytest.raises(DegenerateConfigurationError, match="opposite"):
        blend_two_surfaces(P, Q, 1)


def test_inscribed_sphere():
    cone, S = Cone([0, 0, 0, 1], [0, 0, 2, 2]), SphereSurface([0, 0, 0, 1])
    assert classify(cone, S).configuration == "inscribed sphere"
    with pytest.raises(NotRationalError, match="inscribed"):
        blend_two_surfaces(cone, S, fmpq(1, 2))


# ---- planes and spheres; parallel and coaxial special positions --------------------------------------------------


@pytest.mark.parametrize(
    "s0, s1, name",
    [
        (OrientedPlane([0, 0, 1], 0), OrientedPlane([0, 1, 0], 0), "plane/plane"),
        (OrientedPlane([0, 0, 1], 0), SphereSurface([0, 0, 1, 2]), "plane/sphere"),
        (SphereSurface([0, 0, 0, -1]), SphereSurface([fmpq(3, 2), 1, 0, -1]), "sphere/sphere"),
    ],
)
def test_planes_and_spheres(s0, s1, name):
    assert classify(s0, s1).configuration == name
    patch = blend_two_surfaces(s0, s1, fmpq(1, 2))
    assert patch.configuration == f"{s0.kind}/{s1.kind}: {name}"
    assert_exact_blend(patch)


def test_plane_and_cone():
    plane = {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}
    cone = {"type": "cone", "spheres": [["1", "2", "3", "2"], ["2", "1", "5", "3"]]}
    patch = blend_from_spec({"surfaces": [plane, cone], "radius": "1/10"})
    assert classify(*patch.surfaces).configuration == "plane/cone"
    assert_exact_blend(patch)


def test_parallel_planes():
    P0 = OrientedPlane([0, 0, 1], 0)
    assert classify(P0, OrientedPlane([0, 0, 1], 1)).configuration == "parallel planes"
    with pytest.raises(NotRationalError, match="same orientation"):
        blend_two_surfaces(P0, OrientedPlane([0, 0, 1], 1), 1)
    with pytest.raises(DegenerateConfigurationError, match="distance 2R = 2"):
        blend_two_surfaces(P0, OrientedPlane([0, 0, -1], -2), 1)
    with pytest.raises(NotRationalError, match="only for R = 3/2"):
        blend_two_surfaces(P0, OrientedPlane([0, 0, -1], -3), 1)


@pytest.mark.parametrize(
    "s0, s1, name",
    [
        (
            {"type": "cylinder", "spheres": [["0", "0", "0", "-1"], ["0", "0", "1", "-1"]]},
            {"type": "cylinder", "spheres": [["3/2", "0", "0", "-1"], ["3/2", "0", "1", "-1"]]},
            "cylinder/cylinder, parallel: cylinder",
        ),
        (
            {"type": "cone", "spheres": [["0", "0", "0", "1"], ["0", "0", "2", "2"]]},
            {"type": "cone", "spheres": [["0", "0", "0", "-3"], ["0", "0", "2", "-2"]]},
            "cone/cone, coaxial: torus",
        ),
    ],
)
def test_parallel_and_coaxial_cones(s0, s1, name):
    """Thm 2.15's (2.48) has no solution for parallel or coaxial lines (no oriented contact); their offsets still
    meet in lines or circles, which the special positions blend."""
    patch = blend_from_spec({"surfaces": [s0, s1], "radius": "1/10"})
    assert classify(*patch.surfaces).configuration == "no oriented contact"
    assert patch.configuration == name and "special_case" in patch.parameters
    assert_exact_blend(patch)


# ---- the sign rule of Thm 2.15 on random cones in contact ------------------------------------------------------

small = st.fractions(min_value=-4, max_value=4, max_denominator=4).filter(lambda x: x != 0)
ints = st.integers(-3, 3)


@settings(max_examples=40, deadline=None)
@given(rp=small, rq=small, d=st.tuples(ints, ints, ints), e=st.tuples(ints, ints, ints), R=small)
def test_sign_rule_of_the_offsets(rp, rq, d, e, R):
    """Cones touching at the origin with normal +z (touching spheres (0, 0, r; r), directions with d3 = d4 keep the
    origin on both): at radius R the offsets are in case 2 iff (rp - R)(rq - R) < 0 (Thm 2.15); they touch at
    (0, 0, R), the centre of the one ball touching both there."""
    R = abs(R)
    assume(d[0] * e[1] - d[1] * e[0] != 0 and rp != rq and R not in (rp, rq))
    rp, rq, R = fmpq(rp.numerator, rp.denominator), fmpq(rq.numerator, rq.denominator), fmpq(R.numerator, R.denominator)
    P = Cone([0, 0, rp, rp], [d[0], d[1], rp + d[2], rp + d[2]])
    Q = Cone([0, 0, rq, rq], [e[0], e[1], rq + e[2], rq + e[2]])
    cl = classify_at_radius(P, Q, R)
    assert (cl.configuration == "isolated point") == ((rp - R) * (rq - R) < 0), cl.configuration
    assert cl.configuration in ("isolated point", "one touching point")
    event(cl.configuration)
    if cl.configuration == "isolated point":
        assert cl.data["point"] == (0, 0, R) and cl.data["radii"] == (rp - R, rq - R)  # the ball's centre
        assert isinstance(cl.data["only_point"], bool)
