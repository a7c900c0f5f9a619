"""Chapter 2 stability figures: fluctuations of a stretched filament (thesis figs. 2.12,
2.13, A.1) and the stretch-coil transition in compressional flow (figs. 2.14, 2.16, 2.17).

Lines are the theory of :mod:`theory.extension`, :mod:`theory.eigen` and
:mod:`theory.stretch_coil`; the solver's growing shape in fig. 2.14 comes from the cached
bisection of the claim ``ch2.buckling.thresholds`` (:mod:`verification.claims.ch2_stability`).
"""

from __future__ import annotations

import numpy as np

from theory.eigen import buckling_modes, stretched_modes
from theory.extension import biharmonic_mode, end_variance, fluctuation_variance
from theory.stretch_coil import amplitude_density, mean_amplitude, pitchfork_amplitude

from ..claims.ch2_stability import (
    LP_OVER_L,
    TIME_DOMAIN,
    stretch_coil_constants,
    threshold_bracket,
)
from ..constants import EPSILON
from ..figure_output import pyplot
from ..measurements.compression import compression_growth_rate
from ..registry import figure

__all__ = ["FIG_SIGMAS", "fig2_12", "fig2_13", "figA_1", "fig2_14", "fig2_16", "fig2_17"]

#: Values of sigma_tilde drawn in fig. 2.12.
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
    grow = compression_growth_rate(threshold_bracket(res["N"], res["dt"]).hi, EPSILON,
                                   N=res["N"], dt=res["dt"])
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
    k = stretch_coil_constants()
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
        k = stretch_coil_constants(lp)
        ax.plot(mu, mean_amplitude(mu - k.mu_cr, k.gamma, k.omega, k.sigma),
                label=rf"$\ell_p/L = {label}$")
    k = stretch_coil_constants()
    ax.plot(mu, pitchfork_amplitude(mu - k.mu_cr, k.gamma, k.omega), "k--",
            label="pitchfork")
    ax.axvline(k.mu_cr, color="0.7", lw=0.8)
    ax.set(xlabel=r"$\bar\mu$", ylabel=r"$\langle a\rangle$")
    ax.legend(title="eq. 2.51", fontsize=8)
    fig.tight_layout()
    return fig
