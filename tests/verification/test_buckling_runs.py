"""Measurements for the buckling checks (verification/buckling_runs.py).

Reference numbers: the compressional threshold mu_cr ~ 1478 at epsilon = 0.01 [thesis
section 2.6.2, after Young & Shelley 2007]; the sedimentation signs (trailing half stable,
leading half unstable for k in the band, waves travelling upward) [thesis section 4.4.1,
figs. 4.8-4.10]. Exact numbers in the helper tests come from closed forms stated inline.
"""

import math

import numpy as np
import pytest

from verification import buckling_runs as br

MU_CR_THESIS = 1478.0                   # thesis section 2.6.2 (Young & Shelley)
FAST = dict(N=33, dt=2e-5)              # ~0.1 s per compression run


# -- helpers ----------------------------------------------------------------------------------
def test_fit_exponential_recovers_an_exact_complex_rate():
    # z = 3 exp(sigma t) exactly: the log-linear fit is exact up to rounding (~1e-13).
    t = np.linspace(0.0, 0.01, 21)
    sigma = -120.0 + 45.0j
    fit = br.fit_exponential(t, 3.0 * np.exp(sigma * t))
    assert fit.rate == pytest.approx(sigma, rel=1e-10)
    assert fit.residual < 1e-12 and fit.window_sensitivity < 1e-8
    assert fit.window == (0.0, 0.01)


def test_body_frame_deflection_removes_rigid_modes_exactly():
    # A straight line, translated and rotated, plus a deformation d(s): the result is d minus
    # its trapezoidal least-squares fit a + b (s - 1/2), i.e. zero mean and zero first moment.
    N = 65
    s = np.linspace(0.0, 1.0, N)
    d = 1e-4 * np.cos(2 * np.pi * s) + 3e-5 * np.sin(np.pi * s)
    angle = 0.3
    tangent, normal = np.array([np.cos(angle), np.sin(angle), 0]), \
        np.array([-np.sin(angle), np.cos(angle), 0])
    x = np.array([1.0, -2.0, 0.0]) + np.outer(s - 0.5, tangent) + np.outer(d, normal)
    u = br.body_frame_deflection(x)
    w = np.full(N, 1 / (N - 1))
    w[[0, -1]] /= 2
    assert abs(w @ u) < 1e-15 and abs(w @ ((s - 0.5) * u)) < 1e-15
    A = np.vstack([w, w * (s - 0.5)]) @ np.vstack([np.ones(N), s - 0.5]).T
    a, b = np.linalg.solve(A, np.vstack([w, w * (s - 0.5)]) @ d)
    # The axis tilts by O(b) = O(1e-5): the normal projection changes d by O(b^2) ~ 1e-10.
    np.testing.assert_allclose(u, d - a - b * (s - 0.5), atol=1e-9, rtol=0)


def test_half_coefficient_of_a_single_cosine():
    # 2 int_half cos(4 pi k s) e^{-4 pi i k s} ds = 1/2 for integer k (eq. 4.56); the
    # trapezoidal rule integrates these trigonometric polynomials exactly.
    N = 129
    s = np.linspace(0.0, 1.0, N)
    for k in (1, 2, 3):
        for half in br.HALVES:
            c = br.half_coefficient(np.cos(4 * np.pi * k * s), k, half)
            assert c == pytest.approx(0.5, abs=1e-13)


# -- 1. compressional buckling -----------------------------------------------------------------
def test_compression_growth_sign_below_and_above_threshold():
    below = br.compression_growth_rate(1000.0, **FAST)
    above = br.compression_growth_rate(2500.0, **FAST)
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
    coarse = br.compression_growth_rate(2000.0, N=33, dt=2e-5).growth_rate
    fine = br.compression_growth_rate(2000.0, N=65, dt=2e-5).growth_rate
    assert coarse == pytest.approx(fine, rel=2e-2)


def test_compression_run_is_reproducible():
    args = (1500.0, 0.01, 33, 2e-5, 12.0 / 1500.0, 1e-6, 1e-3, 100)
    first, amp1 = br._compression_run(*args)
    br._compression_run.cache_clear()
    second, amp2 = br._compression_run(*args)
    assert first is not second
    np.testing.assert_array_equal(first.x, second.x)     # deterministic: bit for bit
    np.testing.assert_array_equal(amp1, amp2)


def test_bracket_logic_on_a_fake_linear_rate():
    def fake(mu):
        return 3.5 * (mu - 1478.0)

    b = br.bracket_buckling_threshold(1000.0, 2500.0, rel_width=0.02, measure=fake)
    assert b.lo < 1478.0 < b.hi and (b.hi - b.lo) / b.lo <= 0.02
    assert b.rate_lo < 0 < b.rate_hi
    # Bisection halves 1500 until <= 0.02 lo (~29.5): 6 halvings after the 2 end runs.
    assert b.runs == 8 == len(b.history)
    assert b.estimate == pytest.approx(1478.0, rel=1e-12)   # secant exact on a line


def test_bracket_logic_on_a_fake_nonlinear_rate():
    # Zero at sqrt(2) * 1000; the secant estimate beats the bracket midpoint.
    def fake(mu):
        return mu**2 - 2e6

    b = br.bracket_buckling_threshold(1000.0, 2000.0, rel_width=1e-3, measure=fake)
    root = math.sqrt(2) * 1000.0
    assert b.lo < root < b.hi and (b.hi - b.lo) / b.lo <= 1e-3
    assert abs(b.estimate - root) < abs(0.5 * (b.lo + b.hi) - root)


def test_bracket_refuses_a_non_bracket_and_runaway_bisection():
    with pytest.raises(ValueError, match="does not bracket"):
        br.bracket_buckling_threshold(1.0, 2.0, measure=lambda mu: mu)
    with pytest.raises(RuntimeError, match="max_runs"):
        br.bracket_buckling_threshold(1.0, 2.0, rel_width=1e-9, max_runs=5,
                                      measure=lambda mu: mu - 1.5)
    with pytest.raises(ValueError, match="hi"):
        br.bracket_buckling_threshold(2.0, 1.0, measure=lambda mu: mu)
    with pytest.raises(ValueError, match="rel_width"):
        br.bracket_buckling_threshold(1.0, 2.0, rel_width=0.0, measure=lambda mu: mu)
    with pytest.raises(ValueError, match="default measure"):
        br.bracket_buckling_threshold(1.0, 2.0, measure=lambda mu: mu, N=33)


def test_bracket_with_the_solver_brackets_the_thesis_threshold():
    # N = 33: the threshold estimate is 1469.7 (0.6% below 1478, the O(h^2) error of the
    # ladder in test_compression_growth_converges_with_resolution); bracket 5% wide.
    b = br.bracket_buckling_threshold(1000.0, 2500.0, rel_width=0.05, **FAST)
    assert (b.hi - b.lo) / b.lo <= 0.05
    assert b.lo < b.estimate < b.hi
    assert b.estimate == pytest.approx(MU_CR_THESIS, rel=1e-2)
    assert b.resolution["N"] == 33 and b.wall_s > 0


@pytest.mark.slow
def test_threshold_at_finer_resolution_matches_the_thesis():
    # N = 129 gives 1477.5, N = 257 gives 1478.0 (second-order ladder); the thesis quotes
    # 1478 (4 digits): 1e-3.
    b = br.bracket_buckling_threshold(1000.0, 2500.0, rel_width=0.02, N=129, dt=1e-5)
    assert b.estimate == pytest.approx(MU_CR_THESIS, rel=1e-3)


# -- 2. sedimentation buckling -------------------------------------------------------------------
def test_sedimentation_halves_decay_and_grow_and_travel_upward():
    # k = 1, beta = 1e-4 lies in the unstable band of the leading half (thesis fig. 4.10b);
    # the trailing half is stable (fig. 4.10a); Im sigma > 0: waves travel to s = 0, upward.
    r = br.sedimentation_half_growth_rates(1.0, 1e-4, "nonlocal", N=65)
    assert r.sigma["trailing"].real < -20.0 and r.sigma["leading"].real > 20.0
    assert r.phase_velocity["trailing"] < 0 and r.phase_velocity["leading"] < 0
    for half in br.HALVES:
        fit = r.fits[half]
        assert fit.residual < 1e-2 and fit.window_sensitivity < 0.05 * abs(fit.rate.real)
    assert r.error_indicator["max_length_error"] < 1e-3 and r.resolution["N"] == 65


def test_sedimentation_rate_converges_with_resolution():
    # Measured (nonlocal, k = 1, beta = 1e-4): N = 65, 129, 257 give trailing -78.23,
    # -78.44, -78.49 and leading 56.91, 57.11, 57.15: O(h^2); N = 65 is within 0.4% of 129.
    coarse = br.sedimentation_half_growth_rates(1.0, 1e-4, "nonlocal", N=65)
    fine = br.sedimentation_half_growth_rates(1.0, 1e-4, "nonlocal", N=129)
    for half in br.HALVES:
        assert coarse.sigma[half].real == pytest.approx(fine.sigma[half].real, rel=1e-2)
        assert coarse.sigma[half].imag == pytest.approx(fine.sigma[half].imag, rel=1e-2)


def test_buckling_sequence_grows_in_the_leading_half_and_travels_upward():
    seq = br.buckling_sequence(1e-4, "local", N=65, dt=2e-5, t_end=0.02, n_snapshots=3,
                               samples=40)
    assert seq.stop_reason == ""
    amp = seq.half_amplitude
    assert amp[-1, 1] > 3 * amp[0, 1]        # the leading half grows (rate ~ 100)
    # The trailing half decays (to ~half by t ~ 0.008) before the leading half's growth
    # reaches it through the coupling of the halves.
    assert amp[:, 0].min() < 0.6 * amp[0, 0]
    assert seq.phase_velocity < 0            # upward, towards the trailing end s = 0
    assert seq.snapshots.shape == (3, 65, 2) and seq.body.shape == (3, 65, 2)
    # The trailing end starts at the origin (displaced by u(0) = 1e-4 along +x, the normal
    # of the solver's angle -pi/2), the filament hangs below it (fig. 4.8).
    np.testing.assert_allclose(seq.snapshots[0, 0], [1e-4, 0.0], atol=1e-12)
    assert seq.snapshots[0, -1, 1] == pytest.approx(-1.0, abs=1e-6)


def test_buckling_sequence_reports_a_solver_stop():
    # A tight length-error threshold (2e-3, reached at t ~ 0.023 on this coarse grid) ends
    # the run early without raising; the record up to the stop is kept.
    seq = br.buckling_sequence(1e-4, "local", N=33, dt=1e-4, t_end=0.1, samples=50,
                               max_length_error=2e-3)
    assert "length error" in seq.stop_reason
    assert seq.t[-1] < 0.05 and len(seq.t) == len(seq.half_amplitude) > 6
    assert seq.phase_velocity < 0
    # Below the initial length error (~(4 pi 1e-4)^2 / 2 ~ 8e-8) nothing is recorded.
    with pytest.raises(br.SolverError, match="stopped after 0 samples"):
        br.buckling_sequence(1e-4, "local", N=33, dt=1e-4, t_end=0.01, samples=20,
                             max_length_error=1e-9)


@pytest.mark.parametrize("call, match", [
    (lambda: br.compression_growth_rate(-1.0), "mu_bar"),
    (lambda: br.compression_growth_rate(float("nan")), "mu_bar"),
    (lambda: br.compression_growth_rate(1500.0, epsilon=0.7), "epsilon"),
    (lambda: br.compression_growth_rate(1500.0, late_fraction=0.0), "late_fraction"),
    (lambda: br.compression_growth_rate(1500.0, amplitude=0.0), "amplitude"),
    (lambda: br.compression_growth_rate(1500.0, samples=3), "samples"),
    (lambda: br.sedimentation_half_growth_rates(0.0, 1e-4), "k"),
    (lambda: br.sedimentation_half_growth_rates(1.0, 0.0), "beta"),
    (lambda: br.sedimentation_half_growth_rates(1.0, 1e-4, "slender"), "hydrodynamics"),
    (lambda: br.sedimentation_half_growth_rates(1.0, 1e-4, frame="moving"), "frame"),
    (lambda: br.buckling_sequence(1e-4, n_snapshots=1), "n_snapshots"),
    (lambda: br.half_coefficient(np.zeros(9), 1.0, "middle"), "half"),
    (lambda: br.fit_exponential([0, 1, 2], [1, 2, 3]), "6"),
])
def test_inputs_are_validated(call, match):
    with pytest.raises(ValueError, match=match):
        call()
