"""Format run records: a fixed-width table, report.md, report.json, the trade table.

Every function here is pure (records in, text out) except :func:`machine_info`, which reads
the platform. JSON has no NaN or infinity: non-finite floats (the error rows' predicted,
measured, rel_error; a non-finite measurement) are written as ``null``, and the row's
``note`` says what happened. ``wall_s`` is the wall time of the whole claim call, shared by
the parts of that call.
"""

from __future__ import annotations

import json
import math
import os
import platform
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from .runner import Record, compact, total_wall

__all__ = ["COLUMNS", "TRADE_COLUMNS", "jsonable", "to_json", "num", "verdict", "cells",
           "fixed_width", "table", "summary", "machine_info", "markdown_table", "markdown",
           "trade_rows", "trade_table", "trade_markdown"]

COLUMNS = ("id", "reference", "predicted", "measured", "rel. error", "tolerance", "pass",
           "wall s")


def jsonable(obj: Any) -> Any:
    """Plain JSON types: numpy scalars/arrays unwrapped, non-finite floats -> None."""
    if isinstance(obj, Mapping):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else None
    if obj is None or isinstance(obj, str):
        return obj
    return str(obj)


def to_json(rows: Sequence[Record] | Sequence[Mapping[str, Any]]) -> str:
    """The JSON list of records (strict JSON: ``allow_nan=False``)."""
    plain = [r.to_dict() if isinstance(r, Record) else dict(r) for r in rows]
    return json.dumps(jsonable(plain), indent=2, allow_nan=False) + "\n"


def num(x: float, spec: str = ".6g") -> str:
    """A number for a table; '-' for NaN (error rows)."""
    return "-" if math.isnan(x) else format(x, spec)


def verdict(r: Record) -> str:
    return {"pass": "pass", "fail": "FAIL", "error": "ERROR"}[r.status]


def cells(r: Record) -> list[str]:
    return [r.id, r.reference, num(r.predicted), num(r.measured), num(r.rel_error, ".2e"),
            num(r.tolerance, ".1e"), verdict(r), f"{r.wall_s:.3g}"]


def fixed_width(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """Left-aligned text columns separated by two spaces, with a rule under the header."""
    widths = [max(len(str(c)) for c in col) for col in zip(header, *rows, strict=True)]
    line = "  ".join

    def fmt(row: Sequence[str]) -> str:
        return line(str(c).ljust(w) for c, w in zip(row, widths, strict=True)).rstrip()

    return "\n".join([fmt(header), line("-" * w for w in widths), *map(fmt, rows)]) + "\n"


def table(records: Sequence[Record]) -> str:
    """The stdout table; notes (errors, non-finite values) listed below it."""
    out = fixed_width(COLUMNS, [cells(r) for r in records])
    notes = [f"  {r.id}: {r.note}" for r in records if r.note]
    return out + ("notes:\n" + "\n".join(notes) + "\n" if notes else "")


def summary(records: Sequence[Record], skipped: Sequence[Any] = (),
            elapsed: float | None = None) -> str:
    """``'5 passed / 2 failed (1 raised), 1 skipped; claim wall time 3.2 s'``."""
    passed = sum(r.passed for r in records)
    raised = sum(r.status == "error" for r in records)
    text = f"{passed} passed / {len(records) - passed} failed"
    if raised:
        text += f" ({raised} raised)"
    if skipped:
        text += f", {len(skipped)} skipped"
    text += f"; claim wall time {total_wall(records):.2f} s"
    if elapsed is not None:
        text += f" (elapsed {elapsed:.2f} s)"
    return text


def machine_info() -> dict[str, Any]:
    """Where the run happened: platform, Python, numpy, CPU count."""
    return {"platform": platform.platform(), "python": platform.python_version(),
            "numpy": np.__version__, "cpu_count": os.cpu_count()}


def _md(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(map(_md, header)) + " |",
             "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(map(_md, row)) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def markdown(records: Sequence[Record], *, fidelity: str, when: str,
             machine: Mapping[str, Any], skipped: Sequence[Any] = (),
             figures: Sequence[tuple[str, str, str]] = (), elapsed: float | None = None) -> str:
    """report.md: header, table, tolerances, figures (``(id, title, relative path)``)."""
    out = ["# viscous-filaments verification report", "",
           f"- date: {when}", f"- fidelity: `{fidelity}`"]
    out += [f"- {k}: {v}" for k, v in machine.items()]
    out += ["", f"**{summary(records, skipped, elapsed)}**", "",
            markdown_table(COLUMNS, [[f"`{c[0]}`", *c[1:]] for c in map(cells, records)]),
            "`rel. error` = |measured - predicted| / scale (scale = |predicted| unless the "
            "claim sets one); a part passes iff rel. error <= tolerance. `wall s` is the wall "
            "time of the whole claim call, shared by all of its parts.", ""]
    if skipped:
        out += ["## Skipped", ""]
        out += [f"- `{c.id}`: no `{fidelity}` resolution" for c in skipped]
        out.append("")
    out += ["## Tolerances", ""]
    for r in records:
        res = compact(r.resolution) or "-"
        if r.status == "error":
            out.append(f"- `{r.id}` ({r.reference}): **error** {_md(r.note)}")
            continue
        line = (f"- `{r.id}` ({r.reference}): {_md(r.quantity)}; tolerance "
                f"{r.tolerance:.1e} because {_md(r.reason)}. Resolution `{res}`")
        if r.error_indicator:
            ind = ", ".join(f"{k} = {num(float(v), '.3g') if _isnum(v) else v}"
                            for k, v in r.error_indicator.items())
            line += f"; error indicators: {ind}"
        out.append(line + (f". Note: {_md(r.note)}" if r.note else "."))
    out.append("")
    if figures:
        out += ["## Figures", ""]
        for fid, title, path in figures:
            out += [f"### {fid}: {_md(title)}", "", f"![{_md(title)}]({path})", ""]
    return "\n".join(out)


def _isnum(v: Any) -> bool:
    return isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)


def _ratio(a: float, b: float) -> float:
    """a / b, NaN when undefined (b zero or either non-finite)."""
    if not (math.isfinite(a) and math.isfinite(b)) or b == 0.0:
        return math.nan
    return a / b


def trade_rows(records: Sequence[Record]) -> list[dict[str, Any]]:
    """Trade records grouped by part id (ladder order) with ratios to the previous rung.

    ``wall_ratio = wall_s / previous wall_s`` (the cost of the finer rung) and
    ``error_ratio = rel_error / previous rel_error`` (below 1: the error fell); NaN on a
    part's first rung or when undefined.
    """
    groups: dict[str, list[Record]] = {}
    for r in records:
        groups.setdefault(r.id, []).append(r)
    rows = []
    for pid, rs in groups.items():
        prev = None
        for r in rs:
            rows.append({
                "id": pid, "claim": r.claim, "resolution": dict(r.resolution),
                "rel_error": r.rel_error, "tolerance": r.tolerance, "passed": r.passed,
                "wall_s": r.wall_s,
                "wall_ratio": math.nan if prev is None else _ratio(r.wall_s, prev.wall_s),
                "error_ratio": math.nan if prev is None else _ratio(r.rel_error, prev.rel_error),
                "note": r.note,
            })
            prev = r
    return rows


TRADE_COLUMNS = ("id", "resolution", "rel. error", "wall s", "wall ratio", "error ratio",
                 "pass")


def _trade_cells(row: Mapping[str, Any]) -> list[str]:
    return [row["id"], compact(row["resolution"]), num(row["rel_error"], ".2e"),
            f"{row['wall_s']:.3g}", num(row["wall_ratio"], ".2f"),
            num(row["error_ratio"], ".3g"), "pass" if row["passed"] else "FAIL"]


def trade_table(rows: Sequence[Mapping[str, Any]]) -> str:
    """Fixed-width trade table (from :func:`trade_rows`)."""
    out = fixed_width(TRADE_COLUMNS, [_trade_cells(r) for r in rows])
    notes = [f"  {r['id']} [{compact(r['resolution'])}]: {r['note']}" for r in rows if r["note"]]
    return out + ("notes:\n" + "\n".join(notes) + "\n" if notes else "")


def trade_markdown(rows: Sequence[Mapping[str, Any]], *, when: str,
                   machine: Mapping[str, Any]) -> str:
    """trade.md: the speed/accuracy table of each claim's resolution ladder."""
    out = ["# viscous-filaments speed/accuracy trade", "", f"- date: {when}"]
    out += [f"- {k}: {v}" for k, v in machine.items()]
    out += ["", markdown_table(TRADE_COLUMNS, [_trade_cells(r) for r in rows]),
            "`wall ratio` = wall s / wall s of the previous rung of the same part; "
            "`error ratio` = rel. error / previous rel. error (below 1: the error fell). "
            "`wall s` is the wall time of the whole claim call, shared by its parts.", ""]
    return "\n".join(out)
