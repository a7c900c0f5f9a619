r"""Ensemble integrator for the scalar Langevin equation with a cubic drift.

.. math:: da = (m\gamma\, a - 2\omega a^3)\,dt + \sqrt{\sigma}\, dW_t,
          \qquad \omega > 0,\ \sigma > 0,\ m\gamma \in \mathbb R,

for ``n_walkers`` independent walkers, vectorized in numpy (the amplitude equation of a
supercritical pitchfork with additive noise; no prediction about it lives here).

Scheme: Strang splitting of the generator into the drift and the noise, each solved
exactly [Strang 1968; Leimkuhler & Matthews 2015, ch. 7]: one step of size :math:`h` is
:math:`\Phi_{h/2} \circ (a \mapsto a + \sqrt{\sigma h}\,\xi) \circ \Phi_{h/2}`, with
:math:`\xi \sim N(0, 1)` and the exact flow of :math:`\dot a = \alpha a - \beta a^3`
(:math:`\alpha = m\gamma`, :math:`\beta = 2\omega`; Bernoulli equation in :math:`1/a^2`)

.. math:: \Phi_t(a) = \frac{a\,A}{\sqrt{B + C a^2}}, \quad
          (A, B, C) = \begin{cases}
          (1,\ e^{-2\alpha t},\ \beta(1 - e^{-2\alpha t})/\alpha) & \alpha > 0 \\
          (e^{\alpha t},\ 1,\ \beta(e^{2\alpha t} - 1)/\alpha) & \alpha \le 0
          \end{cases}

(:math:`C = 2\beta t` at :math:`\alpha = 0`; ``expm1`` keeps :math:`C` accurate for small
:math:`\alpha t`). :math:`|\Phi_t(a)| \le A/\sqrt C` for every :math:`a`, so the scheme is
unconditionally stable (any :math:`h`, any :math:`\omega h`, any initial :math:`a`).
Weak order 2 (finite time and stationary averages; measured in
``tests/solvers/test_langevin.py``). Consecutive half flows are merged
(:math:`\Phi_{h/2}\circ\Phi_{h/2} = \Phi_h`), so a step costs one flow and one normal
deviate, plus one half flow per recorded sample.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from solvers.errors import SolverError
from theory.parameters import require_finite, require_integer, require_positive

__all__ = ["LangevinResult", "drift_flow", "simulate_cubic_langevin", "histogram_density"]


def _flow_constants(alpha: float, beta: float, t: float):
    if alpha > 0:
        e = math.exp(-2.0 * alpha * t)
        return 1.0, e, beta * (-math.expm1(-2.0 * alpha * t)) / alpha
    if alpha < 0:
        return math.exp(alpha * t), 1.0, beta * math.expm1(2.0 * alpha * t) / alpha
    return 1.0, 1.0, 2.0 * beta * t


def drift_flow(a: ArrayLike, t: float, m: float, gamma: float,
               omega: float) -> np.ndarray | float:
    r"""Exact flow :math:`\Phi_t(a)` of :math:`\dot a = m\gamma a - 2\omega a^3` (module docstring).

    Overflow-free for any finite ``a`` (for :math:`|a| > 1` it uses
    :math:`\mathrm{sign}(a) A / \sqrt{B/a^2 + C}`).

    Parameters
    ----------
    a : array_like
        Initial amplitudes (finite).
    t : float
        Flow time, >= 0.
    m, gamma, omega : float
        Drift coefficients (``m`` finite, ``gamma`` and ``omega`` > 0).

    Returns
    -------
    numpy.ndarray or float
        :math:`\Phi_t(a)`, the shape of ``a``.
    """
    a = require_finite("a", a)
    t = float(require_positive("t", t, allow_zero=True))
    alpha = float(require_finite("m", m)) * float(require_positive("gamma", gamma))
    beta = 2.0 * float(require_positive("omega", omega))
    A, B, C = _flow_constants(alpha, beta, t)
    big = np.abs(a) > 1.0
    safe = np.where(big, 1.0, a)
    inv = 1.0 / np.where(big, a, 1.0)
    return np.where(big, np.sign(a) * A / np.sqrt(B * inv * inv + C),
                    safe * A / np.sqrt(B + C * safe * safe))[()]


@dataclass(frozen=True)
class LangevinResult:
    """Output of :func:`simulate_cubic_langevin`.

    ``samples``: :math:`|a|` of every walker at every recorded time, shape
    ``(n_records, n_walkers)`` (``.ravel()`` for a histogram); ``sample_times``;
    ``mean_abs_series``: ensemble mean of :math:`|a|` after every step (``times``), for
    burn-in checks; ``final``: signed state at the end; ``mean_abs`` and its standard error
    ``mean_abs_stderr`` (spread across walkers of each walker's time average: walkers are
    independent, so this is an honest error bar); the resolution (``dt``, ``n_walkers``,
    ``n_steps``, ``burn_in``, ``sample_every``), the ``seed`` and ``wall_s``.
    """

    samples: np.ndarray
    sample_times: np.ndarray
    times: np.ndarray
    mean_abs_series: np.ndarray
    final: np.ndarray
    mean_abs: float
    mean_abs_stderr: float
    dt: float
    n_walkers: int
    n_steps: int
    burn_in: int
    sample_every: int
    seed: int | None
    wall_s: float
    scheme: str = "strang-exact-drift"
    weak_order: int = 2

    @property
    def resolution(self) -> dict:
        """The settings that control the accuracy, as a plain dict."""
        return {"dt": self.dt, "n_walkers": self.n_walkers, "n_steps": self.n_steps,
                "burn_in": self.burn_in, "sample_every": self.sample_every,
                "seed": self.seed, "scheme": self.scheme}


def simulate_cubic_langevin(m: float, gamma: float, omega: float, sigma: float, *, dt: float,
                            n_walkers: int, n_steps: int, burn_in: int = 0,
                            sample_every: int = 1, a0: ArrayLike = 0.0,
                            seed: int | np.random.SeedSequence | None = None,
                            rng: np.random.Generator | None = None) -> LangevinResult:
    r"""Integrate :math:`da = (m\gamma a - 2\omega a^3)dt + \sqrt\sigma\,dW` for an ensemble.

    Parameters
    ----------
    m, gamma, omega, sigma : float
        Drift :math:`m\gamma a - 2\omega a^3` (``m`` finite, ``gamma``, ``omega`` > 0) and
        noise intensity ``sigma`` > 0 (:math:`\langle dW^2\rangle = dt`).
    dt : float
        Time step (> 0; any size is stable, the bias of averages is :math:`O(dt^2)`).
    n_walkers, n_steps : int
        Ensemble size and number of steps after ``a0``.
    burn_in, sample_every : int
        Samples of :math:`|a|` are recorded after steps ``burn_in + k * sample_every``
        (k = 1, 2, ...).
    a0 : float or array
        Initial amplitude(s), broadcast to ``n_walkers``.
    seed, rng
        Either a seed for ``numpy.random.default_rng`` or a ``Generator``: same seed, same
        numbers. (Default: a fresh unseeded generator.)

    Returns
    -------
    LangevinResult
        Samples, ensemble averages with standard errors, the resolution and the seed.

    Raises
    ------
    ValueError
        Invalid parameters or resolution.
    SolverError
        Non-finite walkers (cannot happen with finite inputs; checked anyway).
    """
    m = float(require_finite("m", m))
    gamma = float(require_positive("gamma", gamma))
    omega = float(require_positive("omega", omega))
    sigma = float(require_positive("sigma", sigma))
    dt = float(require_positive("dt", dt))
    n_walkers = require_integer("n_walkers", n_walkers, 1)
    n_steps = require_integer("n_steps", n_steps, 1)
    burn_in = require_integer("burn_in", burn_in, 0, n_steps - 1,
                              why="burn_in must leave at least one step")
    sample_every = require_integer("sample_every", sample_every, 1)
    if seed is not None and rng is not None:
        raise ValueError("seed and rng: pass at most one of them")
    if seed is not None:
        seed = require_integer("seed", seed, 0)
    gen = rng if rng is not None else np.random.default_rng(seed)
    a = np.broadcast_to(require_finite("a0", a0), (n_walkers,)).astype(float)

    alpha, beta = m * gamma, 2.0 * omega
    A1, B1, C1 = _flow_constants(alpha, beta, dt)           # full step
    Ah, Bh, Ch = _flow_constants(alpha, beta, 0.5 * dt)     # half step
    noise = math.sqrt(sigma * dt)

    start = time.perf_counter()
    z = drift_flow(a, 0.5 * dt, m, gamma, omega)   # overflow-safe first half flow; |z| bounded
    record_steps = set(range(burn_in + sample_every, n_steps + 1, sample_every))
    samples = np.empty((len(record_steps), n_walkers))
    sample_times = np.empty(len(record_steps))
    series = np.empty(n_steps)
    k = 0
    for step in range(1, n_steps + 1):
        w = z + noise * gen.standard_normal(n_walkers)
        w2 = w * w
        if step in record_steps or step == n_steps:
            a = w * (Ah / np.sqrt(Bh + Ch * w2))
            if step in record_steps:
                np.abs(a, out=samples[k])
                sample_times[k] = step * dt
                k += 1
        z = w * (A1 / np.sqrt(B1 + C1 * w2))
        series[step - 1] = np.mean(np.abs(z))   # |a| at mid-step; see below
    wall = time.perf_counter() - start
    if not np.all(np.isfinite(a)) or not np.all(np.isfinite(samples)):
        raise SolverError("non-finite walker amplitudes", step=n_steps, time=n_steps * dt)
    # the series is recorded after the merged full flow, i.e. half a step ahead of a_step;
    # its times say so
    times = (np.arange(1, n_steps + 1) + 0.5) * dt
    if len(record_steps):
        per_walker = samples.mean(axis=0)
        mean_abs = float(per_walker.mean())
        stderr = float(per_walker.std(ddof=1) / math.sqrt(n_walkers)) if n_walkers > 1 \
            else math.inf
    else:
        mean_abs, stderr = math.nan, math.inf
    return LangevinResult(samples=samples, sample_times=sample_times, times=times,
                          mean_abs_series=series, final=a, mean_abs=mean_abs,
                          mean_abs_stderr=stderr, dt=dt, n_walkers=n_walkers, n_steps=n_steps,
                          burn_in=burn_in, sample_every=sample_every, seed=seed, wall_s=wall)


class Histogram(NamedTuple):
    """A density histogram with standard errors (:func:`histogram_density`)."""

    centers: np.ndarray
    density: np.ndarray
    stderr: np.ndarray
    edges: np.ndarray


def histogram_density(samples: ArrayLike, bins: int | Sequence[float] = 50,
                      range: tuple[float, float] | None = None) -> Histogram:  # noqa: A002
    r"""Histogram samples into a density with counts-based standard errors.

    For :math:`n_i` of :math:`n` samples in bin :math:`i` of width :math:`w_i`:
    :math:`\hat\psi_i = n_i/(n w_i)`, :math:`\mathrm{se}_i = \sqrt{n_i(1 - n_i/n)}/(n w_i)`
    (binomial; assumes independent samples — space recorded samples by more than the
    correlation time, or scale by the effective sample size).

    Parameters
    ----------
    samples : array_like
        Finite samples (at least one).
    bins : int or sequence of float
        Number of bins or their edges (as ``numpy.histogram``).
    range : (float, float), optional
        Histogram range; samples outside it count in :math:`n`.

    Returns
    -------
    Histogram
        ``(centers, density, stderr, edges)``.
    """
    x = require_finite("samples", samples).ravel()
    if x.size == 0:
        raise ValueError("samples = [] is outside the valid range: at least one sample")
    counts, edges = np.histogram(x, bins=bins, range=range)
    n = x.size
    width = np.diff(edges)
    density = counts / (n * width)
    stderr = np.sqrt(counts * (1.0 - counts / n)) / (n * width)
    return Histogram(0.5 * (edges[1:] + edges[:-1]), density, stderr, edges)
