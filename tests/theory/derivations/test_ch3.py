"""Tests for theory.derivations.ch3: the rigid Brownian rod of chapter 3 and appendix B."""

import mpmath as mp
import pytest
import sympy as sp

import theory.derivations.ch3 as ch3
from theory.derivations import registry

from .pinned import assert_pinned, assert_registers, formulas_of

MODULE = "theory.derivations.ch3"
FORMULAS = formulas_of(MODULE)

EXPECTED = {
    "B.1: leading-order slender-body equation of a straight rod": "confirmed",
    "B.2: translational flux velocity": "confirmed",
    "B.3: first moment of the slender-body equation": "confirmed",
    "B.4: first moment projected normal to p": "confirmed",
    "B.5: rotational flux velocity": "confirmed",
    "3.3: translational diffusivity tensor D of a slender rod": "confirmed",
    "3.3: parallel translational diffusivity D_par (text before 3.3)": "confirmed",
    "3.3: perpendicular translational diffusivity D_perp (text before 3.3)": "confirmed",
    "3.3: rotational diffusivity d_r (text before 3.3)": "confirmed",
    "3.3: divergence form of translational diffusion (text after 3.3)": "confirmed",
    "B.6: coefficients of the dimensional Fokker-Planck equation": "erratum",
    "3.4: coefficients of the dimensionless Fokker-Planck equation": "confirmed",
    "3.5: Peclet number (and as mu_bar * ell_p / L)": "confirmed",
    "3.5: Pe of the two filament runs of Fig. 3.7 (text, sec. 3.2.4)": "confirmed",
    "sec. 3.1: first buckling threshold mu_bar_cr at the stagnation points": "confirmed",
    "sec. 3.1: second buckling threshold mu_bar_cr at the stagnation points": "confirmed",
    "sec. 3.1: third buckling threshold mu_bar_cr at the stagnation points": "confirmed",
}


def test_the_module_registers_exactly_these_formulas():
    assert_registers(FORMULAS, EXPECTED)


@pytest.mark.parametrize("fid", sorted(EXPECTED))
def test_status_and_implementation(fid):
    assert_pinned(fid, EXPECTED[fid])


def test_B6_erratum_rotational_diffusion_coefficient():
    # Independent number: resistive-force theory from B.1, a drag 4 pi mu / ln(1/eps) per
    # unit length normal to the rod; rotation at rate omega gives the torque
    # int s^2 (4 pi mu / ln(1/eps)) omega ds (mpmath quadrature), and d_r = kT / zeta_r.
    with mp.workdps(30):
        values = {"kT": mp.mpf(4) / 3, "mu": mp.mpf("0.7"), "L": mp.mpf("2.5"),
                  "epsilon": mp.mpf("0.01"), "gammadot": mp.mpf(3)}
        drag = 4 * mp.pi * values["mu"] / mp.log(1 / values["epsilon"])
        half = values["L"] / 2
        zeta_r = mp.quad(lambda s: s**2 * drag, [-half, half])
        d_r = values["kT"] / zeta_r
        subs = {getattr(ch3, k): sp.Float(mp.nstr(v, 30), 30) for k, v in values.items()}
        d_r = sp.Float(mp.nstr(d_r, 30), 30)
    derived = ch3.fokker_planck_dimensional()[4]          # coefficient of d^2 Psi / d theta^2
    printed = FORMULAS["B.6: coefficients of the dimensional Fokker-Planck equation"].printed()[4]
    # 1e-20: 30-digit evaluation of both sides
    assert float(abs(sp.N(derived.subs(subs), 30) + d_r) / d_r) < 1e-20
    # the printed pi mu^3 for pi mu L^3: larger by L^3 / mu^2 (here 31.9)
    ratio = sp.N(printed.subs(subs) / derived.subs(subs), 20)
    assert float(ratio) == pytest.approx(2.5**3 / 0.7**2, rel=1e-14)
    assert abs(float(ratio) - 1) > 0.5


def test_rotational_flux_gives_jeffery_orbit_of_a_slender_rod_in_shear():
    # u = (gammadot y, 0, 0) along the rod x0 + s p: int s u ds = gammadot p_y L^3/12 e_x,
    # and a rod of infinite aspect ratio rotates as theta' = -gammadot sin^2 theta
    # [Jeffery 1922; thesis sec. 2.5.1].
    gd = sp.Symbol("gammadot", positive=True)
    s, L, p = ch3.s, ch3.L, ch3.p
    moment = sp.integrate(s * gd * s * p[1], (s, -L / 2, L / 2))
    p_dot = ch3.rotational_flux().subs({ch3.W[0]: moment, ch3.W[1]: 0, ch3.W[2]: 0})
    theta = sp.Rational(7, 10)                            # a = tan(theta / 2)
    at = {ch3.a: sp.tan(theta / 2), gd: 2}
    e_theta = sp.Matrix([-sp.sin(theta), sp.cos(theta), 0])
    theta_dot = sp.N((p_dot.T * e_theta)[0].subs(at), 30)
    assert float(theta_dot) == pytest.approx(float(-2 * sp.sin(theta) ** 2), rel=1e-14)
    assert float(sp.N(p_dot[2].subs(at))) == 0.0           # stays in the plane of the flow


def test_translational_flux_of_a_linear_flow_is_the_centre_velocity():
    # u linear along the rod, u(x0 + s p) = u0 + s g: int u ds / L = u0
    u0, g = sp.Matrix(sp.symbols("u0_1:4")), sp.Matrix(sp.symbols("g1:4"))
    s, L = ch3.s, ch3.L
    moments = {ch3.U0[i]: sp.integrate(u0[i] + s * g[i], (s, -L / 2, L / 2)) for i in range(3)}
    assert sp.simplify(ch3.translational_flux().subs(moments) - u0) == sp.zeros(3, 1)


def test_a_wrong_printed_form_is_detected():
    # the tests can fail: D with (I + 2 pp) or d_r with 4 for 3 are not confirmed
    D = ch3.kT * sp.log(1 / ch3.epsilon) / (4 * sp.pi * ch3.mu * ch3.L)
    sample = [{"kT": 1, "mu": 1, "L": 2, "epsilon": "0.01", "a": "0.3"}]
    wrong = D * (ch3.I3 + 2 * ch3.pp)
    assert not registry.compare(ch3.diffusivity_tensor(), wrong, sample).equal
    wrong_dr = 4 * ch3.kT * sp.log(1 / ch3.epsilon) / (sp.pi * ch3.mu * ch3.L**3)
    assert not registry.compare(ch3.rotational_diffusivity(), wrong_dr, sample).equal


def test_thresholds_are_ascending_and_the_first_is_1478():
    # derived by the series shooting; 1477.98 to the printed 4 digits (thesis sec. 3.1)
    first, second, third = (float(v) for v in (ch3.first_threshold(), ch3.second_threshold(),
                                                ch3.third_threshold()))
    assert first < second < third
    assert round(first) == 1478
    assert round(second, -2) == 7000 and round(third, -3) == 17000
