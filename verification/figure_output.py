"""Render registered thesis figures to PNG (the figure functions are in
:mod:`verification.figures`).

A figure function (registered with :func:`verification.registry.figure`) takes the fidelity
(``"quick"`` or ``"paper"``) and returns a :class:`matplotlib.figure.Figure`. Writing uses
the non-interactive Agg backend, selected before pyplot is imported; figure code may build
its figure with ``matplotlib.figure.Figure()`` or with pyplot. Each figure is closed after
it is written.
"""

from __future__ import annotations

import traceback
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

from .registry import Figure

__all__ = ["DPI", "Written", "pyplot", "use_agg", "write_figure", "write_figures"]

#: Default resolution of the written PNG files (dots per inch).
DPI = 120


def pyplot():
    """``matplotlib.pyplot``, imported on first use so that importing a claim module does
    not import it (and the backend can still be chosen)."""
    import matplotlib.pyplot as plt

    return plt


def use_agg() -> None:
    """Select the Agg backend (no display needed); call before importing pyplot."""
    import matplotlib

    matplotlib.use("Agg")


@dataclass(frozen=True)
class Written:
    """Outcome of one figure: the PNG path, or the error that prevented it."""

    figure: Figure
    path: Path | None
    error: str = ""


def write_figure(fig: Figure, fidelity: str, out_dir: Path, dpi: int = DPI) -> Path:
    """Call the figure function and save ``<out_dir>/<id>.png``; return the path."""
    use_agg()
    import matplotlib.figure
    import matplotlib.pyplot as plt

    made = fig.func(fidelity)
    if not isinstance(made, matplotlib.figure.Figure):
        raise TypeError(f"figure {fig.id!r} returned {type(made).__name__}, expected a "
                        "matplotlib.figure.Figure")
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{fig.id}.png"
    try:
        made.savefig(path, dpi=dpi)
    finally:
        plt.close(made)
    return path


def write_figures(figs: Sequence[Figure], fidelity: str, out_dir: Path, dpi: int = DPI,
                  progress: TextIO | None = None) -> list[Written]:
    """Write every figure; a figure that fails is recorded (not fatal).

    Progress lines, and the traceback of a failing figure, go to ``progress`` (None: silent).
    """
    done = []
    for i, fig in enumerate(figs, 1):
        if progress is not None:
            print(f"[{i}/{len(figs)}] figure {fig.id} ...", end=" ", file=progress, flush=True)
        try:
            path = write_figure(fig, fidelity, out_dir, dpi)
        except Exception as exc:
            done.append(Written(fig, None, f"raised {type(exc).__name__}: {exc}"))
            if progress is not None:
                print(done[-1].error, file=progress)
                traceback.print_exc(file=progress)
            continue
        done.append(Written(fig, path))
        if progress is not None:
            print(path, file=progress, flush=True)
    return done
