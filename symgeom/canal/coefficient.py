"""The lifting coefficient lambda: which circle through two points of the sphere a line in CP^1 maps to.

The arc between the liftings X = L(alpha), Y = L(beta) is P_S((1 - u) lambda0 X + u lambda1 Y), u in [0, 1], where
the plane of the circle fixes lambda = lambda0 conj(lambda1) up to a real factor (Dahl 2014, Lemma 2.12 for great
circles, Lemma 3.6 for canal surfaces). The printed formulas

    (2.25)  lambda = ((b0_1 + i b0_2)(b1_1 - i b1_2) + (b0_0 + b0_3)(b1_0 + b1_3)) / (X0 conj(Y0)),
    (3.5)   lambda = ((a0 + a3)(b0 + b3)(B0 + B3) - (a1 + i a2)(b1 - i b2)(B0 - B3)) / (X0 conj(Y0))

(kept for the derivations) depend on the representatives of the Gaussian images and, for (3.5), on the sign of B;
symgeom uses equivalent closed forms in the liftings (dahl_blends.md, App. A, checked in ``symgeom verify``),
lambda = 4 conj(<X, Y>) for pipes (the minor arc) and 4 (conj(X0) Y0 (B0 + B3) - conj(X1) Y1 (B0 - B3)) for canal
surfaces, without the real factors of one sign on the interval, the sign fixed by an exact minor-arc test.
"""

from __future__ import annotations

from collections.abc import Sequence

from flint import fmpq

from symgeom.bezier import BezierCurve
from symgeom.canal.stereographic import I
from symgeom.errors import DegenerateConfigurationError
from symgeom.exact.field import FieldElement, shrink
from symgeom.exact.upoly import UPoly


def pipe_coefficient(X: Sequence[UPoly], Y: Sequence[UPoly]) -> UPoly:
    """lambda = 4 conj(<X, Y>) (the horizontal lift: the minor great-circle arc)."""
    return (X[0].conjugate() * Y[0] + X[1].conjugate() * Y[1]).scale(4)


def canal_coefficient(X: Sequence[UPoly], Y: Sequence[UPoly], B: Sequence[UPoly]) -> UPoly:
    """lambda = 4 (conj(X0) Y0 (B0 + B3) - conj(X1) Y1 (B0 - B3)) for the circle in the plane B . x = 0."""
    return ((X[0].conjugate() * Y[0]) * (B[0] + B[3]) - (X[1].conjugate() * Y[1]) * (B[0] - B[3])).scale(4)


def lemma_2_12(b0: Sequence[UPoly], b1: Sequence[UPoly], X0: UPoly, Y0: UPoly) -> UPoly:
    """(2.25) as printed, for non-antipodal end points: the division by X0 conj(Y0) must be exact."""
    num = (b0[1] + b0[2].scale(I)) * (b1[1] - b1[2].scale(I)) + (b0[0] + b0[3]) * (b1[0] + b1[3])
    return num.exact_div(X0 * Y0.conjugate())


def lemma_2_12_antipodal(b: Sequence[UPoly], B: Sequence[UPoly], X0: UPoly, Y0: UPoly) -> UPoly:
    """(2.26) as printed, for antipodal end points beta^i = (+-b0, b1, b2, b3) and B = (0, s')."""
    num = ((b[1] + b[2].scale(I)) * (B[1] - B[2].scale(I)) + (b[0] + b[3]) * B[3]).scale(I)
    return num.exact_div(X0 * Y0.conjugate())


def lemma_3_6(a: Sequence[UPoly], b: Sequence[UPoly], B: Sequence[UPoly], X0: UPoly, Y0: UPoly) -> UPoly:
    """(3.5) as printed (non-antipodal end points); B = delta (r', s1', s2', s3') (3.7)."""
    num = (a[0] + a[3]) * (b[0] + b[3]) * (B[0] + B[3]) - (a[1] + a[2].scale(I)) * (b[1] - b[2].scale(I)) * (
        B[0] - B[3]
    )
    return num.exact_div(X0 * Y0.conjugate())


def lemma_3_6_antipodal(a: Sequence[UPoly], B: Sequence[UPoly], X0: UPoly, Y0: UPoly) -> UPoly:
    """(3.6) as printed: alpha = (a0, a1, a2, a3), beta = (-a0, a1, a2, a3)."""
    num = ((a[0] + a[3]) * (B[0] - B[3])).scale(I) - (a[1] + a[2].scale(I)) * (B[1].scale(I) + B[2])
    return num.exact_div(X0 * Y0.conjugate())


def real_part_gcd(lam: UPoly) -> UPoly:
    """gcd over the real field of Re(lambda) and Im(lambda) (monic)."""
    re, im = lam.real_part(), lam.imag_part()
    if re.is_zero():
        return im.monic()
    if im.is_zero():
        return re.monic()
    return re.gcd(im)


def sign_on_unit_interval(p: UPoly) -> int | None:
    """+1 or -1 if the real polynomial p keeps one sign on [0, 1] (exactly), None if it vanishes there.

    >>> sign_on_unit_interval(UPoly([2, -1])), sign_on_unit_interval(UPoly([-1, 2]))   # 2 - t; 2 t - 1
    (1, None)
    """
    if p.is_zero():
        return None
    if p.degree() == 0:
        return 1 if p[0] > 0 else -1
    C = BezierCurve.from_monomial([list(p.coeffs)])
    zs = C.zero_set(fmpq(1, 2**20))
    if zs.intervals or zs.exact or zs.identically_zero:
        return None
    v = p(fmpq(1, 2))
    return 1 if v > 0 else -1


def remove_real_factors(lam: UPoly, endpoints: bool = False) -> tuple[UPoly, UPoly, UPoly]:
    """Split off the real polynomial factor g of lambda without zeros on [0, 1] (dividing by it, with its sign, keeps
    the arc); returns (lambda / g, g, the real factor kept). ``endpoints``: also the factors t, 1 - t (zeros at an
    end, e.g. of a double control point, where B = delta (r', s') of (3.7) vanishes), so that the patch reaches the
    limiting characteristic circle there instead of a base point."""
    if lam.is_zero():
        raise DegenerateConfigurationError("the lifting coefficient vanishes identically")
    g = real_part_gcd(lam)
    if g.degree() <= 0:
        return lam, UPoly([1]), UPoly([1])
    # factor g over its field where possible; keep factors with zeros in [0, 1]
    removable = UPoly([1])
    kept = UPoly([1])
    factors = _real_factors(g)
    for f, e in factors:
        s = sign_on_unit_interval(f)
        if s is None and endpoints and f.degree() == 1 and (f(fmpq(0)) == 0 or f(fmpq(1)) == 0):
            v = f(fmpq(1, 2))
            s = 1 if v > 0 else -1
        if s is None:
            kept = kept * f**e
        else:
            removable = removable * (f.scale(s)) ** e
    out = lam.exact_div(removable) if removable.degree() > 0 or removable[0] != 1 else lam
    return out, removable, kept


def _real_factors(g: UPoly) -> list[tuple[UPoly, int]]:
    if all(not isinstance(c, FieldElement) for c in g.coeffs):
        _c, fs = g.to_fmpq_poly().factor()
        return [(UPoly([f[k] for k in range(f.degree() + 1)]), int(e)) for f, e in fs]
    return [(g, 1)]


__all__ = [
    "canal_coefficient",
    "lemma_2_12",
    "lemma_2_12_antipodal",
    "lemma_3_6",
    "lemma_3_6_antipodal",
    "pipe_coefficient",
    "real_part_gcd",
    "remove_real_factors",
    "shrink",
    "sign_on_unit_interval",
]
