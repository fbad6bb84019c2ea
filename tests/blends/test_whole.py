"""Whole blends (symgeom.blends.whole): rings of exactly verified patches sharing their boundaries exactly."""

import dataclasses
import json
from pathlib import Path

import pytest
from flint import fmpq

from symgeom import io
from symgeom.blends.spec import parse_bounds
from symgeom.blends.whole import whole_blend
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.patchset import Edge, SurfaceSet
from tests.strategies import moved_spec

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
PLANE = {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}
UPRIGHT_CONE = {"type": "cone", "spheres": [["0", "0", "3", "1"], ["0", "0", "5", "2"]]}
TILTED = json.loads((EXAMPLES / "blend-plane-cone.json").read_text())
COAXIAL = {"surfaces": [PLANE, UPRIGHT_CONE], "radius": "1/10"}


@pytest.fixture(scope="module", params=["tilted", "coaxial"])
def ring(request):
    return whole_blend(TILTED if request.param == "tilted" else COAXIAL)


def test_every_patch_verifies_exactly(ring):
    assert len(ring.patches) == 2 and ring.closed
    for pc in ring.pieces:
        assert pc.certificate.passed, pc.certificate.failures()
        # the certificate is the exact one of the patch itself, not a copy
        assert pc.patch.verify().passed


def test_seams_are_exactly_shared(ring):
    ss = ring.surface_set()
    ss.check_seams()
    assert {(s.a.side, s.b.side) for s in ss.seams} == {("u=1", "u=0")}
    # the shared rows are the same parametrized curves, for the even degree in t even the same control points
    a, b = ring.patches
    assert a.surface.isocurve(0, 1).equals(b.surface.isocurve(0, 0))
    assert b.surface.isocurve(0, 1).equals(a.surface.isocurve(0, 0))
    if a.bidegree[0] % 2 == 0:
        assert a.surface.isocurve(0, 1).same_representation(b.surface.isocurve(0, 0))


def test_a_wrong_seam_is_caught(ring):
    ss = ring.surface_set()
    bad = SurfaceSet(ss.patches, [type(ss.seams[0])(Edge(0, "u=0"), Edge(1, "u=0"))])
    with pytest.raises(Exception, match="seam 0"):
        bad.check_seams()


def test_spine_pieces_close_the_ring(ring):
    sp = [p.spine for p in ring.patches]
    for k in range(len(sp)):
        assert sp[k](1) == sp[(k + 1) % len(sp)](0)
    # the two pieces are different halves: their middle points differ and lie on the same closed spine
    assert sp[0]("1/2") != sp[1]("1/2")


def test_free_edges_are_the_contact_curves(ring):
    free = ring.surface_set().free_edges()
    assert sorted((e.patch, e.side) for e in free) == [(0, "v=0"), (0, "v=1"), (1, "v=0"), (1, "v=1")]
    for e in free:
        patch = ring.patches[e.patch]
        surf = patch.surfaces[0 if e.side == "v=0" else 1]
        curve = patch.surface.isocurve(1, 0 if e.side == "v=0" else 1)
        for t in ("0", "1/3", "1"):
            assert surf.contains_point(curve(t))


def test_json_is_a_surface_set_that_reads_back(ring):
    d = ring.to_json()
    assert d["type"] == "surface-set" and d["verification"]["passed"]
    assert d["configuration"] == ring.configuration and len(d["spine_pieces"]) == 2
    back = io.from_dict(json.loads(json.dumps(d)))
    assert isinstance(back, SurfaceSet) and len(back.patches) == 2
    back.check_seams()
    assert back.patches[1].equals(ring.patches[1].surface)


def test_unbounded_spine_needs_a_box():
    spec = {"surfaces": [PLANE, {"type": "cylinder", "spheres": [["0", "0", "1/2", "1"], ["1", "0", "1/2", "1"]]}]}
    spec["radius"] = "1/10"
    with pytest.raises(InputError, match=r"/bounds: .*unbounded"):
        whole_blend(spec)
    w = whole_blend({**spec, "bounds": [["-2", "-2", "-2"], ["3", "2", "2"]]})
    assert len(w.patches) == 1 and not w.closed  # the pieces along the line are merged into one
    (pc,) = w.pieces
    assert pc.certificate.passed
    x0, x1 = pc.patch.spine(0)[0], pc.patch.spine(1)[0]
    assert x0 == -2 and 3 - x1 > 0 and 3 - x1 < fmpq(1, 2**16)  # cut just inside the box
    assert sorted(e.side for e in w.surface_set().free_edges()) == ["u=0", "u=1", "v=0", "v=1"]


def test_box_that_misses_the_spine():
    spec = {**COAXIAL, "bounds": [["5", "5", "5"], ["6", "6", "6"]]}
    with pytest.raises(DegenerateConfigurationError, match="does not enter"):
        whole_blend(spec)


@pytest.mark.parametrize(
    "bounds, fragment",
    [
        ([["0", "0", "0"]], "/bounds: a box"),
        ([["0", "0", "0"], ["1", "1"]], "/bounds: a box"),
        ([["0", "0", "0"], ["1", "0", "1"]], "/bounds/1/1"),
        ([["0", "0", "0"], ["1", "1", 0.5]], "/bounds/1/2"),
        ([["0", "0", "0"], ["1", "1", "10**7"]], "/bounds/1/2"),
    ],
)
def test_bad_bounds(bounds, fragment):
    with pytest.raises(InputError, match=fragment):
        parse_bounds(bounds)


def test_quartic_ring_needs_the_recomputed_complement():
    # Thm 2.19 (cylinder/cylinder, one touching point): the Moebius complement of the Alg. 2.13 patch has a base
    # point at t = infinity (an unbalanced split lambda0 conj(lambda1)), which the sampled checks cannot see
    from symgeom.blends.catalogue import cylinder_cylinder
    from symgeom.blends.spec import blend_from_spec
    from symgeom.blends.whole import _complement, arc_never_flips

    spec = moved_spec(cylinder_cylinder("3/5", "4/5", "1/2", 1, "1/10"))
    comp = _complement(blend_from_spec(spec))
    assert comp.verify().passed  # the sampled verification alone passes ...
    ok, detail = arc_never_flips(comp)
    assert not ok and "base point" in detail  # ... the whole-piece check does not
    w = whole_blend(spec)
    assert len(w.patches) == 2 and w.closed and all(pc.certificate.passed for pc in w.pieces)
    assert "complement" in w.patches[1].parameters and "complement" not in w.patches[0].parameters
    w.surface_set().check_seams()
    sp = [p.spine for p in w.patches]
    assert sp[0](1) == sp[1](0) and sp[1](1) == sp[0](0)


def test_reparametrized_arc_is_the_same_blend(ring):
    from symgeom.blends.whole import _row_factor, reparametrize_arc

    patch = ring.patches[0]
    T = reparametrize_arc(patch.surface, 2, 3)
    assert T.degree == (patch.bidegree[0] + 2, 2)
    moved = dataclasses.replace(patch, surface=T, bidegree_claimed=T.degree)
    assert moved.verify().passed
    assert _row_factor(patch.surface.isocurve(0, 0), T.isocurve(0, 0)) == fmpq(1, 2)
    assert _row_factor(patch.surface.isocurve(0, 1), T.isocurve(0, 1)) == fmpq(1, 3)
    assert not T.isocurve(0, 0).equals(patch.surface.isocurve(0, 0))  # same arc, another speed


def test_a_box_cutting_a_closed_ring_leaves_one_patch():
    # the tilted ring meets x = 0 twice: the arc inside x >= 0 runs through the complement's t = infinity and the
    # interval's start, and becomes one segment of the complement chart (its own infinity is not on the arc)
    w = whole_blend({**TILTED, "bounds": [["0", "-9", "-9"], ["9", "9", "9"]]})
    assert len(w.patches) == 1 and not w.closed and not w.seams
    (pc,) = w.pieces
    assert pc.certificate.passed and pc.cut == (True, True)
    for end in (pc.patch.spine(0), pc.patch.spine(1)):
        assert 0 < end[0] < fmpq(1, 10**4)  # just inside the face x = 0
    assert pc.patch.spine("1/2")[0] > 0
