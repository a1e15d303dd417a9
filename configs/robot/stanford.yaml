# Stanford arm, docs/method.md §2.3. Standard DH; rows [alpha, a, d, theta_offset]; joint 3 prismatic.
kind: dh
name: stanford
convention: standard
dh:
  - [-90, 0.0, 0.0, 0]
  - [90, 0.0, 0.1524, 0]
  - [0, 0.0, 0.0, 0]
  - [-90, 0.0, 0.0, 0]
  - [90, 0.0, 0.0, 0]
  - [0, 0.0, 0.0, 0]
joint_types: [R, R, P, R, R, R]
lower: [-170, -170, 0.127, -170, -90, -170]   # d3 limits from the study; the rest a project choice
upper: [170, 170, 0.635, 170, 90, 170]
max_velocity: [500, 500, 1.0, 600, 600, 600]   # deg/s (m/s for P), project choice: above what the reference tasks need (stepped shaft: 364 deg/s on joint 1; 400 clipped one acceleration through the end-of-step rate bound)
max_acceleration: [4000, 4000, 10, 6000, 6000, 6000]   # deg/s^2 (m/s^2 for P), project choice
position_joints: 3
seed: [90, 45, 0.4, 0, 0, 0]
workpieces:
  plate: {center: [0.0, 0.4, 0.0], normal: [0, 1, 0], first_side: [0, 0, 1]}
  stepped_shaft: {scale: 0.85, offset: [0.0, 0.0, 0.0]}
