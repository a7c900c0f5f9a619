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
from collections.abc import Callable
from fractions import Fraction
from typing import Any

import numpy as np
from scipy.special import digamma, roots_legendre, sici

from theory.parameters import (
    ParameterTypeError,
    require_finite,
    require_integer,
    require_integers,
    require_positive,
)

__all__ = ["S", "P", "P_closed_form", "legendre_eigenvalue", "fourier_symbol_S",
           "fourier_symbol_P", "fourier_symbol_S_asymptotic", "fourier_symbol_P_asymptotic",
           "half_interval_mean_symbol_S", "DEFAULT_NODES", "MAX_NODES"]

#: Default Gauss–Legendre node count per side of ``s`` in :func:`S` and :func:`P`.
DEFAULT_NODES = 48
#: Largest node count per side (``nodes`` plus the wavenumber's share) :func:`S` and
#: :func:`P` accept: computing the Gauss-Legendre rule costs O(n^2) (0.5 s at the bound),
#: so |wavenumber| (b - a) is limited to about 2e4; the symbols of e^{iks} have closed
#: forms (:func:`fourier_symbol_S`, :func:`fourier_symbol_P`) for any wavenumber.
MAX_NODES = 10_000

Function = Callable[[np.ndarray], Any]


def _interval(interval: Any) -> tuple[float, float]:
    ends = require_finite("interval", interval)
    if ends.shape != (2,):
        raise ValueError(f"interval = {interval!r} is outside the valid range: a pair (a, b) "
                         "of finite reals with a < b")
    a, b = float(ends[0]), float(ends[1])
    with np.errstate(over="ignore"):
        length = b - a
    if not (a < b and math.isfinite(length)):
        raise ValueError(f"interval = {interval!r} is outside the valid range: (a, b) with "
                         "a < b and a finite length b - a")
    return a, b


def _callable(name: str, f: Any) -> Function:
    if not callable(f):
        raise ParameterTypeError(f"{name} = {f!r} is not callable (valid: a vectorized "
                                 "function of arc length)")
    return f


def _nodes(nodes: Any, wavenumber: Any, length: float) -> int:
    nodes = require_integer("nodes", nodes, 2, MAX_NODES)
    k = float(np.max(np.abs(require_finite("wavenumber", wavenumber)), initial=0.0))
    extra = 0.5 * k * length
    if nodes + extra > MAX_NODES:
        raise ValueError(f"wavenumber = {k!r} is outside the valid range: |wavenumber| (b - a)"
                         f" / 2 + nodes <= {MAX_NODES} (the quadrature needs that many nodes; "
                         "use fourier_symbol_S / fourier_symbol_P for e^{iks})")
    return nodes + math.ceil(extra)


def _split_quadrature(integrand: Callable[[np.ndarray, np.ndarray], np.ndarray], s: Any,
                      interval: Any, nodes: Any, wavenumber: Any) -> np.ndarray | complex:
    """Sum of Gauss–Legendre rules on [a, clip(s)] and [clip(s), b] for every s."""
    a, b = _interval(interval)
    s = require_finite("s", s)
    n = _nodes(nodes, wavenumber, b - a)
    x, w = roots_legendre(n)
    t, w = 0.5 * (x + 1.0), 0.5 * w                        # nodes and weights on [0, 1]
    sc = np.clip(s, a, b)[..., None]
    left, right = sc - a, b - sc
    sp = np.concatenate([a + left * t, sc + right * t], axis=-1)
    wts = np.concatenate([left * w, right * w], axis=-1)
    return np.sum(wts * integrand(s[..., None], sp), axis=-1)[()]


def S(g: Function, s: Any, *, interval: Any = (0.0, 1.0), nodes: int = DEFAULT_NODES,
      wavenumber: Any = 0.0) -> np.ndarray | complex:
    r"""Operator :math:`S_I[g](s)` by split Gauss–Legendre quadrature [thesis eq. 4.10, D.6].

    .. math:: S_I[g](s) = \int_a^b \frac{g(s') - g(s)}{|s' - s|}\,ds' .

    Parameters
    ----------
    g : callable
        Vectorized function of arc length (real or complex values).
    s : array_like
        Evaluation points, any finite values (points outside the interval are allowed,
        cf. [thesis eq. D.16]).
    interval : (a, b)
        The interval :math:`I`, finite with :math:`a < b`.
    nodes : int
        Base Gauss–Legendre node count per side of ``s``, in [2, :data:`MAX_NODES`].
    wavenumber : float
        The largest oscillation wavenumber of ``g`` (e.g. ``k`` for :math:`e^{iks}`); the
        rule uses ``nodes + ceil(|wavenumber| (b - a)/2)`` nodes on each side of ``s``
        (at most :data:`MAX_NODES`).

    Returns
    -------
    ndarray or scalar
        :math:`S_I[g](s)`, shape of ``s``.
    """
    g = _callable("g", g)

    def integrand(s0: np.ndarray, sp: np.ndarray) -> np.ndarray:
        d = np.abs(sp - s0)
        safe = np.where(d == 0, 1.0, d)          # zero-length side: weight 0, value 0
        return np.where(d == 0, 0.0, (g(sp) - g(s0)) / safe)
    return _split_quadrature(integrand, s, interval, nodes, wavenumber)


def P(g: Function, g_s: Function, s: Any, *, interval: Any = (0.0, 1.0),
      nodes: int = DEFAULT_NODES, wavenumber: Any = 0.0) -> np.ndarray | complex:
    r"""Operator :math:`P_I[g](s)` by split Gauss–Legendre quadrature [thesis eq. 4.10-4.11, D.7].

    .. math:: P_I[g](s) = \int_a^b \frac{\Delta g(s, s') - g_s(s')}{|s' - s|}\,ds', \qquad
              \Delta g(s, s') = \frac{g(s) - g(s')}{s - s'} .

    Same node rule as :func:`S`. :func:`P_closed_form` gives the same value without
    quadrature.

    Parameters
    ----------
    g, g_s : callable
        Vectorized function of arc length and its derivative.
    s : array_like
        Evaluation points, any finite values.
    interval, nodes, wavenumber
        As in :func:`S`.

    Returns
    -------
    ndarray or scalar
        :math:`P_I[g](s)`, shape of ``s``.
    """
    g, g_s = _callable("g", g), _callable("g_s", g_s)

    def integrand(s0: np.ndarray, sp: np.ndarray) -> np.ndarray:
        d = sp - s0
        zero = d == 0
        safe = np.where(zero, 1.0, d)
        dg = (g(sp) - g(s0)) / safe
        return np.where(zero, 0.0, (dg - g_s(sp)) / np.abs(safe))
    return _split_quadrature(integrand, s, interval, nodes, wavenumber)


def P_closed_form(g: Function, g_s: Function, s: Any, *,
                  interval: Any = (0.0, 1.0)) -> np.ndarray | complex:
    r"""Exact :math:`P_I[g](s)` from values of :math:`g` (derived here; not printed in the thesis).

    .. math:: P_I[g](s) = 2\,\Delta g(s, \bar s) - \Delta g(s, b) - \Delta g(s, a),
              \qquad \bar s = \min(\max(s, a), b), \quad \Delta g(s, s) = g_s(s),

    because :math:`(\Delta g - g_s(s'))/|s'-s| = -\operatorname{sign}(s'-s)\,
    \partial_{s'}\Delta g(s, s')`. For :math:`s \in I`:
    :math:`P_I[g] = 2g_s(s) - \frac{g(b) - g(s)}{b - s} - \frac{g(s) - g(a)}{s - a}`.

    Parameters
    ----------
    g, g_s : callable
        Vectorized function of arc length and its derivative.
    s : array_like
        Evaluation points, any finite values.
    interval : (a, b)
        The interval, finite with :math:`a < b`.

    Returns
    -------
    ndarray or scalar
        :math:`P_I[g](s)`, shape of ``s``.
    """
    g, g_s = _callable("g", g), _callable("g_s", g_s)
    a, b = _interval(interval)
    s = require_finite("s", s)

    def dg(end: np.ndarray) -> np.ndarray:
        d = end - s
        zero = d == 0
        return np.where(zero, g_s(s), (g(np.where(zero, s, end)) - g(s)) / np.where(zero, 1.0, d))
    return (2.0 * dg(np.clip(s, a, b)) - dg(np.full_like(s, b)) - dg(np.full_like(s, a)))[()]


_H_TABLE = np.array([float(sum((Fraction(1, i) for i in range(1, n + 1)), Fraction(0)))
                     for n in range(65)])


def legendre_eigenvalue(n: Any) -> np.ndarray | float:
    r"""Eigenvalue of :math:`S` on the shifted Legendre polynomial :math:`\mathcal L_n` [Götz 2000;
    thesis section 4.3.1, after eq. 4.21].

    .. math:: S[\mathcal L_n] = \lambda_n \mathcal L_n, \qquad
              \lambda_n = -2\sum_{i=1}^{n} \frac1i = -2 H_n = -2(\psi(n+1) + \gamma),

    correctly rounded :math:`H_n` for :math:`n \le 64`, the digamma form beyond.

    Parameters
    ----------
    n : int or array_like of int
        Polynomial degrees, integers in :math:`[0, 10^{15}]` (bools, complex and
        non-integral values raise).

    Returns
    -------
    float or ndarray
        :math:`\lambda_n`, shape of ``n``.
    """
    nf = require_integers("n", n, 0).astype(float)
    small = nf <= 64
    h = np.where(small, _H_TABLE[np.where(small, nf, 0).astype(int)],
                 digamma(np.where(small, 1.0, nf) + 1.0) + np.euler_gamma)
    return (-2.0 * h)[()]


def _cin(x: np.ndarray) -> np.ndarray:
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


def _F(x: np.ndarray) -> np.ndarray:
    r""":math:`F(x) = \int_0^x (e^{i\xi} - 1)/|\xi|\,d\xi` for real :math:`x`."""
    ax = np.abs(x)
    si = sici(ax)[0]
    return np.where(x >= 0, -_cin(ax), _cin(ax)) + 1j * si


def _symbol_inputs(k: Any, s: Any, interval: Any) -> tuple[float, float, np.ndarray,
                                                            np.ndarray]:
    """Validated ``a, b, k, s`` (broadcast); the phases :math:`k(s - a)`, :math:`k(b - s)`
    must be finite floats."""
    a, b = _interval(interval)
    k, s = np.broadcast_arrays(require_finite("k", k), require_finite("s", s))
    with np.errstate(over="ignore"):
        phase = np.abs(k) * np.maximum(np.abs(s - a), np.abs(b - s))
    if not np.all(np.isfinite(phase)):
        i = np.flatnonzero(~np.isfinite(phase))[0]
        raise ValueError(f"k = {float(k.flat[i])!r}, s = {float(s.flat[i])!r}: the phase "
                         "|k| max(|s - a|, |b - s|) is outside the valid range (finite "
                         "floats, below 1.8e308)")
    return a, b, k, s


def fourier_symbol_S(k: Any, s: Any, *, interval: Any = (0.0, 1.0)) -> np.ndarray | complex:
    r"""Exact :math:`\Lambda_I(k, s) = e^{-iks} S_I[e^{iks}](s)` [thesis eq. D.3-D.4, D.6].

    .. math:: \Lambda_I = F(k(b - s)) - F(k(a - s)), \qquad s \in I:\ \
              \Lambda_I = -\operatorname{Cin}(k(s-a)) - \operatorname{Cin}(k(b-s))
              + i[\operatorname{Si}(k(b-s)) - \operatorname{Si}(k(s-a))],

    with :math:`\operatorname{Cin}` by its power series below 2 (no cancellation). Where
    all phases are small, :math:`|k|\max(|s-a|, |b-s|) < 1`, the Taylor series in
    :math:`k`, :math:`\Lambda_I = \sum_{n\ge1}(ik)^n[\operatorname{sign}(b-s)(b-s)^n
    - \operatorname{sign}(a-s)(a-s)^n]/(n\,n!)`, with the bracket summed as terms of one
    sign, keeps full relative accuracy (e.g. near the midpoint, where
    :math:`\operatorname{Im}\Lambda_I \approx k(a + b - 2s)` is a difference of two
    :math:`\operatorname{Si}`). Far outside the interval (distance
    :math:`d \gg b - a`, :math:`|k| d > 1`) :math:`\Lambda_I \approx -(b-a)/d` is a
    difference of :math:`O(1)` terms: the absolute error is about :math:`10^{-15}`. The
    phases :math:`k(s-a)`, :math:`k(b-s)` are rounded to floats, so for
    :math:`|k|(b - a) \gtrsim 10^{15}` the oscillating parts carry no correct digits
    (the result stays finite).

    Parameters
    ----------
    k : array_like
        Real wavenumbers (negative ``k`` gives the complex conjugate).
    s : array_like
        Finite arc lengths (inside or outside the interval), broadcast with ``k``.
    interval : (a, b)
        The interval, finite with :math:`a < b`.

    Returns
    -------
    complex or ndarray
        :math:`\Lambda_I(k, s)`.

    Raises
    ------
    ValueError
        Naming the parameter; also if a phase :math:`|k|\,|s - a|` overflows.
    """
    a, b, k, s = _symbol_inputs(k, s, interval)
    small, T = _small_phase(k, s, a, b)
    series = _series_S(np.where(small, k, 0.0), T)
    ak = np.where(small, 0.0, np.abs(k))
    lam = _F(ak * (b - s)) - _F(ak * (a - s))
    return np.where(small, series, np.where(k < 0, np.conj(lam), lam))[()]


#: Terms of the Taylor series of Lambda_I and Pi_I in powers of k, used when
#: |k| max(|s - a|, |b - s|) < 1 (term n is below 1/n!, so 24 terms leave < 1e-24).
_SERIES_TERMS = 24


def _expm1i(y: np.ndarray) -> np.ndarray:
    r""":math:`e^{iy} - 1 = -2\sin^2(y/2) + i\sin y`, without cancellation at small y."""
    return -2.0 * np.sin(0.5 * y) ** 2 + 1j * np.sin(y)


def _over(z: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``z / x`` for complex ``z`` and real ``x``, part by part (numpy's complex division
    overflows in its scaling for subnormal ``x`` even when the quotient is small)."""
    return z.real / x + 1j * (z.imag / x)


def _two_ik(k: np.ndarray) -> np.ndarray:
    """:math:`2ik`, ``inf`` (not an error) where :math:`2|k|` exceeds the float range."""
    with np.errstate(over="ignore"):
        return 2j * k


def _signed_power_differences(yA: np.ndarray, yB: np.ndarray, ymid: np.ndarray,
                              yL: np.ndarray, inside: np.ndarray) -> np.ndarray:
    r""":math:`k^n T_n = \operatorname{sign}(B)(kB)^n - \operatorname{sign}(A)(kA)^n`,
    :math:`n = 1 \dots` ``_SERIES_TERMS``, as sums of terms of one sign.

    Arguments are the phases :math:`y_A = kA`, :math:`y_B = kB`, :math:`y_{mid} = k(A + B)`,
    :math:`y_L = kL` (:math:`|y| < 1`, so no power overflows whatever :math:`A, B`), with
    :math:`A = a - s`, :math:`B = b - s`, :math:`L = b - a`. With
    :math:`S_n(x, z) = (x^n - z^n)/(x - z) = \sum_{i<n} x^i z^{n-1-i}`: inside
    (:math:`A \le 0 \le B`) :math:`T_n = B^n + A^n`, which is :math:`(A + B) S_n(B, -A)`
    for odd :math:`n`; for :math:`s < a`, :math:`T_n = L S_n(B, A)`; for :math:`s > b`,
    :math:`T_n = -L S_n(B, A)`. The caller computes :math:`A + B = (a + b) - 2s` without
    rounding :math:`A` and :math:`B` first (exact near the midpoint); ``inside`` is
    :math:`A \le 0 \le B`. The same sums give :math:`k^n T_n` for either sign of
    :math:`k`.
    """
    z = np.where(inside, -yA, yA)
    out = np.empty((_SERIES_TERMS,) + yA.shape)
    S_n, z_n, B_n, A_n = (np.ones_like(yA) for _ in range(4))
    for n in range(1, _SERIES_TERMS + 1):
        if n > 1:
            S_n = yB * S_n + z_n                  # S_n = B S_{n-1} + z^{n-1}
        z_n, B_n, A_n = z_n * z, B_n * yB, A_n * yA
        T_in = ymid * S_n if n % 2 else B_n + A_n
        out[n - 1] = np.where(inside, T_in, yL * S_n)
    return out


def _small_phase(k: np.ndarray, s: np.ndarray, a: float,
                 b: float) -> tuple[np.ndarray, np.ndarray]:
    """Mask of small phases |k| max(|A|, |B|) < 1 and k^n T_n there (zeros elsewhere)."""
    A, B = a - s, b - s
    small = np.abs(k) * np.maximum(np.abs(A), np.abs(B)) < 1.0
    ks = np.where(small, k, 0.0)
    # outside: T_n = +-L S_n(B, A) with the sign of B (s < a: +); k L carries it below
    yL = ks * np.where(B > 0, b - a, a - b)
    inside = (A <= 0) & (B >= 0)
    mid = (a + b) - 2.0 * np.where(inside, s, 0.0)         # only used inside: no overflow
    T = _signed_power_differences(ks * A, ks * B, ks * mid, yL, inside)
    return small, T


def _series_S(k: np.ndarray, T: np.ndarray) -> np.ndarray:
    r""":math:`\Lambda_I = \sum_{n\ge1} i^n (k^n T_n)/(n\,n!)` (from
    :math:`F(x) = \operatorname{sign}(x)\sum_{n\ge1} i^n x^n/(n\,n!)`)."""
    total = np.zeros(k.shape, dtype=complex)
    for n in range(1, _SERIES_TERMS + 1):
        total = total + (1j**n / (n * math.factorial(n))) * T[n - 1]
    return total


def _series_P(k: np.ndarray, T: np.ndarray) -> np.ndarray:
    r""":math:`\Pi_I = -ik\sum_{m\ge1} i^m (k^m T_m)/(m+1)!` (from
    :math:`q(x) = ik\sum_{m\ge0}(ikx)^m/(m+1)!`; the :math:`m = 0` terms cancel exactly and
    :math:`2\bar d^m - B^m - A^m = -T_m`)."""
    total = np.zeros(k.shape, dtype=complex)
    for m in range(1, _SERIES_TERMS + 1):
        total = total + (1j**m / math.factorial(m + 1)) * T[m - 1]
    return -1j * k * total


def fourier_symbol_P(k: Any, s: Any, *, interval: Any = (0.0, 1.0)) -> np.ndarray | complex:
    r"""Exact :math:`\Pi_I(k, s) = e^{-iks} P_I[e^{iks}](s)` (from :func:`P_closed_form`;
    cf. [thesis eq. D.5, D.7]).

    .. math:: \Pi_I = 2 q(\bar s - s) - q(b - s) - q(a - s), \qquad
              q(x) = \frac{e^{ikx} - 1}{x}, \quad q(0) = ik,

    so for :math:`s \in I`, :math:`\Pi_I = 2ik - q(b-s) - q(a-s)`: the asymptotic
    :math:`2ik` plus terms bounded by :math:`2/(s-a) + 2/(b-s)`.

    Evaluation without cancellation, with :math:`A = a - s`, :math:`B = b - s`,
    :math:`L = b - a`:

    * :math:`|k|\max(|A|, |B|) < 1`: the Taylor series in :math:`k`,
      :math:`\Pi_I = ik\sum_{m \ge 1}(ik)^m(2\bar d^m - B^m - A^m)/(m+1)!`, whose
      :math:`m = 0` terms :math:`ik` cancel exactly and whose coefficients are sums of
      terms of one sign (e.g. :math:`\Pi_I = k^2(A + B)/2 + ik^3(A^2 + B^2)/6 + \dots`
      inside; :math:`ik^3/12` at the midpoint of :math:`[0, 1]`);
    * otherwise, inside: :math:`\Pi_I = 2ik - q(B) - q(A)` with
      :math:`q(x) = (e^{ikx} - 1)/x`, :math:`e^{iy} - 1 = -2\sin^2(y/2) + i\sin y`;
      outside (:math:`s < a`; the sign flips for :math:`s > b`):
      :math:`\Pi_I = q(A) - q(B) = \frac{L(e^{ikA} - 1)}{AB}
      - \frac{e^{ikA}(e^{ikL} - 1)}{B}`, which does not cancel far from the interval.

    Phases beyond :math:`10^{15}` carry no correct digits (as in :func:`fourier_symbol_S`);
    :math:`2ik` is ``inf`` for :math:`|k| > 9\times10^{307}`, where it exceeds the float
    range.

    Parameters
    ----------
    k : array_like
        Real wavenumbers.
    s : array_like
        Finite arc lengths (inside or outside the interval), broadcast with ``k``.
    interval : (a, b)
        The interval, finite with :math:`a < b`.

    Returns
    -------
    complex or ndarray
        :math:`\Pi_I(k, s)`.

    Raises
    ------
    ValueError
        Naming the parameter; also if a phase :math:`|k|\,|s - a|` overflows.
    """
    a, b, k, s = _symbol_inputs(k, s, interval)
    A, B, L = a - s, b - s, b - a
    small, T = _small_phase(k, s, a, b)
    series = _series_P(np.where(small, k, 0.0), T)
    inside = (A <= 0) & (B >= 0)
    # q(x) with x = 0 replaced by 1 where it does not matter (the series or the other side)
    Ax = np.where(A == 0, 1.0, A)
    Bx = np.where(B == 0, 1.0, B)
    qA, qB = _over(_expm1i(k * Ax), Ax), _over(_expm1i(k * Bx), Bx)
    closed_in = _two_ik(k) - np.where(B == 0, 1j * k, qB) - np.where(A == 0, 1j * k, qA)
    # outside: q(N) - q(F) = (F - N)(e^{ikN} - 1)/(N F) - e^{ikN}(e^{ik(F - N)} - 1)/F, with
    # N, F the signed distances to the near and far ends (s < a: N = A, F - N = L)
    near, far = np.where(B > 0, Ax, Bx), np.where(B > 0, Bx, Ax)
    gap = np.where(B > 0, L, -L)
    closed_out = (_over(_over(gap * _expm1i(k * near), near), far)
                  - _over(np.exp(1j * k * near) * _expm1i(k * gap), far))
    closed = np.where(inside, closed_in, closed_out)
    return np.where(small, series, closed)[()]


def fourier_symbol_S_asymptotic(k: Any, s: Any, *,
                                interval: Any = (0.0, 1.0)) -> np.ndarray | complex:
    r"""Large-:math:`k` form of :math:`\Lambda_I(k, s)` [thesis eq. D.1, D.8, D.10, D.16].

    .. math:: \Lambda_I \approx -2\gamma - 2\ln|k| - \ln((s-a)(b-s)) \quad (a < s < b),
              \qquad \Lambda_I \approx \ln\frac{\min(|s-a|, |s-b|)}{\max(|s-a|, |s-b|)}
              \quad (s \notin [a, b]),

    error :math:`O(1/(|k|\Delta))`, :math:`\Delta` the distance of :math:`s` from the ends.
    (The thesis prints D.16 as :math:`+\ln((1-s)/(1/2-s))`; the sign is :math:`-`: the
    integrand is dominated by :math:`-e^{iks}/|s'-s|` there.)

    Parameters
    ----------
    k : array_like
        Real nonzero wavenumbers.
    s : array_like
        Finite arc lengths, not an end of the interval.
    interval : (a, b)
        The interval, finite with :math:`a < b`.

    Returns
    -------
    complex or ndarray
        The asymptotic :math:`\Lambda_I` (real-valued, complex dtype).
    """
    a, b, k, s = _symbol_inputs(k, s, interval)
    if np.any(k == 0):
        raise ValueError("k = 0.0 is outside the valid range: nonzero wavenumbers")
    if np.any((s == a) | (s == b)):
        raise ValueError(f"s is outside the valid range: not an end of the interval {(a, b)}")
    inside = (s > a) & (s < b)
    da, db = np.abs(s - a), np.abs(s - b)
    out = np.log(np.minimum(da, db)) - np.log(np.maximum(da, db))
    ins = -2.0 * np.euler_gamma - 2.0 * np.log(np.abs(k)) - np.log(da) - np.log(db)
    return np.where(inside, ins, out).astype(complex)[()]


def fourier_symbol_P_asymptotic(k: Any, s: Any, *,
                                interval: Any = (0.0, 1.0)) -> np.ndarray | complex:
    r"""Large-:math:`k` form of :math:`\Pi_I(k, s)` [thesis eq. D.2, D.9, D.11, D.18].

    .. math:: \Pi_I \approx 2ik \quad (a < s < b), \qquad \Pi_I \approx 0 \quad (s \notin [a, b]),

    exact error :math:`-q(b-s) - q(a-s)`, at most :math:`2/(s-a) + 2/(b-s)`
    (:func:`fourier_symbol_P`).

    Parameters
    ----------
    k : array_like
        Real wavenumbers.
    s : array_like
        Finite arc lengths.
    interval : (a, b)
        The interval, finite with :math:`a < b`.

    Returns
    -------
    complex or ndarray
        :math:`2ik` inside the interval (``inf`` where it exceeds the float range), 0
        outside.
    """
    a, b, k, s = _symbol_inputs(k, s, interval)
    inside = (s > a) & (s < b)
    return np.where(inside, _two_ik(k), 0.0 + 0.0j)[()]


def half_interval_mean_symbol_S(k: Any) -> np.ndarray | float:
    r"""Half-interval symbol of :math:`S` averaged over :math:`s` [thesis eq. D.8, D.19, 4.62].

    .. math:: \bar\Lambda(k) = -2\gamma - 2\ln k + 2 + 2\ln 2 = -2\ln\left(\frac{k}{2}
              e^{-(1-\gamma)}\right),

    the average of :math:`\ln(s(1/2 - s))` over :math:`(0, 1/2)` being :math:`-2 - 2\ln 2`
    [eq. D.19]; with :math:`k \to 4\pi k` it is the :math:`-2\ln(2\pi k e^{-(1-\gamma)})`
    of [eq. 4.62].

    Parameters
    ----------
    k : array_like
        Positive finite wavenumbers.

    Returns
    -------
    float or ndarray
        :math:`\bar\Lambda(k)`, shape of ``k``.
    """
    k = require_positive("k", k)
    return (-2.0 * (np.log(k) - math.log(2.0) - 1.0 + np.euler_gamma))[()]
