"""A reduced form of the reliability audit: bad inputs of every class end as a clear refusal
(ConfigError before any stage) or an honest partial/failed result — never as a silent wrong
``complete``, never as an unexpected exception (a traceback) and never as a hang."""

from __future__ import annotations

import pytest
from hydra.errors import HydraException
from omegaconf.errors import OmegaConfBaseException

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.plan import make_plan
from flexarm.pipeline.report import compose_config
from flexarm.pipeline.runner import run_plan

REFUSED = "refused"
PARTIAL = "partial"

CASES = [
    # robot
    (["robot.dh=[[0,1,0,0]]"], REFUSED),
    (["robot.joint_types=[R,R,X,R,R,R]"], REFUSED),
    (["robot.lower=[0,0,0,0,0,0]", "robot.upper=[-1,-1,-1,-1,-1,-1]"], REFUSED),
    (["robot.convention=craig2"], REFUSED),
    (["+robot.base=[[1,0],[0,1]]"], REFUSED),
    (["robot.seed=[0,0]"], REFUSED),
    (["+robot.max_velocty=[1,1,1,1,1,1]"], REFUSED),
    (["robot=urdf", "robot.source=/no/such.urdf"], REFUSED),
    (["robot=urdf", "robot.source=example_robot_data:nosuch"], REFUSED),
    (["robot.max_velocity=[1,1,1,1,1,1]", "task.sides=[1]"], PARTIAL),
    (["robot.max_acceleration=[1,1,1,1,1,1]", "task.sides=[1]"], PARTIAL),
    # task
    (["task.dt=0"], REFUSED),
    (["task.dt=-0.1"], REFUSED),
    (["task.dt=1e-7"], REFUSED),
    (["task.duration=0"], REFUSED),
    (["task.sides=[5]"], REFUSED),
    (["task.timing=linear"], REFUSED),
    (["task.side_length=-1"], REFUSED),
    (["+task.sids=[1]"], REFUSED),
    (["task=pose", "task.position=[1,2]"], REFUSED),
    (["task=pose", "task.position=[9,9,9]"], REFUSED),
    (["task=pose", "task.position=[0.2,0,0.1]", "stages=[kinematics]"], PARTIAL),
    (["task=pose", "task.position=[2,0.25,0.5]", "task.rotation=[[1,0,0],[0,1,0],[0,0,2]]"],
     REFUSED),
    (["task=grid", "task.x=[]"], REFUSED),
    (["task=waypoints", "task.points=[[2,0.25,0.5]]"], REFUSED),
    (["task=nosuch"], REFUSED),
    # ik
    (["ik.seed=[0,0,0]"], REFUSED),
    (["ik.previous=[0,0,0,0,0,0,0]"], REFUSED),
    (["ik.multistart=-1"], REFUSED),
    (["ik.tol=abc"], REFUSED),
    (["+ik.tolerance=1e-9"], REFUSED),
    (["ik.constraints=[{type: wall}]"], REFUSED),
    (["ik.constraints=[{type: plane, link: 9, point: [0,0,0], normal: [0,0,1]}]"], REFUSED),
    (["ik.constraints=[{type: hook, function: 'os:system'}]"], REFUSED),
    (["ik.constraints=[{type: hook, function: 'tests.ik_hooks:elbow_above'}]"], REFUSED),
    (["ik._target_=builtins.open"], REFUSED),
    # rates
    (["rates.backend=gurobi"], REFUSED),
    (["rates.regularization=-1"], REFUSED),
    (["rates.dt=0"], REFUSED),
    (["rates.secondary=best"], REFUSED),
    (["rates.speed_limit=0.02"], REFUSED),
    (["rates.linear_rows=[{a: [1,2], b: 1}]"], REFUSED),
    (["+rates.bakend=daqp"], REFUSED),
    (["rates._target_=shutil.copyfile"], REFUSED),
    # linear solver, reduction
    (["linsolver.ordering=amd"], REFUSED),
    (["linsolver.pivot_tol=abc"], REFUSED),
    (["linsolver._target_=os.remove"], REFUSED),
    (["reduction=guyan", "reduction.n_retained=0"], REFUSED),
    (["reduction=guyan", "reduction.n_retained=[8,-1]"], REFUSED),
    (["reduction=guyan", "reduction.selection=best"], REFUSED),
    (["reduction=cms", "reduction.n_modes=-1"], REFUSED),
    # structure
    (["structure=t3r4"], REFUSED),
    (["structure.supports.shoulder=bogus"], REFUSED),
    (["structure.members.0.n_elements=0"], REFUSED),
    (["structure.members.0.section=nosuch"], REFUSED),
    (["structure.members.0.material=unobtainium"], REFUSED),
    (["structure.materials.steel.E=-1"], REFUSED),
    (["structure.nodes.tip.link=9"], REFUSED),
    (["structure.tip=nowhere"], REFUSED),
    (["+structure.suports={shoulder: all}"], REFUSED),
    (["structure.supports=null"], REFUSED),
    (["+structure.releases={elbow: [rz]}"], REFUSED),
    (["structure=generated", "structure.joint_stiffness=[1,2]"], REFUSED),
    # stage options and budgets
    (["stages=[]"], REFUSED),
    (["stages=[task,bogus]"], REFUSED),
    (["stages=[constrained]"], REFUSED),
    (["transient.dt=0"], REFUSED),
    (["transient.gamma=0.3"], REFUSED),
    (["transient.beta=0"], REFUSED),
    (["transient.n_steps=100000"], REFUSED),
    (["transient.initial=moving"], REFUSED),
    (["transient.damping=[[1,0.02]]"], REFUSED),
    (["modal.n_modes=0"], REFUSED),
    (["+modal.n_mode=4"], REFUSED),
    (["limits.max_samples=10"], REFUSED),
    (["+stage=[task]"], REFUSED),
    (["allow_unreachable=maybe"], REFUSED),
]

def _outcome(overrides: list[str], tmp_path) -> tuple[str, str]:
    try:
        cfg = compose_config(["robot=t3r3", "task=plate", "progress=false", *overrides])
    except (HydraException, OmegaConfBaseException, ConfigError) as exc:  # refused composing
        return REFUSED, str(exc)
    try:
        plan = make_plan(cfg)
    except ConfigError as exc:
        return REFUSED, str(exc)
    result = run_plan(plan, cfg, tmp_path / "run")
    return result.status, result.summary


def _param(overrides, expected):
    return pytest.param(overrides, expected, id=" ".join(overrides))


@pytest.mark.parametrize("overrides, expected", [_param(*c) for c in CASES])
def test_bad_input_is_never_a_silent_wrong_result(overrides, expected, tmp_path):
    status, message = _outcome(overrides, tmp_path)
    assert status == expected, message
    assert message  # every refusal or partial result says why


def test_the_audit_covers_every_input_class():
    assert len(CASES) >= 60
    prefixes = {o[0].lstrip("+").split(".")[0].split("=")[0] for o, _ in CASES}
    assert {"robot", "task", "ik", "rates", "linsolver", "reduction", "structure", "stages",
            "transient", "modal", "limits"} <= prefixes


# Issue 19: each input mistake that used to end in a traceback, a failed stage (exit 1) or a
# silent acceptance is refused by the plan, with the key, the bad value and what is accepted.
# "{urdf}" is the folder of the URDF files below.
URDF_NO_JOINT = """<robot name="nomove"><link name="base"/><link name="l1"/><link name="tool"/>
<joint name="j1" type="fixed"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.5"/></joint>
<joint name="j2" type="fixed"><parent link="l1"/><child link="tool"/><origin xyz="0.5 0 0"/></joint>
</robot>"""
URDF_ONE_LINK = """<robot name="single"><link name="base"/></robot>"""
URDF_SWAPPED = """<robot name="swapped"><link name="base"/><link name="l1"/><link name="l2"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.5"/>
<axis xyz="0 0 1"/><limit lower="1.0" upper="-1.0" effort="10" velocity="1"/></joint>
<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.5"/>
<axis xyz="0 1 0"/><limit lower="-1.0" upper="1.0" effort="10" velocity="1"/></joint></robot>"""
URDF_ZERO_AXIS = URDF_SWAPPED.replace('lower="1.0" upper="-1.0"', 'lower="-1.0" upper="1.0"')
URDFS = {"nomove.urdf": URDF_NO_JOINT, "single.urdf": URDF_ONE_LINK, "swapped.urdf": URDF_SWAPPED,
         **{f"zero_{kind}.urdf": URDF_ZERO_AXIS.replace('type="revolute"', f'type="{kind}"', 1)
            .replace('<axis xyz="0 0 1"/>', '<axis xyz="0 0 0"/>')
            for kind in ("revolute", "continuous", "prismatic")}}
URDF_POSE = ["task=pose", "task.position=[0.5,0,0.5]", "stages=[task,kinematics]"]

ISSUE_19 = {
    # tracebacks before
    "lower-text": (["robot.lower=abc"], ["robot.lower", "'abc'", "6 numbers"]),
    "member-link-text": (["structure.members.0.link=abc"],
                         ["structure.members[0] (upper_arm).link", "'abc'", "integer ≥ 0"]),
    "hollow-inner-text": (["structure=lattice_boom", "structure.sections.chord.inner=abc"],
                          ["structure.sections.chord.inner", "'abc'"]),
    "hollow-inner-null": (["structure=lattice_boom", "structure.sections.chord.inner=null"],
                          ["structure.sections.chord.inner", "null"]),
    "urdf-no-movable-joint": (["robot=urdf", "robot.source={urdf}/nomove.urdf", *URDF_POSE],
                              ["robot.source", "nomove.urdf", "no movable joint"]),
    "urdf-single-link": (["robot=urdf", "robot.source={urdf}/single.urdf", *URDF_POSE],
                         ["robot.source", "single.urdf", "no movable joint"]),
    # exit 1 from a stage before
    "dt-longer-than-task": (["transient.dt=10"], ["transient.dt=10", "longer than the task",
                                                   "<= 1.416"]),
    "damping-mode-beyond-dof": (["transient.damping={modes:[1,1000],ratios:[0.02,0.02]}"],
                                ["transient.damping", "1000", "66 free DOF", "1…66"]),
    "load-fit-degree": (["transient.load_fit_degree=50"],
                        ["transient.load_fit_degree=50", "0…9"]),
    "guyan-size": (["reduction=guyan", "reduction.n_retained=1000"],
                   ["reduction.n_retained=1000", "66 free DOF", "1…66"]),
    "cms-size": (["reduction=cms", "reduction.n_retained=1000"],
                 ["reduction.n_retained=1000", "1…66"]),
    "cms-modes-beyond-size": (["reduction=cms", "reduction.n_modes=20"],
                              ["reduction.n_modes=20", "between 0 and 8"]),
    "ik-weights-length": (["ik.weights=[1,2]"], ["ik.weights", "shape 6", "[1, 2]"]),
    "refine-below-one": (["structure.refine=0.5"], ["structure.refine", "0.5", "integer ≥ 1"]),
    # accepted silently before
    "refine-fraction": (["structure.refine=1.7"], ["structure.refine", "1.7", "integer ≥ 1"]),
    "pivot-tol-negative": (["linsolver.pivot_tol=-1"], ["linsolver.pivot_tol", "-1", "[0, 1)"]),
    "rank-tol-one": (["linsolver=qr", "linsolver.rank_tol=1"], ["linsolver.rank_tol", "[0, 1)"]),
    "ik-weights-negative": (["ik.weights=[-1,1,1,1,1,1]"], ["ik.weights", "> 0", "-1"]),
    "joint-names-duplicate": (["robot.joint_names=[a,a,b,c,d,e]"],
                              ["robot.joint_names", "'a'", "joints 1 and 2"]),
    "ik-max-iter-zero": (["ik.max_iter=0"], ["ik.max_iter", "≥ 1", "got 0"]),
    "lsm-max-iter-zero": (["ik=lsm", "ik.max_iter=0"], ["ik.max_iter", "≥ 1"]),
    "urdf-lower-above-upper": (["robot=urdf", "robot.source={urdf}/swapped.urdf", *URDF_POSE],
                               ["swapped.urdf", "'j1'", "lower limit 1 > upper limit -1"]),
    # a joint that would never move, accepted silently before (a continuous one: a NaN axis)
    **{f"urdf-zero-axis-{kind}": (["robot=urdf", f"robot.source={{urdf}}/zero_{kind}.urdf",
                                   *URDF_POSE], [f"zero_{kind}.urdf", "'j1'", "zero <axis>"])
       for kind in ("revolute", "continuous", "prismatic")},
    # a model the transient cannot start (massless joint coordinates of the wrist springs)
    "stated-stiffness-singular-mass": (
        ["structure=generated", "structure.joint_stiffness=stated"],
        ["transient", "mass matrix", "singular", "3 of its 72", "stages=[task, kinematics, "
         "modal]"]),
    # sizes checked before anything is built
    "lattice-bays": (["structure=lattice_boom", "structure.n_bays=2000000"],
                     ["8,000,004 nodes", "n_bays=2000000", "limits.max_free_dofs=300,000"]),
    "element-length": (["robot=puma560", "structure=generated",
                        "structure.links={default:{element_length:1e-6}}"],
                       ["element_length", "1,010,921 nodes", "limits.max_free_dofs=300,000"]),
    "element-length-denormal": (["robot=puma560", "structure=generated",
                                 "structure.links={default:{element_length:1e-320}}"],
                                ["structure.links.link2.element_length", "1e-320"]),
}


@pytest.fixture(scope="module")
def urdf_dir(tmp_path_factory):
    folder = tmp_path_factory.mktemp("urdf")
    for name, text in URDFS.items():
        (folder / name).write_text(text)
    return folder


def plan_refusal(overrides: list[str]) -> str:
    """The ConfigError message of the plan of ``overrides`` (t3r3, plate unless overridden);
    fails the test when the plan accepts them."""
    cfg = compose_config(["robot=t3r3", "task=plate", "progress=false", *overrides])
    with pytest.raises(ConfigError) as err:
        make_plan(cfg)
    return str(err.value)


@pytest.mark.parametrize("name", list(ISSUE_19))
def test_issue_19_mistake_is_refused_by_the_plan(name, urdf_dir):
    overrides, fragments = ISSUE_19[name]
    message = plan_refusal([o.replace("{urdf}", str(urdf_dir)) for o in overrides])
    assert "\n" not in message.strip(), message
    for fragment in fragments:
        assert fragment in message, message


@pytest.mark.parametrize("overrides", [
    ["structure.refine=2"], ["transient.load_fit_degree=9"], ["ik.weights=[1,2,1,1,1,1]"],
    ["reduction=guyan", "reduction.n_retained=66"], ["linsolver.pivot_tol=0"],
    ["structure=generated", "structure.joint_stiffness=stated", "stages=[task,kinematics,modal]"],
], ids=" ".join)
def test_values_at_the_edge_of_the_accepted_range_still_plan(overrides):
    """The refusals above are sharp: the nearest accepted values plan (the stated stiffness
    without the transient, whose modal stage leaves massless motions out)."""
    make_plan(compose_config(["robot=t3r3", "task=plate", "progress=false", *overrides]))


def test_singular_mass_refusal_agrees_with_newmark():
    """The plan's verdict is Newmark's own: with the stated stiffness the mass matrix at the
    seed has a zero eigenvalue (numpy) and the run's linear solver cannot factorise it (the
    first step solves M a0 = F - K u0); with rigid joints M is regular and factorises."""
    import numpy as np

    from flexarm.pipeline.errors import SolverError
    from flexarm.pipeline.fe.assembly import fe_model
    from flexarm.pipeline.registry import instantiate_plugin

    base = ["robot=t3r3", "task=plate", "progress=false", "structure=generated",
            "stages=[task,kinematics,modal]"]
    for stiffness, singular in (("stated", True), ("null", False)):
        cfg = compose_config([*base, f"structure.joint_stiffness={stiffness}"])
        plan = make_plan(cfg)
        M = fe_model(plan.structure).assemble(plan.tracking.seed).M
        eig = np.linalg.eigvalsh(M.toarray())
        assert (eig[0] < 1e-12 * eig[-1]) == singular, eig[:4]
        solver = instantiate_plugin("linsolver", cfg["linsolver"])
        if singular:
            with pytest.raises(SolverError):
                solver.factorize(M)
        else:
            solver.factorize(M)


@pytest.mark.parametrize("name", ["lattice-bays", "element-length"])
def test_oversized_mesh_is_refused_before_it_is_built(name):
    """The size check runs on counts, not on a built mesh: the refused plan allocates a few
    MB at most (the 2 000 000-bay boom used to take 3 GB)."""
    import tracemalloc

    cfg = compose_config(["robot=t3r3", "task=plate", "progress=false", *ISSUE_19[name][0]])
    tracemalloc.start()
    try:
        with pytest.raises(ConfigError):
            make_plan(cfg)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 50e6, peak


def test_lattice_node_count_matches_the_built_mesh():
    """lattice_nodes (the pre-build estimate) equals the node count of the built boom."""
    from flexarm.pipeline.fe.lattice import LatticeSpec, lattice_nodes, lattice_structure_from_config
    from flexarm.pipeline.schema import parse

    cfg = compose_config(["structure=lattice_boom"])["structure"]
    for change in ({"n_bays": 3}, {"n_bays": 2, "cells": 2}, {"n_bays": 2, "refine": 3},
                   {"n_bays": 2, "cells": 3, "refine": 2}):
        c = {**cfg, **change}
        built = lattice_structure_from_config(c)
        assert lattice_nodes(parse(LatticeSpec, c, "structure")) == built.n_nodes, change


def test_dense_linear_solver_on_a_large_model_is_refused_by_its_memory():
    """linsolver=cholesky factorises a dense n × n copy: 8·48 024² B ≈ 18.5 GB for a 2000-bay
    boom is refused (limits.max_memory_gb = 8); the same model with the sparse skyline solver,
    or without the transient, is within the budget."""
    boom = ["structure=lattice_boom", "structure.n_bays=2000"]
    message = plan_refusal([*boom, "linsolver=cholesky"])
    assert "linsolver=cholesky" in message and "18.5 GB" in message, message
    assert "48,024-DOF" in message and "skyline_ldlt" in message, message
    from flexarm.pipeline.budget import linsolver_gb

    plan = make_plan(compose_config(["robot=t3r3", "task=plate", "progress=false",
                                     "structure=lattice_boom", "structure.n_bays=100",
                                     "linsolver=cholesky"]))
    dofs = 6 * plan.structure.n_nodes
    assert linsolver_gb(plan, dofs) == pytest.approx(8 * dofs**2 / 1e9)
    assert linsolver_gb(make_plan(compose_config(["robot=t3r3", "task=plate", "progress=false",
                                                  "structure=lattice_boom"])), dofs) == 0.0
