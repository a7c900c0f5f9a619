"""Tests for theory.derivations.ch4_buckling: buckling of a sedimenting filament [thesis 4.4].

Every formula's status is pinned; every implementation in theory/ must match its derivation;
every erratum is checked against an independent number (mpmath quadrature at 30 digits,
with derivatives by mpmath's numerical differentiation), which the derivation matches and
the printed form misses.
"""

import mpmath as mp
import pytest

from theory import sedimentation_buckling as sb
from theory.derivations import ch4_buckling

from .pinned import assert_pinned, assert_registers, derived_value, formulas_of, printed_value

MODULE = "theory.derivations.ch4_buckling"
FORMULAS = formulas_of(MODULE)

C, E = "confirmed", "erratum"
EXPECTED = {
    "4.47: base-state speed U": C,
    "4.47: base state T_s - F_g (text after 4.48)": C,
    "4.49: base-state tension T_0": C,
    "4.52: vertical balance at O(varepsilon), y . (Lambda + K)[f]": E,
    "4.52: tension perturbation T_1 (text after 4.52)": C,
    "4.53: perturbation dynamics u_t": C,
    "4.58: tension coupling a_kk (diagonal, trailing half)": C,
    "4.58: tension coupling a_km, m != k (trailing half)": C,
    "4.59: bending coupling, B = 1: (b_kk, b_km for m != k)": C,
    "4.60: bending coupling b_kk, B = r^4 (diagonal, trailing half)": E,
    "4.61: bending coupling C(k, m) = -b_km, B = r^4 (trailing half)": C,
    "4.62: Fourier evolution equation uhat_k'(t)": C,
    "4.64: growth rate sigma(k), trailing half, B = 1 (full)": C,
    "4.64: growth rate sigma(k), trailing half, B = 1 (approximate)": C,
    "4.64: wave speed on the trailing half, B = 1 (text after 4.65)": C,
    "4.65: growth rate sigma(k), trailing half, B = r^4 (full)": E,
    "4.65: growth rate sigma(k), trailing half, B = r^4 (approximate)": E,
    "4.66: growth rate sigma(k), leading half, B = 1 (approximate)": C,
    "4.67: growth rate sigma(k), leading half, B = r^4 (approximate)": E,
    "4.67: critical wavenumber k* (text after 4.67)": C,
    "4.67: most unstable wavenumber k_m (text after 4.67)": C,
    "4.67: critical beta* for k* = 1/2 (text after 4.67)": C,
    "4.67: critical beta*, decimal": C,

}


# ----------------------------------------------------------------------------------------
# statuses and implementations
# ----------------------------------------------------------------------------------------
def test_every_formula_is_pinned():
    assert_registers(FORMULAS, EXPECTED)


@pytest.mark.parametrize("fid", list(EXPECTED))
def test_status_and_implementation(fid):
    assert_pinned(fid, EXPECTED[fid])


# ----------------------------------------------------------------------------------------
# errata: the corrected value against an independent number
# ----------------------------------------------------------------------------------------
def _quad_S(g, s):
    """S[g](s) by mpmath quadrature, split at the weak singularity s' = s."""
    return mp.quad(lambda x: (g(x) - g(s)) / abs(x - s), [0, s, 1])


def _coupling_quadrature(operator, k, m, half):
    """2 int_half operator[e^{4 pi i m s}] e^{-4 pi i k s} ds by mpmath quadrature, the
    derivatives of the flux by numerical differentiation (mp.diff)."""
    q_m, q_k = 4 * mp.pi * m, 4 * mp.pi * k
    u = lambda x: mp.exp(1j * q_m * x)  # noqa: E731
    if operator == "tension":
        T0 = lambda x: x * (1 - x) * (1 - 2 * x)  # noqa: E731  [thesis eq. 4.49]
        flux = lambda x: T0(x) * 1j * q_m * u(x)  # noqa: E731  T0 u_s
        order = 1
    else:
        B = lambda x: 16 * x**2 * (1 - x) ** 2  # noqa: E731
        flux = lambda x: B(x) * (1j * q_m) ** 2 * u(x)  # noqa: E731  B u_ss
        order = 2
    a, b = (0, mp.mpf(1) / 2) if half == "trailing" else (mp.mpf(1) / 2, 1)
    return 2 * mp.quad(lambda x: mp.diff(flux, x, order) * mp.exp(-1j * q_k * x), [a, b])


def test_erratum_4_60_bending_diagonal():
    fid = "4.60: bending coupling b_kk, B = r^4 (diagonal, trailing half)"
    with mp.workdps(30):
        ref = _coupling_quadrature("bending", 1, 1, "trailing")
    # numerical differentiation at 30 digits leaves ~1e-20: rel 1e-15
    assert abs(derived_value(fid, {"k": "1"}) - ref) < 1e-15 * abs(ref)
    assert abs(sb.bending_coupling(1, 1, "trailing", "uniform-material") - complex(ref)) \
        < 1e-12 * abs(complex(ref))
    printed = printed_value(fid, {"k": "1"})
    # the transcription agrees with theory.sedimentation_buckling's own transcription of (4.60)
    assert abs(sb.bending_coupling_printed(1, 1) - complex(printed)) < 1e-12 * abs(printed)
    assert abs(printed.real - ref.real) < 1e-15 * abs(ref)      # the real part is right
    assert abs(printed.imag - ref.imag) > 7000                  # -50.3 vs -7937.6


def test_off_diagonal_couplings_against_quadrature():
    # the confirmed (4.58), (4.61) against the same independent quadrature
    with mp.workdps(30):
        a_ref = _coupling_quadrature("tension", 2, 5, "trailing")
        b_ref = _coupling_quadrature("bending", 2, 5, "trailing")
    a = derived_value("4.58: tension coupling a_km, m != k (trailing half)", {"k": 2, "m": 5})
    C = derived_value("4.61: bending coupling C(k, m) = -b_km, B = r^4 (trailing half)",
                      {"k": 2, "m": 5})
    assert abs(a - a_ref) < 1e-15 * abs(a_ref)
    assert abs(-C - b_ref) < 1e-15 * abs(b_ref)


def _mean_symbol(k, half):
    """The half's S symbol at 4 pi k with its log averaged, by quadrature [D.8, D.10, D.19]."""
    a, b = (0, mp.mpf(1) / 2) if half == "trailing" else (mp.mpf(1) / 2, 1)
    mean = mp.quad(lambda x: mp.log((x - a) * (b - x)), [a, b]) / (b - a)
    return -2 * mp.euler - 2 * mp.log(4 * mp.pi * k) - mean


def _sigma_reference(k, beta, half, *, c=None, epsilon=None):
    """sigma(k) from (4.62) on one mode with quadrature couplings; the full form (c given)
    or the approximate one (epsilon given: both log factors ln(1/(epsilon^2 k^2)))."""
    a = _coupling_quadrature("tension", k, k, half)
    b = _coupling_quadrature("bending", k, k, half)
    iq = 4j * mp.pi * k
    if c is not None:
        lam = _mean_symbol(k, half)
        return (c + 1 + lam) * (a - beta * b) + iq * (c - 1 + lam)
    L = mp.log(1 / (epsilon**2 * k**2))
    return L * (a - beta * b) + iq * L


@pytest.mark.parametrize("fid, half, sample", [
    ("4.65: growth rate sigma(k), trailing half, B = r^4 (full)", "trailing",
     {"k": "3", "beta": "1/1000", "c": "9"}),
    ("4.65: growth rate sigma(k), trailing half, B = r^4 (approximate)", "trailing",
     {"k": "3", "beta": "1/1000", "epsilon": "1/100"}),
    ("4.67: growth rate sigma(k), leading half, B = r^4 (approximate)", "leading",
     {"k": "3", "beta": "1/1000", "epsilon": "1/100"}),
])
def test_errata_growth_rates_uniform_material(fid, half, sample):
    with mp.workdps(30):
        k, beta = mp.mpf(sample["k"]), mp.mpf(1) / 1000
        if "c" in sample:
            ref = _sigma_reference(k, beta, half, c=mp.mpf(sample["c"]))
            form, eps = "full", float(mp.exp(-mp.mpf(sample["c"]) / 2))
        else:
            ref = _sigma_reference(k, beta, half, epsilon=mp.mpf(1) / 100)
            form, eps = "approximate", 0.01
    assert abs(derived_value(fid, sample) - ref) < 1e-15 * abs(ref)
    impl = sb.growth_rate(3.0, 1e-3, eps, half=half, stiffness="uniform-material", form=form)
    assert abs(impl - complex(ref)) < 1e-12 * abs(complex(ref))
    printed = printed_value(fid, sample)
    as_printed = sb.growth_rate(3.0, 1e-3, eps, half=half, stiffness="uniform-material",
                                 form="printed-" + form)       # theory's own transcription
    assert abs(as_printed - complex(printed)) < 1e-12 * abs(printed)
    assert abs(printed.real - ref.real) < 1e-15 * abs(ref)     # growth (real part) is right
    assert abs(printed.imag - ref.imag) > 0.1 * abs(ref.imag)  # the wave part is not


def test_confirmed_constant_stiffness_growth_rate_against_quadrature():
    # (4.64) full and (4.66), confirmed, against the same quadrature with B = 1 (b = q^4)
    k, beta = 3, mp.mpf(1) / 1000
    with mp.workdps(30):
        a = _coupling_quadrature("tension", k, k, "trailing")
        lam = _mean_symbol(k, "trailing")
        q = 4 * mp.pi * k
        ref = (9 + 1 + lam) * (a - beta * q**4) + 1j * q * (9 - 1 + lam)
    fid = "4.64: growth rate sigma(k), trailing half, B = 1 (full)"
    assert abs(derived_value(fid, {"k": 3, "beta": "1/1000", "c": 9}) - ref) < 1e-15 * abs(ref)


def test_erratum_4_52_vertical_balance():
    fid = "4.52: vertical balance at O(varepsilon), y . (Lambda + K)[f]"
    sample = {"s": "3/10", "c": "9", "r0": "1", "r1": "-2", "r2": "1/3"}
    with mp.workdps(30):
        s0, c = mp.mpf(3) / 10, mp.mpf(9)
        T1 = lambda x: x * (1 - x) * (1 - 2 * x + x**2 / 3)  # noqa: E731
        dT1 = lambda x: mp.diff(T1, x)  # noqa: E731
        # the balance of 4.47 at O(varepsilon): the operator acts on the force T_1'
        ref = 2 * (c - 1) * dT1(s0) + 2 * _quad_S(dT1, s0)
        as_printed = 2 * (c - 1) * dT1(s0) + 2 * _quad_S(T1, s0)
    assert abs(derived_value(fid, sample) - ref) < 1e-15 * max(abs(ref), 1)
    assert abs(printed_value(fid, sample) - as_printed) < 1e-15 * max(abs(as_printed), 1)
    assert abs(as_printed - ref) > 0.1


def test_base_state_has_no_tension_perturbation():
    # T_1 = 0 [thesis after 4.52] also follows from the corrected (4.52)
    assert ch4_buckling.tension_perturbation() == 0
