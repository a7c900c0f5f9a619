"""Tests for theory.derivations.ch5_direct_effects: the statuses of the formulas of chapter 5,
sections 5.3.4-5.3.5 (direct effects of flexibility and Brownian motion, the aligned state),
their implementations, and each erratum against an independently computed number."""

import numpy as np
import pytest
import sympy as sp

from theory import sphere
from theory import suspension as susp
from theory import suspension_averages as averages
from theory import suspension_dispersion as dispersion
from theory.derivations import ch5, ch5_direct_effects

from .pinned import assert_pinned, assert_registers, formulas_of, result

MODULE = "theory.derivations.ch5_direct_effects"
FORMULAS = formulas_of(MODULE)

CONFIRMED = [
    "5.58: G part of the numerator of omega_1 to O(k^2)",
    "5.62: H part of the numerator of omega_1 to O(k^2)",
    "5.66: maximum growth rate to O(1/Pe)",
    "5.67: maximum growth rate to O(1/beta)",
    "5.67 (text): L1/J1 asymptotes to 4 eta",
    "5.68: h(theta) delta' = -h'(pi/2) delta + h(pi/2) delta'",
    "5.69: h(theta) delta'' in canonical form",
    "5.70: F for the aligned base state (coefficients of delta, delta')",
    "5.72: reduced equation (coefficients of delta, delta', delta'')",
    "5.73: exact aligned dispersion relation (horizontal wave)",
    "5.74: exact aligned growth rate",
    "5.74 (text): O(1/beta) correction, from 5.74 and from 5.67 as eta -> infinity",
    "5.75: exact aligned dispersion relation (oblique wave)",
]
ERRATA = [
    "5.56: denominator of omega_1 to O(k^2)",
    "5.65: first-order correction omega_1 to O(k^2)",
]
EXPECTED = {**{i: "confirmed" for i in CONFIRMED}, **{i: "erratum" for i in ERRATA}}

EPSILON, N_VOLUME = 0.01, 1.0


@pytest.fixture(scope="module")
def results():
    return {i: result(i) for i in FORMULAS}


def test_the_module_registers_exactly_the_expected_formulas():
    assert_registers(FORMULAS, EXPECTED)


@pytest.mark.parametrize("fid", sorted(EXPECTED))
def test_status_and_implementation(fid):
    assert_pinned(fid, EXPECTED[fid])


def test_the_implementations_checked(results):
    assert sum(FORMULAS[i].implementation is not None for i in FORMULAS) == 6


def test_errata_carry_a_note_and_differ_well_beyond_the_numeric_threshold(results):
    for i in ERRATA:
        assert results[i].note
        assert results[i].difference > 1e-3, i     # a real difference, not rounding


def test_the_checks_are_fast(results):
    # measured ~8 s on the 2-core machine (shared sub-derivations are cached); the bound
    # leaves room for a slower runner
    assert sum(r.wall_s for r in results.values()) < 40


# ----------------------------------------------------------------------------------------
# errata against independent numbers
# ----------------------------------------------------------------------------------------
def _grid(n_u=96, n_phi=48):
    """Gauss-Legendre in u times the trapezoid in phi (exact for the smooth periodic part)."""
    x, w = np.polynomial.legendre.leggauss(n_u)
    phi = 2 * np.pi * np.arange(n_phi) / n_phi
    return x[:, None], phi[None, :], w[:, None] * (2 * np.pi / n_phi)


def test_erratum_556_the_k2_coefficient_is_9_over_2_J2():
    # int F / D^2 dp by 2D quadrature at small k, omega_0 = 2i, lambda2 = N = 1, eta = 0.7;
    # (-omega_0^3/(N lambda2)) int F/D^2 = J1 + c (lambda2 k/omega_0)^2 J2 + O(k^4)
    eta, omega0, lam2, k = 0.7, 2j, 1.0, 0.05
    u, phi, w = _grid()
    s = np.sqrt(1 - u * u)
    x = s * np.cos(phi)
    Z = float(susp.base_state_normalization(eta))
    Psi = np.exp(-2 * eta * u * u) / (2 * np.pi * Z)
    F_over_N = Psi * x * u * (3 + 4 * eta * s * s) / k            # (5.44), N = 1
    D = omega0 + lam2 * k * x * u
    integral = np.sum(w * F_over_N / D**2)
    a2 = (lam2 * k / omega0) ** 2
    c = ((-omega0**3 / lam2) * integral - averages.J1(eta)) / (a2 * averages.J2(eta))
    assert c.real == pytest.approx(4.5, rel=1e-3)       # O(a^2) = 6e-4 relative
    assert abs(c.real - 3 / 8) > 4


def test_erratum_565_against_the_spectral_solution():
    # Pe (sigma - sigma_0) -> Im(omega_1)/omega_m for Pe -> inf at fixed eta (5.49): its
    # k*^2 coefficient from the spherical-harmonic solution of (5.25) (theory.sphere) and
    # the exact base-state root (theory.suspension.growth_rate), at k* = 0.1
    eta, Pe, k_star = 0.7, 1e6, 0.1
    co = susp.coefficients(EPSILON)
    omega_m, k_m = susp.isotropic_scales(EPSILON, N_VOLUME)
    beta = co.A * Pe / (4 * co.lambda3 * eta)

    def direct_effect(ks):
        return Pe * (sphere.growth_rate(ks, beta, Pe, EPSILON, N_VOLUME, M=20)
                     - dispersion.growth_rate(ks, eta))

    measured = (direct_effect(k_star) - direct_effect(0.0)) / k_star**2
    sample = ch5.material(EPSILON, N_VOLUME, eta=sp.Rational(7, 10))

    def k2_coefficient(expr):
        expr = expr.subs({s: sample[s.name] for s in expr.free_symbols if s.name in sample})
        return float(sp.im(sp.expand(expr).coeff(ch5.k, 2))) * k_m**2 / omega_m

    derived = k2_coefficient(ch5_direct_effects.omega_1())
    printed = k2_coefficient(FORMULAS["5.65: first-order correction omega_1 to O(k^2)"].printed())
    # O(k*^4) and O(1/Pe) make the measured value ~1.5% lower than the k* -> 0 limit
    assert measured == pytest.approx(derived, rel=0.05)
    assert abs(measured - printed) > 0.5 * abs(derived)
