"""The Newton step of the SLA loop against the KKT system solved by NumPy, and the prepared
compiled IK path (pipeline.ik.prepared) against the plugin's own solve and tracking."""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.ik.sla_core import newton_step
from flexarm.pipeline.ik.so3 import so3_log
from flexarm.pipeline.protocols import PoseTarget
from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.pipeline.tasks.samples import TaskSamples
from flexarm.plugins.ik.sla import SLA

from .conftest import random_q


def _kkt_step(e, w, F, J):
    """min ½‖e + d‖²_W s.t. F + J d = 0 from the full KKT system [[W, Jᵀ], [J, 0]]."""
    m, k = J.shape
    K = np.block([[np.diag(w), J.T], [J, np.zeros((m, m))]])
    return np.linalg.solve(K, np.concatenate([-w * e, -F]))[:k]


@pytest.mark.parametrize("m, k", [(3, 6), (6, 6), (6, 7), (3, 3)])
def test_newton_step_is_the_qp_optimum_inside_the_box(m, k):
    rng = np.random.default_rng(10 * m + k)
    active = np.arange(k)
    inside = outside = 0
    for _ in range(200):
        J = rng.normal(size=(m, k))
        F = rng.normal(size=m) * 0.05
        e = rng.normal(size=k) * 0.05
        w = rng.uniform(0.5, 2.0, size=k)
        box = rng.uniform(0.02, 0.3, size=k)
        ok, d = newton_step(e, w, F, J, -box, box, active)
        ref = _kkt_step(e, w, F, J)
        if np.all(np.abs(ref) <= box - 1e-9):
            inside += 1
            assert ok
            np.testing.assert_allclose(d, ref, rtol=0, atol=1e-10)
            np.testing.assert_allclose(J @ d, -F, rtol=0, atol=1e-12)
        elif np.any(np.abs(ref) > box + 1e-9):
            outside += 1
            assert not ok  # a bound binds: the LP decides
    assert inside > 20 and outside > 20, (inside, outside)


def test_newton_step_declines_singular_and_unweighted_problems():
    J = np.array([[1.0, 2.0, 0.0], [2.0, 4.0, 0.0]])  # rank 1
    box = np.ones(3)
    assert not newton_step(np.zeros(3), np.ones(3), np.array([0.1, 0.2]), J, -box, box,
                           np.arange(3))[0]
    J = np.eye(3)[:2]
    assert not newton_step(np.zeros(3), np.array([1.0, 0.0, 1.0]), np.full(2, 0.1), J, -box,
                           box, np.arange(3))[0]
    ok, d = newton_step(np.full(3, 0.2), np.ones(3), np.full(2, 0.1), J, -box, box,
                        np.array([0, 1]))  # joint 2 is not active: it stays
    assert ok and d[2] == 0.0
    np.testing.assert_allclose(d[:2], [-0.1, -0.1])


def _targets(robot, rng, count):
    kin = kinematics.make_data(robot)
    qs = np.array([random_q(robot, rng) for _ in range(count)])
    poses = np.array([kinematics.tool_pose(robot, kin, q) for q in qs])
    seeds = np.clip(qs + rng.normal(scale=0.1, size=qs.shape), robot.lower, robot.upper)
    return poses, seeds


@pytest.mark.parametrize("restarts", [0, 5])
def test_prepared_batch_equals_the_plugins_solve(robots, restarts):
    robot = robots["puma560"]
    sla = SLA(restarts=restarts)
    poses, seeds = _targets(robot, np.random.default_rng(restarts), 12)
    prepared = sla.prepare(robot)
    batch = prepared.solve_batch(poses[:, :3, 3], poses[:, :3, :3], seeds)
    assert batch.success.all()
    for k in range(len(seeds)):
        ref = sla.solve(robot, PoseTarget(poses[k, :3, 3], poses[k, :3, :3]), seeds[k])
        one = prepared.solve(poses[k, :3, 3], poses[k, :3, :3], seeds[k])
        assert ref.success and one.success[0]
        # the same loop and arguments, equal up to round-off (another compiled entry without
        # restarts; rows of a batch are laid out differently in memory)
        np.testing.assert_allclose(batch.q[k], ref.q, rtol=0, atol=1e-12)
        np.testing.assert_allclose(one.q[0], ref.q, rtol=0, atol=1e-12)
        assert batch.iterations[k] == ref.iterations == one.iterations[0]
        T = kinematics.tool_pose(robot, kinematics.make_data(robot), batch.q[k])
        assert np.linalg.norm(T[:3, 3] - poses[k, :3, 3]) < 1e-10


def test_prepared_track_equals_solve_sequence(robots):
    robot = robots["t3r3"]
    q0 = np.radians([0.0, 45.0, -60.0, 10.0, 20.0, 0.0])
    T = kinematics.tool_pose(robot, kinematics.make_data(robot), q0)
    pts = T[:3, 3] + np.linspace(0.0, 1.0, 30)[:, None] * np.array([0.0, 0.2, -0.1])
    samples = TaskSamples("line", np.zeros(30), pts, np.zeros((30, 3)), np.zeros((30, 3)), None,
                          timed=False)
    sla = SLA()
    seq = sla.solve_sequence(robot, samples, 0, q0)
    tr = sla.prepare(robot, pose=False, local_first=True, tracking=True).track(
        pts, np.broadcast_to(np.eye(3), (30, 3, 3)), q0)
    assert tr.success.all() and all(r.success for r in seq)
    np.testing.assert_allclose(tr.q, np.array([r.q for r in seq]), rtol=0, atol=1e-12)


def test_prepare_refuses_what_has_no_compiled_path_and_bad_shapes(robots):
    robot = robots["puma560"]
    with pytest.raises(ValueError, match="decoupled"):
        SLA(decoupled=True).prepare(robot)
    prepared = SLA().prepare(robot)
    with pytest.raises(ValueError, match="positions"):
        prepared.solve_batch(np.zeros((2, 2)), np.zeros((2, 3, 3)), np.zeros((2, robot.n)))
    with pytest.raises(ValueError, match="starts"):
        prepared.solve_batch(np.zeros((2, 3)), np.zeros((2, 3, 3)), np.zeros((2, robot.n + 1)))
    with pytest.raises(ValueError, match="2 targets but 3 starts"):
        prepared.solve_batch(np.zeros((2, 3)), np.zeros((2, 3, 3)), np.zeros((3, robot.n)))


def test_square_newton_watchdog_beside_a_wrist_singularity():
    """A UR5 target with q5 = π + 0.003 (axes 4 and 6 nearly aligned) from a start 0.1 rad
    away along the near-null direction (1.3e-4 m off; near where the LM phase stops): the
    first Newton step raises θ on its way into the quadratic basin (the filter alone rejects it
    and LP steps crawl: 23 iterations); with the watchdog the local solve ends in a few Newton
    steps (4) at the same root, checked by FK."""
    robot = robot_from_config({"kind": "urdf", "source": "example_robot_data:ur5"})
    q_true = np.array([6.203, -3.736, -2.828, 0.787, np.pi + 0.003, 4.024])
    kin = kinematics.make_data(robot)
    T = kinematics.tool_pose(robot, kin, q_true)
    start = np.array([6.2024, -3.774, -2.814, 0.8936, 3.1442, 4.1065])
    T0 = kinematics.tool_pose(robot, kin, start)
    assert np.linalg.norm(T0[:3, 3] - T[:3, 3]) < 1e-3  # beside the solution, not at it
    one = SLA(restarts=0).prepare(robot).solve(T[:3, 3], T[:3, :3], start)
    assert one.success[0] and one.iterations[0] <= 8, one.iterations
    q = one.q[0]
    T1 = kinematics.tool_pose(robot, kin, q)
    assert np.linalg.norm(T1[:3, 3] - T[:3, 3]) < 1e-10
    assert np.linalg.norm(so3_log(np.ascontiguousarray(T1[:3, :3] @ T[:3, :3].T))) < 1e-10
    np.testing.assert_allclose(q, q_true, atol=1e-6)  # the root beside the start
