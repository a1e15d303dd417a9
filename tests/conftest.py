"""Shared fixtures: built-in robots from their configs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from flexarm.pipeline.robot.build import robot_from_config

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ROOT / "configs"
BUILTIN_ROBOTS = ("t3r3", "puma560", "stanford", "cesar7", "stanford7")


def robot_config(name: str) -> dict:
    """The plain dict of ``configs/robot/<name>.yaml``."""
    return yaml.safe_load((CONFIGS / "robot" / f"{name}.yaml").read_text())


@pytest.fixture(scope="session")
def robots():
    """name → RobotModel of every built-in DH robot."""
    return {n: robot_from_config(robot_config(n)) for n in BUILTIN_ROBOTS}


def random_q(robot, rng: np.random.Generator) -> np.ndarray:
    """A random configuration inside the limits (±π where a limit is infinite)."""
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    return rng.uniform(lo, hi)
