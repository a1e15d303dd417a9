# Least-squares baseline (docs/method.md §4.2): the package's Levenberg–Marquardt (pipeline/ik/global_search.py lm_phase).
_target_: flexarm.plugins.ik.lsm.LSM
seed: null
previous: null
stop_on_failure: false
multistart: 8
constraints: []         # checked by rejection only
restarts: 20            # extra starts per solve when it fails (Halton points inside the limits)
time_budget_s: null     # wall-time limit of one solve's restarts, s; null = none
restart_seed: 0
tol: 1.0e-10
max_iter: 200
damping: 1.0            # initial weight w of the damping λ = w·½‖F‖²
orientation: true
