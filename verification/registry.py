"""Claims and figures, and the registry they enter by decorator.

A **claim** pairs a thesis prediction (``theory/``) with an independent solver measurement
(``solvers/``). It is a function ``f(resolution: dict) -> list[Part]`` registered with
:func:`claim`; each :class:`Part` carries one predicted/measured pair, its tolerance and
the reason for that tolerance. The framework, never the claim, computes

.. math::

    e_\\mathrm{rel} = \\frac{|m - p|}{s}, \\qquad s = |p| \\text{ unless the part gives a scale},

and a part passes iff :math:`e_\\mathrm{rel} \\le \\mathrm{tolerance}`.

A **figure** is a function ``f(fidelity: str) -> matplotlib.figure.Figure`` registered with
:func:`figure` (id like ``"fig4.5"``).

Both decorators register into the module-level :data:`REGISTRY` (looked up at decoration
time, so a test may monkeypatch it) and return the decorated function unchanged, so a claim
or figure stays an ordinary callable in notebooks. A private :class:`Registry` offers the
same decorators as methods (``reg.claim``, ``reg.figure``).

Claims and figures register when their module is imported: :func:`discover` lists the
modules of a package (``verification.claims``, ``verification.figures``) in name order
without importing them, and :func:`load` imports them, raising :class:`ClaimModuleError`
for any that does not import.
"""

from __future__ import annotations

import fnmatch
import importlib
import math
import pkgutil
import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from numbers import Real
from typing import Any

__all__ = ["Resolution", "FIDELITIES", "ClaimModuleError", "Part", "Claim", "Figure",
           "matches", "keeps_part", "Registry", "REGISTRY", "claim", "figure", "discover",
           "load"]

#: A resolution is a plain dict of solver settings, e.g. ``{"N": 17, "dt": 1e-3}``.
Resolution = dict[str, Any]

#: The fidelity levels, cheapest first: ``quick`` for CI, ``paper`` for the thesis's own.
FIDELITIES = ("quick", "paper")

_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_\-]*(\.[A-Za-z0-9_\-]+)*$")
_SUFFIX = re.compile(r"^[A-Za-z0-9_\-]+(\.[A-Za-z0-9_\-]+)*$")


class ClaimModuleError(ImportError):
    """A module (or package) that holds claims or figures could not be imported."""


def _check_id(kind: str, value: object) -> str:
    if not isinstance(value, str) or not _ID.match(value):
        raise ValueError(
            f"{kind} id {value!r} is invalid: use dot-separated words of letters, digits, "
            "'_' and '-' (e.g. 'ch2.shear.rod-angle')"
        )
    return value


def _real(name: str, value: object, *, finite: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, Real):
        raise TypeError(f"Part.{name} must be a real number, got {type(value).__name__} {value!r}")
    out = float(value)
    if finite and not math.isfinite(out):
        raise ValueError(f"Part.{name} must be finite, got {out!r}")
    return out


@dataclass(frozen=True)
class Part:
    """One predicted/measured pair of a claim.

    ``suffix`` names the part: the full id is ``"<claim id>.<suffix>"`` (bare claim id when
    ``suffix`` is None or ""). ``scale`` normalizes the error (None: ``|predicted|``; give
    it when the prediction may vanish). ``tolerance`` bounds the relative error and
    ``reason`` says why that bound is right. ``resolution`` records what was actually used
    (None: the resolution dict the claim was called with). ``predicted`` and ``measured``
    are numbers (bools are refused: encode a qualitative result as a number); a non-finite
    value is accepted and makes the part fail.
    """

    quantity: str
    predicted: float
    measured: float
    tolerance: float
    reason: str
    suffix: str | None = None
    scale: float | None = None
    error_indicator: Mapping[str, Any] = field(default_factory=dict)
    resolution: Mapping[str, Any] | None = None
    note: str = ""

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "predicted", _real("predicted", self.predicted))
        set_(self, "measured", _real("measured", self.measured))
        tol = _real("tolerance", self.tolerance, finite=True)
        if tol < 0:
            raise ValueError(f"Part.tolerance must be >= 0, got {tol!r}")
        set_(self, "tolerance", tol)
        if self.scale is not None:
            scale = _real("scale", self.scale, finite=True)
            if scale <= 0:
                raise ValueError(f"Part.scale must be > 0 (or None for |predicted|), got {scale}")
            set_(self, "scale", scale)
        if not isinstance(self.reason, str) or not self.reason.strip():
            raise ValueError("Part.reason must say why the tolerance is right (non-empty str)")
        if not isinstance(self.quantity, str) or not self.quantity.strip():
            raise ValueError("Part.quantity must name what is compared (non-empty str)")
        if self.suffix == "":
            set_(self, "suffix", None)
        if self.suffix is not None and (
            not isinstance(self.suffix, str) or not _SUFFIX.match(self.suffix)
        ):
            raise ValueError(f"Part.suffix {self.suffix!r} is invalid (letters, digits, _ - .)")
        if not isinstance(self.error_indicator, Mapping):
            raise TypeError("Part.error_indicator must be a mapping name -> value")
        if self.resolution is not None and not isinstance(self.resolution, Mapping):
            raise TypeError("Part.resolution must be a mapping (or None)")

    def full_id(self, claim_id: str) -> str:
        """``claim_id.suffix``, or ``claim_id`` for an unnamed part."""
        return claim_id if self.suffix is None else f"{claim_id}.{self.suffix}"


@dataclass(frozen=True)
class Claim:
    """A registered claim: its id, thesis reference, resolutions per fidelity, trade ladder."""

    id: str
    func: Callable[[Resolution], Sequence[Part]]
    reference: str
    resolutions: Mapping[str, Resolution]
    trade: tuple[Resolution, ...] = ()

    @property
    def summary(self) -> str:
        """First line of the claim function's docstring ('' if none)."""
        doc = (self.func.__doc__ or "").strip()
        return doc.splitlines()[0] if doc else ""


@dataclass(frozen=True)
class Figure:
    """A registered figure: ``func(fidelity) -> matplotlib.figure.Figure``."""

    id: str
    func: Callable[[str], Any]
    title: str


def matches(pattern: str, claim_id: str) -> bool:
    """Does the ``--only`` glob select the claim ``claim_id``?

    Yes if the glob matches the id itself (``'ch2.shear.*'``), or matches it once a trailing
    ``'.*'`` is dropped (``'ch2.shear.rod-angle.*'``), or names one of its parts
    (``'ch2.shear.rod-angle.17pi18'``, ``'ch2.shear.rod-angle.17*'``): the pattern then
    starts with ``claim_id + '.'``. Matching is case-sensitive.
    """
    if fnmatch.fnmatchcase(claim_id, pattern):
        return True
    if pattern.endswith(".*") and fnmatch.fnmatchcase(claim_id, pattern[:-2]):
        return True
    return pattern.startswith(claim_id + ".")


def keeps_part(pattern: str, claim_id: str, part_id: str) -> bool:
    """Among the parts of a claim selected by ``pattern``, is ``part_id`` reported?

    All parts are, unless the pattern selected the claim only by naming parts (see
    :func:`matches`); then only the parts whose id the glob matches.
    """
    whole = fnmatch.fnmatchcase(claim_id, pattern) or (
        pattern.endswith(".*") and fnmatch.fnmatchcase(claim_id, pattern[:-2])
    )
    return whole or fnmatch.fnmatchcase(part_id, pattern)


class Registry:
    """Claims and figures keyed by id, in registration order; duplicate ids raise."""

    def __init__(self) -> None:
        self.claims: dict[str, Claim] = {}
        self.figures: dict[str, Figure] = {}

    def add_claim(self, item: Claim) -> Claim:
        if item.id in self.claims:
            raise ValueError(f"duplicate claim id {item.id!r}")
        self.claims[item.id] = item
        return item

    def add_figure(self, item: Figure) -> Figure:
        if item.id in self.figures:
            raise ValueError(f"duplicate figure id {item.id!r}")
        self.figures[item.id] = item
        return item

    def claim(
        self,
        id: str,
        *,
        reference: str,
        resolutions: Mapping[str, Resolution],
        trade: Iterable[Resolution] = (),
    ) -> Callable[[Callable], Callable]:
        """Decorator registering ``func(resolution) -> list[Part]`` as claim ``id``."""
        _check_id("claim", id)
        if not isinstance(reference, str) or not reference.strip():
            raise ValueError(f"claim {id!r}: reference must cite the thesis (non-empty str)")
        if not resolutions:
            raise ValueError(f"claim {id!r}: give at least one resolution, keys in {FIDELITIES}")
        unknown = set(resolutions) - set(FIDELITIES)
        if unknown:
            raise ValueError(
                f"claim {id!r}: unknown fidelities {sorted(unknown)}; valid: {FIDELITIES}"
            )
        ladder = tuple(trade)
        for res in (*resolutions.values(), *ladder):
            if not isinstance(res, Mapping):
                raise TypeError(f"claim {id!r}: a resolution must be a dict, got {res!r}")

        def register(func: Callable) -> Callable:
            self.add_claim(
                Claim(
                    id=id,
                    func=func,
                    reference=reference,
                    resolutions={k: dict(v) for k, v in resolutions.items()},
                    trade=tuple(dict(r) for r in ladder),
                )
            )
            return func

        return register

    def figure(self, id: str, *, title: str) -> Callable[[Callable], Callable]:
        """Decorator registering ``func(fidelity) -> Figure`` as figure ``id``."""
        _check_id("figure", id)

        def register(func: Callable) -> Callable:
            self.add_figure(Figure(id=id, func=func, title=title))
            return func

        return register

    def select_claims(self, patterns: Sequence[str] | None = None) -> list[Claim]:
        """Claims selected by any of the globs (all when ``patterns`` is empty/None)."""
        if not patterns:
            return list(self.claims.values())
        return [c for c in self.claims.values() if any(matches(p, c.id) for p in patterns)]

    def select_figures(self, patterns: Sequence[str] | None = None) -> list[Figure]:
        """Figures whose id matches any of the globs (all when ``patterns`` is empty/None)."""
        if not patterns:
            return list(self.figures.values())
        return [
            f
            for f in self.figures.values()
            if any(fnmatch.fnmatchcase(f.id, p) for p in patterns)
        ]


#: The registry the module-level decorators fill, and the CLI reads by default.
REGISTRY = Registry()


def claim(
    id: str,
    *,
    reference: str,
    resolutions: Mapping[str, Resolution],
    trade: Iterable[Resolution] = (),
) -> Callable[[Callable], Callable]:
    """Register a claim in :data:`REGISTRY`; see :meth:`Registry.claim`."""
    return REGISTRY.claim(id, reference=reference, resolutions=resolutions, trade=trade)


def figure(id: str, *, title: str) -> Callable[[Callable], Callable]:
    """Register a figure in :data:`REGISTRY`; see :meth:`Registry.figure`."""
    return REGISTRY.figure(id, title=title)


def discover(packages: Iterable[str]) -> tuple[str, ...]:
    """The modules of each package, package by package, each package's in name order.

    Modules and subpackages whose name starts with ``_`` are left out. Nothing but the
    packages themselves is imported (see :func:`load`); a package that does not import, or
    a name that is a plain module, raises :class:`ClaimModuleError`.
    """
    found: list[str] = []
    for name in packages:
        try:
            package = importlib.import_module(name)
        except Exception as exc:  # a listed package must load: never skip it silently
            raise ClaimModuleError(
                f"could not import claim package {name!r}: {type(exc).__name__}: {exc}"
            ) from exc
        path = getattr(package, "__path__", None)
        if path is None:
            raise ClaimModuleError(f"{name!r} is a module, not a package of claim modules")
        found += sorted(f"{name}.{info.name}" for info in pkgutil.iter_modules(path)
                        if not info.name.startswith("_"))
    return tuple(found)


def load(modules: Iterable[str]) -> None:
    """Import each claim module (which registers its claims); fail loudly on any error."""
    for name in modules:
        try:
            importlib.import_module(name)
        except Exception as exc:  # a found module must load: never skip it silently
            raise ClaimModuleError(
                f"could not import claim module {name!r}: {type(exc).__name__}: {exc}"
            ) from exc
