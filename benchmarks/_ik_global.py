"""Cold-start and warm-tracking full-pose IK on URDF arms (issue 11), for bench_ik.

Cold start: targets are the tool poses of random configurations inside the limits, each solved
from an independent random start inside the limits; ``ik=sla`` as configured in
``configs/ik/sla.yaml`` (restarts, built with ``hydra.utils.instantiate``) against the Robotics
Toolbox C++ ``ik_LM`` with its own random restarts (``slimit=100``, ``ilimit=30``). Warm
tracking: smooth joint-space walks (0.02 rad steps), their tool poses solved each from the
previous solution (sla through ``pipeline.ik.tracking.track``, one compiled call per walk;
ik_LM with ``q0`` = the previous solution). Success is our own check (‖Δp‖, ‖log(R Rₜᵀ)‖ < 1e-10 by
Pinocchio FK, limits hold) for both.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np
import yaml

from flexarm.pipeline.ik.data import ik_data
from flexarm.pipeline.ik.tracking import track
from flexarm.pipeline.protocols import PoseTarget
from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.pipeline.tasks.samples import TaskSamples

ROOT = Path(__file__).resolve().parents[1]


def iiwa_source() -> str | None:
    """The KUKA LBR iiwa 14 URDF of rtb-data (installed with the bench extra), or None."""
    try:
        import rtbdata
    except ImportError:
        return None
    path = (Path(rtbdata.__file__).parent / "xacro" / "kuka_description" / "kuka_lbr_iiwa" /
            "urdf" / "lbr_iiwa_14_r820.urdf")
    return str(path) if path.is_file() else None


def urdf_arms() -> dict:
    """The arms of the cold-start table: name → RobotModel."""
    out = {n: robot_from_config({"kind": "urdf", "source": f"example_robot_data:{n}"})
           for n in ("ur5", "ur10", "panda")}
    src = iiwa_source()
    if src is not None:
        out["iiwa"] = robot_from_config({"kind": "urdf", "source": src, "name": "iiwa14"})
    return out


def configured_sla():
    """``ik=sla`` exactly as configs/ik/sla.yaml builds it (hydra.utils.instantiate)."""
    from hydra.utils import instantiate

    return instantiate(yaml.safe_load((ROOT / "configs" / "ik" / "sla.yaml").read_text()),
                       _convert_="all")


def _box(robot):
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    return lo, hi


def cold_cases(robot, count: int, rng) -> list[tuple[np.ndarray, np.ndarray]]:
    """(target pose (4, 4), start (n,)) pairs: FK of random q inside the limits, random
    starts inside the limits."""
    data = kinematics.make_data(robot)
    lo, hi = _box(robot)
    return [(kinematics.tool_pose(robot, data, rng.uniform(lo, hi)), rng.uniform(lo, hi))
            for _ in range(count)]


def _ok(robot, data, q, T, tol) -> bool:
    from flexarm.pipeline.ik.so3 import so3_log

    T2 = kinematics.tool_pose(robot, data, np.asarray(q, float))
    return bool(np.linalg.norm(T2[:3, 3] - T[:3, 3]) < tol and
                np.linalg.norm(so3_log(np.ascontiguousarray(T2[:3, :3] @ T[:3, :3].T))) < tol
                and robot.within_limits(q))


def _stats(times: list[float], ok: int, n: int) -> dict:
    t = np.array(times)
    return {"success": ok / n, "median_s": float(np.median(t)),
            "p95_s": float(np.percentile(t, 95)), "n": n}


def cold_start(robot, bot, count: int, rng, tol: float) -> dict:
    """sla (configured) and rtb ik_LM on the same cold-start cases."""
    cases = cold_cases(robot, count, rng)
    data = kinematics.make_data(robot)
    sla, ikd = configured_sla(), ik_data(robot)
    target = lambda T: PoseTarget(T[:3, 3].copy(), T[:3, :3].copy())  # noqa: E731
    sla.solve(robot, target(cases[0][0]), cases[0][1], data=ikd)  # warm-up (JIT)
    bot.ik_LM(cases[0][0], q0=cases[0][1], ilimit=30, slimit=100, tol=1e-22, joint_limits=True)
    out = {}
    times, ok = [], 0
    for T, s in cases:
        t0 = time.perf_counter()
        res = sla.solve(robot, target(T), s, data=ikd)
        times.append(time.perf_counter() - t0)
        ok += res.success and _ok(robot, data, res.q, T, tol)
    out["sla"] = _stats(times, ok, count)
    times, ok = [], 0
    for T, s in cases:
        t0 = time.perf_counter()
        sol = bot.ik_LM(T, q0=s, ilimit=30, slimit=100, tol=1e-22, joint_limits=True)
        times.append(time.perf_counter() - t0)
        ok += bool(sol.success) and _ok(robot, data, sol.q, T, tol)
    out["rtb_ik_LM_cpp"] = _stats(times, ok, count)
    return out


def walk(robot, count: int, rng, step: float = 0.02) -> np.ndarray:
    """A smooth random walk (count, n) inside the limits, ``step`` rad (m) per joint and step."""
    lo, hi = _box(robot)
    q = np.empty((count, robot.n))
    q[0] = lo + (hi - lo) * (0.3 + 0.4 * rng.random(robot.n))
    direction = rng.normal(size=robot.n)
    for k in range(1, count):
        direction = 0.9 * direction + 0.1 * rng.normal(size=robot.n)
        nxt = q[k - 1] + step * direction / np.linalg.norm(direction) * np.sqrt(robot.n)
        out = (nxt < lo) | (nxt > hi)
        direction[out] *= -1.0
        q[k] = np.clip(nxt, lo, hi)
    return q


def _walk_samples(robot, data, count: int, rng):
    """(joint walk (count, n), its tool poses (count, 4, 4), TaskSamples of the poses)."""
    qs = walk(robot, count, rng)
    poses = np.array([kinematics.tool_pose(robot, data, q) for q in qs])
    samples = TaskSamples("walk", np.arange(count, dtype=float), poses[:, :3, 3].copy(),
                          np.zeros((count, 3)), np.zeros((count, 3)), poses[:, :3, :3].copy(),
                          False)
    return qs, poses, samples


def _rtb_track(bot, poses, q0):
    """ik_LM along ``poses``, each from the previous solution: the solutions."""
    q, sols = q0, []
    for T in poses:
        sol = bot.ik_LM(T, q0=q, ilimit=30, slimit=100, tol=1e-22, joint_limits=True)
        if sol.success:
            q = sol.q
        sols.append(sol)
    return sols


def warm_tracking(robot, bot, count: int, rng, tol: float, repeats: int, walks: int = 1) -> dict:
    """Per-point time of tracking ``walks`` smooth paths of ``count`` points, each point from
    the previous solution: sla (track, one compiled call per path) and rtb ik_LM (q0 = the
    previous solution). Per path the median over ``repeats`` of its time; reported: the total
    over the paths per point, and each path's ratio (a path that crosses a singular fold costs
    restarts: one path alone is a noisy measure)."""
    data = kinematics.make_data(robot)
    sla, ikd = configured_sla(), ik_data(robot)
    t_sla, t_rtb, ok_sla, ok_rtb, ratios = 0.0, 0.0, 0, 0, []
    for _ in range(walks):
        qs, poses, samples = _walk_samples(robot, data, count, rng)
        track(robot, sla, samples, qs[0], multistart=0, data=ikd)  # warm-up
        times = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            tr = track(robot, sla, samples, qs[0], multistart=0, data=ikd)
            times.append(time.perf_counter() - t0)
        a = statistics.median(times)
        ok_sla += sum(_ok(robot, data, tr.q[k], poses[k], tol) and tr.success[k]
                      for k in range(count))
        times = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            sols = _rtb_track(bot, poses, qs[0])
            times.append(time.perf_counter() - t0)
        b = statistics.median(times)
        ok_rtb += sum(bool(s.success) and _ok(robot, data, s.q, poses[k], tol)
                      for k, s in enumerate(sols))
        t_sla, t_rtb = t_sla + a, t_rtb + b
        ratios.append(a / b)
    n = walks * count
    return {"sla": {"median_s_per_point": t_sla / n, "success": ok_sla / n, "n": n,
                    "walk_ratios": ratios},
            "rtb_ik_LM_cpp": {"median_s_per_point": t_rtb / n, "success": ok_rtb / n, "n": n}}
