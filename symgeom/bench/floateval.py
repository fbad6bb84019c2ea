"""Benchmark of float evaluation on grids (issue 18, item 3): symgeom's exact surfaces evaluated in floating point
on a u x v grid, against splipy's and geomdl's grid evaluation of the same control nets, measured in the same
rounds (:func:`~symgeom.bench.harness.time_interleaved`).

* ``float-grid``: three rational Bezier surfaces with exact control points: a random rational bicubic (the
  bicubic of :func:`symgeom.bench.codegen.bicubic` with random weights in [1/2, 2]), the elliptic plane/cone blend
  patch of Dahl 2014, Fig. 2.6 (bidegree (4, 2), zero weights among its weight points), and a random rational
  patch of bidegree (8, 8). On a 500 x 500 grid: ``BezierSurface.evaluate_grid(u, v)`` (two matrix products per
  coordinate), ``BezierSurface.evaluate(U, V)`` with ``np.meshgrid`` arrays (recognized as a grid), the pointwise
  paths ``evaluate(U.ravel(), V.ravel())`` (:func:`symgeom.bezier.floateval.evaluate_points`) and
  ``BernsteinForm.evaluate_float`` on the raveled grid, and splipy's ``Surface(u, v)`` (tensor evaluation;
  the same homogeneous control net, weight last). geomdl evaluates point by point in pure Python, so it runs on
  a 100 x 100 grid (``sample_size``), interleaved with ``evaluate_grid`` on the same grid.

Values: every method's grid is compared with ``evaluate_grid`` (max absolute difference), and ``evaluate_grid``
with the exact ``point()`` at a few grid points (the grid doubles taken exactly; normwise relative error). A
baseline that is not installed gives a note and no row. Goal: ``evaluate_grid`` at least as fast as splipy.

>>> from symgeom.bench.harness import cases
>>> "float-grid" in cases()
True
"""

from __future__ import annotations

import importlib
import importlib.metadata
import random

import numpy as np
from flint import fmpq

from symgeom.bench.harness import CaseResult, Timing, case, goal, time_interleaved

GRID = 500
SMALL_GRID = 100


def _installed(name: str) -> str | None:
    """The installed version of an optional baseline, or None."""
    try:
        importlib.import_module(name)
        return importlib.metadata.version(name)
    except (ImportError, importlib.metadata.PackageNotFoundError):
        return None


def random_rational(degrees: tuple[int, int], seed: int, base: list | None = None) -> list:
    """Weight points (w, w x, w y, w z) with random exact weights in [1/2, 2] and coordinates p/q, |p| <= 100."""
    rng = random.Random(seed)
    m, n = degrees
    net = []
    for i in range(m + 1):
        row = []
        for j in range(n + 1):
            w = fmpq(rng.randint(50, 200), 100)
            xyz = base[i][j] if base else [fmpq(rng.randint(-100, 100), rng.randint(1, 100)) for _ in range(3)]
            row.append([w, *(w * c for c in xyz)])
        net.append(row)
    return net


def _surfaces() -> list[tuple[str, object]]:
    from symgeom.bench.codegen import bicubic
    from symgeom.bezier import BezierSurface
    from symgeom.blends.plane_cone import plane_cone_blend

    return [
        ("rational bicubic", BezierSurface(random_rational((3, 3), 5, bicubic()), rational=True)),
        ("blend patch (4, 2)", plane_cone_blend("elliptic", 5, 3, 1, "7/20").surface),
        ("rational (8, 8)", BezierSurface(random_rational((8, 8), 8), rational=True)),
    ]


def _splipy_surface(S):
    from symgeom.interop import to_splipy

    return to_splipy(S)


def _geomdl_surface(S, size: int):
    from symgeom.interop import to_geomdl

    g = to_geomdl(S)
    g.sample_size_u = g.sample_size_v = size

    def run():
        g.evaluate()
        return np.array(g.evalpts).reshape(size, size, -1)

    return run


def _exact_error(S, u: np.ndarray, v: np.ndarray, G: np.ndarray) -> float:
    """Max normwise relative error of the grid values G at a few grid points against ``S.point`` there."""
    from symgeom.codegen.constants import double_to_fmpq

    nu, nv = len(u), len(v)
    worst = 0.0
    for i, j in ((0, 0), (nu - 1, nv - 1), (nu // 3, nv // 7), (nu // 2, (2 * nv) // 3), (nu - 2, 1)):
        try:
            exact = S.point([double_to_fmpq(float(u[i])), double_to_fmpq(float(v[j]))])
        except Exception:  # a point at infinity: not comparable
            continue
        scale = max(abs(float(c)) for c in exact) or 1.0
        err = max(abs(float(double_to_fmpq(float(G[i, j, c])) - exact[c])) for c in range(len(exact)))
        worst = max(worst, err / scale)
    return worst


def _rate(t: Timing, npts: int) -> float:
    return npts / (t.median_ms / 1e3) / 1e6


def _max_diff(a: np.ndarray, b: np.ndarray) -> float:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float).reshape(a.shape)
    both = np.isfinite(a) & np.isfinite(b)
    if not np.array_equal(np.isfinite(a), np.isfinite(b)):
        return float("inf")
    return float(np.max(np.abs(a[both] - b[both]), initial=0.0))


def _float_grid(repeat: int) -> CaseResult:
    have_splipy, have_geomdl = _installed("splipy"), _installed("geomdl")
    notes = [
        f"splipy {have_splipy}" if have_splipy else "splipy: not installed (pip install splipy): no splipy rows",
        f"geomdl {have_geomdl}" if have_geomdl else "geomdl: not installed (pip install geomdl): no geomdl rows",
        f"{GRID} x {GRID} grid ({GRID * GRID} points) per call, geomdl {SMALL_GRID} x {SMALL_GRID}; medians over "
        "interleaved rounds",
    ]
    timings: list[Timing] = []
    ratios: dict[str, float] = {}
    goals: dict[str, dict] = {}
    u = np.linspace(0.0, 1.0, GRID)
    v = np.linspace(0.0, 1.0, GRID)
    U, V = np.meshgrid(u, v, indexing="ij")
    npts = GRID * GRID
    for label, S in _surfaces():
        S.float_control_net()  # the exact -> float conversion is cached and not timed
        dim = S.dimension
        calls = [
            (f"{label}: symgeom evaluate_grid", lambda S=S: S.evaluate_grid(u, v)),
            (f"{label}: symgeom evaluate(meshgrid)", lambda S=S, dim=dim: S.evaluate(U, V).reshape(GRID, GRID, dim)),
            (
                f"{label}: symgeom evaluate (pointwise, raveled grid)",
                lambda S=S, dim=dim: S.evaluate(U.ravel(), V.ravel()).reshape(GRID, GRID, dim),
            ),
            (
                f"{label}: symgeom evaluate_float (pointwise, raveled grid)",
                lambda S=S, dim=dim: S.evaluate_float([U.ravel(), V.ravel()]).reshape(GRID, GRID, dim),
            ),
        ]
        if have_splipy:
            sp = _splipy_surface(S)
            calls.append((f"{label}: splipy Surface(u, v)", lambda sp=sp: sp(u, v)))
        res = time_interleaved(calls, repeat)
        ref = res[0][1]
        rates = {}
        for (name, _fn), (t, out) in zip(calls, res):
            timings.append(t)
            rates[name] = _rate(t, npts)
            diff = _max_diff(ref, out)
            notes.append(f"{name}: {rates[name]:.1f} Mpts/s; max abs difference from evaluate_grid {diff:.1e}")
            if diff > 1e-9 * max(1.0, float(np.nanmax(np.abs(ref[np.isfinite(ref)]), initial=1.0))):
                raise AssertionError(f"{name} disagrees with evaluate_grid by {diff}")
        err = _exact_error(S, u, v, ref)
        notes.append(f"{label}: evaluate_grid max normwise relative error against exact point() {err:.1e}")
        sg = f"{label}: symgeom evaluate_grid"
        ratios[f"{label}: evaluate (pointwise) / evaluate_float (pointwise)"] = (
            rates[f"{label}: symgeom evaluate (pointwise, raveled grid)"]
            / rates[f"{label}: symgeom evaluate_float (pointwise, raveled grid)"]
        )
        ratios[f"{label}: evaluate(meshgrid) / evaluate_float (pointwise)"] = (
            rates[f"{label}: symgeom evaluate(meshgrid)"]
            / rates[f"{label}: symgeom evaluate_float (pointwise, raveled grid)"]
        )
        if have_splipy:
            r = rates[sg] / rates[f"{label}: splipy Surface(u, v)"]
            ratios[f"{label}: evaluate_grid / splipy"] = r
            goals[f"{label}: symgeom evaluate_grid >= splipy grid evaluation"] = goal(r, ">=", 1)
        if have_geomdl:
            us = np.linspace(0.0, 1.0, SMALL_GRID)
            g_calls = [
                (f"{label}: symgeom evaluate_grid {SMALL_GRID}^2", lambda S=S, us=us: S.evaluate_grid(us, us)),
                (f"{label}: geomdl NURBS.Surface.evaluate {SMALL_GRID}^2", _geomdl_surface(S, SMALL_GRID)),
            ]
            (ts, a), (tg, b) = time_interleaved(g_calls, max(1, repeat // 2))
            timings += [ts, tg]
            diff = _max_diff(a, b)
            if diff > 1e-9 * max(1.0, float(np.nanmax(np.abs(a[np.isfinite(a)]), initial=1.0))):
                raise AssertionError(f"geomdl disagrees with evaluate_grid by {diff}")
            rs, rg = _rate(ts, SMALL_GRID**2), _rate(tg, SMALL_GRID**2)
            notes.append(
                f"{label}: at {SMALL_GRID}^2 symgeom {rs:.1f} Mpts/s, geomdl {rg:.3f} Mpts/s; max abs difference "
                f"{diff:.1e}"
            )
            ratios[f"{label}: evaluate_grid / geomdl ({SMALL_GRID}^2)"] = rs / rg
    if not have_splipy:
        goals["symgeom evaluate_grid >= splipy grid evaluation"] = {
            "value": None,
            "target": ">= 1",
            "met": False,
            "reason": "splipy not installed",
        }
    return CaseResult(
        "float-grid",
        "float evaluation of exact rational Bezier surfaces on a 500 x 500 grid: symgeom vs splipy and geomdl",
        timings,
        ratios,
        goals,
        notes,
    )


@case("float-grid")
def bench_float_grid(repeat: int = 7) -> CaseResult:
    return _float_grid(repeat)


__all__ = ["bench_float_grid", "random_rational"]
