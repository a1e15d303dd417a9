"""The compiled simplex on the tiny SLA-size LPs against its own version at an earlier commit.

Run: ``.venv/bin/python -m benchmarks.simplex_vs_commit [COMMIT] [--rounds N]`` (default
22e56d9, the baseline of issue 18's "no slower than today").

The commit's ``pipeline/optim/simplex.py`` (and ``basis_lu.py`` when it has one) are written to
a temporary directory as top-level modules (package imports made absolute, its own
``basis_lu`` kept), so both versions run side by side in one process; numba caches them in
that directory (set NUMBA_CACHE_DIR to keep the checkout's caches apart as well). Each solve
is 2000 ``simplex_solve`` calls inside one compiled loop; the two versions alternate for
``rounds`` rounds and the thread-CPU median per solve is reported (the machine's load changes
within a run; wall time on a shared machine measures the neighbours). The answers of both
must agree (the max |Δx| is printed).
"""

from __future__ import annotations

import argparse
import importlib
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

from benchmarks.bench_simplex import sla_like_lp
from flexarm.pipeline.optim import simplex as current

ROOT = Path(__file__).resolve().parents[1]
_CALLS = 2000


def load_commit_simplex(commit: str, where: Path):
    """Import the simplex module of ``commit`` from files written to ``where``."""
    tag = re.sub(r"\W", "_", commit)
    for name in ("simplex", "basis_lu"):
        try:
            src = subprocess.run(["git", "show", f"{commit}:pipeline/optim/{name}.py"], cwd=ROOT,
                                 check=True, capture_output=True, text=True).stdout
        except subprocess.CalledProcessError:
            continue   # basis_lu.py does not exist at older commits
        src = src.replace("from .basis_lu import", f"from basis_lu_{tag} import")
        src = re.sub(r"^from \.(\w+) import", r"from flexarm.pipeline.optim.\1 import", src,
                     flags=re.M)
        (where / f"{name}_{tag}.py").write_text(src)
    sys.path.insert(0, str(where))
    return importlib.import_module(f"simplex_{tag}")


def _repeat_loop(solve):
    @njit
    def loop(k, c, A_ub, b_ub, A_eq, b_eq, lb, ub):
        acc = 0.0
        for _ in range(k):
            acc += solve(c, A_ub, b_ub, A_eq, b_eq, lb, ub, 0)[2]
        return acc
    return loop


def cases() -> dict[str, tuple]:
    """The SLA-like LPs of bench_simplex plus one the starting basis already solves."""
    rng = np.random.default_rng(0)
    zero = (np.abs(rng.normal(size=12)), rng.normal(size=(6, 12)), np.ones(6),
            np.zeros((0, 12)), np.zeros(0), np.zeros(12), np.full(12, 0.2))
    return {"no pivot (12 vars, 6 ineq)": zero,
            "puma_pose (12 vars, 6 eq)": sla_like_lp(6, 6, 0, 1),
            "cesar7_pose (14 vars, 6 eq)": sla_like_lp(7, 6, 0, 2),
            "cesar7_pose+10 ineq (14 vars, 16 rows)": sla_like_lp(7, 6, 10, 3)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("commit", nargs="?", default="22e56d9")
    ap.add_argument("--rounds", type=int, default=15)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        old = load_commit_simplex(args.commit, Path(tmp))
        loops = {"old": _repeat_loop(old.simplex_solve),
                 "new": _repeat_loop(current.simplex_solve)}
        print(f"load average {os.getloadavg()[0]:.1f}; {args.commit} vs working copy, "
              f"thread-CPU median of {args.rounds} interleaved rounds")
        for name, lp in cases().items():
            ro, rn = old.simplex_solve(*lp, 0), current.simplex_solve(*lp, 0)
            times: dict[str, list[float]] = {"old": [], "new": []}
            for key, loop in loops.items():
                loop(1, *lp)   # compile
            for _ in range(args.rounds):
                for key, loop in loops.items():
                    t0 = time.thread_time()
                    loop(_CALLS, *lp)
                    times[key].append((time.thread_time() - t0) / _CALLS)
            t_old, t_new = (statistics.median(times[k]) for k in ("old", "new"))
            print(f"{name:40s} old {t_old * 1e6:6.2f} µs ({ro[3]} pivots)  new "
                  f"{t_new * 1e6:6.2f} µs ({rn[3]} pivots)  new/old {t_new / t_old:.2f}  "
                  f"max|Δx| {np.abs(ro[1] - rn[1]).max():.1e}")
        print(f"load average {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
