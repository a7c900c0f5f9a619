r"""Chapter 4, section 4.4: buckling of a sedimenting filament, derived with sympy
[thesis 4.4.1, appendix D].

Scene and symbols as in :mod:`theory.derivations.ch4` (whose exact polynomial operators
:math:`S`, :math:`P` and helpers this module uses); the implementations are in
:mod:`theory.sedimentation_buckling`.

Derived here: the base state (4.47)-(4.49); the linearization (4.52)-(4.53) of (4.8) about
it, with :math:`T_1 = 0`; the Fourier coupling coefficients (4.58)-(4.61) as exact
integrals over the half filament; (4.62) from (4.53) with the large-wavenumber symbols
(D.8)-(D.11) averaged by (D.19); the growth rates (4.64)-(4.67), the wave speed,
:math:`k^*`, :math:`k_m` and :math:`\beta^*` (printed 0.0030).

Errata found: (4.52) has :math:`S[T_1]` where the linearization gives :math:`S[T_1']`
(its conclusion :math:`T_1 = 0` stands); the diagonal of (4.60) has :math:`-16\pi i k` where
the term :math:`2B_s u_{sss}` gives :math:`-4i(4\pi k)^3`; the slip carries into the imaginary
(wave) parts of (4.65) (both lines) and (4.67); their real parts, and so
:math:`k^*, k_m, \beta^*`, are right.
"""

from __future__ import annotations

import functools

import sympy as sp

from theory import sedimentation_buckling as sb

from .ch4 import (
    HALF,
    Y_HAT,
    P_op,
    S_op,
    apply_linear,
    beta,
    c,
    divided_difference,
    epsilon_of,
    exact_quotient,
    generic_polynomial,
    integral01,
    poly_integral,
    s,
    s_prime,
    solve_identity,
    solve_tangential,
    stiffness_of,
    weight_density,
)
from .registry import formula

__all__: list[str] = []

# ----------------------------------------------------------------------------------------
# symbols of section 4.4 (shared by the derived and the printed forms: matched by name)
# ----------------------------------------------------------------------------------------
epsilon = sp.Symbol("epsilon", positive=True)
k = sp.Symbol("k", positive=True)                # wavenumber in the growth rates
k_int, m_int = sp.symbols("k m", integer=True)   # mode indices in the coupling coefficients
a_k, b_k, uhat_k = sp.symbols("a_k b_k uhat_k")


# ----------------------------------------------------------------------------------------
# base state of the vertical filament [thesis 4.4.1, eq. 4.47-4.49]
# ----------------------------------------------------------------------------------------
@sp.cacheit
def _base_state():
    r"""(4.47) with (4.48): :math:`U = 2(c-1) g + 2S[g]`, :math:`g = T_s - F_g`,
    :math:`\int g = -\int F_g` (T vanishes at both ends)."""
    return solve_tangential(-integral01(weight_density()))


@formula("4.47", "base-state speed U", printed=lambda: 2 * (c - 1),
         samples=[{"c": "9"}, {"c": "23/2"}],
         implementation=lambda p: sb.base_state_speed(epsilon_of(p["c"])))
def base_state_speed():
    r"""Legendre projection of (4.47) [thesis eq. 4.47-4.48, text after]."""
    return _base_state()[0]


@formula("4.47", "base state T_s - F_g (text after 4.48)", printed=lambda: sp.Integer(1))
def base_state_balance():
    r"""Legendre projection of (4.47) [thesis text after eq. 4.48]."""
    return _base_state()[1]


@formula("4.49", "base-state tension T_0", printed=lambda: s * (1 - s) * (1 - 2 * s),
         samples=[{"s": "3/10"}, {"s": "4/5"}],
         implementation=lambda p: sb.base_state_tension(p["s"]))
def base_state_tension():
    r"""Integrate :math:`T_s = 1 + F_g` from :math:`T(0) = 0`; :math:`T(1) = 0` follows
    [thesis eq. 4.48-4.49]."""
    T = sp.integrate((base_state_balance() + weight_density()).subs(s, s_prime), (s_prime, 0, s))
    if sp.simplify(T.subs(s, 1)) != 0:
        raise ArithmeticError("the base tension does not vanish at the leading end")
    return sp.factor(T)


# ----------------------------------------------------------------------------------------
# linear perturbations of the base state [thesis eq. 4.50-4.53]
# ----------------------------------------------------------------------------------------
_U_GEN, _ = generic_polynomial("v", 5)                      # a generic perturbation u(s)
_B_GEN, _ = generic_polynomial("b", 2)                      # a generic stiffness B(s)
_Q_GEN, _ = generic_polynomial("r", 2)
_T1_GEN = s * (1 - s) * _Q_GEN                    # a generic T_1 with T_1(0) = T_1(1) = 0
X_HAT = sp.Matrix([1, 0])


@sp.cacheit
def _linearized_velocity():
    r"""O(:math:`\varepsilon`) part of :math:`-\Lambda[f] - K[f]` (1.11)-(1.12), (4.46) for
    :math:`\boldsymbol x = -(s - 1/2)\hat{\boldsymbol y} + \varepsilon u\hat{\boldsymbol x}`
    (4.50; the translation does not enter), :math:`T = T_0 + \varepsilon T_1` (4.51).

    In (1.12) :math:`|\boldsymbol r|^2 = (s - s')^2(1 + \varepsilon^2 \Delta u^2)`, so to this
    order :math:`|\boldsymbol r| = |s - s'|` and :math:`\hat{\boldsymbol r} =
    \pm\boldsymbol r/(s - s')`, :math:`\boldsymbol r/(s - s') = \varepsilon\Delta u\,
    \hat{\boldsymbol x} - \hat{\boldsymbol y}` (a polynomial); the integrand is
    :math:`\pm J/(s - s')` for :math:`s' \lessgtr s`, with a polynomial numerator divisible
    by :math:`s - s'`."""
    eps = sp.Symbol("varepsilon")
    x = sp.Matrix([eps * _U_GEN, -(s - HALF)])
    T = base_state_tension() + eps * _T1_GEN
    x_s = x.diff(s)
    f = (-weight_density() * Y_HAT - (T * x_s).diff(s)
         + beta * (_B_GEN * x.diff(s, 2)).diff(s, 2))                          # (4.46)
    local = ((c + 1) * sp.eye(2) + (c - 3) * x_s * x_s.T) * f                 # (1.11)
    r_over = sp.Matrix([eps * divided_difference(_U_GEN), -1])               # r / (s - s')
    J = (sp.eye(2) + r_over * r_over.T) * f.subs(s, s_prime) - (sp.eye(2) + x_s * x_s.T) * f
    J1 = J.diff(eps).subs(eps, 0).applyfunc(lambda e: exact_quotient(e, s - s_prime))
    nonlocal_ = J1.applyfunc(lambda e: poly_integral(e, s_prime, 0, s)
                             - poly_integral(e, s_prime, s, 1))
    return (-local.diff(eps).subs(eps, 0) - nonlocal_).applyfunc(sp.expand)


@formula("4.52", "vertical balance at O(varepsilon), y . (Lambda + K)[f]",
         printed=lambda: 2 * (c - 1) * sp.diff(_T1_GEN, s) + 2 * S_op(_T1_GEN),
         samples=[{"s": "3/10", "c": "9", "r0": "1", "r1": "-2", "r2": "1/3"},
                  {"s": "4/5", "c": "23/2", "r0": "-1/2", "r1": "0", "r2": "2"}],
         simplify=False,  # an erratum: simplify cannot succeed
         note="S[T_1] for S[T_1'] (the operator acts on the force T_1', as in 4.47); the "
              "conclusion T_1 = 0 is unaffected")
def vertical_balance():
    r"""The :math:`\hat{\boldsymbol y}` component of (4.8) at O(:math:`\varepsilon`): no
    vertical perturbation velocity, so :math:`0 = \hat{\boldsymbol y}\cdot(\Lambda + K)[f]`
    (the sign convention of 4.47) [thesis eq. 4.52]."""
    return -_linearized_velocity()[1]


@formula("4.52", "tension perturbation T_1 (text after 4.52)", printed=lambda: sp.Integer(0))
def tension_perturbation():
    r"""The derived balance (4.52) must vanish for every :math:`s`; for the generic
    :math:`T_1 = s(1-s)(r_0 + r_1 s + r_2 s^2)` only :math:`T_1 = 0` does
    [thesis text after 4.52]."""
    coefficients = generic_polynomial("r", 2)[1]
    solution = solve_identity(vertical_balance(), [], coefficients)
    return sp.expand(_T1_GEN.subs(solution))


@formula("4.53", "perturbation dynamics u_t",
         printed=lambda: (c + 1) * (sp.diff(s * (1 - s) * (1 - 2 * s) * sp.diff(_U_GEN, s), s)
                                    - beta * sp.diff(_B_GEN * sp.diff(_U_GEN, s, 2), s, 2))
         + (c - 3) * sp.diff(_U_GEN, s)
         + S_op(sp.diff(s * (1 - s) * (1 - 2 * s) * sp.diff(_U_GEN, s), s)
                - beta * sp.diff(_B_GEN * sp.diff(_U_GEN, s, 2), s, 2) + sp.diff(_U_GEN, s))
         + P_op(_U_GEN))
def perturbation_dynamics():
    r"""The :math:`\hat{\boldsymbol x}` component of (4.8) at O(:math:`\varepsilon`),
    :math:`u_t`, for generic polynomials :math:`u`, :math:`B` and :math:`T_1`
    [thesis eq. 4.53]."""
    return _linearized_velocity()[0]


# ----------------------------------------------------------------------------------------
# Fourier coupling coefficients on a half filament [thesis eq. 4.56-4.61]
# ----------------------------------------------------------------------------------------
HALVES = {"trailing": (0, HALF), "leading": (HALF, 1)}


def _operator_symbol(operator, q):
    r"""p(s) with operator[e^{iqs}] = p(s) e^{iqs}: the tension term :math:`(T_0 u_s)_s` or the
    bending term :math:`(B u_{ss})_{ss}` [thesis eq. 4.57]."""
    u = sp.exp(sp.I * q * s)
    if operator == "tension":
        applied = sp.diff(base_state_tension() * sp.diff(u, s), s)
    else:
        applied = sp.diff(stiffness_of(operator) * sp.diff(u, s, 2), s, 2)
    return sp.expand(applied / u)


_D = sp.Symbol("d", integer=True, nonzero=True)     # m - k for the off-diagonal terms


@functools.cache
def _oscillatory_moment(n, half):
    r""":math:`2\int_{half} s^n e^{4\pi i d s}\,ds` for an integer :math:`d \ne 0`
    (:math:`e^{2\pi i d} = 1`)."""
    return 2 * sp.integrate(s**n * sp.exp(4 * sp.pi * sp.I * _D * s), (s, *HALVES[half]))


@functools.cache
def _coupling(operator, half, diagonal):
    r"""Coefficient of :math:`e^{4\pi iks}` in the half-interval series (4.56) of operator
    :math:`[e^{4\pi ims}]`: :math:`2\int_{half} p_m(s)\, e^{4\pi i(m-k)s}\,ds`; on the
    diagonal a polynomial integral, off it integrated with :math:`d = m - k`
    [thesis eq. 4.56-4.58]."""
    p = _operator_symbol(operator, 4 * sp.pi * m_int)
    if diagonal:
        return sp.expand(2 * poly_integral(p.subs(m_int, k_int), s, *HALVES[half]))
    value = apply_linear(lambda n: _oscillatory_moment(n, half), p)
    return sp.factor(value.subs(_D, m_int - k_int))


_COUPLING_SAMPLES = [{"k": "2", "m": "5"}, {"k": "-3", "m": "1"}]


@formula("4.58", "tension coupling a_kk (diagonal, trailing half)",
         printed=lambda: -(sp.pi * k_int) ** 2, samples=[{"k": "3"}, {"k": "-2"}],
         implementation=lambda p: sb.tension_coupling(p["k"], p["k"], "trailing"))
def tension_coupling_diagonal():
    r"""Diagonal of (4.57) for :math:`T_0 = s(1-s)(1-2s)` (4.49) [thesis eq. 4.58]."""
    return _coupling("tension", "trailing", diagonal=True)


@formula("4.58", "tension coupling a_km, m != k (trailing half)",
         printed=lambda: 3 * k_int * m_int * (-sp.I + (m_int - k_int) * sp.pi)
         / (sp.pi * (m_int - k_int) ** 3),
         samples=_COUPLING_SAMPLES,
         implementation=lambda p: sb.tension_coupling(p["k"], p["m"], "trailing"))
def tension_coupling_off_diagonal():
    r"""Off-diagonal of (4.57) for :math:`T_0` (4.49) [thesis eq. 4.58]."""
    return _coupling("tension", "trailing", diagonal=False)


@formula("4.59", "bending coupling, B = 1: (b_kk, b_km for m != k)",
         printed=lambda: ((4 * sp.pi * k_int) ** 4, sp.Integer(0)),
         samples=_COUPLING_SAMPLES,
         implementation=lambda p: (sb.bending_coupling(p["k"], p["k"], "trailing", "constant"),
                                   sb.bending_coupling(p["k"], p["m"], "trailing", "constant")))
def bending_coupling_constant():
    r""":math:`(B u_{ss})_{ss} = u_{ssss}` in (4.57) [thesis eq. 4.59]."""
    return (_coupling("constant", "trailing", diagonal=True),
            _coupling("constant", "trailing", diagonal=False))


@formula("4.60", "bending coupling b_kk, B = r^4 (diagonal, trailing half)",
         printed=lambda: 8 * ((4 * sp.pi * k_int) ** 4 / 15 - 2 * sp.pi * sp.I * k_int),
         samples=[{"k": "1"}, {"k": "-3"}],
         implementation=lambda p: sb.bending_coupling(p["k"], p["k"], "trailing",
                                                       "uniform-material"),
         simplify=False,  # an erratum: simplify cannot succeed
         note="imaginary part -16 pi i k = -4i(4 pi k) should be -4i(4 pi k)^3 (from 2 B_s u_sss, "
              "2 int_0^1/2 B_s ds = 2): an exponent slip")
def bending_coupling_diagonal():
    r"""Diagonal of (4.57) for :math:`B = 16 s^2(1-s)^2`: :math:`(Bu_{ss})_{ss} = Bu_{ssss}
    + 2B_su_{sss} + B_{ss}u_{ss}` [thesis eq. 4.60]."""
    return _coupling("uniform-material", "trailing", diagonal=True)


@formula("4.61", "bending coupling C(k, m) = -b_km, B = r^4 (trailing half)",
         printed=lambda: 128 * (m_int**4 * (3 + 3 * sp.I * (m_int - k_int) * sp.pi
                                            + sp.I * (m_int - k_int) ** 3 * sp.pi**3)
                                / (m_int - k_int) ** 4
                                - 3 * m_int**2 * (m_int + k_int) * (1 + sp.I * (m_int - k_int)
                                                                    * sp.pi)
                                / (m_int - k_int) ** 3),
         samples=_COUPLING_SAMPLES,
         implementation=lambda p: -sb.bending_coupling(p["k"], p["m"], "trailing",
                                                        "uniform-material"))
def bending_coupling_off_diagonal():
    r"""Off-diagonal of (4.57) for :math:`B = r^4`; (4.60) writes it as :math:`-C(k, m)`
    [thesis eq. 4.60-4.61]."""
    return -_coupling("uniform-material", "trailing", diagonal=False)


# ----------------------------------------------------------------------------------------
# the evolution equation and the growth rates [thesis eq. 4.62-4.67, appendix D]
# ----------------------------------------------------------------------------------------
@functools.cache
def _mean_symbol_S(half):
    r"""Large-wavenumber symbol of :math:`S_I` at :math:`q = 4\pi k` (D.8, D.10) with
    :math:`\ln((s - a)(b - s))` replaced by its mean over the half :math:`(a, b)` (D.19):
    both logarithms average to :math:`\frac{1}{w}\int_0^w \ln x\,dx`, :math:`w = b - a`."""
    lower, upper = HALVES[half]
    mean = 2 * _mean_log(upper - lower)
    return -2 * sp.EulerGamma - 2 * sp.log(4 * sp.pi * k) - mean


@functools.cache
def _mean_log(width):
    x = sp.Symbol("x", positive=True)
    return sp.expand_log(sp.integrate(sp.log(x), (x, 0, width)) / width, force=True)


def _fourier_rhs(half):
    r"""Right side of (4.53) on :math:`e^{4\pi iks}`: :math:`(T_0u_s)_s \to a_k`,
    :math:`(Bu_{ss})_{ss} \to b_k`, :math:`u_s \to 4\pi ik\hat u_k`, :math:`S \to` the mean
    symbol and :math:`P[u] \approx 2u_s` (D.9, D.11)."""
    lam = _mean_symbol_S(half)
    u_s = 4 * sp.pi * sp.I * k * uhat_k
    elastic = a_k - beta * b_k
    return (c + 1) * elastic + (c - 3) * u_s + lam * (elastic + u_s) + 2 * u_s


@formula("4.62", "Fourier evolution equation uhat_k'(t)",
         printed=lambda: (c + 1) * (a_k - beta * b_k) + (c - 1) * 4 * sp.pi * sp.I * k * uhat_k
         - 2 * sp.log(2 * sp.pi * k * sp.exp(-(1 - sp.EulerGamma)))
         * (a_k - beta * b_k + 4 * sp.pi * sp.I * k * uhat_k),
         samples=[{"c": "9", "beta": "1/1000", "k": "3", "a_k": "2", "b_k": "-1/3",
                   "uhat_k": "5/7"},
                  {"c": "23/2", "beta": "1/30", "k": "17/2", "a_k": "-3", "b_k": "1/9",
                   "uhat_k": "-2"}])
def fourier_evolution():
    r"""Start: (4.53) with the large-wavenumber symbols of appendix D (D.8-D.11, D.19)
    [thesis eq. 4.53-4.57, 4.62]."""
    return sp.expand(_fourier_rhs("trailing"))


def _diagonal_coefficients(half, stiffness):
    """(a_kk, b_kk) at the wavenumber k (the diagonal integrals are polynomials in k)."""
    a = _coupling("tension", half, diagonal=True).subs(k_int, k)
    b = _coupling(stiffness, half, diagonal=True).subs(k_int, k)
    return a, b


@sp.cacheit
def _growth_rate(half, stiffness):
    r""":math:`\sigma(k)`: (4.62) on one mode, couplings dropped (4.63), with the half's own
    mean symbol; returns (sigma, tension log factor, wave log factor)."""
    a, b = _diagonal_coefficients(half, stiffness)
    rhs = _fourier_rhs(half).subs({a_k: a * uhat_k, b_k: b * uhat_k})
    sigma = sp.expand(rhs / uhat_k)
    lam = _mean_symbol_S(half)
    return sigma, c + 1 + lam, c - 1 + lam


def _approximate(half, stiffness):
    r"""The thesis's approximate forms: both log factors :math:`c + 1 + \bar\Lambda` and
    :math:`c - 1 + \bar\Lambda` replaced by :math:`c - \ln k^2 = \ln(1/(\epsilon^2k^2))`,
    dropping their O(1) constants."""
    sigma, log_tension, log_wave = _growth_rate(half, stiffness)
    L = sp.Symbol("L")
    for factor in (log_tension, log_wave):
        dropped = sp.expand(sp.expand_log(factor - (c - 2 * sp.log(k)), force=True))
        if dropped.has(k) or dropped.has(c):
            raise ArithmeticError("the dropped part depends on k or c")
    a, b = _diagonal_coefficients(half, stiffness)
    approx = L * (a - beta * b) + 4 * sp.pi * sp.I * k * L
    # the full rate has exactly this structure with the two log factors:
    full = log_tension * (a - beta * b) + 4 * sp.pi * sp.I * k * log_wave
    if sp.expand(full - sigma) != 0:
        raise ArithmeticError("the growth rate does not have the expected structure")
    return sp.expand(approx.subs(L, sp.log(1 / (epsilon**2 * k**2))))


_SIGMA_SAMPLES = [{"k": "3", "beta": "1/1000", "c": "9"}, {"k": "8", "beta": "1/5000",
                                                             "c": "23/2"}]
_SIGMA_APPROX_SAMPLES = [{"k": "3", "beta": "1/1000", "epsilon": "1/100"},
                         {"k": "8", "beta": "1/5000", "epsilon": "1/300"}]


def _sigma_implementation(half, stiffness, form):
    def call(p):
        eps = p["epsilon"] if "epsilon" in p else epsilon_of(p["c"])
        return sb.growth_rate(p["k"], p["beta"], eps, half=half, stiffness=stiffness, form=form)
    return call


@formula("4.64", "growth rate sigma(k), trailing half, B = 1 (full)",
         printed=lambda: (c - sp.log(4 * (sp.pi * k) ** 2 * sp.exp(2 * sp.EulerGamma - 3)))
         * (-sp.pi**2 * k**2 - beta * (4 * sp.pi * k) ** 4)
         + 4 * sp.pi * sp.I * k * (c - sp.log(4 * sp.pi**2 * k**2 * sp.exp(2 * sp.EulerGamma - 1))),
         samples=_SIGMA_SAMPLES,
         implementation=_sigma_implementation("trailing", "constant", "full"))
def growth_rate_trailing_constant():
    r"""(4.62) on one mode with (4.58)-(4.59) [thesis eq. 4.63-4.64, first line]."""
    return _growth_rate("trailing", "constant")[0]


@formula("4.64", "growth rate sigma(k), trailing half, B = 1 (approximate)",
         printed=lambda: -sp.log(1 / (epsilon**2 * k**2))
         * (sp.pi**2 * k**2 + beta * (4 * sp.pi * k) ** 4 - 4 * sp.pi * sp.I * k),
         samples=_SIGMA_APPROX_SAMPLES,
         implementation=_sigma_implementation("trailing", "constant", "approximate"))
def growth_rate_trailing_constant_approximate():
    r"""The first line of (4.64) with its O(1) log constants dropped [thesis eq. 4.64]."""
    return _approximate("trailing", "constant")


@formula("4.64", "wave speed on the trailing half, B = 1 (text after 4.65)",
         printed=lambda: sp.log(1 / (epsilon**2 * k**2)))
def wave_speed():
    r"""Phase speed toward :math:`s = 0` (against gravity) of :math:`e^{\sigma t + 4\pi iks}`:
    :math:`\operatorname{Im}\sigma/(4\pi k)`, approximate (4.64) [thesis text after 4.65]."""
    return sp.simplify(sp.im(growth_rate_trailing_constant_approximate()) / (4 * sp.pi * k))


_NOTE_465 = ("the wave term +16 pi i k beta in the tension bracket should be "
             "+4i(4 pi k)^3 beta: it carries the exponent slip of (4.60)")


@formula("4.65", "growth rate sigma(k), trailing half, B = r^4 (full)",
         printed=lambda: (c - sp.log(4 * sp.pi**2 * k**2 * sp.exp(2 * sp.EulerGamma - 3)))
         * (-sp.pi**2 * k**2 - 8 * (4 * sp.pi * k) ** 4 / 15 * beta + 16 * sp.pi * sp.I * k * beta)
         + 4 * sp.pi * sp.I * k * (c - sp.log(4 * sp.pi**2 * k**2 * sp.exp(2 * sp.EulerGamma - 1))),
         samples=_SIGMA_SAMPLES,
         implementation=_sigma_implementation("trailing", "uniform-material", "full"),
         simplify=False,  # an erratum: simplify cannot succeed
         note=_NOTE_465)
def growth_rate_trailing_uniform_material():
    r"""(4.62) on one mode with (4.58) and the derived diagonal of (4.60)
    [thesis eq. 4.63, 4.65, first line]."""
    return _growth_rate("trailing", "uniform-material")[0]


@formula("4.65", "growth rate sigma(k), trailing half, B = r^4 (approximate)",
         printed=lambda: -sp.log(1 / (epsilon**2 * k**2))
         * (sp.pi**2 * k**2 + sp.Rational(8, 15) * beta * (4 * sp.pi * k) ** 4
            - 4 * sp.pi * sp.I * k * (1 + 4 * beta)),
         samples=_SIGMA_APPROX_SAMPLES,
         implementation=_sigma_implementation("trailing", "uniform-material", "approximate"),
         simplify=False,  # an erratum: simplify cannot succeed
         note="wave term 4 pi i k (1 + 4 beta) should be 4 pi i k (1 + 4 beta (4 pi k)^2): "
              "the exponent slip of (4.60)")
def growth_rate_trailing_uniform_material_approximate():
    r"""The first line of (4.65), corrected, with its O(1) log constants dropped
    [thesis eq. 4.65, second line]."""
    return _approximate("trailing", "uniform-material")


@formula("4.66", "growth rate sigma(k), leading half, B = 1 (approximate)",
         printed=lambda: sp.log(1 / (epsilon**2 * k**2))
         * (sp.pi**2 * k**2 - beta * (4 * sp.pi * k) ** 4 + 4 * sp.pi * sp.I * k),
         samples=_SIGMA_APPROX_SAMPLES,
         implementation=_sigma_implementation("leading", "constant", "approximate"))
def growth_rate_leading_constant():
    r"""(4.62) on the leading half :math:`(1/2, 1)` (couplings over that half, symbol D.10)
    [thesis eq. 4.66]."""
    return _approximate("leading", "constant")


@formula("4.67", "growth rate sigma(k), leading half, B = r^4 (approximate)",
         printed=lambda: sp.log(1 / (epsilon**2 * k**2))
         * (sp.pi**2 * k**2 - sp.Rational(8, 15) * beta * (4 * sp.pi * k) ** 4
            + 4 * sp.pi * sp.I * k * (1 - 4 * beta)),
         samples=_SIGMA_APPROX_SAMPLES,
         implementation=_sigma_implementation("leading", "uniform-material", "approximate"),
         simplify=False,  # an erratum: simplify cannot succeed
         note="wave term 4 pi i k (1 - 4 beta) should be 4 pi i k (1 - 4 beta (4 pi k)^2): "
              "the exponent slip of (4.60), on the leading half")
def growth_rate_leading_uniform_material():
    r"""(4.62) on the leading half with :math:`B = r^4` [thesis eq. 4.67]."""
    return _approximate("leading", "uniform-material")


def _leading_bracket():
    r""":math:`\operatorname{Re}\sigma / \ln(1/(\epsilon^2k^2))` of (4.67) (derived), the
    bracket whose sign decides stability while the log factor is positive."""
    L = sp.log(1 / (epsilon**2 * k**2))
    return sp.simplify(sp.re(growth_rate_leading_uniform_material()) / L)


@formula("4.67", "critical wavenumber k* (text after 4.67)",
         printed=lambda: sp.sqrt(15) / (16 * sp.pi * sp.sqrt(8 * beta)),
         samples=[{"beta": "1/1000"}, {"beta": "1/50000"}],
         implementation=lambda p: sb.critical_wavenumber(p["beta"], "uniform-material"))
def critical_wavenumber():
    r"""Positive root of the bracket of (4.67): :math:`\operatorname{Re}\sigma(k^*) = 0`
    [thesis text after eq. 4.67]."""
    roots = sp.solve(_leading_bracket(), k)
    (root,) = [r for r in roots if r.is_positive]
    return root


@formula("4.67", "most unstable wavenumber k_m (text after 4.67)",
         printed=lambda: sp.sqrt(15 / beta) / (64 * sp.pi),
         samples=[{"beta": "1/1000"}, {"beta": "1/50000"}],
         implementation=lambda p: sb.most_unstable_wavenumber(p["beta"], "uniform-material"))
def most_unstable_wavenumber():
    r"""Maximum of the bracket of (4.67) over :math:`k > 0` (the log's k-dependence
    neglected, as in the thesis) [thesis text after eq. 4.67]."""
    roots = sp.solve(sp.diff(_leading_bracket(), k), k)
    (root,) = [r for r in roots if r.is_positive]
    if sp.diff(_leading_bracket(), k, 2).subs(k, root).is_negative is not True:
        raise ArithmeticError("k_m is not a maximum")
    return root


@formula("4.67", "critical beta* for k* = 1/2 (text after 4.67)",
         printed=lambda: sp.Rational(15, 8) / (8 * sp.pi) ** 2, samples=[{}],
         implementation=lambda p: sb.critical_beta("uniform-material"))
def critical_beta():
    r""":math:`k^*(\beta^*) = 1/2`: one buckling wavelength [thesis text after eq. 4.67]."""
    (root,) = sp.solve(critical_wavenumber() - HALF, beta)
    return root


@formula("4.67", "critical beta*, decimal", printed=lambda: "0.0030", samples=[{}],
         implementation=lambda p: sb.critical_beta("uniform-material"))
def critical_beta_decimal():
    r""":math:`\beta^* \approx 0.0030` [thesis text after eq. 4.67 and section 4.5]."""
    return critical_beta()
