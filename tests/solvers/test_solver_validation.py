"""Tests for solvers.filament.solver: input validation, failure modes, determinism and the
BDF2 time stepping against closed forms [thesis eq. 2.15-2.17]."""

import math

import numpy as np
import pytest
import scipy.linalg as sla

from solvers.filament import (
    CallableFlow,
    CentreOfMass,
    Gravity,
    MidpointTangent,
    Resolution,
    Scene,
    Shear,
    SolverError,
    StraightFilament,
    Trajectory,
    default_penalty,
    simulate,
)
from solvers.filament.grid import Grid
from solvers.filament.scene import CosinePerturbation
from solvers.filament.solver import step_sizes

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
    # zeta = 400 [thesis section 4.2.2] where 400 dt <= 1/4, else 0.25/dt.
    (1e-5, 400.0), (1e-4, 400.0), (6.25e-4, 400.0), (1e-3, 250.0), (1e-2, 25.0), (0.5, 0.5),
])
def test_default_penalty(dt, expected):
    assert default_penalty(dt) == pytest.approx(expected, rel=1e-15)
    assert Resolution(N=17, dt=dt).penalty == pytest.approx(expected, rel=1e-15)
    assert Resolution(N=17, dt=dt).penalty * dt <= 0.25 * (1 + 1e-15)


def test_resolution_accepts_zero_penalty_and_records_itself():
    r = Resolution(N=17, dt=1e-3, penalty=0.0)
    assert r.as_dict() == {"N": 17, "dt": 1e-3, "penalty": 0.0}


@pytest.mark.parametrize("t_end", [0.0, -1.0, math.nan, math.inf])
def test_simulate_rejects_bad_t_end(t_end):
    with pytest.raises(ValueError, match=r"\bt_end\b"):
        simulate(Scene(), Resolution(N=9, dt=1e-3), t_end)


@pytest.mark.parametrize("doublings", [-1, 41, 1.5, True])
def test_simulate_rejects_bad_startup_doublings(doublings):
    with pytest.raises(ValueError, match="startup_doublings"):
        simulate(Scene(), Resolution(N=9, dt=1e-3), 1e-3, startup_doublings=doublings)


@pytest.mark.parametrize("doublings", [math.inf, math.nan])
def test_simulate_rejects_non_finite_startup_doublings(doublings):
    with pytest.raises(ValueError, match="startup_doublings"):
        simulate(Scene(), Resolution(N=9, dt=1e-3), 1e-3, startup_doublings=doublings)


def documented_sizes(dt, steps, K):
    """The start-up of the solver's module docstring: a first-order step of dt/2^K, then
    the levels dt/2^K, dt/2^(K-1), ..., dt/2, then steps - 1 steps of dt."""
    return [dt / 2**K] + [dt / 2 ** (K - j) for j in range(K)] + [dt] * (steps - 1)


@pytest.mark.parametrize("K", [0, 1, 4, 10])
def test_step_sizes_ramp(K):
    # The ramp sums to dt exactly (powers of two), so later times are multiples of dt.
    dt, steps = 0.02, 5
    sizes = step_sizes(dt, steps, K)
    np.testing.assert_allclose(sizes, documented_sizes(dt, steps, K), rtol=1e-15)
    assert sum(sizes[:K + 1]) == pytest.approx(dt, rel=1e-15)
    assert sum(sizes) == pytest.approx(steps * dt, rel=1e-14)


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
        simulate(scene, Resolution(N=17, dt=1e-2), 0.2, startup_doublings=doublings)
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
    assert result.resolution is resolution and result.scene is scene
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


# -- a rigid rod in shear: Jeffery's orbit of an infinitely thin rod -----------------------
THETA0 = 17 * math.pi / 18


def rod_angle(t):
    """theta_t = -sin^2 theta [thesis eq. 2.29]: cot theta = cot theta0 + t."""
    return np.arctan2(math.sin(THETA0), math.cos(THETA0) + t * math.sin(THETA0))


def rod_errors(hydrodynamics, dts, t_end=4.0):
    errors = []
    for dt in dts:
        scene = Scene(**SHEAR_SCENE, hydrodynamics=hydrodynamics,
                      initial=StraightFilament(angle=THETA0))
        tangent = MidpointTangent()
        simulate(scene, Resolution(N=17, dt=dt), t_end, observers=[tangent])
        assert tangent.t[-1] == pytest.approx(t_end, rel=1e-12)
        errors.append(np.max(np.abs(tangent.angle - rod_angle(tangent.t))))
    return np.array(errors)


@pytest.mark.parametrize("hydrodynamics", ["local", "nonlocal"])
def test_rod_in_shear_rotates_with_bdf2_order(hydrodynamics):
    # A straight rod stays straight in a linear flow and its normal velocity is the
    # flow's (the tension only acts along it, local or non-local): it rotates as a
    # material line, theta(t) = atan2(sin th0, cos th0 + t sin th0). The time error is
    # BDF2's: observed order from dt = 4e-2, 2e-2, 1e-2 at t_end = 4 within 0.2 of 2, and
    # the angle is within 1e-4 rad of the closed form at dt = 1e-2.
    dts = np.array([4e-2, 2e-2, 1e-2])
    errors = rod_errors(hydrodynamics, dts)
    order = np.polyfit(np.log(dts), np.log(errors), 1)[0]
    assert abs(order - 2.0) < 0.2, errors
    assert errors[-1] < 1e-4


# -- small-amplitude relaxation: the scheme's exact amplification factors -------------------
def amplification(mu, sizes):
    """u^n for u' = -mu u, u^0 = 1, under the solver's scheme [module docstring]:
    implicit Euler for the first size, then variable-step BDF2 (Wang & Ruuth 2008)."""
    u = [1.0, 1.0 / (1.0 + mu * sizes[0])]
    for k_prev, k in zip(sizes[:-1], sizes[1:], strict=True):
        w = k / k_prev
        u.append(((1 + w) * u[-1] - w**2 / (1 + w) * u[-2]) / ((1 + 2 * w) / (1 + w)
                                                                + mu * k))
    return np.array(u)


def first_bending_mode(N, stiffness, hydrodynamics, epsilon):
    """Eigenpair of the linearized normal dynamics u_t = -Mob A u of a straight filament:
    A the elastic matrix, Mob = (c+1) I, plus S_delta (the normal action of K_delta on a
    straight filament, eq. 2.18) for non-local scenes. numpy/scipy eigensolvers."""
    g = Grid(N)
    B = np.ones(N) if stiffness == "constant" else 16 * g.s**2 * (1 - g.s) ** 2
    A = g.elastic_matrix(B).toarray()
    c = 2.0 * math.log(1.0 / epsilon)
    mobility = (c + 1.0) * np.eye(N)
    if hydrodynamics == "nonlocal":
        delta = 2 * epsilon
        kernel = g.weights[None, :] / np.sqrt((g.s[:, None] - g.s[None, :]) ** 2 + delta**2)
        mobility += kernel - np.diag(kernel.sum(axis=1))
    lam, V = sla.eig(mobility @ A)
    order = np.argsort(lam.real)
    mu, v = lam.real[order[2]], V.real[:, order[2]]
    return mu, v / np.max(np.abs(v))


@pytest.mark.parametrize("stiffness, hydrodynamics, amplitude, gmres_rtol, tol", [
    # Tolerances: the neglected nonlinearity is O(amplitude^2) relative (tension and the
    # tilt of the mobility); non-local solves also carry gmres_rtol relative to the
    # positions, i.e. gmres_rtol / amplitude relative to the mode.
    ("constant", "local", 1e-6, 1e-10, 1e-9),
    ("uniform-material", "local", 1e-6, 1e-10, 1e-9),
    ("constant", "nonlocal", 1e-4, 1e-12, 1e-6),
])
@pytest.mark.parametrize("doublings", [0, 10])
def test_small_bending_mode_decays_by_the_scheme_amplification(stiffness, hydrodynamics,
                                                               amplitude, gmres_rtol, tol,
                                                               doublings):
    # A straight filament displaced by amplitude * (first bending eigenvector) relaxes in
    # that mode; its amplitude after each step is the scheme's amplification factor for
    # u' = -mu u, mu the eigenvalue (dt = 0.1 / mu, 40 steps: e^-4 decay).
    N, epsilon = 33, 0.01
    mu, v = first_bending_mode(N, stiffness, hydrodynamics, epsilon)
    dt, steps = 0.1 / mu, 40
    scene = Scene(epsilon=epsilon, stiffness=stiffness, hydrodynamics=hydrodynamics,
                  initial=StraightFilament(angle=0.0, perturbation=lambda s: amplitude * v))
    trajectory = Trajectory()
    simulate(scene, Resolution(N=N, dt=dt), steps * dt, observers=[trajectory],
             gmres_rtol=gmres_rtol, startup_doublings=doublings)
    y = trajectory.x[:, :, 1] / amplitude
    expected = amplification(mu, documented_sizes(dt, steps, doublings))
    assert len(expected) == len(y)
    np.testing.assert_allclose(y @ v / (v @ v), expected, rtol=0, atol=tol)
    # ... and the shape stays the eigenvector (no other mode is excited).
    np.testing.assert_allclose(y, np.outer(expected, v), rtol=0, atol=50 * tol)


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
