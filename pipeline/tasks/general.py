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
from typing import Any

import numpy as np

from ..errors import ConfigError
from ..schema import check_keys
from ..validate import as_float_array
from .config_values import (durations_value, optional_rotation, points_value,
                            required, rotation_value, timing_value)
from .path import straight_path
from .samples import TaskSamples

POSE_KEYS = ("position", "rotation")
GRID_KEYS = ("x", "y", "z", "rotation")
WAYPOINT_KEYS = ("points", "rotations", "rotation", "duration", "durations", "dt", "timing",
                 "accel_fraction")


def _at_rest(name: str, position: np.ndarray, rotation: np.ndarray | None,
             labels: tuple[str, ...]) -> TaskSamples:
    """Untimed samples at ``position`` (N, 3) with zero velocity and acceleration."""
    n = len(position)
    dim = 3 if rotation is None else 6
    rot = None if rotation is None else np.repeat(rotation[None], n, axis=0)
    return TaskSamples(name=name, t=np.zeros(n), position=position, velocity=np.zeros((n, dim)),
                       acceleration=np.zeros((n, dim)), rotation=rot, timed=False,
                       labels=labels)


def pose_task(cfg: Mapping[str, Any], workpieces: Mapping[str, Any] | None = None) -> TaskSamples:
    """The single-pose task (``workpieces`` unused)."""
    check_keys(cfg, (*POSE_KEYS, "name"), "task")
    position = as_float_array(required(cfg, "position"), "task.position", (3,))
    return _at_rest("pose", position[None], optional_rotation(cfg), ("pose",))


def _axis(cfg: Mapping[str, Any], key: str) -> np.ndarray:
    values = np.atleast_1d(as_float_array(required(cfg, key), f"task.{key}"))
    if values.ndim != 1 or values.size == 0:
        raise ConfigError(
            f"task.{key}: the grid axis must be a non-empty list of coordinates (m), got "
            f"{cfg[key]!r}; e.g. task.{key}=[1.0,1.5,2.0]."
        )
    return values


def grid_task(cfg: Mapping[str, Any], workpieces: Mapping[str, Any] | None = None) -> TaskSamples:
    """The grid-of-positions task (``workpieces`` unused)."""
    check_keys(cfg, (*GRID_KEYS, "name"), "task")
    axes = [_axis(cfg, key) for key in ("x", "y", "z")]
    mesh = np.meshgrid(*axes, indexing="ij")
    position = np.stack([m.ravel() for m in mesh], axis=1)
    index = np.meshgrid(*[np.arange(len(a)) for a in axes], indexing="ij")
    labels = tuple(f"{i},{j},{k}" for i, j, k in zip(*(ix.ravel() for ix in index)))
    return _at_rest("grid", position, optional_rotation(cfg), labels)


def _waypoint_rotations(cfg: Mapping[str, Any], n_points: int) -> np.ndarray | None:
    """(M, 3, 3) orientations from ``rotations`` or a constant ``rotation``, or None."""
    if cfg.get("rotations") is not None and cfg.get("rotation") is not None:
        raise ConfigError(
            "task.rotations and task.rotation are both set; give either one rotation per "
            "waypoint (task.rotations) or one constant rotation (task.rotation), not both."
        )
    if cfg.get("rotations") is not None:
        value = cfg["rotations"]
        if not isinstance(value, (list, tuple)) or len(value) != n_points:
            count = len(value) if isinstance(value, (list, tuple)) else "not a list"
            raise ConfigError(
                f"task.rotations: expected one 3×3 rotation per waypoint ({n_points}), got "
                f"{count}; give a list of {n_points} matrices or a single task.rotation."
            )
        return np.array([rotation_value(r, f"rotations[{k}]") for k, r in enumerate(value)])
    rotation = optional_rotation(cfg)
    return None if rotation is None else np.repeat(rotation[None], n_points, axis=0)


def waypoints_task(cfg: Mapping[str, Any],
                   workpieces: Mapping[str, Any] | None = None) -> TaskSamples:
    """The waypoints task (``workpieces`` unused)."""
    check_keys(cfg, (*WAYPOINT_KEYS, "name"), "task")
    points = points_value(required(cfg, "points"), "points", min_count=2)
    durations = durations_value(cfg, len(points) - 1)
    law, dt = timing_value(cfg, durations)
    path = straight_path(points, durations, dt, law, _waypoint_rotations(cfg, len(points)))
    labels = [""] * len(path.t)
    for k, idx in enumerate(path.knots):
        labels[idx] = str(k + 1)
    return TaskSamples(name="waypoints", t=path.t, position=path.position,
                       velocity=path.velocity, acceleration=path.acceleration,
                       rotation=path.rotation, timed=True, labels=tuple(labels))
