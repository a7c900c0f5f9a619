"""How a claim turns a predicted and a measured curve into one Part."""

from __future__ import annotations

import numpy as np

__all__ = ["worst_point"]


def worst_point(predicted, measured) -> tuple[float, float]:
    """(predicted, measured) at the sample where they differ most (arrays of one shape)."""
    predicted, measured = np.broadcast_arrays(np.asarray(predicted, dtype=float),
                                              np.asarray(measured, dtype=float))
    i = int(np.argmax(np.abs(measured - predicted)))
    return float(predicted.flat[i]), float(measured.flat[i])
