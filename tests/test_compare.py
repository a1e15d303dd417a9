"""flexarm-compare: rows named by their overrides, read through xarray/pandas, outputs beside the
runs (never the current directory), tables that fit the terminal."""

from __future__ import annotations

import h5py
import numpy as np
import pandas as pd
import pytest
import yaml

from flexarm.pipeline.compare import main
from flexarm.pipeline.reporting.runs import compose_config
from flexarm.pipeline.runner import run
from .conftest import HANG_GUARD_S


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    root = tmp_path_factory.mktemp("sweep")
    for k, robot in enumerate(["t3r3", "puma560"]):
        overrides = [f"robot={robot}", "task=stepped_shaft", "stages=[task,kinematics]"]
        run_dir = root / str(k)
        run(compose_config(overrides + ["progress=false"]), run_dir)
        (run_dir / ".hydra").mkdir(exist_ok=True)  # as Hydra leaves it (an in-process run has none)
        (run_dir / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(overrides))
    return root


def test_compare_rows_carry_overrides_and_outputs_land_beside_the_runs(sweep, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main([str(sweep), "--width", "70"]) == 0
    out = capsys.readouterr().out
    assert "robot=t3r3" in out and "robot=puma560" in out
    assert "common to all runs:" in out and "task=stepped_shaft" in out.split("\n")[0]
    table_lines = [line for line in out.splitlines()[2:] if line and not line.startswith("wrote")]
    assert max(map(len, table_lines)) <= 70 and len(table_lines) > 6  # wrapped into blocks
    assert not list(tmp_path.iterdir())                         # nothing in the current directory
    frame = pd.read_csv(sweep / "comparison.csv")
    assert (sweep / "comparison.md").read_text().startswith("|")
    assert list(frame["run"].astype(str)) == ["0", "1"]
    for k in range(2):
        with h5py.File(sweep / str(k) / "result.h5") as f:
            assert frame["ik_max_residual_m"][k] == pytest.approx(float(np.max(f["/kinematics/residual"][()])))
            assert frame["robot"][k] == f["/robot"].attrs["name"]


def test_compare_writes_where_told_and_picks_columns(sweep, tmp_path, capsys):
    target = tmp_path / "sub" / "c.csv"
    target.parent.mkdir()
    assert main([str(sweep), "--csv", str(target), "--markdown", "-", "--columns", "robot,ik_success_%"]) == 0
    out = capsys.readouterr().out
    assert "ik_success_%" in out and "rates_median_time_s" not in out
    assert pd.read_csv(target)["robot"].tolist() == ["t3r3", "puma560"]


def test_compare_bad_column_and_bad_path_are_clear(sweep, capsys):
    assert main([str(sweep), "--columns", "nope", "--csv", "-", "--markdown", "-"]) == 2
    assert "nope" in capsys.readouterr().err
    assert main(["/nonexistent/run"]) == 2


@pytest.fixture()
def sweep_with_refused(sweep, tmp_path):
    """The two runs of ``sweep`` plus a refused job: a folder with its Hydra overrides and the
    sweep's job record (written by the sweep's own :func:`record_job`) but no result file."""
    import shutil

    from flexarm.pipeline.sweep import record_job

    root = tmp_path / "sweep"
    shutil.copytree(sweep, root, ignore=shutil.ignore_patterns("comparison.*"))
    job = root / "2"
    (job / ".hydra").mkdir(parents=True)
    (job / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(["robot=t3r3", "task.duration=-1"]))
    record_job(job, "refused", 2, "task.duration=-1.0: must be > 0")
    return root


def test_refused_job_is_a_row_with_its_status_and_message(sweep_with_refused, capsys):
    assert main([str(sweep_with_refused), "--width", "200"]) == 0
    out = capsys.readouterr().out
    assert "(3 runs)" in out and "refused" in out
    frame = pd.read_csv(sweep_with_refused / "comparison.csv", keep_default_na=False)
    assert frame["run"].astype(str).tolist() == ["0", "1", "2"]
    row = frame.iloc[2]
    assert row["status"] == "refused" and row["error"] == "task.duration=-1.0: must be > 0"
    assert row["overrides"] == "robot=t3r3 task.duration=-1"
    assert frame["status"].tolist()[:2] == ["complete", "complete"]
    md = (sweep_with_refused / "comparison.md").read_text()
    assert "refused" in md and "must be > 0" in md


def test_closed_pipe_is_not_an_error_and_the_files_are_written(sweep_with_refused):
    import subprocess
    import sys

    for name in ("comparison.csv", "comparison.md"):
        (sweep_with_refused / name).unlink(missing_ok=True)
    proc = subprocess.Popen([sys.executable, "-m", "flexarm.pipeline.compare", str(sweep_with_refused)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()            # the reader is gone before anything is printed (`| head -0`)
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=HANG_GUARD_S) == 0, err
    assert "Traceback" not in err and "BrokenPipe" not in err
    assert (sweep_with_refused / "comparison.md").is_file()
    assert "refused" in (sweep_with_refused / "comparison.csv").read_text()
