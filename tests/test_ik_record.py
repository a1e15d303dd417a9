"""The prepared call of the IK restart loop: the one-array record of its arguments
(pipeline.ik.record, evaluators.prepared_record), the restart loop's single evaluation per
point (global_search.global_loop, through its plain-Python copy on Pinocchio) and, tracking,
the start of each target from the previous target's last evaluation (evaluators.track)."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit, typeof

from flexarm.pipeline.ik import record
from flexarm.pipeline.ik.constraints import empty_constraints
from flexarm.pipeline.ik.evaluators import (PythonParams, _bind_global, _dh_kin, dh_evaluate,
                                            prepared_record, python_evaluate,
                                            retarget_position, track, unpack_record)
from flexarm.pipeline.ik.global_search import search_options, unpack_search
from flexarm.pipeline.protocols import PoseTarget
from flexarm.pipeline.ik.sla_core import CONVERGED, bind, bind_loop, sla_options
from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.plugins.ik.sla import SLA

from .conftest import random_q, robot_config


@njit(cache=False)
def _read(rec):
    return (record.f64_1(rec, 0), record.f64_2(rec, 1), record.f64_3(rec, 2),
            record.i64_1(rec, 3), record.bool_1(rec, 4), record.f64_2(rec, 5))


def test_record_round_trips_arrays_with_their_numba_types():
    rng = np.random.default_rng(3)
    arrays = [rng.normal(size=5), rng.normal(size=(3, 4)), rng.normal(size=(2, 4, 4)),
              np.arange(7), np.array([True, False, True]), np.zeros((0, 3))]
    rec = record.pack(arrays, ["f1", "f2", "f3", "i1", "b1", "f2"])
    out = _read(rec)
    for a, b in zip(arrays, out):
        assert b.dtype == a.dtype and b.shape == a.shape and np.array_equal(a, b)
        assert typeof(b) == typeof(a)  # the kernels they are passed to compile nothing new
    assert rec.flags.writeable


def test_record_refuses_a_dtype_or_dimension_other_than_its_kind():
    with pytest.raises(ValueError, match="field 0 is int64"):
        record.pack([np.arange(3)], ["f1"])
    with pytest.raises(ValueError, match="field 1 is float64 with 2"):
        record.pack([np.zeros(2), np.zeros((2, 2))], ["f1", "f1"])
    with pytest.raises(ValueError, match="field 0 is a list"):
        record.pack([[1.0]], ["f1"])
    with pytest.raises(ValueError, match="2 arrays but 1 kinds"):
        record.pack([np.zeros(2), np.zeros(2)], ["f1"])


@pytest.mark.parametrize("source", ["puma560", "urdf"])
def test_prepared_record_holds_the_flat_arguments(robots, source):
    """Every field of a prepared record equals the argument it replaces (DH and chain)."""
    robot = robots["puma560"] if source == "puma560" else robot_from_config(
        {"kind": "urdf", "source": "example_robot_data:ur5"})
    p = SLA().prepare(robot)
    kin = [np.atleast_1d(a) for a in p.flat[:4]]
    expect = [*kin, p.flat[4], *p.flat[8:15], p.lower, p.upper, p.period, p.active, p.weights,
              np.array([p.rows]), p.opts, p.gopts]
    rec = prepared_record(p.flat, p.lower, p.upper, p.period, p.active, p.weights, p.rows,
                          p.opts, p.gopts)
    head = rec[:8 * record.HEAD * len(expect)].view(np.int64).reshape(-1, record.HEAD)
    for (start, size, *_), a in zip(head, expect):
        got = rec[start:start + size].view(a.dtype).reshape(a.shape)
        np.testing.assert_array_equal(got, a)


def _counting_loop(robot):
    """The restart loop on Pinocchio kinematics, recording every point it evaluates."""
    points = []

    def evaluate(params, q):
        points.append(np.array(q, copy=True))
        return python_evaluate(params, q)

    _, sla_from = bind_loop(evaluate, "sla_counting")
    _, loop, _ = _bind_global(evaluate, sla_from, "counting", False)
    return loop, points


@pytest.mark.parametrize("far", [1e-2, np.inf])
def test_restart_loop_evaluates_each_point_once(far):
    """Warm full-pose solves of the UR5 (start = solution + N(0, 0.1 rad)), far starts through
    the LM phase (far = 1 cm) and near ones straight to SLA (far = inf): consecutive
    evaluations are never at the same point (the distance test, LM phase and SLA finish share
    each evaluation), and the solutions are those of the compiled loop."""
    robot = robot_from_config({"kind": "urdf", "source": "example_robot_data:ur5"})
    rng = np.random.default_rng(11)
    kin = kinematics.make_data(robot)
    gopts = search_options(far=far)
    opts = sla_options(tol=0.5e-10, step_tol=1e-9, delta0=np.radians(11.5),
                       delta_max=np.radians(23.0), max_iter=200)
    period = np.where(robot.revolute, 2.0 * np.pi, 0.0)
    active, weights = np.arange(robot.n), np.ones(robot.n)
    loop, points = _counting_loop(robot)
    prepared = SLA(restarts=0).prepare(robot)
    for _ in range(6):
        q_true = random_q(robot, rng)
        T = kinematics.tool_pose(robot, kin, q_true)
        start = np.clip(q_true + rng.normal(scale=0.1, size=robot.n), robot.lower, robot.upper)
        params = PythonParams(robot, robot.pin_model.createData(), robot.tool, T[:3, 3],
                              T[:3, :3], 3, empty_constraints(robot.n))
        points.clear()
        q, status, *_ = loop(params, start, start, robot.lower, robot.upper, period, active,
                             weights, 3, opts, gopts, 0, 1)
        assert status == CONVERGED
        assert len(points) >= 2
        for a, b in zip(points, points[1:]):
            assert not np.array_equal(a, b), "two evaluations in a row at the same point"
        T2 = kinematics.tool_pose(robot, kin, q)
        assert np.linalg.norm(T2[:3, 3] - T[:3, 3]) < 1e-10
        if far == 1e-2:  # the configured warm solve: the compiled loop's answer (round-off)
            np.testing.assert_allclose(prepared.solve(T[:3, 3], T[:3, :3], start).q[0], q,
                                       atol=1e-8)




def test_one_call_solve_follows_limits_changed_in_place():
    """SLA.solve keeps its packed record between calls; a robot whose joint limits are changed
    in place is then solved within the new ones, not with the record of the old."""
    robot = robot_from_config(robot_config("puma560"))
    kin = kinematics.make_data(robot)
    sla = SLA(restarts=0)
    q_goal = np.array([0.3, -0.4, 0.5, 0.2, 0.6, -0.3])
    pose = kinematics.tool_pose(robot, kin, q_goal)
    target = PoseTarget(position=pose[:3, 3].copy(), rotation=pose[:3, :3].copy())
    start = q_goal + 0.05
    assert sla.solve(robot, target, start).success
    robot.lower[2] = 0.52          # the goal's q3 = 0.5 is now outside
    blocked = sla.solve(robot, target, start)
    assert blocked.q[2] >= 0.52 - 1e-12 and not blocked.success
    robot.lower[2] = -np.pi
    assert sla.solve(robot, target, start).success


def test_retarget_position_is_the_residual_of_the_new_target_bitwise():
    """F = T − p_old rewritten as T − p_new equals the subtraction done afresh, bit for bit:
    for Sterbenz-exact residuals (|F| ≤ |p_old|/4), for p_old = 0 (the sign of a zero kept);
    a residual that may be inexact is refused and left as it was."""
    rng = np.random.default_rng(5)
    for _ in range(2000):
        T = rng.uniform(-1.0, 1.0, 3) * 10.0 ** rng.integers(-3, 2, 3)
        p_old = T + rng.normal(size=3) * 10.0 ** rng.integers(-14, -4, 3)
        p_new = p_old + rng.normal(size=3) * 1e-3
        F = T - p_old
        if not np.all(np.abs(F) <= 0.25 * np.abs(p_old)):
            continue
        assert retarget_position(F, p_old, p_new)
        assert (T - p_new).tobytes() == F.tobytes()
    T = np.array([-0.0, 0.3, -0.2])
    p_old = np.array([0.0, 0.3 + 1e-11, -0.2])
    F = T - p_old
    assert retarget_position(F, p_old, np.array([0.0, 0.31, -0.2]))
    assert F.tobytes() == (T - np.array([0.0, 0.31, -0.2])).tobytes()  # −0.0 − 0.0 = −0.0
    F = np.array([0.1, 0.0, 0.0])  # |F| > |p_old|/4: T − p_old need not have been exact
    assert not retarget_position(F, np.array([0.3, 1.0, 1.0]), np.zeros(3))
    assert F.tolist() == [0.1, 0.0, 0.0]


def _python_track(evaluate):
    """The compiled tracking loop (evaluators.track) in plain Python on ``evaluate`` (DH),
    recording the start of every target: a list of (start, number of evaluations so far)."""
    starts = []
    _, sla_from = bind_loop(evaluate, "sla_counting_track")
    _, _, search_from = _bind_global(evaluate, sla_from, "counting_track", False)

    def search(params, q_start, *args):
        starts.append((q_start.copy(), len(evaluate.points)))
        return search_from(params, q_start, *args)

    unpack = bind(unpack_record, "unpack_record_py", read_kin=_dh_kin.py_func)
    loop = bind(track, "track_py", search=search, unpack_record=unpack,
                unpack_search=unpack_search.py_func)
    return loop, starts


def test_tracked_targets_start_from_the_previous_evaluation(robots):
    """Tracking (position only, PUMA-560, a 2 cm line): every target after the first starts
    from the kinematics the previous solve evaluated at its solution, retargeted — no
    evaluation at the start — and the solutions are those of the compiled loop."""
    robot = robots["puma560"]
    seed = robot.from_display_units(np.array(robot_config("puma560")["seed"], float))
    seed = seed + np.radians([5.0, -5.0, 5.0, 15.0, 15.0, 15.0])
    tip = kinematics.tool_pose(robot, kinematics.make_data(robot), seed)[:3, 3]
    positions = tip + np.linspace(0.0, 0.02, 15)[:, None] * np.array([1.0, -0.5, 0.3])
    rotations = np.broadcast_to(np.eye(3), (15, 3, 3))
    prepared = SLA().prepare(robot, pose=False, local_first=True, tracking=True)

    def evaluate(params, q):
        evaluate.points.append(q.copy())
        return dh_evaluate(params, q)

    evaluate.points = []
    loop, starts = _python_track(evaluate)
    out = prepared.results(15)
    loop(prepared.record, positions, rotations, seed[None], seed[None], 0, prepared.count,
         out.q, out.codes, out.values)
    assert (out.codes[:, 0] == CONVERGED).all()
    bounds = [s[1] for s in starts] + [len(evaluate.points)]
    assert evaluate.points[0].tobytes() == seed.tobytes()  # the first target: evaluated
    for k in range(1, 15):
        start = starts[k][0]
        assert start.tobytes() == out.q[k - 1].tobytes()
        evaluated = evaluate.points[bounds[k]:bounds[k + 1]]
        assert all(p.tobytes() != start.tobytes() for p in evaluated), k
    compiled = prepared.track(positions, rotations, seed)
    np.testing.assert_allclose(out.q, compiled.q, rtol=0.0, atol=1e-12)
    np.testing.assert_array_equal(out.codes, compiled.codes)
