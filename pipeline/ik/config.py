"""Build the position-IK plugin and its tracking options from the ``ik`` config group.

The keys ``seed``, ``previous`` (joint values in config units: deg for R, m for P; null → the
robot config's ``seed`` / the seed), ``stop_on_failure``, ``multistart`` and ``constraints`` are
tracking/problem options; every other key is a constructor argument of the plugin
(``_target_`` selects it, built with ``hydra.utils.instantiate``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..errors import ConfigError
from ..protocols import PositionIK
from ..registry import instantiate_plugin
from ..robot.model import RobotModel
from ..validate import as_float_array
from .constraints import parse_constraints
from .tracking import TrackingOptions

OPTION_KEYS = ("seed", "previous", "stop_on_failure", "multistart", "constraints")


def _joint_vector(value: Any, key: str, robot: RobotModel) -> np.ndarray | None:
    if value is None:
        return None
    vals = as_float_array(list(value) if not np.isscalar(value) else value, key, (robot.n,))
    return robot.from_display_units(vals)


def _plain(cfg: Any) -> dict:
    if isinstance(cfg, dict):
        return dict(cfg)
    try:
        from omegaconf import OmegaConf

        return OmegaConf.to_container(cfg, resolve=True)  # type: ignore[return-value]
    except ValueError:
        return dict(cfg)


def build_ik(cfg: Mapping[str, Any], robot: RobotModel,
             robot_seed: Sequence[float] | None = None) -> tuple[PositionIK, TrackingOptions]:
    """The ik plugin and the tracking options for ``robot``.

    Args:
        cfg: the ``ik`` config node. robot: the robot. robot_seed: the robot config's ``seed``
            (config units), used when ``ik.seed`` is null.

    Raises:
        ConfigError: malformed seed/previous/constraints, contradictory linear constraints, or
            constraints given to a plugin that does not take them.
    """
    node = _plain(cfg)
    seed = _joint_vector(node.get("seed"), "ik.seed", robot)
    if seed is None:
        seed = _joint_vector(robot_seed, "robot.seed", robot)
    previous = _joint_vector(node.get("previous"), "ik.previous", robot)
    multistart = node.get("multistart", 8)
    if not isinstance(multistart, (int, np.integer)) or isinstance(multistart, bool) \
            or multistart < 0:
        raise ConfigError(f"ik.multistart: expected a non-negative integer, got {multistart!r}.")
    stop = node.get("stop_on_failure", False)
    if not isinstance(stop, bool):
        raise ConfigError(f"ik.stop_on_failure: expected true or false, got {stop!r}.")
    constraints = parse_constraints(node.get("constraints"), robot)
    solver = instantiate_plugin("ik", node, PositionIK, reserved=OPTION_KEYS)
    if constraints.size or constraints.hooks:
        if not hasattr(solver, "constraints"):
            raise ConfigError(f"ik.constraints: plugin {node.get('_target_')!r} does not take "
                              "extra constraints; remove ik.constraints or use ik=sla.")
        solver.constraints = constraints
    return solver, TrackingOptions(seed=seed, previous=previous, stop_on_failure=stop,
                                   multistart=int(multistart))
