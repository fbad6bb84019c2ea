"""Rust backend: a safe slice API and the C ABI of the C backend, in one self-contained source file.

``NAME_slice(u: &[f64], v: &[f64], out: &mut [f64])`` evaluates into an n x d row-major slice; the
``#[unsafe(no_mangle)] extern "C" fn NAME`` exports the C contract (so the same harness verifies it through
ctypes). Constants are the shortest round-trip decimals, which rustc parses with correct rounding; Rust never
contracts ``a*b + c`` into an FMA by itself. Build as a library with
``rustc --edition 2021 -O --crate-type cdylib NAME.rs`` (rustc >= 1.82) or include it as a module.
"""

from __future__ import annotations

from typing import Any

from symgeom.codegen.backends.base import Backend, header_lines, piece_name, piece_switch, print_program
from symgeom.codegen.constants import decimal_literal

TEMPLATE = """\
{header}
#![allow(non_snake_case, unused_variables, unused_unsafe, clippy::all)]

{functions}

/// Evaluates at the points ({inputs_doc}); `out` holds {dim} values per point ({outputs_doc}).
pub fn {name}_slice({slice_params}, out: &mut [f64]) {{
{length_checks}
    for (k, o) in out.chunks_exact_mut({dim}).enumerate() {{
        {name}_point({inputs_doc}, o);
    }}
}}

/// C ABI: `void {name}(size_t n, {c_params}, double *out)`.
///
/// # Safety
/// The input pointers must be valid for `n` reads and `out` for `{dim} * n` writes, without overlap.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn {name}(n: usize, {ffi_params}, out: *mut f64) {{
    if n == 0 {{
        return;
    }}
{ffi_slices}
    let out = unsafe {{ core::slice::from_raw_parts_mut(out, {dim} * n) }};
    {name}_slice({ffi_args}, out);
}}
"""


def _function(fname: str, inputs: tuple[str, ...], body: str) -> str:
    params = ", ".join(f"{x}: f64" for x in inputs)
    return f"#[inline(always)]\nfn {fname}({params}, out: &mut [f64]) {{\n{body}\n}}"


def _rust_piece(prog, inputs) -> str:
    stmts, outs = print_program(prog, decimal_literal, inputs)
    lines = [f"    let {s.target}: f64 = {s.expression};" for s in stmts]
    return "\n".join(lines + [f"    out[{c}] = {e};" for c, e in enumerate(outs)])


def _rust_selection(pw, name: str, call: str) -> str:
    if len(pw.pieces) == 1:
        return f"    {piece_name(name, next(iter(pw.pieces)))}({call}, out);"
    sums, number, pieces = piece_switch(pw, decimal_literal, "(({x} >= {b}) as usize)")
    lines = [f"    let i{d}: usize = {s};" for d, s in enumerate(sums)] + [f"    match {number} {{"]
    lines += [f"        {k} => {piece_name(name, idx)}({call}, out)," for k, idx in pieces[:-1]]
    return "\n".join([*lines, f"        _ => {piece_name(name, pieces[-1][1])}({call}, out),", "    }"])


class RustBackend(Backend):
    """The Rust printer.

    >>> from symgeom.bezier import BezierCurve
    >>> from symgeom.codegen.kernel import build_kernel
    >>> text = RustBackend().render(build_kernel(BezierCurve([[0, 0], [1, 2]])), "ramp")["ramp.rs"]
    >>> "pub fn ramp_slice(t: &[f64], out: &mut [f64])" in text
    True
    """

    name = "rust"
    language = "Rust"
    toolchain_kind = "rustc"
    default_flags = ("--edition", "2021", "-O")
    extensions = ("rs",)
    hint = "rustc --edition 2021 -O --crate-type cdylib {name}.rs (rustc >= 1.82), or `mod {name};`"

    def render(self, kernel: Any, name: str) -> dict[str, str]:
        pw = kernel.piecewise
        inputs = pw.inputs
        dim = len(pw.outputs)
        funcs = [
            _function(piece_name(name, idx), inputs, _rust_piece(p.program, inputs))
            for idx, p in sorted(pw.pieces.items())
        ]
        funcs.append(_function(f"{name}_point", inputs, _rust_selection(pw, name, ", ".join(inputs))))
        first = inputs[0]
        checks = [f'    assert_eq!({x}.len(), {first}.len(), "inputs of different lengths");' for x in inputs[1:]]
        checks.append(f'    assert_eq!(out.len(), {dim} * {first}.len(), "out must hold {dim} values per point");')
        hdr = header_lines(kernel, name, "rust", self.compile_hint(name))
        text = TEMPLATE.format(
            header="\n".join(f"//! {x}".rstrip() for x in hdr),
            functions="\n\n".join(funcs),
            name=name,
            dim=dim,
            inputs_doc=", ".join(f"{x}[k]" for x in inputs),
            outputs_doc=", ".join(pw.outputs),
            slice_params=", ".join(f"{x}: &[f64]" for x in inputs),
            length_checks="\n".join(checks),
            c_params=", ".join(f"const double *{x}" for x in inputs),
            ffi_params=", ".join(f"{x}: *const f64" for x in inputs),
            ffi_slices="\n".join(f"    let {x} = unsafe {{ core::slice::from_raw_parts({x}, n) }};" for x in inputs),
            ffi_args=", ".join(inputs),
        )
        return {f"{name}.rs": text}


__all__ = ["RustBackend"]
