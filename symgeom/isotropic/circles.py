"""i-M circles: non-isotropic lines, vertical parabolas, ellipses with a circular top view (Dahl 2014, sec. 1.2).

"The intersection of two i-M spheres is an i-M circle, and is either a non-isotropic line, a vertical parabola,
or an ellipse whose top view is a circle." In the Blaschke model (:mod:`symgeom.isotropic.blaschke`) an i-M
circle is the conic ``B cap P`` of a 2-plane P of P^4 that does not pass through the vertex of B; the i-M
spheres through it are the pencil of hyperplanes containing P.

**The test** (:func:`classify_curve`). A rational curve C of R^3_{++0} is an i-M circle iff sigma(C) spans a
2-plane P (rank 3) not through VERTEX. The kind is read off from P cap l, with l the line through VERTEX and
INFINITY (the image of the vertical direction): INFINITY in P -- a line (all members of the pencil are planes,
k = 0); another point of l -- a vertical parabola (all i-M spheres of the pencil have the same k); P cap l
empty -- an ellipse with circular top view. A vertical line spans only a line of P^4 (rank 2); any other conic
spans more than a plane. Over a field with parameters (a family of curves) the test is generic in them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.field import Scalar, exact, shrink, sqrt_of
from symgeom.exact.grammar import number_to_string as ns
from symgeom.exact.vectors import add, sign, sub
from symgeom.isotropic.blaschke import sigma, sigma_map
from symgeom.isotropic.linalg import coefficient_rows, nullspace, rank
from symgeom.isotropic.polymap import PolyVector
from symgeom.isotropic.spheres import IMSphere

KINDS = ("line", "parabola", "ellipse")


@dataclass
class IMCircle:
    """An i-M circle: its kind, a rational parametrization ``curve`` (homogeneous, one variable) and two
    hyperplanes of P^4 spanning the pencil of i-M spheres through it."""

    kind: str
    curve: PolyVector
    pencil: tuple[tuple[Scalar, ...], tuple[Scalar, ...]]
    info: dict = field(default_factory=dict)

    # -- the pencil ------------------------------------------------------------------------------------------
    def spheres(self) -> tuple[IMSphere, IMSphere]:
        """Two distinct i-M spheres through the circle (members of the pencil with h_3 != 0)."""
        return _sphere_pair(*self.pencil)

    def member(self, lam: Any, mu: Any) -> tuple[Scalar, ...]:
        h, g = self.pencil
        a, b = exact(lam), exact(mu)
        return tuple(shrink(a * x + b * y) for x, y in zip(h, g))

    def _combination(self, index: int) -> tuple[Scalar, ...]:
        """The member of the pencil whose coordinate ``index`` vanishes (3: the vertical cylinder or plane,
        4: the plane k = 0)."""
        h, g = self.pencil
        if g[index] == 0:
            return g
        return self.member(g[index], -h[index])

    def plane(self) -> tuple[Scalar, Scalar, Scalar]:
        """(p, q, r) of the non-isotropic plane z = p x + q y + r containing a line or an ellipse."""
        if self.kind == "parabola":
            raise InputError("a vertical parabola lies in a vertical plane; see vertical_plane()")
        c = self._combination(4)
        s = IMSphere.from_hyperplane(c)
        return (s.alpha, s.beta, s.gamma0)

    def vertical_plane(self) -> tuple[Scalar, Scalar, Scalar]:
        """(a, b, e) of the vertical plane a x + b y + e = 0 of a vertical parabola (or of a line)."""
        if self.kind == "ellipse":
            raise InputError("an ellipse lies on a vertical cylinder, not in a vertical plane")
        c = self._combination(3)
        return (c[1], c[2], c[0])

    def top_view(self) -> tuple[tuple[Scalar, Scalar], Scalar]:
        """Centre and squared radius of the top-view circle of an ellipse."""
        if self.kind != "ellipse":
            raise InputError("only an ellipse has a circular top view")
        c = self._combination(3)  # h0 + h1 x + h2 y + h_inf (x^2 + y^2) / 2 = 0
        h0, h1, h2, _, hi = c
        cx, cy = shrink(-h1 / hi), shrink(-h2 / hi)
        return (cx, cy), shrink(cx * cx + cy * cy - 2 * h0 / hi)

    def parabola_k(self) -> Scalar:
        """The common k of the i-M spheres through a vertical parabola (its 'curvature' z'' / 2 in arc length)."""
        if self.kind != "parabola":
            raise InputError("only a vertical parabola has a common k")
        return self.spheres()[0].k

    def contains(self, p: Sequence[Any]) -> bool:
        x = [exact(v) for v in p]
        s1, s2 = self.spheres()
        return s1.contains(x) and s2.contains(x)

    def describe(self) -> dict:
        d: dict[str, Any] = {"kind": self.kind}
        if self.kind == "ellipse":
            (cx, cy), r2 = self.top_view()
            p, q, r = self.plane()
            d.update(
                plane=f"z = {ns(p)}*x + {ns(q)}*y + {ns(r)}",
                top_view_centre=[ns(cx), ns(cy)],
                top_view_radius_squared=ns(r2),
            )
        elif self.kind == "parabola":
            a, b, e = self.vertical_plane()
            d.update(vertical_plane=f"{ns(a)}*x + {ns(b)}*y + {ns(e)} = 0", k=ns(self.parabola_k()))
        else:
            P, Q = self.curve.point(0), self.curve.point(1)
            d.update(point=[ns(x) for x in P], direction=[ns(shrink(b - a)) for a, b in zip(P, Q)])
        return d


# ------------------------------------------------------------------------------------------------------------
# the test
# ------------------------------------------------------------------------------------------------------------


@dataclass
class CurveTest:
    """The verdict of :func:`classify_curve`: ``circle`` is the i-M circle, or None with ``reason``."""

    circle: IMCircle | None
    reason: str
    span_rank: int

    @property
    def is_circle(self) -> bool:
        return self.circle is not None


def _as_curve(C: Any, variable: str = "s") -> PolyVector:
    from symgeom.bezier import BezierCurve

    if isinstance(C, PolyVector):
        if len(C.variables) != 1 or len(C) != 4:
            raise InputError("a curve of R^3_{++0} is four homogeneous coordinates in one variable")
        return C
    if isinstance(C, BezierCurve):
        return PolyVector.from_bezier(C, (variable,))
    if isinstance(C, (list, tuple)) and len(C) == 3:
        return PolyVector.from_functions(C, (variable,))
    raise InputError("a curve is a PolyVector, a BezierCurve or three rational functions of one variable")


def classify_curve(C: Any, variable: str = "s") -> CurveTest:
    """Is the rational curve C an i-M circle, and of which kind? (See the module docstring.)

    >>> classify_curve(["s", "s", "s**2"]).circle.kind, is_im_circle(["s", "s**2", "s**3"])
    ('parabola', False)
    """
    Cv = _as_curve(C, variable)
    if Cv.coords[0].is_zero() and all(c.is_zero() for c in Cv.coords):
        raise InputError("the zero vector is not a curve")
    S = sigma_map(Cv)
    rows = coefficient_rows(S, Cv.variables[0])
    r = rank(rows)
    if r <= 1:
        return CurveTest(None, "the curve is a point", r)
    if r == 2:
        return CurveTest(None, "sigma(C) is a line of P^4: C is a vertical (isotropic) line", r)
    if r > 3:
        return CurveTest(None, f"sigma(C) spans a {r - 1}-dimensional subspace of P^4, not a plane", r)
    hyp = nullspace(rows, 5)
    h, g = hyp
    if h[3] == 0 and g[3] == 0:
        return CurveTest(None, "the plane of sigma(C) passes through the vertex of B: a pair of vertical lines", r)
    det = shrink(h[3] * g[4] - h[4] * g[3])
    if det != 0:
        kind = "ellipse"
    elif h[4] == 0 and g[4] == 0:
        kind = "line"
    else:
        kind = "parabola"
    return CurveTest(IMCircle(kind, Cv, (tuple(h), tuple(g))), f"an i-M circle ({kind})", r)


def is_im_circle(C: Any, variable: str = "s") -> bool:
    return classify_curve(C, variable).is_circle


# ------------------------------------------------------------------------------------------------------------
# construction
# ------------------------------------------------------------------------------------------------------------


def _finish(kind: str, coords: Sequence[Any], variable: str = "s") -> IMCircle:
    C = PolyVector.from_functions(coords, (variable,), homogeneous=True).primitive()
    t = classify_curve(C, variable)
    if t.circle is None or t.circle.kind != kind:  # pragma: no cover - the constructions are exact
        raise DegenerateConfigurationError(f"the construction did not give an i-M {kind}: {t.reason}")
    return t.circle


def ellipse(centre: Sequence[Any], radius_squared: Any, plane: Sequence[Any], variable: str = "s") -> IMCircle:
    """The i-M circle in the plane z = p x + q y + r whose top view has the given centre and radius^2 > 0,
    parametrized by the rational circle (1 - s^2, 2 s)/(1 + s^2) (a square root of radius^2 is adjoined if
    needed)."""
    cx, cy = (exact(v) for v in centre)
    r2 = exact(radius_squared)
    if sign(r2) <= 0:
        raise DegenerateConfigurationError(f"the top-view radius^2 {r2} is not positive: no real i-M circle")
    rho, _ = sqrt_of(r2)
    p, q, r = (exact(v) for v in plane)
    s = exact(variable)
    w = 1 + s * s
    X = cx * w + rho * (1 - s * s)
    Y = cy * w + rho * 2 * s
    return _finish("ellipse", [w, X, Y, p * X + q * Y + r * w], variable)


def line(point: Sequence[Any], direction: Sequence[Any], variable: str = "s") -> IMCircle:
    """The non-isotropic line point + s direction (direction not vertical)."""
    P = [exact(v) for v in point]
    D = [exact(v) for v in direction]
    if D[0] == 0 and D[1] == 0:
        raise DegenerateConfigurationError("a vertical (isotropic) line is not an i-M circle")
    s = exact(variable)
    return _finish("line", [1, *(a + s * b for a, b in zip(P, D))], variable)


def parabola(point: Sequence[Any], direction: Sequence[Any], k: Any, slope: Any = 0, variable: str = "s") -> IMCircle:
    """The vertical parabola through ``point`` in the vertical plane of the horizontal ``direction`` (d_x, d_y):
    (x, y) = point + s d, z = z_0 + slope s + k |d|^2 s^2 (k != 0: the common k of its i-M spheres)."""
    P = [exact(v) for v in point]
    dx, dy = (exact(v) for v in direction)
    kk = exact(k)
    if dx == 0 and dy == 0:
        raise InputError("the direction of a vertical parabola's plane must be horizontal and nonzero")
    if kk == 0:
        raise DegenerateConfigurationError("k = 0 gives a line, not a parabola")
    s = exact(variable)
    z = P[2] + exact(slope) * s + kk * (dx * dx + dy * dy) * s * s
    return _finish("parabola", [1, P[0] + s * dx, P[1] + s * dy, z], variable)


def from_spheres(S1: IMSphere, S2: IMSphere, variable: str = "s") -> IMCircle:
    """The intersection of two i-M spheres (real and non-degenerate, else DegenerateConfigurationError)."""
    dk = S1.k - S2.k
    da, db, dg = S1.alpha - S2.alpha, S1.beta - S2.beta, S1.gamma0 - S2.gamma0
    if dk != 0:
        cx, cy = shrink(-da / (2 * dk)), shrink(-db / (2 * dk))
        r2 = shrink(cx * cx + cy * cy - dg / dk)
        # the plane of the pencil: S1 - k1/dk (S1 - S2)
        lam = S1.k / dk
        plane = (shrink(S1.alpha - lam * da), shrink(S1.beta - lam * db), shrink(S1.gamma0 - lam * dg))
        if sign(r2) <= 0:
            raise DegenerateConfigurationError("the two i-M spheres do not meet in a real i-M circle")
        return ellipse((cx, cy), r2, plane, variable)
    if da == 0 and db == 0:
        raise DegenerateConfigurationError("the i-M spheres are equal or disjoint (parallel)")
    # vertical plane da x + db y + dg = 0: point on it and direction (-db, da)
    nn = da * da + db * db
    x0, y0 = shrink(-dg * da / nn), shrink(-dg * db / nn)
    z0 = S1.height(x0, y0)
    d = (shrink(-db), shrink(da))
    slope = shrink(2 * S1.k * (x0 * d[0] + y0 * d[1]) + S1.alpha * d[0] + S1.beta * d[1])
    if S1.k == 0:
        return line((x0, y0, z0), (d[0], d[1], slope), variable)
    return parabola((x0, y0, z0), d, S1.k, slope, variable)


def through_points(p1: Sequence[Any], p2: Sequence[Any], p3: Sequence[Any], variable: str = "s") -> IMCircle:
    """The unique i-M circle through three points (no two on a vertical line, not on one vertical line)."""
    P = [[exact(v) for v in p] for p in (p1, p2, p3)]
    for i in range(3):
        for j in range(i + 1, 3):
            if P[i][0] == P[j][0] and P[i][1] == P[j][1]:
                raise DegenerateConfigurationError(
                    "two of the points lie on a vertical line: no i-M circle passes through them"
                )
    # the i-M spheres through the three points: hyperplanes h with h . sigma(p_i) = 0
    rows = [list(sigma([1, *p])) for p in P]
    hyp = nullspace(rows, 5)
    if len(hyp) != 2:  # pragma: no cover - distinct top views give independent conditions
        raise DegenerateConfigurationError("the points do not determine an i-M circle")
    return from_spheres(*_sphere_pair(*hyp), variable)


def _sphere_pair(h: Sequence[Scalar], g: Sequence[Scalar]) -> tuple[IMSphere, IMSphere]:
    """Two distinct i-M spheres of the pencil of hyperplanes h, g (members with h_3 != 0)."""
    cands = [h, g, add(h, g), sub(h, g)]
    good = [c for c in cands if c[3] != 0]
    return IMSphere.from_hyperplane(good[0]), IMSphere.from_hyperplane(good[1])


__all__ = [
    "KINDS",
    "CurveTest",
    "IMCircle",
    "classify_curve",
    "ellipse",
    "from_spheres",
    "is_im_circle",
    "line",
    "parabola",
    "through_points",
]
