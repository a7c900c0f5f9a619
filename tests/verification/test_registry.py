"""Registry, decorators, Part validation, --only matching, claim-module discovery and
loading."""

import math
import sys

import pytest

import verification
from verification import registry as registry_mod
from verification.registry import (
    ClaimModuleError,
    Part,
    Registry,
    discover,
    keeps_part,
    load,
    matches,
)


def _part(**kw):
    base = dict(quantity="q", predicted=1.0, measured=1.0, tolerance=0.1, reason="r")
    return Part(**{**base, **kw})


def test_decorator_registers_and_returns_function_unchanged():
    reg = Registry()

    def f(resolution):
        return [_part()]

    assert reg.claim("ch9.x", reference="eq. 9.1", resolutions={"quick": {"N": 3}})(f) is f
    c = reg.claims["ch9.x"]
    assert (c.id, c.reference, c.resolutions, c.trade) == (
        "ch9.x", "eq. 9.1", {"quick": {"N": 3}}, ())


def test_registration_order_is_kept(fake_registry):
    assert list(fake_registry.claims) == [
        "fake.pass", "fake.fail", "fake.raise", "fake.multi", "fake.paper-only",
        "other.ladder"]
    assert list(fake_registry.figures) == ["fig1.1"]


def test_duplicate_claim_id_is_rejected():
    reg = Registry()
    reg.claim("ch9.x", reference="r", resolutions={"quick": {}})(lambda r: [])
    with pytest.raises(ValueError, match="duplicate claim id 'ch9.x'"):
        reg.claim("ch9.x", reference="r2", resolutions={"paper": {}})(lambda r: [])
    assert reg.claims["ch9.x"].reference == "r"  # the first one is kept


def test_duplicate_figure_id_is_rejected():
    reg = Registry()
    reg.figure("fig9.1", title="a")(lambda f: None)
    with pytest.raises(ValueError, match="duplicate figure id 'fig9.1'"):
        reg.figure("fig9.1", title="b")(lambda f: None)


@pytest.mark.parametrize("kwargs, message", [
    (dict(id="bad id", reference="r", resolutions={"quick": {}}), "invalid"),
    (dict(id="ch9.*", reference="r", resolutions={"quick": {}}), "invalid"),
    (dict(id="ch9.x", reference="", resolutions={"quick": {}}), "reference"),
    (dict(id="ch9.x", reference="r", resolutions={}), "at least one resolution"),
    (dict(id="ch9.x", reference="r", resolutions={"fast": {}}), "unknown fidelities"),
    (dict(id="ch9.x", reference="r", resolutions={"quick": 17}), "must be a dict"),
    (dict(id="ch9.x", reference="r", resolutions={"quick": {}}, trade=[3]), "must be a dict"),
])
def test_bad_claim_declarations_are_rejected(kwargs, message):
    reg = Registry()
    id_ = kwargs.pop("id")
    with pytest.raises((ValueError, TypeError), match=message):
        reg.claim(id_, **kwargs)
    assert reg.claims == {}


def test_module_level_decorators_use_the_current_registry(monkeypatch):
    fresh = Registry()
    monkeypatch.setattr(registry_mod, "REGISTRY", fresh)

    @verification.claim("ch9.y", reference="r", resolutions={"quick": {}})
    def f(resolution):
        return [_part()]

    @verification.figure("fig9.2", title="t")
    def g(fidelity):
        return None

    assert list(fresh.claims) == ["ch9.y"] and list(fresh.figures) == ["fig9.2"]


@pytest.mark.parametrize("kwargs, error, message", [
    (dict(predicted=True), TypeError, "predicted must be a real number"),
    (dict(measured="1.0"), TypeError, "measured must be a real number"),
    (dict(tolerance=-1e-3), ValueError, "tolerance must be >= 0"),
    (dict(tolerance=math.inf), ValueError, "tolerance must be finite"),
    (dict(scale=0.0), ValueError, "scale must be > 0"),
    (dict(reason=" "), ValueError, "reason"),
    (dict(quantity=""), ValueError, "quantity"),
    (dict(suffix="a b"), ValueError, "suffix"),
    (dict(error_indicator=[1.0]), TypeError, "error_indicator"),
])
def test_bad_parts_are_rejected(kwargs, error, message):
    with pytest.raises(error, match=message):
        _part(**kwargs)


def test_part_coerces_numbers_and_names_itself():
    import numpy as np

    p = _part(predicted=np.float32(0.5), measured=2, suffix="")
    assert type(p.predicted) is float and type(p.measured) is float
    assert p.suffix is None and p.full_id("ch9.x") == "ch9.x"
    assert _part(suffix="17pi18").full_id("ch9.x") == "ch9.x.17pi18"
    assert math.isnan(_part(measured=math.nan).measured)  # non-finite is allowed: it fails later


@pytest.mark.parametrize("pattern, selected", [
    ("ch2.shear.rod-angle", True),
    ("ch2.shear.*", True),
    ("ch2.*", True),
    ("*rod*", True),
    ("ch2.shear.rod-angle.*", True),         # the claim with all its parts
    ("ch2.shear.rod-angle.17pi18", True),    # a part id
    ("ch2.shear.rod-angle.17*", True),       # a glob over its parts
    ("ch2.shear.rod", False),
    ("ch4.*", False),
    ("CH2.shear.*", False),                   # case-sensitive
    ("ch2.shear.rod-angle-x", False),
])
def test_only_pattern_selects_claims(pattern, selected):
    assert matches(pattern, "ch2.shear.rod-angle") is selected


def test_part_patterns_keep_only_named_parts():
    cid = "ch2.shear.rod-angle"
    assert keeps_part("ch2.shear.*", cid, cid + ".a")
    assert keeps_part(cid + ".*", cid, cid)  # bare part of a claim selected whole
    assert keeps_part(cid + ".a*", cid, cid + ".ab")
    assert not keeps_part(cid + ".a*", cid, cid + ".b")


def test_select_claims_and_figures(fake_registry):
    ids = [c.id for c in fake_registry.select_claims(["fake.*"])]
    assert ids == ["fake.pass", "fake.fail", "fake.raise", "fake.multi", "fake.paper-only"]
    assert [c.id for c in fake_registry.select_claims(["other.*", "fake.fail"])] == [
        "fake.fail", "other.ladder"]
    assert len(fake_registry.select_claims(None)) == 6
    assert [f.id for f in fake_registry.select_figures(["fig1.*"])] == ["fig1.1"]
    assert fake_registry.select_figures(["fig4.*"]) == []


def test_claim_modules_are_discovered_in_report_order():
    # Claims first, then figures, each package in name order: the order of the report
    # (chapter 2 flows, chapter 2 stability, 4.3, 4.4, chapter 5).
    chapters = ("ch2_flows", "ch2_stability", "ch4_sedimentation",
                "ch4_sedimentation_buckling", "ch5_suspension")
    assert verification.CLAIM_PACKAGES == ("verification.claims", "verification.figures")
    assert verification.claim_modules() == (
        *(f"verification.claims.{c}" for c in chapters),
        *(f"verification.figures.{c}" for c in chapters))


def test_discover_lists_modules_in_name_order_without_importing_them(claim_package):
    pkg = claim_package("disc_pkg", {"b_second": "raise RuntimeError('half-written')\n",
                                     "a_first": claim_package.good("first"),
                                     "_helper": "raise RuntimeError('private')\n"})
    assert discover([pkg]) == ("disc_pkg.a_first", "disc_pkg.b_second")
    assert "disc_pkg.b_second" not in sys.modules


def test_discover_fails_loudly_on_a_missing_package_or_a_plain_module():
    with pytest.raises(ClaimModuleError, match="claim package 'verification.no_such_chapter'"):
        discover(["verification.no_such_chapter"])
    with pytest.raises(ClaimModuleError, match="not a package"):
        discover(["verification.registry"])


def test_a_discovered_module_that_does_not_import_fails_loudly(claim_package, monkeypatch):
    fresh = Registry()
    monkeypatch.setattr(registry_mod, "REGISTRY", fresh)
    pkg = claim_package("broken_pkg", {"a_good": claim_package.good("good"),
                                       "b_broken": "raise RuntimeError('half-written')\n"})
    with pytest.raises(ClaimModuleError,
                       match="'broken_pkg.b_broken': RuntimeError: half-written"):
        load(discover([pkg]))
    assert list(fresh.claims) == ["ch9.good"]


def test_load_fails_loudly_on_a_missing_module():
    with pytest.raises(ClaimModuleError, match="'verification.no_such_chapter'"):
        load(["verification.no_such_chapter"])


def test_load_fails_loudly_on_a_broken_module(tmp_path, monkeypatch):
    (tmp_path / "broken_claims_mod.py").write_text("raise RuntimeError('half-written')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(ClaimModuleError, match="RuntimeError: half-written"):
        load(["broken_claims_mod"])
    sys.modules.pop("broken_claims_mod", None)


def test_load_registers_a_module_claims(claim_package, monkeypatch):
    fresh = Registry()
    monkeypatch.setattr(registry_mod, "REGISTRY", fresh)
    pkg = claim_package("good_claims_pkg", {"loaded": claim_package.good("loaded")})
    load([f"{pkg}.loaded"])
    assert list(fresh.claims) == ["ch9.loaded"]
