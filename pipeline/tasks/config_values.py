"""Checked reading of task config values (shared by the task builders; their keys are checked
by :func:`pipeline.schema.check_keys`).

Every function raises :class:`~pipeline.errors.ConfigError` with a one-paragraph message naming
the ``task.<key>`` at fault and how to fix it. Config units: m and s; orientations are given as
3×3 rotation matrices, so no task key holds an angle.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from ..errors import ConfigError
from ..validate import as_float_array
from .timing import DEFAULT_ACCEL_FRACTION, TimingLaw, timing_law

ROTATION_TOL = 1e-6


def plain(value: Any) -> Any:
    """``value`` with OmegaConf containers turned into dicts/lists (resolving interpolations where
    they resolve; an unresolvable one stays a ``"${...}"`` string)."""
    try:
        from omegaconf import DictConfig, ListConfig, OmegaConf
        from omegaconf.errors import OmegaConfBaseException
    except ImportError:  # pragma: no cover - omegaconf comes with hydra-core
        return value
    if isinstance(value, (DictConfig, ListConfig)):
        try:
            return OmegaConf.to_container(value, resolve=True)
        except OmegaConfBaseException:  # an interpolation that cannot resolve, e.g. a robot without workpieces
            return OmegaConf.to_container(value, resolve=False)
    return value


def required(cfg: Mapping[str, Any], key: str) -> Any:
    """``cfg[key]``, or a ConfigError saying the key is missing."""
    if cfg.get(key) is None:
        raise ConfigError(
            f"task.{key}: missing for task {cfg.get('name')!r}; set it in "
            f"configs/task/{cfg.get('name')}.yaml or on the command line (task.{key}=...)."
        )
    return cfg[key]


def rotation_value(value: Any, key: str) -> np.ndarray:
    """A 3×3 rotation matrix (orthonormal to 1e-6, det +1) from a nested list."""
    R = as_float_array(value, f"task.{key}", (3, 3))
    err = float(np.max(np.abs(R.T @ R - np.eye(3))))
    det = float(np.linalg.det(R))
    if err > ROTATION_TOL or det < 0.0:
        raise ConfigError(
            f"task.{key}: not a rotation matrix (max |RᵀR − I| = {err:.2g}, det = {det:.6g}); "
            f"give the 3×3 matrix of the tool axes in world coordinates, orthonormal to "
            f"{ROTATION_TOL:g} with det +1 (write 0.70710678, not 0.7071)."
        )
    return R


def optional_rotation(cfg: Mapping[str, Any], key: str = "rotation") -> np.ndarray | None:
    """The checked rotation under ``key``, or None when absent."""
    value = cfg.get(key)
    return None if value is None else rotation_value(value, key)


def points_value(value: Any, key: str, min_count: int = 1) -> np.ndarray:
    """An (M, 3) array of positions (m) with M ≥ ``min_count``."""
    pts = as_float_array(value, f"task.{key}", (None, 3))
    if len(pts) < min_count:
        raise ConfigError(
            f"task.{key}: needs at least {min_count} points [x, y, z], got {len(pts)}."
        )
    return pts


def positive(value: Any, key: str) -> float:
    """A finite number > 0 (durations and dt in s, lengths in m); ``key`` is the full config
    key used in the message (e.g. ``task.dt``)."""
    x = float(as_float_array(value, key, ()))
    if x <= 0.0:
        raise ConfigError(
            f"{key}: must be > 0, got {x}; give a positive value (s for durations and dt, m for "
            f"lengths, a plain factor for a scale)."
        )
    return x


def durations_value(cfg: Mapping[str, Any], n_segments: int) -> np.ndarray:
    """(n_segments,) durations (s): ``durations`` (one per segment) if given, else ``duration``
    repeated."""
    if cfg.get("durations") is not None:
        d = as_float_array(cfg["durations"], "task.durations", (None,))
        if len(d) != n_segments:
            raise ConfigError(
                f"task.durations: expected one duration per segment ({n_segments}), got "
                f"{len(d)}; give {n_segments} values or a single task.duration."
            )
        for k, x in enumerate(d):
            positive(x, f"task.durations[{k}]")
        return d
    return np.full(n_segments, positive(required(cfg, "duration"), "task.duration"))


def timing_value(cfg: Mapping[str, Any], durations: np.ndarray) -> tuple[TimingLaw, float]:
    """The timing law and the sample step dt (s), checked against the segment durations."""
    dt = positive(required(cfg, "dt"), "task.dt")
    shortest = float(np.min(durations))
    if dt > shortest * (1.0 + 1e-12):
        raise ConfigError(
            f"task.dt: the sample step {dt} s is longer than the segment duration "
            f"{shortest} s; choose dt ≤ duration (e.g. duration/10)."
        )
    name = cfg.get("timing") or "cycloidal"
    frac = cfg.get("accel_fraction")
    frac = DEFAULT_ACCEL_FRACTION if frac is None else float(
        as_float_array(frac, "task.accel_fraction", ()))
    return timing_law(str(name), frac), dt


def placement_value(cfg: Mapping[str, Any], workpieces: Mapping[str, Any] | None,
                    workpiece: str, default: Mapping[str, Any] | None = None) -> Mapping[str, Any]:
    """The workpiece placement: ``task.placement`` when it is a mapping, else
    ``workpieces[workpiece]`` (the robot config's ``workpieces``), else ``default``."""
    value = cfg.get("placement")
    if not isinstance(value, Mapping):  # absent, null or an unresolved "${robot...}" string
        value = (workpieces or {}).get(workpiece, default)
    if not isinstance(value, Mapping):
        raise ConfigError(
            f"task.placement: no placement of the {workpiece} workpiece; add "
            f"workpieces.{workpiece} to the robot config (see configs/robot/t3r3.yaml) or set "
            f"task.placement to a mapping."
        )
    return value


def unit_vector(value: Any, key: str) -> np.ndarray:
    """A (3,) direction normalised to length 1 (ConfigError for a zero vector)."""
    v = as_float_array(value, key, (3,))
    n = math.sqrt(float(v @ v))
    if n < 1e-12:
        raise ConfigError(
            f"{key}: the direction {value!r} has zero length; give a non-zero vector."
        )
    return v / n
