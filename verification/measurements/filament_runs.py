"""The filament simulations behind the chapter 2 and 4.3 claims and figures, cached.

A claim and a figure of the same scene share one run (:func:`~verification.measurements.cached`
on the parameters). Each :class:`~verification.measurements.runs.Recording` carries the
wall time of its simulation so that a claim reusing a cached run can still report what the
measurement cost. Every scene has the thesis's aspect ratio
:data:`~verification.constants.EPSILON`.
"""

from __future__ import annotations

import numpy as np

from solvers.filament import CosinePerturbation, Gravity, Scene, StraightFilament

from ..constants import EPSILON, STIFFNESS
from . import cached
from .runs import Recording, record_run

__all__ = ["shear_rotation", "extension_steady", "sedimentation"]


@cached
def shear_rotation(mu_bar: float, theta0: float, N: int, dt: float, t_end: float,
                   amplitude: float = 0.0, interval: float = 0.05) -> Recording:
    """A filament in shear [thesis section 2.5.1], time in units of the inverse shear rate,
    local hydrodynamics, from angle ``theta0`` with an optional ``amplitude * cos(4 pi s)``
    normal perturbation."""
    perturbation = CosinePerturbation(amplitude, 1.0) if amplitude else None
    scene = Scene(epsilon=EPSILON, flow="shear", mu_bar=mu_bar, time_unit="flow",
                  initial=StraightFilament(angle=theta0, perturbation=perturbation))
    return record_run(scene, N, dt, t_end, interval)


@cached
def extension_steady(mu_bar: float, N: int, dt: float, t_end: float) -> Recording:
    """A straight filament on the extensional axis [thesis section 2.6.1], elastic time."""
    scene = Scene(epsilon=EPSILON, flow="extension", mu_bar=mu_bar,
                  initial=StraightFilament(angle=0.0))
    return record_run(scene, N, dt, t_end, t_end / 4)


@cached
def sedimentation(beta: float, theta0: float, N: int, dt: float, t_end: float,
                  hydrodynamics: str = "nonlocal", interval: float = 0.1,
                  stiffness: str = STIFFNESS) -> Recording:
    """A sedimenting spheroidal filament [thesis chapter 4] released straight at the
    thesis's angle ``theta0`` (between -y and the midpoint tangent)."""
    scene = Scene(epsilon=EPSILON, gravity=Gravity(beta=beta), hydrodynamics=hydrodynamics,
                  stiffness=stiffness, initial=StraightFilament(angle=theta0 - np.pi / 2))
    return record_run(scene, N, dt, t_end, interval)

