"""The checks every chapter's derivation tests share: the module registers exactly the
pinned formulas, each has its pinned status (an erratum differs by more than rounding and
says why; a printed decimal is close), and each implementation matches its derivation.
Results are cached per process, so a chapter's other tests reuse them."""

import functools

from theory.derivations import registry

#: An erratum's difference must exceed this: a real discrepancy, not rounding.
ERRATUM_FLOOR = 1e-4


def formulas_of(module: str) -> dict:
    """``{formula id: Formula}`` of one chapter module (imported by the caller)."""
    return {f.id: f for f in registry.FORMULAS if f.module == module}


def _formula(fid: str):
    return next(f for f in registry.FORMULAS if f.id == fid)


@functools.cache
def result(fid: str) -> registry.Result:
    return registry.check(_formula(fid))


def derived_value(fid: str, sample):
    """The (first element of the) derived expression of ``fid`` at ``sample`` (30 digits)."""
    return registry.numeric_value(_formula(fid).derive(), sample)[0]


def printed_value(fid: str, sample):
    return registry.numeric_value(_formula(fid).printed(), sample)[0]


def assert_registers(formulas: dict, expected: dict) -> None:
    assert set(formulas) == set(expected)
    assert not any(f.slow for f in formulas.values())


def assert_pinned(fid: str, expected_status: str) -> None:
    r = result(fid)
    assert r.status == expected_status, (r.method, r.difference, r.derived[:200])
    if r.status == "erratum":
        assert r.note and r.difference > ERRATUM_FLOOR
    if r.status == "confirmed" and r.method == "decimal":
        assert r.difference < 1e-2
    if _formula(fid).implementation is not None:
        assert r.implementation == "matches", r.implementation_difference
