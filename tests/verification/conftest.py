"""A private registry of fake claims and figures with hand-computable verdicts, and
temporary packages of claim modules for the discovery tests.

Every expected number below follows from the fake's own arithmetic (no solver involved):
rel_error = |measured - predicted| / scale, scale = |predicted| unless given.
"""

import math
import sys
import time

import pytest

from verification.registry import Part, Registry

#: The wall time the slow fake sleeps, so its wall_s has a known lower bound.
SLEEP_S = 0.02


def build_fake_registry() -> Registry:
    reg = Registry()

    @reg.claim("fake.pass", reference="thesis eq. 1.1",
               resolutions={"quick": {"N": 8}, "paper": {"N": 64}})
    def passing(resolution):
        """A claim that passes: rel error 1e-3 against tolerance 1e-2."""
        time.sleep(SLEEP_S)
        return [Part(quantity="x(1)", predicted=2.0, measured=2.002, tolerance=1e-2,
                     reason="first-order scheme at N=8", error_indicator={"length_error": 3e-9})]

    @reg.claim("fake.fail", reference="thesis eq. 1.2", resolutions={"quick": {"N": 8}})
    def failing(resolution):
        """A claim that fails: rel error 0.5 against tolerance 0.1."""
        return [Part(quantity="y", predicted=1.0, measured=1.5, tolerance=0.1, reason="r")]

    @reg.claim("fake.raise", reference="thesis fig. 1.3", resolutions={"quick": {}})
    def raising(resolution):
        """A claim whose solver blows up."""
        raise ValueError("solver diverged at t=3")

    @reg.claim("fake.multi", reference="thesis eq. 1.4",
               resolutions={"quick": {"N": 16, "dt": 1e-3}})
    def multi(resolution):
        """Three parts: one passes (explicit scale), one fails, one is not finite."""
        return [
            # |0.01 - 0| / 2 = 5e-3 <= 1e-2
            Part(suffix="a", quantity="zero mode", predicted=0.0, measured=0.01, scale=2.0,
                 tolerance=1e-2, reason="scale of the mode is 2"),
            # |4.4 - 4| / 4 = 0.1 > 0.05
            Part(suffix="b", quantity="growth rate", predicted=4.0, measured=4.4,
                 tolerance=0.05, reason="r", resolution={"N": 32}, note="coarse"),
            Part(suffix="c", quantity="tension", predicted=1.0, measured=math.nan,
                 tolerance=0.1, reason="r"),
        ]

    @reg.claim("fake.paper-only", reference="thesis fig. 1.5", resolutions={"paper": {"N": 256}})
    def paper_only(resolution):
        """Only at paper fidelity: rel error |3.3 - 3| / 3 = 0.1 <= 0.2."""
        return [Part(quantity="z", predicted=3.0, measured=3.3, tolerance=0.2, reason="r")]

    @reg.claim("other.ladder", reference="thesis eq. 2.1", resolutions={"quick": {"N": 4}},
               trade=[{"N": 4, "dt": 1e-2}, {"N": 8, "dt": 5e-3}, {"N": 16, "dt": 2.5e-3}])
    def ladder(resolution):
        """Second-order error: measured = 1 + N**-2, so the error falls 4x per doubling."""
        n = resolution["N"]
        return [Part(quantity="q", predicted=1.0, measured=1.0 + n ** -2.0, tolerance=1e-2,
                     reason="O(N^-2) discretization error")]

    @reg.figure("fig1.1", title="A straight line")
    def line(fidelity):
        import matplotlib.figure

        fig = matplotlib.figure.Figure(figsize=(2, 2))
        fig.add_subplot().plot([0, 1], [0, 1 if fidelity == "quick" else 2])
        return fig

    return reg


@pytest.fixture
def fake_registry() -> Registry:
    return build_fake_registry()


#: Source of a claim module registering one exact claim ``ch9.<name>``.
_GOOD_CLAIM_MODULE = (
    "from verification.registry import Part, claim\n"
    "@claim('ch9.{name}', reference='eq. 9.9', resolutions={{'quick': {{}}}})\n"
    "def f(resolution):\n"
    "    return [Part(quantity='q', predicted=1.0, measured=1.0, tolerance=0.0,"
    " reason='exact')]\n"
)


@pytest.fixture
def claim_package(tmp_path, monkeypatch):
    """``make(package, {module: source})`` writes a package of claim modules on sys.path;
    the package and its modules are removed from ``sys.modules`` afterwards.
    ``make.good(name)`` is the source of a module registering the exact claim ``ch9.<name>``.
    """
    made = []
    monkeypatch.syspath_prepend(str(tmp_path))

    def make(package: str, modules: dict[str, str]) -> str:
        root = tmp_path / package
        root.mkdir()
        (root / "__init__.py").write_text("")
        for name, source in modules.items():
            (root / f"{name}.py").write_text(source)
        made.append(package)
        return package

    make.good = lambda name: _GOOD_CLAIM_MODULE.format(name=name)
    yield make
    for name in list(sys.modules):
        if any(name == p or name.startswith(p + ".") for p in made):
            del sys.modules[name]
