# @package _global_
# Table 3.2 of the reference study: forced-response (transient) time by linear solver.
defaults:
  - override /robot: t3r3
  - override /task: plate
stages: [task, kinematics, transient]
task:
  sides: [1]
report:
  kind: table
  ref: "Table 3.2"
  title: "T3R3 transient response over the plate's first side: stage time by linear solver"
  table: solve_time
  metric: transient_s        # each run: seconds of its transient stage (23 Newmark steps)
  repeats: 3
  unit: s
  peers:
    - {label: "SuperLU / LAPACK (scipy_lapack)", overrides: [linsolver=scipy_lapack]}
  rows: {group: linsolver, values: [skyline_ldlt, ldlt, qr, cholesky]}
  columns: {group: robot, values: [t3r3]}
  reference_s:
    skyline_ldlt: [10.97]
    ldlt: [13.84]
    qr: [19.41]
    cholesky: [15.25]
  variants: "Our variants: skyline_ldlt = LDLᵀ in skyline (profile) storage (the study's fastest), ldlt = LDLᵀ on full storage, qr = Householder QR, cholesky = Cholesky, each the project's own kernel (plugins/linsolver); peer scipy_lapack = SciPy's wrapper of SuperLU (sparse) / LAPACK (dense), plugins/linsolver/scipy_lapack.py. `transient_s` is the whole transient stage — 23 Newmark steps of 0.01495 s, each re-assembling M(q), K(q) and the loads, then factorising A₁ and solving — so every row holds the same assembly work and differs only by the solver; the study's times are its whole forced-response runs."
