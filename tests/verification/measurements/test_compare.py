"""A predicted and a measured curve reduced to one pair (verification/measurements/compare.py)."""

import numpy as np

from verification.measurements.compare import worst_point


def test_worst_point_picks_the_largest_difference():
    # Hand-made curves: the differences are 0.1, -0.5, 0.2; the worst is the second sample.
    assert worst_point([1.0, 2.0, 3.0], [1.1, 1.5, 3.2]) == (2.0, 1.5)


def test_worst_point_broadcasts_a_profile_against_a_history():
    predicted = np.array([0.0, 1.0, 0.0])
    measured = np.array([[0.0, 1.0, 0.0], [0.0, 0.7, 0.1]])
    assert worst_point(predicted, measured) == (1.0, 0.7)
