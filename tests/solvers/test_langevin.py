"""Tests for solvers.langevin: Strang splitting with the exact cubic drift flow."""

import functools
import math

import numpy as np
import pytest
from scipy import integrate, stats

from solvers.langevin import drift_flow, histogram_density, simulate_cubic_langevin

# A thermally rounded case: m gamma = 1, omega = 0.5, sigma = 1 (kappa = m gamma/sqrt(omega
# sigma) = 1.41, between the two regimes).
M, GAMMA, OMEGA, SIGMA = 1.0, 1.0, 0.5, 1.0


def exact_density(a, m=M, gamma=GAMMA, omega=OMEGA, sigma=SIGMA):
    """Stationary density of |a|, exp[(m gamma a^2 - omega a^4)/sigma]/N on [0, inf), with N by
    scipy quadrature (independent of theory/)."""
    def f(x):
        return np.exp((m * gamma * x * x - omega * x**4) / sigma)

    n, _ = integrate.quad(f, 0, np.inf, epsabs=0, epsrel=1e-13)
    return f(np.asarray(a, dtype=float)) / n


@functools.cache
def exact_moment(k):
    """<|a|^k> of the stationary density, scipy quadrature (rtol 1e-13)."""
    val, _ = integrate.quad(lambda x: x**k * exact_density(x), 0, np.inf, epsabs=0,
                            epsrel=1e-13)
    return val


def chain_second_moment(dt, n=801, half_width=4.5):
    """<a^2> of the invariant measure of the discrete scheme itself, without sampling.

    The scheme is a_n = Phi_{h/2}(w_n), w_{n+1} = Phi_h(w_n) + sqrt(sigma h) xi; the invariant
    density of w solves rho(x) = int rho(u) g(x - Phi_h(u)) du (g Gaussian), discretized by
    the trapezoidal rule on [-4.5, 4.5] (the density there is e^{-80}; spectral accuracy
    for this smooth, decaying integrand) and solved as an eigenvector problem.
    """
    x = np.linspace(-half_width, half_width, n)
    wq = np.full(n, x[1] - x[0])
    wq[[0, -1]] *= 0.5
    var = SIGMA * dt
    mapped = drift_flow(x, dt, M, GAMMA, OMEGA)
    kernel = np.exp(-((x[:, None] - mapped[None, :]) ** 2) / (2 * var)) / math.sqrt(
        2 * math.pi * var)
    op = kernel * wq[None, :]                          # rho_new = op @ rho
    vals, vecs = np.linalg.eig(op)
    rho = np.real(vecs[:, np.argmax(np.real(vals))])
    rho /= np.sum(wq * rho)
    return float(np.sum(wq * rho * drift_flow(x, 0.5 * dt, M, GAMMA, OMEGA) ** 2))


def test_same_seed_same_numbers():
    kw = dict(dt=0.1, n_walkers=100, n_steps=50, burn_in=10, sample_every=5, a0=0.3)
    r1 = simulate_cubic_langevin(M, GAMMA, OMEGA, SIGMA, seed=7, **kw)
    r2 = simulate_cubic_langevin(M, GAMMA, OMEGA, SIGMA, seed=7, **kw)
    r3 = simulate_cubic_langevin(M, GAMMA, OMEGA, SIGMA, rng=np.random.default_rng(7), **kw)
    r4 = simulate_cubic_langevin(M, GAMMA, OMEGA, SIGMA, seed=8, **kw)
    np.testing.assert_array_equal(r1.samples, r2.samples)
    np.testing.assert_array_equal(r1.final, r3.final)
    assert not np.array_equal(r1.samples, r4.samples)
    assert r1.samples.shape == (8, 100)
    np.testing.assert_allclose(r1.sample_times, 0.1 * np.arange(15, 51, 5), rtol=1e-15)
    assert (r1.dt, r1.n_walkers, r1.n_steps, r1.burn_in, r1.sample_every, r1.seed) == (
        0.1, 100, 50, 10, 5, 7)


def test_drift_flow_matches_ode_solution():
    # Reference: scipy solve_ivp (DOP853, rtol 1e-13, atol 1e-24) of da/dt = m gamma a -
    # 2 omega a^3; rtol 1e-9 covers the integrator's error (it grows with e^{m gamma t}).
    a0 = np.array([-3.0, -0.2, 0.0, 1e-8, 0.5, 2.0, 40.0])
    for m in (-2.0, 0.0, 1e-9, 1.5):
        for t in (1e-3, 0.3, 2.0):
            got = drift_flow(a0, t, m, 3.5, 5.0)
            for a, g in zip(a0, got, strict=True):
                sol = integrate.solve_ivp(lambda _, y, m=m: m * 3.5 * y - 10.0 * y**3,
                                          (0, t), [a], method="DOP853", rtol=1e-13,
                                          atol=1e-24)
                assert g == pytest.approx(sol.y[0, -1], rel=1e-9, abs=1e-14)
    # huge amplitudes and huge times: no overflow, the fixed point sqrt(m gamma/(2 omega))
    assert drift_flow(1e300, 1e3, 1.0, 3.5, 5.0) == pytest.approx(math.sqrt(0.35), rel=1e-14)
    assert drift_flow(-1e300, 1e3, -1.0, 3.5, 5.0) == 0.0


def test_histogram_matches_stationary_density():
    # Reference: exp[(m gamma a^2 - omega a^4)/sigma]/N (scipy quadrature). Chi-square of the
    # histogram against the expected bin probabilities; 1e5 samples spaced 2 time units
    # (>> correlation time ~ 0.5), dt = 0.05 (scheme bias ~ 1e-3 relative, far below the
    # ~1 % counting error per bin). Bound: the chi2 99.9 % quantile for 30 bins.
    res = simulate_cubic_langevin(M, GAMMA, OMEGA, SIGMA, dt=0.05, n_walkers=25_000,
                                  n_steps=100 + 4 * 40, burn_in=100, sample_every=40, seed=3)
    samples = res.samples.ravel()
    edges = np.linspace(0.0, 2.4, 31)
    centers, density, stderr, _ = histogram_density(samples, bins=edges)
    probs = np.array([integrate.quad(exact_density, lo, hi, epsrel=1e-12)[0]
                      for lo, hi in zip(edges[:-1], edges[1:], strict=True)])
    expected = probs * samples.size
    observed = density * np.diff(edges) * samples.size
    chi2 = np.sum((observed - expected) ** 2 / expected)
    assert chi2 < stats.chi2.ppf(0.999, len(probs))
    # the counts-based standard errors are of the right size (z-scores of order 1)
    filled = observed > 0
    z = (density - probs / np.diff(edges))[filled] / stderr[filled]
    assert np.sqrt(np.mean(z**2)) < 1.5
    assert centers[0] == pytest.approx(0.04, rel=1e-12)


def test_weak_order_two_for_stationary_second_moment():
    # Reference: exact <a^2> (scipy quadrature) vs <a^2> of the scheme's own invariant
    # measure (transfer operator above, no sampling noise). Fitted log-log slope of the
    # error over dt = 0.05 ... 0.0125 must be 2 within 0.1 (STYLE.md item 9). (Larger dt is
    # pre-asymptotic: successive error ratios 2.5, 3.4, 3.8, 3.9, 4.0 from dt = 0.4 down.)
    dts = np.array([0.05, 0.025, 0.0125])
    err = np.array([abs(chain_second_moment(dt) - exact_moment(2)) for dt in dts])
    slope = np.polyfit(np.log(dts), np.log(err), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.1)
    assert err[-1] < 1e-3


def test_simulation_reproduces_scheme_invariant_measure():
    # Reference: the transfer-operator <a^2> of the scheme at dt = 0.8 (biased by -3.2e-2
    # from the exact 0.8935), which the Monte Carlo run must hit within 4 standard errors
    # (walkers independent): this ties the integration loop to the analysed scheme.
    dt = 0.8
    res = simulate_cubic_langevin(M, GAMMA, OMEGA, SIGMA, dt=dt, n_walkers=20_000,
                                  n_steps=10 + 60, burn_in=10, sample_every=1, seed=11)
    per_walker = (res.samples**2).mean(axis=0)
    mean, se = per_walker.mean(), per_walker.std(ddof=1) / math.sqrt(per_walker.size)
    predicted = chain_second_moment(dt)
    assert abs(mean - predicted) < 4 * se
    assert abs(predicted - exact_moment(2)) > 20 * se      # the bias is resolved
    assert abs(res.mean_abs - exact_moment(1)) < 0.05       # coarse but sane


@pytest.mark.slow
def test_weak_error_by_monte_carlo():
    # Reference: exact <a^2> and the scheme's invariant-measure <a^2> (transfer operator).
    # Monte Carlo at dt = 0.4, 0.2 (2e5 walkers, stderr ~3e-4 against biases 2e-2, 8e-3)
    # hits the predicted value within 4 stderr, and the error ratio is the predicted 2.51
    # (pre-asymptotic; it tends to 4 = 2^2 as dt -> 0, see the noise-free order test).
    errs = []
    for dt in (0.4, 0.2):
        res = simulate_cubic_langevin(M, GAMMA, OMEGA, SIGMA, dt=dt, n_walkers=200_000,
                                      n_steps=int(30 / dt), burn_in=int(5 / dt), seed=5)
        per_walker = (res.samples**2).mean(axis=0)
        se = per_walker.std(ddof=1) / math.sqrt(per_walker.size)
        assert abs(per_walker.mean() - chain_second_moment(dt)) < 4 * se
        errs.append(abs(per_walker.mean() - exact_moment(2)))
    assert errs[0] / errs[1] == pytest.approx(2.51, abs=0.3)


def test_deterministic_limit_reaches_pitchfork():
    # Reference: the fixed point sqrt(gamma m / (2 omega)) of the drift; sigma = 1e-12 gives
    # fluctuations ~ sqrt(sigma / (4 m gamma)) ~ 3e-7, hence rtol 1e-5.
    m, gamma, omega = 1.0, 3.5, 5.0
    res = simulate_cubic_langevin(m, gamma, omega, 1e-12, dt=0.05, n_walkers=200,
                                  n_steps=400, burn_in=300, sample_every=10, a0=0.01, seed=1)
    np.testing.assert_allclose(res.samples, math.sqrt(gamma * m / (2 * omega)), rtol=1e-5)
    # burn-in series: starts near a0, ends at the branch
    assert res.mean_abs_series[0] < 0.02
    assert res.mean_abs_series[-1] == pytest.approx(math.sqrt(0.35), rel=1e-5)


def test_stable_at_large_omega_dt():
    # omega dt = 1e7 and a0 = 1e100: an explicit Euler step would overflow at once; the exact
    # drift flow keeps |a| <= A/sqrt(C) + noise. Reference for the stationary size: the density
    # ~ exp(-omega a^4/sigma) is concentrated at |a| ~ (sigma/omega)^{1/4} = 0.03.
    res = simulate_cubic_langevin(1.0, 1.0, 1e6, 1.0, dt=10.0, n_walkers=1000, n_steps=20,
                                  a0=1e100, seed=2)
    assert np.all(np.isfinite(res.samples)) and np.all(np.isfinite(res.final))
    assert np.max(res.samples) < 20.0     # noise sqrt(sigma dt) ~ 3 per step, then contracted
    res = simulate_cubic_langevin(-1e4, 1.0, 1e6, 1.0, dt=1.0, n_walkers=100, n_steps=5,
                                  a0=-1e300, seed=2)
    assert np.all(np.isfinite(res.samples))


@pytest.mark.parametrize("kwargs,name", [
    (dict(dt=0.0), "dt"),
    (dict(dt=np.nan), "dt"),
    (dict(n_walkers=0), "n_walkers"),
    (dict(n_steps=2.5), "n_steps"),
    (dict(burn_in=10), "burn_in"),
    (dict(sample_every=0), "sample_every"),
    (dict(a0=np.inf), "a0"),
    (dict(seed=-1), "seed"),
])
def test_validation_of_resolution(kwargs, name):
    base = dict(dt=0.1, n_walkers=10, n_steps=10, burn_in=0, sample_every=1, seed=0)
    base.update(kwargs)
    with pytest.raises(ValueError, match=rf"^{name} = "):
        simulate_cubic_langevin(M, GAMMA, OMEGA, SIGMA, **base)


@pytest.mark.parametrize("args,name", [((np.inf, 1, 1, 1), "m"), ((1, 0, 1, 1), "gamma"),
                                       ((1, 1, -1, 1), "omega"), ((1, 1, 1, 0), "sigma")])
def test_validation_of_parameters(args, name):
    with pytest.raises(ValueError, match=rf"^{name} = "):
        simulate_cubic_langevin(*args, dt=0.1, n_walkers=10, n_steps=10, seed=0)
    with pytest.raises(ValueError, match="seed and rng"):
        simulate_cubic_langevin(1, 1, 1, 1, dt=0.1, n_walkers=2, n_steps=2, seed=0,
                                rng=np.random.default_rng(0))


def test_histogram_density_standard_errors():
    # Reference: hand count. 4 samples, 2 bins of width 0.5: counts (3, 1).
    centers, dens, se, edges = histogram_density([0.1, 0.2, 0.3, 0.9], bins=2, range=(0, 1))
    np.testing.assert_allclose(centers, [0.25, 0.75], rtol=1e-15)
    np.testing.assert_allclose(dens, [1.5, 0.5], rtol=1e-15)
    np.testing.assert_allclose(se, np.sqrt([3 * 0.25, 1 * 0.75]) / 2.0, rtol=1e-15)
    with pytest.raises(ValueError, match="^samples = "):
        histogram_density([np.nan])
