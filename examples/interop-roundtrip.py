"""symgeom.interop in a few lines: an exact NURBS curve and surface handed to splipy, geomdl and OCCT (whichever
is installed: ``pip install "symgeom[interop]"`` for splipy and geomdl, ``"symgeom[cad]"`` for OCCT) and to
numpy arrays, evaluated there at the knots and between them, compared with symgeom's exact values, and read
back exactly.

Run from the repository root: ``python examples/interop-roundtrip.py``. It exits 1 if a check fails.
"""

from __future__ import annotations

import importlib.util
import sys

from flint import fmpq

from symgeom.bezier import BezierSurface
from symgeom.bspline import BSplineCurve
from symgeom.exact import from_float
from symgeom.interop import from_arrays, to_arrays

EPS = 2.0**-52

# A rational quadratic with a double knot at 1/2 (only C0 there). symgeom's rational control points are weight
# points, weight FIRST and premultiplied: (w, w x, w y).
curve = BSplineCurve(
    2,
    [0, 0, 0, "1/2", "1/2", 1, 1, 1],
    [[1, 1, 0], [1, 1, 1], [2, 0, 2], [1, -1, 1], ["1/2", "-1/2", 0]],
    rational=True,
)
# A rational biquadratic Bezier patch: net[i][j], i along u.
patch = BezierSurface(
    [[[1, 0, 0, 0], [1, 1, 0, 0], [1, 2, 0, 1]], [[2, 0, 2, 2], ["1/2", "1/2", "1/2", 0], [2, 4, 2, 0]]],
    rational=True,
)
params = [0.0, 0.25, 0.5, 0.75, 1.0]  # the knots 0, 1/2, 1 and two points between them
failures = []


def error_ulps(exact_obj, args, value) -> float:
    """|peer value - exact value at the same doubles| in ulps of the largest exact coordinate."""
    exact = exact_obj(*(from_float(a) for a in args))
    exact = exact if isinstance(exact, tuple) else (exact,)
    scale = max(abs(float(x)) for x in exact) or 1.0
    return max(float(abs(from_float(float(v)) - x)) for v, x in zip(value, exact)) / (scale * EPS)


def same(a, b) -> bool:
    return type(a) is type(b) and a.points == b.points and getattr(a, "knots", None) == getattr(b, "knots", None)


def check(name: str, ok: bool) -> None:
    print(f"  {name}: {'ok' if ok else 'FAILED'}")
    if not ok:
        failures.append(name)


peers = []
if importlib.util.find_spec("splipy"):
    from symgeom.interop import from_splipy, to_splipy

    peers.append(("splipy", to_splipy, from_splipy, lambda c, t: c(t), lambda s, u, v: s(u, v)))
if importlib.util.find_spec("geomdl"):
    from symgeom.interop import from_geomdl, to_geomdl

    peers.append(
        ("geomdl", to_geomdl, from_geomdl, lambda c, t: c.evaluate_single(t), lambda s, u, v: s.evaluate_single((u, v)))
    )
if importlib.util.find_spec("OCP"):
    from symgeom.interop import from_occ, to_occ

    def occ_point(p):
        return [p.X(), p.Y(), p.Z()]

    peers.append(
        (
            "OCCT",
            to_occ,
            lambda g: from_occ(g, dimension=2 if g.__class__.__name__.endswith("Curve") else 3),
            lambda c, t: occ_point(c.Value(t))[:2],
            lambda s, u, v: occ_point(s.Value(u, v)),
        )
    )
for missing in {"splipy", "geomdl", "OCCT"} - {p[0] for p in peers}:
    print(f"{missing}: not installed, skipped")

for name, to_peer, from_peer, eval_curve, eval_surface in peers:
    print(name)
    c, s = to_peer(curve), to_peer(patch)
    worst_c = max(error_ulps(curve, (t,), eval_curve(c, t)) for t in params)
    worst_s = max(error_ulps(patch, (u, v), eval_surface(s, u, v)) for u in params for v in params)
    print(
        f"  max error at {len(params)} curve and {len(params) ** 2} surface parameters: {worst_c:.2f} and "
        f"{worst_s:.2f} ulps"
    )
    check("evaluation within 4 ulps", worst_c <= 4 and worst_s <= 4)
    check("exact round trip of the curve", same(from_peer(c), curve))
    back = from_peer(s)
    check("exact round trip of the patch (as a B-spline)", back.points == patch.points)

print("numpy arrays (Cartesian points, separate weights)")
a = to_arrays(curve)
print(f"  points {a.points.tolist()}")
print(f"  weights {a.weights.tolist()}, knots {a.knots.tolist()}, degree {a.degree}")
check("exact round trip", same(from_arrays(a), curve))
third = from_arrays([[0.0, 1 / 3], [1.0, 0.1]], tolerance=1e-12)  # floats as the simplest rationals within 1e-12
check("tolerance mode reads 1/3 and 1/10", third.points == [[0, fmpq(1, 3)], [1, fmpq(1, 10)]])
exact_double = from_arrays([[0.1]]).points[0][0]
print(f"  0.1 read exactly is {exact_double}")
sys.exit(1 if failures else 0)
