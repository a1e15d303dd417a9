"""The built wheel installs and works like any Python library, from any working directory.

The wheel is built from a copy of the sources and of their compiled numba kernels (so nothing
lands in the repository), warmed first (``python -m flexarm.pipeline.warmup`` in the copy, as
``make wheel`` does), installed without dependencies into a fresh venv whose only other packages
are this venv's (a ``.pth`` adds its site-packages: no network, no re-download), and then, from a
temporary working directory, with no ``PYTHONPATH`` and an empty user cache: one ``flexarm`` job
and the Python API. Checked: outputs under the working directory, nothing written into
site-packages (numba's cache goes to the user cache folder), no top-level ``pipeline`` or
``plugins``; the wheel ships only valid kernels, and the installed default job compiles none;
with shipped kernels damaged or stale (an edited source, a corrupted index) it compiles those
again and computes the same results.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import h5py
import numpy as np
import pytest

from benchmarks._wheel import clean_env, install_wheel

from .conftest import HANG_GUARD_S

pytestmark = pytest.mark.xdist_group("wheel")  # one worker builds the wheel once

ROOT = Path(__file__).resolve().parents[1]
SOURCES = ("pipeline", "plugins", "configs", "flexarm", "setup.py", "pyproject.toml", "README.md",
           "LICENSE")
IGNORE = shutil.ignore_patterns("*.pyc", "*.egg-info", "*.tmp.*")  # compiled kernels are copied
COMPILING = "compiling numba kernels"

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


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """The wheel of a warmed copy of this checkout (sources and their compiled kernels)."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    for name in SOURCES:
        source = ROOT / name
        (shutil.copytree(source, src / name, ignore=IGNORE) if source.is_dir()
         else shutil.copy2(source, src / name))
    warm = subprocess.run([sys.executable, "-m", "flexarm.pipeline.warmup", "--jobs", "2"],
                          cwd=src, env=clean_env(), capture_output=True, text=True,
                          timeout=HANG_GUARD_S)
    assert warm.returncode == 0, warm.stderr[-3000:]
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", str(src), "--no-deps",
                            "--no-build-isolation", "-w", str(tmp / "dist"), "-q"],
                           capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert build.returncode == 0, build.stderr[-3000:]
    return next((tmp / "dist").glob("flexarm-*.whl"))


def _install(wheel: Path, tmp: Path) -> dict[str, Path]:
    """A fresh venv in ``tmp`` with ``wheel`` installed, a working folder and an empty cache."""
    venv = tmp / "venv"
    site = install_wheel(wheel, venv)
    work = tmp / "work"
    work.mkdir()
    env = clean_env(XDG_CACHE_HOME=str(tmp / "cache"))  # keep the user's own cache untouched
    return {"venv": venv, "site": site, "work": work, "env": env, "wheel": wheel,
            "cache": tmp / "cache"}


@pytest.fixture(scope="module")
def installed(wheel, tmp_path_factory) -> dict[str, Path]:
    return _install(wheel, tmp_path_factory.mktemp("installed"))


def _default_job(inst: dict[str, Path], tag: str) -> tuple[subprocess.CompletedProcess, Path]:
    """The default job of the installed flexarm into ``jobs/<tag>``; (process, result.h5)."""
    out = inst["work"].parent / "jobs" / tag
    out.parent.mkdir(exist_ok=True)
    job = subprocess.run([inst["venv"] / "bin" / "flexarm", f"hydra.run.dir={out}",
                          "progress=false"], cwd=out.parent, env=inst["env"],
                         capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert job.returncode == 0, job.stderr[-3000:]
    return job, out / "result.h5"


def _files(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


def test_wheel_holds_one_namespace_and_every_config(installed):
    import zipfile

    names = zipfile.ZipFile(installed["wheel"]).namelist()
    assert {n.split("/")[0] for n in names} == {"flexarm", "flexarm-0.1.0.dist-info"}
    yaml_in_repo = {str(p.relative_to(ROOT)) for p in (ROOT / "configs").rglob("*.yaml")}
    assert yaml_in_repo == {n.removeprefix("flexarm/") for n in names if n.endswith(".yaml")}
    assert not [n for n in names if n.endswith(".pyc")]


def test_the_wheel_ships_only_valid_compiled_kernels(installed):
    """Every shipped index is valid for the installed sources (stamp over their imports, this
    numba) and every shipped data file is one such an index names: stale ones were pruned."""
    import numba

    from flexarm import _kernel_files, _source_stamp

    package = installed["site"] / "flexarm"
    indices, data, valid = set(), set(), {}
    for cache in package.rglob("__pycache__"):
        indices |= set(cache.glob("*.nbi"))
        data |= set(cache.glob("*.nbc"))
        valid.update(_kernel_files.valid_entries(
            cache, cache.parent, lambda p: _source_stamp.source_stamp(p, [package]),
            numba.__version__))
    assert len(indices) >= 50  # the default job's kernels at least
    assert set(valid) == indices
    assert {d for names in valid.values() for d in names} == data


@pytest.mark.slow  # builds (warm-up first) and installs the wheel
def test_the_installed_default_job_compiles_no_kernel(installed):
    """The first run of a fresh install, empty user cache: every kernel comes from the wheel."""
    assert not installed["cache"].exists()
    before = _files(installed["site"] / "flexarm")
    job, result = _default_job(installed, "default")
    assert COMPILING not in job.stderr, job.stderr[-3000:]  # 0 kernels compiled
    with h5py.File(result) as f:
        assert f.attrs["status"] == "complete"
        assert "compile_s" in f["/timing"].attrs
    assert _files(installed["site"] / "flexarm") == before  # site-packages only read
    assert len(list((installed["cache"] / "flexarm" / "numba").rglob("*.nbi"))) >= 50


@pytest.mark.slow  # runs two jobs of the installed wheel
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


@pytest.mark.slow  # installs the wheel again and runs the default job twice
def test_damaged_or_stale_shipped_kernels_compile_again(wheel, installed, tmp_path):
    """An edited installed source (its kernels' stamp changes) and corrupted shipped files:
    those kernels compile again, nothing crashes, and the results equal an intact install's."""
    inst = _install(wheel, tmp_path)
    package = inst["site"] / "flexarm" / "pipeline"
    with open(package / "linalg" / "skyline.py", "a") as f:
        f.write("# edited after the install\n")  # the FE's LDLT kernels, called from Python
    damaged = b"\x80\x04not an index"
    for index in (package / "ik" / "__pycache__").glob("so3.*.nbi"):
        index.write_bytes(damaged)
    truncated = list((package / "robot" / "__pycache__").glob("*.nbc"))
    for data in truncated:
        data.write_bytes(data.read_bytes()[:64])
    job, result = _default_job(inst, "damaged")
    hit = re.search(r"compiled (\d+) numba kernels", job.stderr)
    assert COMPILING in job.stderr and hit and int(hit.group(1)) >= 1, job.stderr[-3000:]
    user = inst["cache"] / "flexarm" / "numba"
    assert not [p for p in user.rglob("so3.*.nbi") if p.read_bytes() == damaged]  # not copied
    assert truncated and not [p for p in user.rglob("dh_numba.*.nbc") if p.stat().st_size <= 64]
    _, reference = _default_job(installed, "reference")
    same = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "same_results.py"),
                           str(reference), str(result)], capture_output=True, text=True,
                          timeout=HANG_GUARD_S)
    assert same.returncode == 0, same.stdout[-3000:]
