"""End-to-end runs of the acceptance examples: modal analysis at the study's tip positions, the
transient over the first plate side, and an unreachable task marked as failed."""

from __future__ import annotations

import json

import h5py
import numpy as np
import pytest

from .test_cli import flexarm


@pytest.mark.parametrize("tip", [[2.0, 0.25, 0.5], [2.0, 0.125, 0.5], [1.0, 0.25, 0.5]])
def test_t3r3_modal_at_the_study_positions(tmp_path, tip):
    res = flexarm(tmp_path, "robot=t3r3", "structure=t3r3", "task=pose",
                  f"task.position=[{','.join(map(str, tip))}]", "stages=[kinematics,modal]")
    assert res.returncode == 0, res.stderr
    with h5py.File(tmp_path / "run" / "result.h5") as f:
        assert f.attrs["status"] == "complete"
        freqs = f["/modal/frequencies_hz"][()]
        assert freqs.shape == (1, 6) and f["/modal/frequencies_hz"].attrs["units"] == "Hz"
        assert np.all(np.diff(freqs[0]) >= 0) and freqs[0, 0] > 1.0
        np.testing.assert_allclose(f["/modal/tip"][0], tip, atol=1e-9)
        assert f["/kinematics/q"][0, 2] < 0  # elbow-up branch
        assert f["/fe/K"].attrs["shape"].tolist() == [66, 66]


def test_t3r3_transient_over_the_first_plate_side(tmp_path):
    res = flexarm(tmp_path, "robot=t3r3", "task=plate", "task.sides=[1]", "stages=[transient]")
    assert res.returncode == 0, res.stderr
    with h5py.File(tmp_path / "run" / "result.h5") as f:
        assert f.attrs["status"] == "complete"
        t = f["/transient/t"][()]
        tip = f["/transient/tip_displacement"][()]
        assert len(t) == 24 and np.allclose(np.diff(t), 0.01495)  # 23 steps, the study's dt
        assert tip.shape == (24, 3) and np.all(tip[0] == 0)
        assert 1e-5 < np.abs(tip).max() < 1e-2  # a millimetre-scale elastic response
        assert f["/kinematics/qd"].shape == f["/kinematics/q"].shape
        missing = []
        f.visititems(lambda n, o: missing.append(n) if isinstance(o, h5py.Dataset)
                     and "units" not in o.attrs else None)
        assert not missing  # every stored dataset states its units
        for key in ("task_s", "kinematics_s", "transient_s", "ik_solve_median_s"):
            assert f["/timing"].attrs[key] >= 0


def test_target_beyond_reach_is_refused_before_any_stage(tmp_path):
    res = flexarm(tmp_path, "robot=t3r3", "task=pose", "task.position=[4.0,0.0,0.5]",
                  "stages=[kinematics]")
    assert res.returncode == 2
    assert "out of the reach of robot t3r3" in res.stderr and "Traceback" not in res.stderr
    assert not (tmp_path / "run" / "result.h5").exists()


def test_unreachable_task_point_gives_a_partial_result_and_marks_the_sample(tmp_path):
    # inside the reach sphere but in the workspace hole (|L2 - L3| = 0.495 m around the shoulder)
    res = flexarm(tmp_path, "robot=t3r3", "task=pose", "task.position=[0.2,0.0,0.1]",
                  "stages=[kinematics]")
    assert res.returncode == 3
    assert "position IK failed at 1 of 1" in res.stderr and "Traceback" not in res.stderr
    with h5py.File(tmp_path / "run" / "result.h5") as f:
        assert f.attrs["status"] == "partial"
        assert json.loads(f.attrs["failed_samples"]) == {"kinematics": 1}
        assert "position IK failed" in json.loads(f.attrs["notes"])["kinematics"]
        assert not f["/kinematics/success"][0]
        assert f["/kinematics/residual"][0] > 0.1
