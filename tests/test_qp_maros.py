"""The own QP on the Maros–Meszaros problems in tests/data/maros (every one with n ≤ 1000 of the
qpsolvers benchmark's data): published optima (benchmarks/_maros.py REFERENCE), the
certificate of :mod:`pipeline.optim.certificate`, and qpsolvers (DAQP, PIQP)."""

from __future__ import annotations

import numpy as np
import pytest
import qpsolvers

from benchmarks._maros import REFERENCE, load, size
from flexarm.pipeline.optim.certificate import TOL
from flexarm.pipeline.optim.certificate import certify_qp
from flexarm.pipeline.optim.qp import (NOT_CONVEX, OPTIMAL, auto_prox, box_rows, compressed_rows,
                                       gi_solve, inverse_factor, make_workspace, solve_qp)

def _case(name: str):
    marks = [pytest.mark.slow] if size(name) > 200 else []
    return pytest.param(name, marks=marks, id=name)


def _published(name: str, fun: float) -> bool:
    ref = REFERENCE[name]
    return abs(fun - ref) <= 5e-8 * max(1.0, abs(ref)) + (1e-9 if ref == 0.0 else 0.0)


@pytest.mark.parametrize("name", [_case(n) for n in sorted(REFERENCE)])
def test_published_optimum(name):
    P, q, r, G, h, A, b, lb, ub = load(name)
    res = solve_qp(P, q, G, h, A, b, lb, ub)
    if name == "VALUES":   # its P has eigenvalues −1.3e-5: not a convex QP
        assert np.linalg.eigvalsh(0.5 * (P + P.T))[0] < -1e-6
        assert res.status == NOT_CONVEX
        return
    assert res.status == OPTIMAL, (res.status_name, res.detail)
    assert _published(name, res.fun + r), (res.fun + r, REFERENCE[name])
    # certified on the rows as given, and feasible to the certificate's tolerance by a check of
    # its own (the primal residual's definition, written again)
    assert max(res.primal_residual, res.dual_residual, res.gap) <= TOL["gap"]
    feas = TOL["primal"]
    with np.errstate(invalid="ignore"):
        assert np.all(res.x >= lb - feas * (1 + np.abs(lb))) and np.all(
            res.x <= ub + feas * (1 + np.abs(ub)))
    if G.size:
        assert np.all(G @ res.x - h <= feas * (1 + np.abs(h)))
    if A.size:
        assert np.all(np.abs(A @ res.x - b) <= feas * (1 + np.abs(b)))


@pytest.mark.parametrize("solver", ["daqp", "piqp"])
@pytest.mark.parametrize("name", ["HS21", "HS35", "HS76", "HS118", "ZECEVIC2", "LOTSCHD",
                                  "DUALC1", "DUALC2", "QAFIRO", "CVXQP1_S", "QADLITTL",
                                  "QSHARE2B", "DUAL1", "QPCBLEND"])
def test_same_objective_as_qpsolvers(name, solver):
    P, q, r, G, h, A, b, lb, ub = load(name)
    res = solve_qp(P, q, G, h, A, b, lb, ub)
    kw = {"eps_abs": 1e-10, "eps_rel": 0.0} if solver == "piqp" else {}
    n = q.shape[0]
    eye = np.eye(n)
    G = np.vstack([G.reshape(-1, n), eye[np.isfinite(ub)], -eye[np.isfinite(lb)]])
    h = np.concatenate([h, ub[np.isfinite(ub)], -lb[np.isfinite(lb)]])
    x = qpsolvers.solve_qp(P, q, G if G.size else None, h if G.size else None,
                           A if A.size else None, b if A.size else None, solver=solver, **kw)
    their = 0.5 * x @ P @ x + q @ x
    assert abs(res.fun - their) <= 1e-7 * max(1.0, abs(their))


def test_dependent_row_violated_by_round_off_does_not_cycle():
    """QFORPLAN's first proximal round (H + ρI, ρ = auto_prox): the bound x₆₀ ≥ 0 depends on the
    working set and its computed violation (3e-9) is the round-off of equalities with rhs 7e6.
    The core used to drop a row for it and re-add the same rows forever (ITERATION_LIMIT at
    any max_iter); it now skips such a row, and the round ends at the KKT point of H + ρI."""
    P, q, r, G, h, A, b, lb, ub = load("QFORPLAN")
    H = 0.5 * (P + P.T)
    n = q.shape[0]
    Hr = H + auto_prox(H) * np.eye(n)
    C, d, n_eq = box_rows(lb, ub, G, h, A, b)
    x, lam = np.zeros(n), np.zeros(C.shape[0])
    JT = np.empty_like(Hr)
    assert inverse_factor(Hr, JT)
    status, _ = gi_solve(Hr, JT, q, C, d, n_eq, x, lam, np.int64(0), 1e-10,
                         make_workspace(n, C.shape[0]), compressed_rows(C), False)
    assert status == OPTIMAL
    cert = certify_qp(Hr, q, x, G, h, A, b, lb, ub)   # duals recovered independently
    assert cert.passed, cert.detail
