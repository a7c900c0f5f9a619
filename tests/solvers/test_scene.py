"""Tests for solvers.filament.scene: validation, the coefficient table, initial shapes."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from solvers.filament.flows import PlanarExtension, Shear, TaylorGreen
from solvers.filament.scene import (
    CosinePerturbation,
    CurveShape,
    Gravity,
    Scene,
    StraightFilament,
)


# -- validation: every bad input names its parameter ---------------------------------------
@pytest.mark.parametrize("kwargs, name", [
    (dict(epsilon=0.0), "epsilon"),
    (dict(epsilon=0.5), "epsilon"),
    (dict(epsilon=-0.01), "epsilon"),
    (dict(epsilon=0.7), "epsilon"),
    (dict(epsilon=math.nan), "epsilon"),
    (dict(flow="shear"), "mu_bar"),
    (dict(flow="shear", mu_bar=0.0), "mu_bar"),
    (dict(flow="extension", mu_bar=-3.0), "mu_bar"),
    (dict(flow="shear", mu_bar=math.inf), "mu_bar"),
    (dict(flow=Shear(), mu_bar=math.nan), "mu_bar"),
    (dict(time_unit="flow"), "time_unit"),
    (dict(time_unit="flow", gravity=Gravity(1.0)), "time_unit"),
    (dict(time_unit="viscous", flow="shear", mu_bar=1.0), "time_unit"),
    (dict(flow="shear", mu_bar=1.0, gravity=Gravity(2.0)), "gravity"),
    (dict(hydrodynamics="stokeslet"), "hydrodynamics"),
    (dict(thickness="conical"), "thickness"),
    (dict(stiffness="soft"), "stiffness"),
    (dict(flow="vortex", mu_bar=1.0), "flow"),
    (dict(gravity=2.0), "gravity"),
    (dict(initial="straight"), "initial"),
])
def test_scene_validation_names_the_parameter(kwargs, name):
    with pytest.raises(ValueError, match=rf"\b{name}\b"):
        Scene(**kwargs)


def test_flow_and_gravity_message_names_both():
    with pytest.raises(ValueError) as info:
        Scene(flow="shear", mu_bar=1.0, gravity=Gravity(2.0))
    assert "flow" in str(info.value) and "gravity" in str(info.value)


@pytest.mark.parametrize("beta", [0.0, -1.0, math.inf, math.nan])
def test_gravity_rejects_bad_beta(beta):
    with pytest.raises(ValueError, match=r"\bbeta\b"):
        Gravity(beta)


def test_valid_scenes_are_accepted():
    # The edges of the valid ranges are accepted (epsilon just inside (0, 0.5)).
    Scene(epsilon=1e-8)
    Scene(epsilon=0.4999)
    Scene(flow="none")
    Scene(gravity=Gravity(1e-3), thickness="uniform", stiffness="uniform-material",
          hydrodynamics="nonlocal")
    scene = Scene(flow="taylor-green", mu_bar=2.0)
    assert scene.flow == TaylorGreen(1.0)  # names are turned into flow objects
    assert Scene(flow="compression", mu_bar=1.0).flow == PlanarExtension(compressional=True)
    assert Scene().slenderness.c == pytest.approx(2 * math.log(100.0), rel=1e-15)


# -- coefficients (a, m, b) [module docstring table] ---------------------------------------
@pytest.mark.parametrize("kwargs, expected", [
    # Flow, elastic time 8 pi mu L^4 / kappa: x_t = mu_bar u0 - (Lambda + K)[f] [eq. 2.6].
    (dict(flow="shear", mu_bar=10.0), (10.0, 1.0, 1.0)),
    # Flow, flow time 1/gamma_dot: divide eq. 2.6 by mu_bar [section 2.5.1].
    (dict(flow="shear", mu_bar=10.0, time_unit="flow"), (1.0, 0.1, 1.0)),
    (dict(flow="extension", mu_bar=4.0, time_unit="flow"), (1.0, 0.25, 1.0)),
    # Gravity, sedimentation time, force unit the weight: bending coefficient beta [4.8].
    (dict(gravity=Gravity(0.02)), (0.0, 1.0, 0.02)),
    # Neither: pure elastic relaxation.
    (dict(), (0.0, 1.0, 1.0)),
])
def test_coefficients_table(kwargs, expected):
    a, m, b = Scene(**kwargs).coefficients
    assert (a, m, b) == pytest.approx(expected, rel=1e-15)


# -- initial shapes ----------------------------------------------------------------------
@pytest.mark.parametrize("angle", [0.0, 0.3, 17 * math.pi / 18, -2.0])
def test_straight_filament_geometry(angle):
    # Closed form: x(s) = center + (s - 1/2)(cos angle, sin angle, 0): unit length, the
    # centre at s = 1/2 and the mean, the tangent at `angle`. Rounding: 1e-15.
    center = (0.4, -1.2, 3.0)
    s = np.linspace(0.0, 1.0, 33)
    x = StraightFilament(angle=angle, center=center).positions(s)
    chord = np.linalg.norm(np.diff(x, axis=0), axis=1)
    assert chord.sum() == pytest.approx(1.0, rel=1e-14)
    np.testing.assert_allclose(x[16], center, rtol=0, atol=1e-15)
    np.testing.assert_allclose(x.mean(axis=0), center, rtol=0, atol=1e-14)
    tangent = (x[-1] - x[0]) / np.linalg.norm(x[-1] - x[0])
    np.testing.assert_allclose(tangent, [math.cos(angle), math.sin(angle), 0.0], rtol=0,
                               atol=1e-15)


@pytest.mark.parametrize("amplitude, k", [(1e-4, 1.0), (1e-2, 1.0), (3e-3, 0.5)])
def test_perturbed_filament_length_and_normal_displacement(amplitude, k):
    # The normal displacement u(s) lengthens the filament by
    # int sqrt(1 + u'^2) ds - 1 = 1/2 int u'^2 ds + O(u'^4) (scipy quad of the exact arc
    # length); polygon length on 20001 points is within ~1e-9 relative of the arc length
    # (chord error h^2 |u''|^2/24). The displacement is along the normal (-sin, cos, 0).
    angle = 0.7
    pert = CosinePerturbation(amplitude, k)
    s = np.linspace(0.0, 1.0, 20001)
    x = StraightFilament(angle=angle, perturbation=pert).positions(s)
    length = np.linalg.norm(np.diff(x, axis=0), axis=1).sum()

    def excess_speed(t):  # sqrt(1 + u'^2) - 1 without cancellation
        du2 = (amplitude * 4 * math.pi * k * math.sin(4 * math.pi * k * t)) ** 2
        return du2 / (1.0 + math.sqrt(1.0 + du2))

    excess = quad(excess_speed, 0.0, 1.0, limit=200, epsabs=1e-17, epsrel=1e-12)[0]
    assert length - 1.0 == pytest.approx(excess, rel=1e-3, abs=1e-12)
    # 1/2 int u'^2 = 1/2 (4 pi k A)^2 * int sin^2 = (4 pi k A)^2 / 4 (+ O(A^4), the sin^2
    # average is exact 1/2 for 4 k integer; for k = 1/2 int_0^1 sin^2(2 pi s) = 1/2 too).
    assert excess == pytest.approx((4 * math.pi * k * amplitude) ** 2 / 4, rel=1e-2)
    normal = np.array([-math.sin(angle), math.cos(angle), 0.0])
    tangent = np.array([math.cos(angle), math.sin(angle), 0.0])
    np.testing.assert_allclose(x @ normal, pert(s), rtol=0, atol=1e-15)
    np.testing.assert_allclose(x @ tangent, s - 0.5, rtol=0, atol=1e-15)


def test_cosine_perturbation_values():
    # u(s) = A cos(4 pi k s) [thesis section 4.4: 1e-4 cos(4 pi s)]: by hand at s = 0,
    # 1/8, 1/4, 1/2 for k = 1 and s = 1/4 for k = 2.
    p = CosinePerturbation()
    assert p.amplitude == 1e-4 and p.k == 1.0
    np.testing.assert_allclose(p(np.array([0.0, 0.125, 0.25, 0.5, 1.0])),
                               [1e-4, 0.0, -1e-4, 1e-4, 1e-4], rtol=1e-14, atol=1e-19)
    assert CosinePerturbation(2.0, k=2.0)(np.array([0.25]))[0] == pytest.approx(2.0, rel=1e-14)


@pytest.mark.parametrize("kwargs, name", [
    (dict(angle=math.nan), "angle"),
    (dict(center=(0.0, 0.0)), "center"),
    (dict(center=(0.0, math.inf, 0.0)), "center"),
])
def test_straight_filament_validation(kwargs, name):
    with pytest.raises(ValueError, match=rf"\b{name}\b"):
        StraightFilament(**kwargs)


@pytest.mark.parametrize("kwargs, name", [(dict(amplitude=math.nan), "amplitude"),
                                          (dict(k=math.inf), "k")])
def test_cosine_perturbation_validation(kwargs, name):
    with pytest.raises(ValueError, match=rf"\b{name}\b"):
        CosinePerturbation(**kwargs)


# -- CurveShape -------------------------------------------------------------------------
def test_curve_shape_from_nodes_interpolates_exactly_on_cubics():
    # CubicSpline with not-a-knot ends reproduces cubic polynomials exactly [de Boor]: the
    # nodes and any point in between are recovered to rounding (1e-14).
    def cubic(s):
        return np.stack([s, 0.3 * s**2 - s**3, 1.0 - 0.5 * s], axis=-1)

    nodes = np.linspace(0.0, 1.0, 9)
    shape = CurveShape.from_nodes(cubic(nodes))
    np.testing.assert_allclose(shape.positions(nodes), cubic(nodes), rtol=0, atol=1e-14)
    s = np.linspace(0.0, 1.0, 50)
    np.testing.assert_allclose(shape.positions(s), cubic(s), rtol=0, atol=1e-14)
    assert Scene(initial=shape).initial is shape


@pytest.mark.parametrize("function", [lambda s: np.zeros((len(s), 2)),
                                      lambda s: np.full((len(s), 3), np.nan),
                                      lambda s: np.zeros((3, len(s)))])
def test_curve_shape_rejects_bad_positions(function):
    with pytest.raises(ValueError, match="initial shape"):
        CurveShape(function).positions(np.linspace(0.0, 1.0, 5))
