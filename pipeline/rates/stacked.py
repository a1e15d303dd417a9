"""Stacked velocity analysis (docs/method.md §7, reference Table 3.5): many points solved as one LP.

The velocity problems J_k q̇_k = Ẋ_k of K points are posed together as one LP over
non-negative (restricted) variables with a block-diagonal constraint matrix: per point
[q̇⁺, q̇⁻, r⁺, r⁻] ≥ 0 (q̇ = q̇⁺ − q̇⁻, residual r = r⁺ − r⁻) and the rows

    J_k q̇⁺ − J_k q̇⁻ − r⁺ + r⁻ = Ẋ_k,    cost Σ(r⁺ + r⁻) + δ Σ(q̇⁺ + q̇⁻)

(δ = ``delta_rel``·max|J|, the small exact-penalty term that makes the split unique; as long
as δ < σ_min(J)/√n the optimum is q̇_k = J_k⁻¹Ẋ_k for a square regular J_k).

How the study's sizes arise (our mapping; the study gives only the variable counts 264, 528
and 1056): the T3R3 with all six joints and the six-row tool twist (plate path velocity, zero
angular velocity: the tool keeps its orientation) has 4·6 = 24 restricted variables per point;
a plate side has 11 points (weld points 1–11), so one side gives 264 variables (66 rows), two
sides 528 and four sides 1056 (44 points, a corner counted on both of its sides, as the study
numbers the sides 1–11, 11–21, …).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.sparse as sp
import yaml

from ..errors import ConfigError

CONFIG_DIR = Path(__file__).resolve().parents[2] / "configs"
POINTS_PER_SIDE = 11
SIZES = {1: 264, 2: 528, 4: 1056}    # plate sides → non-negative variables (T3R3, 6×6 blocks)
# the robot's elbow-up seed with the wrist pitched 40° (θ5 = 0 would align axes 4 and 6: a
# singular 6×6 Jacobian); the minimum-movement IK keeps the wrist there along the plate
WRIST_SEED_DEG = [0.0, 45.0, -60.0, 0.0, 40.0, 0.0]


def stacked_velocity_lp(J: np.ndarray, twist: np.ndarray, delta_rel: float = 1e-6) -> dict:
    """``linprog`` arguments of the stacked LP (see the module docstring).

    Args:
        J: (K, m, n) Jacobians; twist: (K, m) task velocities.

    Returns:
        {c, A_eq (CSR, (K·m, K·(2n + 2m))), b_eq, bounds=(0, None)}.
    """
    J, twist = np.asarray(J, float), np.asarray(twist, float)
    if J.ndim != 3 or twist.shape != J.shape[:2]:
        raise ConfigError(f"stacked LP: J must be (K, m, n) and twist (K, m), got {J.shape} and "
                          f"{twist.shape}.")
    K, m, n = J.shape
    eye = np.broadcast_to(np.eye(m), (K, m, m))
    blocks = np.concatenate([J, -J, -eye, eye], axis=2)            # (K, m, 2n + 2m)
    A = sp.block_diag(list(blocks), format="csr")
    jmax = np.abs(J).max(initial=0.0)
    delta = delta_rel * jmax if jmax > 0 else delta_rel
    per = np.concatenate([np.full(2 * n, delta), np.ones(2 * m)])
    return {"c": np.tile(per, K), "A_eq": A, "b_eq": twist.ravel(), "bounds": (0, None)}


def stacked_rates(x: np.ndarray, K: int, m: int, n: int) -> np.ndarray:
    """(K, n) joint rates q̇⁺ − q̇⁻ of a solution x of :func:`stacked_velocity_lp`."""
    z = np.asarray(x, float).reshape(K, 2 * n + 2 * m)
    return z[:, :n] - z[:, n:2 * n]


def plate_side_blocks(n_sides: int) -> tuple[np.ndarray, np.ndarray]:
    """(J (K, 6, 6), twist (K, 6)) of the T3R3 at the plate points of the first ``n_sides``
    sides (11 points each), from the project's plate task and SLA position IK.

    Raises:
        ConfigError: ``n_sides`` not 1, 2 or 4 (the sizes of Table 3.5).
    """
    if n_sides not in SIZES:
        raise ConfigError(f"stacked plate analysis: sides must be one of {sorted(SIZES)} "
                          f"(264, 528, 1056 variables), got {n_sides!r}.")
    from ..ik.config import build_ik
    from ..ik.tracking import track
    from ..robot.build import robot_from_config
    from ..robot.kinematics import make_data, tool_jacobian
    from ..tasks.build import task_from_config

    rcfg = yaml.safe_load((CONFIG_DIR / "robot" / "t3r3.yaml").read_text())
    tcfg = yaml.safe_load((CONFIG_DIR / "task" / "plate.yaml").read_text())
    tcfg.pop("placement")
    icfg = yaml.safe_load((CONFIG_DIR / "ik" / "sla.yaml").read_text())
    robot = robot_from_config(rcfg)
    samples = task_from_config(tcfg, rcfg["workpieces"])
    solver, opts = build_ik(icfg, robot, WRIST_SEED_DEG)
    q = track(robot, solver, samples, opts.seed, opts.previous).q
    per_side = (len(samples) - 1) // 4
    idx = [(s * per_side + k * per_side // (POINTS_PER_SIDE - 1)) % len(samples)
           for s in range(n_sides) for k in range(POINTS_PER_SIDE)]
    data = make_data(robot)
    J = np.array([tool_jacobian(robot, data, q[i]) for i in idx])
    twist = np.zeros((len(idx), 6))
    twist[:, :3] = samples.velocity[idx, :3]
    return J, twist
