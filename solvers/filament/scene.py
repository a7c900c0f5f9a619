r"""The physical set-up of a filament simulation: a :class:`Scene`.

A scene says *what* is simulated, never *how* (resolution and time step belong to the
solver). The dimensionless centreline equation it describes is

.. math::
    x_t = a\, u_0(x, t) - m\, (\Lambda + \mathcal K)[f], \qquad
    f = -(T x_s)_s + b\, (B x_{ss})_{ss} - F_g(s)\, \hat y,

[thesis eq. 2.6-2.7, 2.27a, 4.7-4.8] with coefficients fixed by the scene:

=====================  ===============  ===============  ===========  =============
scene                  :math:`a`        :math:`m`        :math:`b`    force unit
=====================  ===============  ===============  ===========  =============
flow, elastic time     :math:`\bar\mu`  1                1            :math:`\kappa/L^2`
flow, flow time        1                :math:`1/\bar\mu` 1           :math:`\kappa/L^2`
gravity                0                1                :math:`\beta` weight :math:`F_G`
no flow, no gravity    0                1                1            :math:`\kappa/L^2`
=====================  ===============  ===============  ===========  =============

Elastic time is :math:`8\pi\mu L^4/\kappa` (chapter 2), flow time :math:`1/\dot\gamma`
(section 2.5.1), sedimentation time :math:`8\pi\mu L^2/F_G` (chapter 4). The tension is
always reported in the force unit of the table, as in the thesis.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from theory.parameters import (
    Slenderness,
    require_choice,
    require_finite,
    require_positive,
    stiffness_profile,
    thickness_profile,
)

from .flows import Flow, make_flow

__all__ = ["Scene", "Gravity", "StraightFilament", "CurveShape", "CosinePerturbation",
           "HYDRODYNAMICS", "TIME_UNITS"]

HYDRODYNAMICS = ("local", "nonlocal")
TIME_UNITS = ("elastic", "flow")


@dataclass(frozen=True)
class Gravity:
    r"""Sedimentation under gravity along :math:`-\hat y` with elasto-gravitation number
    :math:`\beta = \pi E a^4/(4 F_G L^2)` [thesis eq. 4.7]. The force density follows
    the scene's thickness profile."""

    beta: float

    def __post_init__(self):
        require_positive("beta", self.beta)


@dataclass(frozen=True)
class CosinePerturbation:
    r"""Normal displacement :math:`u(s) = \text{amplitude}\,\cos(4\pi k s)`
    [thesis section 4.4: :math:`10^{-4}\cos(4\pi s)`]."""

    amplitude: float = 1e-4
    k: float = 1.0

    def __post_init__(self):
        require_finite("amplitude", self.amplitude)
        require_finite("k", self.k)

    def __call__(self, s: np.ndarray) -> np.ndarray:
        return self.amplitude * np.cos(4.0 * np.pi * self.k * s)


@dataclass(frozen=True)
class StraightFilament:
    r"""A straight filament through ``center`` whose tangent :math:`x_s` (from ``s = 0`` to
    ``s = 1``) makes ``angle`` with :math:`+\hat x` in the x-y plane, optionally displaced
    normally (in-plane) by ``perturbation(s)``.

    For the sedimentation angle :math:`\theta` of the thesis (between :math:`-\hat y` and
    the tangent, eq. 4.13) use ``angle = theta - pi/2``.
    """

    angle: float = 0.0
    center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    perturbation: Callable[[np.ndarray], np.ndarray] | None = None

    def __post_init__(self):
        require_finite("angle", self.angle)
        require_finite("center", self.center)
        if np.shape(self.center) != (3,):
            raise ValueError(f"center = {self.center!r} must have three components")

    def positions(self, s: np.ndarray) -> np.ndarray:
        tangent = np.array([np.cos(self.angle), np.sin(self.angle), 0.0])
        normal = np.array([-np.sin(self.angle), np.cos(self.angle), 0.0])
        x = np.asarray(self.center, dtype=float) + np.outer(s - 0.5, tangent)
        if self.perturbation is not None:
            x = x + np.outer(np.asarray(self.perturbation(s), dtype=float), normal)
        return x


@dataclass(frozen=True)
class CurveShape:
    """An arbitrary initial centreline ``positions(s) -> (len(s), 3)`` on ``s in [0, 1]``,
    e.g. a previous run's final shape (``CurveShape.from_nodes(result.x)``). It should be
    parametrized by arc length; the length error it carries shows in the run's
    error indicator."""

    function: Callable[[np.ndarray], np.ndarray]

    @classmethod
    def from_nodes(cls, x: np.ndarray) -> CurveShape:
        """Cubic interpolation of nodal positions on an equally spaced grid."""
        from scipy.interpolate import CubicSpline

        x = np.asarray(x, dtype=float)
        return cls(CubicSpline(np.linspace(0.0, 1.0, x.shape[0]), x, axis=0))

    def positions(self, s: np.ndarray) -> np.ndarray:
        x = np.asarray(self.function(s), dtype=float)
        if x.shape != (len(s), 3) or not np.all(np.isfinite(x)):
            raise ValueError(f"initial shape returned {x.shape} (or non-finite values); "
                             f"expected finite positions of shape {(len(s), 3)}")
        return x


@dataclass(frozen=True)
class Scene:
    """What is simulated: flow or gravity, filament properties, initial shape.

    Parameters
    ----------
    epsilon : aspect ratio a/L in (0, 0.5).
    flow : ``None``/``"none"``, ``"shear"``, ``"extension"``, ``"compression"``,
        ``"taylor-green"`` (cell size 1; pass ``TaylorGreen(w)`` for others) or a
        :class:`~solvers.filament.flows.Flow` (e.g. ``CallableFlow``).
    mu_bar : flow strength :math:`8\\pi\\mu\\dot\\gamma L^4/\\kappa` [eq. 2.8]; required
        with a flow.
    time_unit : ``"elastic"`` or ``"flow"`` (flow scenes only; see module docstring).
    gravity : :class:`Gravity` or ``None``. A scene has a flow or gravity, not both.
    thickness : ``"spheroidal"`` (constant c) or ``"uniform"`` (c(s) varies).
    stiffness : ``"constant"`` (B = 1, the thesis's simulations) or
        ``"uniform-material"`` (B = r^4).
    hydrodynamics : ``"local"`` (Lambda only) or ``"nonlocal"`` (Lambda + K) [eq. 1.10].
    initial : the initial shape (:class:`StraightFilament` or :class:`CurveShape`).
    """

    epsilon: float = 0.01
    flow: Flow | str | None = None
    mu_bar: float | None = None
    time_unit: str = "elastic"
    gravity: Gravity | None = None
    thickness: str = "spheroidal"
    stiffness: str = "constant"
    hydrodynamics: str = "local"
    initial: StraightFilament | CurveShape = field(default_factory=StraightFilament)

    def __post_init__(self):
        Slenderness(self.epsilon)
        object.__setattr__(self, "flow", make_flow(self.flow))
        thickness_profile(self.thickness)
        stiffness_profile(self.stiffness, self.thickness)
        require_choice("hydrodynamics", self.hydrodynamics, HYDRODYNAMICS)
        require_choice("time_unit", self.time_unit, TIME_UNITS)
        if self.gravity is not None and not isinstance(self.gravity, Gravity):
            raise ValueError(f"gravity = {self.gravity!r} must be a Gravity(beta) or None")
        if self.flow is not None and self.gravity is not None:
            raise ValueError("a scene has an imposed flow or gravity, not both "
                             "(their dimensionless groups use different units)")
        if self.flow is not None:
            if self.mu_bar is None:
                raise ValueError("mu_bar = None: a scene with a flow needs its strength "
                                 "mu_bar in (0, inf)")
            require_positive("mu_bar", self.mu_bar)
        elif self.time_unit == "flow":
            raise ValueError("time_unit = 'flow' needs an imposed flow")
        if not isinstance(self.initial, StraightFilament | CurveShape):
            raise ValueError(f"initial = {self.initial!r} must be a StraightFilament or a "
                             "CurveShape")

    # -- the coefficients of the centreline equation (module docstring) ----------------
    @property
    def coefficients(self) -> tuple[float, float, float]:
        """(a, m, b): flow, mobility and bending coefficients."""
        if self.gravity is not None:
            return 0.0, 1.0, float(self.gravity.beta)
        if self.flow is None:
            return 0.0, 1.0, 1.0
        mu_bar = float(self.mu_bar)  # type: ignore[arg-type]  # set with every flow
        if self.time_unit == "flow":
            return 1.0, 1.0 / mu_bar, 1.0
        return mu_bar, 1.0, 1.0

    @property
    def imposed_rate(self) -> float:
        r"""The fastest rate the scene imposes, in its own time unit: :math:`a` times the
        flow's ``rate`` for a flow (:math:`\bar\mu` in elastic time, 1 in flow time for
        shear and extension), else 1 (the time unit's own rate)."""
        flow = self.imposed_flow
        if flow is None:
            return 1.0
        return self.coefficients[0] * float(flow.rate)

    @property
    def imposed_flow(self) -> Flow | None:
        """The flow as a :class:`Flow` (names are resolved at construction)."""
        return self.flow if isinstance(self.flow, Flow) else None

    @property
    def slenderness(self) -> Slenderness:
        return Slenderness(self.epsilon)
