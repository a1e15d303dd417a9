"""Tracking along a task (pipeline.ik.tracking), build_ik (pipeline.ik.config) and the
conformance of the three ik plugins (sla, lsm, complex)."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.ik.config import build_ik
from flexarm.pipeline.ik.solve_loop import SAME_SOLUTION
from flexarm.pipeline.ik.tracking import TrackingOptions, track
from flexarm.pipeline.protocols import PoseTarget, PositionIK
from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.tasks.samples import TaskSamples
from flexarm.plugins.ik.complex import Complex
from flexarm.plugins.ik.lsm import LSM
from flexarm.plugins.ik.sla import SLA

from .conftest import BUILTIN_ROBOTS, CONFIGS, robot_config

DEG = np.pi / 180


def samples_from(points: np.ndarray, rotation: np.ndarray | None = None) -> TaskSamples:
    N = len(points)
    rot = None if rotation is None else np.repeat(rotation[None], N, axis=0)
    dim = 3 if rotation is None else 6
    return TaskSamples("test", np.zeros(N), np.asarray(points, float), np.zeros((N, dim)),
                       np.zeros((N, dim)), rot, timed=False)


def line_and_square(robot, seed: np.ndarray, size: float = 0.06, n_side: int = 10):
    """A straight line and a square (in the plane ⟂ x), both centred on the seed's tool point."""
    T = kinematics.tool_pose(robot, kinematics.make_data(robot), seed)
    c = T[:3, 3]
    s = np.linspace(-0.5, 0.5, 4 * n_side + 1)[:, None]
    line = c + s * np.array([size, -size, 0.5 * size])
    u, v = np.array([0, 1.0, 0]), np.array([0, 0, 1.0])
    c0 = c - 0.5 * size * (u + v)
    corners = [c0, c0 + size * u, c0 + size * (u + v), c0 + size * v, c0]
    square = np.concatenate([a + np.linspace(0, 1, n_side, endpoint=False)[:, None] * (b - a)
                             for a, b in zip(corners[:-1], corners[1:])] + [corners[-1][None]])
    return line, square, T[:3, :3]


def _seed(robots, name):
    """The robot config's seed with the wrist joints turned by 15° (the built-in seeds sit on
    the wrist singularity θ5 = 0, where a constant tool orientation is ill-posed)."""
    robot = robots[name]
    seed = robot.from_display_units(np.array(robot_config(name)["seed"], float))
    wrist = np.zeros(robot.n, bool)
    wrist[-3:] = robot.revolute[-3:]
    return robot, seed + np.where(wrist, 15 * DEG, 0.0)


def _check_track(robot, tr, samples, max_step):
    assert tr.success.all(), [m for m in tr.messages if m != "converged"]
    data = kinematics.make_data(robot)
    for k in range(len(samples)):
        T = kinematics.tool_pose(robot, data, tr.q[k])
        assert np.linalg.norm(T[:3, 3] - samples.position[k]) < 1e-10
        if samples.rotation is not None:
            assert np.allclose(T[:3, :3], samples.rotation[k], atol=1e-9)
        assert robot.within_limits(tr.q[k])
    steps = np.max(np.abs(np.diff(tr.q, axis=0)), axis=1)
    assert steps.max() < max_step
    # smooth, no branch flip: no step stands out from both its neighbours
    neighbours = np.maximum(np.r_[steps[1:2], steps[:-1]], np.r_[steps[1:], steps[-2:-1]])
    assert np.all(steps <= 2 * neighbours + 0.01)
    assert tr.solve_time_s.shape == (len(samples),) and np.all(tr.solve_time_s > 0)
    assert tr.iterations.dtype.kind == "i"


@pytest.mark.parametrize("name", BUILTIN_ROBOTS)
@pytest.mark.parametrize("pose", [False, True])
def test_track_line_and_square(robots, name, pose):
    robot, seed = _seed(robots, name)
    line, square, R = line_and_square(robot, seed)
    for pts in (line, square):
        samples = samples_from(pts, R if pose else None)
        tr = track(robot, SLA(), samples, seed)
        _check_track(robot, tr, samples, max_step=0.5)  # 1.5–6 mm between samples


@pytest.mark.parametrize("decoupled", [False, True])
def test_sla_and_lsm_agree_on_non_redundant_task(robots, decoupled):
    robot, seed = _seed(robots, "puma560")
    _, square, R = line_and_square(robot, seed)
    samples = samples_from(square, R)
    a = track(robot, SLA(decoupled=decoupled), samples, seed)
    b = track(robot, LSM(), samples, seed)
    _check_track(robot, a, samples, 0.5)
    _check_track(robot, b, samples, 0.5)
    np.testing.assert_allclose(a.q, b.q, atol=1e-8)


def test_failure_is_reported_and_tracking_continues(robots):
    robot, seed = _seed(robots, "t3r3")
    line, _, _ = line_and_square(robot, seed)
    pts = line.copy()
    pts[5] = [10.0, 0, 0]  # far outside the workspace
    samples = samples_from(pts)
    tr = track(robot, SLA(), samples, seed, multistart=0)
    assert not tr.success[5] and tr.messages[5].startswith("unreachable")
    assert tr.residual[5] > 7
    assert tr.success[:5].all() and tr.success[6:].all()
    stopped = track(robot, SLA(), samples, seed, stop_on_failure=True, multistart=0)
    assert stopped.success[:5].all() and not stopped.success[5:].any()
    assert all(m.startswith("skipped") for m in stopped.messages[6:])


def test_multistart_for_a_far_first_sample(robots):
    robot = robots["t3r3"]
    data = kinematics.make_data(robot)
    q_goal = np.array([-150, 25, 160, 0, 0, 0]) * DEG  # reach behind, elbow folded
    target = kinematics.tool_pose(robot, data, q_goal)[:3, 3]
    seed = np.array([0, 45, -60, 0, 0, 0]) * DEG
    samples = samples_from(target[None])
    direct = SLA().solve(robot, samples.target(0), seed)
    tr = track(robot, SLA(), samples, seed, multistart=32)
    assert tr.success[0], tr.messages[0]
    assert np.linalg.norm(kinematics.tool_pose(robot, data, tr.q[0])[:3, 3] - target) < 1e-10
    # a far first solution triggers the multi-start search, which keeps the closest one (a
    # copy of the same configuration closer by round-off only does not replace the first)
    assert np.linalg.norm(tr.q[0] - seed) <= np.linalg.norm(direct.q - seed) + SAME_SOLUTION
    none = track(robot, SLA(), samples_from(np.array([[9.0, 0, 0]])), seed, multistart=4)
    assert not none.success[0] and "also from 4 other starts" in none.messages[0]


def test_progress_callback(robots):
    robot, seed = _seed(robots, "puma560")
    line, _, _ = line_and_square(robot, seed)
    calls = []
    track(robot, SLA(), samples_from(line[:5]), seed, progress=lambda k, n: calls.append((k, n)))
    assert calls == [(k, 5) for k in range(1, 6)]


# ------------------------------------------------------------------ build_ik
@pytest.mark.parametrize("method,cls", [("sla", SLA), ("lsm", LSM), ("complex", Complex)])
def test_build_ik_from_configs(robots, method, cls):
    cfg = yaml.safe_load((CONFIGS / "ik" / f"{method}.yaml").read_text())
    assert cfg["seed"] is None and cfg["previous"] is None
    robot = robots["stanford"]
    solver, opts = build_ik(cfg, robot, robot_seed=robot_config("stanford")["seed"])
    assert isinstance(solver, cls) and isinstance(solver, PositionIK)
    assert isinstance(opts, TrackingOptions)
    np.testing.assert_allclose(opts.seed, [90 * DEG, 45 * DEG, 0.4, 0, 0, 0])
    assert opts.previous is None and opts.stop_on_failure is False


def test_build_ik_options_and_errors(robots):
    robot = robots["t3r3"]
    cfg = yaml.safe_load((CONFIGS / "ik" / "sla.yaml").read_text())
    cfg.update(seed=[0, 30, -60, 0, 0, 0], previous=[0, 31, -61, 0, 0, 0], stop_on_failure=True,
               multistart=3, decoupled=True,
               constraints=[{"type": "plane", "link": 2, "normal": [0, 0, 1], "offset": 0.2}])
    solver, opts = build_ik(cfg, robot)
    np.testing.assert_allclose(opts.seed, np.array([0, 30, -60, 0, 0, 0]) * DEG)
    np.testing.assert_allclose(opts.previous, np.array([0, 31, -61, 0, 0, 0]) * DEG)
    assert opts.stop_on_failure and opts.multistart == 3 and solver.decoupled
    assert solver.constraints.size == 1
    for key, bad in (("seed", [1, 2]), ("multistart", -1), ("stop_on_failure", "yes"),
                     ("constraints", [{"type": "plane", "normal": [0, 0, 0]}])):
        with pytest.raises(ConfigError, match=key if key != "constraints" else "normal"):
            build_ik({**cfg, key: bad}, robot)


# ------------------------------------------------------------------ conformance of the plugins
PLUGINS = [SLA(), LSM(), Complex(max_evals=40000)]


@pytest.mark.parametrize("solver", PLUGINS, ids=lambda s: type(s).__name__)
def test_plugin_conformance(robots, solver):
    robot = robots["t3r3"]
    data = kinematics.make_data(robot)
    q_goal = np.array([5, 40, -70, 0, 0, 0]) * DEG
    target = PoseTarget(kinematics.tool_pose(robot, data, q_goal)[:3, 3])
    start = np.array([0, 45, -60, 0, 0, 0]) * DEG
    res = solver.solve(robot, target, start)
    assert res.success, res.message
    assert np.linalg.norm(kinematics.tool_pose(robot, data, res.q)[:3, 3] - target.position) < 1e-10
    assert robot.within_limits(res.q)
    again = solver.solve(robot, target, start)
    np.testing.assert_array_equal(res.q, again.q)  # deterministic
    bad = solver.solve(robot, PoseTarget(np.array([6.0, 0, 0])), start)
    assert not bad.success and bad.message and bad.residual > 1
