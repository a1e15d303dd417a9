"""Compiled DH kinematics (pipeline.robot.dh_numba) and the SO(3) residual (pipeline.ik.so3),
checked against Pinocchio, SciPy's rotation vectors and finite differences."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.robot.dh_numba import dh_arrays, dh_frames, dh_tool_pose_jacobian, frames_point_jacobian
from flexarm.pipeline.ik.so3 import so3_left_jacobian_inv, so3_log, task_residual

from .conftest import BUILTIN_ROBOTS, random_q

TOOL = np.array([[0, -1, 0, 0.01], [1, 0, 0, -0.02], [0, 0, 1, 0.05], [0, 0, 0, 1.0]])


@pytest.mark.parametrize("name", BUILTIN_ROBOTS)
def test_dh_numba_matches_pinocchio(robots, name):
    robot = dataclasses.replace(robots[name], tool=TOOL)
    data = kinematics.make_data(robot)
    modified, table, prismatic, base = dh_arrays(robot)
    rng = np.random.default_rng(1)
    for _ in range(10):
        q = random_q(robot, rng)
        T, J = dh_tool_pose_jacobian(modified, table, prismatic, base, robot.tool, q)
        np.testing.assert_allclose(T, kinematics.tool_pose(robot, data, q), atol=1e-12)
        np.testing.assert_allclose(J, kinematics.tool_jacobian(robot, data, q), atol=1e-12)
        frames = dh_frames(modified, table, prismatic, base, q)
        np.testing.assert_allclose(frames, kinematics.link_frames(robot, data, q), atol=1e-12)
        point = rng.normal(size=3) * 0.1
        for link in range(robot.n + 1):
            p, Jp = frames_point_jacobian(frames, modified, prismatic, link, point, 3)
            np.testing.assert_allclose(p, kinematics.point_position(robot, data, q, link, point),
                                       atol=1e-12)
            np.testing.assert_allclose(Jp, kinematics.point_jacobian(robot, data, q, link,
                                                                     point)[:3], atol=1e-12)


@pytest.mark.parametrize("name", BUILTIN_ROBOTS)
def test_dh_jacobian_finite_differences(robots, name):
    robot = dataclasses.replace(robots[name], tool=TOOL)
    modified, table, prismatic, base = dh_arrays(robot)
    q = random_q(robot, np.random.default_rng(2))
    T, J = dh_tool_pose_jacobian(modified, table, prismatic, base, robot.tool, q)
    h = 1e-6
    for j in range(robot.n):
        dq = np.zeros(robot.n)
        dq[j] = h
        Tp, _ = dh_tool_pose_jacobian(modified, table, prismatic, base, robot.tool, q + dq)
        Tm, _ = dh_tool_pose_jacobian(modified, table, prismatic, base, robot.tool, q - dq)
        np.testing.assert_allclose((Tp[:3, 3] - Tm[:3, 3]) / (2 * h), J[:3, j], atol=1e-8)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ T[:3, :3].T  # [ω]×
        np.testing.assert_allclose([W[2, 1], W[0, 2], W[1, 0]], J[3:, j], atol=1e-8)


rotvecs = st.tuples(*[st.floats(-1, 1)] * 3).map(np.array).filter(lambda v: np.linalg.norm(v) > 1e-3)


@settings(max_examples=200, deadline=None)
@given(rotvecs, st.floats(0.0, np.pi))
def test_so3_log_matches_scipy(axis, angle):
    phi = axis / np.linalg.norm(axis) * angle
    R = Rotation.from_rotvec(phi).as_matrix()
    got = so3_log(np.ascontiguousarray(R))
    np.testing.assert_allclose(Rotation.from_rotvec(got).as_matrix(), R, atol=1e-9)
    assert np.linalg.norm(got) <= np.pi + 1e-12
    if angle < np.pi - 1e-3:
        np.testing.assert_allclose(got, phi, atol=1e-9)


def test_so3_log_special_cases():
    np.testing.assert_allclose(so3_log(np.eye(3)), 0.0, atol=1e-15)
    for phi in ([np.pi, 0, 0], [0, -np.pi, 0], np.array([1, 1, 1]) / np.sqrt(3) * (np.pi - 1e-7)):
        R = Rotation.from_rotvec(phi).as_matrix()
        got = so3_log(np.ascontiguousarray(R))
        np.testing.assert_allclose(Rotation.from_rotvec(got).as_matrix(), R, atol=1e-9)


@settings(max_examples=100, deadline=None)
@given(rotvecs, st.floats(0.0, 3.0), rotvecs)
def test_left_jacobian_inverse_finite_differences(axis, angle, omega):
    phi = axis / np.linalg.norm(axis) * angle
    R = Rotation.from_rotvec(phi).as_matrix()
    h = 1e-7
    Rp = Rotation.from_rotvec(h * omega).as_matrix() @ R
    Rm = Rotation.from_rotvec(-h * omega).as_matrix() @ R
    fd = (so3_log(np.ascontiguousarray(Rp)) - so3_log(np.ascontiguousarray(Rm))) / (2 * h)
    np.testing.assert_allclose(so3_left_jacobian_inv(phi) @ omega, fd, atol=1e-6)


def test_task_residual_jacobian_finite_differences(robots):
    robot = dataclasses.replace(robots["puma560"], tool=TOOL)
    modified, table, prismatic, base = dh_arrays(robot)
    rng = np.random.default_rng(3)
    q = random_q(robot, rng)
    p_t = rng.normal(size=3)
    R_t = Rotation.random(random_state=4).as_matrix()
    T, J = dh_tool_pose_jacobian(modified, table, prismatic, base, robot.tool, q)
    F, JF = task_residual(T, J, p_t, R_t, 3)
    assert F.shape == (6,) and JF.shape == (6, robot.n)
    h = 1e-6
    for j in range(robot.n):
        dq = np.zeros(robot.n)
        dq[j] = h
        Fp, _ = task_residual(*dh_tool_pose_jacobian(modified, table, prismatic, base,
                                                     robot.tool, q + dq), p_t, R_t, 3)
        Fm, _ = task_residual(*dh_tool_pose_jacobian(modified, table, prismatic, base,
                                                     robot.tool, q - dq), p_t, R_t, 3)
        np.testing.assert_allclose((Fp - Fm) / (2 * h), JF[:, j], atol=1e-7)


@pytest.mark.parametrize("source", ["ur5", "panda", "dh:puma560", "dh:stanford7"])
def test_chain_kinematics_matches_pinocchio(robots, source):
    from flexarm.pipeline.robot.build import robot_from_config

    from .test_ik_urdf_joints import assert_chain_matches_kinematics

    if source.startswith("dh:"):
        robot = robots[source[3:]]
    else:
        robot = robot_from_config({"kind": "urdf", "source": f"example_robot_data:{source}"})
    assert_chain_matches_kinematics(robot, np.random.default_rng(5), 10)


def test_dh_arrays_belong_to_the_model(robots):
    """The compiled kinematics' arrays are made with the model (no id-keyed cache): a model
    built by ``dataclasses.replace`` with another base gets its own, matching the new base."""
    robot = robots["puma560"]
    arrays = dh_arrays(robot)
    assert arrays is robot.dh_arrays and arrays.table.shape == (robot.n, 4)
    np.testing.assert_array_equal(arrays.table, robot.dh.as_array())
    np.testing.assert_array_equal(arrays.prismatic, [t == "P" for t in robot.joint_types])
    base = np.eye(4)
    base[:3, 3] = [0.1, -0.2, 0.3]
    moved = dataclasses.replace(robot, base=base)
    np.testing.assert_array_equal(dh_arrays(moved).base, base)
    np.testing.assert_array_equal(dh_arrays(robot).base, robot.base)
    q = np.linspace(-0.5, 0.5, robot.n)
    shift = dh_frames(*dh_arrays(moved), q)[-1][:3, 3] - dh_frames(*arrays, q)[-1][:3, 3]
    np.testing.assert_allclose(shift, base[:3, 3] - robot.base[:3, 3], atol=1e-12)


@pytest.mark.parametrize("name", BUILTIN_ROBOTS)
def test_position_joints_found_from_the_jacobian_match_the_configs(robots, name):
    """IKData.position_joints (numerical, from the last frame origin's Jacobian) against the
    arm-joint count written by hand in each robot config."""
    from flexarm.pipeline.ik.data import ik_data

    from .conftest import robot_config

    assert ik_data(robots[name]).position_joints() == robot_config(name)["position_joints"]
