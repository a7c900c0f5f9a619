r"""Exponential fits: :math:`z(t) \approx z_0 e^{\sigma t}` by least squares on
:math:`\log z` (complex :math:`z`: the phase unwrapped), with the error indicators the
growth-rate measurements report.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["ExponentialFit", "fit_exponential"]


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
