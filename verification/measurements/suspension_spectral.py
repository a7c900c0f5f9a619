"""Cached spectral solutions of the suspension eigenproblem (thesis eq. 5.25, appendix E),
shared by the chapter 5 claims and figures.

The "measurement" of chapter 5 is the full eigenvalue problem on the sphere of
orientations, :func:`theory.sphere.growth_rate` (spherical harmonics to degree ``M``);
the predictions it checks are the asymptotic and exact results of
:mod:`theory.suspension` and :mod:`theory.suspension_direct_effects`. Every calculation
has the thesis's aspect ratio :data:`~verification.constants.EPSILON` and effective volume
fraction :data:`~verification.constants.VOLUME_FRACTION`. Each call is cached on its
arguments, so a claim and a figure that need the same point solve it once per process.
"""

from __future__ import annotations

import numpy as np

from theory import sphere, suspension

from ..constants import EPSILON, VOLUME_FRACTION
from . import cached

__all__ = ["spectral", "spectral_sigma", "beta_for", "Pe_for"]


@cached
def spectral(k_star: float, beta: float, Pe: float, M: int):
    """:func:`theory.sphere.growth_rate` with ``full_output=True`` (cached)."""
    return sphere.growth_rate(float(k_star), float(beta), float(Pe), EPSILON,
                              VOLUME_FRACTION, int(M), full_output=True)


def spectral_sigma(k_stars, beta: float, Pe: float, M: int):
    """Spectral growth rates along ``k_stars`` and whether each is resolved
    (:attr:`theory.sphere.SphereGrowthRate.resolved`): ``(sigma, resolved)`` arrays."""
    runs = [spectral(float(k), beta, Pe, M) for k in np.atleast_1d(k_stars)]
    return (np.array([r.sigma for r in runs]), np.array([r.resolved for r in runs]))


def beta_for(eta: float, Pe: float) -> float:
    """The beta that gives anisotropy ``eta`` at Peclet number ``Pe``
    (eta = A Pe / 4 lambda3 beta)."""
    c = suspension.coefficients(EPSILON)
    return float(c.A * Pe / (4.0 * c.lambda3 * eta))


def Pe_for(eta: float, beta: float) -> float:
    """The Pe that gives anisotropy ``eta`` at elasto-gravitation number ``beta``."""
    c = suspension.coefficients(EPSILON)
    return float(4.0 * c.lambda3 * beta * eta / c.A)
