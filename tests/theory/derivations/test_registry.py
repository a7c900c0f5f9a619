"""Tests for theory.derivations.registry: the comparison that decides a formula's status."""

import pytest
import sympy as sp

from theory.derivations import registry as R

x, y = sp.symbols("x y")


def _formula(derive, printed, **options):
    return R.Formula("T.1", "test", derive, printed, **options)


def test_simplify_proves_an_identity():
    c = R.compare(sp.Integer(1), sp.sin(x) ** 2 + sp.cos(x) ** 2)
    assert c.equal and c.method == "simplify" and c.difference == 0.0


def test_numeric_fallback_at_30_digits_detects_a_difference_of_1e_20():
    # below float64 resolution but far above the 30-digit comparison's threshold
    c = R.compare(sp.exp(x), sp.exp(x) * (1 + sp.Rational(1, 10**20)), [{"x": "1/3"}],
                  simplify=False)
    assert not c.equal and c.method == "numeric"
    assert c.difference == pytest.approx(1e-20, rel=1e-6)
    same = R.compare(sp.gamma(x + 1) / sp.gamma(x), x, [{"x": "1/3"}, {"x": 2.5}],
                     simplify=False)
    assert same.equal and same.method == "numeric" and same.difference < R.NUMERIC_RTOL


def test_numeric_fallback_needs_samples_and_every_symbol():
    with pytest.raises(ValueError, match="samples"):
        R.compare(sp.besselj(0, x), 2 * sp.besselj(0, x), [], simplify=False)
    with pytest.raises(ValueError, match="unassigned"):
        R.compare(x + y, x, [{"x": 1}], simplify=False)


def test_printed_decimals_are_checked_to_their_last_digit():
    assert R.compare(sp.sqrt(2), "1.4142", [{}]).equal
    assert not R.compare(sp.sqrt(2), "1.4143", [{}]).equal      # 1.41421...: off by 8.6e-5
    assert R.compare(sp.pi * 1000, "3142", [{}]).equal
    assert not R.compare(sp.pi * 1000, "3141", [{}]).equal


def test_matrices_and_tuples_compare_elementwise():
    a = sp.Matrix([[x, 1], [0, x**2]])
    assert R.compare(a, sp.Matrix([[x, 1], [0, x * x]])).equal
    assert not R.compare((x, x**2), (x, x**3), [{"x": 2}]).equal


def test_check_statuses_and_the_implementation():
    ok = R.check(_formula(lambda: sp.sin(x), lambda: sp.sin(x), samples=({"x": "1/3"},),
                          implementation=lambda p: __import__("math").sin(p["x"])))
    assert ok.status == "confirmed" and ok.implementation == "matches"
    wrong_impl = R.check(_formula(lambda: sp.sin(x), lambda: sp.sin(x),
                                  samples=({"x": "1/3"},), implementation=lambda p: 0.33))
    assert wrong_impl.implementation == "differs" and wrong_impl.implementation_difference > 1e-3
    erratum = R.check(_formula(lambda: x**2, lambda: x**3, samples=({"x": 2},),
                               note="exponent 3 for 2"))
    assert erratum.status == "erratum" and erratum.note == "exponent 3 for 2"
    assert erratum.difference == pytest.approx(0.5)
    with pytest.raises(ValueError, match="no note"):
        R.check(_formula(lambda: x**2, lambda: x**3, samples=({"x": 2},)))
    missing = R.check(R.Formula("T.2", "test", None, note="needs the full 3D flow"))
    assert missing.status == "not-derived" and "3D" in missing.note


def test_the_decorator_registers_once_and_caches(monkeypatch):
    monkeypatch.setattr(R, "FORMULAS", [])
    calls = []

    @R.formula("T.3", "cached", printed=lambda: x)
    def derive():
        calls.append(1)
        return x

    assert [f.id for f in R.FORMULAS] == ["T.3: cached"]
    assert R.check(R.FORMULAS[0]).status == "confirmed" and derive() == x
    assert len(calls) == 1
    with pytest.raises(ValueError, match="twice"):
        R.formula("T.3", "cached", printed=lambda: x)(lambda: x)
    with pytest.raises(ValueError, match="why"):
        R.not_derived("T.4", "no reason", "")
