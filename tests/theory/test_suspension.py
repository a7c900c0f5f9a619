"""Tests for theory.suspension: the parameters and the base state of fiber suspensions
[thesis 5.1-5.2, eq. 5.17-5.19]."""

import math

import mpmath as mp
import numpy as np
import pytest

from theory import suspension as sus

mp.mp.dps = 30


# ----------------------------------------------------------------------------------------
# parameters and base state
# ----------------------------------------------------------------------------------------
def test_coefficients_and_scales():
    c = -2 * mp.log(mp.mpf("0.01"))
    k = sus.coefficients(0.01)
    assert k.lambda1 == pytest.approx(float(c + 1), rel=1e-15)
    assert k.lambda2 == pytest.approx(float(c - 3), rel=1e-15)
    assert k.lambda3 == pytest.approx(float(12 * (c - 1)), rel=1e-15)
    assert k.A == pytest.approx(float(3 * (c - mp.mpf(7) / 2) / 80), rel=1e-14)
    omega_m, k_m = sus.isotropic_scales(0.01, 2.0)
    assert omega_m == pytest.approx(float(mp.sqrt(2 * (c - 3) / 5)), rel=1e-15)
    assert k_m == pytest.approx(float(mp.sqrt(6 / (c - 3))), rel=1e-15)
    eta = sus.anisotropy_parameter(1e6, 10.0, 0.01)
    assert eta == pytest.approx(float(3 * (c - 3.5) / 80 * 1e6 / (4 * 12 * (c - 1) * 10)),
                                rel=1e-14)


@pytest.mark.parametrize("eta", [0.0, 1e-300, 1e-12, 1e-3, 1.0, 100.0, 1e6])
def test_base_state_is_normalized_on_the_sphere(eta):
    z = sus.base_state_normalization(eta)
    ref = mp.quad(lambda u: mp.exp(-2 * mp.mpf(eta) * u * u),
                  [-1, 0, 1] if eta < 10 else [-1, -10 / mp.sqrt(eta), 0,
                                               10 / mp.sqrt(eta), 1])
    assert z == pytest.approx(float(ref), rel=1e-15)
    theta = np.array([0.0, 0.3, math.pi / 2, 2.0])
    expected = [float(mp.exp(-2 * mp.mpf(eta) * mp.cos(t) ** 2) / (2 * mp.pi * ref))
                for t in theta]
    # exp(-x) has condition number x: the tolerance grows with the exponent 2 eta cos^2
    cond = 1 + 2 * eta * np.cos(theta) ** 2
    assert np.all(np.abs(sus.base_state(theta, eta) - expected) <= 4e-16 * cond * expected)


def test_base_state_limits():
    assert sus.base_state(1.0, 0.0) == pytest.approx(1 / (4 * math.pi), rel=1e-15)
    # eta -> infinity: a delta at theta = pi/2 of mass 1/2pi
    for eta in (1e2, 1e4, 1e6):
        assert sus.base_state(math.pi / 2, eta) * 2 * math.pi * math.sqrt(math.pi / (2 * eta)) \
            == pytest.approx(1.0, rel=1e-12)


# ----------------------------------------------------------------------------------------
# validation
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("call, name", [
    (lambda: sus.base_state(np.nan, 1.0), "theta"),
    (lambda: sus.anisotropy_parameter(0.0, 1.0), "Pe"),
    (lambda: sus.anisotropy_parameter(1.0, -1.0), "beta"),
    (lambda: sus.isotropic_scales(0.01, 0.0), "N"),
    (lambda: sus.isotropic_scales(0.01, 1e301), "N"), (lambda: sus.coefficients(0.3), "epsilon"),
])
def test_invalid_inputs_name_the_parameter(call, name):
    with pytest.raises(ValueError, match=rf"^{name} = "):
        call()


@pytest.mark.parametrize("call, name", [
    (lambda: sus.base_state(0.3, 1j), "eta"),
    (lambda: sus.anisotropy_parameter("1e6", 10.0), "Pe"),
    (lambda: sus.isotropic_scales(0.01, [1.0, 2.0]), "N"),
    (lambda: sus.coefficients([0.01]), "epsilon"), (lambda: sus.coefficients("0.01"), "epsilon"),
])
def test_non_numbers_name_the_parameter(call, name):
    # A TypeError (or ValueError) that names the parameter, not numpy's own message.
    with pytest.raises((TypeError, ValueError), match=rf"^{name} = "):
        call()


# ----------------------------------------------------------------------------------------
# extremes
# ----------------------------------------------------------------------------------------
def test_base_state_at_huge_eta():
    # Z = sqrt(pi/(2 eta)) erf(sqrt(2 eta)) at eta = 1e300 (mpmath, rtol 1e-15). At the float
    # pi/2, cos^2 = 3.7e-33: e^{-2 eta cos^2} is 0 to double precision for eta = 1e300 and
    # e^{-0.0075} for eta = 1e30 (mpmath with the same float angle, rtol 1e-15).
    with mp.workdps(30):
        Z = mp.sqrt(mp.pi / (2 * mp.mpf(1e300)))
        eta, u = mp.mpf(1e30), mp.cos(mp.mpf(math.pi / 2))
        psi = mp.exp(-2 * eta * u**2) / (2 * mp.pi * mp.sqrt(mp.pi / (2 * eta)))
    assert sus.base_state_normalization(1e300) == pytest.approx(float(Z), rel=1e-15)
    assert sus.base_state(math.pi / 2, 1e300) == 0.0 and sus.base_state(0.0, 1e300) == 0.0
    assert sus.base_state(math.pi / 2, 1e30) == pytest.approx(float(psi), rel=1e-15)


def test_isotropic_scales_at_the_bounds_of_N():
    # omega_m = sqrt(N lambda2 / 5), k_m = sqrt(3 N / lambda2) without overflow of 3 N
    # (mpmath, rtol 1e-15), up to N_MAX.
    c = sus.coefficients()
    for N in (1e-300, 1.0, sus.N_MAX):
        omega_m, k_m = sus.isotropic_scales(0.01, N)
        with mp.workdps(30):
            assert omega_m == pytest.approx(float(mp.sqrt(mp.mpf(N) * c.lambda2 / 5)), rel=1e-15)
            assert k_m == pytest.approx(float(mp.sqrt(3 * mp.mpf(N) / c.lambda2)), rel=1e-15)
