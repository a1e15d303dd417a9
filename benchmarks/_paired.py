"""Interleaved timing of competing solvers: on a shared, loaded machine the load changes within a
run, so the solvers compared in one ratio are timed in alternating rounds."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from typing import Any


def paired_median_times(fns: dict[str, Callable[[], Any]], repeats: int = 7,
                        min_time: float = 0.02,
                        clock: Callable[[], float] = time.perf_counter) -> dict[str, float]:
    """Median seconds per call of each function, timed in alternating rounds.

    Each function is warmed up and its calls per round calibrated to last ≥ ``min_time`` s; then
    ``repeats`` rounds time every function once in turn. ``clock``: wall time by default;
    ``time.process_time`` (CPU of all the process's threads) on a shared machine.
    """
    number = {}
    for name, fn in fns.items():
        fn()
        k = 1
        while True:
            t0 = clock()
            for _ in range(k):
                fn()
            if clock() - t0 >= min_time or k >= 1 << 16:
                break
            k *= 2
        number[name] = k
    rounds: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(repeats):
        for name, fn in fns.items():
            t0 = clock()
            for _ in range(number[name]):
                fn()
            rounds[name].append((clock() - t0) / number[name])
    return {name: statistics.median(r) for name, r in rounds.items()}
