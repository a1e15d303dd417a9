"""Build the rate solver and its :class:`~pipeline.rates.problem.RateOptions` from the config.

The ``rates`` group node holds the plugin (``_target_`` plus its keyword arguments); the
problem options are keyword arguments of every rate plugin
(:class:`~pipeline.rates.plugin_base.RatePlugin`) and the schema :class:`RateConfig` (types,
units and ranges beside its fields; SI units, since rows and norms mix joints of both types):

- ``use_rate_limits``, ``use_position_limits``: bool, default true;
- ``dt``: s, step for the position-derived bounds (null: the task's sample spacing);
- ``linear_rows``: list of ``{a: [n numbers], b: number, applies_to: velocity|acceleration|both}``
  meaning a · x ≤ b;
- ``secondary``: ``none`` | ``mid_range``; ``secondary_gain``: 1/s;
- ``speed_limit``: rad/s, the nonlinear limit ‖q̇_S‖₂ ≤ speed_limit (``sla`` only; null: none);
  ``speed_limit_joints``: 0-based joints S (null: all). Other plugins refuse it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from typing import Any, Literal

import numpy as np

from ..errors import ConfigError
from ..protocols import RateSolver
from ..registry import instantiate_plugin
from ..robot.model import RobotModel
from ..schema import array, at_least, finite, greater_than, parse
from .problem import LinearRow, RateOptions


@dataclass(frozen=True)
class LinearRowConfig:
    """One ``linear_rows`` entry: a · x ≤ b (``a``: one number per joint, SI units of x)."""

    a: array(None)                                            # type: ignore[valid-type]
    b: float = field(metadata=finite())
    applies_to: Literal["velocity", "acceleration", "both"] = "velocity"


@dataclass(frozen=True)
class RateConfig:
    """The problem options of a ``rates`` node (see the module docstring), checked once; the
    sizes that depend on the robot are checked by :func:`rate_options`."""

    use_rate_limits: bool = True
    use_position_limits: bool = True
    dt: float | None = field(default=None, metadata=greater_than(0.0, finite=True, unit="s"))
    linear_rows: tuple[LinearRowConfig, ...] | None = None
    secondary: Literal["none", "mid_range"] = "none"
    secondary_gain: float = field(default=1.0, metadata=finite(unit="1/s"))
    speed_limit: float | None = field(default=None, metadata=greater_than(
        0.0, finite=True, unit="rad/s or m/s"))
    speed_limit_joints: tuple[int, ...] | None = field(default=None, metadata=at_least(0))


#: the problem-option keys of every rate plugin
OPTION_KEYS = tuple(f.name for f in fields(RateConfig))


def rate_options(cfg: Mapping[str, Any], robot: RobotModel) -> RateOptions:
    """The checked :class:`RateOptions` of a ``rates`` node for ``robot``; raises
    :class:`ConfigError` (key path, value, what is accepted)."""
    c = parse(RateConfig, {k: cfg[k] for k in OPTION_KEYS if k in cfg}, "rates")
    for k, row in enumerate(c.linear_rows or ()):
        if row.a.shape != (robot.n,):
            raise ConfigError(f"rates.linear_rows[{k}].a: expected {robot.n} numbers (one per "
                              f"joint), got {row.a.tolist()}.")
    joints = c.speed_limit_joints
    if joints is not None and (not joints or max(joints) >= robot.n):
        raise ConfigError(f"rates.speed_limit_joints: indices must be in 0…{robot.n - 1} "
                          f"(0-based), got {list(joints)}.")
    return RateOptions(
        use_rate_limits=c.use_rate_limits, use_position_limits=c.use_position_limits, dt=c.dt,
        linear_rows=tuple(LinearRow(np.asarray(r.a, dtype=float), float(r.b), r.applies_to)
                          for r in c.linear_rows or ()),
        secondary=c.secondary, secondary_gain=float(c.secondary_gain),
        speed_limit=c.speed_limit, speed_limit_joints=joints)


def build_rates(cfg: Mapping[str, Any], robot: RobotModel) -> tuple[RateSolver, RateOptions]:
    """The rate-solver plugin of a ``rates`` config node and its checked problem options.

    Raises:
        ConfigError: a bad option, an unknown plugin, or (``qp``) an unavailable backend.
    """
    solver = instantiate_plugin("rates", cfg)
    options = rate_options(solver.problem_options, robot)
    if options.speed_limit is not None and not solver.handles_nonlinear:
        raise ConfigError(f"rates.speed_limit={options.speed_limit} is a nonlinear constraint; "
                          f"only a solver with nonlinear constraints (rates=sla) honours it, "
                          f"not {type(solver).__name__}. Select rates=sla or set "
                          "rates.speed_limit=null.")
    return solver, options
