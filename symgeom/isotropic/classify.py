"""Classification of quadrics of R^3_{++0} under the isotropic isometries (Dahl 2014, sec. 5.2 / 5.5, derived).

**Invariants.** With Q = w^T A w + 2 z b . w + gamma z^2 + ... (``symgeom.isotropic.quadric``):

* Case I, gamma != 0: the shear z -> z + (b . w)/gamma removes b; the Schur complement S = A - b b^T / gamma
  then transforms by rotations only, so the inertia of S / gamma, the rank of S, and after completing squares
  the sign of the constant relative to gamma are invariants;
* Case II, gamma = 0, b != 0 ("semi-vertical": the vertical direction lies on the quadric's conic at infinity
  but is not singular there): alpha = d^T A d with d perpendicular to b, then the constant;
* Case III, gamma = 0, b = 0 (z occurs linearly): the inertia of A if z occurs, else the affine type of the
  top-view conic (vertical cylinders).

:func:`classify` runs the decision tree, then normalizes step by step with exact isometries (shear, translation,
rotation to principal axes, reflections, vertical scaling) to the template of :mod:`symgeom.isotropic.forms`
and checks exactly that ``canonical = mu * (Q o g^{-1})``. A rotation to principal axes needs cos(theta) =
sqrt((1 + cos 2 theta)/2) with cos 2 theta in Q(sqrt D), D the discriminant of the 2 x 2 block: when D is not
a square that is a nested radical, which the exact fields do not hold; the step is then a
:class:`PrincipalAxes` rotation, exact on quadrics (the quadratic form only needs cos^2, sin^2, cos sin) and
given to the user as nested radicals (sympy) -- the composite isometry is then not an
:class:`~symgeom.isotropic.space.IsotropicIsometry` object.

:func:`enumerate_types` walks every leaf of the tree with a unit representative and keeps the real irreducible
surfaces by an independent exact test (rank and inertia of the 4 x 4 matrix): the count of canonical forms is
computed, not listed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from symgeom.errors import DegenerateConfigurationError, FieldError, InputError, NotRationalError, VerificationError
from symgeom.exact.field import Scalar, exact, shrink, sqrt_of, to_sympy
from symgeom.exact.grammar import number_to_string
from symgeom.exact.vectors import dot, norm2
from symgeom.exact.vectors import sign as sign_of
from symgeom.isotropic.forms import CanonicalForm, form
from symgeom.isotropic.quadric import Quadric, binary_form, inertia, matrix_rank
from symgeom.isotropic.space import IsotropicIsometry

# ------------------------------------------------------------------------------------------------------------
# steps
# ------------------------------------------------------------------------------------------------------------


@dataclass
class PrincipalAxes:
    """Rotation about z by theta with exact (cos 2 theta, sin 2 theta) in Q(sqrt D): cos theta = sqrt((1 +
    cos 2 theta)/2) >= 0 may be a nested radical. Acts exactly on quadrics without x, y-linear and xz, yz
    terms; :meth:`as_isometry` gives the exact isometry when cos 2 theta is rational."""

    cos2: Scalar
    sin2: Scalar

    def transform(self, Q: Quadric) -> Quadric:
        M = Q.M
        if any(M[0][i] != 0 for i in (1, 2)) or any(M[i][3] != 0 for i in (1, 2)):
            raise InputError("PrincipalAxes acts exactly only on quadrics without x, y-linear and xz, yz terms")
        a, b, c = M[1][1], M[1][2], M[2][2]
        cc, ss, cs = (1 + self.cos2) / 2, (1 - self.cos2) / 2, self.sin2 / 2
        a2 = shrink(a * cc + 2 * b * cs + c * ss)
        b2 = shrink((c - a) * cs + b * self.cos2)
        c2 = shrink(a * ss - 2 * b * cs + c * cc)
        N = [list(r) for r in M]
        N[1][1], N[1][2], N[2][1], N[2][2] = a2, b2, b2, c2
        return Quadric(N)

    def as_isometry(self) -> IsotropicIsometry | None:
        """The exact rotation if cos theta, sin theta lie in a field symgeom holds (cos 2 theta rational)."""
        try:
            c, _ = sqrt_of(shrink((1 + self.cos2) / 2))
            s, _ = sqrt_of(shrink((1 - self.cos2) / 2))
        except Exception:
            return None
        c, s = shrink(c), shrink(-s if sign_of(self.sin2) < 0 else s)
        # the new coordinates are R^T w with R = rotation by theta
        return IsotropicIsometry(rotation=((c, s), (-s, c)))

    def sympy_matrix(self):
        import sympy

        C, S = to_sympy(self.cos2), to_sympy(self.sin2)
        c = sympy.sqrt((1 + C) / 2)
        s = sympy.sign(S) * sympy.sqrt((1 - C) / 2) if S != 0 else sympy.sqrt((1 - C) / 2)
        return sympy.Matrix([[c, s], [-s, c]])


@dataclass
class NestedScaling:
    """Vertical scaling z -> c z with c = sqrt(c2), c2 in Q(sqrt D) not a square there (a nested radical).
    Acts exactly on quadrics without xz, yz and z-linear terms (only c^2 enters)."""

    c2: Scalar

    def transform(self, Q: Quadric) -> Quadric:
        M = Q.M
        if any(M[i][3] != 0 for i in (0, 1, 2)):
            raise InputError("NestedScaling acts exactly only on quadrics without xz, yz and z terms")
        N = [list(r) for r in M]
        N[3][3] = shrink(M[3][3] / self.c2)
        return Quadric(N)


@dataclass
class Step:
    """One normalization step: an exact isometry (or a :class:`PrincipalAxes` rotation) and what it does."""

    what: str
    isometry: IsotropicIsometry | None = None
    rotation: PrincipalAxes | None = None
    scaling: NestedScaling | None = None

    def apply(self, Q: Quadric) -> Quadric:
        if self.isometry is not None:
            return Q.transform(self.isometry)
        return (self.scaling or self.rotation).transform(Q)

    def to_json(self) -> dict:
        import sympy

        d: dict[str, Any] = {"step": self.what}
        if self.isometry is not None:
            d["isometry"] = self.isometry.to_json()
        elif self.scaling is not None:
            d["vertical_scaling"] = {
                "c": sympy.sstr(sympy.sqrt(to_sympy(self.scaling.c2))),
                "note": "z -> c z; c is a nested radical, outside symgeom's exact fields",
            }
        else:
            d["rotation"] = {
                "cos_2theta": number_to_string(self.rotation.cos2),
                "sin_2theta": number_to_string(self.rotation.sin2),
                "matrix_xy": [[sympy.sstr(x) for x in row] for row in self.rotation.sympy_matrix().tolist()],
                "note": "(x, y) -> matrix_xy (x, y); cos theta is a nested radical, outside symgeom's exact fields",
            }
        return d


# ------------------------------------------------------------------------------------------------------------
# the result
# ------------------------------------------------------------------------------------------------------------


@dataclass
class Classification:
    """The canonical form of a quadric: ``canonical = scale * (quadric o g^{-1})`` with g the composition of
    ``steps`` (``isometry`` when every step is an exact IsotropicIsometry)."""

    quadric: Quadric
    form: CanonicalForm
    parameters: dict[str, Scalar]
    canonical: Quadric
    steps: list[Step]
    scale: Scalar
    leaf: tuple
    isometry: IsotropicIsometry | None = None
    special: list[str] = field(default_factory=list)

    def to_json(self) -> dict:
        ns = number_to_string
        return {
            "input": str(self.quadric),
            "form": self.form.to_json(),
            "parameters": {k: ns(v) for k, v in self.parameters.items()},
            "canonical_equation": f"{self.canonical} = 0",
            "special_member": self.special,
            "invariant_leaf": [str(x) for x in self.leaf],
            "steps": [s.to_json() for s in self.steps],
            "isometry": self.isometry.to_json() if self.isometry is not None else None,
            "scale": ns(self.scale),
            "verified": "canonical = scale * (input o g^{-1}) exactly",
        }


# ------------------------------------------------------------------------------------------------------------
# the decision tree
# ------------------------------------------------------------------------------------------------------------


def real_surface_type(Q: Quadric, sign: Callable[[Scalar], int] = sign_of) -> str:
    """An exact test independent of the classifier: 'surface' for a real irreducible quadric surface, else a
    reason ('pair of planes', 'no real points', 'a single point', 'a line', ...), from the rank and inertia of the
    4 x 4 matrix and of the quadratic part."""
    r = matrix_rank(Q.M)
    if r <= 2:
        return "reducible: a pair of planes (real, complex conjugate or double)"
    pos, neg, _ = inertia(Q.M, sign)
    if (pos, neg) in ((4, 0), (0, 4)):
        return "no real points (an imaginary quadric)"
    if (pos, neg) in ((3, 0), (0, 3)):
        # an imaginary cone (vertex real) or imaginary cylinder (vertex at infinity)
        A3 = [row[1:] for row in Q.M[1:]]
        if matrix_rank(A3) == 3:
            return "a single real point (an imaginary cone)"
        return "a real line or no real points (an imaginary cylinder)"
    return "surface"


def leaf_of(Q: Quadric, sign: Callable[[Scalar], int] = sign_of) -> tuple:
    """The invariant leaf of the decision tree (see the module docstring)."""
    A, b, g = Q.A, Q.b, Q.gamma
    if sign(g) != 0:
        sg = sign(g)
        p, m = inertia([[shrink(A[i][j] - b[i] * b[j] / g) for j in range(2)] for i in range(2)], sign)[:2]
        if sg < 0:
            p, m = m, p
        Q1 = _case_I(Q, sign).Q
        if p + m == 2:
            return ("I", 2, (p, m), sign(Q1((*_centre(Q1), 0))) * sg)
        if p + m == 1:
            has_lin, fsign = _rank1_linear(Q1, sign)
            return ("I", 1, 1 if p else -1, "linear" if has_lin else fsign * sg)
        if Q1.linear[0] != 0 or Q1.linear[1] != 0:
            return ("I", 0, "linear")
        return ("I", 0, sign(Q1.constant) * sg)
    if b[0] != 0 or b[1] != 0:
        n, kind = _case_II(Q, sign)
        if binary_form(A, (shrink(-b[1]), b[0])) != 0:
            return ("II", "alpha", -sign(n.Q.constant))  # y^2 + x z + c = 0 after normalization: d = -c
        return ("II", "no-alpha", kind)
    if Q.linear[2] != 0:
        p, m = inertia(A, sign)[:2]
        if p + m == 2:
            return ("III", "z", "definite" if p * m == 0 else "indefinite")
        return ("III", "z", "rank 1")
    return ("III", "no-z", _conic_type(Q, sign))


def _conic_type(Q: Quadric, sign) -> str:
    M3 = [[Q.M[i][j] for j in (0, 1, 2)] for i in (0, 1, 2)]
    r3 = matrix_rank(M3)
    p, n = inertia(Q.A, sign)[:2]
    if p + n == 2:
        if r3 == 3:
            P3, N3, _ = inertia(M3, sign)
            if p * n:
                return "hyperbola"
            return "ellipse" if (P3, N3) in ((2, 1), (1, 2)) else "imaginary ellipse"
        return "two intersecting lines" if p * n else "a point (two complex lines)"
    if r3 == 3:
        return "parabola"
    P3, N3, _ = inertia(M3, sign)
    if r3 == 2:
        return "two parallel lines" if P3 and N3 else "two imaginary parallel lines"
    return "a double line"


def _centre(Q: Quadric) -> tuple[Scalar, Scalar]:
    """The centre (x0, y0) of the top view, 2 A w + e = 0 (the 2 x 2 block invertible)."""
    A, e = Q.A, Q.linear
    det = shrink(A[0][0] * A[1][1] - A[0][1] * A[1][0])
    x0 = shrink(-(A[1][1] * e[0] - A[0][1] * e[1]) / (2 * det))
    y0 = shrink(-(-A[1][0] * e[0] + A[0][0] * e[1]) / (2 * det))
    return x0, y0


def _row(A) -> tuple[Scalar, Scalar]:
    """A nonzero row of a rank-1 2 x 2 block."""
    return (A[0][0], A[0][1]) if (A[0][0] != 0 or A[0][1] != 0) else (A[1][0], A[1][1])


def _rank1_linear(Q: Quadric, sign) -> tuple[bool, int]:
    """For a rank-1 2 x 2 block: is there a linear term along the kernel; else the sign of the constant after
    completing the square."""
    A, e = Q.A, Q.linear[:2]
    v = _row(A)
    if dot(e, (shrink(-v[1]), v[0])) != 0:
        return True, 0
    lam, vv, ev = shrink(A[0][0] + A[1][1]), norm2(v), dot(e, v)
    # Q = lam (v.w)^2/|v|^2 + (e.v/|v|^2)(v.w) + f: constant after completing = f - (e.v)^2/(4 lam |v|^2)
    return False, sign(shrink(Q.constant - ev * ev / (4 * lam * vv)))


def _abs(x: Scalar, sign) -> Scalar:
    return shrink(x if sign(x) >= 0 else -x)


def _semi_axes(Q: Quadric, sy: int) -> dict[str, Scalar]:
    """A2, B2 of x^2/A2 + sy y^2/B2 + ... (the coefficient of x^2 positive)."""
    return {"A2": shrink(1 / Q.A[0][0]), "B2": shrink(sy / Q.A[1][1])}


# ------------------------------------------------------------------------------------------------------------
# the normalization
# ------------------------------------------------------------------------------------------------------------


_TO_VERTEX = ("translation in x removing the constant", "reflection in the plane x = 0")


class _Normalizer:
    """A quadric on its way to its canonical form: the current equation ``Q`` and the steps taken so far."""

    def __init__(self, Q: Quadric, sign: Callable[[Scalar], int]):
        self.Q, self.sign, self.steps = Q, sign, []

    def apply(self, what: str, g: IsotropicIsometry) -> Quadric:
        if not g.is_identity():
            self.steps.append(Step(what, isometry=g))
            self.Q = self.Q.transform(g)
        return self.Q

    def translate(self, what: str, x: Any = 0, y: Any = 0, z: Any = 0) -> Quadric:
        return self.apply(what, IsotropicIsometry.translation_by(shrink(x), shrink(y), shrink(z)))

    def shear(self, what: str, a: Any, b: Any) -> Quadric:
        return self.apply(what, IsotropicIsometry.vertical_shear(shrink(a), shrink(b)))

    def scale_z(self, what: str, c: Any) -> Quadric:
        return self.apply(what, IsotropicIsometry(scale=shrink(c)))

    def quarter_turn(self, what: str) -> Quadric:
        return self.apply(what, IsotropicIsometry(rotation=((0, 1), (-1, 0))))

    def scale(self, mu: Any) -> Quadric:
        """Multiply the equation by mu (not a step: the verification finds the total factor)."""
        self.Q = self.Q.scale(shrink(mu))
        return self.Q

    def to_vertex(self, k: Scalar, what: tuple[str, str] = _TO_VERTEX) -> None:
        """With e_x != 0: translate in x removing the constant, then reflect in x = 0 unless -e_x / k > 0."""
        ex = self.Q.linear[0]
        self.translate(what[0], x=self.Q.constant / ex)
        if self.sign(shrink(-ex / k)) < 0:
            self.apply(what[1], IsotropicIsometry.reflection_in_vertical_plane((1, 0)))

    def rotate_to(self, direction: tuple[Scalar, Scalar], what: str) -> Quadric:
        """Rotate about z so that the horizontal direction becomes the positive x axis (a radical
        sqrt(d_x^2 + d_y^2) is adjoined when needed)."""
        dx, dy = direction
        n, _ = sqrt_of(shrink(dx * dx + dy * dy))
        c, s = shrink(dx / n), shrink(dy / n)
        # new coordinates (x', y') = R^T (x, y), R's first column the unit direction
        return self.apply(what, IsotropicIsometry(rotation=((c, s), (-s, c))))

    def principal_axes(self, first: Callable[[Scalar, Scalar], bool]) -> Quadric:
        """Rotate the 2 x 2 block (no x, y-linear and xz, yz terms) to diag(l1, l2) with ``first(l1, l2)`` true."""
        A = self.Q.A
        a, b, c = A[0][0], A[0][1], A[1][1]
        if b == 0:
            return self.Q if first(a, c) else self.quarter_turn("quarter turn exchanging the x and y axes")
        r, _ = sqrt_of(shrink((a - c) ** 2 + 4 * b * b))
        eps = 1 if first(shrink((a + c + r) / 2), shrink((a + c - r) / 2)) else -1
        rot = PrincipalAxes(shrink(eps * (a - c) / r), shrink(eps * 2 * b / r))
        what, g = "rotation about z to the principal axes of the top view", rot.as_isometry()
        if g is not None:
            return self.apply(what, g)
        self.steps.append(Step(what + " (nested radical)", rotation=rot))
        self.Q = rot.transform(self.Q)
        return self.Q

    def scale_z_to(self, target: int) -> Quadric:
        """Vertical scaling (with a reflection if needed) making the z^2 coefficient ``target``: z -> c z with
        c^2 = gamma / target."""
        c2 = shrink(self.Q.gamma / target)
        if self.sign(c2) <= 0:  # pragma: no cover - callers pass targets of the right sign
            raise VerificationError("internal: vertical scaling to a target of the wrong sign")
        try:
            c, _ = sqrt_of(c2)
        except NotRationalError:
            self.steps.append(Step("vertical scaling (nested radical)", scaling=NestedScaling(c2)))
            self.Q = self.steps[-1].apply(self.Q)
            return self.Q
        # Q(x, y, z) with z = z'/c: gamma z^2 = (gamma / c^2) z'^2 = target z'^2
        return self.scale_z("vertical scaling", c)


def _case_I(Q: Quadric, sign) -> _Normalizer:
    """Shear away b, complete the square in z: Q = w^T S w + e . w + gamma z^2 + f."""
    n = _Normalizer(Q, sign)
    g, b = Q.gamma, Q.b
    n.shear("vertical shear removing the xz, yz terms", b[0] / g, b[1] / g)
    n.translate("vertical translation completing the square in z", z=n.Q.linear[2] / (2 * g))
    return n


def _case_II(Q: Quadric, sign) -> tuple[_Normalizer, str]:
    n = _Normalizer(Q, sign)
    beta = n.rotate_to((Q.b[0], Q.b[1]), "rotation taking b to the x axis").b[0]
    A = n.Q.A
    # z' = z + A11/(2 beta) x + A12/beta y
    n.shear("vertical shear removing the x^2 and xy terms", A[0][0] / (2 * beta), A[0][1] / beta)
    alpha, e = n.Q.A[1][1], n.Q.linear
    if alpha != 0:
        n.translate("translation to the centre", e[2] / (2 * beta), e[1] / (2 * alpha), e[0] / (2 * beta))
        n.scale_z("vertical scaling (with a reflection if negative) normalizing x z", 2 * beta / alpha)
        n.scale(1 / alpha)
        return n, "alpha"
    n.translate("translation removing the x and z terms", e[2] / (2 * beta), 0, e[0] / (2 * beta))
    ey, f = n.Q.linear[1], n.Q.constant
    if ey != 0:
        n.translate("translation in y removing the constant", y=f / ey)
        n.scale_z("vertical scaling normalizing x z = y", -2 * beta / ey)
        n.scale(-1 / ey)
        return n, "linear"
    if f == 0:
        return n, "zero"
    n.scale_z("vertical scaling normalizing x z = 1", -2 * beta / f)
    n.scale(-1 / f)
    return n, "const"


def classify(quadric: Any) -> Classification:
    """The canonical form of a quadric with exact numeric coefficients (see the module docstring). Raises
    :class:`DegenerateConfigurationError` for reducible, empty or degenerate quadrics (with the reason) and
    :class:`FieldError` for symbolic coefficients whose signs are unknown.

    >>> r = classify("x**2 + y**2 + 2*x*z + 2*z**2 - 1")  # sheared
    >>> r.form.key, {k: str(v) for k, v in r.parameters.items()}, [s.what for s in r.steps]
    ('ellipsoid', {'A2': '2', 'B2': '1'}, ['vertical shear removing the xz, yz terms', 'vertical scaling'])
    """
    Q = quadric if isinstance(quadric, Quadric) else Quadric.parse(quadric)
    if Q.parameters:
        raise FieldError(
            f"the quadric has symbolic parameters {Q.parameters}; the class depends on their signs -- substitute "
            "numbers first"
        )
    kind = real_surface_type(Q, sign_of)
    if kind != "surface":
        raise DegenerateConfigurationError(f"{Q} = 0 is not a real irreducible quadric surface: {kind}")
    leaf = leaf_of(Q, sign_of)
    steps, key, params = {"I": _normalize_I, "II": _normalize_II, "III": _normalize_III}[leaf[0]](Q, leaf, sign_of)
    F = form(key)
    canonical = F.quadric(params)
    # verify: canonical = mu * (Q transformed by the steps)
    T = Q
    for st in steps:
        T = st.apply(T)
    if not T.proportional(canonical):
        raise VerificationError(f"internal: the normalization of {Q} did not reach {canonical} (got {T})")
    mu = T.ratio(canonical)
    iso = None
    if all(st.isometry is not None for st in steps):
        iso = IsotropicIsometry()
        for st in steps:
            iso = st.isometry * iso
        if not Q.transform(iso).proportional(canonical):  # pragma: no cover - same computation
            raise VerificationError("internal: the composite isometry does not reach the canonical form")
    special = [name for name, vals in F.special if all(params.get(k) == exact(v) for k, v in vals.items())]
    return Classification(Q, F, params, canonical, steps, mu, leaf, iso, special)


def _normalize_I(Q: Quadric, leaf: tuple, sign):
    n = _case_I(Q, sign)
    g, rk = n.Q.gamma, leaf[1]
    if rk == 2:
        cx, cy = _centre(n.Q)
        c0 = n.translate("horizontal translation to the centre", -cx, -cy).constant
        (p, m), s0 = leaf[2], leaf[3]
        # divide so that gamma -> +1 relative; work with mu_i = lambda_i / gamma
        if (p, m) == (2, 0):  # ellipsoid: x^2/A2 + y^2/B2 + z^2 = 1, A2 >= B2 : x gets the smaller mu
            n.principal_axes(lambda l1, l2: sign(shrink((l2 - l1) / g)) >= 0)
            n.scale(-1 / c0)
            return n.steps, "ellipsoid", _semi_axes(n.scale_z_to(1), 1)
        if (p, m) == (0, 2):  # vertical forms: mu_i < 0
            n.principal_axes(lambda l1, l2: sign(shrink((l1 - l2) / g)) >= 0)
            if s0 == 0:
                n.scale(1 / n.Q.A[0][0])
                return n.steps, "vertical-cone", {"B2": shrink(1 / n.scale_z_to(-1).A[1][1])}
            n.scale(-s0 / c0)  # constant -> -s0: -1 (one sheet) for c0/gamma > 0
            Q5 = n.scale_z_to(-1)
            key = "vertical-one-sheet-hyperboloid" if Q5.constant == -1 else "vertical-two-sheet-hyperboloid"
            return n.steps, key, _semi_axes(Q5, 1)
        # mixed: x gets the mu with the sign of gamma
        n.principal_axes(lambda l1, l2: sign(shrink(l1 / g)) > 0)
        if s0 == 0:
            n.scale(1 / n.Q.A[0][0])
            return n.steps, "horizontal-cone", {"B2": shrink(-1 / n.scale_z_to(1).A[1][1])}
        n.scale(s0 / c0)  # constant -> s0: -1 (one sheet) for c0/gamma < 0
        Q5 = n.scale_z_to(1)
        key = "horizontal-one-sheet-hyperboloid" if Q5.constant == -1 else "horizontal-two-sheet-hyperboloid"
        return n.steps, key, _semi_axes(Q5, -1)
    if rk == 1:
        v = _row(n.Q.A)
        lam = n.rotate_to((shrink(-v[1]), v[0]), "rotation taking the kernel of the top view to x").A[1][1]
        n.translate("translation in y completing the square", y=n.Q.linear[1] / (2 * lam))
        if n.Q.linear[0] != 0:
            n.to_vertex(lam)
            n.scale(1 / lam)
            elliptic = sign(shrink(g / lam)) > 0
            Q6 = n.scale_z_to(1 if elliptic else -1)
            key = "horizontal-elliptic-paraboloid" if elliptic else "horizontal-hyperbolic-paraboloid"
            return n.steps, key, {"p": shrink(-Q6.linear[0] / 2)}
        Q4 = n.scale(-1 / n.Q.constant)
        # now (lam/-f) y^2 + (g/-f) z^2 - 1
        if sign(Q4.A[1][1]) > 0:
            elliptic = sign(Q4.gamma) > 0
            key = "horizontal-elliptic-cylinder" if elliptic else "upright-hyperbolic-cylinder"
            return n.steps, key, {"B2": shrink(1 / n.scale_z_to(1 if elliptic else -1).A[1][1])}
        return n.steps, "horizontal-hyperbolic-cylinder", {"B2": shrink(-1 / n.scale_z_to(1).A[1][1])}
    # rank 0: gamma z^2 + e . w + f
    e = n.Q.linear
    n.rotate_to((e[0], e[1]), "rotation taking the linear term to x")
    n.to_vertex(g)
    n.scale(-1 / n.Q.linear[0])
    n.scale_z_to(1)
    return n.steps, "horizontal-parabolic-cylinder", {}


def _normalize_II(Q: Quadric, leaf: tuple, sign):
    n, kind = _case_II(Q, sign)
    if kind != "alpha":
        return n.steps, "semi-vertical-hyperbolic-" + ("paraboloid" if kind == "linear" else "cylinder"), {}
    d = shrink(-n.Q.constant)
    if d == 0:
        return n.steps, "semi-vertical-cone", {}
    key = "semi-vertical-one-sheet-hyperboloid" if sign(d) > 0 else "semi-vertical-two-sheet-hyperboloid"
    return n.steps, key, {"d": _abs(d, sign)}


def _normalize_III(Q: Quadric, leaf: tuple, sign):
    n = _Normalizer(Q, sign)
    e = Q.linear
    if leaf[1] == "z":
        ez = e[2]
        n.apply(
            "vertical shear and translation absorbing the x, y-linear terms and the constant",
            IsotropicIsometry(shear=(shrink(e[0] / ez), shrink(e[1] / ez)), lift=shrink(Q.constant / ez)),
        )
        if leaf[2] == "rank 1":
            lam = n.rotate_to(_row(n.Q.A), "rotation taking the top-view axis to x").A[0][0]
            n.scale_z("vertical scaling normalizing z = x^2", -ez / lam)
            n.scale(1 / lam)
            return n.steps, "upright-parabolic-cylinder", {}
        Q2 = n.principal_axes(lambda l1, l2: sign(shrink(_abs(l1, sign) - _abs(l2, sign))) >= 0)
        lam1, lam2 = Q2.A[0][0], Q2.A[1][1]
        n.scale_z("vertical scaling (with a reflection if negative) normalizing z = x^2 + ...", -ez / lam1)
        n.scale(1 / lam1)
        a = shrink(lam2 / lam1)
        if sign(a) > 0:
            return n.steps, "vertical-elliptic-paraboloid", {"a": a}
        return n.steps, "vertical-hyperbolic-paraboloid", {"a": shrink(-a)}
    conic = leaf[2]
    if conic == "parabola":
        n.rotate_to(_row(Q.A), "rotation taking the top-view axis direction to x")
        # now lam x^2 + ex x + ey y + f: make it y^2 = 2 p x by a quarter turn
        lam = n.quarter_turn("quarter turn").A[1][1]
        n.translate("translation in y", y=n.Q.linear[1] / (2 * lam))
        n.to_vertex(lam, ("translation in x", "reflection in x = 0"))
        return n.steps, "vertical-parabolic-cylinder", {"p": shrink(-n.scale(1 / lam).linear[0] / 2)}
    cx, cy = _centre(Q)
    c0 = n.translate("translation to the centre", -cx, -cy).constant
    if conic == "ellipse":
        n.principal_axes(lambda l1, l2: sign(shrink((l2 - l1) / -c0)) >= 0)
        return n.steps, "vertical-elliptic-cylinder", _semi_axes(n.scale(-1 / c0), 1)
    n.principal_axes(lambda l1, l2: sign(shrink(l1 / -c0)) > 0)
    return n.steps, "vertical-hyperbolic-cylinder", _semi_axes(n.scale(-1 / c0), -1)


# ------------------------------------------------------------------------------------------------------------
# the enumeration
# ------------------------------------------------------------------------------------------------------------


@dataclass
class TypeLeaf:
    leaf: tuple
    representative: Quadric
    verdict: str
    form: str | None


def _leaf_representatives() -> list[tuple[tuple, str]]:
    sq = {(2, 0): "x**2 + y**2", (1, 1): "x**2 - y**2", (0, 2): "-x**2 - y**2"}
    reps = [(("I", 2, pn, s0), f"{quad} + z**2 + ({s0})") for pn, quad in sq.items() for s0 in (-1, 0, 1)]
    for lam in (1, -1):
        reps.append((("I", 1, lam, "linear"), f"({lam})*y**2 + z**2 + x"))
        reps += [(("I", 1, lam, s0), f"({lam})*y**2 + z**2 + ({s0})") for s0 in (-1, 0, 1)]
    reps.append((("I", 0, "linear"), "z**2 + x"))
    reps += [(("I", 0, s0), f"z**2 + ({s0})") for s0 in (-1, 0, 1)]
    reps += [(("II", "alpha", s0), f"y**2 + x*z - ({s0})") for s0 in (-1, 0, 1)]
    reps += [(("II", "no-alpha", k), eq) for k, eq in (("linear", "x*z - y"), ("const", "x*z - 1"), ("zero", "x*z"))]
    for k, eq in (("definite", "x**2 + y**2 - z"), ("indefinite", "x**2 - y**2 - z"), ("rank 1", "x**2 - z")):
        reps.append((("III", "z", k), eq))
    for name, eq in (
        ("ellipse", "x**2 + y**2 - 1"),
        ("imaginary ellipse", "x**2 + y**2 + 1"),
        ("a point (two complex lines)", "x**2 + y**2"),
        ("hyperbola", "x**2 - y**2 - 1"),
        ("two intersecting lines", "x**2 - y**2"),
        ("parabola", "y**2 - x"),
        ("two parallel lines", "y**2 - 1"),
        ("two imaginary parallel lines", "y**2 + 1"),
        ("a double line", "y**2"),
    ):
        reps.append((("III", "no-z", name), eq))
    return reps


def enumerate_types() -> list[TypeLeaf]:
    """Every leaf of the invariant decision tree with a unit representative, its verdict by the independent
    test :func:`real_surface_type`, and (for surfaces) the canonical form the classifier reaches. The leaves are
    the possible values of :func:`leaf_of`, which covers every quadric (tested on random quadrics)."""
    out = []
    for leaf, eq in _leaf_representatives():
        Q = Quadric.parse(eq)
        got = leaf_of(Q)
        if got != leaf:  # pragma: no cover - the representatives are built for their leaves
            raise VerificationError(f"internal: representative {eq} is in leaf {got}, not {leaf}")
        verdict = real_surface_type(Q)
        key = classify(Q).form.key if verdict == "surface" else None
        out.append(TypeLeaf(leaf, Q, verdict, key))
    return out


def count_types() -> dict:
    """The computed count: leaves, real irreducible surfaces among them, distinct canonical forms reached,
    and how many are isotropic (vertical) cylinders."""
    leaves = enumerate_types()
    surf = [t for t in leaves if t.verdict == "surface"]
    keys = [t.form for t in surf]
    iso = [k for k in keys if form(k).isotropic]
    return {
        "leaves": len(leaves),
        "surfaces": len(surf),
        "distinct_forms": len(set(keys)),
        "isotropic_cylinders": len(iso),
        "with_dual": len(surf) - len(iso),
        "excluded": {str(t.leaf): t.verdict for t in leaves if t.verdict != "surface"},
    }


__all__ = [
    "Classification",
    "PrincipalAxes",
    "Step",
    "TypeLeaf",
    "classify",
    "count_types",
    "enumerate_types",
    "leaf_of",
    "real_surface_type",
]
