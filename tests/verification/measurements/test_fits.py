"""Exponential fits (verification/measurements/fits.py).

Reference numbers are exact: the fitted data are exact exponentials.
"""

import numpy as np
import pytest

from verification.measurements.fits import fit_exponential


def test_fit_exponential_recovers_an_exact_complex_rate():
    # z = 3 exp(sigma t) exactly: the log-linear fit is exact up to rounding (~1e-13).
    t = np.linspace(0.0, 0.01, 21)
    sigma = -120.0 + 45.0j
    fit = fit_exponential(t, 3.0 * np.exp(sigma * t))
    assert fit.rate == pytest.approx(sigma, rel=1e-10)
    assert fit.residual < 1e-12 and fit.window_sensitivity < 1e-8
    assert fit.window == (0.0, 0.01)


def test_fit_exponential_reports_the_window_sensitivity_of_a_curved_log():
    # log z = t^2 on [0, 1]: the slopes over [0, 1/2] and [1/2, 1] are 1/2 and 3/2 (the
    # least-squares line through t^2 on an interval [a, b] has slope a + b, exact for a
    # quadratic on a symmetric grid), the whole-window slope is 1.
    t = np.linspace(0.0, 1.0, 101)
    fit = fit_exponential(t, np.exp(t**2))
    assert fit.rate == pytest.approx(1.0, rel=1e-12)
    assert fit.window_sensitivity == pytest.approx(0.5, rel=1e-12)


@pytest.mark.parametrize("t, z, match", [
    ([0, 1, 2], [1, 2, 3], "6"),
    (np.arange(8.0), -np.ones(8), "positive"),
])
def test_fit_exponential_refuses_bad_samples(t, z, match):
    with pytest.raises(ValueError, match=match):
        fit_exponential(t, z)
