# @package _global_
# Table 3.8 of the reference study: T3R3 frequencies f1…f6 at tip (1.0,0.25,0.5), full model vs
# Guyan vs component mode synthesis with 8…15 retained coordinates.
defaults:
  - override /robot: t3r3
  - override /task: pose
stages: [task, kinematics, modal, reduction]
task:
  position: [1.0,0.25,0.5]
reduction:
  n_retained: [8, 9, 10, 11, 12, 13, 14, 15]
report:
  kind: table
  ref: "Table 3.8"
  title: "T3R3 natural frequencies (Hz) at tip (1.0,0.25,0.5): full vs reduced models"
  table: frequencies
  methods: [guyan, cms]
  variants: "Our variants: full = the T3R3 beam FE model (docs/method.md §6) at the pose's IK solution, its lowest six modes; guyan = Guyan condensation to n physical masters, the n DOF with the lowest K_ii/M_ii in one ranking (reduction=guyan, selection=ratio; the study ranks the same way but does not list its masters); cms = Craig–Bampton (reduction=cms): n − n//2 interface DOF by the same ranking plus n//2 fixed-interface normal modes (the study does not list its split). Differences use the study's own full model as the reference for the study's errors and ours for ours."
  reference:            # the study's values, transcribed from its scan (null = illegible)
    full: [24.564, 25.45, 66.67, 70.64, 231.96, 257.98]
    guyan:
      8: [24.59, 25.47, 66.78, 70.85, 360.42, 506.15]
      10: [24.57, 25.47, 66.75, 70.74, 238.94, 505.39]
      15: [24.57, 25.47, 66.73, 70.71, 232.44, null]
    cms:
      8: [24.57, 25.46, 66.68, 70.64, null, 347.52]
      10: [24.56, 25.45, 66.68, 70.64, 232.22, 258.08]
      15: [24.56, 25.45, 66.99, 72.67, 239.29, 258.2]
  explanations:         # why ours differs from the study beyond 1 % (per method); none = unexplained
    guyan: "with 10 masters the 10th is a five-way tie: the DOF ranked 10–14 have the same K_ii/M_ii (5.011e8 1/s² at this pose) and our ranking keeps the lowest DOF index; the tied DOF ranked 13 instead gives f5 = 238.81 Hz against the study's 238.94 (tests/test_report_guyan_ties.py), so the study broke the tie otherwise (ranked 11 at Table 3.6's pose, 13 at Table 3.8's: an order among equal ratios that round-off can decide). With 8 and 15 masters no tie is split and ours agree with the study's to 0.3 %."
    cms: "our Craig–Bampton reduction (docs/method.md §8.2) chooses its interface DOF and fixed-interface modes itself; the study does not list its choice, and with the same count of coordinates a different choice gives different upper modes."
