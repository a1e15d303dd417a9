"""Timing laws: boundary values, closed-form peaks, derivatives vs finite differences."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.tasks.timing import TIMING_LAWS, cycloidal, quintic, timing_law, trapezoidal

LAWS = {
    "cycloidal": cycloidal,
    "quintic": quintic,
    "trapezoidal": trapezoidal,
    "trapezoidal_0.1": lambda tau, T: trapezoidal(tau, T, 0.1),
    "triangular": lambda tau, T: trapezoidal(tau, T, 0.5),
}
SMOOTH = ("cycloidal", "quintic")          # s̈ = 0 at both ends
durations = st.floats(min_value=1e-2, max_value=1e2, allow_nan=False)


def test_registry_names():
    assert set(TIMING_LAWS) == {"cycloidal", "trapezoidal", "quintic"}


@pytest.mark.parametrize("name", LAWS)
@given(T=durations)
@settings(max_examples=30, deadline=None)
def test_boundary_values(name, T):
    s, sd, sdd = LAWS[name](np.array([0.0, T]), T)
    np.testing.assert_allclose(s, [0.0, 1.0], atol=1e-14)
    np.testing.assert_allclose(sd, [0.0, 0.0], atol=1e-14 / T)
    if name in SMOOTH:
        np.testing.assert_allclose(sdd, [0.0, 0.0], atol=1e-12 / T**2)


@pytest.mark.parametrize("name", LAWS)
def test_at_rest_outside_the_motion(name):
    s, sd, sdd = LAWS[name](np.array([-1.0, -1e-9, 2.0 + 1e-9, 5.0]), 2.0)
    np.testing.assert_array_equal(s, [0.0, 0.0, 1.0, 1.0])
    np.testing.assert_array_equal(sd, 0.0)
    np.testing.assert_array_equal(sdd, 0.0)


def _peaks(name: str, T: float) -> tuple[float, float]:
    """Closed-form max ṡ and max |s̈| derived by hand (not from the implementation)."""
    if name == "cycloidal":
        return 2.0 / T, 2.0 * math.pi / T**2
    if name == "quintic":
        return 15.0 / (8.0 * T), 10.0 / (math.sqrt(3.0) * T**2)
    f = {"trapezoidal": 0.25, "trapezoidal_0.1": 0.1, "triangular": 0.5}[name]
    return 1.0 / ((1.0 - f) * T), 1.0 / (f * (1.0 - f) * T**2)


@pytest.mark.parametrize("name", LAWS)
@given(T=durations)
@settings(max_examples=20, deadline=None)
def test_peaks_match_closed_form(name, T):
    tau = np.linspace(0.0, T, 200_001)
    _, sd, sdd = LAWS[name](tau, T)
    v_peak, a_peak = _peaks(name, T)
    assert np.max(sd) == pytest.approx(v_peak, rel=1e-8)
    assert np.max(np.abs(sdd)) == pytest.approx(a_peak, rel=1e-8)


def test_peak_locations():
    T = 1.7
    _, sd, sdd = cycloidal(np.array([T / 2, T / 4]), T)
    assert sd[0] == pytest.approx(2 / T) and sdd[1] == pytest.approx(2 * math.pi / T**2)
    x = (3 - math.sqrt(3)) / 6
    _, sd, sdd = quintic(np.array([T / 2, x * T]), T)
    assert sd[0] == pytest.approx(15 / (8 * T))
    assert sdd[1] == pytest.approx(10 / (math.sqrt(3) * T**2))


@pytest.mark.parametrize("name", LAWS)
@given(T=durations, x=st.floats(min_value=0.02, max_value=0.98))
@settings(max_examples=40, deadline=None)
def test_derivatives_vs_finite_differences(name, T, x):
    law = LAWS[name]
    h = 1e-5 * T
    if name.startswith("tri") or name.startswith("trap"):   # s̈ jumps at the phase switches
        f = {"trapezoidal": 0.25, "trapezoidal_0.1": 0.1, "triangular": 0.5}[name]
        if min(abs(x - f), abs(x - (1 - f))) < 1e-3:
            x += 2e-3
    tau = x * T
    s, sd, sdd = law(np.array([tau - h, tau, tau + h]), T)
    assert (s[2] - s[0]) / (2 * h) == pytest.approx(sd[1], rel=1e-6, abs=1e-8 / T)
    assert (sd[2] - sd[0]) / (2 * h) == pytest.approx(sdd[1], rel=1e-6, abs=1e-7 / T**2)
    assert (s[2] - 2 * s[1] + s[0]) / h**2 == pytest.approx(sdd[1], rel=1e-3, abs=1e-3 / T**2)


@pytest.mark.parametrize("name", LAWS)
def test_monotone_and_velocity_integrates_to_one(name):
    T = 0.354
    tau = np.linspace(0.0, T, 100_001)
    s, sd, sdd = LAWS[name](tau, T)
    assert np.all(np.diff(s) >= -1e-15) and s.min() >= 0 and s.max() <= 1 + 1e-15
    assert np.trapezoid(sd, tau) == pytest.approx(1.0, rel=1e-8)
    # s̈ of the trapezoidal law jumps, so the trapezoid rule errs by up to ~peak·step per jump
    assert np.trapezoid(sdd, tau) == pytest.approx(0.0, abs=2 * _peaks(name, T)[1] * tau[1])


def test_symmetry_about_mid_time():
    T = 2.0
    tau = np.linspace(0.0, T, 101)
    for law in LAWS.values():
        s, sd, sdd = law(tau, T)
        s_r, sd_r, _ = law(T - tau, T)
        np.testing.assert_allclose(s + s_r, 1.0, atol=1e-14)
        np.testing.assert_allclose(sd, sd_r, atol=1e-12)


def test_timing_law_lookup():
    assert timing_law("cycloidal") is cycloidal
    trap = timing_law("trapezoidal", 0.1)
    tau = np.array([0.05, 0.2])
    np.testing.assert_array_equal(trap(tau, 1.0)[2], trapezoidal(tau, 1.0, 0.1)[2])
    assert trap(tau, 1.0)[2][1] == 0.0 and trapezoidal(tau, 1.0)[2][1] != 0.0


@pytest.mark.parametrize("name", ["linear", "Cycloidal", ""])
def test_unknown_timing_law(name):
    with pytest.raises(ConfigError, match="cycloidal, trapezoidal, quintic"):
        timing_law(name)


@pytest.mark.parametrize("frac", [0.0, -0.1, 0.51, float("nan")])
def test_bad_accel_fraction(frac):
    with pytest.raises(ConfigError, match="accel_fraction"):
        timing_law("trapezoidal", frac)
