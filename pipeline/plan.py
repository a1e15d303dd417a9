"""Plan a run before it starts: build and check everything its stages need, or refuse.

:func:`make_plan` turns the resolved config into a :class:`Plan` — the robot, the task samples,
every plugin, the FE structure, the typed stage options and the ordered stage list. Everything a
user can get wrong is detected here, before any stage runs, and raised as a
:class:`~pipeline.errors.ConfigError` (the CLI exits with code 2 and writes nothing).
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from .budget import check_budget, precheck
from .errors import ConfigError, ModelError
from .fe.stages import check_damping
from .fe.structure import Structure
from .ik.data import IKData, ik_data
from .ik.tracking import TrackingOptions
from .options import ConstrainedOptions, GROUP_KEYS, RunOptions, TransientOptions
from .protocols import LinearSolver, PositionIK, RateSolver, Reduction
from .rates.problem import RateOptions
from .registry import available, instantiate_plugin
from .robot.build import robot_from_config
from .robot.model import RobotModel
from .schema import at_least, check_keys, expects, parse
from .stage import StageFacts, resolve_stages, uses
from .stages import STAGES
from .tasks.samples import TaskSamples

#: root keys besides the groups and the RunOptions fields (Hydra's and the CLI's own)
META_KEYS = ("hydra", "experiment")


@dataclass(frozen=True)
class Reductions:
    """The reduction plugins of a run: ``name`` (the group choice) and one plugin per size."""

    name: str
    sizes: tuple[int, ...]
    plugins: tuple[Reduction, ...]


@dataclass(frozen=True)
class Plan:
    """A checked run: models, plugins, options and the ordered stage list (nothing untyped).

    Attributes:
        robot, samples: the robot model and the task samples.
        stages: stage names in pipeline order.
        options: the run's own options (stage options, budgets).
        choices: the group choices (``robot: t3r3``, …) for provenance.
        ik, tracking, ik_data: position-IK plugin, tracking options and the robot's compiled IK
            state (``kinematics``), else None.
        rates, rate_options: rate solver and problem options (timed tasks), else None.
        structure: the FE structure (any FE stage), else None.
        linsolver: linear solver (``transient``), else None.
        reductions: reduction plugins (``reduction``), else None.
    """

    robot: RobotModel
    samples: TaskSamples
    stages: tuple[str, ...]
    options: RunOptions
    choices: dict[str, str] = field(default_factory=dict)
    ik: PositionIK | None = None
    tracking: TrackingOptions | None = None
    ik_data: IKData | None = None
    rates: RateSolver | None = None
    rate_options: RateOptions | None = None
    structure: Structure | None = None
    linsolver: LinearSolver | None = None
    reductions: Reductions | None = None


def _find_non_finite(node: Any, path: str = "") -> str | None:
    """Dotted key of the first NaN/inf number in a config tree, or None."""
    if isinstance(node, Mapping):
        for k, v in node.items():
            hit = _find_non_finite(v, f"{path}.{k}" if path else str(k))
            if hit:
                return hit
    elif isinstance(node, (list, tuple)):
        for i, v in enumerate(node):
            hit = _find_non_finite(v, f"{path}[{i}]")
            if hit:
                return hit
    elif isinstance(node, float) and not math.isfinite(node):
        return path
    return None


def run_options(cfg: Mapping[str, Any]) -> RunOptions:
    """The checked :class:`RunOptions` of the primary config; unknown root keys refused."""
    own = {k: v for k, v in cfg.items()
           if not str(k).startswith("_") and k not in GROUP_KEYS and k not in META_KEYS}
    if isinstance(own.get("stages"), str):
        own["stages"] = [own["stages"]]
    check_keys(own, [*RunOptions.__dataclass_fields__, *GROUP_KEYS, *META_KEYS], "")
    return parse(RunOptions, own, "")


def _free_dofs(structure: Structure) -> int:
    """Free coordinates of the FE model of ``structure`` (after supports and couplings)."""
    from .fe.assembly import fe_model

    return fe_model(structure).n_dof


def _check_model_sizes(options: RunOptions, stages: tuple[str, ...], structure: Structure,
                       reductions: Reductions | None) -> None:
    """Sizes bounded by the FE model's free DOF: Rayleigh damping modes, reduction sizes."""
    n_dof = _free_dofs(structure)
    if uses(STAGES, stages, option=TransientOptions):
        form, modes, _ = check_damping(options.transient.damping)
        if form == "modes" and max(modes) > n_dof:
            raise ConfigError(f"transient.damping: modes {list(modes)} for the Rayleigh damping, "
                              f"but structure {structure.name!r} has {n_dof} free DOF (modes "
                              f"1…{n_dof}); pick two modes in that range, e.g. [1, 2].")
    for size in reductions.sizes if reductions is not None else ():
        if size > n_dof:
            raise ConfigError(f"reduction.n_retained={size}: structure {structure.name!r} has "
                              f"{n_dof} free DOF; give 1…{n_dof} reduced coordinates.")


#: largest model whose mass matrix the plan factorises (larger ones: the zero-diagonal test)
MASS_CHECK_MAX_DOFS = 5000


def _check_transient_mass(structure: Structure, linsolver: LinearSolver,
                          q: Any) -> None:
    """Newmark's first step solves M a₀ = F − K u₀: refuse a mass matrix with massless
    coordinates (a zero diagonal entry: M is PSD, so singular), and, for models up to
    :data:`MASS_CHECK_MAX_DOFS`, one the run's linear solver cannot factorise — at the IK seed
    (e.g. joint springs between massless nodes); the transient would fail at its first step."""
    import numpy as np

    from .errors import SolverError
    from .fe.assembly import fe_model

    M = fe_model(structure).assemble(q).M
    diag = np.asarray(M.diagonal())
    massless = int(np.count_nonzero(diag <= 1e-12 * max(float(np.abs(diag).max()), 1e-300)))
    try:
        if massless:
            raise SolverError(f"{massless} zero diagonal entries")
        if diag.size <= MASS_CHECK_MAX_DOFS:
            linsolver.factorize(M)
    except SolverError as exc:
        raise ConfigError(
            f"transient: the mass matrix of structure {structure.name!r} is singular "
            f"({massless} of its {diag.size} coordinates carry no mass, e.g. the springs of "
            "compliant joints between massless nodes), so Newmark cannot start: its initial "
            f"acceleration solves M a0 = F - K u0 ({' '.join(str(exc).split())[:160]}). Give "
            "those parts mass or rotary inertia (structure.masses[].inertia, "
            "structure.payload), make those joints rigid (null entries in "
            "structure.joint_stiffness), or leave the transient out (stages=[task, "
            "kinematics, modal]: the modal stage leaves massless motions out).") from None


@dataclass(frozen=True)
class ReductionSizes:
    """The ``reduction.n_retained`` of a run: one size, a list of sizes (one reduction plugin
    each) or null (the plugin's own default); the other keys are the plugin's arguments."""

    n_retained: int | tuple[int, ...] | None = field(default=None, metadata={
        **at_least(1), **expects(lambda _: "a positive integer, a list of them or null")})


def _reductions(cfg: Mapping[str, Any], name: str) -> Reductions:
    """One reduction plugin per requested size (``reduction.n_retained`` may be a list)."""
    sizes = parse(ReductionSizes, {"n_retained": cfg.get("n_retained")}, "reduction").n_retained
    plugins = tuple(instantiate_plugin("reduction", dict(cfg) if n is None else
                                       {**cfg, "n_retained": n})
                    for n in (sizes if isinstance(sizes, tuple) else (sizes,)))
    counts = sizes if isinstance(sizes, tuple) else (sizes or 0,)
    return Reductions(name, counts, plugins)


def _structure(cfg: Mapping[str, Any], robot: RobotModel, max_dofs: int) -> Structure | None:
    """The FE structure of ``cfg["structure"]`` (None when the config has none); an explicit
    ``structure=NAME`` without such a config is refused (the default ``structure: ${robot}`` is
    optional, so a typo would otherwise silently drop the FE stages); a mesh above
    ``max_dofs`` DOF is refused before it is built."""
    from .fe.build import structure_from_config

    choices = cfg.get("_choices", {})
    chosen = choices.get("structure")
    node = cfg.get("structure")
    if chosen and not node and chosen != choices.get("robot"):
        raise ConfigError(f"structure={chosen}: no such structure config; available: "
                          f"{', '.join(available('structure'))}.")
    if not node:
        return None
    try:
        return structure_from_config(node, robot, max_dofs,
                                     file=f"structure/{chosen}.yaml" if chosen else None)
    except ModelError as exc:
        raise ConfigError(f"structure: {exc}") from None


def _check_reach(robot: RobotModel, samples: TaskSamples) -> None:
    """Refuse task positions no configuration can reach (outside the reach sphere)."""
    from .robot.reach import beyond_reach, reach_sphere

    far = beyond_reach(robot, samples.position)
    if far.size:
        centre, radius = reach_sphere(robot)
        first = ", ".join(f"sample {k} at {samples.position[k].round(4).tolist()} m"
                          for k in far[:3])
        raise ConfigError(
            f"task: {far.size} of {len(samples)} target positions are out of the reach of robot "
            f"{robot.name} (farther than {radius:.4g} m from its first joint at "
            f"{centre.round(4).tolist()} m): {first}{' …' if far.size > 3 else ''}. Move the "
            "task (task.position, robot.workpieces.* placement) inside the workspace.")


def _check_transient_span(options: RunOptions, samples: TaskSamples) -> None:
    """``transient.n_steps`` × ``transient.dt`` must fit in the task's duration, at least one
    step must fit, and ``load_fit_degree`` must be below the number of fitted load samples."""
    from .fe.stages import transient_stage

    opts = options.transient
    span = float(samples.t[-1] - samples.t[0])
    if opts.dt > span + 1e-9:
        raise ConfigError(f"transient.dt={opts.dt} s is longer than the task ({span:.4g} s): no "
                          f"Newmark step fits; give 0 < transient.dt <= {span:.4g} (the study: "
                          "0.01495).")
    if opts.n_steps is not None and opts.n_steps * opts.dt > span + 1e-9:
        raise ConfigError(f"transient.n_steps={opts.n_steps} with transient.dt={opts.dt} s runs "
                          f"past the task's end ({span:.4g} s); lower n_steps or dt (null = as "
                          "many steps as fit).")
    if opts.load_fit_degree is not None:
        steps = opts.n_steps or math.floor(span / opts.dt + 1e-9)
        fitted = inspect.signature(transient_stage).parameters["n_fit_samples"].default
        samples_fit = min(int(fitted), steps + 1)
        if opts.load_fit_degree >= samples_fit:
            raise ConfigError(f"transient.load_fit_degree={opts.load_fit_degree}: the loads are "
                              f"fitted through {samples_fit} samples of the {steps + 1} time "
                              f"points, so the degree must be in 0…{samples_fit - 1} (null = "
                              "exact loads).")


def _check_structure(structure: Structure, options: RunOptions,
                     tracking: TrackingOptions | None, robot: RobotModel) -> Any:
    """Supported, connected, no coincident unmerged nodes, no mechanism — at the first
    sample's start configuration (the IK seed), which it returns (None for frames)."""
    import numpy as np

    from .fe.check import check_structure

    q = None
    if structure.robot is not None:
        q = tracking.seed if tracking is not None and tracking.seed is not None else \
            np.where(np.isfinite(robot.lower) & np.isfinite(robot.upper),
                     0.5 * (robot.lower + robot.upper), 0.0)
    check_structure(structure, q=q, free=options.modal.free)
    return q


def _check_constraints(options: RunOptions, structure: Structure) -> None:
    """The ``constrained`` stage needs constraint entries that fit the FE model."""
    from .fe.assembly import fe_model
    from .fe.constrained import build_constraints

    entries = options.constrained.constraints
    if not entries:
        raise ConfigError("constrained.constraints: the constrained stage needs at least one "
                          "constraint, e.g. constrained.constraints=[{target: tip, axis: z, "
                          "lower: -0.001}].")
    model = fe_model(structure)
    build_constraints(list(entries), model.n_dof, model.tip_dofs)


def make_plan(cfg: Mapping[str, Any]) -> Plan:
    """Check ``cfg`` (a resolved plain dict) and build everything a run needs.

    Raises:
        ConfigError: any bad input, with a message naming the key and the fix (a model that
            cannot be built, e.g. a URDF with mimic joints in the chain, included).
    """
    try:
        return _make_plan(cfg)
    except ModelError as exc:
        raise ConfigError(str(exc)) from None


def _check_groups(cfg: Mapping[str, Any]) -> None:
    """Every config group is a mapping (``structure`` may be null: no FE model)."""
    for group in GROUP_KEYS:
        node = cfg.get(group)
        if not isinstance(node, Mapping) and not (group == "structure" and node is None):
            raise ConfigError(f"{group}: expected a config mapping (choose one with {group}=NAME; "
                              f"available: {', '.join(available(group))}), got {node!r}.")


def _make_plan(cfg: Mapping[str, Any]) -> Plan:
    _check_groups(cfg)
    bad = _find_non_finite({k: v for k, v in cfg.items() if k != "hydra"})
    if bad:
        raise ConfigError(f"{bad}: NaN or infinite value; every number in the config must be "
                          "finite.")
    from .tasks.build import task_from_config

    options = run_options(cfg)
    precheck(cfg, options.limits)
    choices = {str(k): str(v) for k, v in cfg.get("_choices", {}).items()}
    files = {g: f"{g}/{choices[g]}.yaml" for g in ("robot", "task") if g in choices}
    robot = robot_from_config(cfg["robot"], file=files.get("robot"))
    samples = task_from_config(cfg["task"], cfg["robot"].get("workpieces"), file=files.get("task"))
    _check_reach(robot, samples)
    structure = _structure(cfg, robot, options.limits.max_free_dofs)
    reduction_name = choices.get("reduction") or "none"
    facts = StageFacts(samples.name, samples.timed, structure is not None, reduction_name)
    stages = resolve_stages(STAGES, options.stages, facts)
    if uses(STAGES, stages, option=TransientOptions):
        _check_transient_span(options, samples)
        check_damping(options.transient.damping)
    if uses(STAGES, stages, option=ConstrainedOptions):
        _check_constraints(options, structure)
    parts: dict[str, Any] = {}
    if uses(STAGES, stages, plugin="ik"):
        from .ik.config import build_ik

        parts["ik"], parts["tracking"] = build_ik(cfg["ik"], robot,
                                                  robot_seed=cfg["robot"].get("seed"))
        parts["ik_data"] = ik_data(robot)
        if samples.timed:
            from .rates.config import build_rates

            parts["rates"], parts["rate_options"] = build_rates(cfg["rates"], robot)
    if not uses(STAGES, stages, requirement="structure"):
        structure = None
    if uses(STAGES, stages, plugin="linsolver"):
        parts["linsolver"] = instantiate_plugin("linsolver", cfg["linsolver"])
    if uses(STAGES, stages, plugin="reduction"):
        parts["reductions"] = _reductions(cfg["reduction"], reduction_name)
    plan = Plan(robot=robot, samples=samples, stages=stages, options=options, choices=choices,
                structure=structure, **parts)
    check_budget(plan)  # sizes first: the checks below assemble the model
    if structure is not None:
        q = _check_structure(structure, options, parts.get("tracking"), robot)
        _check_model_sizes(options, stages, structure, parts.get("reductions"))
        if "linsolver" in parts:
            _check_transient_mass(structure, parts["linsolver"], q)
    return plan
