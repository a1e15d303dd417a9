# Plate spot welding, docs/method.md §3.1: 40 weld points round an 18 in square plate, 10 intervals per side.
# Placement from the robot config: {center: [x,y,z] m, normal: plate-plane normal,
# first_side: direction of side 1}. Side 2 runs along normal × first_side.
name: plate
placement: ${robot.workpieces.plate}
sides: [1, 2, 3, 4]       # subset of consecutive sides allowed, e.g. [1] for the transient run
side_length: 0.4572       # m
intervals_per_side: 10    # weld points per side (40 in all)
duration: 0.354           # s per side, rest-to-rest
dt: 0.0354                # s, largest sample step (each side gets ceil(duration/dt) intervals)
timing: cycloidal         # cycloidal | trapezoidal | quintic
accel_fraction: 0.25      # trapezoidal only: fraction of each side spent accelerating, (0, 0.5]
rotation: null            # optional constant tool orientation, 3×3 matrix (world axes)
