r"""Compressional buckling in the time domain [thesis section 2.6.2, eq. 2.44-2.46].

Local slender-body theory, spheroidal thickness (constant :math:`c`), :math:`B = 1`,
elastic time, the flow :math:`u_0 = \bar\mu(-x, y)` and a straight filament on the x axis
centred at the origin with an even, zero-mean perturbation :math:`10^{-6}\cos(2\pi s)`. The
rigid normal translation grows like :math:`e^{\bar\mu t}` and the rigid rotation like
:math:`e^{2\bar\mu t}`, so the *deformation* is measured in the body frame
(:func:`~verification.measurements.deflections.body_frame_deflection`): the least-squares
line :math:`a + b(s - 1/2)` of the positions is removed exactly. Its amplitude
:math:`\|u\|_2` grows like :math:`e^{\varsigma t}` once the fast transient has decayed;
the first (even) mode is unstable above :math:`\bar\mu_{cr}` [thesis: 1478 at
:math:`\epsilon = 0.01`]. :func:`bracket_buckling_threshold` bisects on the sign of the
growth rate.

Measurements only: nothing here imports a prediction from :mod:`theory` (only
:mod:`theory.parameters`). Every result carries the resolution, error indicators (fit
residual, window sensitivity, length error) and its wall time; runs are cached per process.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from solvers.filament import Grid, Scene, StraightFilament
from theory.parameters import (
    Slenderness,
    require_in_range,
    require_integer,
    require_positive,
)

from ..constants import EPSILON
from . import cached
from .deflections import body_frame_deflection
from .fits import ExponentialFit, fit_exponential
from .runs import record_run

__all__ = ["CompressionGrowth", "compression_growth_rate", "ThresholdBracket",
           "bracket_buckling_threshold"]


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


@cached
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
    run = record_run(scene, N, dt, t_end, t_end / samples, stop=stop)
    return run, np.array([norm(x) for x in run.x])


def compression_growth_rate(mu_bar: float, epsilon: float = EPSILON, N: int = 65,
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

