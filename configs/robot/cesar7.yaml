# Seven-DOF redundant arm (CESAR type), docs/method.md §2.4. Standard DH; rows [alpha, a, d, theta_offset].
kind: dh
name: cesar7
convention: standard
dh:
  - [90, 0.0, 0.0, 0]
  - [-90, 0.0, 0.356, 0]
  - [90, 0.029, -0.635, 0]
  - [0, 0.508, 0.0, 0]
  - [-90, 0.0, 0.0, 0]
  - [90, 0.0, 0.0, 0]
  - [0, 0.0, 0.0, 0]
joint_types: [R, R, R, R, R, R, R]
lower: [-180, -180, -180, -180, -180, -180, -180]   # project choice
upper: [180, 180, 180, 180, 180, 180, 180]
max_velocity: [400, 400, 400, 400, 600, 600, 600]   # deg/s (m/s for P), project choice: above what the reference tasks need
max_acceleration: [4000, 4000, 4000, 4000, 6000, 6000, 6000]   # deg/s^2 (m/s^2 for P), project choice
position_joints: 4
seed: [91.21, -10.99, 16.35, 13.71, 0.5796, -89.81, -63.14]   # the study's previous configuration
workpieces:
  plate: {center: [0.5, 0.2, -0.5], normal: [1, 0, 0], first_side: [0, 0, 1]}
  stepped_shaft: {scale: 1.0, offset: [0.0, 0.0, -1.0]}
