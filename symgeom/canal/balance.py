"""Splitting the lifting coefficient lambda = lambda0 conj(lambda1) "as evenly as possible" (Alg. 2.13 step 4,
Alg. 3.5 step 2): the t-degree of the line (1 - u) lambda0 X + u lambda1 Y, max(deg lambda0 + deg X, deg lambda1
+ deg Y), is the patch's. lambda0 is a product of irreducible factors of lambda over Q(i) (Trager,
:mod:`symgeom.exact.gaussian`); when lambda has coefficients outside Q(i), or an even split needs an extension
(Thms 2.19, 2.21), the unsplit (lambda, 1) is used and the :class:`Split` records the degree against the minimum.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

from symgeom.errors import FieldError, NotRationalError
from symgeom.exact.field import FieldElement, exact, shrink, sqrt_of
from symgeom.exact.upoly import UPoly


@dataclass
class Split:
    lambda0: UPoly
    lambda1: UPoly
    line_degree: int
    """t-degree of the line (1 - u) lambda0 X + u lambda1 Y reached."""
    line_degree_minimal: int
    """The lower bound ceil((deg lambda + deg X + deg Y) / 2) (an even split over a large enough field)."""
    method: str
    """'balanced over Q(i)', 'unsplit' or 'trivial'."""


def sqrt_in_real_field(z):
    """A square root of z inside Q or Q(sqrt d) (one radical), or None: for z = a + b sqrt(d) the root
    x + y sqrt(d) has x^2 = (a +- n)/2 with n^2 = a^2 - d b^2 (no nested radicals are created).

    >>> sqrt_in_real_field(exact("3 + 2*sqrt(2)"))
    1 + sqrt(2)
    """
    z = shrink(z)
    if not isinstance(z, FieldElement):
        if z < 0:
            return None
        r, _ = sqrt_of(z)
        return r
    if z.free_params or len(z.used_radicals) != 1 or not z.used_radicals[0].numeric:
        return None
    rad = z.used_radicals[0]
    d = rad.numeric_value
    if d < 0:
        return None
    root_d = z.field.radical(rad)
    b = shrink((z - z.radical_conjugate(rad)) / (2 * root_d))
    a = shrink(z - b * root_d)
    if isinstance(a, FieldElement) or isinstance(b, FieldElement):
        return None
    N = a * a - d * b * b
    if N < 0:
        return None
    try:
        n, _ = sqrt_of(N)
    except NotRationalError:
        return None
    if isinstance(n, FieldElement):
        return None
    for sgn in (1, -1):
        x2 = (a + sgn * n) / 2
        if x2 <= 0:
            continue
        x, _ = sqrt_of(x2)
        if isinstance(x, FieldElement):
            continue
        y = b / (2 * x)
        r = shrink(x + y * root_d)
        if shrink(r * r - z) == 0:
            return r if r.sign() >= 0 else -r
    return None


def _quadratic_roots(lam: UPoly):
    """The roots of a quadratic over K(i) (K real, possibly with square roots) when they lie in K(i) itself:
    the discriminant D = p + i q is a square (x + i y)^2 with x, y in K."""
    a, b, c = lam[2], lam[1], lam[0]
    D = shrink(b * b - 4 * a * c)
    K = lam.field()
    p = shrink(D.real) if isinstance(D, FieldElement) else D
    q = shrink(D.imag) if isinstance(D, FieldElement) else 0

    def in_K(x) -> bool:
        return not isinstance(x, FieldElement) or K.contains(x.shrink().field)

    m = sqrt_in_real_field(shrink(p * p + q * q))
    if m is None or not in_K(m):
        return None
    x2 = shrink((p + m) / 2)
    x = sqrt_in_real_field(x2) if x2 != 0 else 0
    if x is None or not in_K(x):
        return None
    if x != 0:
        y = shrink(q / (2 * x))
    else:
        y = sqrt_in_real_field(shrink((m - p) / 2))
        if y is None or not in_K(y):
            return None
    s = shrink(x + y * exact("I"))
    if shrink(s * s - D) != 0:
        return None
    return [shrink((-b + s) / (2 * a)), shrink((-b - s) / (2 * a))]


def _deg(P) -> int:
    return max(p.degree() for p in P)


def _factors_from_hints(lam: UPoly, hints) -> list | None:
    """Linear factors t - r of lambda for candidate roots r (checked exactly), if they exhaust its degree."""
    rest = lam
    out = []
    for r in hints or ():
        while rest.degree() > 0 and rest(r) == 0:
            f = UPoly([-r, 1])
            rest = rest.exact_div(f)
            out.append((f, 1))
    if rest.degree() == 0 and out:
        return out
    return None


def split_coefficient(lam: UPoly, X, Y, root_hints=None) -> Split:
    """Choose lambda0, lambda1 with lambda = lambda0 conj(lambda1) minimizing the line degree. ``root_hints``
    are candidate roots (e.g. from a closed form); each is checked exactly before it is used."""
    dX, dY, dl = _deg(X), _deg(Y), lam.degree()
    minimal = -(-(dl + dX + dY) // 2)
    if dl <= 0:
        return Split(lam, UPoly([1]), max(dX, dY), max(dX, dY, minimal), "trivial")
    try:
        lc, factors = lam.factor_over_gaussian()
    except FieldError:
        factors = _factors_from_hints(lam, root_hints)
        if factors is None:
            roots = _quadratic_roots(lam) if dl == 2 else None
            if roots is None:
                return Split(lam, UPoly([1]), max(dl + dX, dY), minimal, "unsplit (coefficients outside Q(i))")
            factors = [(UPoly([-r, 1]), 1) for r in roots]
        lc = lam.leading_coefficient()
    # expand multiplicities into a list of (factor, degree)
    items = [f for f, e in factors for _ in range(e)]
    best = None
    n = len(items)
    for k in range(n + 1):
        for subset in combinations(range(n), k):
            d0 = sum(items[i].degree() for i in subset)
            d1 = dl - d0
            cost = max(d0 + dX, d1 + dY)
            if best is None or cost < best[0]:
                best = (cost, subset)
        if n > 14 and k > 3:
            break
    cost, subset = best
    l0 = UPoly([lc])
    rest = UPoly([1])
    for i in range(n):
        if i in subset:
            l0 = l0 * items[i]
        else:
            rest = rest * items[i]
    l1 = rest.conjugate()
    method = "balanced over Q(i)" if cost == minimal else "best split over Q(i) (minimal needs an extension)"
    return Split(l0, l1, cost, minimal, method)


__all__ = ["Split", "split_coefficient"]
