r"""Fourth-order linear eigenproblems on an interval, with free ends.

One interface (:func:`solve` on an :class:`EigenProblem`), three discretizations chosen by
``method``: ``"galerkin"`` (Legendre–Galerkin weak form, spectral, the default),
``"fem"`` (Hermite cubic elements with scikit-fem, :math:`O(h^4)`) and ``"fd"`` (the
thesis's second-order finite differences, :math:`O(h^2)`). Every result carries its
resolution, a drift error indicator per eigenvalue, rigid modes and condition numbers.

Scenes: :func:`buckling_thresholds` [thesis eq. 2.46], :func:`stretched_modes`
[thesis eq. 2.40, A.7], :func:`sedimentation_modes` [thesis eq. 4.69-4.70], and the
free-beam wavenumbers :func:`free_beam_wavenumbers` [thesis eq. A.28].
"""

from theory.eigen.base import DISCRETIZATIONS, get_discretization, register
from theory.eigen.buckling import (
    buckling_modes,
    buckling_problem,
    buckling_thresholds,
    compression_growth_problem,
    threshold_growth_coefficient,
)
from theory.eigen.free_beam import free_beam_wavenumber, free_beam_wavenumbers
from theory.eigen.problem import EigenProblem, Operator
from theory.eigen.result import EigenResult
from theory.eigen.sedimentation import (
    sedimentation_merging_beta,
    sedimentation_modes,
    sedimentation_problem,
)
from theory.eigen.solve import (
    RawSpectrum,
    RigidEigenvalue,
    exact_rigid_modes,
    raw_spectrum,
    rigid_mask,
    solve,
)
from theory.eigen.stretching import stretched_modes, stretching_problem

__all__ = [
    "DISCRETIZATIONS",
    "EigenProblem",
    "EigenResult",
    "Operator",
    "RawSpectrum",
    "RigidEigenvalue",
    "buckling_modes",
    "buckling_problem",
    "buckling_thresholds",
    "compression_growth_problem",
    "threshold_growth_coefficient",
    "exact_rigid_modes",
    "free_beam_wavenumber",
    "free_beam_wavenumbers",
    "get_discretization",
    "raw_spectrum",
    "register",
    "rigid_mask",
    "sedimentation_merging_beta",
    "sedimentation_modes",
    "sedimentation_problem",
    "solve",
    "stretched_modes",
    "stretching_problem",
]
