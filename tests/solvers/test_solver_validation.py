"""Tests for solvers.filament.solver (the run loop) with the default integrator: input
validation, failure modes, determinism and the BDF2 time stepping against closed forms
[thesis eq. 2.15-2.17]."""

import math

import numpy as np
import pytest

from solvers.filament import (
    CallableFlow,
    CentreOfMass,
    Gravity,
    MidpointTangent,
    Resolution,
    Scene,
    SemiImplicitBDF2,
    Shear,
    SolverError,
    StraightFilament,
    default_penalty,
    simulate,
)
from solvers.filament.grid import Grid
from solvers.filament.scene import CosinePerturbation

SHEAR_SCENE = dict(flow="shear", mu_bar=10.0, time_unit="flow")


# -- Resolution and simulate() validation ----------------------------------------------------
@pytest.mark.parametrize("kwargs, name", [
    (dict(N=17, dt=0.0), "dt"),
    (dict(N=17, dt=-1e-3), "dt"),
    (dict(N=17, dt=math.nan), "dt"),
    (dict(N=17, dt=math.inf), "dt"),
    (dict(N=7, dt=1e-3), "N"),
    (dict(N=16.5, dt=1e-3), "N"),
    (dict(N=17, dt=1e-2, penalty=50.0), "penalty"),    # penalty*dt = 0.5: not < 0.5
    (dict(N=17, dt=1e-2, penalty=400.0), "penalty"),   # penalty*dt = 4
    (dict(N=17, dt=1e-2, penalty=-1.0), "penalty"),
    (dict(N=17, dt=1e-2, penalty=math.nan), "penalty"),
])
def test_resolution_validation_names_the_parameter(kwargs, name):
    with pytest.raises(ValueError, match=rf"\b{name}\b"):
        Resolution(**kwargs)


def test_resolution_penalty_dt_message_names_the_product():
    with pytest.raises(ValueError, match=r"penalty\*dt"):
        Resolution(N=17, dt=1e-2, penalty=50.0)


@pytest.mark.parametrize("dt, expected", [
    # zeta = 400 [thesis section 4.2.2] where 400 dt <= 1/4, else 0.25/dt (unit rate).
    (1e-5, 400.0), (1e-4, 400.0), (6.25e-4, 400.0), (1e-3, 250.0), (1e-2, 25.0), (0.5, 0.5),
])
def test_default_penalty(dt, expected):
    assert default_penalty(dt) == pytest.approx(expected, rel=1e-15)
    resolved = Resolution(N=17, dt=dt).for_scene(Scene())
    assert resolved.penalty == pytest.approx(expected, rel=1e-15)
    assert resolved.penalty * dt <= 0.25 * (1 + 1e-15)


@pytest.mark.parametrize("dt, rate, expected", [
    # 400 per unit of the fastest imposed rate (never below the thesis's 400), capped at
    # 0.25/dt: the solver module docstring.
    (1e-7, 1e4, 2.5e6), (1e-8, 1e4, 4e6), (1e-6, 0.1, 400.0), (1e-6, 10.0, 4000.0),
])
def test_default_penalty_scales_with_the_imposed_rate(dt, rate, expected):
    assert default_penalty(dt, rate) == pytest.approx(expected, rel=1e-15)


def test_resolution_leaves_the_default_penalty_to_the_scene():
    # Elastic time at mu_bar = 1e3: the compressional flow strains at rate 1e3.
    resolution = Resolution(N=17, dt=1e-8)
    assert resolution.penalty is None
    scene = Scene(flow="compression", mu_bar=1e3)
    assert resolution.for_scene(scene).penalty == pytest.approx(4e5, rel=1e-15)
    fixed = Resolution(N=17, dt=1e-8, penalty=10.0)
    assert fixed.for_scene(scene) is fixed


@pytest.mark.parametrize("value", [0.0, 0.5, math.nan, -1.0])
def test_resolution_rejects_bad_gmres_rtol(value):
    with pytest.raises(ValueError, match="gmres_rtol"):
        Resolution(N=17, dt=1e-3, gmres_rtol=value)


def test_resolution_accepts_zero_penalty_and_records_itself():
    r = Resolution(N=17, dt=1e-3, penalty=0.0)
    assert r.as_dict() == {"N": 17, "dt": 1e-3, "penalty": 0.0, "gmres_rtol": 1e-10}


@pytest.mark.parametrize("t_end", [0.0, -1.0, math.nan, math.inf])
def test_simulate_rejects_bad_t_end(t_end):
    with pytest.raises(ValueError, match=r"\bt_end\b"):
        simulate(Scene(), Resolution(N=9, dt=1e-3), t_end)


# -- failures raise SolverError, never NaN ------------------------------------------------
def nan_after(t_bad):
    """Shear whose velocity turns NaN for t > t_bad (a stand-in for any blow-up)."""
    shear = Shear()

    def velocity(x, t):
        u = shear.velocity(x, t)
        return np.full_like(u, np.nan) if t > t_bad else u

    return CallableFlow(velocity, shear.gradient)


@pytest.mark.parametrize("doublings, step", [(0, 7), (10, 17)])
def test_nan_velocity_raises_solver_error_with_location(doublings, step):
    # The velocity is NaN from the explicit evaluation at t = 0.06 (> 0.05) on; the state
    # at t = 0.07 is the first non-finite one: a 'blow-up' SolverError located there (its
    # index counts the start-up levels: K + 7).
    scene = Scene(flow=nan_after(0.05), mu_bar=10.0, time_unit="flow",
                  initial=StraightFilament(angle=0.3))
    with pytest.raises(SolverError) as info:
        simulate(scene, Resolution(N=17, dt=1e-2), 0.2,
                 integrator=SemiImplicitBDF2(startup_doublings=doublings))
    err = info.value
    assert err.diagnostic == "blow-up"
    assert err.time == pytest.approx(0.07, rel=1e-12)
    assert err.step == step
    assert "t = 0.07" in str(err) and f"step {step}" in str(err)


def test_nan_velocity_in_nonlocal_scene_raises_solver_error():
    # Non-local scenes meet the NaN in GMRES first (bending solve) or in the state check;
    # either way a located SolverError, never a NaN result.
    scene = Scene(flow=nan_after(0.05), mu_bar=10.0, time_unit="flow",
                  hydrodynamics="nonlocal", initial=StraightFilament(angle=0.3))
    with pytest.raises(SolverError) as info:
        simulate(scene, Resolution(N=17, dt=1e-2), 0.2)
    err = info.value
    assert err.diagnostic in {"blow-up", "bending solve", "tension equation"}
    assert err.time is not None and 0.05 < err.time <= 0.07 + 1e-12
    assert err.step is not None


def test_unstable_penalty_raises_length_error():
    # penalty * dt = 100 (Resolution forbids >= 1/2; forced past validation): the explicit
    # penalty amplifies length errors by |1 - 2 zeta dt| per step and the LengthError guard
    # stops the run.
    resolution = Resolution(N=17, dt=1e-2)
    object.__setattr__(resolution, "penalty", 1e4)
    scene = Scene(**SHEAR_SCENE, initial=StraightFilament(
        angle=0.3, perturbation=CosinePerturbation(0.01)))
    with pytest.raises(SolverError) as info:
        simulate(scene, resolution, 1.0)
    err = info.value
    assert err.diagnostic == "length error"
    assert err.time is not None and 0.0 < err.time <= 1.0
    assert isinstance(err.step, int) and err.step > 0


# -- normal runs ---------------------------------------------------------------------------
def test_short_shear_run_is_finite_with_error_indicators():
    # A gently perturbed rod in shear for 0.1 flow times: finite output, the documented
    # indicator keys, and a length error of the size the initial shape itself carries
    # (max ||D1 x| - 1| = 6.4e-5 for the discretely differentiated cosine): the fast
    # relaxation of that mode (time scale ~1/((c+1)(4 pi)^4 / mu_bar) = 4e-5) may raise
    # it transiently, by at most 3x, and the penalty then removes it (final < initial).
    initial = StraightFilament(angle=0.5, perturbation=CosinePerturbation(1e-3))
    scene = Scene(**SHEAR_SCENE, initial=initial)
    resolution = Resolution(N=17, dt=1e-2)
    g = Grid(17)
    initial_error = np.max(np.abs(np.linalg.norm(g.d(initial.positions(g.s), 1), axis=1)
                                  - 1.0))
    result = simulate(scene, resolution, 0.1)
    assert result.resolution == resolution.for_scene(scene) and result.scene is scene
    assert result.t == pytest.approx(0.1, rel=1e-12)
    assert result.x.shape == (17, 3) and result.tension.shape == (17,)
    assert np.all(np.isfinite(result.x)) and np.all(np.isfinite(result.tension))
    assert set(result.error_indicator) >= {"max_length_error", "final_length_error",
                                           "final_total_length_error"}
    indicator = result.error_indicator
    assert 0.0 <= indicator["max_length_error"] <= 3.0 * initial_error
    assert 0.0 <= indicator["final_length_error"] < initial_error
    assert 0.0 <= indicator["final_total_length_error"] < initial_error
    assert result.tension[0] == 0.0 and result.tension[-1] == 0.0  # T = 0 at free ends
    assert result.wall_time > 0.0


@pytest.mark.parametrize("hydrodynamics", ["local", "nonlocal"])
def test_same_inputs_same_outputs(hydrodynamics):
    scene = Scene(**SHEAR_SCENE, hydrodynamics=hydrodynamics, initial=StraightFilament(
        angle=1.0, perturbation=CosinePerturbation(1e-2)))
    first = simulate(scene, Resolution(N=17, dt=1e-2), 0.2)
    second = simulate(scene, Resolution(N=17, dt=1e-2), 0.2)
    np.testing.assert_array_equal(first.x, second.x)
    np.testing.assert_array_equal(first.tension, second.tension)
    assert first.error_indicator == second.error_indicator


# -- a stiff straight rod sedimenting: the rigid-rod mobility -------------------------------
def test_stiff_rod_sediments_with_rigid_rod_velocity():
    # A straight rod under gravity, local SBT, stiff (beta = 1e3): it translates rigidly.
    # Normal velocity (c+1) F_g, tangential 2(c-1) x (the tangential force after the
    # tension redistributes it), integrated over the weight (int F_g = -1):
    # U = -[(c+1) n n + 2(c-1) t t] . y_hat [thesis eq. 1.11 for a rigid rod]. The centre-
    # of-mass velocity over t = 0.01 converges to U at second order in h (slope within 0.1
    # of 2 over N = 17..129), and the rod does not turn (|d angle| < 1e-5).
    angle = 0.6
    c = Scene().slenderness.c
    t = np.array([math.cos(angle), math.sin(angle), 0.0])
    n = np.array([-math.sin(angle), math.cos(angle), 0.0])
    y = np.array([0.0, 1.0, 0.0])
    U = -(c + 1) * (n @ y) * n - 2 * (c - 1) * (t @ y) * t
    ns = np.array([17, 33, 65, 129])
    errors = []
    for N in ns:
        com, mid = CentreOfMass(), MidpointTangent()
        scene = Scene(gravity=Gravity(1e3), initial=StraightFilament(angle=angle))
        simulate(scene, Resolution(N=N, dt=1e-4), 0.01, observers=[com, mid])
        velocity = (com.position[-1] - com.position[0]) / (com.t[-1] - com.t[0])
        errors.append(np.linalg.norm(velocity - U) / np.linalg.norm(U))
        assert abs(mid.angle[-1] - angle) < 1e-5
    order = np.polyfit(np.log(1.0 / (ns - 1)), np.log(errors), 1)[0]
    assert abs(order - 2.0) < 0.1, errors
