"""Flat patterns of a layout (Elber 1992, sec. 5.3): JSON report, SVG drawing (written by hand), DXF (ezdxf).

Every flat piece is turned so that the chord from the first to the last point of its rail 1 runs along +x, then
the pieces are stacked along +y with a gap, in the order of the split parameter. Model units are taken as mm.
The cutting outline of a piece is rail 1 forward and rail 2 backward (closed); the rulings, the lines along
which the sheet is bent, are drawn as bend lines (at most :data:`MAX_RULINGS` per piece, evenly chosen).
DXF layers: ``CUT`` (outlines), ``BEND`` (rulings), ``LABEL`` (piece numbers).

>>> import numpy as np
>>> from symgeom.machining.unroll import FlatPiece
>>> a, b = np.array([[0.0, 0.0], [1.0, 0.0]]), np.array([[0.0, 1.0], [1.0, 1.0]])
>>> F = FlatPiece([0, 1], None, None, a, b, [0], 0.0, "none", 0.0)
>>> placed = arrange([F])
>>> "<polygon" in to_svg(placed)
True
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgeom.errors import InputError

MAX_RULINGS = 64
"""Most bend lines drawn per piece."""
EXTRA = "pip install 'symgeom[cam]'"


@dataclass(frozen=True)
class Placed:
    """A flat piece moved to its place on the sheet: ``rail1``, ``rail2`` (n + 1, 2) and how it got there
    (``angle`` in radians about the origin, then ``offset``)."""

    rail1: np.ndarray
    rail2: np.ndarray
    angle: float
    offset: tuple[float, float]

    def outline(self) -> np.ndarray:
        return np.vstack([self.rail1, self.rail2[::-1]])

    def rulings(self) -> list[tuple[np.ndarray, np.ndarray]]:
        n = len(self.rail1)
        idx = np.unique(np.linspace(0, n - 1, min(n, MAX_RULINGS)).round().astype(int))
        return [(self.rail1[i], self.rail2[i]) for i in idx]


def arrange(flats: Sequence[Any], gap: float | None = None) -> list[Placed]:
    """Turn every flat piece so that its rail-1 chord runs along +x and stack the pieces along +y."""
    turned = []
    for F in flats:
        d = F.rail1[-1] - F.rail1[0]
        ang = -math.atan2(d[1], d[0]) if np.hypot(*d) > 0 else 0.0
        c, s = math.cos(ang), math.sin(ang)
        rot = np.array([[c, -s], [s, c]])
        turned.append((F.rail1 @ rot.T, F.rail2 @ rot.T, ang))
    sizes = [np.vstack([a, b]) for a, b, _ in turned]
    big = max((float(np.ptp(p, axis=0).max()) for p in sizes), default=1.0)
    g = 0.05 * big if gap is None else gap
    out, y = [], 0.0
    for (a, b, ang), pts in zip(turned, sizes):
        lo = pts.min(axis=0)
        off = (-float(lo[0]), y - float(lo[1]))
        out.append(Placed(a + off, b + off, ang, off))
        y += float(np.ptp(pts[:, 1])) + g
    return out


def _bounds(placed: Sequence[Placed]) -> tuple[float, float, float, float]:
    pts = np.vstack([p.outline() for p in placed])
    return float(pts[:, 0].min()), float(pts[:, 1].min()), float(pts[:, 0].max()), float(pts[:, 1].max())


def to_svg(placed: Sequence[Placed], labels: Sequence[str] | None = None) -> str:
    """An SVG drawing, 1 user unit = 1 mm, y up as in the model (flipped into SVG's y-down frame)."""
    if not placed:
        raise InputError("no pieces to draw")
    x0, y0, x1, y1 = _bounds(placed)
    m = 0.02 * max(x1 - x0, y1 - y0, 1e-9)
    w, h = x1 - x0 + 2 * m, y1 - y0 + 2 * m

    def xy(p: np.ndarray) -> tuple[str, str]:
        return f"{p[0] - x0 + m:.4f}", f"{y1 + m - p[1]:.4f}"

    font = max(0.02 * max(w, h), 1e-6)
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{w:.4f}mm" height="{h:.4f}mm" viewBox="0 0 {w:.4f} {h:.4f}">',
        f'<g fill="none" stroke-width="{font / 20:.4f}">',
    ]
    for k, p in enumerate(placed):
        lines.append(f'<g id="piece-{k}">')
        for a, b in p.rulings():
            (ax, ay), (bx, by) = xy(a), xy(b)
            lines.append(
                f'<line x1="{ax}" y1="{ay}" x2="{bx}" y2="{by}" stroke="#c33" stroke-dasharray="{font / 4:.4f}"/>'
            )
        lines.append(f'<polygon points="{" ".join(",".join(xy(q)) for q in p.outline())}" stroke="black"/>')
        cx, cy = xy(p.outline().mean(axis=0))
        text = labels[k] if labels else str(k)
        lines.append(
            f'<text x="{cx}" y="{cy}" font-size="{font:.4f}" fill="#33c" stroke="none" '
            f'text-anchor="middle">{_escape(text)}</text>'
        )
        lines.append("</g>")
    lines += ["</g>", "</svg>", ""]
    return "\n".join(lines)


def _escape(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def to_dxf(placed: Sequence[Placed], labels: Sequence[str] | None = None) -> str:
    """The DXF text (R2010, units mm) of the pieces: closed LWPOLYLINEs on ``CUT``, LINEs on ``BEND``, TEXT on
    ``LABEL``. Needs the optional extra ``cam`` (ezdxf)."""
    try:
        import ezdxf
    except ImportError:
        raise InputError(f"-o *.dxf needs the optional extra: {EXTRA}") from None
    import io as _io

    if not placed:
        raise InputError("no pieces to draw")
    doc = ezdxf.new("R2010", setup=True)
    doc.units = ezdxf.units.MM
    doc.layers.add("CUT", color=7)
    doc.layers.add("BEND", color=1, linetype="DASHED")
    doc.layers.add("LABEL", color=5)
    msp = doc.modelspace()
    x0, y0, x1, y1 = _bounds(placed)
    height = 0.02 * max(x1 - x0, y1 - y0, 1e-9)
    for k, p in enumerate(placed):
        msp.add_lwpolyline([tuple(map(float, q)) for q in p.outline()], close=True, dxfattribs={"layer": "CUT"})
        for a, b in p.rulings():
            msp.add_line(tuple(map(float, a)), tuple(map(float, b)), dxfattribs={"layer": "BEND"})
        c = p.outline().mean(axis=0)
        t = msp.add_text(labels[k] if labels else str(k), dxfattribs={"layer": "LABEL", "height": height})
        t.set_placement((float(c[0]), float(c[1])))
    stream = _io.StringIO()
    doc.write(stream)
    return stream.getvalue()


@dataclass(frozen=True)
class Layout:
    """A whole layout: the ruled approximation (:mod:`symgeom.machining.ruled`), the flat pieces
    (:mod:`symgeom.machining.unroll`) and their places on the sheet."""

    approximation: Any
    flats: list
    placed: list[Placed]


def layout(
    surface: Any,
    tolerance: Any,
    direction: str = "u",
    split: str = "curvature",
    speed: str = "best",
    max_pieces: int = 64,
    chord: Any = None,
    max_segments: int = 4096,
) -> Layout:
    """Alg. 5.2, then every piece unrolled (chords within ``chord``, default the tolerance) and arranged."""
    from symgeom.machining.ruled import ruled_approximation
    from symgeom.machining.unroll import unroll

    A = ruled_approximation(surface, tolerance, direction, split, speed, max_pieces)
    ch = A.tolerance if chord is None else chord
    flats = [unroll(p.rail1, p.rail2, ch, max_segments) for p in A.pieces]
    return Layout(A, flats, arrange(flats))


def _num(x: Any) -> dict:
    from symgeom.exact.field import decimal
    from symgeom.exact.grammar import number_to_string

    return {"exact": number_to_string(x), "decimal": decimal(x)}


def report(L: Layout, source: str | None = None) -> dict:
    """The JSON report: per piece its parameter range, the exact bound (5.5) (squared, and a certified upper
    bound of its square root), the speed matching used, Lemma 5.1's verdict, the measured layout distortion and
    chord error, the ruled surface (geometry JSON, in the input's parameters) and the flat outline (floats, mm)."""
    from symgeom.io import to_dict

    A = L.approximation
    par = "v" if A.direction == "u" else "u"
    pieces = []
    for k, (p, F, P) in enumerate(zip(A.pieces, L.flats, L.placed)):
        ruled = p.ruled if A.direction == "u" else p.ruled.transpose()
        pieces.append(
            {
                "index": k,
                "range": {"parameter": par, "start": _num(p.start), "end": _num(p.end)},
                "bound_squared": _num(p.bound_sq),
                "bound": _num(p.bound()),
                "speed": p.speed,
                "developable": p.developable,
                "sigma_degree": p.sigma_degree,
                "distortion": F.distortion,
                "distortion_at": F.worst,
                "chord_error": F.chord_error,
                "segments": len(F.params) - 1,
                "ruled_surface": to_dict(ruled),
                "flat": {
                    "rail1": [[round(float(x), 6), round(float(y), 6)] for x, y in P.rail1],
                    "rail2": [[round(float(x), 6), round(float(y), 6)] for x, y in P.rail2],
                    "rail_parameters": [str(t) for t in F.params],
                    "angle": P.angle,
                    "offset": list(P.offset),
                },
            }
        )
    worst = max((p.bound_sq for p in A.pieces), default=0)
    from symgeom.machining.ruled import sqrt_upper

    return {
        "type": "layout",
        "input": source,
        "direction": A.direction,
        "rails": f"{A.direction}-isocurves (exact); rulings and splits in {par}",
        "tolerance": _num(A.tolerance),
        "tolerance_met": A.tolerance_met,
        "max_pieces": A.max_pieces,
        "pieces_count": len(A.pieces),
        "max_bound": _num(sqrt_upper(worst)),
        "max_distortion": max((F.distortion for F in L.flats), default=0.0),
        "all_developable": all(p.developable for p in A.pieces),
        "splits": [{"at": _num(x), "reason": why} for x, why in A.splits],
        "bound_meaning": "for every (u, v) of a piece, ||S(u, v) - R(u, v)|| <= bound, R the piece's ruled surface "
        "(Elber 1992, (5.5), exact from the control nets)",
        "distortion_meaning": "largest relative change of a quad edge, diagonal or cross segment (at 1/4, 1/2, 3/4 "
        "of the rulings) between the ruled piece and its flat image (measured, floats)",
        "units": "model units, drawn as mm",
        "pieces": pieces,
    }


__all__ = ["MAX_RULINGS", "Layout", "Placed", "arrange", "layout", "report", "to_dxf", "to_svg"]
