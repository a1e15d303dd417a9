"""Rest-to-rest timing laws s(τ) for moving along a segment from s = 0 to s = 1 in time T.

Each law is a function ``law(tau, T) -> (s, sd, sdd)`` of the time ``tau`` since the start of the
segment (s, any shape) and the segment duration ``T`` (s), returning the path parameter s (–),
its rate ṡ (1/s) and its acceleration s̈ (1/s²), each with the shape of ``tau``. Outside
[0, T] the motion is at rest: s = 0 before, s = 1 after, ṡ = s̈ = 0.

- cycloidal (default): s = x − sin(2πx)/(2π), x = τ/T; ṡ and s̈ vanish at both ends;
  peaks ṡ = 2/T at T/2, |s̈| = 2π/T² at T/4 and 3T/4.
- quintic: s = 10x³ − 15x⁴ + 6x⁵; ṡ and s̈ vanish at both ends;
  peaks ṡ = 15/(8T), |s̈| = 10/(√3·T²) at x = (3 ∓ √3)/6.
- trapezoidal (velocity): constant acceleration over the first ``accel_fraction``·T, cruise,
  constant deceleration over the last ``accel_fraction``·T; peak ṡ = 1/((1 − f)T), |s̈| =
  1/(f(1 − f)T²) with f = ``accel_fraction`` ∈ (0, 0.5] (0.5: triangular profile). ṡ vanishes
  at both ends, s̈ jumps: the phases are the half-open intervals [0, fT), [fT, (1 − f)T],
  ((1 − f)T, T], so s̈(0) = +peak and s̈(T) = −peak.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial

import numpy as np

from ..errors import ConfigError

TimingLaw = Callable[[np.ndarray, float], tuple[np.ndarray, np.ndarray, np.ndarray]]

DEFAULT_ACCEL_FRACTION = 0.25


def _normalised(tau: np.ndarray | float, T: float) -> tuple[np.ndarray, np.ndarray]:
    """x = τ/T clipped to [0, 1] and the mask of samples strictly inside the motion."""
    x = np.asarray(tau, dtype=float) / T
    moving = (x > 0.0) & (x < 1.0)
    return np.clip(x, 0.0, 1.0), moving


def cycloidal(tau: np.ndarray | float, T: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cycloidal law (see module docstring); ``tau`` in s, ``T`` > 0 in s."""
    x, moving = _normalised(tau, T)
    w = 2.0 * np.pi * x
    s = x - np.sin(w) / (2.0 * np.pi)
    sd = np.where(moving, (1.0 - np.cos(w)) / T, 0.0)
    sdd = np.where(moving, 2.0 * np.pi * np.sin(w) / T**2, 0.0)
    return s, sd, sdd


def quintic(tau: np.ndarray | float, T: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Quintic (minimum-jerk) polynomial law (see module docstring)."""
    x, moving = _normalised(tau, T)
    s = x**3 * (10.0 - 15.0 * x + 6.0 * x**2)
    sd = np.where(moving, 30.0 * x**2 * (1.0 - x) ** 2 / T, 0.0)
    sdd = np.where(moving, 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / T**2, 0.0)
    return s, sd, sdd


def trapezoidal(tau: np.ndarray | float, T: float,
                accel_fraction: float = DEFAULT_ACCEL_FRACTION
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Trapezoidal-velocity law with acceleration phases of ``accel_fraction``·T each."""
    f = float(accel_fraction)
    if not 0.0 < f <= 0.5:
        raise ConfigError(
            f"task.accel_fraction: must be in (0, 0.5] (fraction of each segment spent "
            f"accelerating; 0.5 gives a triangular profile), got {f}."
        )
    t_in = np.asarray(tau, dtype=float) / T
    x = np.clip(t_in, 0.0, 1.0)
    v = 1.0 / (1.0 - f)                 # peak ds/dx
    a = v / f                           # peak d²s/dx²
    accel, decel = x < f, x > 1.0 - f
    s = np.where(accel, 0.5 * a * x**2,
                 np.where(decel, 1.0 - 0.5 * a * (1.0 - x) ** 2, 0.5 * a * f**2 + v * (x - f)))
    sd = np.where(accel, a * x, np.where(decel, a * (1.0 - x), v)) / T
    sdd = np.where(accel, a, np.where(decel, -a, 0.0)) / T**2
    at_rest = (t_in < 0.0) | (t_in > 1.0)
    return s, np.where(at_rest, 0.0, sd), np.where(at_rest, 0.0, sdd)


TIMING_LAWS: dict[str, TimingLaw] = {
    "cycloidal": cycloidal,
    "trapezoidal": trapezoidal,
    "quintic": quintic,
}


def timing_law(name: str, accel_fraction: float = DEFAULT_ACCEL_FRACTION) -> TimingLaw:
    """The law called ``name`` as a function ``(tau, T) -> (s, sd, sdd)``.

    ``accel_fraction`` is used by ``trapezoidal`` only. Raises :class:`ConfigError` for an
    unknown name (listing the known ones) or a bad ``accel_fraction``.
    """
    if name not in TIMING_LAWS:
        raise ConfigError(
            f"task.timing: unknown timing law {name!r}; choose one of "
            f"{', '.join(TIMING_LAWS)} (default cycloidal)."
        )
    if name == "trapezoidal":
        trapezoidal(0.0, 1.0, accel_fraction)  # validates accel_fraction now, not at first use
        return partial(trapezoidal, accel_fraction=accel_fraction)
    return TIMING_LAWS[name]
