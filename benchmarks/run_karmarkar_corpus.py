"""Run ``linprog(method="karmarkar")`` on NETLIB problems of tests/data/netlib, each in its own
subprocess with a CPU-time limit, and log one JSON line per problem (status, iterations, relative
error to the target optimum, residuals, thread-CPU seconds, stop reason).

Run: ``.venv/bin/python -m benchmarks.run_karmarkar_corpus [--min-rows R] [--max-rows R]
[--cpu-limit S] [--limit S] [--factorization auto|qr|cholesky] [--reverse] [--out FILE] [names ...]``.
The per-problem limits (CPU seconds of the subprocess, logged as ``cpu_limit``; wall seconds,
``timeout``) are guards, not verdicts.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import signal
import subprocess
import sys
import time

from benchmarks._netlib import ROWS


def one(name: str, factorization: str) -> dict:
    """Solve one problem in this process; the record of the module docstring."""
    from benchmarks._netlib import DATA, TARGET
    from flexarm.pipeline.optim import linprog, read_lp

    kw, offset = read_lp(DATA / f"{name}.mps")
    t0 = time.thread_time()
    r = linprog(**kw, method="karmarkar", factorization=factorization)
    cpu = time.thread_time() - t0
    return {"name": name, "rows": ROWS[name], "status": r.status_name,
            "iterations": r.iterations, "relerr": abs(r.fun + offset - TARGET[name])
            / max(abs(TARGET[name]), 1e-300), "primal": r.primal_residual,
            "dual": r.dual_residual, "gap": r.gap, "cpu_s": cpu,
            "polished": str(r.polished), "reason": str(r.extra.get("stop_reason"))}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("names", nargs="*")
    p.add_argument("--min-rows", type=int, default=0)
    p.add_argument("--max-rows", type=int, default=2000)
    p.add_argument("--limit", type=float, default=3600.0)
    p.add_argument("--cpu-limit", type=int, default=300)
    p.add_argument("--reverse", action="store_true")
    p.add_argument("--factorization", default="auto")
    p.add_argument("--out", default="-")
    p.add_argument("--one", action="store_true", help=argparse.SUPPRESS)
    a = p.parse_args()
    if a.one:
        print(json.dumps(one(a.names[0], a.factorization)))
        return
    names = a.names or sorted((n for n in ROWS if a.min_rows <= ROWS[n] <= a.max_rows),
                              key=ROWS.get, reverse=a.reverse)

    def cap() -> None:
        resource.setrlimit(resource.RLIMIT_CPU, (a.cpu_limit, a.cpu_limit + 5))

    out = sys.stdout if a.out == "-" else open(a.out, "a")
    for name in names:
        t0 = time.time()
        try:
            proc = subprocess.run([sys.executable, "-m", "benchmarks.run_karmarkar_corpus",
                                   "--one", "--factorization", a.factorization, name],
                                  capture_output=True, text=True, timeout=a.limit,
                                  preexec_fn=cap,
                                  env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
            lines = proc.stdout.strip().splitlines()
            rec = json.loads(lines[-1]) if proc.returncode == 0 and lines else \
                {"name": name, "rows": ROWS[name], "status": "cpu_limit"} \
                if proc.returncode == -signal.SIGXCPU else \
                {"name": name, "rows": ROWS[name], "status": "raised",
                 "reason": proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else ""}
        except subprocess.TimeoutExpired:
            rec = {"name": name, "rows": ROWS[name], "status": "timeout"}
        rec["wall_s"] = time.time() - t0
        out.write(json.dumps(rec) + "\n")
        out.flush()


if __name__ == "__main__":
    main()
