"""Bad robot descriptions are rejected with a ConfigError naming the key and the fix."""

from __future__ import annotations

import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.robot.build import robot_from_config

GOOD = {"kind": "dh", "dh": [[0, 1.0, 0, 0], [0, 1.0, 0, 0]], "joint_types": ["R", "R"],
        "lower": [-90, -90], "upper": [90, 90]}


@pytest.mark.parametrize("change, fragment", [
    ({"dh": [[0, 1.0, 0], [0, 1.0, 0, 0]]}, "robot.dh[0]: expected 4 numbers"),
    ({"dh": [[0, "one", 0, 0], [0, 1.0, 0, 0]]}, "robot.dh[0]: expected 4 numbers"),
    ({"dh": []}, "robot.dh: missing"),
    ({"joint_types": ["R"]}, "robot.joint_types: expected 2"),
    ({"joint_types": ["R", "X"]}, "R (revolute) or P (prismatic)"),
    ({"lower": [-90, 100], "upper": [90, 90]}, "joint 2 has lower limit > upper limit"),
    ({"lower": [-90]}, "robot.lower: expected an array of shape 2"),
    ({"upper": [90, float("nan")]}, "NaN or infinite"),
    ({"convention": "craig"}, "robot.convention"),
    ({"kind": "sdf"}, "robot.kind"),
    ({"max_velocity": [10, -1]}, "robot.max_velocity[1]: must be finite and > 0"),
    ({"lower": "abc"}, "robot.lower: expected 2 numbers (one per joint"),
    ({"nme": "x"}, "robot.nme: unknown key (did you mean 'name'?)"),
    ({"joint_names": ["a", "a"]}, "'a' names joints 1 and 2"),
    ({"base": [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}, "not a rigid transform"),
])
def test_bad_dh_tables(change, fragment):
    with pytest.raises(ConfigError, match=None) as err:
        robot_from_config({**GOOD, **change})
    assert fragment in str(err.value)


def test_good_table_builds_and_converts_units():
    robot = robot_from_config(GOOD)
    assert robot.n == 2
    assert robot.upper[0] == pytest.approx(1.5707963267948966)


@pytest.mark.parametrize("source, fragment", [
    ("/nonexistent/robot.urdf", "does not exist"),
    ("example_robot_data:no_such_robot", "has no robot 'no_such_robot'"),
])
def test_bad_urdf_sources(source, fragment):
    with pytest.raises(ConfigError) as err:
        robot_from_config({"kind": "urdf", "source": source})
    assert fragment in str(err.value)


def test_urdf_that_does_not_parse(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'>")
    with pytest.raises(ConfigError) as err:
        robot_from_config({"kind": "urdf", "source": str(bad)})
    assert "does not parse as URDF" in str(err.value)


def test_urdf_unknown_tool_frame():
    with pytest.raises(ConfigError) as err:
        robot_from_config({"kind": "urdf", "source": "example_robot_data:ur5",
                           "tool_frame": "nope"})
    assert "robot.tool_frame" in str(err.value)
