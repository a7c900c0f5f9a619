"""Tests for solvers.filament.flows: imposed velocity fields and their gradients."""

import numpy as np
import pytest

from solvers.filament.flows import (
    FLOW_NAMES,
    CallableFlow,
    Flow,
    PlanarExtension,
    Shear,
    TaylorGreen,
    make_flow,
)

FLOWS = {
    "shear": Shear(),
    "extension": PlanarExtension(),
    "compression": PlanarExtension(compressional=True),
    "taylor-green": TaylorGreen(),
    "taylor-green-w0.37": TaylorGreen(w=0.37),
}


def central_difference_gradient(flow, x, t, step=1e-5):
    """G[n, i, j] = d u_i / d x_j by central differences (error ~ step^2 |u'''| + eps/step)."""
    G = np.empty((x.shape[0], 3, 3))
    for j in range(3):
        dx = np.zeros(3)
        dx[j] = step
        G[:, :, j] = (flow.velocity(x + dx, t) - flow.velocity(x - dx, t)) / (2 * step)
    return G


@pytest.mark.parametrize("name", sorted(FLOWS))
def test_gradient_matches_central_difference_of_velocity(name, rng):
    # Reference: central differences of velocity(); with step 1e-5 the truncation error is
    # ~1e-10 |u'''| (|u'''| <= 1/w^3 = 20 for w = 0.37) and rounding ~1e-11: rtol 1e-7 with
    # atol 1e-8 for entries that vanish.
    flow = FLOWS[name]
    x = rng.uniform(-2.0, 2.0, size=(25, 3))
    G = flow.gradient(x, 0.3)
    assert G.shape == (25, 3, 3)
    np.testing.assert_allclose(G, central_difference_gradient(flow, x, 0.3), rtol=1e-7,
                               atol=1e-8)


def test_shear_and_extension_closed_forms(rng):
    # Closed forms [thesis sections 2.5, 2.6]: shear (y, 0, 0), extension (x, -y, 0),
    # compression (-x, y, 0). Exact arithmetic (copies and sign flips): atol 0.
    x = rng.standard_normal((10, 3))
    zero = np.zeros(10)
    np.testing.assert_array_equal(Shear().velocity(x, 0.0), np.stack([x[:, 1], zero, zero], 1))
    np.testing.assert_array_equal(PlanarExtension().velocity(x, 0.0),
                                  np.stack([x[:, 0], -x[:, 1], zero], 1))
    np.testing.assert_array_equal(PlanarExtension(compressional=True).velocity(x, 0.0),
                                  np.stack([-x[:, 0], x[:, 1], zero], 1))


def test_compression_is_minus_extension(rng):
    # Reference: definition, u_compression = -u_extension (exact sign flip).
    x = rng.standard_normal((12, 3))
    ext, comp = PlanarExtension(), PlanarExtension(compressional=True)
    np.testing.assert_array_equal(comp.velocity(x, 1.0), -ext.velocity(x, 1.0))
    np.testing.assert_array_equal(comp.gradient(x, 1.0), -ext.gradient(x, 1.0))


@pytest.mark.parametrize("w", [1.0, 0.37, 2.5])
def test_taylor_green_is_divergence_free(w, rng):
    # Reference: div u0 = 0 analytically [thesis eq. 3.1]. Checked on the analytic gradient
    # (trace cancels exactly up to rounding, atol 1e-15 / w) and independently on central
    # differences of the velocity (truncation ~1e-10 / w^3: atol 1e-8).
    flow = TaylorGreen(w=w)
    x = rng.uniform(-3.0, 3.0, size=(40, 3))
    trace = np.trace(flow.gradient(x, 0.0), axis1=1, axis2=2)
    assert np.max(np.abs(trace)) <= 1e-15 / w
    fd = np.trace(central_difference_gradient(flow, x, 0.0), axis1=1, axis2=2)
    assert np.max(np.abs(fd)) <= 1e-8


def test_taylor_green_values_at_known_points():
    # Eq. 3.1 with w = 1, by hand: (pi/2, 0) -> (1, 0); (0, pi/2) -> (0, -1);
    # (pi/4, pi/4) -> (1/2, -1/2); u_z = 0 whatever z. Tolerance: a few ulps.
    flow = TaylorGreen()
    x = np.array([[np.pi / 2, 0.0, 5.0], [0.0, np.pi / 2, -1.0], [np.pi / 4, np.pi / 4, 0.0]])
    np.testing.assert_allclose(flow.velocity(x, 0.0),
                               [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.5, -0.5, 0.0]],
                               rtol=0, atol=1e-15)


@pytest.mark.parametrize("w", [0.0, -1.0, np.inf, np.nan])
def test_taylor_green_rejects_bad_cell_size(w):
    with pytest.raises(ValueError, match=r"\bw\b"):
        TaylorGreen(w=w)


def test_make_flow_names():
    # The registry: each name maps to the documented flow [thesis 2.5, 2.6.1, 2.6.2, 3.1].
    assert set(FLOW_NAMES) == {"shear", "extension", "compression", "taylor-green"}
    assert make_flow("shear") == Shear()
    assert make_flow("extension") == PlanarExtension(compressional=False)
    assert make_flow("compression") == PlanarExtension(compressional=True)
    assert make_flow("taylor-green") == TaylorGreen(w=1.0)
    assert make_flow("none") is None
    assert make_flow(None) is None
    custom = TaylorGreen(w=0.5)
    assert make_flow(custom) is custom


@pytest.mark.parametrize("bad", ["Shear", "vortex", "", 3])
def test_make_flow_unknown_name_names_flow(bad):
    with pytest.raises(ValueError, match=r"\bflow\b"):
        make_flow(bad)


def test_callable_flow_passes_values_through(rng):
    # A CallableFlow returns exactly what its functions return (as float arrays).
    x = rng.standard_normal((7, 3))
    flow = CallableFlow(lambda x, t: 2.0 * x + t, lambda x, t: np.broadcast_to(
        2.0 * np.eye(3), (x.shape[0], 3, 3)))
    assert isinstance(flow, Flow)
    np.testing.assert_array_equal(flow.velocity(x, 0.5), 2.0 * x + 0.5)
    np.testing.assert_array_equal(flow.gradient(x, 0.5), np.broadcast_to(2.0 * np.eye(3),
                                                                         (7, 3, 3)))
    # ... and its gradient is consistent with its velocity (central differences, exact for
    # a linear field up to rounding ~1e-11).
    np.testing.assert_allclose(flow.gradient(x, 0.5), central_difference_gradient(flow, x, 0.5),
                               rtol=0, atol=1e-9)


def test_callable_flow_shape_checks(rng):
    x = rng.standard_normal((7, 3))
    bad_velocity = CallableFlow(lambda x, t: x[:, :2], lambda x, t: np.zeros((7, 3, 3)))
    with pytest.raises(ValueError, match="velocity has shape"):
        bad_velocity.velocity(x, 0.0)
    bad_gradient = CallableFlow(lambda x, t: x, lambda x, t: np.zeros((3, 3)))
    with pytest.raises(ValueError, match="gradient has shape"):
        bad_gradient.gradient(x, 0.0)
    transposed = CallableFlow(lambda x, t: x.T, lambda x, t: np.zeros((7, 3, 3)))
    with pytest.raises(ValueError, match="velocity has shape"):
        transposed.velocity(x, 0.0)
