"""Structure configs: frame and robot kinds, the T3R3 model of docs/method.md §6.4, clear errors."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from flexarm.pipeline.errors import ConfigError, ModelError
from flexarm.pipeline.fe.assembly import assemble
from flexarm.pipeline.fe.reference_poses import t3r3_elbow_up
from flexarm.pipeline.fe.build import structure_from_config
from flexarm.pipeline.robot import dh as dh_oracle

from .fe_support import beam_config, structure_config


@pytest.fixture(scope="module")
def t3r3(robots):
    return robots["t3r3"], structure_from_config(structure_config("t3r3"), robots["t3r3"])


def test_elbow_up_closed_form_reaches_the_tip(robots):
    robot = robots["t3r3"]
    for tip in ([2.0, 0.25, 0.5], [2.0, 0.125, 0.5], [1.0, 0.25, 0.5], [0.3, -1.2, 1.1]):
        q = t3r3_elbow_up(tip)
        frames = dh_oracle.link_frames(robot.dh, q)
        np.testing.assert_allclose(frames[3, :3, 3], tip, atol=1e-12)
        assert q[2] < 0                                   # elbow-up branch of docs/method.md §6.4
        shoulder_tip = np.asarray(tip) / np.linalg.norm(tip)
        elbow = frames[2, :3, 3]
        assert elbow[2] > shoulder_tip[2] * (elbow @ shoulder_tip)   # above the shoulder–tip line


def test_t3r3_counts_and_spec_geometry(t3r3):
    robot, s = t3r3
    assert (s.n_nodes, s.n_elements) == (12, 11)
    m = assemble(s, t3r3_elbow_up([2.0, 0.125, 0.5]))
    assert m.n_dof == 66
    names = list(s.node_names)
    elbow, motor = m.nodes[names.index("elbow")], m.nodes[names.index("motor_end")]
    # the study's listing (rounded): elbow (0.53571, 0.0384, 0.8626), motor end (0.3903, 0.024, 0.8986)
    assert elbow[[0, 2]] == pytest.approx([0.53571, 0.8626], abs=2e-4)
    assert motor == pytest.approx([0.3903, 0.024, 0.8986], abs=1e-3)
    # elbow y: atan2(0.125, 2) puts the elbow at y = x·0.0625 = 0.0335 (the listing's 0.0384 is off)
    assert elbow[1] == pytest.approx(elbow[0] * 0.125 / 2.0, rel=1e-12)
    assert m.nodes[s.tip_node] == pytest.approx([2.0, 0.125, 0.5], abs=1e-12)
    assert np.linalg.norm(motor - elbow) == pytest.approx(0.1504, rel=1e-12)
    total = 7800 * 0.01016 * 1.016 + 2700 * 0.00798 * (1.5113 + 0.1504) + 75.0
    assert m.node_masses.sum() == pytest.approx(total, rel=1e-12)


def test_robot_nodes_follow_forward_kinematics(t3r3, robots):
    robot, s = t3r3
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = rng.uniform(robot.lower, robot.upper)
        m = assemble(s, q)
        frames = dh_oracle.link_frames(robot.dh, q)
        for name, (link, point) in {"elbow": (2, [0, 0, 0]), "tip": (3, [0, 0, 0]),
                                    "forearm.3": (3, [-1.5113 / 2, 0, 0]),
                                    "upper_arm.1": (2, [-0.762, 0, 0])}.items():
            want = frames[link, :3, :3] @ point + frames[link, :3, 3]
            np.testing.assert_allclose(m.nodes[s.node_names.index(name)], want, atol=1e-12)


def test_shared_nodes_merge_and_support_dofs():
    cfg = copy.deepcopy(structure_config("portal_frame"))
    s = structure_from_config(cfg)
    assert s.n_nodes == 4 + 7 + 9 + 7 and s.n_elements == 26
    assert s.fixed.sum() == 12
    cfg["supports"] = {"foot_left": "pinned", "foot_right": ["u", "w", "rz"]}
    assert structure_from_config(cfg).fixed.sum() == 6


@pytest.mark.parametrize("mutate,error,match", [
    (lambda c: c["nodes"].update(tip=[0, 0, 0]), ModelError, "zero length"),
    (lambda c: c["members"][0].update(to="root"), ModelError, "same node"),
    (lambda c: c["members"][0].update(section="nope"), ModelError, "unknown section"),
    (lambda c: c["members"][0].pop("section"), ModelError, "missing section"),
    (lambda c: c["members"][0].update(material="unobtainium"), ModelError, "unknown material"),
    (lambda c: c["members"][0].update(to="nowhere"), ModelError, "unknown node"),
    (lambda c: c["nodes"].update(lonely=[5, 5, 5]), ModelError, "belong to no member"),
    (lambda c: c["supports"].update(root=["u", "q"]), ConfigError,
     r"supports.root\[1\]: unknown value .q.; accepted: \[.u., .v., .w., .rx., .ry., .rz.\]"),
    (lambda c: c["supports"].update(ghost="all"), ModelError, "unknown node"),
    (lambda c: c["members"][0].update(n_elements=0), ConfigError, "n_elements"),
    (lambda c: c["materials"]["m"].update(E=-1.0), ConfigError, "E"),
    (lambda c: c["materials"]["m"].update(nu=0.7), ConfigError, "Poisson"),
    (lambda c: c.update(masses=[{"node": "tip", "mass": -3}]), ConfigError, "mass"),
    (lambda c: c["nodes"].update(tip=[1, 2]), ConfigError, "shape"),
    (lambda c: c.update(kind="blob"), ConfigError, "kind"),
])
def test_bad_frames_fail_clearly(mutate, error, match):
    cfg = beam_config()
    mutate(cfg)
    with pytest.raises(error, match=match):
        structure_from_config(cfg)


def test_bad_robot_structures_fail_clearly(robots):
    robot = robots["t3r3"]
    with pytest.raises(ConfigError, match="needs the robot"):
        structure_from_config(structure_config("t3r3"))
    cfg = structure_config("t3r3")
    cfg["nodes"]["motor_end"]["link"] = 9
    with pytest.raises(ConfigError, match="link"):
        structure_from_config(cfg, robot)
    cfg = structure_config("t3r3")
    cfg["nodes"]["elbow"] = {"link": 2, "point": [0, 0.3, 0]}   # off the joint-3 axis
    with pytest.raises(ModelError, match="moves relative"):
        structure_from_config(cfg, robot)
    cfg = structure_config("t3r3")
    del cfg["members"][1]["link"]
    with pytest.raises(ModelError, match="give the link"):
        structure_from_config(cfg, robot)
    s = structure_from_config(structure_config("t3r3"), robot)
    with pytest.raises(ConfigError, match="configuration q"):
        assemble(s, None)


def test_refine_multiplies_elements(robots):
    cfg = structure_config("t3r3")
    cfg["refine"] = 3
    s = structure_from_config(cfg, robots["t3r3"])
    assert s.n_elements == 33 and 6 * (s.n_nodes - 1) == 6 * 33


@pytest.mark.parametrize("name", ["t3r3", "t3r3_fine", "cantilever", "cantilever_tip_mass",
                                  "portal_frame"])
def test_shipped_structure_configs_build(name, robots):
    cfg = structure_config(name)
    s = structure_from_config(cfg, robots["t3r3"] if cfg["kind"] == "robot" else None)
    assert s.n_elements >= 11 and s.fixed.sum() >= 6
    if name == "t3r3_fine":
        assert s.n_elements == 2200
