"""Tests for solvers.filament.observers: recorded diagnostics, invariant checks and the
interval schedule."""

import math

import numpy as np
import pytest
from scipy.integrate import dblquad

from solvers.filament import (
    CentreOfMass,
    GyrationOrientation,
    LengthError,
    MidpointTangent,
    Observer,
    Resolution,
    Scene,
    SemiImplicitBDF2,
    SolverError,
    State,
    StraightFilament,
    Trajectory,
    simulate,
)
from solvers.filament.grid import Grid
from solvers.filament.observers import length_error
from solvers.filament.scene import CosinePerturbation


def state_of(x, grid, t=0.0, step=0):
    return State(t, step, x, np.zeros(grid.N), grid.d(x, 1), grid)


def straight(grid, angle, center=(0.0, 0.0, 0.0), stretch=1.0, perturbation=None):
    x = StraightFilament(angle=angle, center=center, perturbation=perturbation).positions(
        grid.s)
    return np.asarray(center) + stretch * (x - np.asarray(center))


def mod_pi_distance(a, b):
    """|a - b| modulo pi, in [0, pi/2]."""
    return np.abs((np.asarray(a) - b + np.pi / 2) % np.pi - np.pi / 2)


# -- GyrationOrientation ----------------------------------------------------------------
@pytest.mark.parametrize("angle", [0.0, 0.4, math.pi / 2, 2.9, -1.1, 7.0])
def test_gyration_angle_of_straight_filament(angle):
    # S = int (s - 1/2)^2 ds t t^T for a straight filament; its top eigenvector is t, so
    # the angle equals `angle` modulo pi (eigh sign convention aside). With the
    # trapezoidal rule the top eigenvalue is exactly 1/12 + h^2/6 (Euler-Maclaurin on
    # (s - 1/2)^2), the others vanish. Rounding: 1e-14.
    g = Grid(17)
    obs = GyrationOrientation()
    obs(state_of(straight(g, angle, center=(1.0, -2.0, 0.5)), g))
    assert mod_pi_distance(obs.angle[0], angle) <= 1e-13
    np.testing.assert_allclose(obs.eigenvalues[0], [0.0, 0.0, 1 / 12 + g.h**2 / 6], rtol=0,
                               atol=1e-14)


def _curve(s):
    s = np.asarray(s, dtype=float)
    return np.stack([s + 0.3 * np.sin(2 * s), 0.4 * s**2 - 0.2 * np.cos(3 * s), 0.1 * s**3],
                    axis=-1)


def _gyration_double_integral():
    """Eq. 2.32 as printed: int_0^1 int_0^{s1} (x1 - x2)(x1 - x2)^T ds2 ds1 (scipy dblquad,
    tolerance 1e-12 relative), independent of the identity the observer uses."""
    S = np.zeros((3, 3))
    for a in range(3):
        for b in range(a, 3):
            def f(s2, s1, a=a, b=b):
                d = _curve(s1) - _curve(s2)
                return d[a] * d[b]
            S[a, b] = S[b, a] = dblquad(f, 0.0, 1.0, 0.0, lambda s1: s1, epsabs=1e-14,
                                        epsrel=1e-12)[0]
    return S


def test_gyration_tensor_matches_double_integral_of_eq_2_32():
    # The observer uses S = int x x^T - xbar xbar^T with the trapezoidal rule; the
    # reference is the printed double integral by dblquad. Eigenvalues and the orientation
    # angle (mod pi) converge at second order: slope within 0.1 of 2 over N = 33..257.
    S = _gyration_double_integral()
    ev, vecs = np.linalg.eigh(S)
    angle = math.atan2(vecs[1, -1], vecs[0, -1])
    ns = np.array([33, 65, 129, 257])
    ev_err, angle_err = [], []
    for N in ns:
        g = Grid(N)
        obs = GyrationOrientation()
        obs(state_of(_curve(g.s), g))
        ev_err.append(np.abs(obs.eigenvalues[0] - ev))
        angle_err.append(mod_pi_distance(obs.angle[0], angle))
    log_h = np.log(1.0 / (ns - 1))
    for k in range(3):
        assert abs(np.polyfit(log_h, np.log([e[k] for e in ev_err]), 1)[0] - 2.0) < 0.1
    assert abs(np.polyfit(log_h, np.log(angle_err), 1)[0] - 2.0) < 0.1
    assert ev_err[-1][2] <= 1e-4 * ev[2]


def test_gyration_angle_unwraps_modulo_pi():
    # A rod turning steadily through 3 pi: the recorded angle is continuous (steps < pi/2)
    # and equals the true angle up to one constant multiple of pi.
    g = Grid(9)
    obs = GyrationOrientation()
    angles = np.linspace(0.1, 0.1 + 3 * math.pi, 40)
    for n, a in enumerate(angles):
        obs(state_of(straight(g, a), g, t=float(n), step=n))
    got = obs.angle
    assert np.max(np.abs(np.diff(got))) < math.pi / 2
    offset = got - angles
    np.testing.assert_allclose(offset, offset[0], rtol=0, atol=1e-12)
    assert mod_pi_distance(offset[0], 0.0) <= 1e-12


# -- MidpointTangent ---------------------------------------------------------------------
@pytest.mark.parametrize("N", [9, 10])
def test_midpoint_tangent_angle_unwraps_continuously(N):
    # Tangent angles increasing through 4 pi (and decreasing back) are recorded without
    # 2 pi jumps: exactly the input angles (rounding 1e-12), position = centre.
    g = Grid(N)
    obs = MidpointTangent()
    angles = np.concatenate([np.linspace(-1.0, 4 * math.pi, 50), np.linspace(4 * math.pi,
                                                                              0.5, 30)])
    center = (0.3, 0.2, -0.1)
    for n, a in enumerate(angles):
        obs(state_of(straight(g, a, center=center), g, t=float(n), step=n))
    np.testing.assert_allclose(obs.angle, angles, rtol=0, atol=1e-12)
    np.testing.assert_allclose(obs.position, np.broadcast_to(center, (80, 3)), rtol=0,
                               atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(obs.tangent, axis=1), 1.0, rtol=1e-13)


# -- LengthError ------------------------------------------------------------------------
def test_length_error_values_and_threshold():
    # A straight filament stretched by 1 + e has |x_s| = 1 + e at every node (D1 exact on
    # linear data) and total length 1 + e: length_error = (e, e) to rounding.
    g = Grid(17)
    ok = state_of(straight(g, 0.3, stretch=1.01), g, t=0.5, step=5)
    node, total = length_error(ok)
    assert node == pytest.approx(0.01, abs=1e-13)
    assert total == pytest.approx(0.01, abs=1e-13)
    guard = LengthError(threshold=0.05)
    guard(ok)
    np.testing.assert_allclose(guard.max_node, [0.01], atol=1e-13)
    bad = state_of(straight(g, 0.3, stretch=1.06), g, t=0.75, step=7)
    with pytest.raises(SolverError) as info:
        guard(bad)
    err = info.value
    assert err.diagnostic == "length error"
    assert err.time == 0.75 and err.step == 7
    assert "length error" in str(err) and "0.05" in str(err)


def test_length_error_catches_nan():
    # NaN compares false: the guard must still stop the run.
    g = Grid(9)
    x = straight(g, 0.0)
    x[3, 1] = np.nan
    with np.errstate(invalid="ignore"), pytest.raises(SolverError):
        LengthError(0.05)(state_of(x, g))


@pytest.mark.parametrize("threshold", [0.0, -1.0, math.nan, "0.05", True])
def test_length_error_rejects_bad_threshold(threshold):
    with pytest.raises(ValueError, match="threshold"):
        LengthError(threshold)


def test_length_error_with_infinite_threshold_only_records():
    g = Grid(9)
    x = np.outer(2.0 * g.s, [1.0, 0.0, 0.0])      # |x_s| = 2: a 100% length error
    guard = LengthError(math.inf)
    guard(state_of(x, g))
    np.testing.assert_allclose(guard.max_node, [1.0], rtol=1e-14)


def test_length_error_rejects_bad_action():
    with pytest.raises(ValueError, match="action"):
        LengthError(0.05, action="warn")


# -- CentreOfMass -----------------------------------------------------------------------
@pytest.mark.parametrize("N", [9, 17, 24])
def test_centre_of_mass_of_straight_filament(N):
    # A straight filament's arc-length mean is its centre (trapezoid exact on linear data);
    # adding A cos(4 pi s) leaves it there: the trapezoidal rule integrates cos(4 pi s)
    # exactly to 0 on N - 1 >= 3 equal intervals (discrete orthogonality). Rounding 1e-15.
    g = Grid(N)
    obs = CentreOfMass()
    center = (2.0, -1.0, 0.25)
    obs(state_of(straight(g, 1.2, center=center), g))
    obs(state_of(straight(g, 1.2, center=center, perturbation=CosinePerturbation(0.1)), g,
                 t=1.0, step=1))
    np.testing.assert_allclose(obs.position, [center, center], rtol=0, atol=1e-15)


# -- the interval schedule ----------------------------------------------------------------
class Recorder(Observer):
    def __init__(self, interval=None):
        super().__init__(interval)
        self.steps = []

    def record(self, state):
        self.steps.append(state.step)


def feed(observer, dt, steps):
    g = Grid(8)
    x = straight(g, 0.0)
    for n in range(steps + 1):
        observer(state_of(x, g, t=n * dt, step=n), final=n == steps)


def test_observer_without_interval_records_every_step():
    obs = Recorder()
    feed(obs, 0.1, 7)
    assert obs.steps == list(range(8))
    np.testing.assert_allclose(obs.t, 0.1 * np.arange(8), rtol=1e-15)


def test_observer_interval_records_on_schedule_and_final_state():
    # dt = 0.01, interval 0.05: steps 0, 5, 10, ..., and the final step 23 (t = 0.23,
    # not on the schedule) once. Float times n * 0.01 are within an ulp of the schedule.
    obs = Recorder(interval=0.05)
    feed(obs, 0.01, 23)
    assert obs.steps == [0, 5, 10, 15, 20, 23]
    np.testing.assert_allclose(obs.t, [0.0, 0.05, 0.1, 0.15, 0.2, 0.23], rtol=1e-14)


def test_observer_final_state_not_recorded_twice():
    obs = Recorder(interval=0.05)
    feed(obs, 0.01, 20)
    assert obs.steps == [0, 5, 10, 15, 20]


def test_observer_interval_longer_than_run():
    obs = Recorder(interval=10.0)
    feed(obs, 0.1, 4)
    assert obs.steps == [0, 4]


@pytest.mark.parametrize("interval", [0.0, -0.1, math.inf, math.nan])
def test_observer_rejects_bad_interval(interval):
    with pytest.raises(ValueError, match="interval"):
        Recorder(interval)


@pytest.mark.parametrize("doublings", [0, 10])
def test_observers_in_a_run_record_on_schedule(doublings):
    # Inside simulate(): a relaxing filament (no flow) observed every 0.002 with dt = 1e-3
    # records t = 0, 0.002, ..., 0.010 and the final state t = 0.011 (ceil(0.0105 / dt) =
    # 11 steps of dt). The start-up ramp (K = doublings steps of dt/2^K ... dt/2 replacing
    # the first step) adds K states, seen by an every-step observer, not the schedule.
    scene = Scene(initial=StraightFilament(perturbation=CosinePerturbation(1e-3)))
    traj = Trajectory(interval=0.002)
    every = MidpointTangent()
    result = simulate(scene, Resolution(N=9, dt=1e-3), 0.0105, observers=[traj, every],
                      integrator=SemiImplicitBDF2(doublings))
    assert result.steps == 11 + doublings
    assert result.t == pytest.approx(0.011, rel=1e-12)
    np.testing.assert_allclose(traj.t, [0.0, 0.002, 0.004, 0.006, 0.008, 0.010, 0.011],
                               rtol=1e-12)
    assert traj.x.shape == (7, 9, 3) and traj.tension.shape == (7, 9)
    assert len(every.t) == 12 + doublings
    assert np.all(np.diff(every.t) > 0)
    np.testing.assert_array_equal(traj.x[-1], result.x)
    assert result.observers == [traj, every]
