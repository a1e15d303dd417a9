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
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from ..errors import ConfigError
from ..schema import at_least, between, greater_than, parse
from .config_values import Direction, Point, Rotation, Timed, placement
from .path import straight_path
from .samples import TaskSamples


@dataclass(frozen=True, kw_only=True)
class PlatePlacement:
    """``robot.workpieces.plate``: centre (m), plate normal and the direction of side 1 (unit
    vectors once parsed; side 1 must lie in the plate plane)."""

    center: Point
    normal: Direction
    first_side: Direction

    def check(self, where: str) -> None:
        """``first_side`` ⟂ ``normal`` (to 1e-6 in cosine)."""
        cos = float(self.normal @ self.first_side)
        if abs(cos) > 1e-6:
            raise ConfigError(
                f"{where}: first_side {self.first_side.tolist()} is not perpendicular to the "
                f"plate normal {self.normal.tolist()} (cos = {cos:.3g}); give a first_side "
                "direction that lies in the plate plane.")


@dataclass(frozen=True, kw_only=True)
class PlateTask(Timed):
    """``task=plate``: ``sides`` (consecutive in travel order) of a square plate of
    ``side_length`` m, each a segment of ``duration`` s; ``intervals_per_side`` weld points per
    side; optional constant ``rotation``."""

    name: Literal["plate"] = "plate"
    placement: Any = None             # a PlatePlacement mapping, else the robot's workpieces
    sides: int | tuple[int, ...] = field(default=(1, 2, 3, 4), metadata=between(1, 4))
    side_length: float = field(default=0.4572, metadata=greater_than(0.0, True, "m"))
    intervals_per_side: int = field(default=10, metadata=at_least(1))
    rotation: Rotation | None = None

    @property
    def side_list(self) -> list[int]:
        """The sides as a list."""
        return [self.sides] if isinstance(self.sides, int) else list(self.sides)

    def check(self, where: str) -> None:
        """1 to 4 sides, consecutive in the order of travel."""
        sides = self.side_list
        if not 1 <= len(sides) <= 4 or not all((b - a) % 4 == 1 for a, b in zip(sides, sides[1:])):
            raise ConfigError(
                f"{where}.sides: expected 1 to 4 side numbers from 1–4, consecutive in the order "
                f"of travel (e.g. [1], [1, 2, 3, 4], [4, 1]), got {self.sides!r}.")


def plate_frame(place: Mapping[str, Any] | PlatePlacement
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centre c (3,) m and the unit in-plane directions u (side 1) and w = n × u (side 2)."""
    if not isinstance(place, PlatePlacement):
        place = parse(PlatePlacement, place, "robot.workpieces.plate")
    c, n, u = place.center, place.normal, place.first_side
    u = u - (n @ u) * n
    u /= np.linalg.norm(u)
    return c, u, np.cross(n, u)


def plate_corners(place: Mapping[str, Any] | PlatePlacement, side_length: float) -> np.ndarray:
    """(5, 3) corners P1, P11, P21, P31, P1 (m) in the order of travel."""
    c, u, w = plate_frame(place)
    half = 0.5 * side_length
    p1 = c - half * (u + w)
    corners = [p1, p1 + side_length * u, p1 + side_length * (u + w), p1 + side_length * w, p1]
    return np.array(corners)


def weld_points(place: Mapping[str, Any] | PlatePlacement, side_length: float,
                intervals_per_side: int = 10) -> np.ndarray:
    """(4m, 3) weld points 1…4m (m), m = ``intervals_per_side``, equally spaced round the
    perimeter from P1 (see module docstring)."""
    corners = plate_corners(place, side_length)
    frac = np.arange(intervals_per_side) / intervals_per_side
    return np.vstack([corners[k] + frac[:, None] * (corners[k + 1] - corners[k])
                      for k in range(4)])


def plate_task(spec: PlateTask, workpieces: Mapping[str, Any] | None) -> TaskSamples:
    """Samples of the plate task ``spec``; see the module docstring."""
    side_length, m, sides = spec.side_length, spec.intervals_per_side, spec.side_list
    place = placement(spec.placement, workpieces, "plate", PlatePlacement)
    corners = plate_corners(place, side_length)
    duration = float(spec.segment_durations(1, "task")[0])
    law, dt = spec.law_and_dt(np.array([duration]), "task")
    points = np.array([corners[s - 1] for s in sides] + [corners[sides[-1]]])
    rotation = spec.rotation
    rotations = None if rotation is None else np.repeat(rotation[None], len(points), axis=0)
    path = straight_path(points, np.full(len(sides), duration), dt, law, rotations)

    welds = weld_points(place, side_length, m)
    dist = np.linalg.norm(path.position[:, None, :] - welds[None, :, :], axis=2)
    nearest = np.argmin(dist, axis=1)
    hit = dist[np.arange(len(nearest)), nearest] <= 1e-9 * side_length
    labels = tuple(str(j + 1) if h else "" for j, h in zip(nearest, hit))
    return TaskSamples(name="plate", t=path.t, position=path.position, velocity=path.velocity,
                       acceleration=path.acceleration, rotation=path.rotation, timed=True,
                       labels=labels)
