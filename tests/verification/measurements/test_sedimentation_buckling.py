"""Buckling of a sedimenting filament in the time domain
(verification/measurements/sedimentation_buckling.py).

Reference: the signs of the thesis [section 4.4.1, figs. 4.8-4.10]: trailing half stable,
leading half unstable for k in the band, waves travelling upward.
"""

import numpy as np
import pytest

from solvers.filament import SolverError
from verification.measurements import sedimentation_buckling as sb
from verification.measurements.deflections import HALVES


def test_sedimentation_halves_decay_and_grow_and_travel_upward():
    # k = 1, beta = 1e-4 lies in the unstable band of the leading half (thesis fig. 4.10b);
    # the trailing half is stable (fig. 4.10a); Im sigma > 0: waves travel to s = 0, upward.
    r = sb.sedimentation_half_growth_rates(1.0, 1e-4, "nonlocal", N=65)
    assert r.sigma["trailing"].real < -20.0 and r.sigma["leading"].real > 20.0
    assert r.phase_velocity["trailing"] < 0 and r.phase_velocity["leading"] < 0
    for half in HALVES:
        fit = r.fits[half]
        assert fit.residual < 1e-2 and fit.window_sensitivity < 0.05 * abs(fit.rate.real)
    assert r.error_indicator["max_length_error"] < 1e-3 and r.resolution["N"] == 65


def test_sedimentation_rate_converges_with_resolution():
    # Measured (nonlocal, k = 1, beta = 1e-4): N = 65, 129, 257 give trailing -78.23,
    # -78.44, -78.49 and leading 56.91, 57.11, 57.15: O(h^2); N = 65 is within 0.4% of 129.
    coarse = sb.sedimentation_half_growth_rates(1.0, 1e-4, "nonlocal", N=65)
    fine = sb.sedimentation_half_growth_rates(1.0, 1e-4, "nonlocal", N=129)
    for half in HALVES:
        assert coarse.sigma[half].real == pytest.approx(fine.sigma[half].real, rel=1e-2)
        assert coarse.sigma[half].imag == pytest.approx(fine.sigma[half].imag, rel=1e-2)


def test_buckling_sequence_grows_in_the_leading_half_and_travels_upward():
    seq = sb.buckling_sequence(1e-4, "local", N=65, dt=2e-5, t_end=0.02, n_snapshots=3,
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
    seq = sb.buckling_sequence(1e-4, "local", N=33, dt=1e-4, t_end=0.1, samples=50,
                               max_length_error=2e-3)
    assert "length error" in seq.stop_reason
    assert seq.t[-1] < 0.05 and len(seq.t) == len(seq.half_amplitude) > 6
    assert seq.phase_velocity < 0
    # Below the initial length error (~(4 pi 1e-4)^2 / 2 ~ 8e-8) the guard ends the run at
    # t = 0: the record holds only the initial state, too little for the fits.
    with pytest.raises(SolverError, match="stopped after 1 samples: length error .* at t = 0"):
        sb.buckling_sequence(1e-4, "local", N=33, dt=1e-4, t_end=0.01, samples=20,
                             max_length_error=1e-9)


@pytest.mark.parametrize("call, match", [
    (lambda: sb.sedimentation_half_growth_rates(0.0, 1e-4), "k"),
    (lambda: sb.sedimentation_half_growth_rates(1.0, 0.0), "beta"),
    (lambda: sb.sedimentation_half_growth_rates(1.0, 1e-4, "slender"), "hydrodynamics"),
    (lambda: sb.sedimentation_half_growth_rates(1.0, 1e-4, frame="moving"), "frame"),
    (lambda: sb.buckling_sequence(1e-4, n_snapshots=1), "n_snapshots"),
])
def test_inputs_are_validated(call, match):
    with pytest.raises(ValueError, match=match):
        call()
