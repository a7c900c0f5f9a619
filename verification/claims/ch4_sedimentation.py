"""Chapter 4 claims: sedimentation of a weakly flexible filament (sections 4.3, 4.4).

As in the thesis's simulations [section 4.2.2]: spheroidal thickness (constant c and
F_g = -6 s(1-s)), constant bending stiffness B = 1, non-local hydrodynamics (the
regularized operator of eq. 2.18), epsilon = 0.01
(:mod:`verification.measurements.filament_runs`). The theory is compared with the matching
rotation coefficient A (stiffness "constant", eq. 4.37). The figures
(:mod:`verification.figures.ch4_sedimentation`) reuse the runs through :func:`shape_run`,
:func:`terminal_deflection` and :func:`rotation_run`.
"""

from __future__ import annotations

import numpy as np

from theory import sedimentation as sed
from theory.sedimentation_buckling import base_state_speed, base_state_tension

from ..constants import EPSILON, STIFFNESS, THESIS_N
from ..measurements.compare import worst_point
from ..measurements.deflections import normal_deflection
from ..measurements.filament_runs import sedimentation
from ..registry import Part, claim

__all__ = ["ROTATION_BETA", "ROTATION_ANGLES", "ROTATION_T_END", "LINEAR_BETAS",
           "HORSESHOE_BETAS", "SHAPE_T_END", "BASE", "SHAPE", "ROTATION", "MODEL_TOLERANCE",
           "shape_run", "terminal_deflection", "rotation_run", "measured_kinematics",
           "fitted_rotation_coefficient", "base_state_claim", "shape_claim", "rotation_claim",
           "trajectory_claim"]

ROTATION_BETA = 2.0                                                   # thesis fig. 4.5
ROTATION_ANGLES = {"pi4": np.pi / 4, "pi16": np.pi / 16, "pi64": np.pi / 64}
ROTATION_T_END = 120.0        # tan(theta) grows by exp(A t / beta) ~ 1e4: theta ~ pi/2
LINEAR_BETAS = (8.0, 2.0, 0.5, 0.1, 0.05, 0.02)                      # thesis fig. 4.3b
HORSESHOE_BETAS = (0.01, 0.005, 0.0025, 0.00125)                      # thesis fig. 4.2c
SHAPE_T_END = 0.5             # >> the slowest bending relaxation time 1/((c+1) beta k1^4)

BASE = {"quick": {"N": 65, "dt": 1e-3}, "paper": {"N": THESIS_N, "dt": 1e-5}}
SHAPE = {"quick": {"N": 65, "dt": 1e-3}, "paper": {"N": THESIS_N, "dt": 1e-5}}
ROTATION = {"quick": {"N": 65, "dt": 5e-2}, "paper": {"N": THESIS_N, "dt": 1e-5}}

MODEL_TOLERANCE = ("spatial error O(h^2) (~0.5% at N = 65, see `trade`), the O(1/beta) "
                   "error of the two-timescale theory, and the O(epsilon) end error of the "
                   "regularized operator [eq. 2.18]")


# -- base state ----------------------------------------------------------------------------
@claim("ch4.sediment.base-state", reference="thesis eq. 4.47-4.49", resolutions=BASE)
def base_state_claim(res):
    """A vertical straight filament sediments at U = 2(c-1) with tension s(1-s)(1-2s)."""
    parts = []
    for hydrodynamics in ("nonlocal", "local"):
        run = sedimentation(1.0, 0.0, res["N"], res["dt"], 50 * res["dt"], hydrodynamics,
                            interval=10 * res["dt"])
        speed = -(run.midpoint[-1, 1] - run.midpoint[-2, 1]) / (run.t[-1] - run.t[-2])
        common = dict(error_indicator=run.indicator(), resolution=run.resolution)
        parts.append(Part(
            suffix=f"speed.{hydrodynamics}", quantity="sedimentation speed of the midpoint",
            predicted=float(base_state_speed(EPSILON)), measured=float(speed),
            tolerance=2e-3, reason="the O(h^2) error of the centered T_s of the cubic T0 "
            "(2 h^2 ~ 5e-4 at N = 65); the non-local part vanishes on T_s - F_g = 1", **common))
        predicted = base_state_tension(run.s)
        p, m = worst_point(predicted, run.tension[-1])
        parts.append(Part(
            suffix=f"tension.{hydrodynamics}", quantity="T(s), worst point (scale: max |T0|)",
            predicted=p, measured=m, scale=float(np.max(np.abs(predicted))), tolerance=2e-3,
            reason="O(h^2) error of the second-order tension equation on the cubic T0",
            **common))
    return parts


# -- terminal shapes -------------------------------------------------------------------------
def shape_run(res, beta, stiffness=STIFFNESS):
    """A filament released horizontally (theta = pi/2, its terminal orientation)."""
    return sedimentation(beta, np.pi / 2, res["N"], res["dt"], SHAPE_T_END,
                         interval=SHAPE_T_END / 5, stiffness=stiffness)


def terminal_deflection(res, beta, stiffness=STIFFNESS):
    """(run, n.d(s) at the end of the run, relative change over its last fifth)."""
    run = shape_run(res, beta, stiffness)
    d_end, d_before = normal_deflection(run.x[-1]), normal_deflection(run.x[-2])
    return run, d_end, float(np.max(np.abs(d_end - d_before)) / np.max(np.abs(d_end)))


def _collapse(res, beta, stiffness, tolerance, reason):
    """beta n.d(s) of the terminal shape against h(s), worst point, scale h(0)."""
    run, d, drift = terminal_deflection(res, beta, stiffness)
    p, m = worst_point(sed.shape(run.s, stiffness), beta * d)
    label = "" if stiffness == STIFFNESS else f"{stiffness}."
    equation = "4.37" if stiffness == "constant" else "4.29"
    return Part(
        suffix=f"collapse.{label}beta{beta:g}", quantity=f"beta n.d(s) at beta = {beta:g} "
        f"vs eq. {equation} ({stiffness} B), worst point (scale: h(0))", predicted=p,
        measured=m, scale=float(sed.shape(0.0, stiffness)), tolerance=tolerance,
        reason=reason, error_indicator={**run.indicator(), "steady_state_change": drift},
        resolution=run.resolution)


@claim("ch4.sediment.shape", reference="thesis eq. 4.29, 4.37, figs. 4.2c, 4.3",
       resolutions=SHAPE)
def shape_claim(res):
    """Terminal shapes normalized by beta collapse on h(s) of eq. 4.37 for weak flexibility;
    below beta ~ 0.01 they turn into horseshoes with deflections approaching 1/2."""
    h0 = float(sed.shape(0.0, STIFFNESS))
    parts = [
        _collapse(res, 8.0, STIFFNESS, 2e-2, "O(h^2) error (0.25% at N = 65)"),
        _collapse(res, 0.02, STIFFNESS, 2e-2, "O(h^2) and the theory's length excess at "
                  "this deflection (it is not inextensible: ~1% overestimate, fig. 4.3b)"),
        _collapse(res, 8.0, "uniform-material", 1e-2, "O(h^2) error (0.27% at N = 65, "
                  "falling 4x per doubling); beyond the thesis, which simulated B = 1 only"),
    ]
    deflections = [(beta, *terminal_deflection(res, beta)[:2]) for beta in LINEAR_BETAS]
    beta, run, d = max(deflections, key=lambda row: abs(row[2].max() * row[0] / h0 - 1.0))
    measured = d.max()
    parts.append(Part(
        suffix="max-deflection", quantity="max deflection vs h(0)/beta over beta in "
        f"{LINEAR_BETAS}, worst (at beta = {beta:g})", predicted=h0 / beta,
        measured=float(measured), tolerance=3e-2,
        reason="the theory overestimates as the deflection grows (not inextensible; thesis "
        "fig. 4.3b) plus O(h^2)", error_indicator=run.indicator(), resolution=run.resolution))
    run, d, _ = terminal_deflection(res, 0.005)
    departure = float(np.max(np.abs(0.005 * d - sed.shape(run.s, STIFFNESS))) / h0)
    parts.append(Part(
        suffix="horseshoe.departure", quantity="shape at beta = 0.005 departs from eq. 4.37 "
        "by more than 10% of h(0) (1) or not (0)", predicted=1.0, measured=float(departure > 0.1),
        scale=1.0, tolerance=0.0, note=f"departure {departure:.3f} of h(0)",
        reason="qualitative: for beta <~ 0.01 the shapes are no longer self-similar "
        "(section 4.3.1)", error_indicator=run.indicator(), resolution=run.resolution))
    run, d, _ = terminal_deflection(res, HORSESHOE_BETAS[-1])
    parts.append(Part(
        suffix="horseshoe.plateau", quantity=f"max deflection at beta = {HORSESHOE_BETAS[-1]:g} "
        "vs the plateau value 1/2", predicted=0.5, measured=float(d.max()), tolerance=0.2,
        reason="the thesis gives only the limit 1/2 (ends meeting) approached as beta -> 0; "
        "at the smallest beta of fig. 4.2c the horseshoe is still open",
        error_indicator=run.indicator(), resolution=run.resolution))
    return parts


# -- rotation and trajectories ------------------------------------------------------------------
def rotation_run(res, theta0, stiffness=STIFFNESS):
    return sedimentation(ROTATION_BETA, theta0, res["N"], res["dt"], ROTATION_T_END,
                         stiffness=stiffness)


def measured_kinematics(run):
    """(theta, U_x, V_y): midpoint angle from -y and central-difference velocities."""
    theta = run.midpoint_angle + np.pi / 2
    velocity = np.gradient(run.midpoint, run.t, axis=0)
    return theta, velocity[:, 0], velocity[:, 1]


def fitted_rotation_coefficient(run):
    """A from a least-squares line through ln tan(theta) = ln tan(theta0) + A t / beta
    [eq. 4.39], over the times before theta is within 0.1 of pi/2."""
    theta, _, _ = measured_kinematics(run)
    keep = theta < np.pi / 2 - 0.1
    slope = np.polyfit(run.t[keep], np.log(np.tan(theta[keep])), 1)[0]
    return float(slope * ROTATION_BETA)


@claim("ch4.sediment.rotation", reference="thesis eq. 4.32-4.41, fig. 4.5",
       resolutions=ROTATION, trade=[{"N": n, "dt": 5e-2} for n in (17, 33, 65, 129)])
def rotation_claim(res):
    """At beta = 2 a filament released at pi/4, pi/16, pi/64 turns horizontal as eq. 4.39,
    with the velocities of eq. 4.40-4.41; the fitted rate gives A of eq. 4.37."""
    c = -2 * np.log(EPSILON)
    A = float(sed.rotation_coefficient(EPSILON, STIFFNESS))
    parts = []
    for suffix, theta0 in ROTATION_ANGLES.items():
        run = rotation_run(res, theta0)
        theta, Ux, Vy = measured_kinematics(run)
        args = (ROTATION_BETA, EPSILON, STIFFNESS)
        theta_th = sed.orientation(run.t, theta0, *args)
        Ux_th, Vy_th = sed.velocities(run.t, theta0, *args)
        inner = slice(1, -1)       # one-sided differences at the ends of the record
        common = dict(tolerance=2e-2, reason=MODEL_TOLERANCE, error_indicator=run.indicator(),
                      resolution=run.resolution)
        rows = [
            ("theta", "theta(t), worst point (scale: pi/2 - theta0)", theta_th, theta,
             np.pi / 2 - theta0),
            ("Ux", "U_x(t), worst point (scale: c - 3)", Ux_th[inner], Ux[inner], c - 3),
            ("Vy", "V_y(t), worst point (scale: c - 3, its range)", Vy_th[inner], Vy[inner],
             c - 3),
        ]
        for name, quantity, p_curve, m_curve, scale in rows:
            p, m = worst_point(p_curve, m_curve)
            parts.append(Part(suffix=f"{name}.{suffix}", quantity=quantity, predicted=p,
                              measured=m, scale=float(scale), **common))
        parts.append(Part(suffix=f"A.{suffix}", quantity="rotation coefficient A fitted to "
                          "ln tan theta(t)", predicted=A, measured=fitted_rotation_coefficient(run),
                          **common))
    run = rotation_run(res, ROTATION_ANGLES["pi4"], "uniform-material")
    parts.append(Part(
        suffix="A.uniform-material.pi4", quantity="A fitted with B = r^4 vs 3(c - 7/2)/80",
        predicted=float(sed.rotation_coefficient(EPSILON, "uniform-material")),
        measured=fitted_rotation_coefficient(run), tolerance=2e-2,
        reason=MODEL_TOLERANCE + "; beyond the thesis, which simulated B = 1 only",
        error_indicator=run.indicator(), resolution=run.resolution))
    return parts


@claim("ch4.sediment.trajectory", reference="thesis eq. 4.42-4.45, fig. 4.6a",
       resolutions=ROTATION)
def trajectory_claim(res):
    """The midpoint follows eq. 4.42-4.43 and drifts sideways by X(inf) of eq. 4.45."""
    parts = []
    args = (ROTATION_BETA, EPSILON, STIFFNESS)
    for suffix, theta0 in ROTATION_ANGLES.items():
        run = rotation_run(res, theta0)
        X_th, Y_th = sed.trajectory(run.t, theta0, *args)
        drift = float(sed.terminal_drift(ROTATION_BETA, theta0, EPSILON, STIFFNESS))
        common = dict(tolerance=2e-2, reason=MODEL_TOLERANCE, error_indicator=run.indicator(),
                      resolution=run.resolution, note="simulations shared with "
                      "ch4.sediment.rotation (see simulation_wall_s)")
        p, m = worst_point(X_th, run.midpoint[:, 0])
        parts.append(Part(suffix=f"X.{suffix}", quantity="X(t), worst point (scale: X(inf))",
                          predicted=p, measured=m, scale=drift, **common))
        p, m = worst_point(Y_th, run.midpoint[:, 1])
        parts.append(Part(suffix=f"Y.{suffix}", quantity="Y(t), worst point (scale: |Y| at the "
                          "end)", predicted=p, measured=m, scale=float(abs(Y_th[-1])), **common))
        remaining = drift - float(X_th[-1])
        parts.append(Part(suffix=f"drift.{suffix}", quantity=f"X at t = {ROTATION_T_END:g} vs "
                          "the terminal drift X(inf)", predicted=drift,
                          measured=float(run.midpoint[-1, 0]),
                          **{**common, "note": f"theory leaves {remaining:.3g} of the drift "
                             f"after t = {ROTATION_T_END:g}; " + common["note"]}))
    return parts
