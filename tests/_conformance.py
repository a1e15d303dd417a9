"""Shared helpers of the conformance suites: every plugin of a kind, built as a run builds it.

The plugin list is generated from the registry (``configs/<kind>/*.yaml`` plus the
``flexarm.plugins`` entry points), so a new config or entry point is tested without touching the
suite, and a config whose plugin cannot be built fails it.
"""

from __future__ import annotations

import importlib.metadata
from pathlib import Path
from typing import Any

import yaml

from flexarm.pipeline.registry import ENTRY_POINT_GROUP, available
from flexarm.pipeline.robot.build import robot_from_config

ROOT = Path(__file__).resolve().parents[1]


def plugin_nodes(kind: str) -> dict[str, dict[str, Any]]:
    """name → config node of every ``kind`` plugin the registry offers."""
    nodes: dict[str, dict[str, Any]] = {}
    for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
        group, _, name = ep.name.partition(".")
        if group == kind:
            node = {"_target_": ep.value.replace(":", ".")}
            node.update(getattr(ep.load(), "flexarm_defaults", None) or {})
            nodes[name] = node
    for name in available(kind):
        path = ROOT / "configs" / kind / f"{name}.yaml"
        if path.is_file():
            nodes[name] = yaml.safe_load(path.read_text())
    return nodes


def builtin_robot(name: str):
    """The RobotModel of ``configs/robot/<name>.yaml``."""
    path = ROOT / "configs" / "robot" / f"{name}.yaml"
    return robot_from_config(yaml.safe_load(path.read_text()))
