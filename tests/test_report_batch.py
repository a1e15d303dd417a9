"""The report's run process: repeats are one run, checked to be the same computation."""

from __future__ import annotations

import json

import h5py
import numpy as np
import pytest

from flexarm.pipeline.errors import ConfigError, FlexarmError
from flexarm.pipeline.reporting import batch
from flexarm.pipeline.reporting.batch import differing_numbers
from flexarm.pipeline.reporting.runs import SIDE_CAR, is_fresh, make_job, stale_jobs, timings


def _result(path, q, solve_time):
    with h5py.File(path, "w") as f:
        f["/kinematics/q"] = q
        f["/kinematics/solve_time_s"] = solve_time
        f["/kinematics/messages"] = np.array([b"ok"] * len(q))
        f.create_group("timing").attrs["kinematics_s"] = float(solve_time.sum())
    return path


def test_differing_numbers_ignores_timing_and_finds_changed_or_missing_data(tmp_path):
    q = np.array([[0.1, np.nan], [0.3, 0.4]])
    a = _result(tmp_path / "a.h5", q, np.array([1.0, 2.0]))
    b = _result(tmp_path / "b.h5", q.copy(), np.array([3.0, 5.0]))      # other times only
    assert differing_numbers(a, b) == []
    q2 = q.copy()
    q2[1, 1] = np.nextafter(0.4, 1.0)                                     # one ulp
    c = _result(tmp_path / "c.h5", q2, np.array([1.0, 2.0]))
    assert differing_numbers(a, c) == ["/kinematics/q"]
    with h5py.File(tmp_path / "d.h5", "w") as f:
        f.create_group("timing")
    assert differing_numbers(a, tmp_path / "d.h5") == ["/kinematics/q"]


def test_a_repeat_with_other_numbers_is_refused(tmp_path, monkeypatch):
    calls = iter([0.1, 0.2] * 2)

    def fake_run(overrides, run_dir):               # the second execution gives another q
        _result(run_dir / "result.h5", np.array([[next(calls)]]), np.array([1.0]))
        return {"kinematics_s": 1.0}

    monkeypatch.setattr(batch, "_run_once", fake_run)
    spec = {"overrides": ["x=1"], "run_dir": str(tmp_path / "r"), "repeats": 2, "fingerprint": "f"}
    with pytest.raises(FlexarmError, match="execution 2 of 2 gave other numbers.*/kinematics/q"):
        batch.run_spec(spec)
    assert not (tmp_path / "r" / SIDE_CAR).exists()                      # not fresh: runs again
    errors = batch.run_specs([spec])                                       # the batch goes on
    assert list(errors) == [spec["run_dir"]] and "other numbers" in errors[spec["run_dir"]]


def test_repeats_are_one_run_and_freshness_needs_every_timed_execution(tmp_path):
    one, three = make_job(["experiment=table_2_8"]), make_job(["experiment=table_2_8"], repeats=3)
    assert one.key == three.key                      # the repeats do not change the numbers
    assert stale_jobs([one, three], tmp_path) == [three]
    run_dir = three.run_dir(tmp_path)
    run_dir.mkdir(parents=True)
    with h5py.File(three.result(tmp_path), "w") as f:
        f.attrs["status"] = "complete"
    side = {"fingerprint": three.fingerprint, "timing": [{"a_s": 1.0}, {"a_s": 2.0}]}
    (run_dir / SIDE_CAR).write_text(json.dumps(side))
    assert is_fresh(one, tmp_path) and not is_fresh(three, tmp_path)
    assert stale_jobs([one, three], tmp_path) == [three]
    with pytest.raises(FlexarmError, match="2 timed executions stored, 3 needed"):
        timings(three, tmp_path)
    assert timings(one, tmp_path) == [{"a_s": 1.0}]
    with pytest.raises(ConfigError, match="at least 1"):
        make_job(["experiment=table_2_8"], repeats=0)
