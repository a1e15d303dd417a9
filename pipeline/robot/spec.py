"""The schema of robot files (``configs/robot/*.yaml``), parsed by :func:`pipeline.schema.parse`.

:class:`DHRobotSpec` (``kind: dh``, config units deg and m) and :class:`URDFRobotSpec`
(``kind: urdf``) declare every key with its type, unit and range; :func:`robot_spec` picks one
by ``kind`` (default ``dh``). Checks that relate fields (one value per DH row, lower ≤ upper) are
the specs' ``check`` methods; the values stay in config units here (the builder converts them).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from ..errors import ConfigError
from ..schema import array, at_least, expects, finite, greater_than, parse_kind, unit

#: per-joint values: one number for all joints or one per joint (null = none)
PerJoint = float | tuple[float | None, ...] | None
ANGLE_OR_LENGTH = "deg for R joints, m for P"
VELOCITY = "deg/s for R joints, m/s for P"
ACCELERATION = "deg/s² for R joints, m/s² for P"


def _per_joint_text(values: Any) -> str:
    n = len(values.get("dh") or ())
    return (f"{n or 'n'} numbers (one per joint, null = none) or one number for all joints")


def per_joint(meta: dict[str, Any]) -> dict[str, Any]:
    """Metadata of a per-joint field: ``meta`` and the description naming the joint count."""
    return {**meta, **expects(_per_joint_text)}


def rigid_transform(t: np.ndarray, where: str) -> np.ndarray:
    """``t`` (4, 4) when it is a rigid transform (orthonormal rotation, last row 0 0 0 1)."""
    r = t[:3, :3]
    if not np.allclose(r.T @ r, np.eye(3), atol=1e-9) or not np.allclose(t[3], [0, 0, 0, 1]):
        raise ConfigError(f"{where}: not a rigid transform (rotation part must be orthonormal, "
                          f"last row 0 0 0 1), got {t.tolist()}.")
    return t


def swapped_limit(lower: np.ndarray, upper: np.ndarray) -> int | None:
    """The first joint (0-based) whose lower limit is above its upper one, or None."""
    bad = np.flatnonzero(lower > upper)
    return int(bad[0]) if bad.size else None


#: a 4×4 homogeneous transform (translation in m)
Transform = array(4, 4, layout="(homogeneous, m)", checks=(rigid_transform,))
#: one DH row
DHRow = array(4, layout="[alpha_deg, a_m, d_m, theta_deg]")


@dataclass(frozen=True)
class Workpieces:
    """``robot.workpieces``: where this robot's workpieces sit (each checked by the task that
    uses it: :class:`~pipeline.tasks.plate.PlatePlacement`,
    :class:`~pipeline.tasks.stepped_shaft.ShaftPlacement`)."""

    plate: dict[str, Any] | None = None
    stepped_shaft: dict[str, Any] | None = None


@dataclass(frozen=True)
class CommonRobotKeys:
    """Keys of both kinds, read by the plan, the tasks and IK.

    Attributes:
        name: the robot's name (stored; structure presets are chosen by it).
        seed: the IK start (config units, one per joint); checked by :mod:`pipeline.ik.config`.
        workpieces: placement of each task's workpiece (``plate``, ``stepped_shaft``), checked
            by the task that uses it.
        position_joints: joints placing the wrist centre, for the reader (IK finds it from the
            kinematics, :meth:`pipeline.ik.data.IKData.position_joints`).
    """

    seed: tuple[float, ...] | None = field(default=None, metadata=finite(ANGLE_OR_LENGTH))
    workpieces: Workpieces | None = None
    position_joints: int | None = field(default=None, metadata=at_least(1))


@dataclass(frozen=True)
class DHRobotSpec(CommonRobotKeys):
    """``kind: dh``: a DH table, joint types, limits and rates (deg for R joints, m for P).

    Attributes:
        dh: rows [alpha, a, d, theta] (θ is the offset of an R joint, d of a P joint).
        joint_types: ``[R, P, …]`` or ``"RRP…"`` (default all R).
        lower, upper: position limits, one number for all joints or one per joint (null =
            none).
        max_velocity, max_acceleration: rate limits > 0 (deg/s, deg/s² or m/s, m/s²).
        base, tool: 4×4 transforms (m) of the base in the world and the tool in the last link.
    """

    kind: Literal["dh"] = "dh"
    name: str = "robot"
    source: str | None = None
    convention: Literal["standard", "modified"] = "standard"
    dh: tuple[DHRow, ...] | None = field(default=None, metadata=unit("deg, m, m, deg"))
    joint_types: str | tuple[str, ...] | None = None
    joint_names: tuple[str, ...] | None = None
    lower: PerJoint = field(default=None, metadata=per_joint(finite(ANGLE_OR_LENGTH)))
    upper: PerJoint = field(default=None, metadata=per_joint(finite(ANGLE_OR_LENGTH)))
    max_velocity: PerJoint = field(default=None,
                                   metadata=per_joint(greater_than(0.0, True, VELOCITY)))
    max_acceleration: PerJoint = field(default=None,
                                       metadata=per_joint(greater_than(0.0, True, ACCELERATION)))
    base: Transform | None = None
    tool: Transform | None = None

    @property
    def n(self) -> int:
        """Number of joints (DH rows)."""
        return len(self.dh)

    @property
    def types(self) -> str:
        """The joint types as one string ``"RRP…"``."""
        raw = self.joint_types
        return "R" * self.n if raw is None else "".join(str(t).upper() for t in raw)

    def per_joint(self, key: str, default: float) -> np.ndarray:
        """(n,) values of the per-joint field ``key`` in config units, ``default`` for null."""
        raw = getattr(self, key)
        if raw is None:
            return np.full(self.n, default)
        if isinstance(raw, float):
            return np.full(self.n, raw)
        return np.array([default if v is None else v for v in raw], dtype=float)

    def check(self, where: str) -> None:
        """One entry per joint in every per-joint field; lower ≤ upper; distinct names."""
        if self.dh is None or len(self.dh) == 0:
            raise ConfigError(f"{where}.dh: missing DH table; give a list of rows [alpha_deg, "
                              f"a_m, d_m, theta_deg], got {None if self.dh is None else []}.")
        n, types = self.n, self.types
        if len(types) != n or set(types) - {"R", "P"}:
            raise ConfigError(f"{where}.joint_types: expected {n} entries of R (revolute) or P "
                              f"(prismatic), got {self.joint_types!r}.")
        for key in ("lower", "upper", "max_velocity", "max_acceleration", "seed"):
            raw = getattr(self, key)
            if isinstance(raw, tuple) and len(raw) != n:
                raise ConfigError(f"{where}.{key}: expected an array of shape {n} (one number "
                                  f"per joint, {ANGLE_OR_LENGTH}"
                                  f"{'' if key == 'seed' else '; null = none, or one number for all'}"
                                  f"), got {list(raw)!r}.")
        lower, upper = self.per_joint("lower", -np.inf), self.per_joint("upper", np.inf)
        i = swapped_limit(lower, upper)
        if i is not None:
            raise ConfigError(f"{where}.lower/upper: joint {i + 1} has lower limit > upper limit "
                              f"({lower[i]:g} > {upper[i]:g}, {ANGLE_OR_LENGTH}); swap or "
                              "correct them.")
        if self.position_joints is not None and self.position_joints > n:
            raise ConfigError(f"{where}.position_joints: must be ≤ the {n} joints, got "
                              f"{self.position_joints}.")
        names = self.joint_names
        if names is None:
            return
        if len(names) != n:
            raise ConfigError(f"{where}.joint_names: expected {n} names, got {list(names)!r}.")
        for i, name in enumerate(names):
            if name in names[:i]:
                raise ConfigError(f"{where}.joint_names: {name!r} names joints "
                                  f"{names.index(name) + 1} and {i + 1}; every joint needs its "
                                  f"own name, got {list(names)}.")


@dataclass(frozen=True)
class URDFRobotSpec(CommonRobotKeys):
    """``kind: urdf``: a URDF file Pinocchio loads.

    Attributes:
        source: a file path or ``example_robot_data:NAME``.
        name: the robot's name (null: the file's stem).
        tool_frame: the frame that is the tool (null: the model's last frame); joints that do
            not move it are locked.
    """

    kind: Literal["urdf"] = "urdf"
    source: str | None = None
    name: str | None = None
    tool_frame: str | None = None

    def check(self, where: str) -> None:
        """A non-empty ``source``."""
        if not self.source:
            raise ConfigError(f"{where}.source: missing; give a URDF path or "
                              "example_robot_data:NAME.")


#: the schema of each robot kind
ROBOT_KINDS: dict[str, type] = {"dh": DHRobotSpec, "urdf": URDFRobotSpec}


def robot_spec(cfg: Any) -> DHRobotSpec | URDFRobotSpec:
    """The checked spec of a ``robot`` config node (``kind: dh`` by default).

    Raises:
        ConfigError: unknown kind or key, wrong type, shape or range, inconsistent fields.
    """
    return parse_kind(ROBOT_KINDS, cfg, "robot", default="dh")
