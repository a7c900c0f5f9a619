"""Parameter choices shared by several claims, figures and measurements, stated once.

Each is the thesis's own choice for its simulations and spectral calculations; a module
that uses one imports it from here rather than repeating the number.
"""

from __future__ import annotations

__all__ = ["EPSILON", "STIFFNESS", "THESIS_M", "THESIS_N", "VOLUME_FRACTION"]

#: Aspect ratio a/L of every filament simulation and spectral calculation of the thesis
#: (epsilon = 0.01 throughout: sections 2.5.1, 4.2.2, 5.3.2).
EPSILON = 0.01

#: Bending-stiffness profile of the thesis's filament simulations: B = 1 [section 4.2.2].
STIFFNESS = "constant"

#: Grid points of the thesis's filament simulations, used at ``paper`` fidelity.
THESIS_N = 256

#: Spherical-harmonic truncation degree of the thesis's suspension calculations (M = 30,
#: appendix E), used at ``paper`` fidelity.
THESIS_M = 30

#: Effective volume fraction N = 8 pi n L^3 of the suspension calculations ("we use the
#: value N = 1", section 5.3.2); ``theory.suspension`` calls it ``N``.
VOLUME_FRACTION = 1.0
