r"""Observers (trackers) of a filament run: they record diagnostics and check invariants.

An observer is called with the :class:`State` of every step and records it when its
``interval`` (in the scene's time unit; ``None``: every step) has elapsed. Invariant
checks raise :class:`~solvers.filament.errors.SolverError`, which stops the run.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import SolverError
from .grid import Grid

__all__ = ["State", "Observer", "Trajectory", "CentreOfMass", "MidpointTangent",
           "GyrationOrientation", "LengthError", "length_error"]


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
    """(max over nodes of ||x_s| - 1|, |total length - 1|)."""
    speed = np.linalg.norm(state.x_s, axis=1)
    return float(np.max(np.abs(speed - 1.0))), float(abs(state.grid.integrate(speed) - 1.0))


class Observer:
    """Base class. Subclasses implement :meth:`record`."""

    def __init__(self, interval: float | None = None):
        if interval is not None and not (np.isfinite(interval) and interval > 0):
            raise ValueError(f"interval = {interval!r} must be positive and finite")
        self.interval = interval
        self.times: list[float] = []
        self._next = -np.inf

    def __call__(self, state: State, final: bool = False) -> None:
        # Record at the first state at or after each multiple of the interval (counted from
        # the first record, so that records do not drift), and always the final state.
        slack = 1e-9 * (self.interval or 0.0)
        due = self.interval is None or state.t >= self._next - slack
        if due or (final and (not self.times or self.times[-1] < state.t)):
            if self.interval is not None:
                origin = self.times[0] if self.times else state.t
                periods = np.floor((state.t - origin + slack) / self.interval) + 1
                self._next = origin + periods * self.interval
            self.times.append(state.t)
            self.record(state)

    def record(self, state: State) -> None:
        raise NotImplementedError

    @property
    def t(self) -> np.ndarray:
        return np.asarray(self.times)


class Trajectory(Observer):
    """Positions and tension profiles: ``x`` (n_times, N, 3), ``tension`` (n_times, N)."""

    def __init__(self, interval: float | None = None):
        super().__init__(interval)
        self._x, self._T = [], []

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
        self._p = []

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
        self._p, self._tan = [], []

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
        self._angle, self._eig = [], []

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
    """Inextensibility check: records ``max_node`` (max ||x_s| - 1|) and ``total``
    (|length - 1|) and raises :class:`SolverError` once ``max_node`` exceeds ``threshold``."""

    def __init__(self, threshold: float = 0.05, interval: float | None = None):
        super().__init__(interval)
        if not (np.isfinite(threshold) and threshold > 0):
            raise ValueError(f"threshold = {threshold!r} must be positive and finite")
        self.threshold = threshold
        self._node, self._total = [], []

    def record(self, state):
        node, total = length_error(state)
        self._node.append(node)
        self._total.append(total)
        if not node <= self.threshold:
            raise SolverError(f"length error {node:.3e} exceeds the threshold "
                              f"{self.threshold:g}", time=state.t, step=state.step,
                              diagnostic="length error")

    @property
    def max_node(self) -> np.ndarray:
        return np.asarray(self._node)

    @property
    def total(self) -> np.ndarray:
        return np.asarray(self._total)
