"""What the stages of one run hand to each other: typed outputs, filled as stages finish."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .fe.assembly import FEMatrices
from .fe.stages import ModalResult, TransientResult
from .ik.tracking import IKTrack
from .rates.analysis import RateHistory


@dataclass
class RunContext:
    """The outputs of the stages that ran (None until their stage has run).

    Attributes:
        ik: position IK along the task (``kinematics``).
        rates: joint rates and accelerations (``kinematics`` on timed tasks, all IK succeeded).
        tool_pose: (N, 4, 4) FK of the IK solution (``kinematics``).
        fe_reference: FE matrices at the reference configuration (``modal``/``reduction``).
        modal: frequencies over the configurations (``modal``).
        transient: Newmark response (``transient``).
        failures: stage name → number of failed samples (IK, rates, …) it reported.
        notes: stage name → what it skipped or restricted, stored with the result.
        timing: stage name → seconds.
        progress: show progress bars.
    """

    ik: IKTrack | None = None
    rates: RateHistory | None = None
    tool_pose: np.ndarray | None = None
    fe_reference: FEMatrices | None = None
    modal: ModalResult | None = None
    transient: TransientResult | None = None
    failures: dict[str, int] = field(default_factory=dict)
    notes: dict[str, str] = field(default_factory=dict)
    timing: dict[str, float] = field(default_factory=dict)
    progress: bool = True
