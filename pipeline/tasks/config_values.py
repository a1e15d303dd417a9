"""Field types and shared keys of the task schemas (``configs/task/*.yaml``), parsed by
:func:`pipeline.schema.parse`.

Config units: m and s; orientations are 3×3 rotation matrices (world axes of the tool), so no
task key holds an angle. :class:`Timed` holds the keys of the timed tasks (duration, dt, timing
law); :func:`placement` reads a workpiece placement from the task or the robot config.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal, TypeVar

import numpy as np

from ..errors import ConfigError
from ..schema import array, between, greater_than, parse
from .timing import DEFAULT_ACCEL_FRACTION, TIMING_LAWS, TimingLaw, timing_law

ROTATION_TOL = 1e-6
S = TypeVar("S")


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


def rotation_check(R: np.ndarray, where: str) -> np.ndarray:
    """``R`` (3, 3) when orthonormal to :data:`ROTATION_TOL` with det +1."""
    err = float(np.max(np.abs(R.T @ R - np.eye(3))))
    det = float(np.linalg.det(R))
    if err > ROTATION_TOL or det < 0.0:
        raise ConfigError(
            f"{where}: not a rotation matrix (max |RᵀR − I| = {err:.2g}, det = {det:.6g}); "
            f"give the 3×3 matrix of the tool axes in world coordinates, orthonormal to "
            f"{ROTATION_TOL:g} with det +1 (write 0.70710678, not 0.7071)."
        )
    return R


def unit_vector(v: np.ndarray, where: str) -> np.ndarray:
    """``v`` (3,) normalised to length 1 (ConfigError for a zero vector)."""
    n = float(np.sqrt(v @ v))
    if n < 1e-12:
        raise ConfigError(f"{where}: the direction {v.tolist()} has zero length; give a non-zero "
                          "vector.")
    return v / n


def non_empty(v: np.ndarray, where: str) -> np.ndarray:
    """``v`` when it has at least one entry."""
    if v.size == 0:
        raise ConfigError(f"{where}: must not be empty; give at least one value, e.g. "
                          f"{where}=[1.0,1.5,2.0].")
    return v


#: a position [x, y, z] (m)
Point = array(3, layout="[x, y, z] (m)")
#: positions (M, 3) (m)
Points = array(None, 3, layout="(rows [x, y, z], m)")
#: a rotation matrix (tool axes in world coordinates)
Rotation = array(3, 3, layout="(a rotation: tool axes in world coordinates)",
                 checks=(rotation_check,))
#: a direction (3,), normalised when parsed
Direction = array(3, layout="[x, y, z] (a direction)", checks=(unit_vector,))
#: the timing laws by name
TimingName = Literal[tuple(TIMING_LAWS)]  # type: ignore[valid-type]


@dataclass(frozen=True, kw_only=True)
class Timed:
    """Keys of the timed tasks: rest-to-rest segments of ``duration`` s sampled every ``dt`` s.

    Attributes:
        duration: s per segment (required unless the task has ``durations`` and they are set).
        dt: s, the largest sample step (≤ the shortest segment).
        timing: the timing law (null = cycloidal).
        accel_fraction: trapezoidal only, the fraction of each segment spent accelerating.
    """

    duration: float | None = field(default=None, metadata=greater_than(0.0, True, "s"))
    dt: float = field(metadata=greater_than(0.0, True, "s"))
    timing: TimingName | None = None
    accel_fraction: float | None = field(default=None,
                                         metadata=between(0.0, 0.5, open_low=True))

    def segment_durations(self, n_segments: int, where: str) -> np.ndarray:
        """(n_segments,) durations (s): ``durations`` (when the task has them and they are
        set), else ``duration`` repeated."""
        durations = getattr(self, "durations", None)
        if durations is not None:
            if len(durations) != n_segments:
                raise ConfigError(
                    f"{where}.durations: expected one duration per segment ({n_segments}), got "
                    f"{len(durations)}; give {n_segments} values or a single {where}.duration.")
            return np.array(durations, dtype=float)
        if self.duration is None:
            raise ConfigError(f"{where}.duration: required key missing or null (s per segment); "
                              f"set it in the config file or on the command line "
                              f"({where}.duration=...).")
        return np.full(n_segments, self.duration)

    def law_and_dt(self, durations: np.ndarray, where: str) -> tuple[TimingLaw, float]:
        """The timing law and the sample step dt (s), checked against the segment durations."""
        shortest = float(np.min(durations))
        if self.dt > shortest * (1.0 + 1e-12):
            raise ConfigError(
                f"{where}.dt: the sample step {self.dt} s is longer than the segment duration "
                f"{shortest} s; choose dt ≤ duration (e.g. duration/10)."
            )
        frac = DEFAULT_ACCEL_FRACTION if self.accel_fraction is None else self.accel_fraction
        return timing_law(self.timing or "cycloidal", frac), self.dt


def placement(value: Any, workpieces: Mapping[str, Any] | None, workpiece: str,
              schema: type[S], default: Mapping[str, Any] | None = None) -> S:
    """The workpiece placement, parsed by ``schema``: ``task.placement`` when it is a mapping,
    else ``workpieces[workpiece]`` (the robot config's ``workpieces``), else ``default``.
    Messages name ``robot.workpieces.<workpiece>`` (the task YAMLs interpolate it)."""
    if not isinstance(value, Mapping):  # absent, null or an unresolved "${robot...}" string
        value = (workpieces or {}).get(workpiece, default)
    if not isinstance(value, Mapping):
        raise ConfigError(
            f"task.placement: no placement of the {workpiece} workpiece; add "
            f"workpieces.{workpiece} to the robot config (see configs/robot/t3r3.yaml) or set "
            f"task.placement to a mapping."
        )
    return parse(schema, value, f"robot.workpieces.{workpiece}")
