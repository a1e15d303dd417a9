"""A prepared position-IK solve: one compiled call per target or per batch of targets.

:meth:`plugins.ik.sla.SLA.prepare` packs everything of a solve but its targets once — the
robot's compiled kinematics (:class:`~pipeline.ik.data.IKData`), tool, constraints, limits,
options — into a :class:`PreparedIK`. Its :meth:`~PreparedIK.solve`,
:meth:`~PreparedIK.solve_batch` and :meth:`~PreparedIK.track` then make one call of the
compiled restart loop (:func:`pipeline.ik.evaluators.track`) and return its arrays as an
:class:`IKBatch`: no problem object, no argument packing and no result objects per target.
The results are those of :meth:`~plugins.ik.sla.SLA.solve` with the same options (starts
outside the limits are clipped into them, without the note).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .sla_core import CONVERGED


class IKBatch(NamedTuple):
    """Results of N solves.

    Attributes:
        q: (N, n) joint values (rad / m); the best iterate where ``success`` is false.
        success: (N,) bool: converged (task residual and constraint violation below the
            tolerance, joints inside the limits).
        residual: (N,) task residual θ (m; pose tasks: max of m and rad).
        violation: (N,) largest violation of the extra constraints (m, rad, or their units).
        iterations: (N,) iterations (LM and SLA, every start).
        status: (N,) loop status (0 converged, 1 iteration limit, 2 stalled, 3 constraints).
    """

    q: np.ndarray
    success: np.ndarray
    residual: np.ndarray
    violation: np.ndarray
    iterations: np.ndarray
    status: np.ndarray


def _batch(out: tuple) -> IKBatch:
    Q, status, iters, theta, viol, _ = out
    return IKBatch(Q, status == CONVERGED, theta, viol, iters, status)


@dataclass(frozen=True, eq=False)
class PreparedIK:
    """Every argument of the compiled restart loop but the targets and starts.

    Attributes:
        entry: the compiled loop (:attr:`pipeline.ik.evaluators.Kernels.track_entry`).
        flat: :meth:`~pipeline.ik.evaluators.EvalParams.flat` of the robot, tool and constraints.
        lower, upper, period, active, weights: (n,) limits, wrapping periods, moving joints
            (int), movement weights.
        rows: 1 position, 3 position and orientation (targets' rotations are then used).
        opts, gopts: options vectors of the SLA loop and of the restart loop.
        count: starts per target (1 + restarts).
    """

    entry: Callable
    flat: tuple
    lower: np.ndarray
    upper: np.ndarray
    period: np.ndarray
    active: np.ndarray
    weights: np.ndarray
    rows: int
    opts: np.ndarray
    gopts: np.ndarray
    count: int

    @property
    def n(self) -> int:
        """Number of joints."""
        return self.lower.shape[0]

    def _call(self, positions, rotations, starts, previous) -> IKBatch:
        return _batch(self.entry(self.flat, positions, rotations, starts, previous, self.lower,
                                 self.upper, self.period, self.active, self.weights, self.rows,
                                 self.opts, self.gopts, 0, self.count))

    def solve(self, position: np.ndarray, rotation: np.ndarray, q_start: np.ndarray,
              q_previous: np.ndarray | None = None) -> IKBatch:
        """One target: position (3,) m, rotation (3, 3) (unused when ``rows`` = 1), start (n,)
        and movement reference (n,; None = the start). Returns an IKBatch of one row."""
        ref = q_start if q_previous is None else q_previous
        return self._call(position[None], rotation[None], q_start[None], ref[None])

    def solve_batch(self, positions: np.ndarray, rotations: np.ndarray, starts: np.ndarray,
                    previous: np.ndarray | None = None) -> IKBatch:
        """N independent targets: positions (N, 3), rotations (N, 3, 3), starts (N, n) and
        movement references (N, n; None = the starts)."""
        positions, rotations, starts = _checked(positions, rotations, starts, self.n)
        previous = starts if previous is None else np.ascontiguousarray(previous, dtype=float)
        if previous.shape != starts.shape:
            raise ValueError(f"previous: shape {previous.shape}, expected {starts.shape}")
        if positions.shape[0] != starts.shape[0]:
            raise ValueError(f"{positions.shape[0]} targets but {starts.shape[0]} starts")
        return self._call(positions, rotations, starts, previous)

    def track(self, positions: np.ndarray, rotations: np.ndarray, q_start: np.ndarray,
              q_previous: np.ndarray | None = None) -> IKBatch:
        """A sequence of targets (N, 3) / (N, 3, 3), the first from ``q_start`` (n,) with
        reference ``q_previous`` (None = the start), each later one from (and referring to)
        the last converged solution."""
        q_start = np.ascontiguousarray(q_start, dtype=float).reshape(1, -1)
        positions, rotations, q_start = _checked(positions, rotations, q_start, self.n)
        ref = q_start if q_previous is None else \
            np.ascontiguousarray(q_previous, dtype=float).reshape(q_start.shape)
        return self._call(positions, rotations, q_start, ref)


def _checked(positions, rotations, starts, n: int):
    """The batch arrays as contiguous floats, with clear errors for wrong shapes."""
    positions = np.ascontiguousarray(positions, dtype=float)
    rotations = np.ascontiguousarray(rotations, dtype=float)
    starts = np.ascontiguousarray(starts, dtype=float)
    N = positions.shape[0] if positions.ndim == 2 else -1
    if positions.shape != (N, 3):
        raise ValueError(f"positions: shape {positions.shape}, expected (N, 3)")
    if rotations.shape != (N, 3, 3):
        raise ValueError(f"rotations: shape {rotations.shape}, expected ({N}, 3, 3)")
    if starts.ndim != 2 or starts.shape[1] != n:
        raise ValueError(f"starts: shape {starts.shape}, expected (N, {n})")
    return positions, rotations, starts
