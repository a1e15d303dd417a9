"""Forward kinematics and Jacobians: Pinocchio vs the numpy DH oracle vs the closed forms of docs/method.md §2,
Jacobians vs finite differences, URDF robots vs Pinocchio used directly."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flexarm.pipeline.robot import dh as dh_oracle
from flexarm.pipeline.robot import kinematics as kin
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.pipeline.robot.urdf import resolve_urdf

from .conftest import BUILTIN_ROBOTS, random_q


def _closed_form_position(name: str, q: np.ndarray) -> np.ndarray:
    """Wrist-centre / frame-4 position from the study's printed equations (docs/method.md §2)."""
    c, s = np.cos, np.sin
    if name == "t3r3":
        l2, l3 = 1.016, 1.5113
        r = l2 * c(q[1]) + l3 * c(q[1] + q[2])
        return np.array([c(q[0]) * r, s(q[0]) * r, l2 * s(q[1]) + l3 * s(q[1] + q[2])])
    if name == "puma560":
        a2, a3, d3, d4 = 0.4318, 0.02032, 0.127, 0.4318
        t23 = q[1] + q[2]
        r = a2 * c(q[1]) + a3 * c(t23) - d4 * s(t23)
        return np.array([c(q[0]) * r - d3 * s(q[0]), s(q[0]) * r + d3 * c(q[0]),
                         -a3 * s(t23) - a2 * s(q[1]) - d4 * c(t23)])
    if name == "stanford":
        d2, d3 = 0.1524, q[2]
        return np.array([d3 * c(q[0]) * s(q[1]) - d2 * s(q[0]),
                         d3 * s(q[0]) * s(q[1]) + d2 * c(q[0]), d3 * c(q[1])])
    if name == "cesar7":
        a3, a4, d2, d3 = 0.029, 0.508, 0.356, 0.635
        c1, c2, c3, c4 = c(q[:4])
        s1, s2, s3, s4 = s(q[:4])
        x = (a4 * (c1 * c2 * c3 * c4 - s1 * s3 * c4) - a4 * s2 * s4 * c1 + a3 * c1 * c2 * c3
             - a3 * s1 * s3 + d3 * c1 * s2 + d2 * s1)
        y = (a4 * (s1 * c2 * c3 * c4 + c1 * s3 * c4) - a4 * s1 * s2 * s4 + a3 * s1 * c2 * c3
             + a3 * c1 * s3 + d3 * s1 * s2 - d2 * c1)
        z = a4 * s2 * c3 * c4 + a4 * c2 * s4 + a3 * s2 * c3 - d3 * c2
        return np.array([x, y, z])
    if name == "stanford7":  # prismatic base along z, then the Stanford arm
        return _closed_form_position("stanford", q[1:]) + np.array([0.0, 0.0, q[0]])
    raise KeyError(name)


WRIST_LINK = {"t3r3": 3, "puma560": 4, "stanford": 3, "cesar7": 4, "stanford7": 4}


@pytest.mark.parametrize("name", BUILTIN_ROBOTS)
def test_fk_matches_oracle_and_spec_equations(robots, name):
    robot = robots[name]
    data = kin.make_data(robot)
    rng = np.random.default_rng(1)
    for _ in range(50):
        q = random_q(robot, rng)
        frames = kin.link_frames(robot, data, q)
        oracle = dh_oracle.link_frames(robot.dh, q, robot.base)
        np.testing.assert_allclose(frames, oracle, atol=1e-12, rtol=0)
        wrist = frames[WRIST_LINK[name], :3, 3]
        np.testing.assert_allclose(wrist, _closed_form_position(name, q), atol=1e-12, rtol=0)


@pytest.mark.parametrize("name", BUILTIN_ROBOTS)
def test_point_jacobian_matches_finite_differences_and_oracle(robots, name):
    robot = robots[name]
    data = kin.make_data(robot)
    rng = np.random.default_rng(2)
    h = 1e-6
    for _ in range(10):
        q = random_q(robot, rng)
        link = int(rng.integers(1, robot.n + 1))
        point = rng.normal(scale=0.3, size=3)
        jac = kin.point_jacobian(robot, data, q, link, point)
        np.testing.assert_allclose(jac, dh_oracle.geometric_jacobian(robot.dh, q, link, point,
                                                                     robot.base), atol=1e-12)
        fd = np.empty((3, robot.n))
        for j in range(robot.n):
            dq = np.zeros(robot.n)
            dq[j] = h
            fd[:, j] = (kin.point_position(robot, data, q + dq, link, point)
                        - kin.point_position(robot, data, q - dq, link, point)) / (2 * h)
        np.testing.assert_allclose(jac[:3], fd, atol=1e-7)


@pytest.mark.parametrize("name", BUILTIN_ROBOTS)
def test_bias_acceleration_matches_finite_differences(robots, name):
    """J̇q̇ = d/dt (J(q + t q̇) q̇) at t = 0 (central differences)."""
    robot = robots[name]
    data = kin.make_data(robot)
    rng = np.random.default_rng(3)
    h = 1e-5
    for _ in range(5):
        q, qd = random_q(robot, rng), rng.normal(size=robot.n)
        link = int(rng.integers(1, robot.n + 1))
        point = rng.normal(scale=0.3, size=3)
        fd = (kin.point_jacobian(robot, data, q + h * qd, link, point)
              - kin.point_jacobian(robot, data, q - h * qd, link, point)) @ qd / (2 * h)
        np.testing.assert_allclose(kin.point_bias_acceleration(robot, data, q, qd, link, point),
                                   fd, atol=1e-7)


def test_tool_pose_includes_tool_transform(robots):
    cfg = {"kind": "dh", "name": "tooled", "dh": [[0, 1.0, 0, 0]], "joint_types": ["R"],
           "tool": [[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}
    robot = robot_from_config(cfg)
    pose = kin.tool_pose(robot, kin.make_data(robot), np.array([np.pi / 2]))
    np.testing.assert_allclose(pose[:3, 3], [0, 1.5, 0], atol=1e-15)


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_random_dh_robots_pinocchio_equals_oracle(data):
    """Property: for random DH chains of both conventions and joint types, FK and Jacobians of
    the Pinocchio model equal the plain-numpy oracle."""
    n = data.draw(st.integers(1, 7))
    conv = data.draw(st.sampled_from(["standard", "modified"]))
    num = st.floats(-2.0, 2.0, allow_nan=False)
    ang = st.floats(-180, 180, allow_nan=False)
    rows = [[data.draw(ang), data.draw(num), data.draw(num), data.draw(ang)] for _ in range(n)]
    types = [data.draw(st.sampled_from(["R", "P"])) for _ in range(n)]
    robot = robot_from_config({"kind": "dh", "convention": conv, "dh": rows, "joint_types": types})
    q = np.array([data.draw(st.floats(-3, 3, allow_nan=False)) for _ in range(n)])
    kd = kin.make_data(robot)
    np.testing.assert_allclose(kin.link_frames(robot, kd, q),
                               dh_oracle.link_frames(robot.dh, q), atol=1e-11)
    link = data.draw(st.integers(1, n))
    point = np.array([data.draw(num) for _ in range(3)])
    np.testing.assert_allclose(kin.point_jacobian(robot, kd, q, link, point),
                               dh_oracle.geometric_jacobian(robot.dh, q, link, point), atol=1e-11)


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_urdf_robot_matches_pinocchio_directly(name):
    robot = robot_from_config({"kind": "urdf", "source": f"example_robot_data:{name}"})
    full = pin.buildModelFromUrdf(str(resolve_urdf(f"example_robot_data:{name}")))
    fdata = full.createData()
    rng = np.random.default_rng(4)
    data = kin.make_data(robot)
    for _ in range(10):
        q = rng.uniform(np.maximum(robot.lower, -3), np.minimum(robot.upper, 3))
        q_full = pin.neutral(full)
        q_full[: robot.n] = q  # the arm joints come first in both URDFs
        pin.framesForwardKinematics(full, fdata, q_full)
        for k, jname in enumerate(robot.joint_names, start=1):
            fid = full.getFrameId(jname, pin.FrameType.JOINT)
            np.testing.assert_allclose(kin.link_frames(robot, data, q)[k],
                                       fdata.oMf[fid].homogeneous, atol=1e-12)
        last = full.frames[len(full.frames) - 1]
        np.testing.assert_allclose(kin.tool_pose(robot, data, q),
                                   fdata.oMf[full.getFrameId(last.name)].homogeneous, atol=1e-12)


def test_panda_fingers_are_locked():
    robot = robot_from_config({"kind": "urdf", "source": "example_robot_data:panda"})
    assert robot.n == 7 and robot.joint_types == "R" * 7


@pytest.mark.parametrize("name", BUILTIN_ROBOTS)
def test_tool_fast_path_equals_point_functions(robots, name):
    """The tool-frame shortcuts equal the general point functions at the tool point."""
    import dataclasses

    tool = np.eye(4)
    tool[:3, :3] = pin.rpy.rpyToMatrix(0.3, -0.2, 0.1)
    tool[:3, 3] = [0.05, -0.02, 0.1]
    robot = dataclasses.replace(robots[name], tool=tool)
    data = kin.make_data(robot)
    rng = np.random.default_rng(5)
    q, qd = random_q(robot, rng), rng.normal(size=robot.n)
    frames = kin.link_frames(robot, data, q)
    np.testing.assert_allclose(kin.tool_pose(robot, data, q), frames[-1] @ tool, atol=1e-12)
    np.testing.assert_allclose(kin.tool_jacobian(robot, data, q),
                               kin.point_jacobian(robot, data, q, robot.n, tool[:3, 3]), atol=1e-12)
    np.testing.assert_allclose(kin.tool_bias_acceleration(robot, data, q, qd),
                               kin.point_bias_acceleration(robot, data, q, qd, robot.n, tool[:3, 3]),
                               atol=1e-12)
