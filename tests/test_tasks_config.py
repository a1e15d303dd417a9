"""Task configs: the built-in YAML files, task names/stages, and every bad-input case."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.stage import StageFacts, resolve_stages
from flexarm.pipeline.stages import STAGES
from flexarm.pipeline.tasks.build import TASK_NAMES, TIMED_TASKS, task_from_config

CONFIGS = Path(__file__).resolve().parents[1] / "configs"
ROBOTS = sorted(p.stem for p in (CONFIGS / "robot").glob("*.yaml"))
PLATE = {"center": [1.5, 0.0, 0.5], "normal": [1, 0, 0], "first_side": [0, 0, 1]}
NAN, INF = float("nan"), float("inf")


def task_yaml(name: str) -> dict:
    return yaml.safe_load((CONFIGS / "task" / f"{name}.yaml").read_text())


def test_names_and_stages():
    """The timed tasks (read from their schemas) are the ones whose samples have times, and the
    stages' own declarations give each task its stages (no per-task stage table)."""
    assert set(TASK_NAMES) == {"plate", "stepped_shaft", "pose", "grid", "waypoints"}
    assert set(TIMED_TASKS) == {"plate", "stepped_shaft", "waypoints"}
    workpieces = yaml.safe_load((CONFIGS / "robot" / "t3r3.yaml").read_text())["workpieces"]
    for name in TASK_NAMES:
        assert task_from_config(task_yaml(name), workpieces).timed == (name in TIMED_TASKS)
    supported = {name: resolve_stages(STAGES, None, StageFacts(name, name in TIMED_TASKS, True))
                 for name in TASK_NAMES}
    assert supported["plate"] == ("task", "kinematics", "modal", "transient")
    assert supported["pose"] == supported["grid"] == ("task", "kinematics", "modal")
    with pytest.raises(ConfigError, match="timed task .task=plate, stepped_shaft or waypoints"):
        resolve_stages(STAGES, ("transient",), StageFacts("pose", False, True))


@pytest.mark.parametrize("name", ["plate", "stepped_shaft", "pose", "grid", "waypoints"])
def test_builtin_yaml_builds(name):
    cfg = task_yaml(name)
    assert cfg["name"] == name
    ts = task_from_config(cfg, yaml.safe_load((CONFIGS / "robot" / "t3r3.yaml").read_text())
                          ["workpieces"])
    assert ts.name == name and len(ts) == len(ts.labels) == len(ts.position)
    assert ts.position.shape == (len(ts), 3) and np.all(np.isfinite(ts.position))
    if name == "plate":
        assert len(ts) == 41 and ts.t[-1] == pytest.approx(4 * 0.354)


@pytest.mark.parametrize("robot", ROBOTS)
def test_every_robot_has_valid_workpieces(robot):
    workpieces = yaml.safe_load((CONFIGS / "robot" / f"{robot}.yaml").read_text())["workpieces"]
    for name in ("plate", "stepped_shaft"):
        ts = task_from_config(task_yaml(name), workpieces)
        assert len(ts) > 1


def one_paragraph(exc: pytest.ExceptionInfo) -> str:
    msg = str(exc.value)
    assert "\n" not in msg and len(msg) > 20
    return msg


def test_unknown_task_lists_the_known_ones():
    with pytest.raises(ConfigError) as exc:
        task_from_config({"name": "welding"})
    msg = one_paragraph(exc)
    assert "welding" in msg and all(n in msg for n in TASK_NAMES)
    with pytest.raises(ConfigError, match="known tasks"):
        task_from_config({"position": [1, 2, 3]})
    with pytest.raises(ConfigError, match="mapping"):
        task_from_config("plate")


BAD = [
    # (config, key that the message must name)
    ({"name": "pose", "position": [NAN, 0, 0]}, "task.position"),
    ({"name": "pose", "position": [1, INF, 0]}, "task.position"),
    ({"name": "pose", "position": [1, 2]}, "task.position"),
    ({"name": "pose", "position": "here"}, "task.position"),
    ({"name": "pose"}, "task.position"),
    ({"name": "pose", "position": [1, 2, 3], "rotation": [[1, 0], [0, 1]]}, "task.rotation"),
    ({"name": "pose", "position": [1, 2, 3], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, NAN]]},
     "task.rotation"),
    ({"name": "pose", "position": [1, 2, 3], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]},
     "task.rotation"),      # det -1
    ({"name": "pose", "position": [1, 2, 3], "rotation": [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]},
     "task.rotation"),      # not orthonormal
    ({"name": "pose", "position": [1, 2, 3], "rotation": [[0.7071, -0.7071, 0],
                                                          [0.7071, 0.7071, 0], [0, 0, 1]]},
     "task.rotation"),      # rounded to 4 digits: outside 1e-6
    ({"name": "pose", "position": [1, 2, 3], "orientation": [0, 0, 0]}, "task.orientation"),
    ({"name": "grid", "x": [], "y": [0], "z": [0]}, "task.x"),
    ({"name": "grid", "x": [1], "y": [], "z": [0]}, "task.y"),
    ({"name": "grid", "x": [1], "y": [0], "z": [[0, 1], [2, 3]]}, "task.z"),
    ({"name": "grid", "x": [1], "y": [0]}, "task.z"),
    ({"name": "grid", "x": [1, NAN], "y": [0], "z": [0]}, "task.x"),
    ({"name": "waypoints", "points": [[0, 0, 0]], "duration": 1, "dt": 0.1}, "task.points"),
    ({"name": "waypoints", "points": [[0, 0], [1, 1]], "duration": 1, "dt": 0.1}, "task.points"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, INF]], "duration": 1, "dt": 0.1},
     "task.points"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": 0, "dt": 0.1},
     "task.duration"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": -1, "dt": 0.1},
     "task.duration"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": NAN, "dt": 0.1},
     "task.duration"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "dt": 0.1}, "task.duration"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": 1, "dt": 0},
     "task.dt"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": 1, "dt": -0.1},
     "task.dt"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": 1, "dt": 1.5},
     "task.dt"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": 1, "dt": INF},
     "task.dt"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1], [2, 2, 2]], "durations": [1, 0.05],
      "dt": 0.1}, "task.dt"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1], [2, 2, 2]], "durations": [1],
      "dt": 0.1}, "task.durations"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1], [2, 2, 2]], "durations": [1, -1],
      "dt": 0.1}, "task.durations"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": 1, "dt": 0.1,
      "timing": "linear"}, "task.timing"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": 1, "dt": 0.1,
      "timing": "trapezoidal", "accel_fraction": 0.7}, "task.accel_fraction"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": 1, "dt": 0.1,
      "rotations": [np.eye(3).tolist()]}, "task.rotations"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": 1, "dt": 0.1,
      "rotations": [np.eye(3).tolist(), [[2, 0, 0], [0, 1, 0], [0, 0, 1]]]}, "task.rotations[1]"),
    ({"name": "waypoints", "points": [[0, 0, 0], [1, 1, 1]], "duration": 1, "dt": 0.1,
      "rotations": [np.eye(3).tolist()] * 2, "rotation": np.eye(3).tolist()}, "task.rotation"),
    ({"name": "plate", "placement": PLATE, "duration": 0.354, "dt": 0.5}, "task.dt"),
    ({"name": "plate", "placement": PLATE, "duration": 0.0, "dt": 0.01}, "task.duration"),
    ({"name": "plate", "placement": PLATE, "duration": 0.354, "dt": 0.0354, "side_length": -1},
     "task.side_length"),
    ({"name": "plate", "placement": PLATE, "duration": 0.354, "dt": 0.0354, "durations": [1]},
     "task.durations"),      # not a plate key
    ({"name": "stepped_shaft", "duration": 0.5, "dt": 0.6}, "task.dt"),
    ({"name": "stepped_shaft", "duration": 0.5, "dt": 0.05, "placement": {"scale": 0}},
     "scale"),
    ({"name": "stepped_shaft", "duration": 0.5, "dt": 0.05,
      "placement": {"scale": 1, "offset": [0, NAN, 0]}}, "offset"),
]


@pytest.mark.parametrize("cfg, key", BAD,
                         ids=[f"{c['name']}-{k}-{i}" for i, (c, k) in enumerate(BAD)])
def test_bad_input_names_the_key(cfg, key):
    with pytest.raises(ConfigError) as exc:
        task_from_config(cfg)
    assert key in one_paragraph(exc)


@pytest.mark.parametrize("robot", ROBOTS)
def test_hydra_composition_resolves_the_placement(robot, tmp_path):
    """The task YAMLs interpolate ${robot.workpieces.<name>}; compose them with Hydra over a
    minimal primary config (robot + task groups copied from the repo) and build every task."""
    import shutil

    from hydra import compose, initialize_config_dir
    from omegaconf import OmegaConf

    for group in ("robot", "task"):
        shutil.copytree(CONFIGS / group, tmp_path / group)
    (tmp_path / "config.yaml").write_text("defaults:\n  - robot: t3r3\n  - task: plate\n"
                                          "  - _self_\n")
    with initialize_config_dir(config_dir=str(tmp_path), version_base="1.3"):
        for name in TASK_NAMES:
            cfg = compose("config", overrides=[f"robot={robot}", f"task={name}"])
            direct = task_from_config(cfg.task, cfg.robot.get("workpieces"))
            plain = OmegaConf.to_container(cfg, resolve=True)
            via_plain = task_from_config(plain["task"], None)
            np.testing.assert_array_equal(direct.position, via_plain.position)
        cfg = compose("config", overrides=[f"robot={robot}", "task=plate", "task.sides=[1]",
                                           "task.timing=quintic"])
        assert len(task_from_config(cfg.task)) == 11
