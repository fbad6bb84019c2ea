"""The canonical forms of real irreducible quadrics of R^3_{++0} under the isotropic isometries (Dahl 2014, ch. 5).

The thesis's chapter 5 is missing from our copy; sec. 1.2.1 says there are "23 distinct canonical forms and
isometric equivalence classes". The forms below are *derived* (dahl_isotropic.md sec. 2.2, re-derived here):
the classifier :func:`symgeom.isotropic.classify.classify` brings any quadric to exactly one of them, and
:func:`symgeom.isotropic.classify.enumerate_types` computes that the invariant decision tree has exactly 24
leaves that are real irreducible surfaces -- 21 with a non-degenerate dual plus 3 vertical (isotropic)
cylinders, whose dual (1.10) is undefined. Record ``dahl2014.sec1.2.1.count`` states how this relates to the
thesis's 23.

Each form has a template with positive parameters, a parameter domain, rational sample values (chosen so that
the directions of the circle families are rational) and its special members (sphere, rotational hyperboloids,
circular cone, paraboloid of revolution) -- special parameter values inside one isometry class, not separate
classes. Names: the thesis's names where the seed attests them (TOC, figure captions, sec. 1.2.1), otherwise
descriptive; ``name_status`` says which ('attested', 'decided' -- chosen between attested names by evidence
recorded in ``dahl2014.sec5.names`` --, or 'not in seed').

>>> F = form("vertical-cone")
>>> F.number, F.parameters, F.dual_lift, str(F.quadric({"B2": "1/4"}))
(4, ('B2',), 1, 'x**2 + 4*y**2 - z**2')
"""

from __future__ import annotations

import operator
import re
from dataclasses import dataclass, field

from symgeom.errors import InputError
from symgeom.exact.field import FieldElement, exact
from symgeom.isotropic.quadric import Quadric

_RELATIONS = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge}


@dataclass(frozen=True)
class CanonicalForm:
    """One isometry class (a family with continuous parameters) of quadrics of R^3_{++0}."""

    number: int
    key: str
    name: str
    name_status: str
    group: str
    case: str
    equation: str
    parameters: tuple[str, ...]
    domain: str
    sample: dict = field(default_factory=dict)
    special: tuple = ()
    isotropic: bool = False
    dual_lift: int = 0
    notes: str = ""

    def in_domain(self, values: dict) -> bool:
        """Do the exact ``values`` satisfy the relations of ``domain`` ('A2 >= B2 > 0', 'A2 > 0, B2 > 0', ...)?"""
        for chain in self.domain.split(" (")[0].split(", "):
            words = chain.split()
            terms = [values[w] if w in values else int(w) for w in words[::2]]
            if not all(_RELATIONS[r](a, b) for r, a, b in zip(words[1::2], terms, terms[1:])):
                return False
        return True

    def quadric(self, values: dict | None = None) -> Quadric:
        """The canonical quadric at parameter values (default: the sample values); symbolic if a value is a
        name."""
        vals = dict(self.sample if values is None else values)
        missing = [p for p in self.parameters if p not in vals]
        if missing:
            raise InputError(f"{self.key}: values for {missing} are needed")
        extra = [p for p in vals if p not in self.parameters]
        if extra:
            raise InputError(f"{self.key} has no parameters {extra}; its parameters are {self.parameters}")
        if self.parameters and all(not isinstance(v, str) or _is_number(v) for v in vals.values()):
            if not self.in_domain({k: exact(v) for k, v in vals.items()}):
                raise InputError(f"{self.key}: the values {vals} are outside the domain {self.domain}")
        s = exact(self.equation)
        if vals and isinstance(s, FieldElement):
            s = s.subs({k: exact(v) for k, v in vals.items()})
        return Quadric.parse(s)

    def symbolic(self) -> Quadric:
        return Quadric.parse(self.equation)

    def to_json(self) -> dict:
        return {
            "number": self.number,
            "key": self.key,
            "name": self.name,
            "name_status": self.name_status,
            "group": self.group,
            "case": self.case,
            "equation": self.equation + " = 0",
            "parameters": list(self.parameters),
            "domain": self.domain,
            "sample": {k: str(v) for k, v in self.sample.items()},
            "special": [{"name": n, "values": {k: str(v) for k, v in d.items()}} for n, d in self.special],
            "isotropic_cylinder": self.isotropic,
            "notes": self.notes,
        }


def _is_number(v: str) -> bool:
    try:
        from symgeom.exact.coerce import to_rational

        to_rational(v)
        return True
    except Exception:
        return False


def _f(name: str, equation: str, domain: str, values=(), special=None, **kw) -> dict:
    """One form: the key is the name with dashes ('sheeted' -> 'sheet'), the parameters are the symbols of the
    equation other than x, y, z in order, ``values`` and ``special`` give values in that order; the group is the
    name's last word; cones (their vertex at the origin, where the dual degenerates to a conic) have their duals
    taken with the vertex lifted to (0, 0, 1)."""
    params = tuple(dict.fromkeys(re.findall(r"\b(?![xyz]\b)[A-Za-z]\w*", equation)))
    group = name.split()[-1] + "s"
    return {
        "key": name.replace("sheeted", "sheet").replace(" ", "-"),
        "name": name,
        "name_status": "attested",
        "group": group,
        "equation": equation,
        "parameters": params,
        "domain": domain,
        "sample": dict(zip(params, values)),
        "special": tuple((n, dict(zip(params, v))) for n, v in (special or {}).items()),
        "dual_lift": int(group == "cones"),
        **kw,
    }


def _numbered(**cases: tuple[dict, ...]) -> tuple[CanonicalForm, ...]:
    """The forms of the cases I, II, III, numbered 1, 2, ... in this order."""
    rows = [(case, row) for case, rs in cases.items() for row in rs]
    return tuple(CanonicalForm(number=i, case=case, **row) for i, (case, row) in enumerate(rows, 1))


_VERTICAL = {"name_status": "not in seed", "isotropic": True, "notes": "isotropic: every ruling is vertical; no dual"}
_CASE_I = (
    _f(
        "ellipsoid",
        "x**2/A2 + y**2/B2 + z**2 - 1",
        "A2 >= B2 > 0 (semi-axes A, B of the top view)",
        (25, 9),
        {"sphere": (1, 1)},
        notes="A2 = B2 is the sphere x^2 + y^2 + z^2 = A^2 up to vertical scaling",
    ),
    _f(
        "vertical one-sheet hyperboloid",
        "x**2/A2 + y**2/B2 - z**2 - 1",
        "A2 >= B2 > 0",
        (25, 9),
        {"rotational (a = 1)": (1, 1)},
    ),
    _f(
        "vertical two-sheet hyperboloid",
        "x**2/A2 + y**2/B2 - z**2 + 1",
        "A2 >= B2 > 0",
        (25, 9),
        {"rotational (a = 1)": (1, 1)},
    ),
    _f(
        "vertical cone",
        "x**2 + y**2/B2 - z**2",
        "0 < B2 <= 1 (the vertical scaling normalizes the x semi-axis to 1)",
        ("9/25",),
        {"vertical circular cone": (1,)},
        notes="vertex at the origin; its dual is degenerate there (a conic), so duals are taken after lifting the "
        "vertex to (0, 0, 1)",
    ),
    _f("horizontal one-sheeted hyperboloid", "x**2/A2 - y**2/B2 + z**2 - 1", "A2 > 0, B2 > 0 (axis y)", (9, 16)),
    _f("horizontal two-sheeted hyperboloid", "x**2/A2 - y**2/B2 + z**2 + 1", "A2 > 0, B2 > 0 (axis y)", (9, 16)),
    _f(
        "horizontal cone",
        "x**2 - y**2/B2 + z**2",
        "B2 > 0 (axis y)",
        ("9/16",),
        notes="vertex at the origin; duals are taken with the vertex lifted to (0, 0, 1)",
    ),
    _f("horizontal elliptic paraboloid", "y**2 + z**2 - 2*p*x", "p > 0 (axis x)", (1,)),
    _f("horizontal hyperbolic paraboloid", "y**2 - z**2 - 2*p*x", "p > 0 (axis x)", (1,)),
    _f("horizontal elliptic cylinder", "y**2/B2 + z**2 - 1", "B2 > 0 (rulings parallel to x)", (4,)),
    _f(
        "upright hyperbolic cylinder",
        "y**2/B2 - z**2 - 1",
        "B2 > 0 (rulings parallel to x, transverse axis y horizontal)",
        (4,),
        name_status="decided",
        notes="the two sheets are upright walls; limit of the horizontal two-sheeted hyperboloid",
    ),
    _f(
        "horizontal hyperbolic cylinder",
        "z**2 - y**2/B2 - 1",
        "B2 > 0 (rulings parallel to x, transverse axis vertical)",
        (4,),
        name_status="decided",
        notes="the two sheets lie above and below the plane z = 0",
    ),
    _f(
        "horizontal parabolic cylinder",
        "z**2 - x",
        "no parameter (the vertical scaling absorbs it; rulings parallel to y)",
    ),
)

_CASE_II = (
    _f(
        "semi-vertical one-sheeted hyperboloid",
        "y**2 + x*z - d",
        "d > 0",
        (1,),
        notes="contains the two vertical lines x = 0, y = +-sqrt(d)",
    ),
    _f("semi-vertical two-sheeted hyperboloid", "y**2 + x*z + d", "d > 0", (1,)),
    _f(
        "semi-vertical cone",
        "y**2 + x*z",
        "no parameter",
        name_status="not in seed",
        notes="contains the vertical ruling x = y = 0; vertex at the origin, duals taken with the vertex lifted to "
        "(0, 0, 1)",
    ),
    _f(
        "semi-vertical hyperbolic paraboloid",
        "x*z - y",
        "no parameter",
        name_status="not in seed",
        notes="not named anywhere in the seed; contains the vertical line x = y = 0",
    ),
    _f("semi-vertical hyperbolic cylinder", "x*z - 1", "no parameter (rulings parallel to y)"),
)

_CASE_III = (
    _f(
        "vertical elliptic paraboloid",
        "x**2 + a*y**2 - z",
        "0 < a <= 1",
        ("1/2",),
        {"paraboloid of revolution (an i-M sphere)": (1,)},
    ),
    _f("vertical hyperbolic paraboloid", "x**2 - a*y**2 - z", "0 < a <= 1 (a and 1/a are isometric)", ("1/2",)),
    _f("upright parabolic cylinder", "x**2 - z", "no parameter (rulings parallel to y)"),
    _f(
        "vertical elliptic cylinder",
        "x**2/A2 + y**2/B2 - 1",
        "A2 >= B2 > 0",
        (4, 1),
        {"vertical circular cylinder": (1, 1)},
        **_VERTICAL,
    ),
    _f("vertical hyperbolic cylinder", "x**2/A2 - y**2/B2 - 1", "A2 > 0, B2 > 0", (4, 1), **_VERTICAL),
    _f("vertical parabolic cylinder", "y**2 - 2*p*x", "p > 0", (1,), **_VERTICAL),
)
FORMS: tuple[CanonicalForm, ...] = _numbered(I=_CASE_I, II=_CASE_II, III=_CASE_III)
BY_KEY = {f.key: f for f in FORMS}
BY_NUMBER = {f.number: f for f in FORMS}


def form(key: str | int) -> CanonicalForm:
    if isinstance(key, int):
        if key not in BY_NUMBER:
            raise InputError(f"no canonical form number {key} (1..{len(FORMS)})")
        return BY_NUMBER[key]
    if key not in BY_KEY:
        raise InputError(f"unknown canonical form {key!r}; known: {', '.join(BY_KEY)}")
    return BY_KEY[key]


__all__ = ["BY_KEY", "BY_NUMBER", "FORMS", "CanonicalForm", "form"]
