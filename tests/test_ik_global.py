"""Cold-start (global) position IK (issue 11) and the IK config contract (issue 8).

- the quick version of the cold-start benchmark: random reachable full-pose targets from random
  starts inside the limits on ur5, ur10, panda (and the iiwa when rtb-data is installed), solved
  by ``ik=sla`` as configured; success checked by Pinocchio FK (no timing);
- unreachable targets: a clear status with the best residual found;
- the restart sequence: inside the limits, well spread, deterministic given its seed; the 2π
  wrap keeps the pose;
- ``hydra.utils.instantiate(cfg.ik)`` on every configs/ik/*.yaml, and build_ik reading the
  tracking options from the plugin.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.ik.config import build_ik
from flexarm.pipeline.ik.data import ik_data
from flexarm.pipeline.ik.global_search import halton_start, wrap_into_limits
from flexarm.pipeline.ik.plugin_base import IKPlugin
from flexarm.pipeline.ik.so3 import so3_log
from flexarm.pipeline.ik.tracking import track
from flexarm.pipeline.protocols import PoseTarget
from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.tasks.samples import TaskSamples
from flexarm.plugins.ik.lsm import LSM
from flexarm.plugins.ik.sla import SLA

from .conftest import random_q
from .test_ik_urdf_joints import load_arm

CONFIGS = Path(__file__).resolve().parents[1] / "configs" / "ik"


def _configured(name: str):
    from hydra.utils import instantiate

    return instantiate(yaml.safe_load((CONFIGS / f"{name}.yaml").read_text()), _convert_="all")



def _pose_error(robot, data, q, T) -> tuple[float, float]:
    T2 = kinematics.tool_pose(robot, data, q)
    return (float(np.linalg.norm(T2[:3, 3] - T[:3, 3])),
            float(np.linalg.norm(so3_log(np.ascontiguousarray(T2[:3, :3] @ T[:3, :3].T)))))


@pytest.mark.parametrize("name", ["ur5", "ur10", "panda", "iiwa"])
def test_cold_start_full_pose_succeeds(name):
    """Quick version of bench_ik's cold-start table: 40 targets, every one solved."""
    robot = load_arm(name)
    solver = _configured("sla")
    assert solver.restarts > 0
    data, pdata = ik_data(robot), kinematics.make_data(robot)
    rng = np.random.default_rng(2026)
    failures = []
    for _ in range(40):
        T = kinematics.tool_pose(robot, pdata, random_q(robot, rng))
        res = solver.solve(robot, PoseTarget(T[:3, 3], T[:3, :3]), random_q(robot, rng),
                           data=data)
        ep, er = _pose_error(robot, pdata, res.q, T)
        if not (res.success and ep < 1e-10 and er < 1e-10 and robot.within_limits(res.q)):
            failures.append(res.message)
    assert not failures, failures


def test_a_target_with_a_joint_at_its_limit_is_solved_from_a_clipped_lm_solution():
    """Panda target whose configuration has the elbow (joint 4) 1e-4 rad from its limit (found
    by a 3000-target cold-start run): every LM phase ends just beyond that limit; before, all
    101 starts were dropped and the best residual was 3.8e-7. An LM solution at most 0.05 rad
    outside is now clipped and finished by SLA, which moves along the self-motion inside."""
    robot = load_arm("panda")
    q_true = np.array([-2.256193809924803, -1.7462974729408016, 2.490519682504734,
                       -3.071749232838985, 1.3176920364873044, 0.16944648378916827,
                       1.4277089932491003])
    start = np.array([1.4539907093113267, 0.434189368900626, -0.2976174224394881,
                      -1.295516959647569, -2.6127856453071896, 1.8634626127108223,
                      2.693198922175942])
    data, pdata = ik_data(robot), kinematics.make_data(robot)
    assert q_true[3] - robot.lower[3] < 2e-4
    T = kinematics.tool_pose(robot, pdata, q_true)
    res = _configured("sla").solve(robot, PoseTarget(T[:3, 3], T[:3, :3]), start, data=data)
    ep, er = _pose_error(robot, pdata, res.q, T)
    assert res.success and ep < 1e-10 and er < 1e-10 and robot.within_limits(res.q)


def test_lm_solutions_beyond_the_limits_are_repaired_along_the_self_motion():
    """A Panda target (found by a 500-target cold-start run) whose LM phases all end outside
    the limits — 66 of 100 by more than 0.05 rad — and whose clipped copies SLA cannot finish:
    101 starts failed with residual 3.6e-7. limit_repair slides such a solution (at most 0.3 rad
    outside, from the 8th start on) along the task's null space into the limits."""
    robot = load_arm("panda")
    q_true = np.array([0.18275488066750079, -1.4361047477261961, 2.09943538097532,
                       -2.863907892770946, -2.001941531466999, 3.541832890194195,
                       0.35639556492544955])
    start = np.array([1.0140399941090883, 1.1316917474373898, 0.9535427784409962,
                      -1.7389981931606289, 0.24916442722878251, 1.4847839021444547,
                      0.4472876365345759])
    data, pdata = ik_data(robot), kinematics.make_data(robot)
    T = kinematics.tool_pose(robot, pdata, q_true)
    solver = _configured("sla")
    res = solver.solve(robot, PoseTarget(T[:3, 3], T[:3, :3]), start, data=data)
    ep, er = _pose_error(robot, pdata, res.q, T)
    assert res.success and ep < 1e-10 and er < 1e-10 and robot.within_limits(res.q)


def test_local_solve_alone_often_fails_from_cold_starts():
    """The restarts are what makes the difference (the test above could not fail otherwise)."""
    robot = load_arm("ur5")
    pdata = kinematics.make_data(robot)
    rng = np.random.default_rng(2026)
    ok = 0
    for _ in range(20):
        T = kinematics.tool_pose(robot, pdata, random_q(robot, rng))
        ok += SLA(restarts=0).solve(robot, PoseTarget(T[:3, 3], T[:3, :3]),
                                   random_q(robot, rng)).success
    assert ok < 20


def test_unreachable_target_reports_the_best_residual():
    robot = load_arm("ur5")
    solver = SLA(restarts=10)
    res = solver.solve(robot, PoseTarget(np.array([3.0, 0.0, 0.5]), np.eye(3)), np.zeros(6))
    assert not res.success
    assert "unreachable: residual" in res.message
    assert "best of 11 start(s)" in res.message
    # the best residual found is at least the distance beyond the reach (≈ 1 m for the UR5)
    assert 1.5 < res.residual < 3.0 and robot.within_limits(res.q)
    base = SLA(restarts=0).solve(robot, PoseTarget(np.array([3.0, 0.0, 0.5]), np.eye(3)),
                                 np.zeros(6))
    assert res.residual <= base.residual + 1e-12


def test_time_budget_limits_the_restarts():
    robot = load_arm("ur5")
    res = SLA(restarts=100000, time_budget_s=0.05).solve(
        robot, PoseTarget(np.array([3.0, 0.0, 0.5]), np.eye(3)), np.zeros(6))
    assert not res.success
    tried = int(res.message.split("best of ")[1].split(" ")[0])
    assert 1 < tried < 100001


def test_lsm_restarts():
    robot = load_arm("ur5")
    pdata = kinematics.make_data(robot)
    rng = np.random.default_rng(7)
    T = kinematics.tool_pose(robot, pdata, random_q(robot, rng))
    target = PoseTarget(T[:3, 3], T[:3, :3])
    starts = [random_q(robot, rng) for _ in range(6)]
    plain = [LSM(restarts=0).solve(robot, target, s) for s in starts]
    restarted = [LSM(restarts=20).solve(robot, target, s) for s in starts]
    for p, r in zip(plain, restarted):
        assert r.success or not p.success
        if p.success:  # the start succeeded: the restarts do not change the answer
            np.testing.assert_array_equal(p.q, r.q)
    assert all(r.success for r in restarted)


def test_restart_results_are_deterministic():
    robot = load_arm("panda")
    pdata = kinematics.make_data(robot)
    rng = np.random.default_rng(3)
    T = kinematics.tool_pose(robot, pdata, random_q(robot, rng))
    s = random_q(robot, rng)
    a = SLA(restarts=50).solve(robot, PoseTarget(T[:3, 3], T[:3, :3]), s)
    b = SLA(restarts=50).solve(robot, PoseTarget(T[:3, 3], T[:3, :3]), s)
    np.testing.assert_array_equal(a.q, b.q)
    assert a.message == b.message


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31), n=st.integers(1, 9))
def test_halton_starts_are_inside_and_spread(seed, n):
    rng = np.random.default_rng(seed)
    lower = rng.uniform(-3, 0, n)
    upper = lower + rng.uniform(0.1, 6, n)
    lower[0], upper[-1] = -np.inf, np.inf  # unlimited sides
    pts = np.array([np.empty(n) for _ in range(64)])
    for i in range(64):
        halton_start(i + 1, lower, upper, seed, pts[i])
    # the documented box: an unlimited side spans 2π from the other one, or [−π, π]
    lo = np.where(np.isfinite(lower), lower, np.where(np.isfinite(upper), upper - 2 * np.pi,
                                                      -np.pi))
    hi = np.where(np.isfinite(upper), upper, lo + 2 * np.pi)
    assert np.all(pts >= lo - 1e-12) and np.all(pts <= hi + 1e-12)
    # spread: every joint's range is covered in each of its four quarters
    u = (pts - lo) / (hi - lo)
    for j in range(n):
        assert len(np.unique(np.floor(u[:, j] * 4))) == 4
    again = np.empty(n)
    halton_start(5, lower, upper, seed, again)
    np.testing.assert_array_equal(again, pts[4])


@settings(max_examples=50, deadline=None)
@given(q=st.lists(st.floats(-30, 30), min_size=6, max_size=6),
       ref=st.lists(st.floats(-6, 6), min_size=6, max_size=6))
def test_wrap_into_limits_keeps_the_pose(q, ref):
    """Whole-turn shifts into the limits keep the pose; among them the one nearest ``ref``."""
    robot = load_arm("ur5")
    data = kinematics.make_data(robot)
    q, ref = np.array(q), np.array(ref)
    w, excess = wrap_into_limits(q, robot.lower, robot.upper, ik_data(robot).period, ref)
    assert excess == 0.0 and robot.within_limits(w)  # UR5 ranges are ≥ 2π: always possible
    np.testing.assert_allclose(kinematics.tool_pose(robot, data, w),
                               kinematics.tool_pose(robot, data, q), atol=1e-9)
    for shift in (-2 * np.pi, 2 * np.pi):  # no other fitting shift is nearer the reference
        other = w + shift
        fits = (other >= robot.lower) & (other <= robot.upper)
        assert np.all(np.abs(w - ref)[fits] <= np.abs(other - ref)[fits] + 1e-9)


def test_compiled_urdf_tracking_matches_per_sample_solves():
    """solve_sequence on a URDF chain (one compiled call) against solve() sample by sample."""
    robot = load_arm("ur5")
    data, pdata = ik_data(robot), kinematics.make_data(robot)
    q0 = np.array([0.3, -1.0, 1.2, -0.5, 0.8, 0.2])
    qs = q0 + np.linspace(0, 0.3, 12)[:, None] * np.array([1, 0.5, -0.3, 0.2, 0.1, -0.4])
    poses = np.array([kinematics.tool_pose(robot, pdata, q) for q in qs])
    samples = TaskSamples("walk", np.arange(12.0), poses[:, :3, 3].copy(), np.zeros((12, 3)),
                          np.zeros((12, 3)), poses[:, :3, :3].copy(), False)
    solver = _configured("sla")
    batch = solver.solve_sequence(robot, samples, 0, q0, data)
    assert batch is not None
    start = q0
    for k, res in enumerate(batch):
        one = solver.solve(robot, samples.target(k), start, start, data=data)
        np.testing.assert_allclose(res.q, one.q, atol=1e-12)
        assert res.success and one.success
        start = one.q
    tr = track(robot, solver, samples, q0, data=data)
    assert tr.success.all()


def test_tracking_crosses_a_singular_fold_without_a_full_turn():
    """A UR10 walk (found by bench_ik) whose tracked solution reaches a singular fold of its
    branch at sample 93 (the local solve stalls there): the LM fallback from the previous
    solution (and from both sides of it along J's worst direction) finds the nearest branch.
    Every sample is solved (checked by FK), and no joint moves more than 0.5 rad between
    samples (before: a restart far away, wrapped a full turn: 6.4 rad)."""
    from benchmarks._ik_global import walk

    robot = load_arm("ur10")
    data, pdata = ik_data(robot), kinematics.make_data(robot)
    qs = walk(robot, 100, np.random.default_rng(1))
    poses = np.array([kinematics.tool_pose(robot, pdata, q) for q in qs])
    samples = TaskSamples("walk", np.arange(100.0), poses[:, :3, 3].copy(), np.zeros((100, 3)),
                          np.zeros((100, 3)), poses[:, :3, :3].copy(), False)
    tr = track(robot, _configured("sla"), samples, qs[0], multistart=0, data=data)
    assert tr.success.all()
    for q, T in zip(tr.q, poses):
        T2 = kinematics.tool_pose(robot, pdata, q)
        assert np.linalg.norm(T2[:3, 3] - T[:3, 3]) < 1e-9
        assert np.linalg.norm(so3_log(np.ascontiguousarray(T2[:3, :3] @ T[:3, :3].T))) < 1e-9
    assert np.abs(np.diff(tr.q, axis=0)).max() < 0.5
    local = _configured("sla")
    local.restarts = 0        # the local method alone stalls at the fold
    assert not track(robot, local, samples, qs[0], multistart=0, data=data).success.all()


def _plate_task(name, robot):
    """(the plate task's samples, the robot config's seed) of a built-in robot."""
    from flexarm.pipeline.tasks.build import task_from_config

    from .conftest import robot_config

    rcfg = robot_config(name)
    tcfg = yaml.safe_load((CONFIGS.parent / "task" / "plate.yaml").read_text())
    tcfg = {k: v for k, v in tcfg.items() if not (isinstance(v, str) and v.startswith("${"))}
    return (task_from_config(tcfg, rcfg.get("workpieces")),
            robot.from_display_units(np.array(rcfg["seed"], float)))


def test_tracking_calls_every_plugin_through_solve_from(robots):
    """One call path: tracking calls ``solve_from`` of every plugin (the protocol's default
    calls the required ``solve``, as for a third-party class the registry completed); the sla
    plugin's ``solve_from`` passes ``tracking`` from the second sample on."""
    from flexarm.pipeline.protocols import PositionIKDefaults

    calls = []

    class ThirdParty(PositionIKDefaults):       # only the required method, per sample
        def solve(self, robot, target, q_start, q_previous=None):
            calls.append("solve")
            return SLA(restarts=4).solve(robot, target, q_start, q_previous)

    class Tracked(SLA):
        def solve_sequence(self, *args, **kwargs):
            return None                       # the per-sample path

        def solve(self, robot, target, q_start, q_previous=None, data=None, local_first=False,
                  tracking=False):
            calls.append((local_first, tracking))
            return super().solve(robot, target, q_start, q_previous, data=data,
                                 local_first=local_first, tracking=tracking)

    robot = robots["puma560"]
    samples, seed = _plate_task("puma560", robot)
    assert track(robot, ThirdParty(), samples, seed, multistart=0).success.all()
    assert calls == ["solve"] * len(samples)
    calls.clear()
    assert track(robot, Tracked(restarts=4), samples, seed).success.all()
    later = len(samples) - 1                   # sample 0 (and its multistart) come first
    assert all(first for first, _ in calls)    # local first at every sample
    assert not any(t for _, t in calls[:-later]) and all(t for _, t in calls[-later:])
    with pytest.raises(TypeError, match="PositionIKDefaults"):
        track(robot, object(), samples, seed)


# ------------------------------------------------------------------ config contract
@pytest.mark.parametrize("name", ["sla", "lsm", "complex"])
def test_instantiate_builds_every_ik_config(name):
    node = yaml.safe_load((CONFIGS / f"{name}.yaml").read_text())
    plugin = _configured(name)
    assert isinstance(plugin, IKPlugin)
    for key, value in node.items():
        if key != "_target_":
            assert getattr(plugin, key) == value, key


def test_build_ik_reads_the_options_from_the_plugin(robots):
    robot = robots["t3r3"]
    cfg = yaml.safe_load((CONFIGS / "sla.yaml").read_text())
    cfg.update(seed=[0, 30, -60, 0, 0, 0], multistart=2, restarts=7, time_budget_s=0.5)
    solver, opts = build_ik(cfg, robot)
    assert solver.restarts == 7 and solver.time_budget_s == 0.5 and opts.multistart == 2
    np.testing.assert_allclose(opts.seed, np.radians([0, 30, -60, 0, 0, 0]))
    for key, bad in (("restarts", -1), ("restarts", 1.5), ("time_budget_s", 0),
                     ("restart_seed", "x")):
        with pytest.raises(ConfigError, match=f"ik.{key}"):
            build_ik({**cfg, key: bad}, robot)


def test_no_ability_probing_in_the_ik_area():
    root = Path(__file__).resolve().parents[1]
    for folder in ("pipeline/ik", "plugins/ik"):
        for path in (root / folder).glob("*.py"):
            text = path.read_text()
            assert "hasattr(" not in text, path
            assert "getattr(" not in text or path.name == "constraints.py", path  # hook import


@pytest.mark.parametrize("name", ["t3r3", "puma560", "cesar7"])
def test_tracking_results_are_those_of_the_local_method(robots, name):
    """Tracking tries the local solve first at every sample: with restarts configured, a task
    the local method solves gives bit-identical joint values (the experiments' results)."""
    robot = robots[name]
    samples, seed = _plate_task(name, robot)
    local = track(robot, SLA(restarts=0), samples, seed)
    configured = track(robot, _configured("sla"), samples, seed)
    assert local.success.all()
    np.testing.assert_array_equal(configured.q, local.q)
    np.testing.assert_array_equal(configured.success, local.success)
    # sample 0 may explain differently how the seed fared (its restarts); the rest is equal
    assert configured.messages[1:] == local.messages[1:]
