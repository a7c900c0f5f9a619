"""Tests for solvers.filament.grid: stencils, derivative operators, the elastic operator,
quadrature and midpoint interpolation [thesis section 2.3.1, Tornberg & Shelley 2004]."""

import math

import mpmath as mp
import numpy as np
import pytest
import scipy.linalg as sla
import sympy

from solvers.filament.grid import MIN_POINTS, Grid, stencil_weights

#: Resolutions of the convergence studies: h = 1/16 ... 1/256 (scikit-fem style fits).
NS = np.array([17, 33, 65, 129, 257])


def slope(ns, errors):
    """Observed order: the least-squares slope of log(error) against log(h)."""
    return np.polyfit(np.log(1.0 / (np.asarray(ns) - 1)), np.log(errors), 1)[0]


def first_free_free_wavenumber():
    """k1: smallest positive root of cos k cosh k = 1 with k > 0 (free-free beam), mpmath."""
    with mp.workdps(30):
        return float(mp.findroot(lambda k: mp.cos(k) * mp.cosh(k) - 1, 4.73))


# -- stencil weights --------------------------------------------------------------------
@pytest.mark.parametrize("offsets, order, expected", [
    # Textbook stencils (exact rationals; any Taylor table, e.g. Fornberg 1988 table 1).
    ((-1, 0, 1), 2, [1.0, -2.0, 1.0]),
    ((-1, 0, 1), 1, [-0.5, 0.0, 0.5]),
    ((0, 1, 2), 1, [-1.5, 2.0, -0.5]),
    ((0, 1, 2, 3), 2, [2.0, -5.0, 4.0, -1.0]),
    ((-2, -1, 0, 1, 2), 4, [1.0, -4.0, 6.0, -4.0, 1.0]),
    ((-2, -1, 0, 1, 2), 3, [-0.5, 1.0, 0.0, -1.0, 0.5]),
    ((0, 1, 2, 3, 4), 3, [-2.5, 9.0, -12.0, 7.0, -1.5]),
    ((0, 1, 2, 3, 4, 5), 4, [3.0, -14.0, 26.0, -24.0, 11.0, -2.0]),
])
def test_stencil_weights_match_textbook_stencils(offsets, order, expected):
    # Exact rational weights: dyadic values are represented exactly in binary, so the
    # comparison is to the last bit (atol 0).
    np.testing.assert_array_equal(stencil_weights(offsets, order), expected)


def test_stencil_weights_satisfy_moment_conditions(rng):
    # Independent check: sum_k w_k o_k^m = m! delta_{m, order} for m < len(offsets), solved
    # here by numpy's floating-point Vandermonde solve (conditioning ~1e4 for 6 points).
    for offsets, order in [((-1, 0, 1, 2, 3), 3), ((-3, -2, -1, 0, 1, 2), 4), ((0, 2, 3), 1)]:
        o = np.array(offsets, dtype=float)
        V = np.vander(o, increasing=True).T
        rhs = np.zeros(len(o))
        rhs[order] = math.factorial(order)
        np.testing.assert_allclose(stencil_weights(offsets, order), np.linalg.solve(V, rhs),
                                   rtol=0, atol=1e-11)


# -- derivative operators: exactness and convergence ------------------------------------
@pytest.mark.parametrize("N", [8, 9, 17, 40])
@pytest.mark.parametrize("order", [1, 2, 3, 4])
def test_derivatives_exact_on_polynomials(N, order):
    # Second-order stencils of the order-th derivative use order + 2 points (centered,
    # order + 1 for the centered odd stencils): they differentiate polynomials of degree
    # <= order + 1 exactly everywhere, including the skewed end nodes. Reference: exact
    # polynomial calculus d^k s^p = p!/(p-k)! s^(p-k). Tolerance: rounding amplified by
    # h^-order (weights up to ~26, values O(1)): 1e-13 * h^-order.
    g = Grid(N)
    tol = 1e-13 * g.h ** -order
    for degree in range(order + 2):
        exact = (math.factorial(degree) / math.factorial(degree - order)
                 * g.s ** (degree - order)) if degree >= order else np.zeros(N)
        got = g.d(g.s**degree, order)
        np.testing.assert_allclose(got, exact, rtol=0, atol=tol)


@pytest.mark.parametrize("order", [1, 2, 3, 4])
def test_derivatives_not_exact_beyond_their_degree(order):
    # Second order, not more: s^(order+2) leaves an O(h^2) error, at least at the skewed
    # ends (else the exactness test above would be vacuous). Reference: the leading error
    # is nonzero; 1e-6 is far above rounding (~1e-13 h^-4 = 1e-8 at N = 17).
    g = Grid(17)
    degree = order + 2
    exact = math.factorial(degree) / math.factorial(degree - order) * g.s ** (degree - order)
    assert np.max(np.abs(g.d(g.s**degree, order) - exact)) > 1e-6


# Smooth test data with all derivatives O(1) on [0, 1] (wavenumber 1.5, no near-zero
# derivative values at the ends), so that N = 17 is already in the asymptotic range.
SMOOTH = {
    "sin": (lambda s: np.sin(1.5 * s + 0.4),
            lambda s, k: 1.5**k * np.sin(1.5 * s + 0.4 + k * np.pi / 2)),
    "exp": (lambda s: np.exp(s), lambda s, k: np.exp(s)),
}


@pytest.mark.parametrize("name", sorted(SMOOTH))
@pytest.mark.parametrize("order", [1, 2, 3, 4])
def test_derivatives_converge_at_second_order(name, order):
    # Reference: exact derivatives of sin / exp. Max-norm error over all nodes (ends
    # included), fitted log-log slope over N = 17..257 within 0.1 of 2 (scikit-fem style).
    f, df = SMOOTH[name]
    errors = []
    for N in NS:
        g = Grid(N)
        errors.append(np.max(np.abs(g.d(f(g.s), order) - df(g.s, order))))
    assert abs(slope(NS, errors) - 2.0) < 0.1


def test_derivatives_stacked_equals_individual(rng):
    # derivatives() is one sparse product of the four matrices; each slice must equal
    # d(f, k) (same floating-point operations per row: exact equality up to summation
    # order, atol 1e-9 relative to h^-4 ~ 1e5 * |f|).
    g = Grid(21)
    f = rng.standard_normal((21, 3))
    for k, dk in enumerate(g.derivatives(f), start=1):
        np.testing.assert_allclose(dk, g.d(f, k), rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(dk, g.matrix(k) @ f, rtol=1e-12, atol=1e-9)


# -- trapezoidal weights ----------------------------------------------------------------
@pytest.mark.parametrize("N", [8, 17, 30])
def test_trapezoid_weights(N):
    # Trapezoidal rule: w = h (1/2, 1, ..., 1, 1/2), sum 1; exact on linear functions;
    # on s^2 the error is h^2/6 (Euler-Maclaurin: h^2/12 [f'(1) - f'(0)] = h^2/6).
    g = Grid(N)
    h = 1.0 / (N - 1)
    expected = np.full(N, h)
    expected[[0, -1]] = h / 2
    np.testing.assert_allclose(g.weights, expected, rtol=1e-15)
    assert g.integrate(np.ones(N)) == pytest.approx(1.0, rel=1e-14)
    assert g.integrate(3.0 * g.s - 1.0) == pytest.approx(0.5, rel=1e-14)
    assert g.integrate(g.s**2) == pytest.approx(1.0 / 3.0 + h**2 / 6.0, rel=1e-14)
    np.testing.assert_allclose(g.integrate(np.stack([g.s, g.s**2], 1)),
                               [0.5, 1.0 / 3.0 + h**2 / 6.0], rtol=1e-14)


# -- elastic operator (B x_ss)_ss --------------------------------------------------------
def _B_material(s):
    return 16.0 * s**2 * (1.0 - s) ** 2


@pytest.mark.parametrize("N", [8, 17, 32])
@pytest.mark.parametrize("profile", ["constant", "material"])
def test_elastic_matrix_symmetric_in_trapezoidal_inner_product(N, profile):
    # W A = h D2_int^T diag(B) D2_int (gradient of the discrete bending energy
    # 1/2 sum_j h B_j |D2 x_j|^2), built here independently from the textbook stencil
    # [1, -2, 1]/h^2 at the interior nodes. Tolerance: rounding, 1e-13 * max|W A|.
    g = Grid(N)
    B = np.ones(N) if profile == "constant" else _B_material(g.s)
    WA = np.diag(g.weights) @ g.elastic_matrix(B).toarray()
    D2 = np.zeros((N - 2, N))
    for j in range(N - 2):
        D2[j, j:j + 3] = [1.0, -2.0, 1.0]
    D2 /= g.h**2
    energy_hessian = g.h * D2.T @ np.diag(B[1:-1]) @ D2
    scale = np.max(np.abs(WA))
    np.testing.assert_allclose(WA, WA.T, rtol=0, atol=1e-13 * scale)
    np.testing.assert_allclose(WA, energy_hessian, rtol=0, atol=1e-13 * scale)


def test_elastic_matrix_constant_B_interior_is_fourth_difference():
    # Away from the ends, (x_ss)_ss with B = 1 is the centered stencil [1,-4,6,-4,1]/h^4.
    g = Grid(20)
    A = g.elastic_matrix(np.ones(20)).toarray() * g.h**4
    for j in range(3, 17):
        expected = np.zeros(20)
        expected[j - 2:j + 3] = [1.0, -4.0, 6.0, -4.0, 1.0]
        np.testing.assert_allclose(A[j], expected, rtol=0, atol=1e-9)


@pytest.mark.parametrize("profile", ["constant", "material"])
def test_elastic_matrix_annihilates_rigid_modes(profile):
    # Rigid modes x = const and x = s carry no bending energy: A 1 = A s = 0 up to
    # rounding (tolerance 1e-12 * ||A||_inf).
    g = Grid(33)
    B = np.ones(33) if profile == "constant" else _B_material(g.s)
    A = g.elastic_matrix(B)
    scale = np.max(np.abs(A).sum(axis=1))
    assert np.max(np.abs(A @ np.ones(33))) <= 1e-12 * scale
    assert np.max(np.abs(A @ (2.0 * g.s - 0.7))) <= 1e-12 * scale


def test_elastic_matrix_material_B_positive_semidefinite():
    # B = 16 s^2 (1-s)^2 >= 0, so W A = h D2^T diag(B) D2 is PSD: its eigenvalues
    # (numpy.linalg.eigvalsh) are >= -1e-12 * max eigenvalue; exactly two vanish (rigid
    # modes), the rest are strictly positive (B > 0 at interior nodes, D2 has full rank).
    for N in (16, 17, 33):
        g = Grid(N)
        WA = np.diag(g.weights) @ g.elastic_matrix(_B_material(g.s)).toarray()
        ev = np.linalg.eigvalsh(0.5 * (WA + WA.T))
        assert ev[0] >= -1e-12 * ev[-1]
        assert ev[1] <= 1e-12 * ev[-1]
        assert ev[2] > 1e-6 * ev[-1]


def test_elastic_matrix_first_bending_eigenvalue_converges_at_second_order():
    # Free-free beam x_ssss = lambda x, x_ss = x_sss = 0 at both ends: lambda = k1^4 with
    # cos k1 cosh k1 = 1 [any beam-vibration table; mpmath root here], k1 = 4.73004...
    # The third eigenvalue (after the two rigid modes) of the generalized symmetric
    # problem (W A) v = lambda W v (scipy.linalg.eigh) converges at order 2 (slope within
    # 0.1 over N = 17..257).
    k1 = first_free_free_wavenumber()
    assert k1 == pytest.approx(4.7300407448627040, rel=1e-15)
    errors = []
    for N in NS:
        g = Grid(N)
        W = np.diag(g.weights)
        lam = sla.eigh(W @ g.elastic_matrix(np.ones(N)).toarray(), W, eigvals_only=True)
        errors.append(abs(lam[2] - k1**4) / k1**4)
    assert abs(slope(NS, errors) - 2.0) < 0.1
    assert errors[-1] < 1e-3  # the constant: |error| ~ 0.03 (16/(N-1))^2


def test_elastic_matrix_material_B_eigenvalues_converge_to_legendre_values():
    # B = 16 s^2 (1-s)^2 = (1 - t^2)^2 with t = 2s - 1: d^2/dt^2 [(1-t^2)^2 P_n''] =
    # (n-1) n (n+1) (n+2) P_n for the Legendre polynomials (check: sympy, n = 2..5), so
    # (B x_ss)_ss = lambda x has lambda_n = 16 (n-1) n (n+1) (n+2) = 384, 1920, 5760 for
    # n = 2, 3, 4, with no boundary condition needed (B vanishes at the ends). The discrete
    # eigenvalues (scipy.linalg.eigh of W A, W) converge at second order, slope within 0.1.
    t = sympy.symbols("t")
    for n in range(2, 6):
        P = sympy.legendre(n, t)
        assert sympy.simplify(sympy.diff((1 - t**2) ** 2 * sympy.diff(P, t, 2), t, 2)
                              - (n - 1) * n * (n + 1) * (n + 2) * P) == 0
    errors = {n: [] for n in (2, 3, 4)}
    for N in NS:
        g = Grid(N)
        W = np.diag(g.weights)
        lam = sla.eigh(W @ g.elastic_matrix(_B_material(g.s)).toarray(), W, eigvals_only=True)
        for n in errors:
            exact = 16 * (n - 1) * n * (n + 1) * (n + 2)
            errors[n].append(abs(lam[n] - exact) / exact)
    for n, err in errors.items():
        assert abs(slope(NS, err) - 2.0) < 0.1, (n, err)


# -- midpoint interpolation --------------------------------------------------------------
def _curve(s):
    return np.stack([np.cos(2 * s), np.sin(3 * s), s**3], axis=-1)


def _curve_s(s):
    return np.stack([-2 * np.sin(2 * s), 3 * np.cos(3 * s), 3 * s**2], axis=-1)


@pytest.mark.parametrize("parity", ["odd", "even"])
def test_midpoint_value_and_tangent_second_order(parity):
    # Reference: the exact curve at s = 1/2. Odd N: s = 1/2 is a node (value exact, tangent
    # centered difference); even N: linear interpolation and the centered difference
    # across the middle cell, both O(h^2). Slope within 0.1 of 2 (N - 1 = 16 ... 256 or
    # N = 18 ... 258).
    ns = NS if parity == "odd" else NS + 1
    value_err, tangent_err = [], []
    for N in ns:
        g = Grid(N)
        x = _curve(g.s)
        value_err.append(np.max(np.abs(g.at_midpoint(x) - _curve(0.5))))
        tangent_err.append(np.max(np.abs(g.tangent_at_midpoint(x) - _curve_s(0.5))))
    if parity == "odd":
        assert max(value_err) <= 1e-15
    else:
        assert abs(slope(ns, value_err) - 2.0) < 0.1
    assert abs(slope(ns, tangent_err) - 2.0) < 0.1


@pytest.mark.parametrize("N", [8, 9])
def test_midpoint_exact_on_linear_data(N):
    # Linear data: interpolation and the centered tangent are exact (affine reproduction).
    g = Grid(N)
    x = np.stack([1.0 + 2.0 * g.s, -3.0 * g.s, np.full(N, 0.25)], axis=1)
    np.testing.assert_allclose(g.at_midpoint(x), [2.0, -1.5, 0.25], rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(g.tangent_at_midpoint(x), [2.0, -3.0, 0.0], rtol=1e-13,
                               atol=1e-13)


# -- validation -------------------------------------------------------------------------
@pytest.mark.parametrize("N", [7, 3, 0, -5, 8.5, 16.25, "17", True])
def test_grid_rejects_bad_N(N):
    with pytest.raises(ValueError, match=r"\bN\b"):
        Grid(N)


def test_grid_accepts_min_points_and_integral_float():
    assert MIN_POINTS == 8
    assert Grid(8).N == 8
    g = Grid(17.0)  # an integral float is an integer count
    assert g.N == 17 and isinstance(g.N, int)
    assert g.h == pytest.approx(1.0 / 16.0, rel=1e-15)


def test_grid_rejects_infinite_N_with_value_error():
    with pytest.raises(ValueError, match=r"\bN\b"):
        Grid(float("inf"))


def test_grid_rejects_nan_N_naming_N():
    with pytest.raises(ValueError, match=r"\bN\b"):
        Grid(float("nan"))
