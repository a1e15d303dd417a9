"""Benchmark of the linear-solver plugins (docs/method.md §6.8), side by side.

Matrices: beam-chain-like SPD band matrices — a chain of 6-DOF nodes joined by random SPD
12×12 "element" blocks plus a mass-like diagonal (the shape of a Newmark K_eff of a meshed
arm, half bandwidth 11). Sizes: 66 and 120 DOF (T3R3-like), 10³, ≈10⁴ and ≈10⁵ DOF (finely
meshed arm). Every linsolver plugin of the registry (configs/linsolver/*.yaml and entry points,
built from its config) is measured on the sparse matrix and, up to 2,000 DOF, on its dense copy
(``name(dense in)``); above 2,000 DOF only the plugins that keep sparse input sparse
(``sparse_input``, pipeline/protocols.py).

Measured (medians over repeats, same run):
- per solve with a fixed factorization, one right-hand side, for every plugin and for LAPACK
  banded Cholesky (``scipy.linalg.cho_solve_banded``), with ratios to the banded LAPACK solve;
- factorization from scratch and refactorization with the same pattern (the per-step K_eff of
  a configuration-dependent Newmark run), against ``scipy.linalg.cholesky_banded``.

Run: ``.venv/bin/python -m benchmarks.bench_linsolver [--quick]``; figures go to
``runs/bench/linsolver.json``.
"""

from __future__ import annotations

import argparse

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp

from benchmarks._util import fmt_time, median_time, print_table, write_results
from flexarm.pipeline.registry import instantiate_plugin, plugin_nodes

DENSE_LIMIT = 2000          # dense plugins are O(n³): measured up to this size only
#: options of built-in plugins that change the code path (a plugin not listed runs its config)
VARIANTS = {"skyline_ldlt": [{"ordering": "rcm"}]}


def beam_chain_matrix(n_dof: int, rng: np.random.Generator) -> sp.csr_array:
    """(n_dof, n_dof) SPD band matrix (half bandwidth 11) of a chain of 6-DOF nodes."""
    n_nodes = n_dof // 6
    rows, cols, vals = [], [], []
    for e in range(n_nodes - 1):
        G = rng.standard_normal((12, 12))
        ke = G @ G.T + 12.0 * np.eye(12)
        dof = np.arange(6 * e, 6 * e + 12)
        rows.append(np.repeat(dof, 12))
        cols.append(np.tile(dof, 12))
        vals.append(ke.ravel())
    A = sp.coo_array((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                     shape=(6 * n_nodes, 6 * n_nodes)).tocsr()
    A = A + sp.diags_array(rng.uniform(1.0, 2.0, A.shape[0]))     # mass-like term
    A = sp.csr_array(A[:n_dof, :n_dof])
    A.sort_indices()
    return A


def banded_upper(A: sp.csr_array) -> tuple[np.ndarray, int]:
    """LAPACK upper band storage ab[u + i − j, j] = A[i, j] of a symmetric band matrix."""
    coo = A.tocoo()
    u = int(np.max(coo.col - coo.row))
    ab = np.zeros((u + 1, A.shape[0]))
    for d in range(u + 1):
        ab[u - d, d:] = A.diagonal(d)
    return ab, u


def perturbed(A: sp.csr_array, rng: np.random.Generator) -> sp.csr_array:
    """Same pattern, values changed symmetrically (the next step's K_eff)."""
    B = A.copy()
    B.data = A.data * rng.uniform(0.99, 1.01, A.nnz)
    B = sp.csr_array(0.5 * (B + B.T))
    B.sort_indices()
    return B


def bench_size(n: int, rng: np.random.Generator, repeats: int, min_time: float) -> dict:
    A = beam_chain_matrix(n, rng)
    A2 = perturbed(A, rng)
    b = rng.standard_normal(n)
    ab, u = banded_upper(A)
    out: dict = {"n": n, "half_bandwidth": u, "nnz": int(A.nnz), "solve_s": {}, "factor_s": {},
                 "refactor_s": {}}
    t = lambda fn: median_time(fn, repeats=repeats, min_time=min_time)  # noqa: E731

    # reference: LAPACK banded Cholesky
    cb = sla.cholesky_banded(ab, lower=False)
    x_ref = sla.cho_solve_banded((cb, False), b)
    out["solve_s"]["lapack_banded"] = t(lambda: sla.cho_solve_banded((cb, False), b,
                                                                     check_finite=False))
    out["factor_s"]["lapack_banded"] = t(lambda: sla.cholesky_banded(ab, lower=False,
                                                                     check_finite=False))
    ab2, _ = banded_upper(A2)
    out["refactor_s"]["lapack_banded"] = t(lambda: sla.cholesky_banded(ab2, lower=False,
                                                                       check_finite=False))

    dense = A.toarray() if n <= DENSE_LIMIT else None
    dense2 = A2.toarray() if n <= DENSE_LIMIT else None
    plugins = {}
    for name, node in plugin_nodes("linsolver", VARIANTS).items():
        solver = instantiate_plugin("linsolver", node)
        if dense is not None or solver.sparse_input:
            plugins[name] = (solver, A, A2)
        if dense is not None:
            plugins[f"{name}(dense in)"] = (solver, dense, dense2)
    for name, (solver, M1, M2) in plugins.items():
        fact = solver.factorize(M1)
        err = np.abs(fact.solve(b) - x_ref).max() / np.abs(x_ref).max()
        assert err < 1e-8, (name, err)
        out["solve_s"][name] = t(lambda: fact.solve(b))
        out["factor_s"][name] = t(lambda: solver.factorize(M1))
        state = [M1, M2]

        def step(fact=fact, state=state):     # alternate the matrix: a real refactorization
            state.reverse()
            fact.refactorize(state[0])
        out["refactor_s"][name] = t(step)
    return out


def report(res: dict) -> None:
    base = res["solve_s"]["lapack_banded"]
    rows = []
    for name in res["solve_s"]:
        s, f, r = res["solve_s"][name], res["factor_s"][name], res["refactor_s"][name]
        rows.append([name, fmt_time(s), f"{s / base:.2f}", fmt_time(f),
                     f"{f / res['factor_s']['lapack_banded']:.2f}", fmt_time(r)])
    print_table(f"linear solvers, n = {res['n']} (half bandwidth {res['half_bandwidth']})",
                ["solver", "solve", "÷ banded", "factorize", "÷ banded", "refactorize"], rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="short smoke run")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    sizes = [66, 120, 2004] if args.quick else [66, 120, 1002, 10002, 100002]
    repeats, min_time = (3, 0.01) if args.quick else (9, 0.1)
    results = {}
    for n in sizes:
        res = bench_size(n, rng, repeats, min_time)
        report(res)
        results[str(n)] = res
    goals = {}
    for n in ("66", "120"):
        if n in results:
            goals[f"skyline_solve_us_{n}"] = results[n]["solve_s"]["skyline_ldlt"] * 1e6
    for n, res in results.items():
        if int(n) >= 1000:
            goals[f"skyline_vs_banded_solve_ratio_{n}"] = (
                res["solve_s"]["skyline_ldlt"] / res["solve_s"]["lapack_banded"])
            goals[f"skyline_vs_banded_refactor_ratio_{n}"] = (
                res["refactor_s"]["skyline_ldlt"] / res["refactor_s"]["lapack_banded"])
    print("\ngoals: skyline solve ≤ 10 µs at 66–120 DOF, ≤ 2× banded LAPACK at ≈1e4 DOF")
    for k, v in goals.items():
        print(f"  {k}: {v:.3g}")
    path = write_results("linsolver", {"quick": args.quick, "sizes": results, "goals": goals})
    print(f"written {path}")


if __name__ == "__main__":
    main()
