r"""Chapter 5 figures: stability of a sedimenting suspension of weakly flexible fibers
(thesis figs. 5.1-5.3, 5.5-5.9).

Symbols are spectral solutions of the full eigenvalue problem (5.25) on the sphere of
orientations, :func:`theory.sphere.growth_rate` (spherical harmonics to degree ``M``), taken
from the cache of :mod:`verification.measurements.suspension_spectral` that the chapter 5
claims share (:math:`\epsilon = 0.01`, :math:`\mathcal N = 1`). Lines are the theory of
:mod:`theory.suspension`: the base state (5.19), the base-state dispersion relation (5.44),
its long-wave limit (5.41) and marginal wavenumber (5.46); and of
:mod:`theory.suspension_direct_effects`: the first-order direct effects of Brownian motion
(5.66) and flexibility (5.67), and the regimes of the phase diagram. Growth rates
:math:`\sigma = \omega_I/\omega_m` and wavenumbers :math:`k^* = k/k_m` are scaled by the
isotropic rigid-rod values (5.30, 5.34); :math:`\eta = A\,Pe/4\lambda_3\beta`.

Convergence mask
    A spectral point is drawn only when it is resolved at its truncation
    (:attr:`theory.sphere.SphereGrowthRate.resolved`: the indicator
    :math:`|\sigma(M) - \sigma(M+6)|` is at most 1e-2 and :math:`\sigma` does not exceed
    the bound :math:`\sqrt{5/2}` of the perfectly aligned rigid suspension (5.38) by more
    than that). Unresolved are very anisotropic base states (:math:`\eta \gtrsim M^2`,
    whose width :math:`(4\eta)^{-1/2}` degree ``M`` cannot represent) and large
    :math:`k^*` at large :math:`\eta`. Each figure states how many points it omitted.
"""

from __future__ import annotations

import numpy as np

from theory import suspension as sus
from theory import suspension_direct_effects as effects
from theory import suspension_dispersion as dispersion

from ..constants import EPSILON, THESIS_M
from ..constants import VOLUME_FRACTION as N
from ..figure_output import pyplot
from ..measurements.suspension_spectral import Pe_for, beta_for, spectral_sigma
from ..registry import figure

__all__ = ["SPECTRAL", "fig5_1", "fig5_2", "fig5_3", "fig5_5", "fig5_6", "fig5_7", "fig5_8",
           "fig5_9"]

#: Truncation degree and grids per fidelity; ``paper`` uses the thesis's M = 30.
SPECTRAL = {
    "quick": {"M": 20, "n_k": 7, "per_decade": 1, "n_line": 60},
    "paper": {"M": THESIS_M, "n_k": 25, "per_decade": 4, "n_line": 200},
}

FIG51_ETAS = (0.0, 0.5, 1.0, 2.0, 5.0, 10.0)
FIG52_PE, FIG52_BETAS = 1e6, (1000.0, 100.0, 10.0)
FIG5_K_MAX = 4.0                       # k* range of the wavenumber sweeps (figs. 5.2, 5.6)
FIG53_PES = (1e8, 1e7, 1e6, 1e5)
FIG55_ETAS = (0.0, 0.5, 1.0, 2.0, 5.0, 20.0, 1e3)
FIG56_CASES = {"a": ((0.1, 1e3), (1.0, 1e4), (10.0, 1e5)),
               "b": ((0.1, 1e4), (1.0, 1e5), (10.0, 1e6))}
FIG57_BETA, FIG57_PE_RANGE = 1e6, (1e3, 1e8)
FIG58_PES = (1e8, 1e7, 1e6, 1e5, 1e4, 1e3)
BETA_RANGE = (1e-1, 1e7)               # the beta sweeps of figs. 5.3 and 5.8
PHASE_BETA, PHASE_PE = (1e-2, 1e6), (1e2, 1e8)      # thesis fig. 5.9
PHASE_ETAS = (1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4)
MARKERS = ("s", "o", "D", "^", "X", "*")            # thesis: square, circle, diamond, ...
TRIO = ("D", "^", "o")                              # figs. 5.2, 5.6: diamond, triangle, circle


def _decades(lo, hi, per_decade):
    """Log-spaced grid with ``per_decade`` points a decade, exactly on the decades."""
    n = int(round(per_decade * np.log10(hi / lo))) + 1
    return np.geomspace(lo, hi, n)


def _spectral(k_stars, beta, Pe, M):
    """(k_stars, sigma, ok) of the cached spectral runs, ``ok`` the convergence mask."""
    k_stars = np.atleast_1d(np.asarray(k_stars, dtype=float))
    sigma, resolved = spectral_sigma(k_stars, beta, Pe, M)
    return k_stars, sigma, resolved


def _omitted_note(ax, omitted, M):
    if omitted:
        ax.text(0.02, 0.02, f"{omitted} unconverged point(s) at M = {M} omitted",
                transform=ax.transAxes, fontsize=7, color="0.4")


def _sweep_k(eta, n):
    """Wavenumber grid of a sweep: [0, min(1.25 k_m*(eta), FIG5_K_MAX)]."""
    return np.linspace(0.0, min(1.25 * float(dispersion.marginal_wavenumber(eta)), FIG5_K_MAX), n)


def _k_sweep_panel(ax, cases, res, *, line_color=None):
    """Spectral sigma(k*) symbols and base-state lines (5.44) for (beta, Pe) cases
    (one line per case, in the symbols' colour unless ``line_color`` is given)."""
    omitted = 0
    for (beta, Pe), marker in zip(cases, TRIO, strict=True):
        eta = float(sus.anisotropy_parameter(Pe, beta, EPSILON))
        k, sigma, ok = _spectral(_sweep_k(eta, res["n_k"]), beta, Pe, res["M"])
        omitted += int(np.sum(~ok))
        points = ax.plot(k[ok], sigma[ok], marker, mfc="none",
                         label=rf"$\beta = {beta:g}$, $Pe = 10^{{{np.log10(Pe):.0f}}}$ "
                               rf"($\eta$ = {eta:.3g})")
        k_line = np.linspace(0.0, FIG5_K_MAX, res["n_line"])
        if line_color is None or marker == TRIO[0]:
            ax.plot(k_line, dispersion.growth_rate(k_line, eta), "-",
                    color=line_color or points[0].get_color(),
                    label="eq. 5.44" if line_color else None)
    ax.axhline(0.0, color="0.7", lw=0.5)
    ax.set(xlabel="$k^*$", ylabel=r"$\sigma$", xlim=(0, FIG5_K_MAX))
    ax.legend(fontsize=7)
    _omitted_note(ax, omitted, res["M"])


@figure("fig5.1", title="Base-state orientation distribution Psi_0(theta) (thesis fig. 5.1)")
def fig5_1(fidelity):
    plt = pyplot()
    theta = np.linspace(0.0, np.pi, SPECTRAL[fidelity]["n_line"] + 1)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for eta in FIG51_ETAS:
        ax.plot(theta, sus.base_state(theta, eta), label=rf"$\eta$ = {eta:g}")
    ax.set(xlabel=r"$\theta$", ylabel=r"$\Psi_0(\theta)$", xlim=(0, np.pi),
           title=r"eq. 5.19, $\eta = A\,Pe/4\lambda_3\beta$")
    ax.set_xticks([0, np.pi / 4, np.pi / 2, 3 * np.pi / 4, np.pi],
                  ["0", r"$\pi/4$", r"$\pi/2$", r"$3\pi/4$", r"$\pi$"])
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


@figure("fig5.2", title="Spectral growth rate sigma(k*) at Pe = 1e6 vs eq. 5.44 "
                        "(thesis fig. 5.2)")
def fig5_2(fidelity):
    plt = pyplot()
    res = SPECTRAL[fidelity]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    _k_sweep_panel(ax, [(beta, FIG52_PE) for beta in FIG52_BETAS], res)
    ax.set_title(rf"symbols: spectral (M = {res['M']}); lines: eq. 5.44", fontsize=9)
    fig.tight_layout()
    return fig


def _beta_sweep(Pe, res):
    """(beta, eta, sigma_m, ok) of the zero-wavenumber spectral sweep at one Pe."""
    betas = _decades(*BETA_RANGE, res["per_decade"])
    sig, ok = [], []
    for beta in betas:
        _, s, good = _spectral(0.0, beta, Pe, res["M"])
        sig.append(s[0])
        ok.append(good[0])
    eta = sus.anisotropy_parameter(Pe, betas, EPSILON)
    return betas, eta, np.array(sig), np.array(ok)


def _pe_label(Pe):
    return rf"$Pe = 10^{{{np.log10(Pe):.0f}}}$"


@figure("fig5.3", title="Zero-wavenumber growth rate vs beta and vs eta (thesis fig. 5.3)")
def fig5_3(fidelity):
    plt = pyplot()
    res = SPECTRAL[fidelity]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    omitted = 0
    for Pe, marker in zip(FIG53_PES, MARKERS, strict=False):
        betas, eta, sig, ok = _beta_sweep(Pe, res)
        omitted += int(np.sum(~ok))
        a.semilogx(betas[ok], sig[ok], marker + "-", mfc="none", lw=0.6, label=_pe_label(Pe))
        b.semilogx(eta[ok], sig[ok], marker, mfc="none", label=_pe_label(Pe))
    a.axhline(1.0, color="0.6", ls=":", lw=0.8)
    a.set(xlabel=r"$\beta$", ylabel=r"$\sigma_m$", title="(a)")
    a.legend(fontsize=8)
    eta_line = np.geomspace(1e-4, 1e4, res["n_line"])
    b.semilogx(eta_line, dispersion.long_wave_growth_rate(eta_line), "k-", label="eq. 5.41")
    b.set(xlabel=r"$\eta = A\,Pe/4\lambda_3\beta$", ylabel=r"$\sigma_m$", xlim=(1e-4, 1e4),
          title=f"(b) symbols: spectral, M = {res['M']}")
    b.legend(fontsize=8)
    _omitted_note(b, omitted, res["M"])
    fig.tight_layout()
    return fig


@figure("fig5.5", title="Base-state dispersion relation, sigma_m(eta) and k_m*(eta) "
                        "(thesis fig. 5.5)")
def fig5_5(fidelity):
    plt = pyplot()
    n = SPECTRAL[fidelity]["n_line"]
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(14, 4))
    k = np.linspace(0.0, 3.0, n)
    for eta in FIG55_ETAS:
        a.plot(k, dispersion.growth_rate(k, eta), label=rf"$\eta$ = {eta:g}")
    a.axhline(dispersion.ALIGNED_GROWTH_RATE, color="k", ls="--", lw=0.8,
              label=r"$\sqrt{5/2}$ (eq. 5.38)")
    a.set(xlabel="$k^*$", ylabel=r"$\sigma$", xlim=(0, 3), ylim=(0, 1.7),
          title="(a) eq. 5.44")
    a.legend(fontsize=7)
    eta = np.geomspace(1e-3, 1e4, n)
    b.semilogx(eta, dispersion.long_wave_growth_rate(eta), "k-")
    for level in (1.0, dispersion.ALIGNED_GROWTH_RATE):
        b.axhline(level, color="0.6", ls=":", lw=0.8)
    b.set(xlabel=r"$\eta$", ylabel=r"$\sigma_m$", title=r"(b) $\sigma_m(\eta)$, eq. 5.41")
    c.loglog(eta, dispersion.marginal_wavenumber(eta), "k-", label="eq. 5.46")
    c.loglog(eta, np.sqrt(4.0 * eta / 3.0), "k:", lw=0.8, label=r"$\sqrt{4\eta/3}$")
    c.set(xlabel=r"$\eta$", ylabel=r"$k_m^*$", title=r"(c) $k_m^*(\eta)$, eq. 5.46")
    c.legend(fontsize=8)
    fig.tight_layout()
    return fig


@figure("fig5.6", title="Suppression by flexibility at fixed eta (thesis fig. 5.6)")
def fig5_6(fidelity):
    plt = pyplot()
    res = SPECTRAL[fidelity]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, (panel, cases) in zip(axes, FIG56_CASES.items(), strict=True):
        _k_sweep_panel(ax, cases, res, line_color="k")
        eta = float(sus.anisotropy_parameter(cases[0][1], cases[0][0], EPSILON))
        ax.set_title(rf"({panel}) $\eta$ = {eta:.3g}; spectral M = {res['M']}, "
                     "line eq. 5.44", fontsize=9)
    fig.tight_layout()
    return fig


@figure("fig5.7", title="Suppression by Brownian motion at beta = 1e6 (thesis fig. 5.7)")
def fig5_7(fidelity):
    plt = pyplot()
    res = SPECTRAL[fidelity]
    pes = _decades(*FIG57_PE_RANGE, res["per_decade"])
    runs = [_spectral(0.0, FIG57_BETA, Pe, res["M"]) for Pe in pes]
    sig = np.array([r[1][0] for r in runs])
    ok = np.array([r[2][0] for r in runs])
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.semilogx(pes[ok], sig[ok], "o", mfc="none", label=f"spectral, M = {res['M']}")
    line = np.geomspace(*FIG57_PE_RANGE, res["n_line"])
    eta = sus.anisotropy_parameter(line, FIG57_BETA, EPSILON)
    ax.semilogx(line, effects.brownian_max_growth_rate(line, eta, EPSILON, N), "k-",
                label="eq. 5.66")
    ax.set(xlabel="$Pe$", ylabel=r"$\sigma_m$", title=r"$\beta = 10^{6}$")
    ax.legend(fontsize=8)
    _omitted_note(ax, int(np.sum(~ok)), res["M"])
    fig.tight_layout()
    return fig


@figure("fig5.8", title="Suppression by flexibility: sigma_m vs beta (thesis fig. 5.8)")
def fig5_8(fidelity):
    plt = pyplot()
    res = SPECTRAL[fidelity]
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    omitted = 0
    line = np.geomspace(*BETA_RANGE, res["n_line"])
    for Pe, marker in zip(FIG58_PES, MARKERS, strict=True):
        betas, _, sig, ok = _beta_sweep(Pe, res)
        omitted += int(np.sum(~ok))
        points = ax.semilogx(betas[ok], sig[ok], marker, mfc="none", label=_pe_label(Pe))
        eta = sus.anisotropy_parameter(Pe, line, EPSILON)
        ax.semilogx(line, effects.flexible_max_growth_rate(line, eta, EPSILON, N), "-", lw=0.8,
                    color=points[0].get_color())
    ax.set(xlabel=r"$\beta$", ylabel=r"$\sigma_m$", ylim=(0.0, 1.7),
           title=f"symbols: spectral (M = {res['M']}); lines: eq. 5.67")
    ax.legend(fontsize=8)
    _omitted_note(ax, omitted, res["M"])
    fig.tight_layout()
    return fig


@figure("fig5.9", title="Phase diagram of the maximum growth rate in (beta, Pe) "
                        "(thesis fig. 5.9)")
def fig5_9(fidelity):
    plt = pyplot()
    res = SPECTRAL[fidelity]
    betas = _decades(*PHASE_BETA, res["per_decade"])
    pes = _decades(*PHASE_PE, res["per_decade"])
    sig = np.empty((pes.size, betas.size))
    ok = np.empty(sig.shape, dtype=bool)
    for i, Pe in enumerate(pes):
        for j, beta in enumerate(betas):
            _, s, good = _spectral(0.0, beta, Pe, res["M"])
            sig[i, j], ok[i, j] = s[0], good[0]
    fig, ax = plt.subplots(figsize=(7.5, 6))

    # regimes A-E (light shading, from theory.suspension_direct_effects.regime on a fine grid)
    fb, fp = np.meshgrid(np.geomspace(*PHASE_BETA, 241), np.geomspace(*PHASE_PE, 181))
    letters = effects.regime(fb, fp, EPSILON, N)
    names = sorted(effects.REGIMES)
    code = np.searchsorted(names, letters)
    shades = ["#ffffff", "#d9e8f5", "#f7e3c8", "#dcefd6", "#ead8ee"]
    ax.contourf(fb, fp, code, levels=np.arange(len(names) + 1) - 0.5, colors=shades,
                alpha=0.8)
    for n, letter in enumerate(names):
        inside = code == n
        if inside.any():
            ax.text(np.exp(np.log(fb[inside]).mean()), np.exp(np.log(fp[inside]).mean()),
                    f"({letter})", ha="center", va="center", fontsize=12, weight="bold",
                    color="0.35")

    # lines of constant eta: Pe = 4 lambda3 beta eta / A (slope 1); labelled after layout
    for eta in PHASE_ETAS:
        ax.loglog(PHASE_BETA, [Pe_for(eta, b) for b in PHASE_BETA], "k:", lw=0.7)

    # contours of the spectral sigma_m, unconverged points masked and hatched
    B, P = np.meshgrid(betas, pes)
    cs = ax.contour(B, P, np.ma.masked_array(sig, ~ok), levels=effects.PHASE_CONTOUR_LEVELS,
                    colors="k", linewidths=1.0)
    ax.clabel(cs, fmt="%.2f", fontsize=7)
    if not ok.all():
        ax.contourf(B, P, (~ok).astype(float), levels=[0.5, 1.5], colors="none",
                    hatches=["////"])
    ax.set(xscale="log", yscale="log", xlim=PHASE_BETA, ylim=PHASE_PE, xlabel=r"$\beta$",
           ylabel="$Pe$")
    ax.set_title(rf"$\sigma_m$ contours (spectral, M = {res['M']}); hatched: not converged "
                 f"({int((~ok).sum())} of {ok.size} points)", fontsize=9)
    legend = "\n".join(f"({k}) {v}" for k, v in effects.REGIMES.items())
    fig.text(0.01, 0.005, legend, fontsize=6.5, va="bottom")
    fig.tight_layout(rect=(0, 0.11, 1, 1))
    _label_eta_lines(ax)
    return fig


def _label_eta_lines(ax):
    """Write eta = 10^n along the dotted lines of fig. 5.9, rotated to the line's on-screen
    slope (needs the final axes box, so call it after the layout)."""
    for eta in PHASE_ETAS:
        lo = max(PHASE_BETA[0], beta_for(eta, PHASE_PE[0]))
        hi = min(PHASE_BETA[1], beta_for(eta, PHASE_PE[1]))
        if lo >= hi:
            continue
        b = lo ** 0.25 * hi ** 0.75
        (x0, y0), (x1, y1) = ax.transData.transform([(b, Pe_for(eta, b)),
                                                     (2 * b, Pe_for(eta, 2 * b))])
        ax.text(b, Pe_for(eta, b), rf"$\eta = 10^{{{np.log10(eta):.0f}}}$", fontsize=7,
                rotation=np.degrees(np.arctan2(y1 - y0, x1 - x0)), rotation_mode="anchor",
                ha="center", va="bottom", color="0.25")
