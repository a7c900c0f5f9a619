"""Every kind of scene runs, and the model assembles only what the scene needs."""

import numpy as np
import pytest

from solvers.filament import (
    CallableFlow,
    Gravity,
    Grid,
    Resolution,
    Scene,
    Shear,
    StraightFilament,
    TaylorGreen,
    simulate,
)
from solvers.filament.model import FilamentModel

PERTURBED = StraightFilament(angle=0.4, perturbation=lambda s: 1e-4 * np.cos(4 * np.pi * s))

SCENES = {
    "free-relaxation": Scene(initial=PERTURBED),
    "shear-local": Scene(flow="shear", mu_bar=1e3, initial=PERTURBED),
    "shear-nonlocal-flow-time": Scene(flow="shear", mu_bar=1e3, time_unit="flow",
                                      hydrodynamics="nonlocal", initial=PERTURBED),
    "extension": Scene(flow="extension", mu_bar=1e2, initial=PERTURBED),
    "compression": Scene(flow="compression", mu_bar=1e2, initial=PERTURBED),
    "taylor-green": Scene(flow=TaylorGreen(w=0.5), mu_bar=1e3,
                          initial=StraightFilament(angle=0.0, center=(0.0, 0.3, 0.0))),
    "gravity-spheroidal-B1": Scene(gravity=Gravity(1.0), initial=PERTURBED),
    "gravity-spheroidal-r4": Scene(gravity=Gravity(1.0), stiffness="uniform-material",
                                   initial=PERTURBED),
    "gravity-uniform-thickness": Scene(gravity=Gravity(1.0), thickness="uniform",
                                       initial=PERTURBED),
    "gravity-uniform-nonlocal": Scene(gravity=Gravity(1.0), thickness="uniform",
                                      hydrodynamics="nonlocal", initial=PERTURBED),
}


@pytest.mark.parametrize("name", SCENES)
def test_every_scene_runs(name):
    result = simulate(SCENES[name], Resolution(N=33, dt=1e-4), t_end=5e-3)
    assert np.all(np.isfinite(result.x)) and np.all(np.isfinite(result.tension))
    # The length penalty keeps inextensibility to far better than 1e-3 over 50 steps
    # (resolution-limited; the thesis accepted 0.1% in its weakly flexible runs).
    assert result.error_indicator["max_length_error"] < 1e-3
    assert result.resolution.N == 33 and result.steps == 50 + 10   # + the start-up ramp


def test_model_assembles_only_what_the_scene_requires():
    grid = Grid(17)
    x = StraightFilament().positions(grid.s)
    local = FilamentModel(Scene(), grid, penalty=0.0)
    assert local.flow is None and local.F_g is None
    assert local.nonlocal_operator(x, grid.d(x, 1)) is None
    full = FilamentModel(Scene(gravity=Gravity(2.0), hydrodynamics="nonlocal"), grid, 0.0)
    assert full.F_g is not None and full.nonlocal_operator(x, grid.d(x, 1)) is not None
    assert (full.a, full.m, full.b) == (0.0, 1.0, 2.0)


def test_uniform_thickness_keeps_the_local_operator_positive():
    """c(s) = ln(4 s(1-s)/eps^2) diverges at the ends; the model evaluates it no closer than
    one radius to an end, so c + 1 > 0 and c - 3 + c + 1 > 0 at every node, for any N."""
    for N in (17, 257, 4097):
        model = FilamentModel(Scene(thickness="uniform"), Grid(N), penalty=0.0)
        eps = 0.01
        assert np.all(np.isfinite(model.c))
        assert model.c.min() == pytest.approx(np.log(4 * eps * (1 - eps) / eps**2), rel=1e-12)
        assert np.all(model.c + 1 > 0) and np.all(2 * model.c - 2 > 0)


def test_callable_flow_reproduces_the_builtin_shear():
    shear = Shear()
    flow = CallableFlow(shear.velocity, shear.gradient)
    runs = [simulate(Scene(flow=f, mu_bar=1e3, initial=PERTURBED), Resolution(N=17, dt=1e-4),
                     t_end=2e-3) for f in (shear, flow)]
    # Same operations in the same order: identical to the last bit.
    assert np.array_equal(runs[0].x, runs[1].x)
