"""C99 backend: a batch function over arrays, one ``static inline`` point function per piece.

Contract (surfaces; curves drop ``v``; expressions name their variables)::

    void NAME(size_t n, const double *u, const double *v, double *out);   /* out: n x d, row-major */

Constants are hexadecimal floating constants (exact), integer powers are products (never ``pow``), each
statement is one IEEE operation in the program's order, and ``s*a + t*b`` patterns are left for the compiler
to contract into FMAs (allowed by the bound). The file refuses to compile under ``-ffast-math`` and with
excess precision (x87), where the stated bound would not hold. ``cc -O3 -ffp-contract=off -shared -fPIC NAME.c``
builds it (the harness's default flags: contraction pinned off, so the measured errors do not depend on the
compiler's contraction defaults; ``-march=native`` may be added, with or without contraction: the bound holds).
"""

from __future__ import annotations

from typing import Any

from symgeom.codegen.backends.base import Backend, header_lines, piece_name, piece_switch, print_program
from symgeom.codegen.constants import c_literal
from symgeom.codegen.ir import Piecewise

TEMPLATE_SOURCE = """\
/*
{header}
 */
#include <stddef.h>
#include <float.h>
#include "{name}.h"

#if defined(__FAST_MATH__) && !defined(SYMGEOM_ALLOW_FAST_MATH)
#error "{name}.c: -ffast-math/-Ofast reassociate floating-point operations; the stated error bound does not hold"
#endif
#if DBL_MANT_DIG != 53
#error "{name}.c: double is not IEEE 754 binary64"
#endif
#if defined(FLT_EVAL_METHOD) && (FLT_EVAL_METHOD == 2 || FLT_EVAL_METHOD < 0 || FLT_EVAL_METHOD > 64) \
    && !defined(SYMGEOM_ALLOW_EXCESS_PRECISION)
#error "{name}.c: double evaluated with excess precision (e.g. x87): compile with -msse2 -mfpmath=sse"
#endif

{functions}

void {name}({signature})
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
 * void {name}({plain_signature});
 *   evaluates at the n points ({call_args}), k < n;
 *   writes out[{dim} * k + c] for k < n and the outputs c = {outputs_doc}
 *   (an n x {dim} row-major array). out must not overlap the inputs. No allocation, no global state:
 *   thread-safe.
 */
#include <stddef.h>

#ifdef __cplusplus
extern "C" {{
#endif

void {name}({plain_signature});

#ifdef __cplusplus
}}
#endif

#endif /* {guard} */
"""


def piece_body(prog, inputs: tuple[str, ...]) -> str:
    """The statements of one piece function: unused inputs cast to void, one ``const double`` per operation."""
    stmts, outs = print_program(prog, c_literal, inputs)
    used = {a for n in prog.nodes for a in n.args} | set(prog.outputs)
    lines = [f"(void){x};" for i, x in enumerate(inputs) if i not in used]
    lines += [f"const double {s.target} = {s.expression};" for s in stmts]
    lines += [f"out[{c}] = {e};" for c, e in enumerate(outs)]
    return "\n".join(f"    {x}" for x in lines)


def selection(pw: Piecewise, name: str, call: str) -> str:
    """The body of NAME_point: the piece chosen by exact threshold comparisons."""
    if len(pw.pieces) == 1:
        return f"    {piece_name(name, next(iter(pw.pieces)))}({call}, out);"
    sums, number, pieces = piece_switch(pw, c_literal, "({x} >= {b})")
    lines = [f"const int i{d} = {s};" for d, s in enumerate(sums)] + [f"switch ({number}) {{"]
    lines += [f"case {k}: {piece_name(name, idx)}({call}, out); return;" for k, idx in pieces[:-1]]
    lines += [f"default: {piece_name(name, pieces[-1][1])}({call}, out); return;", "}"]
    return "\n".join(f"    {x}" for x in lines)


class CBackend(Backend):
    """The C printer; :class:`~symgeom.codegen.backends.cuda.CudaBackend` changes the qualifiers and templates.

    >>> from symgeom.bezier import BezierCurve
    >>> from symgeom.codegen.kernel import build_kernel
    >>> files = CBackend().render(build_kernel(BezierCurve([[0, 0], [1, 2]])), "ramp")
    >>> sorted(files), "const double t2 = t * 2.0;" in files["ramp.c"], "void ramp(size_t n," in files["ramp.h"]
    (['ramp.c', 'ramp.h'], True, True)
    """

    name = "c"
    language = "C99"
    toolchain_kind = "cc"
    default_flags = ("-O3", "-ffp-contract=off")
    extensions = ("c", "h")
    hint = "cc -O3 -ffp-contract=off -shared -fPIC {name}.c -o lib{name}.so (C99 or later; link nothing)"
    standard = "c99"
    qualifier = "static inline"
    restrict = "restrict"
    templates = (TEMPLATE_SOURCE, TEMPLATE_HEADER)

    def render(self, kernel: Any, name: str) -> dict[str, str]:
        pw = kernel.piecewise
        inputs = pw.inputs
        r = self.restrict
        params = ", ".join(f"double {x}" for x in inputs)
        funcs = [(piece_name(name, idx), piece_body(p.program, inputs)) for idx, p in sorted(pw.pieces.items())]
        funcs.append((f"{name}_point", selection(pw, name, ", ".join(inputs))))
        header = header_lines(kernel, name, self.standard, self.compile_hint(name))
        fields = {
            "name": name,
            "guard": f"{name.upper()}_{self.extensions[1].upper()}",
            "header": "\n".join(f" * {x}".rstrip() for x in header),
            "functions": "\n\n".join(
                f"{self.qualifier} void {f}({params}, double *{r} out)\n{{\n{body}\n}}" for f, body in funcs
            ),
            "signature": "size_t n, " + ", ".join(f"const double *{r} {x}" for x in inputs) + f", double *{r} out",
            "plain_signature": "size_t n, " + ", ".join(f"const double *{x}" for x in inputs) + ", double *out",
            "call_args": ", ".join(f"{x}[k]" for x in inputs),
            "launch_args": ", ".join(inputs),
            "dim": len(pw.outputs),
            "outputs_doc": ", ".join(f"{c}: {o}" for c, o in enumerate(pw.outputs)),
        }
        return {f: t.format(**fields) for f, t in zip(self.files(name), self.templates)}


__all__ = ["CBackend", "piece_body", "selection"]
