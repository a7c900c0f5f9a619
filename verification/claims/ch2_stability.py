"""Chapter 2 stability claims: the fluctuations of a stretched filament (section 2.6.1,
appendix A) and the stretch-coil transition in compressional flow (section 2.6.2).

Predictions come from the interval eigenproblems of :mod:`theory.eigen` and the
Ginzburg–Landau amplitude of :mod:`theory.stretch_coil`; the measurements are the filament
solver in compressional flow (:mod:`verification.measurements.compression`), the Langevin
integrator (:mod:`verification.measurements.langevin`) and mpmath quadrature. The figures
(:mod:`verification.figures.ch2_stability`) reuse the bisection through
:func:`threshold_bracket` and the Landau constants through :func:`stretch_coil_constants`.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np

from solvers.langevin import histogram_density
from theory.eigen import buckling_modes, stretched_modes, threshold_growth_coefficient
from theory.extension import biharmonic_eigenvalue
from theory.stretch_coil import (
    amplitude_density,
    landau_constants,
    mean_amplitude,
    pitchfork_amplitude,
)

from ..constants import EPSILON
from ..measurements import cached
from ..measurements.compare import worst_point
from ..measurements.compression import bracket_buckling_threshold, compression_growth_rate
from ..measurements.langevin import cubic_langevin
from ..registry import Part, claim

__all__ = ["QUOTED_THRESHOLDS", "BRACKET", "LP_OVER_L", "LANGEVIN_M", "MODES", "TIME_DOMAIN",
           "LANGEVIN", "threshold_bracket", "stretch_coil_constants",
           "extension_modes_claim", "buckling_thresholds_claim", "stretch_coil_density_claim",
           "stretch_coil_mean_claim"]

#: Thresholds quoted in thesis section 3.1 (after Young & Shelley 2007): 1478, 7000, 17000,
#: with the precision of the quote (last significant digit).
QUOTED_THRESHOLDS = ((1478.0, 0.5), (7000.0, 500.0), (17000.0, 500.0))
BRACKET = (1000.0, 2500.0)          # the time-domain bisection starts from this bracket
LP_OVER_L = {"10": 10.0, "100": 100.0}   # thesis figs. 2.16-2.17
LANGEVIN_M = {"m-200": -200.0, "m0": 0.0, "m200": 200.0}

MODES = {"quick": {"rtol": 1e-10}, "paper": {"rtol": 1e-12}}
TIME_DOMAIN = {"quick": {"N": 65, "dt": 1e-5}, "paper": {"N": 257, "dt": 1e-5}}
LANGEVIN = {"quick": {"n_walkers": 4000, "n_steps": 2000, "dt": 1e-4, "seed": 1},
            "paper": {"n_walkers": 40000, "n_steps": 4000, "dt": 5e-5, "seed": 1}}


# -- ch2.extension.modes -------------------------------------------------------------------
@claim("ch2.extension.modes", reference="thesis eq. 2.40, A.7, A.25-A.28", resolutions=MODES)
def extension_modes_claim(res):
    """At sigma_tilde = 0 the Legendre–Galerkin eigenvalues of eq. 2.40 are the
    biharmonic values (k_n/pi)^4 with cos k cosh k = 1; for sigma_tilde > 0 the exact
    rigid tilt mode has Lambda = 2 sigma_tilde."""
    result = stretched_modes(0.0, 6, rtol=res["rtol"])
    parts = []
    for n, value in enumerate(result.eigenvalues, start=1):
        parts.append(Part(
            suffix=f"n{n}", quantity=f"Lambda_{n}(0)", predicted=float(biharmonic_eigenvalue(n)),
            measured=float(value), tolerance=100 * res["rtol"],
            reason="spectral Galerkin converged to rtol (drift between resolutions); the "
            "closed form comes from a 16-digit root of A.28",
            error_indicator={"drift": float(result.errors[n - 1])},
            resolution={"method": result.method, "N": result.resolution}))
    stretched = stretched_modes(100.0, 2, rtol=res["rtol"])
    parts.append(Part(
        suffix="tilt", quantity="rigid tilt mode W = xi at sigma_tilde = 100: Lambda = 200",
        predicted=200.0, measured=float(np.max(stretched.rigid_eigenvalues)),
        tolerance=1e-12, reason="W = xi is an exact eigenfunction, represented exactly by "
        "the basis; only rounding remains",
        resolution={"method": stretched.method, "N": stretched.resolution}))
    return parts


# -- ch2.buckling.thresholds ---------------------------------------------------------------
@cached
def threshold_bracket(N, dt):
    """Bisection of the first compressional threshold from :data:`BRACKET` to 2 % at
    resolution ``N``, ``dt`` (cached)."""
    return bracket_buckling_threshold(*BRACKET, rel_width=0.02, N=N, dt=dt)


def _mode_overlap(s, shape, phi):
    """|<u, phi>| / (|u| |phi|) by the trapezoidal rule on the solver grid, after removing
    from phi its least-squares line, as the measurement removes the rigid modes from u."""
    phi = phi - np.polyval(np.polyfit(s, phi, 1), s)
    dot = np.trapezoid(shape * phi, s)
    return abs(dot) / np.sqrt(np.trapezoid(shape**2, s) * np.trapezoid(phi**2, s))


@claim("ch2.buckling.thresholds", reference="thesis eq. 2.46, section 2.6.2, fig. 2.14",
       resolutions=TIME_DOMAIN,
       trade=[{"N": N, "dt": 1e-5} for N in (33, 65, 129, 257)])
def buckling_thresholds_claim(res):
    """The critical flow strengths of eq. 2.46 are the thesis's 1478, 7000, 17000; a
    straight filament on the compressional axis grows above the first and decays below it
    in the time-domain solver, and the growing shape is phi_1."""
    modes = buckling_modes(EPSILON, 3)
    resolution = {"method": modes.method, "N": modes.resolution}
    parts = []
    for n, ((quoted, precision), value) in enumerate(zip(QUOTED_THRESHOLDS, modes.eigenvalues,
                                                         strict=True), start=1):
        parts.append(Part(
            suffix=f"quoted.n{n}", quantity=f"mu_cr^({n}) (predicted: the thesis's quote)",
            predicted=quoted, measured=float(value), tolerance=precision / quoted,
            reason="the thesis quotes the thresholds rounded to this last digit",
            error_indicator={"drift": float(modes.errors[n - 1])}, resolution=resolution))
    bracket = threshold_bracket(res["N"], res["dt"])
    grow = compression_growth_rate(bracket.hi, EPSILON, N=res["N"], dt=res["dt"])
    length = {"max_length_error": grow.error_indicator["max_length_error"]}   # run at hi
    mu_cr = float(modes.eigenvalues[0])
    parts.append(Part(
        suffix="time-domain", quantity="first threshold: zero of the measured growth rate "
        f"(bisection bracket [{bracket.lo:.1f}, {bracket.hi:.1f}], secant estimate)",
        predicted=mu_cr, measured=bracket.estimate, tolerance=0.02,
        reason="issue contract: bisection to 2 %; the measured zero converges at second order "
        "in N (1469.7, 1475.9, 1477.5, 1478.0 at N = 33, 65, 129, 257)",
        error_indicator={**length, "bracket_lo": bracket.lo, "bracket_hi": bracket.hi,
                         "runs": bracket.runs, "wall_s": round(bracket.wall_s, 2)},
        resolution=bracket.resolution))
    slope = (bracket.rate_hi - bracket.rate_lo) / (bracket.hi - bracket.lo)
    parts.append(Part(
        suffix="slope", quantity="d(growth rate)/d(mu_bar) at the threshold: exact "
        "eigenvalue slope vs the secant of the final bracket", predicted=float(
            threshold_growth_coefficient(EPSILON)), measured=float(slope), tolerance=0.02,
        reason="the secant over a 1.6 % bracket has O(bracket) curvature error plus the fit "
        "windows' sensitivity (~1e-3)",
        note="the thesis's projected gamma = lambda1 A1/mu_cr = "
        f"{stretch_coil_constants().gamma:.4f} (eq. 2.48) assumes orthogonal modes; L is not "
        "self-adjoint",
        error_indicator=length, resolution=bracket.resolution))
    overlap = _mode_overlap(grow.s, grow.shape, modes.mode(0, grow.s))
    parts.append(Part(
        suffix="shape", quantity=f"overlap |<u, phi_1>|/(|u||phi_1|) of the deformation "
        f"growing at mu_bar = {bracket.hi:.1f}", predicted=1.0, measured=float(overlap),
        tolerance=1e-3, reason="the other even modes decay at rates > 1e4 within the run; "
        "the grid interpolation error of phi_1 is O(h^2)",
        error_indicator=grow.error_indicator, resolution=grow.resolution))
    return parts


# -- ch2.stretch-coil.density / .mean --------------------------------------------------------
@cached
def stretch_coil_constants(lp_over_L=10.0):
    """Landau constants of the first buckling mode at ``lp_over_L`` [thesis eq. 2.48]
    (:func:`theory.stretch_coil.landau_constants`, cached)."""
    return landau_constants(EPSILON, lp_over_L)


def _langevin(m, res):
    """The Langevin ensemble at ``m`` with the constants at lp/L = 10 (cached run)."""
    k = stretch_coil_constants()
    return cubic_langevin(m, k.gamma, k.omega, k.sigma, res["n_walkers"], res["n_steps"],
                          res["dt"], res["seed"])


def _bin_averaged_density(edges, m, k):
    """Exact density averaged over each bin (fine trapezoidal CDF)."""
    a = np.linspace(edges[0], edges[-1], 40 * (len(edges) - 1) + 1)
    psi = amplitude_density(a, m, k.gamma, k.omega, k.sigma)
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (psi[1:] + psi[:-1]) * np.diff(a))])
    return np.diff(cdf[::40]) / np.diff(edges)


@claim("ch2.stretch-coil.density", reference="thesis eq. 2.48-2.50, fig. 2.16",
       resolutions=LANGEVIN)
def stretch_coil_density_claim(res):
    """The long-run histogram of |a| from the Langevin equation (2.48) is the stationary
    density (2.50), with the constants of the first buckling mode at lp/L = 10."""
    k = stretch_coil_constants()
    parts = []
    for suffix, m in LANGEVIN_M.items():
        run = _langevin(m, res)
        top = 4.0 * (k.sigma / k.omega) ** 0.25 + np.sqrt(max(m, 0.0) * k.gamma / k.omega)
        centers, density, stderr, edges = histogram_density(run.samples, bins=40,
                                                            range=(0.0, top))
        exact = _bin_averaged_density(edges, m, k)
        p, q = worst_point(exact, density)
        parts.append(Part(
            suffix=suffix, quantity=f"histogram of |a| at m = {m:g}, worst of 40 bins "
            "(scale: peak density)", predicted=p, measured=q, scale=float(exact.max()),
            tolerance=0.02, reason="sampling: about 1e5 effective samples give a standard "
            f"error up to {float(stderr.max() / exact.max()):.1%} of the peak per bin "
            "(x3 for time correlation); splitting bias O(dt^2) is below 1e-4",
            error_indicator={"max_stderr_over_peak": float(stderr.max() / exact.max()),
                             "wall_s": round(run.wall_s, 2)},
            resolution=run.resolution))
    return parts


def _mean_by_quadrature(m, k):
    """<a> = int a psi / int psi by mpmath quadrature at 30 digits (independent of 2.51)."""
    with mp.workdps(30):
        p, q = mp.mpf(m) * k.gamma / k.sigma, mp.mpf(k.omega) / k.sigma
        scale = q ** mp.mpf(-0.25)
        peak = mp.sqrt(max(p, 0) / (2 * q))

        def weight(a):
            return mp.exp(p * a**2 - q * a**4 - (p * peak**2 - q * peak**4))

        points = [0, peak, peak + 4 * scale, mp.inf] if peak > 0 else [0, 4 * scale, mp.inf]
        return float(mp.quad(lambda a: a * weight(a), points) / mp.quad(weight, points))


@claim("ch2.stretch-coil.mean", reference="thesis eq. 2.51-2.52, fig. 2.17",
       resolutions=LANGEVIN)
def stretch_coil_mean_claim(res):
    """The mean amplitude (2.51)-(2.52) equals the quadrature of the density (2.50), the
    Langevin ensemble mean, and the pitchfork sqrt(gamma m / 2 omega) as sigma -> 0."""
    k = stretch_coil_constants()
    parts = []
    for suffix, m in LANGEVIN_M.items():
        predicted = float(mean_amplitude(m, k.gamma, k.omega, k.sigma))
        parts.append(Part(
            suffix=f"quadrature.{suffix}", quantity=f"<a> at m = {m:g} vs mpmath quadrature",
            predicted=predicted, measured=_mean_by_quadrature(m, k), tolerance=1e-12,
            reason="both exact; the closed form uses scaled Bessel functions and erfcx "
            "(2.6e-14 worst on a grid of m, sigma in the tests)"))
        run = _langevin(m, res)
        parts.append(Part(
            suffix=f"langevin.{suffix}", quantity=f"<a> at m = {m:g} vs Langevin <|a|>",
            predicted=predicted, measured=float(run.mean_abs), tolerance=0.01,
            reason=f"statistical standard error {float(run.mean_abs_stderr / predicted):.2%}"
            " of <a> (independent walkers); dt bias O(dt^2) < 1e-4",
            error_indicator={"stderr": float(run.mean_abs_stderr),
                             "wall_s": round(run.wall_s, 2)},
            resolution=run.resolution))
    m = 200.0
    parts.append(Part(
        suffix="pitchfork", quantity="<a> at m = 200, sigma = 1e-8 vs sqrt(gamma m / 2 omega)",
        predicted=float(pitchfork_amplitude(m, k.gamma, k.omega)),
        measured=float(mean_amplitude(m, k.gamma, k.omega, 1e-8)), tolerance=1e-8,
        reason="deterministic limit: the relative correction is 3/(4 kappa^2) ~ 7e-10 at "
        "kappa = m gamma/sqrt(omega sigma) ~ 3e4"))
    return parts
