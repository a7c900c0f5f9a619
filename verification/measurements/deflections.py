r"""Deflections of a filament shape from a straight line, and their Fourier coefficients.

- :func:`normal_deflection`: from the line through the midpoint along the midpoint tangent
  [thesis eq. 4.12] (terminal shapes of a sedimenting filament, chapter 4.3);
- :func:`body_frame_deflection`: from the least-squares line of the positions, which
  removes rigid translation and rotation exactly (linear-stability measurements);
- :func:`half_coefficient`: :math:`\hat u_k` of a deflection over the trailing or
  leading half [thesis eq. 4.56].

Shapes are ``(N, 3)`` positions on the uniform grid ``s`` in [0, 1] of
:class:`solvers.filament.Grid`.
"""

from __future__ import annotations

import numpy as np

from solvers.filament import Grid
from theory.parameters import require_choice

__all__ = ["HALVES", "normal_deflection", "body_frame", "body_frame_deflection",
           "half_coefficient"]

#: The halves of a vertical filament: trailing (top, s < 1/2) and leading (bottom).
HALVES = ("trailing", "leading")


def normal_deflection(x: np.ndarray) -> np.ndarray:
    r"""Deflection from the straightened state, :math:`\hat n\cdot d(s)` [thesis eq. 4.12]:
    :math:`d = x - r - (s - 1/2)\hat t` with :math:`r, \hat t` the midpoint position and
    unit tangent, :math:`\hat n` the in-plane normal (eq. 4.14 at :math:`\theta = \pi/2`
    is :math:`+\hat y`)."""
    grid = Grid(x.shape[0])
    r, t = grid.at_midpoint(x), grid.tangent_at_midpoint(x)
    t = t / np.linalg.norm(t)
    normal = np.array([-t[1], t[0], 0.0])
    return (x - r - np.outer(grid.s - 0.5, t)) @ normal


def body_frame(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""The least-squares straight line of the positions ``x`` (N, 3): its centre
    :math:`\bar x = \int x\,ds`, unit axis :math:`\hat t \propto \int (s - 1/2) x\, ds`
    and in-plane normal :math:`\hat n = \hat z\times\hat t` (trapezoidal rule)."""
    grid = Grid(x.shape[0])
    s = grid.s - 0.5
    r = grid.integrate(x)
    axis = 12.0 * grid.integrate(s[:, None] * x)
    tangent = axis / np.linalg.norm(axis)
    normal = np.array([-tangent[1], tangent[0], 0.0])
    return r, tangent, normal


def body_frame_deflection(x: np.ndarray) -> np.ndarray:
    r"""Normal deflection from the least-squares straight line of the positions ``x``
    (N, 3): :math:`u = (x - \bar x)\cdot\hat n` with the centre :math:`\bar x` and normal
    :math:`\hat n` of :func:`body_frame`. Then :math:`\int u = \int (s - 1/2) u = 0`
    exactly: rigid translation and rotation are removed."""
    r, _, normal = body_frame(x)
    return (x - r) @ normal


def half_coefficient(u: np.ndarray, k: float, half: str) -> complex:
    r""":math:`\hat u_k = 2\int u e^{-4\pi i k s} ds` over the trailing ``s in (0, 1/2)``
    or leading ``(1/2, 1)`` half [thesis eq. 4.56], trapezoidal rule (odd N: the midpoint
    is a node; even N: the half ends at the last node before it)."""
    require_choice("half", half, HALVES)
    grid = Grid(len(u))
    m = grid.N // 2 + (grid.N % 2)
    idx = np.arange(m) if half == "trailing" else np.arange(grid.N - m, grid.N)
    s = grid.s[idx]
    f = u[idx] * np.exp(-4j * np.pi * k * s)
    return complex(2.0 * grid.h * (f.sum() - 0.5 * (f[0] + f[-1])))

