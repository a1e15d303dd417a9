"""Karmarkar benchmark: the iteration table of issue 18 on every NETLIB LP of tests/data/netlib of
up to 500 rows.

Run: ``.venv/bin/python -m benchmarks.bench_karmarkar [--quick] [--max-rows R] [--only a,b]``
(default: every problem of up to 500 rows; ``--only`` a comma-separated subset).

Per problem: rows (as read), long-step iterations, status of ``linprog(method="karmarkar")``
(presolve, standard form, certificate on the LP as read) and whether the vertex polish finished
it, relative error to the target optimum (benchmarks/_netlib.py TARGET), the certificate's worst
measure relative to its tolerance, and the median process CPU time of
``linprog(method="karmarkar")``
(the default ``factorization="auto"``: block QR for small LPs, the normal equations above,
``normal_equations.choose_factorization``) and with ``factorization="qr"`` (block QR everywhere,
its status and iterations too) beside ``linprog(method="highs", solver="ipm")`` on the same
arguments (all with their conversions and certificates), measured in the same run, in the same
process, in interleaved rounds (one call of each per round); goals: ≤ 80 iterations, Karmarkar / HiGHS IPM ≤ 10× up
to 500 rows. The last line gives the median and the worst ratio and the machine's load average
at the start and the end (the machine is shared). Figures go to runs/bench/karmarkar.json. BLAS
runs single-threaded.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import time  # noqa: E402

import numpy as np  # noqa: E402

from benchmarks._cli import bench_settings  # noqa: E402
from benchmarks._netlib import DATA, ROWS, TARGET  # noqa: E402
from benchmarks._util import fmt_time, print_table, write_results  # noqa: E402
from flexarm.pipeline.optim import linprog, read_lp  # noqa: E402
from flexarm.pipeline.optim.karmarkar import TOL  # noqa: E402

QUICK = ["afiro", "sc50b", "kb2", "adlittle"]


def _cpu_s(fn) -> float:
    """Process CPU seconds of one call (all threads: HiGHS may use its own)."""
    t0 = time.process_time()
    fn()
    return time.process_time() - t0


def problem(name: str, repeats: int) -> dict:
    """One row of the table (see the module docstring): the three solvers timed in interleaved
    rounds (the machine is shared: a load change hits all three alike), medians."""
    kw, offset = read_lp(DATA / f"{name}.mps")
    r = linprog(**kw, method="karmarkar")
    qr = linprog(**kw, method="karmarkar", factorization="qr")
    linprog(**kw, method="highs", solver="ipm")
    worst = max(r.primal_residual / TOL["primal"], r.dual_residual / TOL["dual"],
                r.gap / TOL["gap"])
    runs: dict[str, list[float]] = {"auto": [], "qr": [], "ipm": []}
    for _ in range(repeats):
        runs["auto"].append(_cpu_s(lambda: linprog(**kw, method="karmarkar")))
        runs["qr"].append(_cpu_s(lambda: linprog(**kw, method="karmarkar",
                                                 factorization="qr")))
        runs["ipm"].append(_cpu_s(lambda: linprog(**kw, method="highs", solver="ipm")))
    own, own_qr, ipm = (float(np.median(runs[k])) for k in ("auto", "qr", "ipm"))
    return {"rows": ROWS[name], "cols": int(np.size(kw["c"])), "iterations": r.iterations,
            "status": r.status_name, "polished": bool(r.extra.get("polished")),
            "relerr": abs(r.fun + offset - TARGET[name]) / abs(TARGET[name]),
            "primal_residual": r.primal_residual, "dual_residual": r.dual_residual,
            "gap": r.gap, "worst_over_tol": worst,
            "karmarkar_s": own, "highs_ipm_s": ipm, "ratio": own / ipm,
            "qr_status": qr.status_name, "qr_iterations": qr.iterations,
            "qr_s": own_qr, "qr_ratio": own_qr / ipm}


def main(argv: list[str] | None = None) -> None:
    import sys

    argv = list(sys.argv[1:] if argv is None else argv)
    max_rows = 500
    if "--max-rows" in argv:
        i = argv.index("--max-rows")
        max_rows = int(argv[i + 1])
        del argv[i:i + 2]
    only = None
    if "--only" in argv:
        i = argv.index("--only")
        only = argv[i + 1].split(",")
        del argv[i:i + 2]
    quick, repeats, _ = bench_settings(__doc__, argv)
    names = QUICK if quick else sorted((n for n in ROWS if ROWS[n] <= max_rows), key=ROWS.get)
    if only is not None:
        unknown = sorted(set(only) - set(ROWS))
        if unknown:
            raise SystemExit(f"bench_karmarkar: unknown problems {unknown}")
        names = sorted(only, key=ROWS.get)
    load = [os.getloadavg()[0]]
    results, rows = {}, []
    for name in names:
        res = problem(name, min(repeats, 3))
        results[name] = res
        print(f"{name}: {res['iterations']} iterations, {res['status']}, "
              f"{res['ratio']:.1f}× HiGHS IPM (load {os.getloadavg()[0]:.1f})", flush=True)
        rows.append([name, res["rows"], res["iterations"], res["status"]
                     + (" (polished)" if res["polished"] else ""), f"{res['relerr']:.0e}",
                     f"{res['worst_over_tol']:.0e}", fmt_time(res["karmarkar_s"]),
                     fmt_time(res["highs_ipm_s"]), f"{res['ratio']:.1f}×",
                     f"{res['qr_status']} {res['qr_iterations']}",
                     fmt_time(res["qr_s"]), f"{res['qr_ratio']:.1f}×"])
    print_table("NETLIB: Karmarkar (long steps α=0.99) vs HiGHS IPM, median CPU time of "
                "linprog, process CPU (goals: ≤ 80 iterations, ≤ 10× up to 500 rows)",
                ["problem", "rows", "iterations", "status", "rel.err", "cert/tol",
                 "Karmarkar", "HiGHS IPM", "ratio", "qr: status it", "time", "ratio"],
                rows)
    load.append(os.getloadavg()[0])
    ratios = np.array([r["ratio"] for r in results.values()])
    qr = np.array([r["qr_ratio"] for r in results.values()])
    its = [r["iterations"] for r in results.values()]
    optimal = sum(r["status"] == "optimal" for r in results.values())
    worst = max(results, key=lambda k: results[k]["ratio"])
    summary = {"problems": len(results), "optimal": optimal, "max_iterations": max(its),
               "median_ratio": float(np.median(ratios)), "worst_ratio": float(ratios.max()),
               "worst_problem": worst, "within_10x": int(np.sum(ratios <= 10.0)),
               "qr_optimal": sum(r["qr_status"] == "optimal" for r in results.values()),
               "qr_median_ratio": float(np.median(qr)), "qr_worst_ratio": float(qr.max()),
               "qr_within_10x": int(np.sum(qr <= 10.0)), "load": load}
    print(f"\n{optimal}/{len(results)} certified optimal, ≤ {max(its)} iterations; ratio to "
          f"HiGHS IPM: median {summary['median_ratio']:.1f}×, worst {summary['worst_ratio']:.1f}× "
          f"({worst}), {summary['within_10x']} within 10×; factorization='qr': "
          f"{summary['qr_optimal']} optimal, ratio median "
          f"{summary['qr_median_ratio']:.1f}×, worst {summary['qr_worst_ratio']:.1f}×, "
          f"{summary['qr_within_10x']} within 10×; load {load[0]:.1f} → {load[1]:.1f}")
    path = write_results("karmarkar", {"openblas_threads": os.environ.get("OPENBLAS_NUM_THREADS"),
                                       "summary": summary, "problems": results})
    print(f"\nwrote {path}")


if __name__ == "__main__":
    main()
