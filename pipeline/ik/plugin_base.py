"""The part every position-IK plugin shares: its keyword parameters, optional abilities and set-up.

:class:`IKPlugin` is a keyword-only dataclass; the plugins are dataclasses derived from it, so
their constructors only store their keyword parameters and ``hydra.utils.instantiate(cfg.ik)``
builds a plugin from any ``configs/ik/*.yaml`` node. Its fields are

- the method options every plugin has: ``tol``, ``orientation``, ``constraints``;
- the cold-start options (``restarts``, ``time_budget_s``, ``restart_seed``): restarts of one
  solve from well-spread starts inside the limits (:mod:`pipeline.ik.global_search`);
- the tracking options read by :func:`pipeline.ik.config.build_ik` (``seed``, ``previous``,
  ``stop_on_failure``, ``multistart``), stored as given (config units).

Optional abilities are those of :class:`~pipeline.protocols.PositionIKDefaults` (methods with
defaults, so callers never probe for them): :meth:`IKPlugin.solve_sequence` (a whole task in one
call; None = not offered), :attr:`IKPlugin.takes_constraints` and
:meth:`IKPlugin.use_constraints`. Per-robot compiled state is an explicit
:class:`~pipeline.ik.data.IKData` (``data=``); a plugin called without it builds one and keeps
the last one (one robot at a time).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from ..protocols import IKResult, PoseTarget, PositionIKDefaults
from ..robot.model import RobotModel
from ..tasks.samples import TaskSamples
from .constraints import ConstraintSet, parse_constraints
from .data import IKData, ik_data
from .global_search import halton_start
from .problem import IKProblem, make_problem


@dataclass(kw_only=True, eq=False)
class IKPlugin(PositionIKDefaults):
    """Base of the IK plugins.

    Args:
        tol: residual tolerance (m, rad).
        orientation: use the target rotation when given (SO(3) log residual).
        constraints: extra constraints (a ConstraintSet from build_ik, or the raw config list).
        restarts: extra starts of one solve when it fails from its start (0 = local solve only):
            points of a scrambled Halton sequence inside the limits, tried in order until one
            converges.
        time_budget_s: wall-time limit of the restarts of one solve (s; None = no limit).
        restart_seed: scrambling of the restart sequence (deterministic for a given value).
        seed: tracking: start of the first sample (config units: deg for R, m for P; None =
            the robot config's seed).
        previous: tracking: minimum-movement reference of the first sample (None = the seed).
        stop_on_failure: tracking: skip the samples after the first unreachable one.
        multistart: tracking: extra starts when the first sample fails from the seed.
    """

    tol: float = 1e-10
    orientation: bool = True
    constraints: Any = None
    restarts: int = 0
    time_budget_s: float | None = None
    restart_seed: int = 0
    seed: Sequence[float] | None = None
    previous: Sequence[float] | None = None
    stop_on_failure: bool = False
    multistart: int = 8
    _data: IKData | None = field(default=None, init=False, repr=False)
    _parsed: tuple | None = field(default=None, init=False, repr=False)
    _cache: dict = field(default_factory=dict, init=False, repr=False)  # option vectors

    #: the plugin honours extra constraints (``ik.constraints``)
    takes_constraints: ClassVar[bool] = True
    #: ``solve`` takes ``tracking=True`` (the start is the previous sample's solution; tracking
    #: passes it from the second sample on only to plugins that declare this)
    takes_tracking: ClassVar[bool] = False

    def use_constraints(self, constraints: Any) -> None:
        """Adopt the extra constraints (a ConstraintSet from build_ik, or a raw config list)."""
        self.constraints = constraints
        self._parsed = None

    def robot_data(self, robot: RobotModel, data: IKData | None = None) -> IKData:
        """``data`` when given (and built for ``robot``), else the IK data of ``robot`` (built
        once and kept for the next call with the same robot)."""
        if data is not None and data.robot is robot:
            return data
        if self._data is None or self._data.robot is not robot:
            self._data = ik_data(robot)
        return self._data

    def constraint_set(self, robot: RobotModel) -> ConstraintSet | None:
        """The constraints for ``robot``: a packed set as given, a raw config list parsed once
        per robot."""
        constraints = self.constraints
        if constraints is None or isinstance(constraints, ConstraintSet):
            return constraints
        if self._parsed is None or self._parsed[0] is not robot:
            self._parsed = (robot, parse_constraints(list(constraints), robot))
        return self._parsed[1]

    def problem(self, robot: RobotModel, target: PoseTarget, q_start: np.ndarray,
                q_previous: np.ndarray | None = None, data: IKData | None = None) -> IKProblem:
        """The prepared solve (start clipped into the limits, task rows, evaluator)."""
        return make_problem(robot, target, q_start, q_previous, self.constraint_set(robot),
                            bool(self.orientation), self.robot_data(robot, data))

    def solve_sequence(self, robot: RobotModel, samples: TaskSamples, start: int,
                       q_seed: np.ndarray, data: IKData | None = None) -> list[IKResult] | None:
        """Samples ``start``… of a task in one call (each from the last converged solution, the
        first from ``q_seed``), or None when the plugin solves sample by sample (default)."""
        return None

    def restart_starts(self, robot: RobotModel, first: int, count: int) -> np.ndarray:
        """Restart starts ``first`` … ``first + count − 1`` (≥ 1) of the scrambled Halton
        sequence inside the limits, (count, n); the same points as the compiled restart loop."""
        out = np.empty((count, robot.n))
        for i in range(count):
            halton_start(first + i, robot.lower, robot.upper, int(self.restart_seed), out[i])
        return out

    def with_restarts(self, local: Callable[[np.ndarray], IKResult], robot: RobotModel,
                      first: IKResult) -> IKResult:
        """The restart strategy around a plugin's local solve ``local(q_start)`` (Python loop,
        for plugins without a compiled one): ``first`` is the result from the caller's start;
        on failure, the Halton starts are tried until one succeeds, ``restarts`` are used or
        ``time_budget_s`` is spent; the best (lowest residual) result is returned otherwise."""
        if first.success or int(self.restarts) <= 0:
            return first
        t_end = np.inf if self.time_budget_s is None else time.perf_counter() + self.time_budget_s
        best, used = first, 0
        for start in self.restart_starts(robot, 1, int(self.restarts)):
            if time.perf_counter() > t_end:
                break
            used += 1
            res = local(start)
            if res.success:
                res.message += f" (restart {used} of {int(self.restarts)})"
                return res
            if res.residual < best.residual:
                best = res
        best.message += (f" (best of the start and {used} restart(s) inside the limits; "
                         f"best residual {best.residual:.3g})")
        return best


class RestartingIKPlugin(IKPlugin):
    """Base of the plugins whose local method is a Python ``_solve(problem)``: :meth:`solve`
    runs it from ``q_start`` and, on failure, from the restart starts (:meth:`with_restarts`)."""

    def solve(self, robot: RobotModel, target: PoseTarget, q_start: np.ndarray,
              q_previous: np.ndarray | None = None, data: IKData | None = None,
              local_first: bool = True) -> IKResult:
        """Solve from ``q_start``, then (``restarts`` > 0) from the restart starts on failure
        (always local first: ``local_first`` is accepted for the common signature)."""
        problem = self.problem(robot, target, q_start, q_previous, data)
        return self.with_restarts(
            lambda start: self._solve(self.problem(robot, target, start, problem.q_prev,
                                                   problem.data)),
            robot, self._solve(problem))

    def _solve(self, problem: IKProblem) -> IKResult:
        """The plugin's local method from ``problem.q_start``."""
        raise NotImplementedError

