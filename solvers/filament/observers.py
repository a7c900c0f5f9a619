r"""Observers (trackers) of a filament run: they record diagnostics and check invariants.

An observer is called with the :class:`State` of every step and records it when its
``interval`` (in the scene's time unit; ``None``: every step) has elapsed, and always
records the final state. An observer ends a run in one of two ways:

- cleanly, by raising :class:`FinishedSimulation` with a reason (in the spirit of
  py-pde's ``FinishedSimulation``): :func:`~solvers.filament.simulate` then returns a
  :class:`~solvers.filament.SimulationResult` whose ``stop_reason`` carries that reason
  and whose observers all hold the state at which the run ended (:class:`StopWhen` wraps
  a condition);
- as a failure, by raising :class:`~solvers.errors.SolverError`: ``simulate`` re-raises
  it, carrying the partial result.

:class:`LengthError` is the run's guard on inextensibility and does either
(``action="raise"`` or ``"finish"``).
"""

from __future__ import annotations

import numbers
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from theory.parameters import require_choice

from ..errors import SolverError
from .grid import Grid

__all__ = ["State", "Observer", "FinishedSimulation", "StopWhen", "Trajectory", "CentreOfMass",
           "MidpointTangent", "GyrationOrientation", "LengthError", "GUARD_ACTIONS",
           "length_error"]

GUARD_ACTIONS = ("raise", "finish")


class FinishedSimulation(Exception):
    """Raised by an observer to end a run cleanly.

    Parameters
    ----------
    reason : str
        Why the run ends; it becomes the result's ``stop_reason.message``.
    kind : str
        ``"observer"`` (an observer's condition) or ``"guard"`` (an invariant guard
        that is set to finish rather than raise).
    """

    def __init__(self, reason: str, kind: str = "observer"):
        super().__init__(reason)
        self.reason, self.kind = reason, kind


@dataclass(frozen=True)
class State:
    """The filament at one time: positions ``x`` (N, 3), tension ``tension`` (N,) in the
    scene's force unit, tangent ``x_s`` (N, 3), and the grid."""

    t: float
    step: int
    x: np.ndarray
    tension: np.ndarray
    x_s: np.ndarray
    grid: Grid


def length_error(state: State) -> tuple[float, float]:
    """Length errors of a state.

    Parameters
    ----------
    state : State
        The filament at one time.

    Returns
    -------
    tuple of float
        (max over nodes of ||x_s| - 1|, |total length - 1|).
    """
    speed = np.linalg.norm(state.x_s, axis=1)
    return float(np.max(np.abs(speed - 1.0))), float(abs(state.grid.integrate(speed) - 1.0))


class Observer:
    """Base class of the trackers; subclasses implement :meth:`record`.

    Parameters
    ----------
    interval : float or None
        Recording interval in the scene's time unit (``None``: every step).

    Attributes
    ----------
    times : list of float
        The times recorded so far (``t`` as an array).
    """

    def __init__(self, interval: float | None = None):
        if interval is not None and not (np.isfinite(interval) and interval > 0):
            raise ValueError(f"interval = {interval!r} must be positive and finite")
        self.interval = interval
        self.times: list[float] = []
        self._next = -np.inf
        self._last: tuple[float, int] | None = None

    def __call__(self, state: State, final: bool = False) -> None:
        # Record at the first state at or after each multiple of the interval (counted from
        # the first record, so that records do not drift), and always the final state.
        if self._last == (state.t, state.step):
            return                      # already recorded (a run ending at this state)
        slack = 1e-9 * (self.interval or 0.0)
        due = self.interval is None or state.t >= self._next - slack
        if due or (final and (not self.times or self.times[-1] < state.t)):
            if self.interval is not None:
                origin = self.times[0] if self.times else state.t
                periods = np.floor((state.t - origin + slack) / self.interval) + 1
                self._next = origin + periods * self.interval
            self.times.append(state.t)
            self._last = (state.t, state.step)
            self.record(state)

    def record(self, state: State) -> None:
        """Record ``state``; may raise :class:`FinishedSimulation` or ``SolverError``."""
        raise NotImplementedError

    @property
    def t(self) -> np.ndarray:
        return np.asarray(self.times)


class Trajectory(Observer):
    """Positions and tension profiles: ``x`` (n_times, N, 3), ``tension`` (n_times, N)."""

    def __init__(self, interval: float | None = None):
        super().__init__(interval)
        self._x: list[np.ndarray] = []
        self._T: list[np.ndarray] = []

    def record(self, state):
        self._x.append(state.x.copy())
        self._T.append(state.tension.copy())

    @property
    def x(self) -> np.ndarray:
        return np.asarray(self._x)

    @property
    def tension(self) -> np.ndarray:
        return np.asarray(self._T)


class CentreOfMass(Observer):
    """Arc-length average of the positions (trapezoidal rule): ``position`` (n, 3)."""

    def __init__(self, interval: float | None = None):
        super().__init__(interval)
        self._p: list[np.ndarray] = []

    def record(self, state):
        self._p.append(state.grid.integrate(state.x))

    @property
    def position(self) -> np.ndarray:
        return np.asarray(self._p)


def _unwrap(angles: list[float], period: float) -> np.ndarray:
    a = np.asarray(angles)
    return np.unwrap(a, period=period) if a.size else a


class MidpointTangent(Observer):
    r"""Position ``position`` and tangent ``tangent`` at ``s = 1/2``; ``angle`` is the
    tangent's angle from :math:`+\hat x` in the x-y plane, unwrapped to be continuous.
    (The thesis's sedimentation angle, measured from :math:`-\hat y`, is ``angle + pi/2``.)"""

    def __init__(self, interval: float | None = None):
        super().__init__(interval)
        self._p: list[np.ndarray] = []
        self._tan: list[np.ndarray] = []

    def record(self, state):
        self._p.append(state.grid.at_midpoint(state.x))
        self._tan.append(state.grid.tangent_at_midpoint(state.x))

    @property
    def position(self) -> np.ndarray:
        return np.asarray(self._p)

    @property
    def tangent(self) -> np.ndarray:
        return np.asarray(self._tan)

    @property
    def angle(self) -> np.ndarray:
        tan = self.tangent
        return _unwrap(list(np.arctan2(tan[:, 1], tan[:, 0])) if len(tan) else [], 2 * np.pi)


class GyrationOrientation(Observer):
    r"""Mean orientation from the gyration tensor [thesis eq. 2.32]

    .. math:: S = \int_0^1\!\int_0^{s_1} (x(s_1) - x(s_2))(x(s_1) - x(s_2))\, ds_2\, ds_1
              = \int_0^1 x x^T ds - \bar x \bar x^T,

    whose eigenvector of largest eigenvalue is the mean orientation. ``angle``: its angle
    from :math:`+\hat x` in the x-y plane, defined modulo :math:`\pi` and unwrapped to be
    continuous; ``eigenvalues`` (n, 3) ascending.
    """

    def __init__(self, interval: float | None = None):
        super().__init__(interval)
        self._angle: list[float] = []
        self._eig: list[np.ndarray] = []

    def record(self, state):
        g = state.grid
        mean = g.integrate(state.x)
        S = g.integrate(state.x[:, :, None] * state.x[:, None, :]) - np.outer(mean, mean)
        vals, vecs = np.linalg.eigh(S)
        axis = vecs[:, -1]
        self._angle.append(float(np.arctan2(axis[1], axis[0])))
        self._eig.append(vals)

    @property
    def angle(self) -> np.ndarray:
        return _unwrap(self._angle, np.pi)

    @property
    def eigenvalues(self) -> np.ndarray:
        return np.asarray(self._eig)


class LengthError(Observer):
    """Inextensibility guard: records ``max_node`` (max ||x_s| - 1|) and ``total``
    (|length - 1|) and acts once ``max_node`` exceeds ``threshold``.

    Parameters
    ----------
    threshold : float
        The largest tolerated nodal length error, > 0 (``inf``: record only).
    interval : float or None
        Recording interval (``None``: every step, as the run's guard does).
    action : str
        ``"raise"``: a :class:`~solvers.errors.SolverError` (the run failed);
        ``"finish"``: :class:`FinishedSimulation` of kind ``"guard"`` (the run ends
        cleanly and its result says why).
    """

    def __init__(self, threshold: float = 0.05, interval: float | None = None,
                 action: str = "raise"):
        super().__init__(interval)
        if isinstance(threshold, bool) or not isinstance(threshold, numbers.Real) \
                or not threshold > 0:
            raise ValueError(f"threshold = {threshold!r} must be a number in (0, inf]")
        require_choice("action", action, GUARD_ACTIONS)
        self.threshold: float = float(threshold)
        self.action: str = action
        self._node: list[float] = []
        self._total: list[float] = []

    def record(self, state):
        node, total = length_error(state)
        self._node.append(node)
        self._total.append(total)
        if not node <= self.threshold:
            message = f"length error {node:.3e} exceeds the threshold {self.threshold:g}"
            if self.action == "finish":
                raise FinishedSimulation(message, kind="guard")
            raise SolverError(message, time=state.t, step=state.step,
                              diagnostic="length error")

    @property
    def max_node(self) -> np.ndarray:
        return np.asarray(self._node)

    @property
    def total(self) -> np.ndarray:
        return np.asarray(self._total)


class StopWhen(Observer):
    """Ends the run cleanly when ``condition(state)`` returns a reason.

    Parameters
    ----------
    condition : callable
        ``condition(state) -> str | None``, evaluated at every recorded state; a
        non-empty string ends the run with that reason (:class:`FinishedSimulation`).
    interval : float or None
        Evaluation interval (``None``: every step).
    """

    def __init__(self, condition: Callable[[State], str | None],
                 interval: float | None = None):
        super().__init__(interval)
        if not callable(condition):
            raise TypeError(f"condition = {condition!r} must be callable")
        self.condition = condition

    def record(self, state):
        reason = self.condition(state)
        if reason:
            raise FinishedSimulation(str(reason))
