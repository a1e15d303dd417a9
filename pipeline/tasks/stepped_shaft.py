"""Stepped-shaft gauging (docs/method.md §3.2, reference Table 2.5): a closed tour of 10 points.

Path H1→H'→A→B→C→D→E→F→G→G'→H1 (10 straight rest-to-rest segments, each ``duration`` s,
sampled every ``dt`` s). Placement from the robot config, ``workpieces.stepped_shaft``:
``{scale, offset}``; a point p becomes scale·p + offset (scaled about the base origin, then
shifted; m; without a placement the points are used as printed). Labels: the point name at
the sample of each path point, ``""`` in between.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from ..schema import greater_than, parse
from .config_values import Point, Rotation, Timed, placement
from .path import straight_path
from .samples import TaskSamples


@dataclass(frozen=True, kw_only=True)
class ShaftPlacement:
    """``robot.workpieces.stepped_shaft``: a point p of the study becomes scale·p + offset."""

    scale: float = field(default=1.0, metadata=greater_than(0.0, True))
    offset: Point = field(default_factory=lambda: np.zeros(3))


@dataclass(frozen=True, kw_only=True)
class SteppedShaftTask(Timed):
    """``task=stepped_shaft``: the closed tour of :data:`SHAFT_PATH`; ``durations`` (s, one per
    segment) override ``duration``; optional constant ``rotation``."""

    name: Literal["stepped_shaft"] = "stepped_shaft"
    placement: Any = None             # a ShaftPlacement mapping, else the robot's workpieces
    durations: tuple[float, ...] | None = field(default=None,
                                                metadata=greater_than(0.0, True, "s"))
    rotation: Rotation | None = None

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


def shaft_points(place: Mapping[str, Any] | ShaftPlacement | None = None) -> np.ndarray:
    """(11, 3) path points of :data:`SHAFT_PATH` (m) after scale and offset."""
    if not isinstance(place, ShaftPlacement):
        place = parse(ShaftPlacement, place, "robot.workpieces.stepped_shaft")
    return place.scale * np.array([SHAFT_POINTS[name] for name in SHAFT_PATH]) + place.offset


def stepped_shaft_task(spec: SteppedShaftTask,
                       workpieces: Mapping[str, Any] | None) -> TaskSamples:
    """Samples of the stepped-shaft task ``spec``."""
    points = shaft_points(placement(spec.placement, workpieces, "stepped_shaft",
                                    ShaftPlacement, {}))
    durations = spec.segment_durations(len(points) - 1, "task")
    law, dt = spec.law_and_dt(durations, "task")
    rotation = spec.rotation
    rotations = None if rotation is None else np.repeat(rotation[None], len(points), axis=0)
    path = straight_path(points, durations, dt, law, rotations)
    labels = [""] * len(path.t)
    for name, k in zip(SHAFT_PATH, path.knots):
        labels[k] = name
    return TaskSamples(name="stepped_shaft", t=path.t, position=path.position,
                       velocity=path.velocity, acceleration=path.acceleration,
                       rotation=path.rotation, timed=True, labels=tuple(labels))
