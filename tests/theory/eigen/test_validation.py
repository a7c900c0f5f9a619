"""Validation and public results of theory.eigen (issue 10): regression tests."""

import math

import numpy as np
import pytest

from theory.eigen import (
    EigenProblem,
    Operator,
    RawSpectrum,
    RigidEigenvalue,
    buckling_modes,
    exact_rigid_modes,
    free_beam_wavenumber,
    free_beam_wavenumbers,
    raw_spectrum,
    rigid_mask,
    solve,
    stretched_modes,
    stretching_problem,
    threshold_growth_coefficient,
)
from theory.eigen.benchmark import ErrorRow, error_table


@pytest.mark.parametrize("s", [math.nan, math.inf, 0.6, -0.51, [0.0, 2.0], "0.1", 1 + 1j])
def test_mode_validates_the_points(s):
    # mode(0, nan) returned NaN; points outside [-1/2, 1/2] extrapolated the polynomial.
    res = buckling_modes(0.01, 1)
    with pytest.raises(ValueError, match=r"^s = "):
        res.mode(0, s)
    with pytest.raises(ValueError, match=r"^s = "):
        res.modes(s)


@pytest.mark.parametrize("n", [1, 2.5, True, "0", None])
def test_mode_validates_the_index(n):
    res = buckling_modes(0.01, 1)
    with pytest.raises(ValueError, match=r"mode index n = "):
        res.mode(n, 0.0)


def test_result_interval_bounds_are_valid_points():
    # The ends themselves are valid (closed interval): the free-end values of the mode.
    res = buckling_modes(0.01, 1)
    assert res.interval == (-0.5, 0.5)
    assert np.all(np.isfinite(res.mode(0, [-0.5, 0.5])))


@pytest.mark.parametrize("kwargs, name", [
    (dict(dense_max="x"), "dense_max"), (dict(dense_max=0), "dense_max"),
    (dict(sparse="yes"), "sparse"), (dict(warn=None), "warn"),
    (dict(resolution=10**7), "resolution"), (dict(max_resolution=2.5), "max_resolution"),
    (dict(rtol=1 + 0j), "rtol"), (dict(method=["galerkin"]), "method"),
    (dict(drift_tol=math.nan), "drift_tol")])
def test_solve_validates_every_option(kwargs, name):
    # dense_max='x' was accepted (and compared with an int later).
    with pytest.raises(ValueError, match=rf"^{name} = "):
        solve(stretching_problem(1.0), 2, **kwargs)


def test_solve_refuses_a_non_problem():
    with pytest.raises(TypeError, match=r"^problem = 'buckling' is not an EigenProblem"):
        solve("buckling", 2)


@pytest.mark.parametrize("step", [0.0, -1e-4, 1e-9, 0.5, math.nan, "1e-4"])
def test_threshold_growth_coefficient_validates_the_step(step):
    # relative_step = 0 divided 0 by 0 (NaN).
    with pytest.raises(ValueError, match=r"^relative_step = "):
        threshold_growth_coefficient(0.01, relative_step=step)


@pytest.mark.parametrize("kwargs, name", [
    (dict(interval=(1.0, 0.0)), "interval"), (dict(order="up"), "order"),
    (dict(norm_weight=0.0), "norm_weight"), (dict(degree=1.5), "degree"),
    (dict(scale=math.inf), "scale"), (dict(phase_at=2.0), "phase_at"),
    (dict(hermitian="yes"), "hermitian"), (dict(accept=3), "accept")])
def test_problem_validates_its_fields(kwargs, name):
    with pytest.raises(ValueError, match=rf"^{name} = "):
        EigenProblem(Operator(bending=1.0), Operator(mass=1.0), **kwargs)
    with pytest.raises(ValueError, match=r"^bending = 'x'"):
        Operator(bending="x")


def test_raw_spectrum_and_rigid_modes_are_named_tuples():
    # raw_spectrum returned a plain tuple (callers indexed it as coarse[3]); the fields have
    # names now, and unpacking still works.
    problem = stretching_problem(1.0)
    spec = raw_spectrum(problem, "galerkin", 16)
    assert isinstance(spec, RawSpectrum)
    lam, X, Y, disc = spec
    assert disc is spec.discrete and lam is spec.eigenvalues and X is spec.right
    # Reference: W = 1 (Lambda = 0) and W = xi (Lambda = 2 sigma_tilde) are exact rigid
    # modes [theory.eigen.stretching]; rounding of the 2 x 2 pencil, atol 1e-12.
    rigid = exact_rigid_modes(problem)
    assert all(isinstance(r, RigidEigenvalue) for r in rigid)
    np.testing.assert_allclose(sorted(r.eigenvalue.real for r in rigid), [0.0, 2.0],
                               rtol=0, atol=1e-12)
    mask = rigid_mask(problem, disc, lam, X)
    np.testing.assert_allclose(np.sort(lam[mask].real), [0.0, 2.0], rtol=0, atol=1e-9)


def test_error_table_rows_are_named_tuples():
    rows = error_table("galerkin", [16, 24], n_modes=2)
    assert all(isinstance(r, ErrorRow) for r in rows)
    assert [r.n for r in rows] == [16, 24] and rows[1].error < rows[0].error
    with pytest.raises(ValueError, match=r"^resolutions = "):
        error_table("galerkin", "ab")


def test_free_beam_wavenumber_computes_only_what_is_asked():
    # Reference: the array of the first n roots (checked against mpmath shooting in
    # test_free_beam.py); the single-index form is the same computation, rtol 0.
    n = np.array([1, 7, 40])
    np.testing.assert_array_equal(free_beam_wavenumber(n), free_beam_wavenumbers(40)[n - 1])
    assert free_beam_wavenumber(10**15) == pytest.approx((10**15 + 0.5) * math.pi, rel=1e-16)
    for bad in (0, 2.5, True, 10**16):
        with pytest.raises(ValueError, match=r"^n = "):
            free_beam_wavenumber(bad)


def test_stretched_modes_accept_the_closed_range():
    # sigma_tilde = SIGMA_MAX = 1e6 is valid (the range is closed, as in theory.extension).
    res = stretched_modes(1e6, 1)
    assert res.eigenvalues[0] > 0 and np.isfinite(res.eigenvalues[0])
    with pytest.raises(ValueError, match=r"^sigma_tilde = "):
        stretched_modes(1.0000001e6, 1)
