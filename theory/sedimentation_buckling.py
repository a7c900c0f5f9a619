r"""Buckling of a very flexible sedimenting filament: Fourier linear stability [thesis 4.4.1].

Scene: the spheroidal filament of :mod:`theory.sedimentation` (:math:`r = 2\sqrt{s(1-s)}`,
:math:`F_g = -6s(1-s)\hat{\boldsymbol y}`, arc length :math:`s \in [0, 1]`, :math:`s = 0`
trailing), now with a small elasto-gravitation number :math:`\beta`. The straight vertical
filament settles at the speed :math:`U = 2(c-1)` with the tension
:math:`T_0 = s(1-s)(1-2s)` [thesis eq. 4.47-4.49]: tensile on the trailing half, compressive
on the leading half. A small transverse perturbation :math:`u(s, t)\hat{\boldsymbol x}`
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

With the large-wavenumber symbols of :math:`S` and :math:`P` [thesis appendix D] the modes
evolve by :math:`\hat u' = M\hat u` [eq. 4.62], and a single mode grows at the rate
:math:`\sigma(k)` of [eq. 4.63-4.67]: the leading half buckles for :math:`k < k^*`.

Erratum: the printed (4.60) has :math:`8(\frac1{15}(4\pi k)^4 - 2\pi i k)`, i.e.
:math:`-16\pi i k` where the derivation (the term :math:`2B_s u_{sss}`, with
:math:`2\int_0^{1/2} B_s\,ds = 2`) gives :math:`-4i(4\pi k)^3`; it propagates to the
imaginary parts (wave speeds) of (4.65) and (4.67), not to the real parts.
The off-diagonal terms (4.58), (4.61) agree with the derivation.
``stiffness`` is ``"uniform-material"`` (:math:`B = 16s^2(1-s)^2`) or ``"constant"``
(:math:`B = 1`). The eigenmodes of the local theory on the whole filament [thesis 4.4.2]
are in :mod:`theory.eigen.sedimentation`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from theory.parameters import (
    INTEGER_MAX,
    STIFFNESS_PROFILES,
    ParameterTypeError,
    log_slenderness,
    require_broadcastable,
    require_choice,
    require_in_range,
    require_integers,
    require_positive,
)
from theory.sedimentation import require_beta

__all__ = [
    "HALVES", "GROWTH_RATE_FORMS",
    "base_state_speed", "base_state_tension",
    "tension_coupling", "bending_coupling", "tension_coupling_printed",
    "bending_coupling_printed", "evolution_matrix", "growth_rate", "critical_wavenumber",
    "most_unstable_wavenumber", "critical_beta", "max_growth_wavenumber",
]

#: The two half filaments, as arc-length intervals: trailing (T_0 > 0), leading (T_0 < 0).
HALVES = {"trailing": (0.0, 0.5), "leading": (0.5, 1.0)}
#: The forms of :func:`growth_rate`.
GROWTH_RATE_FORMS = ("full", "approximate", "printed-full", "printed-approximate")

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


def base_state_speed(epsilon: ArrayLike) -> np.ndarray | float:
    r"""Settling speed of the straight vertical filament [thesis eq. 4.47].

    .. math:: U = 2(c - 1) \quad (\text{along } -\hat{\boldsymbol y}),
              \qquad c = \ln(1/\epsilon^2).

    Parameters
    ----------
    epsilon : array_like
        Aspect ratio in (0, 0.5).

    Returns
    -------
    numpy.ndarray or float
        :math:`U`, the shape of ``epsilon``.
    """
    return (2.0 * (np.asarray(log_slenderness(epsilon)) - 1.0))[()]


def base_state_tension(s: ArrayLike) -> np.ndarray | float:
    r"""Base-state tension of the vertical filament, s = 0 trailing [thesis eq. 4.49].

    .. math:: T_0(s) = s (1 - s)(1 - 2s),

    tensile on the trailing half, compressive on the leading half.

    Parameters
    ----------
    s : array_like
        Arc length in [0, 1].

    Returns
    -------
    numpy.ndarray or float
        :math:`T_0(s)`, the shape of ``s``.
    """
    s = require_in_range("s", s, 0.0, 1.0, low_open=False, high_open=False)
    return (s * (1.0 - s) * (1.0 - 2.0 * s))[()]


def _require_half(half):
    return require_choice("half", half, tuple(HALVES))


def _require_stiffness(stiffness):
    return require_choice("stiffness", stiffness, STIFFNESS_PROFILES)


def _require_integers(name, value):
    """Integer mode indices, |value| <= INTEGER_MAX (1e15, exact in floating point), as floats."""
    return require_integers(name, value, -INTEGER_MAX, INTEGER_MAX,
                            why="Fourier mode indices").astype(float)


def _complex(re, im):
    """re + i im elementwise without ``1j * inf = nan + inf j``."""
    out = np.empty(np.broadcast_shapes(np.shape(re), np.shape(im)), dtype=complex)
    out.real, out.imag = re, im
    return out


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
    a, b = HALVES[_require_half(half)]
    k, m = _require_integers("k", k), _require_integers("m", m)
    shape = require_broadcastable(k=k, m=m)
    k, m = np.broadcast_to(k, shape), np.broadcast_to(m, shape)
    out = np.zeros(k.shape, dtype=complex)
    for j, cj in _OPERATORS[operator].items():
        out = out + (4j * np.pi * m) ** j * _half_moment(cj, m - k, a, b)
    return (2.0 * out)[()]


def tension_coupling(k: ArrayLike, m: ArrayLike, half: str) -> np.ndarray | complex:
    r"""Coupling :math:`a_{km}` of the tension term [thesis eq. 4.57-4.58; derived].

    .. math:: a_{km} = 2\int_{half} (T_0 u_s)_s\, e^{-4\pi i k s}\,ds, \quad
              u = e^{4\pi i m s}, \quad T_0 = s(1-s)(1-2s);

    :math:`a_{kk} = \mp\pi^2 k^2` and for trailing :math:`m \ne k`
    :math:`a_{km} = 3km(\pi(m-k) - i)/(\pi(m-k)^3)`, as printed (4.58).

    Parameters
    ----------
    k, m : array_like
        Integer mode indices (broadcast), :math:`|k|, |m| \le 10^{15}`.
    half : {"trailing", "leading"}
        The half filament.

    Returns
    -------
    numpy.ndarray or complex
        :math:`a_{km}`, the broadcast shape of ``k`` and ``m``.
    """
    return _coupling("tension", k, m, half)


def bending_coupling(k: ArrayLike, m: ArrayLike, half: str,
                     stiffness: str) -> np.ndarray | complex:
    r"""Coupling :math:`b_{km}` of the bending term [thesis eq. 4.57, 4.59-4.61; derived].

    .. math:: b_{km} = 2\int_{half} (B u_{ss})_{ss}\, e^{-4\pi i k s}\,ds, \quad
              u = e^{4\pi i m s};

    ``"constant"``: :math:`(4\pi k)^4\delta_{km}` [4.59]; ``"uniform-material"``
    (:math:`B = 16s^2(1-s)^2`): diagonal :math:`\frac8{15}(4\pi k)^4 \mp 4i(4\pi k)^3`
    (printed (4.60) has :math:`-16\pi i k`: erratum), off-diagonal :math:`-C(k, m)` of (4.61)
    on the trailing half.

    Parameters
    ----------
    k, m : array_like
        Integer mode indices (broadcast), :math:`|k|, |m| \le 10^{15}`.
    half : {"trailing", "leading"}
        The half filament.
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    numpy.ndarray or complex
        :math:`b_{km}`, the broadcast shape of ``k`` and ``m``.
    """
    return _coupling(_require_stiffness(stiffness), k, m, half)


def tension_coupling_printed(k: ArrayLike, m: ArrayLike) -> np.ndarray | complex:
    r"""(4.58) as printed, trailing half [thesis eq. 4.58].

    .. math:: a_{kk} = -(\pi k)^2, \qquad
              a_{km} = \frac{3km(-i + (m-k)\pi)}{\pi(m-k)^3} \quad (m \ne k).

    Parameters
    ----------
    k, m : array_like
        Integer mode indices (broadcast), :math:`|k|, |m| \le 10^{15}`.

    Returns
    -------
    numpy.ndarray or complex
        The printed :math:`a_{km}`.
    """
    k, m = _require_integers("k", k), _require_integers("m", m)
    shape = require_broadcastable(k=k, m=m)
    k, m = np.broadcast_to(k, shape), np.broadcast_to(m, shape)
    d = np.where(m == k, 1.0, m - k)
    return np.where(m == k, -(np.pi * k) ** 2 + 0j,
                    3 * k * m * (-1j + d * np.pi) / (np.pi * d**3))[()]


def bending_coupling_printed(k: ArrayLike, m: ArrayLike) -> np.ndarray | complex:
    r"""(4.60)-(4.61) as printed, :math:`B = 16 s^2(1-s)^2`, trailing half [thesis eq. 4.60-4.61].

    .. math:: b_{kk} = 8\left(\tfrac1{15}(4\pi k)^4 - 2\pi i k\right), \qquad
              b_{km} = -C(k, m) = -128\left[m^4\frac{3 + 3i(m-k)\pi + i(m-k)^3\pi^3}{(m-k)^4}
              - 3m^2(m+k)\frac{1 + i(m-k)\pi}{(m-k)^3}\right].

    Parameters
    ----------
    k, m : array_like
        Integer mode indices (broadcast), :math:`|k|, |m| \le 10^{15}`.

    Returns
    -------
    numpy.ndarray or complex
        The printed :math:`b_{km}`.
    """
    k, m = _require_integers("k", k), _require_integers("m", m)
    shape = require_broadcastable(k=k, m=m)
    k, m = np.broadcast_to(k, shape), np.broadcast_to(m, shape)
    d = np.where(m == k, 1.0, m - k)
    C = 128 * (m**4 * (3 + 3j * d * np.pi + 1j * d**3 * np.pi**3) / d**4
               - 3 * m**2 * (m + k) * (1 + 1j * d * np.pi) / d**3)
    return np.where(m == k, 8 * ((4 * np.pi * k) ** 4 / 15 - 2j * np.pi * k), -C)[()]


def evolution_matrix(wavenumbers: ArrayLike, beta: float, epsilon: float = 0.01, *,
                     half: str, stiffness: str) -> np.ndarray:
    r"""Matrix :math:`M` of :math:`\hat u' = M\hat u` on a truncated set of modes [thesis eq. 4.62].

    .. math:: \hat u_k' = (c+1)(a_k - \beta b_k) + (c-1)4\pi i k\hat u_k
              - 2\ln(2\pi |k| e^{-(1-\gamma)})(a_k - \beta b_k + 4\pi i k \hat u_k),

    i.e. :math:`S \approx \bar\Lambda(4\pi|k|)` (eq. D.8 averaged by D.19; see
    :func:`theory.operators.half_interval_mean_symbol_S`) and :math:`P[u] \approx 2u_s`,
    with the derived couplings :func:`tension_coupling`, :func:`bending_coupling`.
    Evaluated as :math:`M_{km} = (c + 1 + \lambda_k)(a_{km} - \beta b_{km})
    + (c - 1 + \lambda_k)\,4\pi i k\,\delta_{km}` with real and imaginary parts apart, so an
    entry that overflows is +-inf, not nan.

    Parameters
    ----------
    wavenumbers : array_like
        1-D, non-empty, nonzero integer mode indices (the log needs :math:`k \ne 0`).
    beta : float
        Elasto-gravitation number, :math:`0 < \beta < \infty` (scalar).
    epsilon : float
        Aspect ratio in (0, 0.5) (scalar).
    half : {"trailing", "leading"}
        The half filament.
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    numpy.ndarray
        Complex matrix of shape ``(n, n)``, rows and columns in the order of ``wavenumbers``.
    """
    ks = _require_integers("wavenumbers", wavenumbers)
    if ks.ndim != 1 or ks.size == 0 or np.any(ks == 0):
        raise ValueError(f"wavenumbers = {wavenumbers!r} is outside the valid range: "
                         "a non-empty 1-D array of nonzero integers")
    if np.ndim(require_beta(beta)) != 0:
        raise ParameterTypeError(f"beta = {beta!r} must be a scalar in (0, inf)")
    beta = float(beta)
    c = log_slenderness(epsilon)
    if np.ndim(c) != 0:
        raise ParameterTypeError(f"epsilon = {epsilon!r} must be a scalar")
    K, Mm = np.meshgrid(ks, ks, indexing="ij")
    a = tension_coupling(K, Mm, half)
    b = bending_coupling(K, Mm, half, stiffness)
    lam = -2.0 * np.log(2.0 * np.pi * np.abs(ks) * np.exp(np.euler_gamma - 1.0))
    with np.errstate(over="ignore"):          # +-inf entries are exact overflows
        el_re, el_im = a.real - beta * b.real, a.imag - beta * b.imag
        f_el = (c + 1.0 + lam)[:, None]
        m_re = f_el * el_re
        m_im = f_el * el_im + np.diag((c - 1.0 + lam) * 4.0 * np.pi * ks)
    return _complex(m_re, m_im)


def growth_rate(k: ArrayLike, beta: ArrayLike, epsilon: ArrayLike = 0.01, *, half: str,
                stiffness: str, form: str = "full") -> np.ndarray | complex:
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

    Evaluation: with :math:`q = 4\pi k`, :math:`\tilde\beta = \beta` (B = 1) or
    :math:`8\beta/15` and the log factors :math:`L_t, L_a`,

    .. math:: \operatorname{Re}\sigma = -L_t\,k^2\left(\pm\pi^2 + (\tilde\beta^{1/2} q^2)^2
              \right), \qquad
              \operatorname{Im}\sigma = q\left(L_a \pm 4\beta q^2 L_t\right)

    (the :math:`4\beta q^2` term only for :math:`B = 16s^2(1-s)^2`; :math:`4\beta` in the
    printed forms), the real and imaginary parts apart: no intermediate overflows unless
    the result does (then it is +-inf), and no ``inf * 0 = nan``.
    Validity: :math:`1 \ll k` (Fourier asymptotics) and :math:`\epsilon k \ll 1`; the
    logarithmic factors change sign at :math:`\epsilon k \approx 0.40` (full) and
    :math:`\epsilon k = 1` (approximate), beyond which the formulas are evaluated but
    meaningless.

    Parameters
    ----------
    k : array_like
        Wavenumber, :math:`k > 0` (finite).
    beta : array_like
        Elasto-gravitation number, :math:`0 < \beta < \infty`.
    epsilon : array_like
        Aspect ratio in (0, 0.5).
    half : {"trailing", "leading"}
        The half filament.
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.
    form : {"full", "approximate", "printed-full", "printed-approximate"}
        Which formula (see above); ``"printed-full"`` exists for the trailing half only.

    Returns
    -------
    numpy.ndarray or complex
        :math:`\sigma(k)`, broadcast over ``k``, ``beta``, ``epsilon``.
    """
    k = require_positive("k", k)
    beta = require_beta(beta)
    c = log_slenderness(epsilon)
    half, stiffness = _require_half(half), _require_stiffness(stiffness)
    require_choice("form", form, GROWTH_RATE_FORMS)
    require_broadcastable(k=k, beta=beta, epsilon=c)
    if form == "printed-full" and half == "leading":
        raise ValueError("form = 'printed-full' is not one of the forms printed for the "
                         "leading half: use 'full' or 'printed-approximate' [thesis 4.66-4.67]")
    sgn = 1.0 if half == "trailing" else -1.0
    lnk2 = 2.0 * np.log(k)
    if form in ("full", "printed-full"):
        ln_t, ln_a = c - lnk2 - _LOG_DROPPED_TENSION, c - lnk2 - _LOG_DROPPED_ADVECTION
    else:
        ln_t = ln_a = c - lnk2
    with np.errstate(over="ignore"):          # +-inf results are exact overflows
        q = 4.0 * np.pi * k
        root_bt = np.sqrt(beta if stiffness == "constant" else 8.0 / 15.0 * beta)
        bracket = sgn * np.pi**2 + (root_bt * q * (4.0 * np.pi)) ** 2   # (beta Re b - a) / k^2
        re = -ln_t * (k * (k * bracket))
        if stiffness == "constant":
            im = q * ln_a
        elif form.startswith("printed"):
            im = q * (ln_a + sgn * 4.0 * beta * ln_t)
        else:
            im = q * (ln_a + sgn * 4.0 * (np.sqrt(beta) * q) ** 2 * ln_t)
    return _complex(re, im)[()]


def _reduced_beta(beta, stiffness):
    scale = 1.0 if _require_stiffness(stiffness) == "constant" else 8.0 / 15.0
    return scale * require_beta(beta)


def critical_wavenumber(beta: ArrayLike, stiffness: str,
                        half: str = "leading") -> np.ndarray | float:
    r"""Critical wavenumber :math:`k^*` of the leading half [thesis 4.4.1, after eq. 4.67].

    .. math:: \operatorname{Re}\sigma(k^*) = 0: \quad \pi^2 k^2 = \tilde\beta(4\pi k)^4,
              \qquad k^* = \frac{1}{16\pi\sqrt{\tilde\beta}},

    :math:`\tilde\beta = \beta` (B = 1, from 4.66) or :math:`8\beta/15` (B = r^4:
    :math:`k^* = \sqrt{15}/(16\pi\sqrt{8\beta})`, as printed). Exact zero of Re
    :func:`growth_rate` (every form) while its log factor is positive; unstable for
    :math:`k < k^*`.

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, :math:`0 < \beta < \infty`.
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.
    half : {"leading"}
        The trailing half has no critical wavenumber (``ValueError``).

    Returns
    -------
    numpy.ndarray or float
        :math:`k^*`, the shape of ``beta``.
    """
    if _require_half(half) == "trailing":
        raise ValueError("half = 'trailing' has no critical wavenumber: the trailing half is "
                         "stable for every k (valid: half = 'leading')")
    return (1.0 / (16.0 * np.pi * np.sqrt(_reduced_beta(beta, stiffness))))[()]


def most_unstable_wavenumber(beta: ArrayLike, stiffness: str) -> np.ndarray | float:
    r"""Most unstable wavenumber :math:`k_m` of the leading half [thesis 4.4.1, after eq. 4.67].

    Maximizer of the bracket :math:`\pi^2k^2 - \tilde\beta(4\pi k)^4` of (4.66)-(4.67),
    neglecting the :math:`k`-dependence of :math:`\ln(1/(\epsilon^2k^2))` (the thesis's
    definition):

    .. math:: k_m = \frac{k^*}{\sqrt2} = \frac{1}{16\pi\sqrt{2\tilde\beta}}, \qquad
              B = r^4:\ k_m = \frac{\sqrt{15/\beta}}{64\pi} .

    :func:`max_growth_wavenumber` maximizes the full real part instead.

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, :math:`0 < \beta < \infty`.
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    numpy.ndarray or float
        :math:`k_m`, the shape of ``beta``.
    """
    return (1.0 / (16.0 * np.pi * np.sqrt(2.0) * np.sqrt(_reduced_beta(beta, stiffness))))[()]


def critical_beta(stiffness: str = "uniform-material") -> float:
    r"""Largest :math:`\beta` with :math:`k^* \ge 1/2` (one buckling wavelength) [thesis 4.4.1].

    .. math:: \beta^* = \frac{15}{8(8\pi)^2} \approx 0.0030 \ (B = r^4), \qquad
              \beta^* = \frac{1}{(8\pi)^2} \approx 0.0016 \ (B = 1).

    Parameters
    ----------
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.

    Returns
    -------
    float
        :math:`\beta^*`.
    """
    scale = 1.0 if _require_stiffness(stiffness) == "constant" else 15.0 / 8.0
    return scale / (8.0 * np.pi) ** 2


def max_growth_wavenumber(beta: ArrayLike, epsilon: ArrayLike = 0.01, *, stiffness: str,
                          form: str = "full") -> np.ndarray | float:
    r"""Wavenumber maximizing :math:`\operatorname{Re}\sigma` of the leading half, numerically.

    Root in :math:`(0, k^*)` of :math:`\frac{d}{dk}[L(k) f(k)] = -\frac2k f + L f'`,
    :math:`f = \pi^2k^2 - \tilde\beta(4\pi k)^4 = \pi^2k^2(1 - x^2)`, :math:`x = k/k^*`,
    :math:`L` the log factor of :func:`growth_rate` (``form`` "full" or "approximate"):
    :math:`L(1 - 2x^2) = 1 - x^2`, solved for :math:`x` by ``brentq``
    [thesis 4.4.1, eq. 4.66-4.67].

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, :math:`0 < \beta < \infty`.
    epsilon : array_like
        Aspect ratio in (0, 0.5).
    stiffness : {"uniform-material", "constant"}
        Stiffness profile :math:`B(s)`.
    form : {"full", "approximate"}
        The log factor of :func:`growth_rate`.

    Returns
    -------
    numpy.ndarray or float
        The maximizing wavenumber, broadcast over ``beta`` and ``epsilon``.

    Raises
    ------
    ValueError
        If :math:`\epsilon k^*` is so large that :math:`L \le 1` at small :math:`k` or
        :math:`L(k^*) < 0` (no interior maximum).
    """
    from scipy.optimize import brentq
    require_choice("form", form, ("full", "approximate"))
    bt = _reduced_beta(beta, stiffness)
    c = log_slenderness(epsilon)
    require_broadcastable(beta=bt, epsilon=c)
    drop = _LOG_DROPPED_TENSION if form == "full" else 0.0

    def one(bt1, c1):
        kstar = 1.0 / (16.0 * np.pi * np.sqrt(bt1))

        def slope(x):
            # d/dk (L f) / (2 pi^2 k) with k = x k*: f = pi^2 k^2 (1 - x^2), so
            # -2 f / k^2 + L f' / k = 2 pi^2 (L (1 - 2 x^2) - (1 - x^2))
            L = c1 - 2.0 * np.log(x * kstar) - drop
            return L * (1.0 - 2.0 * x * x) - (1.0 - x * x)
        lo = 1e-12
        if not (slope(lo) > 0 and slope(1.0) < 0):
            raise ValueError(f"epsilon = {float(np.exp(-c1 / 2))!r} is outside the valid range "
                             f"epsilon k* << 1 for beta = {float(bt1 / bt_scale)!r} "
                             f"(k* = {kstar:.3g}): the log factor is <= 1 at small k or "
                             "< 0 at k*")
        return kstar * brentq(slope, lo, 1.0, xtol=1e-15, rtol=1e-14)
    bt_scale = 1.0 if stiffness == "constant" else 8.0 / 15.0
    return np.vectorize(one, otypes=[float])(bt, c)[()]
