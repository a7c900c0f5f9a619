"""Chapter 4 figures: sedimenting filaments (thesis figs. 4.2, 4.3, 4.5, 4.6).

Simulation symbols come from the same cached runs as the claims of
:mod:`verification.claims.ch4_sedimentation`; lines are the theory of section 4.3
(:mod:`theory.sedimentation`).
"""

from __future__ import annotations

import numpy as np

from theory import sedimentation as sed

from ..claims.ch4_sedimentation import (
    HORSESHOE_BETAS,
    LINEAR_BETAS,
    ROTATION,
    ROTATION_ANGLES,
    ROTATION_BETA,
    SHAPE,
    measured_kinematics,
    rotation_run,
    terminal_deflection,
)
from ..constants import EPSILON, STIFFNESS
from ..figure_output import pyplot
from ..measurements.filament_runs import sedimentation
from ..registry import figure

__all__ = ["FIG42_BETA", "FIG42_THETA0", "FIG42_T_END", "fig4_2", "fig4_3", "fig4_5", "fig4_6"]

FIG42_BETA, FIG42_THETA0, FIG42_T_END = 0.02, np.pi / 64, 2.0   # thesis fig. 4.2a-b
LABELS = {"pi4": r"$\pi/4$", "pi16": r"$\pi/16$", "pi64": r"$\pi/64$"}


@figure("fig4.2", title="Trajectory, shapes and terminal horseshoes (thesis fig. 4.2)")
def fig4_2(fidelity):
    plt = pyplot()
    res = SHAPE[fidelity]
    run = sedimentation(FIG42_BETA, FIG42_THETA0, res["N"], res["dt"], FIG42_T_END,
                        interval=FIG42_T_END / 200)
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(12, 4))
    a.plot(run.midpoint[:, 0], run.midpoint[:, 1], "k-")
    picks = np.linspace(0, len(run.t) - 1, 6).astype(int)
    a.plot(run.midpoint[picks, 0], run.midpoint[picks, 1], "ro")
    a.set(xlabel="$x$", ylabel="$y$", title=rf"(a) $\beta$ = {FIG42_BETA}, "
          r"$\theta_0 = \pi/64$")
    shades = plt.cm.viridis(np.linspace(0.0, 0.9, len(picks)))
    for i, color in zip(picks, shades, strict=True):
        x = run.x[i] - run.midpoint[i]
        b.plot(x[:, 0], x[:, 1], color=color, label=f"t = {run.t[i]:.2f}")
    b.set(aspect="equal", xlim=(-0.6, 0.6), ylim=(-0.6, 0.6), xlabel="$x - X$",
          ylabel="$y - Y$", title="(b) shapes in the midpoint frame")
    b.legend(fontsize=7)
    for beta in (0.02, *HORSESHOE_BETAS):
        shape_run, _, _ = terminal_deflection(res, beta)
        x = shape_run.x[-1] - shape_run.midpoint[-1]
        c.plot(x[:, 0], x[:, 1], label=rf"$\beta$ = {beta:g}")
    c.set(aspect="equal", xlim=(-0.55, 0.55), ylim=(-0.1, 0.6), xlabel="$x - X$",
          ylabel="$y - Y$", title="(c) terminal shapes")
    c.legend(fontsize=7, loc="upper center", ncol=2)
    fig.tight_layout()
    return fig


@figure("fig4.3", title="Terminal shape and maximum deflection (thesis fig. 4.3)")
def fig4_3(fidelity):
    plt = pyplot()
    res = SHAPE[fidelity]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.8))
    s = np.linspace(0, 1, 201)
    a.plot(s, sed.shape(s, STIFFNESS), "k-", label="eq. 4.37")
    for beta, marker in ((8.0, "o"), (0.02, "^")):
        run, d, _ = terminal_deflection(res, beta)
        a.plot(run.s[::2], beta * d[::2], marker, mfc="none", label=rf"$\beta$ = {beta:g}")
    a.set(xlabel="$s$", ylabel=r"$\beta\, h(s)$", title="(a)")
    a.legend()
    betas = np.array(LINEAR_BETAS + HORSESHOE_BETAS)
    dmax = [terminal_deflection(res, beta)[1].max() for beta in betas]
    inv = np.geomspace(0.1, 1e3, 200)
    b.plot(inv, sed.terminal_max_deflection(1 / inv, STIFFNESS), "k-", label="eq. 4.37")
    b.plot(inv, sed.terminal_max_deflection(1 / inv, STIFFNESS, length_preserving=True),
           "k--", label="rescaled to unit length")
    b.plot(1 / betas, dmax, "o", mfc="none", label="simulation")
    b.set(xscale="log", yscale="log", xlabel=r"$1/\beta$", ylabel=r"$\tilde d$", title="(b)",
          ylim=(1e-4, 1.0))
    b.legend()
    fig.tight_layout()
    return fig


@figure("fig4.5", title="Orientation and velocity at beta = 2 (thesis fig. 4.5)")
def fig4_5(fidelity):
    plt = pyplot()
    res = ROTATION[fidelity]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    args = (ROTATION_BETA, EPSILON, STIFFNESS)
    for (suffix, theta0), marker in zip(ROTATION_ANGLES.items(), "o^s", strict=True):
        run = rotation_run(res, theta0)
        theta, Ux, Vy = measured_kinematics(run)
        t = run.t
        Ux_th, Vy_th = sed.velocities(t, theta0, *args)
        every = max(1, len(t) // 30)
        for ax, sim, th in zip(axes, (theta, Ux, -Vy),
                               (sed.orientation(t, theta0, *args), Ux_th, -Vy_th), strict=True):
            ax.plot(t, th, "k-", lw=1)
            ax.plot(t[1:-1:every], sim[1:-1:every], marker, mfc="none", ms=4,
                    label=rf"$\theta_0$ = {LABELS[suffix]}")
    for ax, ylabel, title in zip(axes, (r"$\theta$", "$U_x$", "$-V_y$"), "abc", strict=True):
        ax.set(xlabel="$t$", ylabel=ylabel, title=f"({title})")
    axes[0].legend()
    fig.tight_layout()
    return fig


@figure("fig4.6", title="Trajectories and cloud spreading (thesis fig. 4.6)")
def fig4_6(fidelity):
    plt = pyplot()
    res = ROTATION[fidelity]
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(13, 4.2))
    args = (ROTATION_BETA, EPSILON, STIFFNESS)
    for (suffix, theta0), marker in zip(ROTATION_ANGLES.items(), "o^s", strict=True):
        run = rotation_run(res, theta0)
        X, Y = sed.trajectory(run.t, theta0, *args)
        a.plot(X, Y, "k-", lw=1)
        every = max(1, len(run.t) // 25)
        a.plot(run.midpoint[::every, 0], run.midpoint[::every, 1], marker, mfc="none", ms=4,
               label=rf"$\theta_0$ = {LABELS[suffix]}")
    widest = float(sed.terminal_drift(ROTATION_BETA, 1e-12, EPSILON, STIFFNESS))
    a.axvline(widest, color="k", ls="--", lw=1)
    a.set(xlabel="$X$", ylabel="$Y$", title=rf"(a) $\beta$ = {ROTATION_BETA:g}")
    a.legend(fontsize=8)
    t = np.linspace(0, 60, 400)
    for beta, color in ((1.0, "C0"), (2.0, "C1"), (5.0, "C2"), (10.0, "C3"), (1e3, "k")):
        for sign in (1, -1):
            X, Y = sed.trajectory(t, sign * np.pi / 4, beta, EPSILON, STIFFNESS)
            b.plot(X, Y, color=color, lw=1, label=rf"$\beta$ = {beta:g}" if sign > 0 else None)
    b.set(xlabel="$X$", ylabel="$Y$", title=r"(b) $\theta_0 = \pm\pi/4$", xlim=(-150, 150))
    b.legend(fontsize=7)
    t = np.linspace(0, 400, 800)
    for theta0 in np.linspace(-np.pi / 2, np.pi / 2, 41):
        X, Y = sed.trajectory(t, theta0, 10.0, EPSILON, STIFFNESS)
        c.plot(X, Y, "k-", lw=0.5)
    wide = float(sed.terminal_drift(10.0, 1e-12, EPSILON, STIFFNESS))
    for sign in (1, -1):
        c.axvline(sign * wide, color="r", ls="--", lw=1)
    c.set(xlabel="$X$", ylabel="$Y$", title=r"(c) $\beta$ = 10, $\theta_0 \in [-\pi/2, \pi/2]$")
    fig.tight_layout()
    return fig
