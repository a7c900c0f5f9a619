"""Measurements: the solver runs and the analysis helpers that claims and figures share.

=========================  ===================================================================
``runs``                   the one wrapper around :func:`solvers.filament.simulate`
``filament_runs``          filament runs in shear, extension and sedimentation (ch. 2, 4.3)
``compression``            growth rate and threshold of compressional buckling (section 2.6.2)
``sedimentation_buckling`` growth rates and sequences of sedimentation buckling (section 4.4)
``langevin``               the Langevin ensemble of the stretch-coil amplitude (eq. 2.48)
``suspension_spectral``    spectral solutions of the suspension eigenproblem (ch. 5)
``fits``                   exponential fits :math:`z(t) \\approx z_0 e^{\\sigma t}`
``deflections``            normal and body-frame deflections, half-filament coefficients
``compare``                a predicted and a measured curve reduced to one number pair
=========================  ===================================================================

Filament measurements import no prediction from :mod:`theory` (only
:mod:`theory.parameters`). In chapter 5 the measurement is the full eigenproblem on the
sphere, :func:`theory.sphere.growth_rate`.

Runs are cached per process on their parameters, so a claim and a figure of the same scene
share one run. Every cache is made with :func:`cached` (claims use it for their own cached
results too); :func:`clear_cache` empties all of them.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import TypeVar

__all__ = ["cached", "clear_cache"]

_F = TypeVar("_F", bound=Callable)

_CACHES: list = []


def cached(func: _F) -> _F:
    """:func:`functools.cache` of ``func``, registered so that :func:`clear_cache` empties
    it. Arguments must be hashable (pass floats and ints, not arrays)."""
    wrapped = functools.cache(func)
    _CACHES.append(wrapped)
    return wrapped  # type: ignore[return-value]


def clear_cache() -> None:
    """Forget every cached run and result: the next call of each runs again."""
    for wrapped in _CACHES:
        wrapped.cache_clear()
