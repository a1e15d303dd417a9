# A single end-effector pose (untimed). Default: the T3R3 reference tip position of docs/method.md §6.4.
name: pose
position: [2.0, 0.125, 0.5]   # m
rotation: null                # optional 3×3 rotation matrix, e.g. [[0,1,0],[1,0,0],[0,0,-1]]
