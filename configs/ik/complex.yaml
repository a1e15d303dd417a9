# Box's complex method baseline (docs/method.md §4.2), derivative free and slow.
_target_: flexarm.plugins.ik.complex.Complex
seed: null
previous: null
stop_on_failure: false
multistart: 0
constraints: []
restarts: 0             # extra starts per solve when it fails (slow method: none by default)
time_budget_s: null
restart_seed: 0
tol: 1.0e-10
max_evals: 200000
alpha: 1.3              # reflection factor
radius_deg: 5.0         # initial spread of the complex around the start
movement_weight: 1.0e-24
seed_random: 0
orientation: true
