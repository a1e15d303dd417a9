# Rate solver karmarkar: min |J x - b|_1 + delta |x - x_ref|_1 by Karmarkar's projective method.
_target_: flexarm.plugins.rates.karmarkar.KarmarkarRateSolver
delta: 1.0e-6               # relative to max |J_ij|; selects a solution of redundant arms
alpha: 0.99                 # step: fraction of the distance to the boundary (long) or radius (classical)
step: long                  # long | classical (Karmarkar's alpha = 0.25)
tol: 1.0e-9                 # relative gap at which the iteration stops
max_iter: 500               # projective steps per attempt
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
