"""Unrolling ruled pieces into flat patterns (Elber 1992, sec. 5.3.1, Fig. 5.12) and the drawings."""

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from flint import fmpq

from symgeom import io
from symgeom.bspline import BSplineCurve
from symgeom.errors import DegenerateConfigurationError
from symgeom.exact.coerce import to_rational
from symgeom.machining.drawing import arrange, layout, report, to_dxf, to_svg
from symgeom.machining.ruled import working_surface
from symgeom.machining.unroll import rail_parameters, unroll

K = [0, 0, 0, 1, 1, 1]


def _cone_rails():
    S = working_surface(io.load("examples/layout-cone.json"))
    return S.isocurve("v", 0), S.isocurve("v", 1)


def test_cone_frustum_unrolls_onto_its_exact_development():
    """The flat rails of the cone frustum lie on circles about the flat apex, of radii the slant distances to
    the apex (116.6 and 58.3 mm), and span the angle of the rulings at the apex: the sum over the chords, close to
    the smooth development's 4 atan(3/4) * 60 / 116.6."""
    r1, r2 = _cone_rails()
    F = unroll(r1, r2, chord="1/100")
    assert F.distortion < 1e-9
    R1, R2 = math.hypot(60, 100), math.hypot(30, 50)
    ruling = np.linalg.norm(F.rail2 - F.rail1, axis=1)
    assert np.allclose(ruling, R1 - R2, rtol=1e-12)
    # the flat apex: rail 1 extended through rail 2 by the ratio of the radii
    apex = F.rail1 + (F.rail2 - F.rail1) * (R1 / (R1 - R2))
    assert np.allclose(apex, apex[0], atol=1e-9)
    assert np.allclose(np.linalg.norm(F.rail1 - apex[0], axis=1), R1, rtol=1e-12)
    a = F.rail1[0] - apex[0]
    b = F.rail1[-1] - apex[0]
    angle = math.acos(np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b)))
    chords = np.linalg.norm(np.diff(F.rail1_3d, axis=0), axis=1)
    assert angle == pytest.approx(float(np.sum(2 * np.arcsin(chords / (2 * R1)))), rel=1e-12)
    assert angle == pytest.approx(4 * math.atan(3 / 4) * 60 / R1, rel=1e-4)  # the smooth development


def test_triangles_keep_their_lengths_and_the_refinement_is_identical():
    C1 = BSplineCurve(2, K, [[0, 0, 0], [1, 0, 1], [2, 0, 0]])
    C2 = BSplineCurve(2, K, [[0, 1, 0], [1, 1, 2], [2, 2, 1]])
    F = unroll(C1, C2, chord="1/50")
    for k, d in enumerate(F.diagonals):
        pairs = [(F.rail1_3d[k], F.rail2_3d[k], F.rail1[k], F.rail2[k])]
        pairs.append((F.rail1_3d[k], F.rail1_3d[k + 1], F.rail1[k], F.rail1[k + 1]))
        pairs.append((F.rail2_3d[k], F.rail2_3d[k + 1], F.rail2[k], F.rail2[k + 1]))
        if d == 0:
            pairs.append((F.rail1_3d[k], F.rail2_3d[k + 1], F.rail1[k], F.rail2[k + 1]))
        else:
            pairs.append((F.rail2_3d[k], F.rail1_3d[k + 1], F.rail2[k], F.rail1[k + 1]))
        for p, q, fp, fq in pairs:
            assert np.linalg.norm(fq - fp) == pytest.approx(np.linalg.norm(q - p), rel=1e-12)
    # the same exact parameters on both rails, the knot ends included, chords within the tolerance
    ts, err = rail_parameters(C1, C2, "1/50")
    assert ts == F.params and ts[0] == 0 and ts[-1] == 1 and err <= 1 / 50
    assert all(isinstance(t, type(fmpq(1))) for t in ts)


def test_a_twisted_piece_has_a_first_order_distortion():
    """A hyperbolic paraboloid is ruled but not developable: its distortion does not vanish with the chords."""
    C1 = BSplineCurve(1, [0, 0, 1, 1], [[0, 0, 0], [1, 0, 0]])
    C2 = BSplineCurve(1, [0, 0, 1, 1], [[0, 1, 0], [1, 1, 1]])
    coarse = unroll(C1, C2, chord="1/10", max_segments=8)
    fine = unroll(C1, C2, chord="1/1000", max_segments=64)
    assert coarse.distortion > 1e-3 and fine.distortion > 1e-3
    assert "cross segment" in fine.worst or "diagonal" in fine.worst


def test_max_segments_caps_the_refinement():
    C1 = BSplineCurve(2, K, [[0, 0, 0], [5, 0, 9], [10, 0, 0]])
    C2 = BSplineCurve(2, K, [[0, 1, 0], [5, 1, 9], [10, 1, 0]])
    ts, err = rail_parameters(C1, C2, "1/100000", max_segments=10)
    assert len(ts) - 1 <= 10 and err > 1e-5


def test_rails_from_one_point_unroll_as_a_fan():
    """Rails that start at one point (a pole, e.g. a cap cut in v): the first quad is a triangle."""
    C1 = BSplineCurve(2, K, [[0, 0, 3], [1, 0, 2], [2, 0, 0]])
    C2 = BSplineCurve(2, K, [[0, 0, 3], [1, 1, 2], [2, 3, 0]])
    F = unroll(C1, C2, chord="1/100")
    assert np.allclose(F.rail1[0], F.rail2[0]) and F.distortion < 0.2
    assert np.linalg.norm(F.rail2[1] - F.rail1[0]) == pytest.approx(np.linalg.norm(F.rail2_3d[1] - F.rail1_3d[0]))
    assert F.rail2[1][1] > 0  # rail 2 on the left of rail 1, as for a piece without a pole


def test_rails_that_meet_inside_are_refused():
    C1 = BSplineCurve(2, K, [[0, 0, 0], [1, 0, 0], [2, 0, 0]])
    C2 = BSplineCurve(2, K, [[0, 1, 0], [1, -1, 0], [2, 1, 0]])  # crosses rail 1 at u = 1/2
    with pytest.raises(DegenerateConfigurationError, match="interior parameter 1/2"):
        unroll(C1, C2)


def test_layout_report_svg_and_dxf():
    L = layout(io.load("examples/layout-surface.json"), "1/2")
    d = report(L, "examples/layout-surface.json")
    assert d["pieces_count"] == len(d["pieces"]) == len(L.placed) and d["tolerance_met"]
    for p in d["pieces"]:
        assert to_rational(p["bound_squared"]["exact"]) <= fmpq(1, 4) and p["bound"]["decimal"] <= 0.5
        R = io.from_dict(p["ruled_surface"])
        assert R.domain[1][0] == to_rational(p["range"]["start"]["exact"])
    # the placed pieces do not overlap: their bounding boxes are stacked
    boxes = [(P.outline()[:, 1].min(), P.outline()[:, 1].max()) for P in L.placed]
    assert all(b[1] < c[0] for b, c in zip(boxes, boxes[1:]))
    root = ET.fromstring(to_svg(L.placed))
    ns = "{http://www.w3.org/2000/svg}"
    assert len(root.findall(f".//{ns}polygon")) == len(L.placed)
    ezdxf = pytest.importorskip("ezdxf")
    import io as _io

    doc = ezdxf.read(_io.StringIO(to_dxf(L.placed)))
    cuts = doc.modelspace().query('LWPOLYLINE[layer=="CUT"]')
    assert len(cuts) == len(L.placed) and all(c.closed for c in cuts)
    assert len(doc.modelspace().query('LINE[layer=="BEND"]')) > 0


def test_arrange_turns_the_first_rail_along_x():
    F = unroll(*_cone_rails(), chord="1/10")
    (P,) = arrange([F])
    d = P.rail1[-1] - P.rail1[0]
    assert abs(d[1]) < 1e-9 * abs(d[0])
    assert P.outline().min() >= -1e-9
