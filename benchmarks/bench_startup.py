"""Start-up time of the default job: cold (empty numba cache: every kernel compiles) and warm.

Each measurement is a fresh ``flexarm`` process (``python -m flexarm.pipeline.cli``, the
console script's code) running the default job (T3R3 on the plate task, every stage) into a
temporary run directory; the cold runs point ``NUMBA_CACHE_DIR`` at a new empty folder, the
warm runs reuse the folder a cold run filled. Baseline, measured in the same run: a process
that only imports the libraries a run loads (numpy, scipy, numba, pinocchio, hydra, h5py) —
the floor no start-up can go below. The compile count and time come from the CLI's own
"compiled N numba kernels in T s" line.

Usage: ``python -m benchmarks.bench_startup [--quick]`` (quick: 1 cold, 2 warm runs).
"""

from __future__ import annotations

import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ._cli import bench_settings
from ._util import print_table, write_results

ROOT = Path(__file__).resolve().parents[1]
IMPORTS = "import numpy, scipy, numba, pinocchio, hydra, h5py"


def _env(cache: Path) -> dict[str, str]:
    path = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH", "")]))
    return {**os.environ, "NUMBA_CACHE_DIR": str(cache), "PYTHONPATH": path}


def timed(args: list[str], cache: Path, cwd: Path) -> tuple[float, str]:
    """Wall seconds of one process and its stderr (raises if it fails)."""
    t0 = time.perf_counter()
    res = subprocess.run(args, cwd=cwd, env=_env(cache), capture_output=True, text=True,
                         timeout=900)
    elapsed = time.perf_counter() - t0
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(args)} failed ({res.returncode}):\n{res.stderr[-2000:]}")
    return elapsed, res.stderr


def job(tmp: Path, tag: str) -> list[str]:
    return [sys.executable, "-m", "flexarm.pipeline.cli", f"hydra.run.dir={tmp / tag}",
            "progress=false"]


def main(argv: list[str] | None = None) -> None:
    quick, _, _ = bench_settings(__doc__.splitlines()[0], argv)
    n_cold, n_warm, n_floor = (1, 2, 3) if quick else (2, 5, 5)
    with tempfile.TemporaryDirectory(prefix="flexarm-startup-") as name:
        tmp = Path(name)
        floor = statistics.median(timed([sys.executable, "-c", IMPORTS], tmp / "nb0", tmp)[0]
                                  for _ in range(n_floor))
        cold, compiled, compile_s = [], [], []
        for i in range(n_cold):
            seconds, err = timed(job(tmp, f"cold{i}"), tmp / f"nb{i + 1}", tmp)
            cold.append(seconds)
            hit = re.search(r"compiled (\d+) numba kernels in (\d+) s", err)
            assert hit and "compiling numba kernels" in err, "the cold run gave no notice"
            compiled.append(int(hit.group(1)))
            compile_s.append(float(hit.group(2)))
        warm = []
        for i in range(n_warm):
            seconds, err = timed(job(tmp, f"warm{i}"), tmp / "nb1", tmp)
            assert "compiling" not in err, "a warm run compiled kernels"
            warm.append(seconds)
    t_cold, t_warm = statistics.median(cold), statistics.median(warm)
    rows = [["imports only (baseline)", f"{floor:.2f} s", "1.00", ""],
            ["warm default job", f"{t_warm:.2f} s", f"{t_warm / floor:.2f}", ""],
            ["cold default job", f"{t_cold:.1f} s", f"{t_cold / floor:.1f}",
             f"{statistics.median(compiled):.0f} kernels, {statistics.median(compile_s):.0f} s"]]
    print_table(f"Start-up of `flexarm` (median of {n_cold} cold / {n_warm} warm runs)",
                ["process", "wall", "ratio", "compiled"], rows)
    print(f"\ncold/warm = {t_cold / t_warm:.1f}; goal: cold < 30 s on 2 cores")
    path = write_results("startup", {
        "quick": quick, "cold_runs": n_cold, "warm_runs": n_warm,
        "imports_s": floor, "warm_s": t_warm, "cold_s": t_cold, "cold_all_s": cold,
        "warm_all_s": warm, "kernels_compiled": compiled, "compile_s": compile_s,
        "cold_over_warm": t_cold / t_warm,
    })
    print(f"written {path}")


if __name__ == "__main__":
    main()
