"""``flexarm-compare PATH…``: one table of the key figures of one run, many runs or a sweep.

PATH may be a ``result.h5`` file, a run directory or any directory holding run directories
(a sweep); all ``result.h5`` found below are read. The table is printed and written as CSV
(``--csv FILE``, default ``comparison.csv`` in the current directory; ``--csv -`` to skip).
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from .store.hdf5 import RESULT_NAME


def find_results(paths: list[str]) -> list[Path]:
    """All result files named by ``paths`` (files, run dirs, sweep dirs), sorted, unique."""
    found: list[Path] = []
    for raw in paths:
        p = Path(raw)
        if p.is_file():
            found.append(p)
        elif p.is_dir():
            found.extend(sorted(p.rglob(RESULT_NAME)))
        else:
            raise FileNotFoundError(f"{raw}: no such file or directory")
    return sorted(set(found))


def _get(f: h5py.File, path: str) -> np.ndarray | None:
    return f[path][()] if path in f else None


def key_figures(path: Path) -> dict[str, Any]:
    """The key figures of one result file as a flat dict (SI units)."""
    with h5py.File(path, "r") as f:
        choices = json.loads(f.attrs.get("choices", "{}"))
        row: dict[str, Any] = {
            "run": str(path.parent), "status": f.attrs.get("status", "?"),
            "robot": f["/robot"].attrs.get("name", "") if "/robot" in f else "",
            "task": choices.get("task", ""), "ik": choices.get("ik", ""),
            "rates": choices.get("rates", ""), "linsolver": choices.get("linsolver", ""),
        }
        t = _get(f, "/task/t")
        row["samples"] = 0 if t is None else len(t)
        ok = _get(f, "/kinematics/success")
        if ok is not None:
            row["ik_success_%"] = round(100.0 * float(np.mean(ok)), 2)
            row["ik_max_residual_m"] = float(np.max(_get(f, "/kinematics/residual")))
            row["ik_median_time_s"] = float(np.median(_get(f, "/kinematics/solve_time_s")))
        rt = _get(f, "/kinematics/rates_solve_time_s")
        if rt is not None:
            row["rates_median_time_s"] = float(np.median(rt))
        freqs = _get(f, "/modal/frequencies_hz")
        if freqs is not None and freqs.size:
            for k in range(min(6, freqs.shape[1])):
                row[f"f{k + 1}_hz"] = float(freqs[0, k])
        tip = _get(f, "/transient/tip_displacement")
        if tip is not None and tip.size:
            row["max_tip_disp_m"] = float(np.max(np.linalg.norm(tip, axis=1)))
        if "/timing" in f:
            for k, v in f["/timing"].attrs.items():
                if k.endswith("_s") and not k.startswith(("ik_", "rates_")):
                    row[f"time_{k}"] = float(v)
        if row["status"] != "complete":
            row["error"] = str(f.attrs.get("error", ""))[:200]
    return row


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def format_table(rows: list[dict[str, Any]]) -> str:
    """Rows as an aligned plain-text table (columns = union of keys, in first-seen order)."""
    cols: list[str] = []
    for r in rows:
        cols.extend(k for k in r if k not in cols)
    cells = [cols] + [[_fmt(r.get(c, "")) for c in cols] for r in rows]
    widths = [max(len(line[i]) for line in cells) for i in range(len(cols))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(line, widths)) for line in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def write_csv(rows: list[dict[str, Any]], path: Path) -> None:
    """Write rows as CSV (columns = union of keys)."""
    cols: list[str] = []
    for r in rows:
        cols.extend(k for k in r if k not in cols)
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)


def main(argv: list[str] | None = None) -> int:
    """Console-script entry point; returns the exit code."""
    ap = argparse.ArgumentParser(prog="flexarm-compare", description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="+", help="result.h5 files, run dirs or sweep dirs")
    ap.add_argument("--csv", default="comparison.csv", help="CSV output file ('-' for none)")
    args = ap.parse_args(argv)
    try:
        files = find_results(args.paths)
    except FileNotFoundError as exc:
        print(f"flexarm-compare: error: {exc}", file=sys.stderr)
        return 2
    if not files:
        print(f"flexarm-compare: error: no {RESULT_NAME} under {' '.join(args.paths)}; give a run "
              "directory, a sweep directory or a result file.", file=sys.stderr)
        return 2
    rows = []
    for p in files:
        try:
            rows.append(key_figures(p))
        except (OSError, KeyError) as exc:
            print(f"flexarm-compare: warning: cannot read {p}: {exc}", file=sys.stderr)
    print(format_table(rows))
    if args.csv != "-":
        write_csv(rows, Path(args.csv))
        print(f"\nwrote {args.csv} ({len(rows)} runs)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
