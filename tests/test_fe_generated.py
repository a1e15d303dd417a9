"""Generated link structures of any robot: independent checks (Pinocchio CRBA, the virtual-joint
closed form, the hand-written T3R3 model, cantilever closed forms, random DH chains)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import scipy.linalg as la
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.fe.assembly import assemble
from flexarm.pipeline.fe.check import check_structure, rigid_body_modes
from flexarm.pipeline.fe.generated import skeleton
from flexarm.pipeline.fe.robot_structure import place
from flexarm.pipeline.fe.stages import modal_stage
from flexarm.pipeline.fe.build import structure_from_config
from flexarm.pipeline.robot import kinematics as kin
from flexarm.pipeline.robot.build import robot_from_config

from .conftest import random_q
from .fe_support import structure_config

LINK_MASSES = {f"link{i}": {"mass": 2.0 + i, "com": [0.03 * i, -0.02, 0.05],
                            "inertia": [[0.1, 0.01, 0.0], [0.01, 0.2, 0.02], [0.0, 0.02, 0.15]]}
               for i in range(1, 8)}


def _generated(robot, **keys):
    return structure_from_config({**structure_config("generated"), **keys}, robot)


def _urdf(name):
    return robot_from_config({"kind": "urdf", "source": f"example_robot_data:{name}"})


def _crba_model(robot, link_masses):
    """A copy of the robot's Pinocchio model with ``link_masses`` (link frames) as inertias."""
    model = pin.Model(robot.pin_model)
    for name, spec in link_masses.items():
        i = int(name[4:])
        if i > robot.n:
            continue
        P = model.frames[robot.link_frame_ids[i]].placement      # link frame in joint frame
        R, t = P.rotation, P.translation
        I = np.array(spec["inertia"], float)
        model.inertias[i] = pin.Inertia(spec["mass"], R @ np.array(spec["com"]) + t, R @ I @ R.T)
    return model


def _joint_space(robot, model, q, k):
    """Virtual-joint closed forms: C = J K⁻¹ Jᵀ and f from det(K − ω² M(q)) = 0 (CRBA)."""
    J = kin.tool_jacobian(robot, kin.make_data(robot), q)
    M = pin.crba(model, model.createData(), q)
    M = np.triu(M) + np.triu(M, 1).T
    w2 = la.eigh(np.diag(k), M, eigvals_only=True)
    return J @ np.diag(1.0 / k) @ J.T, np.sqrt(w2) / (2 * np.pi)


@pytest.mark.parametrize("name", ["ur5", "panda", "puma560", "stanford", "cesar7"])
def test_rigid_links_with_joint_springs_match_the_joint_space_model(name, robots):
    robot = _urdf(name) if name in ("ur5", "panda") else robots[name]
    rng = np.random.default_rng(7)
    k = rng.uniform(5e3, 5e4, robot.n) * np.where(robot.revolute, 1.0, 100.0)
    masses = {f"link{i}": LINK_MASSES[f"link{i}"] for i in range(1, robot.n + 1)}
    extra = {} if name in ("ur5", "panda") else {"inertials": "none", "link_masses": masses}
    s = _generated(robot, joint_stiffness=k.tolist(), rigid_links=True, **extra)
    model = robot.pin_model if not extra else _crba_model(robot, masses)
    Q = np.array([random_q(robot, rng) for _ in range(4)])
    res = modal_stage(robot, s, Q, n_modes=robot.n)
    assert res.n_dof == robot.n
    for c, q in enumerate(Q):
        C, f = _joint_space(robot, model, q, k)
        np.testing.assert_allclose(res.compliance[c], C, rtol=0, atol=1e-10 * np.abs(C).max())
        np.testing.assert_allclose(res.frequencies_hz[c], f, rtol=1e-9)


def test_very_stiff_links_approach_the_virtual_joint_model():
    robot = _urdf("ur5")
    k = np.array([5e4, 5e4, 3e4, 1e4, 1e4, 1e4])
    stiff = {"steel": {"E": 2e15, "rho": 1e-3, "nu": 0.3}}   # 10⁴ × steel
    s = _generated(robot, joint_stiffness=k.tolist(), materials=stiff,
                   links={"default": {"section": "default", "material": "steel",
                                      "n_elements": 2}})
    q = random_q(robot, np.random.default_rng(3))
    C, _ = _joint_space(robot, robot.pin_model, q, k)
    res = modal_stage(robot, s, q[None], n_modes=6)
    np.testing.assert_allclose(res.compliance[0], C, atol=1e-5 * np.abs(C).max())


def test_generated_t3r3_reproduces_the_hand_written_model(robots):
    robot = robots["t3r3"]
    gen = _generated(robot)
    hand = structure_from_config(structure_config("t3r3"), robot)
    assert (gen.n_nodes, gen.n_elements) == (hand.n_nodes, hand.n_elements)
    rng = np.random.default_rng(11)
    for _ in range(5):
        q = random_q(robot, rng)
        a, b = assemble(gen, q), assemble(hand, q)
        np.testing.assert_allclose(a.nodes, b.nodes, atol=1e-12)
        scale_k, scale_m = abs(b.K).max(), abs(b.M).max()
        assert abs(a.K - b.K).max() <= 1e-12 * scale_k
        assert abs(a.M - b.M).max() <= 1e-12 * scale_m


def _straight_arm(convention):
    """Three links along x at q = 0 (L = 1.5 m), in either DH convention."""
    rows = [[0, 0.5, 0, 0], [0, 0.7, 0, 0], [0, 0.3, 0, 0]] if convention == "standard" else \
        [[0, 0.0, 0, 0], [0, 0.5, 0, 0], [0, 0.7, 0, 0]]
    cfg = {"kind": "dh", "name": "straight", "convention": convention, "dh": rows}
    if convention == "modified":
        cfg["tool"] = [[1, 0, 0, 0.3], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    return robot_from_config(cfg)


@pytest.mark.parametrize("convention", ["standard", "modified"])
def test_stretched_arm_is_a_cantilever(convention):
    robot = _straight_arm(convention)
    E, nu, rho, d = 2.0e11, 0.3, 7800.0, 0.05
    G = E / (2 * (1 + nu))
    A, I = np.pi * d**2 / 4, np.pi * d**4 / 64
    s = _generated(robot, materials={"steel": {"E": E, "rho": rho, "nu": nu}},
                   sections={"default": {"shape": "solid_circle", "d": d}},
                   links={"default": {"section": "default", "material": "steel",
                                      "element_length": 0.05}})
    assert check_structure(s, np.zeros(3)) == 0
    res = modal_stage(robot, s, np.zeros((1, 3)), n_modes=2)
    L = 1.5
    np.testing.assert_allclose(res.tip[0], [L, 0, 0], atol=1e-12)
    C = res.compliance[0]
    np.testing.assert_allclose(np.diag(C), [L / (E * A), L**3 / (3 * E * I), L**3 / (3 * E * I),
                                            L / (G * 2 * I), L / (E * I), L / (E * I)], rtol=1e-9)
    assert C[1, 5] == pytest.approx(L**2 / (2 * E * I), rel=1e-9)
    f1 = 1.875104068711961**2 / (2 * np.pi * L**2) * np.sqrt(E * I / (rho * A))
    np.testing.assert_allclose(res.frequencies_hz[0], [f1, f1], rtol=2e-4)


def test_skeleton_points_follow_forward_kinematics(robots):
    """Every generated node is a material point of its link: at random q its world position is
    the FK of that point (the DH oracle's frames), and joint points lie on the joint axes."""
    from flexarm.pipeline.robot import dh as dh_oracle

    rng = np.random.default_rng(5)
    for name in ("puma560", "stanford", "cesar7"):
        robot = robots[name]
        s = _generated(robot, joint_stiffness=[1e4] * robot.n)
        q = random_q(robot, rng)
        frames = dh_oracle.link_frames(robot.dh, q, robot.base)
        world = np.einsum("kij,kj->ki", frames[s.node_links, :3, :3], s.node_points) + \
            frames[s.node_links, :3, 3]
        np.testing.assert_allclose(place(s, q).nodes, world, atol=1e-12)
        tool = s.node_names.index("tool")
        np.testing.assert_allclose(place(s, q).nodes[tool],
                                   kin.tool_pose(robot, kin.make_data(robot), q)[:3, 3], atol=1e-12)
        z, o = dh_oracle.joint_axes(robot.dh, frames)
        nodes = place(s, q).nodes
        joints = {c.name: c for c in s.couplings}
        for i in range(robot.n):
            c = joints[f"joint{i + 1}"]
            slave, master = nodes[c.slave], nodes[c.master]
            for p in (slave, master) if robot.joint_types[i] == "R" else (master,):
                assert np.linalg.norm(np.cross(p - o[i], z[i])) < 1e-12   # on the joint axis
            if robot.joint_types[i] == "P":    # the travel is along the axis
                assert np.linalg.norm(np.cross(slave - master, z[i])) < 1e-12


def _random_chain(draw_rows, convention, types):
    rows = [[float(al), float(a), float(d), float(th)] for al, a, d, th in draw_rows]
    return robot_from_config({"kind": "dh", "name": "random", "convention": convention,
                              "dh": rows, "joint_types": list(types)})


_LENGTH = st.one_of(st.just(0.0), st.floats(0.05, 0.8), st.floats(-0.5, -0.05))
_ROWS = st.lists(st.tuples(st.sampled_from([0.0, 90.0, -90.0, 35.0]), _LENGTH.map(abs), _LENGTH,
                           st.floats(-90, 90)), min_size=2, max_size=5)


def _rigid_body_inertia(s, q):
    """6×6 spatial inertia about the world origin ([t; ω] ordering) of the free structure ``s``
    from its FE mass matrix: R̃ᵀ M R̃ with the rigid motion [t + ω × p; ω] on every independent
    node DOF and zero joint coordinates."""
    from flexarm.pipeline.fe.assembly import fe_model

    model = fe_model(s)
    mats = model.assemble(q)
    R = np.zeros((mats.n_dof, 6))
    for i, full in enumerate(model.free_dofs):
        node, k = divmod(int(full), 6)
        p = mats.nodes[node]
        basis = np.zeros((6, 6))
        basis[:3, :3] = basis[3:, 3:] = np.eye(3)
        basis[:3, 3:] = -np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
        R[i] = basis[k]
    return R.T @ mats.M @ R


def test_beam_mass_split_keeps_each_links_inertia():
    """URDF arm with its inertials. ``beam_mass: split`` (default) shares each link's inertial
    with its beams, so the arm's whole rigid-body inertia is Pinocchio's Σ oMᵢ·Yᵢ plus the base
    link's beams (no inertial there); ``added`` puts every beam's mass on top. The oracles:
    Pinocchio's inertias and the FE mass matrix of the beams alone (a free structure under
    rigid motions), not the split's own rod formulas. The split model also integrates (its M is
    positive definite; massless beams would make M singular)."""
    from dataclasses import replace

    from tests.fe_support import SciPySolver

    from flexarm.pipeline.fe.stages import transient_stage

    robot = _urdf("ur5")
    q = random_q(robot, np.random.default_rng(2))
    free = {"supports": {"tool": []}}
    model, data = robot.pin_model, robot.pin_model.createData()
    pin.forwardKinematics(model, data, q)
    Y = sum((data.oMi[i].act(model.inertias[i]) for i in range(2, robot.n + 1)),
            data.oMi[1].act(model.inertias[1]))
    urdf = Y.matrix()
    beams = _generated(robot, inertials="none", beam_mass="added", **free)
    link = np.array([int(beams.member_names[m].split("_")[0][4:]) for m in beams.element_member])
    base_beams = replace(beams, rho=np.where(link == 0, beams.rho, 0.0))
    scale = np.abs(urdf).max()
    np.testing.assert_allclose(_rigid_body_inertia(_generated(robot, **free), q),
                               urdf + _rigid_body_inertia(base_beams, q), atol=1e-10 * scale)
    np.testing.assert_allclose(_rigid_body_inertia(_generated(robot, beam_mass="added", **free), q),
                               urdf + _rigid_body_inertia(beams, q), atol=1e-10 * scale)
    assert _rigid_body_inertia(beams, q)[0, 0] - _rigid_body_inertia(base_beams, q)[0, 0] > 3.0
    s = _generated(robot, joint_stiffness="stated")
    Q = np.repeat(q[None], 3, axis=0)
    res = transient_stage(robot, s, np.arange(3) * 0.01, Q, 0 * Q, 0 * Q, SciPySolver(),
                          initial="static")
    assert np.all(np.isfinite(res.tip_displacement))
    with pytest.raises(ConfigError, match=r"structure.beam_mass: unknown value 'auto'; "
                                          r"accepted: \['split', 'added'\]"):
        _generated(robot, beam_mass="auto")


def test_springs_in_series_without_mass_between_give_the_series_spring_mode():
    """Two joint springs k₁, k₂ about one axis with a massless (zero-length) link between them
    and a tool inertia I_z: one mode, ω² = k₁k₂/((k₁ + k₂) I_z) (springs in series); the
    motion ξ₁ = −ξ₂ moves no mass (M singular) and has no frequency: the other modes are NaN,
    never a spurious ~10⁹ Hz, and the FRF stays finite."""
    from flexarm.pipeline.fe.response import FRFOptions

    zero = [0.0, 0.0, 0.0, 0.0]
    robot = _random_chain([zero, zero], "standard", "RR")
    k1, k2, inertia = 1e3, 4e3, 0.1
    s = _generated(robot, joint_stiffness=[k1, k2],
                   payload={"mass": 2.0, "inertia": [0.3, 0.2, inertia]})
    q = np.array([0.3, -0.4])
    assert np.linalg.eigvalsh(assemble(s, q).M.toarray()).min() < 1e-12  # independently singular
    res = modal_stage(robot, s, q[None], n_modes=2, frf=FRFOptions())
    expected = np.sqrt(k1 * k2 / ((k1 + k2) * inertia)) / (2 * np.pi)
    np.testing.assert_allclose(res.frequencies_hz[0, 0], expected, rtol=1e-10)
    assert np.isnan(res.frequencies_hz[0, 1])
    assert np.all(np.isfinite(res.frf))


# derandomize: the same examples on every run (a random search found the chain of the test
# above: springs in series about one axis with no mass between them).
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow],
          derandomize=True)
@given(rows=_ROWS, convention=st.sampled_from(["standard", "modified"]), data=st.data())
def test_random_dh_chains_are_consistent(rows, convention, data):
    n = len(rows)
    types = data.draw(st.lists(st.sampled_from("RRP"), min_size=n, max_size=n))
    springs = data.draw(st.lists(st.one_of(st.none(), st.floats(1e3, 1e6)), min_size=n, max_size=n))
    robot = _random_chain(rows, convention, types)
    lengths = [p for line in skeleton(robot).links for _, p in line]
    q = np.array([data.draw(st.floats(-3, 3)) if t == "R" else data.draw(st.floats(0.1, 0.5))
                  for t in types])
    cfg = {"joint_stiffness": springs, "payload": {"mass": 2.0, "inertia": [0.1, 0.1, 0.1]},
           "links": {"default": {"section": "default", "material": "steel", "element_length": 0.3}}}
    try:
        s = _generated(robot, **cfg)
    except Exception as exc:            # a chain without any beam and without springs
        assert "nothing flexible" in str(exc) or "zero length" in str(exc) or not lengths
        return
    mats = assemble(s, q)
    K, M = mats.K.toarray(), mats.M.toarray()
    np.testing.assert_allclose(K, K.T, atol=1e-9 * np.abs(K).max())
    np.testing.assert_allclose(M, M.T, atol=1e-12 * np.abs(M).max())
    # supports removed: exactly the 6 rigid-body modes (geometric count and eigenvalues)
    free = structure_from_config({**structure_config("generated"), **cfg, "supports": {"tool": []}},
                                 robot)
    Kf = assemble(free, q).K.toarray()
    diag = np.diag(Kf)
    d = 1.0 / np.sqrt(np.where(diag > 0, diag, 1.0))     # a beamless base node: K rows of 0
    lam = np.linalg.eigvalsh(Kf * d[:, None] * d[None, :])
    assert lam.min() > -1e-9 * lam.max()                           # positive semi-definite
    assert int(np.sum(lam < 1e-9 * lam.max())) == 6 == rigid_body_modes(free, place(free, q).nodes)
    # frequencies invariant to a rigid rotation (and shift) of the base
    R = pin.rpy.rpyToMatrix(*data.draw(st.tuples(*[st.floats(-3, 3)] * 3)))
    base = np.eye(4)
    base[:3, :3], base[:3, 3] = R, [0.3, -0.2, 1.0]
    moved = robot_from_config({"kind": "dh", "name": "random", "convention": convention,
                               "dh": [[float(v) for v in r] for r in rows],
                               "joint_types": list(types), "base": base.tolist()})
    f = modal_stage(robot, s, q[None], n_modes=3, compliance=False).frequencies_hz
    f2 = modal_stage(moved, _generated(moved, **cfg), q[None], n_modes=3,
                     compliance=False).frequencies_hz
    np.testing.assert_allclose(f2, f, rtol=1e-7)


@pytest.mark.parametrize("name", ["ur5", "stanford"])
def test_transient_at_rest_holds_the_joint_space_gravity_sag(name, robots):
    """Rigid links, joint springs, a constant pose, gravity, start from the static sag: every
    Newmark step keeps the tool at δp = J_v K⁻¹(−g(q)), g from Pinocchio's generalized gravity."""
    from tests.fe_support import SciPySolver

    from flexarm.pipeline.fe.stages import transient_stage

    robot = _urdf(name) if name == "ur5" else robots[name]
    k = np.where(robot.revolute, 2e4, 2e6)
    masses = {f"link{i}": LINK_MASSES[f"link{i}"] for i in range(1, robot.n + 1)}
    extra = {} if name == "ur5" else {"inertials": "none", "link_masses": masses}
    s = _generated(robot, joint_stiffness=k.tolist(), rigid_links=True, **extra)
    model = robot.pin_model if not extra else _crba_model(robot, masses)
    q = random_q(robot, np.random.default_rng(4))
    Q = np.repeat(q[None], 4, axis=0)
    res = transient_stage(robot, s, np.arange(4) * 0.01, Q, 0 * Q, 0 * Q, SciPySolver(),
                          initial="static")
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    g = pin.computeGeneralizedGravity(model, model.createData(), q)
    J = kin.tool_jacobian(robot, kin.make_data(robot), q)
    expected = J[:3] @ (-g / k)
    for row in res.tip_displacement:
        np.testing.assert_allclose(row, expected, atol=1e-9 * np.abs(expected).max())


@pytest.mark.parametrize("robot_name", ["t3r3", "puma560", "stanford", "cesar7", "stanford7",
                                        "urdf"])
def test_structure_generated_composes_for_every_robot(robot_name):
    """The primary config with ``structure=generated`` (and the contract overrides) composes for
    every built-in robot and for robot=urdf, and the structure passes check_structure."""
    from hydra import compose, initialize_config_dir
    from omegaconf import OmegaConf

    from .conftest import CONFIGS

    with initialize_config_dir(config_dir=str(CONFIGS), version_base="1.3"):
        cfg = OmegaConf.to_container(compose("config", overrides=[
            f"robot={robot_name}", "structure=generated"]), resolve=True)
        robot = robot_from_config(cfg["robot"])
        n = robot.n
        springs = OmegaConf.to_container(compose("config", overrides=[
            f"robot={robot_name}", "structure=generated", "structure.rigid_links=true",
            f"structure.joint_stiffness=[{','.join(['1e4'] * n)}]"]), resolve=True)
    for c in (cfg, springs):
        s = structure_from_config(c["structure"], robot)
        assert check_structure(s) == 0
        res = modal_stage(robot, s, random_q(robot, np.random.default_rng(0))[None], n_modes=3)
        assert np.all(res.frequencies_hz > 0) and np.all(np.linalg.eigvalsh(res.compliance[0]) > 0)
    assert res.n_dof == n                     # rigid links: exactly the joint coordinates


@pytest.mark.parametrize("keys, message", [
    ({"payload": {"offset": [0, 0, 0.1]}}, "structure.payload.mass: required key missing"),
    ({"payload": {"mass": 2.0, "ofset": [0, 0, 0]}},
     "structure.payload.ofset: unknown key (did you mean 'offset'?)"),
    ({"link_masses": {"link2": {"mass": 3.0, "cm": [0, 0, 0]}}},
     "structure.link_masses.link2.cm: unknown key (did you mean 'com'?)"),
    ({"link_masses": {"link9": {"mass": 3.0}}}, "structure.link_masses.link9: name a moving link"),
    ({"motor_masses": [1.0, -2.0, None, None, None, None]},
     "structure.motor_masses[1]: must be finite and ≥ 0.0, got -2.0."),
    ({"motor_masses": [1.0, 2.0]}, "structure.motor_masses: expected 6 masses"),
    ({"rigid_links": "yes"}, "structure.rigid_links: expected true or false, got 'yes'."),
    ({"links": {"default": {"n_elements": 0}}}, "structure.links.default.n_elements: must be ≥ 1"),
    ({"links": {"link2": {"n_elements": 0}}}, "structure.links.link2.n_elements: must be ≥ 1"),
    ({"links": {"default": {"secton": "tube"}}},
     "structure.links.default.secton: unknown key (did you mean 'section'?)"),
    ({"refine": 0}, "structure.refine: must be ≥ 1, got 0."),
])
def test_generated_config_mistakes_name_the_key(robots, keys, message):
    """The generated structure's keys are parsed by the schema (pipeline/schema.py)."""
    with pytest.raises(ConfigError) as err:
        _generated(robots["t3r3"], **keys)
    assert str(err.value).startswith(message), str(err.value)
