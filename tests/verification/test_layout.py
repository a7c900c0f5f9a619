"""The layout of the verification package: by role, every module with ``__all__``."""

import importlib
import pkgutil

import pytest

import verification


def _modules():
    # __main__ runs the CLI when imported: it is checked by test_cli instead.
    return sorted(info.name for info in pkgutil.walk_packages(verification.__path__,
                                                              "verification.")
                  if not info.name.endswith("__main__"))


@pytest.mark.parametrize("name", _modules())
def test_every_module_declares_its_public_names(name):
    module = importlib.import_module(name)
    assert isinstance(module.__all__, list | tuple), name
    missing = [n for n in module.__all__ if not hasattr(module, n)]
    assert not missing, f"{name}.__all__ names missing attributes {missing}"
    # everything defined here under a public name is listed
    defined = [n for n, v in vars(module).items()
               if not n.startswith("_") and getattr(v, "__module__", None) == name]
    assert set(defined) <= set(module.__all__), sorted(set(defined) - set(module.__all__))


def test_every_figure_module_has_a_claim_module_of_the_same_name():
    claims = {m.split(".")[-1] for m in verification.claim_modules()
              if m.startswith("verification.claims.")}
    figures = {m.split(".")[-1] for m in verification.claim_modules()
               if m.startswith("verification.figures.")}
    assert figures <= claims
