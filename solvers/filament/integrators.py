r"""Time integrators of the filament model: objects that own step sizes and one step.

An :class:`Integrator` is a specification (its parameters only); :meth:`Integrator.start`
binds it to a discrete model and an initial shape and returns a :class:`Stepper`, the
state of one run, which :func:`~solvers.filament.simulate` advances until
:attr:`Stepper.finished`. A stepper always holds a fully evaluated state (positions,
tension, tangent at :attr:`Stepper.t`), so the run loop can hand it to the observers.

The model interface an integrator uses (see :class:`~solvers.filament.model.FilamentModel`):
``explicit(x, t, tension_guess) -> (N(x), T, x_s)`` and
``implicit_solve(shift, x_tilde, rhs, guess)``, which solves
:math:`\text{shift}\,x + m b(\Lambda_{\tilde x} + \mathcal K_{\tilde x})[(Bx_{ss})_{ss}]
= \text{rhs}`.

**SemiImplicitBDF2** -- the second-order semi-implicit BDF scheme [thesis eq. 2.15-2.17].
With :math:`\tilde x = 2x^n - x^{n-1}` and the explicit terms :math:`N` (which include
the tension, solved at every step),

.. math::
    \frac{3x^{n+1} - 4x^n + x^{n-1}}{2\Delta t}
      + m b\, (\Lambda_{\tilde x} + \mathcal K_{\tilde x})[(B x^{n+1}_{ss})_{ss}]
    = 2N(x^n) - N(x^{n-1}),

the stiff bending term implicit with its mobility extrapolated, everything else
extrapolated. Local scenes solve a banded system (cost :math:`O(N)` per step), non-local
ones GMRES (:math:`O(N^2)`).

Start-up. The thesis takes one first-order step (implicit-explicit Euler) of size
:math:`\Delta t`. When the initial shape is not on the slow manifold of the dynamics
-- a straight filament released under gravity bends within
:math:`\sim 1/(b(c+1)k_1^4)`, far shorter than :math:`\Delta t` -- that step commits an
:math:`O(\Delta t)` error in the slow variables (orientation, position) and the observed
order drops to one (``tests/solvers/test_convergence.py``). The integrator therefore
takes the first-order step with :math:`\Delta t/2^K` and doubles the step with the
variable-step BDF2 of Wang & Ruuth (2008),

.. math::
    \frac{1}{k_n}\Big[\frac{1+2\omega}{1+\omega}x^{n+1} - (1+\omega)x^n
      + \frac{\omega^2}{1+\omega}x^{n-1}\Big] = (1+\omega)N^n - \omega N^{n-1}
      + I(\tilde x, x^{n+1}),

with :math:`\omega = k_n/k_{n-1}` and :math:`\tilde x = (1+\omega)x^n - \omega x^{n-1}`,
through the levels :math:`\Delta t\,2^{-K}, 2^{1-K}, \dots, 1/2, 1`, after which the steps
are :math:`\Delta t` and the times are multiples of it. ``startup_doublings = 0`` gives
the thesis's start.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import asdict, dataclass, is_dataclass
from typing import Any, Protocol

import numpy as np

from theory.parameters import require_integer

__all__ = ["Integrator", "Stepper", "FilamentDynamics", "SemiImplicitBDF2",
           "BDF2Stepper", "step_sizes"]


class FilamentDynamics(Protocol):
    """The part of a discrete filament model that an integrator calls."""

    def explicit(self, x: np.ndarray, t: float,
                 tension_guess: np.ndarray | None = None
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...

    def implicit_solve(self, shift: float, x_tilde: np.ndarray, rhs: np.ndarray,
                       guess: np.ndarray) -> np.ndarray: ...


class Stepper(ABC):
    """The state of one run of an integrator.

    Attributes
    ----------
    t : float
        Current time (scene units).
    step : int
        Number of steps taken.
    x, tension, x_s : numpy.ndarray
        Positions (N, 3), tension (N,) and tangent (N, 3) at ``t``.
    finished : bool
        True once ``t`` has reached the end time.
    """

    t: float
    step: int
    x: np.ndarray
    tension: np.ndarray
    x_s: np.ndarray
    finished: bool

    @abstractmethod
    def advance(self) -> None:
        """Take one step and evaluate the new state."""

    def indicator(self) -> dict[str, Any]:
        """Error indicators of the time integration (empty for fixed-step schemes)."""
        return {}


class Integrator(ABC):
    """A time-integration scheme (parameters only; see the module docstring)."""

    #: Whether the scheme integrates thermal noise (it then needs a random generator).
    stochastic: bool = False

    @abstractmethod
    def start(self, model: FilamentDynamics, x0: np.ndarray, dt: float, t_end: float,
              rng: np.random.Generator | None = None) -> Stepper:
        """Bind the scheme to ``model`` and the initial positions ``x0``.

        Parameters
        ----------
        model : FilamentDynamics
            The discrete model of the scene.
        x0 : numpy.ndarray
            Initial positions, shape (N, 3).
        dt : float
            The time step of the resolution.
        t_end : float
            End time (scene units; schemes with fixed steps round it up to whole steps).
        rng : numpy.random.Generator, optional
            The run's random stream (stochastic schemes only).

        Returns
        -------
        Stepper
            The run state at ``t = 0``, fully evaluated.
        """

    def as_dict(self) -> dict[str, Any]:
        """Name and parameters, for reports."""
        params: dict[str, Any] = asdict(self) if is_dataclass(self) else {}
        return {"integrator": type(self).__name__, **params}


def step_sizes(dt: float, steps: int, doublings: int) -> list[float]:
    """Step sizes of :class:`SemiImplicitBDF2`.

    Parameters
    ----------
    dt : float
        The time step after the start-up ramp.
    steps : int
        Number of steps of ``dt`` that the run would take without a ramp.
    doublings : int
        ``K``: the ramp is dt/2^K, dt/2^K, dt/2^(K-1), ..., dt/2 (summing to dt).

    Returns
    -------
    list of float
        The ramp followed by ``steps - 1`` steps of ``dt``.
    """
    ramp = [dt * 2.0**-doublings] + [dt * 2.0 ** (j - doublings) for j in range(doublings)]
    return ramp + [dt] * (steps - 1)


@dataclass(frozen=True)
class SemiImplicitBDF2(Integrator):
    """The thesis's semi-implicit BDF2 with a start-up ramp (module docstring).

    Parameters
    ----------
    startup_doublings : int
        ``K``, the number of step doublings of the start-up ramp (0: the thesis's single
        first-order step of size dt), in [0, 40].
    """

    startup_doublings: int = 10

    def __post_init__(self):
        object.__setattr__(self, "startup_doublings",
                           require_integer("startup_doublings", self.startup_doublings, 0, 40))

    def start(self, model, x0, dt, t_end, rng=None) -> BDF2Stepper:
        steps = max(1, math.ceil(t_end / dt - 1e-9))
        return BDF2Stepper(model, np.asarray(x0, dtype=float), dt,
                           step_sizes(dt, steps, self.startup_doublings), steps)


class BDF2Stepper(Stepper):
    """One run of :class:`SemiImplicitBDF2`."""

    def __init__(self, model: FilamentDynamics, x0: np.ndarray, dt: float,
                 sizes: list[float], steps: int):
        self.model, self.sizes = model, sizes
        # Exact times: powers of two during the ramp, then multiples of dt.
        ramp = len(sizes) - steps + 1
        self.times = ([0.0] + [math.fsum(sizes[:i + 1]) for i in range(ramp - 1)]
                      + [n * dt for n in range(1, steps + 1)])
        self.step, self.t = 0, 0.0
        self.x = x0
        self._N, self.tension, self.x_s = model.explicit(x0, 0.0)
        self._x_prev: np.ndarray | None = None
        self._N_prev: np.ndarray | None = None
        self._k_prev = 0.0
        self.finished = False

    def advance(self) -> None:
        if self.finished:
            raise RuntimeError("the run has reached its end time")
        model, k = self.model, self.sizes[self.step]
        if self._x_prev is None or self._N_prev is None:
            # First step: implicit-explicit Euler.
            x_next = model.implicit_solve(1.0 / k, self.x, self.x / k + self._N, self.x)
        else:
            w = k / self._k_prev
            x_tilde = (1.0 + w) * self.x - w * self._x_prev
            rhs = (((1.0 + w) * self.x - w**2 / (1.0 + w) * self._x_prev) / k
                   + (1.0 + w) * self._N - w * self._N_prev)
            x_next = model.implicit_solve((1.0 + 2.0 * w) / ((1.0 + w) * k), x_tilde, rhs,
                                          x_tilde)
        self._x_prev, self._N_prev, self._k_prev = self.x, self._N, k
        self.step += 1
        self.t = self.times[self.step]
        self.x = x_next
        self._N, self.tension, self.x_s = model.explicit(x_next, self.t, self.tension)
        self.finished = self.step == len(self.sizes)
