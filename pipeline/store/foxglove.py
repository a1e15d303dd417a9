"""Foxglove messages of ``result.mcap`` built from the published schemas
(``foxglove-schemas-protobuf``): the tool pose as ``foxglove.PoseInFrame``, the link frames as
``foxglove.FrameTransforms`` and the arm as a ``foxglove.SceneUpdate`` line strip through the
link origins. All in the ``world`` frame (the robot's base frame), metres.
"""

from __future__ import annotations

import numpy as np
from google.protobuf import descriptor_pb2
from google.protobuf.descriptor import FileDescriptor
from google.protobuf.message import Message
from google.protobuf.timestamp_pb2 import Timestamp

from foxglove_schemas_protobuf.Color_pb2 import Color
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.FrameTransforms_pb2 import FrameTransforms
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.Point3_pb2 import Point3
from foxglove_schemas_protobuf.Pose_pb2 import Pose
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from foxglove_schemas_protobuf.Quaternion_pb2 import Quaternion
from foxglove_schemas_protobuf.SceneEntity_pb2 import SceneEntity
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from foxglove_schemas_protobuf.Vector3_pb2 import Vector3

WORLD = "world"


def rotation_to_quaternion(r: np.ndarray) -> np.ndarray:
    """Unit quaternion (x, y, z, w) of a rotation matrix (3, 3) (Shepperd's method)."""
    m = np.asarray(r, float)
    tr = np.trace(m)
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s]
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = [0.0, 0.0, 0.0, (m[k, j] - m[j, k]) / s]
        q[i] = 0.25 * s
        q[j] = (m[j, i] + m[i, j]) / s
        q[k] = (m[k, i] + m[i, k]) / s
    q = np.array(q)
    return q / np.linalg.norm(q)


def file_descriptor_set(message: type[Message]) -> bytes:
    """The serialised ``FileDescriptorSet`` of a message type and its imports (MCAP schema data)."""
    fds = descriptor_pb2.FileDescriptorSet()
    seen: set[str] = set()

    def add(fd: FileDescriptor) -> None:
        if fd.name in seen:
            return
        seen.add(fd.name)
        for dep in fd.dependencies:
            add(dep)
        fd.CopyToProto(fds.file.add())

    add(message.DESCRIPTOR.file)
    return fds.SerializeToString()


def _stamp(ns: int) -> Timestamp:
    return Timestamp(seconds=ns // 1_000_000_000, nanos=ns % 1_000_000_000)


def _pose(T: np.ndarray) -> Pose:
    x, y, z, w = rotation_to_quaternion(T[:3, :3])
    return Pose(position=Vector3(x=T[0, 3], y=T[1, 3], z=T[2, 3]),
                orientation=Quaternion(x=x, y=y, z=z, w=w))


def pose_in_frame(ns: int, T: np.ndarray) -> PoseInFrame:
    """The pose (4, 4) in the world frame at time ``ns`` (ns since the Unix epoch)."""
    return PoseInFrame(timestamp=_stamp(ns), frame_id=WORLD, pose=_pose(T))


def frame_transforms(ns: int, frames: np.ndarray, names: list[str]) -> FrameTransforms:
    """The frame tree world → names[0] → names[1] … of world poses ``frames`` (k, 4, 4): each
    transform is the child's pose in its parent frame."""
    out = FrameTransforms()
    parent, T_parent = WORLD, np.eye(4)
    for name, T in zip(names, frames):
        rel = np.linalg.solve(T_parent, T)
        p = _pose(rel)
        out.transforms.append(FrameTransform(timestamp=_stamp(ns), parent_frame_id=parent,
                                             child_frame_id=name, translation=p.position,
                                             rotation=p.orientation))
        parent, T_parent = name, T
    return out


def arm_scene(ns: int, frames: np.ndarray) -> SceneUpdate:
    """A line strip through the origins of ``frames`` (k, 4, 4): the arm as a stick figure."""
    line = LinePrimitive(type=LinePrimitive.LINE_STRIP, thickness=0.02,
                         color=Color(r=0.2, g=0.5, b=0.9, a=1.0),
                         points=[Point3(x=T[0, 3], y=T[1, 3], z=T[2, 3]) for T in frames])
    line.pose.orientation.w = 1.0
    return SceneUpdate(entities=[SceneEntity(timestamp=_stamp(ns), frame_id=WORLD, id="arm",
                                             frame_locked=False, lines=[line])])
