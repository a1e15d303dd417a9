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


# result path → (field of the IKTrack / RateHistory, units)
IK_PATHS = {"/kinematics/q": ("q", "rad|m (per joint type)"),
            "/kinematics/residual": ("residual", "m"),
            "/kinematics/iterations": ("iterations", "1"),
            "/kinematics/success": ("success", "1"),
            "/kinematics/solve_time_s": ("solve_time_s", "s")}
RATE_PATHS = {"/kinematics/qd": ("qd", "rad/s|m/s"),
              "/kinematics/qdd": ("qdd", "rad/s^2|m/s^2"),
              "/kinematics/residual_velocity": ("residual_velocity", "m/s"),
              "/kinematics/residual_acceleration": ("residual_acceleration", "m/s^2"),
              "/kinematics/rates_success": ("success", "1"),
              "/kinematics/rates_solve_time_s": ("solve_time_s", "s")}


def _add_fields(data: ResultData, result: object, paths: dict[str, tuple[str, str]]) -> None:
    for path, (field_name, units) in paths.items():
        data.add(path, getattr(result, field_name), units)


def run_kinematics(ctx: RunContext, plan: Plan, data: ResultData) -> None:
    """Position IK along the task, then velocities and accelerations (timed tasks)."""
    from .ik.tracking import track

    opts = plan.ik_options
    # An untimed track over the first samples, so that loading/compiling the JIT kernels is
    # not counted in the solve times.
    track(ctx.robot, plan.ik, ctx.samples.head(8), seed=opts.seed, previous=opts.previous,
          multistart=opts.multistart)
    with progress_bar("kinematics: position IK", ctx.progress) as cb:
        ik = track(ctx.robot, plan.ik, ctx.samples, seed=opts.seed, previous=opts.previous,
                   stop_on_failure=opts.stop_on_failure, progress=cb, multistart=opts.multistart)
    ctx.ik = ik
    _add_fields(data, ik, IK_PATHS)
    data.add("/kinematics/messages", np.array(ik.messages, dtype=object), "")
    if plan.rates is not None and bool(np.all(ik.success)):
        from .rates.analysis import rate_analysis

        warm = min(len(ik.q), 8)  # untimed, as for the IK above
        rate_analysis(ctx.robot, plan.rates, ctx.samples.head(warm), ik.q[:warm], plan.rate_options)
        with progress_bar("kinematics: rates", ctx.progress) as cb:
            rates = rate_analysis(ctx.robot, plan.rates, ctx.samples, ik.q, plan.rate_options,
                                  progress=cb)
        ctx.rates = rates
        _add_fields(data, rates, RATE_PATHS)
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
                        (*IK_PATHS, *RATE_PATHS, "/kinematics/messages",
                         "/kinematics/tool_pose"), run_kinematics),
}


# ----------------------------------------------------------------------------- FE stages
def _reference_configurations(ctx: RunContext) -> np.ndarray:
    """The configurations the modal stage analyses: every (or every k-th) task sample."""
    q = ctx.ik.q[np.asarray(ctx.ik.success, bool)]
    limit = ctx.cfg.get("modal", {}).get("max_configs")
    if limit and len(q) > int(limit):
        q = q[np.linspace(0, len(q) - 1, int(limit)).round().astype(int)]
    return q


def _structure(ctx: RunContext):
    if ctx.structure is None:
        from .fe.structure import structure_from_config

        ctx.structure = structure_from_config(ctx.cfg["structure"], ctx.robot)
    return ctx.structure


def _store_reference_fe(ctx: RunContext, data: ResultData, q0: np.ndarray) -> object:
    from .fe.assembly import assemble

    fe = assemble(_structure(ctx), q0)
    data.add("/fe/nodes", fe.nodes, "m")
    data.add("/fe/elements", fe.elements, "1 (node indices)")
    data.add("/fe/free_dofs", fe.free_dofs, "1 (global DOF indices)")
    data.add_sparse("/fe/K", fe.K, "N/m, N, N*m (per DOF pair)")
    data.add_sparse("/fe/M", fe.M, "kg, kg*m, kg*m^2 (per DOF pair)")
    data.set_attrs("/fe", n_free_dofs=int(fe.K.shape[0]), structure=_structure(ctx).name)
    return fe


def run_modal(ctx: RunContext, plan: Plan, data: ResultData) -> None:
    """Natural frequencies at the task's configurations (``/modal``) and the reference FE model."""
    from .fe.stages import modal_stage

    configs = _reference_configurations(ctx)
    ctx.outputs["fe_reference"] = _store_reference_fe(ctx, data, configs[0])
    n_modes = int(ctx.cfg.get("modal", {}).get("n_modes", 6))
    with progress_bar("modal", ctx.progress) as cb:
        done = [0]

        def step(increment: int) -> None:
            done[0] += increment
            cb(done[0], len(configs)) if cb else None

        res = modal_stage(ctx.robot, _structure(ctx), configs, n_modes=n_modes, progress=step)
    ctx.outputs["modal"] = res
    data.add("/modal/frequencies_hz", res.frequencies_hz, "Hz")
    data.add("/modal/tip", res.tip, "m")
    data.add("/modal/q", configs, "rad|m")


def run_reduction(ctx: RunContext, plan: Plan, data: ResultData) -> None:
    """Reduced models of the reference configuration and their frequencies (``/reduction``)."""
    from .fe.modal import natural_frequencies

    fe = ctx.outputs.get("fe_reference") or _store_reference_fe(
        ctx, data, _reference_configurations(ctx)[0])
    n_modes = int(ctx.cfg.get("modal", {}).get("n_modes", 6))
    sizes, freqs = [], []
    for n_retained, plugin in plan.reduction:
        red = plugin.reduce(fe.K, fe.M)
        k = min(n_modes, red.K.shape[0])
        f, _ = natural_frequencies(red.K, red.M, n_modes=k, method="dense")
        sizes.append(n_retained)
        freqs.append(np.pad(f, (0, n_modes - k), constant_values=np.nan))
    base = f"/reduction/{plan.reduction_name}"
    data.add(f"{base}/n_retained", np.array(sizes), "1")
    data.add(f"{base}/frequencies_hz", np.array(freqs), "Hz (NaN where fewer coordinates than modes)")


def _joint_motion_at(ctx: RunContext, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """q, q̇, q̈ (len(t), n) at times ``t``: piecewise quintic Hermite interpolation of the
    kinematic solution (matches q, q̇, q̈ at every task sample)."""
    from scipy.interpolate import BPoly

    s, q, qd, qdd = ctx.samples, ctx.ik.q, ctx.rates.qd, ctx.rates.qdd
    out = np.empty((3, len(t), ctx.robot.n))
    for j in range(ctx.robot.n):
        poly = BPoly.from_derivatives(s.t, np.column_stack([q[:, j], qd[:, j], qdd[:, j]]))
        for d in range(3):
            out[d, :, j] = poly.derivative(d)(t) if d else poly(t)
    return out[0], out[1], out[2]


def _warm_up_linsolver(solver) -> None:
    """Factorise, solve and refactorise a tiny sparse SPD matrix, so that loading the
    solver's JIT kernels is not counted in the transient stage's time."""
    import scipy.sparse as sp

    a = sp.csr_matrix(np.array([[4.0, -1.0, 0.0], [-1.0, 4.0, -1.0], [0.0, -1.0, 4.0]]))
    fact = solver.factorize(a)
    fact.solve(np.ones(3))
    if hasattr(fact, "refactorize"):
        fact.refactorize(a).solve(np.ones(3))


def run_transient(ctx: RunContext, plan: Plan, data: ResultData) -> None:
    """Newmark response of the flexible arm to gravity and inertia loads along the task."""
    from .fe.stages import transient_stage

    if ctx.rates is None:
        raise StageError("transient needs joint rates and accelerations from the kinematics "
                         "stage, which did not produce them (see /kinematics/success).")
    opts = ctx.cfg.get("transient", {})
    dt = float(opts.get("dt", 0.01495))
    t0, t1 = float(ctx.samples.t[0]), float(ctx.samples.t[-1])
    n_steps = opts.get("n_steps") or int(np.floor((t1 - t0) / dt + 1e-9))
    if t0 + n_steps * dt > t1 + 1e-9:
        raise StageError(f"transient.n_steps={n_steps} with dt={dt} s runs past the task's end "
                         f"({t1 - t0:.4g} s); lower n_steps or dt.")
    t = t0 + dt * np.arange(n_steps + 1)
    q, qd, qdd = _joint_motion_at(ctx, t)
    _warm_up_linsolver(plan.linsolver)
    res = transient_stage(ctx.robot, _structure(ctx), t, q, qd, qdd, plan.linsolver,
                          beta=float(opts.get("beta", 0.25)), gamma=float(opts.get("gamma", 0.5)),
                          damping=opts.get("damping"),
                          update_matrices=bool(opts.get("update_matrices", True)),
                          gravity=bool(opts.get("gravity", True)),
                          inertia=bool(opts.get("inertia", True)),
                          load_fit_degree=opts.get("load_fit_degree"),
                          initial=str(opts.get("initial", "rest")))
    ctx.outputs["transient"] = res
    data.add("/transient/t", res.t, "s")
    data.add("/transient/tip_displacement", res.tip_displacement, "m")
    data.add("/transient/q", q, "rad|m")
    data.set_attrs("/transient", dt=dt, n_steps=int(n_steps), beta=float(opts.get("beta", 0.25)),
                   gamma=float(opts.get("gamma", 0.5)))


STAGES.update({
    "modal": Stage("modal", ("/kinematics/q", "structure"),
                   ("/fe/nodes", "/fe/elements", "/fe/K", "/fe/M", "/modal/frequencies_hz",
                    "/modal/tip"), run_modal),
    "reduction": Stage("reduction", ("/fe/K", "/fe/M", "reduction"),
                       ("/reduction/<method>/n_retained", "/reduction/<method>/frequencies_hz"),
                       run_reduction),
    "transient": Stage("transient", ("/kinematics/q", "/kinematics/qd", "/kinematics/qdd",
                                     "structure", "linsolver"),
                       ("/transient/t", "/transient/tip_displacement"), run_transient),
})
