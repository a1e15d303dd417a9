# Box's complex method baseline (SPEC §4.2), derivative free and slow.
_target_: flexarm.plugins.ik.complex.Complex
seed: null
previous: null
stop_on_failure: false
multistart: 0
constraints: []
tol: 1.0e-10
max_evals: 200000
alpha: 1.3              # reflection factor
radius_deg: 5.0         # initial spread of the complex around the start
movement_weight: 1.0e-24
seed_random: 0
orientation: true
