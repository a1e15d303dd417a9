"""Build the position-IK plugin and its tracking options from the ``ik`` config group.

Every key of a ``configs/ik/*.yaml`` node is a constructor argument of its plugin, so
``hydra.utils.instantiate(cfg.ik)`` builds it. The tracking/problem options ``seed``,
``previous`` (joint values in config units: deg for R, m for P; null → the robot config's
``seed`` / the seed), ``stop_on_failure``, ``multistart`` and ``constraints`` are fields of
:class:`~pipeline.ik.plugin_base.IKPlugin`; :func:`build_ik` reads them from the built plugin,
checks them and returns them as :class:`~pipeline.ik.tracking.TrackingOptions` (SI units). A
third-party plugin that does not derive from IKPlugin gets these keys removed from its node.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..errors import ConfigError
from ..protocols import PositionIK, PositionIKDefaults
from ..registry import instantiate_plugin
from ..robot.model import RobotModel
from ..validate import as_float_array
from .constraints import parse_constraints
from .plugin_base import IKPlugin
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


def _is_ik_plugin(target: Any) -> bool:
    """Whether ``_target_`` names a registered subclass of IKPlugin (nothing unregistered is
    imported: the registry then refuses it)."""
    from ..registry import registered_targets

    if not isinstance(target, str) or target not in registered_targets("ik"):
        return False
    module, _, attr = target.rpartition(".")
    try:
        import importlib

        cls = vars(importlib.import_module(module)).get(attr)
    except ImportError:  # instantiate_plugin explains
        return False
    return isinstance(cls, type) and issubclass(cls, IKPlugin)


def _check_plugin_options(solver: IKPlugin) -> None:
    """The cold-start options of an IK plugin (types and ranges)."""
    r = solver.restarts
    if not isinstance(r, (int, np.integer)) or isinstance(r, bool) or r < 0:
        raise ConfigError(f"ik.restarts: expected a non-negative integer, got {r!r}.")
    b = solver.time_budget_s
    if b is not None and (isinstance(b, bool) or not isinstance(b, (int, float)) or b <= 0):
        raise ConfigError(f"ik.time_budget_s: expected a positive number of seconds or null, "
                          f"got {b!r}.")
    s = solver.restart_seed
    if not isinstance(s, (int, np.integer)) or isinstance(s, bool) or s < 0:
        raise ConfigError(f"ik.restart_seed: expected a non-negative integer, got {s!r}.")


def build_ik(cfg: Mapping[str, Any], robot: RobotModel,
             robot_seed: Sequence[float] | None = None) -> tuple[PositionIK, TrackingOptions]:
    """The ik plugin and the tracking options for ``robot``.

    Args:
        cfg: the ``ik`` config node. robot: the robot. robot_seed: the robot config's ``seed``
            (config units), used when ``ik.seed`` is null.

    Returns:
        (plugin, tracking options in SI units); an IKPlugin's ``constraints`` are parsed into
        a ConstraintSet for ``robot``.

    Raises:
        ConfigError: malformed seed/previous/constraints/restart options, contradictory linear
            constraints, or constraints given to a plugin that does not take them.
    """
    node = _plain(cfg)
    native = _is_ik_plugin(node.get("_target_"))
    solver = instantiate_plugin("ik", node, PositionIK, reserved=() if native else OPTION_KEYS)
    if isinstance(solver, IKPlugin):
        _check_plugin_options(solver)
        opts = {"seed": solver.seed, "previous": solver.previous,
                "stop_on_failure": solver.stop_on_failure, "multistart": solver.multistart,
                "constraints": solver.constraints}
    else:
        opts = {k: node.get(k) for k in OPTION_KEYS}
        opts["stop_on_failure"] = bool(opts["stop_on_failure"] or False)
        opts["multistart"] = 8 if opts["multistart"] is None else opts["multistart"]
    seed = _joint_vector(opts["seed"], "ik.seed", robot)
    if seed is None:
        seed = _joint_vector(robot_seed, "robot.seed", robot)
    previous = _joint_vector(opts["previous"], "ik.previous", robot)
    multistart = opts["multistart"]
    if not isinstance(multistart, (int, np.integer)) or isinstance(multistart, bool) \
            or multistart < 0:
        raise ConfigError(f"ik.multistart: expected a non-negative integer, got {multistart!r}.")
    stop = opts["stop_on_failure"]
    if not isinstance(stop, bool):
        raise ConfigError(f"ik.stop_on_failure: expected true or false, got {stop!r}.")
    constraints = parse_constraints(opts["constraints"], robot)
    takes = isinstance(solver, PositionIKDefaults) and solver.takes_constraints
    if (constraints.size or constraints.hooks) and not takes:
        raise ConfigError(f"ik.constraints: plugin {node.get('_target_')!r} does not take "
                          "extra constraints; remove ik.constraints or use ik=sla.")
    if takes:
        solver.use_constraints(constraints)
    return solver, TrackingOptions(seed=seed, previous=previous, stop_on_failure=stop,
                                   multistart=int(multistart))
