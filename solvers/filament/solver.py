r"""The run loop of the filament solver: :func:`simulate`.

A run is a pure function of (scene, resolution, integrator, seed). :func:`simulate`
builds the discrete model of the scene at the resolution, lets the integrator
(:mod:`solvers.filament.integrators`; default :class:`SemiImplicitBDF2`, the thesis's
scheme) advance it, and hands every state to the guard and the observers
(:mod:`solvers.filament.observers`). It knows nothing of the time-stepping scheme: the
Brownian and spectral integrators of later chapters slot in as other integrators.

A run ends in one of three ways, recorded in :attr:`SimulationResult.stop_reason`:

- ``"end_time"``: the end time was reached;
- ``"observer"``: an observer raised :class:`FinishedSimulation` (e.g. :class:`StopWhen`);
- ``"guard"``: the length guard, set to ``action="finish"``, found the length error above
  its threshold.

A failing run -- non-finite positions or tension, a failed linear solve, the guard with
``action="raise"`` (the default) -- raises :class:`~solvers.errors.SolverError`, which
carries the partial result (``err.result``, stop kind ``"error"``) and, for a tripped
guard, says what to change.

The length penalty. Inextensibility is imposed through the tension equation with a
penalty :math:`\zeta` on the length error, :math:`x_s\cdot x_{ts} = \zeta(1 - |x_s|^2)`
[thesis eq. 2.13]: length errors relax at the rate :math:`\zeta` (in the scene's time
unit), while an imposed flow stretches them at its strain rate. The thesis's
:math:`\zeta = 400` is a rate in its time unit; in the elastic time unit of chapter 2 a
flow of strength :math:`\bar\mu` strains at the rate :math:`\bar\mu`, and above a few
hundred the penalty cannot hold the length. The default is therefore

.. math:: \zeta = \min\big(400\,\max(1, r),\ 0.25/\Delta t\big),

with :math:`r` the scene's fastest imposed rate (:attr:`Scene.imposed_rate`:
:math:`\bar\mu` for a unit-rate flow in elastic time, 1 in flow time or under gravity),
so the same physics gets the same penalty in either time unit. The penalty is explicit;
the scheme damps length errors only for :math:`\zeta\Delta t < 2/3`, so
``penalty * dt`` must stay below 1/2 (hence the cap :math:`0.25/\Delta t`).
"""

from __future__ import annotations

import numbers
import time
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np

from theory.parameters import require_in_range, require_positive

from ..errors import SolverError
from .grid import Grid
from .integrators import Integrator, SemiImplicitBDF2, Stepper
from .model import FilamentModel
from .observers import FinishedSimulation, LengthError, Observer, State, length_error
from .scene import Scene

__all__ = ["Resolution", "SimulationResult", "StopReason", "simulate", "default_penalty",
           "seed_sequence", "THESIS_PENALTY", "STOP_KINDS"]

#: The thesis's penalty, per unit of the fastest imposed rate [thesis section 4.2.2].
THESIS_PENALTY = 400.0
STOP_KINDS = ("end_time", "observer", "guard", "error")


def default_penalty(dt: float, rate: float = 1.0) -> float:
    """The default length penalty (module docstring).

    Parameters
    ----------
    dt : float
        Time step, > 0.
    rate : float
        The scene's fastest imposed rate in its time unit (:attr:`Scene.imposed_rate`), > 0.

    Returns
    -------
    float
        ``min(400 * max(1, rate), 0.25 / dt)``.
    """
    require_positive("dt", dt)
    require_positive("rate", rate)
    return min(THESIS_PENALTY * max(1.0, float(rate)), 0.25 / dt)


@dataclass(frozen=True)
class Resolution:
    """Numerical resolution of a filament run.

    Parameters
    ----------
    N : int
        Number of grid points (arc-length nodes).
    dt : float
        Time step (scene units), > 0.
    penalty : float or None
        Length-error penalty :math:`\\zeta` (``None``: :func:`default_penalty` for the
        scene, filled in by :func:`simulate`); ``penalty * dt`` must be below 0.5.
    gmres_rtol : float
        Relative tolerance of the GMRES solves of non-local scenes, in (0, 1e-2].
    """

    N: int
    dt: float
    penalty: float | None = None
    gmres_rtol: float = 1e-10

    def __post_init__(self):
        Grid(self.N)  # validates N
        require_positive("dt", self.dt)
        require_in_range("gmres_rtol", self.gmres_rtol, 0.0, 1e-2, high_open=False)
        if self.penalty is not None:
            require_positive("penalty", self.penalty, allow_zero=True)
            require_in_range("penalty*dt", self.penalty * self.dt, 0.0, 0.5, low_open=False,
                             why="the explicit length penalty is unstable beyond ~2/3")

    def for_scene(self, scene: Scene) -> Resolution:
        """This resolution with the default penalty of ``scene`` filled in.

        Parameters
        ----------
        scene : Scene
            The scene to run.

        Returns
        -------
        Resolution
            ``self`` if the penalty is set, else a copy with ``default_penalty(dt,
            scene.imposed_rate)``.
        """
        if self.penalty is not None:
            return self
        return replace(self, penalty=default_penalty(self.dt, scene.imposed_rate))

    def as_dict(self) -> dict[str, Any]:
        """The resolution as a plain dict (for reports)."""
        return {"N": self.N, "dt": self.dt, "penalty": self.penalty,
                "gmres_rtol": self.gmres_rtol}


@dataclass(frozen=True)
class StopReason:
    """Why a run ended.

    Attributes
    ----------
    kind : str
        One of :data:`STOP_KINDS`: ``"end_time"``, ``"observer"``, ``"guard"`` or
        ``"error"`` (the partial result carried by a :class:`SolverError`).
    message : str
        The observer's, guard's or error's reason ("end time reached" otherwise).
    t : float
        The time of the last recorded state.
    """

    kind: Literal["end_time", "observer", "guard", "error"]
    message: str
    t: float

    def __str__(self) -> str:
        return f"{self.message} at t = {self.t:.6g}"


@dataclass
class SimulationResult:
    """A run's last recorded state, how it ended, its resolution and error indicators.

    Attributes
    ----------
    scene, resolution, integrator
        What was run (the resolution with its penalty filled in).
    seed : numpy.random.SeedSequence or None
        The root of the run's random stream (``None`` for a deterministic run).
    t, steps : float, int
        Time and step count of the last recorded state.
    x, tension : numpy.ndarray
        Positions (N, 3) and tension (N,) there.
    error_indicator : dict
        ``max_length_error`` (over all steps), ``final_length_error``,
        ``final_total_length_error`` and the integrator's own indicators.
    wall_time : float
        Seconds.
    observers : list
        The observers, holding every record up to the last state.
    stop_reason : StopReason
        Why the run ended.
    """

    scene: Scene
    resolution: Resolution
    integrator: Integrator
    seed: np.random.SeedSequence | None
    t: float
    steps: int
    x: np.ndarray
    tension: np.ndarray
    error_indicator: dict
    wall_time: float
    observers: list = field(default_factory=list)
    stop_reason: StopReason = field(default_factory=lambda: StopReason("end_time", "", 0.0))

    @property
    def completed(self) -> bool:
        """True if the run reached its end time."""
        return self.stop_reason.kind == "end_time"


def seed_sequence(seed: int | np.random.SeedSequence | None) -> np.random.SeedSequence | None:
    """The root of a run's random stream.

    Parameters
    ----------
    seed : int, numpy.random.SeedSequence or None
        A non-negative integer, a seed sequence (e.g. one of
        ``SeedSequence(root).spawn(n)``), or ``None`` (deterministic runs).

    Returns
    -------
    numpy.random.SeedSequence or None
    """
    if seed is None or isinstance(seed, np.random.SeedSequence):
        return seed
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"seed = {seed!r} must be a non-negative int, a "
                        "numpy.random.SeedSequence or None")
    if seed < 0:
        raise ValueError(f"seed = {seed!r} must be a non-negative int")
    return np.random.SeedSequence(int(seed))


def _guard_hint(scene: Scene, resolution: Resolution) -> str:
    penalty, dt = float(resolution.penalty or 0.0), resolution.dt
    return (f"The length penalty zeta = {penalty:g} (zeta*dt = {penalty * dt:.3g}, stable up "
            f"to 0.5) does not hold the length against the scene's fastest imposed rate "
            f"{scene.imposed_rate:g}: lower dt (now {dt:g}) so that the default "
            f"min(400*max(1, rate), 0.25/dt) exceeds that rate, or raise "
            f"Resolution(penalty=...) up to 0.5/dt; if the error persists, refine N "
            f"(now {resolution.N}) or pass a guard with a larger threshold")


def _observe(state: State, watchers: list[Observer], final: bool) -> FinishedSimulation | None:
    """Hand ``state`` to every watcher. If one ends the run (cleanly or not), every
    watcher records this state as its final one before the stop or the error goes on."""
    stop: FinishedSimulation | None = None
    error: SolverError | None = None
    for watcher in watchers:
        try:
            watcher(state, final=final)
        except FinishedSimulation as signal:
            stop = stop or signal
        except SolverError as err:
            error = error or err
    if (stop or error) and not final:
        for watcher in watchers:
            try:
                watcher(state, final=True)
            except (FinishedSimulation, SolverError):
                pass
    if error is not None:
        raise error
    return stop


def simulate(scene: Scene, resolution: Resolution, t_end: float, *,
             integrator: Integrator | None = None,
             observers: list[Observer] | tuple[Observer, ...] = (),
             seed: int | np.random.SeedSequence | None = None,
             guard: LengthError | None = None) -> SimulationResult:
    """Integrate ``scene`` from its initial shape to ``t_end`` (module docstring).

    Parameters
    ----------
    scene : Scene
        What is simulated.
    resolution : Resolution
        Grid points, time step, penalty (``None``: the scene's default) and GMRES tolerance.
    t_end : float
        End time in the scene's time unit, > 0 (fixed-step integrators round it up to
        whole steps).
    integrator : Integrator, optional
        The time-stepping scheme (default :class:`SemiImplicitBDF2`).
    observers : sequence of Observer
        Trackers, called at every step in order; any may end the run cleanly.
    seed : int, numpy.random.SeedSequence or None
        Root of the run's random stream (required by stochastic integrators, ignored by
        deterministic ones): same seed, same numbers.
    guard : LengthError, optional
        The inextensibility guard, checked at every step before the observers (default
        ``LengthError(0.05)``: a nodal length error above 5% fails the run).

    Returns
    -------
    SimulationResult
        The last state, ``stop_reason``, resolution and error indicators.

    Raises
    ------
    SolverError
        On non-finite values, a failed linear solve or a tripped guard (``action="raise"``),
        located in time and carrying the partial result.
    """
    require_positive("t_end", t_end)
    integrator = SemiImplicitBDF2() if integrator is None else integrator
    if not isinstance(integrator, Integrator):
        raise TypeError(f"integrator = {integrator!r} must be an Integrator "
                        "(e.g. SemiImplicitBDF2())")
    observers = list(observers)
    guard = LengthError() if guard is None else guard
    for watcher in (guard, *observers):
        if not isinstance(watcher, Observer):
            raise TypeError(f"observer {watcher!r} must be an Observer")
    root = seed_sequence(seed)
    if integrator.stochastic and root is None:
        raise ValueError(f"seed = None: the stochastic integrator {integrator!r} needs a seed")
    rng = np.random.default_rng(root) if root is not None else None
    resolution = resolution.for_scene(scene)
    start = time.perf_counter()
    grid = Grid(resolution.N)
    model = FilamentModel(scene, grid, resolution.penalty or 0.0, resolution.gmres_rtol)
    watchers: list[Observer] = [guard, *observers]
    stepper: Stepper | None = None
    last: State | None = None

    def result(last: State, kind: str, message: str) -> SimulationResult:
        node, total = length_error(last)
        seen = guard.max_node
        indicator = {"max_length_error": float(np.max(seen)) if seen.size else node,
                     "final_length_error": node, "final_total_length_error": total,
                     **(stepper.indicator() if stepper is not None else {})}
        return SimulationResult(scene, resolution, integrator, root, last.t, last.step,
                                last.x, last.tension, indicator,
                                time.perf_counter() - start, observers,
                                StopReason(kind, message, last.t))  # type: ignore[arg-type]

    try:
        stepper = integrator.start(model, scene.initial.positions(grid.s), resolution.dt,
                                   float(t_end), rng)
        while True:
            state = State(stepper.t, stepper.step, stepper.x, stepper.tension, stepper.x_s,
                          grid)
            if not (np.all(np.isfinite(state.x)) and np.all(np.isfinite(state.tension))):
                raise SolverError("non-finite positions or tension (blow-up)",
                                  diagnostic="blow-up")
            last = state
            stop = _observe(state, watchers, final=stepper.finished)
            if stop is not None:
                return result(state, stop.kind, stop.reason)
            if stepper.finished:
                return result(state, "end_time", "end time reached")
            stepper.advance()
    except SolverError as err:
        hint = _guard_hint(scene, resolution) if err.diagnostic == "length error" else None
        partial = result(last, "error", err.reason) if last is not None else None
        raise err.located(time=stepper.t if stepper else 0.0,
                          step=stepper.step if stepper else 0,
                          hint=hint, result=partial) from err
