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

from symgeom.bezier.form import BernsteinForm
from symgeom.codegen.ir import Program
from symgeom.codegen.strategies import vector_program
from symgeom.errors import InputError


@dataclass(frozen=True)
class Quantity:
    name: str
    description: str
    parameters: int | None  # 1: curves only, 2: surfaces only, None: both
    needs_polynomial: bool
    form: Callable[[BernsteinForm, Sequence[fmpq]], BernsteinForm]
    components: Callable[[int, int], tuple[str, ...]]
    factored: Callable[..., list[int]] | None = None
    dimensions: tuple[int, ...] | None = None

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
    """L N - M^2 of a 3-D surface, with L, M, N the second-form coefficients of the unnormalized normal."""
    p = _partials(S, widths)
    n = p["u"].cross(p["v"])
    L, M, N = p["uu"].dot(n), p["uv"].dot(n), p["vv"].dot(n)
    return L * N - M * M


def curvature_numerator(C: BernsteinForm, widths: Sequence[fmpq] = (fmpq(1),)) -> BernsteinForm:
    """x'y'' - y'x'' (2-D) or |C' x C''|^2 (3-D)."""
    d1 = _d(C, 0, widths)
    w = d1.cross(_d(d1, 0, widths))
    return w if C.dimension == 2 else w.dot(w)


# -- factored builders ---------------------------------------------------------------------------------------
def _vector_nodes(prog: Program, obj: BernsteinForm, strategy: str, params, comps) -> list[int]:
    return vector_program(prog, obj.control_net(), obj.k, strategy, params, comps)


def _factored_normal(prog, S, widths, params, comps, sub):
    p = _partials(S, widths)
    return prog.cross(_vector_nodes(prog, p["u"], sub, params, comps), _vector_nodes(prog, p["v"], sub, params, comps))


def _factored_knum(prog, S, widths, params, comps, sub):
    p = _partials(S, widths)
    vec = {k: _vector_nodes(prog, p[k], sub, params, comps) for k in p}
    n = prog.cross(vec["u"], vec["v"])
    L, M, N = prog.dot(vec["uu"], n), prog.dot(vec["uv"], n), prog.dot(vec["vv"], n)
    return [prog.sub(prog.mul(L, N), prog.mul(M, M))]


def _factored_curvature(prog, C, widths, params, comps, sub):
    d1 = _d(C, 0, widths)
    d2 = _d(d1, 0, widths)
    a = _vector_nodes(prog, d1, sub, params, comps)
    b = _vector_nodes(prog, d2, sub, params, comps)
    if C.dimension == 2:
        return [prog.sub(prog.mul(a[0], b[1]), prog.mul(a[1], b[0]))]
    w = prog.cross(a, b)
    return [prog.dot(w, w)]


def _coordinates(pattern: str = "{}") -> Callable[[int, int], tuple[str, ...]]:
    return lambda dim, k: tuple(pattern.format(c) for c in coordinate_names(dim))


def _derivative(direction: int) -> Callable[[BernsteinForm, Sequence[fmpq]], BernsteinForm]:
    return lambda obj, widths: _d(obj, direction, widths)


def _normal(obj: BernsteinForm, widths: Sequence[fmpq]) -> BernsteinForm:
    return _d(obj, 0, widths).cross(_d(obj, 1, widths))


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
            True,
            _normal,
            lambda d, k: ("nx", "ny", "nz"),
            _factored_normal,
            (3,),
        ),
        Quantity(
            "gaussian-curvature-numerator",
            "L N - M^2 (unnormalized normal): K = it / |S_u x S_v|^4",
            2,
            True,
            gaussian_curvature_numerator,
            lambda dim, k: ("K_numerator",),
            _factored_knum,
            (3,),
        ),
        Quantity(
            "curvature-numerator",
            "x'y'' - y'x'' (2-D; kappa = it / |C'|^3) or |C' x C''|^2 (3-D; kappa^2 = it / |C'|^6)",
            1,
            True,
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
    "Quantity",
    "coordinate_names",
    "curvature_numerator",
    "factored_strategies",
    "factored_sub_strategy",
    "gaussian_curvature_numerator",
    "quantity",
]
