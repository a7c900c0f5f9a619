"""The thesis claims at quick fidelity: all registered, all pass, and able to fail."""

import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402

import verification  # noqa: E402
from verification.registry import REGISTRY, load  # noqa: E402
from verification.runner import run, run_claim  # noqa: E402

#: Claim ids are part of the contract (issues "Foundation", "Eigenproblems", chapter 5).
CONTRACT_IDS = {
    "ch2.shear.rod-angle", "ch2.shear.rod-tension", "ch2.shear.buckling",
    "ch2.extension.tension", "ch4.sediment.base-state", "ch4.sediment.shape",
    "ch4.sediment.rotation", "ch4.sediment.trajectory",
    "ch2.extension.modes", "ch2.buckling.thresholds", "ch2.stretch-coil.density",
    "ch2.stretch-coil.mean", "ch4.buckling.growth-rate", "ch4.buckling.modes",
    "ch5.isotropic", "ch5.base-state", "ch5.brownian", "ch5.flexibility", "ch5.aligned",
}


@pytest.fixture(scope="module")
def registry():
    load(verification.claim_modules())
    return REGISTRY


def test_contract_ids_are_registered(registry):
    assert CONTRACT_IDS <= set(registry.claims)


def test_every_quick_claim_passes(registry):
    records, skipped = run(list(registry.claims.values()), "quick", progress=None)
    assert not skipped
    failed = [(r.id, r.rel_error, r.tolerance, r.note) for r in records if not r.passed]
    assert not failed
    assert {r.claim for r in records} == set(registry.claims)
    for r in records:  # every measurement says how it was obtained
        assert r.resolution, r.id
        if {"N", "dt"} <= set(r.resolution):  # a filament-solver run: its length error
            assert "max_length_error" in r.error_indicator, r.id


def test_a_claim_fails_when_the_resolution_is_too_coarse(registry):
    """The tolerance bites: the rod angle at dt = 0.4 misses its 1e-3 tolerance."""
    records = run_claim(registry.claims["ch2.shear.rod-angle"], "trade",
                        resolution={"N": 17, "dt": 0.4})
    assert records and not any(r.passed for r in records)
