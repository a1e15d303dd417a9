"""Regenerate the reference study's figures and tables (``make figures`` / ``make tables``).

Each figure/table is an experiment config (``configs/experiment/fig_*.yaml``, ``table_*.yaml``):
the overrides of the run(s) it needs plus a ``report`` node saying what to draw or tabulate.
The runs are ordinary Hydra runs of ``flexarm`` into ``<out>/runs/<key>/`` (re-used while fresh,
re-run when the config or the code changed; :mod:`pipeline.reporting.runs`); then every output is
rendered from the stored results: ``<out>/<name>.png`` + ``<name>.csv`` (figures),
``<out>/<name>.md`` + ``<name>.csv`` (tables), and ``<out>/index.md`` listing them with captions.
Every table puts the study's value (where the study gives one) beside ours; every figure says
that the study printed it as a curve (no numbers to set beside ours). The runs of all the
experiments asked for are collected first and each distinct run (by key) is run once, all of them
in one child process.

Usage: ``python -m flexarm.pipeline.report figures|tables|all [--only NAME …] [--out DIR]
[--force]``; ``--out`` defaults to ``./runs/report`` under the current directory.
"""

from __future__ import annotations

import argparse
import csv
import logging
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .errors import FlexarmError
from .machine import machine
from .registry import CONFIG_DIR
from .reporting.figures import draw_figure, figure_jobs
from .reporting.maps import draw_map, map_jobs
from .reporting.runs import Job, compose_checked, compose_config, run_jobs
from .reporting.tables import Table, frequency_jobs, frequency_table, timing_jobs, timing_table

__all__ = ["compose_config", "experiment_names", "main", "render", "report_node"]

log = logging.getLogger("flexarm.report")

def _no_runs(name: str, rep: dict[str, Any]) -> list[Job]:
    return []


def _lp_stacked(name: str, rep: dict[str, Any], out: Path) -> Table:
    """Table 3.5 (:mod:`pipeline.report_lp`: solved here, no pipeline run)."""
    from .report_lp import lp_stacked_table, table_notes

    rows = lp_stacked_table(rep)
    return Table([("", rows[0], rows[1:])], table_notes(rep), rows[0], rows[1:])


#: report.table kind → (the runs it needs, the table rendered from them)
TABLE_KINDS: dict[str, tuple[Callable[[str, dict], list[Job]], Callable[[str, dict, Path], Table]]] = {
    "solve_time": (timing_jobs, timing_table),
    "frequencies": (frequency_jobs, frequency_table),
    "lp_stacked": (_no_runs, _lp_stacked),
}


def experiment_names(kind: str) -> list[str]:
    """``fig_*`` or ``table_*`` experiment names, in natural order."""
    prefixes = ("fig_", "map_") if kind == "figures" else ("table_",)
    names = [p.stem for prefix in prefixes
             for p in (CONFIG_DIR / "experiment").glob(f"{prefix}*.yaml")]
    return sorted(names, key=lambda n: [int(x) if x.isdigit() else x for x in n.split("_")])


#: environment variable of the quick check (docs/report.md): every output, shortened
QUICK_ENV = "FLEXARM_REPORT_QUICK"


def quick() -> bool:
    """True when ``FLEXARM_REPORT_QUICK`` is set to anything but ``""``/``0``."""
    return os.environ.get(QUICK_ENV, "") not in ("", "0")


def report_node(name: str) -> dict[str, Any]:
    """The ``report`` node of experiment ``name``; under :func:`quick`, a timing table executes
    each run once and Table 3.5 solves its smallest LP once (``quick: true`` marks the output)."""
    rep = compose_checked([f"experiment={name}", "progress=false"]).get("report")  # = its job's
    if not rep:
        raise FlexarmError(f"experiment {name}: no report node (configs/experiment/{name}.yaml).")
    if quick() and rep.get("table") in ("solve_time", "lp_stacked"):
        rep = {**rep, "repeats": 1, "quick": True}
        if rep["table"] == "lp_stacked":
            rep["sides"] = list(rep["sides"])[:1]
    return rep


def _table_kind(name: str, rep: dict[str, Any]):
    try:
        return TABLE_KINDS[rep["table"]]
    except KeyError:
        raise FlexarmError(f"experiment {name}: unknown report.table {rep.get('table')!r}; "
                           f"use one of {sorted(TABLE_KINDS)}.") from None


def jobs_of(name: str, rep: dict[str, Any]) -> list[Job]:
    """The runs experiment ``name`` needs."""
    if rep.get("kind") == "figure":
        return figure_jobs(name, rep)
    if rep.get("kind") == "map":
        return map_jobs(name, rep)
    return _table_kind(name, rep)[0](name, rep)


def _markdown(name: str, rep: dict[str, Any], table: Table) -> str:
    m = machine()
    lines = [f"# {rep['ref']}: {rep['title']}", "",
             f"Config: `experiment={name}` (configs/experiment/{name}.yaml). Machine: {m['cpu']}, "
             f"{m['cores']} cores, Python {m['python']}; the study: VAX-8800.", ""]
    if rep.get("quick"):
        lines += [f"**QUICK check ({QUICK_ENV}=1): one execution per case, only the first size; "
                  "not the table's measurement.**", ""]
    for heading, header, rows in table.blocks:
        if heading:
            lines += [f"**{heading}**", ""]
        lines += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(r) + " |" for r in rows] + [""]
    lines += [f"Note: {n}" for n in table.notes]
    return "\n".join(lines) + "\n"


def _write_table(name: str, rep: dict[str, Any], out: Path) -> tuple[Path, str]:
    table = _table_kind(name, rep)[1](name, rep, out)
    md = out / f"{name}.md"
    md.write_text(_markdown(name, rep, table))
    with open(out / f"{name}.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(table.csv_header)
        w.writerows([["" if v is None else v for v in row] for row in table.csv_rows])
    return md, f"{rep['ref']}: {rep['title']}. Config: experiment={name}."


def render(name: str, out: Path) -> tuple[Path, str]:
    """Render experiment ``name`` from its stored runs; returns (main output, caption)."""
    rep = report_node(name)
    if rep.get("kind") == "figure":
        fig = draw_figure(name, rep, out)
        return fig.png, fig.caption
    if rep.get("kind") == "map":
        return draw_map(name, rep, out)
    return _write_table(name, rep, out)


def _write_index(out: Path, done: list[tuple[str, Path, str]]) -> None:
    """``out/index.md``: one row per output, merged with the rows of earlier invocations."""
    index = out / "index.md"
    rows: dict[str, str] = {}
    if index.is_file():
        for line in index.read_text().splitlines()[4:]:
            if line.startswith("| ") and line.count("|") >= 5:
                rows[line.split("|")[1].strip().rsplit(".", 1)[0]] = line
    for n, p, cap in done:
        kind = "figures" if n.startswith("fig") else "tables"
        rows[n] = (f"| {p.name} | {p.with_suffix('.csv').name} | {cap} | "
                   f"`python -m flexarm.pipeline.report {kind} --only {n}` |")
    order = {n: i for i, n in enumerate(experiment_names("figures") + experiment_names("tables"))}
    lines = ["# Reference study: regenerated figures and tables", "",
             "| output | data | caption | command |", "|---|---|---|---|"]
    lines += [rows[n] for n in sorted(rows, key=lambda n: (order.get(n, len(order)), n))]
    index.write_text("\n".join(lines) + "\n")


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    ap = argparse.ArgumentParser(prog="python -m flexarm.pipeline.report",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=["figures", "tables", "all"])
    ap.add_argument("--only", nargs="*", help="experiment names (default: all of that kind)")
    ap.add_argument("--out", type=Path, default=Path.cwd() / "runs" / "report",
                    help="output directory (default: ./runs/report)")
    ap.add_argument("--force", action="store_true", help="re-run fresh results too")
    ap.add_argument("--in-process", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    out = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    kinds = ["figures", "tables"] if args.what == "all" else [args.what]
    names = args.only or [n for k in kinds for n in experiment_names(k)]
    failures = 0
    done: list[tuple[str, Path, str]] = []
    needs: dict[str, list[Job]] = {}
    for name in names:          # every experiment's runs first: a shared run runs once
        try:
            needs[name] = jobs_of(name, report_node(name))
        except FlexarmError as exc:
            failures += 1
            print(f"{name}: FAILED: {exc}", file=sys.stderr)
    run_errors = run_jobs([j for jobs in needs.values() for j in jobs], out, args.force,
                          args.in_process)
    for name, jobs in needs.items():
        try:
            errors = [run_errors[j.key] for j in jobs if j.key in run_errors]
            if errors:
                raise FlexarmError(errors[0])
            path, cap = render(name, out)
            done.append((name, path, cap))
            print(f"{name}: {path}")
        except FlexarmError as exc:
            failures += 1
            print(f"{name}: FAILED: {exc}", file=sys.stderr)
    _write_index(out, done)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
