"""Plugins that live outside the repository, of every kind (ik, rates, linsolver, reduction).

- A small external package registers one plugin of each kind through the ``flexarm.plugins``
  entry-point group; one command line selects all four and the job completes, each result
  checked against the built-in computation it replaces.
- A YAML on Hydra's search path selects an entry-point class with its own arguments.
- A broken third-party plugin (its import raises) and a malformed entry-point name fail only
  the runs that select them; every other run is unaffected.
- Adding a plugin is one module plus one config: a copy of a built-in plugin of each kind under
  a new name — once as a YAML in a copy of ``configs/``, once as an entry point — is run by that
  kind's conformance suite with no other file touched.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np
import pytest
import yaml

from .test_cli import flexarm

ROOT = Path(__file__).resolve().parents[1]

PLUGIN_CODE = '''
"""An external plugin package: one small plugin of each kind."""
import numpy as np
import scipy.linalg as sla
from scipy.optimize import lsq_linear

from flexarm.pipeline.protocols import IKResult, RateResult, ReducedModel
from flexarm.pipeline.robot import kinematics as kin


def _dense(A):
    return A.toarray() if hasattr(A, "toarray") else np.asarray(A, dtype=float)


class DampedLeastSquares:
    """Position IK: damped least squares on the tool position."""
    flexarm_defaults = {"damping": 1e-9}

    def __init__(self, damping=1e-9, max_iter=200, tol=1e-10):
        self.damping, self.max_iter, self.tol = damping, max_iter, tol

    def solve(self, robot, target, q_start, q_previous=None):
        data = kin.make_data(robot)
        q = np.array(q_start, dtype=float)
        for it in range(self.max_iter):
            err = target.position - kin.tool_pose(robot, data, q)[:3, 3]
            if np.linalg.norm(err) < self.tol:
                return IKResult(q, True, float(np.linalg.norm(err)), it, "converged (external dls)")
            jac = kin.tool_jacobian(robot, data, q)[:3]
            q = q + jac.T @ np.linalg.solve(jac @ jac.T + self.damping * np.eye(3), err)
        return IKResult(q, False, float(np.linalg.norm(err)), self.max_iter, "external dls failed")


class BoundedLeastSquares:
    """Rates: min |J x - b| within the bounds (SciPy's lsq_linear); general rows only checked."""

    def solve(self, problem):
        res = lsq_linear(problem.J, problem.b, bounds=(problem.lower, problem.upper))
        rows = problem.A_ub.size == 0 or bool(np.all(problem.A_ub @ res.x <= problem.b_ub + 1e-9))
        r = float(np.linalg.norm(problem.J @ res.x - problem.b))
        return RateResult(res.x, bool(res.success) and rows, r, int(res.nit), "external lsq")


class _LU:
    def __init__(self, A):
        self.lu = sla.lu_factor(_dense(A))

    def solve(self, b):
        return sla.lu_solve(self.lu, b)


class DenseLU:
    """Linear solver: LAPACK's dense LU."""

    def factorize(self, A):
        return _LU(A)


class ModalTruncation:
    """Reduction: the n_retained lowest undamped modes, T = Phi (N, n_retained)."""
    flexarm_defaults = {"n_retained": 6}

    def __init__(self, n_retained=6):
        self.n_retained = n_retained

    def reduce(self, K, M, interface=None):
        Kd, Md = _dense(K), _dense(M)
        _, phi = sla.eigh(Kd, Md, subset_by_index=[0, self.n_retained - 1])
        return ReducedModel(phi, phi.T @ Kd @ phi, phi.T @ Md @ phi, np.zeros(0, dtype=int))
'''
ENTRY_POINTS = {"ik.ext_dls": "flexarm_extplug:DampedLeastSquares",
                "rates.ext_lsq": "flexarm_extplug:BoundedLeastSquares",
                "linsolver.ext_lu": "flexarm_extplug:DenseLU",
                "reduction.ext_modal": "flexarm_extplug:ModalTruncation"}


def install(site: Path, dist: str, modules: dict[str, str], entry_points: dict[str, str]) -> None:
    """Install a package into ``site`` as pip would: its modules and a dist-info folder."""
    for rel, text in modules.items():
        path = site / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    info = site / f"{dist}-0.1.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(
        "[flexarm.plugins]\n" + "".join(f"{k} = {v}\n" for k, v in entry_points.items()))


@pytest.fixture()
def plugin_dir(tmp_path):
    install(tmp_path / "site", "flexarm_extplug", {"flexarm_extplug/__init__.py": PLUGIN_CODE},
            ENTRY_POINTS)
    conf = tmp_path / "conf" / "ik"
    conf.mkdir(parents=True)
    (conf / "ext_yaml.yaml").write_text(textwrap.dedent("""\
        _target_: flexarm_extplug.DampedLeastSquares
        damping: 1.0e-9
        """))
    return tmp_path


POSE = ["robot=t3r3", "task=pose", "task.position=[2.0,0.25,0.5]", "stages=[task,kinematics]"]
EXTERNAL = ["ik=ext_dls", "rates=ext_lsq", "linsolver=ext_lu", "reduction=ext_modal"]


@pytest.mark.slow
def test_external_plugins_of_every_kind_run_one_job(plugin_dir):
    """robot=t3r3 task=plate with the four external plugins: the IK converges, the rates solve
    J q̇ = ẋ, the modal truncation reproduces the modal stage's frequencies (exact modes), and
    the dense LU gives the transient of the built-in skyline LDLᵀ (the same linear systems)."""
    env = {"PYTHONPATH": str(plugin_dir / "site")}
    job = ["robot=t3r3", "task=plate", *EXTERNAL]
    res = flexarm(plugin_dir, *job, env=env)
    assert res.returncode == 0, res.stderr
    (plugin_dir / "ref").mkdir()
    ref = flexarm(plugin_dir / "ref", *[a for a in job if a != "linsolver=ext_lu"], env=env)
    assert ref.returncode == 0, ref.stderr
    with h5py.File(plugin_dir / "run" / "result.h5") as f, \
            h5py.File(plugin_dir / "ref" / "run" / "result.h5") as g:
        assert f.attrs["status"] == "complete"
        assert all("external dls" in m.decode() for m in f["/kinematics/messages"][()])
        assert f["/kinematics/residual"][()].max() < 1e-10
        assert f["/kinematics/rates_success"][()].all()
        assert f["/kinematics/residual_velocity"][()].max() < 1e-9
        np.testing.assert_allclose(f["/reduction/ext_modal/frequencies_hz"][0],
                                   f["/modal/frequencies_hz"][0], rtol=1e-9)
        tip, tip_ref = f["/transient/tip_displacement"][()], g["/transient/tip_displacement"][()]
        assert np.abs(tip_ref).max() > 0
        np.testing.assert_allclose(tip, tip_ref, rtol=0, atol=1e-9 * np.abs(tip_ref).max())


def test_yaml_on_the_search_path_selects_an_entry_point_class(plugin_dir):
    res = flexarm(plugin_dir, *POSE, "ik=ext_yaml",
                  f"hydra.searchpath=[file://{plugin_dir / 'conf'}]",
                  env={"PYTHONPATH": str(plugin_dir / "site")})
    assert res.returncode == 0, res.stderr
    with h5py.File(plugin_dir / "run" / "result.h5") as f:
        assert f.attrs["status"] == "complete"
        assert bool(f["/kinematics/success"][0])
        assert "external dls" in f["/kinematics/messages"][0].decode()
        assert f["/kinematics/residual"][0] < 1e-10


def test_unknown_target_lists_available_plugins(plugin_dir):
    conf = plugin_dir / "conf" / "ik" / "broken.yaml"
    conf.write_text("_target_: flexarm_extplug.NoSuchClass\n")
    res = flexarm(plugin_dir, *POSE, "ik=broken", f"hydra.searchpath=[file://{plugin_dir / 'conf'}]",
                  env={"PYTHONPATH": str(plugin_dir / "site")})
    assert res.returncode == 2
    assert "Available ik plugins" in res.stderr and "sla" in res.stderr


def test_broken_third_party_plugin_fails_only_the_runs_selecting_it(tmp_path):
    site = tmp_path / "site"
    install(site, "flexarm_broken", {"flexarm_broken.py": "raise RuntimeError('half-installed')\n"},
            {"rates.broken": "flexarm_broken:Solver", "nokind": "flexarm_broken:Other"})
    env = {"PYTHONPATH": str(site)}
    fine = flexarm(tmp_path, *POSE, env=env)
    assert fine.returncode == 0, fine.stderr
    (tmp_path / "second").mkdir()
    chosen = flexarm(tmp_path / "second", "robot=t3r3", "task=plate", "stages=[task,kinematics]",
                     "rates=broken", env=env)
    assert chosen.returncode == 2, chosen.stderr
    errors = [ln for ln in chosen.stderr.splitlines() if ln.startswith("flexarm: error:")]
    assert len(errors) == 1, chosen.stderr
    assert "rates.broken" in errors[0] and "RuntimeError: half-installed" in errors[0]
    assert not (tmp_path / "second" / "run").exists()


#: the built-in plugin copied for each kind, and a test of its conformance suite that must run
#: (the rates copy is an L1 solver: its class's declared traits, not its name, pick the oracle)
COPIED = {"ik": ("lsm", "test_conformance_ik.py", "test_fk_of_solution_is_the_target"),
          "rates": ("simplex", "test_conformance_rates.py",
                    "test_redundant_system_gives_the_solution_its_objective_selects"),
          "linsolver": ("ldlt", "test_linsolver_conformance.py", "test_spec_example_exact"),
          "reduction": ("guyan", "test_reduction_conformance.py",
                        "test_ritz_projection_with_upper_bound_frequencies")}
DRIVER = """
import sys
from pathlib import Path
from flexarm.pipeline import registry
registry.CONFIG_DIR = Path(sys.argv[1])   # the copy of configs/ with the new YAML files
registry.refresh()
import pytest
sys.exit(pytest.main(sys.argv[2:]))
"""


@pytest.mark.slow
def test_a_copied_plugin_of_every_kind_is_run_by_its_conformance_suite(tmp_path):
    """Per kind, the module of a built-in plugin copied into a new package; registered once as
    ``copy_<name>`` by a YAML in a copy of configs/ and once as ``ep_<name>`` by an entry point
    (its YAML arguments as ``flexarm_defaults``). Each conformance suite runs both, and passes."""
    configs, site = tmp_path / "configs", tmp_path / "site"
    shutil.copytree(ROOT / "configs", configs)
    modules, entry_points = {"flexarm_copies/__init__.py": ""}, {}
    for kind, (name, _, _) in COPIED.items():
        node = yaml.safe_load((ROOT / "configs" / kind / f"{name}.yaml").read_text())
        module, cls = node.pop("_target_").rsplit(".", 1)
        source = (ROOT / Path(*module.split(".")[1:])).with_suffix(".py").read_text()
        modules[f"flexarm_copies/{kind}_{name}.py"] = \
            f"{source}\n\n{cls}.flexarm_defaults = {node!r}\n"
        (configs / kind / f"copy_{name}.yaml").write_text(
            yaml.safe_dump({"_target_": f"flexarm_copies.{kind}_{name}.{cls}", **node}))
        entry_points[f"{kind}.ep_{name}"] = f"flexarm_copies.{kind}_{name}:{cls}"
    install(site, "flexarm_copies", modules, entry_points)
    report = tmp_path / "report.xml"
    selected = " or ".join(f"copy_{n} or ep_{n}" for n, _, _ in COPIED.values())
    files = [f"tests/{f}" for _, f, _ in COPIED.values()]
    res = subprocess.run([sys.executable, "-c", DRIVER, str(configs), *files, "-k", selected,
                          "-p", "no:cacheprovider", f"--junitxml={report}", "-q"],
                         cwd=ROOT, capture_output=True, text=True, timeout=1800,
                         env={**os.environ, "PYTHONPATH": str(site)})
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr[-2000:]
    ran: dict[str, set[str]] = {}
    for case in ET.parse(report).iter("testcase"):
        assert case.find("skipped") is None, case.attrib
        test, _, params = case.attrib["name"].partition("[")
        for copy in {p for p in params.rstrip("]").split("-") if p.startswith(("copy_", "ep_"))}:
            ran.setdefault(copy, set()).add(test)
    for kind, (name, _, contract) in COPIED.items():
        assert contract in ran.get(f"copy_{name}", ()), (kind, ran)
        assert ran[f"copy_{name}"] == ran[f"ep_{name}"], kind
