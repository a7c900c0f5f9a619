"""Figures, with the module names of :mod:`verification.claims`.

A module here holds the ``@figure`` functions (``f(fidelity) -> matplotlib Figure``, id
like ``"fig4.5"``) of the chapter or scene of the same name in :mod:`verification.claims`,
and reuses that module's cached runs and parameter choices. Figures import pyplot lazily
through :func:`verification.figure_output.pyplot`; :mod:`verification.figure_output`
writes them as PNG. Modules are imported in name order, after the claims
(:func:`verification.claim_modules`).
"""

__all__: list[str] = []
