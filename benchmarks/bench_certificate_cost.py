"""Cost of the QP certificate on robot-sized rate solves (issue 18: at most 5 % of a solve).

Two measurements, both medians:

1. In one process: the compiled KKT check (:func:`pipeline.optim.qp_certificate.kkt_residuals`)
   alone against the compiled rate solve that contains it (``least_squares_qp``) and the whole
   ``rates=qp`` plugin solve, on the velocity and acceleration problems of
   :mod:`benchmarks.bench_rates`'s arms.
2. In one process: the Python certificate (:func:`pipeline.optim.certificate.certify_lp_status`,
   what ``lp.linprog`` and ``simplex.linprog`` run on every answer) on the robot-sized rate LPs
   (:func:`pipeline.rates.least_absolute.least_absolute_arrays` of the same problems, CSR as
   ``lp.linprog`` passes them) against the ``lp.linprog(method="simplex")`` solve that contains
   it, and on the SLA iteration LPs of :mod:`benchmarks.bench_simplex` (dense rows, as
   ``simplex.linprog`` passes them) against ``simplex.linprog``.
3. With ``--baseline DIR`` (a checkout of the commit before the certificate, e.g.
   ``git archive <commit> | tar -x -C DIR``): the plugin solve timed in child processes of this
   tree and of DIR, ``--pairs`` times in alternating order; the ratio of their medians is the end-to-end
   cost (it includes the certified status logic, not only the kernel).

Run: ``.venv/bin/python -m benchmarks.bench_certificate_cost [--quick] [--baseline DIR]``;
figures go to ``runs/bench/certificate_cost.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
from numba import njit

from flexarm.pipeline.optim.qp_certificate import kkt_residuals
from flexarm.pipeline.rates.least_squares import least_squares_qp

ROOT = Path(__file__).resolve().parents[1]

# the child: times the plugin solve and the compiled solve of every case, prints JSON
CHILD = r"""
import json, sys, warnings
warnings.simplefilter("ignore")
sys.path.insert(0, sys.argv[1])
from benchmarks._util import median_time
from benchmarks.bench_rates import CASES, _robot, problems
from flexarm.pipeline.rates.arrays import problem_arrays
from flexarm.pipeline.rates.least_squares import least_squares_qp
from flexarm.plugins.rates.qp import QPRateSolver
repeats, min_time = int(sys.argv[2]), float(sys.argv[3])
out = {}
solver = QPRateSolver()
for case, rcfg, dim, q_deg in CASES:
    _, pv, pa, _ = problems(_robot(rcfg), dim, q_deg)
    for kind, p in (("vel", pv), ("acc", pa)):
        a = problem_arrays(p)
        out[f"{case} {kind}"] = [
            median_time(lambda: solver.solve(p), repeats, min_time=min_time),
            median_time(lambda: least_squares_qp(*a, 1e-6, 10, 1e-10), repeats,
                        min_time=min_time)]
print(json.dumps(out))
"""


@njit(cache=True)
def _repeat_kkt(count, H, f, A, c, no_eq, no_rhs, lo, hi, x, lam):
    s = 0.0
    for _ in range(count):
        s += kkt_residuals(H, f, A, c, no_eq, no_rhs, lo, hi, x, lam)[1]
    return s


@njit(cache=True)
def _repeat_solve(count, J, b, lo, hi, A, c, x_ref):
    s = 0.0
    for _ in range(count):
        s += least_squares_qp(J, b, lo, hi, A, c, x_ref, 1e-6, 10, 1e-10)[1][0]
    return s


def in_process(repeats: int, min_time: float) -> tuple[list[list[str]], dict]:
    """Kernel vs compiled solve vs plugin solve, per case (table rows, figures). The kernel and
    the compiled solve are timed in compiled loops of 200 calls (no dispatch overhead in
    either), the plugin through its Python ``solve``."""
    from benchmarks._util import fmt_time, median_time
    from benchmarks.bench_rates import CASES, _robot, problems
    from flexarm.pipeline.optim.qp import qp_solve_certified
    from flexarm.pipeline.rates.arrays import problem_arrays
    from flexarm.pipeline.rates.least_squares import normal_equations
    from flexarm.plugins.rates.qp import QPRateSolver

    solver = QPRateSolver()
    rows, fig = [], {}
    for case, rcfg, dim, q_deg in CASES:
        _, pv, pa, _ = problems(_robot(rcfg), dim, q_deg)
        for kind, p in (("vel", pv), ("acc", pa)):
            J, b, lo, hi, A, c, x_ref = problem_arrays(p)
            n = J.shape[1]
            H, f, eps = normal_equations(J, b, 1e-6)
            no_eq, no_rhs = np.zeros((0, n)), np.zeros(0)
            _, x, lam, *_ = qp_solve_certified(H, f, A, c, no_eq, no_rhs, lo, hi, eps, 10, 0,
                                               1e-10, x_ref)
            t_kkt = median_time(lambda: _repeat_kkt(200, H, f, A, c, no_eq, no_rhs, lo, hi, x,
                                                    lam), repeats, min_time=min_time) / 200
            t_core = median_time(lambda: _repeat_solve(200, J, b, lo, hi, A, c, x_ref), repeats,
                                 min_time=min_time) / 200
            t_plugin = median_time(lambda: solver.solve(p), repeats, min_time=min_time)
            key = f"{case} {kind}"
            fig[key] = {"kkt_s": t_kkt, "least_squares_qp_s": t_core, "plugin_s": t_plugin,
                        "rows": int(A.shape[0] + np.isfinite(lo).sum() + np.isfinite(hi).sum())}
            rows.append([key, str(fig[key]["rows"]), fmt_time(t_kkt), fmt_time(t_core),
                         fmt_time(t_plugin), f"{100 * t_kkt / t_core:.1f} %",
                         f"{100 * t_kkt / t_plugin:.1f} %"])
    return rows, fig


def python_certificate(repeats: int, min_time: float) -> tuple[list[list[str]], dict]:
    """The Python certificate vs the LP solve containing it, per rate case and SLA LP (table
    rows, figures; medians in the same run)."""
    from benchmarks._util import fmt_time, median_time
    from benchmarks.bench_rates import CASES, _robot, problems
    from benchmarks.bench_simplex import sla_like_lp
    from flexarm.pipeline.optim import simplex
    from flexarm.pipeline.optim.certificate import certify_lp_status
    from flexarm.pipeline.optim.lp import linprog
    from flexarm.pipeline.optim.standard_form import LPArrays, lp_arrays
    from flexarm.pipeline.rates.arrays import problem_arrays
    from flexarm.pipeline.rates.least_absolute import least_absolute_arrays

    lps = {}
    for case, rcfg, dim, q_deg in CASES:
        _, pv, pa, _ = problems(_robot(rcfg), dim, q_deg)
        for kind, p in (("vel", pv), ("acc", pa)):
            c, A_ub, b_ub, A_eq, b_eq, lb, ub = least_absolute_arrays(*problem_arrays(p), 1e-6)
            kw = dict(c=c, A_ub=A_ub if A_ub.shape[0] else None,
                      b_ub=b_ub if A_ub.shape[0] else None, A_eq=A_eq, b_eq=b_eq,
                      bounds=np.column_stack([lb, ub]))
            lps[f"rate LP {case} {kind}"] = ("lp.linprog", kw)
    for name, args in (("SLA puma pose", sla_like_lp(6, 6, 0, 1)),
                       ("SLA cesar7 pose+10 ineq", sla_like_lp(7, 6, 10, 3))):
        c, A_ub, b_ub, A_eq, b_eq, lb, ub = args
        lps[name] = ("simplex.linprog", dict(c=c, A_ub=A_ub if len(b_ub) else None,
                                             b_ub=b_ub if len(b_ub) else None, A_eq=A_eq,
                                             b_eq=b_eq, bounds=np.column_stack([lb, ub])))
    rows, fig = [], {}
    for name, (entry, kw) in lps.items():
        if entry == "lp.linprog":
            def solve(kw=kw):
                return linprog(**kw, method="simplex")
        else:
            def solve(kw=kw):
                return simplex.linprog(kw["c"], kw["A_ub"], kw["b_ub"], kw["A_eq"], kw["b_eq"],
                                       kw["bounds"][:, 0], kw["bounds"][:, 1])
        res = solve()
        arrays = lp_arrays(**kw)            # CSR rows, as lp.linprog certifies them
        if entry == "simplex.linprog":      # dense rows, as simplex.linprog does
            arrays = LPArrays(arrays.c, arrays.A_ub.toarray(), arrays.b_ub,
                              arrays.A_eq.toarray(), arrays.b_eq, arrays.lb, arrays.ub)
        t_cert = median_time(lambda: certify_lp_status("optimal", arrays, res.x, res.y_ub,
                                                       res.y_eq), repeats, min_time=min_time)
        t_solve = median_time(solve, repeats, min_time=min_time)
        fig[name] = {"entry": entry, "status": res.status_name, "certificate_s": t_cert,
                     "solve_s": t_solve, "share": t_cert / t_solve,
                     "size": [int(arrays.b_ub.size + arrays.b_eq.size), int(arrays.c.size)]}
        rows.append([name, "×".join(map(str, fig[name]["size"])), res.status_name,
                     fmt_time(t_cert), f"{entry} {fmt_time(t_solve)}",
                     f"{100 * t_cert / t_solve:.1f} %"])
    return rows, fig


def child_times(tree: Path, repeats: int, min_time: float) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree))
    done = subprocess.run([sys.executable, "-c", CHILD, str(tree), str(repeats), str(min_time)],
                          env=env, cwd=tree, capture_output=True, text=True, timeout=3600)
    if done.returncode:
        raise RuntimeError(done.stderr[-2000:])
    return json.loads(done.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> None:
    from benchmarks._util import fmt_time, print_table, write_results

    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="short smoke run")
    ap.add_argument("--baseline", type=Path, help="checkout of the commit before the certificate")
    ap.add_argument("--pairs", type=int, default=5, help="alternating child runs per tree")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    repeats, min_time = (3, 0.01) if args.quick else (9, 0.1)
    rows, fig = in_process(repeats, min_time)
    print_table("certificate cost: compiled KKT check vs the rate solve containing it (medians)",
                ["case", "rows", "kkt check", "least_squares_qp", "rates=qp solve",
                 "share of compiled", "share of plugin"], rows)
    results = {"in_process": fig}
    py_rows, py_fig = python_certificate(repeats, min_time)
    print_table("Python certificate (certify_lp_status) vs the LP solve containing it (medians, "
                "same run)", ["LP", "rows×cols", "status", "certificate", "solve", "share"],
                py_rows)
    results["python_certificate"] = py_fig
    if args.baseline:
        runs = {"new": [], "old": []}
        trees = {"new": ROOT, "old": args.baseline.resolve()}
        for i in range(1 if args.quick else args.pairs):
            for which in (("new", "old") if i % 2 == 0 else ("old", "new")):  # order alternates
                runs[which].append(child_times(trees[which], repeats, min_time))
        ab_rows, ab = [], {}
        for key in runs["new"][0]:
            med = {w: [float(np.median([r[key][i] for r in runs[w]])) for i in (0, 1)]
                   for w in runs}
            ab[key] = med
            ab_rows.append([key, fmt_time(med["old"][0]), fmt_time(med["new"][0]),
                            f"{med['new'][0] / med['old'][0]:.3f}", fmt_time(med["old"][1]),
                            fmt_time(med["new"][1]), f"{med['new'][1] / med['old'][1]:.3f}"])
        print_table(f"before/after (baseline {args.baseline}), median of {len(runs['new'])} "
                    "alternating child runs", ["case", "plugin before", "plugin after", "ratio",
                                               "compiled before", "compiled after", "ratio"],
                    ab_rows)
        results["before_after"] = ab
    print(f"\nwrote {write_results('certificate_cost', results)}")


if __name__ == "__main__":
    main()
