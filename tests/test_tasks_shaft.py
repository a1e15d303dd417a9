"""Stepped-shaft gauging task (docs/method.md §3.2): points, order, segment axes, scale/offset."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from flexarm.pipeline.tasks.build import task_from_config

# docs/method.md §3.2 (reference Table 2.5), typed in from the study's Table 2.5.
SPEC_POINTS = [
    ("H1", (0.50, 0.2754, 0.3)), ("H'", (0.50, 0.2754, 0.4)), ("A", (0.50, 0.3500, 0.4)),
    ("B", (0.20, 0.3500, 0.4)), ("C", (0.20, 0.3627, 0.4)), ("D", (-0.10, 0.3627, 0.4)),
    ("E", (-0.10, 0.3754, 0.4)), ("F", (-0.35, 0.3754, 0.4)), ("G", (-0.35, 0.2754, 0.4)),
    ("G'", (-0.35, 0.2754, 0.3)), ("H1", (0.50, 0.2754, 0.3)),
]
# axis of each segment as stated in docs/method.md §3.2: 0 = x, 1 = y, 2 = z
SPEC_AXES = [2, 1, 0, 1, 0, 1, 0, 1, 2, 0]
ROBOTS = Path(__file__).resolve().parents[1] / "configs" / "robot"


def shaft_cfg(**over):
    cfg = {"name": "stepped_shaft", "placement": {"scale": 1.0, "offset": [0, 0, 0]},
           "duration": 0.5, "dt": 0.05, "timing": "cycloidal"}
    cfg.update(over)
    return cfg


def knots(ts):
    return [k for k, lab in enumerate(ts.labels) if lab]


def test_points_in_spec_order():
    ts = task_from_config(shaft_cfg())
    assert len(ts) == 10 * 10 + 1 and ts.timed and ts.task_dim == 3
    ks = knots(ts)
    assert [ts.labels[k] for k in ks] == [name for name, _ in SPEC_POINTS]
    np.testing.assert_allclose(ts.position[ks], [p for _, p in SPEC_POINTS], atol=1e-15)
    np.testing.assert_allclose(ts.t[ks], np.arange(11) * 0.5, atol=1e-12)
    np.testing.assert_allclose(ts.velocity[ks], 0, atol=1e-15)


def test_segment_directions():
    ts = task_from_config(shaft_cfg())
    ks = knots(ts)
    for seg, axis in enumerate(SPEC_AXES):
        p = ts.position[ks[seg]: ks[seg + 1] + 1]
        others = [a for a in range(3) if a != axis]
        np.testing.assert_allclose(p[:, others] - p[0, others], 0, atol=1e-15)
        assert np.ptp(p[:, axis]) > 0.01
        v = ts.velocity[ks[seg] + 1: ks[seg + 1]]
        np.testing.assert_allclose(v[:, others], 0, atol=1e-15)


def test_scale_and_offset():
    placement = {"scale": 0.85, "offset": [0.1, -0.2, -1.0]}
    ts = task_from_config(shaft_cfg(placement=placement))
    ref = task_from_config(shaft_cfg())
    np.testing.assert_allclose(ts.position, 0.85 * ref.position + [0.1, -0.2, -1.0], atol=1e-15)
    np.testing.assert_allclose(ts.velocity, 0.85 * ref.velocity, atol=1e-15)
    np.testing.assert_allclose(ts.acceleration, 0.85 * ref.acceleration, atol=1e-13)


def test_without_placement_uses_printed_points():
    ts = task_from_config(shaft_cfg(placement=None), None)
    np.testing.assert_allclose(ts.position[knots(ts)], [p for _, p in SPEC_POINTS], atol=1e-15)


def test_per_segment_durations():
    d = [0.2, 0.3, 0.4, 0.5, 0.6, 0.2, 0.3, 0.4, 0.5, 0.6]
    ts = task_from_config(shaft_cfg(durations=d, dt=0.1))
    np.testing.assert_allclose(ts.t[knots(ts)], np.concatenate([[0], np.cumsum(d)]), atol=1e-12)
    assert np.max(np.diff(ts.t)) <= 0.1 + 1e-12


def test_stanford_scale_brings_the_path_within_d3():
    """docs/method.md §3.2: unscaled, H' and A need d3 > 0.635 m; scaled by the config, every point needs
    d3 ≤ 0.62 m (Stanford wrist centre: |p|² = d2² + d3², d2 = 0.1524)."""
    cfg = yaml.safe_load((ROBOTS / "stanford.yaml").read_text())
    d2 = 0.1524
    raw = np.array([p for _, p in SPEC_POINTS])
    d3 = np.sqrt(np.sum(raw**2, axis=1) - d2**2)
    assert d3[1] > 0.635 and d3[2] > 0.635
    ts = task_from_config(shaft_cfg(placement=None), cfg["workpieces"])
    d3 = np.sqrt(np.sum(ts.position**2, axis=1) - d2**2)
    assert np.max(d3) <= 0.62


@pytest.mark.parametrize("timing", ["trapezoidal", "quintic"])
def test_other_timing_laws_keep_the_points(timing):
    ts = task_from_config(shaft_cfg(timing=timing))
    np.testing.assert_allclose(ts.position[knots(ts)], [p for _, p in SPEC_POINTS], atol=1e-15)
