"""LP benchmark: Table 3.5's stacked plate velocity LPs and NETLIB, every LP method side by side.

Run: ``.venv/bin/python -m benchmarks.bench_lp [--quick]``.

1. Table 3.5 (264, 528, 1056 non-negative variables, :mod:`pipeline.rates.stacked`): the own
   simplex, Karmarkar with long steps (α = 0.99) and with α = ¼, HiGHS simplex and HiGHS IPM,
   median seconds of ``linprog`` over repeats and iterations, the study's VAX-8800 seconds
   beside; ratios own simplex / HiGHS simplex and Karmarkar / HiGHS IPM (goals: ≤ 10×; Karmarkar
   long steps ≤ 60 iterations).
2. NETLIB (tests/data/netlib): every method (own simplex scaled and unscaled, Karmarkar with
   long steps and α = ¼, HiGHS IPM): certified status, the repair that certified it, the
   measured residuals, iterations, time and the relative error to the target optimum.

Figures go to runs/bench/lp.json. BLAS runs single-threaded (the machine is shared).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from benchmarks._cli import bench_settings  # noqa: E402
from benchmarks._netlib import TARGET  # noqa: E402
from benchmarks._util import fmt_time, print_table, write_results  # noqa: E402
from flexarm.pipeline.optim import linprog, read_lp  # noqa: E402
from flexarm.pipeline.report_lp import experiment_report, measure  # noqa: E402

NETLIB = Path(__file__).resolve().parents[1] / "tests" / "data" / "netlib"
REQUIRED = ["afiro", "adlittle", "blend", "sc50a", "sc50b", "sc105", "sc205", "kb2", "share2b"]
QUARTER = {"alpha": 0.25, "step": "classical", "max_iter": 5000}


def table_3_5(quick: bool, repeats: int) -> dict:
    rep = experiment_report()
    sides = [1, 2] if quick else list(rep["sides"])
    records = measure(sides, rep["methods"], repeats)
    by = {(r["variables"], r["method"]): r for r in records}
    rows, ratios = [], {}
    for r in records:
        v = r["variables"]
        ref = rep["reference_s"].get(r["method"])
        study = f"{ref[[264, 528, 1056].index(v)]:.2f}" if ref else "–"
        base = ("HiGHS simplex" if r["method"].startswith("simplex") else
                "HiGHS IPM" if r["method"].startswith("Karmarkar") else None)
        ratio = r["median_s"] / by[(v, base)]["median_s"] if base else None
        if ratio is not None:
            ratios[f"{v} {r['method']} / {base}"] = ratio
        rows.append([v, r["method"], study, fmt_time(r["median_s"]), r["iterations"],
                     f"{ratio:.1f}×" if ratio is not None else "", f"{r['rate_error']:.0e}"])
    print_table("Table 3.5: stacked plate velocity LP (T3R3), median time per solve; ratio = "
                "own simplex / HiGHS simplex, Karmarkar / HiGHS IPM (goal ≤ 10×)",
                ["variables", "method", "study VAX s", "flexarm", "iterations", "ratio",
                 "rate error"], rows)
    return {"records": records, "ratios": ratios}


METHODS = [("simplex", "simplex", {}), ("simplex unscaled", "simplex", {"scale": False}),
           ("karmarkar", "karmarkar", {}), ("karmarkar α=1/4", "karmarkar", QUARTER),
           ("HiGHS IPM", "highs", {"solver": "ipm"})]


def netlib(quick: bool, repeats: int) -> dict:
    """Every method of ``linprog`` on the REQUIRED NETLIB problems: median time, iterations,
    the certified status (``optimal`` only with a passing certificate on the problem as read),
    the repair that certified it (``polished``/``crossover``), the measured residuals and the
    relative error to the target optimum (benchmarks/_netlib.py)."""
    names = REQUIRED[:3] if quick else REQUIRED
    out, rows = {}, []
    for name in names:
        kw, offset = read_lp(NETLIB / f"{name}.mps")
        res = {}
        for label, method, opts in METHODS:
            runs = [linprog(**kw, method=method, **opts) for _ in range(1 if "1/4" in label
                                                                        else repeats)]
            r = runs[-1]
            res[label] = {"s": float(np.median([x.time_s for x in runs])),
                          "iterations": r.iterations, "status": r.status_name,
                          "repair": r.polished or r.crossover,
                          "primal_residual": r.primal_residual,
                          "dual_residual": r.dual_residual, "gap": r.gap,
                          "relerr": abs(r.fun + offset - TARGET[name]) / abs(TARGET[name])}
            rows.append([name, label, r.status_name, res[label]["repair"], r.iterations,
                         f"{res[label]['relerr']:.0e}",
                         f"{max(r.primal_residual, r.dual_residual, r.gap):.0e}",
                         fmt_time(res[label]["s"])])
        for label in res:
            res[label]["ratio_to_highs_ipm"] = res[label]["s"] / res["HiGHS IPM"]["s"]
        out[name] = res
    print_table("NETLIB: every linprog method, certified status (median time)",
                ["problem", "method", "status", "repair", "iterations", "rel.err",
                 "max residual", "time"], rows)
    return out


def main(argv: list[str] | None = None) -> None:
    quick, repeats, _ = bench_settings(__doc__, argv)
    results = {"openblas_threads": os.environ.get("OPENBLAS_NUM_THREADS"),
               "table_3_5": table_3_5(quick, repeats), "netlib": netlib(quick, repeats)}
    path = write_results("lp", results)
    print(f"\nwrote {path}")


if __name__ == "__main__":
    main()
