"""Simplex benchmark: the shared compiled two-phase simplex against HiGHS, in one run.

Run: ``.venv/bin/python -m benchmarks.bench_simplex [--quick]``.

1. The tiny dense LPs of one SLA iteration (the real LPs of a PUMA-560 pose solve and a 7-DOF
   solve with 10 extra inequality rows): our ``simplex_solve`` called from compiled code (no
   Python per solve), through ``linprog`` (Python entry), and HiGHS through
   ``scipy.optimize.linprog(method="highs")`` and ``highspy`` (model built per call).
   Also the certificate's cost (:func:`~pipeline.optim.certificate.certify_lp_status` of the
   answer) against the compiled solve.
2. Every NETLIB problem of the corpus with up to 500 rows (tests/data/netlib): our
   ``pipeline.optim.linprog(method="simplex")`` — presolve, simplex, postsolve and the certificate
   on the original rows — vs highspy's simplex on the model read once and passed per call
   (``passModel``), timed in alternating rounds (one round for solves over 5 s); the status,
   the objective's relative error against the target optimum (benchmarks/_netlib.py) and the
   certificate's share of our time; also the compiled simplex alone (``simplex_solve_full`` on
   the presolved LP's dense arrays: no presolve, postsolve or certificate, whose cost is not the
   simplex's). Goal of issue 18: ours within 5× of HiGHS.

Times are process CPU (``time.process_time``: every thread of the process, so HiGHS's own
threads count), not wall — on the shared 2-core machine wall time measures the neighbours — with
OpenBLAS on one thread; ours and HiGHS alternate round by round (medians of the rounds).
Figures go to runs/bench/simplex.json (medians, ratios against HiGHS, machine facts, load).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")   # before NumPy loads

import time
from pathlib import Path

import highspy
import numpy as np
from numba import njit
from scipy.optimize import linprog as scipy_linprog

from benchmarks._cli import bench_settings
from benchmarks._netlib import DATA as NETLIB
from benchmarks._netlib import ROWS, TARGET
from benchmarks._paired import paired_median_times
from benchmarks._util import fmt_time, machine, print_table, write_results
from flexarm.pipeline.optim import linprog as lp_linprog
from flexarm.pipeline.optim import read_lp
from flexarm.pipeline.optim.certificate import certify_lp_status
from flexarm.pipeline.optim.presolve import presolve
from flexarm.pipeline.optim.simplex import linprog, simplex_solve, simplex_solve_full
from flexarm.pipeline.optim.standard_form import lp_arrays



def sla_like_lp(n_joints: int, m_task: int, n_ineq: int, seed: int):
    """An LP shaped like one SLA iteration: split joint steps y± in [0, Δ], task rows J(y⁺−y⁻)
    = −F, optional inequality rows."""
    rng = np.random.default_rng(seed)
    J = rng.normal(size=(m_task, n_joints))
    step = rng.uniform(-0.02, 0.02, n_joints)
    F = -J @ step  # a reachable Newton step
    g = rng.normal(size=n_joints)
    c = np.concatenate([g, -g])
    A_eq = np.hstack([J, -J])
    b_eq = -F
    G = rng.normal(size=(n_ineq, n_joints))
    A_ub = np.hstack([G, -G])
    b_ub = G @ step + rng.uniform(0.0, 0.02, n_ineq)  # the step satisfies them
    lb = np.zeros(2 * n_joints)
    ub = np.full(2 * n_joints, 0.2)
    return c, A_ub, b_ub, A_eq, b_eq, lb, ub


@njit(cache=True)
def _repeat(k, c, A_ub, b_ub, A_eq, b_eq, lb, ub):
    acc = 0.0
    for _ in range(k):
        acc += simplex_solve(c, A_ub, b_ub, A_eq, b_eq, lb, ub, 0)[2]
    return acc


def highspy_solve(c, A_ub, b_ub, A_eq, b_eq, lb, ub) -> float:
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("solver", "simplex")
    inf = highspy.kHighsInf
    n = len(c)
    h.addVars(n, lb, np.where(np.isinf(ub), inf, ub))
    h.changeColsCost(n, np.arange(n, dtype=np.int32), c)
    A = np.vstack([A_ub, A_eq])
    lo = np.concatenate([np.full(len(b_ub), -inf), b_eq])
    hi = np.concatenate([b_ub, b_eq])
    for i in range(A.shape[0]):
        idx = np.flatnonzero(A[i]).astype(np.int32)
        h.addRow(lo[i], hi[i], len(idx), idx, A[i, idx])
    h.run()
    return h.getInfo().objective_function_value


_SOLVES = 2000   # compiled solves per timed call (one solve is a few µs)


def tiny(repeats: int) -> dict:
    """The SLA-size LPs: ours compiled, through ``linprog`` and its certificate, and HiGHS (scipy's
    ``linprog`` and highspy), timed in alternating rounds (process CPU per solve)."""
    cases = {"puma_pose (12 vars, 6 eq)": sla_like_lp(6, 6, 0, 1),
             "cesar7_pose (14 vars, 6 eq)": sla_like_lp(7, 6, 0, 2),
             "cesar7_pose+10 ineq (14 vars, 16 rows)": sla_like_lp(7, 6, 10, 3)}
    out = {}
    for name, lp in cases.items():
        c, A_ub, b_ub, A_eq, b_eq, lb, ub = lp
        kw_ub = (A_ub, b_ub) if len(b_ub) else (None, None)
        ours = linprog(c, *kw_ub, A_eq, b_eq, lb, ub)
        ref = scipy_linprog(c, *kw_ub, A_eq, b_eq, bounds=list(zip(lb, ub)), method="highs")
        assert ours.status == 0 and abs(ours.fun - ref.fun) <= 1e-9 * (1 + abs(ref.fun))
        arrays = lp_arrays(c, A_ub, b_ub, A_eq, b_eq, list(zip(lb, ub)))
        t = paired_median_times(
            {"compiled": lambda: _repeat(_SOLVES, c, A_ub, b_ub, A_eq, b_eq, lb, ub),
             "linprog": lambda: linprog(c, *kw_ub, A_eq, b_eq, lb, ub),
             "certificate": lambda: certify_lp_status("optimal", arrays, ours.x, ours.y_ub,
                                                      ours.y_eq),
             "scipy_highs": lambda: scipy_linprog(c, *kw_ub, A_eq, b_eq,
                                                  bounds=list(zip(lb, ub)), method="highs"),
             "highspy": lambda: highspy_solve(c, A_ub, b_ub, A_eq, b_eq, lb, ub)},
            repeats, min_time=0.05, clock=time.process_time)
        t_compiled, t_py, t_cert = t["compiled"] / _SOLVES, t["linprog"], t["certificate"]
        t_scipy, t_highspy = t["scipy_highs"], t["highspy"]
        out[name] = {"compiled_s": t_compiled, "linprog_s": t_py, "scipy_highs_s": t_scipy,
                     "certificate_s": t_cert,
                     "highspy_s": t_highspy, "iterations": ours.iterations,
                     "speedup_vs_scipy_highs": t_scipy / t_compiled,
                     "speedup_vs_highspy": t_highspy / t_compiled}
    return out


def netlib(names: list[str], repeats: int) -> dict:
    out = {}
    for name in names:
        path = NETLIB / f"{name}.mps"
        kw, offset = read_lp(path)
        t0 = time.process_time()
        res = lp_linprog(**kw, method="simplex")
        first = time.process_time() - t0
        arrays = lp_arrays(**kw)
        reader = highspy.Highs()
        reader.setOptionValue("output_flag", False)
        reader.readModel(str(path))
        model = reader.getLp()

        def highs():
            h = highspy.Highs()
            h.setOptionValue("output_flag", False)
            h.setOptionValue("solver", "simplex")
            h.passModel(model)
            h.run()
            return h

        ref = highs()
        core_args = _core_arguments(arrays)
        fns = {"ours": lambda: lp_linprog(**kw, method="simplex"),
               "core": lambda: simplex_solve_full(*core_args), "highs": highs}
        if res.success:
            fns["certificate"] = lambda: certify_lp_status("optimal", arrays, res.x, res.y_ub,
                                                           res.y_eq)
        t = paired_median_times(fns, 1 if first > 5.0 else repeats, min_time=0.02,
                                clock=time.process_time)
        t_cert = t.get("certificate", float("nan"))
        obj = res.fun + offset
        ref_obj = ref.getInfo().objective_function_value
        out[name] = {"rows": ROWS[name], "cols": kw["c"].size,
                     "ours_s": t["ours"], "highspy_s": t["highs"],
                     "ratio_ours_over_highs": t["ours"] / t["highs"],
                     "core_s": t["core"], "ratio_core_over_highs": t["core"] / t["highs"],
                     "certificate_s": t_cert, "iterations": res.iterations,
                     "highs_iterations": ref.getInfo().simplex_iteration_count,
                     "status": res.status_name, "objective": obj, "highs_objective": ref_obj,
                     "presolve": res.extra.get("presolve", {}),
                     "rel_diff": abs(obj - ref_obj) / max(1.0, abs(ref_obj)),
                     "rel_error_target": abs(obj - TARGET[name]) / abs(TARGET[name])}
    return out


def _core_arguments(arrays) -> tuple:
    """simplex_solve_full's dense arguments for the presolved LP (the original when presolve
    reduces it to nothing or finds it infeasible): the compiled simplex alone, without
    presolve, postsolve and certificate."""
    ps = presolve(arrays)
    lp = ps.lp if ps.lp is not None and ps.lp.c.size else arrays
    return (np.ascontiguousarray(lp.c, dtype=float), lp.A_ub.toarray(), lp.b_ub.astype(float),
            lp.A_eq.toarray(), lp.b_eq.astype(float), lp.lb.astype(float),
            lp.ub.astype(float), 0)


def main() -> None:
    quick, _, _ = bench_settings(__doc__.splitlines()[0])
    repeats = 3 if quick else 7
    names = ["afiro", "sc50a", "adlittle"] if quick else \
        sorted((n for n in ROWS if ROWS[n] <= 500), key=ROWS.get)
    load0 = os.getloadavg()[0]
    results = {"tiny_sla_lps": tiny(repeats), "netlib": netlib(names, repeats),
               "clock": "process CPU (time.process_time)",
               "openblas_threads": os.environ.get("OPENBLAS_NUM_THREADS")}
    results["load_average"] = [load0, os.getloadavg()[0]]
    rows = [[k, fmt_time(v["compiled_s"]), fmt_time(v["linprog_s"]), fmt_time(v["certificate_s"]),
             fmt_time(v["scipy_highs_s"]), fmt_time(v["highspy_s"]), v["iterations"],
             f"{v['speedup_vs_scipy_highs']:.0f}×"] for k, v in results["tiny_sla_lps"].items()]
    print_table("Tiny SLA-iteration LPs (process-CPU median per solve, interleaved rounds)",
                ["LP", "ours compiled", "ours linprog", "certificate", "scipy HiGHS", "highspy",
                 "pivots", "HiGHS/ours"], rows)
    rows = [[k, f"{v['rows']}×{v['cols']}", v["status"], fmt_time(v["ours_s"]),
             fmt_time(v["core_s"]), fmt_time(v["highspy_s"]), f"{v['ratio_ours_over_highs']:.2f}",
             f"{v['ratio_core_over_highs']:.2f}",
             fmt_time(v["certificate_s"]), f"{v['iterations']}/{v['highs_iterations']}",
             f"{v['rel_error_target']:.1e}", f"{v['rel_diff']:.1e}"]
            for k, v in results["netlib"].items()]
    print_table("NETLIB ≤ 500 rows (ours: linprog simplex with presolve and certificate, vs HiGHS "
                "simplex on the model passed in; process-CPU medians of interleaved rounds)",
                ["problem", "rows×cols", "status", "ours", "core", "HiGHS", "ours/HiGHS",
                 "core/HiGHS", "certificate",
                 "pivots ours/HiGHS", "err vs target", "Δ vs HiGHS"], rows)
    for key in ("ratio_ours_over_highs", "ratio_core_over_highs"):
        r = [v[key] for v in results["netlib"].values()]
        results[f"netlib_{key}_median"] = float(np.median(r))
        results[f"netlib_{key}_max"] = float(np.max(r))
        print(f"{key}: median {np.median(r):.2f}, worst {np.max(r):.2f}")
    print(f"load average {results['load_average'][0]:.1f} at the start, "
          f"{results['load_average'][1]:.1f} at the end")
    results["machine"] = machine()
    print("\nwritten", write_results("simplex", results))


if __name__ == "__main__":
    main()
