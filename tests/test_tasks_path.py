"""Straight paths and SO(3) geodesic interpolation: finite differences and invariants."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flexarm.pipeline.tasks.path import interval_count, rotation_exp, rotation_log, straight_path
from flexarm.pipeline.tasks.timing import cycloidal, quintic, trapezoidal


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrix of a unit quaternion (w, x, y, z), written out by hand (independent of
    the SciPy conversion the code uses)."""
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def unskew(S: np.ndarray) -> np.ndarray:
    return np.array([S[2, 1] - S[1, 2], S[0, 2] - S[2, 0], S[1, 0] - S[0, 1]]) / 2


def angle_between(Ra: np.ndarray, Rb: np.ndarray) -> float:
    c = (np.trace(Ra.T @ Rb) - 1) / 2
    return float(np.arccos(np.clip(c, -1, 1)))


quaternions = st.lists(st.floats(-1, 1), min_size=4, max_size=4).map(np.array).filter(
    lambda q: np.linalg.norm(q) > 0.2)


def test_interval_count_tolerates_rounding():
    assert interval_count(0.354, 0.0354) == 10
    assert interval_count(1.0, 0.3) == 4
    assert interval_count(0.5, 0.5) == 1


def test_samples_layout_and_shared_junctions():
    pts = np.array([[0, 0, 0], [1, 0, 0], [1, 2, 0]], float)
    path = straight_path(pts, np.array([1.0, 0.5]), 0.1, cycloidal)
    assert len(path.t) == 10 + 5 + 1
    np.testing.assert_array_equal(path.knots, [0, 10, 15])
    np.testing.assert_allclose(path.t[path.knots], [0, 1.0, 1.5])
    np.testing.assert_array_equal(path.position[path.knots], pts)
    assert np.all(np.diff(path.t) > 0) and np.max(np.diff(path.t)) <= 0.1 + 1e-15
    np.testing.assert_allclose(path.velocity[path.knots], 0, atol=1e-15)
    assert path.rotation is None and path.velocity.shape == (16, 3)


@pytest.mark.parametrize("law", [cycloidal, quintic, trapezoidal])
def test_linear_velocity_and_acceleration_vs_finite_differences(law):
    pts = np.array([[0.3, -0.2, 0.5], [1.0, 0.4, 0.1], [0.2, 0.2, 0.2]])
    h = 1e-4
    path = straight_path(pts, np.array([0.8, 1.2]), h, law)
    # interior samples away from the junctions (jerk jumps there) and from s̈ jumps (trapezoidal)
    jump = np.any(np.abs(np.diff(path.acceleration, axis=0)) > 0.1, axis=1)
    smooth = np.ones(len(path.t), bool)
    smooth[[0, -1]] = False
    smooth[1:] &= ~jump
    smooth[:-1] &= ~jump
    for k in path.knots[1:-1]:
        smooth[k - 1: k + 2] = False
    assert smooth.sum() > 0.99 * len(path.t)
    inner = smooth[1:-1]
    fd_v = (path.position[2:] - path.position[:-2]) / (2 * h)
    np.testing.assert_allclose(fd_v[inner], path.velocity[1:-1][inner], atol=1e-6)
    fd_a = (path.velocity[2:] - path.velocity[:-2]) / (2 * h)
    np.testing.assert_allclose(fd_a[inner], path.acceleration[1:-1][inner], atol=1e-5)
    # the motion stays on the segment
    seg1 = path.position[: path.knots[1] + 1] - pts[0]
    d = pts[1] - pts[0]
    np.testing.assert_allclose(np.cross(seg1, d), 0, atol=1e-14)


@given(q0=quaternions, q1=quaternions)
@settings(max_examples=25, deadline=None)
def test_so3_angular_velocity_vs_finite_differences(q0, q1):
    R0, R1 = quat_to_matrix(q0), quat_to_matrix(q1)
    h = 1e-4
    path = straight_path(np.zeros((2, 3)), np.array([0.7]), h, quintic, np.array([R0, R1]))
    R = path.rotation
    np.testing.assert_allclose(R[0], R0, atol=1e-14)
    np.testing.assert_allclose(R[-1], R1, atol=1e-14)
    np.testing.assert_allclose(np.einsum("kji,kjl->kil", R, R), np.broadcast_to(np.eye(3), R.shape),
                               atol=1e-12)
    # ω from dR/dt · Rᵀ = [ω]× (world axes)
    for k in range(1, len(R) - 1, 500):
        Rdot = (R[k + 1] - R[k - 1]) / (2 * h)
        np.testing.assert_allclose(unskew(Rdot @ R[k].T), path.velocity[k, 3:], atol=1e-6)
        wdot = (path.velocity[k + 1, 3:] - path.velocity[k - 1, 3:]) / (2 * h)
        np.testing.assert_allclose(wdot, path.acceleration[k, 3:], atol=1e-5)


@given(q0=quaternions, q1=quaternions)
@settings(max_examples=25, deadline=None)
def test_so3_interpolation_is_the_geodesic(q0, q1):
    """The angle travelled from R0 grows like s and the remaining angle like 1 − s."""
    R0, R1 = quat_to_matrix(q0), quat_to_matrix(q1)
    total = angle_between(R0, R1)
    if total > np.pi - 1e-3:        # half-turn: two geodesics, both fine
        return
    path = straight_path(np.zeros((2, 3)), np.array([1.0]), 0.05, cycloidal, np.array([R0, R1]))
    s, _, _ = cycloidal(path.t, 1.0)
    for k in range(len(s)):
        assert angle_between(R0, path.rotation[k]) == pytest.approx(s[k] * total, abs=1e-7)
        assert angle_between(path.rotation[k], R1) == pytest.approx((1 - s[k]) * total, abs=1e-7)


def test_constant_rotation_has_zero_angular_rates():
    R = quat_to_matrix(np.array([0.3, -0.5, 0.2, 0.7]))
    path = straight_path(np.array([[0, 0, 0], [1, 1, 1.0]]), np.array([1.0]), 0.1, cycloidal,
                         np.array([R, R]))
    assert path.velocity.shape == (11, 6)
    np.testing.assert_allclose(path.velocity[:, 3:], 0, atol=1e-14)
    np.testing.assert_allclose(path.rotation, np.broadcast_to(R, (11, 3, 3)), atol=1e-14)


def test_rotation_log_exp_round_trip():
    R = quat_to_matrix(np.array([0.1, 0.9, -0.3, 0.2]))
    phi = rotation_log(R)
    np.testing.assert_allclose(rotation_exp(phi), R, atol=1e-14)
    assert np.linalg.norm(phi) == pytest.approx(angle_between(np.eye(3), R))
