# T3R3 (Cincinnati-Milacron-type arm), docs/method.md §2.1. Standard DH; angles deg, lengths m.
# Rows: [alpha, a, d, theta_offset]. Wrist rows are a project choice (the study gives no table).
kind: dh
name: t3r3
convention: standard
dh:
  - [90, 0.0, 0.0, 0]
  - [0, 1.016, 0.0, 0]
  - [0, 1.5113, 0.0, 0]
  - [90, 0.0, 0.0, 0]
  - [-90, 0.0, 0.0, 0]
  - [0, 0.0, 0.0, 0]
joint_types: [R, R, R, R, R, R]
joint_names: [waist, shoulder, elbow, wrist_roll, wrist_pitch, wrist_yaw]
lower: [-170, -90, -170, -180, -120, -270]    # project choice
upper: [170, 180, 170, 180, 120, 270]
max_velocity: [180, 180, 180, 360, 360, 360]   # deg/s (m/s for P), project choice: above what the reference tasks need
max_acceleration: [1200, 1200, 1200, 2400, 2400, 2400]   # deg/s^2 (m/s^2 for P), project choice
position_joints: 3        # joints that place the wrist centre (decoupled solution)
seed: [0, 45, -60, 0, 0, 0]   # elbow-up branch (theta3 < 0)
workpieces:
  plate: {center: [1.5, 0.0, 0.5], normal: [1, 0, 0], first_side: [0, 0, 1]}
  stepped_shaft: {scale: 1.0, offset: [0.6, 0.5, 0.2]}   # project choice: the return G'-H1 passes 0.41 m from the shoulder, inside the 0.495 m hole of the workspace
