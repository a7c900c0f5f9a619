"""Tests for the chapter 5 claims and figures (verification.ch5, verification.ch5_figures)."""

import pytest

from theory import suspension as sus
from verification import ch5, ch5_figures


def test_the_printed_5_65_would_fail_the_brownian_k2_part():
    """The k*^2 part passes with the corrected omega_1 and would fail with the printed 3/8."""
    part = ch5._brownian_k2_part(30)
    assert abs(part.measured / part.predicted - 1) <= part.tolerance
    eta = float(sus.anisotropy_parameter(ch5.BROWNIAN_K2_PE, ch5.BROWNIAN_BETA))
    printed = part.predicted + ch5._printed_5_65_excess(eta)
    assert abs(part.measured / printed - 1) > 100 * part.tolerance


def test_the_tolerances_scale_with_the_spectral_indicator():
    """A coarse truncation has a larger indicator, hence a wider (stated) tolerance, and
    the tolerance still bounds the measured error."""
    coarse = ch5.base_state_claim({"M": 12})
    fine = ch5.base_state_claim({"M": 30})
    for c, f in zip(coarse, fine, strict=True):
        assert c.suffix == f.suffix
        assert abs(f.measured / f.predicted - 1) <= f.tolerance
    wide = [c.tolerance > f.tolerance for c, f in zip(coarse, fine, strict=True)]
    assert sum(wide) >= 3


def test_the_figure_mask_rejects_unresolved_points():
    """beta = 0.01, eta = 1e4 at M = 20: a spurious mode far above sqrt(5/2)."""
    from verification.suspension_runs import Pe_for
    sigma, resolved = ch5_figures.spectral_sigma([0.0], 0.01, Pe_for(1e4, 0.01), 20)
    assert sigma[0] > sus.ALIGNED_GROWTH_RATE and not resolved[0]
    sigma, resolved = ch5_figures.spectral_sigma([0.0, 0.5], 1.0, Pe_for(5.0, 1.0), 20)
    assert resolved.all() and (sigma < sus.ALIGNED_GROWTH_RATE).all()


@pytest.mark.parametrize("eta, Pe", [(0.5, 1e6), (20.0, 1e4)])
def test_beta_for_and_Pe_for_invert_the_anisotropy_parameter(eta, Pe):
    from verification.suspension_runs import EPSILON, Pe_for, beta_for
    beta = beta_for(eta, Pe)
    assert sus.anisotropy_parameter(Pe, beta, EPSILON) == pytest.approx(eta, rel=1e-14)
    assert Pe_for(eta, beta) == pytest.approx(Pe, rel=1e-14)
