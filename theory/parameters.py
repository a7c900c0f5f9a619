r"""Dimensionless groups, thickness profiles and stiffness profiles.

This module is the single definition of the thesis's dimensionless groups; the
solvers import it (and nothing else from :mod:`theory`).

Slenderness
    A filament of length :math:`L` and characteristic radius :math:`a` has aspect
    ratio :math:`\epsilon = a/L`. The local slender-body operator [thesis eq. 1.11]

    .. math:: \Lambda[f] = [(c+1) I + (c-3) x_s x_s] \cdot f,
              \qquad c(s) = \ln\frac{4 s (1-s)}{\epsilon^2 r(s)^2},

    has constant coefficients :math:`\lambda_1 = c + 1`, :math:`\lambda_2 = c - 3`,
    :math:`c = \ln(1/\epsilon^2)` for the spheroidal profile; chapter 5 also uses
    :math:`\lambda_3 = 12 (c - 1)`.

Thickness profiles [thesis section 4.2.2]
    ``"spheroidal"``: :math:`r(s) = 2\sqrt{s(1-s)}`, constant :math:`c`, and a
    gravitational force density :math:`F_g(s) = -6 s (1-s)` (per unit total weight).
    ``"uniform"``: :math:`r(s) = 1`, :math:`c(s) = \ln(4 s(1-s)/\epsilon^2)`,
    :math:`F_g(s) = -1`.

Stiffness profiles [thesis eq. 4.1, 4.7]
    ``"uniform-material"``: :math:`B(s) = r(s)^4`; ``"constant"``: :math:`B(s) = 1`.

Arc length is :math:`s \in [0, 1]` throughout this module.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Collection, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = [
    "EPSILON_RANGE",
    "INTEGER_MAX",
    "THICKNESS_NAMES",
    "ParameterTypeError",
    "require_bool",
    "require_broadcastable",
    "Slenderness",
    "log_slenderness",
    "ThicknessProfile",
    "StiffnessProfile",
    "THICKNESS_PROFILES",
    "STIFFNESS_PROFILES",
    "thickness_profile",
    "stiffness_profile",
    "require_finite",
    "require_scalar",
    "require_in_range",
    "require_positive",
    "require_choice",
    "require_integer",
    "require_integers",
]

#: Open interval of aspect ratios the toolkit accepts. Above 0.5 the filament is not
#: slender (and the local operator loses positivity at epsilon = exp(-1/2)).
EPSILON_RANGE = (0.0, 0.5)

#: Largest integer :func:`require_integers` accepts by default: every integer up to it is
#: a float exactly, so no value rounds into the valid range.
INTEGER_MAX = 10**15


# ----------------------------------------------------------------------------------------
# validation helpers (shared by theory/ and solvers/)
# ----------------------------------------------------------------------------------------
class ParameterTypeError(TypeError, ValueError):
    """A parameter of the wrong type: complex, bool, string, dict, ``None``, ...

    It is a ``TypeError`` (what it is) and also a ``ValueError``, so that callers that
    catch this module's validation errors as ``ValueError`` keep working (numpy's
    ``AxisError`` is a ``ValueError`` and an ``IndexError`` in the same way). The message
    names the parameter, its value and the valid range.
    """


def _show(value: Any) -> str:
    """``repr(value)``, shortened to at most 80 characters for messages."""
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


_KIND_NAMES = {"b": "bool", "c": "complex", "U": "string", "S": "bytes", "O": "object",
               "M": "datetime", "m": "timedelta", "V": "structured"}


def _has_bool(items: list | tuple) -> bool:
    """Whether a (nested) list or tuple holds a bool."""
    return any(isinstance(v, (bool, np.bool_))
               or (isinstance(v, (list, tuple)) and _has_bool(v)) for v in items)


def _real_array(name: str, value: Any, expected: str) -> np.ndarray:
    """``value`` as a float array; ``ParameterTypeError`` unless it holds real numbers.

    Complex numbers (also with a zero imaginary part), bools, strings, mappings, ``None``
    and ragged sequences are refused; integers and floats of any width are converted.
    """
    def refuse(what: str) -> ParameterTypeError:
        return ParameterTypeError(f"{name} = {_show(value)} is not a real number ({what}; "
                                  f"valid range: {expected})")

    if value is None or isinstance(value, (str, bytes, Mapping, set, frozenset)):
        raise refuse(f"got {type(value).__name__}")
    if isinstance(value, (bool, np.bool_, complex, np.complexfloating)):
        raise refuse(f"got {type(value).__name__}")
    if isinstance(value, (list, tuple)) and _has_bool(value):
        raise refuse("got bool elements")     # numpy would silently make them 0.0 and 1.0
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError):
        raise refuse("not a rectangular array of numbers") from None
    kind = arr.dtype.kind
    if kind in "iuf":
        return arr.astype(float)
    if kind == "O":
        try:
            out = arr.astype(float)
        except OverflowError:
            raise ValueError(f"{name} = {_show(value)} must be finite (valid range: "
                             f"{expected})") from None
        except (TypeError, ValueError):
            raise refuse("got non-numeric elements") from None
        if any(isinstance(v, (bool, np.bool_)) or v is None for v in arr.ravel()):
            raise refuse("got bool or None elements")
        return out
    raise refuse(f"got {_KIND_NAMES.get(kind, arr.dtype.name)} elements")


def require_finite(name: str, value: Any) -> np.ndarray:
    """Validate finite real numbers and return them as a float array.

    Parameters
    ----------
    name : str
        Parameter name used in the error messages.
    value : array_like
        Real numbers (a scalar or an array).

    Returns
    -------
    ndarray
        ``value`` as a float array (0-d for a scalar).

    Raises
    ------
    ParameterTypeError
        ``value`` is complex, bool, a string, a mapping, ``None`` or ragged.
    ValueError
        ``value`` has a NaN or infinite element.
    """
    arr = _real_array(name, value, "finite real numbers")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} = {_show(value)} must be finite (valid range: finite real "
                         "numbers)")
    return arr


def _interval_text(low: float, high: float, low_open: bool, high_open: bool) -> str:
    return f"{'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"


def require_bool(name: str, value: Any) -> bool:
    """Validate a flag: ``True`` or ``False`` (numpy booleans too, no other truthy values).

    Parameters
    ----------
    name : str
        Parameter name, for the message.
    value : object
        The value to check.

    Returns
    -------
    bool
        ``value`` as a Python bool.
    """
    if not isinstance(value, (bool, np.bool_)):
        raise ParameterTypeError(f"{name} = {value!r} is not one of [False, True]")
    return bool(value)


def require_broadcastable(**named: Any) -> tuple[int, ...]:
    """The broadcast shape of the named arrays; ``ValueError`` naming them if there is none.

    Parameters
    ----------
    **named : array_like
        The arrays, by parameter name.

    Returns
    -------
    tuple of int
        Their common broadcast shape.
    """
    try:
        return np.broadcast_shapes(*(np.shape(v) for v in named.values()))
    except ValueError:
        shapes = ", ".join(f"{k}: {np.shape(v)}" for k, v in named.items())
        raise ValueError(f"{' and '.join(named)} have shapes that do not broadcast together "
                         f"({shapes})") from None


def require_scalar(name: str, value: Any) -> float:
    """Validate one finite real number (not an array) and return it as ``float``.

    Parameters
    ----------
    name : str
        Parameter name used in the error messages.
    value : float
        A real scalar (a 0-d array is accepted).

    Returns
    -------
    float
        ``value``.

    Raises
    ------
    ParameterTypeError
        ``value`` is not real, or is an array with elements.
    ValueError
        ``value`` is not finite.
    """
    arr = require_finite(name, value)
    if arr.ndim != 0:
        raise ParameterTypeError(f"{name} = {_show(value)} must be a scalar (valid range: a "
                                 "finite real number)")
    return float(arr)


def require_in_range(name: str, value: Any, low: float, high: float, *, low_open: bool = True,
                     high_open: bool = True, why: str = "") -> np.ndarray:
    """Validate ``low < value < high`` (open or closed ends) elementwise.

    The message names the parameter, the offending value and the valid range, e.g.
    ``epsilon = 0.7 is outside the valid range (0, 0.5)``.

    Parameters
    ----------
    name : str
        Parameter name used in the error messages.
    value : array_like
        Real numbers.
    low, high : float
        Ends of the valid interval (``high`` may be ``inf``; ``inf`` itself is refused).
    low_open, high_open : bool
        Whether each end is excluded.
    why : str
        Reason appended to the message.

    Returns
    -------
    ndarray
        ``value`` as a float array.

    Raises
    ------
    ParameterTypeError
        ``value`` is not real (see :func:`require_finite`).
    ValueError
        An element is not finite or lies outside the interval.
    """
    extra = f": {why}" if why else ""
    interval = _interval_text(low, high, low_open, high_open)
    arr = _real_array(name, value, f"real numbers in {interval}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} = {_show(value)} must be finite (valid range: finite real "
                         f"numbers in {interval}){extra}")
    lo_ok = arr > low if low_open else arr >= low
    hi_ok = arr < high if high_open else arr <= high
    if not np.all(lo_ok & hi_ok):
        bad = arr[~(lo_ok & hi_ok)] if arr.ndim else arr
        shown = float(np.ravel(bad)[0])
        raise ValueError(f"{name} = {shown!r} is outside the valid range {interval}{extra}")
    return arr


def require_positive(name: str, value: Any, *, allow_zero: bool = False,
                     why: str = "") -> np.ndarray:
    """Validate ``value > 0`` (or ``>= 0``) elementwise; ``inf`` is refused.

    Parameters
    ----------
    name : str
        Parameter name used in the error messages.
    value : array_like
        Real numbers.
    allow_zero : bool
        Accept zero.
    why : str
        Reason appended to the message.

    Returns
    -------
    ndarray
        ``value`` as a float array.
    """
    return require_in_range(name, value, 0.0, math.inf, low_open=not allow_zero, why=why)


def _integer_range_text(low: int, high: float) -> str:
    top = "inf" if high == math.inf else f"{int(high)}"
    return f"integers {low}..{top}"


def require_integer(name: str, value: Any, low: int, high: float = math.inf, *,
                    why: str = "") -> int:
    """Validate one integer-valued number ``low <= value <= high`` and return it as ``int``.

    Integral floats (``200.0``) are accepted; bools, complex numbers, strings and
    non-integral or non-finite numbers are refused.

    Parameters
    ----------
    name : str
        Parameter name used in the error messages.
    value : int or float
        The number to check (a 0-d array is accepted).
    low : int
        Smallest valid value.
    high : int or float
        Largest valid value (``inf``: no bound).
    why : str
        Reason appended to the message.

    Returns
    -------
    int
        ``value`` as a Python integer.

    Raises
    ------
    ParameterTypeError
        ``value`` is not a real number (bool, complex, string, array, ...).
    ValueError
        ``value`` is not an integer in ``[low, high]``.
    """
    extra = f": {why}" if why else ""
    valid = _integer_range_text(low, high)
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ParameterTypeError(f"{name} = {_show(value)} is not an integer (got "
                                 f"{type(value).__name__}; valid range: {valid}){extra}")
    outside = ValueError(f"{name} = {_show(value)} is outside the valid range: {valid}{extra}")
    if isinstance(value, numbers.Integral):
        integer = int(value)
    else:
        number = float(value)
        if not (math.isfinite(number) and number == math.floor(number)):
            raise outside
        integer = int(number)
    if not low <= integer <= high:
        raise outside
    return integer


def require_integers(name: str, value: Any, low: int, high: int = INTEGER_MAX, *,
                     why: str = "") -> np.ndarray:
    """Vectorized :func:`require_integer`: integer-valued elements in ``[low, high]``.

    Parameters
    ----------
    name : str
        Parameter name used in the error messages.
    value : array_like
        Integer-valued numbers (integral floats are accepted, bools refused).
    low, high : int
        Valid range; ``high`` at most :data:`INTEGER_MAX` (every integer below it is a
        float exactly).

    Returns
    -------
    ndarray of int64
        ``value`` as integers, same shape.

    Raises
    ------
    ParameterTypeError
        ``value`` is not real (see :func:`require_finite`).
    ValueError
        An element is not an integer in ``[low, high]``.
    """
    extra = f": {why}" if why else ""
    valid = _integer_range_text(low, min(high, INTEGER_MAX))
    arr = _real_array(name, value, valid)
    top = min(high, INTEGER_MAX)
    with np.errstate(invalid="ignore"):       # NaN and inf fail every comparison below
        ok = (arr == np.floor(arr)) & (arr >= low) & (arr <= top)
    if not np.all(ok):
        shown = _show(value) if arr.ndim == 0 else repr(float(arr[~ok].ravel()[0]))
        raise ValueError(f"{name} = {shown} is outside the valid range: {valid}{extra}")
    return arr.astype(np.int64)


def require_choice(name: str, value: Any, choices: Collection[Any]) -> Any:
    """Validate that ``value`` is one of ``choices`` and return it.

    Parameters
    ----------
    name : str
        Parameter name used in the error messages.
    value : object
        The choice to check.
    choices : collection
        The valid choices (e.g. a tuple of strings or a dict's keys).

    Returns
    -------
    object
        ``value``.

    Raises
    ------
    ParameterTypeError
        ``value`` is unhashable (a list, dict or array), so it cannot be a choice.
    ValueError
        ``value`` is not one of ``choices``.
    """
    options = sorted(choices, key=str)
    try:
        hash(value)
    except TypeError:
        raise ParameterTypeError(f"{name} = {_show(value)} is not one of {options} (got "
                                 f"{type(value).__name__})") from None
    if isinstance(value, (bool, np.bool_)) or value not in choices:
        raise ValueError(f"{name} = {_show(value)} is not one of {options}")
    return value


# ----------------------------------------------------------------------------------------
# slenderness
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Slenderness:
    r"""Slender-body coefficients of aspect ratio ``epsilon`` [thesis eq. 1.11, 5.x].

    Parameters
    ----------
    epsilon : float
        Aspect ratio :math:`a/L`, in the open interval (0, 0.5) (``ValueError`` naming
        ``epsilon`` otherwise; ``ParameterTypeError`` for non-real values).

    Attributes
    ----------
    epsilon : float
        The aspect ratio, as a float.
    c : float
        :math:`\ln(1/\epsilon^2)`.
    lambda1, lambda2, lambda3 : float
        :math:`c + 1`, :math:`c - 3`, :math:`12 (c - 1)`.
    """

    epsilon: float

    def __post_init__(self) -> None:
        eps = require_in_range("epsilon", self.epsilon, *EPSILON_RANGE,
                               why="slender-body theory needs a slender filament")
        if eps.ndim != 0:
            raise ParameterTypeError(f"epsilon = {_show(self.epsilon)} must be a scalar "
                                     f"(valid range: {_interval_text(*EPSILON_RANGE, True, True)};"
                                     " use log_slenderness for arrays)")
        object.__setattr__(self, "epsilon", float(eps))

    @property
    def c(self) -> float:
        return -2.0 * math.log(self.epsilon)

    @property
    def lambda1(self) -> float:
        return self.c + 1.0

    @property
    def lambda2(self) -> float:
        return self.c - 3.0

    @property
    def lambda3(self) -> float:
        return 12.0 * (self.c - 1.0)


def log_slenderness(epsilon: Any) -> np.ndarray | float:
    r"""Vectorized slender-body coefficient :math:`c` of aspect ratio ``epsilon`` [thesis eq. 1.11].

    .. math:: c = \ln\frac{1}{\epsilon^2} = -2 \ln\epsilon, \qquad \epsilon \in (0, 0.5),

    elementwise over an array ``epsilon`` (the open interval is ``EPSILON_RANGE``), with
    the validation of :class:`Slenderness` (which is scalar-only).
    Modules with a stricter range (e.g. :math:`A > 0` in sedimentation) check it themselves.

    Parameters
    ----------
    epsilon : array_like
        Aspect ratio(s) in (0, 0.5).

    Returns
    -------
    float or ndarray
        :math:`c`, shape of ``epsilon``.

    Raises
    ------
    ValueError
        Naming ``epsilon``, its value and the range.
    """
    eps = require_in_range("epsilon", epsilon, *EPSILON_RANGE,
                           why="slender-body theory needs a slender filament")
    return (-2.0 * np.log(eps))[()]


def _arc_length(s: Any) -> np.ndarray:
    """``s`` validated as arc length in [0, 1]."""
    return require_in_range("s", s, 0.0, 1.0, low_open=False, high_open=False,
                            why="arc length of the filament")


# ----------------------------------------------------------------------------------------
# thickness profiles
# ----------------------------------------------------------------------------------------
THICKNESS_NAMES = ("spheroidal", "uniform")


@dataclass(frozen=True)
class ThicknessProfile:
    r"""A filament cross-section profile :math:`a\,r(s)` on :math:`s \in [0, 1]`.

    ``F_g`` is the gravitational force per unit length, in units of the total weight,
    directed along :math:`\hat y` (negative: downwards); it integrates to -1. Every method
    validates ``s`` (finite, in [0, 1]) and ``epsilon`` (in (0, 0.5)) and broadcasts them.

    Parameters
    ----------
    name : {"spheroidal", "uniform"}
        The profile [thesis section 4.2.2].
    """

    name: str

    def __post_init__(self) -> None:
        require_choice("thickness", self.name, THICKNESS_NAMES)

    def r(self, s: Any) -> np.ndarray:
        r"""Radius profile :math:`r(s)`: :math:`2\sqrt{s(1-s)}` (spheroid) or 1 (cylinder).

        Parameters
        ----------
        s : array_like
            Arc length in [0, 1].

        Returns
        -------
        ndarray
            :math:`r(s)`, shape of ``s``.
        """
        s = _arc_length(s)
        if self.name == "spheroidal":
            return 2.0 * np.sqrt(s * (1.0 - s))
        return np.ones_like(s)

    def c(self, s: Any, epsilon: Any) -> np.ndarray:
        r"""Local coefficient :math:`c(s) = \ln(4s(1-s)/(\epsilon^2 r^2))` [thesis eq. 1.11].

        Constant :math:`\ln(1/\epsilon^2)` for the spheroid; for the uniform cylinder it
        diverges logarithmically at the ends (``-inf`` there), where slender-body theory
        is not valid.

        Parameters
        ----------
        s : array_like
            Arc length in [0, 1].
        epsilon : array_like
            Aspect ratio in (0, 0.5).

        Returns
        -------
        ndarray
            :math:`c(s)`, broadcast shape of ``s`` and ``epsilon``.
        """
        s = _arc_length(s)
        c0 = log_slenderness(epsilon)
        if self.name == "spheroidal":
            return c0 + np.zeros_like(s)
        with np.errstate(divide="ignore"):
            return c0 + np.log(4.0 * s * (1.0 - s))

    def c_s(self, s: Any, epsilon: Any) -> np.ndarray:
        r"""Arc-length derivative :math:`dc/ds`.

        Zero for the spheroid, :math:`(1-2s)/(s(1-s))` for the cylinder (:math:`\pm\infty`
        at the ends).

        Parameters
        ----------
        s : array_like
            Arc length in [0, 1].
        epsilon : array_like
            Aspect ratio in (0, 0.5) (validated; :math:`c_s` does not depend on it).

        Returns
        -------
        ndarray
            :math:`c_s(s)`, broadcast shape of ``s`` and ``epsilon``.
        """
        s = _arc_length(s)
        zero = np.zeros_like(log_slenderness(epsilon))
        if self.name == "spheroidal":
            return zero + np.zeros_like(s)
        with np.errstate(divide="ignore", over="ignore"):   # +-inf at (or next to) the ends
            return zero + (1.0 - 2.0 * s) / (s * (1.0 - s))

    def F_g(self, s: Any) -> np.ndarray:
        r"""Gravitational force density (along +y) [thesis section 4.2.2].

        :math:`F_g = -6s(1-s)` (spheroid) or :math:`-1` (cylinder), in units of the weight.

        Parameters
        ----------
        s : array_like
            Arc length in [0, 1].

        Returns
        -------
        ndarray
            :math:`F_g(s)`, shape of ``s``.
        """
        s = _arc_length(s)
        if self.name == "spheroidal":
            return -6.0 * s * (1.0 - s)
        return -np.ones_like(s)

    def F_g_s(self, s: Any) -> np.ndarray:
        """Arc-length derivative of :meth:`F_g`.

        Parameters
        ----------
        s : array_like
            Arc length in [0, 1].

        Returns
        -------
        ndarray
            :math:`dF_g/ds`, shape of ``s``.
        """
        s = _arc_length(s)
        if self.name == "spheroidal":
            return -6.0 * (1.0 - 2.0 * s)
        return np.zeros_like(s)


THICKNESS_PROFILES = {name: ThicknessProfile(name) for name in THICKNESS_NAMES}


def thickness_profile(name: str) -> ThicknessProfile:
    """Look up a thickness profile by name.

    Parameters
    ----------
    name : {"spheroidal", "uniform"}
        The profile [thesis section 4.2.2].

    Returns
    -------
    ThicknessProfile
        The profile.

    Raises
    ------
    ValueError
        Naming ``thickness`` and the valid choices.
    """
    require_choice("thickness", name, THICKNESS_PROFILES)
    return THICKNESS_PROFILES[name]


# ----------------------------------------------------------------------------------------
# stiffness profiles
# ----------------------------------------------------------------------------------------
STIFFNESS_PROFILES = ("uniform-material", "constant")


@dataclass(frozen=True)
class StiffnessProfile:
    r"""Bending stiffness :math:`B(s)` in units of :math:`\pi E a^4 / 4` [thesis eq. 4.7].

    ``"uniform-material"`` gives :math:`B = r^4` (for the spheroid
    :math:`16 s^2 (1-s)^2`, which vanishes at the ends); ``"constant"`` gives
    :math:`B = 1`, the choice of the thesis's simulations. The methods validate ``s``
    (finite, in [0, 1]).

    Parameters
    ----------
    name : {"uniform-material", "constant"}
        The stiffness law.
    thickness : {"spheroidal", "uniform"}
        The thickness profile :math:`r(s)` of a uniform material.
    """

    name: str
    thickness: str = "spheroidal"

    def __post_init__(self) -> None:
        require_choice("stiffness", self.name, STIFFNESS_PROFILES)
        require_choice("thickness", self.thickness, THICKNESS_NAMES)

    def _spheroidal_material(self) -> bool:
        return self.name == "uniform-material" and self.thickness == "spheroidal"

    def B(self, s: Any) -> np.ndarray:
        """Stiffness :math:`B(s)`.

        Parameters
        ----------
        s : array_like
            Arc length in [0, 1].

        Returns
        -------
        ndarray
            :math:`B(s)`, shape of ``s``.
        """
        s = _arc_length(s)
        if self._spheroidal_material():
            return 16.0 * s**2 * (1.0 - s) ** 2
        return np.ones_like(s)

    def B_s(self, s: Any) -> np.ndarray:
        """First arc-length derivative :math:`B_s(s)`.

        Parameters
        ----------
        s : array_like
            Arc length in [0, 1].

        Returns
        -------
        ndarray
            :math:`B_s(s)`, shape of ``s``.
        """
        s = _arc_length(s)
        if self._spheroidal_material():
            return 32.0 * s * (1.0 - s) * (1.0 - 2.0 * s)
        return np.zeros_like(s)

    def B_ss(self, s: Any) -> np.ndarray:
        """Second arc-length derivative :math:`B_{ss}(s)`.

        Parameters
        ----------
        s : array_like
            Arc length in [0, 1].

        Returns
        -------
        ndarray
            :math:`B_{ss}(s)`, shape of ``s``.
        """
        s = _arc_length(s)
        if self._spheroidal_material():
            return 32.0 * (1.0 - 6.0 * s + 6.0 * s**2)
        return np.zeros_like(s)


def stiffness_profile(name: str, thickness: str = "spheroidal") -> StiffnessProfile:
    """Look up a stiffness profile.

    Parameters
    ----------
    name : {"uniform-material", "constant"}
        The stiffness law [thesis eq. 4.1, 4.7].
    thickness : {"spheroidal", "uniform"}
        The thickness profile.

    Returns
    -------
    StiffnessProfile
        The profile.

    Raises
    ------
    ValueError
        Naming ``stiffness`` or ``thickness`` and the valid choices.
    """
    return StiffnessProfile(name, thickness)
