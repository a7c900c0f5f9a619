"""Chapter 4 buckling claims: linear stability of a sedimenting flexible filament
(section 4.4, figs. 4.8-4.12).

Predictions: the single-wavenumber dispersion relation (4.62)-(4.67)
(:func:`theory.sedimentation_buckling.growth_rate`) and the local eigenproblem (4.69)-(4.70)
(:func:`theory.eigen.sedimentation_modes`). Measurements: the filament solver, spheroidal
thickness, B = 1 (the thesis's simulations), epsilon = 0.01
(:mod:`verification.measurements.sedimentation_buckling`). The figures
(:mod:`verification.figures.ch4_sedimentation_buckling`) reuse the measurements through
:func:`measured_growth_rates`, :func:`sequence_run` and :func:`dominant_cosine`.
"""

from __future__ import annotations

import numpy as np

from theory.eigen import sedimentation_merging_beta, sedimentation_modes
from theory.sedimentation_buckling import (
    critical_wavenumber,
    growth_rate,
    max_growth_wavenumber,
    most_unstable_wavenumber,
)

from ..constants import EPSILON, STIFFNESS
from ..measurements import cached
from ..measurements.deflections import HALVES
from ..measurements.sedimentation_buckling import (
    buckling_sequence,
    sedimentation_half_growth_rates,
    sedimentation_mode_growth,
)
from ..registry import Part, claim

__all__ = ["RATE_BETAS", "RATE_KS", "KSTAR_KS", "MODE_BETAS", "WAVENUMBER_BETAS",
           "SEQUENCE_BETAS", "QUOTED_MERGING", "LINEAR_CAP", "GROWTH", "MODES", "SEQUENCE",
           "COSINE_KS", "theory_growth_rate", "measured_growth_rates", "dominant_cosine",
           "sequence_run", "growth_rate_claim", "modes_claim"]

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


def theory_growth_rate(k, beta, half):
    """Complex growth rate on ``half`` of the full dispersion relation (4.62)-(4.66)."""
    return growth_rate(k, beta, EPSILON, half=half, stiffness=STIFFNESS, form="full")


@cached
def measured_growth_rates(k, beta, N):
    """The non-local solver's rates of cos(4 pi k s) on each half at grid ``N`` (cached)."""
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
            run = measured_growth_rates(k, beta, res["N"])
            scale = float(abs(np.real(theory_growth_rate(k, beta, "trailing"))))
            for half in HALVES:
                predicted = float(np.real(theory_growth_rate(k, beta, half)))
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
                    f"{np.imag(theory_growth_rate(k, beta, half)):.3g}",
                    error_indicator={key: round(float(v), 6) for key, v in
                                     run.error_indicator.items()},
                    resolution=run.resolution))
    beta = RATE_BETAS["b1e-4"]
    rates = [float(np.real(measured_growth_rates(k, beta, res["N"]).sigma["leading"]))
             for k in KSTAR_KS]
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


def dominant_cosine(beta, ks=COSINE_KS):
    """The k of the largest |projection| of phi_1 on cos(4 pi k s) over s in (1/2, 1)."""
    s = np.linspace(0.5, 1.0, 2001)
    phi = np.real(sedimentation_modes(beta, EPSILON, n_modes=1).mode(0, s))
    proj = [abs(np.trapezoid(phi * np.cos(4 * np.pi * k * s), s)) for k in ks]
    return float(ks[int(np.argmax(proj))])


@cached
def sequence_run(beta, N, dt, t_end):
    """The non-local buckling sequence from cos(4 pi s) at ``beta`` (cached)."""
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
            measured=dominant_cosine(beta), tolerance=0.15,
            reason="read on a grid of spacing 1/2; k_m neglects the k-dependence of the "
            "logarithm, which shifts the true maximum by 3-5 % "
            f"({float(max_growth_wavenumber(beta, EPSILON, stiffness=STIFFNESS)):.3f})",
            resolution={"method": "galerkin", "cosine_ks": "0.5, 1, ..., 10"}))
    seq_res = SEQUENCE["quick" if res["N"] <= 65 else "paper"]
    for label, beta in SEQUENCE_BETAS.items():
        seq = sequence_run(beta, seq_res["N"], seq_res["dt"], seq_res["t_end"])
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
