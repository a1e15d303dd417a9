"""Gravity and inertia loads against finite differences of the numpy DH oracle and totals."""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.fe.assembly import FEModel
from flexarm.pipeline.fe.loads import nodal_loads, point_accelerations
from flexarm.pipeline.fe.reference_poses import t3r3_elbow_up
from flexarm.pipeline.fe.build import structure_from_config
from flexarm.pipeline.robot import dh as dh_oracle
from flexarm.pipeline.robot import kinematics as kin

from .fe_support import beam_config, structure_config


def _fd_acceleration(robot, q, qd, qdd, link, point, h=1e-4):
    """Second time derivative of the point's position along q(t) = q + qd t + qdd t²/2."""
    def pos(t):
        f = dh_oracle.link_frames(robot.dh, q + qd * t + 0.5 * qdd * t * t)
        return f[link, :3, :3] @ point + f[link, :3, 3]
    return (pos(h) - 2 * pos(0.0) + pos(-h)) / h**2


def test_point_accelerations_match_finite_differences(robots):
    robot = robots["t3r3"]
    rng = np.random.default_rng(7)
    data = kin.make_data(robot)
    for _ in range(3):
        q = rng.uniform(robot.lower, robot.upper)
        qd, qdd = rng.normal(size=6), rng.normal(size=6)
        links = np.array([1, 2, 2, 3, 3, 6])
        points = rng.normal(size=(6, 3))
        frames = kin.link_frames(robot, data, q)
        acc, _, _ = point_accelerations(robot, data, frames, q, qd, qdd, links, points)
        for k in range(links.size):
            want = _fd_acceleration(robot, q, qd, qdd, links[k], points[k])
            np.testing.assert_allclose(acc[k], want, atol=2e-6 * max(1, np.abs(want).max()))


def test_t3r3_gravity_totals_and_inertia_loads(robots):
    robot = robots["t3r3"]
    s = structure_from_config(structure_config("t3r3"), robot)
    model = FEModel(s)
    q = t3r3_elbow_up([2.0, 0.125, 0.5])
    F = nodal_loads(model, q, np.zeros(6), np.zeros(6), inertia=True).reshape(-1, 6)
    total = 7800 * 0.01016 * 1.016 + 2700 * 0.00798 * 1.6617 + 75.0
    shoulder_half = 0.5 * 7800 * 0.01016 * 0.254                 # on the fixed base node
    assert F[:, 2].sum() == pytest.approx(-9.81 * (total - shoulder_half), rel=1e-12)
    assert np.abs(F[:, [0, 1, 3, 4, 5]]).max() == 0.0            # no offsets: no moments
    # inertia only: F = −m·a at every node, a from the oracle's finite differences
    rng = np.random.default_rng(1)
    qd, qdd = rng.normal(size=6), rng.normal(size=6)
    Fi = nodal_loads(model, q, qd, qdd, gravity=False).reshape(-1, 6)
    mats = model.assemble(q)
    for name in ("tip", "elbow", "forearm.2", "upper_arm.3", "motor_end"):
        node = s.node_names.index(name)
        a = _fd_acceleration(robot, q, qd, qdd, s.node_links[node], s.node_points[node])
        np.testing.assert_allclose(Fi[node - 1, :3], -mats.node_masses[node] * a,
                                   atol=1e-5 * mats.node_masses[node] * max(1, np.abs(a).max()))


def test_offset_mass_gives_moment_on_frame():
    cfg = beam_config(masses=[{"node": "tip", "mass": 10.0, "offset": [0.0, 0.3, 0.0]}])
    model = FEModel(structure_from_config(cfg))
    F = nodal_loads(model).reshape(-1, 6)
    tip = F[model.structure.tip_node - 1]                          # root (node 0) is fixed
    assert tip[2] == pytest.approx(-9.81 * (10.0 + 0.5 * 7800 * 0.005 * 0.1))
    # moment r × F of the offset mass: (0, 0.3, 0) × (0, 0, −98.1) = (−29.43, 0, 0)
    np.testing.assert_allclose(tip[3:], [0.3 * -98.1, 0, 0], rtol=1e-12)
