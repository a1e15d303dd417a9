"""The stages of a run and :data:`STAGES`, their one ordered list of declarations.

Each stage reads the typed :class:`Plan` and the outputs of earlier stages
(:class:`RunContext`), computes, and adds its arrays to the :class:`ResultData`. Its
:class:`~pipeline.stage.Stage` declaration says what it needs, when it is supported, its options
and the result paths it writes; the runner skips a stage whose inputs are missing or failed
(saying why) and checks after each stage that it wrote exactly what it declared. Only the runner
touches files.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .context import RunContext
from .errors import StageError
from .options import ConstrainedOptions, ModalOptions, TransientOptions
from .progress import progress_bar, throttled
from .robot import kinematics
from .stage import Stage, StageFacts, check_stage_list
from .store import result_schema as rs
from .store.hdf5 import ResultData

if TYPE_CHECKING:
    from .plan import Plan


def store_robot(plan: Plan, data: ResultData) -> None:
    """``/robot``: name, joint types and limits (and the DH table of DH robots)."""
    r = plan.robot
    data.set_attrs(rs.ROBOT, name=r.name, n_joints=r.n, source=r.source,
                   convention=r.dh.convention if r.dh is not None else "urdf")
    data.add(rs.ROBOT_JOINT_TYPES, list(r.joint_types))
    data.add(rs.ROBOT_JOINT_NAMES, list(r.joint_names))
    data.add(rs.ROBOT_LOWER, r.lower)
    data.add(rs.ROBOT_UPPER, r.upper)
    if r.dh is not None:
        data.add(rs.ROBOT_DH, r.dh.as_array())


# ----------------------------------------------------------------------------- task
def run_task(plan: Plan, ctx: RunContext, data: ResultData) -> None:
    """Task samples (built and checked by the plan) into ``/task``."""
    s = plan.samples
    for ds, value in ((rs.TASK_T, s.t), (rs.TASK_POSITION, s.position),
                      (rs.TASK_VELOCITY, s.velocity), (rs.TASK_ACCELERATION, s.acceleration)):
        data.add(ds, value)
    if s.rotation is not None:
        data.add(rs.TASK_ROTATION, s.rotation)
    data.set_attrs(rs.TASK, name=s.name, n_samples=len(s), timed=s.timed)
    if s.labels:
        data.add(rs.TASK_LABELS, list(s.labels))


# ----------------------------------------------------------------------------- kinematics
# dataset → field of the IKTrack / RateHistory
IK_FIELDS = {rs.KIN_Q: "q", rs.KIN_RESIDUAL: "residual", rs.KIN_ITERATIONS: "iterations",
             rs.KIN_SUCCESS: "success", rs.KIN_SOLVE_TIME: "solve_time_s",
             rs.KIN_MESSAGES: "messages"}
RATE_FIELDS = {rs.KIN_QD: "qd", rs.KIN_QDD: "qdd", rs.KIN_RESIDUAL_VELOCITY: "residual_velocity",
               rs.KIN_RESIDUAL_ACCELERATION: "residual_acceleration",
               rs.KIN_RATES_SUCCESS: "success", rs.KIN_RATES_SOLVE_TIME: "solve_time_s"}


def _add_fields(data: ResultData, result: object, fields: dict[rs.Dataset, str]) -> None:
    for ds, field_name in fields.items():
        data.add(ds, getattr(result, field_name))


def _failure_summary(what: str, failed: np.ndarray, total: int, messages: list[str],
                     residual: np.ndarray, units: str) -> str:
    lines = "; ".join(f"sample {k} ({messages[k]}, residual {residual[k]:.3g} {units})"
                      for k in failed[:5])
    return f"{what} failed at {failed.size} of {total} task samples: {lines}" \
           f"{' …' if failed.size > 5 else ''}"


def run_kinematics(plan: Plan, ctx: RunContext, data: ResultData) -> None:
    """Position IK along the task, then velocities and accelerations (timed tasks, only when
    every sample has a position solution)."""
    from .ik.tracking import track

    opts, samples, robot = plan.tracking, plan.samples, plan.robot
    # An untimed track over the first samples, so that loading/compiling the JIT kernels is
    # not counted in the solve times; one multi-start point loads what all of them use (the
    # first sample's search over every point cost a quarter of the stage on the PUMA shaft).
    track(robot, plan.ik, samples.head(8), seed=opts.seed, previous=opts.previous,
          multistart=min(opts.multistart, 1), data=plan.ik_data)
    with progress_bar("kinematics: position IK", ctx.progress) as cb:
        ik = track(robot, plan.ik, samples, seed=opts.seed, previous=opts.previous,
                   stop_on_failure=opts.stop_on_failure, progress=cb, multistart=opts.multistart,
                   data=plan.ik_data)
    ctx.ik = ik
    _add_fields(data, ik, IK_FIELDS)
    failed = np.flatnonzero(~np.asarray(ik.success))
    if failed.size:
        ctx.failures["kinematics"] = int(failed.size)
        ctx.notes["kinematics"] = _failure_summary(
            "position IK", failed, len(ik.success), ik.messages, ik.residual, "m") + (
            ". Move the task inside the robot's reach and limits (robot.workpieces.* placement) "
            "or change ik.seed; allow_unreachable=true continues with the reachable samples.")
    if plan.rates is not None and not failed.size:
        from .rates.analysis import rate_analysis

        warm = min(len(ik.q), 8)  # untimed, as for the IK above
        rate_analysis(robot, plan.rates, samples.head(warm), ik.q[:warm], plan.rate_options)
        with progress_bar("kinematics: rates", ctx.progress) as cb:
            rates = rate_analysis(robot, plan.rates, samples, ik.q, plan.rate_options,
                                  progress=cb)
        ctx.rates = rates
        _add_fields(data, rates, RATE_FIELDS)
        bad = np.flatnonzero(~np.asarray(rates.success))
        if bad.size:
            ctx.failures["rates"] = int(bad.size)
            ctx.notes["rates"] = _failure_summary(
                "the rate solve", bad, len(rates.success), rates.messages,
                rates.residual_velocity, "m/s") + (" (joint-rate or acceleration limits too "
                                                   "tight for the task, or a singularity)")
    elif plan.rates is not None:
        ctx.notes["rates"] = "rates not computed: position IK failed at some samples"
    d = kinematics.make_data(robot)
    poses = np.array([kinematics.tool_pose(robot, d, q) for q in ik.q])
    data.add(rs.KIN_TOOL_POSE, poses)
    ctx.tool_pose = poses


def _ik_failed(plan: Plan, ctx: RunContext) -> str | None:
    if ctx.ik is None:
        return "the kinematics stage did not run"
    if "kinematics" in ctx.failures and not plan.options.allow_unreachable:
        return "position IK failed at some task samples (allow_unreachable=true uses the others)"
    if not np.any(ctx.ik.success):
        return "position IK failed at every task sample"
    return None


def _rates_failed(plan: Plan, ctx: RunContext) -> str | None:
    why = _ik_failed(plan, ctx)
    if why:
        return why
    if ctx.rates is None:
        return "joint rates were not computed (position IK failed at some samples)"
    if "rates" in ctx.failures:
        return (f"the rate solve failed at {ctx.failures['rates']} samples; the loads would be "
                f"wrong (see {rs.KIN_RATES_SUCCESS.path})")
    return None


# ----------------------------------------------------------------------------- FE stages
def reference_configurations(plan: Plan, ctx: RunContext) -> np.ndarray:
    """The configurations the modal stage analyses: the successful task samples, evenly
    subsampled to ``modal.max_configs``."""
    q = ctx.ik.q[np.asarray(ctx.ik.success, bool)]
    limit = plan.options.modal.max_configs
    if limit and len(q) > limit:
        q = q[np.linspace(0, len(q) - 1, limit).round().astype(int)]
    return q


def _store_reference_fe(plan: Plan, ctx: RunContext, data: ResultData) -> None:
    from .fe.assembly import assemble

    fe = assemble(plan.structure, reference_configurations(plan, ctx)[0])
    for ds, value in ((rs.FE_NODES, fe.nodes), (rs.FE_ELEMENTS, fe.elements),
                      (rs.FE_FREE_DOFS, fe.free_dofs), (rs.FE_K, fe.K), (rs.FE_M, fe.M)):
        data.add(ds, value)
    data.set_attrs(rs.FE, n_free_dofs=int(fe.K.shape[0]), structure=plan.structure.name)
    ctx.fe_reference = fe


def run_modal(plan: Plan, ctx: RunContext, data: ResultData) -> None:
    """Natural frequencies at the task's configurations (``/modal``) and the reference FE model."""
    from .fe.stages import modal_stage

    configs = reference_configurations(plan, ctx)
    _store_reference_fe(plan, ctx, data)
    with progress_bar("modal", ctx.progress) as cb:
        done = [0]

        def step(increment: int) -> None:
            done[0] += increment
            cb(done[0], len(configs)) if cb else None

        opts = plan.options.modal
        res = modal_stage(plan.robot, plan.structure, configs, n_modes=opts.n_modes,
                          progress=step, compliance=opts.compliance, frf=opts.frf,
                          node_modes=opts.node_modes, free=opts.free)
    ctx.modal = res
    f = res.frequencies_hz[:, :min(opts.n_modes, res.n_dof)]  # NaN-padded beyond the DOF
    ok = np.isfinite(f) & ((f > 0) | opts.free)
    bad = np.flatnonzero(~np.all(ok, axis=1))
    if bad.size:
        ctx.failures["modal"] = int(bad.size)
        ctx.notes["modal"] = (f"{bad.size} of {len(configs)} configurations have non-finite or "
                              f"zero frequencies (first: {bad[:5].tolist()}); a mechanism or an "
                              "unsupported structure")
    for ds, value in ((rs.MODAL_FREQUENCIES, res.frequencies_hz), (rs.MODAL_TIP, res.tip),
                      (rs.MODAL_Q, configs), (rs.MODAL_COMPLIANCE, res.compliance),
                      (rs.MODAL_MODES, res.modes), (rs.MODAL_NODE_MODES, res.node_modes),
                      (rs.MODAL_FRF, res.frf), (rs.MODAL_FRF_HZ, res.frf_hz)):
        if value is not None:
            data.add(ds, value)
    if res.frf is not None:
        data.set_attrs(rs.MODAL_FRF.path, damping_ratio=res.damping_ratio)


def run_reduction(plan: Plan, ctx: RunContext, data: ResultData) -> None:
    """Reduced models of the reference configuration and their frequencies (``/reduction``)."""
    from .fe.modal import natural_frequencies

    if ctx.fe_reference is None:
        _store_reference_fe(plan, ctx, data)
    fe, n_modes = ctx.fe_reference, plan.options.modal.n_modes
    freqs = []
    for plugin in plan.reductions.plugins:
        red = plugin.reduce(fe.K, fe.M)
        k = min(n_modes, red.K.shape[0])
        f, _ = natural_frequencies(red.K, red.M, n_modes=k, method="dense")
        freqs.append(np.pad(f, (0, n_modes - f.size), constant_values=np.nan))
    method = plan.reductions.name
    data.add(rs.REDUCTION_N_RETAINED.at(method), np.array(plan.reductions.sizes))
    data.add(rs.REDUCTION_FREQUENCIES.at(method), np.array(freqs))


def _joint_motion_at(plan: Plan, ctx: RunContext,
                     t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """q, q̇, q̈ (len(t), n) at times ``t``: piecewise quintic Hermite interpolation of the
    kinematic solution (matches q, q̇, q̈ at every task sample)."""
    from scipy.interpolate import BPoly

    s, q, qd, qdd = plan.samples, ctx.ik.q, ctx.rates.qd, ctx.rates.qdd
    out = np.empty((3, len(t), plan.robot.n))
    for j in range(plan.robot.n):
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
    solver.refactorize(fact, a).solve(np.ones(3))


def transient_times(plan: Plan) -> np.ndarray:
    """The Newmark step times (s): ``transient.dt`` apart from the task's start."""
    opts = plan.options.transient
    t0, t1 = float(plan.samples.t[0]), float(plan.samples.t[-1])
    n_steps = opts.n_steps or int(np.floor((t1 - t0) / opts.dt + 1e-9))
    if t0 + n_steps * opts.dt > t1 + 1e-9:
        raise StageError(f"transient.n_steps={n_steps} with dt={opts.dt} s runs past the task's "
                         f"end ({t1 - t0:.4g} s); lower n_steps or dt.")
    return t0 + opts.dt * np.arange(n_steps + 1)


def run_transient(plan: Plan, ctx: RunContext, data: ResultData) -> None:
    """Newmark response of the flexible arm to gravity and inertia loads along the task."""
    from .fe.stages import transient_stage

    opts = plan.options.transient
    t = transient_times(plan)
    q, qd, qdd = _joint_motion_at(plan, ctx, t)
    _warm_up_linsolver(plan.linsolver)
    with progress_bar("transient: Newmark steps", ctx.progress) as cb:
        res = transient_stage(plan.robot, plan.structure, t, q, qd, qdd, plan.linsolver,
                              beta=opts.beta, gamma=opts.gamma, damping=opts.damping,
                              update_matrices=opts.update_matrices, gravity=opts.gravity,
                              inertia=opts.inertia, load_fit_degree=opts.load_fit_degree,
                              initial=opts.initial, progress=throttled(cb))
    ctx.transient = res
    bad = np.flatnonzero(~np.all(np.isfinite(res.tip_displacement), axis=1))
    if bad.size:
        ctx.failures["transient"] = int(bad.size)
        ctx.notes["transient"] = f"non-finite tip displacement from step {bad[0]} on"
    data.add(rs.TRANSIENT_T, res.t)
    data.add(rs.TRANSIENT_TIP, res.tip_displacement)
    data.add(rs.TRANSIENT_Q, q)
    data.set_attrs(rs.TRANSIENT, dt=opts.dt, n_steps=len(t) - 1, beta=opts.beta,
                   gamma=opts.gamma)


#: constrained dataset → field of the ConstrainedResult (same name)
CONSTRAINED_FIELDS = {ds: ds.name for ds in rs.DATASETS if ds.written_by == "constrained"}


def run_constrained(plan: Plan, ctx: RunContext, data: ResultData) -> None:
    """Newmark along the task with the added constraints as contacts (``/constrained``), the
    unconstrained response beside it; a step whose certificate fails makes the run partial."""
    from .fe.constrained import constrained_transient

    opts, copts = plan.options.transient, plan.options.constrained
    t = transient_times(plan)
    q, qd, qdd = _joint_motion_at(plan, ctx, t)
    _warm_up_linsolver(plan.linsolver)
    with progress_bar("constrained: Newmark steps", ctx.progress) as cb:
        res = constrained_transient(plan.robot, plan.structure, t, q, qd, qdd, plan.linsolver,
                                    list(copts.constraints), method=copts.method,
                                    lp_method=copts.lp_method, tol=copts.tol,
                                    progress=throttled(cb), beta=opts.beta, gamma=opts.gamma,
                                    damping=opts.damping, update_matrices=opts.update_matrices,
                                    gravity=opts.gravity, inertia=opts.inertia,
                                    load_fit_degree=opts.load_fit_degree, initial=opts.initial)
    _add_fields(data, res, CONSTRAINED_FIELDS)
    data.set_attrs(rs.CON_ACTIVE.path, labels=list(res.labels[:res.active.shape[1]]))
    data.set_attrs(rs.CON_REACTION.path, labels=list(res.labels))
    data.set_attrs(rs.CONSTRAINED, method=copts.method, lp_method=copts.lp_method)
    bad = sorted({k for k, s in enumerate(res.status) if s not in ("initial", "free", "optimal")}
                 | set(np.flatnonzero(~np.all(np.isfinite(res.tip_displacement), axis=1))))
    if bad:
        k = bad[0]
        cert = res.certificates[k - 1] if k else None
        ctx.failures["constrained"] = len(bad)
        ctx.notes["constrained"] = (f"{len(bad)} constrained steps without a passing "
                                    f"certificate (first: step {k}, {res.status[k]}"
                                    + (f": {cert.detail}" if cert is not None and cert.detail
                                       else "") + ")")


#: the reference FE model the modal stage writes, or the reduction stage when modal did not run
_FE_REFERENCE = tuple(ds.path for ds in rs.DATASETS if ds.group == rs.FE)


def _reduction_chosen(facts: StageFacts) -> bool:
    return facts.reduction != "none"


def _never(facts: StageFacts) -> bool:
    return False


#: every stage, in pipeline order (the one list the plan, runner, help and docs read)
STAGES: dict[str, Stage] = check_stage_list((
    Stage("task", run_task, "the task's samples (positions, times, velocities)",
          writes=rs.written_by("task", False), may_write=rs.written_by("task", True)),
    Stage("kinematics", run_kinematics, "position IK along the task, then joint rates of timed "
          "tasks", needs=("task",), plugins=("ik", "rates"), writes=rs.written_by("kinematics", False),
          may_write=rs.written_by("kinematics", True)),
    Stage("modal", run_modal, "natural frequencies, tool compliance and mode shapes at the "
          "task's configurations", needs=("kinematics",), requires=("structure",),
          options=(ModalOptions,), writes=rs.written_by("modal", False),
          may_write=rs.written_by("modal", True),
          blocked=_ik_failed),
    Stage("reduction", run_reduction, "frequencies of reduced FE models (reduction=NAME)",
          needs=("kinematics",), requires=("structure",), by_default=_reduction_chosen,
          options=(ModalOptions,), plugins=("reduction",),
          writes=rs.written_by("reduction"), may_write=_FE_REFERENCE,
          blocked=_ik_failed),
    Stage("transient", run_transient, "Newmark response to gravity and inertia loads along "
          "the task", needs=("kinematics",), requires=("structure", "timed_task"),
          options=(TransientOptions,), plugins=("linsolver",), writes=rs.written_by("transient"),
          blocked=_rates_failed),
    Stage("constrained", run_constrained, "the Newmark response with added linear constraints "
          "(contacts); only when asked for", needs=("kinematics",),
          requires=("structure", "timed_task"), by_default=_never,
          options=(TransientOptions, ConstrainedOptions), plugins=("linsolver",),
          writes=rs.written_by("constrained"), blocked=_rates_failed),
))
