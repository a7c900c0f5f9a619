r"""Time stepping: the second-order semi-implicit BDF scheme [thesis eq. 2.15-2.17].

With :math:`\tilde x = 2x^n - x^{n-1}` and the explicit terms :math:`N` of
:mod:`solvers.filament.model` (which include the tension, solved at every step),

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
order drops to one (``tests/solvers/test_convergence.py``). We therefore take the
first-order step with :math:`\Delta t/2^K` and double the step with the variable-step
BDF2 of Wang & Ruuth (2008),

.. math::
    \frac{1}{k_n}\Big[\frac{1+2\omega}{1+\omega}x^{n+1} - (1+\omega)x^n
      + \frac{\omega^2}{1+\omega}x^{n-1}\Big] = (1+\omega)N^n - \omega N^{n-1}
      + I(\tilde x, x^{n+1}),

with :math:`\omega = k_n/k_{n-1}` and :math:`\tilde x = (1+\omega)x^n - \omega x^{n-1}`,
through the levels :math:`\Delta t\,2^{-K}, 2^{1-K}, \dots, 1/2, 1`, after which the steps
are :math:`\Delta t` and the times are multiples of it. ``startup_doublings = 0`` gives
the thesis's start.

The length-error penalty :math:`\zeta` [thesis eq. 2.13] is explicit; the scheme damps
length errors only for :math:`\zeta\Delta t < 2/3`, so ``penalty * dt`` must stay below
1/2. Default: the thesis's :math:`\zeta = 400` when that is stable, else
:math:`0.25/\Delta t`.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from theory.parameters import require_in_range, require_integer, require_positive

from .errors import SolverError
from .grid import Grid
from .model import FilamentModel
from .observers import LengthError, Observer, State, length_error
from .scene import Scene

__all__ = ["Resolution", "SimulationResult", "simulate", "default_penalty"]

THESIS_PENALTY = 400.0


def default_penalty(dt: float) -> float:
    """The thesis's zeta = 400 [thesis section 4.2.2] where stable, else 0.25/dt."""
    return min(THESIS_PENALTY, 0.25 / dt)


@dataclass(frozen=True)
class Resolution:
    """Numerical resolution: ``N`` grid points, time step ``dt``, penalty ``zeta``."""

    N: int
    dt: float
    penalty: float | None = None

    def __post_init__(self):
        Grid(self.N)  # validates N
        require_positive("dt", self.dt)
        if self.penalty is None:
            object.__setattr__(self, "penalty", default_penalty(self.dt))
        require_positive("penalty", self.penalty, allow_zero=True)
        require_in_range("penalty*dt", self.penalty * self.dt, 0.0, 0.5, low_open=False,
                         why="the explicit length penalty is unstable beyond ~2/3")

    def as_dict(self) -> dict:
        return {"N": self.N, "dt": self.dt, "penalty": self.penalty}


@dataclass
class SimulationResult:
    """Final state, the resolution used, error indicators and the observers."""

    scene: Scene
    resolution: Resolution
    t: float
    steps: int
    x: np.ndarray
    tension: np.ndarray
    error_indicator: dict
    wall_time: float
    observers: list = field(default_factory=list)


def step_sizes(dt: float, steps: int, doublings: int) -> list[float]:
    """Step sizes: the start-up ramp dt/2^K, dt/2^K, dt/2^(K-1), ..., dt/2 (summing to dt),
    then ``steps - 1`` steps of dt (see the module docstring)."""
    ramp = [dt * 2.0**-doublings] + [dt * 2.0 ** (j - doublings) for j in range(doublings)]
    return ramp + [dt] * (steps - 1)


def simulate(scene: Scene, resolution: Resolution, t_end: float,
             observers: list[Observer] | tuple = (), max_length_error: float = 0.05,
             gmres_rtol: float = 1e-10, startup_doublings: int = 10) -> SimulationResult:
    """Integrate ``scene`` from its initial shape to ``t_end`` (rounded up to whole steps).

    Raises :class:`SolverError` (with time, step and diagnostic) on non-finite values, a
    failed linear solve, or a length error above ``max_length_error``.
    """
    require_positive("t_end", t_end)
    startup_doublings = require_integer("startup_doublings", startup_doublings, 0, 40)
    start = time.perf_counter()
    grid = Grid(resolution.N)
    model = FilamentModel(scene, grid, resolution.penalty, gmres_rtol)
    dt = resolution.dt
    steps = max(1, math.ceil(t_end / dt - 1e-9))
    sizes = step_sizes(dt, steps, startup_doublings)
    # Exact times: powers of two during the ramp, then multiples of dt.
    ramp = len(sizes) - steps + 1
    times = [0.0] + [sum(sizes[:i + 1]) for i in range(ramp - 1)] + \
        [n * dt for n in range(1, steps + 1)]
    guard = LengthError(max_length_error)
    watchers = [guard, *observers]
    level = 0

    def observe(x, T, x_s):
        state = State(times[level], level, x, T, x_s, grid)
        final = level == len(sizes)
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(T))):
            raise SolverError("non-finite positions or tension (blow-up)", time=state.t,
                              step=level, diagnostic="blow-up")
        for w in watchers:
            w(state, final=final)

    x_prev = scene.initial.positions(grid.s)
    try:
        N_prev, T, x_s = model.explicit(x_prev, 0.0)
        observe(x_prev, T, x_s)
        k_prev = sizes[0]                      # first step: implicit-explicit Euler
        x = model.implicit_solve(1.0 / k_prev, x_prev, x_prev / k_prev + N_prev, x_prev)
        for level in range(1, len(sizes) + 1):
            N_now, T, x_s = model.explicit(x, times[level], T)
            observe(x, T, x_s)
            if level == len(sizes):
                break
            k = sizes[level]
            w = k / k_prev
            x_tilde = (1.0 + w) * x - w * x_prev
            rhs = ((1.0 + w) * x - w**2 / (1.0 + w) * x_prev) / k + (1.0 + w) * N_now \
                - w * N_prev
            x_next = model.implicit_solve((1.0 + 2.0 * w) / ((1.0 + w) * k), x_tilde, rhs,
                                          x_tilde)
            x_prev, x, N_prev, k_prev = x, x_next, N_now, k
    except SolverError as err:
        if err.step is None:
            raise err.at(times[level], level) from err
        raise
    node, total = length_error(State(times[-1], level, x, T, x_s, grid))
    indicator = {"max_length_error": float(np.max(guard.max_node)),
                 "final_length_error": node, "final_total_length_error": total}
    return SimulationResult(scene, resolution, times[-1], len(sizes), x, T, indicator,
                            time.perf_counter() - start, list(observers))
