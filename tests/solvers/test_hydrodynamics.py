"""Tests for solvers.filament.hydrodynamics: the local operator Lambda [thesis eq. 1.11]
and the regularized non-local operator K_delta [thesis eq. 2.18]."""

import math
import warnings
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad

from solvers.filament import hydrodynamics
from solvers.filament.grid import Grid
from solvers.filament.hydrodynamics import NonlocalOperator, apply_local, local_blocks

# A unit-speed helix (|x_s| = R^2 k^2 + p^2 = 1): curved and non-planar.
R, K_HELIX, P = 0.3, 2.0, 0.8
S_CHECK = (0.0, 0.25, 0.5, 1.0)  # nodes for every N = 2^m + 1, ends included


def helix(s):
    s = np.asarray(s, dtype=float)
    return np.stack([R * np.cos(K_HELIX * s), R * np.sin(K_HELIX * s), P * s], axis=-1)


def helix_s(s):
    s = np.asarray(s, dtype=float)
    return np.stack([-R * K_HELIX * np.sin(K_HELIX * s), R * K_HELIX * np.cos(K_HELIX * s),
                     P * np.ones_like(s)], axis=-1)


def force(s):
    s = np.asarray(s, dtype=float)
    return np.stack([np.cos(2 * s), s**2 - 0.3, 1.0 + 0.5 * s], axis=-1)


@cache
def quad_K(s, delta):
    """K_delta[f](s) of eq. 2.18 on the helix by adaptive quadrature (scipy.integrate.quad,
    breakpoint at s' = s where the kernel peaks, abs/rel tolerance 1e-13)."""
    t = helix_s(s)
    local = (np.eye(3) + np.outer(t, t)) @ force(s)

    def integrand(sp, a):
        r = helix(s) - helix(sp)
        r2 = r @ r
        rr = np.outer(t, t) if r2 == 0.0 else np.outer(r, r) / r2
        first = (np.eye(3) + rr) @ force(sp) / math.sqrt(r2 + delta**2)
        return first[a] - local[a] / math.sqrt((s - sp) ** 2 + delta**2)

    points = [s] if 0.0 < s < 1.0 else None
    return np.array([quad(integrand, 0.0, 1.0, args=(a,), points=points, epsabs=1e-13,
                          epsrel=1e-13, limit=400)[0] for a in range(3)])


def nonlocal_on_helix(N, delta):
    g = Grid(N)
    op = NonlocalOperator(g.s, g.weights, helix(g.s), helix_s(g.s), delta)
    return g, op.apply(force(g.s))


def errors_at_checkpoints(N, delta):
    g, Kf = nonlocal_on_helix(N, delta)
    return [np.max(np.abs(Kf[round(s * (N - 1))] - quad_K(s, delta))) for s in S_CHECK]


# -- non-local operator vs adaptive quadrature --------------------------------------------
def test_nonlocal_matches_quadrature_at_second_order():
    # Reference: quad of the eq. 2.18 integrand. epsilon = 0.05 (delta = 0.1) so that
    # h < delta from N = 17: the trapezoidal error of the smooth combined integrand is
    # O(h^2); fitted slope over N = 33..257 within 0.1 of 2 at each s, ends included.
    delta = 0.1
    ns = np.array([33, 65, 129, 257])
    errors = np.array([errors_at_checkpoints(N, delta) for N in ns])
    for column, s in enumerate(S_CHECK):
        observed = np.polyfit(np.log(1.0 / (ns - 1)), np.log(errors[:, column]), 1)[0]
        assert abs(observed - 2.0) < 0.1, (s, errors[:, column])


def test_nonlocal_quadrature_error_at_thesis_epsilon():
    # epsilon = 0.01 (delta = 0.02), N = 129 (h = 0.39 delta). The quadrature must not add
    # an error comparable to the regularization error the thesis accepts [thesis 2.3.1]:
    # eps^2 |log eps| = 4.6e-4 relative in the interior, eps = 1e-2 at the ends.
    eps = 0.01
    delta = 2 * eps
    errors = errors_at_checkpoints(129, delta)
    for s, err in zip(S_CHECK, errors, strict=True):
        scale = np.max(np.abs(quad_K(s, delta)))
        bound = eps if s in (0.0, 1.0) else eps**2 * abs(math.log(eps))
        assert err <= bound * scale, (s, err, scale)


# -- straight filaments ------------------------------------------------------------------
def straight(N, direction, delta):
    g = Grid(N)
    t = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    x = np.array([0.3, -1.0, 2.0]) + np.outer(g.s - 0.5, t)
    return g, t, NonlocalOperator(g.s, g.weights, x, np.broadcast_to(t, (N, 3)), delta)


def discrete_S(g, delta):
    """S_delta[g](s) = int (g(s') - g(s)) / sqrt((s - s')^2 + delta^2) ds' by the
    trapezoidal rule on the nodes, written out here from its definition."""
    kernel = g.weights[None, :] / np.sqrt((g.s[:, None] - g.s[None, :]) ** 2 + delta**2)
    return kernel - np.diag(kernel.sum(axis=1))


def test_straight_filament_uniform_force_gives_zero():
    # For a straight filament r_hat r_hat = t t and |r| = |s - s'|: the two terms of eq.
    # 2.18 cancel for a uniform force, K[f] = 0 exactly. Tolerance: rounding of sums of
    # O(N) terms of size <= h/delta: 1e-13.
    g, t, op = straight(33, [1.0, 2.0, -0.5], 0.02)
    f = np.broadcast_to([0.7, -1.3, 2.1], (33, 3))
    assert np.max(np.abs(op.apply(f))) <= 1e-13


def test_straight_filament_tangential_and_normal_forces(rng):
    # Straight filament: K[g t] = (I + t t) t S[g] = 2 S_delta[g] t and, for a normal n,
    # K[g n] = S_delta[g] n [thesis eq. 2.18 with r_hat = +-t]. First exactly (rounding,
    # 1e-12) against the trapezoidal S built from its definition, then against S_delta by
    # quad at N = 129, epsilon = 0.05. Trapezoidal error: Euler-Maclaurin leading term
    # h^2/12 |F'(1) - F'(0)| with |F'| <= max|g'| / delta = 5 / 0.1 at an end: twice that
    # bound, 2 h^2/12 * 50 = 5.1e-4 (the s = 0 node reaches about a third of it).
    N, delta = 129, 0.1
    g, t, op = straight(N, [0.0, 1.0, 1.0], delta)
    n = np.array([1.0, 0.0, 0.0])
    gs = np.sin(3.0 * g.s) + g.s**2
    S = discrete_S(g, delta) @ gs
    np.testing.assert_allclose(op.apply(gs[:, None] * t), 2.0 * S[:, None] * t, rtol=0,
                               atol=1e-12)
    np.testing.assert_allclose(op.apply(gs[:, None] * n), S[:, None] * n, rtol=0, atol=1e-12)

    def S_quad(s):
        def integrand(sp):
            return ((math.sin(3 * sp) + sp**2) - (math.sin(3 * s) + s**2)) / math.sqrt(
                (s - sp) ** 2 + delta**2)
        points = [s] if 0.0 < s < 1.0 else None
        return quad(integrand, 0.0, 1.0, points=points, epsabs=1e-13, epsrel=1e-13)[0]

    bound = 2.0 * g.h**2 / 12.0 * 5.0 / delta
    for j in (0, 32, 64, 100, 128):
        assert S[j] == pytest.approx(S_quad(g.s[j]), abs=bound)


def test_nonlocal_matrix_layout_is_component_major(rng):
    # The stored matrix acts on f.T.ravel() (component-major): apply() and matrix @ agree
    # with an explicit permutation (exact same products: rtol 1e-14).
    g = Grid(17)
    op = NonlocalOperator(g.s, g.weights, helix(g.s), helix_s(g.s), 0.1)
    f = rng.standard_normal((17, 3))
    np.testing.assert_allclose(op.apply(f), (op.matrix @ f.T.reshape(-1)).reshape(3, 17).T,
                               rtol=1e-14, atol=1e-14)
    # Symmetric blocks: K_ab(s_i, s_j) w_j-weighted kernel satisfies M[a i, b j] / w_j =
    # M[b j, a i] / w_i off the diagonal (the kernel (I + r r)/|r| is symmetric).
    M = op.matrix.reshape(3, 17, 3, 17) / g.weights[None, None, None, :]
    off = ~np.eye(17, dtype=bool)
    sym = np.transpose(M, (2, 3, 0, 1))
    np.testing.assert_allclose(M[:, off.nonzero()[0], :, off.nonzero()[1]],
                               sym[:, off.nonzero()[0], :, off.nonzero()[1]], rtol=1e-12)


# -- local operator ----------------------------------------------------------------------
def test_local_blocks_and_apply_local(rng):
    # Reference: (c+1) I + (c-3) t t^T written out with numpy.outer, per node; apply_local
    # must equal blocks @ f. Non-unit tangents and varying c: no identity is assumed.
    N = 11
    c = rng.uniform(3.0, 10.0, N)
    t = rng.standard_normal((N, 3))
    f = rng.standard_normal((N, 3))
    expected = np.array([(c[i] + 1) * np.eye(3) + (c[i] - 3) * np.outer(t[i], t[i])
                         for i in range(N)])
    blocks = local_blocks(c, t)
    np.testing.assert_allclose(blocks, expected, rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(apply_local(c, t, f), np.einsum("nij,nj->ni", expected, f),
                               rtol=1e-13, atol=1e-13)


def test_local_operator_eigenvalues():
    # For a unit tangent the mobility is 2(c-1) along t and c+1 across [thesis eq. 1.11].
    c = np.array([2 * math.log(100.0)])
    t = np.array([[0.6, 0.0, 0.8]])
    ev = np.linalg.eigvalsh(local_blocks(c, t)[0])
    np.testing.assert_allclose(ev, [c[0] + 1, c[0] + 1, 2 * (c[0] - 1)], rtol=1e-14)


@pytest.mark.parametrize("path", sorted(Path(hydrodynamics.__file__).parent.glob("*.py")),
                         ids=lambda p: p.name)
def test_solver_sources_have_no_invalid_escape_sequences(path):
    # Regression: hydrodynamics.py once had a non-raw docstring with '\m' (':math:`\mathcal
    # K...`'), a DeprecationWarning in Python 3.11 and a SyntaxWarning from 3.12. Compiling
    # with warnings as errors catches any such escape (raised as SyntaxError).
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        compile(path.read_text(), str(path), "exec")
