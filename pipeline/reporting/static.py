"""The quasi-static tip deflection beside the transient response (Figs. 3.4–3.6).

u_s(t) = K(q(t))⁻¹ F(q, q̇, q̈)(t): the elastic deflection the arm would have if the gravity and
inertia loads of each instant were applied slowly. The dynamic response oscillates about it, so a
reader sees how far a time step's answer is from the physics.
"""

from __future__ import annotations

from typing import Any

import h5py
import numpy as np
import scipy.sparse.linalg as spla

from ..store import result_schema as rs


def static_tip_deflection(cfg: dict[str, Any], result: h5py.File) -> tuple[np.ndarray, np.ndarray]:
    """Times (N,) s and static tip deflections (N, 3) m at the task samples of a stored run.

    Args:
        cfg: the run's resolved config (robot, structure and transient options are read).
        result: its open ``result.h5`` (``/task/t``, ``/kinematics/q``, ``qd``, ``qdd``).
    """
    from ..fe.assembly import fe_model
    from ..fe.loads import nodal_loads
    from ..fe.build import structure_from_config
    from ..robot.build import robot_from_config

    robot = robot_from_config(cfg["robot"])
    model = fe_model(structure_from_config(cfg["structure"], robot))
    opts = cfg.get("transient", {})
    t = result[rs.TASK_T.path][()]
    q, qd, qdd = (result[d.path][()] for d in (rs.KIN_Q, rs.KIN_QD, rs.KIN_QDD))
    tip = np.zeros((len(t), 3))
    free = model.tip_dofs >= 0
    for k in range(len(t)):
        mats = model.assemble(q[k])
        F = nodal_loads(model, q[k], qd[k], qdd[k], gravity=bool(opts.get("gravity", True)),
                        inertia=bool(opts.get("inertia", True)))
        u = spla.spsolve(mats.K.tocsc(), F)
        tip[k, free] = u[model.tip_dofs[free]]
    return t, tip
