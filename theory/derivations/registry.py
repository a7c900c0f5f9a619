r"""The registry of derived formulas and the comparison that decides their status.

A :class:`Formula` pairs three things for one closed form of the thesis:

``derive``
    a function that starts from what the thesis states as the starting point (an integral,
    an ODE with its boundary conditions, an expansion, a projection) and returns the
    derived sympy expression;
``printed``
    the formula transcribed exactly as printed (a sympy expression), or, for a number the
    thesis prints rounded (a coefficient, a threshold), the printed digits as a string;
``implementation``
    optionally, the function of :mod:`theory` that evaluates the formula, called with the
    float values of a sample point.

:func:`check` compares them and returns a :class:`Result` whose ``status`` is
``confirmed`` (printed equals derived), ``erratum`` (they differ: ``note`` says what is
wrong) or ``not-derived`` (``note`` says why). Equality is decided by
``simplify(derived - printed) == 0`` when sympy can show it, and otherwise by evaluation
at the formula's sample points at 30 significant digits (mpmath); the result records
which (``method``). A printed decimal is confirmed when the derived value rounds to it
(half a unit of its last printed digit). The implementation is compared with the derived
expression at the sample points to :data:`IMPLEMENTATION_RTOL` (it computes in float64).

Registration is by decorator in the chapter modules::

    @formula("2.30", "rod angle in shear", printed=lambda: ..., samples=[{"t": 1, ...}],
             implementation=lambda p: shear.rod_angle(p["t"], p["theta0"]))
    def rod_angle():
        ...  # solve the ODE from its initial condition
        return theta

and :func:`not_derived` records a formula that is not derived, with the reason.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from decimal import Decimal
from functools import cache
from typing import Any

import mpmath as mp
import sympy as sp

__all__ = [
    "DIGITS",
    "IMPLEMENTATION_RTOL",
    "NUMERIC_RTOL",
    "STATUSES",
    "Comparison",
    "Formula",
    "FORMULAS",
    "Result",
    "check",
    "compare",
    "formula",
    "is_zero",
    "not_derived",
    "numeric_value",
]

#: Significant digits of the numerical fallback comparison (mpmath).
DIGITS = 30
#: Two expressions agree numerically when they differ by less than this, relative to the
#: larger of their magnitudes and 1 (about 5 digits of margin below DIGITS).
NUMERIC_RTOL = 1e-25
#: Agreement required between the float64 implementation in theory/ and the derived form.
IMPLEMENTATION_RTOL = 1e-10
STATUSES = ("confirmed", "erratum", "not-derived")

Sample = Mapping[str, Any]


@dataclass(frozen=True)
class Formula:
    """One printed closed form of the thesis, with its derivation (see the module doc)."""

    equation: str
    quantity: str
    derive: Callable[[], Any] | None
    printed: Callable[[], Any] | None = None
    samples: tuple[Sample, ...] = ()
    implementation: Callable[[Sample], Any] | None = None
    note: str = ""
    slow: bool = False
    simplify: bool = True
    module: str = ""

    @property
    def id(self) -> str:
        """``"<equation>: <quantity>"``, unique in the registry."""
        return f"{self.equation}: {self.quantity}"


#: Every registered formula, in registration order (chapter modules append on import).
FORMULAS: list[Formula] = []


def _register(f: Formula) -> Formula:
    if any(g.id == f.id for g in FORMULAS):
        raise ValueError(f"formula {f.id!r} is registered twice")
    if f.derive is not None and f.printed is None:
        raise ValueError(f"formula {f.id!r}: give the printed form")
    if f.derive is None and not f.note:
        raise ValueError(f"formula {f.id!r} is not derived: say why in note")
    FORMULAS.append(f)
    return f


def formula(equation: str, quantity: str, *, printed: Callable[[], Any],
            samples: Sequence[Sample] = (), implementation: Callable[[Sample], Any] | None = None,
            note: str = "", slow: bool = False,
            simplify: bool = True) -> Callable[[Callable[[], Any]], Callable[[], Any]]:
    """Register the decorated zero-argument derivation (cached: derived once per process).

    ``printed`` returns the printed form (a sympy expression or a decimal string);
    ``samples`` are points ``{symbol name: value}`` for the numerical comparison (exact
    values such as ``sp.Rational(1, 3)`` or strings keep the 30 digits honest);
    ``note`` says, for an erratum, what is wrong with the printed form; ``slow``
    derivations run only when asked for; ``simplify=False`` skips straight to the
    numerical comparison (for expressions sympy cannot simplify in reasonable time).

    Parameters
    ----------
    equation : str
        The thesis's equation label, e.g. ``"2.30"``.
    quantity : str
        What the formula gives; with ``equation`` it makes the unique id.
    printed : callable
        Zero-argument function returning the printed form (sympy expression, or a
        decimal string for a printed rounded number).
    samples : sequence of mapping
        Sample points ``{symbol name: value}`` for the numerical comparisons.
    implementation : callable, optional
        Function of a sample (float values) evaluating the formula with :mod:`theory`.
    note : str
        For an erratum, what is wrong with the printed form.
    slow : bool
        Whether the derivation runs only when slow formulas are asked for.
    simplify : bool
        Whether ``simplify`` is tried before the numerical comparison.

    Returns
    -------
    callable
        The decorator: it registers the derivation and returns it cached.
    """
    def wrap(derive: Callable[[], Any]) -> Callable[[], Any]:
        cached = cache(derive)
        _register(Formula(equation, quantity, cached, printed, tuple(samples), implementation,
                          note, slow, simplify, derive.__module__))
        return cached
    return wrap


def not_derived(equation: str, quantity: str, reason: str, *, module: str = "") -> Formula:
    """Record a printed formula that is not derived here, and why.

    Parameters
    ----------
    equation : str
        The thesis's equation label.
    quantity : str
        What the formula gives.
    reason : str
        Why it is not derived (stored as the note).
    module : str
        The module recording it (usually ``__name__``).

    Returns
    -------
    Formula
        The registered formula (with ``derive`` None).
    """
    return _register(Formula(equation, quantity, None, note=reason, module=module))


# ----------------------------------------------------------------------------------------
# comparison
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Comparison:
    """Outcome of comparing two expressions: ``method`` is ``"simplify"`` (sympy proved the
    difference zero), ``"numeric"`` (30-digit evaluation at the samples) or ``"decimal"``
    (a printed rounded number); ``difference`` is the largest relative difference found
    (0 for a symbolic proof), at ``sample``."""

    equal: bool
    method: str
    difference: float
    sample: Sample | None = None


def _elements(expr) -> list:
    if isinstance(expr, sp.MatrixBase):
        return list(expr)
    if isinstance(expr, (tuple, list)):
        return [e for x in expr for e in _elements(x)]
    if isinstance(expr, sp.Equality):
        return [expr.lhs - expr.rhs]
    return [sp.sympify(expr)]


def _substitution(expr, sample: Sample) -> dict:
    names = {s.name: s for s in sp.sympify(expr).free_symbols}
    return {names[k]: sp.nsimplify(v) if isinstance(v, str) else v
            for k, v in sample.items() if k in names}


def numeric_value(expr: Any, sample: Sample, digits: int = DIGITS) -> list[mp.mpc]:
    """The elements of ``expr`` evaluated at ``sample`` with ``digits`` significant digits
    (mpmath complex numbers). Raises ``ValueError`` if a free symbol is left unassigned.

    Parameters
    ----------
    expr : sympy expression, matrix, equality, or tuple/list of them
        What to evaluate (an equality counts as ``lhs - rhs``).
    sample : mapping
        ``{symbol name: value}``; string values are read exactly (``nsimplify``).
    digits : int
        Significant digits of the evaluation.

    Returns
    -------
    list of mpmath.mpc
        The values of the elements of ``expr``, flattened.
    """
    values = []
    for e in _elements(expr):
        e = sp.sympify(e)
        sub = e.subs(_substitution(e, sample))
        left = sub.free_symbols
        if left:
            raise ValueError(f"sample {dict(sample)} leaves {sorted(map(str, left))} unassigned")
        re_part, im_part = sp.N(sub, digits + 10).as_real_imag()
        with mp.workdps(digits + 10):
            values.append(mp.mpc(mp.mpf(str(sp.Float(re_part, digits + 10))),
                                 mp.mpf(str(sp.Float(im_part, digits + 10)))))
    return values


def _relative_difference(a: list, b: list) -> float:
    if len(a) != len(b):
        return float("inf")
    worst = 0.0
    with mp.workdps(DIGITS + 10):
        for x, y in zip(a, b, strict=True):
            scale = max(abs(x), abs(y), 1)
            worst = max(worst, float(abs(x - y) / scale))
    return worst


def is_zero(expr: Any) -> bool:
    """Whether sympy shows ``expr`` to be zero (directly, expanded, or simplified).

    Parameters
    ----------
    expr : Any
        A sympy expression (or anything ``sympify`` accepts).

    Returns
    -------
    bool
        True if ``expr``, ``expand(expr)`` or ``simplify(expr)`` is 0; False otherwise,
        including when ``simplify`` fails.
    """
    expr = sp.sympify(expr)
    if expr == 0 or sp.expand(expr) == 0:
        return True
    try:
        return sp.simplify(expr) == 0
    except (TypeError, NotImplementedError, RecursionError):
        return False


def _decimal_places(text: str) -> int:
    exponent = Decimal(text.strip()).as_tuple().exponent
    return -exponent if isinstance(exponent, int) else 0


def compare(derived: Any, printed: Any, samples: Sequence[Sample] = (), *,
            simplify: bool = True) -> Comparison:
    """Compare a derived expression with a printed one (see the module doc).

    Parameters
    ----------
    derived : sympy expression, matrix, or tuple/list of them
        The derived form.
    printed : sympy expression, matrix, tuple/list of them, or str
        The printed form; a string is a printed rounded decimal.
    samples : sequence of mapping
        Sample points ``{symbol name: value}`` for the numerical comparison (the first
        one for a decimal).
    simplify : bool
        Whether ``simplify`` is tried before the numerical comparison.

    Returns
    -------
    Comparison
        Whether the forms agree, by which method, and the largest relative difference.
    """
    if isinstance(printed, str):        # a printed rounded decimal
        sample = samples[0] if samples else {}
        value = numeric_value(derived, sample)
        if len(value) != 1 or abs(mp.im(value[0])) > 10 ** (-DIGITS + 5) * max(1, abs(value[0])):
            return Comparison(False, "decimal", float("inf"), sample)
        v = mp.re(value[0])
        half_unit = mp.mpf(10) ** (-_decimal_places(printed)) / 2
        p = mp.mpf(printed.strip())
        return Comparison(bool(abs(v - p) <= half_unit), "decimal",
                          float(abs(v - p) / max(abs(p), 1)), sample)
    d, p = _elements(derived), _elements(printed)
    if len(d) != len(p):
        return Comparison(False, "shape", float("inf"))
    if simplify and all(is_zero(x - y) for x, y in zip(d, p, strict=True)):
        return Comparison(True, "simplify", 0.0)
    if not samples:
        raise ValueError("simplify could not show the two forms equal and there are no "
                         "sample points for the numerical comparison: give samples")
    worst, where = -1.0, None
    for sample in samples:
        diff = _relative_difference(numeric_value(d, sample), numeric_value(p, sample))
        if diff > worst:
            worst, where = diff, sample
    return Comparison(worst <= NUMERIC_RTOL, "numeric", worst, where)


# ----------------------------------------------------------------------------------------
# checking one formula
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Result:
    """One row of the errata table."""

    equation: str
    quantity: str
    module: str
    status: str
    printed: str
    derived: str
    method: str
    difference: float | None
    sample: dict | None
    implementation: str
    implementation_difference: float | None
    note: str
    wall_s: float
    extra: dict = field(default_factory=dict)

    @property
    def id(self) -> str:
        return f"{self.equation}: {self.quantity}"


def _as_text(expr) -> str:
    if isinstance(expr, str):
        return expr
    return sp.sstr(expr)


def _implementation_check(f: Formula, derived) -> tuple[str, float | None]:
    if f.implementation is None:
        return "none", None
    if not f.samples:
        raise ValueError(f"formula {f.id!r} has an implementation but no samples")
    worst = 0.0
    for sample in f.samples:
        floats = {k: float(sp.nsimplify(v) if isinstance(v, str) else v)
                  for k, v in sample.items()}
        got = f.implementation(floats)
        got = [complex(x) for x in (got if isinstance(got, (tuple, list)) else [got])]
        want = [complex(v) for v in numeric_value(derived, sample)]
        if len(got) != len(want):
            return "differs (shape)", float("inf")
        for g, w in zip(got, want, strict=True):
            worst = max(worst, abs(g - w) / max(abs(w), 1e-300))
    return ("matches" if worst <= IMPLEMENTATION_RTOL else "differs"), worst


def check(f: Formula) -> Result:
    """Derive ``f``, compare it with the printed form and the implementation.

    Parameters
    ----------
    f : Formula
        A registered formula.

    Returns
    -------
    Result
        Its status (``confirmed``, ``erratum`` or ``not-derived``) and the comparisons.
    """
    start = time.perf_counter()
    if f.derive is None:
        return Result(f.equation, f.quantity, f.module, "not-derived", "", "", "-", None, None,
                      "none", None, f.note, time.perf_counter() - start)
    derived = f.derive()
    printed = f.printed()
    cmp = compare(derived, printed, f.samples, simplify=f.simplify)
    impl, impl_diff = _implementation_check(f, derived)
    status = "confirmed" if cmp.equal else "erratum"
    if status == "erratum" and not f.note:
        raise ValueError(f"formula {f.id!r} disagrees with its derivation "
                         f"(difference {cmp.difference:.3g}) but has no note saying why")
    return Result(f.equation, f.quantity, f.module, status, _as_text(printed),
                  _as_text(derived), cmp.method, cmp.difference,
                  dict(cmp.sample) if cmp.sample is not None else None, impl, impl_diff,
                  f.note if status != "confirmed" else "", time.perf_counter() - start)
