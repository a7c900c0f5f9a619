"""free_beam_wavenumbers against mpmath roots of cos k cosh k = 1 [thesis eq. A.28]."""

import mpmath
import numpy as np
import pytest

from theory.eigen import free_beam_wavenumbers


def _mp_root(n: int) -> float:
    with mpmath.workdps(30):
        f = lambda k: mpmath.cos(k) - mpmath.sech(k)  # noqa: E731
        return float(mpmath.findroot(f, (n + 0.5) * mpmath.pi))


def test_first_root_value():
    # k1 = 4.730040744862704... (mpmath findroot at 30 digits; classical free-beam value)
    assert free_beam_wavenumbers(1)[0] == pytest.approx(4.730040744862704, rel=1e-15)


@pytest.mark.parametrize("n", [1, 2, 3, 10, 100, 1000])
def test_against_mpmath(n):
    k = free_beam_wavenumbers(1000)
    # rtol 1e-15: double-precision rounding of k ~ 3e3 (the fixed point is exact to ulp)
    assert k[n - 1] == pytest.approx(_mp_root(n), rel=1e-15)


def test_vectorized_increasing_and_no_overflow():
    k = free_beam_wavenumbers(100000)
    assert k.shape == (100000,)
    assert np.all(np.diff(k) > 0)
    # asymptotics k_n -> (n + 1/2) pi exponentially fast
    assert k[-1] == pytest.approx((100000 + 0.5) * np.pi, rel=1e-15)


@pytest.mark.parametrize("bad", [0, -3, 2.5, True, float("nan")])
def test_validation(bad):
    with pytest.raises(ValueError, match="n ="):
        free_beam_wavenumbers(bad)
