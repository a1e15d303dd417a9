"""The loop every position-IK method runs in: its starts, restarts, stopping and success test.

The Robotics Toolbox's shape (``IKSolver.solve`` / ``step``): a *method* implements the local
solve from one start — SLA's LP iterations, LSM's Levenberg–Marquardt steps, Box's complex
search — and this module owns everything around it:

- **the starts**: start 0 is the caller's (when tracking: the previous solution), start
  r ≥ 1 is point r of the one restart sequence, :func:`restart_points` (a scrambled Halton
  sequence inside the limits, seeded by the plugin's ``restart_seed``; the compiled restart
  loop of :mod:`pipeline.ik.global_search` draws the same points with :func:`halton_start`);
- **stopping**: the first start whose result passes the method-independent success test of
  :func:`pipeline.ik.problem.finish` ends the loop; otherwise ``restarts`` are used or the
  time budget is spent, and the best (lowest residual) result is returned with a note;
- **choosing among solutions**: :func:`closest_solution` (tracking's first sample) keeps, of
  the successful results from several starts, the one closest to a reference.

The compiled SLA path runs the same policy inside one numba call (with an LM first phase per
far start, :func:`pipeline.ik.global_search.global_loop`): a Python loop around a compiled solve
per start would cost a dispatch per start and per tracking sample.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from ..protocols import IKResult
from .global_search import halton_start


class Restarts(NamedTuple):
    """How many starts after the caller's the loop may try, and until when.

    Attributes:
        count: restarts after the caller's start (0 = the local solve only).
        time_budget_s: wall-time limit of the restarts of one solve (s; None = no limit).
        seed: scrambling of the restart sequence (a non-negative integer; 0 = plain Halton).
    """

    count: int = 0
    time_budget_s: float | None = None
    seed: int = 0


def restart_points(lower: np.ndarray, upper: np.ndarray, seed: int, first: int,
                   count: int) -> np.ndarray:
    """Points ``first`` … ``first + count − 1`` (``first`` ≥ 1) of the restart sequence inside
    the limits ``lower``, ``upper`` (n,) (an unlimited side spans 2π from the other, or ±π):
    (count, n) rad / m, the same points as the compiled restart loop."""
    if first < 1 or count < 0:
        raise ValueError(f"restart_points: first must be >= 1 and count >= 0, got {first}, "
                         f"{count}")
    lower = np.ascontiguousarray(lower, dtype=float)
    upper = np.ascontiguousarray(upper, dtype=float)
    out = np.empty((count, lower.shape[0]))
    for i in range(count):
        halton_start(first + i, lower, upper, int(seed), out[i])
    return out


def solve_loop(local: Callable[[np.ndarray], IKResult], first: IKResult, lower: np.ndarray,
               upper: np.ndarray, restarts: Restarts) -> IKResult:
    """The restarts around a method's local solve ``local(q_start) -> IKResult``.

    ``first`` is the local result from the caller's start; when it failed, the restart points
    1, 2, … are tried in order until one succeeds, ``restarts.count`` are used or
    ``restarts.time_budget_s`` is spent. Returns the first success (noted "restart r of N"), or
    the best result (lowest residual; the earliest among equals) with a note."""
    if first.success or restarts.count <= 0:
        return first
    budget = restarts.time_budget_s
    t_end = np.inf if budget is None else time.perf_counter() + float(budget)
    best, used = first, 0
    for start in restart_points(lower, upper, restarts.seed, 1, restarts.count):
        if time.perf_counter() > t_end:
            break
        used += 1
        res = local(start)
        if res.success:
            res.message += f" (restart {used} of {restarts.count})"
            return res
        if res.residual < best.residual:
            best = res
    best.message += (f" (best of the start and {used} restart(s) inside the limits; "
                     f"best residual {best.residual:.3g})")
    return best


#: results closer to each other than this (rad / m, Euclidean) are one configuration reached
#: twice: distinct IK solutions lie far apart, a shared one differs by round-off (~1e-15)
SAME_SOLUTION = 1e-9


def closest_solution(solve: Callable[[np.ndarray], IKResult], first: IKResult,
                     starts: np.ndarray, reference: np.ndarray) -> IKResult:
    """Of ``first`` and the results of ``solve(start)`` for each row of ``starts`` (k, n), the
    successful one closest (Euclidean, rad / m) to ``reference`` (n,); a later result must be
    closer by more than :data:`SAME_SOLUTION` (the same configuration found again from another
    start keeps the earlier copy). ``first`` (with a note) when none succeeds."""
    best = first if first.success else None
    for start in starts:
        trial = solve(start)
        if trial.success and (best is None or np.linalg.norm(trial.q - reference)
                              < np.linalg.norm(best.q - reference) - SAME_SOLUTION):
            best = trial
    if best is None:
        first.message += f" (also from {len(starts)} other starts inside the limits)"
        return first
    if best is not first:
        best.message += (" (solved from a multi-start point" +
                         (f"; the seed gave: {first.message})" if not first.success else
                          ", closer to the reference than the seed's solution)"))
    return best
