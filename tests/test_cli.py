"""End-to-end runs of the ``flexarm`` command and its error handling (subprocesses: the real CLI)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

from flexarm.pipeline.compare import main as compare_main

BIN = Path(sys.executable).parent


def flexarm(tmp_path: Path, *overrides: str, env: dict | None = None) -> subprocess.CompletedProcess:
    """Run ``flexarm`` into ``tmp_path/run`` from ``tmp_path`` (so nothing lands in the repo)."""
    args = [str(BIN / "flexarm"), f"hydra.run.dir={tmp_path / 'run'}", "progress=false", *overrides]
    return subprocess.run(args, cwd=tmp_path, capture_output=True, text=True, timeout=300,
                          env={**os.environ, **(env or {})})


def test_task_stage_run_writes_complete_files_and_compare_reads_them(tmp_path, capsys):
    res = flexarm(tmp_path, "robot=puma560", "task=stepped_shaft", "stages=[task]")
    assert res.returncode == 0, res.stderr
    run = tmp_path / "run"
    assert (run / "result.h5").is_file() and (run / "result.mcap").is_file()
    assert (run / ".hydra" / "config.yaml").is_file() and (run / "flexarm.log").is_file()
    with h5py.File(run / "result.h5") as f:
        assert f.attrs["status"] == "complete"
        for key in ("created_utc", "flexarm_version", "config_yaml", "versions"):
            assert key in f.attrs
        assert f["/robot"].attrs["name"] == "puma560" and f["/robot"].attrs["n_joints"] == 6
        assert f["/task/position"].shape[1] == 3 and f["/task/t"].attrs["units"] == "s"
        np.testing.assert_allclose(f["/task/position"][0], [0.50, 0.2754, 0.3])
    assert not list(tmp_path.glob("*.h5"))  # nothing written to the current directory
    assert compare_main([str(run), "--csv", str(tmp_path / "c.csv")]) == 0
    assert "stepped_shaft" in capsys.readouterr().out
    assert "puma560" in (tmp_path / "c.csv").read_text()


@pytest.mark.parametrize("overrides, fragment", [
    (["robot=nosuchrobot"], "Could not find 'robot/nosuchrobot'"),
    (["task=nosuchtask"], "Could not find 'task/nosuchtask'"),
    (["ik=nosuchik"], "Could not find 'ik/nosuchik'"),
    (["robot.dh=[[0,1,0],[0,1,0,0]]", "robot.joint_types=[R,R]", "robot.lower=null",
      "robot.upper=null", "robot.max_velocity=null", "robot.max_acceleration=null",
      "robot.joint_names=null"], "robot.dh[0]: expected 4 numbers"),
    (["robot=urdf", "robot.source=/nonexistent/arm.urdf"], "does not exist"),
    (["task=pose", "task.position=[nan,0,0]"], "NaN or infinite"),
    (["stages=[task,bogus]"], "stages[1]: unknown value 'bogus'"),
    (["structure=nosuch"], "structure=nosuch: no such structure config"),
    (["transient.dt=-1"], "transient.dt: must be > 0"),
    (["transient.gamma=0.3"], "transient.gamma: must be ≥ 0.5"),
    (["modal.n_modes=0"], "modal.n_modes"),
    (["ik.seed=[1,2]"], "ik.seed: expected an array of shape 6"),
    (["rates.backend=nosuch"], "Installed backends"),
])
def test_bad_input_is_rejected_before_anything_is_written(tmp_path, overrides, fragment):
    res = flexarm(tmp_path, *overrides)
    assert res.returncode != 0
    assert fragment in res.stderr, res.stderr
    assert "Traceback" not in res.stderr
    assert not (tmp_path / "run" / "result.h5").exists()
