"""The MCAP companion file (``result.mcap``): JSON channels that Foxglove and ``mcap`` readers open.

Channels (ARCHITECTURE.md): ``/joint_states`` (name[], position[], velocity[], acceleration[]),
``/end_effector`` (pose: position xyz + orientation quaternion xyzw), ``/tip_deflection``
(vector x, y, z in m). Messages are time-stamped by task time (ns); untimed tasks (pose, grid)
use the sample index as seconds.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
from mcap.writer import Writer

MCAP_NAME = "result.mcap"

_NUM_ARRAY = {"type": "array", "items": {"type": "number"}}
SCHEMAS = {
    "/joint_states": {
        "title": "flexarm.JointState", "type": "object",
        "properties": {"name": {"type": "array", "items": {"type": "string"}},
                       "position": _NUM_ARRAY, "velocity": _NUM_ARRAY, "acceleration": _NUM_ARRAY},
    },
    "/end_effector": {
        "title": "flexarm.Pose", "type": "object",
        "properties": {
            "position": {"type": "object", "properties": {a: {"type": "number"} for a in "xyz"}},
            "orientation": {"type": "object",
                            "properties": {a: {"type": "number"} for a in "xyzw"}},
        },
    },
    "/tip_deflection": {
        "title": "flexarm.Vector3", "type": "object",
        "properties": {a: {"type": "number"} for a in "xyz"},
    },
}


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


def write_mcap(run_dir: Path, t: np.ndarray, joint_names: list[str] | None = None,
               q: np.ndarray | None = None, qd: np.ndarray | None = None,
               qdd: np.ndarray | None = None, poses: np.ndarray | None = None,
               t_tip: np.ndarray | None = None, tip: np.ndarray | None = None) -> Path:
    """Write ``run_dir/result.mcap`` atomically.

    Args:
        t: (N,) sample times (s) of joint states and poses.
        q, qd, qdd: (N, n) joint histories (rad, m; any may be None).
        poses: (N, 4, 4) end-effector poses.
        t_tip, tip: (N_t,) times and (N_t, 3) tip deflections (m).
    """
    run_dir = Path(run_dir)
    final, tmp = run_dir / MCAP_NAME, run_dir / f".{MCAP_NAME}.{os.getpid()}.tmp"
    try:
        with open(tmp, "wb") as stream:
            writer = Writer(stream)
            writer.start(profile="", library="flexarm")
            channels = {}
            for topic, schema in SCHEMAS.items():
                sid = writer.register_schema(name=schema["title"], encoding="jsonschema",
                                             data=json.dumps(schema).encode())
                channels[topic] = writer.register_channel(topic=topic, message_encoding="json",
                                                          schema_id=sid)

            def emit(topic: str, time_s: float, msg: dict, seq: int) -> None:
                stamp = int(round(time_s * 1e9))
                writer.add_message(channels[topic], log_time=stamp, publish_time=stamp,
                                   data=json.dumps(msg).encode(), sequence=seq)

            for k, tk in enumerate(np.asarray(t, float)):
                if q is not None:
                    emit("/joint_states", tk, {
                        "name": list(joint_names or []),
                        "position": q[k].tolist(),
                        "velocity": [] if qd is None else qd[k].tolist(),
                        "acceleration": [] if qdd is None else qdd[k].tolist()}, k)
                if poses is not None:
                    p, quat = poses[k, :3, 3], rotation_to_quaternion(poses[k, :3, :3])
                    emit("/end_effector", tk, {
                        "position": dict(zip("xyz", p.tolist())),
                        "orientation": dict(zip("xyzw", quat.tolist()))}, k)
            if tip is not None and t_tip is not None:
                for k, tk in enumerate(np.asarray(t_tip, float)):
                    emit("/tip_deflection", tk, dict(zip("xyz", np.asarray(tip[k]).tolist())), k)
            writer.finish()
        os.replace(tmp, final)
    finally:
        if tmp.exists():
            tmp.unlink()
    return final
