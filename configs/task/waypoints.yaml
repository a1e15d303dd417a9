# Straight rest-to-rest segments through waypoints, docs/method.md §3.3. Defaults: the three T3R3 tip
# positions of docs/method.md §6.6.
name: waypoints
points:                   # m, at least two
  - [2.0, 0.25, 0.5]
  - [2.0, 0.125, 0.5]
  - [1.0, 0.25, 0.5]
rotations: null           # optional: one 3×3 rotation per waypoint (SO(3) geodesic in between)
rotation: null            # optional: one constant 3×3 rotation (not with rotations)
duration: 1.0             # s per segment
durations: null           # optional list of per-segment durations (s); overrides duration
dt: 0.05                  # s, largest sample step
timing: cycloidal         # cycloidal | trapezoidal | quintic
accel_fraction: 0.25      # trapezoidal only
