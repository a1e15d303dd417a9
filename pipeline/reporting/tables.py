"""Tables of the report, from stored results, with the study's values beside ours.

``report.table`` of a ``table_*`` experiment selects the kind:

- ``solve_time`` (Tables 2.7, 2.8, 3.2): for each (row, column) choice, one run executed
  ``repeats`` times in one process; each execution gives ``metric`` (a ``/timing`` attribute, s;
  an unknown name is refused with the known ones); a cell is the median over the executions,
  with the spread (max − min) in its own column, the
  study's VAX-8800 time (converted to the table's unit) and the ratio. ``peers`` are extra rows
  (established solvers run through the same pipeline, e.g. a qpsolvers backend). A ``partial``
  run is flagged in the notes (its samples that failed are not in its median).
- ``frequencies`` (Tables 3.6–3.8): f1…f6 of the full model and of each reduction for 8…15
  coordinates, the error against the full model, the study's values (``reference``) and every
  difference from the study beyond 1 % (:data:`DIFFERENCE_TOL`), in both directions, each with
  its explanation from ``report.explanations`` (per method) or listed as unexplained. Only
  complete runs are tabulated.

Every table is a list of rows of single numbers or labels (one cell = one number), written as
Markdown and CSV by :mod:`pipeline.report`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from ..errors import FlexarmError
from ..store import result_schema as rs
from .peer_share import backend_times
from .runs import USABLE, Job, make_job, run_status, timings


@dataclass
class Table:
    """A rendered table: ``blocks`` of (heading, header row, rows), notes, and the CSV rows."""

    blocks: list[tuple[str, list[str], list[list[str]]]] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    csv_header: list[str] = field(default_factory=list)
    csv_rows: list[list[Any]] = field(default_factory=list)


def _num(v: float | None, fmt: str = ".4g") -> str:
    return "—" if v is None or not np.isfinite(v) else format(v, fmt)


# ---------------------------------------------------------------------------- solve times
_UNIT_SCALE = {"s": 1.0, "ms": 1e3, "us": 1e6}
def _timing_cases(name: str, rep: dict[str, Any]) -> list[tuple[str, str, list[str]]]:
    """(row label, column label, overrides) of every measured case, peers last."""
    rows, cols = rep["rows"], rep["columns"]
    cases = [(r, c, [f"{rows['group']}={r}", f"{cols['group']}={c}"])
             for r in rows["values"] for c in cols["values"]]
    for peer in rep.get("peers") or []:
        for c in cols["values"]:
            cases.append((peer["label"], c, [*peer["overrides"], f"{cols['group']}={c}"]))
    return cases


def timing_jobs(name: str, rep: dict[str, Any]) -> list[Job]:
    """One run per case of a solve-time table, executed ``repeats`` times (the repeats are the
    same computation: one key, their timings kept apart)."""
    n = int(rep.get("repeats", 3))
    return [make_job([f"experiment={name}", *ov], repeats=n) for _, _, ov in _timing_cases(name, rep)]


def _metric(job: Job, out: Path, metric: str) -> tuple[list[float], str]:
    """(``metric`` of each timed execution of ``job``'s run in s, the run's status).

    Raises:
        FlexarmError: the run is not usable, or has no ``/timing`` attribute ``metric``.
    """
    status, error = run_status(job, out)
    if status not in USABLE:
        raise FlexarmError(f"{job.result(out)}: run {status}: {error}")
    runs = timings(job, out)
    missing = [t for t in runs if metric not in t]
    if missing:
        known = sorted(k for k in missing[0] if k.endswith("_s"))
        raise FlexarmError(f"report.metric={metric!r}: not a {rs.TIMING} attribute of {job.result(out)}; "
                           f"known: {', '.join(known)}.")
    return [float(t[metric]) for t in runs], status


def timing_table(name: str, rep: dict[str, Any], out: Path) -> Table:
    """The solve-time table of experiment ``name`` (see the module docstring)."""
    n = int(rep.get("repeats", 3))
    jobs = iter(timing_jobs(name, rep))
    ref = rep.get("reference_s") or {}
    col_values = list(rep["columns"]["values"])
    unit = str(rep.get("unit", "ms"))
    scale = _UNIT_SCALE.get(unit)
    if scale is None:
        raise FlexarmError(f"experiment {name}: report.unit={unit!r}; use one of {sorted(_UNIT_SCALE)}.")
    header = [rep["rows"]["group"], rep["columns"]["group"], f"ours median ({unit})",
              f"ours spread max-min ({unit})", f"study VAX-8800 ({unit})", "study / ours (1)"]
    rows: list[list[str]] = []
    csv_rows: list[list[Any]] = []
    partial: list[str] = []
    for r, c, _ in _timing_cases(name, rep):
        measured, status = _metric(next(jobs), out, rep["metric"])
        values = np.array(measured)
        partial += [f"{r} / {c}"] * (status != "complete")
        med, spread = float(np.median(values)), float(values.max() - values.min())
        study_row = ref.get(r)
        study = None if study_row is None else study_row[col_values.index(c)]
        ratio = None if study is None or not med > 0 else study / med
        study_u = None if study is None else study * scale
        rows.append([r, c, _num(med * scale), _num(spread * scale), _num(study_u), _num(ratio, ".3g")])
        csv_rows.append([r, c, med * scale, spread * scale, study_u, ratio])
    for peer in [p for p in rep.get("peers") or [] if p.get("backend_share")]:
        for c in col_values:
            job = make_job([f"experiment={name}", *peer["overrides"], f"{rep['columns']['group']}={c}"])
            shares = np.array([backend_times(job, out) for _ in range(n)])
            for label, k in (("the backend's calls alone", 0), ("flexarm around them", 1)):
                med, spread = float(np.median(shares[:, k])), float(np.ptp(shares[:, k]))
                rows.append([f"{peer['label']}: {label} (median per sample)", c, _num(med * scale),
                             _num(spread * scale), "—", "—"])
                csv_rows.append([f"{peer['label']}: {label} (median per sample)", c, med * scale,
                                 spread * scale, None, None])
    split = [p["label"] for p in rep.get("peers") or [] if p.get("backend_share")]
    peers = ", ".join(p["label"] for p in rep.get("peers") or [])
    notes = [f"ours: median of `{rep['metric']}` (in {unit}) over {n} executions of each case's run, "
             "one after another in one process (numba's compile and cache-load seconds are not in "
             "a stage's time; every execution's numbers are checked equal to the stored run's); "
             f"spread: max − min over those executions. Study: the reference study's VAX-8800 "
             f"times, converted to {unit} "
             "(docs/method.md §4.2, §5, §6.8). The two machines differ by decades of hardware: the "
             "ratio says how much faster this machine and code are, not which method is better."]
    if partial:
        notes.append("PARTIAL runs (some samples failed; their times are not in the median): "
                     + "; ".join(sorted(set(partial))) + ".")
    if peers:
        notes.append(f"Peers measured in the same invocation, same task and machine: {peers}.")
    if split:
        notes.append(f"Split of {', '.join(split)}: the stored run's rate problems solved again in "
                     "the report's process with every qpsolvers.solve_problem call timed; 'the "
                     "backend's calls alone' is their time (qpsolvers' conversion included), "
                     "'flexarm around them' the rest of the qp plugin's time (proximal rounds' "
                     "set-up, active-set polish, KKT certificate), each sample's two solves "
                     "(velocity, acceleration) together; both are medians over the samples (as "
                     f"the metric), their median over {n} re-solves (spread: max − min).")
    notes += [str(rep[key]) for key in ("variants", "note") if rep.get(key)]
    return Table([("", header, rows)], notes, header, csv_rows)


# ---------------------------------------------------------------------------- frequencies
def frequency_jobs(name: str, rep: dict[str, Any]) -> list[Job]:
    """One run per reduction method (each holds the full model's frequencies too)."""
    return [make_job([f"experiment={name}", f"reduction={m}"]) for m in rep["methods"]]


def _ours(name: str, rep: dict[str, Any], out: Path) -> tuple[np.ndarray, dict[str, dict[int, np.ndarray]]]:
    full, reduced = None, {}
    for method, job in zip(rep["methods"], frequency_jobs(name, rep)):
        with h5py.File(job.result(out), "r") as f:
            status = str(f.attrs.get("status", "?"))
            if status != "complete":
                raise FlexarmError(f"experiment {name}: the {method} run {job.run_dir(out)} is "
                                   f"{status} ({str(f.attrs.get('error', ''))[:200]}): a frequency "
                                   "table needs complete runs.")
            full = f[rs.MODAL_FREQUENCIES.path][()][0]
            sizes = f[rs.REDUCTION_N_RETAINED.at(method).path][()]
            freqs = f[rs.REDUCTION_FREQUENCIES.at(method).path][()]
        reduced[method] = {int(k): v for k, v in zip(sizes, freqs)}
    return full, reduced


def _err(values: np.ndarray, full: np.ndarray) -> np.ndarray:
    return 100.0 * (np.asarray(values, float) - full) / full


def _study(ref: dict[str, Any] | None) -> tuple[np.ndarray | None, dict[str, dict[int, np.ndarray]]]:
    if not ref:
        return None, {}
    conv = lambda row: np.array([np.nan if v is None else float(v) for v in row])  # noqa: E731
    return conv(ref["full"]), {m: {int(k): conv(v) for k, v in ref.get(m, {}).items()}
                               for m in ("guyan", "cms")}


#: relative difference from the study (%) beyond which a value is explained or listed unexplained
DIFFERENCE_TOL = 1.0


def differences(ours_full: np.ndarray, ours: dict[str, dict[int, np.ndarray]],
                study_full: np.ndarray, study: dict[str, dict[int, np.ndarray]],
                tol: float = DIFFERENCE_TOL) -> dict[str, list[str]]:
    """Every frequency of ours more than ``tol`` % above or below the study's, per method
    (``full`` for the full model): ``"f5 with 10: 256.86 vs 244.60 Hz (+5.01 %)"``."""
    out: dict[str, list[str]] = {}
    pairs = [("full", None, ours_full, study_full)] + [
        (m, n, ours[m][n], s) for m in study for n, s in sorted(study[m].items()) if n in ours.get(m, {})]
    for method, n, o, s in pairs:
        d = 100.0 * (np.asarray(o, float) - s) / s
        for k in np.flatnonzero(np.isfinite(d) & (np.abs(d) > tol)):
            where = f"f{k + 1}" + ("" if n is None else f" with {n}")
            out.setdefault(method, []).append(f"{where}: {o[k]:.2f} vs {s[k]:.2f} Hz ({d[k]:+.2f} %)")
    return out


def difference_notes(diffs: dict[str, list[str]], explanations: dict[str, str]) -> list[str]:
    """One note per method: its differences beyond the tolerance, then why (or "unexplained")."""
    notes = []
    for method, items in diffs.items():
        why = explanations.get(method)
        label = "full model" if method == "full" else method
        notes.append(f"Ours vs the study beyond {DIFFERENCE_TOL:g} % ({label}): " + "; ".join(items)
                     + (f". Explained: {why}" if why else ". UNEXPLAINED (no cause identified yet)."))
    return notes


def frequency_table(name: str, rep: dict[str, Any], out: Path) -> Table:
    """The frequency table of experiment ``name`` (see the module docstring)."""
    full, reduced = _ours(name, rep, out)
    modes = [f"f{k + 1} (Hz)" for k in range(len(full))]
    ours_rows = [["full"] + [_num(v, ".4f") for v in full]]
    err_rows = []
    csv_rows: list[list[Any]] = []
    study_full, study = _study(rep.get("reference"))
    for k, v in enumerate(full):
        csv_rows.append(["full", None, k + 1, v, 0.0, None if study_full is None else study_full[k], 0.0])
    for method in rep["methods"]:
        for n, fr in sorted(reduced[method].items()):
            e = _err(fr, full)
            ours_rows.append([f"{method} {n}"] + [_num(v, ".4f") for v in fr])
            err_rows.append([f"{method} {n}"] + [_num(v, "+.3f") for v in e])
            s = study.get(method, {}).get(n)
            for k in range(len(full)):
                se = None if s is None else float(_err(s, study_full)[k])
                csv_rows.append([method, n, k + 1, float(fr[k]), float(e[k]),
                                 None if s is None else s[k], se])
    blocks = [("Ours: natural frequencies", ["model"] + modes, ours_rows),
              ("Ours: error against our full model (%)", ["model"] + [m.replace("Hz", "%") for m in modes],
               err_rows)]
    notes = []
    if study_full is not None:
        s_rows = [["full"] + [_num(v, ".3f") for v in study_full]]
        s_err = []
        for method in rep["methods"]:
            for n, s in sorted(study.get(method, {}).items()):
                s_rows.append([f"{method} {n}"] + [_num(v, ".3f") for v in s])
                s_err.append([f"{method} {n}"] + [_num(v, "+.3f") for v in _err(s, study_full)])
        blocks += [(f"Study ({rep['ref']} of the study, as transcribed in configs/experiment/{name}.yaml; "
                    "— = illegible in the scan)",
                    ["model"] + modes, s_rows),
                   ("Study: error against the study's full model (%)",
                    ["model"] + [m.replace("Hz", "%") for m in modes], s_err)]
        d = _err(full, study_full)
        notes.append("Our full model against the study's: " +
                     ", ".join(f"f{k + 1} {v:+.3f} %" for k, v in enumerate(d)) + ".")
        notes += difference_notes(differences(full, reduced, study_full, study),
                                  dict(rep.get("explanations") or {}))
    else:
        notes.append(str(rep.get("reference_note", "The study's values of this table are not "
                                                  "legible in the scan.")))
    notes += [str(rep[key]) for key in ("variants", "note") if rep.get(key)]
    header = ["model", "n_retained (1)", "mode (1)", "ours (Hz)", "ours error vs full (%)",
              "study (Hz)", "study error vs study full (%)"]
    return Table(blocks, notes, header, csv_rows)
