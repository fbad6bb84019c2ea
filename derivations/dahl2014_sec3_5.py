"""Dahl 2014, sec. 3.5: corner blends of three planes. The sequential corner blend with equal radii (sec. 3.5.1),
the endpoint curvature of a rational Bezier curve (3.48), and the spherical corner blend with the G2 conditions of
Thm 3.27, built by :mod:`symgeom.canal_geometry.corner` as composite rational patches whose every internal join is
checked exactly by the surface-level test of :mod:`symgeom.canal_geometry.continuity`."""

from __future__ import annotations

from functools import cache
from random import Random

from flint import fmpq

from derivations import DAHL
from symgeom.bezier import BezierCurve
from symgeom.canal_geometry.continuity import surface_join
from symgeom.canal_geometry.corner import (
    _edge_patch,
    _edge_point,
    corner_faces,
    endpoint_curvature_squared,
    sequential_corner_blend,
    spherical_corner_blend,
    thm_3_27_conditions,
)
from symgeom.canal_geometry.functions import curve_functions
from symgeom.exact.field import shrink
from symgeom.laguerre.curves import value_at
from symgeom.laguerre.minkowski import OrientedSphere
from symgeom.laguerre.regularity import curvature_squared
from symgeom.verify import Erratum, Proved, check, result, sampled_note

SEC = f"{DAHL}, sec. 3.5"


@cache
def _spherical():
    return spherical_corner_blend()


@result(
    "dahl2014.sec3.5.1",
    method="identity",
    title="Sequential corner blends with equal and with two equal radii",
    source=f"{SEC}.1",
    printed="if the three cylinder radii are equal, the lines in R^{3,1} meet in a point and a patch on that sphere "
    "blends the corner, G1 with the edge blends; if only two radii are equal, a patch on a torus, again G1",
)
def sec3_5_1():
    rows = []
    b = sequential_corner_blend(1, 3)
    for j in b.joins:
        check(j.passed, f"{j.name}: {j.result.level}")
    levels = {j.name: j.result.level for j in b.joins}
    check(all(levels[f"cylinder {i} / sphere {i}"] == "G1" for i in (1, 2, 3)), "cylinder/sphere should be G1, not G2")
    rows.append("radii (1, 1, 1): " + ", ".join(f"{j.name} {j.result.level}" for j in b.joins))
    for radii in ((1, 1, 2), ("1/2", 2, "1/2")):
        bt = sequential_corner_blend(radii, 4)
        check(bt.patches["torus"].bidegree == (2, 2), "the torus patch should be (2, 2)")
        for j in bt.joins:
            check(j.result.level == "G1", f"{j.name}: {j.result.level}")
        rows.append(
            f"radii {tuple(str(r) for r in radii)}: torus (2, 2), "
            + ", ".join(f"{j.name} {j.result.level}" for j in bt.joins)
        )
        b.patches.update({f"{k} {radii}": v for k, v in bt.patches.items()})
    for name, p in b.patches.items():
        if name.startswith(("cylinder", "torus")):
            cert = p.verify()
            check(cert.passed, f"{name} verification")
    return Proved(
        "equal radii: three cylindrical edge blends (Alg. 3.8 on the lines (x, 1, 1; 1) etc.) meet the sphere "
        "(1, 1, 1; 1) along quarter great circles, closed by three (2, 2) fans of great arcs; two equal radii R and a "
        "larger R_k: the torus of the ball R rolling on the face x_k = 0 inside the cylinder of edge k (Alg. 2.13, "
        "spine a quarter circle of radius R_k - R). Every patch verified; exact surface-level checks: "
        + "; ".join(rows)
        + " (G1, not G2: kappa_1 jumps). Three different radii (line + arc + Thm 2.19 quartic) are not built"
    )


@result(
    "dahl2014.eq3.48",
    method="sampled",
    title="Endpoint curvature of a rational Bezier curve",
    source=f"{SEC}.2, eq. (3.48)",
    printed="kappa = (w0 w2 / w1^2) ((n - 1)/n) h / a^2, a = |p1 - p0|, h = height of p2 above the line p0 p1",
)
def eq3_48():
    rng = Random(348)
    rows = 0
    for n in (2, 3, 4, 5):
        for _ in range(3):
            pts = [
                [fmpq(rng.randint(1, 9), rng.randint(1, 4))]
                + [fmpq(rng.randint(-9, 9), rng.randint(1, 5)) for _ in range(3)]
                for _ in range(n + 1)
            ]
            C = BezierCurve([[p[0], *[p[0] * x for x in p[1:]]] for p in pts], rational=True)
            k2 = curvature_squared(curve_functions(C, "t"))
            exact_k2 = value_at(k2, "t", fmpq(0))
            check(shrink(exact_k2 - endpoint_curvature_squared(C, 0)) == 0, f"(3.48) at t = 0, degree {n}")
            check(shrink(value_at(k2, "t", fmpq(1)) - endpoint_curvature_squared(C, 1)) == 0, "(3.48) at t = 1")
            rows += 1
    return Proved(
        f"kappa(0)^2 and kappa(1)^2 of {rows} random rational Bezier space curves of degrees 2-5 (random weights) from "
        "|s' x s''|^2/|s'|^6 equal the square of (3.48) exactly; "
        + sampled_note(rows, "random rational Bezier curves (both ends each)")
    )


@result(
    "dahl2014.thm3.27",
    method="identity",
    title="Spherical corner blend with internal G2 continuity",
    source=f"{SEC}.2, Thm 3.27",
    printed="a spherical corner blend is internally G2 if (1) p_1 is on the tangent line at the end of the edge spine, "
    "(2) p_{n-1} = p_n and (3) kappa = (w0 w2/w1^2)((n - 1)/n) h/a^2 with kappa the curvature at the end of the edge "
    "spine",
)
def thm3_27():
    b = _spherical()
    for j in b.joins:
        check(j.passed, f"{j.name}: {j.result.level} ({j.result.message})")
    check(len(b.joins) == 12, "9 patch joins and 3 sphere contacts expected")
    for name, p in b.patches.items():
        if not name.startswith("vertex"):
            cert = p.verify()
            check(cert.passed, f"{name} verification: {cert.failures()[:1]}")
    # violating condition (3) (p_2 off the line; the spine curvature at p_0 is then nonzero): only G1
    faces = corner_faces()
    from symgeom.blends.variable import variable_radius_blend

    V = [fmpq(3, 2)] * 4
    pts = [_edge_point(0, 5, 1), _edge_point(0, 4, 1), [3, "13/10", "13/10", "13/10"], V, V]
    conds = thm_3_27_conditions(pts[0], [1, 0, 0], 0, pts, edge_axis=0)
    check(conds.tangent and conds.double_end and not conds.curvature, "the broken polygon violates (3) only")
    bad = variable_radius_blend(faces[1], faces[2], [OrientedSphere.from_vector(p) for p in pts], endpoint_factors=True)
    cyl = _edge_patch(0, 7, 5, 1)
    jb = surface_join(cyl.surface, ("t", 1), bad.surface, ("t", 0))
    check(jb.g1 and not jb.g2, "violating (3) should leave a G1-only join")
    levels = ", ".join(f"{j.name} {j.result.level}" for j in b.joins[:4])
    return Proved(
        "built with radii (1, 3/4, 1/2), vertex sphere (3/2, 3/2, 3/2; 3/2), transitional quartic polygons "
        "p0, p0 - e_i, "
        "p0 - 2 e_i, V, V (conditions (1)-(3) checked exactly; kappa = 0 on the cylinder's line, so p_2 on the line "
        "p_0 p_1): every one of the 9 internal joins (cylinder/transition, transition/vertex fan, fan/fan) passes the "
        "exact surface-level G2 check and each transition is G2 with the vertex sphere (" + levels + ", ...); all "
        "blend patches verified (on the canal surface, touching the faces). Moving p_2 off the line (violating (3) "
        f"only) gives a {jb.level} join: the check can fail"
    )


@result(
    "dahl2014.thm3.27.overlap",
    method="identity",
    title="Overlap condition of the spherical corner blend",
    source=f"{SEC}.2, after Thm 3.27",
    printed="the penultimate control point p_{n-1} has to be outside the triangle defined by p_n, the origin "
    "and 2R e_i",
)
def thm3_27_overlap():
    b = _spherical()
    for i in (1, 2, 3):
        conds = b.data[f"conditions {i}"]
        check(conds.overlap_ok, f"edge {i}: the last control point distinct from p_n should be outside the triangle")
        pts = b.data[f"polygon {i}"]
        check(pts[-2] == pts[-1], "p_{n-1} = p_n")
    return Erratum(
        wrong="with condition (2) of Thm 3.27, p_{n-1} = p_n is a vertex of the triangle: the test is ill-defined",
        corrected="the last control point different from p_n (p_{n-2} in the G2 case), which fixes the "
        "limiting tangent "
        "and hence the circle in which the transitional blend meets the vertex sphere, must lie outside the triangle "
        "(p_n, 0, 2R e_i)",
        evidence="in the G2 corner blend of dahl2014.thm3.27 p_{n-1} = p_n for all three edges, and p_{n-2} = "
        "(3, R_i, R_i) "
        "lies outside its triangle (exact barycentric signs); the three fans on the vertex sphere then pass the exact "
        "G2 checks",
        kind="thesis",
    )
