# A grid of end-effector positions (untimed): every combination of x, y, z (x slowest, z fastest),
# e.g. for a workspace map of natural frequencies (docs/method.md §6.6). Defaults suit the T3R3.
name: grid
x: [1.0, 1.5, 2.0]        # m
y: [0.125, 0.25]          # m
z: [0.5]                  # m
rotation: null            # optional constant 3×3 rotation matrix
