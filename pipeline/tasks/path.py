"""Straight-line paths through waypoints, sampled in time with a rest-to-rest timing law.

Each segment k goes from waypoint k to waypoint k+1 in ``durations[k]`` seconds:
p(τ) = p_k + s(τ)·(p_{k+1} − p_k), so ṗ = ṡ·Δp and p̈ = s̈·Δp. With orientations, the tool
rotation follows the SO(3) geodesic (slerp) driven by the same s:
R(τ) = R_k · exp(s(τ)·[φ]×), φ = log(R_kᵀ R_{k+1}) (rotation vector in the start frame), so the
world angular velocity is ω = ṡ·R_k φ and the angular acceleration is ω̇ = s̈·R_k φ (the axis
R_k φ is fixed in the world along the segment). A half-turn (|φ| = π) has two geodesics; the one
SciPy's rotation-vector map returns is used.

Sampling: a segment of duration T is split into n = ceil(T/dt) equal intervals (so the step is
at most ``dt`` and the segment ends exactly on its waypoint); consecutive segments share their
junction sample. All values are SI, world axes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .timing import TimingLaw


@dataclass(frozen=True)
class PathSamples:
    """Time samples of a path.

    Attributes:
        t: (N,) s from the start of the path.
        position: (N, 3) m; velocity, acceleration: (N, 3) m/s, m/s², or (N, 6) with the
            angular part [ω; ω̇] (rad/s, rad/s²) appended when ``rotation`` is given.
        rotation: (N, 3, 3) or None.
        knots: (M,) sample index of each waypoint.
    """

    t: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    rotation: np.ndarray | None
    knots: np.ndarray


def interval_count(duration: float, dt: float) -> int:
    """Number of equal intervals of a segment: ceil(duration/dt), tolerant to rounding
    (0.354/0.0354 gives 10, not 11)."""
    return max(1, math.ceil(duration / dt - 1e-9))


def rotation_log(R: np.ndarray) -> np.ndarray:
    """Rotation vector φ (3,) rad with exp([φ]×) = R for a (3, 3) rotation R (|φ| ≤ π)."""
    return Rotation.from_matrix(R).as_rotvec()


def rotation_exp(phi: np.ndarray) -> np.ndarray:
    """Rotation matrices exp([φ]×) for rotation vectors ``phi`` (…, 3) → (…, 3, 3)."""
    phi = np.asarray(phi, dtype=float)
    return Rotation.from_rotvec(phi.reshape(-1, 3)).as_matrix().reshape(phi.shape[:-1] + (3, 3))


def straight_path(points: np.ndarray, durations: np.ndarray, dt: float, law: TimingLaw,
                  rotations: np.ndarray | None = None) -> PathSamples:
    """Sample the straight segments through ``points`` (M ≥ 2, 3) m.

    Args:
        points: (M, 3) waypoints.
        durations: (M − 1,) segment durations (s), each > 0.
        dt: largest sample step (s), > 0.
        law: timing law ``(tau, T) -> (s, sd, sdd)`` (see :mod:`pipeline.tasks.timing`).
        rotations: (M, 3, 3) waypoint orientations, or None for a position-only path.
    """
    points = np.asarray(points, dtype=float)
    durations = np.asarray(durations, dtype=float)
    if len(points) < 2 or durations.shape != (len(points) - 1,):
        raise ValueError("straight_path needs M >= 2 points and M - 1 durations")
    t_parts, p_parts, v_parts, a_parts, r_parts, knots = [], [], [], [], [], [0]
    t_start, count = 0.0, 0
    for k, T in enumerate(durations):
        n = interval_count(float(T), dt)
        tau = np.linspace(0.0, T, n + 1)
        first = 0 if k == 0 else 1            # the junction sample belongs to the previous segment
        tau = tau[first:]
        s, sd, sdd = law(tau, float(T))
        delta = points[k + 1] - points[k]
        pos = points[k] + s[:, None] * delta
        pos[-1] = points[k + 1]               # land exactly on the waypoint
        vel, acc = sd[:, None] * delta, sdd[:, None] * delta
        if rotations is not None:
            R0 = rotations[k]
            phi = rotation_log(R0.T @ rotations[k + 1])
            rot = R0 @ rotation_exp(s[:, None] * phi)
            rot[-1] = rotations[k + 1]
            axis = R0 @ phi
            vel = np.hstack([vel, sd[:, None] * axis])
            acc = np.hstack([acc, sdd[:, None] * axis])
            r_parts.append(rot)
        t_parts.append(t_start + tau)
        p_parts.append(pos)
        v_parts.append(vel)
        a_parts.append(acc)
        count += len(tau)
        knots.append(count - 1)
        t_start += float(T)
    return PathSamples(
        t=np.concatenate(t_parts), position=np.vstack(p_parts), velocity=np.vstack(v_parts),
        acceleration=np.vstack(a_parts),
        rotation=None if rotations is None else np.concatenate(r_parts), knots=np.array(knots))
