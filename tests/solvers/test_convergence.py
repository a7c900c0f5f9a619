"""Observed convergence orders of the filament solver, on the scenes of the claims.

Each test fits the log-log slope of self-convergence differences (or errors against the
exact rod solution) and asserts it within 0.15 of the expected order (scikit-fem style).
"""

import dataclasses

import numpy as np
import pytest

from solvers.filament import (
    CurveShape,
    Gravity,
    MidpointTangent,
    Resolution,
    Scene,
    SemiImplicitBDF2,
    StraightFilament,
    simulate,
)
from solvers.filament.grid import Grid
from theory.shear import rod_angle


def normal_deflection(x):
    """In-plane normal deflection from the straight line through the midpoint along the
    midpoint tangent [thesis eq. 4.12] (a local copy: solver tests do not import the
    verification layer)."""
    grid = Grid(x.shape[0])
    r, t = grid.at_midpoint(x), grid.tangent_at_midpoint(x)
    t = t / np.linalg.norm(t)
    return (x - r - np.outer(grid.s - 0.5, t)) @ np.array([-t[1], t[0], 0.0])


def slope(h, err):
    return float(np.polyfit(np.log(h), np.log(err), 1)[0])


def self_convergence_order(values, ratio=2.0):
    """Order from successive differences of a sequence refined by ``ratio``."""
    diffs = np.abs(np.diff(np.asarray(values, dtype=float), axis=0))
    diffs = diffs.reshape(len(diffs), -1).max(axis=1)
    return float(np.mean(np.log(diffs[:-1] / diffs[1:]) / np.log(ratio)))


def test_time_order_rod_in_shear():
    """ch2.shear.rod-angle: BDF2 converges at second order to eq. 2.30 (exact in space)."""
    theta0, errors, dts = 17 * np.pi / 18, [], [4e-2, 2e-2, 1e-2, 5e-3]
    for dt in dts:
        mid = MidpointTangent(None)
        scene = Scene(flow="shear", mu_bar=100.0, time_unit="flow",
                      initial=StraightFilament(angle=theta0))
        simulate(scene, Resolution(N=17, dt=dt), t_end=4.0, observers=[mid])
        errors.append(np.max(np.abs(mid.angle - rod_angle(mid.t, theta0))))
    assert abs(slope(dts, errors) - 2.0) < 0.15


def _sedimentation(N, dt, t_end, initial=None, doublings=10):
    scene = Scene(gravity=Gravity(beta=8.0), hydrodynamics="nonlocal",
                  initial=StraightFilament(angle=np.pi / 4 - np.pi / 2))
    if initial is not None:
        scene = dataclasses.replace(scene, initial=initial)
    mid = MidpointTangent(None)
    result = simulate(scene, Resolution(N=N, dt=dt, penalty=5.0), t_end, observers=[mid],
                      integrator=SemiImplicitBDF2(doublings))
    return result, mid


def test_space_order_sedimentation_shape():
    """ch4.sediment.shape / rotation scene (beta = 8, non-local): the deflection of the
    bent filament converges at second order in h."""
    values = []
    for N in (17, 33, 65, 129):
        result, mid = _sedimentation(N, 1e-3, 0.05)
        values.append([normal_deflection(result.x)[0], mid.angle[-1]])
    assert abs(self_convergence_order(values) - 2.0) < 0.15


@pytest.fixture(scope="module")
def settled_shape():
    """The beta = 8 filament after its initial bending layer (t = 0.2, fine steps): a
    start on the slow manifold, where the solution is smooth in time."""
    result, _ = _sedimentation(33, 1e-4, 0.2, doublings=14)
    return CurveShape.from_nodes(result.x)


def test_time_order_smooth_sedimentation(settled_shape):
    """From a smooth start the semi-implicit BDF2 is second order in dt (non-local)."""
    values = []
    for dt in (4e-2, 2e-2, 1e-2, 5e-3):
        result, mid = _sedimentation(33, dt, 2.0, initial=settled_shape)
        values.append(np.concatenate([[mid.angle[-1]], result.x[:, 0]]))
    assert abs(self_convergence_order(values) - 2.0) < 0.15


def test_thesis_start_is_first_order_through_the_initial_layer():
    """Released straight, the filament bends within ~1/(beta (c+1) k1^4) << dt. The
    thesis's single first-order start-up step then costs an O(dt) error in the slow
    variables (order 1); the default start-up ramp (first step dt/2^10, doubling up to dt)
    removes most of it."""
    reference = _sedimentation(33, 2.5e-4, 1.0, doublings=14)[1].angle[-1]
    thesis, ramp = [], []
    dts = (2e-2, 1e-2, 5e-3)
    for dt in dts:
        thesis.append(abs(_sedimentation(33, dt, 1.0, doublings=0)[1].angle[-1] - reference))
        ramp.append(abs(_sedimentation(33, dt, 1.0)[1].angle[-1] - reference))
    assert abs(slope(dts, thesis) - 1.0) < 0.15
    assert max(ramp) < 0.1 * min(thesis)
