"""Tests for theory.derivations.ch5: the statuses of the formulas of chapter 5 (sections
5.1-5.3.3) and appendix F, their implementations, and each erratum against an independently
computed number."""

import math

import mpmath as mp
import pytest
import sympy as sp

from theory import suspension as susp
from theory import suspension_averages as averages
from theory.derivations import ch5, registry

from .pinned import assert_pinned, assert_registers, formulas_of, result

MODULE = "theory.derivations.ch5"
FORMULAS = formulas_of(MODULE)

CONFIRMED = [
    "5.2 (text): maximum deflection L/(256 beta) at beta = 1",
    "5.17: base-state orientation distribution (zero-flux solution of 5.16)",
    "5.19: anisotropy parameter eta",
    "5.19: normalized base state",
    "5.19: normalization integral Z",
    "5.9: orientational gradient (I - pp).d/dp in spherical coordinates",
    "5.21: Fourier-space disturbance velocity (Hasimoto)",
    "5.22: Fourier-space rotation rate from Jeffery's equation",
    "5.23: orientational divergence of the rotation rate",
    "5.27: F as an orientational divergence (equal to 5.26)",
    "5.47: the flexible drift as a flux at fixed eta",
    "5.30: zero-growth-rate wavenumber k_m (isotropic)",
    "5.31: long-wave expansion of the kernel (times omega_0)",
    "5.32a: azimuthal integral of (p.k_hat)^2",
    "5.32b: azimuthal integral of (p.k_hat)^4",
    "5.32c: azimuthal integrals of odd powers (2m + 1 = 1, 3, 5, 7)",
    "5.33: long-wave relation for omega_0^2 (isotropic)",
    "5.34: zero-wavenumber growth rate omega_m (isotropic)",
    "5.35: isotropic long-wave growth rate",
    "5.36: (I - pp).z . theta_hat",
    "5.37: aligned dispersion relation, integrated over theta",
    "5.38: aligned complex frequency omega_0",
    "5.38: aligned growth rate over omega_m",
    "F.2: divergence of v = r^n w(p) in radial and orientational parts",
    "F.3: radial integrals (coefficients of p.w and div_p w)",
    "F.4: divergence theorem in orientation space",
    "5.39: divergence theorem on a generic polynomial field of degree <= 2",
    "5.41: long-wave growth rate: sigma_m(eta) and its O(k*^2) coefficient",
    "5.41 (text): O(k*^2) coefficient at eta = 0",
    "5.42: J1 in closed form",
    "5.43 (text): limits J1(0), J2(0), J1(inf), J2(inf)",
    "5.44 (text): gradient of the base state",
    "5.44: F for the base state",
    "5.45: marginal condition k^2 lambda2 / N",
    "5.46: marginal wavenumber k_m*(eta)",
]
ERRATA = [
    "5.34: omega_0^2 to O(k^2) (isotropic)",
    "5.40: long-wave expansion of the dispersion relation",
    "5.43: J2 in closed form",
]
EXPECTED = {**{i: "confirmed" for i in CONFIRMED}, **{i: "erratum" for i in ERRATA}}



@pytest.fixture(scope="module")
def results():
    return {i: result(i) for i in FORMULAS}


def test_the_module_registers_exactly_the_expected_formulas():
    assert_registers(FORMULAS, EXPECTED)


@pytest.mark.parametrize("fid", sorted(EXPECTED))
def test_status_and_implementation(fid):
    assert_pinned(fid, EXPECTED[fid])


def test_the_implementations_checked(results):
    assert sum(FORMULAS[i].implementation is not None for i in FORMULAS) == 13


def test_errata_carry_a_note_and_differ_well_beyond_the_numeric_threshold(results):
    for i in ERRATA:
        assert results[i].note
        assert results[i].difference > 1e-3, i     # a real difference, not rounding


def test_the_checks_are_fast(results):
    # measured ~10 s on the 2-core machine (shared sub-derivations are cached); the bound
    # leaves room for a slower runner
    assert sum(r.wall_s for r in results.values()) < 40


# ----------------------------------------------------------------------------------------
# independent numbers: the exact base-state dispersion relation by mpmath
# ----------------------------------------------------------------------------------------
def _eta_average(f, eta):
    """<f>_eta = int_0^1 exp(-2 eta u^2) f du / int_0^1 exp(-2 eta u^2) du (f even)."""
    weight = mp.quad(lambda u: mp.exp(-2 * eta * u * u), [0, 1])
    return mp.quad(lambda u: mp.exp(-2 * eta * u * u) * f(u), [0, 1]) / weight


def _exact_sigma(k_star, eta):
    r"""Root of (5.44) for omega_0 = i sigma omega_m, k = k* k_m, with the azimuthal
    integral done exactly, int_0^2pi cos(phi) dphi / (i Omega + a cos(phi))
    = (2 pi / a)(1 - Omega / sqrt(Omega^2 + a^2)) (checked below)."""
    def residual(s):
        def f(u):
            b2 = 15 * k_star**2 * u**2 * (1 - u**2)
            return (3 + 4 * eta * (1 - u**2)) * (1 - s / mp.sqrt(s * s + b2))
        return _eta_average(f, eta) / (3 * k_star**2) - 1
    with mp.workdps(30):
        return mp.findroot(residual, 1.2)


def test_the_azimuthal_identity_behind_the_exact_root():
    Omega, a = mp.mpf("0.7"), mp.mpf("1.9")
    direct = mp.quad(lambda f: mp.cos(f) / (1j * Omega + a * mp.cos(f)), [0, mp.pi, 2 * mp.pi])
    assert complex(direct) == pytest.approx(
        complex(2 * mp.pi / a * (1 - Omega / mp.sqrt(Omega**2 + a**2))), rel=1e-12)


def test_exact_root_tends_to_the_long_wave_limits():
    # sigma(0) = 1 isotropic (5.35) and sqrt(5 J1 / 2) (5.41); the root at k* = 1e-3
    # differs from them by O(k*^2) ~ 1e-6
    assert float(_exact_sigma(1e-3, 0)) == pytest.approx(1.0, abs=1e-5)
    assert float(_exact_sigma(1e-3, 0.7)) == pytest.approx(
        math.sqrt(2.5 * averages.J1(0.7)), abs=1e-5)


def test_erratum_534_the_k2_term_of_omega0_squared_has_no_factor_N():
    # omega_0^2 = -N lambda2/5 + c2 k^2 gives sigma^2 = 1 - 5 c2 k^2/(N lambda2), with
    # k^2 = k*^2 3 N / lambda2; compare with the exact root at k* = 0.01 (O(k*^4) = 1e-8)
    N_value, lam2, k_star = sp.Integer(3), sp.Integer(7), sp.Rational(1, 100)
    k_value = k_star * sp.sqrt(3 * N_value / lam2)
    exact = 1 - _exact_sigma(float(k_star), 0) ** 2
    subs = {ch5.N: N_value, ch5.lambda2: lam2, ch5.k: k_value}

    def one_minus_sigma_squared(omega0_squared):
        return float(1 + omega0_squared.subs(subs) / (N_value * lam2 / 5))

    derived = one_minus_sigma_squared(ch5.isotropic_omega0_squared())
    printed = one_minus_sigma_squared(FORMULAS["5.34: omega_0^2 to O(k^2) (isotropic)"].printed())
    assert derived == pytest.approx(float(exact), rel=1e-3)
    assert derived == pytest.approx(15 / 7 * float(k_star) ** 2, rel=1e-12)
    assert printed == pytest.approx(3 * derived, rel=1e-12)   # the stray N = 3


def test_erratum_540_leading_term_against_the_exact_root():
    # k -> 0: omega_0^2 / (N lambda2) = -sigma^2 omega_m^2/(N lambda2) = -sigma^2/5
    eta_value = sp.Rational(7, 10)
    exact = -_exact_sigma(1e-3, 0.7) ** 2 / 5
    sample = {ch5.eta: eta_value, ch5.k: 0, ch5.omega0: 1, ch5.lambda2: 1}
    derived = ch5.long_wave_relation().subs(sample)
    printed = FORMULAS["5.40: long-wave expansion of the dispersion relation"].printed()
    printed = printed.subs(sample)
    assert float(derived) == pytest.approx(float(exact), abs=1e-6)
    assert float(derived) == pytest.approx(-averages.J1(0.7) / 2, rel=1e-12)
    assert abs(float(printed) - float(exact)) > 1e-2
    # at eta = 0 the printed bracket gives omega_0^2 = -4 N lambda2 / 15 (sigma_m = sqrt(4/3))
    pk, pz = ch5.p_vec.dot(ch5.x_hat), sp.cos(ch5.theta)
    isotropic_printed = -ch5.sphere_integral(pk**2 * (1 - pz**2)) / (4 * sp.pi)
    assert isotropic_printed == -sp.Rational(4, 15)


def test_erratum_543_J2_against_mpmath_quadrature():
    for eta in (sp.Rational(7, 10), sp.Integer(5)):
        with mp.workdps(40):
            exact = _eta_average(lambda u: u**2 * (1 - u**2) ** 2 * (1 - 2 * u**2),
                                 mp.mpf(eta.p) / eta.q)
            exact = sp.Float(mp.nstr(exact, 35), 35)
        derived = sp.N(ch5.J2_closed_form().subs(ch5.eta, eta), 35)
        printed = sp.N(FORMULAS["5.43: J2 in closed form"].printed().subs(ch5.eta, eta), 35)
        assert abs(derived - exact) < 1e-28 * abs(exact)
        assert averages.J2_closed_form(float(eta)) == pytest.approx(float(exact), rel=1e-12)
        assert abs(printed - exact) > 0.1


# ----------------------------------------------------------------------------------------
# the machinery of the derivations
# ----------------------------------------------------------------------------------------
def test_moment_recurrence_matches_differentiation_under_the_integral():
    for j in range(1, 5):
        recurrence = ch5.closed_form(ch5.moment_ratio(j))
        direct = ch5.gaussian_moment(j) / ch5.gaussian_moment(0)
        for eta in (sp.Rational(7, 10), sp.Integer(4)):
            diff = sp.N((recurrence - direct).subs(ch5.eta, eta), 30)
            assert abs(diff) < 1e-25


def test_integration_by_parts_behind_the_9_over_2():
    # <u^4 (1-u^2)^2 (3 + 4 eta (1-u^2))> = 3 J2 and K1 = J1, exactly in E = e^-2eta / Z
    u, eta = ch5.u, ch5.eta
    w = 3 + 4 * eta * (1 - u**2)
    lhs = ch5.eta_average(u**4 * (1 - u**2) ** 2 * w)
    assert sp.expand(lhs - 3 * ch5.printed_function("J2")) == 0
    assert sp.expand(ch5.printed_function("K1") - ch5.printed_function("J1")) == 0


def test_orientational_divergence_counts_the_normal_part():
    assert sp.simplify(ch5.div_p(ch5.p_vec)) == 2
    tangential = ch5.projector * sp.Matrix([ch5.p_vec[1] ** 2, 1, ch5.p_vec[0]])
    assert ch5.sphere_integral(sp.expand(ch5.div_p(tangential))) == 0


def test_delta_reduction_follows_5_68_and_5_69():
    theta = ch5.theta
    h = sp.cos(theta) ** 3 + sp.sin(theta) + theta**2
    c0, c1, c2 = ch5.reduce_delta(h * ch5.delta_theta(2))
    at = {theta: sp.pi / 2}
    assert sp.simplify(c0 - h.diff(theta, 2).subs(at)) == 0
    assert sp.simplify(c1 + 2 * h.diff(theta).subs(at)) == 0
    assert sp.simplify(c2 - h.subs(at)) == 0
    with pytest.raises(ValueError, match="not a distribution"):
        ch5.reduce_delta(h)                                # no delta at all


def test_material_samples_agree_with_theory_coefficients():
    sample = ch5.material("1/30", 3)
    co = susp.coefficients(1 / 30)
    omega_m, k_m = susp.isotropic_scales(1 / 30, 3.0)
    for name, value in (("lambda1", co.lambda1), ("lambda2", co.lambda2),
                        ("lambda3", co.lambda3), ("A", co.A), ("omega_m", omega_m),
                        ("k_m", k_m)):
        assert float(sample[name]) == pytest.approx(value, rel=1e-14), name


def test_the_printed_0004_is_one_256th():
    assert ch5.maximum_deflection() == sp.Rational(1, 256)
    # the check fails for a decimal the value does not round to
    assert not registry.compare(ch5.maximum_deflection(), "0.005", [{}]).equal
