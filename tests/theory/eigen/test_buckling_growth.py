"""The linear growth-rate problem of eq. 2.45 and its slope at the first threshold."""

import numpy as np
import pytest

from theory.eigen import (
    buckling_thresholds,
    compression_growth_problem,
    solve,
    threshold_growth_coefficient,
)
from theory.stretch_coil import landau_constants


def test_growth_rate_vanishes_at_the_threshold_and_rigid_modes_are_separate():
    # eq. 2.46 is the marginal curve of eq. 2.45: sigma_1(mu_cr) = 0 to the eigen
    # tolerance (scale: the problem's own 1e4 scale, so 1e-12 * 1e4 absolute).
    mu_cr = buckling_thresholds(0.01, 1)[0]
    r = solve(compression_growth_problem(mu_cr), 2, rtol=1e-12)
    assert abs(r.eigenvalues[0]) < 1e-6
    np.testing.assert_allclose(np.sort(r.rigid_eigenvalues.real), [mu_cr, 2 * mu_cr],
                               rtol=1e-10)


def test_threshold_slope_is_not_the_projected_gamma():
    # Reference: an independent central difference at a 10x larger step (O(h^2) error
    # ~1e-8); the thesis's gamma (eq. 2.48) is the projection <phi, L phi>, which differs
    # because L is not self-adjoint (recorded in the errata): 3.4522 vs 2.2083.
    slope = threshold_growth_coefficient(0.01)
    assert slope == pytest.approx(threshold_growth_coefficient(0.01, 1e-3), rel=1e-6)
    gamma = landau_constants(0.01, 10.0).gamma
    assert slope / gamma == pytest.approx(1.5633, abs=1e-3)


def test_growth_problem_validates_mu_bar():
    with pytest.raises(ValueError, match="mu_bar"):
        compression_growth_problem(-1.0)
