"""Verification: thesis claims checked against independent solver measurements.

A claim (``@claim`` in a chapter module such as ``verification/ch2.py``) pairs a prediction
from ``theory/`` with a measurement from ``solvers/`` and returns :class:`Part` rows; the
runner scores them (relative error against a justified tolerance) and times them; the CLI
(``python -m verification``) prints the table and writes ``report.md``, ``report.json`` and
the figures. See ``python -m verification --help``.

:data:`CLAIM_MODULES` is the one list of modules that hold claims and figures; the CLI
imports each of them (lazily, on first use) and fails loudly if one does not import.
"""

from .registry import FIDELITIES, Part, Registry, Resolution, claim, figure

#: Modules whose import registers the thesis claims and figures, in report order.
CLAIM_MODULES: tuple[str, ...] = (
    "verification.ch2",
    "verification.ch2_stability",
    "verification.ch4",
    "verification.ch4_figures",
    "verification.ch4_buckling",
    "verification.ch5",
    "verification.ch5_figures",
)

__all__ = ["CLAIM_MODULES", "FIDELITIES", "Part", "Registry", "Resolution", "claim", "figure"]
