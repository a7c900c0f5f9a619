"""Tests for ``python -m verification errata`` (verification.errata and its CLI command)."""

import json

import pytest
import sympy as sp

import theory.derivations as derivations
from theory.derivations import registry as R
from verification import errata
from verification.cli import main

x = sp.Symbol("x")


@pytest.fixture
def fake_formulas(monkeypatch):
    """A private registry of four formulas: confirmed, erratum, not derived, and broken."""
    monkeypatch.setattr(derivations, "MODULES", ())
    monkeypatch.setattr(R, "FORMULAS", [])
    R.formula("9.1", "identity", printed=lambda: sp.sin(x) ** 2 + sp.cos(x) ** 2)(
        lambda: sp.Integer(1))
    R.formula("9.2", "square", printed=lambda: x**3, samples=[{"x": "1/2"}],
              implementation=lambda p: p["x"] ** 2, note="exponent printed 3, derived 2")(
        lambda: x**2)
    R.not_derived("9.3", "needs the simulation", "it is a fit to numerical data")
    R.formula("9.4", "broken", printed=lambda: x)(lambda: 1 / sp.Integer(0) + sp.zoo.func())
    return R.FORMULAS


def test_rows_statuses_and_exit_status(fake_formulas):
    results = errata.run()
    assert [r.status for r in results] == ["confirmed", "erratum", "not-derived", "error"]
    assert results[0].method == "simplify"  # |0.25 - 0.125| / max(|.|, 1) below
    assert results[1].implementation == "matches" and results[1].difference == pytest.approx(0.125)
    assert errata.exit_status(results) == 1            # the broken derivation
    assert errata.exit_status(results[:3]) == 0         # errata are findings, not failures
    text = errata.table(results)
    assert "exponent printed 3, derived 2" in text and "9.3" in text
    md = errata.markdown(results, when="now", machine={"python": "3"})
    assert "## Errata" in md and "`x**3`" in md and "## Not derived" in md
    assert "1 confirmed, 1 errata, 1 not derived, 1 raised" in md


def test_cli_writes_markdown_and_json(fake_formulas, tmp_path, capsys):
    status = main(["errata", "--only", "9.[12]", "--out", str(tmp_path), "--json"])
    assert status == 0
    rows = json.loads((tmp_path / "errata.json").read_text())
    assert [r["equation"] for r in rows] == ["9.1", "9.2"]
    assert {"equation", "status", "printed", "derived", "method", "difference",
            "note"} <= set(rows[1])
    assert rows[1]["sample"] == {"x": "1/2"}
    assert "9.2" in (tmp_path / "errata.md").read_text()
    assert "2 formulas: 1 confirmed, 1 errata" in capsys.readouterr().out


def test_cli_rejects_a_pattern_that_selects_nothing(fake_formulas, tmp_path):
    assert main(["errata", "--only", "nothing*", "--out", str(tmp_path)]) == 2
