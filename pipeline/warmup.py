"""Compile numba's kernels ahead of the first run (``make install``; ``python -m flexarm.pipeline.warmup``).

numba compiles a kernel on its first call and keeps it in its on-disk cache (the ``__pycache__``
folders beside the sources, or ``NUMBA_CACHE_DIR``); a run on a cold cache pays that compile
(1–2 min of CPU for the default job). The warm-up runs short jobs through the real entry point,
``--jobs`` processes at a time, into a temporary folder; later runs load every kernel those jobs
compiled. The jobs are ordered so that parallel processes compile *different* kernels: the
default job (the SLA IK loop first) beside the same job with the LSM IK plugin (no SLA loop: the
rate QP and the FE kernels straight away), so that two cores cut the wall time of the warm-up
nearly in half. ``--all`` adds one job per built-in robot, task and IK/rate plugin.

The kernels a warm-up compiles are cached for the interpreter, numba version and CPU it ran
on; a compiled kernel found stale (its module or a flexarm module it imports edited) compiles
again on its next call. ``make wheel`` runs ``--all`` before building, so that the wheel ships
the kernels of every built-in config (setup.py).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

#: the default job, and the same job with the LSM IK plugin (rate QP + FE kernels first)
DEFAULT_JOBS: tuple[tuple[str, ...], ...] = ((), ("ik=lsm",))

#: one job per built-in robot, task and IK/rate plugin (``--all``); kinematics only where the
#: structure stages add no kernel the default jobs did not compile
EXTRA_JOBS: tuple[tuple[str, ...], ...] = (
    ("robot=urdf",),
    ("robot=puma560", "task=stepped_shaft"),
    ("robot=stanford", "task=stepped_shaft"),
    ("robot=cesar7", "stages=[task,kinematics]"),
    ("robot=stanford7", "stages=[task,kinematics]"),
    ("ik.restarts=0", "stages=[task,kinematics]"),
    ("ik.time_budget_s=0.5", "stages=[task,kinematics]"),
    ("ik=complex", "stages=[task,kinematics]"),
    *((f"rates={r}", "stages=[task,kinematics]")
      for r in ("sla", "simplex", "karmarkar", "lsm", "complex")),
)


def job_command(folder: Path, overrides: Sequence[str]) -> list[str]:
    """The ``flexarm`` command line of one warm-up job writing into ``folder``."""
    return [sys.executable, "-m", "flexarm.pipeline.cli", f"hydra.run.dir={folder}",
            "progress=false", *overrides]


def run_job(folder: Path, overrides: Sequence[str], timeout_s: float = 3600.0
            ) -> tuple[tuple[str, ...], int, float, str]:
    """Run one job; returns (overrides, exit code, wall seconds, the end of its stderr)."""
    t0 = time.perf_counter()
    res = subprocess.run(job_command(folder, overrides), capture_output=True, text=True,
                         timeout=timeout_s, stdin=subprocess.DEVNULL)
    return tuple(overrides), res.returncode, time.perf_counter() - t0, res.stderr[-2000:]


def warm_up(jobs: Sequence[Sequence[str]] = DEFAULT_JOBS, processes: int = 2,
            stream=None) -> int:
    """Run ``jobs`` (lists of config overrides) ``processes`` at a time, in order; print one
    line per job. Returns the number of jobs that failed (their stderr is printed)."""
    out = stream or sys.stderr
    if processes < 1:
        raise ValueError(f"processes must be >= 1, got {processes}")
    print(f"flexarm: compiling numba kernels ahead ({len(jobs)} job(s), {processes} at a time; "
          "once per install) …", file=out, flush=True)
    t0 = time.perf_counter()
    failed = 0
    with tempfile.TemporaryDirectory(prefix="flexarm-warmup-") as name, \
            ThreadPoolExecutor(max_workers=processes) as pool:
        futures = [pool.submit(run_job, Path(name) / f"job{i}", job) for i, job in enumerate(jobs)]
        for fut in futures:
            overrides, code, seconds, err = fut.result()
            label = " ".join(overrides) or "default job"
            print(f"flexarm:   {label}: {'ok' if code == 0 else f'FAILED ({code})'} in "
                  f"{seconds:.0f} s", file=out, flush=True)
            if code != 0:
                failed += 1
                print(err, file=out, flush=True)
    print(f"flexarm: warm-up done in {time.perf_counter() - t0:.0f} s "
          f"(cache: {_cache_location()})", file=out, flush=True)
    return failed


def _cache_location() -> str:
    """Where the jobs cache the kernels (flexarm/_kernel_cache.py; numba is not imported here)."""
    import flexarm

    return os.environ.get("NUMBA_CACHE_DIR") or str(flexarm.KERNEL_CACHE or
                                                    "__pycache__ beside the sources")


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                        help="processes at a time (default: 2, or 1 on one core)")
    parser.add_argument("--all", action="store_true",
                        help="also one job per built-in robot, task and IK/rate plugin")
    args = parser.parse_args(argv)
    jobs = (*DEFAULT_JOBS, *EXTRA_JOBS) if args.all else DEFAULT_JOBS
    sys.exit(1 if warm_up(jobs, args.jobs) else 0)


if __name__ == "__main__":
    main()
