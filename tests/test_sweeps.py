"""Hydra sweeps (``flexarm -m``) with the basic and the joblib launcher, read by flexarm-compare."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import h5py
import pytest

BIN = Path(sys.executable).parent


@pytest.mark.parametrize("launcher", [[], ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"]],
                         ids=["basic", "joblib"])
def test_sweep_writes_one_complete_run_per_job(tmp_path, launcher):
    sweep = tmp_path / "sweep"
    args = [str(BIN / "flexarm"), "-m", f"hydra.sweep.dir={sweep}", "progress=false",
            "robot=t3r3,puma560", "task=stepped_shaft", "stages=[task]", *launcher]
    res = subprocess.run(args, cwd=tmp_path, capture_output=True, text=True, timeout=300)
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
