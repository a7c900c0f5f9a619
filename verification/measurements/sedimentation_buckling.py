r"""Buckling of a sedimenting filament in the time domain [thesis section 4.4.1,
figs. 4.8-4.11].

Gravity, spheroidal thickness, :math:`B = 1`, a vertical filament
:math:`x = -(s - 1/2)\hat y` (``s = 0`` trailing/top, ``s = 1`` leading/bottom; solver
angle :math:`-\pi/2`, normal :math:`+\hat x`), perturbed by
:math:`u(s, 0) = 10^{-4}\cos(4\pi k s)`. On each half the coefficient [thesis eq. 4.56]

.. math:: \hat u_k(t) = 2\int_{\text{half}} u(s, t)\, e^{-4\pi i k s}\, ds
          \approx \hat u_k(0)\, e^{\sigma t}

gives the complex rate :math:`\sigma` [eq. 4.63]: :math:`\mathrm{Re}\,\sigma` the growth,
:math:`\mathrm{Im}\,\sigma > 0` a wave :math:`\cos(4\pi k s + \mathrm{Im}\sigma\, t)`
travelling towards ``s = 0``, i.e. upward, against gravity; phase velocity
:math:`ds/dt = -\mathrm{Im}\,\sigma/(4\pi k)` in the sedimentation time unit.

- :func:`sedimentation_half_growth_rates`: short-time rates on each half (fig. 4.10);
- :func:`buckling_sequence`: snapshots and per-half amplitudes of a run into the nonlinear
  regime (figs. 4.8, 4.9);
- :func:`sedimentation_mode_growth`: the late growth rate of the most unstable linear
  mode (fig. 4.11a).

Measurements only: nothing here imports a prediction from :mod:`theory` (only
:mod:`theory.parameters`). Every result carries the resolution, error indicators (fit
residual, window sensitivity, length error) and its wall time; runs are cached per process.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from solvers.filament import (
    CosinePerturbation,
    Gravity,
    Grid,
    Scene,
    SolverError,
    StraightFilament,
)
from theory.parameters import (
    Slenderness,
    require_choice,
    require_in_range,
    require_integer,
    require_positive,
)

from ..constants import EPSILON, STIFFNESS
from . import cached
from .deflections import HALVES, body_frame, body_frame_deflection, half_coefficient
from .fits import ExponentialFit, fit_exponential
from .runs import record_run

__all__ = ["SedimentationGrowth", "sedimentation_half_growth_rates", "BucklingSequence",
           "buckling_sequence", "ModeGrowth", "sedimentation_mode_growth"]

#: Frames of a deflection: ``"body"`` (rigid modes removed) or ``"lab"`` (against x = 0).
FRAMES = ("body", "lab")


def _sedimentation_scene(beta, k, amplitude, hydrodynamics, epsilon):
    return Scene(epsilon=epsilon, gravity=Gravity(beta), hydrodynamics=hydrodynamics,
                 thickness="spheroidal", stiffness=STIFFNESS,
                 initial=StraightFilament(-np.pi / 2, center=(0.0, -0.5, 0.0),
                                          perturbation=CosinePerturbation(amplitude, k)))


def _deflections(x: np.ndarray, frame: str) -> np.ndarray:
    """(n, N): normal displacement from the straight base state in each sample."""
    if frame == "body":
        return np.array([body_frame_deflection(xi) for xi in x])
    return x[:, :, 0]          # lab: the base state is the vertical line x = 0


def _check_common(beta, hydrodynamics, epsilon, frame):
    require_positive("beta", beta)
    require_choice("hydrodynamics", hydrodynamics, ("local", "nonlocal"))
    require_choice("frame", frame, FRAMES)
    return Slenderness(epsilon).c


@dataclass(frozen=True)
class SedimentationGrowth:
    """Complex rates of :math:`\\hat u_k` on each half (module docstring).

    ``fits[half]``: the :class:`ExponentialFit`; ``coefficients``: (n, 2) complex
    :math:`\\hat u_k(t)` on (trailing, leading); ``phase_velocity[half]``:
    :math:`-\\mathrm{Im}\\,\\sigma/(4\\pi k)` (negative: upward, towards ``s = 0``).
    """

    k: float
    beta: float
    hydrodynamics: str
    frame: str
    fits: dict
    t: np.ndarray
    coefficients: np.ndarray
    resolution: dict
    error_indicator: dict
    wall_s: float

    @property
    def sigma(self) -> dict:
        return {h: self.fits[h].rate for h in HALVES}

    @property
    def phase_velocity(self) -> dict:
        return {h: -self.fits[h].rate.imag / (4.0 * np.pi * self.k) for h in HALVES}


@cached
def _sedimentation_run(beta, k, amplitude, hydrodynamics, epsilon, N, dt, t_end, samples,
                       max_length_error=0.05, tolerate=False):
    scene = _sedimentation_scene(beta, k, amplitude, hydrodynamics, epsilon)
    return record_run(scene, N, dt, t_end, t_end / samples,
                      max_length_error=max_length_error, tolerate=tolerate)


def sedimentation_half_growth_rates(k: float, beta: float, hydrodynamics: str = "nonlocal",
                                    epsilon: float = EPSILON, N: int = 129,
                                    dt: float | None = None, t_end: float | None = None,
                                    amplitude: float = 1e-4, samples: int = 40,
                                    window_scale: float = 0.25,
                                    frame: str = "body") -> SedimentationGrowth:
    r"""Short-time complex rates :math:`\sigma` of :math:`\hat u_k` on each half
    [thesis eq. 4.63, fig. 4.10], fitted over :math:`[0, t_\text{end}]`.

    The window must be short against mode coupling, which acts on the time scale of the
    local relaxation rate :math:`r_k = (c+1)(\pi^2k^2 + \beta(4\pi k)^4)` (a scale only):
    default ``t_end = window_scale / r_k`` and ``dt = t_end / 200``. ``frame="body"``
    removes the rigid translation and rotation
    (:func:`~verification.measurements.deflections.body_frame_deflection`);
    ``"lab"`` measures :math:`x\cdot\hat x` against the initial axis.
    """
    c = _check_common(beta, hydrodynamics, epsilon, frame)
    require_positive("k", k)
    require_positive("window_scale", window_scale)
    samples = require_integer("samples", samples, 12)
    scale = (c + 1.0) * ((np.pi * k) ** 2 + beta * (4.0 * np.pi * k) ** 4)
    t_end = window_scale / scale if t_end is None else require_positive("t_end", t_end)
    dt = t_end / 200.0 if dt is None else dt
    run = _sedimentation_run(float(beta), float(k), float(amplitude), hydrodynamics,
                             float(epsilon), int(N), float(dt), float(t_end), samples)
    u = _deflections(run.x, frame)
    coef = np.array([[half_coefficient(ui, k, h) for h in HALVES] for ui in u])
    fits = {h: fit_exponential(run.t, coef[:, i]) for i, h in enumerate(HALVES)}
    indicator = {**run.error_indicator,
                 **{f"fit_residual.{h}": fits[h].residual for h in HALVES},
                 **{f"window_sensitivity.{h}": fits[h].window_sensitivity for h in HALVES}}
    return SedimentationGrowth(float(k), float(beta), hydrodynamics, frame, fits, run.t, coef,
                               run.resolution, indicator, run.wall_s)


@dataclass(frozen=True)
class BucklingSequence:
    """A sedimentation buckling run [thesis figs. 4.8, 4.9].

    ``snapshot_t``, ``snapshots`` (n, N, 2): lab x-y shapes (trailing end initially at the
    origin); ``body`` (n, N, 2): the same in the body frame (along the axis, normal to
    it); ``t``, ``deflection`` (n_t, N): body-frame :math:`u(s, t)`; ``half_amplitude``
    (n_t, 2): :math:`(2\\int_\\text{half} u^2 ds)^{1/2}` on (trailing, leading);
    ``coefficients`` (n_t, 2): :math:`\\hat u_k`; ``phase_fit``: fit of the leading-half
    :math:`\\hat u_k` while its amplitude stays below ``linear_cap``;
    ``phase_velocity``: :math:`-\\mathrm{Im}/(4\\pi k)` from it (negative: upward);
    ``crest_s`` (n_t,): arc length of the largest :math:`|u|` on the leading half;
    ``stop_reason``: why the run ended before ``t_end`` ("" if it did not).
    """

    beta: float
    k: float
    t: np.ndarray
    s: np.ndarray
    deflection: np.ndarray
    half_amplitude: np.ndarray
    coefficients: np.ndarray
    snapshot_t: np.ndarray
    snapshots: np.ndarray
    body: np.ndarray
    phase_fit: ExponentialFit
    phase_velocity: float
    crest_s: np.ndarray
    stop_reason: str
    resolution: dict
    error_indicator: dict
    wall_s: float


def buckling_sequence(beta: float, hydrodynamics: str = "nonlocal", epsilon: float = EPSILON,
                      N: int = 129, dt: float = 2e-5, t_end: float = 0.15,
                      n_snapshots: int = 6, samples: int = 150, k: float = 1.0,
                      amplitude: float = 1e-4, linear_cap: float = 1e-2,
                      max_length_error: float = 0.05) -> BucklingSequence:
    """Snapshots, per-half amplitudes and the travel direction of a buckling run from
    ``amplitude * cos(4 pi k s)``. The run stops early (without raising) when the solver's
    length error exceeds ``max_length_error``; ``stop_reason`` says so."""
    _check_common(beta, hydrodynamics, epsilon, "body")
    require_positive("k", k)
    n_snapshots = require_integer("n_snapshots", n_snapshots, 2)
    samples = require_integer("samples", samples, 12)
    require_positive("linear_cap", linear_cap)
    run = _sedimentation_run(float(beta), float(k), float(amplitude), hydrodynamics,
                             float(epsilon), int(N), float(dt), float(t_end), samples,
                             float(max_length_error), True)
    if len(run.t) < 6:
        raise SolverError(f"the run stopped after {len(run.t)} samples: {run.stop_reason}")
    grid = Grid(N)
    u = _deflections(run.x, "body")
    coef = np.array([[half_coefficient(ui, k, h) for h in HALVES] for ui in u])
    mid = grid.s >= 0.5
    w = grid.weights
    amp = np.sqrt(2.0 * np.stack([(u[:, ~mid] ** 2) @ w[~mid], (u[:, mid] ** 2) @ w[mid]], 1))
    linear = np.nonzero(np.abs(coef[:, 1]) > linear_cap)[0]
    end = linear[0] if linear.size else len(run.t)
    if end < 6:
        raise ValueError(f"the leading half leaves the linear regime (linear_cap = "
                         f"{linear_cap:g}) within {end} samples: raise samples")
    phase_fit = fit_exponential(run.t[:end], coef[:end, 1])
    pick = np.unique(np.linspace(0, len(run.t) - 1, n_snapshots).round().astype(int))
    body = []
    for i in pick:
        r, tangent, normal = body_frame(run.x[i])
        rel = run.x[i] - r
        body.append(np.stack([rel @ tangent, rel @ normal], axis=1))
    return BucklingSequence(float(beta), float(k), run.t, grid.s, u, amp, coef, run.t[pick],
                            run.x[pick][:, :, :2], np.asarray(body), phase_fit,
                            float(-phase_fit.rate.imag / (4.0 * np.pi * k)),
                            grid.s[mid][np.argmax(np.abs(u[:, mid]), axis=1)], run.stop_reason,
                            run.resolution, run.error_indicator, run.wall_s)


@dataclass(frozen=True)
class ModeGrowth:
    r"""Late-time growth rate of the body-frame deformation :math:`\|u\|_2` of a
    sedimenting filament: the real part of its most unstable linear eigenvalue once the
    other modes have decayed (a real, isolated eigenvalue; a complex pair makes the norm
    oscillate and the fit residual large)."""

    beta: float
    growth_rate: float
    fit: ExponentialFit
    t: np.ndarray
    amplitude: np.ndarray
    resolution: dict
    error_indicator: dict
    wall_s: float


def sedimentation_mode_growth(beta: float, hydrodynamics: str = "local",
                              epsilon: float = EPSILON, N: int = 65, dt: float = 1e-4,
                              t_end: float = 0.2, amplitude: float = 1e-8,
                              late_fraction: float = 0.5, samples: int = 80) -> ModeGrowth:
    r"""Fit :math:`\|u\|_2 \propto e^{\sigma t}` on the last ``late_fraction`` of a run from
    ``amplitude * cos(4 pi s)`` [thesis eq. 4.68-4.69 for local hydrodynamics]."""
    _check_common(beta, hydrodynamics, epsilon, "body")
    require_in_range("late_fraction", late_fraction, 0.0, 1.0, high_open=False)
    samples = require_integer("samples", samples, 12)
    run = _sedimentation_run(float(beta), 1.0, float(amplitude), hydrodynamics,
                             float(epsilon), int(N), float(dt), float(t_end), samples)
    grid = Grid(N)
    amp = np.array([np.sqrt(grid.integrate(u**2)) for u in _deflections(run.x, "body")])
    late = run.t >= run.t[-1] * (1.0 - late_fraction) - 1e-12 * run.t[-1]
    fit = fit_exponential(run.t[late], amp[late])
    return ModeGrowth(float(beta), float(np.real(fit.rate)), fit, run.t, amp, run.resolution,
                      {**run.error_indicator, "fit_residual": fit.residual,
                       "window_sensitivity": fit.window_sensitivity,
                       "final_amplitude": float(amp[-1])}, run.wall_s)
