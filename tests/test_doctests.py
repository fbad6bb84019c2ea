"""The docstring examples of the public API run, against the installed package, and every public module has one.

Collected by the README's test command through this file (one test per module, so they run in parallel), the same
as ``pytest --doctest-modules --pyargs symgeom`` would, without import-file mismatches between the source tree
and the installed package.
"""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import symgeom

OPTIONFLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _modules() -> list[str]:
    names = ["symgeom"]
    for info in pkgutil.walk_packages(symgeom.__path__, "symgeom."):
        if info.name.endswith("__main__"):
            continue
        names.append(info.name)
    return sorted(names)


MODULES = _modules()
PUBLIC = [m for m in MODULES if not any(part.startswith("_") for part in m.split(".")[1:])]


def _tests(name: str) -> list[doctest.DocTest]:
    mod = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    return [t for t in finder.find(mod, name) if t.examples and t.name.startswith(name)]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_run(name):
    runner = doctest.DocTestRunner(optionflags=OPTIONFLAGS)
    for t in _tests(name):
        runner.run(t, out=lambda s: None)
    failed, attempted = runner.summarize(verbose=False)
    if failed:
        report = []
        for t in _tests(name):
            r = doctest.DocTestRunner(optionflags=OPTIONFLAGS)
            chunks: list[str] = []
            r.run(t, out=chunks.append)
            if r.failures:
                report.append("".join(chunks))
        pytest.fail(f"{failed} of {attempted} examples failed in {name}:\n" + "\n".join(report)[:6000])


def test_every_public_module_has_an_example():
    missing = [m for m in PUBLIC if not _tests(m)]
    assert not missing, f"{len(missing)} public modules without a docstring example: {', '.join(missing)}"
