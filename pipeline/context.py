"""The plain data that flows between stages of one run."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .robot.model import RobotModel
from .tasks.samples import TaskSamples


@dataclass
class RunContext:
    """What the stages of one run read and write (all plain data; no files).

    Attributes:
        cfg: the resolved config as a plain dict.
        robot: the robot model.
        samples: the task samples (``task`` stage).
        ik: position-IK track (``kinematics`` stage, pipeline.ik.tracking.IKTrack).
        rates: velocity/acceleration history (``kinematics`` stage, RateHistory) or None.
        structure: the FE structure model (``modal``/``transient`` stages).
        outputs: stage name → that stage's result object.
        timing: stage name → seconds.
    """

    cfg: dict[str, Any]
    robot: RobotModel
    samples: TaskSamples | None = None
    ik: Any = None
    rates: Any = None
    structure: Any = None
    outputs: dict[str, Any] = field(default_factory=dict)
    timing: dict[str, float] = field(default_factory=dict)
    progress: bool = True
