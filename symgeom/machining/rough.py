"""Rough cutting by slicing (Elber 1992, sec. 5.2.3): z-level pocketing with a flat end mill, never closer to the
part than the stock to leave.

The part is the solid under the surface over its xy footprint: every point (x, y, h) with h <= q_z for some
surface point q with q_xy = (x, y). The rough tool is modelled as a **flat end mill** of radius R whose body is
the half-infinite cylinder {|p_xy - c| <= R, p_z >= z} over the tool tip (the centre c of its flat bottom at the
level z; the shank is taken as the same cylinder, so vertical plunges and retracts over a loop point are covered
too). Its distance from the part is ``min_q sqrt(max(0, |q_xy - c| - R)^2 + max(0, z - q_z)^2)``, and it must
stay >= ``stock_to_leave`` (s). So the forbidden centre region of level z is the union over the surface points q
with q_z > z - s of the discs of radius ``R + sqrt(s^2 - max(0, z - q_z)^2)`` about q_xy.

Method (the part section buffered, not a slice of the ch. 3 offset surface: the ball offset is the wrong tool
shape for a flat mill, it self-intersects in concave regions (needs Alg 3.3 trimming), while the planar
Minkowski sum of a section is exactly the forbidden region of a cylinder, and shapely buffers and unions of
sections are robust):

1. Each Bezier patch is triangulated on a uniform parameter grid. For a polynomial patch of degree (m, n) the
   distance of the surface from the triangle mesh is at most ``e = (A du^2 + 2 B du dv + C dv^2) / 2`` with
   A = m(m-1) max |Delta^2_u P|, B = m n max |Delta_u Delta_v P|, C = n(n-1) max |Delta^2_v P| (second
   derivative bounds from the control net, convex hull property; linear interpolation error via Taylor's
   formula); the grid is chosen so that e <= ``mesh_tolerance``. Rational patches get a sampled estimate
   (twice the largest midpoint deviation; ``RoughPlan.mesh_error_certified`` is then False).
2. For each level z the forbidden region is bounded from outside by the union over bands 0 <= t_{j+1} < t_j <= s
   (t_j = s cos(pi j / (2 BANDS)), j = 0 .. BANDS) of the mesh section ``{mesh z >= z - t_j - e}`` (projected
   triangles clipped by the plane, unioned) buffered by ``R + sqrt(s^2 - t_{j+1}^2) + e + 10^-decimals``;
   buffers are circumscribed polygons (distance divided by cos(pi / (4 quad_segs))), the last term absorbs the
   rounding of the output to ``decimals``.
3. The allowed centres are the stock rectangle grown by R minus the forbidden region; the pocket is
   contour-parallel: the boundaries of its inward offsets by k * stepover, k = 0, 1, ... With
   stepover <= R every allowed centre is within R of a loop, so the level clears all the stock the tool can
   reach there (``RoughLevel.left_area`` measures what is left). Loops that stay a full R outside the stock are
   dropped (air cuts).
4. Loops are cut **inside-out** (the children of a region, i.e. its deeper offsets, before the region's own
   rings): exterior rings counterclockwise, rings around islands clockwise (climb milling with M3). A loop
   starts at the point nearest the end of the previous loop; ``RoughLevel.links[i]`` is True when the straight
   move at the level from the previous loop's end to loop i's start stays in the allowed region and is at most
   R long (so the centre moves inside the area the previous loop has just cleared: no dragging through uncut
   stock); otherwise the G-code retracts between the loops (``RoughPlan.retract_between_loops``). With
   stepover <= R the step from a deeper offset to the next ring out is such a link.
5. Levels run from the stock top down by ``step_down`` (the last clamped to the stock bottom) and stop at the
   lowest level that still has stock to cut. Coordinates are rounded to ``decimals`` (z upwards) before the
   check, so the G-code prints exactly the checked numbers.
6. Check: every loop and link segment is measured against a surface sampling finer than the mesh (the tool
   body as above); ``RoughPlan.min_clearance`` is the sampled minimum (capped at s + R/4: farther points do not
   matter) and the plan is refused (RuntimeError, a bug) if it is below s - ``CLEARANCE_TOLERANCE``.

Numbers are floats (numeric output, not an exact result); shapely (optional extra ``cam``) does the 2-D work.

>>> from symgeom.io import loads
>>> S = loads('{"type": "bezier-surface", "degree": [1, 1], "points": '
...           '[[["0", "0", "0"], ["0", "4", "1"]], [["4", "0", "0"], ["4", "4", "1"]]]}')
>>> plan = rough_plan(S, step_down="1/2", tool_radius=1, stock_to_leave="1/4", stock="-1,-1,0,5,5,2")
>>> [level.z for level in plan.levels]
[1.5, 1.0, 0.5, 0.0]
>>> plan.min_clearance >= 0.25 - CLEARANCE_TOLERANCE
True
>>> parse_stock("-1, -1, 0, 5, 5, 2")
(-1.0, -1.0, 0.0, 5.0, 5.0, 2.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgeom.errors import InputError

MAX_LEVELS = 500
"""Most z levels a plan may have (``--rough-step`` too small for the stock height is refused)."""
MAX_LOOPS = 10000
"""Most pocket loops over all levels (``--stepover`` too small for the stock is refused)."""
MAX_TRIANGLES = 120000
"""Mesh budget over all patches (the mesh error grows, conservatively, when it binds)."""
MAX_SAMPLES = 25000
"""Surface samples of the clearance check."""
QUAD_SEGS = 16
"""Segments per quarter circle of the shapely buffers."""
BANDS = 4
"""Height bands of the stock-to-leave refinement (step 2 of the module docstring)."""
CLEARANCE_TOLERANCE = 1e-9
"""Float slack of the clearance check, relative to the model size (1 + largest |coordinate|)."""
_CIRCUMSCRIBE = 1.0 / math.cos(math.pi / (4 * QUAD_SEGS))
_OPTIONS = {
    "step_down": "--rough-step",
    "tool_radius": "--rough-tool-radius",
    "stock_to_leave": "--stock-to-leave",
    "stepover": "--stepover",
    "stock": "--stock",
}


@dataclass(frozen=True)
class RoughLevel:
    """One z level: the tool-tip height z (the flat bottom of the end mill) and its closed tool-centre loops in
    cutting order (inside-out, see the module docstring; each loop's last point repeats its first).
    ``links[i]`` (i >= 1): the straight move at z from the end of loop i-1 to the start of loop i is safe and
    at most the tool radius long (inside the area loop i-1 has cleared), cut it instead of retracting
    (``links[0]`` is False: a level starts with a plunge).
    ``cut_area``: the stock area (at this level) the tool sweeps; ``left_area``: the measured area of stock the
    tool could reach here but the loops miss (after removing slivers thinner than ``RoughPlan.sliver``)."""

    z: float
    loops: list[list[tuple[float, float]]]
    links: list[bool] = field(default_factory=list)
    cut_area: float = 0.0
    left_area: float = 0.0


@dataclass(frozen=True)
class RoughPlan:
    """The rough-cutting levels (top down) of :func:`rough_plan` and what they were built and checked with.

    ``tool`` is "flat" (flat end mill, z = tool tip = flat bottom). ``min_clearance``: the sampled minimum
    distance of the tool body from the part over every loop and link move (capped at stock_to_leave +
    tool_radius / 4), >= stock_to_leave - ``CLEARANCE_TOLERANCE`` * (1 + size). ``mesh_error``: the bound (or, when
    ``mesh_error_certified`` is False, the estimate) of the surface's distance from the mesh that was sliced.
    ``retract_between_loops``: lift to the safe height between loops i-1 and i of a level unless
    ``links[i]``."""

    levels: list[RoughLevel]
    tool_radius: float
    stock_to_leave: float
    stock: tuple[float, float, float, float, float, float]
    min_clearance: float
    step_down: float = 0.0
    stepover: float = 0.0
    tool: str = "flat"
    order: str = "inside-out"
    retract_between_loops: bool = True
    mesh_error: float = 0.0
    mesh_error_certified: bool = True
    triangles: int = 0
    clearance_samples: int = 0
    sliver: float = 0.0
    decimals: int = 4

    @property
    def loop_count(self) -> int:
        return sum(len(level.loops) for level in self.levels)

    def to_dict(self, loops: bool = True) -> dict[str, Any]:
        """A JSON-ready report (floats; with ``loops=False`` only the per-level counts and areas)."""
        out: dict[str, Any] = {
            "tool": self.tool,
            "tool_radius": self.tool_radius,
            "stock_to_leave": self.stock_to_leave,
            "stock": list(self.stock),
            "step_down": self.step_down,
            "stepover": self.stepover,
            "order": self.order,
            "retract_between_loops": self.retract_between_loops,
            "min_clearance": self.min_clearance,
            "mesh_error": self.mesh_error,
            "mesh_error_certified": self.mesh_error_certified,
            "triangles": self.triangles,
            "clearance_samples": self.clearance_samples,
            "loops": self.loop_count,
            "cutting_length": self.cutting_length,
            "levels": [],
        }
        for level in self.levels:
            entry: dict[str, Any] = {
                "z": level.z,
                "loops": len(level.loops),
                "cut_area": level.cut_area,
                "left_area": level.left_area,
            }
            if loops:
                entry["paths"] = [[list(p) for p in loop] for loop in level.loops]
                entry["links"] = list(level.links)
            out["levels"].append(entry)
        return out

    @property
    def cutting_length(self) -> float:
        """Length of the loops and links at the levels (no plunges, retracts or rapids)."""
        total = 0.0
        for level in self.levels:
            for i, loop in enumerate(level.loops):
                a = np.asarray(loop)
                total += float(np.hypot(*np.diff(a, axis=0).T).sum())
                if i and level.links[i]:
                    total += math.dist(level.loops[i - 1][-1], loop[0])
        return total


def _shapely():
    try:
        import shapely
    except ImportError as exc:  # pragma: no cover - the extra is installed in the development venv
        raise InputError("rough cutting needs the optional extra: pip install 'symgeom[cam]'") from exc
    return shapely


def _real(value: Any, option: str) -> float:
    """A finite real number (int, float, fmpq, Fraction or an exact decimal/fraction string) as a float."""
    from symgeom.exact.coerce import to_rational

    if isinstance(value, bool) or value is None:
        raise InputError(f"{option}: expected a number, got {value!r}")
    try:
        x = float(to_rational(value, option)) if isinstance(value, str) else float(value)
    except (TypeError, ValueError, OverflowError) as exc:
        if isinstance(exc, InputError):
            raise
        raise InputError(f"{option}: expected a number, got {value!r:.40}") from None
    if not math.isfinite(x):
        raise InputError(f"{option}: must be a finite number, got {value!r:.40}")
    return x


def parse_stock(text: Any, option: str = "--stock") -> tuple[float, float, float, float, float, float]:
    """The stock box ``"x0,y0,z0,x1,y1,z1"`` (six exact numbers such as ``-1``, ``0.5`` or ``7/2``, separated by
    commas, spaces allowed; x0 < x1, y0 < y1, z0 < z1) as six floats.

    >>> parse_stock("0,0,-1/2,40,30,12")
    (0.0, 0.0, -0.5, 40.0, 30.0, 12.0)
    """
    if isinstance(text, str):
        items = [s.strip() for s in text.split(",")]
        if len(items) != 6 or not all(items):
            raise InputError(f"{option}: expected six numbers x0,y0,z0,x1,y1,z1, got {text!r:.60}")
    else:
        try:
            items = list(text)
        except TypeError:
            raise InputError(f"{option}: expected six numbers x0,y0,z0,x1,y1,z1, got {text!r:.60}") from None
        if len(items) != 6:
            raise InputError(f"{option}: expected six numbers x0,y0,z0,x1,y1,z1, got {len(items)}")
    box = tuple(_real(x, option) for x in items)
    for axis, lo, hi in zip("xyz", box[:3], box[3:], strict=True):
        if not lo < hi:
            raise InputError(f"{option}: needs {axis}0 < {axis}1, got {axis}0 = {lo:g}, {axis}1 = {hi:g}")
    return box  # type: ignore[return-value]


# --- the mesh ---------------------------------------------------------------------------------------------


@dataclass
class _Mesh:
    triangles: np.ndarray  # (T, 3, 3)
    samples: np.ndarray  # (N, 3) surface points for the check (finer than the mesh)
    error: float
    certified: bool


def _patches(surface: Any) -> list[tuple[np.ndarray, bool]]:
    from symgeom.analysis.offset_surface import as_bspline_surface

    S = as_bspline_surface(surface)
    if S.ncoords - (1 if S.rational else 0) != 3:
        raise InputError("rough cutting needs a surface in 3-space")
    out = []
    for _dom, P in S.bezier_patches():
        net = np.asarray(P.float_control_net(), dtype=float)
        if S.rational and not (net[..., 0] > 0).all():
            raise InputError("rough cutting a rational surface needs positive weights")
        out.append((net, bool(S.rational)))
    return out


def _grid(net: np.ndarray, rational: bool, nu: int, nv: int) -> np.ndarray:
    from symgeom.bezier.floateval import evaluate_grid

    return evaluate_grid(net, rational, [np.linspace(0.0, 1.0, nu + 1), np.linspace(0.0, 1.0, nv + 1)])


def _second_bounds(net: np.ndarray) -> tuple[float, float, float]:
    m, n = net.shape[0] - 1, net.shape[1] - 1
    A = B = C = 0.0
    if m >= 2:
        A = m * (m - 1) * float(np.linalg.norm(np.diff(net, 2, axis=0), axis=-1).max())
    if m >= 1 and n >= 1:
        B = m * n * float(np.linalg.norm(np.diff(np.diff(net, axis=0), axis=1), axis=-1).max())
    if n >= 2:
        C = n * (n - 1) * float(np.linalg.norm(np.diff(net, 2, axis=1), axis=-1).max())
    return A, B, C


def _triangles(X: np.ndarray) -> np.ndarray:
    a, b, c, d = X[:-1, :-1], X[1:, :-1], X[1:, 1:], X[:-1, 1:]
    t1 = np.stack([a, b, c], axis=-2).reshape(-1, 3, 3)
    t2 = np.stack([a, c, d], axis=-2).reshape(-1, 3, 3)
    return np.concatenate([t1, t2])


def _midpoint_deviation(net: np.ndarray, nu: int, nv: int) -> float:
    """Largest distance between the surface and the mesh at cell-edge midpoints and diagonal midpoints."""
    from symgeom.bezier.floateval import evaluate_grid

    fine = evaluate_grid(net, True, [np.linspace(0.0, 1.0, 2 * nu + 1), np.linspace(0.0, 1.0, 2 * nv + 1)])
    X = fine[::2, ::2]
    dev = [
        np.linalg.norm(fine[1::2, ::2] - (X[:-1] + X[1:]) / 2, axis=-1).max(),
        np.linalg.norm(fine[::2, 1::2] - (X[:, :-1] + X[:, 1:]) / 2, axis=-1).max(),
        np.linalg.norm(fine[1::2, 1::2] - (X[:-1, :-1] + X[1:, 1:]) / 2, axis=-1).max(),
    ]
    return float(max(dev))


def _mesh(surface: Any, tolerance: float) -> _Mesh:
    patches = _patches(surface)
    budget = max(2, int(math.sqrt(MAX_TRIANGLES / (2 * len(patches)))))
    sample_side = max(3, int(math.sqrt(MAX_SAMPLES / len(patches))) - 1)
    tris, samples, error, certified = [], [], 0.0, True
    for net, rational in patches:
        if rational:
            nu = nv = 4
            while True:
                est = 2.0 * _midpoint_deviation(net, nu, nv)
                if est <= tolerance or nu >= budget:
                    break
                nu = nv = min(budget, 2 * nu)
            e, certified = est, False
        else:
            A, B, C = _second_bounds(net)
            nu = min(budget, max(1, math.ceil(math.sqrt((A + B) / tolerance))))
            nv = min(budget, max(1, math.ceil(math.sqrt((B + C) / tolerance))))
            du, dv = 1.0 / nu, 1.0 / nv
            e = 0.5 * (A * du * du + 2 * B * du * dv + C * dv * dv)
        X = _grid(net, rational, nu, nv)
        tris.append(_triangles(X))
        side = max(sample_side, 2 * max(nu, nv) + 1)
        side = min(side, 2 * budget + 1)
        samples.append(_grid(net, rational, side, side).reshape(-1, 3))
        samples.append(X.reshape(-1, 3))
        error = max(error, e)
    T = np.concatenate(tris)
    if not np.isfinite(T).all():
        raise InputError("the surface has points at infinity (a zero weight): rough cutting needs a bounded surface")
    scale = 1.0 + float(np.abs(T).max())
    return _Mesh(T, np.concatenate(samples), error + 1e-12 * scale, certified)


# --- sections and the forbidden region ----------------------------------------------------------------------


class _Sections:
    """Mesh sections {mesh z >= w} projected to xy: the union of the triangles above w (built on the cached
    union of a higher height) and of the straddling triangles clipped by the plane."""

    def __init__(self, triangles: np.ndarray):
        shapely = _shapely()
        self.shapely = shapely
        self.T = triangles
        self.zmin = triangles[:, :, 2].min(axis=1)
        self.zmax = triangles[:, :, 2].max(axis=1)
        order = np.argsort(-self.zmin)
        self.order = order
        self.sorted_zmin = self.zmin[order]
        self.full: dict[int, Any] = {0: shapely.Polygon()}  # the union of the first k triangles (in order)
        self.cache: dict[float, Any] = {}

    def _hulls(self, pts: np.ndarray) -> Any:
        return self.shapely.convex_hull(self.shapely.multipoints(pts))

    def section(self, w: float) -> Any:
        if w in self.cache:
            return self.cache[w]
        shapely = self.shapely
        upto = int(np.searchsorted(-self.sorted_zmin, -w, side="right"))  # the triangles with zmin >= w
        if upto not in self.full:
            # extend the union of the largest cached prefix of the triangles (sorted by decreasing zmin)
            start = max(k for k in self.full if k <= upto)
            new = self.T[self.order[start:upto]][:, :, :2]
            self.full[upto] = shapely.union_all(np.concatenate([[self.full[start]], self._hulls(new)]))
        full = self.full[upto]
        # triangles straddling the plane: clip to z >= w (a convex piece; its projection is a convex hull)
        straddle = (self.zmax >= w) & (self.zmin < w)
        geoms = [full]
        if straddle.any():
            T = self.T[straddle]
            pts = []
            for i, j in ((0, 1), (1, 2), (2, 0)):
                a, b = T[:, i], T[:, j]
                za, zb = a[:, 2] - w, b[:, 2] - w
                cross = (za < 0) != (zb < 0)
                denom = np.where(cross, za - zb, 1.0)
                t = np.where(cross, za / denom, 0.0)
                p = a[:, :2] + t[:, None] * (b[:, :2] - a[:, :2])
                keep_a = za >= 0
                top = T[np.arange(len(T)), T[:, :, 2].argmax(axis=1), :2]
                pts.append(np.where(keep_a[:, None], a[:, :2], top))
                pts.append(np.where(cross[:, None], p, top))
            geoms.extend(self._hulls(np.stack(pts, axis=1)))
        sec = shapely.union_all(np.asarray(geoms, dtype=object))
        self.cache[w] = sec
        return sec


def _forbidden(sections: _Sections, z: float, radius: float, leave: float, error: float, rounding: float) -> Any:
    """A polygon containing every tool-tip centre at level z whose flat end mill comes closer than ``leave``
    to the part (step 2 of the module docstring)."""
    shapely = sections.shapely
    if leave > 0:
        # t_j = s cos(theta_j), theta_j = (pi / 2) j / BANDS: the radius bound R + s sin(theta_{j+1}) of band j
        # exceeds the true radii in the band by at most s pi / (2 BANDS)
        t = [leave * math.cos(0.5 * math.pi * j / BANDS) for j in range(BANDS)] + [0.0]
        bands = [(z - t[j] - error, radius + math.sqrt(max(0.0, leave * leave - t[j + 1] ** 2))) for j in range(BANDS)]
    else:
        bands = [(z - error, radius)]
    parts = []
    for w, rho in bands:
        sec = sections.section(w)
        if not sec.is_empty:
            parts.append(sec.buffer((rho + error + rounding) * _CIRCUMSCRIBE, quad_segs=QUAD_SEGS))
    if not parts:
        return shapely.Polygon()
    return shapely.union_all(parts)


# --- pocketing ----------------------------------------------------------------------------------------------


def _components(geom: Any) -> list[Any]:
    if geom.is_empty:
        return []
    if geom.geom_type == "Polygon":
        return [geom]
    return [g for g in getattr(geom, "geoms", []) if g.geom_type == "Polygon" and not g.is_empty]


@dataclass
class _Node:
    polygon: Any
    children: list[_Node] = field(default_factory=list)


def _offset_tree(region: Any, stepover: float, loop_budget: int) -> tuple[list[_Node], int]:
    """Components of the inward offsets region - k stepover (k = 0, 1, ...) as a containment forest."""
    shapely = _shapely()
    roots = [_Node(p) for p in _components(region)]
    frontier, count, k = list(roots), sum(1 + len(p.interiors) for p in _components(region)), 1
    while frontier:
        eroded = region.buffer(-k * stepover, quad_segs=QUAD_SEGS)
        comps = _components(eroded)
        if not comps:
            break
        nxt = []
        for c in comps:
            count += 1 + len(c.interiors)
            if count > loop_budget:
                raise InputError(
                    f"--stepover: {stepover:g} needs more than {MAX_LOOPS} pocket loops in all; use a larger "
                    "stepover or tool, or a smaller stock"
                )
            probe = c.representative_point()
            parent = next((f for f in frontier if shapely.covers(f.polygon, probe)), None)
            if parent is None:  # rounding at the boundary: the nearest component of the previous offset
                parent = min(frontier, key=lambda f: f.polygon.distance(probe))
            node = _Node(c)
            parent.children.append(node)
            nxt.append(node)
        frontier, k = nxt, k + 1
    return roots, count


def _rings(node: _Node) -> list[np.ndarray]:
    from shapely.geometry.polygon import orient

    poly = orient(node.polygon, 1.0)  # exterior counterclockwise, interiors clockwise
    return [np.asarray(r.coords)[:, :2] for r in poly.interiors] + [np.asarray(poly.exterior.coords)[:, :2]]


def _postorder(nodes: list[_Node], start: np.ndarray) -> list[np.ndarray]:
    """Rings inside-out: each node's subtree (nearest child first) before its own rings (iterative: the offset
    depth may exceed Python's recursion limit)."""
    out: list[np.ndarray] = []
    here = start
    stack: list[tuple[_Node | None, list[_Node]]] = [(None, list(nodes))]
    while stack:
        node, todo = stack[-1]
        if todo:
            probe = _point(here)
            child = min(todo, key=lambda c: c.polygon.distance(probe))
            todo.remove(child)
            stack.append((child, list(child.children)))
            continue
        stack.pop()
        if node is not None:
            for ring in _rings(node):
                out.append(ring)
                here = ring[-1]
    return out


def _point(p: np.ndarray) -> Any:
    return _shapely().Point(float(p[0]), float(p[1]))


def _start_at(ring: np.ndarray, p: np.ndarray) -> np.ndarray:
    """The closed ring re-started at its point nearest p (inserted on the nearest segment)."""
    a, b = ring[:-1], ring[1:]
    d = b - a
    L2 = np.einsum("ij,ij->i", d, d)
    t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.where(L2 > 0, L2, 1.0), 0.0, 1.0)
    q = a + t[:, None] * d
    i = int(np.argmin(np.hypot(*(q - p).T)))
    pts = np.concatenate([[q[i]], ring[i + 1 : -1], ring[: i + 1], [q[i]]])
    return pts


def _round_loop(ring: np.ndarray, decimals: int) -> list[tuple[float, float]]:
    r = np.round(ring, decimals)
    keep = np.ones(len(r), dtype=bool)
    keep[1:] = np.any(r[1:] != r[:-1], axis=1)
    r = r[keep]
    if len(r) < 2 or tuple(r[0]) != tuple(r[-1]):
        r = np.concatenate([r, r[:1]])
    return [(float(x), float(y)) for x, y in r]


def _pocket(
    allowed: Any, stock_rect: Any, radius: float, stepover: float, decimals: int, start: np.ndarray, budget: int
) -> tuple[list[list[tuple[float, float]]], list[bool], int]:
    shapely = _shapely()
    roots, count = _offset_tree(allowed, stepover, budget)
    rings = _postorder(roots, start)
    safe = allowed.buffer(0.5 * 10.0**-decimals, quad_segs=QUAD_SEGS)
    loops: list[list[tuple[float, float]]] = []
    links: list[bool] = []
    for ring in rings:
        if shapely.distance(shapely.LineString(ring), stock_rect) >= radius * (1 - 1e-9):
            continue  # an air cut: the tool does not touch the stock
        if loops:
            prev = np.asarray(loops[-1][-1])
            ring = _start_at(ring, prev)
        loop = _round_loop(ring, decimals)
        link = False
        if loops:
            a, b = loops[-1][-1], loop[0]
            seg = shapely.LineString([a, b]) if a != b else shapely.Point(a)
            link = bool(math.dist(a, b) <= radius and shapely.covers(safe, seg))
        loops.append(loop)
        links.append(link)
    return loops, links, count


# --- clearance ----------------------------------------------------------------------------------------------


def level_segments(level: RoughLevel) -> np.ndarray:
    """The tool-centre segments a level cuts, shape (n, 2, 2): the edges of every loop and the links at the cutting
    feed between loops (``links[i]``)."""
    segs = []
    for i, loop in enumerate(level.loops):
        a = np.asarray(loop)
        segs.append(np.stack([a[:-1], a[1:]], axis=1))
        if i and level.links[i]:
            segs.append(np.asarray([[level.loops[i - 1][-1], loop[0]]]))
    return np.concatenate(segs) if segs else np.zeros((0, 2, 2))


def tool_clearance(samples: np.ndarray, z: float, segments: np.ndarray, radius: float, cap: float) -> float:
    """Smallest distance from the surface sample points (N, 3) (the part is the solid under them) to the flat
    end mill of radius ``radius`` swept along the segments (M, 2, 2) at tool-tip height z, capped at ``cap``
    (points lower than z - cap are not looked at).

    >>> import numpy as np
    >>> tool_clearance(np.array([[3.0, 0.0, 0.0]]), 1.0, np.array([[[0.0, 0.0], [0.0, 1.0]]]), 1.0, 10.0)
    2.23606797749979
    """
    shapely = _shapely()
    near = samples[samples[:, 2] > z - cap]
    if len(near) == 0 or len(segments) == 0:
        return cap
    segments = _split_segments(segments, radius)
    tree = shapely.STRtree(shapely.linestrings(segments))
    (i, _j), h = tree.query_nearest(
        shapely.points(near[:, :2]), max_distance=radius + cap, return_distance=True, all_matches=False
    )
    if len(h) == 0:
        return cap
    horizontal = np.maximum(0.0, h - radius)
    vertical = np.maximum(0.0, z - near[i, 2])
    return float(min(cap, np.hypot(horizontal, vertical).min()))


def _split_segments(segments: np.ndarray, length: float) -> np.ndarray:
    """The segments cut into pieces no longer than ``length`` (tight boxes for the nearest-segment search)."""
    lengths = np.hypot(*(segments[:, 1] - segments[:, 0]).T)
    pieces = np.maximum(1, np.ceil(lengths / length)).astype(int)
    if (pieces == 1).all():
        return segments
    rows = np.repeat(np.arange(len(segments)), pieces)
    first = np.cumsum(pieces) - pieces
    k = np.arange(len(rows)) - np.repeat(first, pieces)
    t0 = (k / pieces[rows])[:, None]
    t1 = ((k + 1) / pieces[rows])[:, None]
    a, b = segments[rows, 0], segments[rows, 1]
    return np.stack([a + t0 * (b - a), a + t1 * (b - a)], axis=1)


# --- the plan -----------------------------------------------------------------------------------------------


def _check_counts(box: tuple[float, ...], dz: float, R: float, delta: float) -> int:
    """The number of levels of the stock box, refused above :data:`MAX_LEVELS`; a stepover that needs more
    than :data:`MAX_LOOPS` loops for one level of the box is refused too."""
    x0, y0, z0, x1, y1, z1 = box
    nlevels = math.ceil((z1 - z0) / dz - 1e-9)
    if nlevels > MAX_LEVELS:
        raise InputError(
            f"--rough-step: {dz:g} gives {nlevels} levels over the stock height {z1 - z0:g}; at most {MAX_LEVELS}"
        )
    rings_per_region = (max(x1 - x0, y1 - y0) + 2 * R) / (2 * delta) + 2
    if rings_per_region > MAX_LOOPS:
        raise InputError(
            f"--stepover: {delta:g} needs about {rings_per_region:.0f} loops per level over a stock of "
            f"{x1 - x0:g} x {y1 - y0:g}; at most {MAX_LOOPS} loops in all"
        )
    return nlevels


def rough_plan(
    surface: Any,
    *,
    step_down: Any,
    tool_radius: Any,
    stock_to_leave: Any = 0,
    stepover: Any = None,
    stock: Any = None,
    margin: Any = None,
    mesh_tolerance: Any = None,
    decimals: int = 4,
) -> RoughPlan:
    """Rough-cutting levels of a Bezier or B-spline surface for a flat end mill (see the module docstring).

    ``step_down`` (``--rough-step``) > 0: the distance between levels; ``tool_radius`` (``--rough-tool-radius``)
    > 0; ``stock_to_leave`` (``--stock-to-leave``) >= 0; ``stepover`` (``--stepover``) in (0, tool_radius],
    default 3/4 of the radius; ``stock`` (``--stock``): a box ``"x0,y0,z0,x1,y1,z1"`` (or six numbers)
    containing the surface, default the surface's bounding box grown by ``margin`` (default the tool radius) in
    x, y and at the top (its bottom is the lowest surface point). ``mesh_tolerance``: the surface-to-mesh error
    aimed at, default tool_radius / 100. Mistakes raise :class:`~symgeom.errors.InputError`
    naming the option."""
    shapely = _shapely()
    dz = _real(step_down, _OPTIONS["step_down"])
    if dz <= 0:
        raise InputError(f"--rough-step: must be positive, got {step_down}")
    R = _real(tool_radius, _OPTIONS["tool_radius"])
    if R <= 0:
        raise InputError(f"--rough-tool-radius: must be positive, got {tool_radius}")
    s = _real(stock_to_leave, _OPTIONS["stock_to_leave"])
    if s < 0:
        raise InputError(f"--stock-to-leave: must be zero or positive, got {stock_to_leave}")
    delta = 0.75 * R if stepover is None else _real(stepover, _OPTIONS["stepover"])
    if not 0 < delta <= R:
        raise InputError(
            f"--stepover: must be positive and at most the rough tool radius {R:g} (so that the loops leave no "
            f"stock between them), got {stepover}"
        )
    if not isinstance(decimals, int) or not 0 <= decimals <= 9:
        raise InputError(f"decimals: expected a whole number from 0 to 9, got {decimals!r}")
    quantum = 10.0**-decimals
    if dz < quantum:
        raise InputError(f"--rough-step: must be at least {quantum:g} (the output resolution), got {step_down}")
    tol = R / 100 if mesh_tolerance is None else _real(mesh_tolerance, "mesh_tolerance")
    if tol <= 0:
        raise InputError(f"mesh_tolerance: must be positive, got {mesh_tolerance}")

    given = None if stock is None else parse_stock(stock, _OPTIONS["stock"])
    if given is not None:
        _check_counts(given, dz, R, delta)
    mesh = _mesh(surface, tol)
    pts = mesh.samples
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    size = 1.0 + float(np.abs(pts).max())
    if stock is None:
        mg = R if margin is None else _real(margin, "margin")
        if mg < 0:
            raise InputError(f"margin: must be zero or positive, got {margin}")
        low = [math.floor(round(x / quantum, 6)) * quantum for x in (lo[0] - mg, lo[1] - mg, lo[2])]
        high = [math.ceil(round(x / quantum, 6)) * quantum for x in (hi[0] + mg, hi[1] + mg, hi[2] + mg)]
        box = tuple(round(float(x), decimals) for x in (*low, *high))
        for axis, a, b in zip("xyz", box[:3], box[3:], strict=True):
            if not a < b:
                raise InputError(
                    f"--stock: the surface's bounding box has no extent in {axis} and margin is {mg:g}: give --stock"
                )
    else:
        box = given
        slack = 1e-9 * size
        outside = (pts < np.asarray(box[:3]) - slack) | (pts > np.asarray(box[3:]) + slack)
        if outside.any():
            p = pts[np.nonzero(outside.any(axis=1))[0][0]]
            raise InputError(
                f"--stock: the box {','.join(f'{x:g}' for x in box)} does not contain the surface (the surface "
                f"point ({p[0]:g}, {p[1]:g}, {p[2]:g}) is outside)"
            )
    nlevels = _check_counts(box, dz, R, delta)
    x0, y0, z0, x1, y1, z1 = box

    stock_rect = shapely.box(x0, y0, x1, y1)
    work = shapely.box(x0 - R, y0 - R, x1 + R, y1 + R)
    sections = _Sections(mesh.triangles)
    sliver = 0.01 * R
    cap = s + R / 4
    levels: list[RoughLevel] = []
    budget = MAX_LOOPS
    min_clear = cap
    here = np.array([x0, y0])
    samples = mesh.samples
    for k in range(1, nlevels + 1):
        z = max(z0, z1 - k * dz)
        z = math.ceil(round(z / quantum, 6)) * quantum if decimals else math.ceil(z)
        z = round(z, decimals)
        if levels and z >= levels[-1].z:
            continue
        forbidden = _forbidden(sections, z, R, s, mesh.error, quantum)
        allowed = work.difference(forbidden)
        reach = allowed.buffer(R, quad_segs=QUAD_SEGS).intersection(stock_rect)
        if reach.area <= 1e-12 * (size * size):
            break  # no stock the tool can reach here, nor lower (the allowed region only shrinks downwards)
        loops, links, count = _pocket(allowed, stock_rect, R, delta, decimals, here, budget)
        budget -= count
        if not loops:
            break
        lines = shapely.MultiLineString(loops)
        swept = lines.buffer(R, quad_segs=QUAD_SEGS)
        for i in range(1, len(loops)):
            if links[i]:
                swept = swept.union(shapely.LineString([loops[i - 1][-1], loops[i][0]]).buffer(R, quad_segs=QUAD_SEGS))
        left = reach.difference(swept).buffer(-sliver, quad_segs=QUAD_SEGS)
        level = RoughLevel(
            z=z,
            loops=loops,
            links=links,
            cut_area=float(swept.intersection(stock_rect).area),
            left_area=float(left.area),
        )
        min_clear = min(min_clear, tool_clearance(samples, z, level_segments(level), R, cap))
        levels.append(level)
        here = np.asarray(loops[-1][-1])
    if min_clear < s - CLEARANCE_TOLERANCE * size:
        raise RuntimeError(f"rough_plan: the sampled clearance {min_clear!r} is below the stock to leave {s!r}")
    return RoughPlan(
        levels=levels,
        tool_radius=R,
        stock_to_leave=s,
        stock=box,  # type: ignore[arg-type]
        min_clearance=min_clear,
        step_down=dz,
        stepover=delta,
        mesh_error=mesh.error,
        mesh_error_certified=mesh.certified,
        triangles=len(mesh.triangles),
        clearance_samples=len(samples),
        sliver=sliver,
        decimals=decimals,
    )
