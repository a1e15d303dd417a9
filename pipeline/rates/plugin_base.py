"""The part every rate-solver plugin shares: the problem options of the ``rates`` config node.

The options below say which constraints and objective the rate problems get (they are built by
:mod:`pipeline.rates.problem`); they are keyword arguments of every built-in rate plugin, so a
``rates`` config node holds only constructor arguments and ``hydra.utils.instantiate(cfg.rates)``
builds the plugin. :func:`pipeline.rates.config.rate_options` turns them into the checked
:class:`~pipeline.rates.problem.RateOptions` (SI units, since rows and norms mix joint types).
"""

from __future__ import annotations

from typing import Any

from ..protocols import RateSolverDefaults


class RatePlugin(RateSolverDefaults):
    """Base of the rate plugins: stores the problem options.

    Args:
        use_rate_limits: |q̇| ≤ robot.max_velocity, |q̈| ≤ robot.max_acceleration.
        use_position_limits: bounds from the joint-position limits over the next step.
        dt: s, step of those bounds; None: the task sample spacing.
        linear_rows: list of ``{a: [n numbers], b: number, applies_to: velocity|acceleration|
            both}`` meaning a · x ≤ b.
        secondary: ``none`` (minimum norm) | ``mid_range``; secondary_gain: 1/s.
        speed_limit: rad/s, the nonlinear ‖q̇_S‖₂ ≤ speed_limit (solvers that handle nonlinear
            constraints only); speed_limit_joints: 0-based joints S (None: all).
    """

    def __init__(self, *, use_rate_limits: bool = True, use_position_limits: bool = True,
                 dt: float | None = None, linear_rows: Any = None, secondary: str = "none",
                 secondary_gain: float = 1.0, speed_limit: float | None = None,
                 speed_limit_joints: Any = None) -> None:
        self.problem_options = {
            "use_rate_limits": use_rate_limits, "use_position_limits": use_position_limits,
            "dt": dt, "linear_rows": linear_rows, "secondary": secondary,
            "secondary_gain": secondary_gain, "speed_limit": speed_limit,
            "speed_limit_joints": speed_limit_joints}
