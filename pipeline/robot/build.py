"""Build a :class:`~pipeline.robot.model.RobotModel` from its config (``configs/robot/*.yaml``).

The keys, their types, units and ranges are declared once in :mod:`pipeline.robot.spec`
(:class:`~pipeline.robot.spec.DHRobotSpec`, :class:`~pipeline.robot.spec.URDFRobotSpec`); this
module turns a checked spec into a model (degrees → radians for revolute joints). URDF robots
(``kind: urdf``) are built by :mod:`pipeline.robot.urdf`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from ..schema import config_file
from .dh import DHTable
from .model import RobotModel
from .pinocchio_dh import build_pinocchio_model
from .spec import DHRobotSpec, URDFRobotSpec, robot_spec


def _si(values: np.ndarray, revolute: np.ndarray) -> np.ndarray:
    """Per-joint values in SI from config units (degrees for the finite values of R joints)."""
    return np.where(revolute & np.isfinite(values), np.radians(values), values)


def dh_robot_from_spec(spec: DHRobotSpec) -> RobotModel:
    """Build the DH robot of a checked spec."""
    table = np.array(spec.dh, dtype=float)
    types = spec.types
    revolute = np.array([t == "R" for t in types])
    dh = DHTable(spec.convention, np.radians(table[:, 0]), table[:, 1].copy(),
                 table[:, 2].copy(), np.radians(table[:, 3]), types)
    lower = _si(spec.per_joint("lower", -np.inf), revolute)
    upper = _si(spec.per_joint("upper", np.inf), revolute)
    max_vel = _si(spec.per_joint("max_velocity", np.inf), revolute)
    max_acc = _si(spec.per_joint("max_acceleration", np.inf), revolute)
    names = spec.joint_names or tuple(f"joint{i + 1}" for i in range(spec.n))
    base = np.eye(4) if spec.base is None else spec.base
    tool = np.eye(4) if spec.tool is None else spec.tool
    pin_model, frame_ids = build_pinocchio_model(dh, names, lower, upper, max_vel, base)
    return RobotModel(name=spec.name, joint_types=types, joint_names=names,
                      lower=lower, upper=upper, max_velocity=max_vel, max_acceleration=max_acc,
                      dh=dh, base=base, tool=tool, pin_model=pin_model, link_frame_ids=frame_ids,
                      source=spec.source or f"config:{spec.name}")


def robot_from_config(cfg: Mapping[str, Any], file: str | None = None) -> RobotModel:
    """Build the robot of a ``robot`` config group entry (DH or URDF).

    Args:
        cfg: the robot config node. file: the file it came from (e.g. ``robot/puma560.yaml``),
            named in error messages.

    Raises:
        ConfigError: unknown kind or key (with the closest accepted one), wrong type, shape or
            range, inconsistent values (see :mod:`pipeline.robot.spec`).
    """
    with config_file(file, "robot"):
        spec = robot_spec(cfg)
        if isinstance(spec, URDFRobotSpec):
            from .urdf import urdf_robot_from_spec

            return urdf_robot_from_spec(spec)
        return dh_robot_from_spec(spec)
