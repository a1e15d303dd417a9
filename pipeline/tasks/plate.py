"""Plate spot welding (docs/method.md §3.1): a square plate, 40 weld points round its perimeter.

Geometry (placement from the robot config, ``workpieces.plate``): centre c, plate-plane normal
n and the direction u of side 1 (vertical in the study); side 2 runs along w = n × u, so the
tool goes round the plate counter-clockwise seen from the tip of n. Corners:
P1 = c − (L/2)(u + w), P11 = P1 + L·u, P21 = P11 + L·w, P31 = P21 − L·u. Weld point k (1…40) lies
at arc length (k − 1)·L/m from P1 along the perimeter (m = ``intervals_per_side``, 10), so
points 1–11 are on side 1, 11–21 on side 2, 21–31 on side 3, 31–40 and back to 1 on side 4.

Motion: each selected side is one straight rest-to-rest segment of ``duration`` s sampled every
``dt`` s (default 0.354 s and 0.0354 s, so the whole plate gives 41 samples, corners shared).
Because the timing law is not uniform in space, a time sample generally lies between weld
points. Labels *(project choice)*: a sample that coincides with a weld point (to 1e-9·L) is
labelled with its number (``"1"`` … ``"40"``); every other sample has the empty label ``""``.
With the default sampling the labelled samples are the corners and the side mid-points
(1, 6, 11, 16, …, 36, 1).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from ..errors import ConfigError
from ..schema import check_keys
from ..validate import as_float_array
from .config_values import (optional_rotation, placement_value, positive, required,
                            timing_value, unit_vector)
from .path import straight_path
from .samples import TaskSamples

KEYS = ("placement", "sides", "duration", "dt", "timing", "accel_fraction", "side_length",
        "intervals_per_side", "rotation")


def plate_frame(placement: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centre c (3,) m and the unit in-plane directions u (side 1) and w = n × u (side 2)."""
    c = as_float_array(placement.get("center"), "robot.workpieces.plate.center", (3,))
    n = unit_vector(placement.get("normal"), "robot.workpieces.plate.normal")
    u = unit_vector(placement.get("first_side"), "robot.workpieces.plate.first_side")
    if abs(float(n @ u)) > 1e-6:
        raise ConfigError(
            f"robot.workpieces.plate: first_side {placement.get('first_side')!r} is not "
            f"perpendicular to the plate normal {placement.get('normal')!r} (cos = {n @ u:.3g}); "
            f"give a first_side direction that lies in the plate plane."
        )
    u = u - (n @ u) * n
    u /= np.linalg.norm(u)
    return c, u, np.cross(n, u)


def plate_corners(placement: Mapping[str, Any], side_length: float) -> np.ndarray:
    """(5, 3) corners P1, P11, P21, P31, P1 (m) in the order of travel."""
    c, u, w = plate_frame(placement)
    half = 0.5 * side_length
    p1 = c - half * (u + w)
    corners = [p1, p1 + side_length * u, p1 + side_length * (u + w), p1 + side_length * w, p1]
    return np.array(corners)


def weld_points(placement: Mapping[str, Any], side_length: float,
                intervals_per_side: int = 10) -> np.ndarray:
    """(4m, 3) weld points 1…4m (m), m = ``intervals_per_side``, equally spaced round the
    perimeter from P1 (see module docstring)."""
    corners = plate_corners(placement, side_length)
    frac = np.arange(intervals_per_side) / intervals_per_side
    return np.vstack([corners[k] + frac[:, None] * (corners[k + 1] - corners[k])
                      for k in range(4)])


def _sides_value(value: Any) -> list[int]:
    """Checked side numbers: a non-empty run of consecutive sides in travel order."""
    if isinstance(value, int) and not isinstance(value, bool):
        value = [value]
    try:
        if isinstance(value, str):
            raise TypeError(value)
        sides = [int(s) for s in value]
        ok = all(float(s) == int(s) for s in value)
    except (TypeError, ValueError):
        sides, ok = [], False
    consecutive = all((b - a) % 4 == 1 for a, b in zip(sides, sides[1:]))
    if (not ok or not sides or len(sides) > 4 or not set(sides) <= {1, 2, 3, 4}
            or not consecutive):
        raise ConfigError(
            f"task.sides: expected 1 to 4 side numbers from 1–4, consecutive in the order of "
            f"travel (e.g. [1], [1, 2, 3, 4], [4, 1]), got {value!r}."
        )
    return sides


def plate_task(cfg: Mapping[str, Any], workpieces: Mapping[str, Any] | None) -> TaskSamples:
    """Samples of the plate task ``cfg`` (keys :data:`KEYS`); see the module docstring."""
    check_keys(cfg, (*KEYS, "name"), "task")
    side_length = positive(cfg.get("side_length", 0.4572), "task.side_length")
    m = cfg.get("intervals_per_side", 10)
    if not isinstance(m, int) or isinstance(m, bool) or m < 1:
        raise ConfigError(f"task.intervals_per_side: must be a whole number ≥ 1, got {m!r}.")
    sides = _sides_value(cfg.get("sides", [1, 2, 3, 4]))
    placement = placement_value(cfg, workpieces, "plate")
    corners = plate_corners(placement, side_length)
    duration = positive(required(cfg, "duration"), "task.duration")
    law, dt = timing_value(cfg, np.array([duration]))
    points = np.array([corners[s - 1] for s in sides] + [corners[sides[-1]]])
    rotation = optional_rotation(cfg)
    rotations = None if rotation is None else np.repeat(rotation[None], len(points), axis=0)
    path = straight_path(points, np.full(len(sides), duration), dt, law, rotations)

    welds = weld_points(placement, side_length, m)
    dist = np.linalg.norm(path.position[:, None, :] - welds[None, :, :], axis=2)
    nearest = np.argmin(dist, axis=1)
    hit = dist[np.arange(len(nearest)), nearest] <= 1e-9 * side_length
    labels = tuple(str(j + 1) if h else "" for j, h in zip(nearest, hit))
    return TaskSamples(name="plate", t=path.t, position=path.position, velocity=path.velocity,
                       acceleration=path.acceleration, rotation=path.rotation, timed=True,
                       labels=labels)
