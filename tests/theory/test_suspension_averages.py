"""Tests for theory.suspension_averages: the orientation averages J, K, L over the base
state, their small- and large-eta forms and closed forms [thesis eq. 5.42-5.43, 5.45,
5.59-5.60, 5.63-5.64]."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from theory import suspension_averages as averages

mp.mp.dps = 30
NAMES = ("J1", "J2", "K1", "K2", "L1", "L2", "S2")
#: A log grid of eta over the whole range the issue asks for, plus eta = 0.
ETA_GRID = np.concatenate([[0.0], np.logspace(-12, 6, 19)])

# The defining integrands as printed [thesis eq. 5.42, 5.43, 5.59, 5.60, 5.63, 5.64, 5.45].
U, ETA = sp.symbols("u eta")
S2 = 1 - U**2
PRINTED_INTEGRANDS = {
    "J1": S2 * (1 - 2 * U**2),
    "J2": U**2 * S2**2 * (1 - 2 * U**2),
    "K1": U**2 * S2 * (4 * ETA * S2 + 3),
    "K2": U**2 * S2**2 * (4 * ETA * S2 + 3),
    "L1": (-(24 * ETA + 12) * U**2 * S2 + (4 * ETA + 3) * (1 + U**2)
           - 4 * ETA * (U**2 + U**4) + 32 * ETA * S2 * U**4),
    "L2": (-(156 * ETA + 90) * U**4 * S2**2
           + 10 * (4 * ETA + 3) * (U**4 * S2 + sp.Rational(3, 4) * U**2 * S2**2)
           - 40 * ETA * (S2 * U**6 + sp.Rational(3, 4) * S2**2 * U**4)
           + 192 * ETA * S2**2 * U**6),
    "S2": S2,
}


def mp_average(expr, eta):
    """<expr>_eta at 30 digits for a polynomial expr in u^2 (and eta): from the exact moments
    int_0^1 e^{-2 eta u^2} u^{2j} du = gamma(j + 1/2, 2 eta) / (2 (2 eta)^{j + 1/2}) (lower
    incomplete gamma function, mpmath), valid at every eta (1/(2j + 1) at eta = 0)."""
    eta = mp.mpf(eta)
    poly = sp.Poly(sp.expand(expr), U)

    def moment(j):
        if eta == 0:
            return mp.mpf(1) / (2 * j + 1)
        return mp.gammainc(j + mp.mpf(1) / 2, 0, 2 * eta) / (2 * (2 * eta) ** (j + mp.mpf(1) / 2))

    total = mp.mpf(0)
    for (power,), coefficient in poly.terms():
        c = sp.lambdify(ETA, coefficient, "mpmath")(eta)
        total += c * moment(power // 2)
    return total / moment(0)


# ----------------------------------------------------------------------------------------
# J, K, L
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", NAMES)
def test_polynomials_are_the_printed_integrands(name):
    coefs = averages.ORIENTATION_POLYNOMIALS[name]
    built = sum((sp.nsimplify(a) + sp.nsimplify(b) * ETA) * U ** (2 * j)
                for j, (a, b) in enumerate(coefs))
    assert sp.expand(built - PRINTED_INTEGRANDS[name]) == 0


@pytest.mark.parametrize("name", NAMES)
def test_orientation_functions_match_mpmath_over_the_eta_range(name):
    got = averages.orientation_function(name, ETA_GRID)
    ref = np.array([float(mp_average(PRINTED_INTEGRANDS[name], e)) for e in ETA_GRID])
    np.testing.assert_allclose(got, ref, rtol=2e-14, atol=0)


def test_exact_limits():
    assert averages.J1(0.0) == pytest.approx(2 / 5, rel=1e-15)
    assert averages.J2(0.0) == pytest.approx(8 / 315, rel=1e-14)
    assert averages.L1(0.0) == pytest.approx(12 / 5, rel=1e-15)
    assert averages.J1(1e6) == pytest.approx(1.0, abs=1e-6)
    assert averages.J2(1e6) * 4e6 == pytest.approx(1.0, rel=1e-5)
    assert averages.L1(1e6) / averages.J1(1e6) / 4e6 == pytest.approx(1.0, rel=1e-5)
    assert averages.L2(1e6) == pytest.approx(7.5, rel=1e-4)


def test_average_of_cos2_tends_to_zero():
    # eta -> infinity: <cos^2 theta> = 1/(4 eta) -> 0, the base state concentrates at
    # theta = pi/2 (the full-line Gaussian moment; exponentially small error)
    for eta in (1e2, 1e4, 1e6):
        assert averages.orientation_average(lambda u: u * u, eta) == pytest.approx(
            1 / (4 * eta), rel=1e-12)


def test_K1_equals_J1_by_integration_by_parts():
    np.testing.assert_allclose(averages.K1(ETA_GRID), averages.J1(ETA_GRID), rtol=1e-14, atol=0)


@pytest.mark.parametrize("name", NAMES)
def test_series_and_asymptotic_forms(name):
    small = np.array([0.0, 1e-8, 1e-3, 0.1])
    np.testing.assert_allclose(averages.small_eta_form(name, small),
                               averages.orientation_function(name, small), rtol=1e-13, atol=0)
    large = np.array([30.0, 1e3, 1e6])
    np.testing.assert_allclose(averages.large_eta_form(name, large),
                               averages.orientation_function(name, large), rtol=1e-13, atol=0)


def test_closed_forms_derived_and_printed():
    eta = np.logspace(-0.5, 3, 8)
    np.testing.assert_allclose(averages.J1_closed_form(eta), averages.J1(eta), rtol=1e-12)
    np.testing.assert_allclose(averages.J2_closed_form(eta), averages.J2(eta), rtol=1e-11)

    # As printed, eq. 5.43 ends with /(128 eta^2): wrong by a factor eta^2 (erratum).
    def j2_printed(e):
        ex = math.exp(-2 * e) / math.erf(math.sqrt(2 * e))
        return ((8 * e**2 - 10 * e + 105) / (32 * math.sqrt(2 * math.pi * e**7)) * ex
                + (32 * e**3 - 96 * e**2 + 150 * e - 105) / (128 * e**2))

    assert abs(j2_printed(10.0) - averages.J2(10.0)) > 10 * averages.J2(10.0)


def test_closed_forms_reject_eta_zero():
    with pytest.raises(ValueError, match="eta"):
        averages.J1_closed_form(0.0)


# ----------------------------------------------------------------------------------------
# validation
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("call, name", [
    (lambda: averages.J1(-1.0), "eta"), (lambda: averages.J1(np.nan), "eta"),
    (lambda: averages.J2(np.inf), "eta"), (lambda: averages.J1(1e301), "eta"),
    (lambda: averages.orientation_function("J3", 1.0), "name"),
    (lambda: averages.small_eta_form("J1", 5.0), "eta"),
    (lambda: averages.large_eta_form("J1", 0.0), "eta"),
    (lambda: averages.J1_closed_form(0.0), "eta"),
])
def test_invalid_inputs_name_the_parameter(call, name):
    with pytest.raises(ValueError, match=rf"^{name} = "):
        call()


def test_error_message_names_the_parameter_value_and_range():
    with pytest.raises(ValueError, match=r"eta = -1.0 is outside the valid range \[0, 1e\+300\]"):
        averages.J1(-1.0)


@pytest.mark.parametrize("call, name", [
    (lambda: averages.J1("1"), "eta"), (lambda: averages.J2(1 + 1j), "eta"),
    (lambda: averages.orientation_function({}, 1.0), "name"),
    (lambda: averages.orientation_function(["J1"], 1.0), "name"),
    (lambda: averages.orientation_average("u*u", 1.0), "f"),
])
def test_non_numbers_name_the_parameter(call, name):
    # A TypeError (or ValueError) that names the parameter, not numpy's own message.
    with pytest.raises((TypeError, ValueError), match=rf"^{name} = "):
        call()


# ----------------------------------------------------------------------------------------
# extremes: the closed forms, the series
# ----------------------------------------------------------------------------------------
def mp_closed_form(name, eta):
    """The closed form (5.42) / corrected (5.43) in mpmath, with 40 digits beyond the
    ~4 |log10 eta| that its cancellation costs at small eta."""
    eta = mp.mpf(eta)
    with mp.workdps(40 + int(4 * max(0, -mp.log10(eta)))):
        E = mp.exp(-2 * eta) / mp.erf(mp.sqrt(2 * eta))
        if name == "J1":
            return (2 * eta - 3) / (2 * mp.sqrt(2 * mp.pi * eta**3)) * E + (
                8 * eta**2 - 6 * eta + 3) / (8 * eta**2)
        return (8 * eta**2 - 10 * eta + 105) / (32 * mp.sqrt(2 * mp.pi * eta**7)) * E + (
            32 * eta**3 - 96 * eta**2 + 150 * eta - 105) / (128 * eta**4)


@pytest.mark.parametrize("name", ["J1", "J2"])
def test_closed_forms_over_600_decades_against_mpmath(name):
    # Regression: J1_closed_form(1e155) was nan (should be 1), J2_closed_form(1e80) was 0
    # (should be 2.5e-81), and both were nan at tiny eta (cancellation). Against mpmath at
    # 30 digits over 1e-300..1e300 and around the switch to the series at eta = 2:
    # rtol 2e-15 (a few roundings; neither branch cancels).
    eta = np.concatenate([np.logspace(-300, 300, 61), [0.5, 1.999999, 2.0, 2.000001, 5.0]])
    got = getattr(averages, f"{name}_closed_form")(eta)
    ref = np.array([float(mp_closed_form(name, e)) for e in eta])
    np.testing.assert_allclose(got, ref, rtol=2e-15, atol=0)
    assert averages.J1_closed_form(1e155) == 1.0
    assert averages.J2_closed_form(1e80) == pytest.approx(2.5e-81, rel=1e-15)


@pytest.mark.parametrize("name", NAMES)
def test_small_eta_series_against_mpmath(name):
    # The positive series (no cancellation) with its default 30 terms, against the
    # defining ratio of integrals by mpmath at 30 digits on [0, 2]: rtol 1e-14.
    eta = np.array([0.0, 1e-300, 1e-6, 0.5, 1.0, 1.5, 2.0])
    ref = [float(mp_average(PRINTED_INTEGRANDS[name], e)) for e in eta]
    np.testing.assert_allclose(averages.small_eta_form(name, eta), ref, rtol=1e-14, atol=0)


@pytest.mark.parametrize("terms", [0, 201, 2.5, True, "30", None, [30]])
def test_small_eta_terms_is_validated(terms):
    # Regression: terms = 0 gave nan, 2.5 and True were accepted, 200 overflowed.
    with pytest.raises((TypeError, ValueError), match=r"^terms = .*1\.\.200"):
        averages.small_eta_form("J1", 0.5, terms=terms)
    assert np.isfinite(averages.small_eta_form("J1", 2.0, terms=200))
    assert averages.small_eta_form("J1", 0.0, terms=1) == pytest.approx(0.4, rel=1e-15)


def test_small_eta_range_message_is_consistent():
    # Regression: the message said "[0, 2)" and "eta <= 2" at once; 2 itself is valid.
    with pytest.raises(ValueError, match=r"eta = 2\.5 is outside the valid range \[0, 2\]: "
                                         r".*eta <= 2"):
        averages.small_eta_form("J1", 2.5)
    assert np.isfinite(averages.small_eta_form("J1", 2.0))


@pytest.mark.parametrize("name", NAMES)
def test_large_eta_form_at_the_extremes(name):
    # At eta = 1e300 the form equals the defining average (rtol 1e-14); at tiny eta the
    # polynomial in 1/eta exceeds the float range: +-inf (its exact rounding), never nan.
    np.testing.assert_allclose(averages.large_eta_form(name, 1e300),
                               averages.orientation_function(name, 1e300), rtol=1e-14)
    for eta in (1e-300, 5e-324):
        value = averages.large_eta_form(name, eta)
        assert not np.isnan(value)
    assert averages.large_eta_form("L1", 1e300) == pytest.approx(4e300, rel=1e-15)   # L1 ~ 4 eta
