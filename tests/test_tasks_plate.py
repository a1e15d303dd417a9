"""Plate spot-welding task (docs/method.md §3.1): geometry, sampling, labels, velocity vs positions."""

from __future__ import annotations

import numpy as np
import pytest
from omegaconf import OmegaConf

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.tasks.build import task_from_config
from flexarm.pipeline.tasks.plate import plate_corners, weld_points

L = 0.4572
T3R3_PLATE = {"center": [1.5, 0.0, 0.5], "normal": [1, 0, 0], "first_side": [0, 0, 1]}
TILTED = {"center": [0.3, -0.4, 0.2], "normal": [1, 1, 0.5], "first_side": [-1, 1, 0]}


def plate_cfg(**over):
    cfg = {"name": "plate", "placement": T3R3_PLATE, "sides": [1, 2, 3, 4], "duration": 0.354,
           "dt": 0.0354, "timing": "cycloidal", "side_length": L, "intervals_per_side": 10}
    cfg.update(over)
    return cfg


def test_default_sampling():
    ts = task_from_config(plate_cfg())
    assert len(ts) == 41 and ts.timed and ts.rotation is None and ts.task_dim == 3
    np.testing.assert_allclose(ts.t, np.arange(41) * 0.0354, atol=1e-12)
    np.testing.assert_allclose(ts.position[0], ts.position[-1], atol=1e-15)
    assert ts.velocity.shape == (41, 3) and ts.acceleration.shape == (41, 3)
    for k in (0, 10, 20, 30, 40):       # corners: at rest
        np.testing.assert_allclose(ts.velocity[k], 0, atol=1e-15)


@pytest.mark.parametrize("placement", [T3R3_PLATE, TILTED])
def test_weld_point_geometry(placement):
    w = weld_points(placement, L, 10)
    assert w.shape == (40, 3)
    dist = np.linalg.norm(w[:, None] - w[None], axis=2)
    assert np.min(dist[~np.eye(40, dtype=bool)]) == pytest.approx(L / 10)   # 40 distinct points
    loop = np.vstack([w, w[:1]])
    np.testing.assert_allclose(np.linalg.norm(np.diff(loop, axis=0), axis=1), L / 10, rtol=1e-12)
    corners = plate_corners(placement, L)
    np.testing.assert_allclose(np.linalg.norm(np.diff(corners, axis=0), axis=1), L, rtol=1e-12)
    np.testing.assert_allclose(w[[0, 10, 20, 30]], corners[:4], atol=1e-15)
    # all in the plate plane, centred on the centre, corners at right angles
    n = np.asarray(placement["normal"], float) / np.linalg.norm(placement["normal"])
    np.testing.assert_allclose((w - placement["center"]) @ n, 0, atol=1e-15)
    np.testing.assert_allclose(w.mean(axis=0), placement["center"], atol=1e-15)
    e = np.diff(corners, axis=0)
    np.testing.assert_allclose([e[k] @ e[k + 1] for k in range(3)], 0, atol=1e-15)
    u = np.asarray(placement["first_side"], float)
    np.testing.assert_allclose(np.cross(e[0], u), 0, atol=1e-15)   # side 1 along first_side
    assert e[0] @ u > 0
    # side 2 along n × u (documented: counter-clockwise seen from the tip of the normal)
    np.testing.assert_allclose(e[1], L * np.cross(n, u / np.linalg.norm(u)), atol=1e-15)


def test_t3r3_side_2_runs_towards_minus_y():
    corners = plate_corners(T3R3_PLATE, L)
    np.testing.assert_allclose(corners[0], [1.5, L / 2, 0.5 - L / 2], atol=1e-15)
    np.testing.assert_allclose(corners[2] - corners[1], [0, -L, 0], atol=1e-15)


def test_sides_1_3_vertical_2_4_horizontal_t3r3():
    ts = task_from_config(plate_cfg())
    for side in range(4):
        p = ts.position[10 * side: 10 * side + 11]
        theta1 = np.arctan2(p[:, 1], p[:, 0])
        if side in (0, 2):        # vertical: x, y fixed, so the T3R3 waist angle stays constant
            np.testing.assert_allclose(p[:, :2] - p[0, :2], 0, atol=1e-15)
            assert np.ptp(theta1) < 1e-15 and np.ptp(p[:, 2]) == pytest.approx(L)
        else:                     # horizontal: z fixed
            np.testing.assert_allclose(p[:, 2] - p[0, 2], 0, atol=1e-15)
            assert np.ptp(p[:, 1]) == pytest.approx(L)
    assert np.all(ts.position[:, 0] == 1.5)


@pytest.mark.parametrize("timing", ["cycloidal", "trapezoidal", "quintic"])
def test_velocity_is_derivative_of_position(timing):
    h = 0.354 / 2000
    ts = task_from_config(plate_cfg(dt=h, timing=timing, placement=TILTED))
    assert len(ts) == 4 * 2000 + 1
    fd = (ts.position[2:] - ts.position[:-2]) / (2 * h)
    inner = np.ones(len(fd), bool)
    for k in (2000, 4000, 6000):
        inner[k - 2: k + 1] = False       # the corners (direction changes)
    # central differences err by h²/6·|d³s/dt³·Δp| ≈ 2e-6 m/s here; trapezoidal: ṡ has kinks
    tol = 1e-5 if timing != "trapezoidal" else 2e-3
    np.testing.assert_allclose(fd[inner], ts.velocity[1:-1][inner], atol=tol)
    fda = (ts.velocity[2:] - ts.velocity[:-2]) / (2 * h)
    if timing != "trapezoidal":
        np.testing.assert_allclose(fda[inner], ts.acceleration[1:-1][inner], atol=2e-4)
    # speed along a side integrates to the side length
    for side in range(4):
        sl = slice(2000 * side, 2000 * side + 2001)
        speed = np.linalg.norm(ts.velocity[sl], axis=1)
        assert np.trapezoid(speed, ts.t[sl]) == pytest.approx(L, rel=1e-6)


@pytest.mark.parametrize("timing", ["cycloidal", "trapezoidal", "quintic"])
def test_labels_mark_samples_on_weld_points(timing):
    ts = task_from_config(plate_cfg(timing=timing))
    w = weld_points(T3R3_PLATE, L, 10)
    labelled = [k for k, lab in enumerate(ts.labels) if lab]
    # symmetric rest-to-rest laws hit the corners and the side mid-points
    assert [ts.labels[k] for k in labelled] == ["1", "6", "11", "16", "21", "26", "31", "36", "1"]
    for k in labelled:
        np.testing.assert_allclose(ts.position[k], w[int(ts.labels[k]) - 1], atol=1e-12)
    for k, lab in enumerate(ts.labels):
        if not lab:
            assert np.min(np.linalg.norm(w - ts.position[k], axis=1)) > 1e-6


def test_first_side_only_for_the_transient_run():
    ts = task_from_config(plate_cfg(sides=[1]))
    assert len(ts) == 11 and ts.t[-1] == pytest.approx(0.354)
    corners = plate_corners(T3R3_PLATE, L)
    np.testing.assert_allclose(ts.position[[0, -1]], corners[:2], atol=1e-15)
    assert ts.labels[0] == "1" and ts.labels[-1] == "11"


def test_wrapping_side_subset():
    ts = task_from_config(plate_cfg(sides=[4, 1]))
    corners = plate_corners(T3R3_PLATE, L)
    np.testing.assert_allclose(ts.position[[0, 10, 20]], corners[[3, 0, 1]], atol=1e-15)
    assert ts.labels[0] == "31" and ts.labels[10] == "1"


def test_fine_dt_labels_every_uniform_weld_point_it_hits():
    ts = task_from_config(plate_cfg(dt=0.0354 / 2, sides=[1]))
    assert len(ts) == 21 and ts.labels[0] == "1" and ts.labels[10] == "6"


def test_constant_rotation_gives_six_dof_samples():
    R = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]
    ts = task_from_config(plate_cfg(rotation=R))
    assert ts.rotation.shape == (41, 3, 3) and ts.velocity.shape == (41, 6)
    np.testing.assert_allclose(ts.velocity[:, 3:], 0)


def test_placement_from_workpieces_when_task_has_none():
    direct = task_from_config(plate_cfg())
    for placement in (None, "${robot.workpieces.plate}"):
        via = task_from_config(plate_cfg(placement=placement), {"plate": T3R3_PLATE})
        np.testing.assert_array_equal(via.position, direct.position)


def test_omegaconf_interpolation_is_resolved():
    root = OmegaConf.create({
        "robot": {"workpieces": {"plate": T3R3_PLATE}},
        "task": {**plate_cfg(), "placement": "${robot.workpieces.plate}"},
    })
    ts = task_from_config(root.task, root.robot.workpieces)
    np.testing.assert_array_equal(ts.position, task_from_config(plate_cfg()).position)
    unresolvable = OmegaConf.create({"task": {**plate_cfg(), "placement": "${robot.nothing}"}})
    ts = task_from_config(unresolvable.task, {"plate": T3R3_PLATE})
    assert len(ts) == 41


@pytest.mark.parametrize("sides", [[1, 3], [], [0], [5], [1, 1], [1, 2, 3, 4, 1], "1", [1.5]])
def test_bad_sides(sides):
    with pytest.raises(ConfigError, match="task.sides"):
        task_from_config(plate_cfg(sides=sides))


@pytest.mark.parametrize("placement, key", [
    ({"center": [1.5, 0, 0.5], "normal": [1, 0, 0], "first_side": [1, 0, 1]}, "perpendicular"),
    ({"center": [1.5, 0, 0.5], "normal": [0, 0, 0], "first_side": [0, 0, 1]}, "normal"),
    ({"center": [1.5, float("nan"), 0.5], "normal": [1, 0, 0], "first_side": [0, 0, 1]}, "center"),
    ({"center": [1.5, 0.5], "normal": [1, 0, 0], "first_side": [0, 0, 1]}, "center"),
])
def test_bad_placement(placement, key):
    with pytest.raises(ConfigError, match=key):
        task_from_config(plate_cfg(placement=placement))


def test_missing_placement():
    with pytest.raises(ConfigError, match="workpieces.plate"):
        task_from_config(plate_cfg(placement=None), {"stepped_shaft": {}})


@pytest.mark.parametrize("m", [0, -3, 2.5, "ten", True])
def test_bad_intervals_per_side(m):
    with pytest.raises(ConfigError, match="intervals_per_side"):
        task_from_config(plate_cfg(intervals_per_side=m))
