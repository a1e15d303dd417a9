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


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    root = tmp_path_factory.mktemp("sweep")
    for k, robot in enumerate(["t3r3", "puma560"]):
        overrides = [f"robot={robot}", "task=stepped_shaft", "stages=[task,kinematics]"]
        run_dir = root / str(k)
        (run_dir / ".hydra").mkdir(parents=True)
        (run_dir / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(overrides))
        run(compose_config(overrides + ["progress=false"]), run_dir)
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
