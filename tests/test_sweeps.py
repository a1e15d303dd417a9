"""Hydra sweeps (``flexarm -m``) with the basic and the joblib launcher, read by flexarm-compare."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py
import pytest

from ._forked_cli import FORKED
from .conftest import HANG_GUARD_S

BIN = Path(sys.executable).parent


@pytest.mark.parametrize("launcher", [[], ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"]],
                         ids=["basic", "joblib"])
def test_sweep_writes_one_complete_run_per_job(tmp_path, launcher):
    sweep = tmp_path / "sweep"
    res = FORKED.run(["-m", f"hydra.sweep.dir={sweep}", "progress=false", "robot=t3r3,puma560",
                      "task=stepped_shaft", "stages=[task]", *launcher], tmp_path)
    assert res.returncode == 0, res.stderr
    results = sorted(sweep.glob("*/result.h5"))
    assert [p.parent.name for p in results] == ["0", "1"]
    names = set()
    for p in results:
        with h5py.File(p) as f:
            assert f.attrs["status"] == "complete"
            names.add(f["/robot"].attrs["name"])
    assert names == {"t3r3", "puma560"}
    out = subprocess.run([str(BIN / "flexarm-compare"), str(sweep), "--csv",
                          str(tmp_path / "sweep.csv")], capture_output=True, text=True)
    assert out.returncode == 0 and "puma560" in out.stdout and "t3r3" in out.stdout


def test_ctrl_c_during_a_job_stops_the_sweep_and_names_the_jobs_not_run(tmp_path):
    """Basic launcher, three jobs, the first with a long transient: SIGINT during it ends the
    sweep with exit 130; job 0 is recorded interrupted, jobs 1 and 2 never start."""
    sweep = tmp_path / "sweep"
    args = [str(BIN / "flexarm"), "-m", f"hydra.sweep.dir={sweep}", "progress=false",
            "robot=t3r3", "task=plate", "transient.dt=2e-5,1e-2,1.5e-2"]
    proc = subprocess.Popen(args, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        checkpoint = sweep / "0" / "result.h5"
        while proc.poll() is None:   # wait for job 0's modal checkpoint (its transient is long)
            try:
                with h5py.File(checkpoint) as f:
                    if "modal" in json.loads(f.attrs["stages_done"]):
                        break
            except (OSError, KeyError):
                pass
            time.sleep(0.2)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=HANG_GUARD_S)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, err
    assert "Traceback" not in err, err
    assert "not run: jobs 1, 2" in err and "1 interrupted" in err, err
    assert json.loads((sweep / "0" / "job_status.json").read_text())["status"] == "interrupted"
    assert not (sweep / "1").exists() and not (sweep / "2").exists()
