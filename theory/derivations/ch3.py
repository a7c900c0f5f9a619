r"""Chapter 3 with appendix B: a rigid Brownian rod in a cellular flow [thesis eq. 3.2-3.5,
B.1-B.6].

The starting point is the leading-order (in :math:`c = \ln(1/\epsilon^2)`) slender-body
equation of a straight rod :math:`\boldsymbol x_0 + s\boldsymbol p`,
:math:`s \in [-L/2, L/2]` [thesis eq. 1.10-1.11 -> B.1],

.. math:: \dot{\boldsymbol x}_0 + s\dot{\boldsymbol p}
          - \boldsymbol u(\boldsymbol x_0 + s\boldsymbol p)
          = \frac{\ln\epsilon}{4\pi\mu}(\boldsymbol I + \boldsymbol{pp})\cdot\boldsymbol f(s),

with :math:`\boldsymbol f` the hydrodynamic force per unit length on the rod (an external
force :math:`\boldsymbol F` on a freely moving rod is balanced: :math:`\int\boldsymbol f\,ds
= -\boldsymbol F`). Derived here:

* B.1 from the local operator of eq. 1.11 at leading order in :math:`c`;
* B.2-B.5: the zeroth and first moments of B.1 with zero total force and torque give the
  flux velocities :math:`\dot{\boldsymbol x}_0` and :math:`\dot{\boldsymbol p}`;
* 3.3: the mobilities of a rod translating or rotating in a quiescent fluid (moments of
  B.1) times :math:`k_BT` (Stokes-Einstein) give :math:`D_\parallel, D_\perp`, the tensor
  :math:`\boldsymbol D` and :math:`d_r`; and :math:`\nabla\cdot(\boldsymbol D\cdot\nabla\Psi)
  = \boldsymbol D:\nabla\nabla\Psi`;
* B.6, 3.4, 3.5: the scalings (length :math:`L`, time :math:`8\pi\mu L^3/k_BT`, velocity
  :math:`L\dot\gamma`) applied by the chain rule to each term of the Fokker-Planck
  equation 3.2 give the coefficients of B.6, those of 3.4 and the Peclet number;
* section 3.1: the buckling thresholds :math:`\bar\mu_{cr} \approx 1478, 7000, 17000`
  (eigenproblem 2.46 at :math:`\epsilon = 0.01`, by an exact power series and its free-end
  determinant).

The orientation :math:`\boldsymbol p = ((1 - a^2), 2a, 0)/(1 + a^2)`, :math:`a =
\tan(\theta/2)`, is a rational unit vector in the plane of the flow (no loss of generality:
the relations are rotation covariant), with :math:`\dot{\boldsymbol p} = \dot a\,
\boldsymbol e_a + \dot b\,\boldsymbol e_b` along the two unit normals; rational
expressions keep sympy fast.
Symbols: ``kT`` is :math:`k_BT`, ``gammadot`` the flow rate :math:`\dot\gamma`, ``kappa``
the bending rigidity, ``ell_p`` the persistence length. B.6 prints :math:`\pi\mu^3` for
:math:`\pi\mu L^3` in the rotational-diffusion coefficient. There is no implementation of
chapter 3 in :mod:`theory` apart from the thresholds (:mod:`theory.eigen.buckling`).
"""

from __future__ import annotations

from functools import cache

import mpmath as mp
import sympy as sp
from sympy.core.function import AppliedUndef

from theory.eigen import buckling_thresholds

from .registry import formula

__all__: list[str] = []

# physical symbols
kT = sp.Symbol("kT", positive=True)               # k_B T
mu = sp.Symbol("mu", positive=True)               # viscosity
L = sp.Symbol("L", positive=True)                 # rod length
epsilon = sp.Symbol("epsilon", positive=True)     # aspect ratio a/L
gammadot = sp.Symbol("gammadot", positive=True)   # flow rate (velocity scale L gammadot)
kappa = sp.Symbol("kappa", positive=True)         # bending rigidity
Pe = sp.Symbol("Pe", positive=True)
c = sp.Symbol("c", positive=True)                 # ln(1/epsilon^2), eq. 1.11
s = sp.Symbol("s", real=True)                     # arc length from the centre, [-L/2, L/2]

# The orientation: a rational unit vector in the (x, y) plane, a = tan(theta/2) with theta
# the thesis's angle. This loses no generality: every relation derived here is rotation
# covariant and every unit vector is a rotation of one in the plane. Its rate of change
# has both normal components (in the plane and out of it); the flow and force densities
# are three-dimensional.
a = sp.Symbol("a", real=True)
a_dot, b_dot = sp.symbols("adot bdot", real=True)
p = sp.Matrix([(1 - a**2) / (1 + a**2), 2 * a / (1 + a**2), 0])
e_a = sp.Matrix([-2 * a / (1 + a**2), (1 - a**2) / (1 + a**2), 0])   # unit, normal to p
e_b = sp.Matrix([0, 0, 1])                                           # unit, normal to p
p_dot = a_dot * e_a + b_dot * e_b                                    # p . p_dot = 0
I3 = sp.eye(3)
pp = p * p.T

# the rod's translation rate, and the flow and force densities along it (unknown functions)
x0_dot = sp.Matrix(sp.symbols("xdot1:4", real=True))
u = sp.Matrix([sp.Function(f"u{i}")(s) for i in (1, 2, 3)])   # u(x0 + s p)
f = sp.Matrix([sp.Function(f"f{i}")(s) for i in (1, 2, 3)])   # hydrodynamic force density
ROD = (s, -L / 2, L / 2)

# Their moments over the rod, int_{-L/2}^{L/2} (.) ds, named (symbols keep sympy fast):
U0 = sp.Matrix(sp.symbols("int_u1:4", real=True))       # int u ds
W = sp.Matrix(sp.symbols("int_su1:4", real=True))       # int s u ds
F0 = sp.Matrix(sp.symbols("int_f1:4", real=True))       # int f ds
M = sp.Matrix(sp.symbols("int_sf1:4", real=True))       # int s f ds
MOMENTS = {**dict(zip(u, U0, strict=True)), **dict(zip(s * u, W, strict=True)),
           **dict(zip(f, F0, strict=True)), **dict(zip(s * f, M, strict=True))}


def _rod_integral(e):
    r""":math:`\int_{-L/2}^{L/2} e\,ds` by linearity: known functions of :math:`s` are
    integrated, the moments of the unknown flow and force densities are named
    (:data:`MOMENTS`)."""
    total = sp.Integer(0)
    for term in sp.Add.make_args(sp.expand(e)):
        const, rest = term.as_independent(s, as_Add=False)
        total += const * (MOMENTS[rest] if rest.atoms(AppliedUndef) else sp.integrate(rest, ROD))
    return total


def _cancel(m):
    return m.applyfunc(sp.cancel)


def _cross(v, w):
    return v.cross(w)


# ----------------------------------------------------------------------------------------
# appendix B: the flux velocities
# ----------------------------------------------------------------------------------------
@formula("B.1", "leading-order slender-body equation of a straight rod",
         printed=lambda: sp.log(epsilon) / (4 * sp.pi * mu) * (I3 + pp) * f)
def slender_body_rod():
    r"""[thesis eq. B.1] From :math:`8\pi\mu(\boldsymbol x_t - \boldsymbol u_0) =
    -\boldsymbol\Lambda[\boldsymbol f] - \boldsymbol K[\boldsymbol f]` [eq. 1.10] with
    :math:`\boldsymbol\Lambda = [(c + 1)\boldsymbol I + (c - 3)\boldsymbol{pp}]\cdot
    \boldsymbol f` [eq. 1.11]: keep the :math:`O(c)` term (:math:`\boldsymbol K` is
    :math:`O(1)`) and insert :math:`c = \ln(1/\epsilon^2)`; returns
    :math:`\dot{\boldsymbol x} - \boldsymbol u`."""
    local = ((c + 1) * I3 + (c - 3) * pp) * f
    leading = local.applyfunc(lambda e: sp.expand(e).coeff(c, 1) * c)
    return (-leading / (8 * sp.pi * mu)).subs(c, -2 * sp.log(epsilon))


def _moment(n: int):
    r""":math:`\int s^n(\text{B.1})\,ds` as ``lhs - rhs`` (:math:`\boldsymbol p` is
    constant along the rod)."""
    residual = x0_dot + s * p_dot - u - slender_body_rod()
    return residual.applyfunc(lambda e: _rod_integral(s**n * e))


@formula("B.2", "translational flux velocity", printed=lambda: U0 / L)
def translational_flux():
    r"""[thesis eq. B.2] The zeroth moment of B.1 with zero total hydrodynamic force,
    :math:`\int\boldsymbol f\,ds = 0`, solved for :math:`\dot{\boldsymbol x}_0`
    (``int_u`` is :math:`\int\boldsymbol u\,ds`)."""
    force_free = _moment(0).subs(dict.fromkeys(F0, 0))
    return x0_dot.subs(sp.solve(list(force_free), list(x0_dot), dict=True)[0])


@formula("B.3", "first moment of the slender-body equation",
         printed=lambda: p_dot * L**3 / 12 - W
         - sp.log(epsilon) / (4 * sp.pi * mu) * (I3 + pp) * M)
def first_moment():
    r"""[thesis eq. B.3] :math:`\int s\,(\text{B.1})\,ds` (``lhs - rhs``): the
    :math:`\dot{\boldsymbol x}_0` term drops since :math:`\int s\,ds = 0`."""
    return _moment(1)


@formula("B.4", "first moment projected normal to p",
         printed=lambda: p_dot * L**3 / 12 - ((I3 - pp) * W - sp.log(epsilon) / (4 * sp.pi * mu)
                                              * _cross(p, _cross(p, M))))
def projected_first_moment():
    r"""[thesis eq. B.4] :math:`(\boldsymbol I - \boldsymbol{pp})\cdot(\text{B.3})`, where
    :math:`(\boldsymbol I - \boldsymbol{pp})\cdot\dot{\boldsymbol p} = \dot{\boldsymbol p}`
    since :math:`\dot{\boldsymbol p}\cdot\boldsymbol p = 0` (``lhs - rhs``)."""
    return _cancel((I3 - pp) * first_moment())


@formula("B.5", "rotational flux velocity", printed=lambda: 12 / L**3 * (I3 - pp) * W)
def rotational_flux():
    r"""[thesis eq. B.5] B.4 for a torque-free rod: :math:`\int s\,\boldsymbol p\times
    \boldsymbol f\,ds = \boldsymbol p\times\boldsymbol M = 0` means
    :math:`\boldsymbol M = m\boldsymbol p`, which removes the last term; solved for the
    two rates :math:`\dot a, \dot b` (the components of :math:`\dot{\boldsymbol p}` along
    the two unit normals)."""
    m = sp.Symbol("m", real=True)
    torque_free = projected_first_moment().subs(dict(zip(M, m * p, strict=True)))
    equations = [sp.cancel(torque_free.dot(e)) for e in (e_a, e_b)]
    rates = sp.solve(equations, [a_dot, b_dot], dict=True)[0]
    return _cancel(p_dot.subs(rates))


# ----------------------------------------------------------------------------------------
# chapter 3: the diffusivities (mobility of the rod times k_B T)
# ----------------------------------------------------------------------------------------
QUIESCENT = {**dict.fromkeys(U0, 0), **dict.fromkeys(W, 0)}


@cache
def _translational_mobility():
    r"""Zeroth moment of B.1 in a quiescent fluid without rotation and with an external
    force :math:`\boldsymbol F = -\int\boldsymbol f\,ds`, solved for
    :math:`\dot{\boldsymbol x}_0 = \boldsymbol M_t\cdot\boldsymbol F`."""
    F = sp.Matrix(sp.symbols("F1:4", real=True))
    balance = _moment(0).subs({**QUIESCENT, a_dot: 0, b_dot: 0, **dict(zip(F0, -F, strict=True))})
    x0 = x0_dot.subs(sp.solve(list(balance), list(x0_dot), dict=True)[0])
    return x0.jacobian(F)


@formula("3.3", "translational diffusivity tensor D of a slender rod",
         printed=lambda: kT * sp.log(1 / epsilon) / (4 * sp.pi * mu * L) * (I3 + pp))
def diffusivity_tensor():
    r"""[thesis eq. 3.3] Stokes-Einstein :math:`\boldsymbol D = k_BT\,\boldsymbol M_t` with
    the translational mobility of the rod from B.1."""
    return _cancel(kT * _translational_mobility())


@formula("3.3", "parallel translational diffusivity D_par (text before 3.3)",
         printed=lambda: kT * sp.log(1 / epsilon) / (2 * sp.pi * mu * L))
def diffusivity_parallel():
    r"""[thesis text before eq. 3.3] :math:`D_\parallel = \boldsymbol p\cdot\boldsymbol D
    \cdot\boldsymbol p` with :math:`\boldsymbol D = k_BT\boldsymbol M_t`."""
    return sp.simplify((p.T * kT * _translational_mobility() * p)[0])


@formula("3.3", "perpendicular translational diffusivity D_perp (text before 3.3)",
         printed=lambda: kT * sp.log(1 / epsilon) / (4 * sp.pi * mu * L))
def diffusivity_perpendicular():
    r"""[thesis text before eq. 3.3] :math:`D_\perp = \boldsymbol e\cdot\boldsymbol D\cdot
    \boldsymbol e` for a unit :math:`\boldsymbol e \perp \boldsymbol p`."""
    return sp.simplify((e_a.T * kT * _translational_mobility() * e_a)[0])


@formula("3.3", "rotational diffusivity d_r (text before 3.3)",
         printed=lambda: 3 * kT * sp.log(1 / epsilon) / (sp.pi * mu * L**3))
def rotational_diffusivity():
    r"""[thesis text before eq. 3.3] Rigid rotation in a quiescent fluid: the first moment
    B.3 gives :math:`\boldsymbol M = \int s\boldsymbol f\,ds`, the external torque
    :math:`\boldsymbol T = -\boldsymbol p\times\boldsymbol M` balances the hydrodynamic
    one, and :math:`\boldsymbol T = \zeta_r\boldsymbol\omega` with
    :math:`\boldsymbol\omega = \boldsymbol p\times\dot{\boldsymbol p}`; :math:`d_r =
    k_BT/\zeta_r`."""
    rotation = first_moment().subs(QUIESCENT)           # B.3, u = 0: linear in M
    M_rot = M.subs(sp.solve(list(rotation), list(M), dict=True)[0])
    torque = -_cross(p, M_rot)
    omega = _cross(p, p_dot)
    zeta = sp.simplify(torque.dot(omega) / omega.dot(omega))
    if _cancel(torque - zeta * omega) != sp.zeros(3, 1):
        raise ArithmeticError("the torque is not parallel to the angular velocity")
    return sp.simplify(kT / zeta)


@formula("3.3", "divergence form of translational diffusion (text after 3.3)",
         printed=lambda: _double_dot(diffusivity_tensor(), _psi3()))
def diffusion_term():
    r"""[thesis text after eq. 3.3] :math:`\nabla_x\cdot(\boldsymbol D\cdot\nabla_x\Psi)`
    for the constant, symmetric :math:`\boldsymbol D` of 3.3 (printed:
    :math:`\boldsymbol D:\nabla_x\nabla_x\Psi`)."""
    D, (psi, xs) = diffusivity_tensor(), _psi3()
    flux = D * sp.Matrix([psi.diff(x) for x in xs])
    return sum(flux[i].diff(xs[i]) for i in range(3))


def _psi3():
    xs = sp.symbols("x y z", real=True)
    return sp.Function("Psi")(*xs), xs


def _double_dot(D, psi_xs):
    psi, xs = psi_xs
    return sum(D[i, j] * psi.diff(xs[i], xs[j]) for i in range(3) for j in range(3))


# ----------------------------------------------------------------------------------------
# the Fokker-Planck equation (3.2) in dimensionless form: B.6, 3.4, 3.5
# ----------------------------------------------------------------------------------------
TIME_SCALE = 8 * sp.pi * mu * L**3 / kT                  # appendix B: time scale
VELOCITY_SCALE = L * gammadot                            # background velocities


@cache
def _fokker_planck_coefficients():
    r"""The factor multiplying each dimensionless term of eq. 3.2 after the scalings, by the
    chain rule on plane waves (generic test functions for these linear terms), in the
    order :math:`\partial_t\Psi`, :math:`\nabla\cdot(\dot{\boldsymbol x}\Psi)`,
    :math:`\partial_\theta(\dot\theta\Psi)`, :math:`(\boldsymbol I + \boldsymbol{pp}):
    \nabla\nabla\Psi`, :math:`\partial_\theta^2\Psi`, with the signs of eq. 3.2; and the
    prefactor of the dimensionless rotational flux (B.5 at :math:`L = 1`)."""
    # the flux velocities B.2 and B.5 are prefactor * (moment of u); with u = L gammadot
    # U(S/L) and S = L sigma the moments scale as below, the dimensionless fluxes being the
    # same formulas at L = 1 applied to U
    trans_prefactor = sp.cancel(translational_flux()[0] / U0[0])                  # 1/L
    rot_prefactor = sp.cancel(rotational_flux()[0] / ((I3 - pp) * W)[0])          # 12/L^3
    sigma, U = sp.Symbol("sigma", real=True), sp.Function("U")
    along = (sigma, -sp.Rational(1, 2), sp.Rational(1, 2))

    def moment_scale(weight):
        dimensional = sp.Integral(weight(s) * VELOCITY_SCALE * U(s / L), ROD)
        scaled = dimensional.transform(s, (L * sigma, sigma))
        return sp.simplify(scaled / sp.Integral(weight(sigma) * U(sigma), along))
    x_scale = trans_prefactor * moment_scale(lambda v: 1) / trans_prefactor.subs(L, 1)
    theta_scale = rot_prefactor * moment_scale(lambda v: v) / rot_prefactor.subs(L, 1)

    # Each term is linear in Psi and in the fluxes, so plane waves in (x, y, theta, t) are
    # generic test functions: the factor comes out independent of the wave numbers.
    x, y, t = sp.symbols("x y t", real=True)             # dimensionless
    theta = sp.Symbol("theta", real=True)                # the angle of p in the plane
    Xd, Yd, Td = sp.symbols("X Y T", real=True)           # dimensional
    back = {Xd: L * x, Yd: L * y, Td: TIME_SCALE * t}
    to_dim = {x: Xd / L, y: Yd / L, t: Td / TIME_SCALE}
    q1, q2, m1, m2, n, ell, rate = sp.symbols("q1 q2 m1 m2 n ell rate", real=True)
    A1, A2, B = sp.symbols("A1 A2 B")
    psi = sp.exp(sp.I * (q1 * x + q2 * y + n * theta) + rate * t)
    wave = sp.exp(sp.I * (m1 * x + m2 * y + ell * theta))
    V = [A1 * wave, A2 * wave]                            # dimensionless fluxes
    Omega = B * wave
    psi_d, Omega_d = (e.subs(to_dim, simultaneous=True) for e in (psi, Omega))
    V_d = [v.subs(to_dim, simultaneous=True) for v in V]

    D = diffusivity_tensor()[:2, :2]                     # in the plane of the flow
    block_D = (I3 + pp)[:2, :2]
    d_r = rotational_diffusivity()
    Xs, xs = (Xd, Yd), (x, y)
    terms = [   # (dimensional term of eq. 3.2, its dimensionless counterpart)
        (psi_d.diff(Td), psi.diff(t)),
        (sum((x_scale * V_d[i] * psi_d).diff(Xs[i]) for i in range(2)),
         sum((V[i] * psi).diff(xs[i]) for i in range(2))),
        ((theta_scale * Omega_d * psi_d).diff(theta), (Omega * psi).diff(theta)),
        (-sum(D[i, j] * psi_d.diff(Xs[i], Xs[j]) for i in range(2) for j in range(2)),
         sum(block_D[i, j] * psi.diff(xs[i], xs[j]) for i in range(2) for j in range(2))),
        (-d_r * psi_d.diff(theta, 2), psi.diff(theta, 2)),
    ]
    factors = tuple(sp.cancel(sp.powsimp(dim.subs(back, simultaneous=True) / nondim))
                    for dim, nondim in terms)
    return factors, rot_prefactor.subs(L, 1)


@formula("B.6", "coefficients of the dimensional Fokker-Planck equation",
         printed=lambda: (kT / (8 * sp.pi * mu * L**3), gammadot, gammadot,
                          -kT * sp.log(1 / epsilon) / (4 * sp.pi * mu * L**3),
                          -3 * kT * sp.log(1 / epsilon) / (sp.pi * mu**3)),
         samples=[{"kT": "4/3", "mu": "0.7", "L": "2.5", "epsilon": "0.01", "gammadot": "3"},
                  {"kT": "1", "mu": "1", "L": "1.5", "epsilon": "0.05", "gammadot": "1"}],
         note="pi mu^3 for pi mu L^3 in the rotational-diffusion coefficient (d_r of sec. 3.2.4)")
def fokker_planck_dimensional():
    r"""[thesis eq. B.6] Eq. 3.2 with :math:`\boldsymbol D` and :math:`d_r` of 3.3, the fluxes
    of B.2 and B.5 and the scalings :math:`L`, :math:`8\pi\mu L^3/k_BT`, :math:`L\dot\gamma`:
    the coefficients of :math:`\partial_t\Psi`, :math:`\nabla\cdot(\dot{\boldsymbol x}\Psi)`,
    :math:`\partial_\theta(\dot\theta\Psi)`, :math:`(\boldsymbol I + \boldsymbol{pp}):
    \nabla\nabla\Psi`, :math:`\partial_\theta^2\Psi` (dimensionless fluxes and derivatives)."""
    return _fokker_planck_coefficients()[0]


@formula("3.4", "coefficients of the dimensionless Fokker-Planck equation",
         printed=lambda: (1, Pe, 12 * Pe, sp.log(epsilon**2), 12 * sp.log(epsilon**2)))
def fokker_planck_dimensionless():
    r"""[thesis eq. 3.4] B.6 divided by the coefficient of :math:`\partial_t\Psi`, with the
    Peclet number of 3.5: the coefficients of :math:`\partial_t\Psi`,
    :math:`\nabla\cdot(\Psi\int\boldsymbol u\,ds)`,
    :math:`\partial_\theta(\Psi\hat{\boldsymbol e}_\theta\cdot(\boldsymbol I - \boldsymbol{pp})
    \cdot\int s\boldsymbol u\,ds)`, :math:`\nabla^2\Psi + \boldsymbol{pp}:\nabla\nabla\Psi`
    and :math:`\partial_\theta^2\Psi`."""
    (time, trans, rot, diff, rot_diff), twelve = _fokker_planck_coefficients()
    raw = (time, trans, twelve * rot, diff, rot_diff)
    gammadot_of_pe = sp.solve(sp.Eq(Pe, peclet_number()[0]), gammadot)[0]
    return tuple(sp.simplify((e / time).subs(gammadot, gammadot_of_pe)) for e in raw)


@formula("3.5", "Peclet number (and as mu_bar * ell_p / L)",
         printed=lambda: (8 * sp.pi * mu * gammadot * L**3 / kT,
                          8 * sp.pi * mu * gammadot * L**3 / kT))
def peclet_number():
    r"""[thesis eq. 3.5] The ratio of the advective to the unsteady coefficient of B.6,
    and :math:`\bar\mu\,\ell_p/L` with :math:`\bar\mu = 8\pi\mu\dot\gamma L^2/(\kappa/L^2)`
    [eq. 2.8] and :math:`\ell_p = \kappa/k_BT` [eq. 1.28]."""
    time, trans = _fokker_planck_coefficients()[0][:2]
    mu_bar = 8 * sp.pi * mu * gammadot * L**2 / (kappa / L**2)
    ell_p = kappa / kT
    return sp.simplify(trans / time), sp.simplify(mu_bar * ell_p / L)


@formula("3.5", "Pe of the two filament runs of Fig. 3.7 (text, sec. 3.2.4)",
         printed=lambda: (sp.Integer(10)**6, sp.Integer(10)**6))
def peclet_fig_3_7():
    r"""[thesis sec. 3.2.4] :math:`Pe = \bar\mu\,\ell_p/L` (eq. 3.5) at
    :math:`(\bar\mu, \ell_p/L) = (1000, 1000)` ("Pe = 10^6") and :math:`(10000, 100)`
    ("the product of which is the same")."""
    runs = ((1000, 1000), (10000, 100))                   # (mu_bar, ell_p / L), fig. 3.7
    return tuple(sp.Integer(mu_bar) * lp_over_L for mu_bar, lp_over_L in runs)


# ----------------------------------------------------------------------------------------
# section 3.1: the buckling thresholds quoted for the stagnation points
# ----------------------------------------------------------------------------------------
EPSILON_CH3 = sp.Rational(1, 100)       # "the aspect ratio is again set to epsilon = 0.01"
_DIGITS = 40


def _series_coefficients(r, lam1, mu_bar, start, n_terms):
    r"""Taylor coefficients about :math:`s = 0` of a solution of
    :math:`\lambda_1\phi'''' = \bar\mu\mathcal L[\phi]` [eq. 2.46] from ``start``
    (:math:`a_0, a_1, a_2, a_3`), by the recurrence :func:`_recurrence` derives."""
    a = [mp.mpf(v) for v in start] + [mp.mpf(0)] * n_terms
    step = _recurrence()
    for n in range(n_terms):
        a[n + 4] = step(n, a[n], a[n + 2], r, lam1, mu_bar)
    return a


@cache
def _recurrence():
    r"""The recurrence of the Taylor coefficients: the coefficient of :math:`s^n` in
    :math:`\lambda_1\phi'''' - \bar\mu\mathcal L[\phi]` for :math:`\phi = \sum a_m s^m`,
    :math:`\mathcal L[h] = h + \frac r2 (s^2 - \frac14) h_{ss} + s h_s`,
    :math:`r = \lambda_1/(\lambda_1 + \lambda_2)` [eq. 2.45-2.46], set to zero and solved
    for :math:`a_{n+4}` by sympy (only :math:`a_n, a_{n+2}` enter); returned as an mpmath
    function of ``(n, a_n, a_n2, r, lambda_1, mu_bar)``."""
    n = sp.Symbol("n", integer=True, nonnegative=True)
    r, lam1, mu_bar, s_ = sp.symbols("r lambda_1 mu_bar s_")
    a_n, a_n2, a_n4 = sp.symbols("a_n a_n2 a_n4")

    def operator_L(h):
        return h + r / 2 * (s_**2 - sp.Rational(1, 4)) * h.diff(s_, 2) + s_ * h.diff(s_)
    # each monomial's contribution to the coefficient of s^n
    coeff = {m: sp.powsimp(sp.expand(operator_L(s_**m) / s_**n)) for m in (n, n + 2)}
    L_n = (coeff[n].coeff(s_, 0) * a_n + coeff[n + 2].coeff(s_, 0) * a_n2)
    bending = lam1 * sp.ff(n + 4, 4) * a_n4                    # lambda_1 (s^{n+4})'''' / s^n
    solved = sp.solve(sp.Eq(bending, mu_bar * L_n), a_n4)[0]
    return sp.lambdify((n, a_n, a_n2, r, lam1, mu_bar), solved, "mpmath")


def _free_end_determinant(mu_bar, parity, r, lam1, n_terms=120):
    """det of (phi'', phi''') at s = 1/2 over the two solutions of one parity (the
    series has converged to 40 digits by 80 terms for mu_bar <= 3e4: measured)."""
    half = mp.mpf(1) / 2
    starts = ((1, 0, 0, 0), (0, 0, 1, 0)) if parity == "even" else ((0, 1, 0, 0), (0, 0, 0, 1))
    rows = []
    for start in starts:
        a = _series_coefficients(r, lam1, mu_bar, start, n_terms)
        d2 = mp.fsum(m * (m - 1) * a[m] * half ** (m - 2) for m in range(2, len(a)))
        d3 = mp.fsum(m * (m - 1) * (m - 2) * a[m] * half ** (m - 3) for m in range(3, len(a)))
        rows.append((d2, d3))
    return rows[0][0] * rows[1][1] - rows[0][1] * rows[1][0]


@cache
def _thresholds(count=3, mu_max=30000, n_scan=60):
    r"""The lowest ``count`` positive :math:`\bar\mu` with a nontrivial free-end solution of
    eq. 2.46 at :math:`\epsilon = 0.01`: sign changes of the even and odd determinants on a
    scan, refined by a bracketing root finder (Anderson-Bjoerck); the rigid modes
    :math:`1, s` sit at :math:`\bar\mu = 0` and are not counted."""
    with mp.workdps(_DIGITS):
        c_ = -2 * mp.log(mp.mpf(EPSILON_CH3.p) / EPSILON_CH3.q)    # ln(1/eps^2)
        lam1, lam2 = c_ + 1, c_ - 3
        r = lam1 / (lam1 + lam2)
        roots = []
        grid = [mp.mpf(mu_max) * (i + 1) / n_scan for i in range(n_scan)]
        for parity in ("even", "odd"):
            values = [_free_end_determinant(m, parity, r, lam1) for m in grid]
            for lo, hi, v_lo, v_hi in zip(grid, grid[1:], values, values[1:], strict=False):
                if v_lo * v_hi < 0:
                    roots.append(mp.findroot(
                        lambda m, parity=parity: _free_end_determinant(m, parity, r, lam1),
                        (lo, hi), solver="anderson"))
        roots.sort()
        return tuple(sp.Float(str(v), _DIGITS - 5) for v in roots[:count])


@cache
def _implemented_thresholds(epsilon: float):
    return tuple(buckling_thresholds(epsilon, 3))


def _threshold_formula(n: int, printed: str, which: str):
    return formula("sec. 3.1", f"{which} buckling threshold mu_bar_cr at the stagnation points",
                   printed=lambda: printed, samples=[{"epsilon": str(EPSILON_CH3)}],
                   implementation=lambda p: _implemented_thresholds(p["epsilon"])[n])


@_threshold_formula(0, "1478", "first")
def first_threshold():
    r"""[thesis sec. 3.1, "~ 1478"; eq. 2.46] The lowest threshold (C-shaped, even mode)."""
    return _thresholds()[0]


# the thesis writes "~ 7000, 17000, ...": two significant figures
@_threshold_formula(1, "7.0E+3", "second")
def second_threshold():
    r"""[thesis sec. 3.1, "~ 7000"; eq. 2.46] The second threshold (S-shaped, odd mode)."""
    return _thresholds()[1]


@_threshold_formula(2, "1.7E+4", "third")
def third_threshold():
    r"""[thesis sec. 3.1, "~ 17000"; eq. 2.46] The third threshold (W-shaped, even mode)."""
    return _thresholds()[2]
