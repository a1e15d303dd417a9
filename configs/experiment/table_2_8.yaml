# @package _global_
# Table 2.8 of the reference study: CPU time per velocity solution of the T3R3 by method.
defaults:
  - override /robot: t3r3
  - override /task: plate
stages: [task, kinematics]
report:
  kind: table
  ref: "Table 2.8"
  title: "Velocity + acceleration analysis of the T3R3 on the plate: median time per sample"
  table: solve_time
  metric: rates_solve_median_s   # each run: median time of its 41 velocity + acceleration solutions
  repeats: 3
  rows: {group: rates, values: [complex, simplex, qp, sla, lsm]}
  columns: {group: robot, values: [t3r3]}
  peers:
    - {label: "qp (qpsolvers DAQP)", overrides: [rates=qp, rates.backend=daqp], backend_share: true}
    - {label: "qp (qpsolvers HiGHS)", overrides: [rates=qp, rates.backend=highs], backend_share: true}
  reference_s:
    complex: [2.8]
    simplex: [0.015]
    qp: [0.018]
  variants: "Our variants: complex = Box's method (rates=complex); simplex = min ‖J q̇ − Ẋ‖₁ as an LP with the project's two-phase simplex (rates=simplex); qp = min ‖J q̇ − Ẋ‖² by proximal rounds (+ ε‖q̇ − q̇ₖ‖², ε = 1e-6·trace(JᵀJ)/n) under the rate and position-limit bounds with the project's dual active-set (Goldfarb–Idnani) QP (rates=qp, backend active_set; the study used Wolfe's method — rates.backend=wolfe is only an alias of the same active-set solver); sla, lsm: the project's own (no study value). Peer rows (qpsolvers DAQP / HiGHS): the median is flexarm's whole qp plugin around the backend — proximal rounds (each one backend solve), an active-set polish of each round and the KKT certificate — not the backend alone; the rows below them split that time into the backend's calls alone and flexarm's wrapper."
  note: "Our time per sample covers two solves (the velocity and the acceleration problem); the study's is one velocity solution. The complex row is Box's method (rates=complex), derivative free, stopped at a residual of 1e-7 (1 + |b|)."
