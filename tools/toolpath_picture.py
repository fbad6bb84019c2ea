"""Draw the README's toolpath picture, ``docs/toolpath.png``: the tool-tip paths of ``symgeom toolpath`` over
``examples/toolpath-bump.json`` (R = 3, H = 0.25), with the rapids' lifts around the dimple it cannot reach.

Run from the repository root: ``python tools/toolpath_picture.py`` (needs matplotlib).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from symgeom import io
from symgeom.analysis.offset_surface import as_bspline_surface
from symgeom.bezier.floateval import evaluate_grid
from symgeom.cli.main import main
from symgeom.machining.gcode import parse

ROOT = Path(__file__).resolve().parents[1]


def draw(out: Path = ROOT / "docs" / "toolpath.png") -> Path:
    example = ROOT / "examples" / "toolpath-bump.json"
    with tempfile.TemporaryDirectory() as tmp:
        nc = Path(tmp) / "bump.nc"
        argv = ["toolpath", "--input", str(example), "--tool-radius", "3", "--scallop", "0.25"]
        if main([*argv, "--check-samples", "0", "-o", str(nc)]) != 0:
            raise SystemExit("symgeom toolpath failed")
        moves = parse(nc.read_text())
    S = as_bspline_surface(io.load(example))
    fig = plt.figure(figsize=(9, 6))
    ax = fig.add_subplot(111, projection="3d")
    s = np.linspace(0, 1, 25)
    for _, P in S.bezier_patches():
        X = evaluate_grid(P.float_control_net(), P.rational, [s, s])
        ax.plot_surface(X[..., 0], X[..., 1], X[..., 2], color="0.85", alpha=0.5, linewidth=0)
    run: list = []
    for kind, a, b in moves:
        if kind == "G1" and a[:2] != b[:2]:
            run.append(b)
        elif run:
            r = np.array(run)
            ax.plot(r[:, 0], r[:, 1], r[:, 2], color="tab:blue", linewidth=0.6)
            run = []
        if kind == "G0" and a[2] < b[2] and a[:2] == b[:2]:
            ax.plot([a[0]], [a[1]], [a[2]], "o", color="tab:red", markersize=2)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    ax.set_title(
        "symgeom toolpath: tool-tip paths (blue) and lifts (red): ends of passes, and the dimple\n"
        "of concave radius about 1.8 < R = 3 that the ball cannot reach"
    )
    ax.view_init(elev=35, azim=-60)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    return out


if __name__ == "__main__":
    print(draw())
