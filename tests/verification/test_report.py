"""Pure formatting: JSON, the fixed-width table, summary, report.md, the trade table."""

import json
import math

import numpy as np
import pytest

from verification import report
from verification.runner import run, run_trade


@pytest.fixture
def records(fake_registry):
    recs, skipped = run(list(fake_registry.claims.values()), "quick", progress=None)
    return recs, skipped


def test_jsonable_maps_non_finite_to_null_and_unwraps_numpy():
    got = report.jsonable({"a": np.float64(1.5), "b": math.nan, "c": [np.int64(3), -math.inf],
                           "d": np.bool_(True), "e": np.array([1.0, np.nan]), 4: None})
    assert got == {"a": 1.5, "b": None, "c": [3, None], "d": True, "e": [1.0, None], "4": None}
    assert type(got["a"]) is float and type(got["c"][0]) is int


def test_to_json_is_strict_json(records):
    recs, _ = records
    text = report.to_json(recs)
    data = json.loads(text, parse_constant=lambda c: pytest.fail(f"non-strict JSON {c}"))
    assert [d["id"] for d in data] == [r.id for r in recs]
    nan_row = next(d for d in data if d["id"] == "fake.multi.c")
    assert nan_row["measured"] is None and nan_row["rel_error"] is None
    assert nan_row["passed"] is False


def test_table_has_every_column_and_row(records):
    recs, _ = records
    lines = report.table(recs).splitlines()
    assert lines[0].split() == ["id", "reference", "predicted", "measured", "rel.", "error",
                                "tolerance", "pass", "wall", "s"]
    row = next(ln for ln in lines if ln.startswith("fake.fail "))
    # |1.5 - 1| / 1 = 0.5 against 0.1
    assert row.split()[:4] == ["fake.fail", "thesis", "eq.", "1.2"]
    assert row.split()[4:9] == ["1", "1.5", "5.00e-01", "1.0e-01", "FAIL"]
    assert "fake.raise: raised ValueError: solver diverged at t=3" in report.table(recs)
    # fixed width: every column starts at the same offset in every row
    col = lines[0].index("pass")
    assert all(ln[col:col + 5].strip() in ("pass", "FAIL", "ERROR", "-----")
               for ln in lines[1:1 + len(recs) + 1])


def test_summary_counts(records):
    recs, skipped = records
    text = report.summary(recs, skipped)
    # 2 pass (fake.pass, fake.multi.a); 5 fail of which 1 raised; fake.paper-only skipped
    assert text.startswith("2 passed / 5 failed (1 raised), 1 skipped; claim wall time ")


def test_markdown_report_sections(records):
    recs, skipped = records
    md = report.markdown(recs, fidelity="quick", when="2015-06-01T12:00:00",
                         machine={"platform": "TestOS", "cpu_count": 2}, skipped=skipped,
                         figures=[("fig1.1", "A straight line", "figures/fig1.1.png")])
    assert md.startswith("# viscous-filaments verification report\n")
    for fragment in ("- date: 2015-06-01T12:00:00", "- fidelity: `quick`",
                     "- platform: TestOS", "- cpu_count: 2",
                     "| `fake.fail` | thesis eq. 1.2 | 1 | 1.5 | 5.00e-01 | 1.0e-01 | FAIL |",
                     "## Skipped", "- `fake.paper-only`: no `quick` resolution",
                     "## Tolerances",
                     "- `fake.pass` (thesis eq. 1.1): x(1); tolerance 1.0e-02 because "
                     "first-order scheme at N=8. Resolution `N=8`; error indicators: "
                     "length_error = 3e-09.",
                     "shared by all of its parts",
                     "![A straight line](figures/fig1.1.png)"):
        assert fragment in md, fragment
    assert md.index("## Tolerances") < md.index("## Figures")


def test_markdown_escapes_pipes():
    assert report.markdown_table(["a"], [["x|y"]]).splitlines()[2] == "| x\\|y |"


def test_trade_rows_ratios(fake_registry):
    rows = report.trade_rows(run_trade(list(fake_registry.claims.values()), progress=None))
    assert [r["id"] for r in rows] == ["other.ladder"] * 3
    assert math.isnan(rows[0]["error_ratio"]) and math.isnan(rows[0]["wall_ratio"])
    # rel error N**-2 at N = 4, 8, 16: each doubling divides it by 4
    assert [r["error_ratio"] for r in rows[1:]] == pytest.approx([0.25, 0.25], rel=1e-12)
    assert all(r["wall_ratio"] > 0 for r in rows[1:])
    text = report.trade_table(rows)
    assert text.splitlines()[0].split()[:4] == ["id", "resolution", "rel.", "error"]
    assert "N=8 dt=0.005" in text and "0.25 " in text


def test_trade_rows_group_parts_in_ladder_order():
    from verification.registry import Part, Registry

    reg = Registry()

    @reg.claim("ch9.t", reference="r", resolutions={"quick": {"N": 2}},
               trade=[{"N": 2}, {"N": 4}])
    def t(resolution):
        e = resolution["N"] ** -1.0
        return [Part(suffix=s, quantity="q", predicted=1.0, measured=1.0 + k * e,
                     tolerance=1.0, reason="r") for k, s in ((1, "a"), (2, "b"))]

    rows = report.trade_rows(run_trade(list(reg.claims.values()), progress=None))
    assert [(r["id"], r["resolution"]["N"]) for r in rows] == [
        ("ch9.t.a", 2), ("ch9.t.a", 4), ("ch9.t.b", 2), ("ch9.t.b", 4)]
    assert rows[1]["error_ratio"] == pytest.approx(0.5, rel=1e-12)  # (1/4) / (1/2)
