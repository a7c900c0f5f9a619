r"""Appendix D: the integral operators :math:`S` and :math:`P` on Fourier modes at large
wavenumber [thesis eq. D.1-D.19].

The operators of [thesis eq. 4.10], on an interval :math:`I = [a, b]` ([eq. D.6-D.7];
:math:`I = [0, 1]` for :math:`S, P`),

.. math:: S_I[g](s) = \int_I \frac{g(s') - g(s)}{|s' - s|}\,ds', \qquad
          P_I[g](s) = \int_I \frac{\Delta g(s, s') - g_s(s')}{|s' - s|}\,ds', \qquad
          \Delta g = \frac{g(s) - g(s')}{s - s'},

act on :math:`e^{i\lambda k s}` as multiplications, :math:`S_I[e^{i\lambda ks}] =
\Lambda_I\, e^{i\lambda ks}` and :math:`P_I[e^{i\lambda ks}] = \Pi_I\, e^{i\lambda ks}`.
The change of variables :math:`\xi = \lambda k (s' - s)` turns both into integrals over
:math:`\xi \in [\lambda k(a - s), \lambda k(b - s)]` [eq. D.4, D.5]; sympy evaluates them on
each side of :math:`\xi = 0` (cosine and sine integrals) and takes :math:`k \to \infty` at
fixed :math:`s`. Derived here:

* D.4, D.5 (exact): the change of variables (proved by ``simplify``);
* D.1, D.2, D.4, D.5 (large :math:`k`): :math:`\Lambda \approx -2\gamma - 2\ln(\lambda k)
  - \ln(s(1-s))`, :math:`\Pi \approx 2i\lambda k`, and Euler's constant :math:`\gamma
  \approx 0.577` as the constant of D.4;
* D.8-D.11, D.15, D.17 (the half filaments, :math:`s` inside the half) and D.16, D.18
  (:math:`s` outside it: :math:`\Lambda_I \approx \ln(d_{near}/d_{far})`,
  :math:`\Pi_I/\lambda k \approx 0`);
* D.19: the averages of :math:`\ln(s(1/2 - s))` and the averaged half-filament symbol.

D.12-D.13 define :math:`I_1, I_2` with :math:`e^{iks}`; D.15-D.16 only make sense with
:math:`e^{i\lambda ks}` (as in D.8), which is what is used here. D.16 is printed with the
wrong sign. Implementations: :mod:`theory.operators`.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import sympy as sp

from theory import operators

from .registry import formula

__all__: list[str] = []

s = sp.Symbol("s", positive=True)                 # the point where the operator is evaluated
s_prime = sp.Symbol("sprime", real=True)          # the integration variable of eq. 4.10
lam = sp.Symbol("lambda", positive=True)          # the wavenumber multiplier (lambda >= 1)
k = sp.Symbol("k", positive=True)
K = lam * k                                       # the wavenumber of e^{i lambda k s}
xi = sp.Symbol("xi", real=True)                   # xi = lambda k (s' - s), both signs
eta = sp.Symbol("eta", positive=True)             # |xi| on one side of xi = 0
X = sp.Symbol("X", positive=True)                 # the far limit of a half-line integral
HALF = sp.Rational(1, 2)
gamma = sp.EulerGamma


def _mode(x):
    return sp.exp(sp.I * K * x)


# The integrands of D.4 and D.5 as functions of xi (what the change of variables gives;
# checked against the definitions by the two "exact" formulas below).
def _s_integrand(x):
    return (sp.exp(sp.I * x) - 1) / sp.Abs(x)


def _p_integrand(x):
    return (sp.exp(sp.I * x) - 1 - sp.I * x * sp.exp(sp.I * x)) / (x * sp.Abs(x))


_INTEGRANDS = {"S": _s_integrand, "P": _p_integrand}


# ----------------------------------------------------------------------------------------
# the machinery: half-line integrals and their large-argument forms
# ----------------------------------------------------------------------------------------
@cache
def _from_zero(which: str, sign: int):
    r""":math:`\sigma\int_0^{X} h(\sigma\eta)\,d\eta = \int_0^{\sigma X} h(\xi)\,d\xi` for the
    integrand ``which`` and :math:`\sigma = \pm 1` (real and imaginary parts integrated
    separately: sympy gives Ci, Si and elementary functions)."""
    integrand = sp.expand_complex(_INTEGRANDS[which](sign * eta))
    re, im = integrand.as_real_imag()
    value = (sp.integrate(re, (eta, 0, X), meijerg=False)
             + sp.I * sp.integrate(im, (eta, 0, X), meijerg=False))
    return sign * value


@cache
def _from_zero_large(which: str, sign: int):
    r"""Large-:math:`X` form of :func:`_from_zero`: ``lead * log(X) + const`` with the
    ``log`` coefficient read off and the constant from ``limit`` (the rest is o(1))."""
    value = sp.expand(_from_zero(which, sign))
    lead = value.coeff(sp.log(X))
    const = sp.limit(value - lead * sp.log(X), X, sp.oo)
    return lead * sp.log(X) + const


def _large_k_symbol(which: str, a, b, where: str):
    r"""Large-:math:`k` form of :math:`\Lambda_I` (``"S"``) or :math:`\Pi_I` (``"P"``) on
    :math:`I = [a, b]` at a point ``where`` = ``"inside"`` (:math:`a < s < b`) or
    ``"before"`` (:math:`s < a`), returned as a function of ``s``.

    With :math:`\xi = \lambda k(s' - s)` the symbol is :math:`\int_{\lambda k(a-s)}^{\lambda
    k(b-s)} h(\xi)\,d\xi` (times :math:`\lambda k` for :math:`P`, eq. D.5); each end
    contributes :math:`\int_0^{\pm\lambda k d} h` with :math:`d > 0` its distance from
    :math:`s`, and :math:`\lambda k d \to \infty`.
    """
    d_a, d_b = sp.symbols("d_a d_b", positive=True)         # |s - a|, |s - b|
    sign_a = -1 if where == "inside" else 1                  # sign of a - s
    value = (_from_zero_large(which, 1).subs(X, K * d_b)
             - _from_zero_large(which, sign_a).subs(X, K * d_a))
    if which == "P":
        value = K * value
    # one logarithm of the distances, as printed (valid: d_a, d_b > 0)
    value = sp.expand_log(value, force=True)
    logs = sum(value.coeff(sp.log(d)) * sp.log(d) for d in (d_a, d_b))
    value = value - logs + sp.logcombine(logs, force=True)
    return value.subs({d_a: s - a if where == "inside" else a - s, d_b: b - s})


# ----------------------------------------------------------------------------------------
# implementations (theory.operators, float64)
# ----------------------------------------------------------------------------------------
def _wave(p):
    kk = p["lambda"] * p["k"]
    return kk, np.exp(1j * kk * p["s"])


def _impl_S(interval, times_mode=True):
    def impl(p):
        kk, wave = _wave(p)
        lam_ = operators.fourier_symbol_S_asymptotic(kk, p["s"], interval=interval)
        return lam_ * wave if times_mode else lam_
    return impl


def _impl_P(interval, divide_by_k=False):
    def impl(p):
        kk, wave = _wave(p)
        pi_ = operators.fourier_symbol_P_asymptotic(kk, p["s"], interval=interval) * wave
        return pi_ / kk if divide_by_k else pi_
    return impl


WHOLE = [{"s": "3/10", "lambda": "1", "k": "40"}, {"s": "0.62", "lambda": "2", "k": "25"}]
FIRST_HALF = [{"s": "1/5", "lambda": "1", "k": "40"}, {"s": "0.37", "lambda": "3", "k": "17"}]
SECOND_HALF = [{"s": "7/10", "lambda": "1", "k": "40"}, {"s": "0.83", "lambda": "2", "k": "31"}]


# ----------------------------------------------------------------------------------------
# D.1-D.5: the whole filament
# ----------------------------------------------------------------------------------------
@formula("D.4", "symbol of S on exp(i lambda k s) as an integral over xi (exact)",
         printed=lambda: sp.Integral(_s_integrand(xi), (xi, -K * s, K * (1 - s))),
         samples=WHOLE)
def symbol_S_exact():
    r"""[thesis eq. D.3-D.4] From the definition [eq. 4.10],
    :math:`\Lambda = e^{-i\lambda ks} S[e^{i\lambda ks}](s)`, with the change of variables
    :math:`s' = s + \xi/\lambda k`. (Its implementation, :func:`theory.operators.fourier_symbol_S`,
    is checked against mpmath quadrature of this integral in the tests: a 30-digit sympy
    quadrature of the oscillatory integrand is too slow for the registry.)"""
    definition = sp.Integral((_mode(s_prime) - _mode(s)) / sp.Abs(s_prime - s), (s_prime, 0, 1))
    return sp.exp(-sp.I * K * s) * definition.transform(s_prime, (s + xi / K, xi))


def _symbol_S_whole():
    return _large_k_symbol("S", 0, 1, "inside")


@formula("D.4", "symbol of S on exp(i lambda k s), large k",
         printed=lambda: (2 * sp.Integral((sp.cos(eta) - 1) / eta, (eta, 0, 1))
                          + 2 * sp.Integral(sp.cos(eta) / eta, (eta, 1, sp.oo))
                          - 2 * sp.log(lam * k) - sp.log(s * (1 - s))).doit(meijerg=False),
         samples=WHOLE, implementation=_impl_S((0.0, 1.0), times_mode=False))
def symbol_S_large_k():
    r"""[thesis eq. D.4, second line] :math:`\Lambda` of D.4 for :math:`\lambda k s,
    \lambda k(1-s) \to \infty`. (The printed integrals are evaluated by sympy: Ci(1) and
    -Ci(1); mpmath cannot integrate the oscillatory tail to 30 digits.)"""
    return _symbol_S_whole()


@formula("D.1", "large-k action of S on exp(i lambda k s)",
         printed=lambda: (-2 * gamma - 2 * sp.log(lam * k) - sp.log(s * (1 - s))) * _mode(s),
         samples=WHOLE, implementation=_impl_S((0.0, 1.0)))
def S_large_k():
    r"""[thesis eq. D.1] :math:`S[e^{i\lambda ks}] \approx \Lambda\, e^{i\lambda ks}` with the
    large-:math:`k` form of the exact symbol D.4."""
    return _symbol_S_whole() * _mode(s)


@formula("D.1", "Euler's constant gamma (the constant of D.4)", printed=lambda: "0.577",
         samples=[{}])
def euler_constant():
    r"""[thesis eq. D.1-D.4] :math:`\gamma = -\frac12\lim_{k\to\infty}[\Lambda + 2\ln(\lambda
    k) + \ln(s(1-s))]`: the constant term of the large-:math:`k` symbol."""
    rest = sp.expand(sp.expand_log(_symbol_S_whole() + 2 * sp.log(lam * k)
                                   + sp.log(s * (1 - s)), force=True))
    return -rest / 2


@formula("D.5", "P on exp(i lambda k s) as an integral over xi (exact)",
         printed=lambda: K * _mode(s) * sp.Integral(_p_integrand(xi), (xi, -K * s, K * (1 - s))),
         samples=WHOLE)
def P_exact():
    r"""[thesis eq. D.5, first line] From the definition [eq. 4.10-4.11] with
    :math:`s' = s + \xi/\lambda k`. (Implementation :func:`theory.operators.fourier_symbol_P`:
    see :func:`symbol_S_exact`.)"""
    g = _mode
    divided = (g(s) - g(s_prime)) / (s - s_prime)
    definition = sp.Integral((divided - sp.diff(g(s_prime), s_prime)) / sp.Abs(s_prime - s),
                             (s_prime, 0, 1))
    return definition.transform(s_prime, (s + xi / K, xi))


@formula("D.5", "P on exp(i lambda k s), large k",
         printed=lambda: 2 * sp.I * K * _mode(s) * sp.Integral(
             (sp.sin(eta) - eta * sp.cos(eta)) / eta**2, (eta, 0, sp.oo)).doit(meijerg=False),
         samples=WHOLE, implementation=_impl_P((0.0, 1.0)))
def P_large_k_integral():
    r"""[thesis eq. D.5, second line] The exact D.5 for :math:`\lambda k s,
    \lambda k(1-s) \to \infty` (the printed integral evaluated by sympy)."""
    return _large_k_symbol("P", 0, 1, "inside") * _mode(s)


@formula("D.2", "large-k action of P on exp(i lambda k s)",
         printed=lambda: 2 * sp.I * (lam * k) * _mode(s),
         samples=WHOLE, implementation=_impl_P((0.0, 1.0)))
def P_large_k():
    r"""[thesis eq. D.2] :math:`P[e^{i\lambda ks}] \approx \Pi\, e^{i\lambda ks}`, large-k
    form of the exact D.5."""
    return _large_k_symbol("P", 0, 1, "inside") * _mode(s)


# ----------------------------------------------------------------------------------------
# D.8-D.18: the two halves of the filament
# ----------------------------------------------------------------------------------------
@formula("D.8", "large-k S on [0, 1/2], s in the first half",
         printed=lambda: (-2 * gamma - 2 * sp.log(lam * k) - sp.log(s * (HALF - s))) * _mode(s),
         samples=FIRST_HALF, implementation=_impl_S((0.0, 0.5)))
def S_first_half():
    r"""[thesis eq. D.6, D.8] :math:`S_{[0,1/2]}[e^{i\lambda ks}]` for :math:`0 < s < 1/2`."""
    return _large_k_symbol("S", 0, HALF, "inside") * _mode(s)


@formula("D.9", "large-k P on [0, 1/2], s in the first half",
         printed=lambda: 2 * sp.I * lam * k * _mode(s),
         samples=FIRST_HALF, implementation=_impl_P((0.0, 0.5)))
def P_first_half():
    r"""[thesis eq. D.7, D.9] :math:`P_{[0,1/2]}[e^{i\lambda ks}]` for :math:`0 < s < 1/2`."""
    return _large_k_symbol("P", 0, HALF, "inside") * _mode(s)


@formula("D.10", "large-k S on [1/2, 1], s in the second half",
         printed=lambda: (-2 * gamma - 2 * sp.log(lam * k)
                          - sp.log((s - HALF) * (1 - s))) * _mode(s),
         samples=SECOND_HALF, implementation=_impl_S((0.5, 1.0)))
def S_second_half():
    r"""[thesis eq. D.6, D.10] :math:`S_{[1/2,1]}[e^{i\lambda ks}]` for :math:`1/2 < s < 1`."""
    return _large_k_symbol("S", HALF, 1, "inside") * _mode(s)


@formula("D.11", "large-k P on [1/2, 1], s in the second half",
         printed=lambda: 2 * sp.I * lam * k * _mode(s),
         samples=SECOND_HALF, implementation=_impl_P((0.5, 1.0)))
def P_second_half():
    r"""[thesis eq. D.7, D.11] :math:`P_{[1/2,1]}[e^{i\lambda ks}]` for :math:`1/2 < s < 1`."""
    return _large_k_symbol("P", HALF, 1, "inside") * _mode(s)


@formula("D.15", "I_1: symbol of S on [0, 1/2] for s in the first half",
         printed=lambda: -2 * gamma - 2 * sp.log(lam * k) - sp.log(s * (HALF - s)),
         samples=FIRST_HALF, implementation=_impl_S((0.0, 0.5), times_mode=False))
def I1():
    r"""[thesis eq. D.12, D.15] :math:`I_1 = e^{-i\lambda ks} S_{[0,1/2]}[e^{i\lambda ks}]`
    (D.12 prints :math:`e^{iks}`), :math:`0 < s < 1/2`."""
    return _large_k_symbol("S", 0, HALF, "inside")


@formula("D.16", "I_2: symbol of S on [1/2, 1] for s in the first half",
         printed=lambda: sp.log((1 - s) / (HALF - s)),
         samples=FIRST_HALF, implementation=_impl_S((0.5, 1.0), times_mode=False),
         note="sign: I_2 -> ln((1/2 - s)/(1 - s)) < 0, minus the printed ln((1 - s)/(1/2 - s))")
def I2():
    r"""[thesis eq. D.13, D.16] :math:`I_2 = e^{-i\lambda ks} S_{[1/2,1]}[e^{i\lambda ks}]`
    for :math:`0 < s < 1/2`, outside the interval: the oscillating part of the integrand
    averages out and :math:`-\int_{1/2}^1 ds'/(s' - s) = \ln\frac{1/2 - s}{1 - s}` is left."""
    return _large_k_symbol("S", HALF, 1, "before")


@formula("D.17", "P on [0, 1/2] over lambda k, s in the first half",
         printed=lambda: 2 * sp.I * _mode(s),
         samples=FIRST_HALF, implementation=_impl_P((0.0, 0.5), divide_by_k=True))
def P_first_half_over_k():
    r"""[thesis eq. D.14, D.17] :math:`P_{[0,1/2]}[e^{i\lambda ks}]/\lambda k`, :math:`0<s<1/2`."""
    return sp.simplify(_large_k_symbol("P", 0, HALF, "inside") / K) * _mode(s)


@formula("D.18", "P on [1/2, 1] over lambda k, s in the first half",
         printed=lambda: sp.Integer(0),
         samples=FIRST_HALF, implementation=_impl_P((0.5, 1.0), divide_by_k=True))
def P_second_half_over_k():
    r"""[thesis eq. D.14, D.18] :math:`P_{[1/2,1]}[e^{i\lambda ks}]/\lambda k` for
    :math:`0 < s < 1/2`, outside the interval: bounded, so :math:`O(1/\lambda k)`."""
    return sp.simplify(_large_k_symbol("P", HALF, 1, "before") / K) * _mode(s)


# ----------------------------------------------------------------------------------------
# D.19: the s-average over a half filament
# ----------------------------------------------------------------------------------------
@formula("D.19", "averages of ln(s(1/2 - s)) and ln((s - 1/2)(1 - s)) over the halves",
         printed=lambda: (-2 - 2 * sp.log(2), -2 - 2 * sp.log(2)))
def half_averages():
    r"""[thesis eq. D.19] :math:`2\int_0^{1/2}\ln(s(1/2 - s))\,ds` and
    :math:`2\int_{1/2}^1\ln((s - 1/2)(1 - s))\,ds` (the logarithms split: both factors are
    positive on the intervals)."""
    first = 2 * sp.integrate(sp.expand_log(sp.log(s * (HALF - s)), force=True), (s, 0, HALF))
    second = 2 * sp.integrate(sp.expand_log(sp.log((s - HALF) * (1 - s)), force=True),
                              (s, HALF, 1))
    return sp.simplify(first), sp.simplify(second)


@formula("D.19", "s-averaged large-k symbol of S on a half filament (text after D.19)",
         printed=lambda: -2 * gamma - 2 * sp.log(lam * k) - (-2 - 2 * sp.log(2)),
         samples=[{"lambda": "1", "k": "40"}, {"lambda": "3", "k": "17"}],
         implementation=lambda p: operators.half_interval_mean_symbol_S(p["lambda"] * p["k"]))
def half_averaged_symbol():
    r"""[thesis eq. D.8, D.19, text] The average of I_1 (eq. D.15) over :math:`s \in (0, 1/2)`,
    i.e. D.8 with :math:`\ln(s(1/2 - s))` replaced by its average (the symbol used in
    eq. 4.62 with :math:`\lambda k = 4\pi k`)."""
    symbol = sp.expand_log(_large_k_symbol("S", 0, HALF, "inside"), force=True)
    return sp.simplify(2 * sp.integrate(symbol, (s, 0, HALF)))
