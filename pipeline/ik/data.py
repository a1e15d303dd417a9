"""Per-robot state of the IK area, built once (Pinocchio's model/data split).

A :class:`~pipeline.robot.model.RobotModel` never changes; :class:`IKData` holds what the IK
plugins derive from it once per robot — the arrays of the compiled kinematics (DH table or the
serial chain Pinocchio loaded), the Pinocchio workspace of the Python path and the number of
arm joints of a spherical wrist — and is passed to the solvers explicitly (``data=``) instead of
being looked up in module caches. Build it with :func:`ik_data`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from ..robot import kinematics
from ..robot.dh_numba import dh_arrays
from ..robot.model import RobotModel
from .chain import ChainArrays, chain_arrays


class DHArrays(NamedTuple):
    """The DH table of a robot for the compiled kernels: modified convention (bool), table
    (n, 4) with columns α, a, d, θ (rad, m), prismatic (n,) bool, base (4, 4)."""

    modified: bool
    table: np.ndarray
    prismatic: np.ndarray
    base: np.ndarray


@dataclass(eq=False)
class IKData:
    """Compiled state of one robot for position IK.

    Attributes:
        robot: the robot it was built for.
        dh: DH arrays (DH robots), else None.
        chain: serial-chain arrays (URDF robots the compiled chain can express), else None.
        pin_data: a Pinocchio data object of ``robot.pin_model`` (the Python path; one thread).
        period: (n,) 2π for revolute, 0 for prismatic joints (wrapping of restart solutions).
    """

    robot: RobotModel
    dh: DHArrays | None
    chain: ChainArrays | None
    pin_data: object = field(repr=False)
    period: np.ndarray = field(repr=False)
    _position_joints: int | None = field(default=None, init=False, repr=False)

    @property
    def compiled(self) -> bool:
        """Whether the compiled kinematics cover this robot."""
        return self.dh is not None or self.chain is not None

    def position_joints(self) -> int:
        """Number k of leading joints that place the last link frame's origin (the wrist centre
        of a spherical wrist): the origin does not move with joints k+1…n. Found from the
        origin's Jacobian (:func:`pipeline.robot.kinematics.point_jacobian`) at a few
        configurations inside the limits (n when no such k < n exists); computed on first use."""
        if self._position_joints is None:
            self._position_joints = _position_joints(self.robot)
        return self._position_joints


def _position_joints(robot: RobotModel) -> int:
    """See :meth:`IKData.position_joints`."""
    rng = np.random.default_rng(0)
    lo, hi = np.maximum(robot.lower, -np.pi), np.minimum(robot.upper, np.pi)
    kin = kinematics.make_data(robot)
    moves = np.zeros(robot.n, bool)
    for _ in range(5):
        J = kinematics.point_jacobian(robot, kin, rng.uniform(lo, hi), robot.n, np.zeros(3))
        moves |= np.linalg.norm(J[:3], axis=0) > 1e-9
    return int(np.max(np.flatnonzero(moves))) + 1 if moves.any() else robot.n


def ik_data(robot: RobotModel) -> IKData:
    """Build the IK data of ``robot`` (once per robot; pass it to the solvers)."""
    dh = None
    chain = None
    if robot.dh is not None:
        modified, table, prismatic, base = dh_arrays(robot)
        dh = DHArrays(bool(modified), table, prismatic, base)
    else:
        chain = chain_arrays(robot)
    period = np.where(robot.revolute, 2.0 * np.pi, 0.0)
    return IKData(robot=robot, dh=dh, chain=chain, pin_data=robot.pin_model.createData(),
                  period=period)
