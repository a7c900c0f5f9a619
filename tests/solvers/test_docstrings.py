"""The examples in the solvers.filament docstrings are tests (STYLE.md item 14)."""

import doctest

import solvers.filament


def test_package_docstring_example():
    # Reference: the documented output of the example itself.
    failures, tests = doctest.testmod(solvers.filament, report=False)
    assert tests > 0 and failures == 0
