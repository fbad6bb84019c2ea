"""What every backend shares: the printer of straight-line programs, names, and the header text.

A backend (SymForce's layout: a printer plus templates per target) is a module in this package defining a
:class:`Backend` subclass; see ``symgeom/codegen/backends/__init__.py`` for how to add one. The printer
walks a :class:`~symgeom.codegen.ir.Program` once: every operation becomes one assignment to a temporary
``t<i>`` (so each printed statement is one IEEE operation, in the program's order), constants are printed
inline by the target's literal function, and the outputs are stored at the end.
"""

from __future__ import annotations

import builtins
import keyword
import textwrap
from collections.abc import Callable
from dataclasses import dataclass
from itertools import product
from typing import Any

from symgeom.codegen.constants import to_double
from symgeom.codegen.ir import Piecewise, Program, selection_threshold
from symgeom.codegen.toolchain import batch_function, build_shared


def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


def _c_standard_library() -> frozenset[str]:
    """Functions, macros and types of the C standard library headers (C17, and the C23 additions a kernel could
    meet), plus the POSIX functions a linked kernel symbol would clash with."""
    math_functions = _words(
        """acos asin atan atan2 cos sin tan acosh asinh atanh cosh sinh tanh exp exp2 expm1 frexp ilogb ldexp log
        log10 log1p log2 logb modf scalbn scalbln cbrt fabs hypot pow sqrt erf erfc lgamma tgamma ceil floor
        nearbyint rint lrint llrint round lround llround trunc fmod remainder remquo copysign nan nextafter
        nexttoward fdim fmax fmin fma"""
    )
    math = (
        math_functions
        | {f + s for f in math_functions for s in ("f", "l")}
        | _words(
            """HUGE_VAL HUGE_VALF HUGE_VALL INFINITY NAN FP_INFINITE FP_NAN FP_NORMAL FP_SUBNORMAL FP_ZERO
            FP_FAST_FMA FP_FAST_FMAF FP_FAST_FMAL FP_ILOGB0 FP_ILOGBNAN MATH_ERRNO MATH_ERREXCEPT math_errhandling
            fpclassify isfinite isinf isnan isnormal signbit isgreater isgreaterequal isless islessequal
            islessgreater isunordered float_t double_t M_E M_LOG2E M_LOG10E M_LN2 M_LN10 M_PI M_PI_2 M_PI_4
            M_1_PI M_2_PI M_2_SQRTPI M_SQRT2 M_SQRT1_2"""
        )
    )
    bits, limits = (8, 16, 32, 64), ("MIN", "MAX")
    ints = {f"{p}int{n}_t" for p, n in product(("", "u"), bits)}
    ints |= {f"{p}int_{k}{n}_t" for p, k, n in product(("", "u"), ("least", "fast"), bits)}
    ints |= {f"{p}INT{n}_{m}" for p, n, m in product(("", "U"), bits, (*limits, "C"))}
    ints |= {f"{p}INT_{k}{n}_{m}" for p, k, n, m in product(("", "U"), ("LEAST", "FAST"), bits, limits)}
    ints |= {f"{io}{c}{n}" for io, c, n in product(("PRI", "SCN"), "diouxX", (*bits, "MAX", "PTR"))}
    other = _words(
        """intptr_t uintptr_t intmax_t uintmax_t INTPTR_MIN INTPTR_MAX UINTPTR_MAX INTMAX_MIN INTMAX_MAX UINTMAX_MAX
        INTMAX_C UINTMAX_C PTRDIFF_MIN PTRDIFF_MAX SIZE_MAX SIG_ATOMIC_MIN SIG_ATOMIC_MAX WCHAR_MIN WCHAR_MAX
        WINT_MIN WINT_MAX imaxabs imaxdiv imaxdiv_t strtoimax strtoumax wcstoimax wcstoumax
        size_t ssize_t ptrdiff_t max_align_t nullptr_t wchar_t wint_t char16_t char32_t char8_t NULL offsetof
        abort abs atexit at_quick_exit atof atoi atol atoll bsearch calloc div exit free getenv labs ldiv llabs
        lldiv malloc mblen mbstowcs mbtowc qsort quick_exit rand realloc srand strtod strtof strtol strtold
        strtoll strtoul strtoull system wcstombs wctomb aligned_alloc div_t ldiv_t lldiv_t EXIT_FAILURE
        EXIT_SUCCESS MB_CUR_MAX RAND_MAX setenv unsetenv putenv mkstemp mkdtemp realpath posix_memalign random
        srandom drand48 erand48 lrand48 mrand48 srand48
        clearerr fclose feof ferror fflush fgetc fgetpos fgets fopen fprintf fputc fputs fread freopen fscanf
        fseek fsetpos ftell fwrite getc getchar gets perror printf putc putchar puts remove rename rewind scanf
        setbuf setvbuf snprintf sprintf sscanf tmpfile tmpnam ungetc vfprintf vfscanf vprintf vscanf vsnprintf
        vsprintf vsscanf FILE fpos_t EOF BUFSIZ FILENAME_MAX FOPEN_MAX L_tmpnam SEEK_CUR SEEK_END SEEK_SET TMP_MAX
        stderr stdin stdout fdopen fileno popen pclose getline getdelim dprintf
        memchr memcmp memcpy memmove memset strcat strchr strcmp strcoll strcpy strcspn strerror strlen strncat
        strncmp strncpy strpbrk strrchr strspn strstr strtok strxfrm strdup strndup strnlen memccpy strtok_r
        strsep strlcpy strlcat bzero bcopy strcasecmp strncasecmp
        isalnum isalpha isblank iscntrl isdigit isgraph islower isprint ispunct isspace isupper isxdigit tolower
        toupper errno EDOM ERANGE EILSEQ assert static_assert NDEBUG bool true false
        CHAR_BIT SCHAR_MIN SCHAR_MAX UCHAR_MAX CHAR_MIN CHAR_MAX MB_LEN_MAX SHRT_MIN SHRT_MAX USHRT_MAX INT_MIN
        INT_MAX UINT_MAX LONG_MIN LONG_MAX ULONG_MAX LLONG_MIN LLONG_MAX ULLONG_MAX
        FLT_RADIX FLT_ROUNDS FLT_EVAL_METHOD DECIMAL_DIG FLT_MANT_DIG DBL_MANT_DIG LDBL_MANT_DIG FLT_DIG DBL_DIG
        LDBL_DIG FLT_MIN_EXP DBL_MIN_EXP LDBL_MIN_EXP FLT_MAX_EXP DBL_MAX_EXP LDBL_MAX_EXP FLT_MAX DBL_MAX LDBL_MAX
        FLT_MIN DBL_MIN LDBL_MIN FLT_EPSILON DBL_EPSILON LDBL_EPSILON FLT_TRUE_MIN DBL_TRUE_MIN LDBL_TRUE_MIN
        clock time difftime mktime strftime asctime ctime gmtime localtime timespec_get clock_t time_t tm timespec
        CLOCKS_PER_SEC TIME_UTC signal raise sig_atomic_t SIGABRT SIGFPE SIGILL SIGINT SIGSEGV SIGTERM SIG_DFL
        SIG_ERR SIG_IGN setjmp longjmp jmp_buf va_list va_start va_arg va_end va_copy setlocale localeconv lconv
        LC_ALL LC_COLLATE LC_CTYPE LC_MONETARY LC_NUMERIC LC_TIME
        feclearexcept fegetenv fegetexceptflag fegetround feholdexcept feraiseexcept fesetenv fesetexceptflag
        fesetround fetestexcept feupdateenv fenv_t fexcept_t FE_DIVBYZERO FE_INEXACT FE_INVALID FE_OVERFLOW
        FE_UNDERFLOW FE_ALL_EXCEPT FE_DOWNWARD FE_TONEAREST FE_TOWARDZERO FE_UPWARD FE_DFL_ENV
        complex imaginary I _Complex_I cabs carg cimag conj cproj creal cexp clog cpow csqrt csin ccos ctan
        casin cacos catan csinh ccosh ctanh casinh cacosh catanh CMPLX
        and and_eq bitand bitor compl not not_eq or or_eq xor xor_eq alignas alignof noreturn thread_local
        atomic_int atomic_bool atomic_flag memory_order kill_dependency thrd_t thrd_create thrd_join mtx_t
        mtx_lock mtx_unlock cnd_t once_flag call_once tss_t WEOF
        main read write open close creat lseek fork vfork execl execle execlp execv execve execvp pipe dup dup2
        sleep usleep nanosleep getpid getppid getuid kill wait waitpid select poll socket connect bind listen
        accept send recv sendto recvfrom shutdown mmap munmap mprotect stat fstat lstat unlink link symlink
        readlink chdir chmod chown access ioctl fcntl umask truncate ftruncate sync fsync dlopen dlsym dlclose
        dlerror pthread_create pthread_join environ"""
    )
    headers = _words(
        """assert complex ctype errno fenv float inttypes iso646 limits locale math setjmp signal stdalign stdarg
        stdatomic stdbit stdbool stdckdint stddef stdint stdio stdlib stdnoreturn string tgmath threads time
        uchar wchar wctype unistd cuda_runtime cuda"""
    )
    return frozenset(math | ints | other | headers)


C_KEYWORDS = _words(
    """auto break case char const continue default do double else enum extern float for goto if inline int long
    register restrict return short signed sizeof static struct switch typedef union unsigned void volatile while
    _Alignas _Alignof _Atomic _Bool _Complex _Generic _Imaginary _Noreturn _Static_assert _Thread_local _BitInt
    constexpr typeof typeof_unqual"""
)

CPP_KEYWORDS = _words(
    """alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t char16_t char32_t class
    compl concept const consteval constexpr constinit const_cast continue co_await co_return co_yield decltype
    default delete do double dynamic_cast else enum explicit export extern false float for friend goto if inline
    int long mutable namespace new noexcept not not_eq nullptr operator or or_eq private protected public register
    reinterpret_cast requires return short signed sizeof static static_assert static_cast struct switch template
    this thread_local throw true try typedef typeid typename union unsigned using virtual void volatile wchar_t
    while xor xor_eq final override import module std cout cin cerr clog endl"""
)


def _cuda_names() -> frozenset[str]:
    """CUDA's qualifiers, built-in variables, vector types and device functions (besides the C library)."""
    kinds = _words("char uchar short ushort int uint long ulong longlong ulonglong float double half bfloat")
    vectors = {f"{t}{n}" for t in kinds for n in (1, 2, 3, 4)}
    vectors |= {f"make_{v}" for v in vectors}
    return frozenset(vectors) | _words(
        """__global__ __device__ __host__ __shared__ __constant__ __managed__ __restrict__ __noinline__
        __forceinline__ __launch_bounds__ __syncthreads __syncwarp __ldg __shfl_sync threadIdx blockIdx blockDim
        gridDim warpSize dim3 half cudaError_t cudaStream_t cudaEvent_t cudaSuccess cudaGetLastError
        cudaPeekAtLastError cudaGetErrorString cudaMalloc cudaMallocManaged cudaFree cudaMemcpy cudaMemcpyAsync
        cudaMemset cudaDeviceSynchronize cudaStreamSynchronize cudaLaunchKernel atomicAdd atomicSub atomicExch
        atomicMin atomicMax atomicInc atomicDec atomicCAS atomicAnd atomicOr atomicXor clock64 rsqrt rsqrtf rcbrt
        rcbrtf sinpi sinpif cospi cospif sincos sincosf sincospi normcdf normcdff normcdfinv erfinv erfcinv
        saturate fdividef exp10 exp10f min max umin umax llmin llmax ullmin ullmax"""
    )


RUST_NAMES = _words(
    """as break const continue crate else enum extern false fn for if impl in let loop match mod move mut pub ref
    return self Self static struct super trait true type unsafe use where while async await dyn abstract become
    box do final macro override priv typeof unsized virtual yield try gen union macro_rules raw safe
    bool char str f32 f64 i8 i16 i32 i64 i128 isize u8 u16 u32 u64 u128 usize core std alloc
    Option Some None Result Ok Err Vec String Box Copy Clone Send Sync Sized Unpin Drop Fn FnMut FnOnce Default
    Eq PartialEq Ord PartialOrd Iterator IntoIterator Extend ToString ToOwned AsRef AsMut Into From TryFrom
    TryInto drop println print eprintln eprint format vec panic assert assert_eq assert_ne debug_assert
    unreachable todo unimplemented writeln matches include env concat stringify line file column cfg"""
)


GENERATED_NAMES = _words("""n k o s e out idx sel part first threads blocks stream R OUTPUTS DOMAIN""")
"""Local and module-level names of the templates (the loop index, the output array, numpy's chunk bounds and
register file, CUDA's launch configuration): an input with one of these names would be overwritten."""

RESERVED_BY_LANGUAGE: dict[str, frozenset[str]] = {
    "C": C_KEYWORDS | _c_standard_library(),
    "C++/CUDA": CPP_KEYWORDS | _cuda_names(),
    "Rust": RUST_NAMES,
    "Python": frozenset(keyword.kwlist + keyword.softkwlist + dir(builtins) + ["type"]),  # as of this interpreter
    "numpy": frozenset({"np", "numpy"}),
    "the generated code": GENERATED_NAMES,
}
"""Names no generated identifier may take, by the language (or the template) that reserves them: keywords,
standard-library functions, macros and types, built-ins, and the names the templates use themselves."""

RESERVED = frozenset().union(*RESERVED_BY_LANGUAGE.values())


def reserved_in(name: str) -> list[str]:
    """The languages (keys of :data:`RESERVED_BY_LANGUAGE`) that reserve ``name``.

    >>> reserved_in("free"), reserved_in("threadIdx"), reserved_in("fn"), reserved_in("lambda"), reserved_in("kernel")
    (['C'], ['C++/CUDA'], ['Rust'], ['Python'], [])
    """
    return [lang for lang, words in RESERVED_BY_LANGUAGE.items() if name in words]


@dataclass
class Statement:
    """One assignment ``target = expression`` to a temporary ``t<i>``."""

    target: str
    expression: str


def temp_name(i: int) -> str:
    return f"t{i}"


SYMBOLS = {"add": "+", "sub": "-", "mul": "*", "div": "/"}


def print_program(
    prog: Program, literal: Callable[[float], str], inputs: tuple[str, ...]
) -> tuple[list[Statement], list[str]]:
    """(statements, output expressions) of a program: operands are temporaries, inputs or literals."""
    names = dict(enumerate(inputs))
    stmts: list[Statement] = []

    def operand(j: int) -> str:
        n = prog.nodes[j]
        if n.op != "const":
            return names[j]
        s = literal(to_double(n.value))
        return f"({s})" if s.startswith("-") else s

    for i, n in enumerate(prog.nodes):
        if n.op in ("input", "const"):
            continue
        a = [operand(j) for j in n.args]
        if n.op == "neg":
            expr = f"-{a[0]}"
        elif n.op == "dot":
            expr = " + ".join(f"{x} * {y}" for x, y in zip(a[::2], a[1::2]))
        else:
            expr = f"{a[0]} {SYMBOLS[n.op]} {a[1]}"
        names[i] = temp_name(i)
        stmts.append(Statement(names[i], expr))
    return stmts, [operand(o) for o in prog.outputs]


def piece_name(name: str, idx: tuple[int, ...]) -> str:
    return f"{name}_piece_" + "_".join(str(i) for i in idx)


def linear(idx: tuple[int, ...], shape: tuple[int, ...]) -> int:
    """The row-major number of the piece ``idx`` in a grid of ``shape``."""
    v = 0
    for i, s in zip(idx, shape):
        v = v * s + i
    return v


def piece_switch(pw: Piecewise, literal: Callable[[float], str], test: str, empty: str = "0"):
    """What every template's piece selection prints: per input the sum of its threshold tests (``test`` formatted
    with the input ``x`` and the literal ``b`` of a :func:`~symgeom.codegen.ir.selection_threshold`; ``empty``
    without breakpoints), the piece number as an expression of ``i0, i1, ...``, and the (number, index) of every
    piece in order."""
    sums = [
        " + ".join(test.format(x=x, b=literal(selection_threshold(b))) for b in bps) or empty.format(x=x)
        for x, bps in zip(pw.inputs, pw.breakpoints)
    ]
    shape = pw.shape
    number = " + ".join(f"i{d}" + "".join(f" * {s}" for s in shape[d + 1 :]) for d in range(len(shape)))
    return sums, number, [(linear(idx, shape), idx) for idx in sorted(pw.pieces)]


class Backend:
    """What every backend has (see ``symgeom/codegen/backends/__init__.py``): the files are ``NAME.<extension>``,
    the build hint is ``hint`` with the name filled in, and a compiled target builds its first file into a shared
    library whose C-ABI batch function ``NAME`` the harness calls."""

    name: str
    language: str
    toolchain_kind: str | None
    default_flags: tuple[str, ...]
    extensions: tuple[str, ...]
    hint: str

    def files(self, name: str) -> tuple[str, ...]:
        return tuple(f"{name}.{e}" for e in self.extensions)

    def compile_hint(self, name: str) -> str:
        return self.hint.format(name=name)

    def build(self, tool, files: dict[str, str], name: str, flags: list[str], ninputs: int):
        return batch_function(build_shared(tool, files, self.files(name)[0], list(flags)), name, ninputs)


def format_bound(x: Any) -> str:
    return f"{float(x):.3e}"


def header_lines(kernel: Any, name: str, target: str, compile_hint: str) -> list[str]:
    """The contract as comment lines (no comment markers): what is computed, the domain, the strategy, the
    proved bound and its assumptions, how to compile."""
    d = kernel.describe()
    obj = d["object"]
    lines = [f"{name}: generated by symgeom.codegen (target {target}). Do not edit; regenerate instead."]
    what = f"{obj['type']}"
    if "degree" in obj:
        what += f", degree {obj['degree']}"
    if obj.get("rational"):
        what += ", rational (weight points, weight first)"
    if "dimension" in obj:
        what += f", {obj['dimension']}-D"
    what += f", coefficients in {obj.get('field', 'QQ')}"
    lines.append(f"Object: {what}.")
    if obj["type"] == "expression":
        lines += [f"  {nm} = {e}" for nm, e in zip(obj["names"], obj["expressions"])]
    lines.append(f"Quantity: {kernel.quantity}; outputs per point: {', '.join(kernel.outputs)}.")
    dom = " x ".join(f"{v} in [{a}, {b}]" for v, (a, b) in zip(kernel.inputs, d["domain"]))
    lines.append(f"Domain: {dom}.")
    if d["pieces"] > 1:
        bps = "; ".join(f"{v}: {', '.join(b) if b else '-'}" for v, b in zip(kernel.inputs, d["breakpoints"]))
        lines.append(f"Pieces: {d['pieces']} (interior breakpoints {bps}); a point on a breakpoint belongs to the")
        lines.append("  piece on its right, selected by exact comparisons.")
    ops = kernel.operation_counts()
    text = (
        f"Evaluation: {kernel.strategy} ({kernel.choice['chosen_by']}: {kernel.choice['reason']}); "
        f"{ops['add']} additions, {ops['mul']} multiplications, {ops['div']} divisions per point, no calls to pow."
    )
    lines += textwrap.wrap(text, 108, subsequent_indent="  ")
    bound = ", ".join(f"{o} {format_bound(b)}" for o, b in zip(kernel.outputs, kernel.absolute_bound))
    lines += [
        "Error bound (proved; report.json has the derivation and the measured errors): for every point of the",
        f"  domain, |computed - exact| <= {bound},",
        "  under IEEE 754 binary64 arithmetic with round to nearest (standard model with gradual underflow).",
        "  Fused multiply-add contraction is allowed; reassociation (-ffast-math, -Ofast) is not and is refused.",
        "  Outside the domain no bound is stated.",
        f"Build: {compile_hint}",
    ]
    return lines


__all__ = [
    "RESERVED",
    "RESERVED_BY_LANGUAGE",
    "Backend",
    "Statement",
    "format_bound",
    "header_lines",
    "linear",
    "piece_name",
    "piece_switch",
    "print_program",
    "reserved_in",
    "temp_name",
]
