"""One contract for every user mistake (docs/configs.md, "Mistakes"): exit code 2, ONE message
naming the key and the bad value (and what is accepted), no traceback, no run folder — and a bug
inside a stage exits 1 with ``status=failed`` and the full traceback in the run's log.

The real ``flexarm`` entry point (:func:`flexarm.pipeline.cli.main`) runs every case, each in a
process of its own (working directory, argv, stdout and stderr files, exit code) forked from one
that imported flexarm once (tests/_forked_cli.py).
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import h5py
import numpy as np
import pytest

from ._forked_cli import FORKED

ROOT = Path(__file__).resolve().parents[1]
SCHEMAS = pytest.mark.xfail(reason="needs strict schemas (lead)", strict=False)

# id -> (overrides, fragments the one message must contain); "{conf}" is the folder of the
# user config files below (on Hydra's search path through hydra.searchpath).
MISTAKES: dict[str, tuple[list[str], list[str]]] = {
    # unknown group options (with "did you mean")
    "robot-option": (["robot=puma650"], ["robot=puma650", "Did you mean puma560", "t3r3"]),
    "task-option": (["task=plat"], ["task=plat", "Did you mean plate", "stepped_shaft"]),
    "ik-option": (["ik=slaa"], ["ik=slaa", "Did you mean sla", "lsm"]),
    "rates-option": (["rates=qpp"], ["rates=qpp", "Did you mean qp", "simplex"]),
    "linsolver-option": (["linsolver=skyline"], ["linsolver=skyline", "skyline_ldlt", "cholesky"]),
    "reduction-option": (["reduction=guyon"], ["reduction=guyon", "Did you mean guyan", "cms"]),
    "structure-option": (["structure=cantilevr"], ["structure=cantilevr", "Did you mean cantilever"]),
    "experiment-option": (["experiment=fig_9_9"], ["experiment=fig_9_9", "table_3_6"]),
    "launcher-option": (["hydra/launcher=joblibb"], ["hydra/launcher=joblibb", "Did you mean joblib"]),
    "logging-option": (["hydra/job_logging=colour"], ["hydra/job_logging=colour", "default"]),
    "sweep-option": (["-m", "robot=t3r3,puma650"], ["robot=puma650", "Did you mean puma560"]),
    "qp-backend": (["rates.backend=osqpp"], ["osqpp", "osqp"]),
    "urdf-model": (["robot=urdf", "robot.source=example_robot_data:ur55"], ["ur55", "ur5"]),
    "urdf-file": (["robot=urdf", "robot.source=/nonexistent/arm.urdf"],
                  ["/nonexistent/arm.urdf", "does not exist"]),
    # unknown or misspelled keys
    "robot-key": (["robot.nme=x"], ["robot.nme=x", "Did you mean name", "joint_types"]),
    "task-key": (["task=pose", "task.postion=[1,2,3]"], ["task.postion", "Did you mean position"]),
    "ik-key": (["ik.sed=[0,0,0,0,0,0]"], ["ik.sed", "Did you mean seed"]),
    "rates-key": (["rates.backnd=osqp"], ["rates.backnd", "Did you mean backend"]),
    "reduction-key": (["reduction=guyan", "reduction.n_retaned=8"],
                      ["reduction.n_retaned", "Did you mean n_retained"]),
    "modal-key": (["modal.nmodes=3"], ["modal.nmodes", "Did you mean n_modes"]),
    "transient-key": (["transient.dtt=0.01"], ["transient.dtt", "Did you mean dt"]),
    "root-key": (["stage=[task]"], ["stage=[task]", "Did you mean stages"]),
    "root-key-added": (["+stage=[task]"], ["+stage=[task]", "Did you mean stages"]),
    "root-flag-added": (["+allow_unreachabel=true"], ["allow_unreachabel", "allow_unreachable"]),
    "plus-existing": (["+allow_unreachable=true"], ["+allow_unreachable", "allow_unreachable=VALUE"]),
    "delete-missing": (["~robot.nosuch"], ["robot.nosuch", "no such key"]),
    "ik-key-added": (["+ik.sed=[0,0,0,0,0,0]"], ["sed"]),
    "robot-key-added": (["+robot.nme=x"], ["nme"]),
    "modal-key-added": (["+modal.nmodes=3"], ["nmodes"]),
    "transient-key-added": (["+transient.dtt=0.1"], ["dtt"]),
    "parse": (["task.position=[1,2"], ["task.position=[1,2"]),
    "no-equals": (["robot"], ["'robot'"]),
    # wrong types
    "modal-type": (["modal.n_modes=abc"], ["modal.n_modes", "abc"]),
    "steps-type": (["transient.n_steps=2.5"], ["transient.n_steps", "2.5"]),
    "position-type": (["task=pose", "task.position=abc"], ["task.position", "abc"]),
    "multistart-type": (["ik.multistart=-1"], ["ik.multistart", "-1"]),
    "stop-type": (["ik.stop_on_failure=maybe"], ["ik.stop_on_failure", "maybe"]),
    "progress-type": (["progress=sometimes"], ["progress", "sometimes", "true or false"]),
    "unreachable-type": (["allow_unreachable=maybe"], ["allow_unreachable", "maybe"]),
    "position-shape": (["task=pose", "task.position=[1,2]"], ["task.position"]),
    "seed-shape": (["ik.seed=[1,2]"], ["ik.seed", "shape 6"]),
    "dh-row": (["robot.dh=[[0,1,0],[0,1,0,0]]", "robot.joint_types=[R,R]", "robot.lower=null",
                "robot.upper=null", "robot.max_velocity=null", "robot.max_acceleration=null",
                "robot.joint_names=null"], ["robot.dh[0]", "expected 4 numbers"]),
    # impossible values
    "dt-negative": (["transient.dt=-1"], ["transient.dt", "-1"]),
    "gamma": (["transient.gamma=0.3"], ["transient.gamma", "0.3", "0.5"]),
    "n-modes-zero": (["modal.n_modes=0"], ["modal.n_modes", "0"]),
    "n-retained-zero": (["reduction=guyan", "reduction.n_retained=0"], ["reduction.n_retained", "0"]),
    "initial": (["transient.initial=hot"], ["transient.initial", "hot"]),
    "nan": (["task=pose", "task.position=[nan,0,0]"], ["task.position", "NaN"]),
    "stage-unknown": (["stages=[task,bogus]"], ["bogus", "kinematics"]),
    "stage-without-input": (["stages=[constrained]"], ["constrained.constraints", "at least one"]),
    "stage-unsupported": (["task=pose", "stages=[transient]"], ["transient", "timed task"]),
    # unreachable targets (the suggested option works as written)
    "pose-out-of-reach": (["task=pose", "task.position=[5,0,0]"],
                          ["out of the reach of robot t3r3", "[5.0, 0.0, 0.0]"]),
    "puma-out-of-reach": (["robot=puma560", "task=pose", "task.position=[0,0,3]"],
                          ["out of the reach of robot puma560"]),
    "grid-out-of-reach": (["task=grid", "task.x=[1.0,9.0]"], ["out of the reach", "9.0"]),
    # config files of the user's own (hydra.searchpath)
    "file-robot-dh": (["hydra.searchpath=[file://{conf}]", "robot=bad_dh", "task=pose"],
                      ["robot.dh[1]", "expected 4 numbers"]),
    "file-task-key": (["hydra.searchpath=[file://{conf}]", "task=bad_pose"], ["positon"]),
    "file-ik-target": (["hydra.searchpath=[file://{conf}]", "ik=bad_target"],
                       ["my_missing_package", "sla"]),
    "file-rates-backend": (["hydra.searchpath=[file://{conf}]", "rates=bad_backend"], ["nosuch"]),
    "file-linsolver-target": (["hydra.searchpath=[file://{conf}]", "linsolver=bad_target"],
                              ["NoSuchSolver", "skyline_ldlt"]),
    "file-structure-key": (["hydra.searchpath=[file://{conf}]", "structure=bad_keys"], ["suports"]),
    "run-dir-is-a-file": (["hydra.run.dir={conf}/robot/bad_dh.yaml/run"], ["bad_dh.yaml", "is a file"]),
    "file-reduction-value": (["hydra.searchpath=[file://{conf}]", "reduction=bad_size"],
                             ["reduction.n_retained", "-3"]),
    # issue 19 (every case in-process in tests/test_bad_inputs.py; these through the CLI)
    "lower-text": (["robot.lower=abc"], ["robot.lower", "'abc'"]),
    "refine-fraction": (["structure.refine=1.7"], ["structure.refine", "1.7", "integer ≥ 1"]),
    "dt-longer-than-task": (["transient.dt=10"], ["transient.dt=10", "longer than the task"]),
    "lattice-bays": (["structure=lattice_boom", "structure.n_bays=2000000"],
                     ["n_bays=2000000", "limits.max_free_dofs"]),
    "stated-stiffness-singular-mass": (["structure=generated", "structure.joint_stiffness=stated"],
                                       ["mass matrix", "singular"]),
}
NEEDS_SCHEMAS: set[str] = set()  # cases waiting for a stricter plan (xfail); none left

USER_FILES = {
    "robot/bad_dh.yaml": """\
        name: bad_dh
        convention: standard
        joint_types: RR
        dh: [[0, 1, 0, 0], [0, 1, 0]]
        """,
    "task/bad_pose.yaml": "name: pose\npositon: [2.0, 0.1, 0.5]\nposition: [2.0, 0.1, 0.5]\n",
    "ik/bad_target.yaml": "_target_: my_missing_package.Solver\n",
    "rates/bad_backend.yaml": "_target_: flexarm.plugins.rates.qp.QPRateSolver\nbackend: nosuch\n",
    "linsolver/bad_target.yaml": "_target_: flexarm.plugins.linsolver.ldlt.NoSuchSolver\n",
    "reduction/bad_size.yaml": "_target_: flexarm.plugins.reduction.guyan.Guyan\nn_retained: -3\n",
}

# A plugin whose solve() has a bug, and a stage replaced by one that raises: exit 1, not 2.
BUGGY_PLUGIN = '''
class Buggy:
    def solve(self, robot, target, q_start, q_previous=None):
        return [][0]  # IndexError: a bug, not a user mistake
'''

#: a stage replaced by one that raises (run in the case's process before the entry point)
BREAK_STAGE = """
import dataclasses
from flexarm.pipeline import stages

def broken(ctx, plan, data):
    raise ZeroDivisionError("deliberately broken stage")

stages.STAGES[{stage!r}] = dataclasses.replace(stages.STAGES[{stage!r}], run=broken)
"""


def run_cases(tmp: Path, cases: dict[str, dict], env: dict[str, str] | None = None
              ) -> dict[str, dict]:
    """Run each case (``argv``, optional ``break_stage``) through the real entry point, each in
    a process of its own forked from one that imported flexarm once (tests/_forked_cli.py), so
    the table of mistakes costs seconds, not a Python start-up each; ``tmp/site`` holds the
    installed plugin packages of a case, ``env`` is added to every case's environment."""
    out = {}
    for name, case in cases.items():
        cwd = tmp / name
        cwd.mkdir(parents=True, exist_ok=True)
        argv = [a.replace("{conf}", str(tmp / "conf")) for a in case["argv"]]
        argv = [f"hydra.run.dir={cwd / 'run'}", f"hydra.sweep.dir={cwd / 'sweep'}",
                "progress=false", *argv]
        stage = case.get("break_stage")
        res = FORKED.run(argv, cwd, stdout=cwd / "stdout.txt", stderr=cwd / "stderr.txt",
                         env=env, pythonpath=[str(tmp / "site")],
                         setup=BREAK_STAGE.format(stage=stage) if stage else None)
        out[name] = {"code": res.returncode, "stdout": res.stdout, "stderr": res.stderr,
                     "cwd": cwd}
    return out


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory) -> dict[str, dict]:
    tmp = tmp_path_factory.mktemp("mistakes")
    for rel, text in USER_FILES.items():
        path = tmp / "conf" / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text))
    structure = (ROOT / "configs" / "structure" / "t3r3.yaml").read_text()
    (tmp / "conf" / "structure").mkdir(parents=True, exist_ok=True)
    (tmp / "conf" / "structure" / "bad_keys.yaml").write_text(
        structure.replace("supports:", "suports:", 1))
    # the cases the plan does not refuse yet would run a job: keep that job short
    short = {n: ["stages=[task]"] for n in NEEDS_SCHEMAS if n != "file-structure-key"}
    return run_cases(tmp, {name: {"argv": argv + short.get(name, [])}
                           for name, (argv, _) in MISTAKES.items()})


def test_table_is_large_enough():
    assert len(MISTAKES) >= 40


@pytest.mark.parametrize("name", [pytest.param(n, marks=SCHEMAS) if n in NEEDS_SCHEMAS else n
                                  for n in MISTAKES])
def test_mistake_exits_2_with_one_message_and_no_run_folder(outcomes, name):
    res = outcomes[name]
    both = res["stdout"] + res["stderr"]
    assert res["code"] == 2, both[-2000:]
    lines = [ln for ln in res["stderr"].splitlines() if ln.startswith("flexarm: error:")]
    assert len(lines) == 1, both
    message = lines[0]
    for fragment in MISTAKES[name][1]:
        assert fragment in message, message
    assert both.count(message[len("flexarm: error: "):][:60]) == 1, both  # printed once
    assert "Traceback" not in both and "raise " not in both
    left = sorted(p.name for p in res["cwd"].iterdir()) if res["cwd"].is_dir() else []
    assert left == ["stderr.txt", "stdout.txt"], left  # no run folder, nothing else written


def test_suggested_allow_unreachable_works_as_written(tmp_path):
    """A grid with one target in the hole round the T3R3 shoulder (inside the reach sphere, so
    the plan accepts it): the IK marks it, the modal stage is held back and the message says
    ``allow_unreachable=true``; that exact override then runs the modal stage on the rest."""
    grid = ["task=grid", "task.x=[0.2,2.0]", "task.y=[0.0]", "task.z=[0.1]",
            "stages=[task,kinematics,modal]"]
    res = run_cases(tmp_path, {"held": {"argv": grid},
                               "allowed": {"argv": [*grid, "allow_unreachable=true"]}})
    held, allowed = res["held"], res["allowed"]
    assert held["code"] not in (0, 2) and "allow_unreachable=true" in held["stderr"], held
    assert allowed["code"] != 2, allowed["stderr"]
    with h5py.File(allowed["cwd"] / "run" / "result.h5") as f:
        assert list(f["/kinematics/success"][()]) == [False, True]
        assert f["/modal/frequencies_hz"].shape[0] >= 1
    with h5py.File(held["cwd"] / "run" / "result.h5") as f:
        assert "/modal/frequencies_hz" not in f


@pytest.mark.parametrize("how", ["stage", "plugin"])
def test_bug_inside_a_stage_exits_1_with_traceback_in_log(tmp_path, how):
    site = tmp_path / "site"
    site.mkdir()
    (site / "flexarm_buggy.py").write_text(BUGGY_PLUGIN)
    dist = site / "flexarm_buggy-0.1.dist-info"  # an installed plugin package (entry point)
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: flexarm-buggy\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text("[flexarm.plugins]\nik.buggy = flexarm_buggy:Buggy\n")
    pose = ["task=pose", "task.position=[2.0,0.25,0.5]", "stages=[task,kinematics]"]
    case = ({"argv": pose, "break_stage": "task"} if how == "stage" else
            {"argv": [*pose, "ik=buggy"]})
    res = run_cases(tmp_path, {how: case})[how]
    assert res["code"] == 1, res["stdout"] + res["stderr"]
    lines = [ln for ln in res["stderr"].splitlines() if ln.startswith("flexarm: error:")]
    assert len(lines) == 1 and "failed" in lines[0] and "traceback in" in lines[0], res["stderr"]
    assert "Traceback" not in res["stdout"] + res["stderr"]
    run = res["cwd"] / "run"
    log = (run / "flexarm.log").read_text()
    assert "Traceback (most recent call last)" in log
    assert ("ZeroDivisionError: deliberately broken stage" if how == "stage" else "IndexError") in log
    with h5py.File(run / "result.h5") as f:
        assert f.attrs["status"] == "failed"
        assert ("ZeroDivisionError" if how == "stage" else "IndexError") in f.attrs["error"]


def test_reach_bound_holds_for_every_configuration(robots):
    """The bound behind the out-of-reach refusal never refuses a reachable target: no random
    configuration of any built-in robot puts the tool beyond it; for the T3R3 (wrist at the
    forearm tip) it is attained by the stretched arm, L2 + L3."""
    from flexarm.pipeline.robot.reach import reach_sphere as reach_bound
    from flexarm.pipeline.robot import kinematics as kin
    from tests.conftest import random_q

    rng = np.random.default_rng(0)
    for name, robot in robots.items():
        origin, radius = reach_bound(robot)
        data = kin.make_data(robot)
        for _ in range(200):
            tip = kin.tool_pose(robot, data, random_q(robot, rng))[:3, 3]
            assert np.linalg.norm(tip - origin) <= radius * (1 + 1e-12), name
    t3r3 = robots["t3r3"]
    origin, radius = reach_bound(t3r3)
    q = np.zeros(t3r3.n)
    stretched = kin.tool_pose(t3r3, kin.make_data(t3r3), q)[:3, 3]
    assert np.isclose(radius, 1.016 + 1.5113) and np.isclose(np.linalg.norm(stretched - origin), radius)


def test_sweep_checks_every_value_of_every_sweep():
    from flexarm.pipeline.compose import job_overrides

    jobs = job_overrides(["progress=false", "robot=t3r3,puma560", "ik=sla,lsm,complex"])
    assert jobs == [["progress=false", "robot=t3r3", "ik=sla"],
                    ["progress=false", "robot=puma560", "ik=sla"],
                    ["progress=false", "robot=t3r3", "ik=lsm"],
                    ["progress=false", "robot=t3r3", "ik=complex"]]
    assert job_overrides(["robot=t3r3"]) == [["robot=t3r3"]]
    assert job_overrides(["x=interval(0,1)"]) is None  # a sweeper plugin's search space
    assert job_overrides(["robot=glob(*)"]) is None
