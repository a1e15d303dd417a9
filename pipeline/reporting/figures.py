"""Figures of the report: curves read from stored results, drawn to PNG, written beside as CSV.

An experiment ``configs/experiment/fig_*.yaml`` names in its ``report`` node what docs/method.md §9 lists
(``robot``, ``task``, ``quantity``, ``joints``) and optionally ``series``: runs drawn on the same
axes, each ``{label, overrides}`` (Figs. 3.4–3.6: the study's step beside a converged one), and
``static: true`` (add the quasi-static deflection of the last series). Quantities:

- ``joint_position`` / ``joint_velocity`` / ``joint_acceleration``: θ_j, θ̇_j, θ̈_j in deg, deg/s,
  deg/s² (prismatic joints d_j in m, m/s, m/s²) of the joints listed (1-based);
- ``ee_speed``: end-effector speed ‖v‖ (m/s); ``ee_acceleration``: the acceleration along the path
  a·v̂ (m/s², signed: negative while decelerating); both mark the weld points;
- ``tip_displacement``: elastic tip displacement along global ``axis`` (mm) vs time.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from ..errors import FlexarmError
from ..store import result_schema as rs
from .csvout import write_columns
from .runs import Job, make_job, run_status

_DERIV = {"joint_position": 0, "joint_velocity": 1, "joint_acceleration": 2}
_KEY = (rs.KIN_Q, rs.KIN_QD, rs.KIN_QDD)
_DOTS = ("", "\u0307", "\u0308")  # combining dot above / diaeresis: θ̇, θ̈
_SUFFIX = ("", "/s", "/s^2")


@dataclass
class Curve:
    """One plotted curve: x (time, s) and y values with their CSV headers."""

    label: str
    x: np.ndarray
    y: np.ndarray
    x_header: str
    y_header: str
    marker_x: np.ndarray | None = None     # marked points on the curve (weld points)
    marker_labels: list[str] = field(default_factory=list)

    def marker_y(self) -> np.ndarray:
        """y of the marked points (linear interpolation of the curve)."""
        return np.interp(self.marker_x, self.x, self.y)


@dataclass
class FigureOutput:
    """What a figure shows (checked by the tests against docs/method.md §9) and where it was written."""

    name: str
    png: Path
    csv: Path
    robot: str
    task: str
    quantity: str
    curves: list[Curve]
    caption: str


def figure_jobs(name: str, rep: dict[str, Any]) -> list[Job]:
    """The runs a figure needs: one per series (default: the experiment as configured)."""
    series = rep.get("series") or [{"label": "", "overrides": []}]
    return [make_job([f"experiment={name}", *s.get("overrides", [])]) for s in series]


def joint_symbol(joint_type: str, j: int, order: int) -> tuple[str, str, float]:
    """(symbol, unit, scale from SI) of derivative ``order`` of 1-based joint ``j``."""
    if joint_type == "P":
        return f"d{_DOTS[order]}{j}", "m" + _SUFFIX[order], 1.0
    return f"θ{_DOTS[order]}{j}", "deg" + _SUFFIX[order], 180.0 / np.pi


def _joint_curves(f: h5py.File, rep: dict[str, Any], label: str) -> list[Curve]:
    order = _DERIV[rep["quantity"]]
    values = f[_KEY[order].path][()]
    types = [s.decode() for s in f[rs.ROBOT_JOINT_TYPES.path][()]]
    t = f[rs.TASK_T.path][()]
    out = []
    for j in rep["joints"]:
        sym, unit, scale = joint_symbol(types[j - 1], j, order)
        out.append(Curve(f"{sym} {label}".strip(), t, values[:, j - 1] * scale, "t (s)",
                         f"{sym} {label} ({unit})".replace("  ", " ")))
    return out


def along_path(position: np.ndarray, vector: np.ndarray) -> np.ndarray:
    """Components (N,) of ``vector`` (N, 3) along the straight path from position[0] to [-1]."""
    d = position[-1] - position[0]
    norm = np.linalg.norm(d)
    if norm == 0:
        raise FlexarmError("ee_acceleration: the path starts and ends at the same point; "
                           "plot one straight side (task.sides=[1]).")
    return vector @ (d / norm)


def weld_times(t: np.ndarray, position: np.ndarray, intervals: int) -> np.ndarray:
    """Times (intervals + 1,) at which a straight, monotone side passes its equally spaced weld
    points (the first at position[0], the last at position[-1])."""
    d = along_path(position, position - position[0])
    return np.interp(np.linspace(d[0], d[-1], intervals + 1), d, t)


def _ee_curves(f: h5py.File, rep: dict[str, Any], cfg: dict[str, Any]) -> list[Curve]:
    t, p = f[rs.TASK_T.path][()], f[rs.TASK_POSITION.path][()]
    intervals = int(cfg.get("task", {}).get("intervals_per_side", 10))
    first = 1 + intervals * (int(cfg.get("task", {}).get("sides", [1])[0]) - 1)
    tw = weld_times(t, p, intervals)
    if rep["quantity"] == "ee_speed":
        y, header = np.linalg.norm(f[rs.TASK_VELOCITY.path][()][:, :3], axis=1), "speed (m/s)"
    else:
        y = along_path(p, f[rs.TASK_ACCELERATION.path][()][:, :3])
        header = "acceleration along the path (m/s^2)"
    return [Curve(header.split(" (")[0], t, y, "t (s)", header, tw,
                  [str(first + j) for j in range(intervals + 1)])]


def _tip_curves(f: h5py.File, rep: dict[str, Any], label: str) -> list[Curve]:
    axis = "xyz".index(rep["axis"])
    dt = float(f[rs.TRANSIENT].attrs.get("dt", np.nan))
    text = label or f"Δt = {dt:.4g} s"
    return [Curve(text, f[rs.TRANSIENT_T.path][()], f[rs.TRANSIENT_TIP.path][()][:, axis] * 1e3,
                  f"t {text} (s)", f"{rep['axis'].upper()} {text} (mm)")]


def figure_curves(name: str, rep: dict[str, Any], out: Path) -> list[Curve]:
    """The curves of figure ``name`` from the stored results of its runs."""
    series = rep.get("series") or [{"label": "", "overrides": []}]
    curves: list[Curve] = []
    quantity = rep["quantity"]
    for job, s in zip(figure_jobs(name, rep), series):
        with h5py.File(job.result(out), "r") as f:
            if quantity in _DERIV:
                curves += _joint_curves(f, rep, s.get("label", ""))
            elif quantity in ("ee_speed", "ee_acceleration"):
                curves += _ee_curves(f, rep, job.cfg)
            elif quantity == "tip_displacement":
                curves += _tip_curves(f, rep, s.get("label", ""))
            else:
                raise FlexarmError(f"experiment {name}: unknown report.quantity {quantity!r}; use "
                                   "joint_position, joint_velocity, joint_acceleration, ee_speed, "
                                   "ee_acceleration or tip_displacement.")
            if quantity == "tip_displacement" and rep.get("static") and s is series[-1]:
                from .static import static_tip_deflection

                t, tip = static_tip_deflection(job.cfg, f)
                axis = "xyz".index(rep["axis"])
                curves.append(Curve("flexarm, quasi-static K(q)⁻¹F", t, tip[:, axis] * 1e3,
                                    "t static (s)", f"{rep['axis'].upper()} flexarm static K^-1 F (mm)"))
    return curves


def study_note(rep: dict[str, Any]) -> str:
    """What the study has for this figure: a printed curve, no numbers (its text's numbers, when
    the experiment lists them in ``report.study_text``)."""
    listed = rep.get("study_caption") or \
        f"{rep['robot']}, {rep['task']}: {rep['title'].rsplit(':', 1)[-1].strip()}"
    text = (f"Every curve is flexarm's: the study printed its {rep['ref']} (its list of figures: "
            f"\"{listed}\") as a curve without tabulated values, so it is compared by eye, not "
            "number by number.")
    if rep.get("study_text"):
        text += f" The study's text gives: {rep['study_text']}."
    return text


def caption(name: str, rep: dict[str, Any], out: Path | None = None) -> str:
    """The caption under a figure: what it shows, the config that made it, and a note for a run
    that is only partial (some samples failed in a quantity the figure may not show)."""
    series = rep.get("series") or []
    extra = "; ".join(f"{s['label']}: {' '.join(s.get('overrides', [])) or 'as configured'}"
                      for s in series)
    text = (f"{rep['ref']}: {rep['title']} ({rep['robot']}, {rep['task']}). "
            f"Config: experiment={name}{' — ' + extra if extra else ''}. {study_note(rep)}")
    for job in figure_jobs(name, rep) if out is not None else []:
        status, error = run_status(job, out)
        if status != "complete":
            text += f" Run {status}: {error[:160]}"
    return text


def draw_figure(name: str, rep: dict[str, Any], out: Path) -> FigureOutput:
    """Draw figure ``name`` into ``out/<name>.png`` and its curves into ``out/<name>.csv``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curves = figure_curves(name, rep, out)
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for c in curves:
        ax.plot(c.x, c.y, marker="" if len(c.x) > 40 else ".", label=c.label or None)
        if c.marker_x is not None:
            ax.plot(c.marker_x, c.marker_y(), "o", color="C3", ms=4, label="weld points")
            for x, y, text in zip(c.marker_x, c.marker_y(), c.marker_labels):
                ax.annotate(text, (x, y), textcoords="offset points", xytext=(0, 5),
                            fontsize=6, ha="center")
    units = {c.y_header.rsplit("(", 1)[-1].rstrip(")") for c in curves}
    ylabel = curves[0].y_header if len(curves) == 1 else \
        f"{rep['title'].split(':')[-1].strip()} ({units.pop() if len(units) == 1 else 'see legend'})"
    ax.set_ylabel(ylabel)
    ax.set_xlabel("t (s)")
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_title(f"{rep['ref']}: {rep['title']}", fontsize=10)
    ax.grid(True, alpha=0.3)
    if any(c.label for c in curves) or any(c.marker_x is not None for c in curves):
        ax.legend(fontsize=8)
    text = caption(name, rep, out)
    fig.text(0.01, 0.01, text, fontsize=6, wrap=True, va="bottom")
    fig.tight_layout(rect=(0, 0.1, 1, 1))   # room for the caption below the axis label
    png = out / f"{name}.png"
    fig.savefig(png, dpi=120)
    plt.close(fig)
    columns: list[tuple[str, Any]] = []
    shared_x = all(np.array_equal(c.x, curves[0].x) for c in curves)
    if shared_x:
        columns.append((curves[0].x_header, curves[0].x))
    for c in curves:
        if not shared_x:
            columns.append((c.x_header, c.x))
        columns.append((c.y_header, c.y))
        if c.marker_x is not None:
            unit = c.y_header.rsplit("(", 1)[-1].rstrip(")")
            columns += [("weld point (number)", c.marker_labels), ("weld point t (s)", c.marker_x),
                        (f"weld point {c.label} ({unit})", c.marker_y())]
    csv = write_columns(out / f"{name}.csv", columns)
    return FigureOutput(name, png, csv, rep["robot"], rep["task"], rep["quantity"], curves, text)
