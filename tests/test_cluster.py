"""A workspace map as a Hydra multirun on a local Ray instance (hydra-ray-launcher, the optional
``cluster`` extra): the same jobs and result files as the basic launcher. Skipped when the Ray
launcher is not installed."""

from __future__ import annotations

import subprocess
import sys

import h5py
import numpy as np
import pytest

pytest.importorskip("hydra_plugins.hydra_ray_launcher")


def test_frequency_map_sweep_on_a_local_ray_instance(tmp_path):
    sweep = tmp_path / "sweep"
    xs = (1.5, 1.75, 2.0)
    args = [sys.executable, "-m", "flexarm.pipeline.cli", "-m", "hydra/launcher=ray",
            "+hydra.launcher.ray.init.num_cpus=2", f"hydra.sweep.dir={sweep}", "progress=false",
            "robot=t3r3", "task=grid", "task.x=" + ",".join(f"[{x}]" for x in xs),
            "task.y=[0.25]", "task.z=[0.5]", "stages=[task,kinematics,modal]"]
    res = subprocess.run(args, cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-2000:]
    assert "3 jobs: 3 complete" in res.stderr
    f1 = {}
    for k in range(3):
        with h5py.File(sweep / str(k) / "result.h5") as f:
            assert f.attrs["status"] == "complete"
            f1[round(float(f["/modal/tip"][0, 0]), 6)] = f["/modal/frequencies_hz"][0]
            assert f["/modal/compliance"].shape == (1, 6, 6)
    assert sorted(f1) == list(xs)
    # Table 3.6 and 3.8 tips: the map passes through the study's values at x = 2.0 (21.75 Hz)
    assert f1[2.0][0] == pytest.approx(21.754, abs=0.01)
    assert np.all(np.diff([f1[x][0] for x in sorted(f1)]) < 0)  # f1 falls as the arm stretches
