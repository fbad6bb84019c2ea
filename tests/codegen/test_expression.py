"""Expression inputs: exact values, the factored program with CSE and lifted divisions, clear refusals."""

import pytest
import sympy
from flint import fmpq

from symgeom.codegen import Expression, build_kernel, verify
from symgeom.codegen.inputs import from_json_data
from symgeom.errors import DegenerateConfigurationError, ExactnessError, InputError


def test_values_and_programs():
    E = Expression(["u**2 - 3*u*v + 1/3", "u*v/(1 + u**2 + v**2)"], ["u", "v"], [["0", "1"], ["-1/2", "2"]])
    p = (fmpq(1, 2), fmpq(3, 4))
    assert E.value(p) == [fmpq(1, 4) - fmpq(9, 8) + fmpq(1, 3), fmpq(3, 8) / (1 + fmpq(1, 4) + fmpq(9, 16))]
    for s in ("factored", "de-casteljau", "horner", "expanded"):
        k = build_kernel(E, strategy=s)
        assert k.piecewise.pieces[(0, 0)].program.evaluate_outputs(list(p)) == E.value(p)
        assert verify(k, "numpy", "expr", points=40, time_points=0).passed


def test_factored_keeps_common_subexpressions():
    E = Expression(["(u + v)**3 + (u + v)**2", "(u + v)**3"], ["u", "v"], [["0", "1"], ["0", "1"]])
    k = build_kernel(E, strategy="factored")
    c = k.operation_counts()
    assert c["add"] <= 3 and c["mul"] <= 3  # s = u + v, s^2, s^3 = s^2 s, one more add


def test_json_form():
    E = from_json_data(
        {"type": "expression", "variables": ["x"], "domain": [["0", "2"]], "expressions": ["x/(x + 1)"], "names": ["q"]}
    )
    assert E.value([fmpq(1)]) == [fmpq(1, 2)] and E.names == ("q",)


@pytest.mark.parametrize(
    "args, err, word",
    [
        (([sympy.Symbol("u") * sympy.Float(0.5)], ["u"], [["0", "1"]]), ExactnessError, "floating"),
        ((["u**(1/2)"], ["u"], [["0", "1"]]), InputError, "rational function"),
        ((["sqrt(u)"], ["u"], [["0", "1"]]), InputError, "rational function"),
        ((["sin(u)"], ["u"], [["0", "1"]]), InputError, "rational function"),
        ((["u + w"], ["u"], [["0", "1"]]), InputError, "not among the variables"),
        ((["1/(u - 1/2)"], ["u"], [["0", "1"]]), DegenerateConfigurationError, "denominator"),
        ((["u"], ["u"], [["1", "0"]]), InputError, "lo < hi"),
        ((["u"], ["t1"], [["0", "1"]]), InputError, "temporaries"),
        ((["u"], ["int"], [["0", "1"]]), InputError, "reserved"),
        ((["u"], ["u", "u"], [["0", "1"], ["0", "1"]]), InputError, "distinct"),
    ],
)
def test_refusals(args, err, word):
    with pytest.raises(err, match=word):
        Expression(*args)
