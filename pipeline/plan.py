"""Check a run before it starts: build the robot, the task, the plugins and the stage list.

Everything a user can get wrong in the config is detected here, before any stage runs, so a
rejected run leaves no result file at all (ARCHITECTURE.md, "Result store").
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from .errors import ConfigError
from .protocols import LinearSolver, Reduction
from .registry import available, instantiate_plugin
from .robot.build import robot_from_config
from .robot.model import RobotModel
from .validate import as_positive
from .tasks.samples import TaskSamples

STAGE_ORDER = ("task", "kinematics", "modal", "reduction", "transient", "constrained")
NOT_YET_AVAILABLE = {"constrained": "the LP/Karmarkar issue (SPEC §7)"}


@dataclass
class Plan:
    """A checked run: the models, plugins and the ordered stage list."""

    robot: RobotModel
    samples: TaskSamples
    stages: tuple[str, ...]
    ik: Any = None
    ik_options: Any = None
    rates: Any = None
    rate_options: Any = None
    linsolver: Any = None
    reduction: list[tuple[int, Any]] | None = None
    reduction_name: str = "none"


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


def _choice(cfg: Mapping[str, Any], group: str) -> str:
    return str(cfg.get("_choices", {}).get(group) or cfg.get(group, {}).get("name") or "")


def resolve_stages(cfg: Mapping[str, Any], samples: TaskSamples) -> tuple[str, ...]:
    """The stages to run, in pipeline order: ``cfg.stages`` checked against what the task and
    structure allow, plus the upstream stages they read from (``stages=[modal]`` also runs
    ``task`` and ``kinematics``); every supported stage when ``stages`` is null."""
    has_structure = bool(cfg.get("structure"))
    reduction_name = _choice(cfg, "reduction") or "none"
    supported = {"task": True, "kinematics": True, "modal": has_structure,
                 "reduction": has_structure, "transient": has_structure and samples.timed,
                 "constrained": False}
    why_not = {"modal": "the robot has no structure config (add structure=NAME; available: "
                        f"{', '.join(available('structure'))})",
               "reduction": "the robot has no structure config",
               "transient": "it needs a structure config and a timed task (plate, stepped_shaft, "
                            "waypoints)" if not has_structure or not samples.timed else ""}
    requested = cfg.get("stages")
    if requested is None:
        default = [s for s in STAGE_ORDER if supported[s] and s not in NOT_YET_AVAILABLE]
        if reduction_name == "none":
            default.remove("reduction") if "reduction" in default else None
        return tuple(default)
    if isinstance(requested, str):
        requested = [requested]
    unknown = [s for s in requested if s not in STAGE_ORDER]
    if unknown:
        raise ConfigError(f"stages: unknown stage(s) {unknown}; the stages are "
                          f"{list(STAGE_ORDER)} (in this order).")
    for s in requested:
        if s in NOT_YET_AVAILABLE:
            raise ConfigError(f"stages: the {s!r} stage is not available in this version (it "
                              f"arrives with {NOT_YET_AVAILABLE[s]}); remove it from stages.")
        if not supported[s]:
            raise ConfigError(f"stages: {s!r} cannot run for task={samples.name}: {why_not[s]}.")
    needs = {"kinematics": {"task"}, "modal": {"task", "kinematics"},
             "reduction": {"task", "kinematics"}, "transient": {"task", "kinematics"}}
    wanted = set(requested)
    for s in requested:
        wanted |= needs.get(s, set())  # upstream stages a requested stage reads from
    ordered = [s for s in STAGE_ORDER if s in wanted]
    return tuple(ordered)


def _reduction_plugins(cfg: Mapping[str, Any]) -> list[tuple[int, Any]]:
    """One reduction plugin per requested size (``reduction.n_retained`` may be a list)."""
    sizes = cfg.get("n_retained")
    sizes = sizes if isinstance(sizes, (list, tuple)) else [sizes]
    plugins = []
    for n in sizes:
        if n is not None and (not isinstance(n, int) or n < 1):
            raise ConfigError(f"reduction.n_retained: expected positive integers, got {n!r}.")
        node = dict(cfg) if n is None else {**cfg, "n_retained": n}
        plugins.append((n or 0, instantiate_plugin("reduction", node, Reduction)))
    return plugins


def _check_structure_choice(cfg: Mapping[str, Any]) -> None:
    """``structure=NAME`` given explicitly but no such config: say so (the default
    ``structure: ${robot}`` is optional, so a typo would otherwise silently drop the FE stages)."""
    choices = cfg.get("_choices", {})
    chosen = choices.get("structure")
    if chosen and not cfg.get("structure") and chosen != choices.get("robot"):
        raise ConfigError(f"structure={chosen}: no such structure config; available: "
                          f"{', '.join(available('structure'))}.")


def _check_stage_options(cfg: Mapping[str, Any]) -> None:
    """The ``modal`` and ``transient`` option blocks of the primary config."""
    modal, tr = cfg.get("modal") or {}, cfg.get("transient") or {}
    n_modes = modal.get("n_modes", 6)
    if not isinstance(n_modes, int) or isinstance(n_modes, bool) or n_modes < 1:
        raise ConfigError(f"modal.n_modes: expected a positive integer, got {n_modes!r}.")
    limit = modal.get("max_configs")
    if limit is not None and (not isinstance(limit, int) or limit < 1):
        raise ConfigError(f"modal.max_configs: expected null or a positive integer, got {limit!r}.")
    as_positive(tr.get("dt", 0.01495), "transient.dt")
    steps = tr.get("n_steps")
    if steps is not None and (not isinstance(steps, int) or isinstance(steps, bool) or steps < 1):
        raise ConfigError(f"transient.n_steps: expected null or a positive integer, got {steps!r}.")
    beta, gamma = tr.get("beta", 0.25), tr.get("gamma", 0.5)
    if not (isinstance(beta, (int, float)) and isinstance(gamma, (int, float))
            and beta > 0 and gamma >= 0.5):
        raise ConfigError(f"transient.beta={beta!r}, gamma={gamma!r}: Newmark needs beta > 0 and "
                          "gamma >= 0.5 (0.25, 0.5 = average acceleration, unconditionally stable).")
    if tr.get("initial", "rest") not in ("rest", "static"):
        raise ConfigError(f"transient.initial: {tr.get('initial')!r} is not 'rest' or 'static'.")


def make_plan(cfg: Mapping[str, Any]) -> Plan:
    """Check ``cfg`` (a resolved plain dict) and build everything a run needs.

    Raises:
        ConfigError: any bad input, with a message naming the key and the fix.
    """
    bad = _find_non_finite({k: v for k, v in cfg.items() if k != "hydra"})
    if bad:
        raise ConfigError(f"{bad}: NaN or infinite value; every number in the config must be "
                          "finite.")
    from .tasks.build import task_from_config

    _check_structure_choice(cfg)
    _check_stage_options(cfg)
    robot = robot_from_config(cfg["robot"])
    samples = task_from_config(cfg["task"], cfg["robot"].get("workpieces"))
    stages = resolve_stages(cfg, samples)
    plan = Plan(robot=robot, samples=samples, stages=stages)
    if "kinematics" in stages:
        from .ik.config import build_ik

        plan.ik, plan.ik_options = build_ik(cfg["ik"], robot, robot_seed=cfg["robot"].get("seed"))
        if samples.timed:
            from .rates.config import build_rates

            plan.rates, plan.rate_options = build_rates(cfg["rates"], robot)
    if "transient" in stages:
        plan.linsolver = instantiate_plugin("linsolver", cfg["linsolver"], LinearSolver)
    if "reduction" in stages:
        plan.reduction_name = _choice(cfg, "reduction") or "none"
        plan.reduction = _reduction_plugins(cfg["reduction"])
    return plan
