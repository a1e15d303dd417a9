"""The plain data a task produces: time-stamped Cartesian samples of the tool point."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..protocols import PoseTarget


@dataclass(frozen=True)
class TaskSamples:
    """Samples of a Cartesian task (SI units, world axes).

    Attributes:
        name: task name.
        t: (N,) sample times (s); all zeros for tasks without timing (pose, grid).
        position: (N, 3) tool-point positions (m).
        velocity: (N, 3) linear, or (N, 6) [linear; angular] when ``rotation`` is given (m/s, rad/s).
        acceleration: like ``velocity`` (m/s², rad/s²).
        rotation: (N, 3, 3) tool orientations, or ``None`` (position-only task).
        timed: whether t/velocity/acceleration are meaningful (False for pose/grid).
        labels: N short labels (e.g. weld-point number or path point name).
    """

    name: str
    t: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    rotation: np.ndarray | None = None
    timed: bool = True
    labels: tuple[str, ...] = ()

    def __len__(self) -> int:
        return len(self.t)

    @property
    def task_dim(self) -> int:
        """3 (position only) or 6 (pose)."""
        return 3 if self.rotation is None else 6

    def head(self, k: int) -> "TaskSamples":
        """The first ``k`` samples as a task of their own."""
        rot = None if self.rotation is None else self.rotation[:k]
        return TaskSamples(self.name, self.t[:k], self.position[:k], self.velocity[:k],
                           self.acceleration[:k], rot, self.timed, self.labels[:k])

    def target(self, k: int) -> PoseTarget:
        """The pose target of sample ``k``."""
        rot = None if self.rotation is None else self.rotation[k]
        return PoseTarget(self.position[k], rot)
