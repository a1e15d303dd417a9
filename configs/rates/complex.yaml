# Rate solver complex: Box's complex method on min |J x - b|^2 (the study's slow baseline, Table 2.8).
_target_: flexarm.plugins.rates.complex.ComplexRateSolver
residual_tol: 1.0e-7
max_evals: 200000
alpha: 1.3                  # reflection factor
movement_weight: 1.0e-12    # w |x - x_ref|^2: picks a solution of redundant arms
span: 4.0                   # initial scatter in units of |b|/|J|
seed_random: 0
# Problem options (keyword arguments of every rate plugin, pipeline/rates/plugin_base.py; SI):
use_rate_limits: true       # |qd| <= robot.max_velocity, |qdd| <= robot.max_acceleration
use_position_limits: true   # bounds from the joint-position limits over the next step
dt: null                    # s, step of those bounds; null = the task sample spacing
linear_rows: null           # list of {a: [n numbers], b: number, applies_to: velocity|acceleration|both}: a.x <= b
secondary: none             # none (x_ref = 0, minimum norm) | mid_range (pull toward mid-range)
secondary_gain: 1.0         # 1/s, gain of mid_range
speed_limit: null           # rad/s, nonlinear |qd_S|_2 <= speed_limit (sla only; others refuse it)
speed_limit_joints: null    # 0-based joints S of speed_limit; null = all
