"""Cached spectral solutions of the suspension eigenproblem
(verification/measurements/suspension_spectral.py)."""

import pytest

from theory import suspension as sus
from theory import suspension_dispersion as dispersion
from verification.constants import EPSILON
from verification.measurements.suspension_spectral import Pe_for, beta_for, spectral_sigma


def test_the_resolved_mask_rejects_unresolved_points():
    """beta = 0.01, eta = 1e4 at M = 20: a spurious mode far above sqrt(5/2)."""
    sigma, resolved = spectral_sigma([0.0], 0.01, Pe_for(1e4, 0.01), 20)
    assert sigma[0] > dispersion.ALIGNED_GROWTH_RATE and not resolved[0]
    sigma, resolved = spectral_sigma([0.0, 0.5], 1.0, Pe_for(5.0, 1.0), 20)
    assert resolved.all() and (sigma < dispersion.ALIGNED_GROWTH_RATE).all()


@pytest.mark.parametrize("eta, Pe", [(0.5, 1e6), (20.0, 1e4)])
def test_beta_for_and_Pe_for_invert_the_anisotropy_parameter(eta, Pe):
    # eta = A Pe / (4 lambda3 beta) [thesis eq. 5.19]: inverted in closed form, so only
    # rounding separates the round trip from eta (1e-14).
    beta = beta_for(eta, Pe)
    assert sus.anisotropy_parameter(Pe, beta, EPSILON) == pytest.approx(eta, rel=1e-14)
    assert Pe_for(eta, beta) == pytest.approx(Pe, rel=1e-14)
