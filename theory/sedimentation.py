r"""Sedimentation of a weakly flexible filament [thesis sections 4.3 and 4.4].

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
(weak flexibility, :math:`0 < \beta < \infty`). ``stiffness`` selects :math:`B(s)`:
``"uniform-material"`` (:math:`16 s^2(1-s)^2`) or ``"constant"`` (:math:`B = 1`, the thesis's
simulations); it is required, so that comparisons with simulations state their choice.

The shape :math:`h` and the integrals :math:`I_1, I_2, I_3` are computed exactly from their
definitions with the exact rational polynomial arithmetic of :mod:`theory.exact_polynomials`
in :math:`u = s - 1/2` (the operator :math:`P` of eq. 4.10 commutes with translations of
arc length).
"""

from __future__ import annotations

import functools
from fractions import Fraction

import numpy as np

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
    require_choice,
    require_finite,
    require_in_range,
    require_positive,
)

__all__ = [
    "leading_order_velocity", "leading_order_tension", "shape", "deflection",
    "shape_integrals", "epsilon_threshold", "rotation_coefficient", "rotation_rate",
    "terminal_max_deflection", "orientation", "velocities", "trajectory", "trajectory_depth",
    "terminal_drift",
    "cloud_drift_mean", "cloud_drift_variance", "base_state_speed", "base_state_tension",
    "tension_coupling", "bending_coupling", "tension_coupling_printed",
    "bending_coupling_printed", "evolution_matrix", "growth_rate", "critical_wavenumber",
    "most_unstable_wavenumber", "critical_beta", "max_growth_wavenumber",
]

# Former private names of the polynomial helpers, kept for existing callers (tests).
_operator_P, _evaluate = operator_P, evaluate


# B(s) in powers of u, matching theory.parameters.StiffnessProfile for the spheroid.
_STIFFNESS_POLY = {"uniform-material": (Fraction(1), Fraction(0), Fraction(-8), Fraction(0),
                                        Fraction(16)),      # 16 (1/4 - u^2)^2
                   "constant": (Fraction(1),)}


def _require_stiffness(stiffness):
    return require_choice("stiffness", stiffness, STIFFNESS_PROFILES)


@functools.cache
def _shape_poly(stiffness):
    quarter_minus_u2 = (Fraction(1, 4), Fraction(0), Fraction(-1))
    rhs = mul(mul(quarter_minus_u2, quarter_minus_u2), (HALF,))   # s^2 (1-s)^2 / 2
    h_ss = divide_exact(rhs, _STIFFNESS_POLY[stiffness])
    return antiderivative(antiderivative(h_ss))                    # h = h_s = 0 at u = 0


def shape(s, stiffness):
    r"""Scaled leading-order deflection :math:`h(s)` [thesis eq. 4.27-4.29, 4.37].

    .. math:: B(s)\, h_{ss} = \tfrac12 s^2 (1-s)^2, \qquad h(1/2) = h_s(1/2) = 0,

    giving :math:`h = (s-1/2)^2/64` for ``"uniform-material"`` [eq. 4.29] and
    :math:`h = \frac{1}{64}[u^2 - \frac43 u^4 + \frac{16}{15} u^6]`, :math:`u = s - 1/2`,
    for ``"constant"`` [eq. 4.37].
    """
    s = require_in_range("s", s, 0.0, 1.0, low_open=False, high_open=False)
    return evaluate(_shape_poly(_require_stiffness(stiffness)), s - 0.5)[()]


def deflection(s, theta, beta, stiffness):
    r"""Leading-order normal deflection [thesis eq. 4.16, 4.26].

    .. math:: \hat{\boldsymbol n}\cdot\boldsymbol d(s) = \beta^{-1} h(s) \sin\theta .
    """
    theta = require_finite("theta", theta)
    beta = _require_beta(beta)
    return (shape(s, stiffness) * np.sin(theta) / beta)[()]


def terminal_max_deflection(beta, stiffness, length_preserving=False):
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
    """
    beta = _require_beta(beta)
    h0 = float(_shape_end(_require_stiffness(stiffness)))
    require_choice("length_preserving", length_preserving, (False, True))
    if length_preserving:
        return (h0 / _scaled_length(beta, stiffness))[()]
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


def shape_integrals(stiffness):
    r"""Exact shape integrals :math:`(I_1, I_2, I_3)` as Fractions [thesis eq. 4.33-4.35].

    .. math:: I_1 = \int_0^1 (1 - 6s + 6s^2) h\,ds, \quad
              I_2 = \int_0^1 (s - \tfrac12) h_s\,ds, \quad
              I_3 = \int_0^1 (s - \tfrac12) P[h]\,ds,

    with :math:`P[g](s) = \int_0^1 (\Delta g(s,s') - g_s(s'))/|s'-s|\,ds'` and
    :math:`\Delta g = (g(s) - g(s'))/(s - s')` [thesis eq. 4.10-4.11].
    """
    return _shape_integrals(_require_stiffness(stiffness))


@functools.cache
def _shape_integrals(stiffness):
    h = _shape_poly(stiffness)
    u = (Fraction(0), Fraction(1))
    weight = (-HALF, Fraction(0), Fraction(6))            # 1 - 6s + 6s^2 = 6u^2 - 1/2
    return (integral(mul(weight, h)), integral(mul(u, derivative(h))),
            integral(mul(u, operator_P(h))))


@functools.cache
def _rotation_line(stiffness):
    """A = slope * (c - c0): slope = 12 (I1 + I2), c0 = (I1 + 5 I2 - I3) / (I1 + I2)."""
    i1, i2, i3 = _shape_integrals(stiffness)
    return float(12 * (i1 + i2)), (i1 + 5 * i2 - i3) / (i1 + i2)


def epsilon_threshold(stiffness):
    r"""Aspect ratio above which the rotation coefficient is not positive [thesis eq. 4.32].

    .. math:: A = 12 (I_1 + I_2)(c - c_0), \qquad c_0 = \frac{I_1 + 5 I_2 - I_3}{I_1 + I_2},
              \qquad \epsilon_0 = e^{-c_0/2},

    computed from the exact :math:`I_1, I_2, I_3`: :math:`c_0 = 7/2`,
    :math:`\epsilon_0 \approx 0.174` (``"uniform-material"``; thesis: 0.17) and
    :math:`c_0 = 369/110`, :math:`\epsilon_0 \approx 0.187` (``"constant"``; thesis: 0.19).
    """
    return float(np.exp(-float(_rotation_line(_require_stiffness(stiffness))[1]) / 2))


def rotation_coefficient(epsilon, stiffness):
    r"""Rotation coefficient :math:`A` [thesis eq. 4.32].

    .. math:: A = 12\,[(c-1) I_1 + (c-5) I_2 + I_3], \qquad c = \ln(1/\epsilon^2),

    i.e. :math:`3(c - 7/2)/80` (``"uniform-material"``) and :math:`11(c - 369/110)/420`
    (``"constant"``). Only :math:`A > 0`, :math:`\epsilon < \epsilon_0`, is the
    slender-body regime (see :func:`epsilon_threshold`); other epsilon raise ValueError.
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


def _require_beta(beta):
    if np.any(np.isposinf(np.asarray(beta, dtype=float))):
        raise ValueError("beta = inf is not allowed: the valid range is (0, inf), finite; "
                         "the rigid limit has no reorientation")
    return require_positive("beta", beta)


def rotation_rate(theta, beta, epsilon, stiffness):
    r"""Slow rotation rate of the weakly flexible filament [thesis eq. 4.38].

    .. math:: \theta_t = \frac{A}{2\beta}\sin 2\theta .
    """
    theta = require_finite("theta", theta)
    beta = _require_beta(beta)
    _, A = _coefficients(epsilon, stiffness)
    return (A / (2.0 * beta) * np.sin(2.0 * theta))[()]


def _kinematics(t, theta0, beta, epsilon, stiffness):
    """Validated inputs and the rotation exponents a = e^{min(kt,0)}, b = e^{-max(kt,0)}."""
    t = require_finite("t", t)
    theta0 = require_finite("theta0", theta0)
    beta = _require_beta(beta)
    c, A = _coefficients(epsilon, stiffness)
    with np.errstate(over="ignore"):   # kt = +-inf is handled exactly below
        kt = A / beta * t
    # tan(theta) = tan(theta0) e^{kt} [eq. 4.39]: direction (cos0 b, sin0 a) up to scale;
    # both exponentials are <= 1, so nothing overflows for huge |t|.
    a, b = np.exp(np.minimum(kt, 0.0)), np.exp(-np.maximum(kt, 0.0))
    a_minus_b = np.where(kt >= 0, -np.expm1(-np.abs(kt)), np.expm1(-np.abs(kt)))
    return c, A, beta, theta0, kt, a, b, a_minus_b


def orientation(t, theta0, beta, epsilon, stiffness):
    r"""Orientation :math:`\theta(t)` [thesis eq. 4.39].

    .. math:: \tan\theta = \tan\theta_0\, e^{A t/\beta},

    evaluated as :math:`\operatorname{arctan2}(\sin\theta_0\, e^{\min(kt,0)},
    \cos\theta_0\, e^{-\max(kt,0)})` plus the multiple of :math:`2\pi` that makes
    :math:`\theta(0) = \theta_0` (:math:`k = A/\beta`): continuous, overflow-free, exact at
    the fixed points :math:`\theta_0 = n\pi/2`. Any real ``t`` and ``theta0``.
    """
    _, _, _, theta0, _, a, b, _ = _kinematics(t, theta0, beta, epsilon, stiffness)
    s0, c0 = np.sin(theta0), np.cos(theta0)
    turns = np.rint((theta0 - np.arctan2(s0, c0)) / (2.0 * np.pi))
    return (2.0 * np.pi * turns + np.arctan2(s0 * a, np.where(s0 == 0, c0, c0 * b)))[()]


def velocities(t, theta0, beta, epsilon, stiffness):
    r"""Midpoint velocity :math:`(U_x, V_y)` in the lab frame [thesis eq. 4.40-4.41].

    .. math:: U_x = \frac{(c-3)\,\tau}{1 + \tau^2} = \frac{c-3}{2}\sin 2\theta, \qquad
              V_y = -(c+1) - \frac{c-3}{1 + \tau^2}, \qquad
              \tau = \tan\theta = \tan\theta_0\, e^{At/\beta}.

    :math:`\tau` is formed as :math:`\tan\theta_0\, e^{r}\, 2^n` (``ldexp``), and the
    fractions use :math:`w = \min(|\tau|, 1/|\tau|)`, so :math:`U_x` keeps full relative
    accuracy however small it gets, and nothing overflows for huge :math:`|t|`.
    """
    c, A, beta, theta0, kt, _, _, _ = _kinematics(t, theta0, beta, epsilon, stiffness)
    # Beyond |kt| = 2200 every tan(theta0) != 0 gives tau = 0 or inf: clip before splitting.
    kt = np.clip(kt, -2200.0, 2200.0)
    n = np.rint(kt / np.log(2.0))
    with np.errstate(over="ignore"):       # tau = inf is handled exactly by w = 0
        tau = np.ldexp(np.tan(theta0) * np.exp(kt - n * np.log(2.0)), n.astype(int))
    big = np.abs(tau) > 1
    w = np.where(big, 1.0 / np.where(big, np.abs(tau), 1.0), np.abs(tau))   # w <= 1
    ux = (c - 3.0) * np.sign(tau) * w / (1.0 + w**2)
    cos2 = np.where(big, w**2, 1.0) / (1.0 + w**2)
    return ux[()], (-(c + 1.0) - (c - 3.0) * cos2)[()]


def trajectory(t, theta0, beta, epsilon, stiffness):
    r"""Midpoint path :math:`(X(t), Y(t))` from the origin [thesis eq. 4.42-4.43].

    .. math:: X = \frac{\beta(c-3)}{A}(\theta(t) - \theta_0), \qquad
              Y = -(c+1)t - \frac{\beta(c-3)}{2A}\ln\frac{(1+\tan^2\theta_0)e^{2kt}}
              {1+\tan^2\theta_0 e^{2kt}},

    :math:`k = A/\beta`. The logarithm equals :math:`-\ln(1 + \cos^2\theta_0 (e^{-2kt}-1))`,
    evaluated with ``log1p``/``expm1`` where that is accurate and as
    :math:`-\operatorname{logaddexp}(\ln\cos^2\theta_0 - 2kt, \ln\sin^2\theta_0)` elsewhere,
    so it neither overflows nor cancels; :math:`\theta - \theta_0` is evaluated as
    :math:`\operatorname{arctan2}(\sin\theta_0\cos\theta_0(a-b), \cos^2\theta_0 b +
    \sin^2\theta_0 a)`.
    """
    c, A, beta, theta0, kt, a, b, a_minus_b = _kinematics(t, theta0, beta, epsilon, stiffness)
    s0, c0 = np.sin(theta0), np.cos(theta0)
    K = beta * (c - 3.0) / A
    X = K * np.arctan2(s0 * c0 * a_minus_b, c0**2 * b + s0**2 * a)
    with np.errstate(over="ignore"):
        z = -2.0 * kt
    q = c0**2 * np.expm1(np.minimum(z, 700.0))
    direct = (q >= -0.5) & (z < 700.0)     # 1 + q not small: log1p is accurate
    with np.errstate(divide="ignore"):     # log(0) = -inf at theta0 = 0 is intended
        lc2, ls2 = 2.0 * np.log(np.abs(c0)), 2.0 * np.log(np.abs(s0))
    L = np.where(direct, -np.log1p(np.where(direct, q, 0.0)), -np.logaddexp(lc2 + z, ls2))
    Y = -(c + 1.0) * np.asarray(t, dtype=float) - 0.5 * K * L
    return X[()], Y[()]


def trajectory_depth(X, theta0, beta, epsilon, stiffness):
    r"""Depth :math:`Y` on the path through :math:`(X, Y)` [thesis eq. 4.44].

    .. math:: \tan^\alpha\theta_0 \sin\theta_0\, e^{-AY/(\beta(c-3))}
              = \tan^\alpha\varphi\,\sin\varphi, \qquad
              \varphi = \frac{A X}{\beta(c-3)} + \theta_0, \quad \alpha = \frac{c+1}{c-3},

    solved as :math:`Y = -\frac{\beta(c-3)}{A}[\alpha\ln(\tan\varphi/\tan\theta_0) +
    \ln(\sin\varphi/\sin\theta_0)]`. Needs :math:`0 < |\theta_0| < \pi/2` (otherwise the
    path is the vertical line X = 0) and :math:`\varphi` strictly between 0 and
    :math:`\operatorname{sign}(\theta_0)\pi/2`, i.e. X short of :func:`terminal_drift`.
    """
    X = require_finite("X", X)
    theta0 = require_in_range("theta0", theta0, -np.pi / 2, np.pi / 2)
    if np.any(theta0 == 0):
        raise ValueError("theta0 = 0.0 is outside the valid range 0 < |theta0| < pi/2: "
                         "the path of a vertical filament is the line X = 0")
    beta = _require_beta(beta)
    c, A = _coefficients(epsilon, stiffness)
    K = beta * (c - 3.0) / A
    delta = X / K
    phi = theta0 + delta
    ok = (phi * np.sign(theta0) > 0) & (phi * np.sign(theta0) < np.pi / 2)
    if not np.all(ok):
        Xb, Kb, tb = np.broadcast_arrays(X, K, theta0)
        i = np.flatnonzero(~np.broadcast_to(ok, Xb.shape))[0]
        lo, hi = sorted((-Kb.flat[i] * tb.flat[i], Kb.flat[i] * (np.sign(tb.flat[i]) * np.pi / 2
                                                                 - tb.flat[i])))
        raise ValueError(f"X = {float(Xb.flat[i])!r} is outside the valid range "
                         f"({lo:g}, {hi:g}) of the path for this theta0, beta, epsilon")
    # Near X = 0 both ratios are close to 1: use log1p of their exact excess.
    r_tan = np.sin(delta) / (np.cos(phi) * np.sin(theta0))
    r_sin = np.sin(delta) / np.tan(theta0) - 2.0 * np.sin(0.5 * delta) ** 2
    small_t, small_s = np.abs(r_tan) <= 0.5, np.abs(r_sin) <= 0.5
    log_tan = np.where(small_t, np.log1p(np.where(small_t, r_tan, 0.0)),
                       np.log(np.tan(phi) / np.tan(theta0)))
    log_sin = np.where(small_s, np.log1p(np.where(small_s, r_sin, 0.0)),
                       np.log(np.sin(phi) / np.sin(theta0)))
    return (-K * ((c + 1.0) / (c - 3.0) * log_tan + log_sin))[()]


def terminal_drift(beta, theta0, epsilon, stiffness):
    r"""Total horizontal drift :math:`X(\infty)` [thesis eq. 4.45].

    .. math:: X(\infty) = \int_0^\infty U_x\,dt = \frac{\beta(c-3)}{A}
              \left(\operatorname{sign}(\theta_0)\frac{\pi}{2} - \theta_0\right),
              \qquad \theta_0 \in [-\pi/2, \pi/2],

    zero for :math:`\theta_0 = 0` exactly (an unstable equilibrium), odd in :math:`\theta_0`.
    """
    beta = _require_beta(beta)
    theta0 = require_in_range("theta0", theta0, -np.pi / 2, np.pi / 2,
                              low_open=False, high_open=False)
    c, A = _coefficients(epsilon, stiffness)
    return (beta * (c - 3.0) / A * (np.sign(theta0) * (np.pi / 2) - theta0))[()]


def cloud_drift_mean(beta, epsilon, stiffness):
    r"""Mean drift of a cloud with orientation density :math:`\sin\theta_0` on
    :math:`[0, \pi/2]` [thesis 4.3.2, after eq. 4.45].

    .. math:: \langle X(\infty)\rangle = \frac{(\pi - 2)\beta(c-3)}{2A} .
    """
    beta = _require_beta(beta)
    c, A = _coefficients(epsilon, stiffness)
    return ((np.pi - 2.0) * beta * (c - 3.0) / (2.0 * A))[()]


def cloud_drift_variance(beta, epsilon, stiffness):
    r"""Variance of the cloud drift, density :math:`\sin\theta_0` [thesis 4.3.2, after eq. 4.45].

    .. math:: \operatorname{Var} X(\infty) = \frac{(\pi - 3)\beta^2(c-3)^2}{A^2} .
    """
    beta = _require_beta(beta)
    c, A = _coefficients(epsilon, stiffness)
    return ((np.pi - 3.0) * (beta * (c - 3.0) / A) ** 2)[()]


def leading_order_velocity(theta, epsilon):
    r"""Leading-order sedimentation velocity :math:`(U_x, U_y)` [thesis eq. 4.22].

    .. math:: \boldsymbol U^{(0)} = 2(c-1)\cos\theta\,\hat{\boldsymbol t}
              - (c+1)\sin\theta\,\hat{\boldsymbol n},

    i.e. :math:`U_x = (c-3)\sin\theta\cos\theta`,
    :math:`U_y = -2(c-1)\cos^2\theta - (c+1)\sin^2\theta` (no cancellation).
    """
    theta = require_finite("theta", theta)
    c = log_slenderness(epsilon)
    st, ct = np.sin(theta), np.cos(theta)
    return ((c - 3.0) * st * ct)[()], (-2.0 * (c - 1.0) * ct**2 - (c + 1.0) * st**2)[()]


def leading_order_tension(s, theta):
    r"""Leading-order tension [thesis eq. 4.25]: :math:`T^{(0)} = s(1-2s)(1-s)\cos\theta`.

    .. math:: T^{(0)}(s) = s (1 - 2s)(1 - s) \cos\theta .
    """
    s = require_in_range("s", s, 0.0, 1.0, low_open=False, high_open=False)
    theta = require_finite("theta", theta)
    return (s * (1.0 - 2.0 * s) * (1.0 - s) * np.cos(theta))[()]


def base_state_speed(epsilon):
    r"""Settling speed of the straight vertical filament [thesis eq. 4.47].

    .. math:: U = 2(c - 1) \quad (\text{along } -\hat{\boldsymbol y}).
    """
    return (2.0 * (log_slenderness(epsilon) - 1.0))[()]


def base_state_tension(s):
    r"""Base-state tension of the vertical filament, s = 0 trailing [thesis eq. 4.49].

    .. math:: T_0(s) = s (1 - s)(1 - 2s),

    tensile on the trailing half, compressive on the leading half.
    """
    s = require_in_range("s", s, 0.0, 1.0, low_open=False, high_open=False)
    return (s * (1.0 - s) * (1.0 - 2.0 * s))[()]


# ----------------------------------------------------------------------------------------
# Buckling of a sedimenting filament [thesis 4.4.1]
# ----------------------------------------------------------------------------------------
r"""Fourier linear stability of the straight sedimenting filament [thesis 4.4.1, appendix D].

The perturbation :math:`u(s, t)` of the base state (:math:`T_0 = s(1-s)(1-2s)`, eq. 4.49)
obeys [thesis eq. 4.53]

.. math:: u_t = (c+1)[(T_0 u_s)_s - \beta (B u_{ss})_{ss}] + (c-3) u_s
          + S[(T_0 u_s)_s - \beta (B u_{ss})_{ss} + u_s] + P[u] .

On a half interval ``half = "trailing"`` (:math:`s \in (0, 1/2)`, :math:`T_0 > 0`) or
``"leading"`` (:math:`(1/2, 1)`, :math:`T_0 < 0`) with basis :math:`e^{4\pi i k s}` and
:math:`\hat u_k = 2\int_{half} u\, e^{-4\pi i k s}\,ds` [eq. 4.56-4.57], the coupling
matrices are the coefficients of :math:`e^{4\pi i k s}` in the Fourier series (on the half
interval) of the operator applied to :math:`u = e^{4\pi i m s}`:

.. math:: a_{km} = 2\int_{half} (T_0 u_s)_s\, e^{-4\pi i k s}\,ds, \qquad
          b_{km} = 2\int_{half} (B u_{ss})_{ss}\, e^{-4\pi i k s}\,ds,

so that :math:`a_k = \sum_m a_{km}\hat u_m` [eq. 4.58-4.61]. (The derivative of a Fourier
series on a half interval is not the term-by-term derivative, :math:`u` not being
periodic; :math:`a_{km}, b_{km}` are defined on the modes.) They are computed exactly by
repeated integration by parts, :math:`\int_{a}^{b} p\,e^{i\omega s}\,ds
= \sum_{r} (-1)^r [p^{(r)}]_a^b/(i\omega)^{r+1}` (:math:`e^{i\omega a} = e^{i\omega b} = 1`
for :math:`\omega = 4\pi(m-k)`). Derived diagonals (upper sign trailing, lower leading):

.. math:: a_{kk} = \mp\pi^2 k^2, \qquad b_{kk} = (4\pi k)^4 \ (B = 1), \qquad
          b_{kk} = \tfrac{8}{15}(4\pi k)^4 \mp 4i(4\pi k)^3 \ (B = 16 s^2 (1-s)^2).

Erratum: the printed (4.60) has :math:`8(\frac1{15}(4\pi k)^4 - 2\pi i k)`, i.e.
:math:`-16\pi i k` where the derivation (the term :math:`2B_s u_{sss}`, with
:math:`2\int_0^{1/2} B_s\,ds = 2`) gives :math:`-4i(4\pi k)^3`; it propagates to the
imaginary parts (wave speeds) of (4.65) and (4.67), not to the real parts.
The off-diagonal terms (4.58), (4.61) agree with the derivation.
"""

_HALVES = {"trailing": (0.0, 0.5), "leading": (0.5, 1.0)}
_T0 = np.polynomial.Polynomial([0.0, 1.0, -3.0, 2.0])                 # s (1-s)(1-2s)
_B_MATERIAL = np.polynomial.Polynomial([0.0, 0.0, 16.0, -32.0, 16.0])  # 16 s^2 (1-s)^2
# operator = sum_j c_j(s) d^j/ds^j, as {j: c_j}
_OPERATORS = {"tension": {1: _T0.deriv(), 2: _T0},
              "constant": {4: np.polynomial.Polynomial([1.0])},
              "uniform-material": {2: _B_MATERIAL.deriv(2), 3: 2 * _B_MATERIAL.deriv(),
                                   4: _B_MATERIAL}}
#: ln of the constants dropped by the approximate forms [thesis eq. 4.64]
_LOG_DROPPED_TENSION = float(np.log(4 * np.pi**2) + 2 * np.euler_gamma - 3)
_LOG_DROPPED_ADVECTION = float(np.log(4 * np.pi**2) + 2 * np.euler_gamma - 1)


def _require_half(half):
    return require_choice("half", half, _HALVES)


def _require_integers(name, value):
    arr = np.asarray(value)
    ok = (arr.dtype != bool and np.all(np.isfinite(arr.astype(float)))
          and np.all(arr == np.round(arr)))
    if not ok:
        raise ValueError(f"{name} = {value!r} is outside the valid range: integers")
    return np.round(arr.astype(float))


def _half_moment(p, d, a, b):
    r""":math:`\int_a^b p(s)\,e^{4\pi i d s}\,ds` for integer arrays ``d`` (exact formula)."""
    dsafe = np.where(d == 0, 1.0, d)
    iw = 4j * np.pi * dsafe
    osc = np.zeros(np.shape(d), dtype=complex)
    q, sign, power = p, 1.0, iw
    while True:
        osc = osc + sign * (q(b) - q(a)) / power
        if q.degree() == 0:
            break
        q, sign, power = q.deriv(), -sign, power * iw
    mean = p.integ()(b) - p.integ()(a)
    return np.where(d == 0, mean, osc)


def _coupling(operator, k, m, half):
    a, b = _HALVES[_require_half(half)]
    k, m = np.broadcast_arrays(_require_integers("k", k), _require_integers("m", m))
    out = np.zeros(k.shape, dtype=complex)
    for j, cj in _OPERATORS[operator].items():
        out = out + (4j * np.pi * m) ** j * _half_moment(cj, m - k, a, b)
    return (2.0 * out)[()]


def tension_coupling(k, m, half):
    r"""Coupling :math:`a_{km}` of the tension term [thesis eq. 4.57-4.58; derived].

    .. math:: a_{km} = 2\int_{half} (T_0 u_s)_s\, e^{-4\pi i k s}\,ds, \quad
              u = e^{4\pi i m s}, \quad T_0 = s(1-s)(1-2s);

    :math:`a_{kk} = \mp\pi^2 k^2` and for trailing :math:`m \ne k`
    :math:`a_{km} = 3km(\pi(m-k) - i)/(\pi(m-k)^3)`, as printed (4.58). Integer arrays
    ``k, m`` (broadcast); ``half`` is ``"trailing"`` or ``"leading"``.
    """
    return _coupling("tension", k, m, half)


def bending_coupling(k, m, half, stiffness):
    r"""Coupling :math:`b_{km}` of the bending term [thesis eq. 4.57, 4.59-4.61; derived].

    .. math:: b_{km} = 2\int_{half} (B u_{ss})_{ss}\, e^{-4\pi i k s}\,ds, \quad
              u = e^{4\pi i m s};

    ``"constant"``: :math:`(4\pi k)^4\delta_{km}` [4.59]; ``"uniform-material"``
    (:math:`B = 16s^2(1-s)^2`): diagonal :math:`\frac8{15}(4\pi k)^4 \mp 4i(4\pi k)^3`
    (printed (4.60) has :math:`-16\pi i k`: erratum), off-diagonal :math:`-C(k, m)` of (4.61)
    on the trailing half.
    """
    return _coupling(_require_stiffness(stiffness), k, m, half)


def tension_coupling_printed(k, m):
    r"""(4.58) as printed (trailing half): :math:`-(\pi k)^2\delta_{km}` +
    :math:`3km(-i + (m-k)\pi)/(\pi(m-k)^3)` for :math:`m \ne k` [thesis eq. 4.58]."""
    k, m = np.broadcast_arrays(_require_integers("k", k), _require_integers("m", m))
    d = np.where(m == k, 1.0, m - k)
    return np.where(m == k, -(np.pi * k) ** 2 + 0j,
                    3 * k * m * (-1j + d * np.pi) / (np.pi * d**3))[()]


def bending_coupling_printed(k, m):
    r"""(4.60)-(4.61) as printed, :math:`B = 16 s^2(1-s)^2`, trailing half [thesis eq. 4.60-4.61].

    .. math:: b_{kk} = 8\left(\tfrac1{15}(4\pi k)^4 - 2\pi i k\right), \qquad
              b_{km} = -C(k, m) = -128\left[m^4\frac{3 + 3i(m-k)\pi + i(m-k)^3\pi^3}{(m-k)^4}
              - 3m^2(m+k)\frac{1 + i(m-k)\pi}{(m-k)^3}\right].
    """
    k, m = np.broadcast_arrays(_require_integers("k", k), _require_integers("m", m))
    d = np.where(m == k, 1.0, m - k)
    C = 128 * (m**4 * (3 + 3j * d * np.pi + 1j * d**3 * np.pi**3) / d**4
               - 3 * m**2 * (m + k) * (1 + 1j * d * np.pi) / d**3)
    return np.where(m == k, 8 * ((4 * np.pi * k) ** 4 / 15 - 2j * np.pi * k), -C)[()]


def evolution_matrix(wavenumbers, beta, epsilon=0.01, *, half, stiffness):
    r"""Matrix :math:`M` of :math:`\hat u' = M\hat u` on a truncated set of modes [thesis eq. 4.62].

    .. math:: \hat u_k' = (c+1)(a_k - \beta b_k) + (c-1)4\pi i k\hat u_k
              - 2\ln(2\pi |k| e^{-(1-\gamma)})(a_k - \beta b_k + 4\pi i k \hat u_k),

    i.e. :math:`S \approx \bar\Lambda(4\pi|k|)` (eq. D.8 averaged by D.19; see
    :func:`theory.operators.half_interval_mean_symbol_S`) and :math:`P[u] \approx 2u_s`,
    with the derived couplings :func:`tension_coupling`, :func:`bending_coupling`.
    ``wavenumbers``: 1-D nonzero integers (the log needs :math:`k \ne 0`); scalar ``beta``.
    """
    ks = _require_integers("wavenumbers", wavenumbers)
    if ks.ndim != 1 or ks.size == 0 or np.any(ks == 0):
        raise ValueError(f"wavenumbers = {wavenumbers!r} is outside the valid range: "
                         "a non-empty 1-D array of nonzero integers")
    beta = float(_require_beta(beta))
    c = float(log_slenderness(epsilon))
    K, Mm = np.meshgrid(ks, ks, indexing="ij")
    elastic = tension_coupling(K, Mm, half) - beta * bending_coupling(K, Mm, half, stiffness)
    adv = np.diag(4j * np.pi * ks)
    lam = -2.0 * np.log(2.0 * np.pi * np.abs(ks) * np.exp(np.euler_gamma - 1.0))
    return (c + 1.0) * elastic + (c - 1.0) * adv + lam[:, None] * (elastic + adv)


def _diagonal(k, half, stiffness):
    """Derived diagonal a_kk, b_kk for real k (validated elsewhere)."""
    sgn = 1.0 if half == "trailing" else -1.0
    q = 4.0 * np.pi * k
    a = -sgn * (np.pi * k) ** 2
    b = q**4 + 0j if stiffness == "constant" else 8.0 / 15.0 * q**4 - sgn * 4j * q**3
    return a, b


_FORMS = ("full", "approximate", "printed-full", "printed-approximate")


def growth_rate(k, beta, epsilon=0.01, *, half, stiffness, form="full"):
    r"""Single-wavenumber growth rate :math:`\sigma(k)` on a half filament [thesis eq. 4.63-4.67].

    ``form = "full"``: the diagonal of (4.62) with the derived coefficients,

    .. math:: \sigma = \left(c - \ln(4\pi^2k^2e^{2\gamma-3})\right)(a_{kk} - \beta b_{kk})
              + 4\pi i k\left(c - \ln(4\pi^2k^2e^{2\gamma-1})\right),

    the first line of (4.64) for B = 1 (trailing), and its analogues (leading half, and
    :math:`B = 16s^2(1-s)^2` with the corrected :math:`b_{kk}`; see :func:`bending_coupling`).
    ``"approximate"``: both logarithms replaced by :math:`\ln(1/(\epsilon^2k^2))` (drops
    :math:`\ln(4\pi^2e^{2\gamma-3}) \approx 1.830` and :math:`\ln(4\pi^2e^{2\gamma-1})
    \approx 3.830`), e.g. trailing B = 1: :math:`-\ln\frac1{\epsilon^2k^2}(\pi^2k^2
    + \beta(4\pi k)^4 - 4\pi i k)` [4.64]; leading B = 1 is (4.66). ``"printed-full"``
    (trailing only) and ``"printed-approximate"``: (4.64)-(4.67) as printed, with
    :math:`4\beta` for the corrected :math:`4\beta(4\pi k)^2` in the uniform-material wave
    term. All forms share the real part for a given logarithm.
    Validity: :math:`1 \ll k` (Fourier asymptotics) and :math:`\epsilon k \ll 1`; the
    logarithmic factors change sign at :math:`\epsilon k \approx 0.40` (full) and
    :math:`\epsilon k = 1` (approximate), beyond which the formulas are evaluated but
    meaningless. Vectorized over ``k > 0``, ``beta > 0``, ``epsilon`` in (0, 0.5).
    """
    k = require_positive("k", k)
    beta = _require_beta(beta)
    c = log_slenderness(epsilon)
    half, stiffness = _require_half(half), _require_stiffness(stiffness)
    require_choice("form", form, _FORMS)
    if form == "printed-full" and half == "leading":
        raise ValueError("form = 'printed-full' is not one of the forms printed for the "
                         "leading half: use 'full' or 'printed-approximate' [thesis 4.66-4.67]")
    a, b = _diagonal(k, half, stiffness)
    if form.startswith("printed") and stiffness == "uniform-material":
        sgn = 1.0 if half == "trailing" else -1.0
        b = 8.0 / 15.0 * (4.0 * np.pi * k) ** 4 - sgn * 16j * np.pi * k
    lnk2 = 2.0 * np.log(k)
    if form in ("full", "printed-full"):
        ln_t, ln_a = c - lnk2 - _LOG_DROPPED_TENSION, c - lnk2 - _LOG_DROPPED_ADVECTION
    else:
        ln_t = ln_a = c - lnk2
    return (ln_t * (a - beta * b) + 4j * np.pi * k * ln_a)[()]


def _reduced_beta(beta, stiffness):
    scale = 1.0 if _require_stiffness(stiffness) == "constant" else 8.0 / 15.0
    return scale * _require_beta(beta)


def critical_wavenumber(beta, stiffness, half="leading"):
    r"""Critical wavenumber :math:`k^*` of the leading half [thesis 4.4.1, after eq. 4.67].

    .. math:: \operatorname{Re}\sigma(k^*) = 0: \quad \pi^2 k^2 = \tilde\beta(4\pi k)^4,
              \qquad k^* = \frac{1}{16\pi\sqrt{\tilde\beta}},

    :math:`\tilde\beta = \beta` (B = 1, from 4.66) or :math:`8\beta/15` (B = r^4:
    :math:`k^* = \sqrt{15}/(16\pi\sqrt{8\beta})`, as printed). Exact zero of Re
    :func:`growth_rate` (every form) while its log factor is positive; unstable for
    :math:`k < k^*`. The trailing half has no critical wavenumber (``ValueError``).
    """
    if _require_half(half) == "trailing":
        raise ValueError("half = 'trailing' has no critical wavenumber: the trailing half is "
                         "stable for every k (valid: half = 'leading')")
    return (1.0 / (16.0 * np.pi * np.sqrt(_reduced_beta(beta, stiffness))))[()]


def most_unstable_wavenumber(beta, stiffness):
    r"""Most unstable wavenumber :math:`k_m` of the leading half [thesis 4.4.1, after eq. 4.67].

    Maximizer of the bracket :math:`\pi^2k^2 - \tilde\beta(4\pi k)^4` of (4.66)-(4.67),
    neglecting the :math:`k`-dependence of :math:`\ln(1/(\epsilon^2k^2))` (the thesis's
    definition):

    .. math:: k_m = \frac{k^*}{\sqrt2} = \frac{1}{16\pi\sqrt{2\tilde\beta}}, \qquad
              B = r^4:\ k_m = \frac{\sqrt{15/\beta}}{64\pi} .

    :func:`max_growth_wavenumber` maximizes the full real part instead.
    """
    return (1.0 / (16.0 * np.pi * np.sqrt(2.0 * _reduced_beta(beta, stiffness))))[()]


def critical_beta(stiffness="uniform-material"):
    r"""Largest :math:`\beta` with :math:`k^* \ge 1/2` (one buckling wavelength) [thesis 4.4.1].

    .. math:: \beta^* = \frac{15}{8(8\pi)^2} \approx 0.0030 \ (B = r^4), \qquad
              \beta^* = \frac{1}{(8\pi)^2} \approx 0.0016 \ (B = 1).
    """
    scale = 1.0 if _require_stiffness(stiffness) == "constant" else 15.0 / 8.0
    return scale / (8.0 * np.pi) ** 2


def max_growth_wavenumber(beta, epsilon=0.01, *, stiffness, form="full"):
    r"""Wavenumber maximizing :math:`\operatorname{Re}\sigma` of the leading half, numerically.

    Root in :math:`(0, k^*)` of :math:`\frac{d}{dk}[L(k) f(k)] = -\frac2k f + L f'`,
    :math:`f = \pi^2k^2 - \tilde\beta(4\pi k)^4`, :math:`L` the log factor of
    :func:`growth_rate` (``form`` "full" or "approximate"), by ``brentq``; raises
    ``ValueError`` if :math:`\epsilon k^*` is so large that :math:`L \le 1` at small
    :math:`k` or :math:`L(k^*) < 0` (no interior maximum). Vectorized over ``beta``,
    ``epsilon``.
    """
    from scipy.optimize import brentq
    require_choice("form", form, ("full", "approximate"))
    bt = _reduced_beta(beta, stiffness)
    c = log_slenderness(epsilon)
    drop = _LOG_DROPPED_TENSION if form == "full" else 0.0

    def one(bt1, c1):
        kstar = 1.0 / (16.0 * np.pi * np.sqrt(bt1))

        def slope(x):          # d/dk (L f) / k, with k = x k*
            k = x * kstar
            L = c1 - 2.0 * np.log(k) - drop
            f = np.pi**2 - bt1 * (4 * np.pi) ** 4 * k**2
            return -2.0 * f + L * (2 * np.pi**2 - 4 * bt1 * (4 * np.pi) ** 4 * k**2)
        lo = 1e-12
        if not (slope(lo) > 0 and slope(1.0) < 0):
            raise ValueError(f"epsilon = {np.exp(-c1 / 2)!r} is outside the valid range "
                             "epsilon k* << 1 for this beta: the log factor is <= 1 at "
                             "small k or < 0 at k*")
        return kstar * brentq(slope, lo, 1.0, xtol=1e-15, rtol=1e-14)
    return np.vectorize(one, otypes=[float])(bt, c)[()]
