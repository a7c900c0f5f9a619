"""Chapter 4 buckling figures: a sedimenting flexible filament (thesis figs. 4.8-4.12).

Simulation symbols come from the same cached measurements as the claims of
:mod:`verification.claims.ch4_sedimentation_buckling`; lines are the dispersion relation
(4.62)-(4.66) and the local eigenproblem (4.69)-(4.70).
"""

from __future__ import annotations

import numpy as np

from theory.eigen import sedimentation_modes
from theory.sedimentation_buckling import (
    growth_rate,
    max_growth_wavenumber,
    most_unstable_wavenumber,
)

from ..claims.ch4_sedimentation_buckling import (
    GROWTH,
    RATE_BETAS,
    SEQUENCE,
    SEQUENCE_BETAS,
    dominant_cosine,
    measured_growth_rates,
    sequence_run,
    theory_growth_rate,
)
from ..constants import EPSILON, STIFFNESS
from ..figure_output import pyplot
from ..measurements.deflections import HALVES
from ..registry import figure

__all__ = ["fig4_8", "fig4_9", "fig4_10", "fig4_11", "fig4_12"]


def _sequence_figure(beta, fidelity):
    plt = pyplot()
    res = SEQUENCE[fidelity]
    seq = sequence_run(beta, res["N"], res["dt"], res["t_end"])
    fig, axes = plt.subplots(1, len(seq.snapshot_t), figsize=(2 * len(seq.snapshot_t), 3.4),
                             sharey=True)
    for ax, t, x in zip(axes, seq.snapshot_t, seq.snapshots, strict=True):
        ax.plot(x[:, 0] - x[0, 0], x[:, 1] - x[0, 1], "k-")
        ax.plot(0, 0, "o", ms=3, color="C3")
        ax.set(title=f"t = {t:.3f}", xlim=(-0.3, 0.3), aspect="equal", xticks=[-0.2, 0.2])
    axes[0].set_ylabel("y (trailing end at the origin)")
    end = "stopped by the 5 % length-error guard" if seq.stop_reason else "to t_end"
    fig.suptitle(rf"$\beta = {beta:g}$, B = 1, non-local, N = {res['N']} ({end})", fontsize=9)
    fig.tight_layout()
    return fig


@figure("fig4.8", title="Moderate buckling of a sedimenting filament, beta = 1e-4 (fig. 4.8)")
def fig4_8(fidelity):
    return _sequence_figure(SEQUENCE_BETAS["b1e-4"], fidelity)


@figure("fig4.9", title="Substantial buckling, beta = 6.25e-5 (thesis fig. 4.9)")
def fig4_9(fidelity):
    return _sequence_figure(SEQUENCE_BETAS["b6.25e-5"], fidelity)


@figure("fig4.10", title="Growth rates in the trailing and leading halves (thesis fig. 4.10)")
def fig4_10(fidelity):
    plt = pyplot()
    N = GROWTH[fidelity]["N"]
    k_line = np.linspace(0.3, 3.2, 200)
    k_sim = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5))
    for beta, style, mfc in zip(RATE_BETAS.values(), ("-", "--"), ("k", "none"),
                                strict=True):
        for ax, half in zip(axes, HALVES, strict=True):
            ax.plot(k_line, np.real(theory_growth_rate(k_line, beta, half)), "k" + style,
                    label=rf"eq. 4.62, $\beta = {beta:g}$")
            sim = [np.real(measured_growth_rates(k, beta, N).sigma[half]) for k in k_sim]
            ax.plot(k_sim, sim, "o", color="k", mfc=mfc, label="solver")
    for ax, half in zip(axes, HALVES, strict=True):
        ax.axhline(0, color="0.7", lw=0.8)
        ax.set(xlabel="$k$", ylabel=r"Re $\sigma(k)$", title=f"{half} half",
               ylim=(-1500, 300))
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    return fig


@figure("fig4.11", title="Eigenvalues of the local theory and wavenumber content (fig. 4.11)")
def fig4_11(fidelity):
    plt = pyplot()
    betas = np.logspace(-5, np.log10(5e-3), 25 if fidelity == "quick" else 80)
    sig = np.array([np.real(sedimentation_modes(b, EPSILON, n_modes=4).eigenvalues)
                    for b in betas])
    k_max = max_growth_wavenumber(betas, EPSILON, stiffness=STIFFNESS, form="approximate")
    fourier = np.real(growth_rate(k_max, betas, EPSILON, half="leading", stiffness=STIFFNESS,
                                  form="approximate"))
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.6))
    for n in range(4):
        a.plot(1 / betas, sig[:, n], label=rf"Re $\sigma_{n + 1}$")
    a.plot(1 / betas, fourier, "k--", label="max of eq. 4.66")
    a.set(xscale="log", xlabel=r"$1/\beta$", ylabel=r"Re $\sigma_n$")
    a.legend(fontsize=8)
    few = betas[betas <= 2e-4][:: 2 if fidelity == "quick" else 1]
    b.plot(1 / few, [dominant_cosine(x) for x in few], "o", mfc="none",
           label=r"dominant cosine of $\varphi_1$")
    b.plot(1 / betas, most_unstable_wavenumber(betas, STIFFNESS), "k-", label="$k_m$")
    b.set(xscale="log", xlabel=r"$1/\beta$", ylabel="$k$")
    b.legend(fontsize=8)
    fig.tight_layout()
    return fig


@figure("fig4.12", title="Eigenfunctions phi_1 and phi_2 of the local theory (fig. 4.12)")
def fig4_12(fidelity):
    plt = pyplot()
    s = np.linspace(0.0, 1.0, 401)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4), sharey=True)
    for beta in (5e-3, 1e-3, 5e-4, 2.5e-4, 1e-4):
        modes = sedimentation_modes(beta, EPSILON, n_modes=2)
        for n, ax in enumerate(axes):
            phi = np.real(modes.mode(n, s))
            ax.plot(s, phi / np.max(np.abs(phi)), label=rf"$\beta = {beta:g}$")
    for n, ax in enumerate(axes):
        ax.set(xlabel="$s$", title=rf"Re $\varphi_{n + 1}$ (max 1)")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    return fig
