"""The stages of a run: each reads plain data from the :class:`RunContext`, computes, and adds
its arrays to the :class:`ResultData` under its result-store paths.

A stage declares what it reads and which result paths it writes (Drake-style), so the flow of a
run can be read here in one place. Only the runner touches files.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .context import RunContext
from .errors import StageError
from .plan import Plan
from .progress import progress_bar
from .robot import kinematics
from .store.hdf5 import ResultData


@dataclass(frozen=True)
class Stage:
    """A pipeline stage: ``run(ctx, plan, data)`` fills ``ctx`` and ``data``."""

    name: str
    reads: tuple[str, ...]
    writes: tuple[str, ...]
    run: Callable[[RunContext, Plan, ResultData], None]


def store_robot(ctx: RunContext, data: ResultData) -> None:
    """``/robot``: name, joint types and limits (and the DH table of DH robots)."""
    r = ctx.robot
    data.set_attrs("/robot", name=r.name, n_joints=r.n, source=r.source,
                   convention=r.dh.convention if r.dh is not None else "urdf")
    data.add("/robot/joint_types", np.array(list(r.joint_types), dtype=object), "")
    data.add("/robot/joint_names", np.array(r.joint_names, dtype=object), "")
    data.add("/robot/lower", r.lower, "rad|m")
    data.add("/robot/upper", r.upper, "rad|m")
    if r.dh is not None:
        data.add("/robot/dh", r.dh.as_array(), "rad,m,m,rad (alpha, a, d, theta)")


def run_task(ctx: RunContext, plan: Plan, data: ResultData) -> None:
    """Task samples (built and checked by the plan) into ``/task``."""
    s = plan.samples
    ctx.samples = s
    data.add("/task/t", s.t, "s")
    data.add("/task/position", s.position, "m")
    lin_ang = "m/s (rows 0-2), rad/s (rows 3-5)" if s.task_dim == 6 else "m/s"
    data.add("/task/velocity", s.velocity, lin_ang)
    data.add("/task/acceleration", s.acceleration, lin_ang.replace("/s", "/s^2"))
    if s.rotation is not None:
        data.add("/task/rotation", s.rotation, "1")
    data.set_attrs("/task", name=s.name, n_samples=len(s), timed=s.timed)
    if s.labels:
        data.add("/task/labels", np.array(s.labels, dtype=object), "")


def run_kinematics(ctx: RunContext, plan: Plan, data: ResultData) -> None:
    """Position IK along the task, then velocities and accelerations (timed tasks)."""
    from .ik.tracking import track

    opts = plan.ik_options
    with progress_bar("kinematics: position IK", ctx.progress) as cb:
        ik = track(ctx.robot, plan.ik, ctx.samples, seed=opts.seed, previous=opts.previous,
                   stop_on_failure=opts.stop_on_failure, progress=cb)
    ctx.ik = ik
    data.add("/kinematics/q", ik.q, "rad|m (per joint type)")
    data.add("/kinematics/residual", ik.residual, "m")
    data.add("/kinematics/iterations", ik.iterations, "1")
    data.add("/kinematics/success", ik.success, "1")
    data.add("/kinematics/solve_time_s", ik.solve_time_s, "s")
    data.add("/kinematics/messages", np.array(ik.messages, dtype=object), "")
    if plan.rates is not None and bool(np.all(ik.success)):
        from .rates.analysis import rate_analysis

        with progress_bar("kinematics: rates", ctx.progress) as cb:
            rates = rate_analysis(ctx.robot, plan.rates, ctx.samples, ik.q, plan.rate_options,
                                  progress=cb)
        ctx.rates = rates
        data.add("/kinematics/qd", rates.qd, "rad/s|m/s")
        data.add("/kinematics/qdd", rates.qdd, "rad/s^2|m/s^2")
        data.add("/kinematics/residual_velocity", rates.residual_velocity, "m/s")
        data.add("/kinematics/residual_acceleration", rates.residual_acceleration, "m/s^2")
        data.add("/kinematics/rates_success", rates.success, "1")
        data.add("/kinematics/rates_solve_time_s", rates.solve_time_s, "s")
    d = kinematics.make_data(ctx.robot)
    poses = np.array([kinematics.tool_pose(ctx.robot, d, q) for q in ik.q])
    data.add("/kinematics/tool_pose", poses, "m (4x4 homogeneous)")
    ctx.outputs["tool_pose"] = poses
    failed = np.flatnonzero(~np.asarray(ik.success))
    if failed.size and not ctx.cfg.get("allow_unreachable", False):
        lines = "; ".join(f"sample {k} ({ik.messages[k]}, residual {ik.residual[k]:.3g} m)"
                          for k in failed[:5])
        raise StageError(
            f"position IK failed at {failed.size} of {len(ik.success)} task samples: {lines}"
            f"{' …' if failed.size > 5 else ''}. The file marks each sample in "
            "/kinematics/success. Move the task inside the robot's reach and limits (e.g. "
            "robot.workpieces.* placement), change ik.seed, or set allow_unreachable=true to "
            "continue with the reachable samples.")


STAGES: dict[str, Stage] = {
    "task": Stage("task", ("task config",), ("/task/*",), run_task),
    "kinematics": Stage("kinematics", ("/task", "ik", "rates"),
                        ("/kinematics/q", "/kinematics/qd", "/kinematics/qdd",
                         "/kinematics/residual", "/kinematics/iterations",
                         "/kinematics/success", "/kinematics/solve_time_s"), run_kinematics),
}
