"""benchmarks/same_results.py: identical files pass, any change of a value or attribute is found."""

from __future__ import annotations

from pathlib import Path

import h5py
import numpy as np

from benchmarks.same_results import compare_files, main


def _write(path: Path, q: np.ndarray, seconds: float, name: str = "arm") -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    with h5py.File(path, "w") as f:
        f.create_dataset("kinematics/q", data=q).attrs["units"] = "rad"
        f.create_dataset("kinematics/solve_time_s", data=[seconds])
        f["robot"] = np.array([b"a", b"b"])
        f["robot"].attrs["name"] = name
        f.attrs["created_utc"] = str(seconds)
    return path


def test_identical_up_to_timing_and_provenance(tmp_path: Path) -> None:
    q = np.arange(6.0).reshape(2, 3)
    a = _write(tmp_path / "a" / "r1" / "result.h5", q, 1.0)
    b = _write(tmp_path / "b" / "r1" / "result.h5", q.copy(), 2.0)
    assert all(d.identical for d in compare_files(a, b))
    assert main([str(tmp_path / "a"), str(tmp_path / "b")]) == 0


def test_value_and_attribute_changes_found(tmp_path: Path) -> None:
    q = np.arange(1.0, 7.0).reshape(2, 3)
    q2 = q.copy()
    q2[1, 2] += 3e-12
    a = _write(tmp_path / "a" / "result.h5", q, 1.0)
    b = _write(tmp_path / "b" / "result.h5", q2, 1.0, name="other")
    bad = {d.path: d for d in compare_files(a, b) if not d.identical}
    assert set(bad) == {"/kinematics/q", "/robot@name"}
    assert np.isclose(bad["/kinematics/q"].max_abs, 3e-12)
    assert np.isclose(bad["/kinematics/q"].max_rel, 3e-12 / 6.0)
    assert main([str(tmp_path / "a"), str(tmp_path / "b")]) == 1


def test_missing_run_and_shape_change(tmp_path: Path, capsys) -> None:
    a = _write(tmp_path / "a" / "r1" / "result.h5", np.zeros(3), 1.0)
    _write(tmp_path / "b" / "r1" / "result.h5", np.zeros(4), 1.0)
    _write(tmp_path / "b" / "r2" / "result.h5", np.zeros(4), 1.0)
    assert main([str(tmp_path / "a"), str(tmp_path / "b")]) == 1
    out = capsys.readouterr().out
    assert "r2: result.h5 only in B" in out and "shape (3,) vs (4,)" in out
    assert a.exists()


def test_runs_paired_by_overrides(tmp_path: Path, capsys) -> None:
    q = np.arange(3.0)
    for side, name, over in (("a", "k1", '["x=1", "+report.repeat=0"]'),
                             ("a", "k2", '["x=1", "+report.repeat=1"]'),
                             ("b", "z9", '["x=1", "progress=false"]')):
        path = _write(tmp_path / side / name / "result.h5", q, 1.0)
        with h5py.File(path, "r+") as f:
            f.attrs["overrides"] = over
    assert main(["--by-overrides", str(tmp_path / "a"), str(tmp_path / "b")]) == 0
    assert "2/2 result files identical" in capsys.readouterr().out
    assert main([str(tmp_path / "a"), str(tmp_path / "b")]) == 1   # by folder: nothing pairs
