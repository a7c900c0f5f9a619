"""The filament simulations behind the claims and figures, cached per process.

A claim and a figure of the same scene share one run (``functools.cache`` on the
parameters). Each recording carries the wall time of its simulation so that a claim
reusing a cached run can still report what the measurement cost.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np

from solvers.filament import (
    CosinePerturbation,
    Gravity,
    Grid,
    GyrationOrientation,
    MidpointTangent,
    Resolution,
    Scene,
    StraightFilament,
    Trajectory,
    simulate,
)

__all__ = ["Recording", "shear_rotation", "extension_steady", "sedimentation",
           "normal_deflection"]


@dataclass(frozen=True)
class Recording:
    """Sampled output of one run (arrays over the sample times ``t``)."""

    t: np.ndarray
    midpoint: np.ndarray          # (n, 3)
    midpoint_angle: np.ndarray    # tangent angle at s = 1/2 from +x, unwrapped
    gyration_angle: np.ndarray    # mean orientation [thesis eq. 2.32], mod pi, unwrapped
    x: np.ndarray                 # (n, N, 3) shapes
    tension: np.ndarray           # (n, N)
    s: np.ndarray
    resolution: dict
    error_indicator: dict
    wall_s: float

    def indicator(self) -> dict:
        """Error indicators plus the simulation's wall time, for a claim's Part."""
        return {**self.error_indicator, "simulation_wall_s": round(self.wall_s, 3)}


def _record(scene: Scene, N: int, dt: float, t_end: float, interval: float,
            max_length_error: float = 0.05) -> Recording:
    mid, gyr, traj = MidpointTangent(interval), GyrationOrientation(interval), Trajectory(interval)
    result = simulate(scene, Resolution(N=N, dt=dt), t_end, observers=[mid, gyr, traj],
                      max_length_error=max_length_error)
    return Recording(t=mid.t, midpoint=mid.position, midpoint_angle=mid.angle,
                     gyration_angle=gyr.angle, x=traj.x, tension=traj.tension,
                     s=np.linspace(0.0, 1.0, N), resolution=result.resolution.as_dict(),
                     error_indicator=result.error_indicator, wall_s=result.wall_time)


@cache
def shear_rotation(mu_bar: float, theta0: float, N: int, dt: float, t_end: float,
                   amplitude: float = 0.0, interval: float = 0.05) -> Recording:
    """A filament in shear [thesis section 2.5.1], time in units of the inverse shear rate,
    local hydrodynamics, from angle ``theta0`` with an optional ``amplitude * cos(4 pi s)``
    normal perturbation."""
    perturbation = CosinePerturbation(amplitude, 1.0) if amplitude else None
    scene = Scene(flow="shear", mu_bar=mu_bar, time_unit="flow",
                  initial=StraightFilament(angle=theta0, perturbation=perturbation))
    return _record(scene, N, dt, t_end, interval)


@cache
def extension_steady(mu_bar: float, N: int, dt: float, t_end: float) -> Recording:
    """A straight filament on the extensional axis [thesis section 2.6.1], elastic time."""
    scene = Scene(flow="extension", mu_bar=mu_bar, initial=StraightFilament(angle=0.0))
    return _record(scene, N, dt, t_end, t_end / 4)


@cache
def sedimentation(beta: float, theta0: float, N: int, dt: float, t_end: float,
                  hydrodynamics: str = "nonlocal", interval: float = 0.1,
                  stiffness: str = "constant") -> Recording:
    """A sedimenting spheroidal filament [thesis chapter 4] released straight at the
    thesis's angle ``theta0`` (between -y and the midpoint tangent)."""
    scene = Scene(gravity=Gravity(beta=beta), hydrodynamics=hydrodynamics,
                  stiffness=stiffness, initial=StraightFilament(angle=theta0 - np.pi / 2))
    return _record(scene, N, dt, t_end, interval)


def normal_deflection(x: np.ndarray) -> np.ndarray:
    r"""Deflection from the straightened state, :math:`\hat n\cdot d(s)` [thesis eq. 4.12]:
    :math:`d = x - r - (s - 1/2)\hat t` with :math:`r, \hat t` the midpoint position and
    unit tangent, :math:`\hat n` the in-plane normal (eq. 4.14 at :math:`\theta = \pi/2`
    is :math:`+\hat y`)."""
    grid = Grid(x.shape[0])
    r, t = grid.at_midpoint(x), grid.tangent_at_midpoint(x)
    t = t / np.linalg.norm(t)
    normal = np.array([-t[1], t[0], 0.0])
    return (x - r - np.outer(grid.s - 0.5, t)) @ normal
