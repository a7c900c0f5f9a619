"""Lean time-domain solvers that check the theory's predictions.

:mod:`solvers.filament` (slender-body dynamics of one filament), :mod:`solvers.langevin`
(the stretch-coil amplitude SDE), and :class:`SolverError`, which every solver raises
instead of returning NaN.
"""

from .errors import SolverError

__all__ = ["SolverError"]
