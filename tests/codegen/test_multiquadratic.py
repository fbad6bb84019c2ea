"""Kernels of blend patches over multi-quadratic fields, on every target.

The README's general-position blend (``examples/blend-plane-cone.json``: a rational patch over
Q(sqrt 2, sqrt 3, sqrt 5)) and the coaxial torus blend (``examples/blend-coaxial.json``: over Q(sqrt 3)), read
back from their JSON as ``symgeom codegen --input`` reads them. For the point, the first derivative, the normal
and the Gaussian-curvature numerator of these rational patches:

* the kernel's proof holds and its source is produced for every target;
* where the target's compiler is on this machine, the compiled kernel passes the harness (every error within
  the pointwise and the promised bound, and the program's exact value equal to the object's at every point);
  without it, the report is ``skipped`` with the reason;
* the kernel's exact reference values equal those of :mod:`symgeom.codegen.oracle` (an independent
  implementation: Leibniz rule on the Cartesian derivatives), so the homogeneous formulas of the rational
  normal and curvature numerator compute the Cartesian quantities.
"""

from pathlib import Path

import pytest
from flint import fmpq

from symgeom import io
from symgeom.blends.spec import blend_from_spec
from symgeom.codegen import build_kernel, verify
from symgeom.codegen.backends import BACKENDS
from symgeom.codegen.kernel import DERIVED
from symgeom.codegen.oracle import oracle
from symgeom.codegen.quantities import QUANTITIES, CartesianJets
from symgeom.codegen.sampling import sample_points
from symgeom.exact.field import FieldElement, exact
from symgeom.exact.jsondata import read_json

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SPECS = {"general": "blend-plane-cone.json", "coaxial": "blend-coaxial.json"}


def _patch(name: str):
    """The blend patch of the example spec, through its JSON form (what ``symgeom codegen`` reads)."""
    return io.from_dict(blend_from_spec(read_json(EXAMPLES / SPECS[name])).to_json())


@pytest.fixture(scope="module")
def patches():
    return {name: _patch(name) for name in SPECS}


def test_the_fields_are_multi_quadratic(patches):
    assert patches["general"].rational and patches["coaxial"].rational
    assert repr(patches["general"].field) == "QQ(sqrt(2), sqrt(3), sqrt(5))"
    assert repr(patches["coaxial"].field) == "QQ(sqrt(3))"


CASES = [
    ("general", "point", "auto"),
    ("general", "derivative-u", "basis"),
    ("general", "normal", "factored"),
    ("general", "gaussian-curvature-numerator", "factored"),
    ("coaxial", "point", "auto"),
    ("coaxial", "normal", "basis"),
    ("coaxial", "gaussian-curvature-numerator", "factored"),
]


@pytest.mark.parametrize(("blend", "quantity", "strategy"), CASES)
def test_every_target(patches, blend, quantity, strategy):
    k = build_kernel(patches[blend], quantity, strategy)
    assert k.proof["program_equals_object"] and k.proof["points"] > 0
    assert all(b > 0 for b in k.absolute_bound)
    ran = []
    for target, be in BACKENDS.items():
        files = be.render(k, "mq")
        assert set(files) == set(be.files("mq")) and all(files.values())
        rep = verify(k, target, "mq", files, points=8, seed=3, time_points=0, raise_on_failure=False)
        if rep.status == "skipped":  # no compiler here: the proof and the bound above still hold
            assert rep.reason and be.toolchain_kind is not None, rep.reason
            continue
        assert rep.status == "passed", f"{target}: {rep.reason}"
        assert rep.points == 8 and rep.error_over_uniform_bound <= 1 and rep.error_over_pointwise_bound <= 1
        ran.append(target)
    assert "numpy" in ran  # numpy needs no compiler


def _oracle_values(obj, quantity: str, points: int, seed: int) -> list[list]:
    """The oracle's exact values of ``quantity`` (the numerator K |n|^4 for the curvature one)."""
    names = {"point": ("point", ["x", "y", "z"]), "derivative-u": ("d1", ["du_x", "du_y", "du_z"])}
    names["normal"] = ("normal", ["nx", "ny", "nz"])
    names["gaussian-curvature-numerator"] = ("curvature", ["K"])
    q, cols = names[quantity]
    data = oracle(obj, points, seed, 20, [q, "normal"] if q == "curvature" else [q])
    out = []
    for s in data["samples"]:
        vals = [exact(s["values"][c]["exact"]) for c in cols]
        if q == "curvature":
            n = [exact(s["values"][c]["exact"]) for c in ("nx", "ny", "nz")]
            nn = sum((x * x for x in n), fmpq(0))
            vals = [vals[0] * nn * nn]
        out.append(vals)
    return out


@pytest.mark.parametrize("blend", ["general", "coaxial"])
@pytest.mark.parametrize("quantity", ["point", "derivative-u", "normal", "gaussian-curvature-numerator"])
def test_exact_values_equal_the_oracle(patches, blend, quantity):
    """The quantity's exact form (homogeneous formulas for the derived quantities: what the kernel is proved
    against) and the harness's reference values (Cartesian derivatives) equal the oracle's values."""
    obj = patches[blend]
    q = QUANTITIES[quantity]
    form = q.form(obj, [fmpq(1), fmpq(1)])
    jets = CartesianJets(obj, [fmpq(1), fmpq(1)]) if quantity in DERIVED else None
    samples = sample_points(((fmpq(0), fmpq(1)),) * 2, 5, 11)
    for s, want in zip(samples, _oracle_values(obj, quantity, 5, 11)):
        assert _same(form.point(list(s.point)), want), (quantity, s.point)
        if jets is not None:
            assert _same(jets.value(quantity, list(s.point)), want), (quantity, s.point)


def _same(xs, ys) -> bool:
    return len(xs) == len(ys) and all(
        d.is_zero() if isinstance(d, FieldElement) else d == 0 for d in (x - y for x, y in zip(xs, ys))
    )


@pytest.mark.parametrize("strategy", ["auto", "factored"])
def test_curvature_numerator_of_a_rational_curve(strategy):
    """The quarter of the unit circle (examples/quarter-circle.json): kappa = 1, so the numerator
    x'y'' - y'x'' (a quotient by w^3 for rational curves) equals |C'|^3 exactly, and the kernel passes."""
    obj = io.from_dict(read_json(EXAMPLES / "quarter-circle.json"))
    k = build_kernel(obj, "curvature-numerator", strategy)
    d1 = obj.derivative()
    for t in (fmpq(0), fmpq(1, 3), fmpq(5, 7), fmpq(1)):
        (num,) = k.reference([t])
        speed2 = sum((x * x for x in d1.point([t])), fmpq(0))
        assert num > 0 and num * num == speed2**3
    assert verify(k, "numpy", "qc", points=16, time_points=0).passed


def test_curvature_numerator_of_a_rational_bspline_curve():
    """Two pieces of width 1/2 (derivatives in the global parameter): the kernel's reference values squared equal
    the oracle's kappa^2 |C'|^6, and the kernel passes."""
    from symgeom.bspline import BSplineCurve

    C = BSplineCurve(2, [0, 0, 0, "1/2", 1, 1, 1], [[1, 1, 0], [1, 1, 1], [2, 0, 2], [1, -1, 1]], rational=True)
    k = build_kernel(C, "curvature-numerator", "factored")
    assert len(k.piecewise.pieces) == 2
    data = oracle(C, 9, 5, 20, ["d1", "curvature"])
    for s in data["samples"]:
        t = exact(s["parameters"]["exact"][0])
        (num,) = k.reference([t])
        d1 = [exact(s["values"][c]["exact"]) for c in ("dt_x", "dt_y")]
        speed2 = d1[0] * d1[0] + d1[1] * d1[1]
        assert num * num == exact(s["values"]["kappa2"]["exact"]) * speed2**3
    assert verify(k, "numpy", "nurbs", points=16, time_points=0).passed


def test_without_a_compiler_the_source_and_the_proof_remain(patches, monkeypatch, tmp_path):
    """A machine without nvcc or rustc: generation still writes the source and the report with the proof and
    the bound, and the verification is ``skipped`` with the reason (exit status 0 from the command)."""
    from symgeom.codegen import generate, toolchain

    real = toolchain.find
    monkeypatch.setattr(toolchain, "find", lambda kind: None if kind in ("nvcc", "rustc") else real(kind))
    for target in ("cuda", "rust"):
        g = generate(patches["coaxial"], target, "mq", points=8, time_points=0)
        assert g.verification.status == "skipped" and "found on this machine" in g.verification.reason
        written = g.write(tmp_path / target)
        rep = g.report()
        assert rep["proof"]["program_equals_object"] and rep["verification"]["status"] == "skipped"
        assert {p.name for p in written} == {*BACKENDS[target].files("mq"), "report.json"}
