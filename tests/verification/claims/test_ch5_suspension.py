"""The chapter 5 claims (verification/claims/ch5_suspension.py): their tolerances bite and
follow the spectral indicator."""

from theory import suspension as sus
from verification.claims import ch5_suspension as ch5
from verification.constants import EPSILON


def test_the_printed_5_65_would_fail_the_brownian_k2_part():
    """The k*^2 part passes with the corrected omega_1 and would fail with the printed 3/8."""
    part = ch5.brownian_k2_part(30)
    assert abs(part.measured / part.predicted - 1) <= part.tolerance
    eta = float(sus.anisotropy_parameter(ch5.BROWNIAN_K2_PE, ch5.BROWNIAN_BETA, EPSILON))
    printed = part.predicted + ch5.printed_5_65_excess(eta)
    assert abs(part.measured / printed - 1) > 100 * part.tolerance


def test_the_tolerances_scale_with_the_spectral_indicator():
    """A coarse truncation has a larger indicator, hence a wider (stated) tolerance, and
    the tolerance still bounds the measured error."""
    coarse = ch5.base_state_claim({"M": 12})
    fine = ch5.base_state_claim({"M": 30})
    for c, f in zip(coarse, fine, strict=True):
        assert c.suffix == f.suffix
        assert abs(f.measured / f.predicted - 1) <= f.tolerance
    wide = [c.tolerance > f.tolerance for c, f in zip(coarse, fine, strict=True)]
    assert sum(wide) >= 3
