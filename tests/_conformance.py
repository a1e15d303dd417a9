"""Shared helpers of the conformance suites: every plugin of a kind, built as a run builds it.

The plugin list is the registry's (:func:`pipeline.registry.plugin_nodes`:
``configs/<kind>/*.yaml`` plus the ``flexarm.plugins`` entry points), so a new config or entry
point is tested without touching the suite, and a config whose plugin cannot be built fails it.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from flexarm.pipeline.registry import plugin_nodes
from flexarm.pipeline.robot.build import robot_from_config

ROOT = Path(__file__).resolve().parents[1]
__all__ = ["ROOT", "builtin_robot", "plugin_nodes"]


def builtin_robot(name: str):
    """The RobotModel of ``configs/robot/<name>.yaml``."""
    path = ROOT / "configs" / "robot" / f"{name}.yaml"
    return robot_from_config(yaml.safe_load(path.read_text()))
