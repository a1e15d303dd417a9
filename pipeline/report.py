"""Regenerate the reference study's figures and tables (``make figures`` / ``make tables``).

Each figure/table is an experiment config (``configs/experiment/fig_*.yaml``,
``table_*.yaml``): the overrides of the run(s) it needs plus a ``report`` node saying what to
draw or tabulate. Runs go through the normal runner into ``runs/report/runs/<key>/`` (identical
configs are run once per invocation); outputs are ``runs/report/<name>.png`` and
``runs/report/<name>.md`` / ``.csv``. Every table puts the study's value (where SPEC gives one)
beside ours.

Usage: ``python -m flexarm.pipeline.report figures|tables|all [--only NAME …]``.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import json
import logging
import sys
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from .errors import FlexarmError
from .machine import machine
from .registry import CONFIG_DIR

REPORT_DIR = Path(__file__).resolve().parents[1] / "runs" / "report"
log = logging.getLogger("flexarm.report")
_RUN_CACHE: dict[str, Path] = {}


def compose_config(overrides: list[str]) -> dict[str, Any]:
    """The resolved plain config (with ``_choices``) of ``overrides``, as the CLI would build it."""
    from hydra import compose, initialize_config_dir
    from omegaconf import OmegaConf

    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
        cfg = compose("config", overrides=overrides, return_hydra_config=True)
        choices = {k: v for k, v in cfg.hydra.runtime.choices.items() if not k.startswith("hydra")}
        body = OmegaConf.masked_copy(cfg, [k for k in cfg if k != "hydra"])
        plain = OmegaConf.to_container(body, resolve=True)
    plain["_choices"] = choices
    return plain


def experiment_names(kind: str) -> list[str]:
    """``fig_*`` or ``table_*`` experiment names, in natural order."""
    prefix = "fig_" if kind == "figures" else "table_"
    names = [p.stem for p in (CONFIG_DIR / "experiment").glob(f"{prefix}*.yaml")]
    return sorted(names, key=lambda n: [int(x) if x.isdigit() else x for x in n.split("_")])


def run_once(overrides: list[str], out_root: Path) -> tuple[Path, dict[str, Any]]:
    """Run the config of ``overrides`` (or reuse this invocation's identical run)."""
    from .runner import run

    cfg = compose_config(overrides + ["progress=false"])
    body = {k: v for k, v in cfg.items() if k not in ("report", "_choices")}
    key = hashlib.sha1(json.dumps(body, sort_keys=True, default=str).encode()).hexdigest()[:12]
    if key not in _RUN_CACHE:
        run_dir = out_root / "runs" / key
        log.info("run %s: %s", key, " ".join(overrides))
        try:
            _RUN_CACHE[key] = run(cfg, run_dir)
        except FlexarmError as exc:
            raise FlexarmError(f"report run {' '.join(overrides)} failed: {exc}") from None
    return _RUN_CACHE[key], cfg


def _joint_units(joint_types: list[str], j: int) -> tuple[float, str]:
    return (1.0, "m") if joint_types[j] == "P" else (180.0 / np.pi, "deg")


def plot_figure(name: str, out_root: Path) -> Path:
    """Draw one ``fig_*`` experiment into ``out_root/<name>.png``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path, cfg = run_once([f"experiment={name}"], out_root)
    rep = cfg["report"]
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    with h5py.File(path) as f:
        t = f["/task/t"][()]
        kind = rep["plot"]
        if kind.startswith("joint_"):
            key = {"joint_position": "q", "joint_velocity": "qd", "joint_acceleration": "qdd"}[kind]
            suffix = {"q": "", "qd": "/s", "qdd": "/s²"}[key]
            values = f[f"/kinematics/{key}"][()]
            types = [s.decode() for s in f["/robot/joint_types"][()]]
            units = set()
            for j1 in rep["joints"]:
                scale, unit = _joint_units(types, j1 - 1)
                units.add(unit + suffix)
                ax.plot(t, values[:, j1 - 1] * scale, marker=".", label=f"joint {j1} ({unit}{suffix})")
            ax.set_ylabel(f"{key} ({units.pop() if len(units) == 1 else 'see legend'})")
        elif kind in ("ee_speed", "ee_acceleration"):
            key = "velocity" if kind == "ee_speed" else "acceleration"
            ax.plot(t, np.linalg.norm(f[f"/task/{key}"][()][:, :3], axis=1), marker=".")
            ax.set_ylabel("speed (m/s)" if kind == "ee_speed" else "acceleration (m/s²)")
        elif kind == "tip_displacement":
            axis = "xyz".index(rep["axis"])
            tt = f["/transient/t"][()]
            ax.plot(tt, f["/transient/tip_displacement"][()][:, axis] * 1e3, marker=".")
            ax.set_ylabel(f"tip displacement {rep['axis'].upper()} (mm)")
            t = tt
        else:
            raise FlexarmError(f"experiment {name}: unknown report.plot {kind!r}")
    ax.set_xlabel("t (s)")
    ax.set_title(f"{rep['ref']}: {rep['title']}", fontsize=10)
    ax.grid(True, alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    out = out_root / f"{name}.png"
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def _timing(path: Path, metric: str) -> float:
    with h5py.File(path) as f:
        return float(f["/timing"].attrs.get(metric, np.nan))


def _solve_time_table(name: str, rep: dict[str, Any], out_root: Path) -> list[list[str]]:
    rows, cols = rep["rows"], rep["columns"]
    ref = rep.get("reference_s", {}) or {}
    header = [rows["group"]] + [f"{c} (ours)" for c in cols["values"]] + \
             [f"{c} (study)" for c in cols["values"]] + ["ratio study/ours"]
    table = [header]
    # one throwaway run first: the first run of a process also pays for loading the JIT
    # kernels and the FE/IK set-up, which would bias the first row
    run_once([f"experiment={name}", f"{rows['group']}={rows['values'][0]}",
              f"{cols['group']}={cols['values'][0]}", "+report_warm_up=true"], out_root)
    for r in rows["values"]:
        ours = []
        for c in cols["values"]:
            path, _ = run_once([f"experiment={name}", f"{rows['group']}={r}",
                                f"{cols['group']}={c}"], out_root)
            ours.append(_timing(path, rep["metric"]))
        study = ref.get(r, [None] * len(ours))
        ratios = [f"{s / o:.0f}×" for s, o in zip(study, ours) if s and o and o > 0]
        table.append([r] + [f"{o * 1e3:.4g} ms" for o in ours]
                     + [("—" if s is None else f"{s * 1e3:.4g} ms") for s in study]
                     + [", ".join(ratios) or "—"])
    return table


def _frequency_table(name: str, rep: dict[str, Any], out_root: Path) -> list[list[str]]:
    table: list[list[str]] = []
    for method in rep["methods"]:
        path, cfg = run_once([f"experiment={name}", f"reduction={method}"], out_root)
        with h5py.File(path) as f:
            full = f["/modal/frequencies_hz"][()][0]
            n_ret = f[f"/reduction/{method}/n_retained"][()]
            red = f[f"/reduction/{method}/frequencies_hz"][()]
        if not table:
            table.append(["model"] + [f"f{k + 1} (Hz)" for k in range(len(full))])
            table.append(["full"] + [f"{v:.4f}" for v in full])
        for n, fr in zip(n_ret, red):
            table.append([f"{method} {int(n)}"] + [f"{v:.4f}" for v in fr])
    return table


def make_table(name: str, out_root: Path) -> Path:
    """Tabulate one ``table_*`` experiment into ``<name>.md`` and ``<name>.csv``."""
    cfg = compose_config([f"experiment={name}"])
    rep = cfg["report"]
    kind = rep["table"]
    if kind == "solve_time":
        table = _solve_time_table(name, rep, out_root)
    elif kind == "frequencies":
        table = _frequency_table(name, rep, out_root)
    elif kind == "lp_stacked":
        from .report_lp import lp_stacked_table
        table = lp_stacked_table(rep)
    else:
        raise FlexarmError(f"experiment {name}: unknown report.table {kind!r}")
    m = machine()
    md = [f"# {rep['ref']}: {rep['title']}", "",
          f"Machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}. Study: VAX-8800.", "",
          "| " + " | ".join(table[0]) + " |", "|" + "---|" * len(table[0])]
    md += ["| " + " | ".join(r) + " |" for r in table[1:]]
    out = out_root / f"{name}.md"
    out.write_text("\n".join(md) + "\n")
    with open(out_root / f"{name}.csv", "w", newline="") as fh:
        csv.writer(fh).writerows(table)
    print("\n".join(md) + "\n")
    return out


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    ap = argparse.ArgumentParser(prog="python -m flexarm.pipeline.report", description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=["figures", "tables", "all"])
    ap.add_argument("--only", nargs="*", help="experiment names (default: all of that kind)")
    ap.add_argument("--out", type=Path, default=REPORT_DIR)
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    args.out.mkdir(parents=True, exist_ok=True)
    kinds = ["figures", "tables"] if args.what == "all" else [args.what]
    failures = 0
    for kind in kinds:
        for name in args.only or experiment_names(kind):
            try:
                out = plot_figure(name, args.out) if kind == "figures" else make_table(name, args.out)
                print(f"{name}: {out}")
            except FlexarmError as exc:
                failures += 1
                print(f"{name}: FAILED: {exc}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
