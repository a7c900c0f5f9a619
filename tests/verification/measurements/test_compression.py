"""Compressional buckling in the time domain (verification/measurements/compression.py).

Reference numbers: the compressional threshold mu_cr ~ 1478 at epsilon = 0.01 [thesis
section 2.6.2, after Young & Shelley 2007]. Exact numbers in the bisection tests come from
the fake rates stated inline.
"""

import math

import numpy as np
import pytest

from verification.measurements import clear_cache, compression

MU_CR_THESIS = 1478.0                   # thesis section 2.6.2 (Young & Shelley)
FAST = dict(N=33, dt=2e-5)              # ~0.1 s per compression run


def test_compression_growth_sign_below_and_above_threshold():
    below = compression.compression_growth_rate(1000.0, **FAST)
    above = compression.compression_growth_rate(2500.0, **FAST)
    # Thesis: mu_cr ~ 1478; the growth rate is ~ 3.5 (mu - mu_cr), i.e. ~ -1700 and ~ +3600.
    assert below.growth_rate < -1000.0 and above.growth_rate > 2000.0
    assert above.stop_reason.startswith("deformation")   # stopped in the linear regime
    for r in (below, above):
        assert r.error_indicator["fit_residual"] < 1e-2   # a clean exponential
        assert r.resolution["N"] == 33 and r.wall_s > 0
        assert r.shape[len(r.shape) // 2] > 0 and np.max(np.abs(r.shape)) == 1.0
    # The even (C-shaped) first mode: symmetric about s = 1/2; the odd modes are seeded by
    # rounding only. Above threshold the shape is ~1e-3 and symmetric to ~1e-13; below it
    # has decayed to ~1e-13, where rounding of the O(1) coordinates (1e-16) is ~1e-3 of it.
    np.testing.assert_allclose(above.shape, above.shape[::-1], atol=1e-9, rtol=0)
    np.testing.assert_allclose(below.shape, below.shape[::-1], atol=1e-2, rtol=0)


def test_compression_growth_converges_with_resolution():
    # At mu = 2000 the rate is ~1800; the threshold shifts by ~6 between N = 33 and 65
    # (O(h^2): 1469.7, 1475.9, 1477.5, 1478.0 for N = 33 ... 257), i.e. ~3.5 * 6 ~ 21 in
    # the rate (1.2%). dt enters far less (rate changes by < 1e-3 between dt = 4e-5 and 2.5e-6).
    coarse = compression.compression_growth_rate(2000.0, N=33, dt=2e-5).growth_rate
    fine = compression.compression_growth_rate(2000.0, N=65, dt=2e-5).growth_rate
    assert coarse == pytest.approx(fine, rel=2e-2)


def test_compression_run_is_cached_and_reproducible():
    first = compression.compression_growth_rate(1500.0, **FAST)
    again = compression.compression_growth_rate(1500.0, **FAST)
    assert again.amplitude is first.amplitude            # the cached run
    clear_cache()
    second = compression.compression_growth_rate(1500.0, **FAST)
    assert second.amplitude is not first.amplitude       # run again after clear_cache()
    np.testing.assert_array_equal(first.amplitude, second.amplitude)  # bit for bit
    np.testing.assert_array_equal(first.shape, second.shape)
    assert first.growth_rate == second.growth_rate


def test_bracket_logic_on_a_fake_linear_rate():
    def fake(mu):
        return 3.5 * (mu - 1478.0)

    b = compression.bracket_buckling_threshold(1000.0, 2500.0, rel_width=0.02, measure=fake)
    assert b.lo < 1478.0 < b.hi and (b.hi - b.lo) / b.lo <= 0.02
    assert b.rate_lo < 0 < b.rate_hi
    # Bisection halves 1500 until <= 0.02 lo (~29.5): 6 halvings after the 2 end runs.
    assert b.runs == 8 == len(b.history)
    assert b.estimate == pytest.approx(1478.0, rel=1e-12)   # secant exact on a line


def test_bracket_logic_on_a_fake_nonlinear_rate():
    # Zero at sqrt(2) * 1000; the secant estimate beats the bracket midpoint.
    def fake(mu):
        return mu**2 - 2e6

    b = compression.bracket_buckling_threshold(1000.0, 2000.0, rel_width=1e-3, measure=fake)
    root = math.sqrt(2) * 1000.0
    assert b.lo < root < b.hi and (b.hi - b.lo) / b.lo <= 1e-3
    assert abs(b.estimate - root) < abs(0.5 * (b.lo + b.hi) - root)


def test_bracket_refuses_a_non_bracket_and_runaway_bisection():
    with pytest.raises(ValueError, match="does not bracket"):
        compression.bracket_buckling_threshold(1.0, 2.0, measure=lambda mu: mu)
    with pytest.raises(RuntimeError, match="max_runs"):
        compression.bracket_buckling_threshold(1.0, 2.0, rel_width=1e-9, max_runs=5,
                                      measure=lambda mu: mu - 1.5)
    with pytest.raises(ValueError, match="hi"):
        compression.bracket_buckling_threshold(2.0, 1.0, measure=lambda mu: mu)
    with pytest.raises(ValueError, match="rel_width"):
        compression.bracket_buckling_threshold(1.0, 2.0, rel_width=0.0, measure=lambda mu: mu)
    with pytest.raises(ValueError, match="default measure"):
        compression.bracket_buckling_threshold(1.0, 2.0, measure=lambda mu: mu, N=33)


def test_bracket_with_the_solver_brackets_the_thesis_threshold():
    # N = 33: the threshold estimate is 1469.7 (0.6% below 1478, the O(h^2) error of the
    # ladder in test_compression_growth_converges_with_resolution); bracket 5% wide.
    b = compression.bracket_buckling_threshold(1000.0, 2500.0, rel_width=0.05, **FAST)
    assert (b.hi - b.lo) / b.lo <= 0.05
    assert b.lo < b.estimate < b.hi
    assert b.estimate == pytest.approx(MU_CR_THESIS, rel=1e-2)
    assert b.resolution["N"] == 33 and b.wall_s > 0


@pytest.mark.slow
def test_threshold_at_finer_resolution_matches_the_thesis():
    # N = 129 gives 1477.5, N = 257 gives 1478.0 (second-order ladder); the thesis quotes
    # 1478 (4 digits): 1e-3.
    b = compression.bracket_buckling_threshold(1000.0, 2500.0, rel_width=0.02, N=129, dt=1e-5)
    assert b.estimate == pytest.approx(MU_CR_THESIS, rel=1e-3)


@pytest.mark.parametrize("call, match", [
    (lambda: compression.compression_growth_rate(-1.0), "mu_bar"),
    (lambda: compression.compression_growth_rate(float("nan")), "mu_bar"),
    (lambda: compression.compression_growth_rate(1500.0, epsilon=0.7), "epsilon"),
    (lambda: compression.compression_growth_rate(1500.0, late_fraction=0.0), "late_fraction"),
    (lambda: compression.compression_growth_rate(1500.0, amplitude=0.0), "amplitude"),
    (lambda: compression.compression_growth_rate(1500.0, samples=3), "samples"),
])
def test_inputs_are_validated(call, match):
    with pytest.raises(ValueError, match=match):
        call()
