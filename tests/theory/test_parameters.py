"""Tests for theory.parameters: dimensionless groups, profiles, validation helpers."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from scipy import integrate

from theory import parameters as P


@pytest.mark.parametrize("epsilon", [1e-300, 1e-8, 0.01, 0.17, 0.49])
def test_slenderness_coefficients(epsilon):
    # Reference: hand formulas in mpmath at 30 digits, c = ln(1/eps^2) [thesis eq. 1.11],
    # lambda1 = c + 1, lambda2 = c - 3, lambda3 = 12 (c - 1). rtol 1e-14: a few roundings
    # (lambda2 = c - 3 loses digits only near c = 3, eps = 0.22, not sampled here).
    with mp.workdps(30):
        c = mp.log(1 / mp.mpf(epsilon) ** 2)
        expected = [c, c + 1, c - 3, 12 * (c - 1)]
    sl = P.Slenderness(epsilon)
    got = [sl.c, sl.lambda1, sl.lambda2, sl.lambda3]
    for g, e in zip(got, expected, strict=True):
        assert g == pytest.approx(float(e), rel=1e-14)
    assert sl.epsilon == epsilon


def test_slenderness_thesis_value():
    # Thesis section 4.3.2: V_y(inf) = -(c+1) ~ -10.21 at eps = 0.01 (printed to 4 digits).
    assert -P.Slenderness(0.01).lambda1 == pytest.approx(-10.21, abs=5e-3)


@pytest.mark.parametrize("bad", [0.0, 0.5, 0.7, -1e-3, math.nan, math.inf])
def test_slenderness_rejects_bad_epsilon(bad):
    with pytest.raises(ValueError, match=r"epsilon = .*(\(0, 0\.5\)|finite)"):
        P.Slenderness(bad)


def test_spheroidal_thickness_profile():
    prof = P.thickness_profile("spheroidal")
    s = np.linspace(0, 1, 11)
    # r = 2 sqrt(s(1-s)) [thesis 4.2.2]: r(1/2) = 1, r(0) = r(1) = 0 (rtol 1e-15: rounding).
    np.testing.assert_allclose(prof.r(s), 2 * np.sqrt(s * (1 - s)), rtol=1e-15, atol=0)
    # Constant c equal to Slenderness(eps).c.
    np.testing.assert_array_equal(prof.c(s, 0.01), P.Slenderness(0.01).c)
    np.testing.assert_array_equal(prof.c_s(s, 0.01), 0.0)
    # The weight density integrates to -1 (quad error ~1e-15, rtol 1e-13) and is -pi r^2/4
    # in units of the weight, i.e. proportional to the cross-section.
    total, _ = integrate.quad(prof.F_g, 0, 1)
    assert total == pytest.approx(-1.0, rel=1e-13)
    np.testing.assert_allclose(prof.F_g(s), -1.5 * prof.r(s) ** 2, rtol=1e-14, atol=1e-16)


@pytest.mark.parametrize("name", ["spheroidal", "uniform"])
def test_profile_derivatives_match_sympy(name):
    # Reference: sympy derivatives of the defining formulas, evaluated in floats (rtol 1e-13).
    s, eps = sp.symbols("s epsilon", positive=True)
    r = 2 * sp.sqrt(s * (1 - s)) if name == "spheroidal" else sp.Integer(1)
    c = sp.log(4 * s * (1 - s) / (eps**2 * r**2))
    F_g = -6 * s * (1 - s) if name == "spheroidal" else sp.Integer(-1)
    prof = P.thickness_profile(name)
    pts = np.array([0.05, 0.3, 0.5, 0.81])
    for expr, got in [(c, prof.c(pts, 0.01)), (sp.diff(c, s), prof.c_s(pts, 0.01)),
                      (F_g, prof.F_g(pts)), (sp.diff(F_g, s), prof.F_g_s(pts))]:
        f = sp.lambdify((s, eps), expr, "mpmath")
        expected = [float(f(mp.mpf(p), mp.mpf(0.01))) for p in pts]
        np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-15)


def test_uniform_thickness_c_diverges_at_the_ends_without_warnings():
    # c(s) = ln(4 s (1-s) / eps^2) -> -inf at s = 0, 1; conftest turns warnings into errors.
    prof = P.thickness_profile("uniform")
    assert np.all(np.isneginf(prof.c(np.array([0.0, 1.0]), 0.01)))
    assert prof.c(0.5, 0.01) == pytest.approx(P.Slenderness(0.01).c, rel=1e-15)


@pytest.mark.parametrize("thickness", ["spheroidal", "uniform"])
def test_stiffness_profiles(thickness):
    # B = r^4 for a uniform material, B = 1 for constant stiffness [thesis eq. 4.1, 4.7];
    # derivatives against sympy (rtol 1e-13).
    s = sp.symbols("s")
    r = 2 * sp.sqrt(s * (1 - s)) if thickness == "spheroidal" else sp.Integer(1)
    pts = np.array([0.0, 0.2, 0.5, 0.9, 1.0])
    for name, B in [("uniform-material", sp.expand(r**4)), ("constant", sp.Integer(1))]:
        prof = P.stiffness_profile(name, thickness)
        for expr, got in [(B, prof.B(pts)), (sp.diff(B, s), prof.B_s(pts)),
                          (sp.diff(B, s, 2), prof.B_ss(pts))]:
            expected = [float(expr.subs(s, sp.Float(p, 30))) for p in pts]
            np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-14)


def test_profile_lookups_reject_unknown_names():
    with pytest.raises(ValueError, match="thickness = 'conical'"):
        P.thickness_profile("conical")
    with pytest.raises(ValueError, match=r"stiffness = 'soft' is not one of \['constant'"):
        P.stiffness_profile("soft")


def test_require_in_range_message_names_value_and_range():
    with pytest.raises(ValueError, match=r"^s = 1\.5 is outside the valid range \[0, 1\]$"):
        P.require_in_range("s", [0.5, 1.5], 0.0, 1.0, low_open=False, high_open=False)
    with pytest.raises(ValueError, match=r"^x = 0\.0 is outside the valid range \(0, 1\]: why$"):
        P.require_in_range("x", 0.0, 0.0, 1.0, high_open=False, why="why")
    out = P.require_in_range("x", [0.25, 1.0], 0.0, 1.0, high_open=False)
    assert out.dtype == float and out.shape == (2,)


def test_require_finite_and_positive():
    with pytest.raises(ValueError, match=r"beta = nan must be finite"):
        P.require_finite("beta", math.nan)
    with pytest.raises(ValueError, match=r"beta = 0\.0 is outside the valid range \(0, inf\)"):
        P.require_positive("beta", 0.0)
    with pytest.raises(ValueError, match=r"beta = inf must be finite"):
        P.require_positive("beta", math.inf)
    assert P.require_positive("beta", 0.0, allow_zero=True) == 0.0


def test_require_choice():
    assert P.require_choice("stiffness", "constant", P.STIFFNESS_PROFILES) == "constant"
    with pytest.raises(ValueError, match="stiffness = 'x'"):
        P.require_choice("stiffness", "x", P.STIFFNESS_PROFILES)


def test_log_slenderness_is_vectorized_and_matches_mpmath():
    # c = ln(1/eps^2) [thesis eq. 1.11] in mpmath at 30 digits; rtol 1e-15 (one rounding of
    # log, doubled). Same values as the scalar Slenderness(eps).c.
    eps = np.array([[1e-300, 1e-8, 0.01], [0.17, 0.3, 0.49]])
    got = P.log_slenderness(eps)
    assert got.shape == eps.shape
    with mp.workdps(30):
        expected = [[float(mp.log(1 / mp.mpf(e) ** 2)) for e in row] for row in eps]
    np.testing.assert_allclose(got, expected, rtol=1e-15, atol=0)
    for e in eps.ravel():
        assert P.log_slenderness(e) == pytest.approx(P.Slenderness(e).c, rel=1e-15)
    assert np.ndim(P.log_slenderness(0.01)) == 0
    assert P.EPSILON_RANGE == (0.0, 0.5)


@pytest.mark.parametrize("bad", [0.0, 0.5, 0.7, -1e-3, math.nan, math.inf, [0.01, 0.6]])
def test_log_slenderness_rejects_bad_epsilon(bad):
    # The message names epsilon, the offending value and the open interval (0, 0.5).
    with pytest.raises(ValueError, match=r"^epsilon = .*(\(0, 0\.5\)|finite)"):
        P.log_slenderness(bad)
    if bad == [0.01, 0.6]:
        with pytest.raises(ValueError, match=r"epsilon = 0\.6 is outside the valid range"):
            P.log_slenderness(bad)


def test_scene_modules_use_the_shared_log_slenderness():
    # The theory modules compute c through parameters.log_slenderness, not a private copy.
    from theory import extension, sedimentation, shear
    for module in (shear, extension, sedimentation):
        assert module.log_slenderness is P.log_slenderness
        assert not hasattr(module, "_log_slenderness")


# -- validation of types (issue 10) ---------------------------------------------------------
@pytest.mark.parametrize("bad", [np.array([1.0 + 1.0j]), 1 + 0j, np.complex128(2.0),
                                 "0.1", {"a": 1}, None, True, np.bool_(False),
                                 [[1.0, 2.0], [3.0]], [1.0, "a"], [0.1, True]])
def test_require_finite_refuses_non_real_values_by_name(bad):
    # Complex values (even with zero imaginary part) were silently truncated to their real
    # part; strings and dicts gave numpy's unnamed "could not convert" errors.
    with pytest.raises(P.ParameterTypeError, match=r"^beta = .* is not a real number"):
        P.require_finite("beta", bad)
    with pytest.raises(TypeError, match="beta"):       # a TypeError ...
        P.require_in_range("beta", bad, 0.0, 1.0)
    with pytest.raises(ValueError, match="beta"):      # ... and a ValueError, for callers
        P.require_positive("beta", bad)


@pytest.mark.parametrize("bad", [3 + 1j, np.complex128(3.0), True, np.bool_(True), "3",
                                 [3], np.array([3]), None, 2.5, math.nan, math.inf])
def test_require_integer_refuses_complex_bool_and_non_integers(bad):
    with pytest.raises(ValueError, match=r"^n = .*integers 0\.\.10"):
        P.require_integer("n", bad, 0, 10)


def test_require_integer_accepts_integral_numbers():
    assert P.require_integer("n", 3, 0) == 3
    assert P.require_integer("n", 3.0, 0) == 3
    assert P.require_integer("n", np.int64(3), 0) == 3
    assert P.require_integer("n", np.array(3), 0) == 3
    assert P.require_integer("n", 10**30, 0) == 10**30          # no float rounding


def test_require_integers_is_vectorized():
    out = P.require_integers("n", [0, 2.0, 10**15], 0)
    assert out.dtype == np.int64 and out.tolist() == [0, 2, 10**15]
    for bad in ([1, 2.5], [1, -1], [True, 1], [1 + 1j], 10**16):
        with pytest.raises(ValueError, match=r"^n = "):
            P.require_integers("n", bad, 0)


def test_require_choice_names_unhashable_and_bool_values():
    for bad in ({"a": 1}, ["constant"], np.array(["constant"]), True, None, 1.5):
        with pytest.raises(ValueError, match=r"^stiffness = .* is not one of \['constant'"):
            P.require_choice("stiffness", bad, P.STIFFNESS_PROFILES)


def test_require_scalar():
    assert P.require_scalar("x", np.array(2.5)) == 2.5
    with pytest.raises(P.ParameterTypeError, match="x = .* must be a scalar"):
        P.require_scalar("x", [1.0, 2.0])


@pytest.mark.parametrize("s", [2.0, -0.1, math.nan, [0.5, 1.5]])
def test_profiles_validate_arc_length(s):
    # c(2.0) of the uniform profile was NaN (log of a negative number).
    for method in (lambda s: P.thickness_profile("uniform").c(s, 0.01),
                   lambda s: P.thickness_profile("spheroidal").r(s),
                   lambda s: P.thickness_profile("uniform").c_s(s, 0.01),
                   lambda s: P.thickness_profile("uniform").F_g(s),
                   lambda s: P.stiffness_profile("uniform-material").B_ss(s)):
        with pytest.raises(ValueError, match=r"^s = .*\[0, 1\]"):
            method(s)


def test_profiles_refuse_unknown_names_and_vectorize_epsilon():
    with pytest.raises(ValueError, match="thickness = 'conical'"):
        P.ThicknessProfile("conical")
    with pytest.raises(ValueError, match="stiffness = 'soft'"):
        P.StiffnessProfile("soft")
    # c(s, epsilon) broadcasts an array epsilon (Slenderness is scalar-only): ln(1/eps^2)
    # at the midpoint, where 4 s (1 - s) = 1 (rtol 1e-15: one rounding of log).
    eps = np.array([0.01, 0.1])
    c = P.thickness_profile("uniform").c(0.5, eps)
    np.testing.assert_allclose(c, -2.0 * np.log(eps), rtol=1e-15)
    assert P.thickness_profile("uniform").c_s(np.array([0.0, 1.0]), 0.01).tolist() == [
        math.inf, -math.inf]


# -- require_bool, require_broadcastable ----------------------------------------------------
@pytest.mark.parametrize("bad", [1, 0, "yes", None, 1.0])
def test_require_bool_refuses_non_booleans_by_name(bad):
    with pytest.raises(TypeError, match="full_output"):
        P.require_bool("full_output", bad)


def test_require_bool_accepts_numpy_booleans():
    assert P.require_bool("flag", np.True_) is True


def test_require_broadcastable_names_the_arrays():
    assert P.require_broadcastable(k=np.zeros(3), eta=np.zeros((2, 1))) == (2, 3)
    with pytest.raises(ValueError, match=r"k and eta .*k: \(3,\), eta: \(2,\)"):
        P.require_broadcastable(k=np.zeros(3), eta=np.zeros(2))
