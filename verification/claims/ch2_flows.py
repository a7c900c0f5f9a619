"""Chapter 2 claims: a filament in shear and in extensional flow (sections 2.5.1, 2.6.1).

The solver is the local slender-body model of section 2.5.1 (eq. 2.27), as in the
thesis's simulations of these figures, with epsilon = 0.01
(:mod:`verification.measurements.filament_runs`). The figures of these scenes
(:mod:`verification.figures.ch2_flows`) reuse the runs through :func:`rod_run`,
:func:`buckling_run` and :func:`rod_orientation`.
"""

from __future__ import annotations

import numpy as np

from theory.extension import stretched_tension
from theory.shear import rod_angle, rod_tension

from ..constants import EPSILON, THESIS_N
from ..measurements.compare import worst_point
from ..measurements.filament_runs import extension_steady, shear_rotation
from ..registry import Part, claim

__all__ = ["ROD", "BUCKLING", "EXTENSION", "ROD_ANGLES", "ROD_MU_BAR", "ROD_T_END",
           "BUCKLING_MU_BAR", "BUCKLING_T_END", "rod_run", "rod_orientation", "buckling_run",
           "rod_angle_claim", "rod_tension_claim", "buckling_claim", "extension_tension_claim"]

ROD_MU_BAR = 100.0            # nearly rigid: bending relaxes 100x faster than the shear
ROD_ANGLES = {"17pi18": 17 * np.pi / 18, "10pi18": 10 * np.pi / 18}   # thesis fig. 2.5
ROD_T_END = 20.0
BUCKLING_MU_BAR = {"high": 4e5, "low": 1e3}                        # thesis fig. 2.6
BUCKLING_T_END = 12.0         # 17pi/18 -> about pi/18: one half-turn
STRAIGHT_R = 0.99             # end-to-end distance below this: buckled
TENSION_DEPARTURE = 0.2       # tension off the rigid parabola by more than this: departed

ROD = {"quick": {"N": 17, "dt": 1e-2}, "paper": {"N": THESIS_N, "dt": 1e-4}}
BUCKLING = {"quick": {"N": 64, "dt": 1e-3}, "paper": {"N": THESIS_N, "dt": 1e-4}}
EXTENSION = {"quick": {"N": 17, "dt": 1e-4}, "paper": {"N": THESIS_N, "dt": 1e-5}}


def rod_run(res, theta0):
    """The shear run of the rod claims at resolution ``res`` from ``theta0`` (cached)."""
    return shear_rotation(ROD_MU_BAR, theta0, res["N"], res["dt"], ROD_T_END)


def rod_orientation(run, theta0):
    """Gyration-tensor orientation [eq. 2.32] on the branch of theta0 (it is mod pi)."""
    angle = run.gyration_angle
    return angle + np.pi * np.round((theta0 - angle[0]) / np.pi)


@claim("ch2.shear.rod-angle", reference="thesis eq. 2.30, fig. 2.5", resolutions=ROD,
       trade=[{"N": 17, "dt": dt} for dt in (8e-2, 4e-2, 2e-2, 1e-2, 5e-3)])
def rod_angle_claim(res):
    """A nearly rigid straight filament in shear rotates as theta = acot(t + cot theta0)."""
    parts = []
    for suffix, theta0 in ROD_ANGLES.items():
        run = rod_run(res, theta0)
        predicted, measured = worst_point(rod_angle(run.t, theta0), rod_orientation(run, theta0))
        parts.append(Part(
            suffix=suffix, quantity=f"theta(t), t in [0, {ROD_T_END:g}], worst point "
            "(scale: theta0)", predicted=predicted, measured=measured, scale=theta0,
            tolerance=1e-3, reason="BDF2 time-stepping error O(dt^2), ~1e-4 rad at dt = 1e-2 "
            "(see `trade`); a straight rod has no spatial error",
            error_indicator=run.indicator(), resolution=run.resolution))
    return parts


@claim("ch2.shear.rod-tension", reference="thesis eq. 2.28, fig. 2.7 (dashed)",
       resolutions=ROD, trade=[{"N": 17, "dt": dt} for dt in (4e-2, 2e-2, 1e-2, 5e-3)])
def rod_tension_claim(res):
    """The tension of a rigid rod in shear is the parabola mu_bar sin(2 theta) s(1-s)/8(c-1)."""
    parts = []
    for suffix, theta0 in ROD_ANGLES.items():
        run = rod_run(res, theta0)
        theta = rod_orientation(run, theta0)
        predicted = rod_tension(run.s[None, :], theta[:, None], ROD_MU_BAR, EPSILON)
        p, m = worst_point(predicted, run.tension)
        parts.append(Part(
            suffix=suffix, quantity="T(s, t) over the rotation, worst point (scale: max |T|)",
            predicted=p, measured=m, scale=float(np.max(np.abs(predicted))), tolerance=5e-3,
            reason="T is quadratic in s, solved exactly; but the BDF2 rotation leaves length "
            "errors O(dt^2) (~2e-6 at dt = 1e-2) that the penalty (zeta/m)(1 - |x_s|^2) of "
            "eq. 2.13 turns into a tension error ~1e-3 (zeta mu_bar = 2500); falls as dt^2",
            error_indicator=run.indicator(), resolution=run.resolution))
    return parts


def buckling_run(res, mu_bar):
    """The perturbed shear run of the buckling claim from 17pi/18 (cached)."""
    return shear_rotation(mu_bar, ROD_ANGLES["17pi18"], res["N"], res["dt"], BUCKLING_T_END,
                          amplitude=1e-4)


def _buckling_measures(run, mu_bar):
    """(min end-to-end distance, max relative departure of T from the rigid parabola)."""
    R = np.linalg.norm(run.x[:, -1] - run.x[:, 0], axis=1)
    theta = rod_orientation(run, ROD_ANGLES["17pi18"])
    rigid = rod_tension(run.s[None, :], theta[:, None], mu_bar, EPSILON)
    departure = np.max(np.abs(run.tension - rigid)) / np.max(np.abs(rigid))
    return float(R.min()), float(departure)


@claim("ch2.shear.buckling", reference="thesis section 2.5.1, figs. 2.6, 2.7",
       resolutions=BUCKLING)
def buckling_claim(res):
    """At mu_bar = 4e5 a slightly perturbed filament buckles during its half-turn and its
    tension departs from the rigid parabola; at mu_bar = 1e3 it stays straight."""
    parts = []
    for suffix, mu_bar in BUCKLING_MU_BAR.items():
        run = buckling_run(res, mu_bar)
        R_min, departure = _buckling_measures(run, mu_bar)
        expected = 1.0 if suffix == "high" else 0.0
        note = f"min end-to-end distance {R_min:.4f}, max tension departure {departure:.3f}"
        common = dict(predicted=expected, scale=1.0, tolerance=0.0, note=note,
                      error_indicator=run.indicator(), resolution=run.resolution)
        parts.append(Part(
            suffix=f"{suffix}.shape", quantity=f"buckled at mu_bar = {mu_bar:g} (1: end-to-end "
            f"distance drops below {STRAIGHT_R}; 0: stays straight)",
            measured=float(R_min < STRAIGHT_R),
            reason="qualitative prediction (figs. 2.6-2.7); perturbation 1e-4 cos(4 pi s): a "
            "straight filament stays within 1e-6 of unit end-to-end distance", **common))
        parts.append(Part(
            suffix=f"{suffix}.tension", quantity=f"tension departs from eq. 2.28 by more than "
            f"{TENSION_DEPARTURE:g} of its maximum at mu_bar = {mu_bar:g} (1) or not (0)",
            measured=float(departure > TENSION_DEPARTURE),
            reason="qualitative prediction (fig. 2.7); an unbuckled rod matches eq. 2.28 to "
            "1e-3 (ch2.shear.rod-tension)", **common))
    return parts


@claim("ch2.extension.tension", reference="thesis eq. 2.38", resolutions=EXTENSION)
def extension_tension_claim(res):
    """A straight filament on the extensional axis carries T = mu_bar s(1-s)/4(c-1)."""
    parts = []
    for mu_bar in (1e2, 1e4):
        run = extension_steady(mu_bar, res["N"], res["dt"], 10 * res["dt"])
        predicted = stretched_tension(run.s, mu_bar, EPSILON)
        p, m = worst_point(predicted, run.tension[-1])
        parts.append(Part(
            suffix=f"mu{mu_bar:g}", quantity=f"T(s) at mu_bar = {mu_bar:g}, worst point "
            "(scale: max T)", predicted=p, measured=m, scale=float(predicted.max()),
            tolerance=1e-6, reason="quadratic tension: exact in the discrete tension "
            "equation; rounding in the fourth differences (~eps/h^4) leaves length errors "
            "~1e-8 at N = 256 that the penalty turns into ~1e-7 of T",
            error_indicator=run.indicator(),
            resolution=run.resolution))
    return parts
