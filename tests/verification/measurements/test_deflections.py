"""Deflections of a filament shape (verification/measurements/deflections.py).

Reference numbers come from closed forms stated inline (straight lines plus a known
deflection; trigonometric integrals the trapezoidal rule integrates exactly).
"""

import numpy as np
import pytest

from verification.measurements.deflections import (
    HALVES,
    body_frame,
    body_frame_deflection,
    half_coefficient,
    normal_deflection,
)


def test_normal_deflection_of_an_even_bend_about_a_tilted_line():
    # x = r + (s - 1/2) t + d(s) n with d even about s = 1/2: the centred difference at the
    # midpoint node (odd N) gives the tangent t exactly, so n.d(s) = d(s) to rounding.
    N = 33
    s = np.linspace(0.0, 1.0, N)
    angle = 0.7
    t = np.array([np.cos(angle), np.sin(angle), 0.0])
    n = np.array([-np.sin(angle), np.cos(angle), 0.0])
    d = 0.1 * (s - 0.5) ** 2 + 0.03 * (s - 0.5) ** 4
    x = np.array([0.3, -1.2, 0.0]) + np.outer(s - 0.5, t) + np.outer(d, n)
    np.testing.assert_allclose(normal_deflection(x), d, atol=1e-15, rtol=0)


def test_body_frame_of_a_straight_line():
    # A straight segment: its centre, axis and normal are recovered to rounding.
    s = np.linspace(0.0, 1.0, 17)
    angle = -0.4
    t = np.array([np.cos(angle), np.sin(angle), 0.0])
    r = np.array([2.0, 1.0, 0.0])
    centre, axis, normal = body_frame(r + np.outer(s - 0.5, t))
    np.testing.assert_allclose(centre, r, atol=1e-15, rtol=0)
    np.testing.assert_allclose(axis, t, atol=1e-15, rtol=0)
    np.testing.assert_allclose(normal, [-t[1], t[0], 0.0], atol=1e-15, rtol=0)


def test_body_frame_deflection_removes_rigid_modes_exactly():
    # A straight line, translated and rotated, plus a deformation d(s): the result is d minus
    # its trapezoidal least-squares fit a + b (s - 1/2), i.e. zero mean and zero first moment.
    N = 65
    s = np.linspace(0.0, 1.0, N)
    d = 1e-4 * np.cos(2 * np.pi * s) + 3e-5 * np.sin(np.pi * s)
    angle = 0.3
    tangent, normal = np.array([np.cos(angle), np.sin(angle), 0]), \
        np.array([-np.sin(angle), np.cos(angle), 0])
    x = np.array([1.0, -2.0, 0.0]) + np.outer(s - 0.5, tangent) + np.outer(d, normal)
    u = body_frame_deflection(x)
    w = np.full(N, 1 / (N - 1))
    w[[0, -1]] /= 2
    assert abs(w @ u) < 1e-15 and abs(w @ ((s - 0.5) * u)) < 1e-15
    A = np.vstack([w, w * (s - 0.5)]) @ np.vstack([np.ones(N), s - 0.5]).T
    a, b = np.linalg.solve(A, np.vstack([w, w * (s - 0.5)]) @ d)
    # The axis tilts by O(b) = O(1e-5): the normal projection changes d by O(b^2) ~ 1e-10.
    np.testing.assert_allclose(u, d - a - b * (s - 0.5), atol=1e-9, rtol=0)


def test_half_coefficient_of_a_single_cosine():
    # 2 int_half cos(4 pi k s) e^{-4 pi i k s} ds = 1/2 for integer k (eq. 4.56); the
    # trapezoidal rule integrates these trigonometric polynomials exactly.
    N = 129
    s = np.linspace(0.0, 1.0, N)
    for k in (1, 2, 3):
        for half in HALVES:
            c = half_coefficient(np.cos(4 * np.pi * k * s), k, half)
            assert c == pytest.approx(0.5, abs=1e-13)


def test_half_coefficient_refuses_an_unknown_half():
    with pytest.raises(ValueError, match="half"):
        half_coefficient(np.zeros(9), 1.0, "middle")
