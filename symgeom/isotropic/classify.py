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

from flint import fmpq

from symgeom.errors import DegenerateConfigurationError, FieldError, InputError, NotRationalError, VerificationError
from symgeom.exact.field import FieldElement, Scalar, exact, sqrt_of
from symgeom.exact.vectors import sign as sign_of
from symgeom.isotropic.forms import CanonicalForm, form
from symgeom.isotropic.quadric import Quadric, inertia, matrix_rank
from symgeom.isotropic.space import IsotropicIsometry


def _s(x: Any) -> Scalar:
    return x.shrink() if isinstance(x, FieldElement) else x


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
        a2 = _s(a * cc + 2 * b * cs + c * ss)
        b2 = _s((c - a) * cs + b * self.cos2)
        c2 = _s(a * ss - 2 * b * cs + c * cc)
        N = [list(r) for r in M]
        N[1][1], N[1][2], N[2][1], N[2][2] = a2, b2, b2, c2
        return Quadric(N)

    def cos_sin(self) -> tuple[Scalar, Scalar] | None:
        """Exact (cos theta, sin theta) if they lie in a field symgeom holds (cos 2 theta rational)."""
        try:
            c, _ = sqrt_of(_s((1 + self.cos2) / 2))
            s, _ = sqrt_of(_s((1 - self.cos2) / 2))
        except Exception:
            return None
        if sign_of(self.sin2) < 0:
            s = -s
        return _s(c), _s(s)

    def as_isometry(self) -> IsotropicIsometry | None:
        cs = self.cos_sin()
        if cs is None:
            return None
        c, s = cs
        # the new coordinates are R^T w with R = rotation by theta
        return IsotropicIsometry(rotation=((c, s), (-s, c)))

    def sympy_matrix(self):
        import sympy

        from symgeom.exact.field import to_sympy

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
        N[3][3] = _s(M[3][3] / self.c2)
        return Quadric(N)

    def sympy_value(self):
        import sympy

        from symgeom.exact.field import to_sympy

        return sympy.sqrt(to_sympy(self.c2))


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
        if self.scaling is not None:
            return self.scaling.transform(Q)
        assert self.rotation is not None
        return self.rotation.transform(Q)

    def to_json(self) -> dict:
        d: dict[str, Any] = {"step": self.what}
        if self.isometry is not None:
            d["isometry"] = self.isometry.to_json()
        elif self.scaling is not None:
            import sympy

            d["vertical_scaling"] = {
                "c": sympy.sstr(self.scaling.sympy_value()),
                "note": "z -> c z; c is a nested radical, outside symgeom's exact fields",
            }
        else:
            import sympy

            from symgeom.exact.grammar import number_to_string as ns

            d["rotation"] = {
                "cos_2theta": ns(self.rotation.cos2),
                "sin_2theta": ns(self.rotation.sin2),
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
        from symgeom.exact.grammar import number_to_string as ns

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


def _inertia2(A, sign) -> tuple[int, int]:
    p, n, _ = inertia(A, sign)
    return p, n


def leaf_of(Q: Quadric, sign: Callable[[Scalar], int] = sign_of) -> tuple:
    """The invariant leaf of the decision tree (see the module docstring)."""
    A, b, g = Q.A, Q.b, Q.gamma
    if sign(g) != 0:
        S = [[_s(A[i][j] - b[i] * b[j] / g) for j in range(2)] for i in range(2)]
        p, n = _inertia2(S, sign)
        sg = sign(g)
        if sg < 0:
            p, n = n, p
        rk = p + n
        Q1 = _normal_case_I_prefix(Q, sign)[0]
        if rk == 2:
            c0 = _centre_constant(Q1)
            return ("I", 2, (p, n), sign(c0) * sg)
        if rk == 1:
            lam_sign = 1 if p else -1
            has_lin, fsign = _rank1_linear(Q1, sign)
            if has_lin:
                return ("I", 1, lam_sign, "linear")
            return ("I", 1, lam_sign, fsign * sg)
        lin = Q1.linear
        if lin[0] != 0 or lin[1] != 0:
            return ("I", 0, "linear")
        return ("I", 0, sign(Q1.constant) * sg)
    if b[0] != 0 or b[1] != 0:
        d = (_s(-b[1]), b[0])
        alpha = _s(A[0][0] * d[0] ** 2 + 2 * A[0][1] * d[0] * d[1] + A[1][1] * d[1] ** 2)
        if alpha != 0:
            Qn = _normal_case_II(Q, sign)[0]
            # y^2 + x z + c = 0 after normalization: d = -c
            return ("II", "alpha", -sign(Qn.constant))
        Qn, _, kind = _normal_case_II(Q, sign)
        return ("II", "no-alpha", kind)
    lin = Q.linear
    if lin[2] != 0:
        p, n = _inertia2(A, sign)
        if p + n == 2:
            return ("III", "z", "definite" if p * n == 0 else "indefinite")
        return ("III", "z", "rank 1")
    return ("III", "no-z", _conic_type(Q, sign))


def _conic_type(Q: Quadric, sign) -> str:
    M3 = [[Q.M[i][j] for j in (0, 1, 2)] for i in (0, 1, 2)]
    r3 = matrix_rank(M3)
    A = Q.A
    p, n = _inertia2(A, sign)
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


# ------------------------------------------------------------------------------------------------------------
# normalization helpers (each returns the transformed quadric and the steps)
# ------------------------------------------------------------------------------------------------------------


def _apply(Q: Quadric, steps: list[Step], what: str, g: IsotropicIsometry) -> Quadric:
    if g.is_identity():
        return Q
    steps.append(Step(what, isometry=g))
    return Q.transform(g)


def _normal_case_I_prefix(Q: Quadric, sign) -> tuple[Quadric, list[Step]]:
    """Shear away b, complete the square in z: Q = w^T S w + e . w + gamma z^2 + f."""
    steps: list[Step] = []
    g = Q.gamma
    b = Q.b
    Q1 = _apply(
        Q,
        steps,
        "vertical shear removing the xz, yz terms",
        IsotropicIsometry.vertical_shear(_s(b[0] / g), _s(b[1] / g)),
    )
    ez = Q1.linear[2]
    Q2 = _apply(
        Q1,
        steps,
        "vertical translation completing the square in z",
        IsotropicIsometry.translation_by(0, 0, _s(ez / (2 * g))),
    )
    return Q2, steps


def _centre_constant(Q: Quadric) -> Scalar:
    """Q at the centre of a quadric with invertible 2 x 2 block and no xz, yz, z terms."""
    c = _centre(Q)
    return Q((c[0], c[1], 0))


def _centre(Q: Quadric) -> tuple[Scalar, Scalar]:
    A, e = Q.A, Q.linear
    det = _s(A[0][0] * A[1][1] - A[0][1] * A[1][0])
    # 2 A w + e = 0
    x0 = _s(-(A[1][1] * e[0] - A[0][1] * e[1]) / (2 * det))
    y0 = _s(-(-A[1][0] * e[0] + A[0][0] * e[1]) / (2 * det))
    return x0, y0


def _rank1_linear(Q: Quadric, sign) -> tuple[bool, int]:
    """For a rank-1 2 x 2 block: is there a linear term along the kernel; else the sign of the constant after
    completing the square."""
    A, e = Q.A, Q.linear
    v = (A[0][0], A[0][1]) if (A[0][0] != 0 or A[0][1] != 0) else (A[1][0], A[1][1])
    k = (_s(-v[1]), v[0])  # kernel direction
    along = _s(e[0] * k[0] + e[1] * k[1])
    if along != 0:
        return True, 0
    lam = _s(A[0][0] + A[1][1])
    vv = _s(v[0] ** 2 + v[1] ** 2)
    ev = _s(e[0] * v[0] + e[1] * v[1])
    # Q = lam (v.w)^2/|v|^2 + (e.v/|v|^2)(v.w) + f: constant after completing = f - (e.v)^2/(4 lam |v|^2)
    f = _s(Q.constant - ev * ev / (4 * lam * vv))
    return False, sign(f)


def _rotation_taking(direction: tuple[Scalar, Scalar], steps: list[Step], Q: Quadric, what: str) -> Quadric:
    """Rotate about z so that the horizontal direction becomes the positive x axis (a radical
    sqrt(d_x^2 + d_y^2) is adjoined when needed)."""
    dx, dy = direction
    n, _ = sqrt_of(_s(dx * dx + dy * dy))
    c, s = _s(dx / n), _s(dy / n)
    # new coordinates (x', y') = R^T (x, y), R's first column the unit direction
    return _apply(Q, steps, what, IsotropicIsometry(rotation=((c, s), (-s, c))))


def _principal_axes(Q: Quadric, steps: list[Step], first: Callable[[Scalar, Scalar], bool], sign) -> Quadric:
    """Rotate the 2 x 2 block (no x, y-linear and xz, yz terms) to diag(l1, l2) with ``first(l1, l2)`` true."""
    A = Q.A
    a, b, c = A[0][0], A[0][1], A[1][1]
    if b == 0:
        if first(a, c):
            return Q
        return _apply(
            Q, steps, "quarter turn exchanging the x and y axes", IsotropicIsometry(rotation=((0, 1), (-1, 0)))
        )
    D = _s((a - c) ** 2 + 4 * b * b)
    r, _ = sqrt_of(D)
    mu_p, mu_m = _s((a + c + r) / 2), _s((a + c - r) / 2)
    eps = 1 if first(mu_p, mu_m) else -1
    C, S = _s(eps * (a - c) / r), _s(eps * 2 * b / r)
    rot = PrincipalAxes(C, S)
    g = rot.as_isometry()
    if g is not None:
        return _apply(Q, steps, "rotation about z to the principal axes of the top view", g)
    steps.append(Step("rotation about z to the principal axes of the top view (nested radical)", rotation=rot))
    return rot.transform(Q)


def _scale_z_to(Q: Quadric, steps: list[Step], target: Scalar, sign) -> Quadric:
    """Vertical scaling (and reflection if needed) making the z^2 coefficient target * (current scale)... :
    multiply z by c with c^2 = gamma / target."""
    g = Q.gamma
    c2 = _s(g / target)
    if sign(c2) <= 0:  # pragma: no cover - callers pass targets of the right sign
        raise VerificationError("internal: vertical scaling to a target of the wrong sign")
    try:
        c, _ = sqrt_of(c2)
    except NotRationalError:
        st = Step("vertical scaling (nested radical)", scaling=NestedScaling(c2))
        steps.append(st)
        return st.apply(Q)
    # Q(x, y, z) with z = z'/c: gamma z^2 = (gamma / c^2) z'^2 = target z'^2
    return _apply(Q, steps, "vertical scaling", IsotropicIsometry(scale=_s(c)))


# ------------------------------------------------------------------------------------------------------------
# the normalization per case
# ------------------------------------------------------------------------------------------------------------


def _normal_case_II(Q: Quadric, sign) -> tuple[Quadric, list[Step], str]:
    steps: list[Step] = []
    b = Q.b
    Q1 = _rotation_taking((b[0], b[1]), steps, Q, "rotation taking b to the x axis")
    beta = Q1.b[0]
    A = Q1.A
    # z' = z + A11/(2 beta) x + A12/beta y
    Q2 = _apply(
        Q1,
        steps,
        "vertical shear removing the x^2 and xy terms",
        IsotropicIsometry.vertical_shear(_s(A[0][0] / (2 * beta)), _s(A[0][1] / beta)),
    )
    alpha = Q2.A[1][1]
    e = Q2.linear
    if alpha != 0:
        Q3 = _apply(
            Q2,
            steps,
            "translation to the centre",
            IsotropicIsometry.translation_by(_s(e[2] / (2 * beta)), _s(e[1] / (2 * alpha)), _s(e[0] / (2 * beta))),
        )
        Q4 = _apply(
            Q3,
            steps,
            "vertical scaling (with a reflection if negative) normalizing x z",
            IsotropicIsometry(scale=_s(2 * beta / alpha)),
        )
        return Q4.scale(_s(1 / alpha)), steps, "alpha"
    Q3 = _apply(
        Q2,
        steps,
        "translation removing the x and z terms",
        IsotropicIsometry.translation_by(_s(e[2] / (2 * beta)), 0, _s(e[0] / (2 * beta))),
    )
    ey, f = Q3.linear[1], Q3.constant
    if ey != 0:
        Q4 = _apply(
            Q3, steps, "translation in y removing the constant", IsotropicIsometry.translation_by(0, _s(f / ey), 0)
        )
        Q5 = _apply(Q4, steps, "vertical scaling normalizing x z = y", IsotropicIsometry(scale=_s(-2 * beta / ey)))
        return Q5.scale(_s(-1 / ey)), steps, "linear"
    if f == 0:
        return Q3, steps, "zero"
    Q4 = _apply(Q3, steps, "vertical scaling normalizing x z = 1", IsotropicIsometry(scale=_s(-2 * beta / f)))
    return Q4.scale(_s(-1 / f)), steps, "const"


def classify(quadric: Any) -> Classification:
    """The canonical form of a quadric with exact numeric coefficients (see the module docstring). Raises
    :class:`DegenerateConfigurationError` for reducible, empty or degenerate quadrics (with the reason) and
    :class:`FieldError` for symbolic coefficients whose signs are unknown."""
    Q = quadric if isinstance(quadric, Quadric) else Quadric.parse(quadric)
    if Q.parameters:
        raise FieldError(
            f"the quadric has symbolic parameters {Q.parameters}; the class depends on their signs -- substitute "
            "numbers first"
        )
    sign = sign_of
    kind = real_surface_type(Q, sign)
    if kind != "surface":
        raise DegenerateConfigurationError(f"{Q} = 0 is not a real irreducible quadric surface: {kind}")
    leaf = leaf_of(Q, sign)
    steps: list[Step] = []
    params: dict[str, Scalar] = {}
    if leaf[0] == "I":
        _qc, steps, key, params = _normalize_I(Q, leaf, sign)
    elif leaf[0] == "II":
        Qn, steps, kind2 = _normal_case_II(Q, sign)
        if kind2 == "alpha":
            dval = _s(-Qn.constant)
            if dval == 0:
                key = "semi-vertical-cone"
                _qc = Qn
            else:
                key = "semi-vertical-one-sheet-hyperboloid" if sign(dval) > 0 else "semi-vertical-two-sheet-hyperboloid"
                params = {"d": _s(abs(dval)) if not isinstance(dval, FieldElement) else _s(dval * sign(dval))}
                _qc = Qn
        elif kind2 == "linear":
            key, _qc = "semi-vertical-hyperbolic-paraboloid", Qn
        else:
            key, _qc = "semi-vertical-hyperbolic-cylinder", Qn
    else:
        _qc, steps, key, params = _normalize_III(Q, leaf, sign)
    F = form(key)
    canonical = F.quadric({k: v for k, v in params.items()})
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
    Q1, steps = _normal_case_I_prefix(Q, sign)
    g = Q1.gamma
    rk = leaf[1]
    if rk == 2:
        cx, cy = _centre(Q1)
        Q2 = _apply(
            Q1, steps, "horizontal translation to the centre", IsotropicIsometry.translation_by(_s(-cx), _s(-cy), 0)
        )
        c0 = Q2.constant
        (p, n), s0 = leaf[2], leaf[3]
        # divide so that gamma -> +1 relative; work with mu_i = lambda_i / gamma
        if (p, n) == (2, 0):  # ellipsoid: x^2/A2 + y^2/B2 + z^2 = 1, A2 >= B2 : x gets the smaller mu
            Q3 = _principal_axes(Q2, steps, lambda l1, l2: sign(_s((l2 - l1) / g)) >= 0, sign)
            Q4 = Q3.scale(_s(-1 / c0))
            Q5 = _scale_z_to(Q4, steps, fmpq(1), sign)
            return Q5, steps, "ellipsoid", {"A2": _s(1 / Q5.A[0][0]), "B2": _s(1 / Q5.A[1][1])}
        if (p, n) == (0, 2):  # vertical forms: mu_i < 0
            Q3 = _principal_axes(Q2, steps, lambda l1, l2: sign(_s((l1 - l2) / g)) >= 0, sign)
            if s0 == 0:
                Q4 = Q3.scale(_s(1 / (Q3.A[0][0])))
                Q5 = _scale_z_to(Q4, steps, fmpq(-1), sign)
                return Q5, steps, "vertical-cone", {"B2": _s(1 / Q5.A[1][1])}
            Q4 = Q3.scale(_s(-s0 / c0))  # constant -> -s0: -1 (one sheet) for c0/gamma > 0
            Q5 = _scale_z_to(Q4, steps, fmpq(-1), sign)
            key = "vertical-one-sheet-hyperboloid" if Q5.constant == -1 else "vertical-two-sheet-hyperboloid"
            return Q5, steps, key, {"A2": _s(1 / Q5.A[0][0]), "B2": _s(1 / Q5.A[1][1])}
        # mixed: x gets the mu with the sign of gamma
        Q3 = _principal_axes(Q2, steps, lambda l1, l2: sign(_s(l1 / g)) > 0, sign)
        if s0 == 0:
            Q4 = Q3.scale(_s(1 / Q3.A[0][0]))
            Q5 = _scale_z_to(Q4, steps, fmpq(1), sign)
            return Q5, steps, "horizontal-cone", {"B2": _s(-1 / Q5.A[1][1])}
        Q4 = Q3.scale(_s(s0 / c0))  # constant -> s0: -1 (one sheet) for c0/gamma < 0
        Q5 = _scale_z_to(Q4, steps, fmpq(1), sign)
        key = "horizontal-one-sheet-hyperboloid" if Q5.constant == -1 else "horizontal-two-sheet-hyperboloid"
        return Q5, steps, key, {"A2": _s(1 / Q5.A[0][0]), "B2": _s(-1 / Q5.A[1][1])}
    if rk == 1:
        A = Q1.A
        v = (A[0][0], A[0][1]) if (A[0][0] != 0 or A[0][1] != 0) else (A[1][0], A[1][1])
        Q2 = _rotation_taking((_s(-v[1]), v[0]), steps, Q1, "rotation taking the kernel of the top view to x")
        lam = Q2.A[1][1]
        ey = Q2.linear[1]
        Q3 = _apply(
            Q2,
            steps,
            "translation in y completing the square",
            IsotropicIsometry.translation_by(0, _s(ey / (2 * lam)), 0),
        )
        ex = Q3.linear[0]
        if ex != 0:
            Q4 = _apply(
                Q3,
                steps,
                "translation in x removing the constant",
                IsotropicIsometry.translation_by(_s(Q3.constant / ex), 0, 0),
            )
            if sign(_s(-ex / lam)) < 0:
                Q4 = _apply(
                    Q4,
                    steps,
                    "reflection in the plane x = 0",
                    IsotropicIsometry.reflection_in_vertical_plane((1, 0), 0),
                )
            Q5 = Q4.scale(_s(1 / lam))
            elliptic = sign(_s(g / lam)) > 0
            Q6 = _scale_z_to(Q5, steps, fmpq(1) if elliptic else fmpq(-1), sign)
            key = "horizontal-elliptic-paraboloid" if elliptic else "horizontal-hyperbolic-paraboloid"
            return Q6, steps, key, {"p": _s(-Q6.linear[0] / 2)}
        f = Q3.constant
        Q4 = Q3.scale(_s(-1 / f))
        # now (lam/-f) y^2 + (g/-f) z^2 - 1
        cy, cz = Q4.A[1][1], Q4.gamma
        if sign(cy) > 0 and sign(cz) > 0:
            Q5 = _scale_z_to(Q4, steps, fmpq(1), sign)
            return Q5, steps, "horizontal-elliptic-cylinder", {"B2": _s(1 / Q5.A[1][1])}
        if sign(cy) > 0:
            Q5 = _scale_z_to(Q4, steps, fmpq(-1), sign)
            return Q5, steps, "upright-hyperbolic-cylinder", {"B2": _s(1 / Q5.A[1][1])}
        Q5 = _scale_z_to(Q4, steps, fmpq(1), sign)
        return Q5, steps, "horizontal-hyperbolic-cylinder", {"B2": _s(-1 / Q5.A[1][1])}
    # rank 0: gamma z^2 + e . w + f
    e = Q1.linear
    Q2 = _rotation_taking((e[0], e[1]), steps, Q1, "rotation taking the linear term to x")
    ex = Q2.linear[0]
    Q3 = _apply(
        Q2,
        steps,
        "translation in x removing the constant",
        IsotropicIsometry.translation_by(_s(Q2.constant / ex), 0, 0),
    )
    if sign(_s(-ex / g)) < 0:
        Q3 = _apply(Q3, steps, "reflection in the plane x = 0", IsotropicIsometry.reflection_in_vertical_plane((1, 0)))
    Q4 = Q3.scale(_s(-1 / Q3.linear[0]))
    Q5 = _scale_z_to(Q4, steps, fmpq(1), sign)
    return Q5, steps, "horizontal-parabolic-cylinder", {}


def _normalize_III(Q: Quadric, leaf: tuple, sign):
    steps: list[Step] = []
    e = Q.linear
    if leaf[1] == "z":
        ez = e[2]
        Q1 = _apply(
            Q,
            steps,
            "vertical shear and translation absorbing the x, y-linear terms and the constant",
            IsotropicIsometry(shear=(_s(e[0] / ez), _s(e[1] / ez)), lift=_s(Q.constant / ez)),
        )
        if leaf[2] == "rank 1":
            A = Q1.A
            v = (A[0][0], A[0][1]) if (A[0][0] != 0 or A[0][1] != 0) else (A[1][0], A[1][1])
            Q2 = _rotation_taking(v, steps, Q1, "rotation taking the top-view axis to x")
            lam = Q2.A[0][0]
            Q3 = _apply(Q2, steps, "vertical scaling normalizing z = x^2", IsotropicIsometry(scale=_s(-ez / lam)))
            return Q3.scale(_s(1 / lam)), steps, "upright-parabolic-cylinder", {}
        Q2 = _principal_axes(Q1, steps, lambda l1, l2: sign(_s(abs_(l1, sign) - abs_(l2, sign))) >= 0, sign)
        lam1, lam2 = Q2.A[0][0], Q2.A[1][1]
        Q3 = _apply(
            Q2,
            steps,
            "vertical scaling (with a reflection if negative) normalizing z = x^2 + ...",
            IsotropicIsometry(scale=_s(-ez / lam1)),
        )
        Q4 = Q3.scale(_s(1 / lam1))
        a = _s(lam2 / lam1)
        if sign(a) > 0:
            return Q4, steps, "vertical-elliptic-paraboloid", {"a": a}
        return Q4, steps, "vertical-hyperbolic-paraboloid", {"a": _s(-a)}
    conic = leaf[2]
    if conic == "parabola":
        A = Q.A
        v = (A[0][0], A[0][1]) if (A[0][0] != 0 or A[0][1] != 0) else (A[1][0], A[1][1])
        Q1 = _rotation_taking(v, steps, Q, "rotation taking the top-view axis direction to x")
        # now lam x^2 + ex x + ey y + f: make it y^2 = 2 p x by a quarter turn
        Q1 = _apply(Q1, steps, "quarter turn", IsotropicIsometry(rotation=((0, 1), (-1, 0))))
        lam = Q1.A[1][1]
        ey = Q1.linear[1]
        Q2 = _apply(Q1, steps, "translation in y", IsotropicIsometry.translation_by(0, _s(ey / (2 * lam)), 0))
        ex = Q2.linear[0]
        Q3 = _apply(Q2, steps, "translation in x", IsotropicIsometry.translation_by(_s(Q2.constant / ex), 0, 0))
        if sign(_s(-ex / lam)) < 0:
            Q3 = _apply(Q3, steps, "reflection in x = 0", IsotropicIsometry.reflection_in_vertical_plane((1, 0)))
        Q4 = Q3.scale(_s(1 / lam))
        return Q4, steps, "vertical-parabolic-cylinder", {"p": _s(-Q4.linear[0] / 2)}
    cx, cy = _centre(Q)
    Q1 = _apply(Q, steps, "translation to the centre", IsotropicIsometry.translation_by(_s(-cx), _s(-cy), 0))
    c0 = Q1.constant
    if conic == "ellipse":
        Q2 = _principal_axes(Q1, steps, lambda l1, l2: sign(_s((l2 - l1) / -c0)) >= 0, sign)
        Q3 = Q2.scale(_s(-1 / c0))
        return Q3, steps, "vertical-elliptic-cylinder", {"A2": _s(1 / Q3.A[0][0]), "B2": _s(1 / Q3.A[1][1])}
    Q2 = _principal_axes(Q1, steps, lambda l1, l2: sign(_s(l1 / -c0)) > 0, sign)
    Q3 = Q2.scale(_s(-1 / c0))
    return Q3, steps, "vertical-hyperbolic-cylinder", {"A2": _s(1 / Q3.A[0][0]), "B2": _s(-1 / Q3.A[1][1])}


def abs_(x: Scalar, sign) -> Scalar:
    return _s(x if sign(x) >= 0 else -x)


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
    reps: list[tuple[tuple, str]] = []
    sq = {(2, 0): "x**2 + y**2", (1, 1): "x**2 - y**2", (0, 2): "-x**2 - y**2"}
    for pn, quad in sq.items():
        for s0 in (-1, 0, 1):
            reps.append((("I", 2, pn, s0), f"{quad} + z**2 + ({s0})"))
    for lam in (1, -1):
        reps.append((("I", 1, lam, "linear"), f"({lam})*y**2 + z**2 + x"))
        for s0 in (-1, 0, 1):
            reps.append((("I", 1, lam, s0), f"({lam})*y**2 + z**2 + ({s0})"))
    reps.append((("I", 0, "linear"), "z**2 + x"))
    for s0 in (-1, 0, 1):
        reps.append((("I", 0, s0), f"z**2 + ({s0})"))
    for s0 in (-1, 0, 1):
        reps.append((("II", "alpha", s0), f"y**2 + x*z - ({s0})"))
    reps.append((("II", "no-alpha", "linear"), "x*z - y"))
    reps.append((("II", "no-alpha", "const"), "x*z - 1"))
    reps.append((("II", "no-alpha", "zero"), "x*z"))
    reps.append((("III", "z", "definite"), "x**2 + y**2 - z"))
    reps.append((("III", "z", "indefinite"), "x**2 - y**2 - z"))
    reps.append((("III", "z", "rank 1"), "x**2 - z"))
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
