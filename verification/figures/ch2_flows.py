"""Chapter 2 figures: a filament in shear (thesis figs. 2.5-2.7).

Simulation symbols come from the same cached runs as the claims of
:mod:`verification.claims.ch2_flows`; lines are the rigid-rod theory of section 2.5.1
(:mod:`theory.shear`).
"""

from __future__ import annotations

import numpy as np

from theory.shear import rod_angle, rod_tension

from ..claims.ch2_flows import (
    BUCKLING,
    BUCKLING_MU_BAR,
    BUCKLING_T_END,
    ROD,
    ROD_ANGLES,
    ROD_T_END,
    buckling_run,
    rod_orientation,
    rod_run,
)
from ..constants import EPSILON
from ..figure_output import pyplot
from ..registry import figure

__all__ = ["fig2_5", "fig2_6", "fig2_7"]

@figure("fig2.5", title="Angle of a straight filament in shear (thesis fig. 2.5)")
def fig2_5(fidelity):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5, 3.6))
    for (label, theta0), marker in zip(ROD_ANGLES.items(), "os", strict=True):
        run = rod_run(ROD[fidelity], theta0)
        t = np.linspace(0, ROD_T_END, 400)
        ax.plot(t, rod_angle(t, theta0), "k-", lw=1)
        every = max(1, len(run.t) // 25)
        pretty = label.replace("pi", r"\pi/")
        ax.plot(run.t[::every], rod_orientation(run, theta0)[::every], marker, mfc="none",
                label=rf"$\theta_0 = {pretty}$")
    ax.set(xlabel="$t$ (units of $1/\\dot\\gamma$)", ylabel=r"$\theta$")
    ax.legend(title="simulation; lines: eq. 2.30")
    fig.tight_layout()
    return fig


@figure("fig2.6", title="Buckling of a flexible filament in shear, mu_bar = 4e5 (fig. 2.6)")
def fig2_6(fidelity):
    plt = pyplot()
    run = buckling_run(BUCKLING[fidelity], BUCKLING_MU_BAR["high"])
    times = np.linspace(0, BUCKLING_T_END, 9)
    fig, axes = plt.subplots(1, len(times), figsize=(13, 1.9))
    for ax, t in zip(axes, times, strict=True):
        x = run.x[np.argmin(np.abs(run.t - t))]
        x = x - x.mean(axis=0)
        ax.plot(x[:, 0], x[:, 1], "k-")
        ax.set(xlim=(-0.6, 0.6), ylim=(-0.6, 0.6), aspect="equal", xticks=[], yticks=[],
               title=f"t = {t:.1f}")
    fig.tight_layout()
    return fig


@figure("fig2.7", title="Tension in a buckling filament vs the rigid rod (thesis fig. 2.7)")
def fig2_7(fidelity):
    plt = pyplot()
    mu_bar = BUCKLING_MU_BAR["high"]
    run = buckling_run(BUCKLING[fidelity], mu_bar)
    theta = rod_orientation(run, ROD_ANGLES["17pi18"])
    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    for t, color in zip((2.0, 3.0, 4.0, 5.0), ("C0", "C1", "C2", "C3"), strict=True):
        i = int(np.argmin(np.abs(run.t - t)))
        ax.plot(run.s, run.tension[i], color=color, label=f"t = {run.t[i]:.1f}")
        ax.plot(run.s, rod_tension(run.s, theta[i], mu_bar, EPSILON), "--", color=color)
    ax.set(xlabel="$s$", ylabel="$T(s)$")
    ax.legend(title="dashed: rigid rod,\neq. 2.28", fontsize=8, loc="upper left",
              bbox_to_anchor=(1.02, 1.0))
    fig.tight_layout()
    return fig
