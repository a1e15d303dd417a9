"""Build the position-IK plugin and its tracking options from the ``ik`` config group.

Every key of a ``configs/ik/*.yaml`` node is a constructor argument of its plugin, so
``hydra.utils.instantiate(cfg.ik)`` builds it; the registry parses them (types, and the ranges
declared beside the plugin's dataclass fields). The tracking keys ``seed``, ``previous`` (joint
values in config units: deg for R, m for P; null → the robot config's ``seed`` / the seed),
``stop_on_failure``, ``multistart`` and ``constraints`` are the schema :class:`TrackingConfig`,
parsed from the node the same way for every plugin (a plugin that declares them, as
:class:`~pipeline.ik.plugin_base.IKPlugin` does, also receives them and sets their defaults);
:func:`build_ik` returns them as :class:`~pipeline.ik.tracking.TrackingOptions` (SI units).
"""

from __future__ import annotations

import inspect
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from ..errors import ConfigError
from ..protocols import PositionIK
from ..registry import constructor_parameters, instantiate_plugin
from ..schema import at_least, expects, parse, per_joint, unit
from ..robot.model import RobotModel
from ..validate import as_float_array
from .constraints import parse_constraints
from .tracking import TrackingOptions

_JOINT_UNITS = per_joint(unit("deg for R joints, m for P"))


@dataclass(frozen=True)
class TrackingConfig:
    """The tracking keys of an ``ik`` node (config units), the same for every plugin; a plugin
    whose constructor declares one of them gets it too, and its default is the plugin's."""

    seed: tuple[float, ...] | None = field(default=None, metadata=_JOINT_UNITS)
    previous: tuple[float, ...] | None = field(default=None, metadata=_JOINT_UNITS)
    stop_on_failure: bool = False
    multistart: int = field(default=8, metadata=at_least(0))
    constraints: tuple[Any, ...] | None = field(default=None, metadata=expects(
        lambda _: "a list of constraint entries ({type: plane, …}) or null"))


#: the tracking keys of an ``ik`` node (not passed to a plugin that does not declare them)
OPTION_KEYS = tuple(f.name for f in fields(TrackingConfig))


def _joint_vector(value: Sequence[float] | None, key: str, robot: RobotModel
                  ) -> np.ndarray | None:
    """A parsed per-joint vector in config units as SI values (one entry per joint)."""
    if value is None:
        return None
    return robot.from_display_units(as_float_array(list(value), key, (robot.n,)))


def _plain(cfg: Any) -> dict:
    if isinstance(cfg, dict):
        return dict(cfg)
    try:
        from omegaconf import OmegaConf

        return OmegaConf.to_container(cfg, resolve=True)  # type: ignore[return-value]
    except ValueError:
        return dict(cfg)


def tracking_config(node: Mapping[str, Any], solver: PositionIK) -> TrackingConfig:
    """The tracking keys of the ``ik`` node ``node``: given values, else the defaults of the
    plugin's constructor where it declares the key, else :class:`TrackingConfig`'s."""
    declared = constructor_parameters(type(solver))[0]
    values = {k: declared[k].default for k in OPTION_KEYS
              if k in declared and declared[k].default is not inspect.Parameter.empty}
    values.update({k: node[k] for k in OPTION_KEYS if k in node})
    return parse(TrackingConfig, values, "ik")


def build_ik(cfg: Mapping[str, Any], robot: RobotModel,
             robot_seed: Sequence[float] | None = None) -> tuple[PositionIK, TrackingOptions]:
    """The ik plugin and the tracking options for ``robot``.

    The plugin's own arguments (types, ranges declared beside its dataclass fields) are parsed
    by the registry; the tracking keys by :func:`tracking_config`; only what depends on the
    robot (one value per joint, the constraints' links) is checked here.

    Args:
        cfg: the ``ik`` config node. robot: the robot. robot_seed: the robot config's ``seed``
            (config units), used when ``ik.seed`` is null.

    Returns:
        (plugin, tracking options in SI units); the ``constraints`` are parsed into a
        ConstraintSet for ``robot`` and handed to the plugin.

    Raises:
        ConfigError: malformed seed/previous/constraints/restart options, contradictory linear
            constraints, or constraints given to a plugin that does not take them.
    """
    node = _plain(cfg)
    solver = instantiate_plugin("ik", node, PositionIK, reserved=OPTION_KEYS)
    opts = tracking_config(node, solver)
    for key, p in constructor_parameters(type(solver))[0].items():   # e.g. sla's weights
        if p.metadata.get("per_joint") and node.get(key) is not None:
            _joint_vector(node[key], f"ik.{key}", robot)
    seed = _joint_vector(opts.seed, "ik.seed", robot)
    if seed is None:
        seed = _joint_vector(robot_seed, "robot.seed", robot)
    previous = _joint_vector(opts.previous, "ik.previous", robot)
    constraints = parse_constraints(list(opts.constraints or ()), robot)
    takes = solver.takes_constraints
    if (constraints.size or constraints.hooks) and not takes:
        raise ConfigError(f"ik.constraints: plugin {node.get('_target_')!r} does not take "
                          "extra constraints; remove ik.constraints or use ik=sla.")
    if takes:
        solver.use_constraints(constraints)
    return solver, TrackingOptions(seed=seed, previous=previous,
                                   stop_on_failure=opts.stop_on_failure,
                                   multistart=opts.multistart)
