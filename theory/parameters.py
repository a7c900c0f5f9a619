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
from dataclasses import dataclass

import numpy as np

__all__ = [
    "EPSILON_RANGE",
    "Slenderness",
    "log_slenderness",
    "ThicknessProfile",
    "StiffnessProfile",
    "THICKNESS_PROFILES",
    "STIFFNESS_PROFILES",
    "thickness_profile",
    "stiffness_profile",
    "require_finite",
    "require_in_range",
    "require_positive",
    "require_choice",
    "require_integer",
]

#: Open interval of aspect ratios the toolkit accepts. Above 0.5 the filament is not
#: slender (and the local operator loses positivity at epsilon = exp(-1/2)).
EPSILON_RANGE = (0.0, 0.5)


# ----------------------------------------------------------------------------------------
# validation helpers (shared by theory/ and solvers/)
# ----------------------------------------------------------------------------------------
def require_finite(name: str, value):
    """Return ``value`` as a float array; raise ``ValueError`` naming ``name`` if not finite."""
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} = {value!r} must be finite (valid range: finite real numbers)")
    return arr


def require_in_range(name: str, value, low: float, high: float, *, low_open: bool = True,
                     high_open: bool = True, why: str = ""):
    """Validate ``low < value < high`` (open or closed ends) elementwise and return a float array.

    The message names the parameter, the offending value and the valid range, e.g.
    ``epsilon = 0.7 is outside the valid range (0, 0.5)``.
    """
    arr = require_finite(name, value)
    lo_ok = arr > low if low_open else arr >= low
    hi_ok = arr < high if high_open else arr <= high
    if not np.all(lo_ok & hi_ok):
        bad = arr[~(lo_ok & hi_ok)] if arr.ndim else arr
        shown = float(np.ravel(bad)[0])
        interval = f"{'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
        extra = f": {why}" if why else ""
        raise ValueError(f"{name} = {shown!r} is outside the valid range {interval}{extra}")
    return arr


def require_positive(name: str, value, *, allow_zero: bool = False, why: str = ""):
    """Validate ``value > 0`` (or ``>= 0``) elementwise; ``inf`` is rejected."""
    return require_in_range(name, value, 0.0, math.inf, low_open=not allow_zero, why=why)


def require_integer(name: str, value, low: int, high: float = math.inf, *, why: str = "") -> int:
    """Validate an integer-valued ``low <= value <= high`` (bools and non-finite values are
    refused) and return it as ``int``."""
    ok = (not isinstance(value, bool) and isinstance(value, numbers.Real)
          and math.isfinite(value) and int(value) == value and low <= value <= high)
    if not ok:
        extra = f": {why}" if why else ""
        top = "inf" if high == math.inf else f"{high:g}"
        raise ValueError(f"{name} = {value!r} is outside the valid range: integers "
                         f"{low}..{top}{extra}")
    return int(value)


def require_choice(name: str, value, choices):
    """Validate that ``value`` is one of ``choices``."""
    if value not in choices:
        raise ValueError(f"{name} = {value!r} is not one of {sorted(choices)}")
    return value


# ----------------------------------------------------------------------------------------
# slenderness
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Slenderness:
    r"""Slender-body coefficients of aspect ratio ``epsilon`` [thesis eq. 1.11, 5.x].

    Attributes
    ----------
    epsilon : float
        Aspect ratio :math:`a/L`, in the open interval (0, 0.5).
    c : float
        :math:`\ln(1/\epsilon^2)`.
    lambda1, lambda2, lambda3 : float
        :math:`c + 1`, :math:`c - 3`, :math:`12 (c - 1)`.
    """

    epsilon: float

    def __post_init__(self):
        eps = float(require_in_range("epsilon", self.epsilon, *EPSILON_RANGE,
                                     why="slender-body theory needs a slender filament"))
        object.__setattr__(self, "epsilon", eps)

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


def log_slenderness(epsilon):
    r"""Vectorized slender-body coefficient :math:`c` of aspect ratio ``epsilon`` [thesis eq. 1.11].

    .. math:: c = \ln\frac{1}{\epsilon^2} = -2 \ln\epsilon, \qquad \epsilon \in (0, 0.5),

    elementwise over an array ``epsilon`` (the open interval is ``EPSILON_RANGE``), with
    the validation of :class:`Slenderness` (which is scalar-only): ``ValueError`` naming
    ``epsilon``, its value and the range.
    Modules with a stricter range (e.g. :math:`A > 0` in sedimentation) check it themselves.
    """
    eps = require_in_range("epsilon", epsilon, *EPSILON_RANGE,
                           why="slender-body theory needs a slender filament")
    return (-2.0 * np.log(eps))[()]


# ----------------------------------------------------------------------------------------
# thickness profiles
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ThicknessProfile:
    r"""A filament cross-section profile :math:`a\,r(s)` on :math:`s \in [0, 1]`.

    ``F_g`` is the gravitational force per unit length, in units of the total weight,
    directed along :math:`\hat y` (negative: downwards); it integrates to -1.
    """

    name: str

    def r(self, s):
        s = np.asarray(s, dtype=float)
        if self.name == "spheroidal":
            return 2.0 * np.sqrt(np.clip(s * (1.0 - s), 0.0, None))
        return np.ones_like(s)

    def c(self, s, epsilon):
        r"""Local coefficient :math:`c(s) = \ln(4s(1-s)/(\epsilon^2 r^2))` [thesis eq. 1.11].

        Constant :math:`\ln(1/\epsilon^2)` for the spheroid; for the uniform cylinder it
        diverges logarithmically at the ends (``-inf`` there), where slender-body theory
        is not valid.
        """
        s = np.asarray(s, dtype=float)
        c0 = Slenderness(epsilon).c
        if self.name == "spheroidal":
            return np.full_like(s, c0)
        with np.errstate(divide="ignore"):
            return c0 + np.log(4.0 * s * (1.0 - s))

    def c_s(self, s, epsilon):
        r""":math:`dc/ds`: zero for the spheroid, :math:`(1-2s)/(s(1-s))` for the cylinder."""
        s = np.asarray(s, dtype=float)
        Slenderness(epsilon)
        if self.name == "spheroidal":
            return np.zeros_like(s)
        with np.errstate(divide="ignore", invalid="ignore"):
            return (1.0 - 2.0 * s) / (s * (1.0 - s))

    def F_g(self, s):
        """Gravitational force density (along +y) [thesis section 4.2.2]."""
        s = np.asarray(s, dtype=float)
        if self.name == "spheroidal":
            return -6.0 * s * (1.0 - s)
        return -np.ones_like(s)

    def F_g_s(self, s):
        """Arc-length derivative of :meth:`F_g`."""
        s = np.asarray(s, dtype=float)
        if self.name == "spheroidal":
            return -6.0 * (1.0 - 2.0 * s)
        return np.zeros_like(s)


THICKNESS_PROFILES = {name: ThicknessProfile(name) for name in ("spheroidal", "uniform")}


def thickness_profile(name: str) -> ThicknessProfile:
    """Look up a thickness profile by name (``"spheroidal"`` or ``"uniform"``)."""
    require_choice("thickness", name, THICKNESS_PROFILES)
    return THICKNESS_PROFILES[name]


# ----------------------------------------------------------------------------------------
# stiffness profiles
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class StiffnessProfile:
    r"""Bending stiffness :math:`B(s)` in units of :math:`\pi E a^4 / 4` [thesis eq. 4.7].

    ``"uniform-material"`` gives :math:`B = r^4` (for the spheroid
    :math:`16 s^2 (1-s)^2`, which vanishes at the ends); ``"constant"`` gives
    :math:`B = 1`, the choice of the thesis's simulations.
    """

    name: str
    thickness: str = "spheroidal"

    def _spheroidal_material(self) -> bool:
        return self.name == "uniform-material" and self.thickness == "spheroidal"

    def B(self, s):
        s = np.asarray(s, dtype=float)
        if self._spheroidal_material():
            return 16.0 * s**2 * (1.0 - s) ** 2
        return np.ones_like(s)

    def B_s(self, s):
        s = np.asarray(s, dtype=float)
        if self._spheroidal_material():
            return 32.0 * s * (1.0 - s) * (1.0 - 2.0 * s)
        return np.zeros_like(s)

    def B_ss(self, s):
        s = np.asarray(s, dtype=float)
        if self._spheroidal_material():
            return 32.0 * (1.0 - 6.0 * s + 6.0 * s**2)
        return np.zeros_like(s)


STIFFNESS_PROFILES = ("uniform-material", "constant")


def stiffness_profile(name: str, thickness: str = "spheroidal") -> StiffnessProfile:
    """Look up a stiffness profile (``"uniform-material"`` or ``"constant"``)."""
    require_choice("stiffness", name, STIFFNESS_PROFILES)
    require_choice("thickness", thickness, THICKNESS_PROFILES)
    return StiffnessProfile(name, thickness)
