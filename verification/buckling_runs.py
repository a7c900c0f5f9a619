r"""Time-domain measurements for two linear-stability checks of the thesis.

Measurements only: nothing here imports a prediction from :mod:`theory` (only
:mod:`theory.parameters`); the claims that compare call these functions.

**Compressional buckling** [thesis section 2.6.2, eq. 2.44-2.46]. Local slender-body
theory, spheroidal thickness (constant :math:`c`), :math:`B = 1`, elastic time, the flow
:math:`u_0 = \bar\mu(-x, y)` and a straight filament on the x axis centred at the origin
with an even, zero-mean perturbation :math:`10^{-6}\cos(2\pi s)`. The rigid normal
translation grows like :math:`e^{\bar\mu t}` and the rigid rotation like
:math:`e^{2\bar\mu t}`, so the *deformation* is measured in the body frame
(:func:`body_frame_deflection`): the least-squares line :math:`a + b(s - 1/2)` of the
positions is removed exactly. Its amplitude :math:`\|u\|_2` grows like
:math:`e^{\varsigma t}` once the fast transient has decayed; the first (even) mode is
unstable above :math:`\bar\mu_{cr}` [thesis: 1478 at :math:`\epsilon = 0.01`].

**Sedimentation buckling** [thesis section 4.4.1, figs. 4.8-4.10]. Gravity, spheroidal
thickness, :math:`B = 1`, a vertical filament :math:`x = -(s - 1/2)\hat y` (``s = 0``
trailing/top, ``s = 1`` leading/bottom; solver angle :math:`-\pi/2`, normal
:math:`+\hat x`), perturbed by :math:`u(s, 0) = 10^{-4}\cos(4\pi k s)`. On each half the
coefficient [thesis eq. 4.56]

.. math:: \hat u_k(t) = 2\int_{\text{half}} u(s, t)\, e^{-4\pi i k s}\, ds
          \approx \hat u_k(0)\, e^{\sigma t}

gives the complex rate :math:`\sigma` [eq. 4.63]: :math:`\mathrm{Re}\,\sigma` the growth,
:math:`\mathrm{Im}\,\sigma > 0` a wave :math:`\cos(4\pi k s + \mathrm{Im}\sigma\, t)`
travelling towards ``s = 0``, i.e. upward, against gravity; phase velocity
:math:`ds/dt = -\mathrm{Im}\,\sigma/(4\pi k)` in the sedimentation time unit.

Every result carries the resolution, error indicators (fit residual, window sensitivity,
length error) and its wall time. Runs are cached per process on their parameters.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

import numpy as np

from solvers.filament import (
    CosinePerturbation,
    Gravity,
    Grid,
    Observer,
    Resolution,
    Scene,
    SolverError,
    StraightFilament,
)
from solvers.filament import simulate as _simulate
from solvers.filament.observers import length_error
from theory.parameters import (
    Slenderness,
    require_choice,
    require_in_range,
    require_integer,
    require_positive,
)

__all__ = ["ExponentialFit", "fit_exponential", "body_frame_deflection",
           "half_coefficient", "CompressionGrowth", "compression_growth_rate",
           "ThresholdBracket", "bracket_buckling_threshold", "SedimentationGrowth",
           "sedimentation_half_growth_rates", "BucklingSequence", "buckling_sequence",
           "ModeGrowth", "sedimentation_mode_growth"]

HALVES = ("trailing", "leading")
FRAMES = ("body", "lab")


# -- analysis helpers -----------------------------------------------------------------------
@dataclass(frozen=True)
class ExponentialFit:
    """Least-squares line through :math:`\\log z(t)` (complex ``z``: the phase unwrapped).

    ``rate``: the slope (complex for complex ``z``); ``residual``: RMS distance of the
    logarithm from the line; ``window_sensitivity``: the largest change of the slope when
    only the first or only the second half of the window is fitted; ``window``: (t0, t1).
    """

    rate: complex | float
    residual: float
    window_sensitivity: float
    window: tuple[float, float]


def _log(z: np.ndarray) -> np.ndarray:
    z = np.asarray(z)
    if np.iscomplexobj(z):
        return np.log(np.abs(z)) + 1j * np.unwrap(np.angle(z))
    if np.any(z <= 0):
        raise ValueError("fit_exponential needs positive amplitudes")
    return np.log(z)


def _slope(t, y):
    A = np.vstack([t - t.mean(), np.ones_like(t)]).T
    coef = np.linalg.lstsq(A, y, rcond=None)[0]
    return coef[0], y - A @ coef


def fit_exponential(t, z) -> ExponentialFit:
    """Fit :math:`z(t) \\approx z_0 e^{\\text{rate}\\, t}` on all given samples (>= 6)."""
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 6 or t.size != np.shape(z)[0]:
        raise ValueError(f"fit_exponential needs >= 6 matching samples, got {t.size}")
    y = _log(z)
    rate, res = _slope(t, y)
    half = t.size // 2
    parts = [_slope(t[:half + 1], y[:half + 1])[0], _slope(t[half:], y[half:])[0]]
    rate = complex(rate) if np.iscomplexobj(y) else float(rate)
    return ExponentialFit(rate, float(np.sqrt(np.mean(np.abs(res) ** 2))),
                          float(max(abs(p - rate) for p in parts)), (float(t[0]), float(t[-1])))


def _frame(x: np.ndarray, grid: Grid):
    s = grid.s - 0.5
    r = grid.integrate(x)
    axis = 12.0 * grid.integrate(s[:, None] * x)
    tangent = axis / np.linalg.norm(axis)
    normal = np.array([-tangent[1], tangent[0], 0.0])
    return r, tangent, normal


def body_frame_deflection(x: np.ndarray) -> np.ndarray:
    r"""Normal deflection from the least-squares straight line of the positions ``x``
    (N, 3): :math:`u = (x - \bar x)\cdot\hat n`, with :math:`\bar x = \int x\,ds`, the axis
    :math:`\hat t \propto \int (s - 1/2) x\, ds` and :math:`\hat n = \hat z\times\hat t`
    (trapezoidal rule). Then :math:`\int u = \int (s - 1/2) u = 0` exactly: rigid
    translation and rotation are removed."""
    grid = Grid(x.shape[0])
    r, _, normal = _frame(x, grid)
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


# -- running with a recorder that can stop the run ------------------------------------------
class _Stop(SolverError):
    """Raised by the recorder to end a run on purpose (not a failure)."""


class _Recorder(Observer):
    """Samples positions at ``interval``; checks the length error every step; calls
    ``stop(x)`` at every sample and ends the run when it returns a reason."""

    def __init__(self, interval: float, stop: Callable[[np.ndarray], str | None] | None):
        super().__init__(interval)
        self.stop, self.x, self.max_length_error = stop, [], 0.0

    def __call__(self, state, final=False):
        self.max_length_error = max(self.max_length_error, length_error(state)[0])
        super().__call__(state, final)

    def record(self, state):
        self.x.append(state.x.copy())
        reason = self.stop(state.x) if self.stop else None
        if reason:
            raise _Stop(reason, time=state.t, step=state.step, diagnostic="stop condition")


@dataclass(frozen=True)
class _Run:
    t: np.ndarray
    x: np.ndarray
    stop_reason: str          # "" when the run reached t_end
    resolution: dict
    error_indicator: dict
    wall_s: float


def _run(scene, N, dt, t_end, samples, stop=None, max_length_error=0.05, tolerate=False):
    resolution = Resolution(N=N, dt=dt)
    recorder = _Recorder(t_end / samples, stop)
    start, reason = time.perf_counter(), ""
    try:
        _simulate(scene, resolution, t_end, [recorder], max_length_error=max_length_error)
    except _Stop as err:
        reason = f"{err.reason} at t = {err.time:.6g}"
    except SolverError as err:
        if not tolerate:
            raise
        reason = f"solver stopped: {err}"
        recorder.times = recorder.times[:len(recorder.x)]
    return _Run(recorder.t, np.asarray(recorder.x), reason, resolution.as_dict(),
                {"max_length_error": recorder.max_length_error},
                time.perf_counter() - start)


# -- 1. compressional buckling ---------------------------------------------------------------
@dataclass(frozen=True)
class CompressionGrowth:
    """Measured growth of the deformation in compressional flow (module docstring).

    ``shape``: final deformation on ``s`` in [-1/2, 1/2], normalized to max |u| = 1 and
    positive at the centre; ``amplitude``: :math:`\\|u\\|_2` at the sample times ``t``.
    """

    mu_bar: float
    epsilon: float
    growth_rate: float
    fit: ExponentialFit
    t: np.ndarray
    amplitude: np.ndarray
    s: np.ndarray
    shape: np.ndarray
    stop_reason: str
    resolution: dict
    error_indicator: dict
    wall_s: float


@cache
def _compression_run(mu_bar, epsilon, N, dt, t_end, amplitude, max_deformation, samples):
    grid = Grid(N)

    def perturbation(s):
        return amplitude * np.cos(2.0 * np.pi * s)

    def norm(x):
        u = body_frame_deflection(x)
        return float(np.sqrt(grid.integrate(u**2)))

    def stop(x):
        a = norm(x)
        return f"deformation {a:.3g} above {max_deformation:g}" if a > max_deformation else None

    scene = Scene(epsilon=epsilon, flow="compression", mu_bar=mu_bar, hydrodynamics="local",
                  initial=StraightFilament(0.0, perturbation=perturbation))
    run = _run(scene, N, dt, t_end, samples, stop)
    return run, np.array([norm(x) for x in run.x])


def compression_growth_rate(mu_bar: float, epsilon: float = 0.01, N: int = 65,
                            dt: float = 1e-5, t_end: float | None = None,
                            amplitude: float = 1e-6, mu_t_end: float = 12.0,
                            late_fraction: float = 0.5, max_deformation: float = 1e-3,
                            samples: int = 100) -> CompressionGrowth:
    """Growth rate of the deformation amplitude in compressional flow of strength mu_bar.

    The run lasts ``t_end`` (default ``mu_t_end / mu_bar``: the rigid modes grow by at most
    ``e^(2 mu_t_end)`` from rounding) or stops once :math:`\\|u\\|_2 > ` ``max_deformation``
    (linear regime); the rate is fitted on the last ``late_fraction`` of the record,
    after the fast decay of the other modes.
    """
    require_positive("mu_bar", mu_bar)
    Slenderness(epsilon)
    require_positive("amplitude", amplitude)
    require_positive("mu_t_end", mu_t_end)
    require_in_range("late_fraction", late_fraction, 0.0, 1.0, high_open=False)
    require_in_range("max_deformation", max_deformation, amplitude, 0.5)
    samples = require_integer("samples", samples, 12)
    t_end = mu_t_end / mu_bar if t_end is None else require_positive("t_end", t_end)
    run, amp = _compression_run(float(mu_bar), float(epsilon), int(N), float(dt),
                                float(t_end), float(amplitude), float(max_deformation),
                                samples)
    late = run.t >= run.t[-1] * (1.0 - late_fraction) - 1e-12 * run.t[-1]
    if late.sum() < 6:
        raise ValueError(f"only {late.sum()} samples in the fit window ({run.stop_reason}); "
                         "lower the amplitude or raise samples")
    fit = fit_exponential(run.t[late], amp[late])
    u = body_frame_deflection(run.x[-1])
    centre = u[len(u) // 2]
    shape = u / np.max(np.abs(u)) * (np.sign(centre) or 1.0)
    return CompressionGrowth(float(mu_bar), float(epsilon), float(fit.rate), fit, run.t, amp,
                             np.linspace(-0.5, 0.5, N), shape, run.stop_reason,
                             run.resolution, {**run.error_indicator,
                                              "fit_residual": fit.residual,
                                              "window_sensitivity": fit.window_sensitivity},
                             run.wall_s)


@dataclass(frozen=True)
class ThresholdBracket:
    """Bisection bracket of the zero of the growth rate: ``lo < mu_cr < hi``.

    ``estimate``: the secant (linear interpolation) zero between the two ends;
    ``history``: every (mu_bar, rate) measured, in order; ``runs``: their number.
    """

    lo: float
    hi: float
    rate_lo: float
    rate_hi: float
    estimate: float
    runs: int
    history: tuple
    resolution: dict
    wall_s: float


def bracket_buckling_threshold(lo: float, hi: float, rel_width: float = 0.02, *,
                               measure: Callable | None = None, max_runs: int = 40,
                               **run_options) -> ThresholdBracket:
    """Bisect on the sign of the growth rate until ``(hi - lo)/lo <= rel_width``.

    ``measure(mu_bar)`` returns a rate or an object with ``growth_rate`` (default:
    :func:`compression_growth_rate` with ``run_options``). The rate must be negative at
    ``lo`` and positive at ``hi``.
    """
    require_positive("lo", lo)
    require_positive("hi", hi)
    if not hi > lo:
        raise ValueError(f"hi = {hi!r} must exceed lo = {lo!r}")
    require_in_range("rel_width", rel_width, 0.0, math.inf)
    max_runs = require_integer("max_runs", max_runs, 2)
    if measure is None:
        def measure(mu):
            return compression_growth_rate(mu, **run_options)
    elif run_options:
        raise ValueError(f"run options {sorted(run_options)} go with the default measure only")
    history, results, start = [], [], time.perf_counter()

    def rate(mu):
        if len(history) >= max_runs:
            raise RuntimeError(f"bisection needs more than max_runs = {max_runs} runs")
        result = measure(mu)
        results.append(result)
        history.append((float(mu), float(getattr(result, "growth_rate", result))))
        return history[-1][1]

    r_lo, r_hi = rate(lo), rate(hi)
    if not (r_lo < 0.0 < r_hi):
        raise ValueError(f"[lo, hi] = [{lo:g}, {hi:g}] does not bracket the threshold: "
                         f"growth rates {r_lo:.4g}, {r_hi:.4g} (need < 0 < )")
    while (hi - lo) / lo > rel_width:
        mid = 0.5 * (lo + hi)
        r = rate(mid)
        if r < 0.0:
            lo, r_lo = mid, r
        else:
            hi, r_hi = mid, r
    estimate = lo - r_lo * (hi - lo) / (r_hi - r_lo)
    wall = sum(getattr(r, "wall_s", 0.0) for r in results) or time.perf_counter() - start
    return ThresholdBracket(lo, hi, r_lo, r_hi, float(estimate), len(history),
                            tuple(history), getattr(results[0], "resolution", {}), wall)


# -- 2. sedimentation buckling ---------------------------------------------------------------
def _sedimentation_scene(beta, k, amplitude, hydrodynamics, epsilon):
    return Scene(epsilon=epsilon, gravity=Gravity(beta), hydrodynamics=hydrodynamics,
                 thickness="spheroidal", stiffness="constant",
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


@cache
def _sedimentation_run(beta, k, amplitude, hydrodynamics, epsilon, N, dt, t_end, samples,
                       max_length_error=0.05, tolerate=False):
    scene = _sedimentation_scene(beta, k, amplitude, hydrodynamics, epsilon)
    return _run(scene, N, dt, t_end, samples, max_length_error=max_length_error,
                tolerate=tolerate)


def sedimentation_half_growth_rates(k: float, beta: float, hydrodynamics: str = "nonlocal",
                                    epsilon: float = 0.01, N: int = 129,
                                    dt: float | None = None, t_end: float | None = None,
                                    amplitude: float = 1e-4, samples: int = 40,
                                    window_scale: float = 0.25,
                                    frame: str = "body") -> SedimentationGrowth:
    r"""Short-time complex rates :math:`\sigma` of :math:`\hat u_k` on each half
    [thesis eq. 4.63, fig. 4.10], fitted over :math:`[0, t_\text{end}]`.

    The window must be short against mode coupling, which acts on the time scale of the
    local relaxation rate :math:`r_k = (c+1)(\pi^2k^2 + \beta(4\pi k)^4)` (a scale only):
    default ``t_end = window_scale / r_k`` and ``dt = t_end / 200``. ``frame="body"``
    removes the rigid translation and rotation (:func:`body_frame_deflection`);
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


def buckling_sequence(beta: float, hydrodynamics: str = "nonlocal", epsilon: float = 0.01,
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
        r, tangent, normal = _frame(run.x[i], grid)
        rel = run.x[i] - r
        body.append(np.stack([rel @ tangent, rel @ normal], axis=1))
    return BucklingSequence(float(beta), float(k), run.t, grid.s, u, amp, coef, run.t[pick],
                            run.x[pick][:, :, :2], np.asarray(body), phase_fit,
                            float(-phase_fit.rate.imag / (4.0 * np.pi * k)),
                            grid.s[mid][np.argmax(np.abs(u[:, mid]), axis=1)], run.stop_reason,
                            run.resolution, run.error_indicator, run.wall_s)


# -- 3. growth of the dominant linear mode (fig. 4.11a) -------------------------------------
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
                              epsilon: float = 0.01, N: int = 65, dt: float = 1e-4,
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
