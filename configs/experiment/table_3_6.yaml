# @package _global_
# Table 3.6 of the reference study: T3R3 frequencies f1…f6 at tip (2.0,0.25,0.5), full model vs
# Guyan vs component mode synthesis with 8…15 retained coordinates.
defaults:
  - override /robot: t3r3
  - override /task: pose
stages: [task, kinematics, modal, reduction]
task:
  position: [2.0,0.25,0.5]
reduction:
  n_retained: [8, 9, 10, 11, 12, 13, 14, 15]
report:
  kind: table
  ref: "Table 3.6"
  title: "T3R3 natural frequencies (Hz) at tip (2.0,0.25,0.5): full vs reduced models"
  table: frequencies
  methods: [guyan, cms]
  variants: "Our variants: full = the T3R3 beam FE model (docs/method.md §6) at the pose's IK solution, its lowest six modes; guyan = Guyan condensation to n physical masters, the n DOF with the lowest K_ii/M_ii in one ranking (reduction=guyan, selection=ratio; the study ranks the same way but does not list its masters); cms = Craig–Bampton (reduction=cms): n − n//2 interface DOF by the same ranking plus n//2 fixed-interface normal modes (the study does not list its split). Differences use the study's own full model as the reference for the study's errors and ours for ours."
  reference:            # the study's values, transcribed from its scan (null = illegible)
    full: [21.753, 22.660, 70.803, 76.257, 225.454, 260.288]
    guyan:
      8: [21.76, 22.67, 70.88, 76.50, 322.72, 534.30]
      10: [21.756, 22.676, 70.859, 76.417, 244.596, 533.562]
      15: [21.753, 22.664, 70.846, 76.310, 225.634, 293.553]
    cms:
      8: [21.75, 22.65, 70.90, 76.23, 325.61, 312.87]
      10: [21.755, 22.662, 70.806, 76.257, 225.679, 260.685]   # 70.806 partly illegible
      15: [21.753, 22.662, 70.805, 76.257, 225.472, 260.307]
  explanations:         # why ours differs from the study beyond 1 % (per method); none = unexplained
    guyan: "with 10 masters the 10th is a five-way tie: the DOF ranked 10–14 have the same K_ii/M_ii (4.745e8 1/s² at this pose) and our ranking keeps the lowest DOF index; the tied DOF ranked 11 instead gives f5 = 244.54 Hz against the study's 244.60 (tests/test_report_guyan_ties.py), so the study broke the tie otherwise (ranked 11 at Table 3.6's pose, 13 at Table 3.8's: an order among equal ratios that round-off can decide). With 8 and 15 masters no tie is split and ours agree with the study's to 0.3 %."
    cms: "our Craig–Bampton reduction (docs/method.md §8.2) chooses its interface DOF and fixed-interface modes itself; the study does not list its choice, and with the same count of coordinates a different choice gives different upper modes."
