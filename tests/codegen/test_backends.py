"""Generated kernels on every target, compiled with the machine's compilers and checked against exact values.

Tests that need a compiler skip (with the reason) when it is absent; the numpy target needs none."""

import ctypes
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from flint import fmpq

from symgeom import io
from symgeom.blends.plane_cone import plane_cone_blend
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.codegen import build_kernel, generate, verify
from symgeom.codegen.backends import BACKENDS
from symgeom.codegen.golden import BICUBIC
from symgeom.errors import VerificationError
from tests.codegen.conftest import need


@pytest.fixture(scope="module")
def blend():
    return plane_cone_blend("elliptic", 5, 3, 1, "7/20").surface


@pytest.fixture(scope="module")
def blend_kernel(blend):
    return build_kernel(blend)


def _cli(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "symgeom", *args], capture_output=True, text=True, timeout=600, cwd=cwd
    )


def test_numpy_kernel_of_the_blend_is_within_its_bound(blend_kernel):
    rep = verify(blend_kernel, "numpy", "blend", points=160, time_points=0)
    assert rep.passed, rep.violations
    assert rep.max_rel_error < 1e-13
    assert 0 < rep.error_over_pointwise_bound <= 1 and rep.error_over_uniform_bound <= 1
    assert rep.kinds["corner"] == 4 and rep.kinds["interior"] > 50


def test_c_kernel_of_the_blend_meets_the_issue(tmp_path):
    """`symgeom codegen --target c` on `symgeom blend` output: a file anyone can compile with
    `cc -O3 -ffp-contract=off -shared -fPIC`, called through the stated contract, within 1e-13 relative error of
    the exact patch."""
    cc = need("cc")
    b = tmp_path / "blend.json"
    r = _cli(
        "blend", "plane-cone", "--spine", "elliptic", "--a", "5", "--b", "3", "--R", "1", "--v0", "7/20", "-o", str(b)
    )
    assert r.returncode == 0, r.stderr
    out = tmp_path / "k"
    r = _cli("codegen", "--target", "c", "--input", str(b), "--name", "blend", "-o", str(out), "--points", "96")
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in out.iterdir()) == ["blend.c", "blend.h", "report.json"]
    rep = json.loads((out / "report.json").read_text())
    assert rep["verification"]["status"] == "passed" and rep["proof"]["program_equals_object"]
    assert rep["verification"]["max_rel_error"] < 1e-13
    # compile it ourselves, exactly as the header says, and call it through the contract
    lib = tmp_path / "libblend.so"
    assert "Build: cc -O3 -ffp-contract=off -shared -fPIC blend.c" in (out / "blend.c").read_text()
    flags = ["-O3", "-ffp-contract=off", "-shared", "-fPIC"]
    r = subprocess.run([cc.path, *flags, str(out / "blend.c"), "-o", str(lib)], capture_output=True)
    assert r.returncode == 0, r.stderr
    fn = ctypes.CDLL(str(lib)).blend
    dp = ctypes.POINTER(ctypes.c_double)
    fn.argtypes = [ctypes.c_size_t, dp, dp, dp]
    S = io.load(b)
    rng = np.random.default_rng(5)
    u = np.round(rng.random(40) * 2**20) / 2**20
    v = np.round(rng.random(40) * 2**20) / 2**20
    res = np.empty((40, 3))
    fn(40, u.ctypes.data_as(dp), v.ctypes.data_as(dp), res.ctypes.data_as(dp))
    for k in range(40):
        exact = S.point([fmpq(*u[k].as_integer_ratio()), fmpq(*v[k].as_integer_ratio())])
        err = max(abs(fmpq(*res[k, c].as_integer_ratio()) - exact[c]) for c in range(3))
        assert float(err) / max(abs(float(x)) for x in exact) < 1e-13


def test_c_kernel_of_a_spec_blend_in_a_quadratic_extension(tmp_path):
    """`symgeom blend --spec` in general position: coefficients in Q(sqrt 2, sqrt 3, sqrt 5), exact values
    compared in rigorous ball arithmetic."""
    need("cc")
    spec = tmp_path / "spec.json"
    spec.write_text(
        json.dumps(
            {
                "surfaces": [
                    {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"},
                    {"type": "cone", "spheres": [["1", "2", "3", "2"], ["2", "1", "5", "3"]]},
                ],
                "radius": "1/10",
            }
        )
    )
    b = tmp_path / "b.json"
    r = _cli("blend", "--spec", str(spec), "-o", str(b))
    assert r.returncode == 0, r.stderr
    S = io.load(b)
    assert S.field.nrad >= 2
    g = generate(S, "c", "specblend", points=48, time_points=0)
    assert g.verification.passed and g.verification.max_rel_error < 1e-13
    assert "sqrt" in g.report()["object"]["field"]


def test_fast_math_is_refused(blend_kernel):
    need("cc")
    with pytest.raises(VerificationError, match="could not compile"):
        verify(blend_kernel, "c", "fm", points=8, flags=["-O2", "-ffast-math"], time_points=0)


def test_fma_contraction_keeps_the_bound(blend_kernel):
    need("cc")
    rep = verify(
        blend_kernel, "c", "fmac", points=96, flags=["-O3", "-march=native", "-ffp-contract=fast"], time_points=0
    )
    assert rep.passed and rep.max_rel_error < 1e-13


def test_rust_kernel(blend_kernel):
    need("rustc")
    rep = verify(blend_kernel, "rust", "blend_rs", points=64, time_points=0)
    assert rep.passed and rep.max_rel_error < 1e-13


def test_cuda_kernel_host_build(blend_kernel):
    need("nvcc")
    rep = verify(blend_kernel, "cuda", "blend_cu", points=64, time_points=0)
    assert rep.passed and rep.max_rel_error < 1e-13
    src = BACKENDS["cuda"].render(blend_kernel, "blend_cu")["blend_cu.cu"]
    assert "__global__ void blend_cu_kernel" in src and "blend_cu_launch" in src


def test_bspline_pieces_are_selected_exactly():
    """Points next to the breakpoints 1/3 (not a double) and 1/2 are evaluated on the right piece."""
    C = BSplineCurve(3, [0, 0, 0, 0, "1/3", "1/2", 1, 1, 1, 1], [[0, 0], [1, 2], [3, 1], [4, 4], [5, 0], [6, 1]])
    k = build_kernel(C, strategy="de-casteljau")
    rep = verify(k, "numpy", "bs", points=60, time_points=0)
    assert rep.passed and rep.kinds["breakpoint"] == 3  # 1/2 is a double; 1/3 has two neighbours
    assert rep.max_rel_error < 1e-14
    if BACKENDS["c"] and __import__("symgeom.codegen.toolchain", fromlist=["find"]).find("cc"):
        assert verify(k, "c", "bs", points=60, time_points=0).passed


def test_discontinuous_bspline_takes_the_right_piece():
    """A C^-1 knot: the two pieces differ at the knot by 1; the exact evaluation and the kernel must agree that
    the point on the knot belongs to the right piece."""
    C = BSplineCurve(1, [0, 0, "1/2", "1/2", 1, 1], [[0], [1], [2], [3]])
    k = build_kernel(C)
    rep = verify(k, "numpy", "jump", points=40, time_points=0)
    assert rep.passed


def test_bspline_surface_and_derivative():
    S = BSplineSurface(
        (2, 2),
        ([0, 0, 0, "1/2", 1, 1, 1], [0, 0, 0, "2/5", 1, 1, 1]),
        [[[i, j, (i * j) % 3] for j in range(4)] for i in range(4)],
    )
    for q in ("point", "derivative-u", "derivative-v"):
        k = build_kernel(S, q)
        assert verify(k, "numpy", "bss", points=50, time_points=0).passed


@pytest.mark.parametrize("strategy", ["factored", "factored-horner", "horner"])
def test_curvature_numerator_kernels(strategy):
    from symgeom.bezier import BezierSurface

    k = build_kernel(BezierSurface(BICUBIC), "gaussian-curvature-numerator", strategy)
    rep = verify(k, "numpy", "knum", points=40, time_points=0)
    assert rep.passed and rep.error_over_pointwise_bound <= 1


def test_generated_numpy_module_is_importable(tmp_path, blend):
    g = generate(blend, "numpy", "blend_np", check=False)
    g.write(tmp_path)
    sys.path.insert(0, str(tmp_path))
    try:
        import blend_np
    finally:
        sys.path.remove(str(tmp_path))
    out = blend_np.blend_np(np.array([0.25, 0.5]), np.array([0.5, 0.75]))
    assert out.shape == (2, 3)
    assert np.allclose(out, blend(np.array([0.25, 0.5]), np.array([0.5, 0.75])), rtol=1e-14, atol=1e-14)
    with pytest.raises(ValueError):
        blend_np.blend_np(np.zeros(2), np.zeros(3))


def test_missing_compiler_is_a_skip_not_a_failure(monkeypatch, blend_kernel):
    from symgeom.codegen import toolchain

    monkeypatch.setitem(toolchain._FOUND, "rustc", None)
    rep = verify(blend_kernel, "rust", "x", points=8)
    assert rep.status == "skipped" and "rustc" in rep.reason
    assert rep.to_json()["status"] == "skipped"


def test_report_json_has_everything(tmp_path, blend):
    g = generate(blend, "numpy", "blend", points=32, time_points=1000)
    paths = g.write(tmp_path)
    assert [p.name for p in paths] == ["blend.py", "report.json"]
    rep = json.loads(Path(tmp_path / "report.json").read_text())
    for key in ("object", "quantity", "strategy", "operations", "proof", "bound", "verification"):
        assert key in rep
    assert rep["strategy"]["name"] == "basis" and len(rep["strategy"]["candidates"]) == 4
    assert rep["bound"]["absolute"][0] >= rep["verification"]["max_abs_error"][0]
    assert rep["verification"]["timing"]["points"] == 1000


def test_property_surface_and_nurbs_inputs():
    """A scalar property surface (|S_u x S_v|^2 of a bicubic, Elber 1992, ch. 4) and a rational B-spline."""
    from symgeom.bezier import BezierSurface

    S = BezierSurface(BICUBIC)
    n2 = S.derivative(0).cross(S.derivative(1)).norm_squared()
    k = build_kernel(n2)
    assert k.outputs == ("x",) and verify(k, "numpy", "n2", points=40, time_points=0).passed
    C = BSplineCurve(2, [0, 0, 0, "1/2", 1, 1, 1], [[1, 1, 0], [1, 1, 1], [2, 0, 2], [1, -1, 1]], rational=True)
    k = build_kernel(C)
    rep = verify(k, "numpy", "nurbs", points=40, time_points=0)
    assert rep.passed and len(k.piecewise.pieces) == 2


def test_generated_c_is_warning_free_c99(tmp_path):
    cc = need("cc")
    golden = Path(__file__).resolve().parent / "golden"
    for c in sorted(golden.glob("*/*.c")):
        r = subprocess.run(
            [
                cc.path,
                "-std=c99",
                "-Wall",
                "-Wextra",
                "-pedantic",
                "-Werror",
                "-O2",
                "-c",
                str(c),
                "-o",
                str(tmp_path / "x.o"),
            ],
            capture_output=True,
            text=True,
        )
        assert r.returncode == 0, f"{c.name}: {r.stderr[:500]}"


def test_numpy_basis_strategy_on_a_surface_with_interleaved_dot_families():
    """The basis strategy on a surface makes dots whose operands are computed between them; the numpy backend
    used to stack an operand before it existed (KeyError). Such families are evaluated dot by dot."""
    from symgeom.bezier import BezierSurface
    from symgeom.codegen.report import generate

    S = BezierSurface(
        [
            [[0, 0, 0], [0, fmpq(1, 2), fmpq(1, 4)], [0, 1, 0]],
            [[fmpq(1, 2), 0, fmpq(1, 4)], [fmpq(1, 2), fmpq(1, 2), fmpq(-1, 2)], [fmpq(1, 2), 1, fmpq(1, 4)]],
            [[1, 0, 0], [1, fmpq(1, 2), fmpq(1, 4)], [1, 1, 0]],
        ]
    )
    g = generate(S, "numpy", "kern", strategy="basis", time_points=0)
    assert g.verification.status == "passed"
