"""Shared test configuration: strict floating point, a seeded rng, the slow marker."""

import numpy as np
import pytest

# Any overflow, division by zero or invalid operation in the library is a bug: make it loud.
np.seterr(all="raise", under="ignore")


@pytest.fixture
def rng():
    """A seeded generator: the same numbers on every run."""
    return np.random.default_rng(20150601)
