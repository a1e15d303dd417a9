"""General tasks (docs/method.md §3.3): a single pose, a grid of positions, waypoints.

- ``pose``: one sample at ``position`` [x, y, z] m, optional ``rotation`` (3×3); untimed
  (t = 0, zero velocity and acceleration). Label ``"pose"``.
- ``grid``: every combination of ``x``, ``y``, ``z`` (lists, m), N = nx·ny·nz, x varying
  slowest and z fastest (``itertools.product`` order); optional constant ``rotation``; untimed.
  Label of sample (i, j, k): ``"i,j,k"`` (0-based axis indices).
- ``waypoints``: straight rest-to-rest segments through ``points`` (M ≥ 2), per-segment
  ``durations`` (or one ``duration`` for all; ``durations`` wins when both are set), ``dt``,
  ``timing``; orientation either ``rotations`` (M matrices, interpolated along the SO(3)
  geodesic) or a constant ``rotation``. Labels ``"1"`` … ``"M"`` at the waypoint samples,
  ``""`` in between.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from ..errors import ConfigError
from ..schema import array, greater_than
from .config_values import Point, Points, Rotation, Timed, non_empty
from .path import straight_path
from .samples import TaskSamples

#: a grid axis: coordinates (m), one number or a non-empty list
GridAxis = float | array(None, layout="(coordinates, m)", checks=(non_empty,))


@dataclass(frozen=True, kw_only=True)
class PoseTask:
    """``task=pose``: one untimed sample at ``position`` (m), optional ``rotation``."""

    name: Literal["pose"] = "pose"
    position: Point
    rotation: Rotation | None = None


@dataclass(frozen=True, kw_only=True)
class GridTask:
    """``task=grid``: every combination of the coordinates ``x``, ``y``, ``z`` (m)."""

    name: Literal["grid"] = "grid"
    x: GridAxis
    y: GridAxis
    z: GridAxis
    rotation: Rotation | None = None


@dataclass(frozen=True, kw_only=True)
class WaypointsTask(Timed):
    """``task=waypoints``: straight segments through ``points`` (m, at least two); orientation
    ``rotations`` (one per waypoint) or a constant ``rotation``; ``durations`` (s, one per
    segment) override ``duration``."""

    name: Literal["waypoints"] = "waypoints"
    points: Points
    rotations: tuple[Rotation, ...] | None = None
    rotation: Rotation | None = None
    durations: tuple[float, ...] | None = field(default=None, metadata=greater_than(0.0, True, "s"))

    def check(self, where: str) -> None:
        """At least two points; one rotation per waypoint, or one constant rotation."""
        if len(self.points) < 2:
            raise ConfigError(f"{where}.points: needs at least 2 points [x, y, z], got "
                              f"{len(self.points)}.")
        if self.rotations is not None and self.rotation is not None:
            raise ConfigError(
                f"{where}.rotations and {where}.rotation are both set; give either one rotation "
                f"per waypoint ({where}.rotations) or one constant rotation ({where}.rotation), "
                "not both.")
        if self.rotations is not None and len(self.rotations) != len(self.points):
            raise ConfigError(
                f"{where}.rotations: expected one 3×3 rotation per waypoint ({len(self.points)}), "
                f"got {len(self.rotations)}; give a list of {len(self.points)} matrices or a "
                f"single {where}.rotation.")


def _at_rest(name: str, position: np.ndarray, rotation: np.ndarray | None,
             labels: tuple[str, ...]) -> TaskSamples:
    """Untimed samples at ``position`` (N, 3) with zero velocity and acceleration."""
    n = len(position)
    dim = 3 if rotation is None else 6
    rot = None if rotation is None else np.repeat(rotation[None], n, axis=0)
    return TaskSamples(name=name, t=np.zeros(n), position=position, velocity=np.zeros((n, dim)),
                       acceleration=np.zeros((n, dim)), rotation=rot, timed=False,
                       labels=labels)


def pose_task(spec: PoseTask, workpieces: Mapping[str, Any] | None = None) -> TaskSamples:
    """The single-pose task (``workpieces`` unused)."""
    return _at_rest("pose", spec.position[None], spec.rotation, ("pose",))


def grid_task(spec: GridTask, workpieces: Mapping[str, Any] | None = None) -> TaskSamples:
    """The grid-of-positions task (``workpieces`` unused)."""
    axes = [np.atleast_1d(np.asarray(a, dtype=float)) for a in (spec.x, spec.y, spec.z)]
    mesh = np.meshgrid(*axes, indexing="ij")
    position = np.stack([m.ravel() for m in mesh], axis=1)
    index = np.meshgrid(*[np.arange(len(a)) for a in axes], indexing="ij")
    labels = tuple(f"{i},{j},{k}" for i, j, k in zip(*(ix.ravel() for ix in index)))
    return _at_rest("grid", position, spec.rotation, labels)


def waypoints_task(spec: WaypointsTask,
                   workpieces: Mapping[str, Any] | None = None) -> TaskSamples:
    """The waypoints task (``workpieces`` unused)."""
    points = spec.points
    durations = spec.segment_durations(len(points) - 1, "task")
    law, dt = spec.law_and_dt(durations, "task")
    if spec.rotations is not None:
        rotations = np.array(spec.rotations)
    elif spec.rotation is not None:
        rotations = np.repeat(spec.rotation[None], len(points), axis=0)
    else:
        rotations = None
    path = straight_path(points, durations, dt, law, rotations)
    labels = [""] * len(path.t)
    for k, idx in enumerate(path.knots):
        labels[idx] = str(k + 1)
    return TaskSamples(name="waypoints", t=path.t, position=path.position,
                       velocity=path.velocity, acceleration=path.acceleration,
                       rotation=path.rotation, timed=True, labels=tuple(labels))
