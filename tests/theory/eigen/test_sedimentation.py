"""sedimentation_modes [thesis eq. 4.69-4.70]: non-normal spectra, rejection, merging."""

import numpy as np
import pytest

from theory.eigen import sedimentation_merging_beta, sedimentation_modes
from theory.eigen.benchmark import eigenvalues_at
from theory.eigen.sedimentation import sedimentation_problem


@pytest.mark.parametrize("beta", [1e-5, 1e-3])
def test_galerkin_matches_fem(beta):
    gal = sedimentation_modes(beta, n_modes=4)
    fem = sedimentation_modes(beta, n_modes=4, method="fem", rtol=1e-6)
    assert gal.converged and fem.converged
    # fem drift 1e-6 (O(h^4)): 1e-6 relative to max(|sigma|, c+1)
    scale = np.maximum(np.abs(gal.eigenvalues), 10.2)
    assert np.all(np.abs(fem.eigenvalues - gal.eigenvalues) < 1e-6 * scale)


@pytest.mark.parametrize("beta", [1e-5, 1e-3, 1.0, 100.0])
def test_extremes_converge(beta):
    res = sedimentation_modes(beta, n_modes=4)
    assert res.converged and np.all(res.errors < 1e-8)
    assert np.all(np.diff(res.eigenvalues.real) <= 1e-9 * np.abs(res.eigenvalues).max())
    np.testing.assert_allclose(res.rigid_eigenvalues, [0.0], atol=1e-8)  # phi = 1 exact
    # ||phi|| = 1 (L2 on [0, 1])
    s = np.linspace(0, 1, 2001)
    phi = res.mode(0, s)
    assert np.trapezoid(np.abs(phi) ** 2, s) == pytest.approx(1.0, rel=1e-5)


def test_stiff_limit_rotation_mode():
    # beta -> infinity: sigma_1 ~ C / beta (near-rigid tilt mode, Jordan pair with phi = 1)
    s1 = [sedimentation_modes(b, n_modes=1).eigenvalues[0] for b in (10.0, 100.0)]
    assert s1[0] / s1[1] == pytest.approx(10.0, rel=1e-3)


def test_merging_and_condition_numbers():
    beta_m = sedimentation_merging_beta(0.01)
    assert 2e-4 < beta_m < 3e-4  # thesis sect. 4.4.2: beta ~ 2.5e-4
    above = sedimentation_modes(beta_m * 1.001, n_modes=2)
    below = sedimentation_modes(beta_m * 0.999, n_modes=2)
    assert np.all(np.abs(np.imag(above.eigenvalues)) == 0)
    assert np.imag(below.eigenvalues[0]) > 0
    # a conjugate pair to round-off (real operator)
    assert below.eigenvalues[1] == pytest.approx(np.conj(below.eigenvalues[0]), rel=1e-12)
    far = sedimentation_modes(1e-3, n_modes=2)
    # eigenvalue condition numbers blow up like |beta - beta_m|^(-1/2) at the merging
    assert above.condition.min() > 10 * far.condition[0]


def test_spurious_mode_rejection():
    problem = sedimentation_problem(1e-5)
    ref = sedimentation_modes(1e-5, n_modes=8).eigenvalues  # converged, drift < 1e-8
    raw = eigenvalues_at(problem, "galerkin", 36, 4).astype(complex)
    # at N = 36 the leading raw eigenvalues are unresolved: 6-16 % away from any true one
    assert all(np.min(np.abs(z - ref)) > 1e-2 * abs(z) for z in raw)
    res = sedimentation_modes(1e-5, n_modes=4, resolution=24, warn=False)  # N = 24 and 36
    assert res.rejected.size >= 4 and res.eigenvalues.size == 0 and not res.converged
    loose = sedimentation_modes(1e-5, n_modes=4, resolution=24, drift_tol=1e30, warn=False)
    # without the drift test the wrong eigenvalues are returned (so this test can fail)
    assert loose.rejected.size == 0 and loose.eigenvalues.size == 4
    assert all(np.min(np.abs(z - ref)) > 1e-2 * abs(z) for z in loose.eigenvalues)
    # at N = 56/84 everything passes the test and is right
    ok = sedimentation_modes(1e-5, n_modes=4, resolution=56)
    assert ok.rejected.size == 0
    np.testing.assert_allclose(ok.eigenvalues, ref[:4], rtol=1e-4)  # drift ~1e-5 at N=56


def test_validation():
    with pytest.raises(ValueError, match="beta"):
        sedimentation_modes(0.0)
    with pytest.raises(ValueError, match="epsilon"):
        sedimentation_modes(1.0, epsilon=0.0)
    with pytest.raises(ValueError, match="bracket"):
        sedimentation_merging_beta(0.01, bracket=(1e-2, 1e-1))
