"""Simplex benchmark: the shared compiled two-phase simplex against HiGHS, in one run.

Run: ``.venv/bin/python -m benchmarks.bench_simplex [--quick]``.

1. The tiny dense LPs of one SLA iteration (the real LPs of a PUMA-560 pose solve and a 7-DOF
   solve with 10 extra inequality rows): our ``simplex_solve`` called from compiled code (no
   Python per solve), through ``linprog`` (Python entry), and HiGHS through
   ``scipy.optimize.linprog(method="highs")`` and ``highspy`` (model built per call).
2. NETLIB problems (tests/data/netlib): our ``linprog`` (dense arrays prepared once) vs highspy's
   simplex on the model read once and passed per call (``passModel``; also with ``readModel``
   per call), timed in alternating rounds; the objective's relative error against the published
   optimum and against HiGHS.

Figures go to runs/bench/simplex.json (medians, ratios against HiGHS, machine facts).
"""

from __future__ import annotations

from pathlib import Path

import highspy
import numpy as np
from numba import njit
from scipy.optimize import linprog as scipy_linprog

from benchmarks._cli import bench_settings
from benchmarks._netlib import DATA as NETLIB
from benchmarks._netlib import PUBLISHED
from benchmarks._paired import paired_median_times
from benchmarks._util import fmt_time, machine, median_time, print_table, write_results
from flexarm.pipeline.optim.mps import read_mps
from flexarm.pipeline.optim.simplex import linprog, simplex_solve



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


def tiny(repeats: int) -> dict:
    cases = {"puma_pose (12 vars, 6 eq)": sla_like_lp(6, 6, 0, 1),
             "cesar7_pose (14 vars, 6 eq)": sla_like_lp(7, 6, 0, 2),
             "cesar7_pose+10 ineq (14 vars, 16 rows)": sla_like_lp(7, 6, 10, 3)}
    out = {}
    for name, lp in cases.items():
        c, A_ub, b_ub, A_eq, b_eq, lb, ub = lp
        ours = linprog(c, A_ub if len(b_ub) else None, b_ub if len(b_ub) else None, A_eq, b_eq, lb, ub)
        ref = scipy_linprog(c, A_ub if len(b_ub) else None, b_ub if len(b_ub) else None, A_eq, b_eq,
                            bounds=list(zip(lb, ub)), method="highs")
        assert ours.status == 0 and abs(ours.fun - ref.fun) <= 1e-9 * (1 + abs(ref.fun))
        k = 2000
        t_compiled = median_time(lambda: _repeat(k, c, A_ub, b_ub, A_eq, b_eq, lb, ub),
                                 repeats=repeats) / k
        t_py = median_time(lambda: linprog(c, A_ub if len(b_ub) else None,
                                           b_ub if len(b_ub) else None, A_eq, b_eq, lb, ub),
                           repeats=repeats)
        t_scipy = median_time(lambda: scipy_linprog(c, A_ub if len(b_ub) else None,
                                                    b_ub if len(b_ub) else None, A_eq, b_eq,
                                                    bounds=list(zip(lb, ub)), method="highs"),
                              repeats=repeats)
        t_highspy = median_time(lambda: highspy_solve(c, A_ub, b_ub, A_eq, b_eq, lb, ub),
                                repeats=repeats)
        out[name] = {"compiled_s": t_compiled, "linprog_s": t_py, "scipy_highs_s": t_scipy,
                     "highspy_s": t_highspy, "iterations": ours.iterations,
                     "speedup_vs_scipy_highs": t_scipy / t_compiled,
                     "speedup_vs_highspy": t_highspy / t_compiled}
    return out


def netlib(names: list[str], repeats: int) -> dict:
    out = {}
    for name in names:
        path = NETLIB / f"{name}.mps"
        p = read_mps(path)
        args = (p.c, p.A_ub if p.A_ub.shape[0] else None, p.b_ub if p.A_ub.shape[0] else None,
                p.A_eq if p.A_eq.shape[0] else None, p.b_eq if p.A_eq.shape[0] else None, p.lb, p.ub)
        res = linprog(*args)
        reader = highspy.Highs()
        reader.setOptionValue("output_flag", False)
        reader.readModel(str(path))
        model = reader.getLp()

        def highs(read: bool):
            h = highspy.Highs()
            h.setOptionValue("output_flag", False)
            h.setOptionValue("solver", "simplex")
            if read:
                h.readModel(str(path))
            else:
                h.passModel(model)
            h.run()
            return h

        ref = highs(False)
        t = paired_median_times({"ours": lambda: linprog(*args), "highs": lambda: highs(False),
                                 "highs_read": lambda: highs(True)}, repeats, min_time=0.02)
        obj = res.fun + p.offset
        ref_obj = ref.getInfo().objective_function_value
        out[name] = {"rows": p.A_ub.shape[0] + p.A_eq.shape[0], "cols": p.c.shape[0],
                     "ours_s": t["ours"], "highspy_s": t["highs"],
                     "highspy_with_read_s": t["highs_read"],
                     "ratio_ours_over_highs": t["ours"] / t["highs"],
                     "iterations": res.iterations,
                     "highs_iterations": ref.getInfo().simplex_iteration_count,
                     "status": res.status_name, "objective": obj, "highs_objective": ref_obj,
                     "rel_diff": abs(obj - ref_obj) / max(1.0, abs(ref_obj)),
                     "rel_error_published": abs(obj - PUBLISHED[name]) / abs(PUBLISHED[name])}
    return out


def main() -> None:
    quick, _, _ = bench_settings(__doc__.splitlines()[0])
    repeats = 3 if quick else 7
    names = ["afiro", "sc50a", "adlittle"] if quick else \
        ["afiro", "sc50a", "sc50b", "adlittle", "blend", "kb2", "recipe", "sc105", "share2b",
         "stocfor1", "scagr7", "sc205", "lotfi", "boeing2", "israel", "share1b"]
    results = {"tiny_sla_lps": tiny(repeats), "netlib": netlib(names, repeats)}
    rows = [[k, fmt_time(v["compiled_s"]), fmt_time(v["linprog_s"]), fmt_time(v["scipy_highs_s"]),
             fmt_time(v["highspy_s"]), v["iterations"], f"{v['speedup_vs_scipy_highs']:.0f}×"]
            for k, v in results["tiny_sla_lps"].items()]
    print_table("Tiny SLA-iteration LPs (median per solve)",
                ["LP", "ours compiled", "ours linprog", "scipy HiGHS", "highspy", "pivots",
                 "HiGHS/ours"], rows)
    rows = [[k, f"{v['rows']}×{v['cols']}", fmt_time(v["ours_s"]), fmt_time(v["highspy_s"]),
             fmt_time(v["highspy_with_read_s"]), f"{v['ratio_ours_over_highs']:.2f}",
             f"{v['iterations']}/{v['highs_iterations']}", f"{v['rel_error_published']:.1e}",
             f"{v['rel_diff']:.1e}"] for k, v in results["netlib"].items()]
    print_table("NETLIB (ours vs HiGHS simplex on the model passed in; interleaved medians)",
                ["problem", "rows×cols", "ours", "HiGHS", "HiGHS+read", "ours/HiGHS",
                 "pivots ours/HiGHS", "err vs published", "Δ vs HiGHS"], rows)
    results["machine"] = machine()
    print("\nwritten", write_results("simplex", results))


if __name__ == "__main__":
    main()
