"""Benchmark of task generation (docs/method.md §3): how long building the task samples takes.

Task generation is not a hot path (a run builds its task once), so this only guards against a
regression and compares the SO(3) path against an established peer:

- ``task_from_config`` for the default plate (41 samples) and stepped shaft (101 samples), and
  a 10-segment waypoints task with interpolated rotations (10 001 samples);
- the same waypoints path built by hand with SciPy's ``Slerp`` for the orientations and
  ``numpy`` for the positions (the baseline of the ratio), after checking both agree.

Run: ``.venv/bin/python -m benchmarks.bench_tasks [--quick]``; figures go to
``runs/bench/tasks.json``.
"""

from __future__ import annotations

import argparse

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from benchmarks._util import fmt_time, median_time, print_table, write_results
from flexarm.pipeline.tasks.build import task_from_config
from flexarm.pipeline.tasks.timing import cycloidal

PLATE = {"name": "plate", "placement": {"center": [1.5, 0.0, 0.5], "normal": [1, 0, 0],
                                        "first_side": [0, 0, 1]},
         "duration": 0.354, "dt": 0.0354}
SHAFT = {"name": "stepped_shaft", "duration": 0.5, "dt": 0.05}


def waypoints_cfg(n_segments: int, per_segment: int) -> dict:
    """A waypoints task with random positions and orientations (fixed seed)."""
    rng = np.random.default_rng(7)
    points = rng.uniform(-1, 1, (n_segments + 1, 3))
    rotations = Rotation.random(n_segments + 1, random_state=3).as_matrix()
    return {"name": "waypoints", "points": points.tolist(), "rotations": rotations.tolist(),
            "duration": 1.0, "dt": 1.0 / per_segment, "timing": "cycloidal"}


def slerp_baseline(cfg: dict) -> tuple[np.ndarray, np.ndarray]:
    """Positions and rotations of the same path with SciPy's Slerp (the peer)."""
    points = np.array(cfg["points"])
    key_rots = Rotation.from_matrix(np.array(cfg["rotations"]))
    n_int = round(cfg["duration"] / cfg["dt"])
    tau = np.linspace(0.0, cfg["duration"], n_int + 1)
    s = cycloidal(tau, cfg["duration"])[0]
    pos, rot = [points[:1]], [key_rots[0].as_matrix()[None]]
    for k in range(len(points) - 1):
        pos.append(points[k] + s[1:, None] * (points[k + 1] - points[k]))
        rot.append(Slerp([0.0, 1.0], key_rots[k:k + 2])(s[1:]).as_matrix())
    return np.vstack(pos), np.concatenate(rot)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="short smoke run")
    args = parser.parse_args()
    repeats = 3 if args.quick else 11
    per_segment = 100 if args.quick else 1000
    wp = waypoints_cfg(10, per_segment)

    ours = task_from_config(wp)
    pos, rot = slerp_baseline(wp)
    err_p = float(np.max(np.abs(ours.position - pos)))
    err_r = float(np.max(np.abs(ours.rotation - rot)))
    assert err_p < 1e-12 and err_r < 1e-10, (err_p, err_r)

    t_plate = median_time(lambda: task_from_config(PLATE), repeats)
    t_shaft = median_time(lambda: task_from_config(SHAFT), repeats)
    t_wp = median_time(lambda: task_from_config(wp), repeats)
    t_slerp = median_time(lambda: slerp_baseline(wp), repeats)
    n_wp = len(ours)
    rows = [
        ["plate (41 samples)", fmt_time(t_plate), "", ""],
        ["stepped_shaft (101 samples)", fmt_time(t_shaft), "", ""],
        [f"waypoints + rotations ({n_wp} samples)", fmt_time(t_wp), f"{t_wp / t_slerp:.2f}",
         f"{t_wp / n_wp * 1e6:.2f} µs"],
        [f"baseline: numpy + SciPy Slerp ({n_wp})", fmt_time(t_slerp), "1.00",
         f"{t_slerp / n_wp * 1e6:.2f} µs"],
    ]
    print_table("Task generation (median per call)", ["task", "time", "ratio", "per sample"],
                rows)
    path = write_results("tasks", {
        "quick": args.quick, "repeats": repeats,
        "plate_s": t_plate, "stepped_shaft_s": t_shaft,
        "waypoints_rot_s": t_wp, "waypoints_samples": n_wp,
        "slerp_baseline_s": t_slerp, "ratio_vs_slerp": t_wp / t_slerp,
        "max_position_diff_m": err_p, "max_rotation_diff": err_r,
    })
    print(f"\nwritten {path}")


if __name__ == "__main__":
    main()
