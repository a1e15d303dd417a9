"""A misspelt key in any shipped robot, task or structure file — at the top level or inside a
list entry or named entry — is refused by the one schema mechanism with the full key path, the
closest accepted key and the file; impossible values are refused with the declared range."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.fe.build import structure_from_config
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.pipeline.tasks.build import task_from_config

CONFIGS = Path(__file__).resolve().parents[1] / "configs"
T3R3 = yaml.safe_load((CONFIGS / "robot" / "t3r3.yaml").read_text())


def load(group: str, name: str) -> dict:
    return yaml.safe_load((CONFIGS / group / f"{name}.yaml").read_text())


def build(group: str, name: str, cfg: dict) -> None:
    """Build the file ``cfg`` of ``group`` (a structure with the T3R3, a task with its
    workpieces); the file label is ``group/name.yaml``."""
    file = f"{group}/{name}.yaml"
    if group == "robot":
        robot_from_config(cfg, file=file)
    elif group == "task":
        task_from_config(cfg, T3R3["workpieces"], file=file)
    else:
        structure_from_config(cfg, robot_from_config(T3R3), file=file)


def typo_cases() -> list[tuple[str, str, tuple, str]]:
    """(group, file, path to a mapping in the file, key of it) for every key of every file's
    top level and of the first entry of each list or named-entry mapping below it."""
    cases = []
    for group in ("robot", "task", "structure"):
        for path in sorted((CONFIGS / group).glob("*.yaml")):
            cfg = yaml.safe_load(path.read_text())
            if group == "structure" and cfg.get("kind") not in ("frame", "robot", "lattice"):
                continue            # generated: tests/test_fe_generated.py (presets, layers)
            if group == "robot" and cfg.get("kind") == "urdf":
                continue            # needs example-robot-data: test_urdf_robot_typo below
            cases += [(group, path.stem, (), k) for k in cfg if k not in ("name", "kind")]
            for key, value in cfg.items():
                entry = (value[0] if isinstance(value, list) and value
                         and isinstance(value[0], dict) else None)
                if isinstance(value, dict) and value and key not in ("workpieces", "sections"):
                    first = next(iter(value))
                    entry = value[first] if isinstance(value[first], dict) else None
                    where = (key, first)
                else:
                    where = (key, 0)
                if entry:
                    cases += [(group, path.stem, where, k) for k in entry]
    return cases


def dotted(group: str, where: tuple) -> str:
    out = group
    for part in where:
        out += f"[{part}]" if isinstance(part, int) else f".{part}"
    return out


@pytest.mark.parametrize("group, name, where, key", typo_cases(),
                         ids=lambda v: ".".join(map(str, v)) if isinstance(v, tuple) else str(v))
def test_a_misspelt_key_names_its_path_the_closest_key_and_the_file(group, name, where, key):
    cfg = copy.deepcopy(load(group, name))
    node = cfg
    for part in where:
        node = node[part]
    node[f"{key}x"] = node.pop(key)
    with pytest.raises(ConfigError) as err:
        build(group, name, cfg)
    message = str(err.value)
    path = dotted(group, where)
    assert f".{key}x: unknown key (did you mean '{key}'?)" in message, message
    assert message.startswith(path) and f"[in {group}/{name}.yaml]" in message, message


def test_the_cases_cover_every_kind_of_file_and_nested_entries():
    cases = typo_cases()
    assert {g for g, *_ in cases} == {"robot", "task", "structure"}
    nested = {dotted(g, w) for g, _, w, _ in cases if w}
    assert {"structure.members[0]", "structure.masses[0]", "structure.materials.steel",
            "structure.nodes.shoulder"} <= nested, nested


@pytest.mark.parametrize("group, name, change, message", [
    ("robot", "puma560", {"lower": [-160, -225, 300, -110, -100, -266]},
     "robot.lower/upper: joint 3 has lower limit > upper limit (300 > 225, deg for R joints, "
     "m for P)"),
    ("robot", "puma560", {"max_velocity": [500, 500, 0, 600, 600, 600]},
     "robot.max_velocity[2]: must be finite and > 0.0 (deg/s for R joints, m/s for P), got 0.0."),
    ("robot", "stanford", {"joint_types": "RRPRRX"},
     "robot.joint_types: expected 6 entries of R (revolute) or P (prismatic)"),
    ("robot", "puma560", {"convention": "modifed"},
     "robot.convention: unknown value 'modifed'; accepted: ['standard', 'modified'] (did you "
     "mean 'modified'?)"),
    ("robot", "t3r3", {"workpieces": {"plat": {}}},
     "robot.workpieces.plat: unknown key (did you mean 'plate'?)"),
    ("task", "plate", {"accel_fraction": 0.6}, "task.accel_fraction: must be in (0.0, 0.5], got "
                                               "0.6."),
    ("task", "plate", {"side_length": -0.4}, "task.side_length: must be finite and > 0.0 (m), "
                                             "got -0.4."),
    ("task", "waypoints", {"dt": 2.0}, "task.dt: the sample step 2.0 s is longer than the "
                                       "segment duration 1.0 s"),
    ("task", "stepped_shaft", {"durations": [1.0] * 9},
     "task.durations: expected one duration per segment (10), got 9"),
    ("structure", "cantilever", {"materials": {"steel": {"E": 2e11, "rho": 7800, "nu": 0.5}}},
     "structure.materials.steel.nu: must be in (-1.0, 0.5) (Poisson's ratio), got 0.5."),
    ("structure", "lattice_boom", {"width": 0}, "structure.width: must be finite and > 0.0 (m), "
                                                "got 0."),
    ("structure", "lattice_boom", {"root": "clampd"},
     "structure.root: unknown value 'clampd'; accepted: ['clamped', 'free'] (did you mean "
     "'clamped'?)"),
])
def test_impossible_values_are_refused_with_the_declared_range(group, name, change, message):
    cfg = {**load(group, name), **change}
    with pytest.raises(ConfigError) as err:
        build(group, name, cfg)
    assert str(err.value).startswith(message), str(err.value)


def test_urdf_robot_typo():
    pytest.importorskip("pinocchio")
    cfg = {**load("robot", "urdf"), "tool_fram": "tool0"}
    with pytest.raises(ConfigError, match=r"^robot.tool_fram: unknown key \(did you mean "
                                          r"'tool_frame'\?\)"):
        robot_from_config(cfg)


def test_a_mistake_in_a_placement_is_not_labelled_with_the_task_file():
    """Placements come from the robot file (``${robot.workpieces…}``): no task file label."""
    workpieces = copy.deepcopy(T3R3["workpieces"])
    workpieces["plate"]["normall"] = workpieces["plate"].pop("normal")
    with pytest.raises(ConfigError) as err:
        task_from_config({**load("task", "plate"), "placement": None}, workpieces,
                         file="task/plate.yaml")
    assert str(err.value) == ("robot.workpieces.plate.normall: unknown key (did you mean "
                              "'normal'?); accepted keys: center, first_side, normal.")
