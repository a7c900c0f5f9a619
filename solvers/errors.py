"""The exception every solver raises instead of returning NaN."""

from __future__ import annotations

from typing import Any

__all__ = ["SolverError"]


class SolverError(RuntimeError):
    """A run failed: blow-up, a failed linear solve or a violated invariant.

    Attributes
    ----------
    reason : str
        What went wrong.
    time, step : float or None, int or None
        When, filled in by the run loop when the error surfaces inside a step.
    diagnostic : str
        A short tag of the failing part (``"blow-up"``, ``"length error"``,
        ``"tension equation"``, ...).
    hint : str
        What to change so that the run succeeds (empty if there is nothing to suggest).
    result : object or None
        The partial result of the run up to the failure (for the filament solver a
        :class:`~solvers.filament.SimulationResult` whose observers hold every record
        up to that point), or ``None``.
    """

    def __init__(self, message: str, *, time: float | None = None, step: int | None = None,
                 diagnostic: str = "", hint: str = "", result: Any = None):
        self.reason, self.time, self.step = message, time, step
        self.diagnostic, self.hint, self.result = diagnostic, hint, result
        super().__init__(self._text())

    def _text(self) -> str:
        where = []
        if self.time is not None:
            where.append(f"t = {self.time:.6g}")
        if self.step is not None:
            where.append(f"step {self.step}")
        prefix = f"[{', '.join(where)}] " if where else ""
        tail = f" (diagnostic: {self.diagnostic})" if self.diagnostic else ""
        hint = f". {self.hint}" if self.hint else ""
        return f"{prefix}{self.reason}{tail}{hint}"

    def located(self, *, time: float | None = None, step: int | None = None,
                hint: str | None = None, result: Any = None) -> SolverError:
        """A copy with the location, hint or partial result filled in where given.

        Parameters
        ----------
        time, step : float, int, optional
            Where the error surfaced (kept if already set).
        hint : str, optional
            Replaces the hint.
        result : object, optional
            The partial result to carry.

        Returns
        -------
        SolverError
            The new error (raise it ``from`` the original).
        """
        return SolverError(self.reason,
                           time=self.time if self.time is not None else time,
                           step=self.step if self.step is not None else step,
                           diagnostic=self.diagnostic,
                           hint=self.hint if hint is None else hint,
                           result=self.result if result is None else result)
