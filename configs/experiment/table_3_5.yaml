# @package _global_
# Table 3.5 of the reference study: the stacked velocity analysis of the plate sides (T3R3) as
# one block-diagonal LP of 264, 528 and 1056 non-negative variables, simplex vs Karmarkar.
# Computed by flexarm.pipeline.report_lp (no pipeline run: the LP is built from the plate task).
defaults:
  - override /robot: t3r3
  - override /task: plate
stages: [task]
report:
  kind: table
  ref: "Table 3.5"
  title: "Stacked velocity analysis of the plate sides as one LP: time per solve (median) and iterations"
  table: lp_stacked
  sides: [1, 2, 4]          # plate sides stacked: 264, 528, 1056 variables
  repeats: 5                # solves per size and method; the table shows the median
  methods:                  # label: [linprog method, options]
    simplex (own): [simplex, {}]
    simplex (own, point by point): [simplex, {decompose: true}]   # the independent blocks one by one
    Karmarkar (own, long steps α=0.99): [karmarkar, {}]
    Karmarkar (own, α=1/4): [karmarkar, {alpha: 0.25, step: classical, max_iter: 5000}]
    HiGHS simplex: [highs, {solver: simplex}]
    HiGHS IPM: [highs, {solver: ipm}]
  reference_s:              # VAX-8800 seconds of the study, per size
    simplex (own): [7.86, 56.80, 502.87]
    Karmarkar (own, long steps α=0.99): [12.42, 84.89, 417.49]
