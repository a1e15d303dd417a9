"""A custom IK constraint hook used by the tests (``tests.ik_hooks:elbow_above``)."""

from __future__ import annotations

import numpy as np

from flexarm.pipeline.ik.problem import link_point_positions

ELBOW_MIN_Z = 0.9


def elbow_above(robot, q):
    """g(q) = ELBOW_MIN_Z − z of the link-2 frame origin (≤ 0 keeps the elbow above the level)."""
    p, Jp = link_point_positions(robot, q, 2, np.zeros(3))
    return np.array([ELBOW_MIN_Z - p[2]]), -Jp[2:3]
