"""The built wheel installs and works like any Python library, from any working directory.

The wheel is built from a copy of the sources (so nothing lands in the repository), installed
without dependencies into a fresh venv whose only other packages are this venv's (a ``.pth``
adds its site-packages: no network, no re-download), and then, from a temporary working
directory and with no ``PYTHONPATH``: one ``flexarm`` job and the Python API. Checked: outputs
under the working directory, nothing written into site-packages (numba's cache goes to the
user cache folder), no top-level ``pipeline`` or ``plugins``, a compile notice on the first run.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import textwrap
from pathlib import Path

import h5py
import numpy as np
import pytest
from .conftest import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[1]
SOURCES = ("pipeline", "plugins", "configs", "flexarm", "setup.py", "pyproject.toml", "README.md",
           "LICENSE")
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", "*.nbi", "*.nbc", "*.egg-info")

API_SCRIPT = textwrap.dedent('''
    import numpy as np
    import flexarm
    from flexarm.pipeline.robot import kinematics

    robot = flexarm.build_robot("puma560")
    assert robot.n == 6 and robot.name == "puma560"
    track = flexarm.solve_ik("puma560", "stepped_shaft")
    assert bool(np.all(track.success)), track.messages[:3]
    path = flexarm.run(["robot=puma560", "task=stepped_shaft", "stages=[task,kinematics]"],
                       "api_run")
    with flexarm.open_result(path) as res:
        assert res.status == "complete", res.error
        q, target = res["/kinematics/q"], res["/task/position"]
    data = kinematics.make_data(robot)
    tip = np.array([kinematics.tool_pose(robot, data, qk)[:3, 3] for qk in q])
    print("api-ok", path, float(np.abs(tip - target).max()))
''')


def _site_packages(venv: Path) -> Path:
    return venv / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> dict[str, Path]:
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    for name in SOURCES:
        source = ROOT / name
        (shutil.copytree(source, src / name, ignore=IGNORE) if source.is_dir()
         else shutil.copy2(source, src / name))
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", str(src), "--no-deps",
                            "--no-build-isolation", "-w", str(tmp / "dist"), "-q"],
                           capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert build.returncode == 0, build.stderr[-3000:]
    wheel = next((tmp / "dist").glob("flexarm-*.whl"))
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True,
                   timeout=HANG_GUARD_S)
    site = _site_packages(venv)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "NUMBA_CACHE_DIR")}
    install = subprocess.run([sys.executable, "-m", "pip", "--python", str(venv / "bin" / "python"),
                              "install", "--no-deps", "--no-index", str(wheel), "-q"],
                             capture_output=True, text=True, timeout=HANG_GUARD_S, env=env)
    assert install.returncode == 0, install.stderr[-3000:]
    # after the install: pip must not see this venv's editable flexarm
    base = sysconfig.get_paths()["purelib"]  # this venv's packages, minus its editable flexarm
    (site / "_flexarm_test_base.pth").write_text(
        f"import site, sys; site.addsitedir({base!r}); "
        "sys.meta_path[:] = [f for f in sys.meta_path if 'editable' not in str(f)]\n")
    work = tmp / "work"
    work.mkdir()
    env["XDG_CACHE_HOME"] = str(tmp / "cache")  # keep the user's own cache untouched
    return {"venv": venv, "site": site, "work": work, "env": env, "wheel": wheel,
            "cache": tmp / "cache"}


def _files(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


def test_wheel_holds_one_namespace_and_every_config(installed):
    import zipfile

    names = zipfile.ZipFile(installed["wheel"]).namelist()
    assert {n.split("/")[0] for n in names} == {"flexarm", "flexarm-0.1.0.dist-info"}
    yaml_in_repo = {str(p.relative_to(ROOT)) for p in (ROOT / "configs").rglob("*.yaml")}
    assert yaml_in_repo == {n.removeprefix("flexarm/") for n in names if n.endswith(".yaml")}
    assert not [n for n in names if n.endswith((".nbi", ".nbc", ".pyc"))]


@pytest.mark.slow  # ~1 min: the fresh install compiles numba's kernels once (cold cache)
def test_installed_job_and_api_from_a_temporary_directory(installed):
    py, work, env = installed["venv"] / "bin" / "python", installed["work"], installed["env"]
    before = _files(installed["site"] / "flexarm")
    probe = subprocess.run([py, "-c", "import importlib.util as u, flexarm; "
                            "print(flexarm.__file__, u.find_spec('pipeline'), u.find_spec('plugins'))"],
                           cwd=work, env=env, capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert probe.returncode == 0, probe.stderr
    path, spec_pipeline, spec_plugins = probe.stdout.split()
    assert Path(path).is_relative_to(installed["site"]), path
    assert spec_pipeline == "None" and spec_plugins == "None"

    job = subprocess.run([installed["venv"] / "bin" / "flexarm", "robot=puma560",
                          "task=stepped_shaft", "stages=[task,kinematics]", "progress=false"],
                         cwd=work, env=env, capture_output=True, text=True, timeout=900)
    assert job.returncode == 0, job.stderr[-3000:]
    assert "compiling numba kernels" in job.stderr  # no silent start on a cold cache
    results = list((work / "runs").rglob("result.h5"))
    assert len(results) == 1 and (results[0].parent / "result.mcap").is_file()
    with h5py.File(results[0]) as f:
        assert f.attrs["status"] == "complete"
        assert bool(np.all(f["/kinematics/success"][()]))

    api = subprocess.run([py, "-c", API_SCRIPT], cwd=work, env=env, capture_output=True,
                         text=True, timeout=900)
    assert api.returncode == 0, api.stderr[-3000:]
    tag, result, fk_error = api.stdout.split()[-3:]
    assert tag == "api-ok" and Path(result) == work / "api_run" / "result.h5"
    assert float(fk_error) < 1e-9  # FK(IK(x)) = x on every sample of the stepped shaft

    assert _files(installed["site"] / "flexarm") == before  # nothing written to site-packages
    assert list((installed["cache"] / "flexarm" / "numba").rglob("*.nbi"))  # the user cache
    assert sorted(p.name for p in work.iterdir()) == ["api_run", "runs"]
