"""Cartesian tasks (docs/method.md §3): timing laws, straight/SO(3) paths and the built-in tasks.

Entry point: :func:`pipeline.tasks.build.task_from_config` → :class:`TaskSamples`.
Modules: ``timing`` (rest-to-rest laws), ``path`` (segments + slerp), ``plate``,
``stepped_shaft``, ``general`` (pose, grid, waypoints; each with its schema dataclass beside its
builder), ``config_values`` (the shared field types and the keys of timed tasks), ``build``
(names, stages, dispatch: parse by the task's schema, then build), ``samples`` (the data type).
"""
