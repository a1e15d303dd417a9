"""A plugin package that lives outside the repo is selected from the command line, both through
the ``flexarm.plugins`` entry-point group and through a YAML on Hydra's search path."""

from __future__ import annotations

import textwrap

import h5py
import pytest

from .test_cli import flexarm

PLUGIN_CODE = '''
"""An external position-IK plugin: damped least squares on the tool position."""
import numpy as np
from flexarm.pipeline.protocols import IKResult
from flexarm.pipeline.robot import kinematics as kin


class DampedLeastSquares:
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
'''


@pytest.fixture()
def plugin_dir(tmp_path):
    root = tmp_path / "site"
    pkg = root / "flexarm_extplug"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text(PLUGIN_CODE)
    dist = root / "flexarm_extplug-0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: flexarm-extplug\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text(
        "[flexarm.plugins]\nik.ext_dls = flexarm_extplug:DampedLeastSquares\n")
    conf = tmp_path / "conf" / "ik"
    conf.mkdir(parents=True)
    (conf / "ext_yaml.yaml").write_text(textwrap.dedent("""\
        _target_: flexarm_extplug.DampedLeastSquares
        damping: 1.0e-9
        """))
    return tmp_path


POSE = ["robot=t3r3", "task=pose", "task.position=[2.0,0.25,0.5]", "stages=[task,kinematics]"]


@pytest.mark.parametrize("how", ["entry_point", "searchpath"])
def test_external_ik_plugin_selected_from_command_line(plugin_dir, how):
    env = {"PYTHONPATH": str(plugin_dir / "site")}
    if how == "entry_point":
        res = flexarm(plugin_dir, *POSE, "ik=ext_dls", env=env)
    else:
        res = flexarm(plugin_dir, *POSE, "ik=ext_yaml",
                      f"hydra.searchpath=[file://{plugin_dir / 'conf'}]", env=env)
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
