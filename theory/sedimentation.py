r"""Sedimentation of a weakly flexible filament [thesis section 4.3].

Scene: a spheroidal filament, :math:`r(s) = 2\sqrt{s(1-s)}` (so :math:`c = \ln(1/\epsilon^2)`
is constant and the weight density is :math:`F_g = -6s(1-s)\hat{\boldsymbol y}`), settling
under gravity in unbounded Stokes flow. Lengths are in units of :math:`L`, forces of the
total weight and time of the sedimentation scale :math:`8\pi\mu L^2/F_G` [thesis 4.2.2].
Arc length :math:`s \in [0, 1]`; :math:`\theta` is the angle between :math:`-\hat{\boldsymbol y}`
and the midpoint tangent, with the body frame [thesis eq. 4.13-4.14]

.. math:: \hat{\boldsymbol t} = \sin\theta\,\hat{\boldsymbol x}
          - \cos\theta\,\hat{\boldsymbol y}, \qquad
          \hat{\boldsymbol n} = \cos\theta\,\hat{\boldsymbol x}
          + \sin\theta\,\hat{\boldsymbol y}.

The elasto-gravitation number :math:`\beta = \pi E a^4/(4 F_G L^2)` [thesis eq. 4.7] is large
(weak flexibility). Expanding in :math:`\beta^{-1}` with the slow time :math:`t/\beta`
[thesis 4.3.1], the filament translates with the rigid-rod velocity

.. math:: \boldsymbol U^{(0)} = 2(c-1)\cos\theta\,\hat{\boldsymbol t}
          - (c+1)\sin\theta\,\hat{\boldsymbol n} \qquad [\text{eq. 4.22}],

bends into the shape :math:`\boldsymbol d = \beta^{-1}h(s)\sin\theta\,\hat{\boldsymbol n}` with
:math:`B h_{ss} = \tfrac12 s^2(1-s)^2` [eq. 4.26-4.28], and this shape makes it turn slowly
towards the horizontal [eq. 4.31-4.32, 4.38],

.. math:: \theta_t = \frac{A}{2\beta}\sin 2\theta, \qquad
          A = 12\,[(c-1) I_1 + (c-5) I_2 + I_3],

which integrates to the orientation, velocity and trajectory of eq. 4.39-4.45 and the
drift statistics of a particle cloud [thesis 4.3.2].

``stiffness`` selects :math:`B(s)`: ``"uniform-material"`` (:math:`16 s^2(1-s)^2`) or
``"constant"`` (:math:`B = 1`, the thesis's simulations); it is required, so that
comparisons with simulations state their choice.

The shape :math:`h` and the integrals :math:`I_1, I_2, I_3` are computed exactly from their
definitions with the rational polynomial arithmetic of :mod:`theory.exact_polynomials` in
:math:`u = s - 1/2` (the operator :math:`P` of eq. 4.10 commutes with translations of arc
length). The buckling of a very flexible filament (:math:`\beta \ll 1`, thesis section 4.4)
is in :mod:`theory.sedimentation_buckling`.
"""

from __future__ import annotations

import functools
from fractions import Fraction
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from theory.exact_polynomials import (
    HALF,
    antiderivative,
    derivative,
    divide_exact,
    evaluate,
    integral,
    mul,
    operator_P,
)
from theory.parameters import (
    EPSILON_RANGE,
    STIFFNESS_PROFILES,
    log_slenderness,
    require_bool,
    require_broadcastable,
    require_choice,
    require_finite,
    require_in_range,
    require_positive,
)

__all__ = [
    "ShapeIntegrals", "Velocity", "Position",
    "require_beta", "shape_polynomial", "shape", "deflection", "terminal_max_deflection",
    "shape_integrals", "epsilon_threshold", "rotation_coefficient", "rotation_rate",
    "orientation", "velocities", "trajectory", "trajectory_depth", "terminal_drift",
    "cloud_drift_mean", "cloud_drift_variance", "leading_order_velocity",
    "leading_order_tension",
]


class ShapeIntegrals(NamedTuple):
    r"""The exact shape integrals :math:`I_1, I_2, I_3` [thesis eq. 4.33-4.35]."""

    I1: Fraction
    I2: Fraction
    I3: Fraction


class Velocity(NamedTuple):
    """Velocity components along :math:`\\hat x` and :math:`\\hat y` (lab frame)."""

    x: np.ndarray | float
    y: np.ndarray | float


class Position(NamedTuple):
    """Midpoint position :math:`(X, Y)` relative to its start (lab frame)."""

    X: np.ndarray | float
    Y: np.ndarray | float


# B(s) in powers of u, matching theory.parameters.StiffnessProfile for the spheroid.
_STIFFNESS_POLY = {"uniform-material": (Fraction(1), Fraction(0), Fraction(-8), Fraction(0),
                                        Fraction(16)),      # 16 (1/4 - u^2)^2
                   "constant": (Fraction(1),)}


def _require_stiffness(stiffness):
    return require_choice("stiffness", stiffness, STIFFNESS_PROFILES)


def require_beta(beta: ArrayLike) -> np.ndarray:
    r"""Validate the elasto-gravitation number :math:`0 < \beta < \infty` [thesis eq. 4.7].

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number.

    Returns
    -------
    numpy.ndarray
        ``beta`` as a float array.

    Raises
    ------
    ValueError
        Naming ``beta``, its value and the range (0, inf), for values that are not finite
        and positive (``beta = inf``, a rigid filament, has no reorientation);
        ``TypeError`` naming it for values that are not real numbers.
    """
    return require_positive("beta", beta, why="a finite elasto-gravitation number (the "
                            "rigid limit beta = inf has no reorientation)")


@functools.cache
def _shape_poly(stiffness):
    quarter_minus_u2 = (Fraction(1, 4), Fraction(0), Fraction(-1))
    rhs = mul(mul(quarter_minus_u2, quarter_minus_u2), (HALF,))   # s^2 (1-s)^2 / 2
    h_ss = divide_exact(rhs, _STIFFNESS_POLY[stiffness])
    return antiderivative(antiderivative(h_ss))                    # h = h_s = 0 at u = 0


def shape_polynomial(stiffness: str) -> tuple[Fraction, ...]:
    r"""Exact coefficients of the shape :math:`h` in powers of :math:`u = s - 1/2`
    [thesis eq. 4.27-4.29, 4.37].

    :math:`h` solves :math:`B(s)\,h_{ss} = \tfrac12 s^2(1-s)^2` with
    :math:`h(1/2) = h_s(1/2) = 0`; the tuple ``(h0, h1, ...)`` stands for
    :math:`\sum_k h_k u^k` in the representation of :mod:`theory.exact_polynomials`
    (evaluate with :func:`theory.exact_polynomials.evaluate` at ``s - 0.5``).

    Parameters
    ----------
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    tuple of fractions.Fraction
        :math:`(0, 0, 1/64)` for ``"uniform-material"`` [eq. 4.29];
        :math:`(0, 0, 1/64, 0, -1/48, 0, 1/60)` for ``"constant"`` [eq. 4.37].
    """
    return _shape_poly(_require_stiffness(stiffness))


def shape(s: ArrayLike, stiffness: str) -> np.ndarray | float:
    r"""Scaled leading-order deflection :math:`h(s)` [thesis eq. 4.27-4.29, 4.37].

    .. math:: B(s)\, h_{ss} = \tfrac12 s^2 (1-s)^2, \qquad h(1/2) = h_s(1/2) = 0,

    giving :math:`h = (s-1/2)^2/64` for ``"uniform-material"`` [eq. 4.29] and
    :math:`h = \frac{1}{64}[u^2 - \frac43 u^4 + \frac{16}{15} u^6]`, :math:`u = s - 1/2`,
    for ``"constant"`` [eq. 4.37].

    Parameters
    ----------
    s : array_like
        Arc length in [0, 1].
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    numpy.ndarray or float
        :math:`h(s)`, the shape of ``s``.
    """
    s = require_in_range("s", s, 0.0, 1.0, low_open=False, high_open=False)
    return evaluate(shape_polynomial(stiffness), s - 0.5)[()]


def deflection(s: ArrayLike, theta: ArrayLike, beta: ArrayLike,
               stiffness: str) -> np.ndarray | float:
    r"""Leading-order normal deflection [thesis eq. 4.16, 4.26].

    .. math:: \hat{\boldsymbol n}\cdot\boldsymbol d(s) = \beta^{-1} h(s) \sin\theta .

    Parameters
    ----------
    s : array_like
        Arc length in [0, 1].
    theta : array_like
        Orientation (finite), measured from :math:`-\hat{\boldsymbol y}`.
    beta : array_like
        Elasto-gravitation number, :math:`0 < \beta < \infty`.
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    numpy.ndarray or float
        The deflection, broadcast over the arguments (+-inf where it exceeds the float
        range, for subnormal ``beta``).
    """
    theta = require_finite("theta", theta)
    beta = require_beta(beta)
    h = shape(s, stiffness)
    require_broadcastable(s=h, theta=theta, beta=beta)
    with np.errstate(over="ignore"):          # +-inf only where the value overflows
        return (h * np.sin(theta) / beta)[()]


def terminal_max_deflection(beta: ArrayLike, stiffness: str,
                            length_preserving: bool = False) -> np.ndarray | float:
    r"""Maximum deflection of the terminal (horizontal) shape [thesis fig. 4.3b, eq. 4.29, 4.37].

    At the stable orientation :math:`\theta = \pi/2` the deflection :math:`h(s)/\beta`
    grows monotonically from the midpoint to the ends, so [thesis eq. 4.16, 4.26]

    .. math:: \tilde d = \max_s \hat{\boldsymbol n}\cdot\boldsymbol d(s)
              = \frac{h(0)}{\beta}, \qquad h(0) = \frac{1}{256}\ (\text{uniform-material}),
              \quad \frac{11}{3840}\ (\text{constant})

    (the solid line of fig. 4.3b). The leading-order shape
    :math:`\boldsymbol x(s) = (s - 1/2,\, h(s)/\beta)` is not inextensible: its length is

    .. math:: \mathcal{L}(\beta) = \int_0^1 \sqrt{1 + h_s(s)^2/\beta^2}\,ds > 1 .

    With ``length_preserving=True`` the shape is rescaled to unit length, the thesis's
    dashed-line correction (fig. 4.3b caption, end of section 4.3.1), which returns
    :math:`\tilde d/\mathcal{L}(\beta) = h(0)/(\beta\mathcal{L})`; it tends to 1/2 as
    :math:`\beta \to 0` and to :math:`h(0)/\beta` as :math:`\beta \to \infty`.
    See :func:`_scaled_length` for the quadrature of :math:`\beta\mathcal{L}`
    (relative error below 1e-15 for every :math:`\beta > 0`).

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, :math:`0 < \beta < \infty`.
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.
    length_preserving : bool
        Rescale the shape to unit length (dashed line) instead of the plain prediction.

    Returns
    -------
    numpy.ndarray or float
        :math:`\tilde d` (or :math:`\tilde d/\mathcal L`), the shape of ``beta``.
    """
    beta = require_beta(beta)
    h0 = float(_shape_end(_require_stiffness(stiffness)))
    if require_bool("length_preserving", length_preserving):
        return (h0 / _scaled_length(beta, stiffness))[()]
    with np.errstate(over="ignore"):          # inf only for subnormal beta (exact rounding)
        return (h0 / beta)[()]


@functools.cache
def _shape_end(stiffness):
    """h(0) = h(1) exactly: the maximum of h (h_s > 0 for s > 1/2, h even about 1/2)."""
    return sum((a * (-HALF) ** k for k, a in enumerate(_shape_poly(stiffness))), Fraction(0))


#: Gauss-Legendre rule on [-1, 1] for :func:`_scaled_length` (32 nodes: converged to
#: rounding with a factor of ~1e5 to spare, see there).
_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(32)
#: Below this beta the length correction 2R of :func:`_scaled_length` is < 2e-17 relative.
_BETA_RIGID_END = 1e-11


def _scaled_length(beta, stiffness):
    r""":math:`\beta\mathcal{L}(\beta) = \int_0^1 \sqrt{\beta^2 + h_s^2}\,ds` for validated beta.

    Writing :math:`q(u) = h_s \ge 0` on :math:`u = s - 1/2 \in [0, 1/2]` (h is even) and
    :math:`\sqrt{\beta^2 + q^2} = q + \beta^2/(\sqrt{\beta^2 + q^2} + q)`,

    .. math:: \beta\mathcal{L} = 2h(0) + 2R, \qquad
              R = \int_0^{1/2} \frac{\beta\,du}{\sqrt{1 + g^2} + g}, \quad g = q/\beta,

    a sum of positive terms (no cancellation, no overflow for any beta). The integrand is
    analytic but not uniformly smooth: for small beta it has branch points at
    :math:`q(u) = \pm i\beta`, i.e. :math:`u \approx \pm i w`, :math:`w = 32\beta`
    (:math:`q \approx u/32`), which approach the kink of :math:`|h_s|` at the midpoint.
    Plain Gauss-Legendre in u converges slowly there (relative error ~5e-9 at
    beta = 1e-6 with 80 nodes). The substitution :math:`u = w\sinh\tau`,
    :math:`\tau \in [0, \operatorname{asinh}(1/(2w))]`, moves those branch points to
    :math:`\tau = \pm i\pi/2`, a fixed distance from the interval, whose length grows
    only like :math:`\ln(1/\beta)` (<= 22 for beta >= 1e-11); the other singularities
    (near the complex zeros :math:`u \approx 0.70 \pm 0.27i` of :math:`q/u` for
    B = 1) stay ~0.4 beyond the far end. Against mpmath at 40 digits over
    :math:`10^{-11} \le \beta \le 10^3` the largest relative error of
    :math:`\beta\mathcal{L}` is 2e-12, 1e-14 and 2e-16 (rounding) with 16, 20 and 24
    nodes (geometric convergence, a factor ~200 per 4 nodes), so 32 nodes are converged
    with margin. For :math:`\beta \ge 1` the map uses :math:`w = 32` (any w is an
    exact change of variables; this one is nearly linear, plain Gauss-Legendre on a
    smooth integrand). For :math:`\beta < 10^{-11}` the correction
    :math:`2R \approx 32\beta^2(\ln(1/(32\beta)) + 1/2)` (from :math:`q \approx u/32`) is
    below 2e-17 of :math:`2h(0)` and is dropped.
    """
    dh = derivative(_shape_poly(stiffness))
    beta = np.asarray(beta, dtype=float)
    b = np.maximum(beta, _BETA_RIGID_END)[..., None]  # R is dropped below the threshold
    w = 32.0 * np.minimum(b, 1.0)                    # the map's scale (any w > 0 is exact)
    wT = w * np.arcsinh(0.5 / w)                     # w * T <= 1/2
    tau = 0.5 * (_GL_NODES + 1.0) * (wT / w)
    g = evaluate(dh, w * np.sinh(tau)) / b           # u = w sinh(tau) in [0, 1/2]
    integrand = b / (np.hypot(1.0, g) + g) * np.cosh(tau)
    R = wT[..., 0] * np.sum((0.5 * _GL_WEIGHTS) * integrand, axis=-1)   # sum ~ beta
    R = np.where(beta < _BETA_RIGID_END, 0.0, R)
    return 2.0 * float(_shape_end(stiffness)) + 2.0 * R


def shape_integrals(stiffness: str) -> ShapeIntegrals:
    r"""Exact shape integrals :math:`(I_1, I_2, I_3)` [thesis eq. 4.33-4.35].

    .. math:: I_1 = \int_0^1 (1 - 6s + 6s^2) h\,ds, \quad
              I_2 = \int_0^1 (s - \tfrac12) h_s\,ds, \quad
              I_3 = \int_0^1 (s - \tfrac12) P[h]\,ds,

    with :math:`P[g](s) = \int_0^1 (\Delta g(s,s') - g_s(s'))/|s'-s|\,ds'` and
    :math:`\Delta g = (g(s) - g(s'))/(s - s')` [thesis eq. 4.10-4.11].

    Parameters
    ----------
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    ShapeIntegrals
        ``(I1, I2, I3)`` as exact Fractions: (1/1920, 1/384, 1/384) for
        ``"uniform-material"``, (1/2520, 1/560, 101/50400) for ``"constant"``.
    """
    return _shape_integrals(_require_stiffness(stiffness))


@functools.cache
def _shape_integrals(stiffness):
    h = _shape_poly(stiffness)
    u = (Fraction(0), Fraction(1))
    weight = (-HALF, Fraction(0), Fraction(6))            # 1 - 6s + 6s^2 = 6u^2 - 1/2
    return ShapeIntegrals(integral(mul(weight, h)), integral(mul(u, derivative(h))),
                          integral(mul(u, operator_P(h))))


@functools.cache
def _rotation_line(stiffness):
    """A = slope * (c - c0): slope = 12 (I1 + I2), c0 = (I1 + 5 I2 - I3) / (I1 + I2)."""
    i1, i2, i3 = _shape_integrals(stiffness)
    return float(12 * (i1 + i2)), (i1 + 5 * i2 - i3) / (i1 + i2)


def epsilon_threshold(stiffness: str) -> float:
    r"""Aspect ratio above which the rotation coefficient is not positive [thesis eq. 4.32].

    .. math:: A = 12 (I_1 + I_2)(c - c_0), \qquad c_0 = \frac{I_1 + 5 I_2 - I_3}{I_1 + I_2},
              \qquad \epsilon_0 = e^{-c_0/2},

    computed from the exact :math:`I_1, I_2, I_3`: :math:`c_0 = 7/2`,
    :math:`\epsilon_0 \approx 0.174` (``"uniform-material"``; thesis: 0.17) and
    :math:`c_0 = 369/110`, :math:`\epsilon_0 \approx 0.187` (``"constant"``; thesis: 0.19).

    Parameters
    ----------
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    float
        :math:`\epsilon_0`.
    """
    return float(np.exp(-float(_rotation_line(_require_stiffness(stiffness))[1]) / 2))


def rotation_coefficient(epsilon: ArrayLike, stiffness: str) -> np.ndarray | float:
    r"""Rotation coefficient :math:`A` [thesis eq. 4.32].

    .. math:: A = 12\,[(c-1) I_1 + (c-5) I_2 + I_3], \qquad c = \ln(1/\epsilon^2),

    i.e. :math:`3(c - 7/2)/80` (``"uniform-material"``) and :math:`11(c - 369/110)/420`
    (``"constant"``). Only :math:`A > 0`, :math:`\epsilon < \epsilon_0`, is the
    slender-body regime (see :func:`epsilon_threshold`).

    Parameters
    ----------
    epsilon : array_like
        Aspect ratio, :math:`0 < \epsilon < \epsilon_0`.
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    numpy.ndarray or float
        :math:`A > 0`, the shape of ``epsilon``.

    Raises
    ------
    ValueError
        If ``epsilon`` is outside :math:`(0, \epsilon_0)` (the message names it).
    """
    slope, c0 = _rotation_line(_require_stiffness(stiffness))
    why = (f"this is outside the slender-body regime where A > 0 (A = 0 at "
           f"c = ln(1/epsilon^2) = {float(c0):.6g})")
    eps_max = epsilon_threshold(stiffness)
    eps = require_in_range("epsilon", epsilon, 0.0, min(eps_max, EPSILON_RANGE[1]), why=why)
    A = slope * (-2.0 * np.log(eps) - float(c0))
    if np.any(A <= 0):   # epsilon within rounding of the threshold
        bad = float(np.ravel(np.broadcast_to(eps, A.shape)[A <= 0])[0])
        raise ValueError(f"epsilon = {bad!r} is outside the valid range (0, {eps_max:g}): {why}")
    return A[()]


def _coefficients(epsilon, stiffness):
    """(c, A) for validated epsilon."""
    A = rotation_coefficient(epsilon, stiffness)
    return -2.0 * np.log(np.asarray(epsilon, dtype=float)), A


def _drift_scale(beta, c, A, x):
    r""":math:`K x` with :math:`K = \beta(c-3)/A`, formed as :math:`\beta\,((c-3)/A\;x)`.

    Nothing overflows unless the product does (then it is +-inf, its exact rounding), and
    :math:`x = 0` gives 0 for every beta (no ``inf * 0``).
    """
    with np.errstate(over="ignore"):
        return beta * ((c - 3.0) / A * x)


def rotation_rate(theta: ArrayLike, beta: ArrayLike, epsilon: ArrayLike,
                  stiffness: str) -> np.ndarray | float:
    r"""Slow rotation rate of the weakly flexible filament [thesis eq. 4.38].

    .. math:: \theta_t = \frac{A}{2\beta}\sin 2\theta,

    evaluated as :math:`A\sin\theta\cos\theta/\beta` (no overflow of :math:`2\theta` or
    :math:`2\beta`).

    Parameters
    ----------
    theta : array_like
        Orientation (finite).
    beta : array_like
        Elasto-gravitation number, :math:`0 < \beta < \infty`.
    epsilon : array_like
        Aspect ratio, :math:`0 < \epsilon < \epsilon_0` (:func:`epsilon_threshold`).
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    numpy.ndarray or float
        :math:`\theta_t`, broadcast over the arguments.
    """
    theta = require_finite("theta", theta)
    beta = require_beta(beta)
    _, A = _coefficients(epsilon, stiffness)
    require_broadcastable(theta=theta, beta=beta, epsilon=A)
    with np.errstate(over="ignore"):          # +-inf only where the value overflows
        return (A * np.sin(theta) * np.cos(theta) / beta)[()]


def _kinematics(t, theta0, beta, epsilon, stiffness):
    """Validated inputs and the rotation exponents a = e^{min(kt,0)}, b = e^{-max(kt,0)}."""
    t = require_finite("t", t)
    theta0 = require_finite("theta0", theta0)
    beta = require_beta(beta)
    c, A = _coefficients(epsilon, stiffness)
    require_broadcastable(t=t, theta0=theta0, beta=beta, epsilon=A)
    with np.errstate(over="ignore"):   # kt = +-inf is handled exactly below
        kt = A * t / beta
    # tan(theta) = tan(theta0) e^{kt} [eq. 4.39]: direction (cos0 b, sin0 a) up to scale;
    # both exponentials are <= 1, so nothing overflows for huge |t|.
    a, b = np.exp(np.minimum(kt, 0.0)), np.exp(-np.maximum(kt, 0.0))
    a_minus_b = np.where(kt >= 0, -np.expm1(-np.abs(kt)), np.expm1(-np.abs(kt)))
    return c, A, beta, t, theta0, kt, a, b, a_minus_b


def orientation(t: ArrayLike, theta0: ArrayLike, beta: ArrayLike, epsilon: ArrayLike,
                stiffness: str) -> np.ndarray | float:
    r"""Orientation :math:`\theta(t)` [thesis eq. 4.39].

    .. math:: \tan\theta = \tan\theta_0\, e^{A t/\beta},

    evaluated as :math:`\operatorname{arctan2}(\sin\theta_0\, e^{\min(kt,0)},
    \cos\theta_0\, e^{-\max(kt,0)})` plus the multiple of :math:`2\pi` that makes
    :math:`\theta(0) = \theta_0` (:math:`k = A/\beta`): continuous, overflow-free, exact at
    the fixed points :math:`\theta_0 = n\pi/2`.

    Parameters
    ----------
    t : array_like
        Time (any finite real, also negative).
    theta0 : array_like
        Initial orientation (finite).
    beta : array_like
        Elasto-gravitation number, :math:`0 < \beta < \infty`.
    epsilon : array_like
        Aspect ratio, :math:`0 < \epsilon < \epsilon_0` (:func:`epsilon_threshold`).
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    numpy.ndarray or float
        :math:`\theta(t)`, broadcast over the arguments.
    """
    *_, theta0, _, a, b, _ = _kinematics(t, theta0, beta, epsilon, stiffness)
    s0, c0 = np.sin(theta0), np.cos(theta0)
    turns = np.rint((theta0 - np.arctan2(s0, c0)) / (2.0 * np.pi))
    return (2.0 * np.pi * turns + np.arctan2(s0 * a, np.where(s0 == 0, c0, c0 * b)))[()]


def velocities(t: ArrayLike, theta0: ArrayLike, beta: ArrayLike, epsilon: ArrayLike,
               stiffness: str) -> Velocity:
    r"""Midpoint velocity :math:`(U_x, V_y)` in the lab frame [thesis eq. 4.40-4.41].

    .. math:: U_x = \frac{(c-3)\,\tau}{1 + \tau^2} = \frac{c-3}{2}\sin 2\theta, \qquad
              V_y = -(c+1) - \frac{c-3}{1 + \tau^2}, \qquad
              \tau = \tan\theta = \tan\theta_0\, e^{At/\beta}.

    :math:`\tau` is formed as :math:`\tan\theta_0\, e^{r}\, 2^n` (``ldexp``), and the
    fractions use :math:`w = \min(|\tau|, 1/|\tau|)`, so :math:`U_x` keeps full relative
    accuracy however small it gets, and nothing overflows for huge :math:`|t|`.

    Parameters
    ----------
    t, theta0, beta, epsilon, stiffness
        As in :func:`orientation`.

    Returns
    -------
    Velocity
        ``(x, y)`` = :math:`(U_x, V_y)`, broadcast over the arguments.
    """
    c, _, _, _, theta0, kt, _, _, _ = _kinematics(t, theta0, beta, epsilon, stiffness)
    # Beyond |kt| = 2200 every tan(theta0) != 0 gives tau = 0 or inf: clip before splitting.
    kt = np.clip(kt, -2200.0, 2200.0)
    n = np.rint(kt / np.log(2.0))
    with np.errstate(over="ignore"):       # tau = inf is handled exactly by w = 0
        tau = np.ldexp(np.tan(theta0) * np.exp(kt - n * np.log(2.0)), n.astype(int))
    big = np.abs(tau) > 1
    w = np.where(big, 1.0 / np.where(big, np.abs(tau), 1.0), np.abs(tau))   # w <= 1
    ux = (c - 3.0) * np.sign(tau) * w / (1.0 + w**2)
    cos2 = np.where(big, w**2, 1.0) / (1.0 + w**2)
    return Velocity(ux[()], (-(c + 1.0) - (c - 3.0) * cos2)[()])


#: Below this |k t| :func:`trajectory` uses the Taylor series of (theta - theta0)/(k t) and
#: of L/z (their next terms are below 1e-15 relative); it also covers k t underflowing to 0.
_KT_SERIES = 1e-5


def trajectory(t: ArrayLike, theta0: ArrayLike, beta: ArrayLike, epsilon: ArrayLike,
               stiffness: str) -> Position:
    r"""Midpoint path :math:`(X(t), Y(t))` from the origin [thesis eq. 4.42-4.43].

    .. math:: X = \frac{\beta(c-3)}{A}(\theta(t) - \theta_0), \qquad
              Y = -(c+1)t - \frac{\beta(c-3)}{2A}\ln\frac{(1+\tan^2\theta_0)e^{2kt}}
              {1+\tan^2\theta_0 e^{2kt}},

    :math:`k = A/\beta`. With :math:`z = -2kt` the logarithm is
    :math:`L = -\ln(1 + \cos^2\theta_0(e^{z} - 1))`, and since
    :math:`\frac{\beta(c-3)}{2A}z = -(c-3)t`,

    .. math:: Y = -t\left(c + 1 - (c - 3)\lambda\right), \qquad
              \lambda = \frac{L}{z} \in [-1, 0],

    a factor between :math:`c + 1` and :math:`2(c-1)`: no cancellation, and no overflow
    even where :math:`kt` or :math:`\beta(c-3)/A` does. :math:`\lambda` is evaluated from
    :math:`L` with ``log1p``/``expm1`` where that is accurate and
    :math:`L = -\operatorname{logaddexp}(\ln\cos^2\theta_0 + z, \ln\sin^2\theta_0)`
    elsewhere; for :math:`z > 1` as :math:`\lambda = -1 - \ln(\cos^2\theta_0 +
    \sin^2\theta_0 e^{-z})/z` (:math:`\lambda = -1` at :math:`z = \infty`); for
    :math:`|z| \le 2\cdot10^{-5}` by its series
    :math:`-\cos^2\theta_0[1 + \sin^2\theta_0\, z/2 + \sin^2\theta_0(1 - 2\cos^2\theta_0)z^2/6]`.
    Likewise :math:`X = (c-3)\,t\,\mu` with :math:`\mu = (\theta - \theta_0)/(kt)` for
    :math:`|kt| \le 1` (series :math:`\tfrac12\sin 2\theta_0[1 + \cos 2\theta_0\,kt/2 +
    \cos 4\theta_0\,(kt)^2/6]` for :math:`|kt| \le 10^{-5}`, so an underflowing
    :math:`kt` loses nothing), and :math:`X = \frac{\beta(c-3)}{A}(\theta - \theta_0)`
    beyond, where :math:`\theta - \theta_0 = \operatorname{arctan2}(\sin\theta_0\cos\theta_0
    (a-b), \cos^2\theta_0 b + \sin^2\theta_0 a)`, :math:`a = e^{\min(kt, 0)}`,
    :math:`b = e^{-\max(kt, 0)}`. The results are +-inf only where the exact value exceeds
    the float range.

    Parameters
    ----------
    t, theta0, beta, epsilon, stiffness
        As in :func:`orientation`.

    Returns
    -------
    Position
        ``(X, Y)``, broadcast over the arguments.
    """
    c, A, beta_a, time, theta0_a, kt, a, b, a_minus_b = _kinematics(t, theta0, beta, epsilon,
                                                                     stiffness)
    s0, c0 = np.sin(theta0_a), np.cos(theta0_a)
    # X = (c - 3) t mu, mu = (theta - theta0) / (k t), for |k t| <= 1; K (theta - theta0) beyond
    dtheta = np.arctan2(s0 * c0 * a_minus_b, c0**2 * b + s0**2 * a)
    tiny, moderate = np.abs(kt) <= _KT_SERIES, np.abs(kt) <= 1.0
    kts = np.where(tiny, kt, 0.0)
    mu = np.where(tiny, s0 * c0 * (1.0 + np.cos(2 * theta0_a) * kts / 2
                                   + np.cos(4 * theta0_a) * kts**2 / 6),
                  dtheta / np.where(moderate & ~tiny, kt, 1.0))
    with np.errstate(over="ignore"):       # +-inf only where the exact value overflows
        X = np.where(moderate, (c - 3.0) * time * mu, _drift_scale(beta_a, c, A, dtheta))
        z = -2.0 * kt
    # lambda = L / z in [-1, 0]
    with np.errstate(divide="ignore"):     # log(0) = -inf at theta0 = 0 is intended
        lc2, ls2 = 2.0 * np.log(np.abs(c0)), 2.0 * np.log(np.abs(s0))
    series, past = np.abs(z) <= 2.0 * _KT_SERIES, z > 1.0
    zs = np.where(series, z, 0.0)
    lam_series = -c0**2 * (1.0 + s0**2 * zs / 2 + s0**2 * (1.0 - 2.0 * c0**2) * zs**2 / 6)
    zm = np.where(series | past, -1.0, z)  # z in [-inf, 1], |z| > 2e-5 here
    q = c0**2 * np.expm1(zm)
    direct = q >= -0.5                     # 1 + q not small: log1p is accurate
    L = np.where(direct, -np.log1p(np.where(direct, q, 0.0)), -np.logaddexp(lc2 + zm, ls2))
    lam_mid = np.where(s0 == 0, -1.0, L / np.where(s0 == 0, -1.0, zm))   # L = -z if sin = 0
    zp = np.where(past, z, 2.0)            # z in (1, inf]
    lam_past = -1.0 - np.logaddexp(lc2, ls2 - zp) / zp
    lam = np.where(series, lam_series, np.where(past, lam_past, lam_mid))
    with np.errstate(over="ignore"):       # |t| near the float maximum: +-inf is exact
        Y = -time * ((c + 1.0) - (c - 3.0) * lam)
    return Position(X[()], Y[()])


def trajectory_depth(X: ArrayLike, theta0: ArrayLike, beta: ArrayLike, epsilon: ArrayLike,
                     stiffness: str) -> np.ndarray | float:
    r"""Depth :math:`Y` on the path through :math:`(X, Y)` [thesis eq. 4.44].

    .. math:: \tan^\alpha\theta_0 \sin\theta_0\, e^{-AY/(\beta(c-3))}
              = \tan^\alpha\varphi\,\sin\varphi, \qquad
              \varphi = \frac{A X}{\beta(c-3)} + \theta_0, \quad \alpha = \frac{c+1}{c-3},

    solved as :math:`Y = -\frac{\beta(c-3)}{A}[\alpha\ln(\tan\varphi/\tan\theta_0) +
    \ln(\sin\varphi/\sin\theta_0)]`.

    Parameters
    ----------
    X : array_like
        Horizontal position, strictly between :math:`-\beta(c-3)\theta_0/A` (the start at
        :math:`t \to -\infty`) and :func:`terminal_drift`.
    theta0 : array_like
        Initial orientation, :math:`0 < |\theta_0| < \pi/2` (otherwise the path is the
        vertical line X = 0).
    beta, epsilon, stiffness
        As in :func:`orientation`.

    Returns
    -------
    numpy.ndarray or float
        :math:`Y(X)`, broadcast over the arguments.
    """
    X = require_finite("X", X)
    theta0 = require_in_range("theta0", theta0, -np.pi / 2, np.pi / 2)
    if np.any(theta0 == 0):
        raise ValueError("theta0 = 0.0 is outside the valid range 0 < |theta0| < pi/2: "
                         "the path of a vertical filament is the line X = 0")
    beta = require_beta(beta)
    c, A = _coefficients(epsilon, stiffness)
    require_broadcastable(X=X, theta0=theta0, beta=beta, epsilon=A)
    with np.errstate(over="ignore"):       # an infinite delta fails the range check
        delta = X / beta * (A / (c - 3.0))     # X / K, K = beta (c-3) / A
    phi = theta0 + delta
    ok = (phi * np.sign(theta0) > 0) & (phi * np.sign(theta0) < np.pi / 2)
    if not np.all(ok):
        Xb, bb, cb, Ab, tb = np.broadcast_arrays(X, beta, c, A, theta0)
        i = np.flatnonzero(~np.broadcast_to(ok, Xb.shape))[0]
        ends = [-tb.flat[i], np.sign(tb.flat[i]) * np.pi / 2 - tb.flat[i]]
        lo, hi = sorted(float(_drift_scale(bb.flat[i], cb.flat[i], Ab.flat[i], e))
                        for e in ends)
        raise ValueError(f"X = {float(Xb.flat[i])!r} is outside the valid range "
                         f"({lo:g}, {hi:g}) of the path for this theta0, beta, epsilon")
    # Near X = 0 both ratios are close to 1: use log1p of their exact excess; elsewhere the
    # difference of logarithms (no overflow of the ratio for tiny theta0).
    with np.errstate(over="ignore", divide="ignore"):   # a huge excess: the second form
        r_tan = np.sin(delta) / (np.cos(phi) * np.sin(theta0))
        r_sin = np.sin(delta) / np.tan(theta0) - 2.0 * np.sin(0.5 * delta) ** 2
    small_t, small_s = np.abs(r_tan) <= 0.5, np.abs(r_sin) <= 0.5
    log_tan = np.where(small_t, np.log1p(np.where(small_t, r_tan, 0.0)),
                       np.log(np.abs(np.tan(phi))) - np.log(np.abs(np.tan(theta0))))
    log_sin = np.where(small_s, np.log1p(np.where(small_s, r_sin, 0.0)),
                       np.log(np.abs(np.sin(phi))) - np.log(np.abs(np.sin(theta0))))
    return (-_drift_scale(beta, c, A, (c + 1.0) / (c - 3.0) * log_tan + log_sin))[()]


def terminal_drift(beta: ArrayLike, theta0: ArrayLike, epsilon: ArrayLike,
                   stiffness: str) -> np.ndarray | float:
    r"""Total horizontal drift :math:`X(\infty)` [thesis eq. 4.45].

    .. math:: X(\infty) = \int_0^\infty U_x\,dt = \frac{\beta(c-3)}{A}
              \left(\operatorname{sign}(\theta_0)\frac{\pi}{2} - \theta_0\right),
              \qquad \theta_0 \in [-\pi/2, \pi/2],

    zero for :math:`\theta_0 = 0` exactly (an unstable equilibrium), odd in :math:`\theta_0`.

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, :math:`0 < \beta < \infty`.
    theta0 : array_like
        Initial orientation in :math:`[-\pi/2, \pi/2]`.
    epsilon, stiffness
        As in :func:`orientation`.

    Returns
    -------
    numpy.ndarray or float
        :math:`X(\infty)`, broadcast over the arguments.
    """
    beta = require_beta(beta)
    theta0 = require_in_range("theta0", theta0, -np.pi / 2, np.pi / 2,
                              low_open=False, high_open=False)
    c, A = _coefficients(epsilon, stiffness)
    require_broadcastable(beta=beta, theta0=theta0, epsilon=A)
    return _drift_scale(beta, c, A, np.sign(theta0) * (np.pi / 2) - theta0)[()]


def cloud_drift_mean(beta: ArrayLike, epsilon: ArrayLike, stiffness: str) -> np.ndarray | float:
    r"""Mean drift of a cloud with orientation density :math:`\sin\theta_0` on
    :math:`[0, \pi/2]` [thesis 4.3.2, after eq. 4.45].

    .. math:: \langle X(\infty)\rangle = \frac{(\pi - 2)\beta(c-3)}{2A} .

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, :math:`0 < \beta < \infty`.
    epsilon : array_like
        Aspect ratio, :math:`0 < \epsilon < \epsilon_0` (:func:`epsilon_threshold`).
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    numpy.ndarray or float
        The mean drift, broadcast over the arguments.
    """
    beta = require_beta(beta)
    c, A = _coefficients(epsilon, stiffness)
    require_broadcastable(beta=beta, epsilon=A)
    return _drift_scale(beta, c, A, (np.pi - 2.0) / 2.0)[()]


def cloud_drift_variance(beta: ArrayLike, epsilon: ArrayLike,
                         stiffness: str) -> np.ndarray | float:
    r"""Variance of the cloud drift, density :math:`\sin\theta_0` [thesis 4.3.2, after eq. 4.45].

    .. math:: \operatorname{Var} X(\infty) = \frac{(\pi - 3)\beta^2(c-3)^2}{A^2} .

    Parameters
    ----------
    beta, epsilon, stiffness
        As in :func:`cloud_drift_mean`.

    Returns
    -------
    numpy.ndarray or float
        The variance (+inf where it exceeds the float range), broadcast over the arguments.
    """
    beta = require_beta(beta)
    c, A = _coefficients(epsilon, stiffness)
    require_broadcastable(beta=beta, epsilon=A)
    with np.errstate(over="ignore"):      # (sqrt(pi - 3) K)^2: inf only if the value is
        return (_drift_scale(beta, c, A, np.sqrt(np.pi - 3.0)) ** 2)[()]


def leading_order_velocity(theta: ArrayLike, epsilon: ArrayLike) -> Velocity:
    r"""Leading-order sedimentation velocity :math:`(U_x, U_y)` [thesis eq. 4.22].

    .. math:: \boldsymbol U^{(0)} = 2(c-1)\cos\theta\,\hat{\boldsymbol t}
              - (c+1)\sin\theta\,\hat{\boldsymbol n},

    i.e. :math:`U_x = (c-3)\sin\theta\cos\theta`,
    :math:`U_y = -2(c-1)\cos^2\theta - (c+1)\sin^2\theta` (no cancellation).

    Parameters
    ----------
    theta : array_like
        Orientation (finite).
    epsilon : array_like
        Aspect ratio in (0, 0.5).

    Returns
    -------
    Velocity
        ``(x, y)`` = :math:`(U_x, U_y)`, broadcast over the arguments.
    """
    theta = require_finite("theta", theta)
    c = log_slenderness(epsilon)
    require_broadcastable(theta=theta, epsilon=c)
    st, ct = np.sin(theta), np.cos(theta)
    return Velocity(((c - 3.0) * st * ct)[()], (-2.0 * (c - 1.0) * ct**2 - (c + 1.0) * st**2)[()])


def leading_order_tension(s: ArrayLike, theta: ArrayLike) -> np.ndarray | float:
    r"""Leading-order tension [thesis eq. 4.25].

    .. math:: T^{(0)}(s) = s (1 - 2s)(1 - s) \cos\theta .

    Parameters
    ----------
    s : array_like
        Arc length in [0, 1].
    theta : array_like
        Orientation (finite).

    Returns
    -------
    numpy.ndarray or float
        :math:`T^{(0)}`, broadcast over the arguments.
    """
    s = require_in_range("s", s, 0.0, 1.0, low_open=False, high_open=False)
    theta = require_finite("theta", theta)
    require_broadcastable(s=s, theta=theta)
    return (s * (1.0 - 2.0 * s) * (1.0 - s) * np.cos(theta))[()]
