r"""The Langevin ensemble of the first-mode amplitude near the stretch-coil transition
[thesis eq. 2.48], cached.

.. math:: da = (m\gamma a - 2\omega a^3)\,dt + \sqrt\sigma\,dW

integrated by :func:`solvers.langevin.simulate_cubic_langevin`; the coefficients
:math:`\gamma, \omega, \sigma` are inputs (the claims take them from the first buckling
mode).
"""

from __future__ import annotations

from solvers.langevin import simulate_cubic_langevin

from . import cached

__all__ = ["cubic_langevin"]


@cached
def cubic_langevin(m: float, gamma: float, omega: float, sigma: float, n_walkers: int,
                   n_steps: int, dt: float, seed: int):
    """Samples of :math:`|a|` from ``n_walkers`` independent walkers started at 0: the first
    quarter of the ``n_steps`` steps is burn-in, then every 10th step is sampled (cached;
    a :class:`solvers.langevin.LangevinResult`)."""
    return simulate_cubic_langevin(m, gamma, omega, sigma, dt=dt, n_walkers=n_walkers,
                                   n_steps=n_steps, burn_in=n_steps // 4, sample_every=10,
                                   seed=seed)
