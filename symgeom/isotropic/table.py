"""The reconstructed Table 5.2 of Dahl 2014 (its chapter 5 is missing from our copy), produced by computation.

For every canonical form of :mod:`symgeom.isotropic.forms` (at its sample parameters and at its special
members) :func:`form_report` computes, with nothing looked up:

* the families of i-M circles (:mod:`symgeom.isotropic.families`), each with a parametrization in which it is
  isoparametric, verified exactly;
* for each parametrization the dual PN surface (1.10) and its bidegree, with the PN certificate; the smallest
  one is "the" dual parametrization; optionally the exact implicit degree (:mod:`symgeom.isotropic.implicit`);
* the tangent cones of each family: the implicit equation of the cone of the generic member (a polynomial in
  X1, X2, X3 and the family parameter t) and, at one member, the exact check that the dual touches the cone along
  the dual curve with the same oriented normals, and that curve's degree (Rem. 1.9: at most 4);
* whether the dual is a canal surface: the families along which the quadric touches i-M spheres, the curve of
  oriented spheres in R^{3,1} and its class (:mod:`symgeom.isotropic.canal`); two such families: a Dupin cyclide.

Cones have their vertex at the origin in canonical position, where the dual degenerates to a conic; their duals
are computed after lifting the vertex to (0, 0, 1) (``CanonicalForm.dual_lift``), as dahl_isotropic.md does.
Isotropic (vertical) cylinders have no dual: TF_012 vanishes identically.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from symgeom.errors import DegenerateConfigurationError
from symgeom.exact.field import exact, sqrt_of
from symgeom.isotropic.canal import conic_class, swapped, tangent_sphere_family
from symgeom.isotropic.cones import family_cone, verify_tangency
from symgeom.isotropic.duality import dual_surface
from symgeom.isotropic.families import CircleFamily, im_circle_families
from symgeom.isotropic.forms import FORMS, CanonicalForm, form
from symgeom.isotropic.implicit import implicit_equation
from symgeom.isotropic.polymap import PolyVector
from symgeom.isotropic.space import IsotropicIsometry

MEMBER_T = "1/3"


@dataclass
class FamilyReport:
    family: CircleFamily
    dual_bidegree: tuple[int, int] | None
    cone_equation: str | None
    cone_kind: str | None
    tangency: dict | None
    canal: dict | None

    def to_json(self) -> dict:
        d = self.family.to_json()
        d.update(
            dual_bidegree=list(self.dual_bidegree) if self.dual_bidegree else None,
            tangent_cone_family={"equation (generic member t)": self.cone_equation, "kind": self.cone_kind},
            tangency_at_member=self.tangency,
            tangent_spheres=self.canal,
        )
        return d


@dataclass
class FormReport:
    form: CanonicalForm
    member: str
    values: dict
    families: list[FamilyReport]
    counts: dict
    dual_position: str
    dual_bidegree: tuple[int, int] | None
    implicit_degree: int | None
    canal: str
    canal_classes: list[str]
    thesis_symbols: list[str]
    dupin: bool
    all_plane_sections: bool
    notes: list[str] = field(default_factory=list)

    def to_json(self) -> dict:
        return {
            "number": self.form.number,
            "key": self.form.key,
            "name": self.form.name,
            "member": self.member,
            "values": {k: str(v) for k, v in self.values.items()},
            "equation": str(self.form.quadric(self.values)) + " = 0",
            "families": self.counts,
            "every_plane_section_is_an_im_circle": self.all_plane_sections,
            "dual_position": self.dual_position,
            "dual_bidegree": list(self.dual_bidegree) if self.dual_bidegree else None,
            "dual_implicit_degree": self.implicit_degree,
            "dual_is_canal": self.canal,
            "canal_curve_classes": self.canal_classes,
            "l_class_symbols_attested_in_seed": self.thesis_symbols,
            "dupin_cyclide": self.dupin,
            "tangent_cone_families": sum(1 for f in self.families if f.cone_equation),
            "family_details": [f.to_json() for f in self.families],
            "notes": self.notes,
        }


def _family_report(Q, fam: CircleFamily, with_cones: bool) -> FamilyReport:
    F = fam.parametrization
    try:
        d = dual_surface(F)
        bideg = d.bidegree
    except DegenerateConfigurationError:
        d, bideg = None, None
    cone_eq = cone_kind = None
    tang = None
    if with_cones and d is not None:
        T = family_cone(F)
        cone_eq = T.equation_text()
        cone_kind = "cylinder" if T.is_cylinder else "cone"
        try:
            Tm = family_cone(F, MEMBER_T)
            chk = verify_tangency(F, d, Tm, {"t": MEMBER_T})
            tang = {
                "t": MEMBER_T,
                "planes_tangent_with_orientation": chk.planes_tangent,
                "dual_curve_on_cone": chk.dual_on_cone,
                "touching_curve_degree": chk.touching_curve_degree,
                "cone": Tm.to_json(),
            }
        except DegenerateConfigurationError as err:
            tang = {"t": MEMBER_T, "degenerate": str(err)}
    canal = None
    for ff in [fam] + ([swapped(fam)] if fam.dimension == 2 else []):
        sf = tangent_sphere_family(Q, ff)
        if sf is not None:
            cc = conic_class(sf.curve)
            entry = {
                "curve_class": cc.label,
                "thesis_symbol": cc.thesis_symbol,
                "spheres": [str(x) for x in sf.curve.affine_sympy()],
            }
            canal = canal or []
            canal.append(entry)
    return FamilyReport(fam, bideg, cone_eq, cone_kind, tang, canal)


def vertical_cylinder_parametrization(F: CanonicalForm, vals: dict):
    """A rational parametrization (s along the top-view conic, t vertical) of a vertical cylinder form."""
    s, t = exact("s"), exact("t")
    if F.key == "vertical-parabolic-cylinder":
        p = exact(vals["p"])
        return PolyVector.from_functions([s * s / (2 * p), s, t], ("s", "t"))
    a, _ = sqrt_of(exact(vals["A2"]))
    b, _ = sqrt_of(exact(vals["B2"]))
    e = 1 if F.key == "vertical-elliptic-cylinder" else -1  # the rational ellipse or hyperbola
    w = 1 + e * s * s
    return PolyVector.from_functions([w, a * (1 - e * s * s), b * 2 * s, t * w], ("s", "t"), homogeneous=True)


def form_report(
    key: str | int | CanonicalForm,
    values: dict | None = None,
    member: str = "sample",
    implicit: bool = False,
    with_cones: bool = True,
) -> FormReport:
    """The Table 5.2 row of one canonical form at ``values`` (default: its sample values).

    >>> row = summary_row(form_report("vertical-cone", with_cones=False))
    >>> row["L"], row["E"], row["dual bidegree"], row["canal"]
    (1, 2, (4, 2), 'yes')
    """
    F = key if isinstance(key, CanonicalForm) else form(key)
    vals = dict(F.sample if values is None else values)
    Q = F.quadric(vals)
    notes: list[str] = []
    position = "canonical"
    if F.dual_lift:
        Q = Q.transform(IsotropicIsometry.translation_by(0, 0, F.dual_lift))
        position = f"vertex lifted to (0, 0, {F.dual_lift})"
    fams = im_circle_families(Q)
    reports = [_family_report(Q, f, with_cones and not F.isotropic) for f in fams.families]
    best = min((r for r in reports if r.dual_bidegree), key=lambda r: sum(r.dual_bidegree), default=None)
    impl = None
    if F.isotropic:
        G = vertical_cylinder_parametrization(F, vals)
        if not Q.contains_map(G):  # pragma: no cover - the parametrizations are exact
            raise DegenerateConfigurationError("internal: the vertical cylinder parametrization is off the surface")
        try:
            dual_surface(G)
            notes.append("unexpected: the dual of a vertical cylinder exists")  # pragma: no cover
        except DegenerateConfigurationError as err:
            notes.append(f"isotropic cylinder, its rulings are vertical; dual: {err}")
    elif best is not None and implicit:
        impl = implicit_equation(dual_surface(best.family.parametrization).surface).degree
    entries = [c for r in reports for c in r.canal or []]
    n_canal, classes = len(entries), [c["curve_class"] for c in entries]
    symbols = [c["thesis_symbol"] for c in entries if c["thesis_symbol"]]
    if any("a point" == c for c in classes):
        canal = "a single sphere (the quadric is an i-M sphere)"
    elif n_canal >= 2:
        canal = "yes: a Dupin cyclide (two families of tangent spheres)"
    elif n_canal == 1:
        canal = "yes"
    else:
        canal = "no" if not F.isotropic else "no dual"
    return FormReport(
        F,
        member,
        vals,
        reports,
        fams.counts(),
        position,
        best.dual_bidegree if best else None,
        impl,
        canal,
        sorted(set(classes)),
        sorted(set(symbols)),
        n_canal >= 2 and "a point" not in classes,
        fams.all_plane_sections,
        notes,
    )


def table(implicit: bool = False, with_cones: bool = True, special: bool = True) -> list[FormReport]:
    """Every canonical form (and, with ``special``, every special member): the reconstructed Table 5.2."""
    rows = [(F, name, vals) for F in FORMS for name, vals in (("sample", None), *(F.special if special else ()))]
    return [form_report(F, vals, member=name, implicit=implicit, with_cones=with_cones) for F, name, vals in rows]


def summary_row(r: FormReport) -> dict[str, Any]:
    c = r.counts
    return {
        "#": r.form.number,
        "form": r.form.name + ("" if r.member == "sample" else f" ({r.member})"),
        "L": c["line"],
        "P": c["parabola"],
        "E": c["ellipse"],
        "dual bidegree": r.dual_bidegree,
        "implicit degree": r.implicit_degree,
        "canal": r.canal,
        "class": "; ".join(r.canal_classes),
    }


__all__ = ["FamilyReport", "FormReport", "form_report", "summary_row", "table"]
