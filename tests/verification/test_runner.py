"""Runner: scoring arithmetic, error rows, skipping, timing, progress, part filtering."""

import io
import math

import pytest

from tests.verification.conftest import SLEEP_S
from verification.registry import Part, Registry
from verification.runner import compact, run, run_claim, run_trade, score, total_wall


def _part(**kw):
    base = dict(quantity="q", predicted=1.0, measured=1.0, tolerance=0.1, reason="r")
    return Part(**{**base, **kw})


@pytest.mark.parametrize("kw, rel, passed", [
    (dict(predicted=2.0, measured=2.002, tolerance=1e-2), 1e-3, True),   # 0.002 / 2
    (dict(predicted=-4.0, measured=-4.4, tolerance=0.05), 0.1, False),    # 0.4 / |-4|
    (dict(predicted=0.0, measured=0.01, scale=2.0, tolerance=1e-2), 5e-3, True),
])
def test_score_computes_relative_error(kw, rel, passed):
    _, got, ok, note = score(_part(**kw))
    # 1e-12: the only error is the rounding of the decimal inputs.
    assert got == pytest.approx(rel, rel=1e-12) and ok is passed and note == ""


def test_boundary_pass_is_inclusive_for_exact_arithmetic():
    # |1.5 - 1| / 1 = 0.5 exactly in binary floating point.
    assert score(_part(predicted=1.0, measured=1.5, tolerance=0.5))[1:3] == (0.5, True)


@pytest.mark.parametrize("kw, fragment", [
    (dict(measured=math.nan), "measured is nan"),
    (dict(measured=math.inf), "measured is inf"),
    (dict(predicted=-math.inf), "predicted is -inf"),
])
def test_score_non_finite_fails_with_a_note(kw, fragment):
    _, rel, ok, note = score(_part(**kw))
    assert math.isnan(rel) and ok is False and fragment in note


def test_score_zero_prediction_without_scale():
    assert score(_part(predicted=0.0, measured=0.0))[1:3] == (0.0, True)
    _, rel, ok, note = score(_part(predicted=0.0, measured=1e-9))
    assert rel == math.inf and not ok and "set Part.scale" in note


def test_run_records_verdicts_and_skips(fake_registry):
    records, skipped = run(list(fake_registry.claims.values()), "quick", progress=None)
    got = {r.id: (r.status, r.passed) for r in records}
    assert got == {
        "fake.pass": ("pass", True), "fake.fail": ("fail", False),
        "fake.raise": ("error", False), "fake.multi.a": ("pass", True),
        "fake.multi.b": ("fail", False), "fake.multi.c": ("fail", False),
        "other.ladder": ("fail", False),   # 1/16 = 0.0625 > 1e-2 at N=4
    }
    assert [c.id for c in skipped] == ["fake.paper-only"]
    assert [r.id for r in records][:3] == ["fake.pass", "fake.fail", "fake.raise"]  # in order


def test_record_fields(fake_registry):
    records, _ = run(list(fake_registry.claims.values()), "quick", progress=None)
    by = {r.id: r for r in records}
    p = by["fake.pass"]
    assert (p.claim, p.reference, p.quantity, p.fidelity) == (
        "fake.pass", "thesis eq. 1.1", "x(1)", "quick")
    assert p.resolution == {"N": 8} and p.error_indicator == {"length_error": 3e-9}
    assert p.reason == "first-order scheme at N=8" and p.scale == 2.0
    assert p.wall_s >= SLEEP_S  # the claim sleeps SLEEP_S
    b = by["fake.multi.b"]
    assert b.resolution == {"N": 32} and b.note == "coarse"  # the part's own resolution
    assert by["fake.multi.a"].resolution == {"N": 16, "dt": 1e-3}
    # the parts of one call share its wall time
    assert len({by[f"fake.multi.{s}"].wall_s for s in "abc"}) == 1


def test_raising_claim_gives_an_error_row(fake_registry):
    (r,) = run_claim(fake_registry.claims["fake.raise"], "quick")
    assert r.status == "error" and r.passed is False and r.id == "fake.raise"
    assert r.note == "raised ValueError: solver diverged at t=3"
    assert "solver diverged" in r.traceback and math.isnan(r.rel_error)


@pytest.mark.parametrize("make, fragment", [
    (lambda: [], "non-empty list of Part"),
    (lambda: None, "non-empty list of Part"),
    (lambda: _part(), "non-empty list of Part"),  # a bare Part, not a list
    (lambda: [1.0], "a float among its parts"),
    (lambda: [_part(suffix="a"), _part(suffix="a")], "duplicate part ids ['ch9.bad.a']"),
])
def test_malformed_returns_are_error_rows(make, fragment):
    reg = Registry()

    @reg.claim("ch9.bad", reference="r", resolutions={"quick": {}})
    def bad(resolution):
        return make()

    (r,) = run_claim(reg.claims["ch9.bad"], "quick")
    assert r.status == "error" and fragment in r.note


def test_claim_receives_a_copy_of_its_resolution():
    reg = Registry()
    seen = []

    @reg.claim("ch9.mut", reference="r", resolutions={"quick": {"N": 4}})
    def mut(resolution):
        seen.append(dict(resolution))
        resolution["N"] = 999
        return [_part()]

    run_claim(reg.claims["ch9.mut"], "quick")
    (r,) = run_claim(reg.claims["ch9.mut"], "quick")
    assert seen == [{"N": 4}, {"N": 4}]
    assert r.resolution == {"N": 4}  # the record shows what was passed in, not the mutation


def test_part_patterns_filter_parts(fake_registry):
    c = fake_registry.claims["fake.multi"]
    assert [r.id for r in run_claim(c, "quick", patterns=["fake.multi.b"])] == ["fake.multi.b"]
    assert len(run_claim(c, "quick", patterns=["fake.*"])) == 3
    (r,) = run_claim(c, "quick", patterns=["fake.multi.zz"])
    assert r.status == "error" and "kept none of its parts" in r.note


def test_progress_lines(fake_registry):
    claims = [fake_registry.claims[i] for i in ("fake.pass", "fake.multi", "fake.raise",
                                                "fake.paper-only")]
    buf = io.StringIO()
    run(claims, "quick", progress=buf)
    lines = [ln for ln in buf.getvalue().splitlines() if ln.startswith("[")]
    assert lines[0].startswith("[1/4] fake.pass ... ") and lines[0].endswith(
        " s, 1 part, all passed")
    assert lines[1].endswith(" s, 3 parts, 2 failed")
    assert lines[2].endswith("raised ValueError: solver diverged at t=3")
    assert lines[3] == "[4/4] fake.paper-only ... skipped (no 'quick' resolution)"
    assert "Traceback" in buf.getvalue()


def test_trade_runs_every_rung(fake_registry):
    records = run_trade(list(fake_registry.claims.values()), progress=None)
    assert [r.resolution["N"] for r in records] == [4, 8, 16]  # only the claim with a ladder
    # measured = 1 + N**-2 against predicted 1: rel error N**-2
    assert [r.rel_error for r in records] == pytest.approx([1 / 16, 1 / 64, 1 / 256], rel=1e-12)
    assert {r.fidelity for r in records} == {"trade"}


def test_total_wall_counts_each_call_once(fake_registry):
    records, _ = run([fake_registry.claims["fake.multi"]], "quick", progress=None)
    assert total_wall(records) == records[0].wall_s


def test_compact_resolution():
    assert compact({"N": 17, "dt": 1e-3, "scheme": "bdf2"}) == "N=17 dt=0.001 scheme=bdf2"
    assert compact({}) == ""
