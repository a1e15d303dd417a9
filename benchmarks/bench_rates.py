"""Benchmark of the rate solvers: per-solve and per-sample (velocity + acceleration) times of
every rates plugin the registry offers (configs/rates/*.yaml and entry points, each built from
its config) and every installed qp backend on the 3-, 6- and 7-joint arms, side by side in one
run, and the rate part of the kinematics stage on the 40-point plate (T3R3).

Run: ``.venv/bin/python -m benchmarks.bench_rates [--quick]``; figures go to
``runs/bench/rates.json``. Ratios are against the qpsolvers DAQP backend measured in the same run.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from benchmarks._cli import bench_settings
from benchmarks._util import fmt_time, median_time, print_table, write_results
from flexarm.pipeline.rates.analysis import rate_analysis
from flexarm.pipeline.rates.problem import RateOptions, acceleration_problem, task_jacobian, velocity_problem
from flexarm.pipeline.registry import instantiate_plugin, plugin_nodes
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.pipeline.robot.kinematics import make_data, tool_bias_acceleration, tool_jacobian, tool_pose
from flexarm.pipeline.tasks.build import task_from_config
from flexarm.plugins.rates.qp import OWN_BACKENDS, installed_backends

ROOT = Path(__file__).resolve().parents[1]
BASELINE = "qp:backend=daqp"     # the ratios' reference, measured in the same run
#: solvers timed on the whole plate stage (the own QP and simplex, a qpsolvers backend, LSM)
PLATE_SOLVERS = ("qp", "simplex", BASELINE, "lsm")
ARM3 = {"name": "t3r3_arm", "kind": "dh", "convention": "standard",
        "dh": [[90, 0, 0, 0], [0, 1.016, 0, 0], [0, 1.5113, 0, 0]],
        "lower": [-170, -60, -170], "upper": [170, 150, 170],
        "max_velocity": [90, 90, 90], "max_acceleration": [450, 450, 450]}
# (case, robot config, task rows, configuration in degrees)
CASES = [("arm3 position 3x3", ARM3, 3, [10, 40, -70]),
         ("t3r3 position 3x6", "t3r3", 3, [10, 40, -70, 10, 40, 10]),
         ("t3r3 pose 6x6", "t3r3", 6, [10, 40, -70, 10, 40, 10]),
         ("puma560 pose 6x6", "puma560", 6, [10, -45, 135, 10, 45, 10]),
         ("cesar7 pose 6x7", "cesar7", 6, [20, -30, 20, 60, 10, -40, 30])]


def _robot(cfg):
    if isinstance(cfg, str):
        cfg = yaml.safe_load((ROOT / "configs" / "robot" / f"{cfg}.yaml").read_text())
    return robot_from_config(cfg)


def solvers() -> list[tuple[str, object]]:
    """(name, solver) of every rates plugin of the registry, built from its config, with the
    qp plugin also once per installed qpsolvers backend (``qp:backend=daqp``, …)."""
    nodes = plugin_nodes("rates", {"qp": [{"backend": b} for b in installed_backends()
                                          if b not in OWN_BACKENDS]})
    return [(name, instantiate_plugin("rates", node)) for name, node in nodes.items()]


def problems(robot, dim, q_deg):
    """A velocity and an acceleration problem at a regular configuration, plate-like step."""
    q = np.radians(q_deg)
    rng = np.random.default_rng(0)
    qd = 0.2 * rng.uniform(-1, 1, robot.n) * np.minimum(robot.max_velocity, 3.0)
    qdd = 0.2 * rng.uniform(-1, 1, robot.n) * np.minimum(robot.max_acceleration, 10.0)
    data = make_data(robot)
    J = task_jacobian(tool_jacobian(robot, data, q), dim)
    bias = tool_bias_acceleration(robot, data, q, qd)[:dim]
    opts = RateOptions(dt=0.0354)
    pv = velocity_problem(robot, J, J @ qd, q, 0.0354, opts)
    pa = acceleration_problem(robot, J, bias, J @ qdd + bias, q, qd, 0.0354, opts)
    return q, pv, pa, opts


def full_sample(robot, data, solver, q, twist, accel, dim, opts):
    """One sample as rate_analysis does it: Jacobian, J̇q̇, both problems, both solves."""
    J = task_jacobian(tool_jacobian(robot, data, q), dim)
    rv = solver.solve(velocity_problem(robot, J, twist, q, 0.0354, opts))
    bias = tool_bias_acceleration(robot, data, q, rv.x)[:dim]
    return solver.solve(acceleration_problem(robot, J, bias, accel, q, rv.x, 0.0354, opts))


def _plate_q(robot, samples):
    """Position solution of the plate by Newton steps on the arm joints (wrist centre task)."""
    data = make_data(robot)
    q = np.radians([0.0, 45.0, -60.0, 0.0, 0.0, 0.0])
    out = []
    for p in samples.position:
        for _ in range(50):
            err = tool_pose(robot, data, q)[:3, 3] - p
            if np.abs(err).max() < 1e-14:
                break
            q[:3] -= np.linalg.lstsq(tool_jacobian(robot, data, q)[:3, :3], err, rcond=None)[0]
        out.append(q.copy())
    return np.array(out)


def main(argv: list[str] | None = None) -> None:
    quick, repeats, min_time = bench_settings(__doc__, argv)
    cases = CASES[1:3] if quick else CASES
    results: dict = {"per_solve_s": {}, "per_sample_s": {}, "full_sample_s": {}}
    rows = []
    for case, rcfg, dim, q_deg in cases:
        robot = _robot(rcfg)
        q, pv, pa, opts = problems(robot, dim, q_deg)
        data = make_data(robot)
        base = None
        for name, solver in solvers():
            t_solve = median_time(lambda: solver.solve(pv), repeats, min_time=min_time)
            t_sample = median_time(lambda: (solver.solve(pv), solver.solve(pa)), repeats,
                                   min_time=min_time)
            t_full = median_time(lambda: full_sample(robot, data, solver, q, pv.b,
                                                     pa.b + 0.0, dim, opts),
                                 repeats, min_time=min_time)
            if name == BASELINE:
                base = t_solve
            results["per_solve_s"].setdefault(case, {})[name] = t_solve
            results["per_sample_s"].setdefault(case, {})[name] = t_sample
            results["full_sample_s"].setdefault(case, {})[name] = t_full
            rows.append([case, name, fmt_time(t_solve), fmt_time(t_sample), fmt_time(t_full)])
        for r in rows[-len(solvers()):]:
            r.append(f"{results['per_solve_s'][case][r[1]] / base:.2f}" if base else "-")
    print_table("rate solvers: one velocity solve, velocity + acceleration (solver only), full "
                "sample (J, J̇q̇, problems, both solves); ratio = per-solve time / " + BASELINE,
                ["case", "solver", "per solve", "vel+acc", "full sample", "ratio vs daqp"], rows)

    # the rate part of the kinematics stage on the 40-point plate (T3R3, position task)
    robot = _robot("t3r3")
    rcfg = yaml.safe_load((ROOT / "configs" / "robot" / "t3r3.yaml").read_text())
    tcfg = yaml.safe_load((ROOT / "configs" / "task" / "plate.yaml").read_text())
    tcfg.pop("placement")
    samples = task_from_config(tcfg, rcfg["workpieces"])
    q = _plate_q(robot, samples)
    opts = RateOptions(use_rate_limits=False)
    plate_rows = []
    results["plate_t3r3_rate_stage_s"] = {}
    for name, solver in [s for s in solvers() if s[0] in PLATE_SOLVERS]:
        t = median_time(lambda: rate_analysis(robot, solver, samples, q, opts), repeats,
                        min_time=min_time)
        results["plate_t3r3_rate_stage_s"][name] = t
        plate_rows.append([name, len(samples), fmt_time(t), fmt_time(t / len(samples))])
    print_table("plate, T3R3 (rate part of the kinematics stage, without position IK)",
                ["solver", "samples", "total", "per sample"], plate_rows)
    path = write_results("rates", results)
    print(f"\nwrote {path}")


if __name__ == "__main__":
    main()
