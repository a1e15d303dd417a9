"""The workspace map of ``make figures`` (report.kind: map): f1 over a plane and the tool
stiffness along the plate side, checked against the study's Tables 3.6 and 3.8."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from flexarm.pipeline.report import experiment_names, main


def test_map_passes_through_the_study_frequencies(tmp_path):
    assert "map_workspace" in experiment_names("figures")
    assert main(["figures", "--only", "map_workspace", "--out", str(tmp_path),
                 "--in-process"]) == 0
    assert (tmp_path / "map_workspace.png").stat().st_size > 10_000
    data = pd.read_csv(tmp_path / "map_workspace.csv")
    grid = data.dropna(subset=["grid f1 (Hz)"])
    f1 = {(round(x, 6), round(z, 6)): f for x, z, f in
          zip(grid["grid tool x (m)"], grid["grid tool z (m)"], grid["grid f1 (Hz)"])}
    # the study's full model, Tables 3.6 (2.0, 0.25, 0.5) and 3.8 (1.0, 0.25, 0.5)
    assert f1[(2.0, 0.5)] == pytest.approx(21.753, rel=1e-3)
    assert f1[(1.0, 0.5)] == pytest.approx(24.564, rel=1e-3)
    side = data.dropna(subset=["side t (s)"])
    k_min, k_z = side["side weakest stiffness (N/m)"], side["side Z stiffness (N/m)"]
    assert len(side) == 11 and np.all(k_min > 0) and np.all(k_z >= k_min * (1 - 1e-12))
