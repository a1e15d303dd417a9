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
    except (HydraException, OmegaConfBaseException) as exc:  # refused by Hydra's composition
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
