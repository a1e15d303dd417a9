"""The part every position-IK plugin shares: its keyword parameters, optional abilities and set-up.

:class:`IKPlugin` is a keyword-only dataclass; the plugins are dataclasses derived from it, so
their constructors only store their keyword parameters and ``hydra.utils.instantiate(cfg.ik)``
builds a plugin from any ``configs/ik/*.yaml`` node. Its fields are

- the method options every plugin has: ``tol``, ``orientation``, ``constraints``;
- the cold-start options (``restarts``, ``time_budget_s``, ``restart_seed``): restarts of one
  solve from the one restart sequence inside the limits (:mod:`pipeline.ik.solve_loop`; the
  compiled SLA path: :mod:`pipeline.ik.global_search`);
- the tracking options read by :func:`pipeline.ik.config.build_ik` (``seed``, ``previous``,
  ``stop_on_failure``, ``multistart``), stored as given (config units).

The field defaults are the plugin's defaults everywhere: each ``configs/ik/<name>.yaml`` lists
every field with the same value (tests/test_ik_defaults.py checks them), so ``SLA()`` in Python
and ``ik=sla`` solve alike.

Optional abilities are those of :class:`~pipeline.protocols.PositionIKDefaults` (methods with
defaults, so callers never probe for them, and tracking calls every plugin the same way):
:meth:`IKPlugin.robot_data`, :meth:`IKPlugin.solve_from` (one solve for a loop that owns the
starts), :meth:`IKPlugin.solve_sequence` (a whole task in one call; None = not offered),
:attr:`IKPlugin.takes_constraints` and :meth:`IKPlugin.use_constraints`. Per-robot compiled state is an explicit
:class:`~pipeline.ik.data.IKData` (``data=``); a plugin called without it builds one and keeps
the last one (one robot at a time).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from ..protocols import IKResult, PoseTarget, PositionIKDefaults
from ..robot.model import RobotModel
from ..schema import at_least, greater_than
from ..tasks.samples import TaskSamples
from .constraints import ConstraintSet, parse_constraints
from .data import IKData, ik_data
from .problem import IKProblem, make_problem
from .solve_loop import Restarts, restart_points, solve_loop


@dataclass(kw_only=True, eq=False)
class IKPlugin(PositionIKDefaults):
    """Base of the IK plugins.

    Args:
        tol: residual tolerance (m, rad).
        orientation: use the target rotation when given (SO(3) log residual).
        constraints: extra constraints (a ConstraintSet from build_ik, or the raw config list).
        restarts: extra starts of one solve when it fails from its start (0 = local solve only):
            points of the restart sequence (:func:`~pipeline.ik.solve_loop.restart_points`),
            tried in order until one converges.
        time_budget_s: wall-time limit of the restarts of one solve (s; None = no limit).
        restart_seed: scrambling of the restart sequence (deterministic for a given value).
        seed: tracking: start of the first sample (config units: deg for R, m for P; None =
            the robot config's seed).
        previous: tracking: minimum-movement reference of the first sample (None = the seed).
        stop_on_failure: tracking: skip the samples after the first unreachable one.
        multistart: tracking: extra starts (points of the restart sequence) when the first
            sample fails from the seed or lands far from the reference.
    """

    tol: float = field(default=1e-10, metadata=greater_than(0.0, unit="m, rad"))
    orientation: bool = True
    constraints: Any = field(default_factory=list)
    restarts: int = field(default=0, metadata=at_least(0))
    time_budget_s: float | None = field(default=None, metadata=greater_than(0.0, unit="s"))
    restart_seed: int = field(default=0, metadata=at_least(0))
    seed: Sequence[float] | None = None
    previous: Sequence[float] | None = None
    stop_on_failure: bool = False
    multistart: int = 8
    _data: IKData | None = field(default=None, init=False, repr=False)
    _parsed: tuple | None = field(default=None, init=False, repr=False)
    _cache: dict = field(default_factory=dict, init=False, repr=False)  # option vectors

    #: the plugin honours extra constraints (``ik.constraints``)
    takes_constraints: ClassVar[bool] = True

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
        if len(constraints) == 0:
            return None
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

    @property
    def restart_policy(self) -> Restarts:
        """The restarts of one solve (count, time budget, sequence seed) from the fields."""
        budget = None if self.time_budget_s is None else float(self.time_budget_s)
        return Restarts(int(self.restarts), budget, int(self.restart_seed))

    def restart_starts(self, robot: RobotModel, first: int, count: int) -> np.ndarray:
        """Restart starts ``first`` … ``first + count − 1`` (≥ 1) of this plugin's restart
        sequence inside ``robot``'s limits, (count, n)."""
        return restart_points(robot.lower, robot.upper, int(self.restart_seed), first, count)

    def with_restarts(self, local: Callable[[np.ndarray], IKResult], robot: RobotModel,
                      first: IKResult) -> IKResult:
        """:func:`~pipeline.ik.solve_loop.solve_loop` with this plugin's restart policy around
        its local solve ``local(q_start)``; ``first``: the result from the caller's start."""
        return solve_loop(local, first, robot.lower, robot.upper, self.restart_policy)

    def solve_from(self, robot: RobotModel, target: PoseTarget, q_start: np.ndarray,
                   q_previous: np.ndarray | None = None, data: IKData | None = None,
                   tracking: bool = False) -> IKResult:
        """:meth:`solve` with the local method first (``local_first``) and the track's IK data;
        ``tracking`` is used by plugins whose ``solve`` takes it (override)."""
        return self.solve(robot, target, q_start, q_previous,  # type: ignore[attr-defined]
                          data=data, local_first=True)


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

