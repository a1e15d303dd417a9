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
from dataclasses import dataclass, field

import numpy as np

from .evaluators import prepared_record
from .sla_core import CONVERGED


def _code(j: int, doc: str) -> property:
    return property(lambda self: self.codes[:, j], doc=doc)


def _value(j: int, doc: str) -> property:
    return property(lambda self: self.values[:, j], doc=doc)


class IKBatch:
    """Results of N solves: the three arrays the compiled loop writes, and views of them.

    Attributes:
        q: (N, n) joint values (rad / m); the best iterate where ``success`` is false.
        codes: (N, 3) int64: status, iterations, start of each solution.
        values: (N, 2): residual, violation.

    The per-target fields are properties, made when read (not per solve). Unpacks as (q,
    success, residual, violation, iterations, status).
    """

    __slots__ = ("q", "codes", "values")

    def __init__(self, q: np.ndarray, codes: np.ndarray, values: np.ndarray):
        self.q, self.codes, self.values = q, codes, values

    @classmethod
    def empty(cls, N: int, n: int) -> IKBatch:
        """Uninitialised arrays for N solves of n joints (the ``out`` of a prepared solve)."""
        return cls(np.empty((N, n)), np.empty((N, 3), np.int64), np.empty((N, 2)))

    status = _code(0, "(N,) loop status: 0 converged, 1 iteration limit, 2 stalled, "
                      "3 constraints.")
    iterations = _code(1, "(N,) iterations (LM and SLA, every start).")
    start = _code(2, "(N,) start of each solution: 0 the caller's, r ≥ 1 restart r, −1 none.")
    residual = _value(0, "(N,) task residual θ (m; pose tasks: max of m and rad).")
    violation = _value(1, "(N,) largest violation of the extra constraints (m, rad, or "
                          "their units).")

    @property
    def success(self) -> np.ndarray:
        """(N,) bool: converged (task residual and constraint violation below the tolerance,
        joints inside the limits)."""
        return self.codes[:, 0] == CONVERGED

    def __len__(self) -> int:
        return self.q.shape[0]

    def __iter__(self):
        return iter((self.q, self.success, self.residual, self.violation, self.iterations,
                     self.status))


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
        record: all of the above but ``entry`` and ``count`` as the one array the compiled
            loop takes (:func:`~pipeline.ik.evaluators.prepared_record`, built once here).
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
    record: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "record", prepared_record(
            self.flat, self.lower, self.upper, self.period, np.asarray(self.active, np.int64),
            self.weights, self.rows, self.opts, self.gopts))

    @property
    def n(self) -> int:
        """Number of joints."""
        return self.lower.shape[0]

    def results(self, N: int) -> IKBatch:
        """Arrays for the results of N targets (:meth:`IKBatch.empty`), to pass as ``out``
        to solve / solve_batch / track again and again (no allocation per call)."""
        return IKBatch.empty(N, self.n)

    def solve(self, position: np.ndarray, rotation: np.ndarray, q_start: np.ndarray,
              q_previous: np.ndarray | None = None, out: IKBatch | None = None) -> IKBatch:
        """One target: position (3,) m, rotation (3, 3) (unused when ``rows`` = 1), start (n,)
        and movement reference (n,; None = the start). Returns an IKBatch of one row: ``out``
        (from :meth:`results`, overwritten) or new arrays."""
        p = np.ascontiguousarray(position, dtype=float)
        R = np.ascontiguousarray(rotation, dtype=float)
        q0 = np.ascontiguousarray(q_start, dtype=float)
        ref = q0 if q_previous is None else np.ascontiguousarray(q_previous, dtype=float)
        n = self.lower.shape[0]
        if p.shape != (3,) or R.shape != (3, 3) or q0.shape != (n,) or ref.shape != (n,):
            raise ValueError(f"solve: shapes {p.shape}, {R.shape}, {q0.shape}, {ref.shape}; "
                             f"expected (3,), (3, 3), ({n},), ({n},)")
        return self._call(p[None], R[None], q0[None], ref[None], 1, out)

    def _call(self, positions, rotations, starts, previous, N: int, out) -> IKBatch:
        if out is None:
            out = IKBatch.empty(N, self.lower.shape[0])
        elif out.q.shape != (N, self.lower.shape[0]):
            raise ValueError(f"out: results of shape {out.q.shape}, expected "
                             f"({N}, {self.lower.shape[0]})")
        self.entry(self.record, positions, rotations, starts, previous, 0, self.count, out.q,
                   out.codes, out.values)
        return out

    def solve_batch(self, positions: np.ndarray, rotations: np.ndarray, starts: np.ndarray,
                    previous: np.ndarray | None = None, out: IKBatch | None = None) -> IKBatch:
        """N independent targets: positions (N, 3), rotations (N, 3, 3), starts (N, n) and
        movement references (N, n; None = the starts); ``out`` as in :meth:`solve`."""
        positions, rotations, starts = _checked(positions, rotations, starts, self.n)
        previous = starts if previous is None else np.ascontiguousarray(previous, dtype=float)
        if previous.shape != starts.shape:
            raise ValueError(f"previous: shape {previous.shape}, expected {starts.shape}")
        if positions.shape[0] != starts.shape[0]:
            raise ValueError(f"{positions.shape[0]} targets but {starts.shape[0]} starts")
        return self._call(positions, rotations, starts, previous, positions.shape[0], out)

    def track(self, positions: np.ndarray, rotations: np.ndarray, q_start: np.ndarray,
              q_previous: np.ndarray | None = None, out: IKBatch | None = None) -> IKBatch:
        """A sequence of targets (N, 3) / (N, 3, 3), the first from ``q_start`` (n,) with
        reference ``q_previous`` (None = the start), each later one from (and referring to)
        the last converged solution; ``out`` as in :meth:`solve`."""
        q_start = np.ascontiguousarray(q_start, dtype=float).reshape(1, -1)
        positions, rotations, q_start = _checked(positions, rotations, q_start, self.n)
        ref = q_start if q_previous is None else \
            np.ascontiguousarray(q_previous, dtype=float).reshape(q_start.shape)
        return self._call(positions, rotations, q_start, ref, positions.shape[0], out)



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
