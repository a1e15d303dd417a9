# T3R3 flexible-arm FE model, docs/method.md §6.4 (reference Table 3.1 and its program listing).
# kind: robot — nodes are material points {link: i, point: [x, y, z]} of the robot's links
# (point in link i's frame, m; standard DH of configs/robot/t3r3.yaml) and follow forward
# kinematics at each configuration. Link 2's frame origin is the elbow (x along the upper arm),
# link 3's frame origin is the forearm tip / wrist centre (x along the forearm), so in link 3 the
# elbow is at (-1.5113, 0, 0) and the motor end of the rear extension at (-1.6617, 0, 0).
# Schema: see pipeline/fe/structure.py (shared keys) and pipeline/fe/robot_structure.py.
name: t3r3
kind: robot
reference_point: [0, 0, 10]     # the study's P for the direction cosines (world, m)
refine: 1                       # multiplies every member's n_elements (mesh refinement)
materials:
  steel: {E: 2.0e11, rho: 7800, nu: 0.3}
  aluminium: {E: 6.894e10, rho: 2700, nu: 0.3}
sections:
  # hollow square 0.1524 outer / 0.1143 inner (values as printed in docs/method.md §6.4; J = polar moment)
  upper_arm: {A: 0.01016, Iy: 3.07295e-5, Iz: 3.07295e-5, J: 6.14591e-5}
  # hollow circle 0.1524 / 0.1143
  forearm: {A: 0.00798, Iy: 1.81e-5, Iz: 1.81e-5, J: 3.62e-5}
nodes:
  shoulder: {link: 1, point: [0, 0, 0]}            # base node, fixed (on the joint-2 axis)
  elbow: {link: 2, point: [0, 0, 0]}               # on the joint-3 axis
  tip: {link: 3, point: [0, 0, 0]}                 # wrist centre
  motor_end: {link: 3, point: [-1.6617, 0, 0]}     # 0.1504 m behind the elbow
members:
  - {name: upper_arm, from: shoulder, to: elbow, link: 2, section: upper_arm, material: steel,
     n_elements: 4}
  - {name: forearm, from: elbow, to: tip, link: 3, section: forearm, material: aluminium,
     n_elements: 6}
  - {name: rear_extension, from: elbow, to: motor_end, link: 3, section: forearm,
     material: aluminium, n_elements: 1}
masses:                          # translational DOF only
  - {node: elbow, mass: 25.0}      # drive motors, 50 kg split over the rear extension's nodes
  - {node: motor_end, mass: 25.0}
  - {node: tip, mass: 25.0}        # gripper
supports:
  shoulder: all
tip: tip
# 11 elements, 12 nodes, 66 free DOF.
