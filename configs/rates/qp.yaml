# Rate solver qp: min |J x - b|^2 + eps |x - x_k|^2 (proximal rounds) under bounds and rows.
_target_: flexarm.plugins.rates.qp.QPRateSolver
backend: active_set         # active_set (alias wolfe): own solver | daqp | osqp | piqp | proxqp | quadprog | highs
regularization: 1.0e-6      # eps relative to trace(J^T J)/n
max_outer: 10               # proximal rounds (stops when x no longer moves)
residual_tol: 1.0e-9        # success: |J x - b| <= residual_tol (1 + |b|)
tolerance: 1.0e-10          # feasibility tolerance of the own solver
backend_options: null       # extra keyword arguments for qpsolvers.solve_problem
polish: true                # finish each qpsolvers round with the exact KKT point of its active set
# Problem options (keyword arguments of every rate plugin, pipeline/rates/plugin_base.py; SI):
use_rate_limits: true       # |qd| <= robot.max_velocity, |qdd| <= robot.max_acceleration
use_position_limits: true   # bounds from the joint-position limits over the next step
dt: null                    # s, step of those bounds; null = the task sample spacing
linear_rows: null           # list of {a: [n numbers], b: number, applies_to: velocity|acceleration|both}: a.x <= b
secondary: none             # none (x_ref = 0, minimum norm) | mid_range (pull toward mid-range)
secondary_gain: 1.0         # 1/s, gain of mid_range
speed_limit: null           # rad/s, nonlinear |qd_S|_2 <= speed_limit (sla only; others refuse it)
speed_limit_joints: null    # 0-based joints S of speed_limit; null = all
