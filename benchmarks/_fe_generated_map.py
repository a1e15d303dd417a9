"""Frequency-and-stiffness map of a generated URDF arm (issue 12's speed goal).

A map = per configuration the first 6 natural frequencies, the tool mode shapes and the 6×6
tool compliance of the UR5 (example-robot-data) with flexible aluminium links and the stated
joint springs (``configs/structure/generated.yaml``). Measured in one run:

- the map over ``n_configs`` random configurations, split over ``workers`` processes (the
  goal: 10,000 configurations ≤ 60 s on 2 cores);
- the per-configuration time of the baseline, a plain assemble-and-``eigh`` loop (CSR
  assembly of the full model, dense ``scipy.linalg.eigh`` of all modes, compliance by a dense
  solve), on a subset, with the largest frequency difference to ours;
- how the per-configuration time grows with the mesh (element length → DOF).
"""

from __future__ import annotations

import os
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import scipy.linalg as la
import yaml

ROOT = Path(__file__).resolve().parents[1]


def _structure(element_length: float = 0.2):
    from flexarm.pipeline.fe.build import structure_from_config
    from flexarm.pipeline.robot.build import robot_from_config

    robot = robot_from_config({"kind": "urdf", "source": "example_robot_data:ur5"})
    cfg = yaml.safe_load((ROOT / "configs" / "structure" / "generated.yaml").read_text())
    cfg.update(joint_stiffness="stated", links={"default": {"element_length": element_length}})
    return robot, structure_from_config(cfg, robot)


def _configs(robot, n: int, seed: int = 0) -> np.ndarray:
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    return np.random.default_rng(seed).uniform(lo, hi, (n, robot.n))


def _chunk(args: tuple[float, np.ndarray]) -> tuple[np.ndarray, float]:
    from flexarm.pipeline.fe.stages import modal_stage

    element_length, Q = args
    robot, s = _structure(element_length)
    modal_stage(robot, s, Q[:2], 6)                      # warm-up outside the timing
    t0 = time.perf_counter()
    res = modal_stage(robot, s, Q, 6)
    return res.frequencies_hz, time.perf_counter() - t0


def _baseline(robot, s, Q: np.ndarray) -> tuple[np.ndarray, float]:
    """Plain loop: CSR assembly, dense full eigh, compliance by a dense solve."""
    from flexarm.pipeline.fe.assembly import FEModel

    model = FEModel(s)
    out = np.zeros((len(Q), 6))
    t0 = time.perf_counter()
    for c, q in enumerate(Q):
        mats = model.assemble(q)
        K, M = mats.K.toarray(), mats.M.toarray()
        lam = la.eigh(K, M, eigvals_only=True)
        out[c] = np.sqrt(np.clip(lam[:6], 0, None)) / (2 * np.pi)
        R = mats.node_rows(s.tip_node)
        R @ np.linalg.solve(K, R.T)
    return out, (time.perf_counter() - t0) / len(Q)


def bench_generated_map(quick: bool, workers: int = 2) -> dict:
    """The map, its baseline and the mesh-size growth (see the module docstring)."""
    n_configs = 1000 if quick else 10_000
    load_before = os.getloadavg()[0]
    robot, s = _structure()
    Q = _configs(robot, n_configs)
    t0 = time.perf_counter()
    with ProcessPoolExecutor(workers) as pool:
        parts = list(pool.map(_chunk, [(0.2, part) for part in np.array_split(Q, workers)]))
    wall = time.perf_counter() - t0
    freqs = np.concatenate([p[0] for p in parts])
    compute = max(p[1] for p in parts)
    n_base = 50 if quick else 300
    f_base, t_base = _baseline(robot, s, Q[:n_base])
    from flexarm.pipeline.fe.stages import modal_stage

    t1 = time.perf_counter()
    modal_stage(robot, s, Q[:n_base], 6)
    t_ours = (time.perf_counter() - t1) / n_base
    growth = []
    for h in ((0.4, 0.2, 0.1) if quick else (0.4, 0.2, 0.1, 0.05, 0.025)):
        r_h, s_h = _structure(h)
        Qh = Q[: (40 if quick else 200)]
        modal_stage(r_h, s_h, Qh[:2], 6)
        t2 = time.perf_counter()
        res = modal_stage(r_h, s_h, Qh, 6)
        growth.append({"element_length_m": h, "n_dof": res.n_dof,
                       "per_config_s": (time.perf_counter() - t2) / len(Qh),
                       "f1_median_hz": float(np.median(res.frequencies_hz[:, 0]))})
    return {"robot": "ur5 (example-robot-data), generated, stated joint springs",
            "n_dof": int(s.n_nodes and _chunk_dof(s)), "n_configs": n_configs,
            "workers": workers, "wall_s": wall, "load_average_1min_before": load_before, "compute_s_slowest_worker": compute,
            "goal_s_for_10000": 60.0, "per_config_s": t_ours,
            "baseline_per_config_s": t_base, "speedup_vs_baseline": t_base / t_ours,
            "max_rel_diff_f_vs_baseline": float(np.abs(freqs[:n_base] / f_base - 1).max()),
            "f1_range_hz": [float(freqs[:, 0].min()), float(freqs[:, 0].max())],
            "mesh_growth": growth}


def _chunk_dof(s) -> int:
    from flexarm.pipeline.fe.assembly import fe_model

    return fe_model(s).n_dof
