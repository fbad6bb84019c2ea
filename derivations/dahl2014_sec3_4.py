"""Dahl 2014, sec. 3.4: fundamental forms, shape operator and principal curvatures of canal surfaces
(3.19)-(3.28), G2 joins (Lemma 3.14, Thm 3.15, (3.29)-(3.33)), G2 with the end sphere (Thm 3.17, Rem. 3.18,
Cor. 3.19), the osculating PE circle and cyclide (Thms 3.20-3.23, (3.36)-(3.42)), K and H (3.43)-(3.44),
developable canal surfaces (Thm 3.25) and self-intersections ((3.45)-(3.47), Thm 3.26).

Three independent routes are compared: the formulas (from the curve f alone, exact rational invariants), the
envelope F(t, theta) = s + r N differentiated numerically at 60+ digits (:mod:`symgeom.canal_geometry.envelope`),
and the exact shape operator of rational canal patches (:mod:`symgeom.canal_geometry.shape`, identities in
Q(t, u))."""

from __future__ import annotations

from functools import cache

import mpmath
from flint import fmpq

from derivations import DAHL
from derivations._dahl3 import (
    CURVES,
    POINTS,
    curve,
    frenet_numbers,
    jet,
    numeric_close,
    printed_forms,
    printed_forms_symbolic,
    printed_shape_operator,
    shape_from_forms,
    sphere_curve_of,
    symbolic_forms,
    symbolic_shape,
    variable_blends,
)
from symgeom.bezier import BezierCurve
from symgeom.canal_geometry.certify import certify_patch
from symgeom.canal_geometry.continuity import (
    bezier_join_conditions,
    curve_join,
    end_sphere_contact,
    sphere_contact_along,
    surface_join,
)
from symgeom.canal_geometry.curvature import (
    gaussian_curvature_formula,
    kappa1_formula,
    mean_curvature_formula,
    principal_curvatures_at,
)
from symgeom.canal_geometry.cyclide import osculating_cyclide, osculating_pe_circle, patch_curve
from symgeom.canal_geometry.envelope import envelope_geometry
from symgeom.canal_geometry.shape import surface_jet
from symgeom.exact.field import Field, shrink
from symgeom.laguerre.curves import SphereCurve
from symgeom.laguerre.minkowski import minkowski_product
from symgeom.laguerre.regularity import (
    canal_is_developable,
    canal_radius_is_regular,
    canal_regularity_function,
    pipe_radius_is_regular,
    printed_condition_3_45_at,
)
from symgeom.verify import Erratum, Proved, check, result

SEC = f"{DAHL}, sec. 3.4"


@cache
def _samples():
    """(curve name, t, theta, frenet numbers, envelope geometry) at every sample point, 60+ digits."""
    out = []
    for name in CURVES:
        f = curve(name)
        for t, th in POINTS:
            out.append((name, t, th, frenet_numbers(f, t, th), envelope_geometry(f, t, th, 40)))
    return out


def _forms_agree(index: int, printed_lambda2: bool = False) -> tuple[bool, mpmath.mpf]:
    worst = mpmath.mpf(0)
    ok = True
    with mpmath.workdps(70):
        for _n, _t, _th, d, g in _samples():
            pf = printed_forms(d, printed_lambda2)
            env = [*g.first, *g.second_plus_N]
            err = abs(pf[index] - env[index]) / (1 + abs(env[index]))
            worst = max(worst, err)
            ok = ok and err < mpmath.mpf(10) ** -35
    return ok, worst


def _form_record(index: int, name: str):
    exact_ok = shrink(symbolic_forms()[index] - printed_forms_symbolic()[index]) == 0
    check(exact_ok, f"{name} differs from the envelope's form in the Frenet-jet symbols")
    ok, worst = _forms_agree(index)
    check(ok, f"{name} differs from the envelope (relative error {mpmath.nstr(worst, 3)})")
    sign = "normal +N" if index >= 3 else "(t, theta) parametrization"
    return Proved(
        f"{name} as printed (nu for the printed v), with the corrected (3.12) and the corrected Lambda_2, is an exact "
        "identity for every curve: F = s + r N differentiated in the Frenet frame of the spine (Frenet equations) "
        "with symbols nu, nu', kappa, kappa', tau, r, r', r'', cos(theta) and the radicals sqrt(nu^2 - r'^2), "
        f"sin(theta) ({sign}); cross-check: the envelope's form by numerical differentiation on "
        f"{len(CURVES)} curves x {len(POINTS)} points, worst relative error {mpmath.nstr(worst, 3)} (60+ digits)"
    )


_FORMS = {
    "eq3.19": "E = nu^2 kappa^2 ((Lambda_1 (1 + r Lambda_2) - X)^2 + r^2 (Lambda_1 tau + (r'/nu) Y)^2)",
    "eq3.20": "F = r^2 nu kappa^2 (tau Lambda_1 + (r'/nu) Y) Lambda_1",
    "eq3.21": "G = r^2 kappa^2 Lambda_1^2",
    "eq3.22": "e = (r ((tau/kappa)(r'/nu) - kappa Lambda_1 Y)^2 + Lambda_1 (1 + 2 r Lambda_2)/r (X - r "
    "Lambda_1 Lambda_2) "
    "- r (1 - Lambda_1^2 Lambda_2^2 + tau^2/kappa^2)) nu^2 kappa^2",
    "eq3.23": "f = -r kappa^2 nu Lambda_1 (tau Lambda_1 + (r'/nu) Y)",
    "eq3.24": "g = -r kappa^2 Lambda_1^2",
}


def _make_form(i: int, key: str):
    @result(
        f"dahl2014.{key}",
        method="identity",
        title=("first" if i < 3 else "second") + f" fundamental form, coefficient {'EFGefg'[i]}",
        source=f"{SEC}.1, eq. ({key[2:]})",
        printed=_FORMS[key] + "; X = r cos(theta), Y = sin(theta)",
    )
    def derive():
        return _form_record(i, f"({key[2:]})")

    return derive


for _i, _k in enumerate(_FORMS):
    _make_form(_i, _k)


@result(
    "dahl2014.eq3.25",
    method="identity",
    title="Lambda_1 and Lambda_2",
    source=f"{SEC}.1, eq. (3.25)",
    printed="Lambda_1 = (1/kappa) sqrt(1 - (r'/v)^2), Lambda_2 = (r' r' - r'' v) / ((1 - (r'/v)^2) v^3)",
)
def eq3_25():
    J = jet()
    # Lambda_1^2 = (1 - rho^2)/kappa^2 and the corrected Lambda_2 (r' nu' - r'' nu)/((1 - rho^2) nu^3), nu nu' = s's''
    q1, q2 = J["d1"][3], J["d2"][3]
    rho2 = shrink(q1 * q1 / J["nu2"])
    check(shrink(J["l1sq"] - (1 - rho2) / J["k2"]) == 0, "Lambda_1^2 identity")
    nu3 = J["nu2"]  # (r' nu' - r'' nu)/((1 - rho^2) nu^3) * nu/nu = (r' s's'' - r'' nu^2)/((1 - rho^2) nu^4)
    check(shrink(J["l2"] - (q1 * J["sd"] - q2 * nu3) / ((1 - rho2) * nu3 * nu3)) == 0, "Lambda_2 identity")
    ok, worst = _forms_agree(3, printed_lambda2=True)
    check(not ok, "the printed Lambda_2 should not reproduce (3.22)")
    exact_forms = symbolic_forms()
    wrong = [i for i, (a, b) in enumerate(zip(exact_forms, printed_forms_symbolic(True))) if shrink(a - b) != 0]
    check(wrong == [0, 3], "with the printed Lambda_2 exactly E and e should fail")
    f = curve("dossier")
    with mpmath.workdps(60):
        d = frenet_numbers(f, "3/10", "7/10")
        k_true = envelope_geometry(f, "3/10", "7/10", 30).kappa[0]
        k_c = kappa1_formula(d["L1"], d["L2"], d["r"], mpmath.cos(d["theta"]))
        k_p = kappa1_formula(d["L1"], d["L2p"], d["r"], mpmath.cos(d["theta"]))
        check(numeric_close(k_c, k_true, 40) and not numeric_close(k_p, k_true, 3), "kappa_1 with Lambda_2 variants")
    return Erratum(
        wrong="the numerator of Lambda_2 is r' r' - r'' v",
        corrected="Lambda_2 = (r' nu' - r'' nu) / ((1 - (r'/nu)^2) nu^3) = (r' (s' . s'') - r'' |s'|^2) / "
        "(|s'|^2 (|s'|^2 "
        "- r'^2)) (rational; nu' = (s' . s'')/nu); Lambda_1^2 = (|s'|^2 - r'^2) |s'|^4 / |s' x s''|^2 "
        "(Lambda_1 as printed)",
        evidence="both forms are identities in the 2-jet symbols; at the dossier's point (t, theta) = (3/10, 7/10) the "
        f"envelope has kappa_1 = {mpmath.nstr(k_true, 15)}, (3.28) gives {mpmath.nstr(k_c, 15)} with the corrected and "
        f"{mpmath.nstr(k_p, 15)} with the printed Lambda_2; in the Frenet-jet symbols (3.19)-(3.24) hold exactly with "
        "the corrected Lambda_2, while with the printed one (3.19) and (3.22) fail (numerically: relative "
        f"{mpmath.nstr(worst, 3)} for (3.22))",
    )


@result(
    "dahl2014.eq3.26",
    method="identity",
    title="Shape operator from the fundamental forms",
    source=f"{SEC}.1, eq. (3.26)",
    printed="S = 1/(EG - F^2) [[eG - fF, fG - gF], [fE - eF, gE - fF]]",
)
def eq3_26():
    import sympy as sp

    # (3.26) as printed is I^{-1} II, for symbolic E, F, G, e, f, g (sympy)
    E, F, G, e, f, g = sp.symbols("E F G e f g")
    D = E * G - F**2
    printed = sp.Matrix([[e * G - f * F, f * G - g * F], [f * E - e * F, g * E - f * F]]) / D
    inv_ii = sp.Matrix([[E, F], [F, G]]).inv() * sp.Matrix([[e, f], [f, g]])
    check(all(sp.cancel(x) == 0 for x in printed - inv_ii), "(3.26) is not I^{-1} II")
    check(all(sp.cancel(x) == 0 for x in sp.Matrix(shape_from_forms(E, F, G, e, f, g)) - inv_ii), "shape_from_forms")
    # the envelope's shape operator in the Frenet-jet symbols (normal +N): eigenvalues -kappa_1, -1/r (every curve)
    Sj, _P, dj = symbolic_shape()
    k1j = shrink(
        (dj["r"] * dj["L1"] * dj["L2"] - dj["X"]) / (dj["r"] * (dj["L1"] * (1 + dj["L2"] * dj["r"]) - dj["X"]))
    )
    trj, detj = shrink(Sj[0][0] + Sj[1][1]), shrink(Sj[0][0] * Sj[1][1] - Sj[0][1] * Sj[1][0])
    check(shrink(trj + k1j + 1 / dj["r"]) == 0 and shrink(detj - k1j / dj["r"]) == 0, "eigenvalues in jet symbols")
    worst = mpmath.mpf(0)
    with mpmath.workdps(70):
        for _n, _t, _th, _d, g in _samples():
            S = shape_from_forms(*g.first, *g.second_plus_N)
            tr, det = S[0][0] + S[1][1], S[0][0] * S[1][1] - S[0][1] * S[1][0]
            k1, k2 = g.kappa  # w.r.t. -N: the eigenvalues of S (normal +N) are -k1, -k2
            worst = max(worst, abs(tr + k1 + k2), abs(det - k1 * k2))
    check(worst < mpmath.mpf(10) ** -35, "(3.26) eigenvalues")
    return Proved(
        "(3.26) as printed equals I^{-1} II identically in symbolic E, F, G, e, f, g (sympy.cancel); with the "
        "envelope's forms (normal +N) in the Frenet-jet symbols its trace and determinant are those of -kappa_1, "
        "-1/r exactly (every curve), i.e. its eigenvalues are -kappa_1, -kappa_2 of the normal -N; cross-check "
        f"against the numerically differentiated envelope at 9 points (trace and determinant agree to "
        f"{mpmath.nstr(worst, 3)}); exact form: symgeom.canal_geometry.shape.Jet.shape_operator"
    )


@result(
    "dahl2014.eq3.27",
    method="identity",
    title="Shape operator of a canal surface",
    source=f"{SEC}.1, eq. (3.27)",
    printed="S = [[(r L1 L2 - X)/(r(L1(1 + r L2) - X)), (v tau L1 + r' Y)/(r(L1(1 + r L2) - X))], [0, 1/r]]",
)
def eq3_27():
    worst = mpmath.mpf(0)
    with mpmath.workdps(70):
        for _n, _t, _th, d, _g in _samples():
            S = shape_from_forms(*printed_forms(d))
            P = printed_shape_operator(d)
            # (3.26) of the printed forms = -(3.27)^T
            for i in range(2):
                for j in range(2):
                    worst = max(worst, abs(S[i][j] + P[j][i]))
    check(worst < mpmath.mpf(10) ** -35, "(3.26) of (3.19)-(3.24) should be -(3.27)^T")
    S, P, _d = symbolic_shape()
    check(all(shrink(S[i][j] + P[j][i]) == 0 for i in range(2) for j in range(2)), "exact -(3.27)^T")
    return Erratum(
        wrong="(3.27) is not what (3.26) gives from (3.19)-(3.24): it is upper triangular and has kappa_2 = +1/r",
        corrected="(3.26) applied to (3.19)-(3.24) (normal +N) is -(3.27)^T = [[-kappa_1, 0], [-(nu tau "
        "Lambda_1 + r' Y)/"
        "(r(Lambda_1 (1 + r Lambda_2) - X)), -1/r]]; (3.27) itself is the transpose of the shape operator for the "
        "normal -N. The eigenvalues kappa_1, 1/r of (3.28) are those of the normal -N",
        evidence="(3.26) of (3.19)-(3.24) = -(3.27)^T exactly in the Frenet-jet symbols (every curve); entrywise at 9 "
        f"points (3 curves), 70 digits: |(3.26) + (3.27)^T| <= {mpmath.nstr(worst, 3)}",
        kind="notation",
    )


@result(
    "dahl2014.eq3.28",
    method="identity",
    title="Principal curvatures of a canal surface",
    source=f"{SEC}.1, eq. (3.28) = (1.6)",
    printed="kappa_1 = (r Lambda_1 Lambda_2 - X) / (r (Lambda_1 (1 + Lambda_2 r) - X)), kappa_2 = 1/r",
)
def eq3_28():
    worst = mpmath.mpf(0)
    with mpmath.workdps(70):
        for _n, _t, _th, d, g in _samples():
            k1 = kappa1_formula(d["L1"], d["L2"], d["r"], mpmath.cos(d["theta"]))
            worst = max(worst, abs(k1 - g.kappa[0]), abs(1 / d["r"] - g.kappa[1]))
    check(worst < mpmath.mpf(10) ** -35, "(3.28) vs envelope")
    S, _P, d = symbolic_shape()
    L1, L2, r, X = d["L1"], d["L2"], d["r"], d["X"]
    k1 = shrink((r * L1 * L2 - X) / (r * (L1 * (1 + L2 * r) - X)))
    check(shrink(S[0][0] + k1) == 0 and shrink(S[1][1] + 1 / r) == 0, "(3.28) exact in jet symbols")
    rows = []
    from symgeom.blends.catalogue import build, quadratic_cone_cone, viviani

    patches = [("variable-radius plane/plane", variable_blends()["A"])]
    patches.append(("Viviani (8, 2)", build(viviani("16/25", "1/2"))))
    patches.append(("elliptic cone/cone (6, 2)", build(quadratic_cone_cone("elliptic", 5, 3, 1, "1/2", 3))))
    for name, p in patches:
        a = certify_patch(p)
        check(a.agree, f"patch {name}")
        rows.append(name)
    return Proved(
        "with the corrected Lambda_2 and the normal -N: (0) exactly for every curve: the eigenvalues of the envelope's "
        "shape operator in the Frenet-jet symbols are (3.28); (1) on rational canal patches ("
        + ", ".join(rows)
        + ") tr S - 1/r "
        "of the exact shape operator equals the rational form (L - N.P)/(a nu^2 + r L - r N.P) of (3.28) "
        "identically in "
        "Q(t, u) and 1/r is an eigenvalue identically; (2) against the numerically differentiated envelope at 9 points "
        f"of 3 curves: worst error {mpmath.nstr(worst, 3)} (70 digits)"
    )


@result(
    "dahl2014.lemma3.14",
    method="identity",
    title="Equal Lambda_1, Lambda_2 give G2 joins ((3.29)-(3.30))",
    source=f"{SEC}.2, Lemma 3.14, eq. (3.29)-(3.30)",
    printed="two canal surfaces are joined G2 if they have the same Lambda_1 and Lambda_2; expanding (3.29): "
    "r Lambda_1 Lambda_1' (Lambda_2 - Lambda_2') + (Lambda_1 - Lambda_1') X = 0 for all X",
)
def lemma3_14():
    F = Field.get(("L1", "L2", "M1", "M2", "r", "X"))
    L1, L2, M1, M2, r, X = F.gens()
    k = (r * L1 * L2 - X) / (r * (L1 * (1 + L2 * r) - X))
    kp = (r * M1 * M2 - X) / (r * (M1 * (1 + M2 * r) - X))
    num = shrink((k - kp) * (r * (L1 * (1 + L2 * r) - X)) * (r * (M1 * (1 + M2 * r) - X)))
    target = shrink(r * L1 * M1 * (L2 - M2) + (L1 - M1) * X)
    check(shrink(num + r * target) == 0 or shrink(num - r * target) == 0, "(3.30)")
    sign = "-" if shrink(num + r * target) == 0 else "+"
    from symgeom.canal_geometry.continuity import lambda_join

    vb = variable_blends()
    sA, sB, sC = vb["spheres"]
    fA, fB, fC = (sphere_curve_of(x) for x in (sA, sB, sC))
    check(lambda_join(fA, 1, fB, 0).g2 and not lambda_join(fA, 1, fC, 0).g2, "Lambda joins of the example curves")
    check(surface_join(vb["A"].surface, ("t", 1), vb["B"].surface, ("t", 0)).g2, "equal Lambdas: G2 surfaces")
    return Proved(
        f"exact identity in Q(Lambda_1, Lambda_2, Lambda_1', Lambda_2', r, X): the numerator of kappa_1 - kappa_1' is "
        f"{sign}r times (3.30); its X^0 and X^1 coefficients vanish iff Lambda_1 = Lambda_1' and Lambda_2 = Lambda_2' "
        "(Lambda_1 Lambda_1' != 0). On the variable-radius blends: equal Lambda_1^2, Lambda_2, Frenet frame and "
        "tangent cone at the join (lambda_join) go with an exact G2 surface join; the G1-only join has different "
        "Lambdas"
    )


@result(
    "dahl2014.thm3.15",
    method="identity",
    title="G2 joins of curves in R^{3,1} give G2 canal surfaces ((3.31)-(3.33))",
    source=f"{SEC}.2, Thm 3.15, eq. (3.31)-(3.33), Rem. 3.16",
    printed="If two curves in R^{3,1} are joined with G2 continuity, so are the canal surfaces; kappa Lambda_1 = "
    "sqrt(1 - (r'/nu)^2) (3.31), Lambda_2/kappa = Lambda_2'/kappa' (3.32), kappa_m/kappa = sqrt(1 - Lambda_1^2 "
    "Lambda_2^2)/(kappa^2 Lambda_1^2) (3.33)",
)
def thm3_15():
    J = jet()
    q1, q2 = J["d1"][3], J["d2"][3]
    rho2 = shrink(q1 * q1 / J["nu2"])
    check(shrink(J["k2"] * J["l1sq"] - (1 - rho2)) == 0, "(3.31)")
    # f'' - (s's''/nu^2) f' = (P/nu^2; kappa w) with kappa w = -kappa^2 Lambda_1^2 Lambda_2  ((n; -kappa L1^2 L2))
    kw = shrink((q2 * J["nu2"] - q1 * J["sd"]) / J["nu2"] ** 2)
    check(shrink(kw + J["k2"] * J["l1sq"] * J["l2"]) == 0, "radius slope of (n; -kappa Lambda_1^2 Lambda_2)")
    rhs = shrink((1 - J["l1sq"] * J["l2"] ** 2) / (J["k2"] ** 2 * J["l1sq"] ** 2))
    check(shrink(J["km2"] / J["k2"] - rhs) == 0, "(3.33) squared")
    rhs2 = shrink((1 - (1 - rho2) * J["l2"] ** 2 / J["k2"]) / (1 - rho2) ** 2)
    check(shrink(rhs - rhs2) == 0, "(3.33) second form squared")
    vb = variable_blends()
    sA, sB, sC = vb["spheres"]
    cjB = curve_join(sphere_curve_of(sA), 1, sphere_curve_of(sB), 0)
    cjC = curve_join(sphere_curve_of(sA), 1, sphere_curve_of(sC), 0)
    check(cjB.g2 and cjC.g1 and not cjC.g2, "curve joins")
    jB = surface_join(vb["A"].surface, ("t", 1), vb["B"].surface, ("t", 0))
    jC = surface_join(vb["A"].surface, ("t", 1), vb["C"].surface, ("t", 0))
    check(jB.g2 and jC.g1 and not jC.g2, "surface joins")
    return Proved(
        "(3.31), the radius slope -kappa Lambda_1^2 Lambda_2 of (n; w) in span(t_m, n_m) (proof of (3.32)) and (3.33) "
        "(both forms, squared) are identities in the 2-jet symbols; so equal K_f = kappa_m n_m (exact, "
        "reparametrization "
        "invariant) forces equal kappa, Lambda_1, Lambda_2. Surface level: variable-radius blends along "
        "G2-joined curves "
        "pass the exact G2 check (Weingarten tensors identical along the common characteristic circle), a G1-only "
        "curve join gives G1 but not G2. As the thesis assumes (Rem. 3.9), the spines' Frenet frames agree there; the "
        "surface-level check itself does not need them"
    )


@result(
    "dahl2014.thm3.17",
    method="identity",
    title="G2 with the end sphere ((3.34)-(3.35))",
    source=f"{SEC}.3, Thm 3.17, eq. (3.34)-(3.35)",
    printed="a canal segment is joined G2 to its end sphere if ||f'|| = 0 or |s'| = 0; kappa_1 = 1/r reduces to "
    "Lambda_1/(r(Lambda_1(1 + r Lambda_2) - X)) = 0 (3.34) with numerator (nu^2 - r'^2) nu = ||f'||^2 |s'| (3.35)",
)
def thm3_17():
    F = Field.get(("L1", "L2", "r", "X"))
    L1, L2, r, X = F.gens()
    k1 = (r * L1 * L2 - X) / (r * (L1 * (1 + L2 * r) - X))
    check(shrink(k1 - 1 / r + L1 / (r * (L1 * (1 + r * L2) - X))) == 0, "(3.34)")
    J = jet()
    # Lambda_1 / (r (...)) with Lambda_1 = sqrt(1 - rho^2)/kappa: numerator ~ (nu^2 - r'^2) nu (3.35) after clearing
    a = J["a"]
    check(shrink(a - (J["nu2"] - J["d1"][3] ** 2)) == 0, "||f'||^2 = nu^2 - r'^2")
    from symgeom.canal_geometry.corner import spherical_corner_blend

    b = spherical_corner_blend()
    tr = b.patches["transition 1"]
    f = patch_curve(tr.spine, tr.radius_curve)
    esc = end_sphere_contact(f, 1)
    check(esc.spine_stationary and esc.predicted_g2, "double control point: |s'| = 0 at the end")
    j = sphere_contact_along(tr.surface, ("t", 1), b.data["vertex sphere"][:3], b.data["vertex sphere"][3])
    check(j.g2, "the transitional blend should be G2 with its end sphere")
    jmid = sphere_contact_along(tr.surface, ("t", 0), [5, 1, 1], 1)
    check(jmid.g1 and not jmid.g2, "at the other end (f' != 0) only G1 with the sphere")
    return Proved(
        "(3.34): kappa_1 - 1/r = -Lambda_1/(r(Lambda_1(1 + r Lambda_2) - X)) exactly; its numerator is Lambda_1 = "
        "sqrt(||f'||^2)/(nu kappa), i.e. (3.35) up to the positive factor |s' x s''|/nu^2 (the thesis's nu^2 - r'^2 = "
        "||f'||^2). Surface level (|s'| = 0 case): a transitional blend of the spherical corner whose polygon "
        "ends in a "
        "double control point is exactly G2 with its end sphere along the limiting circle, while at its start "
        "(f' != 0) "
        "it is G1 but not G2 with the sphere f(0)"
    )


@result(
    "dahl2014.rem3.18",
    method="identity",
    title="Closing and G2 end conditions of Bezier curves of spheres",
    source=f"{SEC}.3, Rem. 3.18",
    printed="for a Bezier curve with control spheres p_0..p_n the canal surface closes at t = 0 if ||p_0 - "
    "p_1|| = 0 and "
    "is G2 with the end sphere if p_0 = p_1",
)
def rem3_18():
    f = SphereCurve.from_bezier(BezierCurve([[0, 0, 0, 0], [1, 0, 0, 1], [2, 1, 0, 1], [3, 3, 1, 2]]))
    e = end_sphere_contact(f, 0)
    check(e.light_like and e.predicted_g2, "||p1 - p0|| = 0 gives ||f'(0)||^2 = 0")
    g = SphereCurve.from_bezier(BezierCurve([[0, 0, 0, 1], [0, 0, 0, 1], [2, 1, 0, 1], [3, 3, 1, 2]]))
    e2 = end_sphere_contact(g, 0)
    check(e2.spine_stationary and e2.limit_direction is not None, "double control point")
    d = [x / 6 for x in e2.limit_direction]  # f''(0) = n(n-1)(p2 - p0) for p1 = p0, n = 3
    check(d == [2, 1, 0, 0], "the limiting direction should be p2 - p0")
    return Proved(
        "||p1 - p0||^2 = 0 gives ||f'(0)||^2 = 0 exactly (the characteristic circle has radius r sqrt(1 - rho^2) = 0: "
        "the surface closes); p0 = p1 gives f'(0) = 0 = s'(0) and the limiting tangent f''(0) = n(n-1)(p2 - p0); the "
        "G2 contact itself is checked on a patch in dahl2014.thm3.17"
    )


@result(
    "dahl2014.cor3.19",
    method="identity",
    title="G2 joins of Bezier curves of spheres with a double control point",
    source=f"{SEC}.3, Cor. 3.19",
    printed="Bezier f with p_-m..p_0 and g with p_0..p_n give G2 canal surfaces if (1) p_-1, p_0, p_1 are "
    "collinear, (2) "
    "p_-2, ..., p_2 span a 2-plane and (3) p_0 is a double control point for both curves",
)
def cor3_19():
    from symgeom.blends.variable import control_spheres, variable_radius_blend
    from symgeom.laguerre import OrientedPlane

    n0 = OrientedPlane(["3/13", "4/13", "12/13"], 0)
    n1 = OrientedPlane(["2/3", "2/3", "1/3"], 0)
    P = [(0, 1), (1, "3/2"), (2, "7/5"), (2, "7/5")]
    Q = [
        (2, "7/5"),
        (2, "7/5"),
        (3, "6/5"),
        (4, "9/5"),
    ]  # p_1 - p_0 = (1, -1/5) vs p_-1 - p_0 = (-1, 1/10): not collinear
    Qc = [(2, "7/5"), (2, "7/5"), (3, "13/10"), (4, "9/5")]  # p_1 - p_0 = (1, -1/10): collinear with p_-1 - p_0
    sP, sQ, sQc = (control_spheres(n0, n1, X) for X in (P, Q, Qc))
    cond = bezier_join_conditions([s.vector for s in sP], [s.vector for s in sQc])
    check(cond.collinear and cond.coplanar and cond.double, "conditions of Cor. 3.19")
    condb = bezier_join_conditions([s.vector for s in sP], [s.vector for s in sQ])
    check(not condb.collinear and condb.double, "the broken example")
    A = variable_radius_blend(n0, n1, sP, endpoint_factors=True)
    B = variable_radius_blend(n0, n1, sQc, endpoint_factors=True)
    Bb = variable_radius_blend(n0, n1, sQ, endpoint_factors=True)
    j = surface_join(A.surface, ("t", 1), B.surface, ("t", 0))
    jb = surface_join(A.surface, ("t", 1), Bb.surface, ("t", 0))
    check(j.g2, "Cor. 3.19 example should be G2")
    check(not jb.g0, "without (1) the limiting characteristic circles differ")
    return Erratum(
        wrong="read literally, (3) 'p_0 is a double control point for both curves' makes p_-1 = p_0 = p_1, so (1) is "
        "vacuous and the limiting characteristic circles need not agree",
        corrected="the polygons are {.., p_-1, p_0, p_0} and {p_0, p_0, p_1, ..}; (1) p_-1, p_0, p_1 collinear (the "
        "limiting tangent lines p_-1 - p_0 and p_1 - p_0 of Rem. 3.18 coincide); then both surfaces are G2 with the "
        "sphere p_0 (Thm 3.17) along the same circle, hence G2 with each other; (2) is automatic in a planar bisector",
        evidence="variable-radius blends of two planes (Alg. 3.8 with the endpoint factors of lambda removed so that "
        "the patch reaches the limiting circle): with (1)-(3) the exact surface-level check gives "
        f"{j.level}; with (3) but not (1) the boundaries differ ({jb.message})",
        kind="thesis",
    )


@result(
    "dahl2014.thm3.20",
    method="identity",
    title="Osculating PE circle (with Cor. 3.23)",
    source=f"{SEC}.4, Thm 3.20, Cor. 3.23",
    printed="if t_m and n_m are defined at f_t there is a unique PE circle in span(t_m, n_m), tangent to f at "
    "f_t, with "
    "the same Minkowski curvature kappa_m",
)
def thm3_20():
    rows = []
    for name in CURVES:
        f = curve(name)
        for t in ("3/10", "-1/4"):
            c = osculating_pe_circle(f, t)
            cc = SphereCurve.from_vector(c.functions, "v")
            check(cc.at(0) == c.point, "c(0) = f(t0)")
            check(cc._at(cc.d1, 0) == c.tangent, "c'(0) = f'(t0)")
            K0 = cc._at(cc.curvature_vector, 0)
            check([shrink(x - y) for x, y in zip(K0, c.curvature_vector)] == [0] * 4, "same curvature vector")
            m = c.centre
            d = [shrink(x - y) for x, y in zip(c.functions, m)]
            check(shrink(minkowski_product(d, d) - c.radius_squared) == 0, "constant Minkowski distance to the centre")
            rows.append(f"{name} t={t} (kappa_m^2 = {shrink(1 / c.radius_squared)})")
    return Proved(
        "c(v) = f0 + (v f' + (a/2) v^2 K)/(1 + (a k/4) v^2), a = ||f'||^2, K = K_f, k = ||K||^2, exactly: "
        "c(0) = f(t0), "
        "c'(0) = f'(t0), the curvature vector of c at 0 is K_f (so t_m, n_m, kappa_m agree), c lies in f0 + "
        "span(f', K) "
        "and ||c(v) - (f0 + K/k)||^2 = 1/k identically in v (a PE circle); the coefficients are forced by "
        "that identity "
        "(uniqueness). Curves: " + "; ".join(rows[:4])
    )


@cache
def _cyclides():
    from symgeom.blends.catalogue import build, quadratic_cone_cone, viviani

    out = []
    for name, p in [
        ("variable-radius plane/plane", variable_blends()["A"]),
        ("Viviani", build(viviani("16/25", "1/2"))),
        ("elliptic cone/cone", build(quadratic_cone_cone("elliptic", 5, 3, 1, "1/2", 3))),
    ]:
        radius = p.radius_curve if p.radius_curve is not None else p.radius
        f = patch_curve(p.spine, radius)
        cy = osculating_cyclide(p.surface, p.spine, radius, f, "1/2")
        out.append((name, p, cy))
    return out


@result(
    "dahl2014.thm3.21",
    method="identity",
    title="A canal surface is G2 with its osculating cyclide along a characteristic circle",
    source=f"{SEC}.4, Thm 3.21",
    printed="along a characteristic circle, a canal surface is G2 continuous with its osculating cyclide",
)
def thm3_21():
    rows = []
    for name, p, cy in _cyclides():
        j = surface_join(p.surface, ("t", "1/2"), cy.surface, ("t", 0))
        check(j.g2, f"{name}: the cyclide should be G2 with the canal patch")
        check(cy.surface.degree == (2, 2), f"{name}: the cyclide patch should have bidegree (2, 2)")
        j2 = surface_join(p.surface, ("t", "1/2"), cy.surface, ("t", 0))
        rows.append(f"{name}: {j2.level}, cyclide bidegree {cy.surface.degree}")
    return Proved(
        "the osculating cyclide built as the (2, 2) patch of touching points of the osculating PE circle c(v) and the "
        "osculating spheres c_hat(u) passes the exact surface-level G2 check along t = 1/2 (same points, "
        "tangent planes "
        "and Weingarten tensors identically in u): " + "; ".join(rows)
    )


@result(
    "dahl2014.thm3.22",
    method="numeric",
    title="The osculating spheres envelope a Dupin cyclide ((3.36)-(3.38), (3.40)-(3.42))",
    source=f"{SEC}.4, Thm 3.22, eq. (3.36)-(3.38), (3.40)-(3.42)",
    printed="c_hat_t(u) = (F_t(u) - N_t(u)/kappa_1; 1/kappa_1) (3.37); its envelope is a Dupin cyclide: the "
    "points at zero "
    "distance from all c_hat_t(u) satisfy x_b = 0, (r'/nu) x_t - kappa Lambda_1^2 Lambda_2 x_n - x_r = 0 (3.41) and "
    "(kappa x_t + r' Lambda_2 x_n/nu)^2 + (kappa_m kappa Lambda_1 x_n - 1/(kappa_m Lambda_1))^2 = 1/(kappa_m "
    "Lambda_1)^2 "
    "(3.42)",
)
def thm3_22():
    rows = []
    for name, _p, cy in _cyclides():
        check(cy.zero_distance and cy.spheres.degree == 2, "zero distance, quadratic c_hat")
        rows.append(f"{name}: c_hat quadratic, ||c(v) - c_hat(u)||^2 = 0 identically")
    # (3.41)-(3.42) in Frenet coordinates, numerically at the points of the osculating PE circle
    worst = mpmath.mpf(0)
    with mpmath.workdps(60):
        for nm in CURVES:
            f = curve(nm)
            t = "3/10"
            c = osculating_pe_circle(f, t)
            fr = f.frenet_frame(t)
            T, n, b = (
                [x.to_mpmath(60) if hasattr(x, "to_mpmath") else mpmath.mpf(int(x.p)) / int(x.q) for x in v]
                for v in (fr.tangent, fr.normal, fr.binormal)
            )
            d = frenet_numbers(f, t, "0")
            k, L1, L2, nu, rd = d["kappa"], d["L1"], d["L2"], d["nu"], d["rd"]
            km = mpmath.sqrt(
                mpmath.mpf(int(f.value("minkowski_curvature_squared", t).p))
                / int(f.value("minkowski_curvature_squared", t).q)
            )
            for vv in (fmpq(1, 5), fmpq(-2, 3), fmpq(3)):
                x = [to - po for to, po in zip(c.functions, c.point)]
                xv = [mpmath.mpf(int(shrink(_val(xi, vv)).p)) / int(shrink(_val(xi, vv)).q) for xi in x]
                xt = mpmath.fdot(xv[:3], T)
                xn = mpmath.fdot(xv[:3], n)
                xb = mpmath.fdot(xv[:3], b)
                xr = xv[3]
                e1 = abs(xb)
                e2 = abs(rd / nu * xt - k * L1**2 * L2 * xn - xr)
                e3 = abs(
                    (k * xt + rd * L2 * xn / nu) ** 2 + (km * k * L1 * xn - 1 / (km * L1)) ** 2 - 1 / (km * L1) ** 2
                )
                worst = max(worst, e1, e2, e3)
    check(worst < mpmath.mpf(10) ** -40, "(3.41)-(3.42)")
    return Proved(
        "exactly: c_hat(u) of (3.37) along the characteristic circle of rational canal patches (kappa_1 rational) is a "
        "quadratic curve in R^{3,1} at zero Minkowski distance from every sphere of the osculating PE circle c(v) "
        "(identity in Q(u, v)): two families of spheres with one envelope, a Dupin cyclide (Rem. 1.6). "
        + "; ".join(rows)
        + f". (3.41)-(3.42) hold at points of c(v) in Frenet coordinates (3 curves x 3 points, worst residual "
        f"{mpmath.nstr(worst, 3)} at 60 digits); (3.38) has the correct -r'/nu sign"
    )


def _val(x, v):
    from symgeom.canal_geometry.functions import value

    return value(x, {"v": v})


@result(
    "dahl2014.cor3.23",
    method="identity",
    title="The osculating PE circle spans the Dupin collar",
    source=f"{SEC}.4, Cor. 3.23, Rem. 3.24",
    printed="c_t(u) is the osculating PE circle of f and its envelope (the Dupin collar) the osculating cyclide",
)
def cor3_23():
    for _name, _p, cy in _cyclides():
        D = cy.surface
        circ = cy.circle
        from symgeom.canal_geometry.functions import surface_functions

        Dt = surface_functions(D, ("v", "u"))
        # D(v, u) lies on the sphere c(v): |D - c_xyz|^2 = c_r^2 (in the segment parameter v' = v/4)
        Fv = Field.get(("v",))
        cv = [shrink(x.subs({"v": Fv.param("v") / 4})) if hasattr(x, "subs") else x for x in circ.functions]
        d = [shrink(a - b) for a, b in zip(Dt, cv[:3])]
        check(shrink(sum(x * x for x in d) - cv[3] ** 2) == 0, "the cyclide is the envelope of the PE circle's spheres")
    return Proved(
        "the (2, 2) cyclide patch lies on every sphere c(v) of the osculating PE circle (|D - c(v)|^2 = r_c(v)^2 "
        "identically) and touches every osculating sphere c_hat(u): it is the envelope of both families; span(t_m, "
        "n_m) contains (t; r'/nu) and (n; -kappa Lambda_1^2 Lambda_2) (dahl2014.thm3.15)"
    )


@result(
    "dahl2014.eq3.39",
    method="identity",
    title="Radius difference of the osculating spheres",
    source=f"{SEC}.4, eq. (3.39)",
    printed="r - 1/kappa_1 = -r Lambda_1 / (r Lambda_1 Lambda_2 - cos(theta))",
)
def eq3_39():
    F = Field.get(("L1", "L2", "r", "c"))
    L1, L2, r, c = F.gens()
    k1 = (L1 * L2 - c) / (L1 * (1 + r * L2) - r * c)
    check(shrink(r - 1 / k1 + L1 / (L1 * L2 - c)) == 0, "corrected (3.39)")
    printed = -r * L1 / (r * L1 * L2 - c)
    check(shrink(r - 1 / k1 - printed) != 0, "printed (3.39) should differ")
    with mpmath.workdps(40):
        d = frenet_numbers(curve("dossier"), "3/10", "7/10")
        cth = mpmath.cos(d["theta"])
        true = d["r"] - 1 / kappa1_formula(d["L1"], d["L2"], d["r"], cth)
        pr = -d["r"] * d["L1"] / (d["r"] * d["L1"] * d["L2"] - cth)
    return Erratum(
        wrong="the denominator mixes X = r cos(theta) and cos(theta)",
        corrected="r - 1/kappa_1 = -r Lambda_1 / (r Lambda_1 Lambda_2 - X) = -Lambda_1 / (Lambda_1 Lambda_2 - "
        "cos(theta))",
        evidence="exact identity in Q(Lambda_1, Lambda_2, r, cos) from (3.28); at the dossier's point: r - 1/kappa_1 = "
        f"{mpmath.nstr(true, 12)}, printed {mpmath.nstr(pr, 12)}",
    )


@result(
    "dahl2014.eq3.43",
    method="identity",
    title="Gaussian curvature of a canal surface",
    source=f"{SEC}.5, eq. (3.43)",
    printed="K = kappa_1 kappa_2 = (Lambda_1 Lambda_2 - cos) / (r (Lambda_1 (1 + Lambda_2 r) - r cos))",
)
def eq3_43():
    return _k_h_record(gaussian_curvature_formula, "K", lambda g: g.kappa[0] * g.kappa[1])


@result(
    "dahl2014.eq3.44",
    method="identity",
    title="Mean curvature of a canal surface",
    source=f"{SEC}.5, eq. (3.44)",
    printed="H = (kappa_1 + kappa_2)/2 = (Lambda_1 (1/2 + r Lambda_2) - r cos) / (r (Lambda_1 (1 + Lambda_2 "
    "r) - r cos))",
)
def eq3_44():
    return _k_h_record(mean_curvature_formula, "H", lambda g: (g.kappa[0] + g.kappa[1]) / 2)


def _printed_k_h(name, L1, L2, r, c):
    """(3.43) resp. (3.44) as printed."""
    den = r * (L1 * (1 + L2 * r) - r * c)
    if name == "K":
        return shrink((L1 * L2 - c) / den)
    return shrink((L1 * (fmpq(1, 2) + r * L2) - r * c) / den)


def _k_h_record(formula, name, env):
    # exactly, for every curve: in the Frenet-jet symbols the envelope's shape operator S (normal +N) has
    # det S = K and -tr S / 2 = H for the normal -N; compare with the printed formula and symgeom's
    S, _P, dj = symbolic_shape()
    jet_value = shrink(S[0][0] * S[1][1] - S[0][1] * S[1][0]) if name == "K" else shrink(-(S[0][0] + S[1][1]) / 2)
    printed = _printed_k_h(name, dj["L1"], dj["L2"], dj["r"], dj["c"])
    check(shrink(jet_value - printed) == 0, f"({name}) as printed differs from the envelope's in the jet symbols")
    check(shrink(formula(dj["L1"], dj["L2"], dj["r"], dj["c"]) - printed) == 0, f"symgeom's {name} formula")
    worst = mpmath.mpf(0)
    with mpmath.workdps(70):
        for _n, _t, _th, d, g in _samples():
            v = formula(d["L1"], d["L2"], d["r"], mpmath.cos(d["theta"]))
            worst = max(worst, abs(v - env(g)))
    check(worst < mpmath.mpf(10) ** -35, name)
    f = curve("dossier")
    pc = principal_curvatures_at(f, "3/10", "pi/2")
    exact_v = pc.gaussian if name == "K" else pc.mean
    check(shrink(exact_v - (pc.kappa1 * pc.kappa2 if name == "K" else (pc.kappa1 + pc.kappa2) / 2)) == 0, "exact")
    return Proved(
        f"{name} of (3.{43 if name == 'K' else 44}) as printed (corrected Lambda_2, normal -N) equals "
        f"{'det S' if name == 'K' else '-tr S / 2'} of the envelope's shape operator S (normal +N) exactly in the "
        "Frenet-jet symbols nu, nu', kappa, kappa', tau, r, r', r'', cos(theta) (every curve; S from the "
        "differentiated F = s + r N, dahl2014.eq3.28), and symgeom's formula is the printed one; cross-check: the "
        f"numerically differentiated envelope at 9 points of 3 curves (worst {mpmath.nstr(worst, 3)}, 70 digits); "
        f"exact at theta = pi/2: {name} = {exact_v}"
    )


@result(
    "dahl2014.thm3.25",
    method="identity",
    title="The only developable regular canal surfaces are cones and cylinders",
    source=f"{SEC}.5, Thm 3.25",
    printed="the numerator of K is linear in cos(theta), giving ||f'||^2 nu^2 kappa = 0 and ||f'|| (nu' r' - "
    "nu'' r) = 0; "
    "so kappa = 0, nu is constant and r'' = 0",
)
def thm3_25():
    from symgeom.blends.variable import control_spheres, variable_radius_blend

    vb = variable_blends()
    n0, n1 = vb["planes"]
    cone = variable_radius_blend(n0, n1, control_spheres(n0, n1, [(0, 1), (2, 3)]))
    K = surface_jet(cone.surface).gaussian_curvature()
    check(shrink(K) == 0, "a cone patch has K = 0 identically")
    f_cone = patch_curve(cone.spine, cone.radius_curve if cone.radius_curve is not None else cone.radius)
    check(canal_is_developable(f_cone), "a linear f is developable")
    # a line spine with non-uniform speed and r affine in arc length: still a cone (nu is not constant)
    g = SphereCurve(["t + t**3", "0", "0"], "(t + t**3)/3 + 1")
    check(canal_is_developable(g), "r affine in the arc length along a line is a cone")
    check(not canal_is_developable(SphereCurve(["t", "0", "0"], "1 + t**2/5")), "r quadratic: not developable")
    KA = surface_jet(vb["A"].surface).gaussian_curvature()
    check(shrink(KA) != 0, "a curved variable blend is not developable")
    return Erratum(
        wrong="the proof's second condition reads ||f'|| (nu' r' - nu'' r) = 0, and 'kappa = 0 means nu is constant'",
        corrected="the coefficient is ||f'|| (nu' r' - r'' nu) (the numerator of Lambda_2); kappa = 0 only makes the "
        "spine a line, and then nu' r' - r'' nu = 0 says dr/ds is constant (r affine in the arc length): cones and "
        "cylinders. The theorem is right",
        evidence="exactly: a Bezier line of spheres gives a patch with det II = 0 identically; K != 0 on a curved "
        "variable-radius blend; s = (t + t^3, 0, 0), r = (t + t^3)/3 + 1 (nu not constant) is developable by the "
        "corrected criterion, r = 1 + t^2/5 is not",
        kind="thesis",
    )


@result(
    "dahl2014.eq3.45",
    method="interval",
    title="Local self-intersections of canal surfaces",
    source=f"{SEC}.5, eq. (3.45)",
    printed="|r| < |Lambda_1 / (cos(theta) - Lambda_1 Lambda_2)| for all t, theta",
)
def eq3_45():
    f = SphereCurve(["(1 - t**2)/(1 + t**2)", "2*t/(1 + t**2)", "0"], "3/4 - t**2")
    check(not printed_condition_3_45_at(f, 0), "the printed condition fails at t = 0")
    from symgeom.laguerre.curves import value_at

    v = value_at(canal_regularity_function(f), "t", fmpq(0))
    check(v > 0, "yet EG - F^2 != 0 on the whole circle t = 0")
    # direct: EG - F^2 of the envelope at theta = 0 (where the printed bound is tightest) is far from zero
    with mpmath.workdps(40):
        g = envelope_geometry(f, 0, "0", 30)
        det = g.first[0] * g.first[2] - g.first[1] ** 2
    check(det > mpmath.mpf(10) ** -3, "envelope regular at theta = 0")
    check(canal_radius_is_regular(curve("dossier"), 0, 1), "dossier curve regular on [0, 1]")
    return Erratum(
        wrong="(3.45) is sufficient, not equivalent: it also bounds |r| by the singular radii of the opposite sign, "
        "which r cannot reach",
        corrected="EG - F^2 = nu^2 kappa^4 r^2 Lambda_1^2 (Lambda_1 (1 + r Lambda_2) - r cos(theta))^2 "
        "vanishes for some "
        "theta iff |Lambda_1 (1 + r Lambda_2)| <= |r|; so the canal surface has no local self-intersection at t iff "
        "Lambda_1^2 (1 + r Lambda_2)^2 > r^2, i.e. (nu^2 ||f'||^2 + r L)^2 > r^2 ||f'||^2 |s' x s''|^2 with L "
        "= r' (s' . "
        "s'') - r'' |s'|^2: a rational positivity condition decided exactly by Sturm sequences "
        "(symgeom.laguerre.regularity.canal_radius_is_regular)",
        evidence="circle spine, r = 3/4 - t^2 at t = 0: Lambda_1 = 1, Lambda_2 = 1/2, the printed bound |r| "
        "(1 + Lambda_1 "
        "Lambda_2) = 9/8 < 1 fails, yet Lambda_1 (1 + r Lambda_2) = 11/8 > 3/4 and the envelope's EG - F^2 at "
        "theta = 0 is "
        f"{mpmath.nstr(det, 6)} (numerically differentiated); the dossier curve is regular on [0, 1] (exact)",
        kind="thesis",
    )


@result(
    "dahl2014.thm3.26",
    method="interval",
    title="Pipe surfaces thinner than the minimal radius of curvature have no local self-intersections ((3.46)-(3.47))",
    source=f"{SEC}.5, Thm 3.26, eq. (3.46)-(3.47)",
    printed="for pipes |r| < 1/|kappa cos(theta)| (3.46), i.e. |r| < 1/|kappa| for all t (3.47)",
)
def thm3_26():
    spine = ["t", "t**2/2", "t**3/6"]
    rows = []
    for R, expect in (("1/2", True), ("9/10", True), ("11/10", False)):
        pipe = SphereCurve(spine, R)
        a = pipe_radius_is_regular(spine, R)
        b = canal_radius_is_regular(pipe)
        check(a == b == expect, f"pipe radius {R}")
        rows.append(f"R = {R}: {'regular' if a else 'self-intersecting'}")
    return Proved(
        "for r' = 0, Lambda_2 = 0 and Lambda_1 = 1/kappa, so the sharp condition of dahl2014.eq3.45 is (3.47); decided "
        "exactly on the whole real line for s = (t, t^2/2, t^3/6) (max kappa = 1): "
        + "; ".join(rows)
        + " (Sturm sequences, pipe_radius_is_regular and canal_radius_is_regular agree)"
    )
