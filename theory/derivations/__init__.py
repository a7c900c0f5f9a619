r"""Symbolic (sympy) derivations of the thesis's closed forms, one module per chapter or
appendix, compared with the formulas as printed and with their implementation in
:mod:`theory`.

Each chapter module registers its formulas in :data:`registry.FORMULAS` on import (see
:mod:`theory.derivations.registry` for what a formula holds and how its status —
``confirmed``, ``erratum``, ``not-derived`` — is decided). :func:`load` imports the
modules; :func:`check_all` derives and compares every formula. ``python -m verification
errata`` prints the table and writes ``verification-report/errata.md``.

Modules (:data:`MODULES`, in chapter order): ``ch2`` (rods and filaments in simple flows,
with appendix A), ``ch3`` (Brownian rods, with appendix B), ``ch4`` (sedimentation of a
weakly flexible filament, sections 4.2-4.3), ``ch4_buckling`` (buckling, section 4.4),
``appendix_c`` (the uniform-thickness filament), ``appendix_d``, ``ch5`` (suspensions: base
state and dispersion relation, sections 5.1-5.3.3, with appendix F),
``ch5_direct_effects`` (direct effects of flexibility and Brownian motion, the aligned
state, sections 5.3.4-5.3.5).
"""

from __future__ import annotations

import fnmatch
import importlib
from collections.abc import Sequence
from typing import TextIO

from . import registry
from .registry import FORMULAS, STATUSES, Formula, Result, check, compare, formula, not_derived

__all__ = ["MODULES", "FORMULAS", "STATUSES", "Formula", "Result", "check", "check_all",
           "compare", "formula", "load", "not_derived", "select"]

MODULES: tuple[str, ...] = (
    "theory.derivations.ch2",
    "theory.derivations.ch3",
    "theory.derivations.ch4",
    "theory.derivations.ch4_buckling",
    "theory.derivations.appendix_c",
    "theory.derivations.appendix_d",
    "theory.derivations.ch5",
    "theory.derivations.ch5_direct_effects",
)


def load(modules: Sequence[str] | None = None) -> list[Formula]:
    """Import the chapter modules (default :data:`MODULES`), registering their formulas;
    returns the registry.

    Parameters
    ----------
    modules : sequence of str, optional
        Dotted names of the modules to import; :data:`MODULES` when None.

    Returns
    -------
    list of Formula
        The registry :data:`registry.FORMULAS` (every formula registered so far).
    """
    for name in MODULES if modules is None else modules:
        importlib.import_module(name)
    return registry.FORMULAS


def select(patterns: Sequence[str] | None = None, *, include_slow: bool = False) -> list[Formula]:
    """Registered formulas whose equation label or ``"<equation>: <quantity>"`` id matches
    any fnmatch ``pattern`` (all when none), slow ones only with ``include_slow``; in the
    order of :data:`MODULES`, and within a module in registration order.

    Parameters
    ----------
    patterns : sequence of str, optional
        fnmatch patterns matched against the equation label and the id; all formulas
        when None or empty.
    include_slow : bool
        Whether formulas marked ``slow`` are included.

    Returns
    -------
    list of Formula
        The matching registered formulas, in chapter order.
    """
    chosen = []
    for f in registry.FORMULAS:
        if f.slow and not include_slow:
            continue
        if patterns and not any(fnmatch.fnmatchcase(f.equation, p)
                                or fnmatch.fnmatchcase(f.id, p) for p in patterns):
            continue
        chosen.append(f)
    # chapter order (MODULES), whatever order the modules happened to be imported in
    rank = {name: i for i, name in enumerate(MODULES)}
    return sorted(chosen, key=lambda f: rank.get(f.module, len(rank)))


def check_all(patterns: Sequence[str] | None = None, *, include_slow: bool = False,
              progress: TextIO | None = None) -> list[Result]:
    """Load every module and check the selected formulas, in registration order.

    Parameters
    ----------
    patterns : sequence of str, optional
        fnmatch patterns selecting the formulas (see :func:`select`); all when None.
    include_slow : bool
        Whether formulas marked ``slow`` are checked.
    progress : text stream, optional
        Where a progress line per formula is printed (e.g. ``sys.stderr``); none when None.

    Returns
    -------
    list of Result
        One result per selected formula, in the order of :func:`select`.
    """
    load()
    results = []
    chosen = select(patterns, include_slow=include_slow)
    for i, f in enumerate(chosen, 1):
        if progress is not None:
            print(f"[{i}/{len(chosen)}] {f.id} ...", end=" ", file=progress, flush=True)
        r = check(f)
        if progress is not None:
            print(f"{r.status} ({r.method}, {r.wall_s:.2f} s)", file=progress, flush=True)
        results.append(r)
    return results
