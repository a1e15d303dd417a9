"""Stepped-shaft gauging (docs/method.md §3.2, reference Table 2.5): a closed tour of 10 points.

Path H1→H'→A→B→C→D→E→F→G→G'→H1 (10 straight rest-to-rest segments, each ``duration`` s,
sampled every ``dt`` s). Placement from the robot config, ``workpieces.stepped_shaft``:
``{scale, offset}``; a point p becomes scale·p + offset (scaled about the base origin, then
shifted; m; without a placement the points are used as printed). Labels: the point name at
the sample of each path point, ``""`` in between.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from ..schema import check_keys
from ..validate import as_float_array
from .config_values import (durations_value, optional_rotation, placement_value,
                            positive, timing_value)
from .path import straight_path
from .samples import TaskSamples

KEYS = ("placement", "duration", "durations", "dt", "timing", "accel_fraction", "rotation")

#: docs/method.md §3.2 points (m), in the base frame of the reference study.
SHAFT_POINTS: dict[str, tuple[float, float, float]] = {
    "H1": (0.50, 0.2754, 0.3),
    "H'": (0.50, 0.2754, 0.4),
    "A": (0.50, 0.3500, 0.4),
    "B": (0.20, 0.3500, 0.4),
    "C": (0.20, 0.3627, 0.4),
    "D": (-0.10, 0.3627, 0.4),
    "E": (-0.10, 0.3754, 0.4),
    "F": (-0.35, 0.3754, 0.4),
    "G": (-0.35, 0.2754, 0.4),
    "G'": (-0.35, 0.2754, 0.3),
}

#: The order of travel (closed: back to H1).
SHAFT_PATH: tuple[str, ...] = ("H1", "H'", "A", "B", "C", "D", "E", "F", "G", "G'", "H1")


def shaft_points(placement: Mapping[str, Any] | None = None) -> np.ndarray:
    """(11, 3) path points of :data:`SHAFT_PATH` (m) after scale and offset."""
    placement = placement or {}
    scale = positive(placement.get("scale", 1.0), "robot.workpieces.stepped_shaft.scale")
    offset = as_float_array(placement.get("offset", [0.0, 0.0, 0.0]),
                            "robot.workpieces.stepped_shaft.offset", (3,))
    return scale * np.array([SHAFT_POINTS[name] for name in SHAFT_PATH]) + offset


def stepped_shaft_task(cfg: Mapping[str, Any],
                       workpieces: Mapping[str, Any] | None) -> TaskSamples:
    """Samples of the stepped-shaft task ``cfg`` (keys :data:`KEYS`; ``durations`` per segment
    overrides ``duration``)."""
    check_keys(cfg, (*KEYS, "name"), "task")
    points = shaft_points(placement_value(cfg, workpieces, "stepped_shaft", {}))
    durations = durations_value(cfg, len(points) - 1)
    law, dt = timing_value(cfg, durations)
    rotation = optional_rotation(cfg)
    rotations = None if rotation is None else np.repeat(rotation[None], len(points), axis=0)
    path = straight_path(points, durations, dt, law, rotations)
    labels = [""] * len(path.t)
    for name, k in zip(SHAFT_PATH, path.knots):
        labels[k] = name
    return TaskSamples(name="stepped_shaft", t=path.t, position=path.position,
                       velocity=path.velocity, acceleration=path.acceleration,
                       rotation=path.rotation, timed=True, labels=tuple(labels))
