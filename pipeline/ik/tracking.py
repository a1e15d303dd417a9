"""Position IK along a task: each sample starts from the previous solution (minimum movement).

The first sample starts from the seed; when that fails (or lands far from the reference), the
first ``multistart`` points of the plugin's restart sequence
(:meth:`~pipeline.protocols.PositionIKDefaults.restart_starts`) are tried as well and the successful solution closest to the reference configuration is kept
(:func:`pipeline.ik.solve_loop.closest_solution`). A failed sample is reported (message,
residual, ``success=False``) and the next sample starts from the last successful solution; with
``stop_on_failure`` the remaining samples are marked skipped.

Every plugin is called the same way, through the optional abilities of
:class:`~pipeline.protocols.PositionIKDefaults` (the registry mixes their defaults into a
third-party class): :meth:`~pipeline.protocols.PositionIKDefaults.robot_data` once per track,
:meth:`~pipeline.protocols.PositionIKDefaults.solve_from` per sample (the local method first,
so tracking results are those of the local method whenever it succeeds; the plugin's restarts
follow a failure), and :meth:`~pipeline.protocols.PositionIKDefaults.solve_sequence` for
samples 1… in one call where the plugin offers it (the sla plugin does, compiled, for DH robots
and URDF chains); their ``solve_time_s`` is then the batch time shared in proportion to the
iterations.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..protocols import IKResult, PositionIK, PositionIKDefaults
from ..robot.model import RobotModel
from ..tasks.samples import TaskSamples
from .data import IKData
from .solve_loop import closest_solution


@dataclass
class TrackingOptions:
    """Options of :func:`track` read from the ik config (SI units).

    Attributes:
        seed: (n,) start of the first sample, or None (middle of the limits).
        previous: (n,) minimum-movement reference of the first sample, or None (the seed).
        stop_on_failure: stop at the first failed sample.
        multistart: number of extra starts tried when the first sample fails from the seed.
    """

    seed: np.ndarray | None = None
    previous: np.ndarray | None = None
    stop_on_failure: bool = False
    multistart: int = 8


@dataclass
class IKTrack:
    """Position IK of every task sample.

    Attributes:
        q: (N, n) joint values (rad / m). residual: (N,) ‖F‖ (m; pose tasks: max of m and rad).
        iterations: (N,) int. success: (N,) bool. solve_time_s: (N,) wall time per sample.
        messages: N messages (``"converged"``, ``"unreachable: …"``, ``"skipped …"``).
    """

    q: np.ndarray
    residual: np.ndarray
    iterations: np.ndarray
    success: np.ndarray
    solve_time_s: np.ndarray
    messages: list[str]


def default_seed(robot: RobotModel) -> np.ndarray:
    """The middle of the joint limits (0 for unlimited joints)."""
    lo, hi = robot.lower, robot.upper
    mid = np.where(np.isfinite(lo) & np.isfinite(hi), 0.5 * (lo + hi), 0.0)
    return np.clip(mid, lo, hi)


NEAR_SEED = np.radians(30.0)  # a first solution within this of the reference is kept as is


def _first_sample(robot: RobotModel, solve, samples: TaskSamples, seed: np.ndarray,
                  previous: np.ndarray, multistart: int, starts) -> IKResult:
    """Solve sample 0 from the seed; if that fails or lands far from the reference (a seed far
    from the task can lead to any branch), also from the first ``multistart`` restart points,
    keeping the successful solution closest to the reference."""
    res = solve(samples.target(0), seed, previous)
    near = res.success and float(np.max(np.abs(res.q - previous), initial=0.0)) <= NEAR_SEED
    if near or multistart <= 0:
        return res
    return closest_solution(lambda start: solve(samples.target(0), start, previous), res,
                            starts(robot, 1, multistart), previous)


def track(robot: RobotModel, solver: PositionIK, samples: TaskSamples, seed: np.ndarray | None,
          previous: np.ndarray | None = None, stop_on_failure: bool = False,
          progress: Callable[[int, int], None] | None = None, multistart: int = 8,
          data: IKData | None = None) -> IKTrack:
    """Solve the position IK of every sample of ``samples``.

    Args:
        seed: (n,) start of the first sample (None: :func:`default_seed`).
        previous: (n,) minimum-movement reference of the first sample (None: the seed).
        stop_on_failure: mark the samples after the first failure as skipped.
        progress: called as ``progress(done, total)`` after each sample.
        multistart: extra starts (the first points of the plugin's restart sequence) for the
            first sample when the seed fails or its solution lands far from the reference.
        data: the plugin's per-robot state (:meth:`~pipeline.protocols.PositionIKDefaults.
            robot_data`; built here when None).

    Raises:
        TypeError: ``solver`` does not derive from PositionIKDefaults (build plugins with
            the registry, which mixes the optional abilities into third-party classes).
    """
    N, n = len(samples), robot.n
    seed = default_seed(robot) if seed is None else np.asarray(seed, float)
    ref = seed if previous is None else np.asarray(previous, float)
    q = np.zeros((N, n))
    residual = np.full(N, np.nan)
    iterations = np.zeros(N, dtype=int)
    success = np.zeros(N, dtype=bool)
    times = np.zeros(N)
    messages = [""] * N
    last_good = None
    batch: list[IKResult] | None = None
    if not isinstance(solver, PositionIKDefaults):  # built by hand, not by the registry
        raise TypeError(f"track: {type(solver).__name__} does not derive from "
                        "PositionIKDefaults (build plugins with pipeline.registry."
                        "instantiate_plugin, which mixes the optional abilities in)")
    data = solver.robot_data(robot, data)

    def solve(target, start, previous, tracking=False):
        return solver.solve_from(robot, target, start, previous, data, tracking)

    for k in range(N):
        t0 = time.perf_counter()
        if k == 0:
            res = _first_sample(robot, solve, samples, seed, ref, multistart,
                                solver.restart_starts)
        elif batch is not None:
            res = batch[k - 1]
        else:
            start = q[k - 1] if last_good is None else last_good
            if k == 1 and N > 1:
                # the whole rest of the task in one compiled call; per-sample times are the
                # batch time shared in proportion to the iterations
                batch = solver.solve_sequence(robot, samples, 1, start, data)
                if batch is not None:
                    elapsed = time.perf_counter() - t0
                    its = np.array([max(r.iterations, 1) for r in batch], float)
                    times[1:] = elapsed * its / its.sum()
                    res = batch[0]
            if batch is None:
                res = solve(samples.target(k), start, start, True)
        if batch is None or k == 0:
            times[k] = time.perf_counter() - t0
        q[k], residual[k], iterations[k] = res.q, res.residual, res.iterations
        success[k], messages[k] = res.success, res.message
        if res.success:
            last_good = res.q
        if progress is not None:
            progress(k + 1, N)
        if not res.success and stop_on_failure:
            for j in range(k + 1, N):
                q[j] = res.q
                messages[j] = f"skipped (stop_on_failure: sample {k} failed)"
            if progress is not None:
                progress(N, N)
            break
    return IKTrack(q=q, residual=residual, iterations=iterations, success=success,
                   solve_time_s=times, messages=messages)
