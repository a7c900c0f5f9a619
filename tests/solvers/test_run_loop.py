"""Tests for the run loop of solvers.filament.solver: how a run ends (end time, an
observer's clean stop, the guard), the partial result a failure carries, seeds, and the
length penalty's independence of the time unit."""

import math

import numpy as np
import pytest

from solvers.errors import SolverError
from solvers.filament import (
    CallableFlow,
    CosinePerturbation,
    FinishedSimulation,
    LengthError,
    MidpointTangent,
    Observer,
    Resolution,
    Scene,
    Shear,
    StopWhen,
    StraightFilament,
    Trajectory,
    simulate,
)

SHEAR = Scene(flow="shear", mu_bar=10.0, time_unit="flow",
              initial=StraightFilament(angle=0.3, perturbation=CosinePerturbation(1e-3)))


def test_a_run_to_the_end_says_so():
    result = simulate(SHEAR, Resolution(N=17, dt=1e-2), 0.1)
    assert result.completed and result.stop_reason.kind == "end_time"
    assert result.stop_reason.t == result.t == pytest.approx(0.1, rel=1e-12)


def test_an_observer_finishes_the_run_cleanly_and_every_observer_holds_that_state():
    # Stop at the first state with t >= 0.0523 (dt = 1e-2 after a 10-level ramp summing to
    # dt: the states are at multiples of 0.01 from t = 0.01 on, so the stop is at t = 0.06).
    # The trajectory records every 0.05 (t = 0, 0.05 on schedule) and must also hold the
    # state the run ended at, t = 0.06; the midpoint observer sees every step.
    trajectory, midpoint = Trajectory(interval=0.05), MidpointTangent()

    def late(state):
        return "late enough" if state.t >= 0.0523 else None

    result = simulate(SHEAR, Resolution(N=17, dt=1e-2), 1.0,
                      observers=[trajectory, StopWhen(late), midpoint])
    assert result.stop_reason.kind == "observer" and result.stop_reason.message == "late enough"
    assert not result.completed
    assert result.t == pytest.approx(0.06, rel=1e-12)
    np.testing.assert_allclose(trajectory.t, [0.0, 0.05, 0.06], rtol=1e-12)
    assert midpoint.t[-1] == result.t and len(midpoint.t) == result.steps + 1
    np.testing.assert_array_equal(trajectory.x[-1], result.x)
    assert "late enough at t = 0.06" == str(result.stop_reason)


def test_an_observer_may_raise_finished_simulation_itself():
    class Once(Observer):
        def record(self, state):
            if state.step == 3:
                raise FinishedSimulation("three steps")

    result = simulate(SHEAR, Resolution(N=17, dt=1e-2), 1.0, observers=[Once()])
    assert result.steps == 3 and result.stop_reason.message == "three steps"


def unstable_resolution():
    """penalty * dt = 100 (Resolution forbids >= 1/2; forced past validation): the explicit
    penalty amplifies length errors by |1 - 2 zeta dt| per step."""
    resolution = Resolution(N=17, dt=1e-2, penalty=1.0)
    object.__setattr__(resolution, "penalty", 1e4)
    return resolution


def test_a_tripped_guard_raises_with_the_partial_result_and_a_hint():
    trajectory = Trajectory()
    with pytest.raises(SolverError) as info:
        simulate(SHEAR, unstable_resolution(), 1.0, observers=[trajectory])
    err = info.value
    assert err.diagnostic == "length error"
    partial = err.result
    assert partial.stop_reason.kind == "error" and partial.t == err.time
    assert partial.observers == [trajectory] and trajectory.t[-1] == err.time
    assert partial.error_indicator["max_length_error"] > 0.05
    # The message says what to change.
    assert "penalty" in err.hint and "dt" in err.hint and err.hint in str(err)


def test_a_guard_set_to_finish_ends_the_run_cleanly():
    guard = LengthError(0.05, action="finish")
    result = simulate(SHEAR, unstable_resolution(), 1.0, guard=guard)
    assert result.stop_reason.kind == "guard"
    assert "exceeds the threshold 0.05" in result.stop_reason.message
    assert guard.max_node[-1] > 0.05 and result.error_indicator["max_length_error"] > 0.05


def test_a_blow_up_carries_the_last_finite_state():
    # The velocity turns NaN after t = 0.05: the first non-finite state is at t = 0.07
    # (see test_solver_validation); the partial result holds the last finite one, 0.06.
    shear = Shear()

    def velocity(x, t):
        u = shear.velocity(x, t)
        return np.full_like(u, np.nan) if t > 0.05 else u

    scene = Scene(flow=CallableFlow(velocity, shear.gradient), mu_bar=10.0,
                  time_unit="flow", initial=StraightFilament(angle=0.3))
    with pytest.raises(SolverError) as info:
        simulate(scene, Resolution(N=17, dt=1e-2), 0.2)
    assert info.value.diagnostic == "blow-up"
    partial = info.value.result
    assert partial.t == pytest.approx(0.06, rel=1e-12) and np.all(np.isfinite(partial.x))


@pytest.mark.parametrize("seed", [0, 12345, np.random.SeedSequence(7)])
def test_seeds_are_recorded(seed):
    result = simulate(SHEAR, Resolution(N=9, dt=1e-2), 0.02, seed=seed)
    assert isinstance(result.seed, np.random.SeedSequence)
    if isinstance(seed, int):
        assert result.seed.entropy == seed


@pytest.mark.parametrize("seed, error", [(-1, ValueError), (1.5, TypeError),
                                          (True, TypeError), ("7", TypeError)])
def test_bad_seeds_are_rejected_by_name(seed, error):
    with pytest.raises(error, match="seed"):
        simulate(SHEAR, Resolution(N=9, dt=1e-2), 0.02, seed=seed)


def test_observers_must_be_observers():
    with pytest.raises(TypeError, match="observer"):
        simulate(SHEAR, Resolution(N=9, dt=1e-2), 0.02, observers=[print])


# -- the default length penalty does not depend on the time unit ---------------------------
def compression_run(mu_bar, time_unit, penalty=None):
    """A filament on the compressional axis [thesis section 2.6.2], for 3 flow times with
    dt = 1e-3 flow times, from a 1e-4 cos(2 pi s) perturbation (above the buckling
    threshold mu_cr = 1478 at mu_bar = 1e4: the perturbation grows)."""
    unit = 1.0 if time_unit == "flow" else 1.0 / mu_bar
    scene = Scene(flow="compression", mu_bar=mu_bar, time_unit=time_unit,
                  initial=StraightFilament(0.0, perturbation=CosinePerturbation(1e-4, 0.5)))
    return simulate(scene, Resolution(N=33, dt=1e-3 * unit, penalty=penalty), 3.0 * unit)


@pytest.mark.parametrize("mu_bar", [1e3, 1e4])
def test_compression_runs_alike_in_both_time_units(mu_bar):
    elastic, flow = compression_run(mu_bar, "elastic"), compression_run(mu_bar, "flow")
    assert elastic.completed and flow.completed
    # The same physics: the default penalties agree per flow time (250 = 0.25/dt here) ...
    assert elastic.resolution.penalty / mu_bar == pytest.approx(flow.resolution.penalty,
                                                                rel=1e-12)
    # ... and so do the shapes, to the rounding that the two scalings of the equation
    # (by mu_bar) introduce over 3000 steps.
    np.testing.assert_allclose(elastic.x, flow.x, rtol=0, atol=1e-9)
    for run in (elastic, flow):
        assert run.error_indicator["max_length_error"] < 1e-3


def test_the_thesis_penalty_in_elastic_time_fails_at_high_mu_bar_and_says_why():
    # zeta = 400 per elastic time unit against a strain rate of 1e4: the length error
    # grows exponentially and trips the 5% guard within 3 flow times.
    with pytest.raises(SolverError) as info:
        compression_run(1e4, "elastic", penalty=400.0)
    err = info.value
    assert err.diagnostic == "length error" and 0.0 < err.time < 3e-4
    assert "imposed rate 10000" in str(err) and "Resolution(penalty=" in str(err)
    assert math.isfinite(err.result.error_indicator["max_length_error"])
