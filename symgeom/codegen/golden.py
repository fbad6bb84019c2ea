"""The fixed inputs whose generated code (and one oracle) is checked in under ``tests/codegen/golden/``.

Every printer, strategy and input kind appears at least once in :data:`CASES`, the elliptic plane/cone blend of
Dahl 2014, Fig. 2.6 (``symgeom blend plane-cone --spine elliptic --a 5 --b 3 --R 1 --v0 7/20``) on all four
targets. Rendering needs no compiler. The tests compare the files byte for byte;
``python -m pytest tests/codegen --update-golden`` rewrites them after an intended change.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.codegen.backends import backend
from symgeom.codegen.expression import Expression
from symgeom.codegen.kernel import build_kernel
from symgeom.codegen.oracle import oracle


@dataclass(frozen=True)
class GoldenCase:
    name: str
    make: Callable[[], Any]
    quantity: str
    strategy: str
    targets: tuple[str, ...]
    oracle: tuple[str, ...] = ()


def _blend():
    from symgeom.blends.plane_cone import plane_cone_blend

    return plane_cone_blend("elliptic", 5, 3, 1, "7/20").surface


def _quarter_circle():
    return BezierCurve([[1, 1, 0], [1, 1, 1], [2, 0, 2]], rational=True)


def _bspline_curve():
    return BSplineCurve(3, [0, 0, 0, 0, "1/3", "1/2", 1, 1, 1, 1], [[0, 0], [1, 2], [3, 1], [4, 4], [5, 0], [6, 1]])


def _bspline_surface():
    # 4 x 4 control points for knot vectors with one interior knot at degree 2
    z = [[(a * b + a - b) % 3 for b in range(3)] for a in range(3)]
    pts = [[[i, j, z[min(i, 2)][min(j, 2)] + (i + j) % 2] for j in range(4)] for i in range(4)]
    return BSplineSurface((2, 2), ([0, 0, 0, "1/2", 1, 1, 1], [0, 0, 0, "2/5", 1, 1, 1]), pts)


BICUBIC = [
    [[0, 0, 0], [1, 0, "1/2"], [2, 0, "1/3"], [3, 0, 0]],
    [[0, 1, "1/4"], [1, 1, 1], [2, 1, "3/2"], [3, 1, "-1/5"]],
    [[0, 2, "-1/3"], [1, 2, 2], [2, 2, "5/4"], [3, 2, "1/7"]],
    [[0, 3, 0], [1, 3, "2/3"], [2, 3, "-1/2"], [3, 3, 1]],
]


def _expression():
    return Expression(
        ["u**2 - 3*u*v + 1/3", "u*v/(1 + u**2 + v**2)"], ["u", "v"], [["0", "1"], ["-1/2", "2"]], ["f", "g"]
    )


CASES = {
    c.name: c
    for c in [
        GoldenCase("blend_elliptic", _blend, "point", "auto", ("c", "numpy", "cuda", "rust"), ("point", "curvature")),
        GoldenCase("quarter_circle", _quarter_circle, "point", "auto", ("c", "numpy"), ("point", "d1", "curvature")),
        GoldenCase("bspline_cubic", _bspline_curve, "point", "de-casteljau", ("c", "numpy", "rust")),
        GoldenCase("bspline_surface", _bspline_surface, "point", "horner", ("c",)),
        GoldenCase("bicubic_knum", lambda: BezierSurface(BICUBIC), "gaussian-curvature-numerator", "factored", ("c",)),
        GoldenCase("expression_field", _expression, "point", "factored", ("c", "numpy")),
    ]
}


def render_case(name: str) -> dict[str, str]:
    """{file name: text} of one golden case (every target, and the oracle when the case has one).

    >>> sorted(render_case("bspline_cubic"))
    ['bspline_cubic.c', 'bspline_cubic.h', 'bspline_cubic.py', 'bspline_cubic.rs']
    """
    case = CASES[name]
    obj = case.make()
    kernel = build_kernel(obj, case.quantity, case.strategy)
    files = {f: text for t in case.targets for f, text in backend(t).render(kernel, name).items()}
    if case.oracle:
        files["oracle.json"] = json.dumps(oracle(obj, 8, 0, 20, case.oracle), indent=1) + "\n"
    return files


__all__ = ["CASES", "GoldenCase", "render_case"]
