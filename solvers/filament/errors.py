"""The exception a filament run raises instead of returning NaN."""

from __future__ import annotations

__all__ = ["SolverError"]


class SolverError(RuntimeError):
    """A run stopped: blow-up, a failed linear solve or a violated invariant.

    Attributes ``time``, ``step`` and ``diagnostic`` say when and what; they are filled in
    by the integrator when the error surfaces inside a step.
    """

    def __init__(self, message: str, *, time: float | None = None, step: int | None = None,
                 diagnostic: str = ""):
        self.reason, self.time, self.step, self.diagnostic = message, time, step, diagnostic
        super().__init__(self._text())

    def _text(self) -> str:
        where = []
        if self.time is not None:
            where.append(f"t = {self.time:.6g}")
        if self.step is not None:
            where.append(f"step {self.step}")
        prefix = f"[{', '.join(where)}] " if where else ""
        tail = f" (diagnostic: {self.diagnostic})" if self.diagnostic else ""
        return f"{prefix}{self.reason}{tail}"

    def at(self, time: float, step: int) -> SolverError:
        """Return a copy located at ``time`` and ``step``."""
        return SolverError(self.reason, time=time, step=step, diagnostic=self.diagnostic)
