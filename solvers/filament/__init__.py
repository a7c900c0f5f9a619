"""Deterministic slender-body dynamics of one inextensible elastic filament.

>>> from solvers.filament import Scene, Resolution, simulate, MidpointTangent
>>> scene = Scene(flow="shear", mu_bar=10.0, time_unit="flow")
>>> result = simulate(scene, Resolution(N=17, dt=1e-2), t_end=0.1)
>>> result.steps          # 10 steps of dt plus the 10-step start-up ramp (see solver.py)
20

Layout: :mod:`.scene` (what is simulated), :mod:`.flows`, :mod:`.grid` (finite
differences), :mod:`.hydrodynamics` (slender-body operators), :mod:`.model` (the discrete
equations), :mod:`.solver` (BDF2 time stepping), :mod:`.observers` (trackers).

Extension points. Brownian forcing [thesis eq. 2.19-2.22] is one more explicit force
density: a scene field (the persistence length), a term in ``FilamentModel.explicit``
(through the mobility, and its source terms in the tension equation) and an ``rng``
argument of :func:`simulate`; an ensemble is :func:`simulate` mapped over seeds, since a
run is a pure function of (scene, resolution, seed).
"""

from .errors import SolverError
from .flows import CallableFlow, Flow, PlanarExtension, Shear, TaylorGreen
from .grid import Grid
from .observers import (
    CentreOfMass,
    GyrationOrientation,
    LengthError,
    MidpointTangent,
    Observer,
    State,
    Trajectory,
)
from .scene import CosinePerturbation, CurveShape, Gravity, Scene, StraightFilament
from .solver import Resolution, SimulationResult, default_penalty, simulate

__all__ = [
    "CallableFlow", "CentreOfMass", "CosinePerturbation", "CurveShape", "Flow", "Gravity", "Grid",
    "GyrationOrientation", "LengthError", "MidpointTangent", "Observer", "PlanarExtension",
    "Resolution", "Scene", "Shear", "SimulationResult", "SolverError", "State",
    "StraightFilament", "TaylorGreen", "Trajectory", "default_penalty", "simulate",
]
