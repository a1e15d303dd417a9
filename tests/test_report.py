"""The report regenerates what docs/method.md §9 lists, from real runs, with the study's values beside ours.

docs/method.md §9's figure table is transcribed below (tests must not read ../shared): every figure must
plot that robot, task and quantity, and no curve may be all zero. The CSV beside each figure is
read back with pandas and compared with the stored result it came from.
"""

from __future__ import annotations

import json
import re

import h5py
import numpy as np
import pandas as pd
import pytest

from flexarm.pipeline.report import experiment_names, jobs_of, main, render, report_node
from flexarm.pipeline.reporting.figures import along_path, weld_times
from flexarm.pipeline.reporting.runs import SIDE_CAR, execute, is_fresh, make_job, timings
from flexarm.pipeline.reporting.tables import timing_table

# docs/method.md §9: fig → (robot config, task config, quantity, joints)
SPEC_FIGURES = {
    "fig_2_10": ("t3r3", "plate", "joint_position", [1]),
    "fig_2_11": ("t3r3", "plate", "joint_position", [2]),
    "fig_2_12": ("t3r3", "plate", "joint_position", [3]),
    "fig_2_13": ("t3r3", "stepped_shaft", "joint_position", [1]),
    "fig_2_14": ("t3r3", "stepped_shaft", "joint_position", [2]),
    "fig_2_15": ("t3r3", "stepped_shaft", "joint_position", [3]),
    "fig_2_16": ("puma560", "stepped_shaft", "joint_position", [1]),
    "fig_2_17": ("stanford", "stepped_shaft", "joint_position", [1]),
    "fig_2_18": ("stanford", "stepped_shaft", "joint_position", [3]),
    "fig_2_19": ("t3r3", "plate", "ee_speed", None),
    "fig_2_20": ("t3r3", "plate", "ee_acceleration", None),
    "fig_2_21": ("puma560", "plate", "joint_velocity", [2]),
    "fig_2_23": ("puma560", "plate", "joint_velocity", [3]),
    "fig_2_22": ("t3r3", "plate", "joint_velocity", [2]),
    "fig_2_24": ("t3r3", "plate", "joint_velocity", [3]),
    "fig_2_25": ("puma560", "plate", "joint_acceleration", [2]),
    "fig_2_27": ("puma560", "plate", "joint_acceleration", [3]),
    "fig_2_26": ("t3r3", "plate", "joint_acceleration", [2]),
    "fig_2_28": ("t3r3", "plate", "joint_acceleration", [3]),
    "fig_3_4": ("t3r3", "plate", "tip_displacement", None),
    "fig_3_5": ("t3r3", "plate", "tip_displacement", None),
    "fig_3_6": ("t3r3", "plate", "tip_displacement", None),
}
SYMBOL = {"joint_position": "θ{}", "joint_velocity": "θ\u0307{}", "joint_acceleration": "θ\u0308{}"}
UNIT = re.compile(r"\(([^()]+)\)$")


def test_every_figure_and_table_of_spec_9_has_an_experiment():
    figs, tables = experiment_names("figures"), experiment_names("tables")
    assert set(SPEC_FIGURES) <= set(figs)
    assert {"table_2_7", "table_2_8", "table_3_2", "table_3_5", "table_3_6", "table_3_7",
            "table_3_8"} <= set(tables)


@pytest.mark.parametrize("name", sorted(SPEC_FIGURES))
def test_figure_configs_name_what_spec_9_lists(name):
    robot, task, quantity, joints = SPEC_FIGURES[name]
    rep = report_node(name)
    for job in jobs_of(name, rep):
        assert job.cfg["_choices"]["robot"] == robot and job.cfg["_choices"]["task"] == task
    assert rep["quantity"] == quantity and rep.get("joints") == joints
    if name in ("fig_2_19", "fig_2_20", "fig_3_4", "fig_3_5", "fig_3_6"):
        assert jobs_of(name, rep)[0].cfg["task"]["sides"] == [1]


#: the tests of the rendered figures: `slow` (the fixture renders every figure, ~25 CPU s), so
#: in `make test` and out of `make test-fast`
FIGURES = pytest.mark.slow


@pytest.fixture(scope="module")
def figures(tmp_path_factory):
    """Every figure, rendered from in-process runs (the command-line path is tested below)."""
    out = tmp_path_factory.mktemp("report")
    assert main(["figures", "--out", str(out), "--in-process"]) == 0
    return out


@FIGURES
@pytest.mark.parametrize("name", sorted(SPEC_FIGURES))
def test_figure_plots_spec_quantity_and_no_curve_is_zero(figures, name):
    robot, task, quantity, joints = SPEC_FIGURES[name]
    assert (figures / f"{name}.png").stat().st_size > 10_000
    frame = pd.read_csv(figures / f"{name}.csv")
    for col in frame.columns:
        assert UNIT.search(col), f"{name}: header {col!r} has no unit"
    curves = [c for c in frame.columns if not c.startswith(("t ", "t (", "weld point"))]
    assert curves
    for col in curves:
        values = frame[col].dropna().to_numpy(float)
        assert values.size >= 10 and np.max(np.abs(values)) > 1e-9, f"{name}: {col} is all zero"
    rep = report_node(name)
    job = jobs_of(name, rep)[0]
    with h5py.File(job.result(figures)) as f:
        assert f["/robot"].attrs["name"] == robot
        if quantity in SYMBOL:
            j = joints[0]
            symbol = ("d" + SYMBOL[quantity][1:]).format(j) if f["/robot/joint_types"][j - 1] == b"P" \
                else SYMBOL[quantity].format(j)
            (col,) = [c for c in curves if c.startswith(symbol + " ")]
            key = {"joint_position": "q", "joint_velocity": "qd", "joint_acceleration": "qdd"}[quantity]
            scale = 1.0 if symbol.startswith("d") else 180 / np.pi
            np.testing.assert_allclose(frame[col].to_numpy(float),
                                       f[f"/kinematics/{key}"][()][:, j - 1] * scale, rtol=1e-12)
        elif quantity == "tip_displacement":
            assert any(c.startswith(rep["axis"].upper() + " flexarm") and "(converged)" in c
                       for c in curves)
            assert any("static" in c for c in curves)


@FIGURES
def test_fig_2_20_is_signed_and_fig_2_19_fine_with_weld_points(figures):
    acc = pd.read_csv(figures / "fig_2_20.csv")
    a = acc["acceleration along the path (m/s^2)"].to_numpy(float)
    assert a.min() < -1.0 and a.max() > 1.0            # deceleration is negative, not a 2nd hump
    assert len(a) > 50                                  # finely sampled, not the 11 weld points
    speed = pd.read_csv(figures / "fig_2_19.csv")
    assert list(speed["weld point (number)"].dropna().astype(int)) == list(range(1, 12))
    # the weld points are equally spaced along the side: integrate the speed to their times
    t = speed["t (s)"].to_numpy(float)
    v = speed["speed (m/s)"].to_numpy(float)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    at_welds = np.interp(speed["weld point t (s)"].dropna().to_numpy(float), t, s)
    np.testing.assert_allclose(np.diff(at_welds), 0.4572 / 10, rtol=2e-3)


@FIGURES
def test_transient_figures_converge_towards_a_smaller_step(figures):
    frame = pd.read_csv(figures / "fig_3_6.csv")
    # the legends name both curves as ours (issue 22): our run at the study's step, and converged
    study = frame[[c for c in frame.columns if c.startswith("Z flexarm") and "the study's step" in c][0]]
    conv = frame[[c for c in frame.columns if c.startswith("Z flexarm") and "(converged)" in c][0]]
    study, conv = study.dropna().to_numpy(float), conv.dropna().to_numpy(float)
    assert len(conv) > 10 * len(study)
    assert np.max(np.abs(conv)) > 1e-6 and np.max(np.abs(study)) > 1e-6


def test_weld_times_and_along_path_closed_form():
    t = np.linspace(0.0, 1.0, 2001)
    s = t - np.sin(2 * np.pi * t) / (2 * np.pi)             # cycloidal, s(0)=0, s(1)=1
    d = np.array([0.0, 0.6, 0.8])
    p = s[:, None] * d
    tw = weld_times(t, p, 4)
    s_w = tw - np.sin(2 * np.pi * tw) / (2 * np.pi)
    np.testing.assert_allclose(s_w, [0, 0.25, 0.5, 0.75, 1.0], atol=1e-6)
    np.testing.assert_allclose(along_path(p, np.tile([0.0, 3.0, 4.0], (len(t), 1))), 5.0)


def test_frequency_table_has_study_values_errors_and_cms_note(tmp_path):
    assert main(["tables", "--only", "table_3_8", "--out", str(tmp_path), "--in-process"]) == 0
    text = (tmp_path / "table_3_8.md").read_text()
    assert "| full |" in text and "| guyan 8 |" in text and "| cms 15 |" in text
    assert "24.564" in text and "360.420" in text           # the study's values
    # every difference from the study beyond 1 %, both directions, explained or flagged
    assert "Ours vs the study beyond 1 % (cms)" in text and "Explained: our Craig–Bampton" in text
    assert "Ours vs the study beyond 1 % (guyan)" in text and "Explained: with 10 masters" in text
    assert "Our variants: full = the T3R3 beam FE model" in text
    assert "f5 with 10: 271.47 vs 238.94 Hz" in text        # ours above the study's
    assert "as transcribed in configs/experiment/table_3_8.yaml" in text
    frame = pd.read_csv(tmp_path / "table_3_8.csv")
    full = frame[frame["model"] == "full"]["ours (Hz)"].to_numpy(float)
    row = frame[(frame["model"] == "cms") & (frame["n_retained (1)"] == 10)]
    np.testing.assert_allclose(row["ours error vs full (%)"], 100 * (row["ours (Hz)"] - full) / full)
    # Rayleigh quotient bound: a reduced model's frequencies lie at or above the full model's
    assert (frame[frame["model"] != "full"]["ours error vs full (%)"] > -1e-6).all()


def test_difference_notes_both_directions_and_unexplained_ones():
    from flexarm.pipeline.reporting.tables import difference_notes, differences

    full, study_full = np.array([10.0, 20.0]), np.array([10.05, 19.0])
    diffs = differences(full, {"guyan": {8: np.array([10.5, 20.0])}}, study_full,
                        {"guyan": {8: np.array([10.0, 25.0])}})
    assert diffs == {"full": ["f2: 20.00 vs 19.00 Hz (+5.26 %)"],
                     "guyan": ["f1 with 8: 10.50 vs 10.00 Hz (+5.00 %)",
                               "f2 with 8: 20.00 vs 25.00 Hz (-20.00 %)"]}
    notes = difference_notes(diffs, {"guyan": "a tie"})
    assert notes[0].endswith("UNEXPLAINED (no cause identified yet).") and "Explained: a tie" in notes[1]


def test_timing_table_cells_are_single_numbers_with_spread(tmp_path):
    rep = report_node("table_2_8")
    rep = {**rep, "repeats": 2, "rows": {"group": "rates", "values": ["qp"]}, "peers": rep["peers"][:1]}
    from flexarm.pipeline.reporting.tables import timing_jobs

    jobs = timing_jobs("table_2_8", rep)
    execute(jobs, tmp_path, in_process=True)
    table = timing_table("table_2_8", rep, tmp_path)
    _, header, rows = table.blocks[0]
    assert header[2:] == ["ours median (ms)", "ours spread max-min (ms)", "study VAX-8800 (ms)",
                          "study / ours (1)"]
    for row in rows:
        for cell in row[2:]:
            assert cell == "—" or np.isfinite(float(cell))   # one number per cell
    assert len(jobs) == 2 and all(j.repeats == 2 for j in jobs)   # qp and the DAQP peer: one run each
    values = [t["rates_solve_median_s"] * 1e3 for t in timings(jobs[0], tmp_path)]
    with h5py.File(jobs[0].result(tmp_path)) as f:                 # the first is the stored run's
        assert values[0] == f["/timing"].attrs["rates_solve_median_s"] * 1e3
    assert not list(jobs[0].run_dir(tmp_path).glob(".repeat-*"))   # the repeats leave no folder
    assert float(rows[0][2]) == pytest.approx(np.median(values), rel=1e-3)
    assert float(rows[0][3]) == pytest.approx(max(values) - min(values), rel=1e-3, abs=1e-6)
    assert float(rows[0][4]) == 18.0 and rows[1][0] == "qp (qpsolvers DAQP)"
    # DAQP's own calls and flexarm's wrapper around them, measured apart
    assert rows[2][0] == "qp (qpsolvers DAQP): the backend's calls alone (median per sample)"
    assert rows[3][0] == "qp (qpsolvers DAQP): flexarm around them (median per sample)"
    assert float(rows[2][2]) > 0 and float(rows[3][2]) > 0 and rows[2][4] == "—"


def test_timed_backend_calls_counts_each_qpsolvers_call_and_restores_it():
    import qpsolvers

    from flexarm.pipeline.reporting.peer_share import timed_backend_calls

    original = qpsolvers.solve_problem
    P, q = np.eye(2), np.array([-1.0, -2.0])
    with timed_backend_calls() as calls:
        for _ in range(3):
            x = qpsolvers.solve_problem(qpsolvers.Problem(P, q), solver="daqp").x
    assert len(calls) == 3 and all(c > 0 for c in calls) and qpsolvers.solve_problem is original
    np.testing.assert_allclose(x, [1.0, 2.0], atol=1e-12)     # min ½‖x‖² − x₁ − 2x₂


def test_timing_table_refuses_an_unknown_metric_and_flags_partial_runs(tmp_path):
    rep = report_node("table_2_8")
    rep = {**rep, "repeats": 1, "rows": {"group": "rates", "values": ["qp"]}, "peers": []}
    from flexarm.pipeline.errors import FlexarmError
    from flexarm.pipeline.reporting.tables import timing_jobs

    jobs = timing_jobs("table_2_8", rep)
    execute(jobs, tmp_path, in_process=True)
    with pytest.raises(FlexarmError, match="rates_solve_mediam_s.*known: .*rates_solve_median_s"):
        timing_table("table_2_8", {**rep, "metric": "rates_solve_mediam_s"}, tmp_path)
    with h5py.File(jobs[0].result(tmp_path), "a") as f:
        f.attrs["status"] = "partial"
    notes = " ".join(timing_table("table_2_8", rep, tmp_path).notes)
    assert "PARTIAL runs" in notes and "qp / t3r3" in notes
    assert "VAX-8800 times, converted to ms" in notes and "VAX-8800 seconds" not in notes


def test_experiments_needing_the_same_computation_share_one_run():
    """Figs. 2.10–2.12 (T3R3 on the plate, θ1…θ3) are one run; a changed number is another."""
    keys = {make_job([f"experiment={n}"]).key for n in ("fig_2_10", "fig_2_11", "fig_2_12")}
    assert len(keys) == 1
    assert make_job(["experiment=fig_2_10", "task.dt=0.0177"]).key not in keys
    # a figure and a timing table of the same computation share it too (the table's repeats are
    # timed executions of that one run, docs/report.md)
    assert make_job(["experiment=table_2_8", "rates=qp", "robot=t3r3"], repeats=3).key in keys
    shared = [j.key for j in jobs_of("fig_3_4", report_node("fig_3_4"))]
    assert shared == [j.key for j in jobs_of("fig_3_6", report_node("fig_3_6"))] and len(set(shared)) == 2


def test_figure_captions_never_call_our_run_the_study():
    from flexarm.pipeline.reporting.figures import caption

    for name in experiment_names("figures"):
        rep = report_node(name)
        if rep.get("kind") != "figure":
            continue
        assert not any(s["label"].lower().startswith("study") for s in rep.get("series") or []), name
        text = caption(name, rep)
        assert f"the study printed its {rep['ref']}" in text and "Every curve is flexarm's" in text
        assert f"(its list of figures: \"{rep['robot']}, {rep['task']}: " in text


def test_runs_are_hydra_runs_reused_while_fresh_and_rerun_when_stale(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["figures", "--only", "fig_2_19"]) == 0          # default --out: ./runs/report
    out = tmp_path / "runs" / "report"
    assert (out / "fig_2_19.png").is_file() and (out / "fig_2_19.csv").is_file()
    job = make_job(["experiment=fig_2_19"])
    run_dir = job.run_dir(out)
    assert (run_dir / ".hydra" / "overrides.yaml").is_file()     # an ordinary Hydra run
    with h5py.File(job.result(out)) as f:
        assert "experiment=fig_2_19" in json.loads(f.attrs["overrides"])
    assert is_fresh(job, out)
    stamp = job.result(out).stat().st_mtime_ns
    execute([job], out)                                        # fresh: not run again
    assert job.result(out).stat().st_mtime_ns == stamp
    side = run_dir / SIDE_CAR
    side.write_text(json.dumps({"fingerprint": "old code"}))
    assert not is_fresh(job, out)
    execute([job], out)                                        # stale: run again
    assert job.result(out).stat().st_mtime_ns != stamp and is_fresh(job, out)
    assert make_job(["experiment=fig_2_19", "task.dt=0.0177"]).key != job.key


def test_bad_experiment_is_a_clear_failure(tmp_path, capsys):
    assert main(["figures", "--only", "fig_9_99", "--out", str(tmp_path), "--in-process"]) == 1
    assert "fig_9_99" in capsys.readouterr().err


@FIGURES
def test_render_needs_no_rerun(figures):
    path, caption = render("fig_2_22", figures)
    assert path.name == "fig_2_22.png" and "experiment=fig_2_22" in caption


@FIGURES
def test_converged_step_is_converged(figures):
    """Halving the 'converged' step changes the response by < 2 % of its amplitude (Newmark's
    average acceleration is second order: the study's step is far from this)."""
    rep = report_node("fig_3_6")
    conv = jobs_of("fig_3_6", rep)[1]
    dt = float(conv.cfg["transient"]["dt"])
    keep = [o for o in conv.overrides if not o.startswith(("transient.dt=", "progress="))]
    half = make_job([*keep, f"transient.dt={dt / 2}"])
    execute([half], figures, in_process=True)
    with h5py.File(conv.result(figures)) as a, h5py.File(half.result(figures)) as b:
        za = a["/transient/tip_displacement"][()][:, 2]
        zb = b["/transient/tip_displacement"][()][::2, 2][: len(za)]
        with h5py.File(jobs_of("fig_3_6", rep)[0].result(figures)) as c:
            t_study, z_study = c["/transient/t"][()], c["/transient/tip_displacement"][()][:, 2]
        t_conv = a["/transient/t"][()]
    amplitude = np.max(np.abs(za))
    assert np.max(np.abs(za - zb)) < 0.02 * amplitude
    # while the study's step is visibly off the converged curve at its own step times
    assert np.max(np.abs(np.interp(t_study, t_conv, za) - z_study)) > 0.05 * amplitude


@FIGURES
def test_index_lists_every_figure_once(figures):
    rows = [r for r in (figures / "index.md").read_text().splitlines() if r.startswith("| fig_")]
    assert sorted(r.split("|")[1].strip() for r in rows) == sorted(f"{n}.png" for n in SPEC_FIGURES)
    assert all("experiment=" in r for r in rows)
