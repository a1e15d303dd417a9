"""Pose, grid and waypoints tasks: shapes, combinations, orientation along waypoints."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from flexarm.pipeline.tasks.build import task_from_config
from flexarm.pipeline.tasks.timing import quintic

R_CESAR = [[0, 1, 0], [1, 0, 0], [0, 0, -1]]


def test_pose_position_only():
    ts = task_from_config({"name": "pose", "position": [0.2, 0.35, -0.6]})
    assert len(ts) == 1 and not ts.timed and ts.rotation is None and ts.task_dim == 3
    assert ts.velocity.shape == (1, 3) and ts.acceleration.shape == (1, 3)
    np.testing.assert_array_equal(ts.position, [[0.2, 0.35, -0.6]])
    assert ts.labels == ("pose",)
    target = ts.target(0)
    np.testing.assert_array_equal(target.position, [0.2, 0.35, -0.6]) and target.rotation is None


def test_pose_with_rotation():
    ts = task_from_config({"name": "pose", "position": [0.2, 0.35, -0.6], "rotation": R_CESAR})
    assert ts.rotation.shape == (1, 3, 3) and ts.velocity.shape == (1, 6) and ts.task_dim == 6
    np.testing.assert_array_equal(ts.target(0).rotation, R_CESAR)
    np.testing.assert_array_equal(ts.velocity, 0)


def test_grid_all_combinations():
    x, y, z = [1.0, 1.5, 2.0], [0.125, 0.25], [0.5, 0.6, 0.7, 0.8]
    ts = task_from_config({"name": "grid", "x": x, "y": y, "z": z})
    assert len(ts) == 3 * 2 * 4 and not ts.timed
    np.testing.assert_array_equal(ts.position, list(itertools.product(x, y, z)))
    assert len({tuple(p) for p in ts.position}) == 24
    assert ts.labels[0] == "0,0,0" and ts.labels[-1] == "2,1,3"
    assert ts.velocity.shape == (24, 3) and np.all(ts.t == 0)


def test_grid_scalar_axis_and_rotation():
    ts = task_from_config({"name": "grid", "x": 1.0, "y": [0.0, 0.1], "z": [0.5],
                           "rotation": R_CESAR})
    assert len(ts) == 2 and ts.rotation.shape == (2, 3, 3) and ts.velocity.shape == (2, 6)


def waypoint_cfg(**over):
    cfg = {"name": "waypoints", "points": [[2.0, 0.25, 0.5], [2.0, 0.125, 0.5], [1.0, 0.25, 0.5]],
           "duration": 1.0, "dt": 0.1, "timing": "cycloidal"}
    cfg.update(over)
    return cfg


def test_waypoints_shapes_and_labels():
    ts = task_from_config(waypoint_cfg())
    assert len(ts) == 21 and ts.timed and ts.velocity.shape == (21, 3)
    assert [lab for lab in ts.labels if lab] == ["1", "2", "3"]
    assert ts.labels[0] == "1" and ts.labels[10] == "2" and ts.labels[20] == "3"
    np.testing.assert_allclose(ts.t[-1], 2.0)


def test_waypoints_durations_list_wins():
    ts = task_from_config(waypoint_cfg(durations=[0.5, 1.5]))
    np.testing.assert_allclose(ts.t[[ts.labels.index("2"), ts.labels.index("3")]], [0.5, 2.0])


def test_waypoints_interpolated_rotations():
    Rz90 = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    ts = task_from_config(waypoint_cfg(rotations=[np.eye(3).tolist(), Rz90, Rz90], dt=0.01,
                                       timing="quintic"))
    assert ts.rotation.shape == (201, 3, 3) and ts.velocity.shape == (201, 6)
    # first segment: rotation about world z by s·90°, ω = ṡ·(π/2)·e_z (closed form)
    s, sd, sdd = quintic(ts.t[:101], 1.0)
    ang = s * np.pi / 2
    np.testing.assert_allclose(ts.rotation[:101, 0, 0], np.cos(ang), atol=1e-12)
    np.testing.assert_allclose(ts.rotation[:101, 1, 0], np.sin(ang), atol=1e-12)
    np.testing.assert_allclose(ts.velocity[:101, 5], sd * np.pi / 2, atol=1e-12)
    np.testing.assert_allclose(ts.acceleration[:101, 5], sdd * np.pi / 2, atol=1e-12)
    np.testing.assert_allclose(ts.velocity[:101, 3:5], 0, atol=1e-12)
    np.testing.assert_allclose(ts.velocity[101:, 3:], 0, atol=1e-12)   # constant afterwards


def test_waypoints_constant_rotation():
    ts = task_from_config(waypoint_cfg(rotation=R_CESAR))
    assert ts.velocity.shape == (21, 6)
    np.testing.assert_allclose(ts.velocity[:, 3:], 0, atol=1e-15)


@pytest.mark.parametrize("timing", ["cycloidal", "trapezoidal", "quintic"])
def test_waypoints_timing_choice_changes_profile_not_points(timing):
    ts = task_from_config(waypoint_cfg(timing=timing))
    np.testing.assert_allclose(ts.position[[0, 10, 20]], waypoint_cfg()["points"], atol=1e-15)
