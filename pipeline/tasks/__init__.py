"""Cartesian tasks (docs/method.md §3): timing laws, straight/SO(3) paths and the built-in tasks.

Entry point: :func:`pipeline.tasks.build.task_from_config` → :class:`TaskSamples`.
Modules: ``timing`` (rest-to-rest laws), ``path`` (segments + slerp), ``plate``,
``stepped_shaft``, ``general`` (pose, grid, waypoints), ``config_values`` (checked config
reading), ``build`` (names, stages, dispatch), ``samples`` (the data type).
"""
