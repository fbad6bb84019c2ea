"""The harness's default C flags (issue 18, item 4): ``-O3 -ffp-contract=off``. With contraction pinned off the
optimization level changes no result: the kernels give bit-identical values and measured errors to ``-O0`` and
``-O2`` builds, so the golden results and the error bounds measured before stay valid."""

import numpy as np
import pytest

from symgeom.codegen.backends import backend
from symgeom.codegen.golden import CASES
from symgeom.codegen.harness import compiled, verify
from symgeom.codegen.kernel import build_kernel
from tests.codegen.conftest import need

DEFAULT = ["-O3", "-ffp-contract=off"]


def test_default_c_flags_and_build_hint():
    be = backend("c")
    assert list(be.default_flags) == DEFAULT
    assert be.compile_hint("k").startswith("cc -O3 -ffp-contract=off -shared -fPIC k.c -o libk.so")
    assert list(backend("cuda").default_flags) == ["-O2"]  # nvcc takes no -ffp-contract


@pytest.fixture(scope="module")
def kernels():
    return {name: build_kernel(c.make(), c.quantity, c.strategy) for name, c in CASES.items()}


@pytest.mark.parametrize("name", ["blend_elliptic", "bicubic_knum", "bspline_surface"])
def test_default_flags_change_no_result(kernels, name):
    need("cc")
    k = kernels[name]
    rng = np.random.default_rng(3)
    X = [rng.uniform(float(a), float(b), 2000) for a, b in k.domain]
    outs = {}
    for tag, flags in (("default", None), ("O0", ["-O0"]), ("O2", ["-O2"])):
        fn, desc, fl = compiled(k, "c", f"fd_{name}", flags=flags)
        assert fn is not None, desc
        if flags is None:
            assert fl == DEFAULT
        out = np.empty((X[0].shape[0], len(k.outputs)))
        fn(X, out)
        outs[tag] = out
    assert np.array_equal(outs["default"], outs["O0"], equal_nan=True)
    assert np.array_equal(outs["default"], outs["O2"], equal_nan=True)


def test_measured_errors_equal_those_of_O2(kernels):
    need("cc")
    k = kernels["blend_elliptic"]
    new = verify(k, "c", "fd_blend", points=128, seed=0, time_points=0, keep_errors=True)
    old = verify(k, "c", "fd_blend", points=128, seed=0, flags=["-O2"], time_points=0, keep_errors=True)
    assert new.flags == DEFAULT and new.passed
    assert np.array_equal(new.errors, old.errors)
    assert new.max_rel_error == old.max_rel_error and new.max_ulps == old.max_ulps
