"""Benchmark of the reduction plugins (docs/method.md §8): time per reduction and accuracy of f1…f6.

Model: a clamped 1-D Euler–Bernoulli beam (DOF w, θ per node, consistent mass) with a tip mass,
33 elements = 66 DOF (the size of the T3R3 model), 1,000 DOF and 4,000 DOF (sparse). Finer 1-D
meshes are not used: the condition number of a beam's K grows like n_el⁴ and beyond ~2,000
elements even the full model's lowest frequency is limited by double-precision round-off.
For n_retained = 8…15 the table gives the relative error (%) of f1…f6 of every reduction plugin
of the registry (configs/reduction/*.yaml and entry points, built from its config with that
n_retained; Guyan also with iterative selection, up to 1,000 DOF: its selection is dense
O(N³)) against the full model, and the median time of each reduction. A plugin that keeps the
full model (``reduction=none``) is left out: it has nothing to compare.

Run: ``.venv/bin/python -m benchmarks.bench_reduction [--quick]``; figures go to
``runs/bench/reduction.json``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from benchmarks._beam import beam_1d
from benchmarks._util import fmt_time, median_time, print_table, write_results
from flexarm.pipeline.registry import instantiate_plugin, plugin_nodes

#: options of built-in plugins that change the code path, and the largest model (DOF) each
#: variant is run on
VARIANTS = {"guyan": [{"selection": "iterative"}]}
VARIANT_MAX_DOF = {"guyan:selection=iterative": 1000}


def cantilever(n_el: int) -> tuple[sp.csr_array, sp.csr_array]:
    """The benchmark beam (2.5 m, EI 6e6 N·m², 80 kg/m, 25 kg tip mass), free DOF only (2 n_el)."""
    return beam_1d(n_el, length=2.5, EI=6.0e6, rhoA=80.0, clamped=True, tip_mass=25.0)


def lowest(K, M, k: int) -> np.ndarray:
    if sp.issparse(K) and K.shape[0] > 100:     # shift-invert: accurate lowest modes
        return np.sort(spla.eigsh(sp.csc_matrix(K), k=k, M=sp.csc_matrix(M), sigma=0,
                                  which="LM")[0])
    Kd = K.toarray() if sp.issparse(K) else K
    Md = M.toarray() if sp.issparse(M) else M
    return sla.eigh(Kd, Md, eigvals_only=True)[:k]   # full driver: subsets lose accuracy here


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="short smoke run")
    args = parser.parse_args()
    repeats, min_time = (3, 0.01) if args.quick else (7, 0.1)
    sizes = (8, 12, 15) if args.quick else tuple(range(8, 16))
    methods = plugin_nodes("reduction", VARIANTS)
    results: dict = {}
    for n_el in ((33, 200) if args.quick else (33, 500, 2000)):
        K, M = cantilever(n_el)
        full = lowest(K, M, 6)
        res = {"n_dof": K.shape[0], "full_hz": (np.sqrt(full) / 2 / np.pi).tolist(), "runs": {}}
        rows = []
        for name, node in methods.items():
            if K.shape[0] > VARIANT_MAX_DOF.get(name, K.shape[0]):
                continue
            for n in sizes:
                red = instantiate_plugin("reduction", {**node, "n_retained": n})
                t0 = time.perf_counter()
                out = red.reduce(K, M)
                if out.T.shape[1] == K.shape[0]:                  # the full model
                    break
                slow = time.perf_counter() - t0 > 0.3            # fewer repeats for slow runs
                err = 100 * (np.sqrt(lowest(out.K, out.M, 6) / full) - 1)
                t = median_time(lambda: red.reduce(K, M), repeats=3 if slow else repeats,
                                number=1 if slow else None, min_time=min_time)
                res["runs"][f"{name}_{n}"] = {"time_s": t, "err_pct": err.tolist()}
                rows.append([name, n, fmt_time(t)] + [f"{e:.3g}" for e in err])
        print_table(f"reductions of a {K.shape[0]}-DOF cantilever (error of f1…f6 in %)",
                    ["method", "n", "time"] + [f"f{i}" for i in range(1, 7)], rows)
        results[str(K.shape[0])] = res
    print(f"written {write_results('reduction', {'quick': args.quick, 'models': results})}")


if __name__ == "__main__":
    main()
