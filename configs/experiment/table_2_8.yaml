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
    - {label: "qp (qpsolvers DAQP)", overrides: [rates=qp, rates.backend=daqp]}
    - {label: "qp (qpsolvers HiGHS)", overrides: [rates=qp, rates.backend=highs]}
  reference_s:
    complex: [2.8]
    simplex: [0.015]
    qp: [0.018]
  note: "Our time per sample covers two solves (the velocity and the acceleration problem); the study's is one velocity solution. The complex row is Box's method (rates=complex), derivative free, stopped at a residual of 1e-7 (1 + |b|)."
