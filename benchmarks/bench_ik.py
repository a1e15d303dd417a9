"""Position-IK benchmark (the study's Table 2.7): time per solution, iterations and success.

Run: ``.venv/bin/python -m benchmarks.bench_ik [--quick]``. Side by side in one run:

1. tracking the plate task (40 weld points) with sla, lsm (and complex on a few points), per
   robot (T3R3, PUMA-560): median time per point;
2. random reachable full-pose targets of the PUMA-560 (DH) and the Panda (URDF), each seeded
   near its answer (q_true + N(0, 0.05 rad) inside the limits): sla, lsm, a Pinocchio
   damped-least-squares loop, and the Robotics Toolbox ``ikine_LM`` (Python) and ``ik_LM``
   (C++) on the same arm (PUMA: an rtb DHRobot from our DH table; Panda: an rtb ETS robot from
   the serial chain Pinocchio loaded, FK checked equal). Success = our own check:
   ‖Δp‖ < 1e-10 m and ‖log(R Rₜᵀ)‖ < 1e-10 rad by Pinocchio FK, and the joint limits hold;
3. cold-start full-pose IK (issue 11) on ur5, ur10, panda and a KUKA iiwa 14 (rtb-data URDF):
   random reachable targets from random starts inside the limits, ``ik=sla`` as configured
   (restarts) against rtb ``ik_LM`` with its restarts (success, median, p95, ratio), and warm
   tracking of five smooth paths from the previous solution (see benchmarks/_ik_global.py);
4. warm IK against rtb's C++ ``ets.ik_LM`` on a prebuilt ETS (issue 23, benchmarks/_ik_warm.py):
   tracking per point on the seed tasks (T3R3 plate, PUMA-560 and Stanford stepped shaft), each
   point from its previous solution, and warm full-pose solves (seed = solution + N(0, 0.1 rad))
   on ur3, ur5, ur10, panda, iiwa, xarm7 and z1; interleaved rounds, medians.

Figures go to runs/bench/ik.json (medians, ratios against rtb ik_LM (C++) and sla, machine facts).
"""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path

import numpy as np
import pinocchio as pin
import yaml

from benchmarks._cli import bench_settings
from benchmarks._ik_global import cold_start, configured_sla, urdf_arms, warm_tracking
from benchmarks._ik_warm import (TRACKING_TASKS, WARM_ARMS, tracking_vs_rtb, warm_arm,
                                 warm_solves)
from benchmarks._util import fmt_time, machine, print_table, write_results
from flexarm.pipeline.ik.chain import chain_arrays
from flexarm.pipeline.ik.so3 import so3_log
from flexarm.pipeline.ik.tracking import track
from flexarm.pipeline.protocols import PoseTarget
from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.pipeline.tasks.build import task_from_config
from flexarm.plugins.ik.complex import Complex
from flexarm.plugins.ik.lsm import LSM
from flexarm.plugins.ik.sla import SLA

ROOT = Path(__file__).resolve().parents[1]
TOL = 1e-10


def robot_cfg(name: str) -> dict:
    return yaml.safe_load((ROOT / "configs" / "robot" / f"{name}.yaml").read_text())


def plate_samples(rcfg: dict):
    tcfg = yaml.safe_load((ROOT / "configs" / "task" / "plate.yaml").read_text())
    tcfg = {k: v for k, v in tcfg.items() if not (isinstance(v, str) and v.startswith("${"))}
    return task_from_config(tcfg, rcfg.get("workpieces"))


# ------------------------------------------------------------------ peers
def rtb_puma(robot):
    """The PUMA-560 of our DH table as a Robotics Toolbox DHRobot (modified convention)."""
    import roboticstoolbox as rtb

    dh = robot.dh
    links = [rtb.RevoluteMDH(a=dh.a[i], alpha=dh.alpha[i], d=dh.d[i], offset=dh.theta[i],
                             qlim=[robot.lower[i], robot.upper[i]]) for i in range(robot.n)]
    return rtb.DHRobot(links, name="puma560_flexarm")


def rtb_chain(robot):
    """A URDF robot's serial chain (as Pinocchio loaded it) as a Robotics Toolbox ETS robot:
    joint placements, axis-aligned joints with our limits, then the last link frame and tool."""
    import roboticstoolbox as rtb
    from spatialmath import SE3

    placements, axes, prismatic, fplace = chain_arrays(robot)
    ets = rtb.ETS()
    for i in range(robot.n):
        k = int(np.argmax(np.abs(axes[i])))
        if abs(abs(axes[i, k]) - 1.0) > 1e-12:
            raise ValueError(f"{robot.name}: joint {i + 1} axis {axes[i]} is not along x/y/z")
        joint = (rtb.ET.tx, rtb.ET.ty, rtb.ET.tz)[k] if prismatic[i] else \
            (rtb.ET.Rx, rtb.ET.Ry, rtb.ET.Rz)[k]
        ets *= rtb.ET.SE3(SE3(placements[i], check=False))
        ets *= joint(qlim=[robot.lower[i], robot.upper[i]], flip=bool(axes[i, k] < 0))
    ets *= rtb.ET.SE3(SE3(fplace[robot.n] @ robot.tool, check=False))
    return rtb.Robot(ets, name=f"{robot.name}_flexarm")


def pin_dls(robot, target: PoseTarget, q0: np.ndarray, damping: float = 1e-12,
            max_iter: int = 100):
    """Pinocchio damped least squares (CLIK) on the tool frame, joint limits by clamping."""
    model = robot.pin_model
    data = model.createData()
    fid = robot.link_frame_ids[-1]
    tool = pin.SE3(robot.tool[:3, :3], robot.tool[:3, 3])
    goal = pin.SE3(target.rotation, target.position)
    q = q0.copy()
    for it in range(max_iter):
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacement(model, data, fid)
        cur = data.oMf[fid] * tool
        err_pos = cur.translation - goal.translation
        err_rot = pin.log3(cur.rotation @ goal.rotation.T)
        if max(np.linalg.norm(err_pos), np.linalg.norm(err_rot)) < TOL:
            return q, it
        J = pin.computeFrameJacobian(model, data, q, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        r = data.oMf[fid].rotation @ robot.tool[:3, 3]
        J[:3] += np.cross(J[3:].T, r).T
        e = np.concatenate([err_pos, err_rot])
        dq = -J.T @ np.linalg.solve(J @ J.T + damping * np.eye(6), e)
        q = np.clip(q + dq, robot.lower, robot.upper)
    return q, max_iter


def check(robot, data, q, target) -> bool:
    T = kinematics.tool_pose(robot, data, q)
    ok_p = np.linalg.norm(T[:3, 3] - target.position) < TOL
    ok_r = np.linalg.norm(so3_log(np.ascontiguousarray(T[:3, :3] @ target.rotation.T))) < TOL
    return bool(ok_p and ok_r and robot.within_limits(q))


def random_cases(robot, count: int, rng):
    data = kinematics.make_data(robot)
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    cases = []
    for _ in range(count):
        q = rng.uniform(lo, hi)
        T = kinematics.tool_pose(robot, data, q)
        seed = np.clip(q + rng.normal(size=robot.n) * 0.05, robot.lower, robot.upper)
        cases.append((PoseTarget(T[:3, 3], T[:3, :3]), seed))
    return cases


def run_method(robot, cases, solve) -> dict:
    data = kinematics.make_data(robot)
    solve(*cases[0])  # warm-up (JIT)
    times, iters, ok = [], [], 0
    for target, seed in cases:
        t0 = time.perf_counter()
        q, it = solve(target, seed)
        times.append(time.perf_counter() - t0)
        iters.append(it)
        ok += check(robot, data, q, target)
    return {"median_s": statistics.median(times), "iterations": statistics.median(iters),
            "success": ok / len(cases), "n": len(cases)}


def random_targets(name: str, robot, count: int, rng) -> dict:
    cases = random_cases(robot, count, rng)
    sla, lsm = SLA(), LSM()
    methods = {
        "sla": lambda t, s: (lambda r: (r.q, r.iterations))(sla.solve(robot, t, s)),
        "lsm": lambda t, s: (lambda r: (r.q, r.iterations))(lsm.solve(robot, t, s)),
        "pinocchio_dls": lambda t, s: pin_dls(robot, t, s),
    }
    bot = rtb_puma(robot) if robot.dh is not None else rtb_chain(robot)
    q_chk = cases[0][1]
    assert np.allclose(bot.fkine(q_chk).A, kinematics.tool_pose(robot, kinematics.make_data(robot),
                                                                  q_chk), atol=1e-12)

    def rtb_c(t, s):
        Tep = np.eye(4)
        Tep[:3, :3], Tep[:3, 3] = t.rotation, t.position
        sol = bot.ik_LM(Tep, q0=s, ilimit=100, slimit=1, tol=1e-22, joint_limits=True)
        return np.asarray(sol.q), int(sol.iterations)

    def rtb_py(t, s):
        import spatialmath as sm

        sol = bot.ikine_LM(sm.SE3(np.block([[t.rotation, t.position[:, None]],
                                            [np.zeros((1, 3)), np.ones((1, 1))]]), check=False),
                           q0=s, ilimit=100, slimit=1, tol=1e-22, joint_limits=True)
        return np.asarray(sol.q), int(sol.iterations)

    methods["rtb_ik_LM_cpp"] = rtb_c
    methods["rtb_ikine_LM_python"] = rtb_py
    out = {}
    for m, fn in methods.items():
        sub = cases if m != "rtb_ikine_LM_python" else cases[: max(20, len(cases) // 10)]
        out[m] = run_method(robot, sub, fn)
    return out


def tracking(name: str, complex_points: int) -> dict:
    rcfg = robot_cfg(name)
    robot = robot_from_config(rcfg)
    samples = plate_samples(rcfg)
    seed = robot.from_display_units(np.array(rcfg["seed"], float))
    out = {}
    for m, solver in (("sla", SLA()), ("lsm", LSM())):
        track(robot, solver, samples, seed)  # warm-up
        runs = [track(robot, solver, samples, seed) for _ in range(5)]
        per_point = [statistics.median(r.solve_time_s[1:]) for r in runs]
        r = runs[0]
        out[m] = {"median_s_per_point": statistics.median(per_point),
                  "total_s": statistics.median([float(x.solve_time_s.sum()) for x in runs]),
                  "iterations": float(np.median(r.iterations)), "success": float(r.success.mean()),
                  "n": len(samples)}
    # the complex method on the first points only (it is slow, as in the study)
    sub = type(samples)(samples.name, samples.t[:complex_points], samples.position[:complex_points],
                        samples.velocity[:complex_points], samples.acceleration[:complex_points],
                        None if samples.rotation is None else samples.rotation[:complex_points],
                        samples.timed)
    r = track(robot, Complex(), sub, seed, multistart=0)
    out["complex"] = {"median_s_per_point": float(np.median(r.solve_time_s)),
                      "iterations": float(np.median(r.iterations)),
                      "success": float(r.success.mean()), "n": len(sub)}
    return out


def _vs_rtb_rows(table: dict, methods: tuple[str, ...]) -> list[list]:
    """Table rows of section 4: CPU and wall µs, iterations, success, CPU ratio to ik_LM."""
    rows = []
    for key, res in table.items():
        base = res["rtb_ik_LM_cpp"]["cpu_us"]
        for m in methods:
            v = res[m]
            rows.append([key, m, res["n"], f"{v['cpu_us']:.1f}", f"{v['wall_us']:.1f}",
                         f"{v.get('iterations', float('nan')):.2f}",
                         f"{100 * v['success']:.1f}%" if "success" in v else "",
                         f"{v['cpu_us'] / base:.2f}"])
    return rows


def warm_vs_rtb(results: dict, quick: bool, rng) -> None:
    """Section 4: tracking per point and warm full-pose solves against ets.ik_LM (issue 23)."""
    sla = configured_sla()
    repeats = 3 if quick else 7
    header = ["case", "method", "n", "CPU µs", "wall µs", "iters", "success", "× rtb (CPU)"]
    load = os.getloadavg()[0]
    results["tracking_vs_rtb"] = {f"{name}/{task}": tracking_vs_rtb(name, task, sla, repeats)
                                  for name, task in TRACKING_TASKS}
    # the machine's load over the timed rounds (thread-CPU medians still feel a loaded machine)
    results["tracking_vs_rtb_load"] = [load, os.getloadavg()[0]]
    print_table("Tracking per point, each from its previous solution (position only; load "
                f"{load:.1f}–{os.getloadavg()[0]:.1f})", header,
                _vs_rtb_rows(results["tracking_vs_rtb"],
                             ("sla_prepared", "sla_track", "rtb_ik_LM_cpp")))
    results["warm_full_pose"] = {}
    for name in WARM_ARMS:
        robot = warm_arm(name)
        if robot is not None:
            results["warm_full_pose"][name] = warm_solves(
                robot, rtb_chain(robot).ets(), sla, 50 if quick else 200, rng, repeats)
    print_table("Warm full-pose solves per solve, seed = solution + N(0, 0.1 rad) (tol 1e-10)",
                header, _vs_rtb_rows(results["warm_full_pose"],
                                     ("sla_prepared", "sla_batch", "rtb_ik_LM_cpp")))


def main() -> None:
    quick, _, _ = bench_settings(__doc__.splitlines()[0])
    count = 100 if quick else 2000
    rng = np.random.default_rng(2026)
    results: dict = {"tolerance": TOL, "tracking_plate": {}, "random_targets": {}}
    for name in ("t3r3", "puma560"):
        results["tracking_plate"][name] = tracking(name, 2 if quick else 5)
    rows = []
    for name, res in results["tracking_plate"].items():
        base = res["sla"]["median_s_per_point"]
        for m, v in res.items():
            rows.append([name, m, v["n"], fmt_time(v["median_s_per_point"]), v["iterations"],
                         f"{100 * v['success']:.1f}%", f"{v['median_s_per_point'] / base:.2f}"])
    print_table("IK tracking of the plate task (per point)",
                ["robot", "method", "points", "median/point", "iters", "success", "× sla"], rows)
    robots = {"puma560": robot_from_config(robot_cfg("puma560")),
              "panda": robot_from_config({"kind": "urdf", "source": "example_robot_data:panda"})}
    for name, robot in robots.items():
        results["random_targets"][name] = random_targets(name, robot, count, rng)
    rows = []
    for name, res in results["random_targets"].items():
        base = res["rtb_ik_LM_cpp"]["median_s"]
        for m, v in res.items():
            v["ratio_to_rtb_ik_LM"] = v["median_s"] / base
            rows.append([name, m, v["n"], fmt_time(v["median_s"]), v["iterations"],
                         f"{100 * v['success']:.2f}%", f"{v['ratio_to_rtb_ik_LM']:.2f}"])
    print_table("IK random reachable full-pose targets, seeded near the answer (tol 1e-10)",
                ["robot", "method", "targets", "median/solve", "iters", "success",
                 "× rtb ik_LM"], rows)
    results["cold_start"], results["warm_tracking"] = {}, {}
    for name, robot in urdf_arms().items():
        bot = rtb_chain(robot)
        q_chk = np.clip(np.full(robot.n, 0.3), robot.lower, robot.upper)
        assert np.allclose(bot.fkine(q_chk).A, kinematics.tool_pose(
            robot, kinematics.make_data(robot), q_chk), atol=1e-12)
        results["cold_start"][name] = cold_start(robot, bot, 50 if quick else 500, rng, TOL)
        results["warm_tracking"][name] = warm_tracking(robot, bot, 50 if quick else 200, rng,
                                                       TOL, 5 if quick else 7,
                                                       walks=1 if quick else 5)
    rows = []
    for name, res in results["cold_start"].items():
        base = res["rtb_ik_LM_cpp"]["median_s"]
        for m, v in res.items():
            v["ratio_to_rtb_ik_LM"] = v["median_s"] / base
            rows.append([name, m, v["n"], f"{100 * v['success']:.2f}%", fmt_time(v["median_s"]),
                         fmt_time(v["p95_s"]), f"{v['ratio_to_rtb_ik_LM']:.2f}"])
    print_table("Cold-start full-pose IK: random reachable targets, random starts (tol 1e-10)",
                ["robot", "method", "targets", "success", "median", "p95", "× rtb ik_LM"], rows)
    rows = []
    for name, res in results["warm_tracking"].items():
        base = res["rtb_ik_LM_cpp"]["median_s_per_point"]
        for m, v in res.items():
            v["ratio_to_rtb_ik_LM"] = v["median_s_per_point"] / base
            worst = f"{max(v['walk_ratios']):.2f}" if "walk_ratios" in v else ""
            rows.append([name, m, v["n"], f"{100 * v['success']:.2f}%",
                         fmt_time(v["median_s_per_point"]), f"{v['ratio_to_rtb_ik_LM']:.2f}",
                         worst])
    print_table("Warm tracking of smooth paths from the previous solution (per point, all paths)",
                ["robot", "method", "points", "success", "median/point", "× rtb ik_LM",
                 "worst path ×"], rows)
    warm_vs_rtb(results, quick, rng)
    results["machine"] = machine()
    print("\nwritten", write_results("ik", results))


if __name__ == "__main__":
    main()
