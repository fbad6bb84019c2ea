"""``symgeom blend --spec`` on configurations beyond the thesis's numbers, in general position (issue 4)."""

import json
import subprocess
import sys

import pytest

from symgeom import io
from symgeom.bezier import BezierCurve
from symgeom.blends.catalogue import cylinder_cylinder, quadratic_cone_cone, viviani
from symgeom.blends.variable import control_spheres
from symgeom.canal.verify import verify_blend_patch
from symgeom.exact import exact
from symgeom.laguerre import OrientedPlane, quadric_from_json
from tests.strategies import moved_spec


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "symgeom", *args], capture_output=True, text=True, timeout=300)


def _variable_spec():
    n0 = [exact(12) / 13, exact(-3) / 13, exact(4) / 13]
    n1 = [exact(1) / 9, exact(4) / 9, exact(8) / 9]
    P0, P1 = OrientedPlane(n0, 1), OrientedPlane(n1, -2)
    cs = control_spheres(P0, P1, [(0, 1), ("1/3", "3/2"), (1, 2)])
    spine = io.to_dict(BezierCurve([list(s.vector) for s in cs]))
    return {"surfaces": [P0.to_json(), P1.to_json()], "spine": spine}


SPECS = [
    ("cone/cone elliptic", lambda: moved_spec(quadratic_cone_cone("elliptic", 13, 5, 2, 1, 4)), "two touching", [6, 2]),
    (
        "cylinder/cylinder",
        lambda: moved_spec(cylinder_cylinder("5/13", "12/13", "9/25", 1, "1/5")),
        "one touching",
        None,
    ),
    ("cone/sphere", lambda: moved_spec(viviani("9/25", "1/3")), "cone and sphere", [8, 2]),
    ("plane/plane variable", _variable_spec, "variable", None),
]


@pytest.mark.parametrize("name, make, kind, degree", SPECS, ids=[s[0] for s in SPECS])
def test_blend_spec_in_general_position(tmp_path, name, make, kind, degree):
    spec = make()
    f = tmp_path / "spec.json"
    f.write_text(json.dumps(spec))
    r = _cli("blend", "--spec", str(f))
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["type"] == "bezier-surface" and d["verification"]["passed"]
    assert kind in d["configuration"]
    if degree is not None:
        assert d["degree"] == degree == d["bidegree_minimal"]
    else:
        assert d["degree"][1] == 2 and d["degree"][0] >= d["bidegree_minimal"][0]
    # an independent re-verification of the exported patch, from the JSON alone
    S = io.from_dict(d)
    spine = io.from_dict(d["spine"])
    s0, s1 = (quadric_from_json(s) for s in d["surfaces"])
    if "spine" in spec:
        rc = io.from_dict(spec["spine"]).component(3)
        cert = verify_blend_patch(S, spine, None, s0, s1, radius_curve=rc)
    else:
        cert = verify_blend_patch(S, spine, exact(spec["radius"]), s0, s1)
    assert cert.passed, cert.summary()
    t = _cli("blend", "--spec", str(f), "--format", "text")
    assert t.returncode == 0 and "passed" in t.stdout


def test_blend_spec_refusals(tmp_path):
    cases = [
        (
            {
                "surfaces": [
                    {"type": "cone", "spheres": [[0, 0, 0, 1], [0, 0, 5, 3]]},
                    {"type": "cone", "spheres": [[3, 1, 0, 1], [2, 1, 4, 2]]},
                ],
                "radius": "1/10",
            },
            "rational",
        ),
        (
            {
                "surfaces": [
                    {"type": "cone", "spheres": [[0, 0, 0, 1], [0, 0, 1, 3]]},
                    {"type": "plane", "normal": [0, 0, 1], "offset": 0},
                ],
                "radius": 1,
            },
            "space-like",
        ),
        (
            {
                "surfaces": [
                    {"type": "plane", "normal": [0, 0, 1], "offset": 0},
                    {"type": "plane", "normal": [1, 0, 0], "offset": 0},
                ],
                "radius": 0.5,
            },
            "float",
        ),
    ]
    for k, (spec, word) in enumerate(cases):
        f = tmp_path / f"bad{k}.json"
        f.write_text(json.dumps(spec))
        r = _cli("blend", "--spec", str(f))
        assert r.returncode == 2, (spec, r.stdout)
        assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
        assert word in r.stderr.lower(), r.stderr
