r"""Symbolic derivations of chapter 5, sections 5.3.4-5.3.5: the direct effects of
flexibility and Brownian motion, and the perfectly aligned suspension with flexibility.

Each function starts from what the thesis states as the starting point and derives the
printed closed form with sympy, with the orientation-space calculus and exact averages of
:mod:`theory.derivations.ch5`; :mod:`theory.derivations.registry` compares it with the
formula as printed and with its implementation in :mod:`theory.suspension_direct_effects`.

Derived here (thesis equation numbers)
    - direct effects: the three long-wave integrals (5.56, 5.58, 5.62), omega_1 (5.65),
      sigma_m to O(1/Pe) and O(1/beta) (5.66-5.67) and their limits;
    - aligned base state with flexibility: the delta identities (5.68-5.69), F (5.70),
      the reduced equation (5.72), the exact dispersion relations (5.73-5.75).

Erratum found (the implementation in :mod:`theory.suspension_direct_effects` follows the
derivation)
    - (5.56) and hence (5.65): the O(k^2) coefficient is :math:`\tfrac92J_2`, not
      :math:`\tfrac38J_2`.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from theory import suspension_direct_effects as de

from .ch5 import (
    HALF_PI,
    I3,
    OMEGA_SAMPLES,
    A,
    F_over_Psi0,
    F_printed_526,
    N,
    Pe,
    alpha,
    azimuthal_mean,
    base_state_average,
    beta,
    by_parts,
    c_tilde,
    closed_form,
    delta_theta,
    div_p,
    eta,
    grad_p,
    growing_root,
    horizontal_wave,
    integrate_theta_delta,
    k,
    k_m_of,
    kernel_series,
    lambda1,
    lambda2,
    lambda3,
    large_eta_limit,
    long_wave_coefficients_of,
    long_wave_growth_terms,
    long_wave_relation_derived,
    material,
    oblique_wave,
    omega,
    omega0,
    omega_m,
    omega_m_of,
    p_vec,
    phi,
    printed_function,
    projector,
    reduce_delta,
    reduce_trig,
    theta,
    theta_hat,
    truncate,
    x_hat,
    z_hat,
)
from .registry import formula

__all__: list[str] = []


# ========================================================================================
# 5.3.4  the direct effects of flexibility and Brownian motion
# ========================================================================================
def _kernel(order):
    """1/D truncated (the kernel series with X = (p.k)(p.z)). The integrands below are
    (N/k) x (a polynomial in k from the kernel) x (one more kernel or its gradient, O(k)
    for the gradient): the kernel to X^3 gives them to O(k^2)."""
    series, X = kernel_series(order)
    return series.subs(X, horizontal_wave() * sp.cos(theta))


@cache
def _denominator():
    r""":math:`\int\tilde\psi_0^2/\mathcal F = \int\mathcal F/D^2` (5.55), to O(k^2)."""
    inverse_D2 = sp.expand(_kernel(3) ** 2)
    return truncate(base_state_average(truncate(F_over_Psi0() * inverse_D2, k, 3)), k, 2)


@cache
def _G_part():
    r""":math:`\int\mathcal G\tilde\psi_0/\mathcal F` (5.57), to O(k^2)."""
    inverse_D2 = sp.expand(_kernel(2) ** 2)
    G = (lambda1 * k**2 + lambda2 * horizontal_wave() ** 2) * F_over_Psi0() * inverse_D2
    return truncate(base_state_average(truncate(G, k, 3)), k, 2)


@cache
def _H_part():
    r""":math:`\int\mathcal H\tilde\psi_0/\mathcal F = \int\mathcal H/D` (5.52 with
    :math:`\tilde\psi_0 = \mathcal F/D`), by parts with (5.39), to O(k^2)."""
    g = _kernel(3)
    Psi = sp.exp(-2 * eta * sp.cos(theta) ** 2)       # the normalization cancels
    psi0 = Psi * F_over_Psi0() * g
    flux = lambda3 * (grad_p(psi0) - 2 * eta * psi0 * 2 * sp.sin(theta) * sp.cos(theta)
                      * theta_hat)
    V = (flux / Psi).applyfunc(lambda e: truncate(sp.expand(e), k, 3))
    return truncate(by_parts(V, g), k, 2)


def _J(name):
    return printed_function(name)


@formula("5.56", "denominator of omega_1 to O(k^2)",
         printed=lambda: closed_form(-N * lambda2 / omega0**3 * (
             _J("J1") + sp.Rational(3, 8) * (lambda2 / omega0) ** 2 * _J("J2") * k**2)),
         samples=OMEGA_SAMPLES, simplify=False,
         note="O(k^2) coefficient is 9/2 J2, not 3/8 J2: -4y^3 of (1+y)^-2 with <cos^4 phi> "
              "= 3/8 gives (3/2)<u^4 (1-u^2)^2 (3 + 4 eta (1-u^2))> = (9/2) J2 by parts")
def omega1_denominator():
    r"""(5.55) :math:`\int_\Omega\mathcal F/[\omega_0 + \lambda_2(\boldsymbol p\cdot
    \boldsymbol k)(\boldsymbol p\cdot\hat z)]^2d\boldsymbol p` with F of (5.44), expanded
    to O(k^2) [thesis eq. 5.56]."""
    return closed_form(_denominator())


@formula("5.58", "G part of the numerator of omega_1 to O(k^2)",
         printed=lambda: closed_form(-N * lambda2 / omega0**3 * (
             lambda1 * _J("K1") + 3 * lambda2 / 4 * _J("K2")) * k**2),
         samples=OMEGA_SAMPLES, simplify=False)
def omega1_G_part():
    r"""(5.57) :math:`\int_\Omega[\lambda_1k^2 + \lambda_2(\boldsymbol p\cdot\boldsymbol k)^2]
    \mathcal F/D^2d\boldsymbol p`, expanded to O(k^2) [thesis eq. 5.58]."""
    return closed_form(_G_part())


@formula("5.62", "H part of the numerator of omega_1 to O(k^2)",
         printed=lambda: closed_form(N * lambda2 * lambda3 / (2 * omega0**3) * (
             _J("L1") + (lambda2 / omega0) ** 2 * _J("L2") * k**2)),
         samples=OMEGA_SAMPLES, simplify=False)
def omega1_H_part():
    r"""(5.61): :math:`\int\mathcal H\tilde\psi_0/\mathcal F` with (5.52), by parts,
    :math:`\tilde\psi_0 = \mathcal F/D`, expanded to O(k^2) [thesis eq. 5.62]."""
    return closed_form(_H_part())


@cache
def _omega_1():
    r""":math:`\omega_1 = -i(\int\mathcal G\ldots - \int\mathcal H\ldots)/\int\tilde\psi_0^2/
    \mathcal F` (5.54) to O(k^2), with :math:`\omega_0^2 = \mathcal N\lambda_2r_0` (5.40)."""
    n0, n2, d0, d2 = sp.symbols("n0 n2 d0 d2")
    ratio = sp.expand(sp.series((n0 + n2 * k**2) / (d0 + d2 * k**2), k, 0, 3).removeO())
    numerator = sp.expand(_G_part() - _H_part())
    denominator = sp.expand(_denominator())
    values = {n0: numerator.coeff(k, 0), n2: numerator.coeff(k, 2),
              d0: denominator.coeff(k, 0), d2: denominator.coeff(k, 2)}
    r0, _ = long_wave_coefficients_of(long_wave_relation_derived())
    omega0_value = sp.I * sp.sqrt(-N * lambda2 * r0)           # leading order of (5.41)
    c0, c2 = (sp.cancel(sp.cancel(ratio.coeff(k, j).subs(values)).subs(omega0, omega0_value))
              for j in (0, 2))
    return -sp.I * (c0 + c2 * k**2)


def _printed_565():
    J1, J2, K1, K2, L1, L2 = (_J(n) for n in ("J1", "J2", "K1", "K2", "L1", "L2"))
    return closed_form(-sp.I * lambda3 / 2 * L1 / J1 - sp.I * k**2 * (
        -lambda2 * lambda3 / N * L2 / J1**2 + lambda1 * K1 / J1 + 3 * lambda2 / 4 * K2 / J1
        + 3 * lambda2 * lambda3 / (8 * N) * L1 * J2 / J1**3))


@formula("5.65", "first-order correction omega_1 to O(k^2)",
         printed=_printed_565,
         samples=[material(k="1/10", eta="7/10"), material("1/30", 2, k="1/4",
                                                           eta="5/2")],
         simplify=False,
         implementation=lambda p: de.omega_1(p["k"] / k_m_of(p), p["eta"], p["epsilon"],
                                               p["N"]),
         note="last coefficient 3/8 must be 9/2, carried from the O(k^2) term of 5.56")
def omega_1():
    r""":math:`\omega_1` from (5.54) with (5.56), (5.58), (5.62) as derived and
    :math:`\omega_0^2 = -\mathcal N\lambda_2J_1/2` [thesis eq. 5.65]."""
    return closed_form(_omega_1())


@cache
def _brownian_max_growth_rate():
    sigma_m = long_wave_growth_terms()[0]
    return sigma_m + sp.im(_omega_1().subs(k, 0)) / (omega_m * Pe)


def _printed_566(correction):
    return closed_form(sp.sqrt(sp.Rational(5, 2) * _J("J1")) - correction * _J("L1") / _J("J1"))


@formula("5.66", "maximum growth rate to O(1/Pe)",
         printed=lambda: _printed_566(lambda3 / (2 * omega_m) / Pe),
         samples=[material(Pe=10**5, eta="7/10"), material("1/30", 2, Pe=3000,
                                                           eta="5/2")],
         simplify=False,
         implementation=lambda p: de.brownian_max_growth_rate(p["Pe"], p["eta"],
                                                                p["epsilon"], p["N"]))
def brownian_max_growth_rate():
    r""":math:`\mathrm{Im}(\omega_0 + Pe^{-1}\omega_1)/\omega_m` at k = 0 (5.49) with
    (5.41) and (5.65) [thesis eq. 5.66]."""
    return closed_form(_brownian_max_growth_rate())


def _flexible_max_growth_rate():
    return _brownian_max_growth_rate().subs(Pe, 4 * lambda3 * eta * beta / A)


@formula("5.67", "maximum growth rate to O(1/beta)",
         printed=lambda: _printed_566(A / (8 * omega_m * eta) / beta),
         samples=[material(beta=100, eta="7/10"), material("1/30", 2, beta=7,
                                                           eta="5/2")],
         simplify=False,
         implementation=lambda p: de.flexible_max_growth_rate(p["beta"], p["eta"],
                                                                p["epsilon"], p["N"]))
def flexible_max_growth_rate():
    r"""(5.66) with :math:`Pe^{-1} = A\beta^{-1}/4\lambda_3\eta` (5.19) [thesis eq. 5.67]."""
    return closed_form(_flexible_max_growth_rate())


@formula("5.67 (text)", "L1/J1 asymptotes to 4 eta", printed=lambda: 4)
def L1_over_J1_limit():
    r""":math:`\lim_{\eta\to\infty}L_1/(J_1\eta)` of the defining ratios (5.63), (5.42)
    [thesis text after eq. 5.67]."""
    return large_eta_limit(_J("L1") / _J("J1"), power=1)


# ========================================================================================
# 5.3.5  flexibility in the perfectly aligned state
# ========================================================================================
def _delta_identity_coefficients(order):
    """Coefficients of h delta^(order) from pairing with (theta - pi/2)^m / m!."""
    h = sp.Function("h")
    out = []
    for m in range(order + 1):
        test = (theta - HALF_PI) ** m / sp.factorial(m)
        pairing = sp.integrate(h(theta) * test * delta_theta(order), (theta, 0, sp.pi)).doit()
        out.append(sp.simplify((-1) ** m * pairing))
    return tuple(out)


def _h_at(n):
    h = sp.Function("h")
    return sp.diff(h(theta), theta, n).subs(theta, HALF_PI) if n else h(HALF_PI)


@formula("5.68", "h(theta) delta' = -h'(pi/2) delta + h(pi/2) delta'",
         printed=lambda: (-_h_at(1), _h_at(0)))
def delta_prime_identity():
    r"""Coefficients of :math:`\delta, \delta'` in :math:`h\delta'(\theta - \pi/2)`: pair
    with :math:`(\theta-\pi/2)^m/m!`, whose pairing with :math:`\delta^{(n)}` is
    :math:`(-1)^n\delta_{mn}` [thesis eq. 5.68]."""
    return _delta_identity_coefficients(1)


@formula("5.69", "h(theta) delta'' in canonical form",
         printed=lambda: (_h_at(2), -2 * _h_at(1), _h_at(0)))
def delta_second_identity():
    r"""As (5.68) for :math:`h\delta''` [thesis eq. 5.69]."""
    return _delta_identity_coefficients(2)


def _aligned_F(k_vec=None):
    """Canonical delta coefficients of F (5.24 bracket, 5.26 for a horizontal wave)."""
    Psi = delta_theta(0) / (2 * sp.pi)
    if k_vec is None:
        return reduce_delta(-N / k**2 * div_p(Psi * horizontal_wave() * projector * z_hat))
    b = (I3 - k_vec * k_vec.T / k**2) * z_hat
    return reduce_delta(F_printed_526(Psi, k_vec, b))


@formula("5.70", "F for the aligned base state (coefficients of delta, delta')",
         printed=lambda: (0, N / (2 * sp.pi * k) * sp.cos(phi), 0))
def aligned_F():
    r"""(5.27) with :math:`\Psi_0 = \delta(\theta - \pi/2)/2\pi`, reduced with (5.68)-(5.69)
    [thesis eq. 5.70]."""
    return _aligned_F()


f1, f2 = sp.symbols("f1 f2")


def _aligned_operator(k_vec=None):
    r"""Canonical delta coefficients of the left side of (5.71) for the ansatz
    :math:`\tilde\psi = f_1\delta + f_2\delta'` (Pe -> infinity in 5.25)."""
    if k_vec is None:
        k_vec = k * x_hat
        F = _aligned_F()
    else:
        F = _aligned_F(k_vec)
    psi = f1 * delta_theta(0) + f2 * delta_theta(1)
    advection = k_vec.dot((lambda1 * I3 + lambda2 * p_vec * p_vec.T) * z_hat)
    lhs = ((-sp.I * omega - sp.I * advection + A / beta * (3 * sp.cos(theta) ** 2 - 1)) * psi
           + A / (2 * beta) * sp.sin(2 * theta) * psi.diff(theta))
    return tuple(sp.expand(c + sp.I * Fc * c_tilde)
                 for c, Fc in zip(reduce_delta(lhs), F, strict=True))


@formula("5.72", "reduced equation (coefficients of delta, delta', delta'')",
         printed=lambda: (
             -(sp.I * omega + A / beta) * f1 - sp.I * lambda2 * k * sp.cos(phi) * f2
             + A / (2 * beta) * 2 * f1,
             -(sp.I * omega + A / beta) * f2 + A / (2 * beta) * 4 * f2
             + sp.I * N / (2 * sp.pi * k) * sp.cos(phi) * c_tilde,
             0))
def aligned_reduced_equation():
    r"""(5.71) with :math:`\tilde\psi = f_1(\varphi)\delta + f_2(\varphi)\delta'` and F of
    (5.70), reduced with (5.68)-(5.69) [thesis eq. 5.72]."""
    return _aligned_operator()


def _aligned_dispersion(k_vec=None):
    r"""Solve the delta and delta' equations for :math:`f_1, f_2` (proportional to
    :math:`\tilde c`), impose :math:`\int_\Omega\tilde\psi\,d\boldsymbol p = \tilde c`, and
    return the growing root for omega."""
    delta0, delta1, delta2 = _aligned_operator(k_vec)
    assert delta2 == 0
    solution = sp.solve([delta0, delta1], [f1, f2], dict=True)[0]
    # int_Omega psi dp = int dphi int (f1 delta + f2 delta') sin(theta) dtheta
    c_of_psi = 2 * sp.pi * azimuthal_mean(
        integrate_theta_delta(sp.sin(theta), (solution[f1], solution[f2])))
    # the numerator of c[psi]/c_tilde - 1 = 0 is a quadratic in omega
    dispersion = sp.Poly(sp.numer(sp.together(c_of_psi / c_tilde - 1)), omega)
    a2, a1, a0 = (reduce_trig(c) for c in dispersion.all_coeffs())
    assert dispersion.degree() == 2
    # expanded, the discriminant is real (the imaginary parts cancel exactly), so the
    # principal square root is the same branch at every parameter point
    discriminant = reduce_trig(a1**2 - 4 * a2 * a0)
    roots = [(-a1 + sign * sp.sqrt(discriminant)) / (2 * a2) for sign in (1, -1)]
    generic = {A: 1, beta: 1, N: 1, lambda1: 1, lambda2: 1, k: 1, alpha: sp.Rational(1, 3)}
    return growing_root(roots, generic)


@formula("5.73", "exact aligned dispersion relation (horizontal wave)",
         printed=lambda: -sp.I * A / (2 * beta) + sp.I * sp.sqrt(A**2 / (4 * beta**2)
                                                                + lambda2 * N / 2),
         samples=[material(beta=10), material("1/30", 3, beta="1/4")],
         implementation=lambda p: (de.aligned_frequency(0.0, p["beta"], p["epsilon"], p["N"])
                                   * omega_m_of(p)))
def aligned_exact_frequency():
    r"""(5.72) solved exactly with the normalization :math:`\int\tilde\psi = \tilde c`
    [thesis eq. 5.73]."""
    return _aligned_dispersion()


@formula("5.74", "exact aligned growth rate",
         printed=lambda: -A / (2 * omega_m * beta) + sp.sqrt(A**2 / (4 * omega_m**2 * beta**2)
                                                             + sp.Rational(5, 2)),
         samples=[material(beta=10), material("1/30", 3, beta="1/4")],
         implementation=lambda p: de.aligned_growth_rate(p["beta"], p["epsilon"], p["N"]))
def aligned_exact_growth_rate():
    r""":math:`\sigma = \mathrm{Im}\,\omega/\omega_m` of (5.73) with :math:`\omega_m^2 =
    \mathcal N\lambda_2/5` (5.34) [thesis eq. 5.74]."""
    sigma = sp.im(aligned_exact_frequency()) / omega_m
    return sp.simplify(sigma.subs(N, 5 * omega_m**2 / lambda2))


@formula("5.74 (text)", "O(1/beta) correction, from 5.74 and from 5.67 as eta -> infinity",
         printed=lambda: (-A / (2 * omega_m * beta), -A / (2 * omega_m * beta)))
def aligned_first_order_correction():
    r"""The :math:`\beta^{-1}` term of (5.74) expanded for large beta, and the limit
    :math:`\eta\to\infty` of the correction in (5.67) [thesis text after eq. 5.74]."""
    x = sp.Symbol("x", positive=True)              # x = 1/beta
    sigma = aligned_exact_growth_rate().subs(beta, 1 / x)
    from_574 = sp.series(sigma, x, 0, 2).removeO().coeff(x, 1) / beta
    correction = _flexible_max_growth_rate() - long_wave_growth_terms()[0]
    from_567 = large_eta_limit(correction)
    return (from_574, from_567)


@formula("5.75", "exact aligned dispersion relation (oblique wave)",
         printed=lambda: (-lambda1 * k * sp.cos(alpha) - sp.I * A / (2 * beta)
                          + sp.I * sp.sqrt(A**2 / (4 * beta**2)
                                           + lambda2 * N * sp.sin(alpha) ** 4 / 2)),
         samples=[material(beta=10, k="2/5", alpha="1/3"),
                  material("1/30", 3, beta="1/4", k="3", alpha="2")],
         simplify=False,
         implementation=lambda p: (de.aligned_frequency(p["k"] / k_m_of(p), p["beta"],
                                                          p["epsilon"], p["N"], p["alpha"])
                                   * omega_m_of(p)))
def aligned_oblique_frequency():
    r"""The same ansatz for :math:`\hat{\boldsymbol k} = (\sin\alpha, 0, \cos\alpha)`, with F
    from the bracket of (5.24) (:math:`\hat z \to (\boldsymbol I - \hat k\hat k)\cdot\hat z`)
    and the advection :math:`\boldsymbol k\cdot(\lambda_1\boldsymbol I + \lambda_2
    \boldsymbol{pp})\cdot\hat z` [thesis eq. 5.75]."""
    return _aligned_dispersion(oblique_wave()[0])
