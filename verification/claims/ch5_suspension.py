"""Chapter 5 claims: linear stability of a sedimenting suspension of weakly flexible fibers
(sections 5.3.2-5.3.5, figs. 5.2, 5.3, 5.7, 5.8).

Predictions: the asymptotic and exact results of :mod:`theory.suspension` (the isotropic
Koch-Shaqfeh relation 5.30, the base-state relation 5.44 and its long-wave form 5.41) and
:mod:`theory.suspension_direct_effects` (the first-order direct effects 5.66-5.67, the
aligned state 5.73-5.74). Measurement: the full
eigenvalue problem (5.25) on the sphere of orientations by spherical harmonics to degree
``M`` (:func:`theory.sphere.growth_rate`, appendix E; cached in
:mod:`verification.measurements.suspension_spectral`), epsilon = 0.01 and N = 1 as in the
thesis. Tolerances are built from two measured or computed numbers, stated per part: the
spectral solver's convergence indicator (the change from M to M + 6) and the size of the
terms the prediction neglects.
"""

from __future__ import annotations

import numpy as np

from theory import suspension as sus
from theory import suspension_averages as averages
from theory import suspension_direct_effects as effects
from theory import suspension_dispersion as dispersion

from ..constants import EPSILON, THESIS_M
from ..constants import VOLUME_FRACTION as N
from ..measurements.suspension_spectral import Pe_for, beta_for, spectral
from ..registry import Part, claim

__all__ = ["SPECTRAL", "TRADE", "INDICATOR_SAFETY", "SPECTRAL_FLOOR", "BROWNIAN_BETA",
           "BROWNIAN_K2_PE", "brownian_k2_part", "printed_5_65_excess", "isotropic_claim",
           "base_state_claim", "brownian_claim", "flexibility_claim", "aligned_claim"]

SPECTRAL = {"quick": {"M": THESIS_M}, "paper": {"M": THESIS_M}}
TRADE = [{"M": M} for M in (12, 18, 24, THESIS_M)]
#: A spectral error bound is this many times the convergence indicator |sigma_M - sigma_M+6|
#: (the indicator decreases geometrically in M, so it bounds the error of the larger M).
INDICATOR_SAFETY = 3.0
#: Rounding floor of a spectral growth rate (dense eigenvalues of a ~256x256 matrix).
SPECTRAL_FLOOR = 1e-12

ISOTROPIC_PE, ISOTROPIC_BETA = 1e8, 1e14          # eta = 5e-10, direct effects ~ 3e-6
ISOTROPIC_KS = (0.0, 0.25, 0.5, 0.75)
EXPANSION_KS = (0.05, 0.1)
BASE_PE = 1e12                                    # direct effects ~ 1e-9
BASE_ETAS = (0.1, 1.0, 5.0)
BASE_FRACTIONS = (0.0, 0.3, 0.6)                  # k* as a fraction of k_m*(eta)
COLLAPSE_ETAS = (0.01, 0.1, 1.0)
COLLAPSE_PES = (1e6, 1e8)
BROWNIAN_BETA = 1e6                               # thesis fig. 5.7
BROWNIAN_PES = (1e4, 1e5, 1e6)
BROWNIAN_KS = (0.025, 0.05, 0.075, 0.1)           # the k*^2 term of omega_1 (5.65) ...
BROWNIAN_K2_PE = 1e7                              # ... at eta = 5.4e-3
FLEXIBILITY_ETA = 1.0
FLEXIBILITY_BETAS = (10.0, 100.0, 1000.0)


def _pe_suffix(Pe):
    """Part suffix of a decade Peclet number, e.g. ``Pe1e6``."""
    return f"Pe1e{round(np.log10(Pe))}"


def _omega_m():
    return sus.isotropic_scales(EPSILON, N)[0]


def _spectral_bound(run):
    return INDICATOR_SAFETY * run.error_estimate + SPECTRAL_FLOOR


def _part(quantity, predicted, run, neglected, neglected_reason, suffix, M):
    """A part whose tolerance is (spectral error bound + neglected-term size) / |predicted|."""
    bound = _spectral_bound(run) + neglected
    return Part(
        quantity=quantity, predicted=float(predicted), measured=float(run.sigma),
        tolerance=bound / max(abs(float(predicted)), 1e-300),
        reason=(f"spectral error <= {INDICATOR_SAFETY:g} x |sigma_M - sigma_M+6| = "
                f"{_spectral_bound(run):.2g}, plus {neglected_reason} = {neglected:.2g}"),
        suffix=suffix, error_indicator={"spectral_change": run.error_estimate,
                                        "n_unstable": run.n_unstable},
        resolution={"M": M}, note=f"eta = {run.eta:.3g}")


def _coefficient_part(quantity, predicted, run, eta, scale, name, M):
    """The first-order coefficient itself, ``(sigma_m - sigma_m(eta)) * scale`` with
    ``scale`` = Pe or beta, against ``predicted``: the relative second-order term is the
    first-order correction |predicted| / scale."""
    measured = (run.sigma - float(dispersion.long_wave_growth_rate(eta))) * scale
    second_order = abs(predicted) / scale
    return Part(
        quantity=quantity, predicted=float(predicted), measured=float(measured),
        tolerance=second_order + _spectral_bound(run) * scale / abs(predicted),
        reason=f"relative O({name}^-1) second-order term ({second_order:.2g}), plus the "
               f"spectral bound times {name}",
        suffix="coefficient", error_indicator={"spectral_change": run.error_estimate},
        resolution={"M": M})


def _direct_effects(beta, Pe):
    """Size of the neglected direct effects on sigma (Brownian + flexibility, 5.3.4)."""
    brownian, flexible = effects.direct_effect_sizes(beta, Pe, EPSILON, N)
    return float(brownian + flexible)


@claim("ch5.isotropic", reference="thesis eq. 5.30, 5.34-5.35; Koch & Shaqfeh 1989",
       resolutions=SPECTRAL, trade=TRADE)
def isotropic_claim(res):
    """With beta, Pe large and eta -> 0 the spectral growth rate is the Koch-Shaqfeh curve,
    sigma(0) = 1 and sigma = 1 - (15/14) k*^2 + O(k*^4)."""
    M = res["M"]
    neglected = _direct_effects(ISOTROPIC_BETA, ISOTROPIC_PE)
    why = "the direct Brownian and flexible terms 3 lambda3/(omega_m Pe) + A/(2 omega_m beta)"
    parts = []
    for k in ISOTROPIC_KS:
        run = spectral(k, ISOTROPIC_BETA, ISOTROPIC_PE, M)
        parts.append(_part(f"sigma(k* = {k:g}), eta = 0", dispersion.isotropic_growth_rate(k), run,
                           2 * neglected, f"2 x {why}", f"k{k:g}", M))
    # The O(k*^2) coefficient: (sigma(k) - sigma(0)) / k^2 = C + D k^2, Richardson in k^2.
    s0 = spectral(0.0, ISOTROPIC_BETA, ISOTROPIC_PE, M)
    runs = [spectral(k, ISOTROPIC_BETA, ISOTROPIC_PE, M) for k in EXPANSION_KS]
    (k1, k2), (r1, r2) = EXPANSION_KS, runs
    c1, c2 = ((r.sigma - s0.sigma) / k**2 for r, k in zip(runs, EXPANSION_KS, strict=True))
    measured = (k2**2 * c1 - k1**2 * c2) / (k2**2 - k1**2)
    noise = sum(_spectral_bound(r) for r in (s0, r1, r2)) / k1**2 * 2
    # the direct Brownian term has a k*^2 part of its own: Im(omega_1) k*^2 / (omega_m Pe)
    eta = float(sus.anisotropy_parameter(ISOTROPIC_PE, ISOTROPIC_BETA, EPSILON))
    brownian_k2 = abs(float(((effects.omega_1(1.0, eta, EPSILON, N)
                              - effects.omega_1(0.0, eta, EPSILON, N)) / _omega_m()).imag))
    brownian_k2 /= ISOTROPIC_PE
    tol = noise + 2 * neglected + 1.5 * brownian_k2
    parts.append(Part(
        quantity="O(k*^2) coefficient of sigma, eta = 0", predicted=-15.0 / 14.0,
        measured=float(measured), tolerance=tol / (15.0 / 14.0),
        reason=(f"Richardson in k*^2 from k* = {k1:g}, {k2:g} removes O(k*^2); left: spectral "
                f"errors / k*^2 ({noise:.2g}), 2 x the direct-effect size "
                f"({2 * neglected:.2g}) and 1.5 x the k*^2 term of the Brownian correction "
                f"(5.65, {brownian_k2:.2g})"),
        suffix="k2-coefficient", error_indicator={"spectral_change": max(
            r.error_estimate for r in (s0, r1, r2))}, resolution={"M": M}))
    return parts


@claim("ch5.base-state", reference="thesis eq. 5.41, 5.44; figs. 5.2, 5.3b",
       resolutions=SPECTRAL, trade=TRADE)
def base_state_claim(res):
    """With Pe and beta large at fixed eta the spectral sigma(k*) is the base-state dispersion
    relation (5.44), and sigma_m collapses on (5.41) as a function of eta alone."""
    M = res["M"]
    parts = []
    for eta in BASE_ETAS:
        beta = beta_for(eta, BASE_PE)
        neglected = 2 * _direct_effects(beta, BASE_PE)
        k_marg = float(dispersion.marginal_wavenumber(eta))
        for frac in BASE_FRACTIONS:
            k = frac * k_marg
            run = spectral(k, beta, BASE_PE, M)
            parts.append(_part(f"sigma(k* = {k:.3g}), eta = {eta:g}",
                               dispersion.growth_rate(k, eta), run, neglected,
                               "2 x the direct-effect size at Pe = 1e12",
                               f"eta{eta:g}.k{frac:g}km", M))
    for eta in COLLAPSE_ETAS:
        predicted = float(dispersion.long_wave_growth_rate(eta))
        for Pe in COLLAPSE_PES:
            beta = beta_for(eta, Pe)
            first_order = abs(float(effects.brownian_max_growth_rate(Pe, eta, EPSILON, N))
                              - predicted)
            run = spectral(0.0, beta, Pe, M)
            parts.append(_part(f"sigma_m, eta = {eta:g}, Pe = {Pe:.0e}", predicted, run,
                               1.5 * first_order,
                               "1.5 x the first-order direct effect |(5.66) - (5.41)|",
                               f"collapse.eta{eta:g}.{_pe_suffix(Pe)}", M))
    return parts


@claim("ch5.brownian", reference="thesis eq. 5.65-5.66, fig. 5.7", resolutions=SPECTRAL,
       trade=TRADE)
def brownian_claim(res):
    """At beta = 1e6 the spectral maximum growth rate falls with 1/Pe as the first-order
    Brownian correction (5.66) says, and its wavenumber dependence is the O(k*^2) term of
    omega_1 (5.65, corrected)."""
    M = res["M"]
    omega_m = _omega_m()
    lam3 = sus.coefficients(EPSILON).lambda3
    parts = []
    for Pe in BROWNIAN_PES:
        eta = float(sus.anisotropy_parameter(Pe, BROWNIAN_BETA, EPSILON))
        x = lam3 / (2 * omega_m) * float(averages.L1(eta) / averages.J1(eta)) / Pe
        run = spectral(0.0, BROWNIAN_BETA, Pe, M)
        parts.append(_part(f"sigma_m, beta = 1e6, Pe = {Pe:.0e}",
                           effects.brownian_max_growth_rate(Pe, eta, EPSILON, N), run, x * x,
                           "the O(Pe^-2) term x^2, x = the first-order correction "
                           "(exact at eta = 0: sigma = -x + sqrt(x^2 + 1))",
                           _pe_suffix(Pe), M))
    # the correction itself: (sigma_m(Pe) - sigma_m(eta)) Pe at the largest Pe
    Pe = BROWNIAN_PES[-1]
    eta = float(sus.anisotropy_parameter(Pe, BROWNIAN_BETA, EPSILON))
    parts.append(_coefficient_part(
        "Pe (sigma_m - sigma_m(eta)), beta = 1e6, Pe = 1e6",
        -lam3 / (2 * omega_m) * float(averages.L1(eta) / averages.J1(eta)),
        spectral(0.0, BROWNIAN_BETA, Pe, M), eta, Pe, "Pe", M))
    parts.append(brownian_k2_part(M))
    return parts


def _brownian_k2_fit(Pe, M):
    """(measured, predicted, truncation, noise, runs) of the k*^2 coefficient of
    Pe (sigma(k*) - sigma_0(k*)) at beta = BROWNIAN_BETA: a cubic in k*^2 through the
    spectral points at BROWNIAN_KS (truncation: its change from the quadratic through the
    first three), against Im(omega_1)/omega_m of the corrected (5.65)."""
    eta = float(sus.anisotropy_parameter(Pe, BROWNIAN_BETA, EPSILON))
    ks = np.array(BROWNIAN_KS)
    runs = [spectral(k, BROWNIAN_BETA, Pe, M) for k in ks]
    shift = np.array([(r.sigma - float(dispersion.growth_rate(k, eta))) * Pe
                      for r, k in zip(runs, ks, strict=True)])
    measured = float(np.polyfit(ks**2, shift, 3)[2])
    truncation = abs(measured - float(np.polyfit(ks[:3] ** 2, shift[:3], 2)[1]))
    noise = 2 * sum(_spectral_bound(r) for r in runs) * Pe / ks[0] ** 2
    predicted = float(((effects.omega_1(1.0, eta, EPSILON, N)
                        - effects.omega_1(0.0, eta, EPSILON, N)) / _omega_m()).imag)
    return measured, predicted, truncation, noise, runs, eta


def brownian_k2_part(M):
    """The O(k*^2) term of omega_1 (5.65, corrected) against the spectral solution at
    Pe = BROWNIAN_K2_PE. The O(Pe^-2) error of the comparison is estimated from the same
    fit at Pe / 10, where it is ten times larger."""
    measured, predicted, truncation, noise, runs, eta = _brownian_k2_fit(BROWNIAN_K2_PE, M)
    coarse, coarse_predicted, *_ = _brownian_k2_fit(BROWNIAN_K2_PE / 10, M)
    second_order = abs((coarse / coarse_predicted - 1) - (measured / predicted - 1)) / 9
    return Part(
        quantity=f"k*^2 coefficient of Pe (sigma - sigma_0), beta = 1e6, "
                 f"Pe = 1e{round(np.log10(BROWNIAN_K2_PE))}",
        predicted=predicted, measured=measured,
        tolerance=2 * second_order + (truncation + noise) / abs(predicted),
        reason=(f"2 x the relative O(Pe^-1) second-order term, measured from Pe / 10 "
                f"({second_order:.2g}), the fit's truncation ({truncation:.2g}) and the "
                f"spectral bounds x Pe / k*^2 ({noise:.2g}); prediction: (5.65) with its "
                "3/8 corrected to 9/2"),
        suffix="k2-coefficient", error_indicator={"spectral_change": max(
            r.error_estimate for r in runs)}, resolution={"M": M},
        note=f"eta = {eta:.3g}, k* = {', '.join(f'{k:g}' for k in BROWNIAN_KS)}; printed "
             f"(5.65) predicts {predicted + printed_5_65_excess(eta):.4g}")


def printed_5_65_excess(eta):
    """Printed minus corrected k*^2 coefficient of Im(omega_1)/omega_m (3/8 in place of 9/2)."""
    c = sus.coefficients(EPSILON)
    omega_m, k_m = sus.isotropic_scales(EPSILON, N)
    j1, j2, l1 = (float(f(eta)) for f in (averages.J1, averages.J2, averages.L1))
    return (4.5 - 0.375) * c.lambda2 * c.lambda3 / N * l1 * j2 / j1**3 * k_m**2 / omega_m


@claim("ch5.flexibility", reference="thesis eq. 5.67, fig. 5.8", resolutions=SPECTRAL,
       trade=TRADE)
def flexibility_claim(res):
    """At fixed eta the spectral maximum growth rate falls with 1/beta as the first-order
    flexibility correction (5.67) says."""
    M = res["M"]
    omega_m = _omega_m()
    A = sus.coefficients(EPSILON).A
    eta = FLEXIBILITY_ETA
    ratio = float(averages.L1(eta) / averages.J1(eta))
    parts = []
    for beta in FLEXIBILITY_BETAS:
        y = A / (8 * omega_m * eta) * ratio / beta
        run = spectral(0.0, beta, Pe_for(eta, beta), M)
        parts.append(_part(f"sigma_m, eta = 1, beta = {beta:g}",
                           effects.flexible_max_growth_rate(beta, eta, EPSILON, N), run, y * y,
                           "the O(beta^-2) term y^2, y = the first-order correction",
                           f"beta{beta:g}", M))
    beta = FLEXIBILITY_BETAS[-1]
    parts.append(_coefficient_part(
        "beta (sigma_m - sigma_m(eta)), eta = 1, beta = 1000",
        -A / (8 * omega_m * eta) * ratio, spectral(0.0, beta, Pe_for(eta, beta), M), eta,
        beta, "beta", M))
    return parts


ALIGNED = {"quick": {"M": 40}, "paper": {"M": 50}}
ALIGNED_BETAS = (0.1, 1.0)
ALIGNED_ETAS = (10.0, 20.0, 40.0)


@claim("ch5.aligned", reference="thesis eq. 5.73-5.74", resolutions=ALIGNED,
       trade=[{"M": M} for M in (30, 40, 50)])
def aligned_claim(res):
    """As eta grows at fixed beta (Pe = 4 lambda3 beta eta / A) the spectral growth rate
    tends to the exact growth rate of the perfectly aligned flexible suspension (5.74); the
    approach is O(1/eta), and a Richardson extrapolation in 1/eta recovers (5.74)."""
    M = res["M"]
    parts = []
    for beta in ALIGNED_BETAS:
        predicted = float(effects.aligned_growth_rate(beta, EPSILON, N))
        runs = [spectral(0.0, beta, Pe_for(eta, beta), M) for eta in ALIGNED_ETAS]
        sig = np.array([r.sigma for r in runs])
        h = 1.0 / np.array(ALIGNED_ETAS)
        # quadratic in 1/eta through the three points, evaluated at 1/eta = 0
        coef = np.polyfit(h, sig, 2)
        extrapolated = float(coef[-1])
        linear = float(np.polyfit(h[1:], sig[1:], 1)[-1])
        spread = abs(extrapolated - linear)
        bound = spread + sum(_spectral_bound(r) for r in runs) * 3
        parts.append(Part(
            quantity=f"sigma(eta -> inf), beta = {beta:g}", predicted=predicted,
            measured=extrapolated, tolerance=bound / predicted,
            reason=(f"extrapolation error estimated by the change from the linear fit "
                    f"({spread:.2g}) plus 3 x the spectral bounds"),
            suffix=f"beta{beta:g}", error_indicator={
                "spectral_change": max(r.error_estimate for r in runs),
                "last_point_gap": abs(float(sig[-1]) - predicted)},
            resolution={"M": M}, note=f"eta = {', '.join(f'{e:g}' for e in ALIGNED_ETAS)}"))
    return parts
