"""The report generator regenerates a figure and a table from real runs."""

from __future__ import annotations

import pytest

from flexarm.pipeline.report import experiment_names, main


def test_every_figure_and_table_of_spec_9_has_an_experiment():
    figs, tables = experiment_names("figures"), experiment_names("tables")
    assert {f"fig_2_{k}" for k in range(10, 29)} <= set(figs)
    assert {"fig_3_4", "fig_3_5", "fig_3_6"} <= set(figs)
    assert {"table_2_7", "table_2_8", "table_3_2", "table_3_5", "table_3_6", "table_3_7",
            "table_3_8"} <= set(tables)


@pytest.mark.parametrize("what, name, suffix", [("figures", "fig_2_25", ".png"),
                                                ("tables", "table_3_8", ".md")])
def test_report_writes_its_output(tmp_path, what, name, suffix):
    assert main([what, "--only", name, "--out", str(tmp_path)]) == 0
    out = tmp_path / f"{name}{suffix}"
    assert out.is_file() and out.stat().st_size > 100
    if suffix == ".md":
        text = out.read_text()
        assert "| full |" in text and "| guyan 8 |" in text and "| cms 15 |" in text
