"""Predictions of the thesis: closed forms, their derivations, and semi-analytic numerics.

Modules are named after the physical scene they describe (``shear``, ``extension``,
``sedimentation``); :mod:`theory.parameters` defines the dimensionless groups and
:mod:`theory.exact_polynomials` holds exact rational polynomial arithmetic (operator P).
Import the modules themselves (``from theory import shear``); the package namespace holds
nothing else.
"""

__all__: list[str] = []
