"""Verification: thesis claims checked against independent solver measurements.

A claim (``@claim``) pairs a prediction from ``theory/`` with a measurement from
``solvers/`` and returns :class:`Part` rows; the runner scores them (relative error against
a justified tolerance) and times them; the CLI (``python -m verification``) prints the
table and writes ``report.md``, ``report.json`` and the figures. See
``python -m verification --help``.

The package is laid out by role:

======================  =====================================================================
``claims/``             one module per chapter or scene (``ch4_sedimentation.py``): its claims
``figures/``            the same module names: the ``@figure`` functions of that chapter
``measurements/``       the solver runs and analysis helpers that claims and figures share
``constants.py``        parameter choices shared by several modules (``EPSILON``, ...)
``registry.py``         :class:`Part`, the ``@claim`` and ``@figure`` decorators, discovery
``runner.py``           runs claims and scores their parts
``report.py``           tables, ``report.md``, ``report.json``
``figure_output.py``    writes the registered figures as PNG
``cli.py``              ``python -m verification [run|list|figures|trade|errata]``
``errata.py``           the errata table of ``theory/derivations``
``performance.py``      ``python -m verification.performance``: solver cost against N
======================  =====================================================================

A new chapter is a module in ``claims/`` (and one of the same name in ``figures/``): the
CLI finds it. :data:`CLAIM_PACKAGES` names the packages whose modules register claims and
figures; :func:`claim_modules` lists those modules in report order (package by package,
each in name order), and the CLI imports them on first use and fails loudly if one does
not import.
"""

from .registry import FIDELITIES, Part, Registry, Resolution, claim, discover, figure

#: Packages whose modules register the thesis claims and figures, in report order.
CLAIM_PACKAGES: tuple[str, ...] = ("verification.claims", "verification.figures")


def claim_modules() -> tuple[str, ...]:
    """The modules of :data:`CLAIM_PACKAGES`, in report order (not imported yet)."""
    return discover(CLAIM_PACKAGES)


__all__ = ["CLAIM_PACKAGES", "FIDELITIES", "Part", "Registry", "Resolution", "claim",
           "claim_modules", "figure"]
