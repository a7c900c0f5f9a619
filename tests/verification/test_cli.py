"""The command line, driven through ``main(argv, registry=...)`` with fake claims."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

import verification
from verification import registry as registry_mod
from verification.cli import main
from verification.registry import Registry

PNG = b"\x89PNG\r\n\x1a\n"


def _json(path):
    return json.loads(path.read_text())


def test_run_writes_report_json_and_figures(fake_registry, tmp_path, capsys):
    out, extra = tmp_path / "rep", tmp_path / "extra.json"
    code = main(["--out", str(out), "--json", str(extra)], registry=fake_registry)
    assert code == 1  # fake.fail, fake.raise, ... fail
    data = _json(out / "report.json")
    assert data == _json(extra)
    required = {"id", "reference", "quantity", "predicted", "measured", "rel_error",
                "tolerance", "passed", "wall_s", "fidelity", "resolution", "error_indicator",
                "reason", "note"}
    assert all(required <= set(d) for d in data)
    by = {d["id"]: d for d in data}
    assert by["fake.pass"]["rel_error"] == pytest.approx(1e-3, rel=1e-9)  # 0.002 / 2
    assert by["fake.pass"]["passed"] is True and by["fake.pass"]["fidelity"] == "quick"
    assert by["fake.fail"]["rel_error"] == 0.5 and by["fake.fail"]["passed"] is False
    assert by["fake.raise"]["passed"] is False
    assert "solver diverged" in by["fake.raise"]["note"]
    assert by["fake.multi.c"]["measured"] is None  # NaN -> null
    assert "fake.paper-only" not in by
    assert (out / "figures" / "fig1.1.png").read_bytes()[:8] == PNG
    md = (out / "report.md").read_text()
    assert "![A straight line](figures/fig1.1.png)" in md and "## Tolerances" in md
    stdout = capsys.readouterr().out
    assert stdout.splitlines()[0].split()[:2] == ["id", "reference"]
    assert "skipped: fake.paper-only (no 'quick' resolution)" in stdout
    assert stdout.splitlines()[-1].startswith("2 passed / 5 failed (1 raised), 1 skipped")


def test_run_subcommand_is_the_default(fake_registry, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    assert main(["--only", "fake.pass", "--out", str(a), "--no-figures"],
                registry=fake_registry) == 0
    assert main(["run", "--only", "fake.pass", "--out", str(b), "--no-figures"],
                registry=fake_registry) == 0
    assert [d["id"] for d in _json(a / "report.json")] == ["fake.pass"]
    assert [d["id"] for d in _json(b / "report.json")] == ["fake.pass"]
    assert not (a / "figures").exists()  # --no-figures


@pytest.mark.parametrize("only, ids", [
    (["fake.multi"], ["fake.multi.a", "fake.multi.b", "fake.multi.c"]),
    (["fake.multi.*"], ["fake.multi.a", "fake.multi.b", "fake.multi.c"]),
    (["fake.multi.b"], ["fake.multi.b"]),
    (["other.*", "fake.pass"], ["fake.pass", "other.ladder"]),
    (["fake.p*"], ["fake.pass"]),  # fake.paper-only is selected but skipped at quick
])
def test_only_glob(fake_registry, tmp_path, only, ids):
    argv = [a for p in only for a in ("--only", p)] + ["--out", str(tmp_path), "--no-figures"]
    main(argv, registry=fake_registry)
    assert [d["id"] for d in _json(tmp_path / "report.json")] == ids


def test_exit_codes(fake_registry, tmp_path, capsys):
    common = ["--out", str(tmp_path), "--no-figures"]
    assert main(["--only", "fake.pass", *common], registry=fake_registry) == 0
    assert main(["--only", "fake.fail", *common], registry=fake_registry) == 1
    assert main(["--only", "fake.raise", *common], registry=fake_registry) == 1
    assert main(["--only", "nothing.*", *common], registry=fake_registry) == 2
    assert "selects none of the 6 claims" in capsys.readouterr().err
    # selected but skipped at this fidelity: nothing ran, which is not a pass
    assert main(["--only", "fake.paper-only", *common], registry=fake_registry) == 1
    assert main([*common], registry=Registry()) == 2
    with pytest.raises(SystemExit) as exc:
        main(["--fidelity", "fast"], registry=fake_registry)
    assert exc.value.code == 2


def test_paper_fidelity(fake_registry, tmp_path):
    code = main(["--fidelity", "paper", "--out", str(tmp_path), "--no-figures"],
                registry=fake_registry)
    data = _json(tmp_path / "report.json")
    assert [d["id"] for d in data] == ["fake.pass", "fake.paper-only"]
    assert {d["fidelity"] for d in data} == {"paper"}
    assert data[0]["resolution"] == {"N": 64}
    assert code == 0  # both paper claims pass


def test_progress_goes_to_stderr(fake_registry, tmp_path, capsys):
    main(["--only", "fake.pass", "--out", str(tmp_path), "--no-figures"], registry=fake_registry)
    captured = capsys.readouterr()
    assert "[1/1] fake.pass ... " in captured.err and "1 part, all passed" in captured.err
    assert "[1/1]" not in captured.out


def test_list(fake_registry, capsys):
    assert main(["list"], registry=fake_registry) == 0
    out = capsys.readouterr().out
    assert out.startswith("claims (6):\n")
    rows = {ln.split()[0]: ln for ln in out.splitlines() if ln.startswith(("fake.", "other."))}
    assert rows["fake.pass"].split()[-2:] == ["quick,paper", "-"]
    assert rows["fake.paper-only"].split()[-2:] == ["paper", "-"]
    assert rows["other.ladder"].split()[-3:] == ["quick", "3", "rungs"]
    assert "figures (1):" in out and "fig1.1  A straight line" in out


def test_trade(fake_registry, tmp_path, capsys):
    extra = tmp_path / "t.json"
    code = main(["trade", "--only", "other.*", "--out", str(tmp_path), "--json", str(extra)],
                registry=fake_registry)
    assert code == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].split()[:4] == ["id", "resolution", "rel.", "error"]
    body = [ln.split() for ln in out[2:]]
    assert [b[1:3] for b in body] == [["N=4", "dt=0.01"], ["N=8", "dt=0.005"],
                                      ["N=16", "dt=0.0025"]]
    # rel error N**-2: 1/16, 1/64, 1/256
    assert [b[3] for b in body] == ["6.25e-02", "1.56e-02", "3.91e-03"]
    data = _json(tmp_path / "trade.json")
    assert data == _json(extra)
    assert data[0]["error_ratio"] is None  # first rung: no previous one
    assert [d["error_ratio"] for d in data[1:]] == pytest.approx([0.25, 0.25], rel=1e-12)
    assert "| other.ladder | N=16 dt=0.0025 | 3.91e-03 |" in (tmp_path / "trade.md").read_text()


def test_trade_without_ladder_is_an_error(fake_registry, tmp_path, capsys):
    assert main(["trade", "--only", "fake.*", "--out", str(tmp_path)],
                registry=fake_registry) == 2
    assert "has a trade ladder" in capsys.readouterr().err


def test_figures(fake_registry, tmp_path, capsys):
    assert main(["figures", "--out", str(tmp_path), "--fidelity", "paper"],
                registry=fake_registry) == 0
    path = tmp_path / "figures" / "fig1.1.png"
    assert capsys.readouterr().out.strip() == str(path)
    assert path.read_bytes()[:8] == PNG
    assert main(["figures", "--only", "fig4.*", "--out", str(tmp_path)],
                registry=fake_registry) == 2


def test_failing_figure_is_reported(tmp_path, capsys):
    reg = Registry()
    reg.figure("fig9.1", title="not a figure")(lambda fidelity: 42)

    @reg.figure("fig9.2", title="raises")
    def boom(fidelity):
        raise RuntimeError("no data")

    assert main(["figures", "--out", str(tmp_path)], registry=reg) == 1
    out = capsys.readouterr().out
    assert "FAILED fig9.1: raised TypeError" in out and "FAILED fig9.2: raised RuntimeError" in out


def test_missing_claim_package_fails_loudly(monkeypatch, capsys):
    monkeypatch.setattr(registry_mod, "REGISTRY", Registry())
    monkeypatch.setattr(verification, "CLAIM_PACKAGES", ("verification.no_such_chapter",))
    assert main(["list"]) == 2
    assert "could not import claim package 'verification.no_such_chapter'" in (
        capsys.readouterr().err)


def test_broken_claim_module_fails_loudly(monkeypatch, claim_package, capsys):
    monkeypatch.setattr(registry_mod, "REGISTRY", Registry())
    pkg = claim_package("cli_broken_pkg", {"ch9_broken": "raise RuntimeError('half')\n"})
    monkeypatch.setattr(verification, "CLAIM_PACKAGES", (pkg,))
    assert main(["list"]) == 2
    assert ("could not import claim module 'cli_broken_pkg.ch9_broken': RuntimeError: half"
            in capsys.readouterr().err)


def test_default_registry_is_filled_by_discovered_modules(monkeypatch, claim_package,
                                                          tmp_path):
    fresh = Registry()
    monkeypatch.setattr(registry_mod, "REGISTRY", fresh)
    pkg = claim_package("cli_claims_pkg", {"ch9_b": claim_package.good("b"),
                                           "ch9_a": claim_package.good("a")})
    monkeypatch.setattr(verification, "CLAIM_PACKAGES", (pkg,))
    code = main(["--out", str(tmp_path / "rep"), "--no-figures"])
    assert code == 0 and list(fresh.claims) == ["ch9.a", "ch9.b"]   # name order
    assert [d["id"] for d in _json(tmp_path / "rep" / "report.json")] == ["ch9.a", "ch9.b"]


def test_python_m_verification_help():
    root = Path(__file__).resolve().parents[2]  # the repository, which holds verification/
    proc = subprocess.run([sys.executable, "-m", "verification", "--help"], cwd=root,
                          capture_output=True, text=True, check=False, timeout=60)
    assert proc.returncode == 0
    for word in ("run", "list", "figures", "trade", "--only"):
        assert word in proc.stdout
