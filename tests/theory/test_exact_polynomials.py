"""Tests for theory.exact_polynomials: exact Fraction polynomials in u = s - 1/2, P of eq. 4.10."""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp
from scipy import integrate

from theory import exact_polynomials as ep

U, V = sp.symbols("u v")
F = Fraction


def as_poly(expr):
    """sympy expression in u -> tuple of Fractions (increasing powers)."""
    return tuple(F(int(c.p), int(c.q)) for c in sp.Poly(expr, U).all_coeffs()[::-1])


def as_expr(p):
    return sum(sp.Rational(a.numerator, a.denominator) * U**k for k, a in enumerate(p))


def trim(p):
    """Drop trailing zero coefficients (kept by some operations) for comparisons."""
    p = list(p)
    while len(p) > 1 and p[-1] == 0:
        p.pop()
    return tuple(p)


# Fixed polynomials of mixed parity and degree (0 to 7), with non-dyadic coefficients.
POLYS = [sp.Integer(3), U, U**2, U**3, 2 * U**4 - U + sp.Rational(1, 3),
         sp.Rational(-5, 7) * U**5 + U**2, (U**2 - sp.Rational(1, 4)) ** 2 * (U + 2),
         U**7 - sp.Rational(3, 11) * U**6 + U]


def sympy_P(g):
    """P[g] of eq. 4.10 by sympy from its definition, in u' = v on [-1/2, 1/2]:
    Q = (Dg(u, v) - g'(v)) / (u - v) by exact cancellation, and |v - u| = sign(u - v)(u - v)."""
    Dg = sp.cancel((g - g.subs(U, V)) / (U - V))
    Q = sp.cancel((Dg - sp.diff(g, U).subs(U, V)) / (U - V))
    half = sp.Rational(1, 2)
    return sp.expand(sp.integrate(Q, (V, -half, U)) - sp.integrate(Q, (V, U, half)))


def test_operator_P_closed_forms_by_hand():
    # g = (s - 1/2)^2: Dg(s, s') - g_s(s') = (s + s' - 1) - (2s' - 1) = s - s', so
    # P[g](s) = int_0^1 sign(s - s') ds' = 2s - 1, i.e. P[u^2] = 2u.
    assert trim(ep.operator_P(as_poly(U**2))) == (F(0), F(2))
    # g = u^3: Dg - g'(u') = u^2 + u u' - 2u'^2 = (u - u')(u + 2u'), so
    # P = int (u + 2u') sign(u - u') du' = 2u^2 + (2u^2 - 1/2) = 4u^2 - 1/2.
    assert trim(ep.operator_P(as_poly(U**3))) == (F(-1, 2), F(0), F(4))
    # Constants and linear functions: Dg = g' exactly, so P[g] = 0.
    for g in (sp.Integer(7), 3 * U - 2):
        assert not any(ep.operator_P(as_poly(g)))


@pytest.mark.parametrize("g", POLYS)
def test_operator_P_equals_sympy_derivation(g):
    # Exact: the implemented coefficient formula against sympy's integration of the definition.
    assert sp.expand(as_expr(ep.operator_P(as_poly(g))) - sympy_P(g)) == 0


@pytest.mark.parametrize("g", POLYS[2:])
def test_operator_P_against_scipy_quad(g):
    # Direct quadrature of eq. 4.10 in s on [0, s0] and [s0, 1] (the integrand is bounded
    # but jumps at s' = s0). The float integrand loses ~1e-16 |g| / (s' - s0)^2 to
    # cancellation near s' = s0, where quad's nodes stay >~ 1e-3 away: the reference carries
    # errors up to ~2e-13 (observed), hence rtol = atol = 1e-11 on values of order 1.
    gf = sp.lambdify(U, g)
    gs = sp.lambdify(U, sp.diff(g, U))
    Pg = ep.operator_P(as_poly(g))
    for s0 in (0.0, 0.21, 0.5, 0.77, 1.0):
        def integrand(s, s0=s0):
            Dg = (gf(s0 - 0.5) - gf(s - 0.5)) / (s0 - s)
            return (Dg - gs(s - 0.5)) / abs(s - s0)
        pieces = [(a, b) for a, b in ((0.0, s0), (s0, 1.0)) if b > a]
        ref = sum(integrate.quad(integrand, a, b, epsabs=1e-12, epsrel=1e-12, limit=200)[0]
                  for a, b in pieces)
        assert float(ep.evaluate(Pg, s0 - 0.5)) == pytest.approx(ref, rel=1e-11, abs=1e-11)


@pytest.mark.parametrize("g", POLYS)
def test_operator_P_lowers_the_degree_by_one(g):
    degree = sp.degree(g, U)
    assert len(trim(ep.operator_P(as_poly(g)))) - 1 == max(degree - 1, 0)


def test_mul_and_divide_exact():
    # Exact identities against sympy expansion.
    p, q = as_poly(POLYS[4]), as_poly(POLYS[7])
    assert sp.expand(as_expr(ep.mul(p, q)) - POLYS[4] * POLYS[7]) == 0
    assert ep.divide_exact(ep.mul(p, q), q) == p
    assert ep.divide_exact(ep.mul(p, q), p) == q
    with pytest.raises(ArithmeticError, match="not exact"):
        ep.divide_exact(as_poly(U**2 + 1), as_poly(U - 1))


@pytest.mark.parametrize("g", POLYS)
def test_calculus_identities(g):
    p = as_poly(g)
    # Antiderivative from the midpoint u = 0 (s = 1/2), derivative, definite integral:
    # exact against sympy.
    A = ep.antiderivative(p)
    assert A[0] == 0 and ep.derivative(A) == p
    assert sp.expand(as_expr(ep.derivative(p)) - sp.diff(g, U)) == 0
    half = sp.Rational(1, 2)
    assert ep.integral(p) == sp.integrate(g, (U, -half, half))
    # Fundamental theorem: int_{-1/2}^{1/2} p' du = p(1/2) - p(-1/2).
    assert ep.integral(ep.derivative(p)) == g.subs(U, half) - g.subs(U, -half)
    # Integral of a product: int p q = int (A q)' - int A q' (integration by parts).
    q = as_poly(POLYS[5])
    lhs = ep.integral(ep.mul(p, q))
    Aq = as_expr(ep.mul(A, q))
    rhs = Aq.subs(U, half) - Aq.subs(U, -half) - ep.integral(ep.mul(A, ep.derivative(q)))
    assert lhs == rhs


def test_evaluate_matches_exact_values_and_shapes():
    # Horner in floats against the exactly evaluated Fraction, rounded: rtol 1e-15.
    p = as_poly(POLYS[7])
    u = np.array([[-0.5, -0.1], [0.0, 0.375]])
    got = ep.evaluate(p, u)
    assert got.shape == (2, 2)
    expected = [[float(as_expr(p).subs(U, sp.Rational(x))) for x in row] for row in u]
    np.testing.assert_allclose(got, expected, rtol=1e-15, atol=0)
    assert np.ndim(ep.evaluate(p, 0.25)) == 0
    assert ep.integral((F(0),)) == 0 and ep.derivative((F(5),)) == (F(0),)


@pytest.mark.parametrize("bad", [(1.5,), (), "12", (F(1), True), (1 + 0j,), None, 3])
def test_polynomials_must_be_exact_rationals(bad):
    # Floats would silently leave the exact arithmetic; the rest failed with unnamed errors.
    with pytest.raises(TypeError, match=r"^p = .* is not a polynomial"):
        ep.derivative(bad)
    with pytest.raises(ValueError, match=r"^g = "):
        ep.operator_P(bad)


def test_divide_exact_needs_a_nonzero_leading_coefficient_and_evaluate_finite_u():
    with pytest.raises(ValueError, match=r"^q = .*nonzero leading coefficient"):
        ep.divide_exact((F(1), F(1)), (F(1), F(0)))
    with pytest.raises(ValueError, match=r"^u = nan must be finite"):
        ep.evaluate((F(1),), np.nan)
    # an overflowing value is inf, not an error: u^2 at u = 1e200
    assert ep.evaluate((F(0), F(0), F(1)), 1e200) == np.inf
