"""Shared helpers of the conformance suites: every plugin of a kind, built as a run builds it.

The plugin list is the registry's (:func:`pipeline.registry.plugins`: ``configs/<kind>/*.yaml``
plus the ``flexarm.plugins`` entry points), so a new config or entry point is tested without
touching the suite, and a config whose plugin cannot be built fails it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from flexarm.pipeline.registry import plugins
from flexarm.pipeline.robot.build import robot_from_config

ROOT = Path(__file__).resolve().parents[1]


def plugin_nodes(kind: str) -> dict[str, dict[str, Any]]:
    """name → config node of every ``kind`` plugin the registry offers."""
    return {name: dict(p.node) for name, p in plugins(kind).items()}


def with_variants(kind: str, variants: dict[str, list[dict[str, Any]]]) -> dict[str, dict]:
    """name → node of every plugin of ``kind``, plus ``name:k=v`` variants: option overrides
    of the plugins present in ``variants`` (a plugin not listed there runs its own config)."""
    nodes = plugin_nodes(kind)
    out = dict(nodes)
    for name, overrides in variants.items():
        for extra in overrides if name in nodes else ():
            label = ",".join(f"{k}={v}" for k, v in extra.items())
            out[f"{name}:{label}"] = {**nodes[name], **extra}
    return dict(sorted(out.items()))


def builtin_robot(name: str):
    """The RobotModel of ``configs/robot/<name>.yaml``."""
    path = ROOT / "configs" / "robot" / f"{name}.yaml"
    return robot_from_config(yaml.safe_load(path.read_text()))
