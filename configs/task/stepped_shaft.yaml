# Stepped-shaft gauging, docs/method.md §3.2: H1→H'→A→B→C→D→E→F→G→G'→H1 (10 straight segments).
# Placement from the robot config: {scale, offset: [x,y,z] m}; a point p becomes scale·p + offset.
name: stepped_shaft
placement: ${robot.workpieces.stepped_shaft}
duration: 1.0             # s per segment, rest-to-rest (project choice: the study gives no timing)
durations: null           # optional list of 10 per-segment durations (s); overrides duration
dt: 0.1                   # s, largest sample step
timing: cycloidal         # cycloidal | trapezoidal | quintic
accel_fraction: 0.25      # trapezoidal only
rotation: null            # optional constant tool orientation, 3×3 matrix
