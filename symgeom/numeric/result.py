"""A marched blend end to end: march, fit, blend surface, residuals and (where it exists) the exact spine.
:func:`marched_blend` is what ``symgeom march`` runs; :class:`MarchedBlend` holds the objects and writes the JSON:
the first branch's blend surface at the top level in the geometry schema (``symgeom.io.loads`` reads it), with
the exact ``"spine"``, ``"trimlines"``, ``"radius_curve"``, all ``"branches"``, ``"residuals"``,
``"exact_comparison"`` and the terminations.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgeom import io
from symgeom.blends.classify import classify
from symgeom.errors import SymgeomError
from symgeom.laguerre.surfaces import NaturalQuadric
from symgeom.numeric.blend import blend_surface
from symgeom.numeric.exact_spine import exact_spines
from symgeom.numeric.fit import FittedBranch, fit_branch
from symgeom.numeric.march import MarchResult, march
from symgeom.numeric.residuals import exact_residuals, fitted_residuals, point_residuals
from symgeom.numeric.spine import Pair


@dataclass
class MarchedBlend:
    march: MarchResult
    fitted: list[FittedBranch]
    surfaces: list[Any]
    residuals: list[dict]
    exact: dict | None
    seconds: dict
    exact_curves: list = field(default_factory=list)

    @property
    def tolerance(self) -> float:
        return self.march.options.tolerance

    def to_json(self, samples: bool = False) -> dict:
        br_json = []
        for k, (br, fb) in enumerate(zip(self.march.branches, self.fitted)):
            d = {
                "closed": br.closed,
                "points": len(br.samples),
                "fitted_points": len(fb.samples),
                "arc_length": br.samples[-1].lam,
                "ends": [e.to_json() if e is not None else None for e in br.ends],
                "singular_points": _nodes_json(br, fb),
                "edge_point": br.edge_point,
                "spine": io.to_dict(fb.exact_curve("spine")),
                "trimlines": [io.to_dict(fb.exact_curve("trim1")), io.to_dict(fb.exact_curve("trim2"))],
                "residuals": self.residuals[k],
            }
            if not self.march.law.constant:
                d["radius_curve"] = io.to_dict(fb.exact_curve("radius"))
            if self.surfaces[k] is not None:
                d["surface"] = io.to_dict(self.surfaces[k])
            if samples:
                d["samples"] = [
                    {
                        "arc_length": s.lam,
                        "point": [float(x) for x in s.a.p],
                        "foot1": [float(x) for x in s.a.f1.point],
                        "foot2": [float(x) for x in s.a.f2.point],
                        "radius": float(s.radius),
                        "distances": [float(s.a.r1), float(s.a.r2)],
                    }
                    for s in br.samples
                ]
            br_json.append(d)
        first = br_json[0]
        out: dict = dict(first.get("surface", {}))
        out.update(
            {
                "spine": first["spine"],
                "trimlines": first["trimlines"],
                "surfaces": [f.describe() for f in self.march.faces],
                "radius_law": self.march.law.describe(),
                "tolerance": self.tolerance,
                "precision": self.march.ctx.name if not self.march.ctx.is_mp() else self.march.ctx.dps,
                "branches": br_json,
                "residuals": _combine(self.residuals),
                "exact_comparison": self.exact,
                "failures": self.march.failures,
                "seconds": self.seconds,
                "reference": "Jaiswal, Ghosal, Gurumoorthy 2001 (marching on the Voronoi surface); blend eq. (5)",
            }
        )
        if "radius_curve" in first:
            out["radius_curve"] = first["radius_curve"]
        return out

    def summary(self) -> str:
        lines = []
        m = self.march
        lines.append(f"radius law {m.law.describe()}, tolerance {self.tolerance:g}, {len(m.branches)} branch(es)")
        for k, (br, res) in enumerate(zip(m.branches, self.residuals)):
            ends = "closed" if br.closed else " / ".join(e.reason for e in br.ends if e is not None)
            lines.append(
                f"  branch {k + 1}: {len(br.samples)} points, arc length {br.samples[-1].lam:.6g}, {ends}, "
                f"{len(br.nodes)} singular point(s)"
            )
            p, f = res["points"], res["fitted"]
            lines.append(
                f"    marched points: max |d1 - r| = {p['max_abs_distance1_minus_r']:.3g}, "
                f"max |d2 - r| = {p['max_abs_distance2_minus_r']:.3g}"
                + (
                    f" (recomputed at {p['recomputed']['digits']} digits: "
                    f"{p['recomputed']['max_abs_distance1_minus_r']:.3g}, "
                    f"{p['recomputed']['max_abs_distance2_minus_r']:.3g})"
                    if "recomputed" in p
                    else ""
                )
            )
            lines.append(
                f"    fitted spine: max |d - r| = {f['spine_max_abs_distance_minus_r']:.3g}; trimlines off their "
                f"surfaces by {f['trimline1_max_distance_to_surface1']:.3g}, "
                f"{f['trimline2_max_distance_to_surface2']:.3g}"
            )
            if f["normal_angle_trimline1_max"] is not None:
                lines.append(
                    f"    normal angle blend/base along the trimlines: {f['normal_angle_trimline1_max']:.3g}, "
                    f"{f['normal_angle_trimline2_max']:.3g} rad"
                )
        if self.exact is not None:
            e = self.exact
            if "error" in e:
                lines.append(f"  exact spine: {e['error']}")
            else:
                lines.append(
                    f"  exact spine ({e['configuration']}): marched points within "
                    f"{e['marched_points_max_distance']:.3g}, fitted spine within {e['fitted_spine_max_distance']:.3g}"
                    f" ({'within' if e['within_tolerance'] else 'NOT within'} the tolerance)"
                )
        for f in m.failures:
            lines.append(f"  a component failed from edge point {f['edge_point']}: {f['message']}")
        s = self.seconds
        lines.append("  time: " + ", ".join(f"{k} {v:.3f} s" for k, v in s.items()))
        return "\n".join(lines)


def _nodes_json(br, fb: FittedBranch) -> list[dict]:
    out = []
    for n in br.nodes:
        lam = min(max(n["arc_length"], fb.lam[0]), fb.lam[-1])
        p = fb.evaluate("spine", [lam])[0]
        out.append({**n, "point": [float(x) for x in p]})
    return out


def _combine(res: list[dict]) -> dict:
    """The worst values over all branches."""

    def worst(section: str, key: str):
        vals = [r[section].get(key) for r in res if r[section].get(key) is not None]
        return max(vals) if vals else None

    keys_p = ["max_abs_distance1_minus_r", "max_abs_distance2_minus_r", "max_abs_distance1_minus_distance2"]
    keys_f = [
        "spine_max_abs_distance_minus_r",
        "trimline1_max_distance_to_surface1",
        "trimline2_max_distance_to_surface2",
        "normal_angle_trimline1_max",
        "normal_angle_trimline2_max",
    ]
    out = {"points": {k: worst("points", k) for k in keys_p}, "fitted": {k: worst("fitted", k) for k in keys_f}}
    if any("max_abs_radius_law" in r["points"] for r in res):
        out["points"]["max_abs_radius_law"] = worst("points", "max_abs_radius_law")
    return out


def marched_blend(
    face1: Any,
    face2: Any,
    law: Any,
    *,
    tolerance: float = 1e-8,
    exact_objects: list | None = None,
    surface: bool = True,
    compare_exact: bool = True,
    recheck_dps: int | None = 30,
    progress: Any = None,
    **march_kwargs: Any,
) -> MarchedBlend:
    """March, fit (to ``tolerance``), build the eq. (5) surfaces, measure; compare with the exact spine when the
    faces are natural quadrics with a closed-form blend (``exact_objects``: the Laguerre objects).
    ``recheck_dps``: recompute the residuals of (up to 200) marched points in mpmath at that many digits.

    >>> from symgeom.laguerre import OrientedPlane, SphereSurface
    >>> from symgeom.numeric.march import face_from
    >>> plane = face_from(OrientedPlane((0, 0, 1), 0), bounds=((-2, -2, -2), (2, 2, 2)))
    >>> mb = marched_blend(plane, face_from(SphereSurface((0, 0, 0, -1))), 0, surface=False, recheck_dps=None)
    >>> mb.fitted[0].closed, mb.residuals[0]["fitted"]["spine_max_abs_distance_minus_r"] < 1e-8   # the unit circle
    (True, True)
    """
    t0 = time.perf_counter()
    m = march(face1, face2, law, tolerance=tolerance, progress=progress, **march_kwargs)
    t1 = time.perf_counter()
    pair = Pair(*m.faces, m.ctx)
    fitted = [
        fit_branch(pair, m.law, br, m.options.tolerance, angle_tolerance=m.options.angle_tolerance) for br in m.branches
    ]
    t2 = time.perf_counter()
    surfs = [blend_surface(fb, m.law) if surface else None for fb in fitted]
    t3 = time.perf_counter()
    recheck = None if recheck_dps is None else max(recheck_dps, m.ctx.dps + 10)
    residuals = [
        {
            "points": point_residuals(br.samples, m.law, pair, recheck, 50 if m.ctx.is_mp() else 200),
            "fitted": fitted_residuals(pair, m.law, fb),
        }
        for br, fb in zip(m.branches, fitted)
    ]
    t4 = time.perf_counter()
    exact = None
    curves: list = []
    if compare_exact and exact_objects is not None and m.law.constant:
        exact, curves = compare_with_exact(m, fitted, exact_objects)
    t5 = time.perf_counter()
    seconds = {"march": t1 - t0, "fit": t2 - t1, "surface": t3 - t2, "residuals": t4 - t3}
    if exact is not None:
        seconds["exact_comparison"] = t5 - t4
    return MarchedBlend(m, fitted, surfs, residuals, exact, seconds, curves)


def compare_with_exact(m: MarchResult, fitted: list[FittedBranch], objs: list) -> tuple[dict | None, list]:
    """Distances of the marched and fitted spines from symgeom's exact spine (None if the pair has none)."""
    if not all(isinstance(o, NaturalQuadric) for o in objs):
        return None, []
    R = m.law.c
    if isinstance(R, float) or R == 0:
        return None, []
    try:
        conf = classify(objs[0], objs[1]).configuration
        curves = exact_spines(objs[0], objs[1], R)
    except SymgeomError as err:
        return {"error": str(err)}, []
    # the marched points as they are (mpmath numbers in an mpmath march), measured at 10 more digits
    pts = [list(s.a.p) for br in m.branches for s in br.samples]
    fpts = [fb.evaluate("spine", (fb.lam[:-1] + fb.lam[1:]) / 2) for fb in fitted]
    dps = max(30, m.ctx.dps + 10)
    out = exact_residuals(pts, np.concatenate(fpts), curves, dps)
    out["digits"] = dps
    out["configuration"] = conf
    out["components"] = len(curves)
    tol = m.options.tolerance
    out["within_tolerance"] = bool(
        out["marched_points_max_distance"] <= tol and out["fitted_spine_max_distance"] <= tol
    )
    return out, curves


__all__ = ["MarchedBlend", "compare_with_exact", "marched_blend"]
