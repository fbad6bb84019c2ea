"""Whole rolling-ball blends: the complete blend surface of a configuration as a ring of exactly verified patches
that share their boundary curves exactly (a :class:`~symgeom.patchset.SurfaceSet`).

The patch F(s, u) of Alg. 2.13 (Dahl 2014, sec. 2.4; Alg. 3.8 for variable radius) on the spine interval
[t0, t1] is a rational surface for every s on the projective line: its homogeneous coordinates H(a, b) are forms of
degree n in (a, b) = (1 - s, s). The complement of [0, 1] is the same surface composed with the exact Moebius map
(a, b) -> (-b', a'), i.e. s = (1 - s') / (1 - 2 s'): s' = 0 is s = 1, s' = 1/2 is s = infinity and s' = 1 is s = 0.
Its control net is the old one reversed with the signs (-1)^i, so the two patches share their rows at s = 0 and
s = 1 (identically for even n, projectively -- the same curve -- for odd n), and the spine pieces join end to
start. Each piece is verified exactly (:func:`~symgeom.canal.verify.verify_blend_patch`), and
:func:`arc_never_flips` proves that its sampled minor-arc test holds on the whole piece (no base point inside, a
minor sample between any two antipodal contacts). Where the Moebius complement fails -- the quartics of Thms 2.19
and 2.21, whose unbalanced split lambda0 conj(lambda1) leaves a base point at t = infinity -- Alg. 2.13 is run again
on the complement's own parameter and its arcs are reparametrized exactly (:func:`reparametrize_arc`) to end on
the rows of the first patch. A piece that still fails is refused, never output.

A spine with a real pole (hyperbolic and parabolic spines of Thms 2.8-2.9, 2.17-2.18; the line spines of planes
and cylinders) is unbounded: the spec must give a box ``"bounds": [[xmin, ymin, zmin], [xmax, ymax, zmax]]``,
and every piece is cut to the parameter ranges where the spine stays inside it. The crossings with the six faces
are isolated exactly (Bernstein sign variations of x_i - c w with exact signs, in the spine's own field) and the
cuts are at rationals just inside them (at most 2^-20 in the parameter of the chart that isolated them); a run
of joined pieces that one chart holds without its own parameter infinity is merged into one patch (a segment of
that chart's patch over a range that may reach outside [0, 1]).

>>> plane = {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}
>>> cone = {"type": "cone", "spheres": [["0", "0", "3", "1"], ["0", "0", "5", "2"]]}
>>> w = whole_blend({"surfaces": [plane, cone], "radius": "1/10"})
>>> w.configuration, len(w.patches), w.closed, [str(e.side) for e in w.surface_set().free_edges()]
('plane/cone, coaxial: torus', 2, True, ['v=0', 'v=1', 'v=0', 'v=1'])
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from flint import fmpq

from symgeom import io
from symgeom.blends.spec import blend_from_spec, parse_bounds
from symgeom.canal.patch import BlendPatch
from symgeom.canal.verify import on_minor_arc
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.bernstein import power_to_bernstein
from symgeom.exact.field import exact, shrink
from symgeom.exact.jsondata import number_from_json
from symgeom.exact.realroots import UndecidedRootError, bernstein_root_intervals
from symgeom.exact.upoly import UPoly
from symgeom.exact.vectors import dot3, sign
from symgeom.exact.vectors import sub as vsub
from symgeom.patchset import Edge, Seam, SurfaceSet

COMPLEMENT = ((0, -1), (1, 0))
"""(a, b) -> (-b', a'): s = (1 - s') / (1 - 2 s'), the complement of [0, 1] from s = 1 through infinity to s = 0."""

CUT_WIDTH = fmpq(1, 2**20)
MAX_DEPTH = 48


@dataclass
class Piece:
    """One patch of a whole blend: which chart of the projective spine line it lies on ("interval": the spec's
    [t0, t1]; "complement": the rest, through t = infinity), its range [a, b] in that chart's parameter, and
    whether an end was cut by the bounds box."""

    patch: BlendPatch
    chart: str
    range: tuple
    cut: tuple = (False, False)
    certificate: Any = None


@dataclass
class WholeBlend:
    """The whole rolling-ball blend: its pieces (``patches`` in order along the spine), the seams between them,
    the configuration, and whether the ring is closed (the spine pieces form the whole closed spine)."""

    pieces: list[Piece]
    seams: list[Seam]
    configuration: str
    closed: bool
    special_case: str | None = None
    bounds: tuple | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def patches(self) -> list[BlendPatch]:
        return [p.patch for p in self.pieces]

    def surface_set(self) -> SurfaceSet:
        return SurfaceSet([p.surface for p in self.patches], list(self.seams), {"configuration": self.configuration})

    def to_json(self) -> dict:
        """The surface-set JSON (``"type": "surface-set"``), with the configuration, the spine pieces, the surfaces,
        the radius, the special case and the exact verification of every patch and seam."""
        first = self.patches[0]
        patches = []
        for pc in self.pieces:
            d = pc.patch.to_json()
            d["verification"] = pc.certificate.to_json() if pc.certificate is not None else None
            patches.append(d)
        pieces = []
        for k, pc in enumerate(self.pieces):
            sp = pc.patch.spine
            pieces.append(
                {
                    "patch": k,
                    "chart": pc.chart,
                    "range": [io.number_to_string(x) for x in pc.range],
                    "cut": list(pc.cut),
                    "start": [io.number_to_string(x) for x in sp(0)],
                    "end": [io.number_to_string(x) for x in sp(1)],
                }
            )
        out = {
            "type": "surface-set",
            "patches": patches,
            "seams": [
                {"edges": [[s.a.patch, s.a.side], [s.b.patch, s.b.side]], "reversed": s.reversed} for s in self.seams
            ],
            "configuration": self.configuration,
            "special_case": self.special_case,
            "closed": self.closed,
            "surfaces": [s.to_json() for s in first.surfaces],
            "radius": None if first.radius is None else io.number_to_string(first.radius),
            "parameters": "per patch: u (first direction) along the spine, v along the arc (v = 0 on surfaces[0])",
            "spine_pieces": pieces,
            "free_edges": [[e.patch, e.side] for e in self.surface_set().free_edges()],
            "bounds": None if self.bounds is None else [[io.number_to_string(x) for x in b] for b in self.bounds],
            "notes": list(self.notes),
            "verification": {
                "passed": all(p.certificate is not None and p.certificate.passed for p in self.pieces),
                "patches": [p.certificate.summary() for p in self.pieces],
                "seams": f"{len(self.seams)} seams proved exactly (same rational boundary curves)",
            },
        }
        return out


def _complement(patch: BlendPatch) -> BlendPatch:
    """The same blend on the complement of the spine interval (through t = infinity), from its end to its start."""
    rc = patch.radius_curve.moebius(COMPLEMENT) if patch.radius_curve is not None else None
    return dataclasses.replace(
        patch,
        surface=patch.surface.moebius(0, COMPLEMENT),
        spine=patch.spine.moebius(COMPLEMENT),
        radius_curve=rc,
        parameters=dict(patch.parameters),
    )


def _segment(patch: BlendPatch, a: Any, b: Any) -> BlendPatch:
    if (a, b) == (0, 1):
        return patch
    rc = patch.radius_curve.segment(a, b) if patch.radius_curve is not None else None
    return dataclasses.replace(
        patch,
        surface=patch.surface.segment(0, a, b),
        spine=patch.spine.segment(a, b),
        radius_curve=rc,
        parameters=dict(patch.parameters),
    )


def _roots(c: list) -> list:
    """Isolated roots in [0, 1] of the Bernstein coefficients c (exact points or intervals of width <= CUT_WIDTH)."""
    try:
        return bernstein_root_intervals(c, CUT_WIDTH, MAX_DEPTH)
    except UndecidedRootError as err:
        raise DegenerateConfigurationError(
            f"the spine touches a face of the bounds box (or crosses it twice) near parameter {err.at} of a piece: "
            "the cut is not decided; enlarge or shift the 'bounds' box a little"
        ) from None


def _weights(curve) -> list:
    return [p[0] for p in curve.to_rational_form().points]


def has_pole(curve) -> bool:
    """Does the weight of a rational curve vanish somewhere on [0, 1] (exact)?"""
    return bool(_roots(_weights(curve)))


def inside_ranges(curve, box: tuple) -> list[tuple]:
    """The maximal ranges [a, b] of [0, 1] (rational ends, cut at most CUT_WIDTH inside each crossing) on which
    the rational curve stays inside the closed box, with flags saying whether each end is a cut."""
    pts = curve.to_rational_form().points
    polys = [[p[0] for p in pts]]
    for i in range(3):
        for c in (box[0][i], box[1][i]):
            polys.append([shrink(p[i + 1] - c * p[0]) for p in pts])
    ivs = sorted(iv for c in polys for iv in _roots(c))
    clusters: list[list] = []
    for lo, hi in ivs:
        if clusters and lo <= clusters[-1][1]:
            clusters[-1][1] = max(clusters[-1][1], hi)
        else:
            clusters.append([lo, hi])
    edges = [fmpq(0)]
    flags = [False]
    for lo, hi in clusters:
        edges += [lo, hi]
        flags += [lo != 0, hi != 1]
    edges.append(fmpq(1))
    flags.append(False)
    out = []
    for k in range(0, len(edges), 2):
        a, b = edges[k], edges[k + 1]
        if a >= b:
            continue
        m = (a + b) / 2
        p = pts_at(curve, m)
        if p is not None and all(
            sign(shrink(p[i] - box[0][i])) >= 0 and sign(shrink(box[1][i] - p[i])) >= 0 for i in range(3)
        ):
            out.append((a, b, flags[k], flags[k + 1]))
    return out


def pts_at(curve, s) -> tuple | None:
    try:
        return curve(s)
    except InputError:
        return None


def _sqf_gcd(polys: list) -> UPoly | None:
    """The square-free part of the monic gcd of the nonzero polynomials (None if all are zero)."""
    g = None
    for c in polys:
        if not c.is_zero():
            g = c.monic() if g is None else g.gcd(c)
    if g is None or g.degree() <= 0:
        return g
    dg = g.derivative()
    return g.exact_div(g.gcd(dg)) if not dg.is_zero() else g


def _inner_roots(p: UPoly | None) -> list:
    """Isolating intervals of the roots of the square-free p in the open interval (0, 1)."""
    if p is None or p.degree() <= 0:
        return []
    return [r for r in _roots(_bernstein(p)) if not (r[0] == r[1] and r[0] in (0, 1))]


def _ratio_range(b: list, c: list) -> tuple | None:
    """Bounds of -b/(2c) on an interval from the Bernstein coefficients there (c of one strict sign), else None."""
    sg = {sign(x) for x in c}
    if len(sg) != 1 or 0 in sg:
        return None
    r = [shrink(-x / (2 * y)) for x, y in zip(b, c)]
    return min(r), max(r)


def _no_base_point_near(a: UPoly, b: UPoly, c: UPoly, lo: fmpq, hi: fmpq, depth: int = 0) -> bool:
    """Is the minimum -b/(2c) of the weight a + b u + c u^2 outside [0, 1] for every t in [lo, hi]?"""
    n = max(b.degree(), c.degree(), 0)
    bb, cc = (_bernstein_on(p, n, lo, hi) for p in (b, c))
    rng = _ratio_range(bb, cc)
    if rng is not None and (sign(rng[0] - 1) > 0 or sign(rng[1]) < 0):
        return True
    if depth >= 24:
        return False
    mid = (lo + hi) / 2
    return _no_base_point_near(a, b, c, lo, mid, depth + 1) and _no_base_point_near(a, b, c, mid, hi, depth + 1)


def _bernstein_on(p: UPoly, n: int, lo: fmpq, hi: fmpq) -> list:
    """Bernstein coefficients of degree n of p on [lo, hi] (p(lo + (hi - lo) x) in the Bernstein basis of x)."""
    q = UPoly([lo, hi - lo])
    acc = UPoly([0])
    for k in range(p.degree(), -1, -1):
        acc = acc * q + UPoly([p[k]])
    return power_to_bernstein([acc[k] for k in range(n + 1)], n)


def _minor_at(patch: BlendPatch, t: fmpq) -> bool | None:
    """The exact minor-arc test of verify_blend_patch at one parameter (None: undecided there)."""
    s = patch.spine(t)
    if patch.radius_curve is not None:
        sd, r, rd = patch.spine.derivative()(t), patch.radius_curve(t), patch.radius_curve.derivative()(t)
        k = r * rd / dot3(sd, sd)
        s = tuple(shrink(x - k * y) for x, y in zip(s, sd))
    try:
        F0, Fm, F1 = (patch.surface(t, u) for u in (0, fmpq(1, 2), 1))
    except InputError:
        return None
    return on_minor_arc(vsub(F0, s), vsub(Fm, s), vsub(F1, s))


def arc_never_flips(patch: BlendPatch) -> tuple[bool, str]:
    """Is the sampled minor-arc test of :func:`~symgeom.canal.verify.verify_blend_patch` valid on the whole piece?
    The arc N(t, u) = P_S((1 - u) lambda0 X + u lambda1 Y), u in [0, 1], of Alg. 2.13 (Dahl 2014, sec. 2.4) moves
    continuously with t, so it turns from the minor into the major arc only where its end points n0 = N(t, 0) and
    n1 = N(t, 1) are antipodal (both arcs have length pi), or where they coincide and the arc passes through a base
    point (U = 0, the full circle: the printed lambda of Thm 2.19 does this at t = +-1). Proved exactly: the zeros
    of n0 + n1 in the open interval (common roots of its components) are isolated, the arc is minor at one exact
    sample between each two of them, and at every real root of the discriminant of
    the weight w(t, u) = a + b u + c u^2 (>= 0: a sum of squares, zero only at base points) the minimum
    u = -b/(2c) lies outside [0, 1] (bounded by the Bernstein coefficients of b and c on isolating intervals)."""
    S = patch.surface
    n0 = S.isocurve(1, 0) - patch.spine
    n1 = S.isocurve(1, 1) - patch.spine
    anti = _inner_roots(_sqf_gcd([UPoly(m) for m in (n0 + n1).to_rational_form().to_monomial()[1:]]))
    edges = [fmpq(0)] + [x for iv in anti for x in iv] + [fmpq(1)]
    for k in range(0, len(edges), 2):
        m = (edges[k] + edges[k + 1]) / 2  # inside the gap between antipodal points: one exact sample
        ok = _minor_at(patch, m)
        if ok is not True:
            where = f" (antipodal contacts at {', '.join(f'[{lo}, {hi}]' for lo, hi in anti)})" if anti else ""
            return False, f"the arc at the parameter {m} is {'undecided' if ok is None else 'the major arc'}{where}"
    W = S.to_monomial()[0]
    a, b, c = (UPoly([W.get((i, j), 0) for i in range(S.degree[0] + 1)]) for j in range(3))
    disc = b * b - a * c * 4
    if disc.is_zero():
        return False, "the weight of the patch is a square in u: undecided base points"
    for lo, hi in _inner_roots(_sqf_gcd([disc])):
        if not _no_base_point_near(a, b, c, lo, hi):
            return False, f"a base point of the patch (all coordinates 0) at a parameter in [{lo}, {hi}]"
    what = f"minor at one exact sample between each of the {len(anti)} antipodal point(s)" if anti else "no antipodal"
    return True, f"{what}; no base point inside (exact)"


def _bernstein(p: UPoly) -> list:
    """The Bernstein coefficients on [0, 1] of a polynomial given in the power basis."""
    n = p.degree()
    return power_to_bernstein([p[k] for k in range(n + 1)], n)


def _row_factor(row, target) -> Any:
    """c with row = k (P0, c P1, c^2 P2) for the weight points P of target (the same conic arc, reparametrized by
    u -> c u / ((1 - u) + c u)), or None."""
    Q = row.to_rational_form().points
    P = target.to_rational_form().points
    if len(Q) != 3 or len(P) != 3:
        return None
    i = next((i for i, x in enumerate(P[0]) if shrink(x) != 0), None)
    j = next((j for j, x in enumerate(P[1]) if shrink(x) != 0), None)
    if i is None or j is None or shrink(Q[0][i]) == 0:
        return None
    k = shrink(Q[0][i] / P[0][i])
    c = shrink(Q[1][j] / (k * P[1][j]))
    for m in range(3):
        if any(shrink(q - k * c**m * x) != 0 for q, x in zip(Q[m], P[m])):
            return None
    return c


def reparametrize_arc(surface: Any, d0: Any, d1: Any) -> Any:
    """F(t, phi_t(u)) with phi_t(u) = d u / ((1 - u) + d u), d = (1 - t) d0 + t d1 > 0: the same surface, each arc
    t = const run at another speed, exactly (homogeneous b_u -> d(t) b_u: the weight points of row i scale by
    d(t)^j, j along u; bidegree + (2, 0) unless d0 = d1, a plain Moebius reweighting).

    >>> from symgeom.bezier import BezierSurface
    >>> S = BezierSurface([[[1, 0, 0], [1, 1, 0], [2, 2, 2]], [[1, 0, 1], [1, 1, 1], [2, 2, 4]]], rational=True)
    >>> T = reparametrize_arc(S, 2, 3)
    >>> T.degree, T("1/2", "1/3") == S("1/2", fmpq(5, 2) * fmpq(1, 3) / (fmpq(2, 3) + fmpq(5, 2) * fmpq(1, 3)))
    ((3, 2), True)
    """
    from symgeom.bezier import BezierSurface

    d0, d1 = shrink(exact(d0)), shrink(exact(d1))
    if sign(d0) <= 0 or sign(d1) <= 0:
        raise InputError(f"an arc reparametrization needs d > 0, got {d0} and {d1}")
    if d0 == d1:
        return surface.moebius(1, [[1, 0], [0, d0]])
    U = BezierSurface([[[0]], [[1]]])
    V = BezierSurface([[[1, 0], [d0, d0]], [[1, 0], [d1, d1]]], rational=True)
    return surface.compose(U, V)


def _recomputed_complement(patch: BlendPatch, comp: BlendPatch) -> BlendPatch | None:
    """Alg. 2.13 run again on the spine of the complement chart (its own t = infinity then lies inside the spec's
    interval, so a base point there of the Moebius complement -- an unbalanced split lambda0 conj(lambda1) of Sec.
    2.4.1 -- is not in the piece), its arc reparametrized exactly, u -> d u / ((1 - u) + d u) with d linear in the
    chart parameter, so that its end rows are the rows of the interval patch: the same curves (bidegree + (2, 0))."""
    from symgeom.canal.algorithm import ball_curve, blend_from_curve

    if patch.radius is None or patch.radius_curve is not None:
        return None
    B = blend_from_curve(ball_curve(comp.spine, patch.radius), *patch.surfaces, configuration=patch.configuration)
    c0 = _row_factor(B.surface.isocurve(0, 0), patch.surface.isocurve(0, 1))
    c1 = _row_factor(B.surface.isocurve(0, 1), patch.surface.isocurve(0, 0))
    if c0 is None or c1 is None or sign(c0) <= 0 or sign(c1) <= 0:
        return None
    d0, d1 = shrink(1 / c0), shrink(1 / c1)
    surf = reparametrize_arc(B.surface, d0, d1)
    params = dict(B.parameters)
    params["complement"] = (
        "Alg. 2.13 on the complement chart, the arc reparametrized (u -> d u / ((1 - u) + d u), d from "
        f"{d0} to {d1}) to share the rows of the interval patch"
    )
    return dataclasses.replace(
        B, surface=surf, radius=patch.radius, radius_curve=None, parameters=params, bidegree_claimed=surf.degree
    )


def _outer(x: fmpq) -> fmpq:
    """The parameter s of the interval chart at the parameter s' of the complement chart (s' != 1/2)."""
    return (1 - x) / (1 - 2 * x)


def _merge(raw: list, charts: list) -> list[Piece]:
    """Pieces from the chart ranges: a run of ranges that join (uncut) across the charts' common ends is one
    finite range of a chart whose own parameter infinity it avoids, hence one patch (a segment of that chart's
    patch, exact for parameters outside [0, 1] too)."""
    n = len(raw)
    joined = [
        raw[k][0] != raw[(k + 1) % n][0]
        and raw[k][2] == 1
        and raw[(k + 1) % n][1] == 0
        and not raw[k][4]
        and not raw[(k + 1) % n][3]
        for k in range(n)
    ]  # joined[k]: range k continues into range k + 1
    if n > 1 and all(joined):
        runs = [list(range(n))]  # a closed ring: it passes through s = infinity, keep the two charts
        keep = True
    else:
        start = next((k for k in range(n) if not joined[(k - 1) % n]), 0)
        runs, cur = [], []
        for m in range(n):
            k = (start + m) % n
            cur.append(k)
            if not joined[k]:
                runs.append(cur)
                cur = []
        if cur:
            runs.append(cur)
        keep = False
    out = []
    half = fmpq(1, 2)
    for run in runs:
        # a chart's own infinity: s' = 1/2 of the complement is t = infinity of the interval chart, s = 1/2 of the
        # interval chart is the infinity of the complement chart's parameter (the map is an involution)
        through = {name: any(raw[k][0] != name and raw[k][1] <= half <= raw[k][2] for k in run) for name, _p in charts}
        home = next((name for name in ("interval", "complement") if not through[name]), None)
        if keep or home is None or len(run) == 1:
            for k in run:
                name, a, b, ca, cb = raw[k]
                out.append(Piece(_segment(dict(charts)[name], a, b), name, (a, b), (ca, cb)))
            continue
        ends = []
        for k in (run[0], run[-1]):
            name, a, b, _ca, _cb = raw[k]
            ends.append((a, b) if name == home else (_outer(a), _outer(b)))
        lo, hi = ends[0][0], ends[1][1]
        piece = Piece(_segment(dict(charts)[home], lo, hi), home, (lo, hi), (raw[run[0]][3], raw[run[-1]][4]))
        out.append(piece)
    return out


def _certify(pc: Piece) -> None:
    """The exact verification of a piece, with the whole-piece arc check of :func:`arc_never_flips`."""
    pc.certificate = pc.patch.verify()
    ok, detail = arc_never_flips(pc.patch)
    pc.certificate.add(
        "minor arc on the whole piece: no antipodal contacts, no base point (arc continuity, exact)",
        ok,
        "exact root isolation",
        detail,
    )


def whole_blend(spec: Any) -> WholeBlend:
    """The whole blend of a spec (see :mod:`symgeom.blends.spec`; ``"bounds"`` needed for unbounded spines)."""
    patch = blend_from_spec(spec)
    if patch.radius is None and "radius" in spec:
        # a fixed-radius blend built through Alg. 2.13 on a rational curve of spheres (R w / w): the pipe checks
        patch = dataclasses.replace(patch, radius=number_from_json(spec["radius"], "/radius"), radius_curve=None)
    box = parse_bounds(spec["bounds"]) if isinstance(spec, dict) and "bounds" in spec else None
    charts = [("interval", patch), ("complement", _complement(patch))]
    bounded = not has_pole(charts[1][1].spine)
    if not bounded and box is None:
        raise InputError(
            f"/bounds: the spine is unbounded ({patch.configuration}: it runs to infinity through a pole of its "
            "rational parametrization), so the whole blend is infinite: give a box "
            "'bounds': [[xmin, ymin, zmin], [xmax, ymax, zmax]] to cut it to"
        )
    notes = []
    raw = []  # (chart, a, b, cut_a, cut_b), in the cyclic order along the spine
    for name, p in charts:
        ranges = [(fmpq(0), fmpq(1), False, False)] if box is None else inside_ranges(p.spine, box)
        raw += [(name, *r) for r in ranges]
    if not raw:
        raise DegenerateConfigurationError("the spine of the blend does not enter the 'bounds' box: nothing to build")
    pieces = _merge(raw, charts)
    seams = []
    n = len(pieces)
    for i in range(n):
        for j in range(n):
            A, B = pieces[i], pieces[j]
            if i != j and A.chart != B.chart and A.range[1] == 1 and B.range[0] == 0 and not A.cut[1] and not B.cut[0]:
                seams.append(Seam(Edge(i, "u=1"), Edge(j, "u=0")))
    alt: list = []
    for pc in pieces:
        _certify(pc)
        if not pc.certificate.passed and pc.chart == "complement":
            if not alt:
                alt.append(_recomputed_complement(patch, charts[1][1]))
            if alt[0] is not None:
                first = pc.certificate.failures()[0].name
                trial = Piece(_segment(alt[0], *pc.range), pc.chart, pc.range, pc.cut)
                _certify(trial)
                if trial.certificate.passed:
                    pc.patch, pc.certificate = trial.patch, trial.certificate
                    notes.append(
                        f"the Moebius complement failed ({first}): the complement piece is Alg. 2.13 run on the "
                        f"complement's own parameter, arc reparametrized exactly to share the seams "
                        f"(bidegree {trial.patch.bidegree})"
                    )
        if not pc.certificate.passed:
            bad = pc.certificate.failures()[0]
            chart = "the spec's interval [t0, t1]" if pc.chart == "interval" else "the complement of [t0, t1]"
            raise DegenerateConfigurationError(
                f"{patch.configuration}: the whole blend is not built: its piece on {chart} (chart range "
                f"[{pc.range[0]}, {pc.range[1]}]{'; 1/2 is t = infinity' if pc.chart == 'complement' else ''}) fails "
                f"exact verification ({bad.name}{': ' + bad.detail if bad.detail else ''}), so the rational patch of "
                "Alg. 2.13 does not continue as the blend there; use blend --spec with 'parameter_interval' pieces, "
                "or a 'bounds' box that avoids the point"
            )
    closed = bounded and len(pieces) == 2 and len(seams) == 2
    if box is not None:
        ncut = sum(c for pc in pieces for c in pc.cut)
        notes.append(
            f"cut to the bounds box: {ncut} cut(s) at rationals just inside the exact crossings of the spine with "
            "the box faces (at most 2^-20 inside, in the parameter of the chart that isolated them)"
            if ncut
            else "the spine stays inside the bounds box: nothing was cut"
        )
    if len(seams) == 2 and len(pieces) == 2:
        how = (
            "Alg. 2.13 on the complement's own parameter, arc reparametrized exactly"
            if any("complement" in pc.patch.parameters for pc in pieces)
            else "the exact Moebius map s = (1 - s')/(1 - 2 s')"
        )
        notes.append(
            f"two patches: the spec's interval and its complement through t = infinity ({how}), sharing their "
            "boundary rows at both ends"
        )
    ss = SurfaceSet([pc.patch.surface for pc in pieces], seams)
    ss.check_seams()
    special = patch.parameters.get("special_case")
    return WholeBlend(pieces, seams, patch.configuration, closed, special, box, notes)


__all__ = ["Piece", "WholeBlend", "arc_never_flips", "has_pole", "inside_ranges", "reparametrize_arc", "whole_blend"]
