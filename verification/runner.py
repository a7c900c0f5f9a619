"""Run claims: call each claim function at a resolution, time it, score its parts.

The runner owns the arithmetic of a verdict: for each :class:`~verification.registry.Part`
it computes ``rel_error = |measured - predicted| / scale`` (``scale = |predicted|`` unless
the part gives one) and ``passed = rel_error <= tolerance``. A non-finite predicted or
measured value gives ``rel_error = nan`` and a failed row with a note; a claim function that
raises (or returns something other than a non-empty list of parts with distinct ids) gives
one failed row under the claim id with ``status = "error"`` and the exception message, and
the run goes on. ``wall_s`` is the ``time.perf_counter`` wall time of the whole claim call,
shared by all of its parts.
"""

from __future__ import annotations

import math
import sys
import time
import traceback
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any, TextIO

from .registry import Claim, Part, Resolution, keeps_part, matches

__all__ = ["STATUSES", "Record", "score", "run_claim", "run", "run_trade", "compact",
           "total_wall"]

#: Values of :attr:`Record.status`.
STATUSES = ("pass", "fail", "error")


@dataclass(frozen=True)
class Record:
    """One row of a report: a scored part (or a claim that raised)."""

    id: str
    claim: str
    reference: str
    quantity: str
    predicted: float
    measured: float
    scale: float
    rel_error: float
    tolerance: float
    passed: bool
    status: str
    wall_s: float
    fidelity: str
    resolution: dict[str, Any]
    error_indicator: dict[str, Any]
    reason: str
    note: str
    traceback: str = ""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def score(part: Part) -> tuple[float, float, bool, str]:
    """``(scale, rel_error, passed, note)`` of a part; no exception for bad numbers."""
    p, m = part.predicted, part.measured
    scale = abs(p) if part.scale is None else part.scale
    bad = [f"{name} is {v!r}" for name, v in (("predicted", p), ("measured", m))
           if not math.isfinite(v)]
    if bad:
        return scale, math.nan, False, "not finite: " + ", ".join(bad)
    if scale == 0.0:  # predicted == 0 and no scale: only an exact match passes
        if m == p:
            return scale, 0.0, True, ""
        return scale, math.inf, False, "predicted is 0 and no scale given: set Part.scale"
    rel = abs(m - p) / scale
    return scale, rel, rel <= part.tolerance, ""


def _join(*notes: str) -> str:
    return "; ".join(n for n in notes if n)


def _error_record(claim: Claim, fidelity: str, resolution: Resolution, wall: float,
                  message: str, trace: str = "") -> Record:
    nan = math.nan
    return Record(
        id=claim.id, claim=claim.id, reference=claim.reference, quantity=claim.summary,
        predicted=nan, measured=nan, scale=nan, rel_error=nan, tolerance=nan,
        passed=False, status="error", wall_s=wall, fidelity=fidelity,
        resolution=dict(resolution), error_indicator={}, reason="", note=message,
        traceback=trace,
    )


def _check_parts(claim: Claim, parts: object) -> list[str]:
    """Validate what a claim returned; the full part ids, or raise."""
    if isinstance(parts, Part) or not isinstance(parts, Sequence) or not parts:
        raise TypeError(f"claim returned {parts!r}; expected a non-empty list of Part")
    for p in parts:
        if not isinstance(p, Part):
            raise TypeError(f"claim returned a {type(p).__name__} among its parts")
    ids = [p.full_id(claim.id) for p in parts]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ValueError(f"claim returned duplicate part ids {dup}")
    return ids


def run_claim(claim: Claim, fidelity: str, resolution: Resolution | None = None,
              patterns: Sequence[str] | None = None) -> list[Record]:
    """Call ``claim`` at ``resolution`` (default: its resolution for ``fidelity``) and score.

    With ``patterns`` (``--only`` globs), report only the parts they keep (see
    :func:`verification.registry.keeps_part`); keeping none is an error row.
    """
    res = dict(claim.resolutions[fidelity] if resolution is None else resolution)
    start = time.perf_counter()
    try:
        parts = claim.func(dict(res))
        wall = time.perf_counter() - start
        ids = _check_parts(claim, parts)
    except Exception as exc:
        wall = time.perf_counter() - start
        return [_error_record(claim, fidelity, res, wall, f"raised {type(exc).__name__}: {exc}",
                              traceback.format_exc())]
    chosen = [p for p in patterns or () if matches(p, claim.id)]
    records = []
    for part, pid in zip(parts, ids, strict=True):
        if chosen and not any(keeps_part(p, claim.id, pid) for p in chosen):
            continue
        scale, rel, ok, why = score(part)
        records.append(Record(
            id=pid, claim=claim.id, reference=claim.reference, quantity=part.quantity,
            predicted=part.predicted, measured=part.measured, scale=scale, rel_error=rel,
            tolerance=part.tolerance, passed=ok, status="pass" if ok else "fail",
            wall_s=wall, fidelity=fidelity,
            resolution=dict(res if part.resolution is None else part.resolution),
            error_indicator=dict(part.error_indicator), reason=part.reason,
            note=_join(part.note, why),
        ))
    if not records:
        return [_error_record(claim, fidelity, res, wall,
                              f"--only {chosen} kept none of its parts {ids}")]
    return records


def _verdict(records: Sequence[Record]) -> str:
    if len(records) == 1 and records[0].status == "error":
        return records[0].note
    failed = sum(not r.passed for r in records)
    n = len(records)
    parts = f"{n} part" + ("s" if n != 1 else "")
    return f"{parts}, " + ("all passed" if failed == 0 else f"{failed} failed")


def _stream(progress: TextIO | bool | None) -> TextIO | None:
    """True: the current ``sys.stderr``; False/None: silent; else the given stream."""
    if progress is True:
        return sys.stderr
    return progress or None


def _call(claim: Claim, fidelity: str, resolution: Resolution | None, label: str,
          patterns: Sequence[str] | None, progress: TextIO | None) -> list[Record]:
    """run_claim with its progress line (and the traceback of a claim that raised)."""
    if progress is not None:
        print(f"{label} ...", end=" ", file=progress, flush=True)
    rows = run_claim(claim, fidelity, resolution, patterns)
    if progress is not None:
        print(f"{rows[0].wall_s:.2f} s, {_verdict(rows)}", file=progress, flush=True)
        for r in rows:
            if r.traceback:
                print(r.traceback, file=progress, end="", flush=True)
    return rows


def run(claims: Sequence[Claim], fidelity: str = "quick", *,
        patterns: Sequence[str] | None = None,
        progress: TextIO | bool | None = True) -> tuple[list[Record], list[Claim]]:
    """Run ``claims`` in order at ``fidelity``; return ``(records, skipped claims)``.

    A claim without a resolution for ``fidelity`` is skipped. Progress lines go to
    ``progress`` (True: ``sys.stderr``; None/False: silent), e.g.
    ``[2/7] ch2.shear.rod-tension ... 1.30 s, 2 parts, all passed``.
    """
    progress = _stream(progress)
    records: list[Record] = []
    skipped: list[Claim] = []
    n = len(claims)
    for i, c in enumerate(claims, 1):
        if fidelity not in c.resolutions:
            skipped.append(c)
            if progress is not None:
                print(f"[{i}/{n}] {c.id} ... skipped (no {fidelity!r} resolution)",
                      file=progress, flush=True)
            continue
        records += _call(c, fidelity, None, f"[{i}/{n}] {c.id}", patterns, progress)
    return records, skipped


def run_trade(claims: Sequence[Claim], *, patterns: Sequence[str] | None = None,
              progress: TextIO | bool | None = True) -> list[Record]:
    """Run each claim at every resolution of its trade ladder (fidelity ``"trade"``).

    Claims without a ladder are ignored. Rows come claim by claim, ladder order.
    """
    progress = _stream(progress)
    records: list[Record] = []
    ladders = [c for c in claims if c.trade]
    n = sum(len(c.trade) for c in ladders)
    i = 0
    for c in ladders:
        for res in c.trade:
            i += 1
            label = f"[{i}/{n}] {c.id} {compact(res)}"
            records += _call(c, "trade", res, label, patterns, progress)
    return records


def compact(resolution: Resolution) -> str:
    """``{"N": 17, "dt": 1e-3}`` -> ``"N=17 dt=0.001"``."""
    return " ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                    for k, v in resolution.items())


def total_wall(records: Sequence[Record]) -> float:
    """Sum of claim wall times, each claim call counted once.

    The parts of one call carry the identical ``wall_s`` float, which identifies the call.
    """
    return sum({(r.claim, r.wall_s): r.wall_s for r in records}.values())
