"""Tests for theory.sphere: spectral solution of the suspension eigenproblem [thesis 5.3, E, F]."""

import math

import numpy as np
import pytest
import sympy as sp
from scipy import integrate, optimize
from scipy.optimize import linear_sum_assignment

from theory import sphere
from theory.suspension import coefficients, isotropic_scales

CO = coefficients(0.01)


def beta_for(eta, Pe):
    """beta giving anisotropy eta at Peclet number Pe: eta = A Pe / (4 lambda3 beta) [5.19]."""
    return CO.A * Pe / (4.0 * CO.lambda3 * eta)


# ----------------------------------------------------------------------------------------
# 1. exact Brownian isotropic case
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("Pe", [1e2, 1e3, 1e5])
@pytest.mark.parametrize("N", [0.1, 1.0, 10.0])
def test_brownian_isotropic_exact(Pe, N):
    # At k* = 0, eta -> 0 and no flexibility, only Y_0^0 and Y_2^1 couple and
    # lam (lam + 6 lambda3/Pe) = omega_m^2 exactly (E.7 for l = 2; 5.26 with Psi0 = 1/4pi).
    omega_m, _ = isotropic_scales(0.01, N)
    a = 3.0 * CO.lambda3 / (omega_m * Pe)
    exact = -a + math.sqrt(a * a + 1.0)
    # beta = 1e12: A/beta ~ 2e-13 and eta ~ 5e-16 Pe shift sigma by <~ 2e-11 (measured).
    assert abs(sphere.growth_rate(0.0, 1e12, Pe, N=N) - exact) <= 1e-10


# ----------------------------------------------------------------------------------------
# 2. base-state limit [thesis eq. 5.29, 5.41, 5.44]
# ----------------------------------------------------------------------------------------
def _average(f, eta):
    """<f> = int e^{-2 eta u^2} f du / int e^{-2 eta u^2} du over [-1, 1]."""
    num = integrate.quad(lambda u: math.exp(-2 * eta * u * u) * f(u), -1, 1, epsabs=0,
                         epsrel=1e-12, limit=200)[0]
    den = integrate.quad(lambda u: math.exp(-2 * eta * u * u), -1, 1, epsabs=0,
                         epsrel=1e-12)[0]
    return num / den


def base_state_sigma(eta, k):
    """Root sigma > 0 of the 1D dispersion relation (5.29) for the base-state-driven
    instability; at k* = 0, sigma = sqrt(5 J1 / 2) (5.41-5.42)."""
    if k == 0:
        return math.sqrt(2.5 * _average(lambda u: (1 - u * u) * (1 - 2 * u * u), eta))

    def g(s):
        def integrand(u):   # 1 - s/r = x/(r (r + s)), r = sqrt(s^2 + x): no cancellation
            x = 15 * k * k * u * u * (1 - u * u)
            r = math.sqrt(s * s + x)
            return (3 + 4 * eta * (1 - u * u)) * x / (r * (r + s))
        return _average(integrand, eta) / (3 * k * k) - 1.0
    return optimize.brentq(g, 0.1, 5.0, xtol=1e-15, rtol=1e-15)   # roots are 0.7-1.4


# Pe = 1e14: the direct O(lambda3/Pe, A/beta) terms move sigma by ~3e-12 (it is -2.65e-10
# at Pe = 1e12, i.e. exactly -3 lambda3/(omega_m Pe) for eta -> 0), below the truncation error.
PE_LIMIT = 1e14


@pytest.mark.parametrize("eta", [1e-6, 0.5, 2.0])
@pytest.mark.parametrize("k", [0.0, 0.2, 0.5])
def test_base_state_limit(eta, k):
    ref = base_state_sigma(eta, k)
    if k == 0:  # closed form J1(eta) [thesis eq. 5.42] cross-checks the quadrature
        J1 = ((2 * eta - 3) / (2 * math.sqrt(2 * math.pi * eta**3)) * math.exp(-2 * eta)
              / math.erf(math.sqrt(2 * eta)) + (8 * eta**2 - 6 * eta + 3) / (8 * eta**2))
        if eta > 1e-3:   # (5.42) cancels catastrophically as eta -> 0
            assert abs(ref - math.sqrt(2.5 * J1)) <= 1e-12
    r = sphere.growth_rate(k, beta_for(eta, PE_LIMIT), PE_LIMIT, M=30, full_output=True)
    # Measured |error| at M = 30: <= 5e-12 except eta = 1e-6, k* = 0.5 (1.1e-10, truncation,
    # 1.4e-12 at M = 40); the M+6 estimate tracks it, plus 1e-11 for the O(1/Pe) terms.
    assert abs(r.sigma - ref) <= 2.0 * r.error_estimate + 1e-11
    assert abs(r.sigma - ref) <= 3e-10


@pytest.mark.parametrize("k, Ms", [(0.2, (6, 8, 10, 12)), (0.5, (10, 16, 20, 24))])
def test_base_state_limit_converges_geometrically(k, Ms):
    # Measured at eta = 0.5: k* = 0.2: 2.3e-5, 7.2e-7, 2.0e-8, 5.4e-10;
    # k* = 0.5: 7.4e-5, 4.1e-7, 1.4e-8, 4.5e-10 (spectral, rate ~ 10^(-0.3 M)).
    eta = 0.5
    ref = base_state_sigma(eta, k)
    err = [abs(sphere.growth_rate(k, beta_for(eta, PE_LIMIT), PE_LIMIT, M=M) - ref)
           for M in Ms]
    assert all(b < a for a, b in zip(err, err[1:], strict=False))
    slope = np.polyfit(Ms, np.log10(err), 1)[0]
    assert slope < -0.25


# ----------------------------------------------------------------------------------------
# 3. a single unstable eigenvalue [thesis appendix E, after eq. E.5]
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("k, beta, Pe", [(0.1, 10, 1e6), (0.5, 10, 1e6), (0.1, 100, 1e6),
                                         (0.5, 100, 1e6), (0.1, 1000, 1e6), (0.5, 1000, 1e6),
                                         (0.1, 1, 1e4), (0.5, 1, 1e4)])
def test_single_unstable_eigenvalue(k, beta, Pe):
    om = sphere.spectrum(k, beta, Pe, sectors="all")
    assert om.size == 31**2
    assert np.sum(om.imag > 1e-9) == 1        # measured: exactly one for all eight sets
    assert sphere.growth_rate(k, beta, Pe) == om[0].imag > 0
    assert abs(om[0].real) <= 1e-12           # the unstable mode does not oscillate


def test_full_output_fields():
    r = sphere.growth_rate(0.5, 10.0, 1e6, full_output=True)
    assert r.n_unstable == 1 and r.M == 30 and r.frequency == 1j * r.sigma
    assert r.eta == pytest.approx(CO.A * 1e6 / (4 * CO.lambda3 * 10.0), rel=1e-15)
    assert 0 < r.error_estimate < 1e-7 and r.wall_s > 0
    # under-resolved, strongly anisotropic (eta = 54): M = 10 has spurious unstable modes
    assert sphere.growth_rate(0.5, 10.0, 1e6, M=10, full_output=True).n_unstable > 1


# ----------------------------------------------------------------------------------------
# 4. symmetry-reduced spectrum == brute-force complex Galerkin matrix
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("M", [6, 8])
@pytest.mark.parametrize("beta, Pe", [(1.0, 1e2), (10.0, 1e4), (100.0, 1e6), (2.0, 1e9)])
def test_complex_basis_matches_sectors(M, beta, Pe):
    omega_m, _ = isotropic_scales(0.01, 1.0)
    L = sphere.operator_matrix(0.3, beta, Pe, M=M, basis="complex")
    assert L.shape == ((M + 1) ** 2,) * 2
    full = 1j * np.linalg.eigvals(L) / omega_m
    ours = sphere.spectrum(0.3, beta, Pe, M=M, sectors="all")
    cost = np.abs(full[:, None] - ours[None, :])
    rows, cols = linear_sum_assignment(cost)
    # measured <= 7e-15 relative; eigenvalues of these non-normal matrices are well separated
    assert cost[rows, cols].max() <= 1e-10 * np.abs(ours).max()


def test_sector_matrix_is_real_and_sorted():
    L = sphere.operator_matrix(0.3, 10.0, 1e4, M=10)
    assert L.dtype == float and L.shape == (36, 36)
    om = sphere.spectrum(0.3, 10.0, 1e4, M=10)
    assert np.all(np.diff(om.imag) <= 0)
    with pytest.raises(ValueError, match="k_star"):
        sphere.operator_matrix(0.0, 10.0, 1e4, M=6, basis="complex")


# ----------------------------------------------------------------------------------------
# 5. convergence in M, no spurious modes at large M
# ----------------------------------------------------------------------------------------
def test_error_estimate_decreases_with_M():
    # measured: 3.5e-3, 1.4e-5, 7.5e-9, 3.3e-13 for M = 10, 20, 30, 40
    est = [sphere.growth_rate(0.8, 100.0, 1e5, M=M, full_output=True).error_estimate
           for M in (10, 20, 30, 40)]
    assert all(b < a / 100 for a, b in zip(est, est[1:], strict=False))


def test_leading_eigenvalue_stable_at_large_M():
    # measured difference 3.4e-13 between M = 40 and 60
    s40, s60 = (sphere.growth_rate(0.8, 100.0, 1e5, M=M) for M in (40, 60))
    assert abs(s40 - s60) <= 1e-10


# ----------------------------------------------------------------------------------------
# 7. validation
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, name", [
    (dict(k_star=-0.1), "k_star"), (dict(k_star=math.nan), "k_star"),
    (dict(k_star=np.array([0.1, 0.2])), "k_star"),
    (dict(beta=0.0), "beta"), (dict(beta=-1.0), "beta"), (dict(Pe=math.inf), "Pe"),
    (dict(N=0.0), "N"), (dict(N=-1.0), "N"), (dict(M=1), "M"), (dict(M=2.5), "M"),
    (dict(M=201), "M"), (dict(epsilon=0.3), "epsilon")])
def test_validation(kwargs, name):
    args = dict(k_star=0.2, beta=10.0, Pe=1e4, epsilon=0.01, N=1.0, M=10) | kwargs
    with pytest.raises(ValueError, match=name):
        sphere.growth_rate(**args)
    with pytest.raises(ValueError, match=name):
        sphere.spectrum(**args)


# ----------------------------------------------------------------------------------------
# 8. k* = 0 is the regular limit
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("beta, Pe", [(10.0, 1e6), (1.0, 1e4), (1e3, 1e2)])
def test_zero_wavenumber_limit(beta, Pe):
    # sigma is even in k (k -> -k is phi -> phi + pi): the difference is O(k^2) ~ 1e-12
    assert abs(sphere.growth_rate(0.0, beta, Pe) - sphere.growth_rate(1e-6, beta, Pe)) <= 1e-8


# ----------------------------------------------------------------------------------------
# 9. divergence theorem on the sphere [thesis eq. F.4]
# ----------------------------------------------------------------------------------------
X, Y, Z = sp.symbols("x y z", real=True)
FIELDS = {
    "polynomial": (X**2 * Y, Z**3 + X, X * Y * Z + 1),
    "radial": (X * (1 + Z**2), Y * (1 + Z**2), Z * (1 + Z**2)),
    "tangent": (Y, -X, 0),
    "exp-trig": (sp.exp(X) * sp.sin(Y), X * sp.cos(Z), 1 / (2 + X + Y**2)),
}


def sphere_monomial(a, b, c):
    """Exact int_{S^2} x^a y^b z^c = 2 G(a') G(b') G(c') / G(a' + b' + c'), a' = (a+1)/2."""
    if a % 2 or b % 2 or c % 2:
        return sp.Integer(0)
    h = [sp.Rational(e + 1, 2) for e in (a, b, c)]
    return 2 * sp.gamma(h[0]) * sp.gamma(h[1]) * sp.gamma(h[2]) / sp.gamma(sum(h))


def exact_sphere_integral(expr):
    poly = sp.Poly(sp.expand(expr), X, Y, Z)
    return sp.nsimplify(sum(coef * sphere_monomial(*mon) for mon, coef in poly.terms()))


@pytest.mark.parametrize("name", list(FIELDS))
def test_divergence_theorem(name):
    w = sp.Matrix(FIELDS[name])
    xs = sp.Matrix([X, Y, Z])
    J = w.jacobian(xs)
    w_num = sp.lambdify((X, Y, Z), list(w), "numpy")
    J_num = sp.lambdify((X, Y, Z), J.tolist(), "numpy")

    def jacobian(p):
        x, y, z = p.T
        return np.moveaxis(np.array([[np.broadcast_to(e, x.shape) for e in row]
                                     for row in J_num(x, y, z)], dtype=float), -1, 0)

    nodes, weights = sphere.orientation_quadrature(40)
    lhs = weights @ sphere.surface_divergence(jacobian, nodes)
    wv = np.array([np.broadcast_to(e, weights.shape) for e in w_num(*nodes.T)])
    rhs = 2.0 * weights @ np.einsum("ni,in->n", nodes, wv)
    # 40 nodes resolve these entire/analytic integrands to rounding (~1e-15 relative)
    assert abs(lhs - rhs) <= 1e-13 * max(1.0, abs(rhs))
    if name != "exp-trig":  # exact: sympy divergence, monomial integrals on the sphere
        div = J.trace() - (xs.T * J * xs)[0, 0]
        assert sp.simplify(exact_sphere_integral(div) - 2 * exact_sphere_integral(
            (xs.T * w)[0, 0])) == 0
        assert abs(lhs - float(2 * exact_sphere_integral((xs.T * w)[0, 0]))) <= 1e-13


def test_orientation_quadrature_exactness():
    nodes, weights = sphere.orientation_quadrature(4)       # exact to degree 7
    assert nodes.shape == (32, 3)
    assert np.max(np.abs(np.linalg.norm(nodes, axis=1) - 1.0)) <= 1e-15
    for a, b, c in [(0, 0, 0), (2, 2, 2), (6, 0, 0), (4, 2, 0), (1, 3, 2), (0, 2, 4)]:
        got = weights @ (nodes[:, 0] ** a * nodes[:, 1] ** b * nodes[:, 2] ** c)
        assert abs(got - float(sphere_monomial(a, b, c))) <= 1e-14


@pytest.mark.parametrize("eta", [2.0, 543.0, 5e4])
def test_fk_column_quadrature_converged(eta):
    # F_k contains exp(-2 eta u^2): the column with M + 64 nodes on |u| <= min(1, 9/sqrt(2 eta))
    # must agree with 400 extra nodes (measured: 1.5e-14 to 3.2e-14 relative).
    Pe = 4.0 * CO.lambda3 * 10.0 * eta / CO.A            # beta = 10
    col = sphere.operator_matrix(0.3, 10.0, Pe, M=30)[:, 0]
    assert sphere.fk_quadrature_rule(30, eta)[0] == 30 + 64
    fine = sphere.operator_matrix(0.3, 10.0, Pe, M=30, fk_nodes=30 + 400)[:, 0]
    assert np.abs(col - fine).max() <= 1e-12 * np.abs(fine).max()


# ----------------------------------------------------------------------------------------
# 9. validation of the extremes (issue 10)
# ----------------------------------------------------------------------------------------
def _identity_jacobian(p):
    return np.broadcast_to(np.eye(3), (len(p), 3, 3)).copy()


@pytest.mark.parametrize("p, message", [
    ([[1.0, 1.0, 1.0]], r"^p\[0\] = .*has norm .*unit vectors"),
    ([[1.0, 0.0]], r"^p has shape \(1, 2\)"),
    ([[math.nan, 0.0, 1.0]], r"^p = .*finite"),
    ("p", r"^p = 'p' is not a real number")])
def test_surface_divergence_validates_p(p, message):
    # Non-unit p silently gave the divergence of a different field.
    with pytest.raises(ValueError, match=message):
        sphere.surface_divergence(_identity_jacobian, p)


def test_surface_divergence_of_the_identity_is_two():
    # w(x) = x: div_p p = tr(I - pp) = 2 on the unit sphere (thesis app. F); rounding only.
    nodes, _ = sphere.orientation_quadrature(6)
    np.testing.assert_allclose(sphere.surface_divergence(_identity_jacobian, nodes), 2.0,
                               rtol=1e-15)
    with pytest.raises(ValueError, match=r"^jacobian\(p\) has shape"):
        sphere.surface_divergence(lambda p: np.eye(3), nodes)


@pytest.mark.parametrize("kwargs, message", [
    (dict(k_star=1e155), r"^k_star = 1e\+155 is outside the valid range \[0, 1e\+06\]"),
    (dict(k_star=1e6, Pe=1e-300), r"^k_star = 1000000\.0, beta = .*exceed the float range"),
    (dict(beta=1e-300), r"^Pe = .*beta = 1e-300: the anisotropy eta"),
    (dict(fk_nodes=3), r"^fk_nodes = 3 ")])
def test_operator_matrix_refuses_overflowing_parameters(kwargs, message, capfd):
    # k* > 1e154 made k^2 overflow: NaN entries, and LAPACK printed to stderr.
    args = dict(k_star=0.3, beta=10.0, Pe=1e4, M=8) | kwargs
    with pytest.raises(ValueError, match=message):
        sphere.operator_matrix(**args)
    assert capfd.readouterr().err == ""


def test_largest_wavenumber_gives_a_finite_stable_rate():
    # At k* = K_STAR_MAX the mode decays like -lambda1 (k* k_m)^2 / Pe: finite and negative.
    sigma = sphere.growth_rate(sphere.K_STAR_MAX, 10.0, 1e4, M=8)
    assert np.isfinite(sigma) and sigma < 0
