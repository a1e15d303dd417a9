"""Every URDF joint on the compiled IK path (issue 11): the compiled chain of pipeline.ik.chain
against Pinocchio's FK and Jacobians on the example-robot-data arms, an iiwa and a synthetic arm
with unaligned/negative axes, continuous and fixed joints; continuous joints rebuilt as
unlimited revolute ones (checked against the (cos, sin) model Pinocchio loads); mimic joints
refused; SLA on the compiled path of the synthetic arm."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from benchmarks._ik_global import iiwa_source
from flexarm.pipeline.errors import ModelError
from flexarm.pipeline.ik.chain import chain_arrays, chain_frames, chain_point_jacobian
from flexarm.pipeline.ik.data import ik_data
from flexarm.pipeline.ik.evaluators import CHAIN_KERNELS
from flexarm.pipeline.protocols import PoseTarget
from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.plugins.ik.sla import SLA

from .conftest import random_q

DATA = Path(__file__).parent / "data"
SYNTHETIC = {"kind": "urdf", "source": str(DATA / "unaligned_arm.urdf"), "tool_frame": "flange"}
#: the serial arms of example-robot-data that load with their default tool frame
ERD_ARMS = ["ur3_robot", "ur5", "ur10", "panda", "kinova", "xarm7", "z1", "so100", "so101",
            "talos_left_arm", "finger_edu", "double_pendulum_continuous"]


def load_arm(name: str):
    """A URDF arm of the tests by name (``synthetic``, ``iiwa`` or an example-robot-data name)."""
    if name == "synthetic":
        return robot_from_config(SYNTHETIC)
    if name == "iiwa":
        src = iiwa_source()
        if src is None:
            pytest.skip("rtb-data (bench extra) not installed")
        return robot_from_config({"kind": "urdf", "source": src})
    return robot_from_config({"kind": "urdf", "source": f"example_robot_data:{name}"})


def assert_chain_matches_kinematics(robot, rng, count: int) -> None:
    """The compiled chain (frames, point positions and Jacobians of every link) against the
    robot's Pinocchio kinematics at ``count`` random configurations."""
    arrays = chain_arrays(robot)
    assert arrays is not None, "the chain must be on the compiled path"
    data = kinematics.make_data(robot)
    for _ in range(count):
        q = random_q(robot, rng)
        joints, links = chain_frames(*arrays, q)
        np.testing.assert_allclose(links, kinematics.link_frames(robot, data, q), atol=1e-12)
        point = rng.normal(size=3) * 0.1
        for link in range(robot.n + 1):
            p, J = chain_point_jacobian(joints, arrays.axes, arrays.prismatic, links, link, point,
                                        6)
            np.testing.assert_allclose(p, kinematics.point_position(robot, data, q, link, point),
                                       atol=1e-12)
            np.testing.assert_allclose(J, kinematics.point_jacobian(robot, data, q, link, point),
                                       atol=1e-12)


@pytest.mark.parametrize("name", ERD_ARMS + ["iiwa", "synthetic"])
def test_compiled_chain_matches_pinocchio(name):
    assert_chain_matches_kinematics(load_arm(name), np.random.default_rng(11), 8)


def test_synthetic_arm_joint_kinds():
    robot = load_arm("synthetic")
    shorts = [j.shortname().removeprefix("JointModel") for j in robot.pin_model.joints[1:]]
    assert shorts == ["RevoluteUnaligned", "RevoluteUnaligned", "RZ", "RevoluteUnaligned",
                      "PrismaticUnaligned", "RevoluteUnaligned"]
    assert robot.joint_types == "RRRRPR" and robot.n == robot.pin_model.nq == 6
    # the continuous joints have no position limits, the others keep the URDF's
    assert np.isinf(robot.lower[[2, 5]]).all() and np.isinf(robot.upper[[2, 5]]).all()
    np.testing.assert_allclose(robot.lower[[0, 1, 3, 4]], [-2.9, -1.8, -2.5, -0.1])
    arrays = chain_arrays(robot)
    np.testing.assert_allclose(arrays.axes[[0, 1, 4]], [[0, 0, -1], [0, -1, 0], [-1, 0, 0]])
    assert arrays.prismatic.tolist() == [False] * 4 + [True, False]


def test_continuous_joints_match_the_model_pinocchio_loads():
    """The rebuilt model (one coordinate per continuous joint) against the (cos, sin) model."""
    robot = load_arm("synthetic")
    full = pin.buildModelFromUrdf(SYNTHETIC["source"])
    fdata = full.createData()
    data = robot.pin_model.createData()
    rng = np.random.default_rng(2)
    for _ in range(5):
        q = random_q(robot, rng)
        qf = pin.neutral(full)
        for j, name in enumerate(robot.joint_names):
            jm = full.joints[full.getJointId(name)]
            qf[jm.idx_q:jm.idx_q + jm.nq] = [np.cos(q[j]), np.sin(q[j])] if jm.nq == 2 else q[j]
        pin.framesForwardKinematics(full, fdata, qf)
        pin.framesForwardKinematics(robot.pin_model, data, q)
        fid = full.getFrameId("flange")
        np.testing.assert_allclose(data.oMf[robot.pin_model.getFrameId("flange")].homogeneous,
                                   fdata.oMf[fid].homogeneous, atol=1e-12)


def test_mimic_joint_in_the_chain_is_refused(tmp_path):
    text = (DATA / "unaligned_arm.urdf").read_text().replace(
        '<axis xyz="0.6 0 0.8"/>', '<axis xyz="0.6 0 0.8"/><mimic joint="j2" multiplier="1"/>')
    path = tmp_path / "mimic.urdf"
    path.write_text(text)
    with pytest.raises(ModelError, match="mimic joint.*j4"):
        robot_from_config({**SYNTHETIC, "source": str(path)})
    # a mimic joint off the chain (the finger) is locked and harmless
    text = (DATA / "unaligned_arm.urdf").read_text().replace(
        '<limit lower="0" upper="0.04"', '<mimic joint="j5"/><limit lower="0" upper="0.04"')
    path.write_text(text)
    assert robot_from_config({**SYNTHETIC, "source": str(path)}).n == 6


def test_sla_solves_the_synthetic_arm_on_the_compiled_path():
    robot = load_arm("synthetic")
    data = ik_data(robot)
    solver = SLA(restarts=50)
    pdata = kinematics.make_data(robot)
    rng = np.random.default_rng(9)
    for _ in range(10):
        q = random_q(robot, rng)
        T = kinematics.tool_pose(robot, pdata, q)
        target = PoseTarget(T[:3, 3], T[:3, :3])
        start = random_q(robot, rng)
        assert solver.problem(robot, target, start, None, data).kernels()[0] is CHAIN_KERNELS
        res = solver.solve(robot, target, start, data=data)
        assert res.success, res.message
        T2 = kinematics.tool_pose(robot, pdata, res.q)
        assert np.linalg.norm(T2[:3, 3] - T[:3, 3]) < 1e-10
        assert robot.within_limits(res.q)
