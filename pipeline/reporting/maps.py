"""Workspace maps (``report.kind: map``): f1 over a grid of tool positions, and the tool's
stiffness along a task, from the modal stage's ``/modal/frequencies_hz``, ``/modal/tip`` and
``/modal/compliance`` (stiffness figures of :mod:`pipeline.fe.maps`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import h5py
import numpy as np

from ..fe.maps import stiffness_summary
from ..store import result_schema as rs
from .csvout import write_columns
from .runs import Job, make_job


def map_jobs(name: str, rep: dict[str, Any]) -> list[Job]:
    """The grid run (the experiment as configured) and the run along the task side
    (``report.side_overrides``, from the primary config)."""
    return [make_job([f"experiment={name}"]), make_job(rep["side_overrides"])]


def _grid(path: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x (nx,), z (nz,) m and f1 (nz, nx) Hz of a grid run (NaN where a point failed)."""
    with h5py.File(path) as f:
        tip, f1 = f[rs.MODAL_TIP.path][()], f[rs.MODAL_FREQUENCIES.path][()][:, 0]
    xs, zs = np.unique(tip[:, 0].round(9)), np.unique(tip[:, 2].round(9))
    grid = np.full((zs.size, xs.size), np.nan)
    grid[np.searchsorted(zs, tip[:, 2].round(9)), np.searchsorted(xs, tip[:, 0].round(9))] = f1
    return xs, zs, grid


def _side(path: Path) -> dict[str, np.ndarray]:
    """Along the side: sample time (s), f1 (Hz), weakest and Z stiffness (N/m)."""
    with h5py.File(path) as f:
        t = f[rs.TASK_T.path][()]
        ok = f[rs.KIN_SUCCESS.path][()].astype(bool)
        figures = stiffness_summary(f[rs.MODAL_COMPLIANCE.path][()])
        f1 = f[rs.MODAL_FREQUENCIES.path][()][:, 0]
    return {"t": t[ok], "f1": f1, "k_min": figures["k_min"], "k_z": figures["k_z"]}


def draw_map(name: str, rep: dict[str, Any], out: Path) -> tuple[Path, str]:
    """``out/<name>.png`` (two panels) and ``out/<name>.csv``; returns (png, caption)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    grid_job, side_job = map_jobs(name, rep)
    xs, zs, f1 = _grid(grid_job.result(out))
    side = _side(side_job.result(out))
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4.2))
    mesh = a.pcolormesh(xs, zs, f1, shading="nearest", cmap="viridis")
    fig.colorbar(mesh, ax=a, label="f1 (Hz)")
    a.set_xlabel("tool x (m)"), a.set_ylabel("tool z (m)"), a.set_title("f1 over y = 0.25 m")
    b.plot(side["t"], side["k_min"] / 1e6, label="weakest direction")
    b.plot(side["t"], side["k_z"] / 1e6, label="along Z")
    b.set_xlabel("t (s)"), b.set_ylabel("tool stiffness (N/µm)")
    b.set_title("plate side 1"), b.legend(fontsize=8), b.grid(True, alpha=0.3)
    caption = (f"{rep['ref']}: {rep['title']} ({rep['robot']}). Config: experiment={name} and "
               f"{' '.join(rep['side_overrides'])}.")
    fig.text(0.01, 0.01, caption, fontsize=6, wrap=True, va="bottom")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    png = out / f"{name}.png"
    fig.savefig(png, dpi=120)
    plt.close(fig)
    X, Z = np.meshgrid(xs, zs)
    write_columns(out / f"{name}.csv", [
        ("grid tool x (m)", X.ravel()), ("grid tool z (m)", Z.ravel()), ("grid f1 (Hz)", f1.ravel()),
        ("side t (s)", side["t"]), ("side f1 (Hz)", side["f1"]),
        ("side weakest stiffness (N/m)", side["k_min"]), ("side Z stiffness (N/m)", side["k_z"])])
    return png, caption
