"""Property-based sweeps of every public function of :mod:`theory` (hypothesis).

One table, ``CASES``, lists each public function with a strategy per parameter. Two tests
run every case:

* ``test_valid_inputs``: parameters drawn from their valid ranges, log-spaced over
  1e-300..1e300 where the domain allows. The result must be finite (infinities only where
  the case documents them), or the call raises ``ValueError``/``TypeError`` whose message
  names a parameter (e.g. a combination beyond the float range). Never a silent NaN. At
  least one drawn example must succeed.
* ``test_invalid_inputs``: one parameter replaced by an invalid value (NaN, inf, complex,
  strings, dicts, bools, None, ragged lists, or a value outside its documented range):
  the call must raise ``ValueError``/``TypeError`` whose message names that parameter.

``test_every_public_function_is_swept`` checks that each function in the ``__all__`` of
every theory module (``theory.derivations`` excepted: symbolic derivations without numeric
parameters) has a case, so a new public function without a sweep fails. Adding a function
is one line: ``case(module.function, name=strategy, ...)``.

References: the valid ranges are those stated in each function's docstring.
"""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import math
import pkgutil
import re
from collections.abc import Callable
from fractions import Fraction
from typing import Any

import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

import theory
import theory.eigen
from theory import exact_polynomials as ep
from theory import extension, operators, parameters, shear, sphere, stretch_coil
from theory.eigen import (
    base,
    benchmark,
    buckling,
    finite_difference,
    free_beam,
    hermite,
    legendre,
    problem,
    stretching,
)
from theory.sedimentation import epsilon_threshold

# theory.eigen re-exports the function solve under the module's name: import the modules.
eigen_solve = importlib.import_module("theory.eigen.solve")
eigen_sed = importlib.import_module("theory.eigen.sedimentation")

# ----------------------------------------------------------------------------------------
# parameter strategies
# ----------------------------------------------------------------------------------------
#: Invalid for every numeric or choice parameter.
GENERIC_BAD = (math.nan, math.inf, -math.inf, 1 + 1j, np.complex128(2.0 + 0.0j), "abc",
               {"a": 1.0}, True, None, [[1.0, 2.0], [3.0]])


@dataclasses.dataclass(frozen=True)
class Param:
    """A parameter's valid values (``strategy``; with ``vec``, also as 1-d arrays of a
    length shared by the call's vectorized parameters) and its invalid ones (``bad``, plus
    :data:`GENERIC_BAD` if ``generic``); ``fixed`` parameters are never corrupted."""

    strategy: st.SearchStrategy
    bad: tuple = ()
    generic: bool = True
    fixed: bool = False
    vec: bool = False
    valid: tuple = ()           # valid values that GENERIC_BAD holds (e.g. None)

    def invalid(self) -> list:
        generic = [v for v in GENERIC_BAD if not any(v is w for w in self.valid)]
        return list(self.bad) + (generic if self.generic else [])


def _log_uniform(lo: float, hi: float) -> st.SearchStrategy:
    return st.floats(math.log10(lo), math.log10(hi)).map(lambda e: min(max(10.0**e, lo), hi))


def positive(lo: float = 1e-300, hi: float = 1e300, *, vec: bool = True,
             bad: tuple = (0.0, -1.0)) -> Param:
    return Param(_log_uniform(lo, hi), bad, vec=vec)


def nonnegative(hi: float = 1e300, *, vec: bool = True, bad: tuple = (-1.0,)) -> Param:
    return Param(st.one_of(st.just(0.0), _log_uniform(1e-300, hi)), bad, vec=vec)


def real(hi: float = 1e300, *, vec: bool = True) -> Param:
    magnitude = st.one_of(st.just(0.0), _log_uniform(1e-300, hi))
    s = st.tuples(st.sampled_from((1.0, -1.0)), magnitude).map(lambda t: t[0] * t[1])
    return Param(s, vec=vec)


def interval(lo: float, hi: float, *, vec: bool = True, bad: tuple | None = None) -> Param:
    """Closed interval [lo, hi] (uniform)."""
    width = hi - lo
    return Param(st.floats(lo, hi), (lo - 0.1 * width, hi + 0.1 * width) if bad is None
                 else bad, vec=vec)


def integers(lo: int, hi: int, *, vec: bool = False, bad: tuple | None = None) -> Param:
    """Integers drawn from [lo, hi]; invalid: ``bad`` (default: lo - 1 and 2.5)."""
    return Param(st.integers(lo, hi), (lo - 1, 2.5) if bad is None else bad, vec=vec)


@st.composite
def arguments(draw: Callable, params: dict[str, Param]) -> dict[str, Any]:
    """Keyword arguments: vectorized parameters are scalars or arrays of one length."""
    length = draw(st.sampled_from((0, 1, 3)))
    out = {}
    for name, p in params.items():
        if p.vec and length and draw(st.booleans()):
            out[name] = np.array(draw(st.lists(p.strategy, min_size=length,
                                               max_size=length)))
        else:
            out[name] = draw(p.strategy)
    return out


def choice(*options: Any, bad: tuple = ("nonsense",)) -> Param:
    return Param(st.sampled_from(options), bad, valid=options)


def flag() -> Param:
    return Param(st.booleans(), ("yes", 1, None), generic=False)


def fixed(value: Any, *, bad: tuple = ()) -> Param:
    """A fixed valid value; corrupted only with ``bad`` (if given)."""
    return Param(st.just(value), bad, generic=False, fixed=not bad)


def epsilon(hi: float = 0.5, *, vec: bool = True) -> Param:
    """Aspect ratio in the open interval (0, hi), log-spaced down to 1e-300."""
    return positive(1e-300, 0.999 * hi, vec=vec, bad=(0.0, -0.01, hi, 0.7))


S01 = interval(0.0, 1.0)
POS = positive()
REAL = real()
ETA = nonnegative(bad=(-1.0, 2e300))
STIFFNESS = choice("uniform-material", "constant")
HALF = choice("trailing", "leading")
POLY = Param(st.lists(st.one_of(st.integers(-100, 100),
                                st.fractions(-100, 100, max_denominator=50)),
                      min_size=1, max_size=6).map(tuple), ((1.5,), (), ("a",)))
CALLABLE_BAD = ("abc", None, 1.0)

# ----------------------------------------------------------------------------------------
# the table
# ----------------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Case:
    func: Callable
    params: dict[str, Param]
    call: Callable | None = None         # how to call (default: func(**kwargs))
    examples: int = 12                   # hypothesis examples per test
    inf_ok: bool = False                 # infinities documented in the result
    skip_fields: tuple[str, ...] = ()    # result fields documented as possibly NaN
    raises: tuple[type[BaseException], ...] = ()   # documented exceptions of valid input
    names: dict[str, str] = dataclasses.field(default_factory=dict)  # name in messages
    xfail_valid: str | None = None       # a defect (module of another owner) found by
    xfail_invalid: str | None = None     # test_valid_inputs / test_invalid_inputs
    example: dict[str, Any] | None = None  # an input always tried (e.g. the xfail's)
    baseline: bool = True                # check the uncorrupted call first (slow cases:
                                         # False, when every drawn call is valid)

    @property
    def id(self) -> str:
        owner = getattr(self.func, "__self__", None)
        prefix = f"{type(owner).__name__}." if owner is not None else ""
        return f"{self.func.__module__}.{prefix}{self.func.__name__}"


def case(func: Callable, *, call: Callable | None = None, examples: int = 12,
         inf_ok: bool = False, skip_fields: tuple[str, ...] = (),
         raises: tuple[type[BaseException], ...] = (), names: dict[str, str] | None = None,
         xfail_valid: str | None = None, xfail_invalid: str | None = None,
         example: dict[str, Any] | None = None, baseline: bool = True,
         **params: Param) -> Case:
    return Case(func, params, call, examples, inf_ok, skip_fields, raises, names or {},
                xfail_valid, xfail_invalid, example, baseline)


def _register_and_remove(**kwargs: Any) -> Any:
    """``base.register`` under a temporary name, removed again (no side effect)."""
    try:
        return base.register(**kwargs)(lambda problem, n: None)
    finally:
        if isinstance(kwargs["name"], str):
            base.DISCRETIZATIONS.pop(kwargs["name"], None)


def _unit_vectors(n: int = 5) -> np.ndarray:
    v = np.random.default_rng(7).normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def _jacobian(p: np.ndarray) -> np.ndarray:
    """Jacobian of w(x) = (x2, x0 x1, x2^2)."""
    J = np.zeros((len(p), 3, 3))
    J[:, 0, 2] = 1.0
    J[:, 1, 0], J[:, 1, 1] = p[:, 1], p[:, 0]
    J[:, 2, 2] = 2.0 * p[:, 2]
    return J


STRETCHED = stretching.stretching_problem(1.0)
BUCKLING = buckling.buckling_problem(0.01)
_RAW = eigen_solve.raw_spectrum(STRETCHED, "galerkin", 16)
RESULT = stretching.stretched_modes(1.0, 2)
PROFILE = parameters.thickness_profile("uniform")
STIFF_PROFILE = parameters.stiffness_profile("uniform-material")
PROBLEM = fixed(STRETCHED, bad=CALLABLE_BAD)
METHOD = choice("galerkin", "fem", "fd")
SPARSE = Param(st.sampled_from((None, False)), ("yes", 2), generic=False)
DERIVATIVE = integers(0, 3, bad=(-1, 2.5, 4))
M_SPHERE = integers(2, 8, bad=(1, 2.5, 201))
#: A > 0 needs epsilon below the threshold of the uniform-material spheroid (chapter 5).
EPS_SUSPENSION = epsilon(epsilon_threshold("uniform-material"), vec=False)


def shift(value: float) -> Param:
    """A solver shift: None or a finite complex number."""
    return Param(st.sampled_from((None, value)), ("x", math.nan, math.inf, {"a": 1.0}, True,
                                                   [[1.0, 2.0], [3.0]]), generic=False)

INTERVAL = Param(st.sampled_from([(0.0, 1.0), (0.0, 0.5), (0.5, 1.0), (-0.5, 0.5)]),
                 ((1.0, 0.0), (0.0,), (0.0, math.inf), "ab"))

OWN_CASES = [
    # theory.parameters
    case(parameters.log_slenderness, epsilon=epsilon()),
    case(parameters.thickness_profile, name=choice("spheroidal", "uniform"),
         names={"name": "thickness"}),
    case(parameters.stiffness_profile, name=STIFFNESS, thickness=choice("spheroidal", "uniform"),
         names={"name": "stiffness"}),
    case(parameters.require_finite, name=fixed("x"), value=REAL, names={"value": "x"}),
    case(parameters.require_in_range, name=fixed("x"), value=interval(0.01, 0.99),
         low=fixed(0.0), high=fixed(1.0), names={"value": "x"}),
    case(parameters.require_positive, name=fixed("x"), value=POS, names={"value": "x"}),
    case(parameters.require_scalar, name=fixed("x"), value=real(vec=False),
         names={"value": "x"}),
    case(parameters.require_bool, name=fixed("full_output"), value=flag(),
         names={"value": "full_output"}),
    # Shapes (3,) and (2, 1) broadcast to (2, 3); the ValueError for non-broadcasting shapes
    # is tested in test_parameters.py.
    case(parameters.require_broadcastable, a=fixed((0.0, 1.0, 2.0)), b=fixed(((0.0,), (1.0,)))),
    case(parameters.require_choice, name=fixed("method"), value=choice("a", "b"),
         choices=fixed(("a", "b")), names={"value": "method"}),
    case(parameters.require_integer, name=fixed("n"), value=integers(0, 10**6), low=fixed(0),
         names={"value": "n"}),
    case(parameters.require_integers, name=fixed("n"), low=fixed(0), names={"value": "n"},
         value=integers(0, 10**15, vec=True, bad=(-1, 2.5, 10**16))),
    case(parameters.Slenderness, epsilon=epsilon(vec=False)),
    case(PROFILE.r, s=S01),
    case(PROFILE.c, s=S01, epsilon=epsilon(), inf_ok=True),       # -inf at the ends
    case(PROFILE.c_s, s=S01, epsilon=epsilon(), inf_ok=True),     # +-inf at the ends
    case(PROFILE.F_g, s=S01),
    case(PROFILE.F_g_s, s=S01),
    case(STIFF_PROFILE.B, s=S01),
    case(STIFF_PROFILE.B_s, s=S01),
    case(STIFF_PROFILE.B_ss, s=S01),
    # theory.operators
    case(operators.S, g=fixed(np.cos, bad=CALLABLE_BAD), s=real(1e3), interval=INTERVAL,
         nodes=integers(2, 100, bad=(1, 2.5, 10**4 + 1)), wavenumber=real(vec=False)),
    case(operators.P, g=fixed(np.sin, bad=CALLABLE_BAD), g_s=fixed(np.cos, bad=CALLABLE_BAD),
         s=real(1e3), interval=INTERVAL, nodes=integers(2, 100, bad=(1, 2.5, 10**4 + 1)),
         wavenumber=real(vec=False)),
    case(operators.P_closed_form, g=fixed(np.sin, bad=CALLABLE_BAD),
         g_s=fixed(np.cos, bad=CALLABLE_BAD), s=REAL, interval=INTERVAL),
    case(operators.legendre_eigenvalue, n=integers(0, 10**15, vec=True, bad=(-1, 2.5, 10**16))),
    case(operators.fourier_symbol_S, k=REAL, s=REAL, interval=INTERVAL),
    case(operators.fourier_symbol_P, k=REAL, s=REAL, interval=INTERVAL,
         inf_ok=True),                                 # documented: 2ik beyond the range
    case(operators.fourier_symbol_S_asymptotic, k=REAL, s=REAL, interval=INTERVAL),
    case(operators.fourier_symbol_P_asymptotic, k=REAL, s=REAL, interval=INTERVAL,
         inf_ok=True),                                 # documented: 2ik beyond the range
    case(operators.half_interval_mean_symbol_S, k=POS),
    # theory.stretch_coil
    case(stretch_coil.reduced_flow_distance, m=REAL, gamma=POS, omega=POS, sigma=POS),
    case(stretch_coil.log_normalization, m=REAL, gamma=POS, omega=POS, sigma=POS),
    case(stretch_coil.log_amplitude_density, a=nonnegative(), m=REAL, gamma=POS, omega=POS,
         sigma=POS),
    case(stretch_coil.amplitude_density, a=nonnegative(), m=REAL, gamma=POS, omega=POS,
         sigma=POS),
    case(stretch_coil.mean_amplitude, m=REAL, gamma=POS, omega=POS, sigma=POS),
    case(stretch_coil.mean_amplitude_at_threshold, omega=POS, sigma=POS),
    case(stretch_coil.pitchfork_amplitude, m=REAL, gamma=POS, omega=POS),
    case(stretch_coil.landau_constants, epsilon=epsilon(math.exp(-1.5), vec=False),
         lp_over_L=positive(vec=False), quadrature_nodes=choice(None, 200, 1000,
                                                                bad=(2, 2.5, 5000)),
         examples=3, inf_ok=True),                     # documented: sigma beyond the range
    # theory.extension
    case(extension.stretched_tension, s=S01, mu_bar=POS, epsilon=epsilon()),
    case(extension.stretched_tension_dimensional, x=interval(-0.5, 0.5), viscosity=POS,
         strain_rate=POS, length=fixed(1.0, bad=(0.0, -1.0, math.nan)), epsilon=epsilon(),
         inf_ok=True),                                 # inf where the force overflows
    case(extension.sigma_tilde, mu_bar=POS, epsilon=epsilon()),
    case(extension.sigma_tilde_dimensional, viscosity=POS, strain_rate=POS, length=POS,
         bending_modulus=POS, epsilon=epsilon(),
         inf_ok=True),                                 # inf where the group overflows
    case(extension.biharmonic_eigenvalue, n=integers(1, 10**15, vec=True, bad=(0, 2.5, 10**16))),
    case(extension.biharmonic_mode, n=integers(1, 10**7, vec=True, bad=(0, 2.5, 10**7 + 1)),
         x=interval(-0.5, 0.5)),
    case(extension.biharmonic_variance, x=interval(-0.5, 0.5)),
    case(extension.fluctuation_variance, x=interval(-0.5, 0.5),
         sigma_tilde=nonnegative(1e6, vec=False), lp_over_L=positive(vec=False),
         n_modes=choice(None, 5, bad=(0, 2.5, 1000)), full_output=flag(),
         resolution=integers(16, 40, bad=(15, 2.5, 5000)), examples=4,
         inf_ok=True),                                 # documented: lp_over_L ~ 1e-306
    case(extension.end_variance, sigma_tilde=nonnegative(1e6), lp_over_L=positive(vec=False),
         resolution=integers(16, 40, bad=(15, 2.5, 5000)), examples=4,
         inf_ok=True),                                 # documented: lp_over_L ~ 1e-306
    # theory.shear
    case(shear.rod_angle, t=REAL, theta0=REAL),
    case(shear.rod_angular_velocity, theta=REAL),
    case(shear.rod_tension, s=S01, theta=REAL, mu_bar=POS, epsilon=epsilon()),
    # theory.exact_polynomials (evaluate: inf where the value exceeds the float range)
    case(ep.require_polynomial, name=fixed("p"), p=POLY, names={"p": "p"}),
    case(ep.mul, p=POLY, q=POLY),
    case(ep.divide_exact, p=POLY, q=POLY, raises=(ArithmeticError,),   # documented
         example=dict(p=(-1, 0, 1), q=(-1, 1))),                       # (u^2 - 1)/(u - 1)
    case(ep.antiderivative, p=POLY),
    case(ep.derivative, p=POLY),
    case(ep.integral, p=POLY),
    case(ep.operator_P, g=POLY),
    case(ep.evaluate, p=POLY, u=REAL, inf_ok=True),
    # theory.sphere
    case(sphere.growth_rate, k_star=nonnegative(1e6, vec=False), beta=positive(vec=False),
         Pe=positive(vec=False), epsilon=EPS_SUSPENSION, N=positive(vec=False),
         M=M_SPHERE, full_output=flag(), examples=6),
    case(sphere.spectrum, k_star=nonnegative(1e6, vec=False), beta=positive(vec=False),
         Pe=positive(vec=False), epsilon=EPS_SUSPENSION, N=positive(vec=False),
         M=M_SPHERE, sectors=choice("unstable", "all"), examples=6),
    case(sphere.operator_matrix, k_star=nonnegative(1e6, vec=False), beta=positive(vec=False),
         Pe=positive(vec=False), epsilon=EPS_SUSPENSION, N=positive(vec=False),
         M=M_SPHERE, basis=choice("sector", "complex"), fk_nodes=choice(None, 80, bad=(3, 2.5)),
         examples=6),
    case(sphere.orientation_quadrature, n=integers(1, 40, bad=(0, 2.5, 1001))),
    case(sphere.surface_divergence, jacobian=fixed(_jacobian, bad=CALLABLE_BAD),
         p=fixed(_unit_vectors(), bad=([[1.0, 1.0, 1.0]], [[1.0, 0.0]], "abc", None,
                                       [[math.nan, 0.0, 1.0]]))),
    case(sphere.fk_quadrature_rule, M=integers(2, 206, bad=(1, 2.5, 207)),
         eta=nonnegative(vec=False, bad=(-1.0, 2e300)),
         fk_nodes=choice(None, 300, bad=(3, 2.5, 10**5))),
    case(sphere.clear_cache),
    # theory.eigen.buckling
    case(buckling.buckling_problem, epsilon=epsilon(vec=False)),
    case(buckling.buckling_modes, epsilon=positive(1e-12, 0.49, vec=False, bad=(0.0, 0.7)),
         n_modes=integers(1, 3, bad=(0, 2.5, 501)),
         method=fixed("galerkin", bad=("spectral", None)),
         rtol=positive(1e-12, 1e-3, vec=False, bad=(0.0, 1.0)), examples=4),
    case(buckling.buckling_thresholds, epsilon=positive(1e-12, 0.49, vec=False, bad=(0.0,)),
         n_modes=integers(1, 3, bad=(0, 2.5, 501)), method=fixed("galerkin", bad=("spectral",)),
         examples=4),
    case(buckling.compression_growth_problem, mu_bar=positive(1e-300, 1e150, vec=False),
         epsilon=epsilon(vec=False)),
    case(buckling.threshold_growth_coefficient,
         epsilon=positive(1e-6, 0.3, vec=False, bad=(0.0, 0.7)),
         relative_step=positive(1e-8, 0.49, vec=False, bad=(0.0, 1e-9, 0.5)), examples=2),
    # theory.eigen.free_beam, stretching, sedimentation
    case(free_beam.free_beam_wavenumber, n=integers(1, 10**15, vec=True, bad=(0, 2.5, 10**16))),
    case(free_beam.free_beam_offset, n=integers(1, 10**15, vec=True, bad=(0, 2.5, 10**16))),
    case(free_beam.free_beam_wavenumbers, n=integers(1, 10**4, bad=(0, 2.5, 10**7 + 1))),
    case(stretching.stretching_problem, sigma_tilde=nonnegative(1e6, vec=False)),
    case(stretching.stretched_modes, sigma_tilde=nonnegative(1e6, vec=False),
         n_modes=integers(1, 4, bad=(0, 2.5, 501)), examples=4),
    case(eigen_sed.sedimentation_problem, beta=positive(1e-300, 9.9e7, vec=False),
         epsilon=epsilon(vec=False)),
    case(eigen_sed.sedimentation_modes, beta=positive(1e-3, 9.9e7, vec=False),
         epsilon=positive(1e-6, 0.2, vec=False, bad=(0.0,)),
         n_modes=integers(1, 3, bad=(0, 2.5, 501)),
         examples=3),
    case(eigen_sed.sedimentation_merging_beta, epsilon=fixed(0.01, bad=(0.0, 0.7)),
         bracket=fixed((1e-4, 1e-3), bad=((1e-3, 1e-4), (0.0, 1.0), (1e-4,), "ab")),
         resolution=fixed(32, bad=(8, 2.5)), xtol=fixed(1e-3, bad=(0.0, 1.0)), examples=1,
         baseline=False),
    # theory.eigen.solve, base, problem
    case(eigen_solve.solve, problem=PROBLEM, n_modes=integers(1, 4, bad=(0, 2.5, 501)),
         method=METHOD,
         rtol=positive(1e-6, 1e-3, vec=False, bad=(0.0, 1e-17, 1.0)),
         # fixed resolutions (None, the automatic one, is swept by stretched_modes)
         resolution=Param(st.sampled_from((16, 32)), (2, 2.5, 10**6, "x", math.nan, True),
                          generic=False),
         drift_tol=choice(None, 1e-2, bad=(0.0, -1.0)), sparse=SPARSE,
         dense_max=integers(1, 1000, bad=(0, 2.5, 10**6 + 1)), warn=flag(), examples=5),
    case(eigen_solve.raw_spectrum, problem=PROBLEM, method=METHOD,
         n=integers(4, 48, bad=(3, 2.5, 10**6)), sparse=SPARSE, shift=shift(40.0),
         k=integers(1, 20, bad=(0, 2.5, 10**4 + 1)),
         dense_max=integers(1, 1000, bad=(0, 2.5, 10**6 + 1)), examples=5),
    case(eigen_solve.exact_rigid_modes, problem=PROBLEM),
    case(eigen_solve.rigid_mask, problem=PROBLEM, disc=fixed(_RAW.discrete),
         lam=fixed(_RAW.eigenvalues), X=fixed(_RAW.right)),
    case(base.register, call=_register_and_remove, name=fixed("tmp", bad=(3, None)),
         n_start=integers(2, 10, bad=(1, 2.5)), n_max=integers(10, 100, bad=(1, 2.5)),
         n_limit=integers(0, 1000)),
    case(base.get_discretization, method=METHOD),
    case(base.require_resolution, method=METHOD, n=integers(2, 2048, bad=(1, 2.5, 10**6)),
         low=fixed(2)),
    case(problem.evaluate_coefficient, coef=choice(None, 2.0, np.cos, bad=("x", [1, 2])),
         s=REAL),
    case(problem.require_problem, problem=PROBLEM),
    case(problem.Operator, bending=choice(None, 1.0, np.cos, bad=("x", [1.0, 2.0])),
         mass=choice(None, 1.0, bad=("x",))),
    case(problem.EigenProblem, lhs=fixed(problem.Operator(bending=1.0), bad=("x", None)),
         rhs=fixed(problem.Operator(mass=1.0), bad=("x", None)), interval=INTERVAL,
         order=choice("ascending", "descending-real"), norm_weight=positive(vec=False),
         degree=integers(0, 64, bad=(-1, 2.5, 65)), scale=positive(vec=False)),
    case(RESULT.mode, n=integers(0, 1, bad=(2, -3, 2.5)), s=interval(-math.pi / 2, math.pi / 2),
         derivative=DERIVATIVE),
    case(RESULT.modes, s=interval(-math.pi / 2, math.pi / 2), derivative=DERIVATIVE),
    case(RESULT.rigid_mode, n=integers(0, 1, bad=(2, -3, 2.5)),
         s=interval(-math.pi / 2, math.pi / 2), derivative=DERIVATIVE),
    # theory.eigen discretizations
    case(legendre.legendre_derivatives, x=interval(-1.0, 1.0),
         jmax=integers(0, 60, bad=(-1, 2.5, 10**5 + 1)), dmax=integers(0, 8, bad=(-1, 2.5, 9))),
    case(legendre.basis_coefficients, N=integers(1, 300, bad=(0, 2.5, 10**5 + 1))),
    case(legendre.basis_values, N=integers(1, 60, bad=(0, 2.5, 10**5 + 1)),
         x=interval(-1.0, 1.0), derivative=integers(0, 8, bad=(-1, 2.5, 9))),
    case(legendre.assemble_galerkin, problem=PROBLEM, n=integers(2, 60, bad=(1, 2.5, 5000))),
    case(hermite.assemble_hermite, problem=PROBLEM, n=integers(2, 60, bad=(1, 2.5, 10**5))),
    case(finite_difference.assemble_finite_difference, problem=PROBLEM,
         n=integers(2, 200, bad=(1, 2.5, 10**5))),
    case(finite_difference.ghost_extension, n=integers(2, 1000, bad=(1, 2.5, 10**8))),
    # theory.eigen.benchmark (slow: few examples)
    case(benchmark.eigenvalues_at, problem=fixed(BUCKLING, bad=CALLABLE_BAD), method=METHOD,
         n=integers(8, 48, bad=(3, 2.5)), n_modes=integers(1, 3, bad=(0, 2.5, 501)),
         shift=shift(8000.0), examples=4),
    case(benchmark.error_table, method=METHOD, resolutions=fixed((16, 24), bad=("ab", None)),
         epsilon=fixed(0.01, bad=(0.0,)), n_modes=integers(1, 2, bad=(0, 2.5, 51)),
         repeats=fixed(1, bad=(0,)), examples=2, baseline=False),
    case(benchmark.reference_thresholds, epsilon=positive(1e-6, 0.4, vec=False, bad=(0.0,)),
         n_modes=integers(1, 3, bad=(0, 2.5, 51)), resolution=integers(16, 48, bad=(3, 2.5)),
         examples=3),
    case(benchmark.compare_methods, epsilon=fixed(0.01, bad=(0.7,)), n_modes=fixed(2),
         rtol=fixed(1e-8, bad=(0.0,)), fd_resolutions=fixed((64, 128), bad=(None, "ab")),
         fem_resolutions=fixed((8, 16), bad=((2,),)), galerkin_resolutions=fixed((16,)),
         fd_target=fixed(1e-3, bad=(2.0,)), repeats=fixed(1, bad=(True,)), examples=1,
         baseline=False),
]


def _other_cases() -> list[Case]:
    """Cases of the modules of other owners (sedimentation*, suspension*): their defects
    are marked ``xfail`` (strict) with the reason."""
    from theory import sedimentation as sed
    from theory import sedimentation_buckling as sb
    from theory import suspension as sus
    from theory import suspension_averages as sa
    from theory import suspension_direct_effects as sde
    from theory import suspension_dispersion as sd

    thresholds = [sed.epsilon_threshold(name) for name in parameters.STIFFNESS_PROFILES]
    eps_sed = positive(1e-300, 0.999 * min(thresholds), bad=(0.0, -0.01, max(thresholds), 0.7))
    eps_sus = EPS_SUSPENSION
    scalar_pos = positive(vec=False)
    names = choice("J1", "J2", "K1", "K2", "L1", "L2", "S2")
    mode = integers(-10**15, 10**15, vec=True)
    return [
        # theory.sedimentation
        case(sed.require_beta, beta=POS),
        case(sed.shape_polynomial, stiffness=STIFFNESS),
        case(sed.shape, s=S01, stiffness=STIFFNESS),
        case(sed.deflection, s=S01, theta=REAL, beta=POS, stiffness=STIFFNESS),
        case(sed.terminal_max_deflection, beta=POS, stiffness=STIFFNESS,
             length_preserving=flag()),
        case(sed.shape_integrals, stiffness=STIFFNESS),
        case(sed.epsilon_threshold, stiffness=STIFFNESS),
        case(sed.rotation_coefficient, epsilon=eps_sed, stiffness=STIFFNESS),
        case(sed.rotation_rate, theta=REAL, beta=POS, epsilon=eps_sed, stiffness=STIFFNESS),
        case(sed.orientation, t=REAL, theta0=REAL, beta=POS, epsilon=eps_sed,
             stiffness=STIFFNESS),
        case(sed.velocities, t=REAL, theta0=REAL, beta=POS, epsilon=eps_sed,
             stiffness=STIFFNESS),
        case(sed.trajectory, t=REAL, theta0=REAL, beta=POS, epsilon=eps_sed,
             stiffness=STIFFNESS),
        case(sed.trajectory_depth, X=REAL, theta0=interval(0.01, 1.56, bad=(0.0, 1.6, -1.6)),
             beta=POS,
             epsilon=eps_sed, stiffness=STIFFNESS),
        case(sed.terminal_drift, beta=POS, theta0=interval(-math.pi / 2, math.pi / 2),
             epsilon=eps_sed, stiffness=STIFFNESS),
        case(sed.cloud_drift_mean, beta=POS, epsilon=eps_sed, stiffness=STIFFNESS),
        case(sed.cloud_drift_variance, beta=POS, epsilon=eps_sed, stiffness=STIFFNESS,
             inf_ok=True),                             # documented: +inf beyond the range
        case(sed.leading_order_velocity, theta=REAL, epsilon=epsilon()),
        case(sed.leading_order_tension, s=S01, theta=REAL),
        # theory.sedimentation_buckling
        case(sb.base_state_speed, epsilon=epsilon()),
        case(sb.base_state_tension, s=S01),
        case(sb.tension_coupling, k=mode, m=mode, half=HALF),
        case(sb.bending_coupling, k=mode, m=mode, half=HALF, stiffness=STIFFNESS),
        case(sb.tension_coupling_printed, k=mode, m=mode),
        case(sb.bending_coupling_printed, k=mode, m=mode),
        case(sb.evolution_matrix,
             wavenumbers=Param(st.lists(st.integers(1, 20), min_size=1, max_size=6),
                               ((0,), (), (1.5,))),
             beta=scalar_pos, epsilon=epsilon(vec=False), half=HALF, stiffness=STIFFNESS,
             inf_ok=True),                             # documented: +-inf entries
        case(sb.growth_rate, k=POS, beta=POS, epsilon=epsilon(), half=HALF,
             stiffness=STIFFNESS, inf_ok=True,         # documented: +-inf beyond the range
             form=choice("full", "approximate", "printed-full", "printed-approximate")),
        case(sb.critical_wavenumber, beta=POS, stiffness=STIFFNESS, half=fixed("leading")),
        case(sb.most_unstable_wavenumber, beta=POS, stiffness=STIFFNESS),
        case(sb.critical_beta, stiffness=STIFFNESS),
        case(sb.max_growth_wavenumber, beta=POS, epsilon=epsilon(), stiffness=STIFFNESS,
             form=choice("full", "approximate")),
        # theory.suspension
        case(sus.coefficients, epsilon=eps_sus),
        case(sus.require_eta, eta=ETA),
        case(sus.require_beta, beta=POS),
        case(sus.require_Pe, Pe=POS),
        case(sus.require_N, N=scalar_pos),
        case(sus.anisotropy_parameter, Pe=POS, beta=POS, epsilon=eps_sus,
             inf_ok=True),                             # documented: +inf beyond the range
        case(sus.isotropic_scales, epsilon=eps_sus, N=scalar_pos),
        case(sus.base_state_normalization, eta=ETA),
        case(sus.base_state, theta=REAL, eta=ETA),
        # theory.suspension_averages
        case(sa.orientation_average, f=fixed(np.square, bad=CALLABLE_BAD), eta=ETA),
        case(sa.orientation_function, name=names, eta=ETA),
        case(sa.J1, eta=ETA),
        case(sa.J2, eta=ETA),
        case(sa.K1, eta=ETA),
        case(sa.K2, eta=ETA),
        case(sa.L1, eta=ETA),
        case(sa.L2, eta=ETA),
        case(sa.large_eta_form, name=names, eta=positive(bad=(0.0, -1.0, 2e300)),
             inf_ok=True),                             # documented: +-inf beyond the range
        case(sa.small_eta_form, name=names, eta=interval(0.0, 2.0),
             terms=integers(1, 200, bad=(0, 2.5, 201))),
        case(sa.J1_closed_form, eta=positive(bad=(0.0, -1.0, 2e300))),
        case(sa.J2_closed_form, eta=positive(bad=(0.0, -1.0, 2e300))),
        # theory.suspension_dispersion
        case(sd.long_wave_growth_rate, eta=ETA),
        case(sd.long_wave_coefficient, eta=ETA),
        case(sd.long_wave_quartic_coefficient, eta=ETA),
        case(sd.long_wave_expansion, k_star=nonnegative(), eta=ETA,
             inf_ok=True),                             # documented: -inf where it overflows
        case(sd.marginal_wavenumber, eta=ETA),
        case(sd.growth_rate, k_star=nonnegative(), eta=ETA, full_output=flag(), examples=6),
        case(sd.isotropic_growth_rate, k_star=nonnegative(), full_output=flag(), examples=6),
        # theory.suspension_direct_effects
        case(sde.aligned_frequency, k_star=nonnegative(), beta=POS, epsilon=eps_sus,
             N=scalar_pos, alpha=interval(0.0, math.pi),
             example=dict(k_star=0.0, beta=1e286, epsilon=0.1, N=1e73, alpha=0.0),
             xfail_valid="theory.suspension_direct_effects.aligned_frequency: NaN (0/0 in a "
                         "scalar divide; FloatingPointError under np.seterr) at k_star=0, "
                         "beta=1e286, epsilon=0.1, N=1e73, alpha=0"),
        case(sde.aligned_growth_rate, beta=POS, epsilon=eps_sus, N=scalar_pos,
             alpha=interval(0.0, math.pi),
             example=dict(beta=1e215, epsilon=0.1, N=1e215, alpha=0.0),
             xfail_valid="theory.suspension_direct_effects.aligned_growth_rate: NaN (0/0 in "
                         "a scalar divide, line 125) at beta=1e215, epsilon=0.1, N=1e215, "
                         "alpha=0"),
        case(sde.omega_1, k_star=nonnegative(), eta=ETA, epsilon=eps_sus, N=scalar_pos,
             inf_ok=True),                             # documented: +-i inf for huge k_star
        case(sde.brownian_max_growth_rate, Pe=POS, eta=ETA, epsilon=eps_sus, N=scalar_pos,
             inf_ok=True),                             # documented: -inf where it overflows
        case(sde.flexible_max_growth_rate, beta=POS, eta=positive(bad=(0.0, -1.0, 2e300)),
             epsilon=eps_sus, N=scalar_pos,
             inf_ok=True),                             # documented: -inf where it overflows
        case(sde.direct_effect_sizes, beta=POS, Pe=POS, epsilon=eps_sus, N=scalar_pos,
             inf_ok=True),                             # documented: +inf beyond the range
        case(sde.regime, beta=POS, Pe=POS, epsilon=eps_sus, N=scalar_pos, threshold=POS),
        case(sde.asymptotic_max_growth_rate, beta=POS, Pe=POS, epsilon=eps_sus, N=scalar_pos,
             example=dict(beta=1.0, Pe=1e-291, epsilon=0.1, N=1e-30),
             xfail_valid="theory.suspension_direct_effects.asymptotic_max_growth_rate returns -inf "
                   "(e.g. beta=1, Pe=1e-291, N=1e-30), not documented in its Returns"),
    ]


CASES = OWN_CASES + _other_cases()

# ----------------------------------------------------------------------------------------
# checks
# ----------------------------------------------------------------------------------------
SETTINGS = dict(deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                       HealthCheck.data_too_large])


def _arrays(value: Any, skip: tuple[str, ...], depth: int = 0):
    """The numeric arrays inside a result (dataclasses, named tuples, dicts, matrices)."""
    if depth > 6 or value is None or isinstance(value, (str, bytes, Fraction, type)):
        return
    if isinstance(value, (bool, int, float, complex, np.number, np.bool_)):
        yield np.asarray(value)
    elif isinstance(value, np.ndarray):
        if value.dtype.kind in "biufc":
            yield value
        elif value.dtype.kind == "O":
            for v in value.ravel():
                yield from _arrays(v, skip, depth + 1)
    elif sp.issparse(value):
        yield value.data
    elif dataclasses.is_dataclass(value):
        for f in dataclasses.fields(value):
            if not f.name.startswith("_") and f.name not in skip:
                yield from _arrays(getattr(value, f.name), skip, depth + 1)
    elif isinstance(value, (tuple, list)):
        for v in value:
            yield from _arrays(v, skip, depth + 1)
    elif isinstance(value, dict):
        for v in value.values():
            yield from _arrays(v, skip, depth + 1)
    elif hasattr(value, "__slots__"):
        for name in value.__slots__:
            yield from _arrays(getattr(value, name, None), skip, depth + 1)


def _names_parameter(message: str, names: list[str]) -> bool:
    return any(re.search(rf"(?<![A-Za-z0-9_]){re.escape(n)}(?![A-Za-z0-9_])", message)
               for n in names)


def _call(c: Case, kwargs: dict[str, Any]) -> Any:
    return (c.call or c.func)(**kwargs)


def _param(c: Case, xfail: str | None) -> Any:
    marks = [pytest.mark.xfail(strict=True, reason=xfail)] if xfail else []
    return pytest.param(c, id=c.id, marks=marks)


@pytest.mark.parametrize("c", [_param(c, c.xfail_valid) for c in CASES])
def test_valid_inputs(c: Case):
    successes = []

    def run(kwargs):
        try:
            result = _call(c, kwargs)
        except (ValueError, TypeError) as exc:
            names = [c.names.get(k, k) for k in kwargs]
            assert _names_parameter(str(exc), names), f"{c.id}({kwargs}): unnamed {exc!r}"
            return
        except c.raises:
            return
        for arr in _arrays(result, c.skip_fields):
            assert not np.any(np.isnan(arr)), f"{c.id}({kwargs}) -> NaN in {result!r}"
            if not c.inf_ok:
                assert np.all(np.isfinite(arr)), f"{c.id}({kwargs}) -> inf in {result!r}"
        successes.append(kwargs)

    test = given(arguments(c.params))(run)
    if c.example is not None:
        test = example(c.example)(test)
    settings(max_examples=c.examples, **SETTINGS)(test)()
    assert successes, f"{c.id}: no valid example succeeded"


CORRUPTIBLE = [c for c in CASES if any(not p.fixed for p in c.params.values())]


@pytest.mark.parametrize("c", [_param(c, c.xfail_invalid) for c in CORRUPTIBLE])
def test_invalid_inputs(c: Case):
    targets = [k for k, p in c.params.items() if not p.fixed]

    @settings(max_examples=max(c.examples, 10), **SETTINGS)
    @given(arguments(c.params), st.data())
    def run(kwargs, data):
        if c.baseline:
            try:                               # only corrupt calls that are valid as drawn
                _call(c, kwargs)               # (test_valid_inputs judges the others)
            except Exception:
                assume(False)
        name = data.draw(st.sampled_from(targets), label="parameter")
        p = c.params[name]
        bad = data.draw(st.sampled_from(p.invalid()), label="bad value")
        kwargs = dict(kwargs, **{name: bad})
        with pytest.raises((ValueError, TypeError)) as info:
            _call(c, kwargs)
        expected = c.names.get(name, name)
        assert _names_parameter(str(info.value), [expected]), (
            f"{c.id}({name}={bad!r}): {info.value!r} does not name {expected!r}")

    run()


def _theory_modules() -> list[Any]:
    mods = []
    for pkg in (theory, theory.eigen):
        mods.append(pkg)
        for info in pkgutil.iter_modules(pkg.__path__):
            if info.name != "derivations":
                mods.append(importlib.import_module(f"{pkg.__name__}.{info.name}"))
    return mods


def test_every_public_function_is_swept():
    swept = {id(c.func) for c in CASES}
    missing = []
    for mod in _theory_modules():
        assert hasattr(mod, "__all__"), f"{mod.__name__} has no __all__"
        for name in mod.__all__:
            obj = getattr(mod, name)
            if inspect.isfunction(obj) and id(obj) not in swept:
                missing.append(f"{mod.__name__}.{name}")
    assert not missing, f"public functions without a property sweep: {missing}"
