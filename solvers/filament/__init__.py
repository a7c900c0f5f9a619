"""Deterministic slender-body dynamics of one inextensible elastic filament.

>>> from solvers.filament import Scene, Resolution, simulate, MidpointTangent
>>> scene = Scene(flow="shear", mu_bar=10.0, time_unit="flow")
>>> result = simulate(scene, Resolution(N=17, dt=1e-2), t_end=0.1)
>>> result.steps          # 10 steps of dt plus the 10-step start-up ramp (integrators.py)
20
>>> result.stop_reason.kind
'end_time'

Layout: :mod:`.scene` (what is simulated), :mod:`.flows`, :mod:`.grid` (finite
differences), :mod:`.hydrodynamics` (slender-body operators), :mod:`.model` (the discrete
equations), :mod:`.integrators` (time-stepping schemes: semi-implicit BDF2),
:mod:`.observers` (trackers that record, guard invariants and may finish a run) and
:mod:`.solver` (the run loop, :func:`simulate`).

Extension points. A new time-stepping scheme is an :class:`Integrator` (its
:class:`Stepper` owns the step sizes and one step); :func:`simulate` runs it unchanged.
Brownian forcing [thesis eq. 2.19-2.22] is one more explicit force density: a scene field
(the persistence length), a term in ``FilamentModel.explicit`` and a stochastic
integrator that draws from the run's ``rng`` (seeded by :func:`simulate`'s ``seed``); an
ensemble is :func:`simulate` mapped over seeds spawned from one root, since a run is a
pure function of (scene, resolution, integrator, seed).
"""

from ..errors import SolverError
from .flows import CallableFlow, Flow, PlanarExtension, Shear, TaylorGreen
from .grid import Grid
from .integrators import Integrator, SemiImplicitBDF2, Stepper
from .observers import (
    CentreOfMass,
    FinishedSimulation,
    GyrationOrientation,
    LengthError,
    MidpointTangent,
    Observer,
    State,
    StopWhen,
    Trajectory,
)
from .scene import CosinePerturbation, CurveShape, Gravity, Scene, StraightFilament
from .solver import Resolution, SimulationResult, StopReason, default_penalty, simulate

__all__ = [
    "CallableFlow", "CentreOfMass", "CosinePerturbation", "CurveShape", "FinishedSimulation",
    "Flow", "Gravity", "Grid", "GyrationOrientation", "Integrator", "LengthError",
    "MidpointTangent", "Observer", "PlanarExtension", "Resolution", "Scene",
    "SemiImplicitBDF2", "Shear", "SimulationResult", "SolverError", "State", "Stepper",
    "StopReason", "StopWhen", "StraightFilament", "TaylorGreen", "Trajectory",
    "default_penalty", "simulate",
]
