"""The public API and the layering, checked on the source (issue 10, section 4).

- every module of ``theory``, ``solvers`` and ``verification`` declares ``__all__``, and
  every name in it exists;
- every public function of ``theory`` and ``solvers`` has type hints and numpydoc
  ``Parameters`` and ``Returns`` sections;
- the tests use the public API only (no ``module._private`` and no
  ``from package import _private``), and solver tests do not import ``verification``;
- dependencies point downward: ``theory`` imports neither ``solvers`` nor
  ``verification``; ``solvers`` imports nothing from ``theory`` but ``theory.parameters``.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import pkgutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("theory", "solvers", "verification")
DOCUMENTED = ("theory", "solvers")


def modules(package: str) -> list[str]:
    root = importlib.import_module(package)
    found = pkgutil.walk_packages(root.__path__, package + ".")
    # __main__ modules run their command on import.
    return [package] + sorted(m.name for m in found if not m.name.endswith(".__main__"))


ALL_MODULES = [name for package in PACKAGES for name in modules(package)]


@pytest.mark.parametrize("name", ALL_MODULES)
def test_every_module_declares_all(name):
    module = importlib.import_module(name)
    assert hasattr(module, "__all__"), f"{name} has no __all__"
    missing = [attr for attr in module.__all__ if not hasattr(module, attr)]
    assert not missing, f"{name}.__all__ names missing attributes {missing}"


def public_functions():
    for package in DOCUMENTED:
        for name in modules(package):
            module = importlib.import_module(name)
            for attr in getattr(module, "__all__", ()):
                obj = getattr(module, attr, None)
                if inspect.isfunction(obj) and obj.__module__ == name:
                    yield f"{name}.{attr}", obj


FUNCTIONS = dict(public_functions())


def test_the_api_has_public_functions():
    # Guards the parametrization below against an empty sweep.
    assert len(FUNCTIONS) > 100


@pytest.mark.parametrize("qualname", sorted(FUNCTIONS))
def test_public_function_has_hints_and_numpydoc_sections(qualname):
    function = FUNCTIONS[qualname]
    signature = inspect.signature(function)
    unhinted = [p.name for p in signature.parameters.values()
                if p.annotation is inspect.Parameter.empty
                and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    assert not unhinted, f"{qualname}: parameters without type hints {unhinted}"
    assert signature.return_annotation is not inspect.Signature.empty, \
        f"{qualname}: no return annotation"
    doc = inspect.getdoc(function) or ""
    if signature.parameters:
        assert "Parameters\n----------" in doc, f"{qualname}: no numpydoc Parameters section"
    assert "Returns\n-------" in doc or "Yields\n------" in doc, \
        f"{qualname}: no numpydoc Returns section"


# -- the tests use the public API ------------------------------------------------------------
def _is_private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def private_uses(path: Path) -> list[str]:
    """``X._name`` where ``X`` was imported from a project package, and private imports."""
    tree = ast.parse(path.read_text(), filename=str(path))
    imported: set[str] = set()
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] in PACKAGES:
            for alias in node.names:
                if _is_private(alias.name):
                    found.append(f"line {node.lineno}: from {node.module} import {alias.name}")
                imported.add(alias.asname or alias.name)
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] in PACKAGES:
                    imported.add((alias.asname or alias.name).split(".")[0])
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _is_private(node.attr):
            base = node.value
            while isinstance(base, ast.Attribute):
                base = base.value
            if isinstance(base, ast.Name) and base.id in imported:
                found.append(f"line {node.lineno}: {ast.unparse(node)}")
    return found


TEST_FILES = sorted((ROOT / "tests").rglob("*.py"))


@pytest.mark.parametrize("path", TEST_FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_tests_use_the_public_api(path):
    assert not private_uses(path), f"{path.name} uses private names: {private_uses(path)}"


def imports_of(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return names


def test_solver_tests_do_not_import_verification():
    offenders = {str(p.relative_to(ROOT)) for p in (ROOT / "tests" / "solvers").rglob("*.py")
                 if any(m.split(".")[0] == "verification" for m in imports_of(p))}
    assert not offenders


def test_theory_imports_neither_solvers_nor_verification():
    offenders = {str(p.relative_to(ROOT)): m for p in (ROOT / "theory").rglob("*.py")
                 for m in imports_of(p) if m.split(".")[0] in ("solvers", "verification")}
    assert not offenders


def test_solvers_import_only_the_parameters_from_theory():
    offenders = {str(p.relative_to(ROOT)): m for p in (ROOT / "solvers").rglob("*.py")
                 for m in imports_of(p)
                 if m.split(".")[0] in ("verification",)
                 or (m.split(".")[0] == "theory" and m != "theory.parameters")}
    assert not offenders


def test_the_private_use_detector_finds_what_it_should(tmp_path):
    # The detector itself can fail: a file with both kinds of private use.
    sample = tmp_path / "sample.py"
    sample.write_text("from theory import sedimentation as sed\n"
                      "from theory.sphere import _fk_rule\n"
                      "sed._shape_poly('constant')\nself._ok = 1\n")
    assert len(private_uses(sample)) == 2
