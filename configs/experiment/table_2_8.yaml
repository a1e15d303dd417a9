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
  metric: rates_solve_median_s
  rows: {group: rates, values: [simplex, qp, sla, lsm]}
  columns: {group: robot, values: [t3r3]}
  reference_s:
    simplex: [0.015]
    qp: [0.018]
