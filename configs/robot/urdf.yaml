# Any URDF that Pinocchio loads: robot.source=PATH or example_robot_data:NAME (ur5, panda, z1, …).
kind: urdf
name: null                 # default: the URDF file's stem
source: example_robot_data:ur5
tool_frame: null           # default: the model's last frame; other joints are locked
seed: null                 # default: the middle of the joint limits
workpieces:
  plate: {center: [0.5, 0.0, 0.3], normal: [1, 0, 0], first_side: [0, 0, 1]}
  stepped_shaft: {scale: 1.0, offset: [0.0, 0.0, 0.0]}
