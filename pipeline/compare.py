"""``flexarm-compare PATH…``: one table of the key figures of one run, many runs or a sweep.

PATH may be a ``result.h5`` file, a run directory or any directory holding run directories
(a sweep); all ``result.h5`` found below are read through xarray (one ``Dataset`` per group) into
a pandas ``DataFrame``, one row per run. Each row names the run's overrides (``.hydra`` /
the ``overrides`` attribute), so the rows of a sweep are told apart. A sweep's job that left no
``result.h5`` (refused before any stage ran, or killed) is a row too, from its
``job_status.json`` record: its status and message in the ``status`` and ``error`` columns. Columns whose value is the
same for every run are printed once above the table; the rest is wrapped into blocks that fit
the terminal (``--columns`` picks columns, ``--width`` sets the width).

Outputs: ``--csv FILE`` and ``--markdown FILE`` (``-`` to skip); by default
``comparison.csv`` and ``comparison.md`` beside the runs compared (their common parent
directory), never in the current directory. They are written before the table is printed, so a
closed pipe (``flexarm-compare DIR | head -3``) loses only the terminal text.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import textwrap
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import xarray as xr
import yaml

from .store import result_schema as rs
from .store.hdf5 import RESULT_NAME
from .sweep import JOB_STATUS

KEY_COLUMNS = ("run", "overrides")


def find_results(paths: list[str]) -> list[Path]:
    """All result files named by ``paths`` (files, run dirs, sweep dirs), sorted, unique."""
    found: list[Path] = []
    for raw in paths:
        p = Path(raw)
        if p.is_file():
            found.append(p.resolve())
        elif p.is_dir():
            found.extend(q.resolve() for q in sorted(p.rglob(RESULT_NAME)))
        else:
            raise FileNotFoundError(f"{raw}: no such file or directory")
    return sorted(set(found))


def find_job_records(paths: list[str]) -> list[Path]:
    """The ``job_status.json`` records under ``paths`` whose job folder has no result file."""
    found: set[Path] = set()
    for raw in paths:
        p = Path(raw)
        if p.is_dir():
            found |= {q.resolve() for q in p.rglob(JOB_STATUS) if not (q.parent / RESULT_NAME).exists()}
    return sorted(found)


def _hydra_overrides(job_dir: Path) -> list[str]:
    try:
        return [str(o) for o in yaml.safe_load((job_dir / ".hydra" / "overrides.yaml").read_text()) or []]
    except (OSError, yaml.YAMLError, TypeError):
        return []


def job_record_row(record: Path) -> dict[str, Any]:
    """The row of a job without a result file: run folder, overrides, status and message."""
    try:
        meta = json.loads(record.read_text())
    except (OSError, ValueError) as exc:
        meta = {"status": "failed", "message": f"unreadable {record.name}: {exc}"}
    overrides = _hydra_overrides(record.parent)
    return {"run": str(record.parent),
            "overrides": " ".join(o for o in overrides if o != "progress=false"),
            "status": str(meta.get("status", "failed")),
            "error": str(meta.get("message", ""))[:200]}


def _group(path: Path, group: str) -> xr.Dataset | None:
    """The group ``group`` (a schema group path, ``/`` = root) as an xarray Dataset, or None."""
    try:
        return xr.open_dataset(path, group=group, engine="h5netcdf", phony_dims="sort")
    except (OSError, KeyError, ValueError):
        return None


def _text(value: Any) -> str:
    return value.decode() if isinstance(value, bytes) else str(value)


def key_figures(path: Path) -> dict[str, Any]:
    """The key figures of one result file as a flat dict (SI units in the column names)."""
    root = _group(path, rs.ROOT)
    attrs = root.attrs if root is not None else {}
    choices = json.loads(_text(attrs.get("choices", "{}")))
    overrides = json.loads(_text(attrs.get("overrides", "[]"))) or _hydra_overrides(path.parent)
    row: dict[str, Any] = {
        "run": str(path.parent), "overrides": " ".join(o for o in overrides if o != "progress=false"),
        "status": _text(attrs.get("status", "?")),
        "robot": choices.get("robot", ""), "task": choices.get("task", ""),
        "ik": choices.get("ik", ""), "rates": choices.get("rates", ""),
        "linsolver": choices.get("linsolver", ""), "reduction": choices.get("reduction", ""),
    }
    robot = _group(path, rs.ROBOT)
    if robot is not None:
        row["robot"] = _text(robot.attrs.get("name", row["robot"]))
    task = _group(path, rs.TASK)
    row["samples"] = int(task.sizes.get(rs.TASK_T.dims[0], 0)) if task is not None else 0
    kin = _group(path, rs.KINEMATICS)
    if kin is not None and rs.KIN_SUCCESS.name in kin:
        row["ik_success_%"] = round(100.0 * float(kin[rs.KIN_SUCCESS.name].mean()), 2)
        row["ik_max_residual_m"] = float(kin[rs.KIN_RESIDUAL.name].max())
        row["ik_median_time_s"] = float(kin[rs.KIN_SOLVE_TIME.name].median())
        if rs.KIN_RATES_SOLVE_TIME.name in kin:
            row["rates_median_time_s"] = float(kin[rs.KIN_RATES_SOLVE_TIME.name].median())
    modal = _group(path, rs.MODAL)
    freqs = rs.MODAL_FREQUENCIES.name
    if modal is not None and freqs in modal and modal[freqs].size:
        first = modal[freqs].values[0]
        for k in range(min(6, first.size)):
            row[f"f{k + 1}_hz"] = float(first[k])
    tr = _group(path, rs.TRANSIENT)
    tip = rs.TRANSIENT_TIP.name
    if tr is not None and tip in tr and tr[tip].size:
        row["max_tip_disp_m"] = float(np.max(np.linalg.norm(tr[tip].values, axis=1)))
    timing = _group(path, rs.TIMING)
    if timing is not None:
        for k, v in timing.attrs.items():
            if k.endswith("_s") and not k.startswith(("ik_", "rates_")):
                row[f"time_{k}"] = float(v)
    if row["status"] != "complete":
        row["error"] = _text(attrs.get("error", ""))[:200]
    return row


def comparison_frame(files: list[Path], records: list[Path] = ()) -> pd.DataFrame:
    """One row per result file (see :func:`key_figures`) and per job record without one (see
    :func:`job_record_row`), in run-folder order; ``run`` relative to the common parent."""
    rows = []
    for p in files:
        try:
            rows.append(key_figures(p))
        except (OSError, KeyError, ValueError) as exc:
            print(f"flexarm-compare: warning: cannot read {p}: {exc}", file=sys.stderr)
            rows.append({"run": str(p.parent), "overrides": "", "status": "unreadable",
                         "error": str(exc)[:200]})
    rows += [job_record_row(r) for r in records]
    rows.sort(key=lambda r: [int(x) if x.isdigit() else x for x in Path(r["run"]).parts])
    frame = pd.DataFrame(rows)
    if len(frame):
        base = common_parent([*files, *records])
        frame["run"] = [os.path.relpath(r, base) for r in frame["run"]]
        if "error" in frame:
            frame["error"] = frame["error"].fillna("")
    return frame


def common_parent(files: list[Path]) -> Path:
    """The deepest directory holding every run directory of ``files``."""
    dirs = [str(p.parent) for p in files]
    common = Path(os.path.commonpath(dirs))
    return common.parent if len(files) == 1 else common


def split_constant(frame: pd.DataFrame) -> tuple[dict[str, Any], pd.DataFrame]:
    """(columns with one value for all rows, the frame without them); keys always stay."""
    if len(frame) < 2:
        return {}, frame
    const = {c: frame[c].iloc[0] for c in frame.columns
             if c not in KEY_COLUMNS and frame[c].astype(str).nunique(dropna=False) == 1}
    return const, frame.drop(columns=list(const))


def fit_blocks(frame: pd.DataFrame, width: int) -> list[str]:
    """``frame`` as text blocks no wider than ``width``: the key columns repeat in each block.

    When the overrides are too long to repeat, the first block is a legend (``run: overrides``,
    wrapped) and the other blocks repeat only ``run``.
    """
    keys = [c for c in KEY_COLUMNS if c in frame.columns and frame[c].astype(str).str.len().max()]
    others = [c for c in frame.columns if c not in KEY_COLUMNS]
    legend = []
    if "overrides" in keys and len(frame) and \
            frame["run"].astype(str).str.len().max() + frame["overrides"].str.len().max() + 2 > width // 2:
        pad = frame["run"].astype(str).str.len().max()
        for r, o in zip(frame["run"].astype(str), frame["overrides"]):
            legend += textwrap.wrap(f"{r.rjust(pad)}: {o}", width, subsequent_indent=" " * (pad + 2))
        keys = ["run"]
    text = lambda cols: frame[cols].to_string(index=False, float_format=lambda v: f"{v:.6g}")  # noqa: E731
    blocks, current = [], []
    for c in others:
        trial = keys + current + [c]
        if current and max(map(len, text(trial).splitlines())) > width:
            blocks.append(text(keys + current))
            current = [c]
        else:
            current.append(c)
    if current or not blocks:
        blocks.append(text(keys + current))
    return (["\n".join(legend)] if legend else []) + blocks


def main(argv: list[str] | None = None) -> int:
    """Console-script entry point; returns the exit code."""
    ap = argparse.ArgumentParser(prog="flexarm-compare", description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="+", help="result.h5 files, run dirs or sweep dirs")
    ap.add_argument("--csv", help="CSV output file ('-' for none; default comparison.csv beside the runs)")
    ap.add_argument("--markdown", help="Markdown output file ('-' for none; default comparison.md beside the runs)")
    ap.add_argument("--columns", help="comma-separated columns to show (run and overrides always)")
    ap.add_argument("--width", type=int, help="terminal width (default: the terminal's)")
    args = ap.parse_args(argv)
    try:
        files = find_results(args.paths)
    except FileNotFoundError as exc:
        print(f"flexarm-compare: error: {exc}", file=sys.stderr)
        return 2
    records = find_job_records(args.paths)
    if not files and not records:
        print(f"flexarm-compare: error: no {RESULT_NAME} under {' '.join(args.paths)}; give a run "
              "directory, a sweep directory or a result file.", file=sys.stderr)
        return 2
    frame = comparison_frame(files, records)
    if args.columns:
        wanted = [c.strip() for c in args.columns.split(",") if c.strip()]
        unknown = [c for c in wanted if c not in frame.columns]
        if unknown:
            print(f"flexarm-compare: error: --columns {','.join(unknown)}: no such column; "
                  f"available: {', '.join(frame.columns)}", file=sys.stderr)
            return 2
        shown = frame[[c for c in KEY_COLUMNS if c not in wanted] + wanted]
    else:
        shown = frame
    written = write_outputs(frame, common_parent([*files, *records]), args.csv, args.markdown)
    const, varying = split_constant(shown)
    width = args.width or shutil.get_terminal_size((120, 24)).columns
    lines = []
    if const:
        lines += ["common to all runs: " + ", ".join(f"{k}={v}" for k, v in const.items()), ""]
    lines.append("\n\n".join(fit_blocks(varying, width)))
    lines += [f"\nwrote {target} ({len(frame)} runs)" for target in written]
    return print_or_pipe_closed("\n".join(lines))


def write_outputs(frame: pd.DataFrame, base: Path, csv: str | None, markdown: str | None) -> list[Path]:
    """Write the CSV and Markdown tables (``-`` skips one; default: beside the runs)."""
    written = []
    for flag, default, write in ((csv, "comparison.csv", lambda p: frame.to_csv(p, index=False)),
                                 (markdown, "comparison.md",
                                  lambda p: Path(p).write_text(frame.to_markdown(index=False) + "\n"))):
        if flag == "-":
            continue
        target = Path(flag) if flag else base / default
        write(target)
        written.append(target)
    return written


def print_or_pipe_closed(text: str) -> int:
    """Print ``text``; a reader that closed the pipe early (``| head``) is not an error: 0."""
    try:
        print(text)
        sys.stdout.flush()
    except BrokenPipeError:
        # Python's recipe: point stdout at devnull so the interpreter's final flush is quiet
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    return 0


if __name__ == "__main__":
    sys.exit(main())
