"""Warm IK against the Robotics Toolbox C++ ``ets.ik_LM`` on a prebuilt ETS (issue 23), for bench_ik.

Two measures, both timed in interleaved rounds (:func:`interleaved`: median thread CPU time per
round, which a loaded shared machine disturbs far less than wall time; wall medians beside):

- tracking per point: the seed tasks (T3R3 plate, PUMA-560 and Stanford stepped shaft; position
  only), every point from the previous solution. sla: the prepared compiled path
  (:meth:`~plugins.ik.sla.SLA.prepare`, one call for the whole task, minimum movement from
  the previous point) and ``track()`` (per point of the whole call, whose first sample is
  solved from the seed with the multi-start search; ``stored_median_us``: the median a run
  stores in ``/kinematics/solve_time_s`` for samples 1…, wall time; ``first_sample_us``: the
  stored time of sample 0);
  ik_LM: one call per point, ``q0`` = its previous solution, position mask.
- warm full-pose solves on URDF arms: targets = FK of random q inside the limits, seeds =
  q + N(0, 0.1 rad) clipped into the limits; sla as configured (configs/ik/sla.yaml) through
  ``prepare().solve`` (one compiled call per target) and ``solve_batch`` (one for all); ik_LM
  one call per target.

Success is our own check for both (position within 1e-10 m, orientation within 1e-10 rad by
Pinocchio FK, limits hold). ik_LM's tolerance is on E = ½‖e‖², so 5e-21 ≙ ‖e‖ < 1e-10.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from flexarm.pipeline.ik.data import ik_data
from flexarm.pipeline.ik.so3 import so3_log
from flexarm.pipeline.ik.tracking import track
from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.pipeline.tasks.build import task_from_config

ROOT = Path(__file__).resolve().parents[1]
RTB_TOL = 5e-21  # ik_LM's E = ½‖e‖² for ‖e‖ = 1e-10
POSITION_MASK = np.array([1.0, 1.0, 1.0, 0.0, 0.0, 0.0])
TRACKING_TASKS = (("t3r3", "plate"), ("puma560", "stepped_shaft"), ("stanford", "stepped_shaft"))
WARM_ARMS = ("ur3", "ur5", "ur10", "panda", "iiwa", "xarm7", "z1")


def interleaved(fns: dict[str, Callable[[], Any]], repeats: int) -> dict[str, dict[str, float]]:
    """Median seconds per call of each function over ``repeats`` rounds that call every function
    once in turn (after one warm-up call each): {"cpu": thread CPU time, "wall": wall time}."""
    for fn in fns.values():
        fn()
    cpu: dict[str, list[float]] = {k: [] for k in fns}
    wall: dict[str, list[float]] = {k: [] for k in fns}
    for _ in range(repeats):
        for name, fn in fns.items():
            c0, w0 = time.thread_time(), time.perf_counter()
            fn()
            cpu[name].append(time.thread_time() - c0)
            wall[name].append(time.perf_counter() - w0)
    return {k: {"cpu": statistics.median(cpu[k]), "wall": statistics.median(wall[k])}
            for k in fns}


def rtb_dh_ets(robot):
    """The prebuilt rtb ETS of a DH robot (standard or modified, revolute or prismatic joints;
    base and tool folded in), FK checked against ours."""
    import roboticstoolbox as rtb

    dh = robot.dh
    modified = dh.convention == "modified"
    links = []
    for i in range(robot.n):
        kw = {"a": dh.a[i], "alpha": dh.alpha[i], "qlim": [robot.lower[i], robot.upper[i]]}
        if robot.revolute[i]:
            cls = rtb.RevoluteMDH if modified else rtb.RevoluteDH
            kw.update(d=dh.d[i], offset=dh.theta[i])
        else:
            cls = rtb.PrismaticMDH if modified else rtb.PrismaticDH
            kw.update(theta=dh.theta[i], offset=dh.d[i])
        links.append(cls(**kw))
    bot = rtb.DHRobot(links, base=robot.base, tool=robot.tool, name=robot.name)
    _check_fk(robot, bot)
    return bot.ets()


def _check_fk(robot, bot) -> None:
    q = np.clip(np.full(robot.n, 0.3), robot.lower, robot.upper)
    ours = kinematics.tool_pose(robot, kinematics.make_data(robot), q)
    if not np.allclose(bot.fkine(q).A, ours, atol=1e-12):
        raise AssertionError(f"{robot.name}: rtb FK differs from ours")


def _ok(robot, data, q, T, tol: float = 1e-10, pose: bool = True) -> bool:
    T2 = kinematics.tool_pose(robot, data, np.asarray(q, float))
    ok = np.linalg.norm(T2[:3, 3] - T[:3, 3]) < tol and robot.within_limits(q)
    if pose:
        ok = ok and np.linalg.norm(so3_log(np.ascontiguousarray(T2[:3, :3] @ T[:3, :3].T))) < tol
    return bool(ok)


def _task(name: str, task: str):
    rcfg = yaml.safe_load((ROOT / "configs" / "robot" / f"{name}.yaml").read_text())
    tcfg = yaml.safe_load((ROOT / "configs" / "task" / f"{task}.yaml").read_text())
    tcfg = {k: v for k, v in tcfg.items() if not (isinstance(v, str) and v.startswith("${"))}
    robot = robot_from_config(rcfg)
    return robot, task_from_config(tcfg, rcfg.get("workpieces")), \
        robot.from_display_units(np.array(rcfg["seed"], float))


def tracking_vs_rtb(name: str, task: str, sla, repeats: int) -> dict:
    """Per-point times (thread CPU; wall beside) of tracking ``task`` with ``robot``: sla
    prepared (one compiled call), sla ``track()`` (whole call per point, and the median it
    stores per sample) and ik_LM from the previous solution."""
    robot, samples, seed = _task(name, task)
    data = ik_data(robot)
    first = track(robot, sla, samples, seed, data=data)  # sample 0 and the warm-up
    q0 = first.q[0]
    pos = np.ascontiguousarray(samples.position[1:])
    rot = np.broadcast_to(np.eye(3), (len(pos), 3, 3))
    prepared = sla.prepare(robot, data, pose=False, local_first=True, tracking=True)
    ets = rtb_dh_ets(robot)
    goals = [np.block([[np.eye(3), p[:, None]], [np.zeros((1, 3)), np.ones((1, 1))]]) for p in pos]
    last: dict = {}

    def rtb_track():
        q, sols = q0, []
        for T in goals:
            sol = ets.ik_LM(T, q0=q, ilimit=30, slimit=100, tol=RTB_TOL, mask=POSITION_MASK)
            if sol.success:
                q = sol.q
            sols.append(sol)
        last["rtb"] = sols

    stored_times: list[float] = []  # median stored time of samples 1… per track() call
    first_times: list[float] = []  # stored time of sample 0 (from the seed, multi-start)

    def stored():
        times_s = track(robot, sla, samples, seed, data=data).solve_time_s
        stored_times.append(float(np.median(times_s[1:])))
        first_times.append(float(times_s[0]))

    times = interleaved({
        "sla_prepared": lambda: last.__setitem__("sla", prepared.track(pos, rot, q0)),
        "sla_track": stored,
        "rtb_ik_LM_cpp": rtb_track}, repeats)
    kin = kinematics.make_data(robot)
    n = len(goals)
    ok_sla = sum(bool(s) and _ok(robot, kin, q, T, pose=False)
                 for q, s, T in zip(last["sla"].q, last["sla"].success, goals))
    ok_rtb = sum(bool(s.success) and _ok(robot, kin, s.q, T, pose=False)
                 for s, T in zip(last["rtb"], goals))
    per = {k: {"cpu_us": 1e6 * v["cpu"] / n, "wall_us": 1e6 * v["wall"] / n}
           for k, v in times.items()}
    return {"n": n,
            "sla_prepared": {**per["sla_prepared"], "success": ok_sla / n,
                             "iterations": float(np.mean(last["sla"].iterations))},
            "sla_track": {**per["sla_track"],
                          "stored_median_us": 1e6 * float(np.median(stored_times)),
                          "first_sample_us": 1e6 * float(np.median(first_times))},
            "rtb_ik_LM_cpp": {**per["rtb_ik_LM_cpp"], "success": ok_rtb / n,
                              "iterations": float(np.mean([s.iterations for s in last["rtb"]]))}}


def warm_arm(name: str):
    """A URDF arm of the warm table (iiwa from rtb-data, the others from example-robot-data)."""
    from benchmarks._ik_global import iiwa_source

    if name == "iiwa":
        src = iiwa_source()
        if src is None:
            return None
        return robot_from_config({"kind": "urdf", "source": src, "name": "iiwa14"})
    source = {"ur3": "ur3_robot"}.get(name, name)  # ur3.urdf of the wheel is a xacro template
    return robot_from_config({"kind": "urdf", "source": f"example_robot_data:{source}",
                              "name": name})


def warm_solves(robot, ets, sla, count: int, rng, repeats: int) -> dict:
    """Per-solve times of warm full-pose solves (seed = solution + N(0, 0.1 rad))."""
    kin = kinematics.make_data(robot)
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    qs = rng.uniform(lo, hi, size=(count, robot.n))
    poses = np.array([kinematics.tool_pose(robot, kin, q) for q in qs])
    seeds = np.clip(qs + rng.normal(scale=0.1, size=qs.shape), robot.lower, robot.upper)
    pos = np.ascontiguousarray(poses[:, :3, 3])
    rot = np.ascontiguousarray(poses[:, :3, :3])
    prepared = sla.prepare(robot, ik_data(robot), pose=True)
    last: dict = {}

    def one_by_one():
        last["sla"] = [prepared.solve(pos[k], rot[k], seeds[k]) for k in range(count)]

    def rtb():
        last["rtb"] = [ets.ik_LM(poses[k], q0=seeds[k], ilimit=30, slimit=100, tol=RTB_TOL)
                       for k in range(count)]

    times = interleaved({
        "sla_prepared": one_by_one,
        "sla_batch": lambda: last.__setitem__("batch", prepared.solve_batch(pos, rot, seeds)),
        "rtb_ik_LM_cpp": rtb}, repeats)
    per = {k: {"cpu_us": 1e6 * v["cpu"] / count, "wall_us": 1e6 * v["wall"] / count}
           for k, v in times.items()}
    ok_sla = sum(bool(r.success[0]) and _ok(robot, kin, r.q[0], T)
                 for r, T in zip(last["sla"], poses))
    ok_batch = sum(bool(s) and _ok(robot, kin, q, T)
                   for q, s, T in zip(last["batch"].q, last["batch"].success, poses))
    ok_rtb = sum(bool(s.success) and _ok(robot, kin, s.q, T) for s, T in zip(last["rtb"], poses))
    return {"n": count,
            "sla_prepared": {**per["sla_prepared"], "success": ok_sla / count,
                             "iterations": float(np.median([r.iterations[0]
                                                            for r in last["sla"]]))},
            "sla_batch": {**per["sla_batch"], "success": ok_batch / count},
            "rtb_ik_LM_cpp": {**per["rtb_ik_LM_cpp"], "success": ok_rtb / count,
                              "iterations": float(np.median([s.iterations
                                                             for s in last["rtb"]]))}}
