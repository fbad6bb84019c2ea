"""OpenCASCADE's fillets against symgeom's exported blends (issue 14, item 7): ``symgeom bench occt-fillet``.

For each configuration (plane/cone tilted and coaxial, plane/cylinder with a tilted axis, a cylinder/cylinder
T-junction, cone/cone) the same run

* builds the solid in OCCT from the configuration's exact data rounded to doubles (a box whose top face is the
  plane, fused with a cone or cylinder frustum, or two frusta fused), finds the edges between a face on one
  surface and a face on the other, fillets them with ``BRepFilletAPI_MakeFillet`` (radius R, default settings)
  and takes the new faces (:func:`occt_fillet`);
* builds symgeom's surface for the same data: the exact whole blend (:func:`symgeom.blends.whole.whole_blend`, its
  :class:`~symgeom.patchset.SurfaceSet`), or the marched blend (:func:`symgeom.numeric.result.marched_blend`)
  where the exact route is refused (genus 1), exports it with symgeom's CAD bridge
  (:func:`symgeom.cad.exporting.export_geometry`: exact preparation, rounding once, sewing; BREP, and STEP once)
  and reads the files back with OCCT (:func:`symgeom.cad.files.read_shape`);
* measures both with the same code, :func:`symgeom.cad.measure.ball_centre_error`: on a fixed 21 x 21 grid over
  each face's UV bounds,
  ``| dist(P + R n, S_i) - R |`` over both original surfaces S_i (analytic distances in doubles,
  :class:`Analytic`), n the unit face normal (``BRepLProp_SLProps``, face orientation applied) on the side of the
  ball centre;
* times OCCT's fillet (the fused solid and its edges are built once, untimed) and symgeom's construction + BREP
  export in the same interleaved rounds (:func:`symgeom.bench.harness.time_interleaved`: one warm-up each, then
  ``max(repeat, 5)`` rounds); medians with min and max.

OCP (the ``cad`` extra) is imported only when the case runs; without it the case returns one row saying so.

>>> from symgeom.bench.harness import cases
>>> "occt-fillet" in cases(), [c.name for c in CONFIGURATIONS][:2]
(True, ['plane/cone tilted', 'plane/cone coaxial'])
"""

from __future__ import annotations

import statistics
import tempfile
import time
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

import numpy as np

from symgeom.bench.harness import CaseResult, Timing, case, time_interleaved
from symgeom.cad.measure import Analytic, face_distance, faces_of, measure_faces
from symgeom.exact.doubles import nearest_double

GRID = 21


# ----------------------------------------------------------------------------------------------------------------
# the configurations, as exact data (the Laguerre JSON of a blend spec) plus the extent of the OCCT solids


def _q(x: Any) -> str:
    return str(Fraction(x))


def _cone_json(apex: tuple, axis: tuple, sin_a: Fraction, s0: Any, s1: Any) -> dict:
    """The cone with ``apex``, unit ``axis`` (pointing from the apex into the nappe used), half-angle asin(sin_a),
    by its inscribed spheres at distances s0, s1 from the apex, oriented outwards (negative radii)."""
    sph = []
    for s in (Fraction(s0), Fraction(s1)):
        c = [Fraction(a) + s * Fraction(d) for a, d in zip(apex, axis)]
        sph.append([_q(x) for x in c] + [_q(-sin_a * s)])
    return {"type": "cone", "spheres": sph}


def _cylinder_json(point: tuple, axis: tuple, radius: Any) -> dict:
    c1 = [Fraction(p) + Fraction(d) for p, d in zip(point, axis)]
    r = _q(-Fraction(radius))
    return {"type": "cone", "spheres": [[*(_q(x) for x in point), r], [*(_q(x) for x in c1), r]]}


PLANE = {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}
TILT = (Fraction(0), Fraction(-3, 5), Fraction(-4, 5))  # from the apex (above) down into the solid


@dataclass
class Configuration:
    """A blend configuration: the spec's two surfaces, the radius, the OCCT solids (``("box", lo, hi)`` with its
    top face on the plane, or ``("frustum", k, s_lo, s_hi)``: surface k between axial positions s_lo, s_hi
    measured from its first sphere towards its second) and how symgeom builds its side (``exact`` or ``march``)."""

    name: str
    surfaces: list[dict]
    radius: str
    solids: list[tuple]
    symgeom: str = "exact"
    march_bounds: tuple | None = None
    note: str = ""

    def spec(self) -> dict:
        return {"surfaces": self.surfaces, "radius": self.radius}


CONFIGURATIONS = [
    Configuration(
        "plane/cone tilted",
        [PLANE, _cone_json((0, 0, 8), TILT, Fraction(5, 13), 13, 26)],
        "1",
        [("box", (-20, -30, -25), (20, 20, 0)), ("frustum", 1, -11, 7)],
        note="cone apex (0, 0, 8), axis (0, 3/5, 4/5) (36.9 deg from the normal), half-angle asin(5/13)",
    ),
    Configuration(
        "plane/cone coaxial",
        [PLANE, _cone_json((0, 0, 8), (0, 0, -1), Fraction(5, 13), 13, 26)],
        "1",
        [("box", (-20, -20, -25), (20, 20, 0)), ("frustum", 1, -11, -1)],
        note="upright cone, apex (0, 0, 8), half-angle asin(5/13): OCCT's exact torus",
    ),
    Configuration(
        "plane/cylinder tilted",
        [PLANE, _cylinder_json((0, 0, 0), (0, Fraction(3, 5), Fraction(4, 5)), 3)],
        "1",
        [("box", (-20, -30, -25), (20, 30, 0)), ("frustum", 1, -10, 8)],
        note="cylinder of radius 3, axis (0, 3/5, 4/5) through the origin",
    ),
    Configuration(
        "cylinder/cylinder T-junction",
        [_cylinder_json((0, 0, 0), (1, 0, 0), 3), _cylinder_json((0, 0, 0), (0, 0, 1), 2)],
        "1/2",
        [("frustum", 0, -10, 10), ("frustum", 1, 0, 8)],
        symgeom="march",
        march_bounds=((-8, -8, 0), (8, 8, 8)),
        note="radii 3 and 2, perpendicular axes: genus 1, no exact blend; symgeom's side is the marched blend",
    ),
    Configuration(
        "cone/cone",
        [
            _cone_json((0, 0, 8), (0, 0, -1), Fraction(5, 13), 13, 26),
            _cone_json(
                (Fraction(52, 5), 0, Fraction(14, 5)), (Fraction(-4, 5), 0, Fraction(-3, 5)), Fraction(5, 13), 13, 26
            ),
        ],
        "1/2",
        [("frustum", 0, -11, 7), ("frustum", 1, -11, -5)],
        note="two cones of half-angle asin(5/13) around the common sphere (0, 0, -5; 5) (two touching points, "
        "Thms 2.15-2.16), the second one's frustum ends before the touching points; symgeom's ring goes through "
        "them, OCCT's fillet runs along the one edge of the fused frusta",
    ),
]


# ----------------------------------------------------------------------------------------------------------------
# OCCT's side


def _gp(v) -> tuple:
    return tuple(float(x) for x in v)


def build_solid(conf: Configuration, analytic: list[Analytic]) -> Any:
    """The fused solid of the configuration, in OCCT."""
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Fuse
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCone, BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    shapes = []
    for sol in conf.solids:
        if sol[0] == "box":
            shapes.append(BRepPrimAPI_MakeBox(gp_Pnt(*_gp(sol[1])), gp_Pnt(*_gp(sol[2]))).Shape())
            continue
        _kind, k, s_lo, s_hi = sol
        S = analytic[k]
        c_lo, r_lo = S.axial_frame(s_lo)
        _c_hi, r_hi = S.axial_frame(s_hi)
        e = S.data["axis"]
        # the seam of the lateral face along a direction perpendicular to the axis, away from +z where possible
        ref = np.array([0.0, 0.0, -1.0]) if abs(e[2]) < 0.9 else np.array([-1.0, 0.0, 0.0])
        xdir = ref - (ref @ e) * e
        ax = gp_Ax2(gp_Pnt(*_gp(c_lo)), gp_Dir(*_gp(e)), gp_Dir(*_gp(xdir / np.linalg.norm(xdir))))
        h = float(s_hi - s_lo)
        if S.kind == "cylinder":
            shapes.append(BRepPrimAPI_MakeCylinder(ax, r_lo, h).Shape())
        else:
            shapes.append(BRepPrimAPI_MakeCone(ax, r_lo, r_hi, h).Shape())
    shape = shapes[0]
    for other in shapes[1:]:
        fuse = BRepAlgoAPI_Fuse(shape, other)
        fuse.Build()
        if not fuse.IsDone():
            raise RuntimeError(f"{conf.name}: BRepAlgoAPI_Fuse failed")
        shape = fuse.Shape()
    return shape


def _on_surface(face: Any, S: Analytic, tol: float = 1e-7) -> bool:
    return face_distance(face, S, 3) < tol


def blend_edges(shape: Any, analytic: list[Analytic]) -> list:
    """The edges of ``shape`` between a face on the first surface and a face on the second."""
    from OCP.collections import IndexedDataMap_TopoDS_Shape_List_TopoDS_Shape_TopTools_ShapeMapHasher as Map
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS

    m = Map()
    TopExp.MapShapesAndAncestors_s(shape, TopAbs_EDGE, TopAbs_FACE, m)
    seen: list[tuple[Any, tuple[bool, bool]]] = []

    def flags_of(f: Any) -> tuple[bool, bool]:
        for g, fl in seen:
            if g.IsSame(f):
                return fl
        fl = (_on_surface(f, analytic[0]), _on_surface(f, analytic[1]))
        seen.append((f, fl))
        return fl

    edges = []
    for i in range(1, m.Extent() + 1):
        faces = [TopoDS.Face(f) for f in m.FindFromIndex(i)]
        if len(faces) != 2 or faces[0].IsSame(faces[1]):
            continue
        flags = [flags_of(f) for f in faces]
        if (flags[0][0] and flags[1][1]) or (flags[0][1] and flags[1][0]):
            edges.append(TopoDS.Edge(m.FindKey(i)))
    return edges


def occt_fillet(shape: Any, edges: list, R: float) -> tuple[Any, list]:
    """``BRepFilletAPI_MakeFillet`` of the edges at radius R: the result and its new (fillet) faces, with the
    orientation they have in the result."""
    from OCP.BRepFilletAPI import BRepFilletAPI_MakeFillet
    from OCP.TopoDS import TopoDS

    mk = BRepFilletAPI_MakeFillet(shape)
    for e in edges:
        mk.Add(R, e)
    mk.Build()
    if not mk.IsDone():
        raise RuntimeError(f"BRepFilletAPI_MakeFillet failed ({mk.NbFaultyContours()} faulty contours)")
    result = mk.Shape()
    new = []
    for i in range(1, mk.NbContours() + 1):
        for f in mk.NewFaces(i):
            new.append(TopoDS.Face(f))
    faces = [f for f in faces_of(result) if any(f.IsSame(g) for g in new)]
    return result, faces


# ----------------------------------------------------------------------------------------------------------------
# symgeom's side


@dataclass
class SymgeomBuild:
    """symgeom's surface for a configuration: the object exported, how it was built, its patches' bidegrees."""

    obj: Any
    route: str
    patches: list[tuple[int, int]]
    construct_s: float
    configuration: str = ""


def _patches_of(obj: Any) -> list[tuple[int, int]]:
    from symgeom.patchset import as_surface_set

    return [tuple(p.degree) for p in as_surface_set(obj).patches]


def symgeom_build(conf: Configuration) -> SymgeomBuild:
    """Build symgeom's blend of the configuration: the exact whole blend, or the marched blend (``march``)."""
    t0 = time.perf_counter()
    if conf.symgeom == "march":
        from symgeom.laguerre import quadric_from_json
        from symgeom.numeric import face_from, parse_bounds
        from symgeom.numeric.result import marched_blend

        box = parse_bounds([list(x) for x in conf.march_bounds])
        q = [quadric_from_json(s) for s in conf.surfaces]
        mb = marched_blend(
            face_from(q[0], bounds=box),
            face_from(q[1], bounds=box),
            Fraction(conf.radius),
            tolerance=1e-8,
            compare_exact=False,
            recheck_dps=None,
        )
        if len(mb.surfaces) != 1:
            raise RuntimeError(f"the march found {len(mb.surfaces)} branches in the bounds, expected one")
        obj = mb.surfaces[0]
        dt = time.perf_counter() - t0
        return SymgeomBuild(obj, "marched blend (symgeom march, tolerance 1e-8)", _patches_of(obj), dt, "marched")
    from symgeom.blends.whole import whole_blend

    w = whole_blend(conf.spec())
    obj = w.surface_set()
    dt = time.perf_counter() - t0
    route = f"exact whole blend, {'closed ring' if w.closed else 'open'} (whole_blend)"
    name = w.configuration + (f" [{w.special_case}]" if w.special_case else "")
    return SymgeomBuild(obj, route, _patches_of(obj), dt, name)


def symgeom_export(obj: Any, path: Path, fmt: str, prepare: bool = True) -> tuple[dict, float]:
    """Export through symgeom's CAD bridge; the report and the seconds it took. ``prepare=False`` for a marched
    blend: its B-spline already has positive weights, there is nothing to split."""
    from symgeom.cad.exporting import export_geometry

    t0 = time.perf_counter()
    rep = export_geometry(obj, path, fmt, prepare=prepare)
    return rep, time.perf_counter() - t0


def read_faces(path: Path) -> list:
    from symgeom.cad.files import read_shape

    return faces_of(read_shape(path))


# ----------------------------------------------------------------------------------------------------------------
# the case


def _timing(name: str, runs: list[float]) -> Timing:
    ms = [r * 1e3 for r in runs]
    return Timing(name, statistics.median(ms), min(ms), max(ms), len(ms))


def _fmt_types(types: dict) -> str:
    return ", ".join(f"{n} x {k}" if n > 1 else k for k, n in types.items()) or "-"


def run_configuration(conf: Configuration, repeat: int, workdir: Path, grid: int = GRID) -> dict:
    """One row: OCCT's fillet and symgeom's exported surface for ``conf``, measured by the same code, timed in
    interleaved rounds (:func:`symgeom.bench.harness.time_interleaved`: one warm-up of each, then
    ``max(repeat, 5)`` rounds, the order rotated). ``repeat`` 0 (tests): one run of each, without warm-up, reported
    as a single run. A method that fails (in the warm-up or a later round) is reported as failed, without a time."""
    analytic = [Analytic.from_json(s) for s in conf.surfaces]
    R = nearest_double(conf.radius, "radius")
    row: dict[str, Any] = {"case": conf.name, "radius": conf.radius, "note": conf.note}
    occ: dict[str, Any] = {}
    sg: dict[str, Any] = {}
    # OCCT: the solid and its edges are built once (in the warm-up, untimed); the fillet is timed
    solid: dict[str, Any] = {}

    def occt_run() -> tuple[list, Any]:
        if not solid:
            solid["shape"] = build_solid(conf, analytic)
            solid["edges"] = blend_edges(solid["shape"], analytic)
            occ["edges"] = len(solid["edges"])
        result, faces = occt_fillet(solid["shape"], solid["edges"], R)
        return faces, result

    construct: list[float] = []
    export: list[float] = []

    def symgeom_run() -> tuple[SymgeomBuild, dict, float]:
        b = symgeom_build(conf)
        rep, dt = symgeom_export(b.obj, workdir / "blend.brep", "brep", prepare=conf.symgeom != "march")
        construct.append(b.construct_s)
        export.append(dt)
        return b, rep, dt

    errors: dict[str, str] = {}
    calls_made: dict[str, int] = {}

    def guarded(name: str, fn: Any) -> Any:
        def run() -> Any:
            if name in errors:
                return None
            calls_made[name] = calls_made.get(name, 0) + 1
            try:
                return fn()
            except Exception as err:  # a failed fillet or construction is a result of the benchmark, shown as such
                k = calls_made[name]
                where = "warm-up" if k == 1 else f"timed run {k - 1}"
                errors[name] = f"{where}: {type(err).__name__}: {str(err)[:300]}"
                return None

        return run

    calls = [
        (f"OCCT fillet: {conf.name}", guarded("occt", occt_run)),
        (f"symgeom construction + BREP export: {conf.name}", guarded("symgeom", symgeom_run)),
    ]
    first: dict[str, Any] = {}
    runs: dict[str, Timing] = {}
    if repeat <= 0:  # no timed rounds (tests): one run of each (OCCT's includes building the solid)
        for key, (name, fn) in zip(("occt", "symgeom"), calls):
            t0 = time.perf_counter()
            out = fn()
            runs[key] = _timing(name, [time.perf_counter() - t0])
            first[key] = out
    else:
        for key, (t, out) in zip(("occt", "symgeom"), time_interleaved(calls, repeat)):
            runs[key], first[key] = t, out
        if construct:
            del construct[0]  # the warm-up's
        if export:
            del export[0]
    for key in errors:
        first.pop(key, None)
    if "occt" in first:
        try:
            m = measure_faces(first["occt"][0], analytic, R, grid, solid=first["occt"][1])
            occ.update(status="ok", error=m["max_error"], faces=m["faces"], types=m["types"], measure=m)
            occ["time"] = runs["occt"].to_json()
        except Exception as err:
            errors["occt"] = f"measuring: {type(err).__name__}: {str(err)[:300]}"
    if "occt" in errors:
        occ.update(status="failed", reason=errors["occt"], error=None)
    if "symgeom" in first:
        try:
            fused = solid.get("shape")
            _symgeom_row(sg, conf, first["symgeom"], runs["symgeom"], construct, export, workdir, analytic, grid, fused)
        except Exception as err:
            errors["symgeom"] = f"measuring: {type(err).__name__}: {str(err)[:300]}"
    if "symgeom" in errors:
        sg.update(status="failed", reason=errors["symgeom"], error=None)
    row["occt"], row["symgeom"] = occ, sg
    return row


def _symgeom_row(
    sg: dict,
    conf: Configuration,
    first: tuple,
    runs: Timing,
    construct: list[float],
    export: list[float],
    workdir: Path,
    analytic: list[Analytic],
    grid: int,
    fused: Any = None,
) -> None:
    """Fill symgeom's half of a row: the exported BREP (and a STEP export) read back and measured, the timings."""
    R = nearest_double(conf.radius, "radius")
    b, rep, _dt = first
    sg.update(status="ok", route=b.route, configuration=b.configuration, patches=len(b.patches))
    sg["bidegrees"] = sorted({f"({d[0]},{d[1]})" for d in b.patches})
    m = measure_faces(read_faces(workdir / "blend.brep"), analytic, R, grid, solid=fused)
    sg.update(error=m["max_error"], faces=m["faces"], types=m["types"], measure=m)
    sg["export"] = {
        k: rep.get(k)
        for k in ("faces", "free_wires_closed", "max_rounding_error", "max_weight_ratio", "sewing_tolerance")
    }
    sg["export"]["free_wires"] = len(rep.get("free_wires", []))
    try:
        symgeom_export(b.obj, workdir / "blend.step", "step", prepare=conf.symgeom != "march")
        sg["error_step"] = measure_faces(read_faces(workdir / "blend.step"), analytic, R, grid)["max_error"]
    except Exception as err:
        sg["error_step"] = None
        sg["step_failure"] = f"{type(err).__name__}: {str(err)[:300]}"
    sg["time"] = runs.to_json()
    sg["construct_time"] = _timing(f"symgeom construction: {conf.name}", construct).to_json()
    sg["export_time"] = _timing(f"symgeom BREP export: {conf.name}", export).to_json()


def _row_line(row: dict) -> str:
    o, s = row["occt"], row["symgeom"]

    def err(d: dict) -> str:
        return f"{d['error']:.1e}" if d.get("error") is not None else "FAILED"

    def ms(d: dict, key: str = "time") -> str:
        t = d.get(key)
        return f"{t['median_ms']:.1f} ms [{t['min_ms']:.1f}-{t['max_ms']:.1f}]" if t else "-"

    if o.get("status") == "ok":
        occt = f"OCCT {err(o)} in {ms(o)} ({_fmt_types(o['types'])})"
    else:
        occt = f"OCCT fillet FAILED ({o.get('reason')})"
    if s.get("status") == "ok":
        step = f"{s['error_step']:.1e}" if s.get("error_step") is not None else "FAILED"
        sg = (
            f"symgeom {err(s)} (STEP {step}) in {ms(s)}, construction {ms(s, 'construct_time')}; "
            f"{s['patches']} patch(es) {', '.join(s['bidegrees'])} exported as {_fmt_types(s['types'])} "
            f"[{s['route']}]"
        )
    else:
        sg = f"symgeom FAILED ({s.get('reason')})"
    parts = [f"{row['case']}: {occt}", sg]
    return "; ".join(parts)


class OcctCaseResult(CaseResult):
    """A :class:`CaseResult` with the table rows (``rows`` in ``--json``)."""

    def __init__(self, *args: Any, rows: list[dict] | None = None, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.rows = rows or []

    def to_json(self) -> dict:
        d = super().to_json()
        d["rows"] = self.rows
        return d


def have_ocp() -> bool:
    """Is OCCT's Python binding importable?"""
    from symgeom.cad import MissingExtraError, require_ocp

    try:
        require_ocp("bench occt-fillet")
        import OCP.BRepFilletAPI  # noqa: F401
    except (MissingExtraError, ImportError):
        return False
    return True


@case("occt-fillet")
def bench_occt_fillet(repeat: int = 7, configurations: list[Configuration] | None = None) -> CaseResult:
    """OCCT's fillets and symgeom's exported blends, measured by the same code in one run (see the module); at least
    5 interleaved rounds (``repeat`` 0: one run of each, for tests)."""
    desc = (
        "OCCT 8 BRepFilletAPI_MakeFillet against symgeom's exported blend (BREP/STEP read back by OCCT): ball-centre "
        f"error on a {GRID} x {GRID} grid per face, and time (OCCT: the fillet; symgeom: construction + export)"
    )
    confs = CONFIGURATIONS if configurations is None else configurations
    if not have_ocp():
        from symgeom.cad import INSTALL_HINT

        why = f"skipped: needs the cad extra (OCCT's Python binding): {INSTALL_HINT}"
        rows = [{"case": c.name, "skipped": why} for c in confs]
        return OcctCaseResult("occt-fillet", desc, [], {}, {}, [why], rows=rows)
    rep = max(0, repeat)
    rows, timings, ratios, notes = [], [], {}, []
    with tempfile.TemporaryDirectory(prefix="symgeom-bench-occt-") as tmp:
        for conf in confs:
            d = Path(tmp) / conf.name.replace("/", "-").replace(" ", "_")
            d.mkdir()
            row = run_configuration(conf, rep, d)
            rows.append(row)
            o, s = row["occt"], row["symgeom"]
            for part in (o, s):
                for key in ("time", "construct_time", "export_time"):
                    if part.get(key):
                        t = part[key]
                        timings.append(Timing(t["name"], t["median_ms"], t["min_ms"], t["max_ms"], t["runs"]))
            if o.get("error") is not None and s.get("error"):
                ratios[f"OCCT error / symgeom error: {conf.name}"] = o["error"] / s["error"]
            if o.get("time") and s.get("time"):
                ratios[f"symgeom time / OCCT time: {conf.name}"] = s["time"]["median_ms"] / o["time"]["median_ms"]
            notes.append(_row_line(row))
    notes.append(
        "error = max over the grid of |dist(P + R n, S_i) - R| for both surfaces (analytic distances); OCCT's faces "
        "measured in memory, symgeom's read back from the BREP (and STEP) file it exported"
    )
    return OcctCaseResult("occt-fillet", desc, timings, ratios, {}, notes, rows=rows)


__all__ = [
    "CONFIGURATIONS",
    "Configuration",
    "bench_occt_fillet",
    "blend_edges",
    "build_solid",
    "have_ocp",
    "occt_fillet",
    "run_configuration",
    "symgeom_build",
]
