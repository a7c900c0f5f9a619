"""Cached spectral solutions of the suspension eigenproblem (thesis eq. 5.25, appendix E),
shared by the chapter 5 claims and figures.

The "measurement" of chapter 5 is the full eigenvalue problem on the sphere of
orientations, :func:`theory.sphere.growth_rate` (spherical harmonics to degree ``M``);
the predictions it checks are the asymptotic and exact results of
:mod:`theory.suspension`. Each call is cached on its arguments, so a claim and a figure
that need the same point solve it once per process.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from theory import sphere, suspension

#: Aspect ratio and effective volume fraction of every spectral calculation in the thesis
#: ("we use the value N = 1", section 5.3.2; epsilon = 0.01 throughout).
EPSILON = 0.01
N = 1.0


@cache
def spectral(k_star: float, beta: float, Pe: float, M: int):
    """:func:`theory.sphere.growth_rate` with ``full_output=True`` (cached)."""
    return sphere.growth_rate(float(k_star), float(beta), float(Pe), EPSILON, N, int(M),
                              full_output=True)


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
