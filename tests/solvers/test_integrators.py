"""Tests for solvers.filament.integrators: the semi-implicit BDF2 scheme [thesis eq.
2.15-2.17] and its start-up ramp, through the run loop, against exact amplification
factors and the rigid rod's closed form."""

import math

import numpy as np
import pytest
import scipy.linalg as sla

from solvers.filament import (
    Integrator,
    MidpointTangent,
    Resolution,
    Scene,
    SemiImplicitBDF2,
    StraightFilament,
    Trajectory,
    simulate,
)
from solvers.filament.grid import Grid
from solvers.filament.integrators import step_sizes
from solvers.filament.model import FilamentModel

SHEAR_SCENE = dict(flow="shear", mu_bar=10.0, time_unit="flow")


# -- the start-up ramp ---------------------------------------------------------------------
@pytest.mark.parametrize("doublings", [-1, 41, 1.5, True])
def test_bdf2_rejects_bad_startup_doublings(doublings):
    with pytest.raises(ValueError, match="startup_doublings"):
        SemiImplicitBDF2(startup_doublings=doublings)


@pytest.mark.parametrize("doublings", [math.inf, math.nan])
def test_bdf2_rejects_non_finite_startup_doublings(doublings):
    with pytest.raises(ValueError, match="startup_doublings"):
        SemiImplicitBDF2(startup_doublings=doublings)


def documented_sizes(dt, steps, K):
    """The start-up of the integrators module docstring: a first-order step of dt/2^K, then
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
    simulate(scene, Resolution(N=N, dt=dt, gmres_rtol=gmres_rtol), steps * dt,
             observers=[trajectory], integrator=SemiImplicitBDF2(doublings))
    y = trajectory.x[:, :, 1] / amplitude
    expected = amplification(mu, documented_sizes(dt, steps, doublings))
    assert len(expected) == len(y)
    np.testing.assert_allclose(y @ v / (v @ v), expected, rtol=0, atol=tol)
    # ... and the shape stays the eigenvector (no other mode is excited).
    np.testing.assert_allclose(y, np.outer(expected, v), rtol=0, atol=50 * tol)


def test_integrator_reports_its_parameters():
    assert SemiImplicitBDF2(3).as_dict() == {"integrator": "SemiImplicitBDF2",
                                            "startup_doublings": 3}
    assert isinstance(SemiImplicitBDF2(), Integrator) and not SemiImplicitBDF2.stochastic


def test_simulate_rejects_a_non_integrator():
    with pytest.raises(TypeError, match="integrator"):
        simulate(Scene(), Resolution(N=9, dt=1e-3), 1e-3, integrator="bdf2")


def test_stepper_cannot_advance_past_the_end():
    # One step of dt = t_end with no ramp: the stepper is finished after one advance.
    scene = Scene()
    grid = Grid(9)
    model = FilamentModel(scene, grid, 1.0)
    stepper = SemiImplicitBDF2(0).start(model, scene.initial.positions(grid.s), 1e-3, 1e-3)
    assert not stepper.finished and stepper.t == 0.0
    stepper.advance()
    assert stepper.finished and stepper.t == pytest.approx(1e-3, rel=1e-15)
    with pytest.raises(RuntimeError, match="end time"):
        stepper.advance()
