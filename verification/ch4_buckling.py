"""Chapter 4 buckling claims: linear stability of a sedimenting flexible filament
(section 4.4, figs. 4.8-4.12).

Predictions: the single-wavenumber dispersion relation (4.62)-(4.67)
(:func:`theory.sedimentation.growth_rate`) and the local eigenproblem (4.69)-(4.70)
(:func:`theory.eigen.sedimentation_modes`). Measurements: the filament solver, spheroidal
thickness, B = 1 (the thesis's simulations), epsilon = 0.01
(:mod:`verification.buckling_runs`).
"""

from __future__ import annotations

from functools import cache

import numpy as np

from theory.eigen import sedimentation_merging_beta, sedimentation_modes
from theory.sedimentation import (
    critical_wavenumber,
    growth_rate,
    max_growth_wavenumber,
    most_unstable_wavenumber,
)

from .buckling_runs import (
    buckling_sequence,
    sedimentation_half_growth_rates,
    sedimentation_mode_growth,
)
from .figures import pyplot
from .registry import Part, claim, figure

EPSILON = 0.01
STIFFNESS = "constant"              # B = 1, as in the thesis's simulations
HALVES = ("trailing", "leading")
RATE_BETAS = {"b1e-4": 1e-4, "b1e-3": 1e-3}          # thesis fig. 4.10
RATE_KS = (1.0, 1.5, 2.0)
KSTAR_KS = (2.0, 2.5)                # bracket the leading-half zero at beta = 1e-4
MODE_BETAS = {"b2e-3": 2e-3, "b1e-3": 1e-3, "b5e-4": 5e-4}   # real, isolated sigma_1
WAVENUMBER_BETAS = {"b1e-4": 1e-4, "b5e-5": 5e-5, "b2.5e-5": 2.5e-5, "b1e-5": 1e-5}
SEQUENCE_BETAS = {"b1e-4": 1e-4, "b6.25e-5": 6.25e-5}      # thesis figs. 4.8, 4.9
QUOTED_MERGING = 2.5e-4             # thesis 4.4.2: "merges ... when beta <~ 2.5e-4"
LINEAR_CAP = 1e-2                   # end of the linear stage of a buckling sequence

GROWTH = {"quick": {"N": 65}, "paper": {"N": 257}}
MODES = {"quick": {"N": 65, "dt": 1e-4}, "paper": {"N": 257, "dt": 2.5e-5}}
SEQUENCE = {"quick": {"N": 65, "dt": 5e-5, "t_end": 0.1},
            "paper": {"N": 257, "dt": 1e-5, "t_end": 0.15}}


def _theory(k, beta, half):
    return growth_rate(k, beta, EPSILON, half=half, stiffness=STIFFNESS, form="full")


@cache
def _measured(k, beta, N):
    return sedimentation_half_growth_rates(k, beta, "nonlocal", EPSILON, N=N)


def _leading_zero(ks, rates):
    """Linear interpolation of the zero of the leading-half Re sigma between two k."""
    (k0, k1), (r0, r1) = ks, rates
    return float(k0 - r0 * (k1 - k0) / (r1 - r0))


@claim("ch4.buckling.growth-rate", reference="thesis eq. 4.62-4.66, fig. 4.10",
       resolutions=GROWTH, trade=[{"N": N} for N in (33, 65, 129)])
def growth_rate_claim(res):
    """Single-wavenumber perturbations 1e-4 cos(4 pi k s) of a straight sedimenting
    filament decay on the trailing half and grow on the leading half at the rates of the
    Fourier dispersion relation, as upward travelling waves."""
    parts = []
    upward = []
    for label, beta in RATE_BETAS.items():
        for k in RATE_KS:
            run = _measured(k, beta, res["N"])
            scale = float(abs(np.real(_theory(k, beta, "trailing"))))
            for half in HALVES:
                predicted = float(np.real(_theory(k, beta, half)))
                measured = float(np.real(run.sigma[half]))
                if half == "trailing" or measured > 0:
                    upward.append(run.phase_velocity[half] < 0)
                parts.append(Part(
                    suffix=f"{label}.k{k:g}.{half}", quantity=f"Re sigma, {half} half, "
                    f"k = {k:g}, beta = {beta:g} (scale: |Re sigma_trailing| = the "
                    "tension + bending damping)", predicted=predicted, measured=measured,
                    scale=scale, tolerance=0.4,
                    reason="the theory keeps one Fourier mode on a half, without mode or "
                    "half coupling and ends; its operator asymptotics (D.8) err by 0.4-0.6 at "
                    "wavenumber 4 pi k ~ 12-25 (tests/theory/test_operators.py); the thesis "
                    "also found the simulations less damped",
                    note=f"Im sigma measured {run.sigma[half].imag:.3g}, theory "
                    f"{np.imag(_theory(k, beta, half)):.3g}",
                    error_indicator={key: round(float(v), 6) for key, v in
                                     run.error_indicator.items()},
                    resolution=run.resolution))
    beta = RATE_BETAS["b1e-4"]
    rates = [float(np.real(_measured(k, beta, res["N"]).sigma["leading"])) for k in KSTAR_KS]
    parts.append(Part(
        suffix="b1e-4.kstar", quantity="critical wavenumber k* of the leading half at "
        "beta = 1e-4 (measured: zero of Re sigma interpolated between k = 2 and 2.5)",
        predicted=float(critical_wavenumber(beta, STIFFNESS)),
        measured=_leading_zero(KSTAR_KS, rates), tolerance=0.2,
        reason="same single-mode approximation; the measured band is wider because the "
        "simulations are less damped", resolution={"N": res["N"]}))
    parts.append(Part(
        suffix="upward", quantity="fraction of decaying trailing-half and growing "
        "leading-half perturbations that travel upward (phase velocity < 0)",
        predicted=1.0, measured=float(np.mean(upward)), tolerance=0.0,
        reason="qualitative: Im sigma > 0 for every k in eq. 4.64-4.66",
        resolution={"N": res["N"]}))
    return parts


COSINE_KS = np.arange(0.5, 10.01, 0.5)   # the cosine basis cos(4 pi k s) on a half


def _dominant_cosine(beta, ks=COSINE_KS):
    """The k of the largest |projection| of phi_1 on cos(4 pi k s) over s in (1/2, 1)."""
    s = np.linspace(0.5, 1.0, 2001)
    phi = np.real(sedimentation_modes(beta, EPSILON, n_modes=1).mode(0, s))
    proj = [abs(np.trapezoid(phi * np.cos(4 * np.pi * k * s), s)) for k in ks]
    return float(ks[int(np.argmax(proj))])


@cache
def _sequence(beta, N, dt, t_end):
    return buckling_sequence(beta, "nonlocal", EPSILON, N=N, dt=dt, t_end=t_end,
                             linear_cap=LINEAR_CAP)


def _linear_stage_ratio(seq):
    """Leading/trailing amplitude ratio when the leading half first reaches LINEAR_CAP."""
    i = int(np.argmax(seq.half_amplitude[:, 1] > LINEAR_CAP))
    return float(seq.half_amplitude[i, 1] / seq.half_amplitude[i, 0]), float(seq.t[i])


@claim("ch4.buckling.modes", reference="thesis eq. 4.68-4.70, figs. 4.8, 4.9, 4.11, 4.12",
       resolutions=MODES)
def modes_claim(res):
    """The most unstable eigenvalue of the local problem (4.69) is the growth rate of a
    perturbed filament in the local solver; sigma_1 and sigma_2 merge near beta = 2.5e-4;
    phi_1's dominant wavenumber on the leading half is k_m; buckling sequences grow in the
    leading half as upward travelling waves."""
    parts = []
    for label, beta in MODE_BETAS.items():
        modes = sedimentation_modes(beta, EPSILON, n_modes=2)
        run = sedimentation_mode_growth(beta, "local", EPSILON, N=res["N"], dt=res["dt"])
        parts.append(Part(
            suffix=f"{label}.sigma1", quantity=f"Re sigma_1 at beta = {beta:g} vs the late "
            "growth rate of |u| in the local solver", predicted=float(np.real(
                modes.eigenvalues[0])), measured=run.growth_rate, tolerance=5e-3,
            reason="second-order grid error (1e-3 at N = 65, measured against N = 129) and "
            "the decaying sigma_2 component in the fit window (exp(-(sigma_1 - sigma_2) t))",
            error_indicator={**{k: round(float(v), 6) for k, v in run.error_indicator.items()},
                             "eigen_drift": float(modes.errors[0])},
            resolution=run.resolution))
    merging = sedimentation_merging_beta(EPSILON)
    parts.append(Part(
        suffix="merging", quantity="beta below which sigma_1, sigma_2 are a complex pair "
        "(predicted: the thesis's quote)", predicted=QUOTED_MERGING, measured=float(merging),
        tolerance=0.05, reason="the thesis reads the value off its fig. 4.11-4.12 "
        "(second-order finite differences; quoted to two digits)",
        resolution={"method": "galerkin", "rtol": 1e-8}))
    for label, beta in WAVENUMBER_BETAS.items():
        parts.append(Part(
            suffix=f"{label}.wavenumber", quantity=f"dominant cos(4 pi k s) content of phi_1 "
            f"on the leading half at beta = {beta:g} vs k_m of eq. 4.66",
            predicted=float(most_unstable_wavenumber(beta, STIFFNESS)),
            measured=_dominant_cosine(beta), tolerance=0.15,
            reason="read on a grid of spacing 1/2; k_m neglects the k-dependence of the "
            "logarithm, which shifts the true maximum by 3-5 % "
            f"({float(max_growth_wavenumber(beta, EPSILON, stiffness=STIFFNESS)):.3f})",
            resolution={"method": "galerkin", "cosine_ks": "0.5, 1, ..., 10"}))
    seq_res = SEQUENCE["quick" if res["N"] <= 65 else "paper"]
    for label, beta in SEQUENCE_BETAS.items():
        seq = _sequence(beta, seq_res["N"], seq_res["dt"], seq_res["t_end"])
        ratio, t_cap = _linear_stage_ratio(seq)
        common = dict(error_indicator={"max_length_error": seq.error_indicator.get(
            "max_length_error"), "stop": seq.stop_reason or "t_end"},
            resolution=seq.resolution)
        parts.append(Part(
            suffix=f"{label}.leading", quantity=f"buckling at beta = {beta:g} is in the "
            f"leading half (1: leading/trailing amplitude > 5 when the leading half reaches "
            f"{LINEAR_CAP:g})", predicted=1.0, measured=float(ratio > 5.0), tolerance=0.0,
            reason="qualitative (figs. 4.8-4.9): compression only on s in (1/2, 1)",
            note=f"ratio {ratio:.1f} at t = {t_cap:.4f}", **common))
        parts.append(Part(
            suffix=f"{label}.upward", quantity=f"the leading-half perturbation at beta = "
            f"{beta:g} travels upward (1: phase velocity < 0)", predicted=1.0,
            measured=float(seq.phase_velocity < 0), tolerance=0.0,
            reason="qualitative (figs. 4.8-4.9, Im sigma > 0 in eq. 4.66)",
            note=f"phase velocity {seq.phase_velocity:.3g}", **common))
    return parts


# -- figures -------------------------------------------------------------------------------
def _sequence_figure(beta, fidelity):
    plt = pyplot()
    res = SEQUENCE[fidelity]
    seq = _sequence(beta, res["N"], res["dt"], res["t_end"])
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
            ax.plot(k_line, np.real(_theory(k_line, beta, half)), "k" + style,
                    label=rf"eq. 4.62, $\beta = {beta:g}$")
            sim = [np.real(_measured(k, beta, N).sigma[half]) for k in k_sim]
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
    b.plot(1 / few, [_dominant_cosine(x) for x in few], "o", mfc="none",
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
