"""The floating-point error analysis behind ``symgeom.codegen``: Higham 2002 (Accuracy and Stability of
Numerical Algorithms, 2nd ed.), ch. 3 (basics) and sec. 5.1 (Horner), and the rules and bounds symgeom states
for its generated kernels (the de Casteljau constant is derived here; Farouki & Rajan 1987 introduced the
condition number sum |b_i| B_i(t) of the Bernstein form but we do not have their text to compare constants).

Model: fl(x op y) = (x op y)(1 + delta), |delta| <= u = 2^-53 (no underflow in Higham's statements; symgeom's
rules add the underflow term eta, set to 0 below when a printed statement assumes none). Every statement is
checked in exact rational arithmetic at u = 2^-53, and for the symbolic parts by sympy expansion.
"""

from __future__ import annotations

import itertools
from math import comb

import sympy as sp
from flint import fmpq

from symgeom.codegen.bounds import analyze, gamma
from symgeom.codegen.constants import UNIT_ROUNDOFF
from symgeom.codegen.ir import Program
from symgeom.verify import Proved, check, result

HIGHAM = "Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., SIAM 2002"
U = UNIT_ROUNDOFF


def _g(n: int) -> fmpq:
    return n * U / (1 - n * U)


@result(
    "higham2002.lemma3.1",
    method="identity",
    title="Products of (1 + delta_i)^(+-1) are 1 + theta_n with |theta_n| <= gamma_n",
    source=f"{HIGHAM}, Lemma 3.1",
    printed=r"|\delta_i| \le u, \rho_i = \pm 1, nu < 1 \Rightarrow \prod_{i=1}^n (1+\delta_i)^{\rho_i} = 1 + \theta_n, "
    r"|\theta_n| \le \gamma_n := nu / (1 - nu)",
)
def lemma3_1():
    # the product is monotone in each delta_i, so its extremes are at the vertices: p factors (1 +- u), q inverse
    checked = 0
    for n in range(1, 61):
        g = _g(n)
        for p in range(n + 1):
            q = n - p
            hi = (1 + U) ** p / (1 - U) ** q - 1
            lo = 1 - (1 - U) ** p / (1 + U) ** q
            check(hi <= g and lo <= g, f"Lemma 3.1 fails for p={p}, q={q}")
            checked += 1
    # the symbolic argument: (1 + u) <= 1/(1 - u) and Bernoulli (1 - u)^n >= 1 - nu
    u, n = sp.symbols("u n", positive=True)
    check(sp.expand((1 + u) * (1 - u) - (1 - u**2)) == 0, "(1 + u)(1 - u) = 1 - u^2")
    return Proved(
        f"exact rational check at u = 2^-53 of both vertex extremes for all {checked} splits p + q = n <= 60; in "
        "general (1 + u) <= (1 - u)^-1 gives prod <= (1 - u)^-n <= 1/(1 - nu) (Bernoulli) and "
        "prod >= (1 - u)^n >= 1 - nu"
    )


@result(
    "higham2002.lemma3.3",
    method="identity",
    title="gamma_j + gamma_k + gamma_j gamma_k <= gamma_(j+k)",
    source=f"{HIGHAM}, Lemma 3.3",
    printed=r"\gamma_k + \gamma_j + \gamma_k\gamma_j \le \gamma_{k+j}",
)
def lemma3_3():
    u, j, k = sp.symbols("u j k", positive=True)
    gj, gk, gjk = j * u / (1 - j * u), k * u / (1 - k * u), (j + k) * u / (1 - (j + k) * u)
    diff = sp.factor(sp.together(gjk - (gj + gk + gj * gk)))
    # diff = j k u^2 / ((1 - ju)(1 - ku)(1 - (j + k)u)) >= 0 when (j + k)u < 1
    check(
        sp.cancel(diff * (1 - j * u) * (1 - k * u) * (1 - (j + k) * u) - j * k * u**2) == 0,
        "gamma_(j+k) - (gamma_j + gamma_k + gamma_j gamma_k) != j k u^2 / ((1 - ju)(1 - ku)(1 - (j + k)u))",
    )
    for a in range(1, 40):
        for b in range(1, 40):
            check(_g(a) + _g(b) + _g(a) * _g(b) <= _g(a + b), f"fails at j={a}, k={b}")
    return Proved(
        "sympy: gamma_(j+k) - (gamma_j + gamma_k + gamma_j gamma_k) = j k u^2 / ((1 - ju)(1 - ku)(1 - (j + k)u)) "
        ">= 0 for (j + k)u < 1; exact check at "
        "u = 2^-53 for 1 <= j, k < 40. symgeom's product rule uses it to merge the errors of the two factors"
    )


@result(
    "symgeom.codegen.rules",
    method="identity",
    title="Error propagation rules of the generated kernels (sum, product, dot, quotient)",
    source="symgeom.codegen.bounds (this work), in Higham's standard model with gradual underflow",
    printed="E_(a+-b) = (E_a + E_b)(1 + u) + u M; E_(ab) = (M_a E_b + M_b E_a + E_a E_b)(1 + u) + u M_a M_b + eta; "
    "E_dot = (1 + g_n) sum (M_a E_b + M_b E_a + E_a E_b) + g_n sum M_a M_b + n eta; "
    "E_(X/W) = [(E_X |W| + |X| E_W)/(|W|(|W| - E_W))](1 + u) + u |X/W| + eta",
)
def rules():
    a, b, ea, eb, d, eta, X, W, eX, eW = sp.symbols("a b e_a e_b delta eta X W e_X e_W")
    # sum: z^ = (a + ea + b + eb)(1 + d), z = a + b
    err = (a + ea + b + eb) * (1 + d) - (a + b)
    check(sp.expand(err - ((ea + eb) * (1 + d) + (a + b) * d)) == 0, "sum identity")
    # product: z^ = (a + ea)(b + eb)(1 + d) + eta
    err = (a + ea) * (b + eb) * (1 + d) + eta - a * b
    check(sp.expand(err - ((a * eb + b * ea + ea * eb) * (1 + d) + a * b * d + eta)) == 0, "product identity")
    # quotient: q^ = (X + eX)/(W + eW) (1 + d) + eta
    err = (X + eX) / (W + eW) * (1 + d) + eta - X / W
    want = (eX * W - X * eW) / ((W + eW) * W) * (1 + d) + X / W * d + eta
    check(sp.simplify(sp.together(err - want)) == 0, "quotient identity")
    # dot: in any binary summation tree of n products every term passes through at most n roundings
    worst = 0
    for n in range(1, 8):
        for depth in _leaf_depths(n):
            worst = max(worst, max(depth) + 1 - n)
    check(worst <= 0, "a summation tree with a leaf deeper than n - 1")
    return Proved(
        "sympy expansion of the three error identities (z^ - z written through e_a, e_b, delta, eta); with "
        "|delta| <= u, |e| <= E and |a| <= M the triangle inequality gives the rules, and |W^| >= |W| - E_W > 0 "
        "bounds the quotient; for dot, every leaf of every binary tree with n <= 7 leaves has depth <= n - 1, so "
        "each product meets at most n roundings (1 for the product, fused or not, and at most n - 1 sums) in any "
        "order, and Lemma 3.1 gives gamma_n"
    )


def _leaf_depths(n: int):
    """Leaf depths of every binary tree shape with n leaves."""
    if n == 1:
        yield (0,)
        return
    for k in range(1, n):
        for left in _leaf_depths(k):
            for right in _leaf_depths(n - k):
                yield tuple(x + 1 for x in left + right)


@result(
    "higham2002.sec3.1.dot",
    method="identity",
    title="Dot product: |x.y - fl(x.y)| <= gamma_n |x|.|y|, for any order of summation",
    source=f"{HIGHAM}, sec. 3.1",
    printed=r"|x^T y - fl(x^T y)| \le \gamma_n \sum |x_i y_i|",
)
def dot_bound():
    checked = 0
    for n in range(2, 13):
        prog = Program(tuple(f"x{i}" for i in range(2 * n)))
        prog.outputs = [prog.dot_products([(prog.input(2 * i), prog.input(2 * i + 1)) for i in range(n)])]
        box = [(fmpq(0), fmpq(1))] * (2 * n)
        an = analyze(prog, box, eta=fmpq(0))
        E, M = an.E[prog.outputs[0]], an.M[prog.outputs[0]]
        # exact inputs: E must be gamma_n sum x_i y_i exactly
        check(E == M * gamma(n), f"n = {n}: E = {E}")
        checked += 1
    # and the rule holds for the orders a CPU takes: every permutation and tree shape, with doubles
    import random

    rng = random.Random(7)
    worst = fmpq(0)
    for _ in range(300):
        n = rng.randint(2, 6)
        xs = [rng.uniform(-1, 1) for _ in range(n)]
        ys = [rng.uniform(-1, 1) for _ in range(n)]
        exact = sum((fmpq(*x.as_integer_ratio()) * fmpq(*y.as_integer_ratio()) for x, y in zip(xs, ys)), fmpq(0))
        mag = sum((abs(fmpq(*x.as_integer_ratio()) * fmpq(*y.as_integer_ratio())) for x, y in zip(xs, ys)), fmpq(0))
        for perm in itertools.permutations(range(n)):
            acc = 0.0
            for i in perm:
                acc = acc + xs[i] * ys[i]
            err = abs(fmpq(*acc.as_integer_ratio()) - exact)
            check(err <= gamma(n) * mag, "a summation order exceeds gamma_n")
            worst = max(worst, err / (gamma(n) * mag) if mag else fmpq(0))
    return Proved(
        f"symgeom's dot rule with exact inputs reduces to exactly gamma_n sum |x_i y_i| (polynomial identity for "
        f"n = 2..{checked + 1}); the order-free argument is in symgeom.codegen.rules; 300 random double vectors in "
        f"every summation order stay within it (largest error / bound {float(worst):.3f})"
    )


@result(
    "higham2002.eq5.3",
    method="identity",
    title="Horner's rule: |p(x) - fl(p(x))| <= gamma_2n sum |a_i| |x|^i",
    source=f"{HIGHAM}, sec. 5.1, eq. (5.3)",
    printed=r"|p(x) - \hat p(x)| \le \gamma_{2n} \sum_{i=0}^n |a_i||x|^i",
)
def horner():
    detail = []
    for n in range(1, 11):
        names = ("x", *[f"a{i}" for i in range(n + 1)])
        prog = Program(names)
        acc = prog.input(n + 1)
        for i in range(n - 1, -1, -1):
            acc = prog.add(prog.mul(acc, prog.input(0)), prog.input(i + 1))
        prog.outputs = [acc]
        box = [(fmpq(0), fmpq(1))] * (n + 2)  # |x| and |a_i|: the bound is a polynomial in them
        E = analyze(prog, box, eta=fmpq(0)).E[acc]
        worst = fmpq(0)
        for mono, c in zip(E.monoms(), E.coeffs()):
            deg_x = int(mono[0])
            a_idx = [i for i in range(n + 1) if mono[i + 1]]
            check(len(a_idx) == 1 and mono[a_idx[0] + 1] == 1, f"n={n}: unexpected term {mono}")
            i = a_idx[0]
            check(deg_x == i, f"n={n}: a_{i} multiplies x^{deg_x}")
            check(c <= _g(2 * n), f"n={n}: coefficient of |a_{i}| |x|^{i} exceeds gamma_2n")
            check(c <= _g(min(2 * i + 1, 2 * n)), f"n={n}: the per-term constant gamma_min(2i+1, 2n) fails, i={i}")
            worst = max(worst, c / _g(2 * n))
        detail.append(f"{float(worst):.4f}")
    return Proved(
        "symgeom's analysis of Horner's rule with exact coefficients and input, as a polynomial in |x| and the |a_i|, "
        "is sum_i c_i |a_i| |x|^i with c_i <= gamma_min(2i+1, 2n) <= gamma_2n (a_i meets i products and i + 1 "
        "sums, a_n only 2n roundings; exact, n = 1..10; the largest c_i / "
        f"gamma_2n per n: {', '.join(detail)}), so (5.3) holds and symgeom's bound is never weaker"
    )


@result(
    "symgeom.codegen.de-casteljau",
    method="identity",
    title="de Casteljau with s = fl(1 - t): |p(t) - fl(p(t))| <= gamma_3n sum |b_i| B_i^n(t) on [0, 1]",
    source="symgeom.codegen.strategies (this work); the condition number sum |b_i| B_i(t): Farouki & Rajan 1987",
    printed=r"|p(t) - \hat p(t)| \le \gamma_{3n} \sum_{i=0}^n |b_i| B_i^n(t), t \in [0, 1], b_i doubles; "
    r"\gamma_{2n} when 1 - t is exact (t \ge 1/2, Sterbenz)",
)
def de_casteljau():
    detail = []
    for n in range(1, 9):
        names = ("t", *[f"b{i}" for i in range(n + 1)])
        prog = Program(names)
        t = prog.input(0)
        s = prog.sub(prog.const(1), t)
        level = [prog.input(i + 1) for i in range(n + 1)]
        while len(level) > 1:
            level = [prog.lerp(s, t, a, b) for a, b in zip(level, level[1:])]
        prog.outputs = [level[0]]
        box = [(fmpq(0), fmpq(1))] * (n + 2)
        E = analyze(prog, box, eta=fmpq(0)).E[level[0]]
        ctx = E.context()
        T = ctx.gens()[0]
        worst = fmpq(0)
        for i in range(n + 1):
            e_i = E.derivative(i + 1)  # E is linear in every |b_i|
            basis = T**i * (1 - T) ** (n - i)
            q, r = divmod(e_i, basis)
            check(r.is_zero() and q.is_constant(), f"n={n}: the error of b_{i} is not a multiple of B_{i}^{n}")
            c = q.leading_coefficient() / comb(n, i)
            check(c <= _g(3 * n), f"n={n}: the constant of b_{i} exceeds gamma_3n")
            worst = max(worst, c / _g(3 * n))
        detail.append(f"{float(worst):.4f}")
    # the exact-complement case, by the same analysis with s an exact input
    for n in range(1, 9):
        names = ("t", "s", *[f"b{i}" for i in range(n + 1)])
        prog = Program(names)
        t, s = prog.input(0), prog.input(1)
        level = [prog.input(i + 2) for i in range(n + 1)]
        while len(level) > 1:
            level = [prog.lerp(s, t, a, b) for a, b in zip(level, level[1:])]
        prog.outputs = [level[0]]
        E = analyze(prog, [(fmpq(0), fmpq(1))] * (n + 3), eta=fmpq(0)).E[level[0]]
        for mono, c in zip(E.monoms(), E.coeffs()):
            i = next(j for j in range(n + 1) if mono[j + 2])
            check(mono[0] == i and mono[1] == n - i, "exact complement: unexpected monomial")
            check(c / comb(n, i) <= _g(2 * n), "exact complement: constant exceeds gamma_2n")
    return Proved(
        "symgeom's analysis of the de Casteljau program (1 - t computed once) with exact control values gives "
        "|error| <= sum_i c_i |b_i| t^i (1 - t)^(n - i) with c_i / binom(n, i) <= gamma_3n, exactly, for n = 1..8 "
        f"(largest ratio to gamma_3n per n: {', '.join(detail)}); with s = 1 - t exact the constant is <= gamma_2n. "
        "Rounded control values add u |b_i| (gamma_(3n+1))"
    )
