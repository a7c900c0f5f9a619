"""One wrapper around :func:`solvers.filament.simulate` behind every filament measurement.

:func:`record_run` runs a scene at a resolution and samples it every ``interval`` with the
observers the claims read (midpoint tangent, gyration orientation, trajectory). A
``stop(x)`` condition may end the run cleanly (:class:`~solvers.filament.StopWhen`), and
with ``tolerate=True`` the length guard ends it cleanly too instead of failing it
(``LengthError(action="finish")``); either way the :class:`Recording` holds every sample up
to that point and says why the run stopped. The recording carries the resolution, the
solver's error indicators and the wall time of the simulation, so that a claim reusing a
cached run can still report what the measurement cost.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from solvers.filament import (
    GyrationOrientation,
    LengthError,
    MidpointTangent,
    Resolution,
    Scene,
    StopWhen,
    Trajectory,
    simulate,
)

__all__ = ["Recording", "record_run"]


@dataclass(frozen=True)
class Recording:
    """Sampled output of one run (arrays over the sample times ``t``).

    ``stop_reason`` is ``""`` when the run reached its end time, else the reason and time
    of the clean stop (a ``stop`` condition, or the tolerated length guard).
    """

    t: np.ndarray
    midpoint: np.ndarray          # (n, 3)
    midpoint_angle: np.ndarray    # tangent angle at s = 1/2 from +x, unwrapped
    gyration_angle: np.ndarray    # mean orientation [thesis eq. 2.32], mod pi, unwrapped
    x: np.ndarray                 # (n, N, 3) shapes
    tension: np.ndarray           # (n, N)
    s: np.ndarray
    stop_reason: str
    resolution: dict
    error_indicator: dict
    wall_s: float

    def indicator(self) -> dict:
        """Error indicators plus the simulation's wall time, for a claim's Part."""
        return {**self.error_indicator, "simulation_wall_s": round(self.wall_s, 3)}


def record_run(scene: Scene, N: int, dt: float, t_end: float, interval: float, *,
               stop: Callable[[np.ndarray], str | None] | None = None,
               max_length_error: float = 0.05, tolerate: bool = False) -> Recording:
    """Run ``scene`` with ``N`` points and step ``dt`` to ``t_end``, sampled every ``interval``.

    ``stop(x)`` (positions (N, 3) at each sample) returns a reason to end the run cleanly,
    or ``None``. The length guard fails the run (``SolverError``) once the nodal length
    error exceeds ``max_length_error``, or, with ``tolerate=True``, ends it cleanly.
    """
    mid, gyr, traj = MidpointTangent(interval), GyrationOrientation(interval), Trajectory(interval)
    observers = [mid, gyr, traj]
    if stop is not None:
        observers.append(StopWhen(lambda state: stop(state.x), interval))
    guard = LengthError(max_length_error, action="finish" if tolerate else "raise")
    result = simulate(scene, Resolution(N=N, dt=dt), t_end, observers=observers, guard=guard)
    return Recording(t=mid.t, midpoint=mid.position, midpoint_angle=mid.angle,
                     gyration_angle=gyr.angle, x=traj.x, tension=traj.tension,
                     s=np.linspace(0.0, 1.0, N),
                     stop_reason="" if result.completed else str(result.stop_reason),
                     resolution=result.resolution.as_dict(),
                     error_indicator=result.error_indicator, wall_s=result.wall_time)
