import json

import pytest
from hypothesis import given

from symgeom import io
from symgeom.bezier import BezierCurve, BezierSurface
from symgeom.bspline import BSplineCurve, BSplineSurface
from symgeom.errors import ExactnessError, InputError
from tests.strategies import curves, surfaces


@given(curves())
def test_curve_round_trip_is_exact(c):
    d = io.loads(io.dumps(c))
    assert d.same_representation(c)


@given(surfaces())
def test_surface_round_trip_is_exact(s):
    assert io.loads(io.dumps(s)).same_representation(s)


def test_algebraic_and_symbolic_numbers_round_trip():
    c = BezierCurve([["(5+2*sqrt(2))/3", "a/2"], [1, "7/20"], ["sqrt(a**2-b**2)", "I"]], rational=True)
    text = io.dumps(c)
    assert json.loads(text)["points"][0][0] == "2*sqrt(2)/3 + 5/3"
    assert io.loads(text).same_representation(c)


def test_bsplines_round_trip():
    c = BSplineCurve(2, [0, 0, 0, "1/2", 1, 1, 1], [[1, 2], [0, 1], ["1/3", 1], [2, 2]])
    assert io.loads(io.dumps(c)).equals(c)
    s = BSplineSurface((1, 1), ([0, 0, "1/2", 1, 1], [0, 0, 1, 1]), [[[1], [2]], [[0], [3]], [[5], [1]]])
    t = io.loads(io.dumps(s))
    assert t.equals(s) and t.knots_u == s.knots_u


def test_schema_fields():
    d = io.to_dict(BezierSurface([[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, 1]]]))
    assert d["type"] == "bezier-surface" and d["degree"] == [1, 1] and d["rational"] is False
    assert all(isinstance(x, str) for row in d["points"] for p in row for x in p)


@pytest.mark.parametrize(
    "text, err",
    [
        ('{"type":"bezier-curve","points":[[0.5],[1]]}', ExactnessError),
        ('{"type":"nurbs","points":[[1]]}', InputError),
        ('{"type":"bezier-curve","degree":3,"points":[["1"],["2"]]}', InputError),
        ('{"type":"bezier-surface","degree":[1,1],"points":[["1"],["2"]]}', InputError),
        ('{"type":"bspline-curve","degree":1,"points":[["1"],["2"]]}', InputError),
        ("not json", InputError),
        ("[1, 2]", InputError),
    ],
)
def test_strict_reading(text, err):
    with pytest.raises(err):
        io.loads(text)


def test_written_files_get_the_usual_permissions(tmp_path):
    """Atomic writes (a temporary file, then a rename) give the new file 0666 minus the umask, not mkstemp's 0600."""
    import os

    from symgeom.bezier import BezierCurve
    from symgeom.cli._common import write_output

    old = os.umask(0o022)
    try:
        io.dump(BezierCurve([[0], [1]]), tmp_path / "c.json")
        write_output(str(tmp_path / "t.txt"), "x")
    finally:
        os.umask(old)
    assert {oct((tmp_path / n).stat().st_mode & 0o777) for n in ("c.json", "t.txt")} == {"0o644"}
