"""The robot model: an immutable description of a serial chain (DH table or URDF).

Following Pinocchio's model/data split, a :class:`RobotModel` never changes during a run; the
per-configuration quantities are computed by the functions of :mod:`pipeline.robot.kinematics`.
Both DH and URDF robots carry a Pinocchio model (``pin_model``) with one 1-DOF joint per robot
joint and one operational frame per link (``link_frame_ids[i]`` is the frame of link i; link 0
is the base). DH robots also keep their :class:`~pipeline.robot.dh.DHTable` and, for compiled
code, the same table as plain arrays (:class:`DHArrays`), made once with the model.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from .dh import DHTable


class DHArrays(NamedTuple):
    """A DH table as the compiled kinematics take it (:mod:`pipeline.robot.dh_numba`); the
    arrays belong to the model: read them, never write them."""

    modified: bool          # modified (Craig) convention, else standard
    table: np.ndarray       # (n, 4) rows α, a, d, θ (rad, m)
    prismatic: np.ndarray   # (n,) bool
    base: np.ndarray        # (4, 4) world pose of link 0


@dataclass(frozen=True)
class RobotModel:
    """A serial manipulator.

    Attributes:
        name: robot name.
        joint_types: string of ``"R"``/``"P"`` per joint (n,).
        joint_names: n names.
        lower, upper: (n,) position limits (rad / m).
        max_velocity, max_acceleration: (n,) rate limits (rad/s, m/s, …; ``inf`` if none).
        dh: the DH table, or ``None`` for URDF robots.
        base: (4, 4) world pose of the base frame (link 0).
        tool: (4, 4) pose of the tool point in the last link's frame.
        pin_model: Pinocchio model of the chain (one RZ/PZ or URDF joint per robot joint).
        link_frame_ids: n+1 Pinocchio frame ids (link 0 = base … link n).
        tool_frame_id: Pinocchio frame id of the tool point (added on construction).
        dh_arrays: the DH table as :class:`DHArrays` (made on construction), ``None`` for URDF.
        source: where the model came from (config name, URDF path).
    """

    name: str
    joint_types: str
    joint_names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    max_velocity: np.ndarray
    max_acceleration: np.ndarray
    dh: DHTable | None
    base: np.ndarray
    tool: np.ndarray
    pin_model: object = field(repr=False)
    link_frame_ids: tuple[int, ...] = field(repr=False)
    source: str = ""
    tool_frame_id: int = field(init=False, repr=False, default=-1)
    dh_arrays: DHArrays | None = field(init=False, repr=False, compare=False, default=None)

    def __post_init__(self) -> None:
        """Add the tool point as an operational frame (the hot-path frame of tool Jacobians and
        accelerations, computed without any Python-side shift) to a private copy of
        ``pin_model``, so that models built with ``dataclasses.replace`` never share it."""
        import pinocchio as pin

        model = pin.Model(self.pin_model)
        last = model.frames[self.link_frame_ids[-1]]
        placement = last.placement * pin.SE3(self.tool[:3, :3].copy(), self.tool[:3, 3].copy())
        frame = pin.Frame("flexarm_tool", last.parentJoint, self.link_frame_ids[-1], placement,
                          pin.FrameType.OP_FRAME)
        if model.existFrame("flexarm_tool"):
            fid = model.getFrameId("flexarm_tool")
            model.frames[fid] = frame
        else:
            fid = model.addFrame(frame)
        object.__setattr__(self, "pin_model", model)
        object.__setattr__(self, "tool_frame_id", int(fid))
        if self.dh is not None:
            object.__setattr__(self, "dh_arrays", DHArrays(
                self.dh.convention == "modified", np.ascontiguousarray(self.dh.as_array()),
                np.array([t == "P" for t in self.joint_types]), np.ascontiguousarray(self.base)))

    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.joint_types)

    @property
    def revolute(self) -> np.ndarray:
        """(n,) bool mask of the revolute joints."""
        return np.array([t == "R" for t in self.joint_types])

    def within_limits(self, q: np.ndarray, tol: float = 1e-12) -> bool:
        """Whether ``q`` (n,) lies inside the position limits (with tolerance ``tol``)."""
        q = np.asarray(q, dtype=float)
        return bool(np.all(q >= self.lower - tol) and np.all(q <= self.upper + tol))

    def to_display_units(self, q: np.ndarray) -> np.ndarray:
        """Joint values in config units: degrees for revolute, m for prismatic joints."""
        return np.where(self.revolute, np.degrees(q), q)

    def from_display_units(self, q_cfg: np.ndarray) -> np.ndarray:
        """Inverse of :meth:`to_display_units`."""
        return np.where(self.revolute, np.radians(q_cfg), q_cfg)
