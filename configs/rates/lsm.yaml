# Rate solver lsm: Householder-QR least squares, no inequality constraints (baseline).
_target_: flexarm.plugins.rates.lsm.LSMRateSolver
rank_tol: 1.0e-12
residual_tol: 1.0e-9
# Problem options (keyword arguments of every rate plugin, pipeline/rates/plugin_base.py; SI):
use_rate_limits: true       # |qd| <= robot.max_velocity, |qdd| <= robot.max_acceleration
use_position_limits: true   # bounds from the joint-position limits over the next step
dt: null                    # s, step of those bounds; null = the task sample spacing
linear_rows: null           # list of {a: [n numbers], b: number, applies_to: velocity|acceleration|both}: a.x <= b
secondary: none             # none (x_ref = 0, minimum norm) | mid_range (pull toward mid-range)
secondary_gain: 1.0         # 1/s, gain of mid_range
speed_limit: null           # rad/s, nonlinear |qd_S|_2 <= speed_limit (sla only; others refuse it)
speed_limit_joints: null    # 0-based joints S of speed_limit; null = all
