"""What a kernel computes: the point, derivatives, the unnormalized normal, curvature numerators.

Each quantity is, first, an exact Bezier object built with symgeom's Bezier algebra (Elber 1992, ch. 2): the
reference the kernel is proved against. Derivatives of a piece of a B-spline over [a, b] are taken with
respect to the global parameter: d/dt = (1 / (b - a)) d/ds.

* ``point``: the object itself (curves, surfaces, polynomial or rational);
* ``derivative`` (curves), ``derivative-u``, ``derivative-v`` (surfaces): partial derivatives (rational
  objects by the quotient rule);
* ``normal``: the unnormalized normal S_u x S_v of a 3-D surface;
* ``gaussian-curvature-numerator``: L N - M^2 with L = det(S_uu, S_u, S_v), M = det(S_uv, S_u, S_v),
  N = det(S_vv, S_u, S_v) (the fundamental-form coefficients with the unnormalized normal), so that
  K = (L N - M^2) / |S_u x S_v|^4; Elber 1992, eq. (4.10) writes this numerator as l11 l22 - l12^2;
* ``curvature-numerator`` (curves): x' y'' - y' x'' for planar curves (kappa = it / |C'|^3), |C' x C''|^2 for
  space curves (kappa^2 = it / |C'|^6).

**Rational objects** X = P / w (weight points H = (w, P)) have the same quantities, as rational functions; the
exact forms come from the homogeneous derivatives, so their degrees stay those of products of a few patches
(the quotient rule applied to the Cartesian derivatives would multiply them by 2 per derivative). With
Nt = (Nt_0, Nt_1, Nt_2, Nt_3) the generalized cross product of H, H_u, H_v in R^4 (Nt . X = det(H, H_u, H_v, X)),
column reduction of H = w (1, S) gives Nt = w^3 (-S . n, n) with n = S_u x S_v, and Nt . H_uu = w^4 L (likewise
M, N), so

* ``normal``: n = (Nt_1, Nt_2, Nt_3) / w^3;
* ``gaussian-curvature-numerator``: L N - M^2 = ((Nt . H_uu)(Nt . H_vv) - (Nt . H_uv)^2) / w^8;
* ``curvature-numerator``: x'y'' - y'x'' = det(H, H', H'') / w^3 (2-D); C' x C'' = (m_wyz, -m_wxz, m_wxy) / w^3
  with m_abc the 3 x 3 minors of (H, H', H'') on the rows a, b, c, and |C' x C''|^2 = |m|^2 / w^6 (3-D).

The kernel's exact reference values (:class:`CartesianJets`) come from the Cartesian derivatives at the point
instead (the Leibniz rule, as in :mod:`symgeom.codegen.oracle`), so every test point also checks these
identities. For the curvature numerator of a rational surface only the factored strategies apply (its product
form over w^8 has 8 times the patch's degree).

The derived quantities also have a ``factored`` strategy: the derivative patches are evaluated (Bernstein
basis and dot products, see :mod:`symgeom.codegen.strategies`; Horner for ``factored-horner``) and combined
by the cross, dot and determinant formulas above, with shared subexpressions, instead of evaluating the
high-degree product polynomial.

>>> QUANTITIES["normal"].components(3, 2), quantity("derivative").components(2, 1)
(('nx', 'ny', 'nz'), ('dx/dt', 'dy/dt'))
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from flint import fmpq

from symgeom.bezier.curve import BezierCurve
from symgeom.bezier.form import BernsteinForm
from symgeom.bezier.surface import BezierSurface
from symgeom.codegen.ir import PowerNet, Program
from symgeom.codegen.strategies import vector_program, weight_grid
from symgeom.errors import InputError
from symgeom.exact.field import shrink
from symgeom.exact.vectors import cross, dot


@dataclass(frozen=True)
class Quantity:
    name: str
    description: str
    parameters: int | None  # 1: curves only, 2: surfaces only, None: both
    needs_polynomial: bool
    form: Callable[[BernsteinForm, Sequence[fmpq]], BernsteinForm]
    components: Callable[[int, int], tuple[str, ...]]
    factored: Callable[..., tuple[list[int], dict]] | None = None
    dimensions: tuple[int, ...] | None = None
    basic_for_rational: bool = True  # the basic strategies (on the quantity's Bernstein net) for rational objects

    def check(self, k: int, dimension: int, rational: bool) -> None:
        """Raise InputError unless the quantity applies to an object with k parameters of this dimension."""
        if self.parameters is not None and k != self.parameters:
            kind = "curves" if self.parameters == 1 else "surfaces"
            raise InputError(f"the quantity {self.name!r} is defined for {kind} only")
        if self.dimensions is not None and dimension not in self.dimensions:
            dims = " or ".join(f"{d}-D" for d in self.dimensions)
            raise InputError(f"the quantity {self.name!r} needs a {dims} object, got {dimension}-D")
        if self.needs_polynomial and rational:
            raise InputError(
                f"the quantity {self.name!r} is generated for polynomial objects; for rational ones use "
                "`symgeom oracle --quantity curvature` (exact values) or generate the derivatives"
            )


def coordinate_names(dim: int) -> tuple[str, ...]:
    return ("x", "y", "z")[:dim] if dim <= 3 else tuple(f"c{i}" for i in range(dim))


def _d(obj: BernsteinForm, direction: int, widths: Sequence[fmpq]) -> BernsteinForm:
    """The derivative in a global parameter: d/ds of the piece scaled by 1 / (b - a)."""
    d = obj.derivative(direction)
    return d if widths[direction] == 1 else d.scale(1 / widths[direction])


def _partials(S: BernsteinForm, widths: Sequence[fmpq]) -> dict[str, BernsteinForm]:
    Su, Sv = _d(S, 0, widths), _d(S, 1, widths)
    return {"u": Su, "v": Sv, "uu": _d(Su, 0, widths), "uv": _d(Su, 1, widths), "vv": _d(Sv, 1, widths)}


def gaussian_curvature_numerator(S: BernsteinForm, widths: Sequence[fmpq] = (fmpq(1), fmpq(1))) -> BernsteinForm:
    """L N - M^2 of a 3-D surface, with L, M, N the second-form coefficients of the unnormalized normal (for
    rational surfaces the homogeneous form of the module docstring)."""
    if S.rational:
        C = _homogeneous_components(S, widths)
        Nt = _cross4(FORM_OPS, C[""], C["u"], C["v"])
        L, M, N = (_dot(FORM_OPS, Nt, C[key]) for key in ("uu", "uv", "vv"))
        return _rational(C[""][0].power(8), [L * N - M * M], 2)
    p = _partials(S, widths)
    n = p["u"].cross(p["v"])
    L, M, N = p["uu"].dot(n), p["uv"].dot(n), p["vv"].dot(n)
    return L * N - M * M


def curvature_numerator(C: BernsteinForm, widths: Sequence[fmpq] = (fmpq(1),)) -> BernsteinForm:
    """x'y'' - y'x'' (2-D) or |C' x C''|^2 (3-D) (for rational curves the homogeneous form of the module
    docstring)."""
    if C.rational:
        A, B, D = _homogeneous_curve_components(C, widths)
        if C.dimension == 2:
            return _rational(A[0].power(3), [_det3(FORM_OPS, A, B, D, (0, 1, 2))], 1)
        m = _curve_cross(FORM_OPS, A, B, D)
        return _rational(A[0].power(6), [_dot(FORM_OPS, m, m)], 1)
    d1 = _d(C, 0, widths)
    w = d1.cross(_d(d1, 0, widths))
    return w if C.dimension == 2 else w.dot(w)


def _normal(obj: BernsteinForm, widths: Sequence[fmpq]) -> BernsteinForm:
    """S_u x S_v (for rational surfaces Nt_1..3 / w^3, see the module docstring)."""
    if obj.rational:
        C = _homogeneous_components(obj, widths)
        return _rational(C[""][0].power(3), _cross4(FORM_OPS, C[""], C["u"], C["v"])[1:], 2)
    return _d(obj, 0, widths).cross(_d(obj, 1, widths))


# -- homogeneous formulas for rational objects ----------------------------------------------------------------
# ``ops`` = (mul, sub, add, neg): the same formula builds exact Bezier forms (FORM_OPS) and program nodes
def _form_neg(a: BernsteinForm) -> BernsteinForm:
    return -a


FORM_OPS = (lambda a, b: a * b, lambda a, b: a - b, lambda a, b: a + b, _form_neg)


def _prog_ops(prog: Program) -> tuple:
    return (prog.mul, prog.sub, prog.add, prog.neg)


def _det3(ops, A, B, C, rows: tuple[int, int, int]):
    """det of the 3 x 3 matrix with columns A, B, C on the rows ``rows``, by the 2 x 2 minors of (B, C)."""
    mul, sub, add, _neg = ops
    a, b, c = rows

    def m(x: int, y: int):
        return sub(mul(B[x], C[y]), mul(B[y], C[x]))

    return add(sub(mul(A[a], m(b, c)), mul(A[b], m(a, c))), mul(A[c], m(a, b)))


def _cross4(ops, H, Hu, Hv) -> list:
    """Nt with Nt . X = det(H, H_u, H_v, X) (4 x 4, columns): Nt_r = (-1)^(r + 1) times the minor without row r."""
    neg = ops[3]
    out = []
    for r in range(4):
        m = _det3(ops, H, Hu, Hv, tuple(i for i in range(4) if i != r))
        out.append(m if r % 2 else neg(m))
    return out


def _curve_cross(ops, A, B, C) -> list:
    """w^3 (C' x C''): the minors of (H, H', H'') on the rows (w, y, z), (w, z, x) and (w, x, y)."""
    neg = ops[3]
    return [_det3(ops, A, B, C, (0, 2, 3)), neg(_det3(ops, A, B, C, (0, 1, 3))), _det3(ops, A, B, C, (0, 1, 2))]


def _dot(ops, a, b):
    mul, _sub, add, _neg = ops
    acc = mul(a[0], b[0])
    for x, y in zip(a[1:], b[1:]):
        acc = add(acc, mul(x, y))
    return acc


def homogeneous_form(obj: BernsteinForm) -> BernsteinForm:
    """The polynomial object of the weight points (w, w x, ...) of a rational object."""
    net = obj.control_net()
    return BezierCurve(net) if obj.k == 1 else BezierSurface(net)


def _homogeneous_partials(S: BernsteinForm, widths: Sequence[fmpq]) -> dict[str, BernsteinForm]:
    H = homogeneous_form(S)
    return {"": H, **_partials(H, widths)}


def _components(f: BernsteinForm) -> list[BernsteinForm]:
    return [f.component(i) for i in range(f.dimension)]


def _homogeneous_components(S: BernsteinForm, widths: Sequence[fmpq]) -> dict[str, list[BernsteinForm]]:
    return {key: _components(f) for key, f in _homogeneous_partials(S, widths).items()}


def _homogeneous_curve_derivatives(C: BernsteinForm, widths: Sequence[fmpq]) -> list[BernsteinForm]:
    H = homogeneous_form(C)
    d1 = _d(H, 0, widths)
    return [H, d1, _d(d1, 0, widths)]


def _homogeneous_curve_components(C: BernsteinForm, widths: Sequence[fmpq]) -> list[list[BernsteinForm]]:
    return [_components(f) for f in _homogeneous_curve_derivatives(C, widths)]


def _rational(weight: BernsteinForm, numerators: Sequence[BernsteinForm], k: int) -> BernsteinForm:
    """The rational object numerators / weight (scalar polynomial objects, brought to one degree)."""
    parts = [weight, *numerators]
    degs = tuple(max(f.degrees[d] for f in parts) for d in range(k))
    net = BernsteinForm.stack([f.elevate_to(degs) for f in parts]).control_net()
    return (BezierCurve if k == 1 else BezierSurface)(net, rational=True)


def _power_node(prog: Program, w: int, n: int) -> int:
    """w^n by repeated squaring (n >= 1)."""
    if n == 1:
        return w
    half = _power_node(prog, w, n // 2)
    sq = prog.mul(half, half)
    return prog.mul(sq, w) if n % 2 else sq


def _weight_power(prog: Program, w: int, H: BernsteinForm, n: int) -> tuple[int, dict]:
    """(the node w^n, {that node: w's Bernstein net and n}) for the quotient rule of the error bound (``H`` the
    homogeneous object, weight first)."""
    W = _power_node(prog, w, n)
    return W, {W: PowerNet(weight_grid(H.control_net(), H.k), n)}


# -- exact values from the Cartesian derivatives ----------------------------------------------------------------
class CartesianJets:
    """Exact Cartesian derivatives of one rational Bezier piece at points (the Leibniz rule on the exact
    homogeneous derivatives: P_d = (X_d - P W_d)/W, P_de = (X_de - P_d W_e - P_e W_d - P W_de)/W), and the
    derived quantities from them by their Cartesian definitions.

    >>> q = BezierCurve([[1, 1, 0], [1, 1, 1], [2, 0, 2]], rational=True)   # a quarter of the unit circle
    >>> CartesianJets(q, [fmpq(1)]).value("curvature-numerator", [fmpq(1, 3)]) == curvature_numerator(q).point(
    ...     [fmpq(1, 3)])
    True
    """

    def __init__(self, obj: BernsteinForm, widths: Sequence[fmpq]):
        self.k, self.dimension = obj.k, obj.dimension
        if obj.k == 1:
            H, d1, d2 = _homogeneous_curve_derivatives(obj, widths)
            self.forms = {(): H, (0,): d1, (0, 0): d2}
        else:
            p = _homogeneous_partials(obj, widths)
            keys = {"": (), "u": (0,), "v": (1,), "uu": (0, 0), "uv": (0, 1), "vv": (1, 1)}
            self.forms = {keys[name]: f for name, f in p.items()}

    def derivatives(self, local: Sequence[fmpq], order: int = 2) -> dict[tuple[int, ...], list]:
        """{multi-index: exact Cartesian derivative} up to ``order`` (<= 2) at a local point."""
        h = {key: f.evaluate_exact(list(local)) for key, f in self.forms.items() if len(key) <= order}
        W = {key: v[0] for key, v in h.items()}
        if W[()] == 0:
            raise InputError(f"the weight vanishes at {tuple(str(x) for x in local)}: the point is at infinity")
        P: dict[tuple[int, ...], list] = {}
        for key in sorted(h, key=len):
            vals = []
            for c in range(1, len(h[key])):
                v = h[key][c]
                if len(key) == 1:
                    v = v - P[()][c - 1] * W[key]
                elif len(key) == 2:
                    d, e = key
                    v = v - P[(d,)][c - 1] * W[(e,)] - P[(e,)][c - 1] * W[(d,)] - P[()][c - 1] * W[key]
                vals.append(shrink(v / W[()]))
            P[key] = vals
        return P

    def value(self, name: str, local: Sequence[fmpq]) -> list:
        """The quantity ``name`` (normal, gaussian-curvature-numerator, curvature-numerator) at a local point."""
        P = self.derivatives(local, 1 if name == "normal" else 2)
        if name == "curvature-numerator":
            a, b = P[(0,)], P[(0, 0)]
            if self.dimension == 2:
                return [shrink(a[0] * b[1] - a[1] * b[0])]
            c = cross(a, b)
            return [shrink(dot(c, c))]
        n = cross(P[(0,)], P[(1,)])
        if name == "normal":
            return [shrink(x) for x in n]
        L, M, N = (dot(P[key], n) for key in ((0, 0), (0, 1), (1, 1)))
        return [shrink(L * N - M * M)]


# -- factored builders ---------------------------------------------------------------------------------------
# each returns (output nodes, {denominator node: its Bernstein net})
def _vector_nodes(prog: Program, obj: BernsteinForm, strategy: str, params, comps) -> list[int]:
    return vector_program(prog, obj.control_net(), obj.k, strategy, params, comps)


def _homogeneous_nodes(prog, S, widths, params, comps, sub, keys) -> tuple[dict, BernsteinForm]:
    p = _homogeneous_partials(S, widths)
    return {key: _vector_nodes(prog, p[key], sub, params, comps) for key in keys}, p[""]


def _factored_normal(prog, S, widths, params, comps, sub):
    if S.rational:
        V, H = _homogeneous_nodes(prog, S, widths, params, comps, sub, ("", "u", "v"))
        Nt = _cross4(_prog_ops(prog), V[""], V["u"], V["v"])
        W, dens = _weight_power(prog, V[""][0], H, 3)
        return [prog.div(x, W) for x in Nt[1:]], dens
    p = _partials(S, widths)
    u, v = (_vector_nodes(prog, p[key], sub, params, comps) for key in ("u", "v"))
    return prog.cross(u, v), {}


def _factored_knum(prog, S, widths, params, comps, sub):
    if S.rational:
        V, H = _homogeneous_nodes(prog, S, widths, params, comps, sub, ("", "u", "v", "uu", "uv", "vv"))
        n = _cross4(_prog_ops(prog), V[""], V["u"], V["v"])
    else:
        p = _partials(S, widths)
        V = {k: _vector_nodes(prog, p[k], sub, params, comps) for k in p}
        n = prog.cross(V["u"], V["v"])
    L, M, N = prog.dot(V["uu"], n), prog.dot(V["uv"], n), prog.dot(V["vv"], n)
    K = prog.sub(prog.mul(L, N), prog.mul(M, M))
    if not S.rational:
        return [K], {}
    W, dens = _weight_power(prog, V[""][0], H, 8)
    return [prog.div(K, W)], dens


def _factored_curvature(prog, C, widths, params, comps, sub):
    if C.rational:
        forms = _homogeneous_curve_derivatives(C, widths)
        A, B, D = (_vector_nodes(prog, f, sub, params, comps) for f in forms)
        if C.dimension == 2:
            W, dens = _weight_power(prog, A[0], forms[0], 3)
            return [prog.div(_det3(_prog_ops(prog), A, B, D, (0, 1, 2)), W)], dens
        m = _curve_cross(_prog_ops(prog), A, B, D)
        W, dens = _weight_power(prog, A[0], forms[0], 6)
        return [prog.div(prog.dot(m, m), W)], dens
    d1 = _d(C, 0, widths)
    d2 = _d(d1, 0, widths)
    a = _vector_nodes(prog, d1, sub, params, comps)
    b = _vector_nodes(prog, d2, sub, params, comps)
    if C.dimension == 2:
        return [prog.sub(prog.mul(a[0], b[1]), prog.mul(a[1], b[0]))], {}
    w = prog.cross(a, b)
    return [prog.dot(w, w)], {}


def _coordinates(pattern: str = "{}") -> Callable[[int, int], tuple[str, ...]]:
    return lambda dim, k: tuple(pattern.format(c) for c in coordinate_names(dim))


def _derivative(direction: int) -> Callable[[BernsteinForm, Sequence[fmpq]], BernsteinForm]:
    return lambda obj, widths: _d(obj, direction, widths)


QUANTITIES: dict[str, Quantity] = {
    q.name: q
    for q in [
        Quantity("point", "the curve or surface point", None, False, lambda obj, widths: obj, _coordinates()),
        Quantity("derivative", "dC/dt", 1, False, _derivative(0), _coordinates("d{}/dt")),
        Quantity("derivative-u", "dS/du", 2, False, _derivative(0), _coordinates("d{}/du")),
        Quantity("derivative-v", "dS/dv", 2, False, _derivative(1), _coordinates("d{}/dv")),
        Quantity(
            "normal",
            "the unnormalized normal S_u x S_v",
            2,
            False,
            _normal,
            lambda d, k: ("nx", "ny", "nz"),
            _factored_normal,
            (3,),
        ),
        Quantity(
            "gaussian-curvature-numerator",
            "L N - M^2 (unnormalized normal): K = it / |S_u x S_v|^4",
            2,
            False,
            gaussian_curvature_numerator,
            lambda dim, k: ("K_numerator",),
            _factored_knum,
            (3,),
            basic_for_rational=False,  # degree 8 (m, n) over w^8: the factored programs are far smaller
        ),
        Quantity(
            "curvature-numerator",
            "x'y'' - y'x'' (2-D; kappa = it / |C'|^3) or |C' x C''|^2 (3-D; kappa^2 = it / |C'|^6)",
            1,
            False,
            curvature_numerator,
            lambda dim, k: ("kappa_numerator",),
            _factored_curvature,
            (2, 3),
        ),
    ]
}


def quantity(name: str) -> Quantity:
    try:
        return QUANTITIES[name]
    except KeyError:
        raise InputError(f"unknown quantity {name!r}; available: {', '.join(QUANTITIES)}") from None


def factored_strategies(q: Quantity) -> tuple[str, ...]:
    return ("factored", "factored-horner") if q.factored is not None else ()


def factored_sub_strategy(strategy: str) -> str:
    return "horner" if strategy == "factored-horner" else "basis"


__all__ = [
    "QUANTITIES",
    "CartesianJets",
    "Quantity",
    "coordinate_names",
    "curvature_numerator",
    "factored_strategies",
    "factored_sub_strategy",
    "gaussian_curvature_numerator",
    "homogeneous_form",
    "quantity",
]
