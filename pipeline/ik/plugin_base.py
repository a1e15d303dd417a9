"""The part every position-IK plugin shares: its common keyword parameters and the problem set-up.

:class:`IKPlugin` is a keyword-only dataclass with ``tol``, ``orientation`` and ``constraints``;
the plugins are dataclasses derived from it, so their constructors only store their keyword
parameters (what hydra.utils.instantiate passes). It turns a solve call into an
:class:`~pipeline.ik.problem.IKProblem`, parsing raw ``ik.constraints`` config lists once per
robot.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..protocols import PoseTarget
from ..robot.model import RobotModel
from .constraints import ConstraintSet, parse_constraints
from .problem import IKProblem, make_problem


@dataclass(kw_only=True, eq=False)
class IKPlugin:
    """Base of the IK plugins.

    Args:
        tol: residual tolerance (m, rad).
        orientation: use the target rotation when given (SO(3) log residual).
        constraints: extra constraints (a ConstraintSet from build_ik, or the raw config list).
    """

    tol: float = 1e-10
    orientation: bool = True
    constraints: Any = None
    _cache: dict = field(default_factory=dict, init=False, repr=False)

    def constraint_set(self, robot: RobotModel) -> ConstraintSet | None:
        """The constraints for ``robot``: a packed set as given, a raw config list parsed once."""
        constraints = self.constraints
        if constraints is None or isinstance(constraints, ConstraintSet):
            return constraints
        hit = self._cache.get(id(robot))
        if hit is None or hit[0] is not robot:
            hit = (robot, parse_constraints(list(constraints), robot))
            self._cache[id(robot)] = hit
        return hit[1]

    def problem(self, robot: RobotModel, target: PoseTarget, q_start: np.ndarray,
                q_previous: np.ndarray | None = None) -> IKProblem:
        """The prepared solve (start clipped into the limits, task rows, evaluator)."""
        return make_problem(robot, target, q_start, q_previous, self.constraint_set(robot),
                            bool(self.orientation))
