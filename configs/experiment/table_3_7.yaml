# @package _global_
# Table 3.7 of the reference study: T3R3 frequencies f1…f6 at tip (2.0,0.125,0.5), full model vs
# Guyan vs component mode synthesis with 8…15 retained coordinates.
defaults:
  - override /robot: t3r3
  - override /task: pose
stages: [task, kinematics, modal, reduction]
task:
  position: [2.0,0.125,0.5]
reduction:
  n_retained: [8, 9, 10, 11, 12, 13, 14, 15]
report:
  kind: table
  ref: "Table 3.7"
  title: "T3R3 natural frequencies (Hz) at tip (2.0,0.125,0.5): full vs reduced models"
  table: frequencies
  methods: [guyan, cms]
  variants: "Our variants: full = the T3R3 beam FE model (docs/method.md §6) at the pose's IK solution, its lowest six modes; guyan = Guyan condensation to n physical masters, the n DOF with the lowest K_ii/M_ii in one ranking (reduction=guyan, selection=ratio; the study ranks the same way but does not list its masters); cms = Craig–Bampton (reduction=cms): n − n//2 interface DOF by the same ranking plus n//2 fixed-interface normal modes (the study does not list its split). Differences use the study's own full model as the reference for the study's errors and ours for ours."
  reference: null
  reference_note: "The study's Table 3.7 is illegible in the scan: only the project's values are shown."
