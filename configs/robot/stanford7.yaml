# Seven-DOF Stanford arm with a prismatic base, docs/method.md §2.5 (project choice: d0 along base z, then
# the Stanford arm of docs/method.md §2.3). Standard DH; rows [alpha, a, d, theta_offset].
kind: dh
name: stanford7
convention: standard
dh:
  - [0, 0.0, 0.0, 0]
  - [-90, 0.0, 0.0, 0]
  - [90, 0.0, 0.1524, 0]
  - [0, 0.0, 0.0, 0]
  - [-90, 0.0, 0.0, 0]
  - [90, 0.0, 0.0, 0]
  - [0, 0.0, 0.0, 0]
joint_types: [P, R, R, P, R, R, R]
lower: [-0.5, -170, -170, 0.127, -170, -90, -170]
upper: [0.5, 170, 170, 0.635, 170, 90, 170]
max_velocity: [2.5, 500, 500, 2.0, 600, 600, 600]   # deg/s (m/s for P), project choice: above what the reference tasks need (minimum-norm rates move the base slide up to 1.96 m/s on the plate)
max_acceleration: [40, 4000, 4000, 30, 6000, 6000, 6000]   # deg/s^2 (m/s^2 for P), project choice (plate: 17 m/s^2 on the slide, 19 on d3)
position_joints: 4
seed: [0.0, 90, 135, 0.3, 0, 0, 0]
workpieces:
  plate: {center: [0.0, 0.4, 0.0], normal: [0, 1, 0], first_side: [0, 0, 1]}
  stepped_shaft: {scale: 0.85, offset: [0.0, 0.0, 0.0]}
