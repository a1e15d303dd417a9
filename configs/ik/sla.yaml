# Successive Linear Approximation position IK (docs/method.md §4.1), the reference method.
_target_: flexarm.plugins.ik.sla.SLA
# every key is a constructor argument: hydra.utils.instantiate(cfg.ik) builds the plugin.
# tracking / problem options (read from the plugin by pipeline.ik.config.build_ik)
seed: null              # first sample's start, deg (R) / m (P); null = the robot config's seed
previous: null          # minimum-movement reference of the first sample; null = the seed
stop_on_failure: false  # true: skip the samples after the first unreachable one
multistart: 8           # extra starts inside the limits when the first sample fails from the seed
constraints: []         # e.g. [{type: plane, link: 3, point: [0,0,0], normal: [0,0,1], offset: 0.1}]
# cold start (docs/ik.md): restarts from well-spread starts when a solve fails from its start
restarts: 100           # extra starts per solve (scrambled Halton points inside the limits); 0 = local only
time_budget_s: null     # wall-time limit of one solve's restarts, s; null = none (deterministic)
restart_seed: 0         # scrambling of the restart sequence
# method options
tol: 1.0e-10            # residual tolerance, m and rad
step_tol: 1.0e-9        # minimum-movement convergence (largest joint step), rad / m
move_limit_deg: 11.5    # initial move limit per iteration (adapted from the progress of U)
max_move_deg: 23.0      # largest move limit
max_iter: 200
orientation: true       # use the task's tool rotation when it has one (SO(3) log residual)
decoupled: false        # spherical-wrist two-step solution (arm joints, then the wrist)
position_joints: null   # arm joints for decoupled; null = found from the model
weights: null           # per-joint weights of the movement term; null = all 1
