"""URDF robots through Pinocchio.

``robot.source`` is a file path or ``example_robot_data:NAME``. The ``example-robot-data`` 6.x
wheel ships its URDFs as data under ``cmeel.prefix/share/example-robot-data/robots/`` and has no
importable module, so names are resolved there (``NAME.urdf``, then ``NAME_robot.urdf``); nothing
is downloaded at run time.

The chain is the set of joints that move ``robot.tool_frame`` (default: the model's last frame);
every other joint (grippers, fingers) is locked at its neutral value with
``pinocchio.buildReducedModel``. Chain joints: revolute and prismatic joints about any axis
(Pinocchio's RX…PZ, RevoluteUnaligned, PrismaticUnaligned) and continuous joints, which
Pinocchio loads as unbounded (cos, sin) joints (RUBX/RUBY/RUBZ, RevoluteUnboundedUnaligned) and
which are rebuilt here as revolute joints without position limits (one coordinate per joint);
fixed joints are folded into the placements by Pinocchio; mimic joints and multi-DOF joints in
the chain are refused with a ModelError.
"""

from __future__ import annotations

import importlib.metadata
import os
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from ..errors import ConfigError, ModelError
from .model import RobotModel
from .spec import URDFRobotSpec, swapped_limit

_ERD_PREFIX = "example_robot_data:"


def example_robot_data_dir() -> Path:
    """The ``robots/`` folder of the installed example-robot-data wheel."""
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        raise ConfigError("robot.source: example_robot_data is not installed; "
                          "`pip install example-robot-data` or give a URDF file path.") from None
    root = Path(dist.locate_file("cmeel.prefix/share/example-robot-data/robots"))
    if not root.is_dir():
        raise ConfigError(f"robot.source: example-robot-data has no robots folder at {root}.")
    return root


def resolve_urdf(source: str) -> Path:
    """The URDF file of ``source`` (a path or ``example_robot_data:NAME``)."""
    if source.startswith(_ERD_PREFIX):
        name = source[len(_ERD_PREFIX):]
        root = example_robot_data_dir()
        for pattern in (f"{name}.urdf", f"{name}_robot.urdf"):
            hits = sorted(root.rglob(pattern))
            if hits:
                return hits[0]
        known = sorted({p.stem.removesuffix("_robot") for p in root.rglob("*.urdf")})
        raise ConfigError(f"robot.source: example_robot_data has no robot {name!r}. "
                          f"Known names: {', '.join(known)}.")
    path = Path(os.path.expanduser(source))
    if not path.is_file():
        raise ConfigError(f"robot.source: URDF file {source!r} does not exist; give an existing "
                          "file path or example_robot_data:NAME (e.g. example_robot_data:ur5).")
    return path


_TYPE_OF = {"RX": "R", "RY": "R", "RZ": "R", "RevoluteUnaligned": "R",
            "PX": "P", "PY": "P", "PZ": "P", "PrismaticUnaligned": "P"}
_UNBOUNDED = ("RUBX", "RUBY", "RUBZ", "RevoluteUnboundedUnaligned")


def _joint_type(joint_model: Any, name: str) -> str:
    short = joint_model.shortname().removeprefix("JointModel")
    if short not in _TYPE_OF:
        raise ModelError(f"URDF joint {name!r} is of type {short}; flexarm supports 1-DOF "
                         "revolute, prismatic and continuous joints in the chain.")
    return _TYPE_OF[short]


def _mimic_joints(path: Path) -> set[str]:
    """Names of the joints of the URDF file with a <mimic> element."""
    import xml.etree.ElementTree as ET

    try:
        root = ET.parse(path).getroot()
    except ET.ParseError:
        return set()
    return {j.get("name") for j in root.iter("joint") if j.find("mimic") is not None}


def _revolute_model(axis: np.ndarray) -> Any:
    """A bounded revolute joint model about ``axis`` (unit, joint frame)."""
    for k, cls in enumerate((pin.JointModelRX, pin.JointModelRY, pin.JointModelRZ)):
        if np.allclose(axis, np.eye(3)[k], atol=1e-12):
            return cls()
    return pin.JointModelRevoluteUnaligned(np.asarray(axis, float))


def _motionless_joint(model: Any) -> str | None:
    """The name of the first joint of ``model`` whose motion subspace is zero (a URDF joint with
    ``<axis xyz="0 0 0"/>``: Pinocchio accepts it as an unaligned joint that never moves), or
    None."""
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    for j in range(1, model.njoints):
        if not np.any(np.asarray(data.joints[j].S, float)):
            return str(model.names[j])
    return None


def bounded_model(model: Any) -> Any:
    """``model`` with its unbounded (continuous) revolute joints replaced by revolute joints
    about the same axis without position limits (±inf), so that every joint has one
    coordinate; placements, inertias, limits and frames are kept. The model itself when it has
    no such joint."""
    shorts = [model.joints[j].shortname().removeprefix("JointModel")
              for j in range(1, model.njoints)]
    if not any(s in _UNBOUNDED for s in shorts):
        return model
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    new = pin.Model()
    new.name = model.name
    new.gravity = model.gravity
    for j in range(1, model.njoints):
        jm = model.joints[j]
        lo = model.lowerPositionLimit[jm.idx_q:jm.idx_q + jm.nq]
        hi = model.upperPositionLimit[jm.idx_q:jm.idx_q + jm.nq]
        if shorts[j - 1] in _UNBOUNDED:
            axis = np.asarray(data.joints[j].S, float).reshape(6)[3:]
            jm = _revolute_model(axis / np.linalg.norm(axis))
            lo, hi = np.array([-np.inf]), np.array([np.inf])
        v = slice(model.joints[j].idx_v, model.joints[j].idx_v + model.joints[j].nv)
        jid = new.addJoint(model.parents[j], jm, model.jointPlacements[j], model.names[j],
                           model.effortLimit[v], model.velocityLimit[v], lo, hi)
        new.appendBodyToJoint(jid, model.inertias[j], pin.SE3.Identity())
    for f in list(model.frames)[1:]:
        new.addFrame(pin.Frame(f.name, f.parentJoint, f.parentFrame, f.placement, f.type,
                               f.inertia), False)
    return new


def urdf_robot_from_spec(spec: URDFRobotSpec) -> RobotModel:
    """Load the URDF robot of a checked spec (``source``, ``tool_frame``, ``name``)."""
    path = resolve_urdf(spec.source)
    try:
        full = pin.buildModelFromUrdf(str(path))
    except Exception as exc:  # Pinocchio raises plain RuntimeError/ValueError on parse errors
        raise ConfigError(f"robot.source: {path} does not parse as URDF ({exc}).") from None
    tool_name = spec.tool_frame or full.frames[len(full.frames) - 1].name
    if not full.existFrame(str(tool_name)):
        raise ConfigError(f"robot.tool_frame: {tool_name!r} is not a frame of {path.name}.")
    tool_frame = full.frames[full.getFrameId(str(tool_name))]
    chain = set(full.supports[tool_frame.parentJoint]) - {0}
    locked = [j for j in range(1, full.njoints) if j not in chain]
    model = pin.buildReducedModel(full, locked, pin.neutral(full)) if locked else full
    if model.njoints <= 1:
        raise ConfigError(f"robot.source: URDF {path.name} has no movable joint between its root "
                          f"and robot.tool_frame {tool_name!r} (joints: "
                          f"{list(full.names[1:]) or 'none'}); flexarm needs a chain of at least "
                          "one revolute, prismatic or continuous joint.")
    mimic = sorted(_mimic_joints(path) & set(model.names[1:]))
    if mimic:
        raise ModelError(f"URDF {path.name}: mimic joint(s) {', '.join(mimic)} move "
                         f"robot.tool_frame {tool_name!r}; flexarm needs independent chain "
                         "joints (choose a tool_frame before them, or remove the <mimic>).")
    still = _motionless_joint(model)
    if still is not None:
        raise ConfigError(f"robot.source: URDF {path.name} joint {still!r} has a zero <axis> "
                          "(xyz=\"0 0 0\": it would not move); give its direction, e.g. "
                          "<axis xyz=\"0 0 1\"/>.")
    model = bounded_model(model)
    names = tuple(model.names[1:])
    types = "".join(_joint_type(model.joints[j], names[j - 1]) for j in range(1, model.njoints))
    if model.nq != len(types):
        raise ModelError(f"URDF {path.name}: joints with more than one coordinate are unsupported.")
    frame_ids = (0,) + tuple(model.getFrameId(n, pin.FrameType.JOINT) for n in names)
    tool_in_model = model.frames[model.getFrameId(str(tool_name))]
    tool = (model.frames[frame_ids[-1]].placement.inverse() * tool_in_model.placement).homogeneous
    if tool_in_model.parentJoint != model.njoints - 1:
        raise ModelError(f"robot.tool_frame {tool_name!r} is not carried by the last chain joint.")
    lower = np.array(model.lowerPositionLimit, dtype=float)
    upper = np.array(model.upperPositionLimit, dtype=float)
    i = swapped_limit(lower, upper)
    if i is not None:
        raise ConfigError(f"robot.source: URDF {path.name} joint {names[i]!r} has lower limit "
                          f"{lower[i]:g} > upper limit {upper[i]:g} (<limit lower=… upper=…>, "
                          "rad or m); swap or correct them.")
    vel = np.array(model.velocityLimit, dtype=float)
    vel[vel <= 0] = np.inf
    return RobotModel(name=spec.name or path.stem, joint_types=types, joint_names=names,
                      lower=lower, upper=upper, max_velocity=vel,
                      max_acceleration=np.full(len(types), np.inf), dh=None, base=np.eye(4),
                      tool=np.asarray(tool), pin_model=model, link_frame_ids=frame_ids,
                      source=str(path))
