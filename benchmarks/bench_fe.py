"""FE benchmarks: T3R3 assembly + modal, a 1,000-configuration workspace map, a 10,000-configuration
frequency-and-stiffness map of a generated UR5 (2 processes, vs a plain assemble-and-eigh loop,
time vs mesh size; ``--only generated`` runs just that part), a 10⁴–10⁵-DOF arm
(sparse shift-invert modal and Newmark steps without dense matrices), a 10⁴–10⁵-DOF lattice
boom (sparse only, f1 checked against the equivalent Euler–Bernoulli cantilever) and the T3R3
forced response per linear solver (the study's Table 3.2).

Run: ``.venv/bin/python -m benchmarks.bench_fe [--quick]``; figures go to runs/bench/fe.json.
Baselines measured in the same run: a plain-loop dense assembly with LAPACK's full generalised
eigensolver (``scipy.linalg.eigh``) for the T3R3, SciPy's SuperLU for the linear solvers.
"""

from __future__ import annotations

import os

# Small dense LAPACK calls (66×66) are several times slower with multi-threaded OpenBLAS on a
# shared 2-core machine; the figures are single-threaded unless the caller sets the variable.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import copy  # noqa: E402
import importlib  # noqa: E402
import time  # noqa: E402
from pathlib import Path

import numpy as np  # noqa: E402
import scipy.linalg as la  # noqa: E402
import scipy.sparse as sp  # noqa: E402
import scipy.sparse.linalg as spla  # noqa: E402
import yaml  # noqa: E402

from benchmarks._fe_generated_map import bench_generated_map  # noqa: E402
from benchmarks._fe_naive import naive_dense_assembly  # noqa: E402
from benchmarks._util import fmt_time, median_time, print_table, write_results  # noqa: E402
from flexarm.pipeline.fe.assembly import FEModel  # noqa: E402
from flexarm.pipeline.fe.lattice import equivalent_beam  # noqa: E402
from flexarm.pipeline.fe.modal import natural_frequencies  # noqa: E402
from flexarm.pipeline.fe.newmark import newmark  # noqa: E402
from flexarm.pipeline.fe.reference_poses import t3r3_elbow_up  # noqa: E402
from flexarm.pipeline.fe.stages import modal_stage, transient_stage  # noqa: E402
from flexarm.pipeline.fe.build import structure_from_config  # noqa: E402
from flexarm.pipeline.fe.transform import direction_cosines  # noqa: E402
from flexarm.pipeline.robot.build import robot_from_config  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SOLVERS = {"skyline_ldlt": "SkylineLDLT", "ldlt": "LDLT", "cholesky": "Cholesky", "qr": "QR",
           "scipy_lapack": "ScipyLapack"}


class SuperLU:
    """Baseline LinearSolver: SciPy's sparse LU."""

    def factorize(self, A):
        return spla.splu(sp.csc_matrix(A))


def _load(group: str, name: str) -> dict:
    return yaml.safe_load((ROOT / "configs" / group / f"{name}.yaml").read_text())


def _plugins() -> dict:
    """The linear-solver plugins that exist, warmed up (JIT compilation outside the timings)."""
    out = {}
    A = sp.csr_matrix(np.array([[4.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 2.0]]))
    for mod, cls in SOLVERS.items():
        try:
            solver = getattr(importlib.import_module(f"flexarm.plugins.linsolver.{mod}"), cls)()
        except (ImportError, AttributeError):
            continue
        for M in (A, A.toarray()):
            f = solver.factorize(M)
            f.solve(np.ones(3))
            if hasattr(f, "refactorize"):
                f.refactorize(M).solve(np.ones(3))
        out[mod] = solver
    return out


def _naive_assembly(s, nodes):
    """Dense loop assembly (the baseline): one element at a time, explicit 12×12 products."""
    R, L = direction_cosines(nodes[s.elements[:, 0]], nodes[s.elements[:, 1]], s.ref_points)
    return naive_dense_assembly(s, R, L)


def bench_t3r3(robot, s) -> dict:
    model = FEModel(s)
    q = t3r3_elbow_up([2.0, 0.125, 0.5])
    mats = model.assemble(q)
    t_asm = median_time(lambda: model.assemble(q))
    t_eig = median_time(lambda: natural_frequencies(mats.K, mats.M, 6))
    t_both = median_time(lambda: natural_frequencies(*(lambda m: (m.K, m.M))(model.assemble(q)), 6))

    def baseline():
        K, M = _naive_assembly(s, model.geometry(q).nodes)
        return la.eigh(K, M, eigvals_only=True)[:6]
    t_base = median_time(baseline, repeats=5)
    f_ours = natural_frequencies(mats.K, mats.M, 6)[0]
    f_base = np.sqrt(baseline()) / (2 * np.pi)
    return {"assembly_s": t_asm, "eigen6_s": t_eig, "assembly_plus_6_modes_s": t_both,
            "baseline_loop_dense_full_eigh_s": t_base, "speedup_vs_baseline": t_base / t_both,
            "goal_s": 2e-3, "max_rel_diff_vs_baseline": float(np.abs(f_ours / f_base - 1).max()),
            "n_dof": mats.n_dof}


def bench_map(robot, s, n_side: int) -> dict:
    xs = np.linspace(0.8, 2.2, n_side)
    ys = np.linspace(-0.5, 0.5, n_side)
    zs = np.linspace(0.2, 1.0, max(n_side // 1, 1))
    grid = np.array(np.meshgrid(xs, ys, zs, indexing="ij")).reshape(3, -1).T
    q = np.array([t3r3_elbow_up(p) for p in grid])
    t0 = time.perf_counter()
    res = modal_stage(robot, s, q, 6)
    wall = time.perf_counter() - t0
    return {"n_configs": len(q), "wall_s": wall, "per_config_s": wall / len(q),
            "goal_s_per_1000": 5.0, "f1_range_hz": [float(res.frequencies_hz[:, 0].min()),
                                                   float(res.frequencies_hz[:, 0].max())]}


def bench_large(robot, refine: int, solvers: dict, n_steps: int, f1_coarse: float) -> dict:
    cfg = copy.deepcopy(_load("structure", "t3r3_fine"))
    cfg["refine"] = refine
    s = structure_from_config(cfg, robot)
    t0 = time.perf_counter()
    model = FEModel(s)
    t_symbolic = time.perf_counter() - t0
    q0 = t3r3_elbow_up([2.0, 0.125, 0.5])
    t0 = time.perf_counter()
    mats = model.assemble(q0)
    t_asm = time.perf_counter() - t0
    assert sp.issparse(mats.K) and sp.issparse(mats.M)
    t0 = time.perf_counter()
    f, _ = natural_frequencies(mats.K, mats.M, 6, method="sparse")
    t_modal = time.perf_counter() - t0
    out = {"refine": refine, "n_dof": mats.n_dof, "nnz_K": int(mats.K.nnz),
           "symbolic_s": t_symbolic, "assembly_s": t_asm, "sparse_modal_6_s": t_modal,
           "frequencies_hz": f.tolist(), "f1_rel_diff_vs_66_dof": float(f[0] / f1_coarse - 1),
           "newmark": {}}
    dt = 0.01495
    t = dt * np.arange(n_steps)
    w = 2 * np.pi / (dt * 23)
    dq = np.array([0.05, -0.08, 0.1, 0, 0, 0])
    q = q0 + np.sin(w * t)[:, None] * dq
    qd = w * np.cos(w * t)[:, None] * dq
    qdd = -w * w * np.sin(w * t)[:, None] * dq
    for name, solver in solvers.items():
        if name not in ("superlu", "skyline_ldlt"):
            continue                                 # dense-storage solvers: not at this size
        for update in (True, False):
            t0 = time.perf_counter()
            r = transient_stage(robot, s, t, q, qd, qdd, solver, update_matrices=update)
            out["newmark"][f"{name}{'' if update else '_fixed'}"] = {
                "steps": n_steps, "wall_s": time.perf_counter() - t0,
                "factorizations": r.n_factorizations,
                "tip_max_m": float(np.abs(r.tip_displacement).max())}
    return out


def bench_lattice(n_bays: int, cells: int, width: float, solvers: dict, n_steps: int) -> dict:
    """Lattice boom (configs/structure/lattice_boom.yaml resized): build, assembly, 6 sparse
    modes, f1 vs the equivalent Euler–Bernoulli cantilever, and ``n_steps`` undamped Newmark
    steps (fixed matrices, started on mode 1) per sparse solver. Nothing is ever densified."""
    cfg = copy.deepcopy(_load("structure", "lattice_boom"))
    cfg.update(n_bays=n_bays, cells=cells, width=width)
    cfg.pop("tip_mass", None)                     # the closed form has no tip mass
    t0 = time.perf_counter()
    s = structure_from_config(cfg)
    model = FEModel(s)
    t_build = time.perf_counter() - t0
    t0 = time.perf_counter()
    mats = model.assemble()
    t_asm = time.perf_counter() - t0
    assert sp.issparse(mats.K) and sp.issparse(mats.M)
    t0 = time.perf_counter()
    f, phi = natural_frequencies(mats.K, mats.M, 6, method="sparse")
    t_modal = time.perf_counter() - t0
    eq = equivalent_beam(cfg)
    f_eb = 1.875104**2 / (2 * np.pi * eq["length"] ** 2) * np.sqrt(eq["EI"] / eq["mass_per_length"])
    out = {"n_bays": n_bays, "cells": cells, "width_m": width, "length_m": eq["length"],
           "n_dof": mats.n_dof, "nnz_K": int(mats.K.nnz), "build_and_symbolic_s": t_build,
           "assembly_s": t_asm, "sparse_modal_6_s": t_modal, "frequencies_hz": f.tolist(),
           "f1_euler_bernoulli_hz": f_eb, "f1_rel_diff_vs_euler_bernoulli": float(f[0] / f_eb - 1),
           "newmark": {}}
    dt = 0.02 / f[0]
    zeros = np.zeros((n_steps, mats.n_dof))
    for name, solver in solvers.items():
        t0 = time.perf_counter()
        r = newmark((mats.M, mats.K), zeros, n_steps, dt, solver, v0=phi[:, 0],
                    record=mats.tip_dofs)
        out["newmark"][name] = {"steps": n_steps, "wall_s": time.perf_counter() - t0,
                                "energy_error": r.energy_error,
                                "tip_max_m": float(np.abs(r.u).max())}
    return out


def bench_transient_solvers(robot, s, solvers: dict) -> dict:
    """The study's forced-response run (23 steps of 0.01495 s) per linear solver."""
    dt, n = 0.01495, 24
    t = dt * np.arange(n)
    T = t[-1]
    sfun = t / T - np.sin(2 * np.pi * t / T) / (2 * np.pi)
    sd = (1 - np.cos(2 * np.pi * t / T)) / T
    sdd = 2 * np.pi * np.sin(2 * np.pi * t / T) / T**2
    a, b = t3r3_elbow_up([2.0, 0.125, 0.725]), t3r3_elbow_up([2.0, 0.125, 0.5])
    q = a + sfun[:, None] * (b - a)
    qd, qdd = sd[:, None] * (b - a), sdd[:, None] * (b - a)
    out = {}
    ref = None
    for name, solver in solvers.items():
        row = {}
        for update in (True, False):
            res = transient_stage(robot, s, t, q, qd, qdd, solver, update_matrices=update)
            row["update" if update else "fixed"] = median_time(
                lambda: transient_stage(robot, s, t, q, qd, qdd, solver, update_matrices=update),
                repeats=5)
            if update:
                ref = res.tip_displacement if ref is None else ref
                row["max_diff_vs_first_m"] = float(np.abs(res.tip_displacement - ref).max())
        out[name] = row
    base = out["superlu"]["update"]
    for row in out.values():
        row["ratio_vs_superlu"] = row["update"] / base
    return out


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="short smoke run")
    parser.add_argument("--only", choices=("all", "generated"), default="all",
                        help="run every part or only the generated-URDF map")
    args = parser.parse_args(argv)
    results = {"openblas_threads": os.environ.get("OPENBLAS_NUM_THREADS")}
    g = results["generated_map"] = bench_generated_map(args.quick)
    print_table(f"Generated UR5 ({g['n_dof']} DOF): frequency + tool-compliance map",
                ["configs", "workers", "load", "wall", "per config", "baseline per config",
                 "speedup", "max |Δf|/f", "goal"],
                [[g["n_configs"], g["workers"], f"{g['load_average_1min_before']:.1f}",
                  fmt_time(g["wall_s"]), fmt_time(g["per_config_s"]),
                  fmt_time(g["baseline_per_config_s"]), f"{g['speedup_vs_baseline']:.1f}x",
                  f"{g['max_rel_diff_f_vs_baseline']:.1e}", "10,000 in <= 60 s on 2 cores"]])
    print_table("Generated UR5: time per configuration vs mesh", ["element length", "DOF",
                                                                   "per config", "f1 median Hz"],
                [[f"{m['element_length_m']} m", m["n_dof"], fmt_time(m["per_config_s"]),
                  f"{m['f1_median_hz']:.3f}"] for m in g["mesh_growth"]])
    if args.only == "generated":
        print("\nwrote", write_results("fe_generated", results))
        return
    robot = robot_from_config(_load("robot", "t3r3"))
    s = structure_from_config(_load("structure", "t3r3"), robot)
    solvers = {"superlu": SuperLU(), **_plugins()}
    results["t3r3"] = bench_t3r3(robot, s)
    r = results["t3r3"]
    print_table("T3R3 (66 DOF): assembly + first 6 frequencies", ["what", "median", "note"], [
        ["assembly (CSR)", fmt_time(r["assembly_s"]), ""],
        ["6 frequencies (dense shift-invert)", fmt_time(r["eigen6_s"]), ""],
        ["assembly + 6 frequencies", fmt_time(r["assembly_plus_6_modes_s"]), "goal <= 2 ms"],
        ["baseline: loop dense + full eigh", fmt_time(r["baseline_loop_dense_full_eigh_s"]),
         f"ours {r['speedup_vs_baseline']:.1f}x faster"]])
    results["workspace_map"] = bench_map(robot, s, 4 if args.quick else 10)
    w = results["workspace_map"]
    print_table("Workspace map of f1…f6", ["configs", "wall", "per config", "goal"], [
        [w["n_configs"], fmt_time(w["wall_s"]), fmt_time(w["per_config_s"]), "1000 in <= 5 s"]])
    m66 = FEModel(s).assemble(t3r3_elbow_up([2.0, 0.125, 0.5]))
    f1 = natural_frequencies(m66.K, m66.M, 1)[0][0]
    results["large"] = [bench_large(robot, rf, solvers, 4 if args.quick else 6, f1)
                        for rf in ((100,) if args.quick else (200, 1600))]
    rows = []
    for L in results["large"]:
        rows.append([L["n_dof"], L["nnz_K"], fmt_time(L["assembly_s"]),
                     fmt_time(L["sparse_modal_6_s"]), f"{L['frequencies_hz'][0]:.3f}",
                     f"{L['f1_rel_diff_vs_66_dof']:+.1e}"]
                    + [f"{fmt_time(v['wall_s'])} ({v['steps']} st, {v['factorizations']} fact)"
                       for v in L["newmark"].values()])
    print_table("Finely meshed T3R3 arm (sparse only)",
                ["DOF", "nnz K", "assembly", "modal 6", "f1 Hz", "f1 vs 66 DOF"] + list(results["large"][0]["newmark"]),
                rows)
    lattice_solvers = {"superlu": solvers["superlu"]}
    if "skyline_ldlt" in solvers:
        sky = type(solvers["skyline_ldlt"])
        lattice_solvers.update({"skyline_ldlt": sky(), "skyline_ldlt_rcm": sky(ordering="rcm")})
    # 4 longerons, 24 DOF per bay (10⁴ DOF); 5×5 longerons, 150 DOF per station (10⁵ DOF; a
    # 4-longeron boom of 10⁵ DOF would be 4,167 bays long, κ(K) ~ n_bays⁴: ARPACK stalls)
    sizes = ((60, 1, 0.5),) if args.quick else ((417, 1, 0.5), (667, 4, 2.0))
    results["lattice"] = [bench_lattice(n, c, w, lattice_solvers, 5) for n, c, w in sizes]
    print_table("Lattice boom (sparse only)",
                ["DOF", "bays x cells", "nnz K", "build", "assembly", "modal 6", "f1 Hz",
                 "f1 vs EB"] + [f"Newmark 5 st {k}" for k in lattice_solvers],
                [[L["n_dof"], f"{L['n_bays']}x{L['cells']}", L["nnz_K"],
                  fmt_time(L["build_and_symbolic_s"]), fmt_time(L["assembly_s"]),
                  fmt_time(L["sparse_modal_6_s"]), f"{L['frequencies_hz'][0]:.5f}",
                  f"{L['f1_rel_diff_vs_euler_bernoulli']:+.1e}"]
                 + [f"{fmt_time(v['wall_s'])} (E err {v['energy_error']:.0e})"
                    for v in L["newmark"].values()] for L in results["lattice"]])
    results["transient_by_solver"] = bench_transient_solvers(robot, s, solvers)
    print_table("T3R3 forced response, 23 Newmark steps (Table 3.2 analogue)",
                ["solver", "re-assembled K_eff", "fixed K_eff", "ratio vs SuperLU", "max Δtip m"],
                [[k, fmt_time(v["update"]), fmt_time(v["fixed"]), f"{v['ratio_vs_superlu']:.2f}",
                  f"{v['max_diff_vs_first_m']:.1e}"] for k, v in results["transient_by_solver"].items()])
    print("\nwrote", write_results("fe", results))


if __name__ == "__main__":
    main()
