"""Reference configurations of the T3R3 model (docs/method.md §6.4, §6.6) for verification and benchmarks.

The runner gets q from the IK stage; this closed-form elbow-up solution of the arm's position
equations (docs/method.md §2.1) is only an independent source of q for the verification suite, the tests
and the benchmarks.
"""

from __future__ import annotations

import numpy as np

from ..errors import ConfigError

T3R3_L2, T3R3_L3 = 1.016, 1.5113
#: tip (wrist-centre) positions of the study's Tables 3.6–3.8 (m)
T3R3_TIP_POSITIONS = np.array([[2.0, 0.25, 0.5], [2.0, 0.125, 0.5], [1.0, 0.25, 0.5]])


def t3r3_elbow_up(position, l2: float = T3R3_L2, l3: float = T3R3_L3) -> np.ndarray:
    """Joint values (6,) (rad) placing the T3R3 wrist centre at ``position`` (3,) m, elbow up
    (θ3 < 0), wrist joints zero."""
    x, y, z = np.asarray(position, float)
    r = np.hypot(x, y)
    c3 = (r * r + z * z - l2 * l2 - l3 * l3) / (2 * l2 * l3)
    if abs(c3) > 1:
        raise ConfigError(f"tip position {list(position)} is out of the T3R3 arm's reach "
                          f"({abs(l2 - l3):.4g}…{l2 + l3:.4g} m from the shoulder).")
    t3 = -np.arccos(c3)
    t2 = np.arctan2(z, r) - np.arctan2(l3 * np.sin(t3), l2 + l3 * np.cos(t3))
    return np.array([np.arctan2(y, x), t2, t3, 0.0, 0.0, 0.0])
