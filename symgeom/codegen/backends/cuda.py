"""CUDA C backend: a ``__global__`` kernel (one thread per point), a launcher, and a host build of the same code.

The point functions are ``__host__ __device__``, so the one source serves the GPU and the host; the host
batch function ``NAME`` has the C contract of the C backend, which is how the harness verifies the CUDA
source on a machine without a GPU (the device code is compiled, not run, there). nvcc contracts ``a*b + c``
into FMAs on the device by default, which the error bound allows; ``--use_fast_math`` is refused.
Build: ``nvcc -O2 -shared -Xcompiler -fPIC NAME.cu -o libNAME.so`` or compile it into an application.
"""

from __future__ import annotations

from symgeom.codegen.backends.c import CBackend

TEMPLATE_SOURCE = """\
/*
{header}
 */
#include <stddef.h>
#include "{name}.cuh"

#if (defined(__USE_FAST_MATH__) || defined(__FAST_MATH__)) && !defined(SYMGEOM_ALLOW_FAST_MATH)
#error "{name}.cu: fast-math reassociates floating-point operations; the stated error bound does not hold"
#endif

{functions}

extern "C" __global__ void {name}_kernel({signature})
{{
    const size_t k = (size_t)blockIdx.x * blockDim.x + threadIdx.x;
    if (k < n) {{
        {name}_point({call_args}, out + {dim} * k);
    }}
}}

extern "C" cudaError_t {name}_launch({plain_signature}, cudaStream_t stream)
{{
    if (n == 0) {{
        return cudaSuccess;
    }}
    const unsigned threads = 256;
    const unsigned blocks = (unsigned)((n + threads - 1) / threads);
    {name}_kernel<<<blocks, threads, 0, stream>>>(n, {launch_args}, out);
    return cudaGetLastError();
}}

extern "C" void {name}({plain_signature})
{{
    for (size_t k = 0; k < n; ++k) {{
        {name}_point({call_args}, out + {dim} * k);
    }}
}}
"""

TEMPLATE_HEADER = """\
#ifndef {guard}
#define {guard}
/*
{header}
 *
 * {name}_launch(n, d_in..., d_out, stream): device arrays, one thread per point (256 per block).
 * {name}(n, in..., out): the same computation on the host (C contract of the C backend).
 * out[{dim} * k + c], c = {outputs_doc}.
 */
#include <stddef.h>
#include <cuda_runtime.h>

extern "C" __global__ void {name}_kernel({signature});
extern "C" cudaError_t {name}_launch({plain_signature}, cudaStream_t stream);
extern "C" void {name}({plain_signature});

#endif /* {guard} */
"""


class CudaBackend(CBackend):
    """The C printer with ``__host__ __device__`` functions, ``__restrict__`` and the CUDA templates.

    >>> from symgeom.bezier import BezierCurve
    >>> from symgeom.codegen.kernel import build_kernel
    >>> files = CudaBackend().render(build_kernel(BezierCurve([[0, 0], [1, 2]])), "ramp")
    >>> sorted(files), "__global__ void ramp_kernel(" in files["ramp.cuh"]
    (['ramp.cu', 'ramp.cuh'], True)
    """

    name = "cuda"
    language = "CUDA C++"
    toolchain_kind = "nvcc"
    default_flags = ("-O2",)
    extensions = ("cu", "cuh")
    hint = "nvcc -O2 -shared -Xcompiler -fPIC {name}.cu -o lib{name}.so (CUDA 11 or later)"
    standard = "cuda"
    qualifier = "__host__ __device__ static inline"
    restrict = "__restrict__"
    templates = (TEMPLATE_SOURCE, TEMPLATE_HEADER)


__all__ = ["CudaBackend"]
