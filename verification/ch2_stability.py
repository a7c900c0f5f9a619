"""Chapter 2 stability claims: the fluctuations of a stretched filament (section 2.6.1,
appendix A) and the stretch-coil transition in compressional flow (section 2.6.2).

Predictions come from the interval eigenproblems of :mod:`theory.eigen` and the
Ginzburg–Landau amplitude of :mod:`theory.stretch_coil`; the measurements are the filament
solver in compressional flow (:mod:`verification.buckling_runs`), the Langevin integrator
(:mod:`solvers.langevin`) and mpmath quadrature.
"""

from __future__ import annotations

from functools import cache

import mpmath as mp
import numpy as np

from solvers.langevin import histogram_density, simulate_cubic_langevin
from theory.eigen import buckling_modes, stretched_modes, threshold_growth_coefficient
from theory.extension import (
    biharmonic_eigenvalue,
    biharmonic_mode,
    end_variance,
    fluctuation_variance,
)
from theory.stretch_coil import (
    amplitude_density,
    landau_constants,
    mean_amplitude,
    pitchfork_amplitude,
)

from .buckling_runs import bracket_buckling_threshold, compression_growth_rate
from .compare import worst_point
from .figures import pyplot
from .registry import Part, claim, figure

EPSILON = 0.01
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
@cache
def _bracket(N, dt):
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
    bracket = _bracket(res["N"], res["dt"])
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
        note=f"the thesis's projected gamma = lambda1 A1/mu_cr = {_constants().gamma:.4f} "
        "(eq. 2.48) assumes orthogonal modes; L is not self-adjoint",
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
@cache
def _constants(lp_over_L=10.0):
    return landau_constants(EPSILON, lp_over_L)


@cache
def _langevin(m, n_walkers, n_steps, dt, seed):
    k = _constants()
    burn_in = n_steps // 4
    return simulate_cubic_langevin(m, k.gamma, k.omega, k.sigma, dt=dt, n_walkers=n_walkers,
                                   n_steps=n_steps, burn_in=burn_in, sample_every=10,
                                   seed=seed)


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
    k = _constants()
    parts = []
    for suffix, m in LANGEVIN_M.items():
        run = _langevin(m, res["n_walkers"], res["n_steps"], res["dt"], res["seed"])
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
    k = _constants()
    parts = []
    for suffix, m in LANGEVIN_M.items():
        predicted = float(mean_amplitude(m, k.gamma, k.omega, k.sigma))
        parts.append(Part(
            suffix=f"quadrature.{suffix}", quantity=f"<a> at m = {m:g} vs mpmath quadrature",
            predicted=predicted, measured=_mean_by_quadrature(m, k), tolerance=1e-12,
            reason="both exact; the closed form uses scaled Bessel functions and erfcx "
            "(2.6e-14 worst on a grid of m, sigma in the tests)"))
        run = _langevin(m, res["n_walkers"], res["n_steps"], res["dt"], res["seed"])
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


# -- figures -------------------------------------------------------------------------------
FIG_SIGMAS = (0.0, 1.0, 10.0, 100.0)


@figure("fig2.12", title="Local variance of thermal fluctuations V(x) (thesis fig. 2.12)")
def fig2_12(fidelity):
    plt = pyplot()
    x = np.linspace(-0.5, 0.5, 201)
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for sig in FIG_SIGMAS:
        ax.plot(x, fluctuation_variance(x, sig, 1.0), label=rf"$\tilde\Sigma = {sig:g}$")
    ax.set(xlabel="$x/L$", ylabel=r"$V(x)\,\ell_p/L^3$", yscale="log")
    ax.legend(title="eq. 2.43 (all modes)", fontsize=8)
    fig.tight_layout()
    return fig


@figure("fig2.13", title="Variance of end fluctuations vs strain rate (thesis fig. 2.13)")
def fig2_13(fidelity):
    plt = pyplot()
    sig = np.concatenate([[0.0], np.logspace(-2, 4, 49 if fidelity == "quick" else 121)])
    Ve = end_variance(sig, 1.0)
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.loglog(sig[1:], Ve[1:], "k-", label="eq. 2.43")
    ax.axhline(Ve[0], color="0.6", ls=":", label=r"$\tilde\Sigma = 0$: 1/105")
    ax.set(xlabel=r"$\tilde\Sigma$", ylabel=r"$V_e\,\ell_p/L^3$")
    ax.legend()
    fig.tight_layout()
    return fig


@figure("figA.1", title="Eigenfunctions of D_0 and D_100 (thesis fig. A.1)")
def figA_1(fidelity):
    plt = pyplot()
    x = np.linspace(-0.5, 0.5, 301)
    modes = stretched_modes(100.0, 4)
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for n in range(4):
        line, = ax.plot(x, biharmonic_mode(n + 1, x), label=f"$W^{{({n + 1})}}$")
        w = modes.mode(n, np.pi * x)
        ax.plot(x, np.real(w) * np.sign(np.real(w[-1])), "--", color=line.get_color())
    ax.set(xlabel="$x/L$", ylabel="$W^{(n)}$")
    ax.legend(title=r"solid: $D_0$; dashed: $D_{100}$", fontsize=8)
    fig.tight_layout()
    return fig


@figure("fig2.14", title="Buckling modes in compressional flow (thesis fig. 2.14)")
def fig2_14(fidelity):
    plt = pyplot()
    modes = buckling_modes(EPSILON, 3)
    s = np.linspace(-0.5, 0.5, 201)
    fig, axes = plt.subplots(1, 3, figsize=(10, 2.8), sharey=True)
    res = TIME_DOMAIN[fidelity]
    grow = compression_growth_rate(_bracket(res["N"], res["dt"]).hi, EPSILON, N=res["N"],
                                   dt=res["dt"])
    for n, ax in enumerate(axes):
        phi = modes.mode(n, s)
        ax.plot(s, phi / np.max(np.abs(phi)), "k-")
        ax.set(title=rf"$\bar\mu_{{cr}}^{{({n + 1})}} = {modes.eigenvalues[n]:.0f}$",
               xlabel="$s$")
    every = max(1, len(grow.s) // 20)
    axes[0].plot(grow.s[::every], grow.shape[::every], "o", mfc="none",
                 label="solver, growing")
    axes[0].legend(fontsize=8)
    axes[0].set_ylabel(r"$\phi^{(n)}$ (max 1)")
    fig.tight_layout()
    return fig


@figure("fig2.16", title="Stationary density of the first-mode amplitude (thesis fig. 2.16)")
def fig2_16(fidelity):
    plt = pyplot()
    k = _constants()
    a = np.linspace(0.0, 0.45, 400)
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for m in (-400.0, -200.0, 0.0, 200.0, 400.0, 800.0):
        ax.plot(a, amplitude_density(a, m, k.gamma, k.omega, k.sigma), label=f"m = {m:g}")
    ax.set(xlabel="$a$", ylabel=r"$\psi_S(a)$",
           title=rf"eq. 2.50, $\sigma = {k.sigma:.2f}$ ($\ell_p/L = 10$)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


@figure("fig2.17", title="Mean amplitude of the first buckled mode (thesis fig. 2.17)")
def fig2_17(fidelity):
    plt = pyplot()
    mu = np.linspace(500.0, 3000.0, 300)
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for label, lp in LP_OVER_L.items():
        k = _constants(lp)
        ax.plot(mu, mean_amplitude(mu - k.mu_cr, k.gamma, k.omega, k.sigma),
                label=rf"$\ell_p/L = {label}$")
    k = _constants()
    ax.plot(mu, pitchfork_amplitude(mu - k.mu_cr, k.gamma, k.omega), "k--",
            label="pitchfork")
    ax.axvline(k.mu_cr, color="0.7", lw=0.8)
    ax.set(xlabel=r"$\bar\mu$", ylabel=r"$\langle a\rangle$")
    ax.legend(title="eq. 2.51", fontsize=8)
    fig.tight_layout()
    return fig
