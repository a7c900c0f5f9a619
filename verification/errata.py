"""The errata report: ``python -m verification errata``.

Derives every closed form registered in :mod:`theory.derivations`, compares it with the
formula as printed in the thesis and with its implementation in :mod:`theory`, and
tabulates the outcome, one row per formula: ``equation``, ``quantity``, ``status``
(``confirmed``, ``erratum``, ``not-derived``, or ``error`` when a derivation raised),
the printed and derived forms, the comparison ``method`` (``simplify``: sympy proved the
difference zero; ``numeric``: 30-digit evaluation at sample points; ``decimal``: a printed
rounded number), for errata the ``difference`` at a sample point (relative to the larger
of the two magnitudes and 1, so an absolute difference for quantities below 1) and the
one-line ``note`` on what is wrong, and whether the implementation matches the derivation.
"""

from __future__ import annotations

import time
import traceback
from collections import Counter
from collections.abc import Sequence
from typing import Any

from theory import derivations
from theory.derivations.registry import Result

from . import report

__all__ = ["COLUMNS", "STDOUT_FORM_WIDTH", "run", "rows", "summary", "table", "markdown",
           "exit_status"]

#: Columns of the stdout table (the markdown table adds the printed and derived forms).
COLUMNS = ("equation", "quantity", "status", "method", "difference", "implementation")
#: Printed and derived forms longer than this are elided on stdout (never in the files).
STDOUT_FORM_WIDTH = 60


def run(patterns: Sequence[str] | None = None, *, include_slow: bool = False,
        progress=None) -> list[Result]:
    """Check the selected formulas; a derivation that raises gives an ``error`` row."""
    derivations.load()
    chosen = derivations.select(patterns, include_slow=include_slow)
    results = []
    for i, f in enumerate(chosen, 1):
        if progress is not None:
            print(f"[{i}/{len(chosen)}] {f.id} ...", end=" ", file=progress, flush=True)
        start = time.perf_counter()
        try:
            r = derivations.check(f)
        except Exception as exc:  # noqa: BLE001 - a failing derivation is a row, not a crash
            last = traceback.extract_tb(exc.__traceback__)[-1]
            r = Result(f.equation, f.quantity, f.module, "error", "", "", "-", None, None,
                       "none", None, f"raised {type(exc).__name__}: {exc} "
                       f"({last.filename}:{last.lineno})", time.perf_counter() - start)
        if progress is not None:
            print(f"{r.status} ({r.method}, {r.wall_s:.2f} s)", file=progress, flush=True)
        results.append(r)
    return results


def rows(results: Sequence[Result]) -> list[dict[str, Any]]:
    """The JSON rows."""
    return [{"equation": r.equation, "quantity": r.quantity, "status": r.status,
             "printed": r.printed, "derived": r.derived, "method": r.method,
             "difference": r.difference, "sample": _plain(r.sample),
             "implementation": r.implementation,
             "implementation_difference": r.implementation_difference, "note": r.note,
             "module": r.module, "wall_s": r.wall_s} for r in results]


def _plain(sample: dict | None) -> dict | None:
    """A sample point with exact sympy numbers written as strings (for JSON)."""
    if sample is None:
        return None
    return {k: v if isinstance(v, (int, float, str)) else str(v) for k, v in sample.items()}


def _difference(r: Result) -> str:
    if r.difference is None:
        return "-"
    return "0" if r.difference == 0 else f"{r.difference:.2e}"


def _elide(text: str, width: int = STDOUT_FORM_WIDTH) -> str:
    return text if len(text) <= width else text[: width - 3] + "..."


def summary(results: Sequence[Result], elapsed: float | None = None) -> str:
    count = Counter(r.status for r in results)
    methods = Counter(r.method for r in results if r.status in ("confirmed", "erratum"))
    text = (f"{len(results)} formulas: {count['confirmed']} confirmed, {count['erratum']} "
            f"errata, {count['not-derived']} not derived")
    if count["error"]:
        text += f", {count['error']} raised"
    text += " (compared by " + ", ".join(f"{m}: {n}" for m, n in sorted(methods.items())) + ")"
    bad = [r for r in results if r.implementation == "differs"]
    if bad:
        text += f"; {len(bad)} implementation(s) disagree with the derivation"
    if elapsed is not None:
        text += f"; {elapsed:.1f} s"
    return text


def table(results: Sequence[Result]) -> str:
    """The stdout table, then the errata and problems with their notes."""
    out = report.fixed_width(COLUMNS, [[r.equation, r.quantity, r.status, r.method,
                                        _difference(r), r.implementation] for r in results])
    notes = [r for r in results if r.status != "confirmed" or r.implementation == "differs"]
    if notes:
        out += "\nerrata and notes:\n"
        for r in notes:
            out += f"  {r.equation} ({r.quantity}) [{r.status}]: {r.note}\n"
            if r.status == "erratum":
                out += (f"      printed: {_elide(r.printed)}\n"
                        f"      derived: {_elide(r.derived)}\n")
    return out


def _code(text: str) -> str:
    return f"`{text}`" if text else ""


def markdown(results: Sequence[Result], *, when: str, machine: dict[str, Any],
             elapsed: float | None = None) -> str:
    """``errata.md``: the summary, the table of every formula, and the errata in full."""
    out = ["# viscous-filaments errata report", "",
           "Every closed form of the thesis registered in `theory/derivations/`, derived "
           "with sympy from its stated starting point and compared with the formula as "
           "printed (`simplify`: sympy proved the difference zero; `numeric`: agreement to "
           "30 digits at sample points; `decimal`: a printed rounded number) and with its "
           "implementation in `theory/` (float64, relative 1e-10). `difference` is "
           "|printed - derived| / max(|printed|, |derived|, 1) at the sample point.", "",
           f"- date: {when}"]
    out += [f"- {k}: {v}" for k, v in machine.items()]
    out += ["", f"**{summary(results, elapsed)}**", ""]
    header = ("equation", "quantity", "status", "method", "difference", "implementation",
              "printed", "derived", "note")
    body = [[r.equation, r.quantity, r.status, r.method, _difference(r), r.implementation,
             _code(r.printed), _code(r.derived), r.note] for r in results]
    out += [report.markdown_table(header, body)]
    errata = [r for r in results if r.status == "erratum"]
    if errata:
        out += ["", "## Errata", ""]
        for r in errata:
            out += [f"- **{r.equation}** ({r.quantity}): {r.note} Difference "
                    f"{_difference(r)} (relative to max(|printed|, |derived|, 1)) at "
                    f"{r.sample}.", f"  - printed: `{r.printed}`",
                    f"  - derived: `{r.derived}`"]
    others = [r for r in results if r.status in ("not-derived", "error")]
    if others:
        out += ["", "## Not derived", ""]
        out += [f"- **{r.equation}** ({r.quantity}) [{r.status}]: {r.note}" for r in others]
    return "\n".join(out) + "\n"


def exit_status(results: Sequence[Result]) -> int:
    """1 when nothing ran, a derivation raised or an implementation disagrees; else 0
    (errata are findings, not failures)."""
    if not results:
        return 1
    bad = any(r.status == "error" or r.implementation.startswith("differs") for r in results)
    return 1 if bad else 0
