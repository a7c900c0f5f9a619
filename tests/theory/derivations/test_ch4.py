"""Tests for theory.derivations.ch4: sedimentation of a weakly flexible filament [thesis 4.2-4.3].

Every formula's status is pinned; every implementation in theory/ must match its derivation;
every erratum is checked against an independent number (mpmath quadrature at 30 digits,
with derivatives by mpmath's numerical differentiation), which the derivation matches and
the printed form misses.
"""

import mpmath as mp
import pytest
import sympy as sp

from theory import sedimentation as sed
from theory.derivations import ch4, registry

from .pinned import assert_pinned, assert_registers, derived_value, formulas_of, printed_value

MODULE = "theory.derivations.ch4"
FORMULAS = formulas_of(MODULE)

C, E, NOT = "confirmed", "erratum", "not-derived"
EXPECTED = {
    "4.3: fluid force per length f (one Cartesian component)": C,
    "4.9: tension equation": NOT,
    "4.30: O(1/beta) normal balance": NOT,
    "4.9: weight density F_g of the spheroid": C,
    "4.9: stiffness B = r^4 of the uniform-material spheroid": C,
    "sec. 4.5: stiffness B of the spheroid quoted in the conclusion": E,
    "4.20-4.21: tangential and normal projections of (4.8), straight filament": C,
    "4.22: leading-order velocity U^(0) (x, y components)": C,
    "4.23: T_s^(0) - F_g cos(theta)": C,
    "4.24: (B u_ss)_ss - (F_g + 1) sin(theta)": C,
    "4.24: theta_t^(0) (text after 4.25)": C,
    "4.25: leading-order tension T^(0)": C,
    "4.27: B h_ss": C,
    "4.29: shape h, uniform-material B = r^4": C,
    "4.37: shape h, constant B = 1": C,
    "4.31-4.32: slow rotation rate theta_tau + theta_t^(1), any shape h": C,
    "4.33: I1, uniform-material": C,
    "4.34: I2, uniform-material": C,
    "4.35: I3, uniform-material": C,
    "4.33: I1, constant": C,
    "4.34: I2, constant": C,
    "4.35: I3, constant": C,
    "4.36: rotation coefficient A, uniform-material (text after 4.36)": C,
    "4.37: rotation coefficient A, constant B (text after 4.37)": C,
    "4.36: epsilon bound for A > 0, uniform-material": C,
    "4.36: epsilon bound for A > 0, uniform-material, decimal": C,
    "4.37: epsilon bound for A > 0, constant B, decimal": C,
    "4.38: rotation rate theta_t on the single time t": C,
    "4.39: orientation tan(theta(t))": C,
    "4.40: horizontal velocity U_x(t)": C,
    "4.41: vertical velocity V_y(t)": C,
    "4.41: terminal vertical velocity V_y(t -> oo) (text after 4.45)": C,
    "4.41: terminal vertical velocity at epsilon = 0.01, decimal": C,
    "4.42: trajectory X(t): tan(A X/(beta (c-3)) + theta0)": C,
    "4.43: trajectory Y(t)": C,
    "4.44: implicit path: left side with Y(X)": C,
    "4.45: terminal drift X(oo)": C,
    "4.45: maximum drift, theta0 -> 0+ (text after 4.45)": C,
    "sec. 4.3.2: cloud: mean drift": C,
    "sec. 4.3.2: cloud: variance of the drift": C,
}


# ----------------------------------------------------------------------------------------
# statuses and implementations
# ----------------------------------------------------------------------------------------
def test_every_formula_is_pinned():
    assert_registers(FORMULAS, EXPECTED)


@pytest.mark.parametrize("fid", list(EXPECTED))
def test_status_and_implementation(fid):
    assert_pinned(fid, EXPECTED[fid])


# ----------------------------------------------------------------------------------------
# the exact operators S and P used by the derivations
# ----------------------------------------------------------------------------------------
def _quad_S(g, s):
    """S[g](s) by mpmath quadrature, split at the weak singularity s' = s."""
    return mp.quad(lambda x: (g(x) - g(s)) / abs(x - s), [0, s, 1])


def _quad_P(g, dg, s):
    """P[g](s) by mpmath quadrature; the integrand is bounded at s' = s but cancels there, so
    Gauss-Legendre (nodes not as close to the ends as tanh-sinh's) is used."""
    return mp.quad(lambda x: ((g(s) - g(x)) / (s - x) - dg(x)) / abs(x - s), [0, s, 1],
                   method="gauss-legendre")


def test_exact_S_and_P_match_quadrature():
    x = ch4.s
    g = x**5 - 2 * x**2 + sp.Rational(1, 3) * x
    with mp.workdps(30):
        f = sp.lambdify(x, g, "mpmath")
        df = sp.lambdify(x, sp.diff(g, x), "mpmath")
        for s0 in ("0.3", "0.85"):
            s0 = mp.mpf(s0)
            S_exact = sp.N(ch4.S_op(g).subs(x, sp.Float(str(s0), 30)), 30)
            P_exact = sp.N(ch4.P_op(g).subs(x, sp.Float(str(s0), 30)), 30)
            # 30-digit quadrature of a smooth (split) integrand: rel 1e-20
            assert abs(S_exact - _quad_S(f, s0)) < 1e-20 * abs(S_exact)
            assert abs(P_exact - _quad_P(f, df, s0)) < 1e-20 * abs(P_exact)


@pytest.mark.parametrize("n", range(6))
def test_S_has_the_shifted_Legendre_eigenvalues(n):
    # Goetz [thesis 4.3.1]: S[L_n] = lambda_n L_n, lambda_n = -2 sum_{i <= n} 1/i (exact)
    L = sp.legendre(n, 2 * ch4.s - 1)
    lam = -2 * sum(sp.Rational(1, i) for i in range(1, n + 1))
    assert sp.expand(ch4.S_op(L) - lam * L) == 0


def test_rotation_identity_detects_a_wrong_coefficient():
    # (4.31)-(4.32) hold for any h with (c - 5) I2; (c - 3) I2 would be caught
    derived = ch4.slow_rotation_rate()
    I1, I2, I3 = ch4.shape_integrals_of(ch4.H_GENERIC)
    wrong = 6 * ((ch4.c - 1) * I1 + (ch4.c - 3) * I2 + I3) * sp.sin(2 * ch4.theta)
    sample = {"c": 9, "theta": "7/10", **{f"h{i}": sp.Rational(i + 1, 7) for i in range(7)}}
    right = FORMULAS["4.31-4.32: slow rotation rate theta_tau + theta_t^(1), any shape h"]
    assert registry.compare(derived, right.printed(), [sample], simplify=False).equal
    assert not registry.compare(derived, wrong, [sample], simplify=False).equal


def test_printed_integrals_and_A_are_exact():
    # the printed I's as exact rationals [thesis after 4.36, 4.37] against the implementation
    from fractions import Fraction
    assert sed.shape_integrals("uniform-material") == (Fraction(1, 1920), Fraction(1, 384),
                                                        Fraction(1, 384))
    assert sed.shape_integrals("constant") == (Fraction(1, 2520), Fraction(1, 560),
                                                Fraction(101, 50400))
    assert sp.expand(ch4.rotation_coefficient_constant()
                     - 11 * (ch4.c - sp.Rational(369, 110)) / 420) == 0


# ----------------------------------------------------------------------------------------
# errata: the corrected value against an independent number
# ----------------------------------------------------------------------------------------
def test_erratum_conclusion_stiffness():
    fid = "sec. 4.5: stiffness B of the spheroid quoted in the conclusion"
    sample = {"s": "3/10"}
    with mp.workdps(30):
        r4 = (2 * mp.sqrt(mp.mpf(3) / 10 * (1 - mp.mpf(3) / 10))) ** 4     # r(s)^4 = 0.7056
    assert abs(derived_value(fid, sample) - r4) < 1e-25
    assert abs(printed_value(fid, sample) - r4) > 0.5                        # 1.3104
