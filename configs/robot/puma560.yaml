# PUMA-560, docs/method.md §2.2. Modified (Craig) DH; rows [alpha_{i-1}, a_{i-1}, d_i, theta_offset].
kind: dh
name: puma560
convention: modified
dh:
  - [0, 0.0, 0.0, 0]
  - [-90, 0.0, 0.0, 0]
  - [0, 0.4318, 0.127, 0]
  - [-90, 0.02032, 0.4318, 0]
  - [90, 0.0, 0.0, 0]
  - [-90, 0.0, 0.0, 0]
joint_types: [R, R, R, R, R, R]
lower: [-160, -225, -45, -110, -100, -266]
upper: [160, 45, 225, 170, 100, 266]
max_velocity: [500, 500, 500, 600, 600, 600]   # deg/s, project choice: above what the reference tasks need (stepped shaft: 335 deg/s on joint 1; 400 clipped one acceleration through the end-of-step rate bound)
max_acceleration: [4000, 4000, 4000, 6000, 6000, 6000]   # deg/s^2 (m/s^2 for P), project choice
position_joints: 3
seed: [0, -45, 135, 0, 0, 0]
workpieces:
  plate: {center: [0.5, 0.0, -0.1], normal: [1, 0, 0], first_side: [0, 0, 1]}
  stepped_shaft: {scale: 1.0, offset: [0.0, 0.0, 0.0]}
