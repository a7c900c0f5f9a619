r"""Imposed background flows :math:`u_0(x, t)` with their velocity gradients.

Every flow is dimensionless with unit strain rate; the scene's flow strength
(:math:`\bar\mu`, thesis eq. 2.8) and time unit scale it. ``velocity(x, t)`` takes
positions of shape ``(N, 3)`` and returns ``(N, 3)``; ``gradient(x, t)`` returns
``(N, 3, 3)`` with ``G[n, i, j] = d u_i / d x_j``, so that
:math:`\partial_s u_0 = G\, x_s` along the filament.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from theory.parameters import require_choice, require_positive

__all__ = ["Flow", "Shear", "PlanarExtension", "TaylorGreen", "CallableFlow", "make_flow",
           "FLOW_NAMES"]


class Flow:
    """Base class: a steady or unsteady imposed velocity field.

    ``rate`` is the flow's fastest strain or rotation rate (the largest magnitude of a
    velocity-gradient entry) at unit strength: 1 for shear and extension, ``1/w`` for
    Taylor-Green cells of size ``w``. The solver scales its default length penalty with
    it (:func:`~solvers.filament.default_penalty`).
    """

    rate: float = 1.0

    def velocity(self, x: np.ndarray, t: float) -> np.ndarray:
        raise NotImplementedError

    def gradient(self, x: np.ndarray, t: float) -> np.ndarray:
        raise NotImplementedError


def _constant_gradient(x: np.ndarray, G: np.ndarray) -> np.ndarray:
    return np.broadcast_to(G, (x.shape[0], 3, 3))


@dataclass(frozen=True)
class Shear(Flow):
    r"""Simple shear :math:`u_0 = (y, 0, 0)` [thesis section 2.5]."""

    def velocity(self, x, t):
        u = np.zeros_like(x)
        u[:, 0] = x[:, 1]
        return u

    def gradient(self, x, t):
        G = np.zeros((3, 3))
        G[0, 1] = 1.0
        return _constant_gradient(x, G)


@dataclass(frozen=True)
class PlanarExtension(Flow):
    r"""Planar extension :math:`u_0 = (x, -y, 0)` [thesis section 2.6.1].

    ``compressional=True`` reverses it, :math:`u_0 = (-x, y, 0)` [thesis section 2.6.2]:
    the x axis becomes the axis of compression.
    """

    compressional: bool = False

    @property
    def _sign(self) -> float:
        return -1.0 if self.compressional else 1.0

    def velocity(self, x, t):
        u = np.zeros_like(x)
        u[:, 0] = self._sign * x[:, 0]
        u[:, 1] = -self._sign * x[:, 1]
        return u

    def gradient(self, x, t):
        return _constant_gradient(x, np.diag([self._sign, -self._sign, 0.0]))


@dataclass(frozen=True)
class TaylorGreen(Flow):
    r"""Counter-rotating Taylor-Green cells [thesis eq. 3.1],

    .. math:: u_0 = (\sin(x/w)\cos(y/w),\ -\cos(x/w)\sin(y/w),\ 0),

    with dimensionless cell size :math:`w = W/(\pi L)`.
    """

    w: float = 1.0

    def __post_init__(self):
        require_positive("w", self.w)

    @property
    def rate(self) -> float:  # type: ignore[override]
        return 1.0 / self.w

    def velocity(self, x, t):
        X, Y = x[:, 0] / self.w, x[:, 1] / self.w
        u = np.zeros_like(x)
        u[:, 0] = np.sin(X) * np.cos(Y)
        u[:, 1] = -np.cos(X) * np.sin(Y)
        return u

    def gradient(self, x, t):
        X, Y = x[:, 0] / self.w, x[:, 1] / self.w
        G = np.zeros((x.shape[0], 3, 3))
        G[:, 0, 0] = np.cos(X) * np.cos(Y) / self.w
        G[:, 0, 1] = -np.sin(X) * np.sin(Y) / self.w
        G[:, 1, 0] = np.sin(X) * np.sin(Y) / self.w
        G[:, 1, 1] = -np.cos(X) * np.cos(Y) / self.w
        return G


@dataclass(frozen=True)
class CallableFlow(Flow):
    """Any user flow: ``velocity(x, t) -> (N, 3)`` and ``gradient(x, t) -> (N, 3, 3)``;
    ``rate``: its fastest strain or rotation rate at unit strength (see :class:`Flow`)."""

    velocity_function: Callable[[np.ndarray, float], np.ndarray]
    gradient_function: Callable[[np.ndarray, float], np.ndarray]
    rate: float = 1.0

    def __post_init__(self):
        if not (callable(self.velocity_function) and callable(self.gradient_function)):
            raise TypeError("velocity_function and gradient_function must be callable")
        require_positive("rate", self.rate)

    def velocity(self, x, t):
        u = np.asarray(self.velocity_function(x, t), dtype=float)
        if u.shape != x.shape:
            raise ValueError(f"flow velocity has shape {u.shape}, expected {x.shape}")
        return u

    def gradient(self, x, t):
        G = np.asarray(self.gradient_function(x, t), dtype=float)
        if G.shape != (x.shape[0], 3, 3):
            raise ValueError(f"flow gradient has shape {G.shape}, expected {(x.shape[0], 3, 3)}")
        return G


FLOW_NAMES = ("shear", "extension", "compression", "taylor-green")


def make_flow(flow: Flow | str | None) -> Flow | None:
    """Turn a flow name, ``None`` or a :class:`Flow` into a flow.

    Parameters
    ----------
    flow : Flow, str or None
        A flow, one of :data:`FLOW_NAMES` or ``"none"``, or ``None``.

    Returns
    -------
    Flow or None
        The flow (``None`` for no flow).
    """
    if flow is None or isinstance(flow, Flow):
        return flow
    require_choice("flow", flow, (*FLOW_NAMES, "none"))
    return {
        "none": None,
        "shear": Shear(),
        "extension": PlanarExtension(),
        "compression": PlanarExtension(compressional=True),
        "taylor-green": TaylorGreen(),
    }[flow]
