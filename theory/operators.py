r"""The integral operators :math:`S` and :math:`P` of the non-local slender-body operator
[thesis eq. 4.10-4.11, appendix D].

On an interval :math:`I = [a, b]` (the filament, :math:`I = [0, 1]`, unless ``interval``
says otherwise; :math:`[0, 1/2]` and :math:`[1/2, 1]` give the half-filament operators
:math:`S_I, P_I` of [thesis eq. D.6-D.7]),

.. math:: S_I[g](s) = \int_I \frac{g(s') - g(s)}{|s' - s|}\,ds', \qquad
          P_I[g](s) = \int_I \frac{\Delta g(s, s') - g_s(s')}{|s' - s|}\,ds', \qquad
          \Delta g(s, s') = \frac{g(s) - g(s')}{s - s'} .

Quadrature (:func:`S`, :func:`P`)
    Both integrands are :math:`\operatorname{sign}(s' - s)` times a function of :math:`s'`
    that is as smooth as :math:`g` (a divided difference; for :math:`P` it is
    :math:`-\partial_{s'}\Delta g`). Gauss–Legendre on :math:`[a, s]` and :math:`[s, b]`
    separately therefore converges geometrically for analytic :math:`g`; for
    :math:`g = e^{iks}` it needs about :math:`k(b-a)/4` nodes before it converges, so the
    node count is ``nodes + ceil(|wavenumber| (b - a) / 2)`` per side. With the default
    ``nodes = 48`` the measured error is about :math:`10^{-14}(100 + |k|)\max|g|` for
    :math:`S`. For :math:`P` the divided difference :math:`\Delta g` rounds at
    :math:`\epsilon_{mach}|g|/h` at a node a distance :math:`h` from :math:`s`, and the
    nearest node sits at :math:`h \approx 1.4\,d/n^2` (:math:`d` the distance of
    :math:`s` from the nearer end): measured :math:`\lesssim 10^{-11}` relative for
    :math:`d \ge 0.05`, :math:`10^{-9}` at :math:`d = 0.013`. :func:`P_closed_form` is
    exact to rounding and is preferred when only the value is needed.

Closed forms
    :math:`P` is local up to boundary terms: since the integrand is
    :math:`-\operatorname{sign}(s'-s)\,\partial_{s'}\Delta g(s, s')`,

    .. math:: P_I[g](s) = 2\,\Delta g(s, \bar s) - \Delta g(s, b) - \Delta g(s, a), \qquad
              \bar s = \min(\max(s, a), b),

    with :math:`\Delta g(s, s) = g_s(s)` (:func:`P_closed_form`). On Fourier modes
    :math:`S_I[e^{iks}] = \Lambda_I(k, s)\, e^{iks}` and
    :math:`P_I[e^{iks}] = \Pi_I(k, s)\, e^{iks}` with [thesis eq. D.3-D.5]

    .. math:: \Lambda_I = F(k(b - s)) - F(k(a - s)), \qquad
              F(x) = \int_0^x \frac{e^{i\xi} - 1}{|\xi|}\,d\xi
              = \operatorname{sign}(x)\left[-\operatorname{Cin}|x|\right]
              + i \operatorname{Si}|x|\ \ (x \gtrless 0),

    :math:`\operatorname{Cin}(x) = \gamma + \ln x - \operatorname{Ci}(x)`, i.e. for
    :math:`s \in I`: :math:`\Lambda_I = -\operatorname{Cin}(k(s-a)) - \operatorname{Cin}(k(b-s))
    + i[\operatorname{Si}(k(b-s)) - \operatorname{Si}(k(s-a))]` (:func:`fourier_symbol_S`),
    and :math:`\Pi_I = 2 q(\bar s - s) - q(b - s) - q(a - s)`, :math:`q(x) = (e^{ikx}-1)/x`,
    :math:`q(0) = ik` (:func:`fourier_symbol_P`).

Large wavenumber [thesis eq. D.1-D.2, D.8-D.11]
    For :math:`s \in (a, b)` at distance :math:`\Delta` from both ends and :math:`k\Delta \gg 1`,
    :math:`\Lambda_I \approx -2\gamma - 2\ln k - \ln((s-a)(b-s))` and :math:`\Pi_I \approx 2ik`,
    both with error :math:`O(1/(k\Delta))`; outside :math:`I`,
    :math:`\Lambda_I \approx \ln(d_{near}/d_{far})` and :math:`\Pi_I \approx 0`
    [thesis eq. D.16, D.18] (:func:`fourier_symbol_S_asymptotic`,
    :func:`fourier_symbol_P_asymptotic`).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
from scipy.special import digamma, sici

from theory.parameters import require_finite, require_integer, require_positive

__all__ = ["S", "P", "P_closed_form", "legendre_eigenvalue", "fourier_symbol_S",
           "fourier_symbol_P", "fourier_symbol_S_asymptotic", "fourier_symbol_P_asymptotic",
           "half_interval_mean_symbol_S"]

_DEFAULT_NODES = 48


def _interval(interval):
    a, b = (float(v) for v in require_finite("interval", interval))
    if not a < b:
        raise ValueError(f"interval = {interval!r} is outside the valid range: (a, b) with a < b")
    return a, b


def _nodes(nodes, wavenumber, length):
    nodes = require_integer("nodes", nodes, 2, 100000)
    k = float(np.max(np.abs(require_finite("wavenumber", wavenumber))))
    return nodes + math.ceil(0.5 * k * length)


def _split_quadrature(integrand, s, interval, nodes, wavenumber):
    """Sum of Gauss–Legendre rules on [a, clip(s)] and [clip(s), b] for every s."""
    a, b = _interval(interval)
    s = require_finite("s", s)
    n = _nodes(nodes, wavenumber, b - a)
    x, w = np.polynomial.legendre.leggauss(n)
    t, w = 0.5 * (x + 1.0), 0.5 * w                        # nodes and weights on [0, 1]
    sc = np.clip(s, a, b)[..., None]
    left, right = sc - a, b - sc
    sp = np.concatenate([a + left * t, sc + right * t], axis=-1)
    wts = np.concatenate([left * w, right * w], axis=-1)
    return np.sum(wts * integrand(s[..., None], sp), axis=-1)[()]


def S(g, s, *, interval=(0.0, 1.0), nodes=_DEFAULT_NODES, wavenumber=0.0):
    r"""Operator :math:`S_I[g](s)` by split Gauss–Legendre quadrature [thesis eq. 4.10, D.6].

    .. math:: S_I[g](s) = \int_a^b \frac{g(s') - g(s)}{|s' - s|}\,ds' .

    ``g`` is a vectorized callable (real or complex values); ``s`` any finite array (points
    outside the interval are allowed, cf. [thesis eq. D.16]). ``wavenumber`` is the largest
    oscillation wavenumber of ``g`` (e.g. ``k`` for :math:`e^{iks}`); the rule uses
    ``nodes + ceil(|wavenumber| (b - a)/2)`` nodes on each side of ``s``.
    """
    def integrand(s0, sp):
        d = np.abs(sp - s0)
        safe = np.where(d == 0, 1.0, d)          # zero-length side: weight 0, value 0
        return np.where(d == 0, 0.0, (g(sp) - g(s0)) / safe)
    return _split_quadrature(integrand, s, interval, nodes, wavenumber)


def P(g, g_s, s, *, interval=(0.0, 1.0), nodes=_DEFAULT_NODES, wavenumber=0.0):
    r"""Operator :math:`P_I[g](s)` by split Gauss–Legendre quadrature [thesis eq. 4.10-4.11, D.7].

    .. math:: P_I[g](s) = \int_a^b \frac{\Delta g(s, s') - g_s(s')}{|s' - s|}\,ds', \qquad
              \Delta g(s, s') = \frac{g(s) - g(s')}{s - s'} .

    ``g_s`` is the derivative of ``g`` (both vectorized callables). Same node rule as
    :func:`S`. :func:`P_closed_form` gives the same value without quadrature.
    """
    def integrand(s0, sp):
        d = sp - s0
        zero = d == 0
        safe = np.where(zero, 1.0, d)
        dg = (g(sp) - g(s0)) / safe
        return np.where(zero, 0.0, (dg - g_s(sp)) / np.abs(safe))
    return _split_quadrature(integrand, s, interval, nodes, wavenumber)


def P_closed_form(g, g_s, s, *, interval=(0.0, 1.0)):
    r"""Exact :math:`P_I[g](s)` from values of :math:`g` (derived here; not printed in the thesis).

    .. math:: P_I[g](s) = 2\,\Delta g(s, \bar s) - \Delta g(s, b) - \Delta g(s, a),
              \qquad \bar s = \min(\max(s, a), b), \quad \Delta g(s, s) = g_s(s),

    because :math:`(\Delta g - g_s(s'))/|s'-s| = -\operatorname{sign}(s'-s)\,
    \partial_{s'}\Delta g(s, s')`. For :math:`s \in I`:
    :math:`P_I[g] = 2g_s(s) - \frac{g(b) - g(s)}{b - s} - \frac{g(s) - g(a)}{s - a}`.
    """
    a, b = _interval(interval)
    s = require_finite("s", s)

    def dg(end):
        d = end - s
        zero = d == 0
        return np.where(zero, g_s(s), (g(np.where(zero, s, end)) - g(s)) / np.where(zero, 1.0, d))
    return (2.0 * dg(np.clip(s, a, b)) - dg(np.full_like(s, b)) - dg(np.full_like(s, a)))[()]


_H_TABLE = np.array([float(sum((Fraction(1, i) for i in range(1, n + 1)), Fraction(0)))
                     for n in range(65)])


def legendre_eigenvalue(n):
    r"""Eigenvalue of :math:`S` on the shifted Legendre polynomial :math:`\mathcal L_n` [Götz 2000;
    thesis section 4.3.1, after eq. 4.21].

    .. math:: S[\mathcal L_n] = \lambda_n \mathcal L_n, \qquad
              \lambda_n = -2\sum_{i=1}^{n} \frac1i = -2 H_n = -2(\psi(n+1) + \gamma),

    for integers :math:`n \ge 0` (array); correctly rounded :math:`H_n` for :math:`n \le 64`,
    the digamma form beyond.
    """
    arr = np.asarray(n)
    ok = (arr.dtype != bool and np.all(np.isfinite(arr.astype(float)))
          and np.all(arr == np.round(arr)) and np.all(arr >= 0))
    if not ok:
        raise ValueError(f"n = {n!r} is outside the valid range: integers 0, 1, 2, ...")
    nf = arr.astype(float)
    small = nf <= 64
    h = np.where(small, _H_TABLE[np.where(small, nf, 0).astype(int)],
                 digamma(np.where(small, 1.0, nf) + 1.0) + np.euler_gamma)
    return (-2.0 * h)[()]


def _cin(x):
    r""":math:`\operatorname{Cin}(x) = \int_0^x (1-\cos t)/t\,dt` (series: no cancellation)."""
    x = np.asarray(x, dtype=float)
    small = x < 2.0
    xs = np.where(small, x, 0.0)
    series, term = np.zeros_like(x), np.ones_like(x)
    for j in range(1, 16):                      # sum (-1)^{j+1} x^{2j} / (2j (2j)!)
        term = term * (-xs * xs) / ((2 * j - 1) * (2 * j))
        series = series - term / (2 * j)
    si_ci = sici(np.where(small, 1.0, x))[1]
    large = np.euler_gamma + np.log(np.where(small, 1.0, x)) - si_ci
    return np.where(small, series, large)


def _F(x):
    r""":math:`F(x) = \int_0^x (e^{i\xi} - 1)/|\xi|\,d\xi` for real :math:`x`."""
    ax = np.abs(x)
    si = sici(ax)[0]
    return np.where(x >= 0, -_cin(ax), _cin(ax)) + 1j * si


def _symbol_inputs(k, s, interval):
    a, b = _interval(interval)
    k, s = np.broadcast_arrays(require_finite("k", k), require_finite("s", s))
    return a, b, k, s


def fourier_symbol_S(k, s, *, interval=(0.0, 1.0)):
    r"""Exact :math:`\Lambda_I(k, s) = e^{-iks} S_I[e^{iks}](s)` [thesis eq. D.3-D.4, D.6].

    .. math:: \Lambda_I = F(k(b - s)) - F(k(a - s)), \qquad s \in I:\ \
              \Lambda_I = -\operatorname{Cin}(k(s-a)) - \operatorname{Cin}(k(b-s))
              + i[\operatorname{Si}(k(b-s)) - \operatorname{Si}(k(s-a))],

    real ``k`` (negative ``k`` gives the complex conjugate), any finite ``s``;
    :math:`\operatorname{Cin}` by its power series below 2 (no cancellation).
    """
    a, b, k, s = _symbol_inputs(k, s, interval)
    ak = np.abs(k)
    lam = _F(ak * (b - s)) - _F(ak * (a - s))
    return np.where(k < 0, np.conj(lam), lam)[()]


def fourier_symbol_P(k, s, *, interval=(0.0, 1.0)):
    r"""Exact :math:`\Pi_I(k, s) = e^{-iks} P_I[e^{iks}](s)` (from :func:`P_closed_form`;
    cf. [thesis eq. D.5, D.7]).

    .. math:: \Pi_I = 2 q(\bar s - s) - q(b - s) - q(a - s), \qquad
              q(x) = \frac{e^{ikx} - 1}{x} = \frac{2i\sin(kx/2)\,e^{ikx/2}}{x}, \quad q(0) = ik,

    so for :math:`s \in I`, :math:`\Pi_I = 2ik - q(b-s) - q(a-s)`: the asymptotic
    :math:`2ik` plus terms bounded by :math:`2/(s-a) + 2/(b-s)`.
    """
    a, b, k, s = _symbol_inputs(k, s, interval)

    def q(x):
        zero = x == 0
        xs = np.where(zero, 1.0, x)
        return np.where(zero, 1j * k, 2j * np.sin(0.5 * k * x) * np.exp(0.5j * k * x) / xs)
    return (2.0 * q(np.clip(s, a, b) - s) - q(b - s) - q(a - s))[()]


def fourier_symbol_S_asymptotic(k, s, *, interval=(0.0, 1.0)):
    r"""Large-:math:`k` form of :math:`\Lambda_I(k, s)` [thesis eq. D.1, D.8, D.10, D.16].

    .. math:: \Lambda_I \approx -2\gamma - 2\ln|k| - \ln((s-a)(b-s)) \quad (a < s < b),
              \qquad \Lambda_I \approx \ln\frac{\min(|s-a|, |s-b|)}{\max(|s-a|, |s-b|)}
              \quad (s \notin [a, b]),

    error :math:`O(1/(|k|\Delta))`, :math:`\Delta` the distance of :math:`s` from the ends.
    (The thesis prints D.16 as :math:`+\ln((1-s)/(1/2-s))`; the sign is :math:`-`: the
    integrand is dominated by :math:`-e^{iks}/|s'-s|` there.) ``k != 0``, ``s`` not an end.
    """
    a, b, k, s = _symbol_inputs(k, s, interval)
    if np.any(k == 0):
        raise ValueError("k = 0.0 is outside the valid range: nonzero wavenumbers")
    if np.any((s == a) | (s == b)):
        raise ValueError(f"s is outside the valid range: not an end of the interval {(a, b)}")
    inside = (s > a) & (s < b)
    da, db = np.abs(s - a), np.abs(s - b)
    out = np.log(np.minimum(da, db) / np.maximum(da, db))
    ins = -2.0 * np.euler_gamma - 2.0 * np.log(np.abs(k)) - np.log(da * db)
    return np.where(inside, ins, out).astype(complex)[()]


def fourier_symbol_P_asymptotic(k, s, *, interval=(0.0, 1.0)):
    r"""Large-:math:`k` form of :math:`\Pi_I(k, s)` [thesis eq. D.2, D.9, D.11, D.18].

    .. math:: \Pi_I \approx 2ik \quad (a < s < b), \qquad \Pi_I \approx 0 \quad (s \notin [a, b]),

    exact error :math:`-q(b-s) - q(a-s)`, at most :math:`2/(s-a) + 2/(b-s)`
    (:func:`fourier_symbol_P`).
    """
    a, b, k, s = _symbol_inputs(k, s, interval)
    inside = (s > a) & (s < b)
    return np.where(inside, 2j * k, 0.0 + 0.0j)[()]


def half_interval_mean_symbol_S(k):
    r"""Half-interval symbol of :math:`S` averaged over :math:`s` [thesis eq. D.8, D.19, 4.62].

    .. math:: \bar\Lambda(k) = -2\gamma - 2\ln k + 2 + 2\ln 2 = -2\ln\left(\frac{k}{2}
              e^{-(1-\gamma)}\right),

    the average of :math:`\ln(s(1/2 - s))` over :math:`(0, 1/2)` being :math:`-2 - 2\ln 2`
    [eq. D.19]; with :math:`k \to 4\pi k` it is the :math:`-2\ln(2\pi k e^{-(1-\gamma)})`
    of [eq. 4.62]. ``k > 0``.
    """
    k = require_positive("k", k)
    return (-2.0 * (np.log(0.5 * k) - 1.0 + np.euler_gamma))[()]
