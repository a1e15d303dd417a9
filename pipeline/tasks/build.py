"""Build :class:`TaskSamples` from a task config (the ``task`` group, docs/method.md §3).

``task_from_config(cfg, workpieces)`` picks the builder by ``cfg["name"]``. Config units are m,
s and degrees; the samples are SI. Workpiece placements (plate, stepped shaft) come from
``cfg["placement"]`` when it is a mapping (the task YAML interpolates
``${robot.workpieces.<name>}``), else from ``workpieces`` (the robot config's ``workpieces``
mapping). Reachability is not checked here (IK does that).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from ..errors import ConfigError
from ..schema import config_file, parse
from .config_values import Timed, plain
from .general import GridTask, PoseTask, WaypointsTask, grid_task, pose_task, waypoints_task
from .plate import PlateTask, plate_task
from .samples import TaskSamples
from .stepped_shaft import SteppedShaftTask, stepped_shaft_task

TaskBuilder = Callable[[Any, Mapping[str, Any] | None], TaskSamples]

#: task name → (its schema, the builder of its samples from a parsed spec)
TASK_BUILDERS: dict[str, tuple[type, TaskBuilder]] = {
    "plate": (PlateTask, plate_task),
    "stepped_shaft": (SteppedShaftTask, stepped_shaft_task),
    "pose": (PoseTask, pose_task),
    "grid": (GridTask, grid_task),
    "waypoints": (WaypointsTask, waypoints_task),
}

#: The task names (the options of the ``task`` config group).
TASK_NAMES: tuple[str, ...] = tuple(TASK_BUILDERS)

#: The timed tasks (samples with times, so joint rates and the Newmark stages): those whose
#: schema derives from :class:`~.config_values.Timed`. Which stages a task supports is the
#: stages' own declaration (``Stage.requires``, pipeline/stages.py), read with these facts.
TIMED_TASKS: tuple[str, ...] = tuple(name for name, (schema, _) in TASK_BUILDERS.items()
                                     if issubclass(schema, Timed))


def _task_name(cfg: Mapping[str, Any]) -> str:
    name = cfg.get("name")
    if not isinstance(name, str) or name not in TASK_BUILDERS:
        raise ConfigError(
            f"task.name: unknown task {name!r}; the known tasks are {', '.join(TASK_NAMES)} "
            f"(select one with task=<name>)."
        )
    return str(name)


def task_from_config(cfg: Mapping[str, Any], workpieces: Mapping[str, Any] | None = None,
                     file: str | None = None) -> TaskSamples:
    """The samples of the task ``cfg`` (a mapping or OmegaConf node with ``name`` and the task's
    keys, see configs/task/*.yaml).

    Args:
        cfg: the ``task`` config node.
        workpieces: the robot config's ``workpieces`` mapping (used when ``cfg`` has no
            resolved ``placement``), or None.
        file: the file ``cfg`` came from (e.g. ``task/plate.yaml``), named in error messages.

    Raises:
        ConfigError: unknown task name, unknown key (with the closest accepted one),
            missing/NaN/inf/wrongly shaped value, non-orthonormal rotation, dt ≤ 0 or
            dt > duration, duration ≤ 0, empty grid axis (the schemas: :class:`PlateTask`, …).
    """
    with config_file(file, "task"):
        cfg = plain(cfg)
        if not isinstance(cfg, Mapping):
            raise ConfigError(f"task: expected a mapping with a name, got {cfg!r}; use "
                              "task=<name>.")
        schema, build = TASK_BUILDERS[_task_name(cfg)]
        return build(parse(schema, cfg, "task"), plain(workpieces))
