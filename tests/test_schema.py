"""The JSON Schemas of symgeom/schema (draft 2020-12) against the examples, the real outputs of every command and
symgeom's own readers: both accept what symgeom writes, both refuse an unknown key (naming its JSON Pointer), both
accept anything inside "meta"."""

from __future__ import annotations

import contextlib
import copy
import io as _io
import json
import shutil
import subprocess
import sys
from pathlib import Path

import jsonschema  # the test extra: "jsonschema>=4.18" (with referencing); never imported by symgeom itself
import pytest
import referencing

from symgeom import io, io_schema
from symgeom.blends.spec import SPEC_KEYS as BLEND_SPEC_KEYS
from symgeom.blends.spec import blend_from_spec
from symgeom.cli.main import main
from symgeom.codegen.expression import EXPRESSION_KEYS, expression_from_json
from symgeom.codegen.inputs import from_json_data
from symgeom.errors import DegenerateConfigurationError, InputError
from symgeom.exact.jsondata import pointer
from symgeom.laguerre.surfaces import CAD_IMPORT_KEYS, QUADRIC_KEYS, quadric_from_json
from symgeom.numeric.spec import SPEC_KEYS as MARCH_SPEC_KEYS
from symgeom.numeric.spec import faces_from_spec

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
SCHEMA_DIR = ROOT / "symgeom" / "schema"

REGISTRY = referencing.Registry().with_resources(
    (uri, referencing.Resource.from_contents(s)) for uri, s in io_schema.all_schemas().items()
)


def validator(name: str):
    return jsonschema.Draft202012Validator(io_schema.schema(name), registry=REGISTRY)


def errors(name: str, doc) -> list:
    return sorted(validator(name).iter_errors(doc), key=lambda e: list(e.absolute_path))


def assert_valid(name: str, doc) -> None:
    errs = errors(name, doc)
    assert not errs, [f"{e.json_path}: {e.message[:300]}" for e in errs[:5]]


def has_cad() -> bool:
    try:
        import OCP  # noqa: F401
    except ImportError:
        return False
    return True


# -- the schemas themselves ------------------------------------------------------------------------------------


def test_every_schema_is_valid_draft_2020_12_with_id_title_description():
    assert len(io_schema.names()) >= 20
    for name in io_schema.names():
        s = io_schema.schema(name)
        jsonschema.Draft202012Validator.check_schema(s)
        assert s["$schema"] == "https://json-schema.org/draft/2020-12/schema"
        assert s["$id"] == f"{io_schema.BASE}{name}.json"
        assert s["title"] and s["description"], name


def test_every_ref_resolves():
    for name in io_schema.names():
        resolver = REGISTRY.resolver(base_uri=f"{io_schema.BASE}{name}.json")
        stack = [io_schema.schema(name)]
        while stack:
            x = stack.pop()
            if isinstance(x, dict):
                if "$ref" in x:
                    resolver.lookup(x["$ref"])  # raises when it does not resolve
                stack.extend(x.values())
            elif isinstance(x, list):
                stack.extend(x)


def test_every_object_with_properties_is_closed_except_meta():
    """additionalProperties: false wherever properties are listed (the "-open" halves of a closed wrapper aside,
    whose wrapper says unevaluatedProperties: false); "meta" is the free object."""
    for name in io_schema.names():
        s = io_schema.schema(name)
        opened = [v for k, v in s.get("$defs", {}).items() if k.endswith("-open")]
        for o in _objects(s):
            if o.get("type") != "object" or "properties" not in o or any(o is x for x in opened):
                continue
            assert o.get("additionalProperties") is False, (name, sorted(o["properties"]))
            if "meta" in o["properties"]:
                assert o["properties"]["meta"] == {"$ref": "common.json#/$defs/meta"}
    meta = io_schema.schema("common")["$defs"]["meta"]
    assert meta["type"] == "object" and "additionalProperties" not in meta and "properties" not in meta
    for name in io_schema.names():  # an "-open" half is used only under a wrapper that closes it
        s = io_schema.schema(name)
        for k in (k for k in s.get("$defs", {}) if k.endswith("-open")):
            users = [o for o in _objects(s) if {"$ref": f"#/$defs/{k}"} in o.get("allOf", [])]
            assert users and all(u.get("unevaluatedProperties") is False for u in users), (name, k)


def _objects(v):
    stack = [v]
    while stack:
        x = stack.pop()
        if isinstance(x, dict):
            yield x
            stack.extend(x.values())
        elif isinstance(x, list):
            stack.extend(x)


def test_symgeom_reads_input_without_jsonschema():
    """The readers check keys themselves: no module of symgeom imports jsonschema."""
    hits = [p for p in (ROOT / "symgeom").rglob("*.py") if "import jsonschema" in p.read_text(encoding="utf-8")]
    assert not hits, hits


def test_the_schema_files_are_package_data():
    toml = (ROOT / "pyproject.toml").read_text()
    assert '"schema/*.json"' in toml
    assert sorted(p.stem for p in SCHEMA_DIR.glob("*.json")) == list(io_schema.names())


@pytest.mark.slow
def test_a_non_editable_build_ships_the_schemas(tmp_path):
    """What ``pip install .`` builds (setuptools build_py, as bdist_wheel runs it) holds every schema file."""
    src = tmp_path / "src"
    src.mkdir()
    for f in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / f, src / f)
    for d in ("symgeom", "derivations"):
        shutil.copytree(ROOT / d, src / d, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    code = (
        "import sys; sys.argv = ['setup.py', '-q', 'build_py', '--build-lib', sys.argv[1]]; "
        "from setuptools import setup; setup()"
    )
    r = subprocess.run([sys.executable, "-c", code, str(tmp_path / "lib")], cwd=src, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
    shipped = sorted(p.stem for p in (tmp_path / "lib" / "symgeom" / "schema").glob("*.json"))
    assert shipped == list(io_schema.names())


# -- the readers and the schemas know the same keys ----------------------------------------------------------------


@pytest.mark.parametrize("t", io.TYPES)
def test_geometry_keys_agree(t):
    assert set(io_schema.schema(t)["properties"]) == set(io.known_keys(t))


@pytest.mark.parametrize("t", sorted(QUADRIC_KEYS))
def test_laguerre_keys_agree(t):
    s = io_schema.schema(t)
    own = {*QUADRIC_KEYS[t], *CAD_IMPORT_KEYS[t], "meta"}
    assert set(s["properties"]) == own and set(s["required"]) == set(QUADRIC_KEYS[t])
    assert set(s["$defs"]["with-bounds"]["properties"]) == own | {"bounds"}


def test_spec_and_expression_keys_agree():
    assert set(io_schema.schema("blend-spec")["properties"]) == {*BLEND_SPEC_KEYS, "meta"}
    march = io_schema.schema("march-spec")
    assert set(march["properties"]) == {*MARCH_SPEC_KEYS, "meta"}
    for t in io.SURFACE_TYPES:
        assert set(march["$defs"][f"{t}-with-orientation"]["properties"]) == {*io.known_keys(t), "orientation"}
    assert set(io_schema.schema("expression")["properties"]) == {*EXPRESSION_KEYS, "meta"}


# -- examples --------------------------------------------------------------------------------------------------


def example_schema(path: Path, doc: dict) -> str:
    if path.name.startswith("blend-"):
        return "blend-spec"
    if path.name.startswith("march-"):
        return "march-spec"
    return doc["type"]


EXAMPLE_FILES = sorted(EXAMPLES.glob("*.json"))


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.name)
def test_every_example_is_valid_and_read(path):
    doc = json.loads(path.read_text())
    name = example_schema(path, doc)
    assert_valid(name, doc)
    if name == "blend-spec":
        if path.name == "blend-isolated-point.json":  # the README's refusal (Thm 2.15, case 2); keys are read first
            with pytest.raises(DegenerateConfigurationError, match=r"isolated point \(Thm 2\.15, case 2\)"):
                blend_from_spec(doc)
        else:
            blend_from_spec(doc)  # raises on any key the reader does not know
    elif name == "march-spec":
        faces_from_spec(doc)
    else:
        from_json_data(doc)


def test_the_examples_cover_every_input_kind():
    kinds = {example_schema(p, json.loads(p.read_text())) for p in EXAMPLE_FILES}
    assert {"blend-spec", "march-spec", "expression", "bezier-curve", "bezier-surface", "surface-set"} <= kinds


# -- real outputs of every command ----------------------------------------------------------------------------------


def run(argv: list[str]) -> str:
    out = _io.StringIO()
    with contextlib.redirect_stdout(out):
        rc = main(argv)
    assert rc == 0, (argv, out.getvalue()[-2000:])
    return out.getvalue()


@pytest.fixture(scope="module")
def out(tmp_path_factory) -> Path:
    """Every command's output on the examples, written once per test module (seconds each)."""
    d = tmp_path_factory.mktemp("outputs")
    e = EXAMPLES
    run(["blend", "--spec", str(e / "blend-plane-cone.json"), "-o", str(d / "blend.json")])
    run(["blend", "--spec", str(e / "blend-whole-cylinder.json"), "--whole", "-o", str(d / "whole.json")])
    run(["blend", "--spec", str(e / "blend-coaxial.json"), "--whole", "-o", str(d / "ring.json")])
    args = ["--spine", "elliptic", "--a", "5", "--b", "3", "--R", "1", "--v0", "7/20", "-o", str(d / "pc.json")]
    run(["blend", "plane-cone", *args])
    run(["march", "--spec", str(e / "march-plane-cone.json"), "--tolerance", "1e-4", "-o", str(d / "march.json")])
    ns = ["--no-surface", "--samples", "-o", str(d / "march-ns.json")]
    run(["march", "--spec", str(e / "march-plane-cone.json"), "--tolerance", "1e-4", *ns])
    opts = ["--points", "4", "--seed", "1", "--digits", "20"]
    run(["oracle", "--input", str(d / "pc.json"), *opts, "--quantity", "point,d1,curvature", "-o", str(d / "o.json")])
    run(["oracle", "--input", str(d / "ring.json"), *opts, "-o", str(d / "oracle-set.json")])
    run(["oracle", "--input", str(e / "expression.json"), *opts, "-o", str(d / "oracle-expr.json")])
    quick = ["--points", "16", "--time-points", "0"]
    run(["codegen", "--target", "c", "--input", str(d / "pc.json"), "--name", "bl", "-o", str(d / "cg"), *quick])
    run(
        [
            "codegen",
            "--target",
            "numpy",
            "--input",
            str(d / "ring.json"),
            "--name",
            "ring",
            "-o",
            str(d / "cgs"),
            *quick,
        ]
    )
    ex = ["codegen", "--target", "numpy", "--input", str(e / "expression.json"), "--name", "ex", "-o", str(d / "cge")]
    run([*ex, *quick])
    off = ["--distance", "1/10", "--tolerance", "1/100", "-o", str(d / "offset.json")]
    run(["offset", "--input", str(e / "curve.json"), *off])
    off = ["--distance", "1/10", "--tolerance", "1/10", "-o", str(d / "offset-surface.json")]
    run(["offset", "--input", str(e / "surface.json"), *off])
    (d / "pn.json").write_text(run(["isotropic", "dual", "--input", str(e / "surface.json"), "--json"]))
    (d / "inverse.json").write_text(run(["isotropic", "dual", "--inverse", "--input", str(d / "pn.json"), "--json"]))
    if has_cad():
        run(["import", "--input", str(e / "blend-ring.step"), "-o", str(d / "import.json")])
        text = run(["export", "--input", str(d / "ring.json"), "-o", str(d / "ring.step"), "--json"])
        (d / "export.json").write_text(text)
        text = run(["export", "--input", str(d / "ring.json"), "-o", str(d / "ring.glb"), "--json"])
        (d / "export-mesh.json").write_text(text)
    return d


GEOMETRY_OUTPUTS = [
    ("blend.json", ["blend-patch", "bezier-surface"]),
    ("pc.json", ["blend-patch", "bezier-surface"]),
    ("whole.json", ["whole-blend", "surface-set"]),
    ("ring.json", ["whole-blend", "surface-set"]),
    ("march.json", ["march-result", "bspline-surface"]),
    ("offset.json", []),
    ("offset-surface.json", []),
    ("pn.json", ["bezier-surface"]),
    ("inverse.json", ["bezier-surface"]),
    ("import.json", ["surface-set"]),
]


@pytest.mark.parametrize("name, schemas", GEOMETRY_OUTPUTS, ids=[c[0] for c in GEOMETRY_OUTPUTS])
def test_geometry_outputs_are_valid_and_read_back(out, name, schemas):
    """What symgeom writes is valid against its schemas and read again by symgeom's readers (eval, codegen,
    oracle, export all read through io.load / from_json_data)."""
    if name == "import.json" and not has_cad():
        pytest.skip("needs the cad extra")
    doc = json.loads((out / name).read_text())
    for s in [*schemas, doc["type"]]:
        assert_valid(s, doc)
    io.load(out / name)


REPORTS = [
    ("march-ns.json", "march-result"),
    ("o.json", "oracle"),
    ("oracle-set.json", "oracle"),
    ("oracle-expr.json", "oracle"),
    ("cg/report.json", "codegen-report"),
    ("cgs/report.json", "codegen-report"),
    ("cge/report.json", "codegen-report"),
    ("export.json", "export-report"),
    ("export-mesh.json", "export-report"),
]


@pytest.mark.parametrize("name, schema", REPORTS, ids=[c[0] for c in REPORTS])
def test_reports_are_valid(out, name, schema):
    if name.startswith("export") and not has_cad():
        pytest.skip("needs the cad extra")
    assert_valid(schema, json.loads((out / name).read_text()))


def test_the_output_schemas_refuse_a_wrong_output(out):
    """The output schemas are not vacuous: a blend patch without its spine, a march result with a typo, an oracle
    with an extra key, a whole blend whose patch lost its verification type all fail."""
    blend = json.loads((out / "blend.json").read_text())
    del blend["spine"]
    assert errors("blend-patch", blend)
    march = json.loads((out / "march.json").read_text())
    march["residual"] = march.pop("residuals")
    assert errors("march-result", march)
    oracle = json.loads((out / "o.json").read_text())
    oracle["sample"] = []
    assert errors("oracle", oracle)
    whole = json.loads((out / "ring.json").read_text())
    whole["patches"][0]["verification"] = "passed"
    assert errors("whole-blend", whole)
    report = json.loads((out / "cg/report.json").read_text())
    report["bound"]["absolut"] = report["bound"].pop("absolute")
    assert errors("codegen-report", report)


# -- unknown keys: refused by the schema and by the reader, key and pointer named ---------------------------------

PLANE = {"type": "plane", "normal": ["0", "0", "1"], "offset": "0"}
CONE = {"type": "cone", "spheres": [["1", "2", "3", "2"], ["2", "1", "5", "3"]]}
SPHERE = {"type": "sphere", "sphere": ["0", "0", "3", "1"]}
CYLINDER = {"type": "cylinder", "spheres": [["0", "0", "1/2", "1"], ["1", "0", "1/2", "1"]]}
BSPLINE_CURVE = {
    "type": "bspline-curve",
    "degree": 1,
    "knots": ["0", "0", "1", "1"],
    "points": [["0", "0"], ["1", "1"]],
}
BSPLINE_SURFACE = {
    "type": "bspline-surface",
    "degree": [1, 1],
    "knots": [["0", "0", "1", "1"], ["0", "0", "1", "1"]],
    "points": [[["0", "0", "0"], ["0", "1", "0"]], [["1", "0", "0"], ["1", "1", "1"]]],
}
SPINE = {"type": "bezier-curve", "rational": False, "points": [["0", "0", "1", "1"], ["1", "0", "1", "1"]]}


def _example(name: str) -> dict:
    return json.loads((EXAMPLES / name).read_text())


def _geometry_reader(d):
    return io.from_dict(d)


def _march_reader(d):
    return faces_from_spec(d)


# (schema, document, where the bad key goes, the bad key, the reader)
TYPO_CASES = [
    ("bezier-curve", _example("curve.json"), (), "rationl", _geometry_reader),
    ("bezier-curve", _example("curve.json"), (), "ponts", _geometry_reader),
    ("bezier-surface", _example("surface.json"), (), "degre", _geometry_reader),
    ("bspline-curve", BSPLINE_CURVE, (), "knot", _geometry_reader),
    ("bspline-surface", BSPLINE_SURFACE, (), "knotz", _geometry_reader),
    ("surface-set", _example("surface-set.json"), (), "seam", _geometry_reader),
    ("surface-set", _example("surface-set.json"), ("patches", 1), "rationl", _geometry_reader),
    ("surface-set", _example("surface-set.json"), ("seams", 0), "revesed", _geometry_reader),
    ("expression", _example("expression.json"), (), "name", expression_from_json),
    ("blend-spec", _example("blend-plane-cone.json"), (), "raduis", blend_from_spec),
    ("blend-spec", _example("blend-plane-cone.json"), ("surfaces", 0), "ofset", blend_from_spec),
    ("blend-spec", _example("blend-plane-cone.json"), ("surfaces", 1), "sphere", blend_from_spec),
    ("blend-spec", {"surfaces": [PLANE, SPHERE], "radius": "1"}, ("surfaces", 1), "spheres", blend_from_spec),
    ("blend-spec", {"surfaces": [PLANE, CYLINDER], "radius": "1"}, ("surfaces", 1), "bounds", blend_from_spec),
    ("blend-spec", {"surfaces": [PLANE, CONE], "spine": SPINE}, ("spine",), "pionts", blend_from_spec),
    ("march-spec", _example("march-plane-cone.json"), (), "tolerence", _march_reader),
    ("march-spec", _example("march-plane-cone.json"), ("surfaces", 1), "bound", _march_reader),
    ("march-spec", {"surfaces": [PLANE, BSPLINE_SURFACE], "radius": "1"}, ("surfaces", 1), "orient", _march_reader),
    ("plane", PLANE, (), "normals", lambda d: quadric_from_json(d)),
    ("sphere", SPHERE, (), "center", lambda d: quadric_from_json(d)),
    ("cone", CONE, (), "apex", lambda d: quadric_from_json(d)),
    ("cylinder", CYLINDER, (), "radius", lambda d: quadric_from_json(d)),
]


def _at(doc, path):
    node = doc
    for p in path:
        node = node[p]
    return node


@pytest.mark.parametrize("schema, doc, path, key, reader", TYPO_CASES, ids=[f"{c[0]}:{c[3]}" for c in TYPO_CASES])
def test_an_unknown_key_is_refused_by_schema_and_reader(schema, doc, path, key, reader):
    assert_valid(schema, doc)
    bad = copy.deepcopy(doc)
    _at(bad, path)[key] = "not a number"  # the key is named before any value is read
    errs = errors(schema, bad)
    assert errs, "the schema accepts the unknown key"
    # the schema's error (or one of its alternatives) is at the object holding the key and names the key
    flat = []
    for e in errs:
        flat.append(e)
        flat.extend(e.context or [])
    assert any(tuple(e.absolute_path) == path and key in e.message for e in flat), [
        (list(e.absolute_path), e.message[:200]) for e in flat[:8]
    ]
    with pytest.raises(InputError) as info:
        reader(bad)
    msg = str(info.value)
    assert msg.startswith(f"{pointer(*path, key)}: unknown key {key!r}"), msg
    assert "\n" not in msg and "known: " in msg


def test_meta_is_free_everywhere_and_must_be_an_object():
    spec = _example("blend-plane-cone.json")
    spec["meta"] = {"author": "me", "anything": [1.5, {"nested": None}]}
    spec["surfaces"][0]["meta"] = {"note": "the floor"}
    assert_valid("blend-spec", spec)
    blend_from_spec(spec)
    curve = _example("curve.json")
    curve["meta"] = {"x": 0.5}
    assert_valid("bezier-curve", curve)
    io.from_dict(curve)
    curve["meta"] = [1]
    assert errors("bezier-curve", curve)
    with pytest.raises(InputError, match=r"^/meta: 'meta' must be an object"):
        io.from_dict(curve)


def test_a_hostile_key_gives_one_line():
    curve = _example("curve.json")
    curve["po\nnts/~x" + "y" * 500] = 1
    with pytest.raises(InputError) as info:
        io.from_dict(curve)
    msg = str(info.value)
    assert "\n" not in msg and msg.startswith("/po\\nnts~1~0x") and len(msg) < 700


def test_the_cli_names_the_pointer_of_an_unknown_key(tmp_path):
    spec = _example("blend-plane-cone.json")
    spec["surfaces"][1]["sphers"] = spec["surfaces"][1].pop("spheres")
    (tmp_path / "spec.json").write_text(json.dumps(spec))
    r = subprocess.run(
        [sys.executable, "-m", "symgeom", "blend", "--spec", str(tmp_path / "spec.json")],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.count("\n") == 1 and "/surfaces/1/sphers: unknown key 'sphers' of a cone" in r.stderr
    assert "did you mean 'spheres'?" in r.stderr


def test_the_output_keys_are_accepted_but_a_typo_beside_them_is_not(out):
    blend = json.loads((out / "blend.json").read_text())
    blend["verificaton"] = blend.pop("verification")
    with pytest.raises(InputError, match=r"^/verificaton: unknown key .*did you mean 'verification'\?"):
        io.from_dict(blend)
    assert errors("blend-patch", blend)
    whole = json.loads((out / "ring.json").read_text())
    whole["patches"][1]["spin"] = {}
    with pytest.raises(InputError, match=r"^/patches/1/spin: unknown key"):
        io.from_dict(whole)


# -- symgeom schema ---------------------------------------------------------------------------------------------


def test_schema_command_prints_each_schema(capsys):
    for name in io_schema.names():
        assert main(["schema", name]) == 0
        assert json.loads(capsys.readouterr().out) == json.loads((SCHEMA_DIR / f"{name}.json").read_text())


def test_schema_list_and_unknown_name(capsys):
    assert main(["schema", "--list"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [ln.split()[0] for ln in lines] == list(io_schema.names())
    r = subprocess.run([sys.executable, "-m", "symgeom", "schema", "blend-specs"], capture_output=True, text=True)
    assert r.returncode == 2 and r.stdout == "" and r.stderr.count("\n") == 1
    assert r.stderr.startswith("symgeom: error: no schema 'blend-specs' (did you mean 'blend-spec'?)")
    assert main(["schema"]) == 2 and main(["schema", "plane", "--list"]) == 2
