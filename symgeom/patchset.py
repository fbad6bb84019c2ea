"""Surface sets: several patches that belong together, the boundaries they share, and their exact preparation for
CAD kernels (positive weights, balanced by exact Moebius reparametrizations).

A :class:`SurfaceSet` is a list of Bezier or B-spline surfaces and the :class:`Seam` s between them: a seam says that
an edge of one patch (``"u=0"``, ``"u=1"``, ``"v=0"``, ``"v=1"``, in the patch's own parameters) is the same
parametrized curve as an edge of another (``reversed``: run backwards). Whole rolling-ball blends (a ring of
patches around a closed spine) are surface sets; :func:`check_seams` proves every seam exactly.

OCCT (``Geom_BezierSurface``, ``Geom_BSplineSurface``) refuses weights <= 0, and a rational patch of Dahl 2014's
Alg. 2.13 usually has zero or negative control weights (the parameter domain reaches points where a factor of
the weight vanishes). :func:`prepare_for_export` splits each patch exactly (de Casteljau at dyadic parameters)
until every control weight of every piece has one strict sign, flips negative pieces (the same surface), and
reparametrizes each piece exactly, u -> c u / ((1 - u) + c u) with a rational c > 0 (the weights scale by c^i),
where that lowers the ratio of the largest to the smallest weight. Splits and reparametrizations along a seam are
applied to both sides, so shared boundaries stay the same exact curves (equal Cartesian control points, which
:func:`~symgeom.exact.doubles.nearest_double` rounds to the same doubles).

>>> from symgeom.bezier import BezierSurface
>>> S = BezierSurface([[[1, 0, 0, 0], [0, 0, 0, 0], [1, 0, 1, 0]], [[1, 1, 0, 0], [1, 1, 1, 1], [1, 1, 1, 1]]],
...                   rational=True)
>>> P = prepare_for_export(S)
>>> len(P.patches), all(w > 0 for row in P.patches[0].weights for w in row)
(2, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from flint import fmpq

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.errors import FieldError, InputError, VerificationError
from symgeom.exact.doubles import nearest_double
from symgeom.exact.field import shrink
from symgeom.exact.vectors import sign

SIDES = ("u=0", "u=1", "v=0", "v=1")
OCCT_MAX_DEGREE = 25
MAX_PIECES = 512
MIN_WIDTH = fmpq(1, 2**12)


@dataclass(frozen=True)
class Edge:
    """One boundary curve of a patch: ``side`` is ``"u=0"``, ``"u=1"`` (curves in v) or ``"v=0"``, ``"v=1"``."""

    patch: int
    side: str

    @property
    def direction(self) -> int:
        """The parameter running along the edge (1 = v for the sides u = const)."""
        return 1 if self.side[0] == "u" else 0


@dataclass(frozen=True)
class Seam:
    """Edge ``a`` and edge ``b`` are the same parametrized curve (``reversed``: b runs backwards)."""

    a: Edge
    b: Edge
    reversed: bool = False


@dataclass
class SurfaceSet:
    """Patches (BezierSurface or BSplineSurface) and the seams between them; ``meta`` keeps the extra JSON keys."""

    patches: list
    seams: list[Seam] = field(default_factory=list)
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not self.patches:
            raise InputError("a surface set needs at least one patch")
        for k, p in enumerate(self.patches):
            if not isinstance(p, (BezierSurface, BSplineSurface)):
                raise InputError(f"patch {k}: a surface set holds Bezier or B-spline surfaces, not {type(p).__name__}")
        used: set[Edge] = set()
        for i, s in enumerate(self.seams):
            for e in (s.a, s.b):
                if not (isinstance(e.patch, int) and 0 <= e.patch < len(self.patches)):
                    raise InputError(f"seam {i}: patch {e.patch} is not in 0..{len(self.patches) - 1}")
                if e.side not in SIDES:
                    raise InputError(f"seam {i}: edge {e.side!r} is not one of {', '.join(SIDES)}")
                if e in used:
                    raise InputError(f"seam {i}: edge {e.side} of patch {e.patch} is already in another seam")
                used.add(e)

    def boundary(self, edge: Edge) -> Any:
        """The boundary curve of an edge (a Bezier or B-spline curve)."""
        return boundary_curve(self.patches[edge.patch], edge.side)

    def free_edges(self) -> list[Edge]:
        """The edges in no seam (for a ring of blend patches: the contact curves, sides v = 0 and v = 1)."""
        used = {e for s in self.seams for e in (s.a, s.b)}
        return [Edge(k, side) for k in range(len(self.patches)) for side in SIDES if Edge(k, side) not in used]

    def check_seams(self) -> None:
        """Prove every seam exactly (the two boundary curves are equal as rational functions); a seam that does
        not hold raises :class:`~symgeom.errors.VerificationError` naming it."""
        for i, s in enumerate(self.seams):
            if not same_curve(self.boundary(s.a), self.boundary(s.b), s.reversed):
                raise VerificationError(
                    f"seam {i}: edge {s.a.side} of patch {s.a.patch} and edge {s.b.side} of patch {s.b.patch} are "
                    "not the same curve"
                )


def boundary_curve(patch: Any, side: str) -> Any:
    """The boundary curve ``side`` of a Bezier or B-spline surface.

    >>> S = BezierSurface([[[0, 0], [1, 0]], [[0, 1], [1, 1]]])
    >>> boundary_curve(S, "u=1").points
    [[0, 1], [1, 1]]
    """
    if side not in SIDES:
        raise InputError(f"an edge is one of {', '.join(SIDES)}, not {side!r}")
    d = 0 if side[0] == "u" else 1
    if isinstance(patch, BezierSurface):
        return patch.isocurve(d, int(side[-1]))
    lo, hi = patch.domain[d]
    return patch.isocurve(d, hi if side[-1] == "1" else lo)


def _reverse(c: Any) -> Any:
    if isinstance(c, BezierCurve):
        return c.reverse()
    lo, hi = c.knots[0], c.knots[-1]
    return BSplineCurve(c.degree, [lo + hi - k for k in reversed(c.knots)], c.points[::-1], rational=c.rational)


def same_curve(a: Any, b: Any, reversed: bool = False) -> bool:
    """Are two boundary curves the same parametrized curve (exactly; rational curves projectively)?"""
    if reversed:
        b = _reverse(b)
    if isinstance(a, BezierCurve) and isinstance(b, BezierCurve):
        return a.equals(b)
    if isinstance(a, BSplineCurve) and isinstance(b, BSplineCurve):
        if list(a.knots) != list(b.knots) or a.degree != b.degree or a.rational != b.rational:
            return False
        pa, pb = a.points, b.points
        if not a.rational:
            return pa == pb
        return all(shrink(x * q[0] - y * p[0]) == 0 for p, q in zip(pa, pb) for x, y in zip(p, q))
    return False


def as_surface_set(obj: Any) -> SurfaceSet:
    """A surface set: the set itself, or a one-patch set of a surface.

    >>> as_surface_set(BezierSurface([[[0, 0], [1, 0]], [[0, 1], [1, 1]]])).free_edges()[0]
    Edge(patch=0, side='u=0')
    """
    if isinstance(obj, SurfaceSet):
        return obj
    if isinstance(obj, (BezierSurface, BSplineSurface)):
        return SurfaceSet([obj])
    raise InputError(f"expected a surface or a surface-set, got {type(obj).__name__}")


# -- preparation for CAD kernels -------------------------------------------------------------------------------------


def _sign_of(x: Any) -> int:
    try:
        return sign(x)
    except FieldError as err:
        raise InputError(f"a weight {x} has no decidable sign (symbolic data cannot be exported): {err}") from None


def _float(x: Any) -> float:
    """The nearest double of an exact real (sizes and ratios only; the CAD layer rounds what it writes)."""
    return nearest_double(x, "weight")


class _Classes:
    """Union-find of (patch, direction) with parity: a seam ties the direction running along its edge on both
    sides (parity 1 when the seam is reversed), so splits and reweightings are applied to both."""

    def __init__(self, n: int, seams: list[Seam]) -> None:
        self.parent = {(k, d): ((k, d), 0) for k in range(n) for d in (0, 1)}
        for i, s in enumerate(seams):
            a, b = (s.a.patch, s.a.direction), (s.b.patch, s.b.direction)
            (ra, pa), (rb, pb) = self.find(a), self.find(b)
            want = int(s.reversed)
            if ra == rb:
                if pa ^ pb != want:
                    raise InputError(f"seam {i}: its orientation contradicts the other seams (a Moebius band?)")
                continue
            self.parent[rb] = (ra, pa ^ pb ^ want)

    def find(self, node: tuple[int, int]) -> tuple[tuple[int, int], int]:
        par, p = self.parent[node]
        if par == node:
            return node, 0
        root, q = self.find(par)
        self.parent[node] = (root, p ^ q)
        return root, p ^ q


@dataclass
class Prepared:
    """The output of :func:`prepare_for_export`: ``patches`` with positive weights (polynomial patches as they
    are), their ``seams`` (the input's, carried to the pieces, and the new inner seams of every split),
    ``origin[k] = (input patch, (u0, u1, v0, v1), (cu, cv))`` (the piece at (u', v') is the input patch at
    u = u0 + (u1 - u0) cu u' / ((1 - u') + cu u'), and likewise v; None for a B-spline passed through) and a
    ``report``."""

    patches: list
    seams: list[Seam]
    origin: list[tuple[int, tuple]]
    report: dict


def net_weights(P: Any) -> list[list]:
    """The control weights of a Bezier or B-spline surface, rows along u (all 1 when polynomial)."""
    return [[p[0] if P.rational else fmpq(1) for p in row] for row in P.points]


def net_cartesian(P: Any) -> list[list[list]]:
    """The Cartesian control points (weight points divided by their weights)."""
    if not P.rational:
        return P.points
    return [[[shrink(x / p[0]) for x in p[1:]] for p in row] for row in P.points]


def _weights_flat(P: Any) -> list:
    return [w for row in net_weights(P) for w in row]


def _bad_count(P: BezierSurface) -> int:
    """How many control weights disagree with the majority's strict sign (zeros always count)."""
    s = [_sign_of(w) for w in _weights_flat(P)]
    pos, neg = s.count(1), s.count(-1)
    return len(s) - max(pos, neg)


def _corner_check(P: BezierSurface, where: str) -> None:
    for i in (0, -1):
        for j in (0, -1):
            p = P.points[i][j]
            if p[0] == 0:
                what = "a base point (0/0)" if all(x == 0 for x in p) else "a point at infinity"
                raise InputError(
                    f"{where}: the weight vanishes at a corner of the piece, {what}; OCCT needs weights > 0 "
                    "(cancel the base point or restrict the patch to a range without it)"
                )


def _spread(ws: list[list[float]], kappa: float, direction: int) -> float:
    """log(max w / min w) after reweighting by exp(kappa)^(index along direction)."""
    vals = [math.log(w) + kappa * (i if direction == 0 else j) for i, row in enumerate(ws) for j, w in enumerate(row)]
    return max(vals) - min(vals)


def _best_factor(nets: list[tuple[list[list[float]], int]], direction: int) -> Fraction | None:
    """The rational c > 0 that minimizes the largest weight spread over the pieces (each with its parity: c or
    1/c), or None when it does not lower it by a factor of at least 1.5."""

    def cost(k: float) -> float:
        return max(_spread(ws, k if par == 0 else -k, direction) for ws, par in nets)

    lo, hi = -30.0, 30.0
    for _ in range(120):
        m1, m2 = lo + (hi - lo) / 3, hi - (hi - lo) / 3
        if cost(m1) <= cost(m2):
            hi = m2
        else:
            lo = m1
    k = (lo + hi) / 2
    m, e = math.frexp(math.exp(k))  # c = (8-bit mantissa) * 2^e: small, and exact in doubles
    c = Fraction(round(m * 256), 256) * Fraction(2) ** e
    if cost(math.log(c)) < cost(0.0) - math.log(1.5):
        return c
    return None


def _scale_to_unit(P: BezierSurface) -> BezierSurface:
    """Scale the homogeneous coordinates by a power of 2 (exact in doubles) so the largest weight is in [1, 2)."""
    m = max(abs(_float(w)) for w in _weights_flat(P))
    e = math.frexp(m)[1] - 1
    return P.scale_homogeneous(fmpq(1, 2**e) if e >= 0 else fmpq(2 ** (-e))) if e else P


def _breaks(splits: dict, classes: _Classes, k: int, d: int) -> list:
    root, par = classes.find((k, d))
    xs = splits[root]
    return sorted(xs) if par == 0 else sorted(1 - x for x in xs)


def prepare_for_export(obj: Any, max_degree: int = OCCT_MAX_DEGREE) -> Prepared:
    """Exact pieces of a surface or surface set that a CAD kernel accepts: every control weight > 0, degree at
    most ``max_degree`` in each direction, seams kept exactly (see the module docstring). Polynomial patches and
    B-splines whose weights are already positive pass unchanged. Refused (InputError): symbolic data, a weight that
    vanishes inside the patch (a point at infinity or a base point).

    >>> from symgeom.bezier import BezierSurface
    >>> S = BezierSurface([[[0, 0, 0], [1, 0, 1]], [[0, 1, 1], [1, 1, 0]]])
    >>> prepare_for_export(S).report["pieces"]
    1
    """
    sset = as_surface_set(obj)
    patches: list = []
    seams: list[Seam] = []
    index: dict[int, list[int]] = {}  # input patch -> its Bezier sub-patches (B-splines with bad weights)
    cells: list[tuple[int, tuple]] = []
    for k, P in enumerate(sset.patches):
        for d in P.degree:
            if d > max_degree:
                raise InputError(f"patch {k}: degree {tuple(P.degree)} exceeds the CAD limit of {max_degree}")
        if getattr(P, "parameters", ()):
            raise InputError(f"patch {k}: symbolic parameters {P.parameters} cannot be exported; substitute values")
        if isinstance(P, BSplineSurface) and P.rational and any(_sign_of(w) <= 0 for w in _weights_flat(P)):
            if any(s.a.patch == k or s.b.patch == k for s in sset.seams):
                raise InputError(f"patch {k}: a B-spline with non-positive weights in a seam; give Bezier patches")
            base = len(patches)
            bez = P.bezier_patches()
            us = sorted({c[0] for c, _ in bez} | {c[1] for c, _ in bez})
            vs = sorted({c[2] for c, _ in bez} | {c[3] for c, _ in bez})
            grid = {(us.index(c[0]), vs.index(c[2])): n for n, (c, _) in enumerate(bez)}
            for (i, j), n in grid.items():
                if (i + 1, j) in grid:
                    seams.append(Seam(Edge(base + n, "u=1"), Edge(base + grid[(i + 1, j)], "u=0")))
                if (i, j + 1) in grid:
                    seams.append(Seam(Edge(base + n, "v=1"), Edge(base + grid[(i, j + 1)], "v=0")))
            index[k] = [base + n for n in range(len(bez))]
            patches.extend(S for _, S in bez)
            cells.extend((k, c) for c, _ in bez)
        else:
            index[k] = [len(patches)]
            patches.append(P)
            cells.append((k, (fmpq(0), fmpq(1), fmpq(0), fmpq(1)) if isinstance(P, BezierSurface) else None))
    for s in sset.seams:
        seams.append(Seam(Edge(index[s.a.patch][0], s.a.side), Edge(index[s.b.patch][0], s.b.side), s.reversed))
    return _split_set(patches, seams, cells)


def _split_set(patches: list, seams: list[Seam], cells: list) -> Prepared:
    n = len(patches)
    classes = _Classes(n, seams)
    splits = {classes.find((k, d))[0]: {fmpq(0), fmpq(1)} for k in range(n) for d in (0, 1)}
    cache: dict = {}

    def piece(k: int, u0, u1, v0, v1) -> BezierSurface:
        key = (k, u0, u1, v0, v1)
        if key not in cache:
            cache[key] = patches[k].patch(u0, u1, v0, v1)
        return cache[key]

    todo = [k for k, P in enumerate(patches) if isinstance(P, BezierSurface) and P.rational]
    ratio_before = _max_ratio([patches[k] for k in todo])
    while True:
        count = sum((len(_breaks(splits, classes, k, 0)) - 1) * (len(_breaks(splits, classes, k, 1)) - 1) for k in todo)
        if count > MAX_PIECES:
            raise InputError(
                f"more than {MAX_PIECES} pieces needed to make every weight positive: the weights come too close "
                "to zero (a point at infinity or a base point near the patch)"
            )
        bad = None
        for k in todo:
            ub, vb = _breaks(splits, classes, k, 0), _breaks(splits, classes, k, 1)
            for u0, u1 in zip(ub, ub[1:]):
                for v0, v1 in zip(vb, vb[1:]):
                    P = piece(k, u0, u1, v0, v1)
                    if _bad_count(P):
                        bad = (k, u0, u1, v0, v1, P)
                        break
                if bad:
                    break
            if bad:
                break
        if bad is None:
            break
        k, u0, u1, v0, v1, P = bad
        where = f"patch {k}, piece [{u0}, {u1}] x [{v0}, {v1}]"
        _corner_check(P, where)
        options = []
        for d, (a, b) in enumerate(((u0, u1), (v0, v1))):
            if b - a <= MIN_WIDTH:
                continue
            h0, h1 = P.subdivide(d, "1/2")
            free = classes.find((k, d))[0] == (k, d)
            options.append((_bad_count(h0) + _bad_count(h1), 0 if free else 1, d, (a + b) / 2))
        if not options:
            raise InputError(
                f"{where}: the weight changes sign inside the patch near u = {float(u0):.6g}, v = {float(v0):.6g} "
                "(the surface passes through infinity or has a base point there); it cannot be exported"
            )
        _, _, d, mid = min(options)
        root, par = classes.find((k, d))
        splits[root].add(mid if par == 0 else 1 - mid)
    return _assemble(patches, seams, cells, classes, splits, piece, todo, ratio_before)


def _max_ratio(ps: list) -> float | None:
    """The largest max/min weight ratio over rational patches (None if some weight is <= 0)."""
    r = 1.0
    for P in ps:
        ws = [_float(w) for w in _weights_flat(P)]
        if min(ws) <= 0 < max(ws) or min(ws) == 0:
            return None
        ws = [abs(w) for w in ws]
        r = max(r, max(ws) / min(ws))
    return r


def _assemble(patches, seams, cells, classes, splits, piece, todo, ratio_before) -> Prepared:
    out: list = []
    origin: list = []
    grid: dict = {}  # (k, i, j) -> output index
    factors: dict = {}
    for k, P in enumerate(patches):
        if k not in todo:
            grid[(k, 0, 0)] = len(out)
            out.append(P)
            origin.append((*cells[k], [1, 1]))
            continue
        ub, vb = _breaks(splits, classes, k, 0), _breaks(splits, classes, k, 1)
        for i, (u0, u1) in enumerate(zip(ub, ub[1:])):
            for j, (v0, v1) in enumerate(zip(vb, vb[1:])):
                Q = piece(k, u0, u1, v0, v1)
                if _sign_of(net_weights(Q)[0][0]) < 0:
                    Q = Q.scale_homogeneous(-1)
                grid[(k, i, j)] = len(out)
                out.append(Q)
                src, c = cells[k]
                du, dv = c[1] - c[0], c[3] - c[2]
                origin.append((src, (c[0] + du * u0, c[0] + du * u1, c[2] + dv * v0, c[2] + dv * v1), [1, 1]))
    # Moebius balancing, one class and slot at a time (both sides of a seam get the same reparametrization)
    for d in (0, 1):
        slots: dict = {}
        for k in todo:
            root, par = classes.find((k, d))
            nb = len(_breaks(splits, classes, k, d)) - 1
            for (kk, i, j), m in grid.items():
                if kk != k:
                    continue
                s = i if d == 0 else j
                slot = s if par == 0 else nb - 1 - s
                slots.setdefault((root, slot), []).append((m, par))
        for key, members in slots.items():
            nets = [([[abs(_float(w)) for w in row] for row in net_weights(out[m])], par) for m, par in members]
            c = _best_factor(nets, d)
            if c is None:
                continue
            factors[f"{key[0]}:{key[1]}"] = str(c)
            for m, par in members:
                cc = fmpq(c.numerator, c.denominator) if par == 0 else fmpq(c.denominator, c.numerator)
                out[m] = out[m].moebius(d, [[1, 0], [0, cc]])
                origin[m][2][d] = cc
    out = [_scale_to_unit(P) if isinstance(P, BezierSurface) and P.rational else P for P in out]
    origin = [(a, b, tuple(fmpq(x) for x in c)) for a, b, c in origin]
    new_seams = _carry_seams(seams, grid, classes, splits, todo)
    report = {
        "input_patches": len(patches),
        "pieces": len(out),
        "moebius_factors": len(factors),
        "max_weight_ratio_before": ratio_before,
        "max_weight_ratio": _max_ratio([P for P in out if k_is_rational(P)]),
    }
    return Prepared(out, new_seams, origin, report)


def prepare_curve_for_export(curve: Any, max_degree: int = OCCT_MAX_DEGREE) -> list:
    """Exact pieces of a Bezier curve whose control weights are all > 0 (split at dyadic parameters, negative
    pieces flipped, each Moebius-balanced), in order along the curve; polynomial curves and B-spline curves with
    positive weights pass unchanged. Refused like :func:`prepare_for_export`.

    >>> from symgeom.bezier import BezierCurve
    >>> half = BezierCurve([[1, 1, 0], [0, 0, 1], [1, -1, 0]], rational=True)  # the upper half circle
    >>> [[str(w) for w in c.weights] for c in prepare_curve_for_export(half)]
    [['1', '1/2', '1/2'], ['1/2', '1/2', '1']]
    """
    if curve.degree > max_degree:
        raise InputError(f"degree {curve.degree} exceeds the CAD limit of {max_degree}")
    if getattr(curve, "parameters", ()):
        raise InputError(f"symbolic parameters {curve.parameters} cannot be exported; substitute values")
    if not curve.rational or (isinstance(curve, BSplineCurve) and all(_sign_of(p[0]) > 0 for p in curve.points)):
        return [curve]
    if isinstance(curve, BSplineCurve):
        return [q for _a, _b, P in curve.bezier_pieces() for q in prepare_curve_for_export(P, max_degree)]
    out, todo = [], [(fmpq(0), fmpq(1), curve)]
    while todo:
        a, b, C = todo.pop()
        s = [_sign_of(p[0]) for p in C.points]
        if all(x == s[0] for x in s) and s[0] != 0:
            C = C.scale_homogeneous(-1) if s[0] < 0 else C
            ws = [abs(_float(p[0])) for p in C.points]
            c = _best_factor([([[w] for w in ws], 0)], 0)
            out.append((a, C.moebius([[1, 0], [0, fmpq(c.numerator, c.denominator)]]) if c else C))
            continue
        if C.points[0][0] == 0 or C.points[-1][0] == 0:
            what = "a base point (0/0)" if all(x == 0 for x in C.points[0]) else "a point at infinity"
            raise InputError(f"the weight vanishes at the end of the piece [{a}, {b}]: {what}")
        if b - a <= MIN_WIDTH or len(out) + len(todo) > MAX_PIECES:
            raise InputError(f"the weight changes sign near t = {float(a):.6g}: the curve passes through infinity")
        m = (a + b) / 2
        L, R = C.subdivide("1/2")
        todo += [(m, b, R), (a, m, L)]
    return [C for _, C in sorted(out, key=lambda x: x[0])]


def k_is_rational(P: Any) -> bool:
    return bool(getattr(P, "rational", False))


def _carry_seams(seams, grid, classes, splits, todo) -> list[Seam]:
    """The input seams on the pieces (edge slot by slot), and the inner seams between neighbouring pieces."""
    out: list[Seam] = []

    def nb(k: int, d: int) -> int:
        return len(_breaks(splits, classes, k, d)) - 1 if k in todo else 1

    for k in {kk for kk, _, _ in grid}:
        nu, nv = nb(k, 0), nb(k, 1)
        for i in range(nu):
            for j in range(nv):
                if i + 1 < nu:
                    out.append(Seam(Edge(grid[(k, i, j)], "u=1"), Edge(grid[(k, i + 1, j)], "u=0")))
                if j + 1 < nv:
                    out.append(Seam(Edge(grid[(k, i, j)], "v=1"), Edge(grid[(k, i, j + 1)], "v=0")))

    def pieces_along(e: Edge) -> list[int]:
        k = e.patch
        nu, nv = nb(k, 0), nb(k, 1)
        if e.side[0] == "u":
            i = 0 if e.side == "u=0" else nu - 1
            return [grid[(k, i, j)] for j in range(nv)]
        j = 0 if e.side == "v=0" else nv - 1
        return [grid[(k, i, j)] for i in range(nu)]

    for s in seams:
        pa, pb = pieces_along(s.a), pieces_along(s.b)
        if len(pa) != len(pb):
            raise InputError("internal: the two sides of a seam were split differently")
        if s.reversed:
            pb = pb[::-1]
        for x, y in zip(pa, pb):
            out.append(Seam(Edge(x, s.a.side), Edge(y, s.b.side), s.reversed))
    return out


__all__ = [
    "OCCT_MAX_DEGREE",
    "SIDES",
    "Edge",
    "Prepared",
    "Seam",
    "SurfaceSet",
    "as_surface_set",
    "boundary_curve",
    "net_cartesian",
    "net_weights",
    "prepare_curve_for_export",
    "prepare_for_export",
    "same_curve",
]
