"""Peer spline libraries (splipy, geomdl, OCCT) against symgeom's exact oracle: the one place where the
comparisons live, shared by the tests under ``tests/peers/`` and by ``tools/peers_table.py``.

Inputs are exact and dyadic (control points, weights and parameters are multiples of small powers of two), so a
peer receives exactly the same object and the same parameters as doubles, and any difference from the oracle is
the peer's own floating-point error (or a defect). Every peer operation is an :class:`Operation`: which peer,
which call, which oracle columns it answers, which knot side it can give (splipy's ``above=`` flag gives either
limit; geomdl and OCCT give the right-hand limit on an interior knot), and, for a call style that is wrong, the id
of the expected-failure test in ``test_defects.py`` that reproduces it. The error of one value is measured
against the oracle's reference scale of that value: ``|peer - exact| / scale`` (symgeom.codegen.oracle).

>>> relative_error(1.0 + 2.0**-40, {"decimal": "1.0000000000000000e+00", "scale": "2.00e+00"}) < 1e-12
True
>>> [c.label for c in cases(0)][:2]
['Bezier curve 2-D', 'rational Bezier curve 2-D']
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cache
from typing import Any

import numpy as np
from flint import fmpq

from symgeom import interop
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.codegen.oracle import oracle
from symgeom.exact.coerce import from_float

# -- exact inputs ---------------------------------------------------------------------------------------------------

CURVE_QUANTITIES_2D = ("point", "d1", "d2", "d3", "tangent", "principal_normal", "kappa")
CURVE_QUANTITIES_3D = (*CURVE_QUANTITIES_2D, "binormal", "torsion")
SURFACE_QUANTITIES = ("point", "d1", "d2", "d3", "unit_normal", "K", "H", "k1", "k2", "principal_directions")


@dataclass
class Case:
    """One exact object and the parameters it is compared at (knots, domain ends and dyadic points between)."""

    label: str  # "NURBS curve 3-D"
    kind: str  # "Bezier" | "B-spline" | "rational Bezier" | "NURBS"
    k: int  # 1: curve, 2: surface
    dimension: int
    rational: bool
    obj: Any
    at: list[tuple[fmpq, ...]]
    quantities: tuple[str, ...] | None = None  # None: every quantity the peers are compared on
    _peers: dict = field(default_factory=dict, repr=False)

    @classmethod
    def of(cls, obj: Any, at: Sequence[Sequence[Any]], quantities: Sequence[str] | None = None) -> Case:
        """A case from any exact object and parameters (doubles are read as their exact values)."""
        rational = bool(obj.rational)
        bezier = isinstance(obj, (BezierCurve, BezierSurface))
        kind = ("rational Bezier" if rational else "Bezier") if bezier else ("NURBS" if rational else "B-spline")
        k = 1 if isinstance(obj, (BezierCurve, BSplineCurve)) else 2
        exact = sorted({tuple(from_float(x) if isinstance(x, float) else fmpq(x) for x in p) for p in at})
        label = f"{kind} {'curve' if k == 1 else 'surface'} {obj.dimension}-D"
        return cls(label, kind, k, obj.dimension, rational, obj, exact, tuple(quantities) if quantities else None)

    def oracle_data(self) -> dict:
        """The oracle at every parameter, both sides of every interior knot (computed once per case)."""
        if "oracle" not in self._peers:
            quantities = self.quantities or (
                SURFACE_QUANTITIES
                if self.k == 2
                else (CURVE_QUANTITIES_3D if self.dimension == 3 else CURVE_QUANTITIES_2D)
            )
            self._peers["oracle"] = oracle(self.obj, at=self.at, side="both", quantities=quantities)
        return self._peers["oracle"]

    def peer(self, name: str) -> Any:
        """The peer's copy of the object (built once per case)."""
        if name not in self._peers:
            self._peers[name] = CONVERTERS[name](self.obj)
        return self._peers[name]


def dyadic(rng: np.random.Generator, lo: float, hi: float, bits: int = 2) -> fmpq:
    """A random multiple of 2**-bits in [lo, hi]."""
    q = 2**bits
    return fmpq(int(rng.integers(int(lo * q), int(hi * q) + 1)), q)


def _point(rng: np.random.Generator, dimension: int, base: Sequence[float]) -> list[fmpq]:
    return [dyadic(rng, -1, 1) + fmpq(int(b)) for b in list(base) + [0] * (dimension - len(base))][:dimension]


def _weight_point(rng: np.random.Generator, cart: list[fmpq], rational: bool) -> list[fmpq]:
    if not rational:
        return cart
    w = dyadic(rng, 0.5, 2)
    return [w, *(w * c for c in cart)]


CURVE_KNOTS = [0, 0, 0, 0, fmpq(1, 4), fmpq(1, 2), fmpq(1, 2), fmpq(3, 4), fmpq(3, 4), fmpq(3, 4), 1, 1, 1, 1]
SURFACE_KNOTS = ([0, 0, 0, 0, fmpq(1, 2), fmpq(1, 2), 1, 1, 1, 1], [0, 0, 0, fmpq(1, 2), 1, 1, 1])


def make_curve(rng: np.random.Generator, kind: str, dimension: int, rational: bool):
    """A cubic Bezier curve, or a cubic B-spline with a simple, a double and a triple interior knot."""
    n = 4 if kind == "Bezier" else len(CURVE_KNOTS) - 4
    pts = [_weight_point(rng, _point(rng, dimension, (i, i % 2, (i * i) % 3)), rational) for i in range(n)]
    if kind == "Bezier":
        return BezierCurve(pts, rational=rational)
    return BSplineCurve(3, CURVE_KNOTS, pts, rational=rational)


def make_surface(rng: np.random.Generator, kind: str, rational: bool):
    """A bicubic-by-quadratic 3-D surface: a Bezier patch, or a B-spline with a double knot in u, simple in v."""
    nu, nv = (4, 3) if kind == "Bezier" else (len(SURFACE_KNOTS[0]) - 4, len(SURFACE_KNOTS[1]) - 3)
    net = [[_weight_point(rng, _point(rng, 3, (i, j, (i + j) % 2)), rational) for j in range(nv)] for i in range(nu)]
    if kind == "Bezier":
        return BezierSurface(net, rational=rational)
    return BSplineSurface((3, 2), SURFACE_KNOTS, net, rational=rational)


def _between(rng: np.random.Generator, count: int, avoid: Sequence[fmpq]) -> list[fmpq]:
    out: list[fmpq] = []
    while len(out) < count:
        t = fmpq(int(rng.integers(1, 256)), 256)
        if t not in avoid and t not in out:
            out.append(t)
    return sorted(out)


def _knots_of(obj: Any) -> list[list[fmpq]]:
    if isinstance(obj, BSplineCurve):
        return [obj.knots.distinct()]
    if isinstance(obj, BSplineSurface):
        return [obj.knots_u.distinct(), obj.knots_v.distinct()]
    return [[fmpq(0), fmpq(1)]] * (1 if isinstance(obj, BezierCurve) else 2)


def _domains(obj: Any) -> list[tuple[fmpq, fmpq]]:
    return [(ks[0], ks[-1]) for ks in _knots_of(obj)]


def parameters(rng: np.random.Generator, obj: Any, between: int = 4) -> list[tuple[fmpq, ...]]:
    """Every distinct knot (domain ends included) and ``between`` dyadic points off the knots, per direction;
    surfaces: the grid of both."""
    axes = [sorted([*ks, *_between(rng, between, ks)]) for ks in _knots_of(obj)]
    if len(axes) == 1:
        return [(t,) for t in axes[0]]
    return [(u, v) for u in axes[0] for v in axes[1]]


def make_case(rng: np.random.Generator, kind: str, k: int, dimension: int, between: int = 4) -> Case:
    rational = kind in ("rational Bezier", "NURBS")
    family = "Bezier" if "Bezier" in kind else "B-spline"
    obj = make_curve(rng, family, dimension, rational) if k == 1 else make_surface(rng, family, rational)
    label = f"{kind} {'curve' if k == 1 else 'surface'} {dimension}-D"
    return Case(label, kind, k, dimension, rational, obj, parameters(rng, obj, between))


KINDS = ("Bezier", "rational Bezier", "B-spline", "NURBS")


@cache
def cases(seed: int = 0) -> tuple[Case, ...]:
    """The fixed seeded set: every kind as a 2-D curve, a 3-D curve and a 3-D surface."""
    rng = np.random.default_rng(seed)
    out = []
    for k, dimension in ((1, 2), (1, 3), (2, 3)):
        for kind in KINDS:
            out.append(make_case(rng, kind, k, dimension, between=4 if k == 1 else 2))
    return tuple(out)


# -- peer copies of an exact object -------------------------------------------------------------------------------


CONVERTERS: dict[str, Callable[[Any], Any]] = {
    "splipy": interop.to_splipy,
    "geomdl": interop.to_geomdl,
    "OCCT": interop.to_occ,
}
PEERS = tuple(CONVERTERS)


# -- operations ---------------------------------------------------------------------------------------------------

COORDS = ("x", "y", "z")


def _named(prefix: str, values: Sequence[float], dimension: int) -> dict[str, float]:
    return {f"{prefix}{c}": float(v) for c, v in zip(COORDS[:dimension], values)}


def _dname(i: int, j: int | None = None) -> str:
    return "d" + ("t" * i if j is None else "u" * i + "v" * j) + "_"


def _surface_keys(order: int) -> list[tuple[int, int]]:
    return [(order - j, j) for j in range(order + 1)]


@dataclass(frozen=True)
class Operation:
    """One call of one peer: ``call(peer_object, params, sides, case)`` returns {oracle column: float}."""

    peer: str
    name: str
    k: int  # 1: curves, 2: surfaces
    call: Callable[[Any, tuple[float, ...], tuple[str, ...], Case], dict[str, float]]
    dimensions: tuple[int, ...] = (2, 3)
    sides: tuple[str, ...] = ("right",)  # which one-sided limits the peer gives on an interior knot
    accepts: Callable[[Case, tuple[float, ...], tuple[str, ...]], bool] | None = None  # more restrictions on a sample
    defect: str | None = None  # the xfail test reproducing it (test_defects.py)
    note: str = ""

    @property
    def id(self) -> str:
        return f"{self.peer}: {self.name}"

    def applies(self, case: Case) -> bool:
        return case.k == self.k and case.dimension in self.dimensions

    def takes(self, case: Case, params: tuple[float, ...], sides: Sequence[str]) -> bool:
        if any(s not in ("-", *self.sides) for s in sides):
            return False
        return self.accepts is None or self.accepts(case, params, tuple(sides))


def _above(side: str) -> bool:
    return side != "left"


# splipy --------------------------------------------------------------------------------------------------------


def _splipy_curve_derivative(order: int) -> Callable:
    def call(c, p, sides, case):
        if order == 0:
            return _named("", c(p[0]), case.dimension)
        return _named(_dname(order), c.derivative(p[0], d=order, above=_above(sides[0])), case.dimension)

    return call


def _splipy_curvature(c, p, sides, case):
    return {"kappa": float(c.curvature(p[0], above=_above(sides[0])))}


def _splipy_torsion_array(c, p, sides, case):
    return {"torsion": float(c.torsion(np.array([p[0], p[0]]), above=_above(sides[0]))[0])}


def _splipy_torsion_scalar(c, p, sides, case):
    return {"torsion": float(c.torsion(p[0], above=_above(sides[0])))}


def _splipy_torsion_list1(c, p, sides, case):
    return {"torsion": float(np.asarray(c.torsion([p[0]], above=_above(sides[0]))).reshape(-1)[0])}


def _splipy_derivative_d0(c, p, sides, case):
    return _named("", c.derivative(p[0], d=0, above=_above(sides[0])), case.dimension)


def _splipy_frame(method: str, column: str) -> Callable:
    def call(c, p, sides, case):
        return _named(column, getattr(c, method)(p[0], above=_above(sides[0])), case.dimension)

    return call


def _splipy_wanted(case: Case, params: tuple[float, ...], sides: Sequence[str]) -> list[bool | None]:
    """The ``above`` each direction needs: the side on a knot; off the knots any (None), but True at the start
    of the domain (splipy's limit from below there is not the value)."""
    starts = [float(d[0]) for d in _domains(case.obj)]
    return [_above(s) if s != "-" else (True if p == a else None) for s, p, a in zip(sides, params, starts)]


def _splipy_single_above(case: Case, params: tuple[float, ...], sides: Sequence[str]) -> bool | None:
    """One ``above`` for both directions if the directions allow it, else None."""
    wanted = {w for w in _splipy_wanted(case, params, sides) if w is not None}
    return (wanted.pop() if wanted else True) if len(wanted) <= 1 else None


def _splipy_surface_above(case: Case, params: tuple[float, ...], sides: Sequence[str]) -> Any:
    """One bool where the directions agree, else one per direction."""
    single = _splipy_single_above(case, params, sides)
    if single is not None:
        return single
    return tuple(w if w is not None else True for w in _splipy_wanted(case, params, sides))


def _splipy_surface_derivative(order: int) -> Callable:
    def call(s, p, sides, case):
        if order == 0:
            return _named("", s(p[0], p[1]), 3)
        above = _splipy_surface_above(case, p, sides)
        out: dict[str, float] = {}
        for i, j in _surface_keys(order):
            out |= _named(_dname(i, j), s.derivative(p[0], p[1], d=(i, j), above=above), 3)
        return out

    return call


def _splipy_surface_derivative_list_d(s, p, sides, case):
    above = _splipy_surface_above(case, p, sides)
    out: dict[str, float] = {}
    for i, j in _surface_keys(2):
        out |= _named(_dname(i, j), s.derivative(p[0], p[1], d=[i, j], above=above), 3)
    return out


def _splipy_surface_derivative_tensor_false(s, p, sides, case):
    above = _splipy_surface_above(case, p, sides)
    d = s.derivative([p[0]], [p[1]], d=(1, 1), above=above, tensor=False)
    return _named(_dname(1, 1), np.asarray(d).reshape(-1), 3)


def _splipy_surface_normal(s, p, sides, case):
    above = _splipy_surface_above(case, p, sides)
    return _named("unit_normal_", s.normal(p[0], p[1], above=above if isinstance(above, tuple) else (above, above)), 3)


def _rational(case: Case, params: tuple[float, ...], sides: tuple[str, ...]) -> bool:
    return case.rational


def _one_side_if_rational(case: Case, params: tuple[float, ...], sides: tuple[str, ...]) -> bool:
    """splipy's rational surface derivatives of order 2 and 3 take one ``above`` for both directions."""
    return not case.rational or _splipy_single_above(case, params, sides) is not None


# geomdl --------------------------------------------------------------------------------------------------------


def _geomdl_curve_derivative(order: int) -> Callable:
    def call(c, p, sides, case):
        d = c.derivatives(p[0], order=order)[order]
        return _named(_dname(order) if order else "", d, case.dimension)

    return call


def _geomdl_tangent(c, p, sides, case):
    from geomdl import operations

    return _named("tangent_", operations.tangent(c, p[0])[1], case.dimension)


def _geomdl_surface_derivative(order: int) -> Callable:
    def call(s, p, sides, case):
        skl = s.derivatives(p[0], p[1], order=order)
        if order == 0:
            return _named("", skl[0][0], 3)
        out: dict[str, float] = {}
        for i, j in _surface_keys(order):
            out |= _named(_dname(i, j), skl[i][j], 3)
        return out

    return call


def _geomdl_normal(s, p, sides, case):
    from geomdl import operations

    return _named("unit_normal_", operations.normal(s, (p[0], p[1]))[1], 3)


# OCCT ----------------------------------------------------------------------------------------------------------


def _xyz(v: Any) -> tuple[float, float, float]:
    return v.X(), v.Y(), v.Z()


def _occt_curve_jet(g, t: float) -> list[tuple[float, float, float]]:
    from OCP.gp import gp_Pnt, gp_Vec

    p, v1, v2, v3 = gp_Pnt(), gp_Vec(), gp_Vec(), gp_Vec()
    g.D3(t, p, v1, v2, v3)
    return [_xyz(p), _xyz(v1), _xyz(v2), _xyz(v3)]


def _occt_curve_derivative(order: int) -> Callable:
    def call(g, p, sides, case):
        return _named(_dname(order) if order else "", _occt_curve_jet(g, p[0])[order], case.dimension)

    return call


def _clprops(g, t: float) -> Any:
    from OCP.GeomLProp import GeomLProp_CLProps

    return GeomLProp_CLProps(g, t, 3, 1e-12)


def _occt_curvature(g, p, sides, case):
    return {"kappa": _clprops(g, p[0]).Curvature()}


def _occt_tangent(g, p, sides, case):
    from OCP.gp import gp_Dir

    d = gp_Dir()
    _clprops(g, p[0]).Tangent(d)
    return _named("tangent_", _xyz(d), case.dimension)


def _occt_normal(g, p, sides, case):
    from OCP.gp import gp_Dir

    d = gp_Dir()
    pr = _clprops(g, p[0])
    if pr.Curvature() == 0:  # OCCT has no normal on a straight piece (the oracle's 2-D one is turned from C')
        return {}
    pr.Normal(d)
    return _named("principal_normal_", _xyz(d), case.dimension)


def _occt_surface_jet(g, u: float, v: float) -> dict[tuple[int, int], tuple[float, float, float]]:
    from OCP.gp import gp_Pnt, gp_Vec

    p = gp_Pnt()
    vs = [gp_Vec() for _ in range(9)]
    g.D3(u, v, p, *vs)
    keys = [(1, 0), (0, 1), (2, 0), (0, 2), (1, 1), (3, 0), (0, 3), (2, 1), (1, 2)]
    return {(0, 0): _xyz(p)} | {key: _xyz(x) for key, x in zip(keys, vs)}


def _occt_surface_derivative(order: int) -> Callable:
    def call(g, p, sides, case):
        jet = _occt_surface_jet(g, p[0], p[1])
        if order == 0:
            return _named("", jet[(0, 0)], 3)
        out: dict[str, float] = {}
        for i, j in _surface_keys(order):
            out |= _named(_dname(i, j), jet[(i, j)], 3)
        return out

    return call


def _slprops(g, u: float, v: float) -> Any:
    from OCP.GeomLProp import GeomLProp_SLProps

    return GeomLProp_SLProps(g, u, v, 2, 1e-12)


def _occt_unit_normal(g, p, sides, case):
    return _named("unit_normal_", _xyz(_slprops(g, p[0], p[1]).Normal()), 3)


def _occt_surface_curvatures(g, p, sides, case):
    pr = _slprops(g, p[0], p[1])
    pr.IsCurvatureDefined()  # computes them: see OCCT_FIRST_QUERY
    return {"K": pr.GaussianCurvature(), "H": pr.MeanCurvature(), "k1": pr.MaxCurvature(), "k2": pr.MinCurvature()}


def _occt_principal_directions(g, p, sides, case):
    """CurvatureDirections (max, min: of k1, k2), each turned to the oracle's sign: e . S_u > 0 (else e . S_v > 0)."""
    from OCP.gp import gp_Dir

    pr = _slprops(g, p[0], p[1])
    if not pr.IsCurvatureDefined() or pr.IsUmbilic():
        return {}
    e1, e2 = gp_Dir(), gp_Dir()
    pr.CurvatureDirections(e1, e2)
    su, sv = np.array(_xyz(pr.D1U())), np.array(_xyz(pr.D1V()))
    out: dict[str, float] = {}
    for name, e in (("e1_", np.array(_xyz(e1))), ("e2_", np.array(_xyz(e2)))):
        along = float(e @ su) or float(e @ sv)
        out |= _named(name, e if along > 0 else -e, 3)
    return out


def _occt_surface_curvatures_first_query(g, p, sides, case):
    """Each curvature as the first query of a new props object (as the OCCT documentation shows it)."""
    names = {"K": "GaussianCurvature", "H": "MeanCurvature", "k1": "MaxCurvature", "k2": "MinCurvature"}
    return {col: getattr(_slprops(g, p[0], p[1]), method)() for col, method in names.items()}


# the transformations from the oracle's conventions to a peer's --------------------------------------------------

UNSIGNED_KAPPA = "kappa unsigned in 2-D: compared with |kappa|"
NORMAL_TO_CENTRE = "2-D: the normal towards the centre of curvature, sign(kappa) times the oracle's normal"


def _expected(op: Operation, case: Case, values: dict, column: str) -> tuple[float, float] | None:
    """(exact value as a double, its scale) in the peer's convention, or None where the oracle has no value."""
    entry = values.get(column)
    if entry is None:
        return None
    value, scale = float(entry["decimal"]), float(entry["scale"])
    if case.dimension == 2 and case.k == 1:
        if column == "kappa" and op.note == UNSIGNED_KAPPA:
            value = abs(value)
        elif column.startswith("principal_normal_") and op.note == NORMAL_TO_CENTRE:
            kappa = values.get("kappa")
            if kappa is None:
                return None
            value = math.copysign(1.0, float(kappa["decimal"])) * value
    return value, scale


UNDERFLOW = 2.0**-1020
"""Below the smallest normal double (2^-1022) floats keep an absolute precision, not a relative one: a difference
up to a few times that is no error (it arises only for subnormal values, e.g. at a parameter such as 5e-324)."""


def _error(value: float, exact: float, scale: float) -> float:
    """|value - exact| / scale, less UNDERFLOW; a scale 0 (an exact zero of zero terms) asks for exactly 0."""
    diff = max(abs(value - exact) - UNDERFLOW, 0.0) if math.isfinite(value) else math.inf
    if scale == 0:
        return 0.0 if diff == 0 else math.inf
    return diff / scale


def relative_error(value: float, entry: dict) -> float:
    """|value - exact| / scale for one oracle value (``decimal`` and ``scale`` strings)."""
    return _error(value, float(entry["decimal"]), float(entry["scale"]))


def _op(peer, name, k, call, **kw) -> Operation:
    return Operation(peer, name, k, call, **kw)


BOTH = ("left", "right")
SPLIPY_TORSION_SCALAR = "test_splipy_torsion_at_a_scalar_parameter_is_zero"
SPLIPY_TENSOR_FALSE = "test_splipy_rational_surface_derivative_with_tensor_false_crashes"
SPLIPY_LIST_D = "test_splipy_rational_surface_derivative_with_d_as_a_list_is_zero"
SPLIPY_ABOVE_TUPLE = "test_splipy_rational_surface_derivative_ignores_above_per_direction"
SPLIPY_TORSION_LIST1 = "test_splipy_rational_curve_torsion_at_a_one_element_list"
OCCT_FIRST_QUERY = "test_occt_surface_curvature_first_query_returns_zero"
SPLIPY_D0 = "test_splipy_rational_curve_derivative_of_order_zero_is_zero"


OPERATIONS: tuple[Operation, ...] = (
    # splipy curves
    _op("splipy", "evaluate C(t)", 1, _splipy_curve_derivative(0), sides=BOTH),
    *(_op("splipy", f"derivative(t, d={d}, above=)", 1, _splipy_curve_derivative(d), sides=BOTH) for d in (1, 2, 3)),
    _op("splipy", "tangent(t, above=)", 1, _splipy_frame("tangent", "tangent_"), sides=BOTH),
    _op("splipy", "normal(t, above=)", 1, _splipy_frame("normal", "principal_normal_"), dimensions=(3,), sides=BOTH),
    _op("splipy", "binormal(t, above=)", 1, _splipy_frame("binormal", "binormal_"), dimensions=(3,), sides=BOTH),
    _op("splipy", "curvature(t, above=)", 1, _splipy_curvature, sides=BOTH, note=UNSIGNED_KAPPA),
    _op("splipy", "torsion([t, t], above=)", 1, _splipy_torsion_array, dimensions=(3,), sides=BOTH),
    _op(
        "splipy",
        "torsion(t, above=) at a scalar t",
        1,
        _splipy_torsion_scalar,
        dimensions=(3,),
        sides=BOTH,
        defect=SPLIPY_TORSION_SCALAR,
    ),
    _op(
        "splipy",
        "torsion([t], above=) at a one-element list",
        1,
        _splipy_torsion_list1,
        dimensions=(3,),
        sides=BOTH,
        accepts=_rational,
        defect=SPLIPY_TORSION_LIST1,
    ),
    _op("splipy", "derivative(t, d=0)", 1, _splipy_derivative_d0, sides=BOTH, accepts=_rational, defect=SPLIPY_D0),
    # splipy surfaces
    _op("splipy", "evaluate S(u, v)", 2, _splipy_surface_derivative(0), dimensions=(3,), sides=BOTH),
    _op(
        "splipy", "derivative(u, v, d=(i, j)), i + j = 1", 2, _splipy_surface_derivative(1), dimensions=(3,), sides=BOTH
    ),
    *(
        _op(
            "splipy",
            f"derivative(u, v, d=(i, j)), i + j = {d}",
            2,
            _splipy_surface_derivative(d),
            dimensions=(3,),
            sides=BOTH,
            accepts=_one_side_if_rational,
        )
        for d in (2, 3)
    ),
    *(
        _op(
            "splipy",
            f"derivative(u, v, d=(i, j), above=(a, b)), a != b, i + j = {d}",
            2,
            _splipy_surface_derivative(d),
            dimensions=(3,),
            sides=BOTH,
            accepts=lambda case, p, sides: case.rational and not _one_side_if_rational(case, p, sides),
            defect=SPLIPY_ABOVE_TUPLE,
        )
        for d in (2, 3)
    ),
    _op(
        "splipy",
        "derivative(u, v, d=[i, j]) with a list d, i + j = 2",
        2,
        _splipy_surface_derivative_list_d,
        dimensions=(3,),
        sides=BOTH,
        accepts=lambda case, p, sides: case.rational and _one_side_if_rational(case, p, sides),
        defect=SPLIPY_LIST_D,
    ),
    _op(
        "splipy",
        "derivative([u], [v], d=(1, 1), tensor=False)",
        2,
        _splipy_surface_derivative_tensor_false,
        dimensions=(3,),
        sides=BOTH,
        accepts=lambda case, p, sides: case.rational and _one_side_if_rational(case, p, sides),
        defect=SPLIPY_TENSOR_FALSE,
    ),
    _op("splipy", "normal(u, v, above=)", 2, _splipy_surface_normal, dimensions=(3,), sides=BOTH),
    # geomdl curves
    _op("geomdl", "evaluate_single(t)", 1, _geomdl_curve_derivative(0)),
    *(_op("geomdl", f"derivatives(t, order=3)[{d}]", 1, _geomdl_curve_derivative(d)) for d in (1, 2, 3)),
    _op("geomdl", "operations.tangent(curve, t)", 1, _geomdl_tangent),
    # geomdl surfaces
    _op("geomdl", "evaluate_single((u, v))", 2, _geomdl_surface_derivative(0), dimensions=(3,)),
    *(
        _op(
            "geomdl",
            f"derivatives(u, v, order=3)[i][j], i + j = {d}",
            2,
            _geomdl_surface_derivative(d),
            dimensions=(3,),
        )
        for d in (1, 2, 3)
    ),
    _op("geomdl", "operations.normal(surface, (u, v))", 2, _geomdl_normal, dimensions=(3,)),
    # OCCT curves
    _op("OCCT", "D0(t)", 1, _occt_curve_derivative(0)),
    *(_op("OCCT", f"D3(t): D{d}", 1, _occt_curve_derivative(d)) for d in (1, 2, 3)),
    _op("OCCT", "GeomLProp_CLProps.Tangent", 1, _occt_tangent),
    _op("OCCT", "GeomLProp_CLProps.Normal", 1, _occt_normal, note=NORMAL_TO_CENTRE),
    _op("OCCT", "GeomLProp_CLProps.Curvature", 1, _occt_curvature, note=UNSIGNED_KAPPA),
    # OCCT surfaces
    _op("OCCT", "D0(u, v)", 2, _occt_surface_derivative(0), dimensions=(3,)),
    *(_op("OCCT", f"D3(u, v): order {d}", 2, _occt_surface_derivative(d), dimensions=(3,)) for d in (1, 2, 3)),
    _op("OCCT", "GeomLProp_SLProps.Normal", 2, _occt_unit_normal, dimensions=(3,)),
    _op(
        "OCCT",
        "GeomLProp_SLProps: IsCurvatureDefined(), then K, H, k1, k2",
        2,
        _occt_surface_curvatures,
        dimensions=(3,),
    ),
    _op("OCCT", "GeomLProp_SLProps.CurvatureDirections", 2, _occt_principal_directions, dimensions=(3,)),
    _op(
        "OCCT",
        "GeomLProp_SLProps: K, H, k1 or k2 as the first query",
        2,
        _occt_surface_curvatures_first_query,
        dimensions=(3,),
        defect=OCCT_FIRST_QUERY,
    ),
)


# -- comparison ---------------------------------------------------------------------------------------------------


@dataclass
class Result:
    """The comparison of one operation on some cases: samples compared, the worst relative error and where."""

    operation: Operation
    kinds: list[str] = field(default_factory=list)
    samples: int = 0
    max_error: float = 0.0
    worst: str = ""
    errors: list[str] = field(default_factory=list)  # peer exceptions ("crash")
    sides: set[str] = field(default_factory=set)  # the one-sided limits compared ("left", "right")
    snapped: int = 0  # samples the peer evaluates at a nearby knot instead (snap_tolerance): not compared


def snap_tolerance(peer: str, knot: float) -> float:
    """How far from a knot a peer still evaluates at the knot itself (its piece chosen by the side): splipy snaps
    parameters within ``splipy.state.knot_tolerance`` (1e-10, absolute) to the knot; OCCT treats the doubles
    adjacent to a knot as the knot; geomdl does not snap. Such samples are not compared (``Result.snapped``)."""
    if peer == "splipy":
        from splipy import state

        return float(state.knot_tolerance)
    if peer == "OCCT":
        return 2 * math.ulp(knot)
    return 0.0


def snapped(peer: str, case: Case, params: Sequence[float]) -> bool:
    """Whether a parameter lies off a knot but within the peer's :func:`snap_tolerance` of one."""
    for p, knots in zip(params, _knots_of(case.obj)):
        for k in map(float, knots):
            if p != k and abs(p - k) <= snap_tolerance(peer, k):
                return True
    return False


def compare(op: Operation, case_list: Sequence[Case]) -> Result:
    """Run ``op`` on every sample of every case it applies to and measure against the oracle's scale."""
    res = Result(op)
    for case in case_list:
        if not op.applies(case):
            continue
        data = case.oracle_data()
        peer = case.peer(op.peer)
        used = False
        for sample in data["samples"]:
            params = tuple(float(x) for x in sample["parameters"]["double"])
            if not op.takes(case, params, sample["side"]):
                continue
            if snapped(op.peer, case, params):
                res.snapped += 1
                continue
            try:
                got = op.call(peer, params, tuple(sample["side"]), case)
            except Exception as e:  # a peer crash is a finding, recorded with its input ...
                if sample.get("undefined"):  # ... unless the oracle has no value there either
                    continue
                res.errors.append(f"{case.label} at {sample['parameters']['exact']}: {type(e).__name__}: {e}")
                res.max_error = math.inf
                res.samples += 1
                used = True
                continue
            worst = 0.0
            for column, value in got.items():
                want = _expected(op, case, sample["values"], column)
                if want is None:
                    continue
                err = _error(value, *want)
                worst = max(worst, err)
            used = True
            res.samples += 1
            res.sides |= {x for x in sample["side"] if x != "-"}
            if worst > res.max_error or not res.worst:
                res.max_error = max(res.max_error, worst)
                res.worst = f"{case.label} at {'/'.join(sample['parameters']['exact'])} ({','.join(sample['side'])})"
        if used and case.kind not in res.kinds:
            res.kinds.append(case.kind)
    return res


def side_errors(op: Operation, case: Case, at: Sequence[Any]) -> dict[tuple[str, ...], float]:
    """The relative error of ``op`` at the exact parameter ``at`` against each one-sided oracle sample there:
    which limit the peer gives on a knot (the peer is called the same way for every sample)."""
    wanted = [str(fmpq(x) if not isinstance(x, str) else x) for x in at]
    out = {}
    for sample in case.oracle_data()["samples"]:
        if sample["parameters"]["exact"] != wanted:
            continue
        params = tuple(float(x) for x in sample["parameters"]["double"])
        got = op.call(case.peer(op.peer), params, tuple("-" for _ in params), case)
        errs = [_error(v, *want) for c, v in got.items() if (want := _expected(op, case, sample["values"], c))]
        out[tuple(sample["side"])] = max(errs, default=0.0)
    return out


def operations(peer: str | None = None) -> list[Operation]:
    return [op for op in OPERATIONS if peer is None or op.peer == peer]


def available(peer: str) -> bool:
    """Whether the peer library is installed."""
    import importlib.util

    module = {"splipy": "splipy", "geomdl": "geomdl", "OCCT": "OCP"}[peer]
    return importlib.util.find_spec(module) is not None


def table(seed: int = 0) -> str:
    """The Markdown table of every operation of every installed peer on the fixed seeded cases."""
    lines = [
        "| peer | operation | object kinds | samples | max relative error | defect (xfail test) |",
        "|---|---|---|---|---|---|",
    ]
    for op in OPERATIONS:
        if not available(op.peer):
            continue
        r = compare(op, cases(seed))
        if not r.samples and not r.errors:
            continue
        kinds = ", ".join(r.kinds) + (" curves" if op.k == 1 else " surfaces")
        err = "crash" if r.errors and not math.isfinite(r.max_error) else f"{r.max_error:.1e}"
        lines.append(f"| {op.peer} | `{op.name}` | {kinds} | {r.samples} | {err} | {op.defect or ''} |")
    return "\n".join(lines)
